// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <QPainterPath>
#include <QPolygonF>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>

namespace callipack::geometry {

/// A glyph's outline from a real font file, in em units: 1.0 = one em, x right, y down,
/// the baseline at y = 0 and the pen origin at x = 0. Quadratic (TrueType) and cubic
/// (PostScript) Béziers are kept as cubics; contours are closed subpaths; holes are the
/// contours nested inside an odd number of others (odd-even fill gives the right ink).
struct GlyphOutline {
    QString family;       ///< the family asked for
    QString fontFile;     ///< the file the outline came from
    char32_t character = 0;
    QPainterPath path;
    double advance = 0.0; ///< horizontal advance, em units
};

/// Loads glyph outlines with FreeType from fonts located through fontconfig.
/// Thread-safe; outlines are cached.
class CALLIPACK_CORE_EXPORT GlyphProvider
{
public:
    GlyphProvider();
    ~GlyphProvider();
    GlyphProvider(const GlyphProvider &) = delete;
    GlyphProvider &operator=(const GlyphProvider &) = delete;

    /// The regular (upright, closest to normal weight) outline font file of an installed family,
    /// or nullopt with *error when fontconfig has no font of that family.
    std::optional<QString> fontFile(const QString &family, QString *error = nullptr) const;
    /// Whether the family is installed and has a glyph for the code point.
    bool hasGlyph(const QString &family, char32_t character) const;
    /// The outline of a code point in a family, or nullopt with *error naming the character
    /// (e.g. "DejaVu Serif has no glyph for 'ж' (U+0436)").
    std::optional<GlyphOutline> outline(const QString &family, char32_t character,
                                        QString *error = nullptr) const;
    /// The first family of the list with a glyph for the code point, or nullopt with *error
    /// naming the character and the families tried.
    std::optional<QString> firstFamilyWith(const QStringList &families, char32_t character,
                                           QString *error = nullptr) const;

private:
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace callipack::geometry
