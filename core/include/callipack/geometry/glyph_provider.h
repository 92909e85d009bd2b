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
#include <tuple>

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

/// What one letter's glyph draws (issue 14): a grapheme cluster and, for a script whose letters
/// join (Arabic, Syriac, N'Ko, Mongolian), whether the letters beside it in its word join it,
/// which chooses its contextual form (isolated, initial, medial, final). A cluster of one code
/// point with no joining neighbour is a font's nominal glyph for it; anything else is shaped
/// with HarfBuzz: the cluster's glyphs (a base and its marks) at their shaped positions, one
/// outline, in the form its context gives.
struct CALLIPACK_CORE_EXPORT GlyphText {
    char32_t character = 0; ///< the cluster's first code point (after the case choice)
    QString marks;          ///< the cluster's other code points (combining marks, …)
    bool joinsBefore = false; ///< the previous letter of the word joins this one
    bool joinsAfter = false;  ///< the next letter of the word joins this one
    /// The letter stands in a column (model::TextFlow::Columns): shaped top to bottom, so
    /// brackets, dashes and the like take the font's vertical forms (OpenType `vert`: "「" drawn
    /// as "﹁"). Only punctuation and symbols are so marked; letters and ideographs stay upright.
    bool vertical = false;

    GlyphText() = default;
    /// A lone code point (no marks, no neighbours).
    GlyphText(char32_t c) : character(c) {}
    /// A letter of a word: its cluster and its neighbours' first code points (0 for none, or a
    /// letter of another word); joinsBefore/After are set by the Unicode joining types of the
    /// three, so letters of scripts that do not join have none.
    static GlyphText inWord(char32_t character, const QString &marks, char32_t before, char32_t after);
    /// The cluster as a string.
    QString text() const;
    /// One code point in its nominal form: no shaping needed.
    bool nominal() const { return marks.isEmpty() && !joinsBefore && !joinsAfter && !vertical; }
    friend bool operator==(const GlyphText &a, const GlyphText &b)
    {
        return a.character == b.character && a.marks == b.marks && a.joinsBefore == b.joinsBefore
            && a.joinsAfter == b.joinsAfter && a.vertical == b.vertical;
    }
    friend bool operator!=(const GlyphText &a, const GlyphText &b) { return !(a == b); }
    friend bool operator<(const GlyphText &a, const GlyphText &b)
    {
        return std::tie(a.character, a.marks, a.joinsBefore, a.joinsAfter, a.vertical)
            < std::tie(b.character, b.marks, b.joinsBefore, b.joinsAfter, b.vertical);
    }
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
    /// Whether the family is installed and has a glyph for the code point (for every code point
    /// of a cluster).
    bool hasGlyph(const QString &family, const GlyphText &text) const;
    /// The outline of a code point in a family, or nullopt with *error naming the character
    /// (e.g. "DejaVu Serif has no glyph for 'ж' (U+0436)").
    /// A cluster or a contextual form (GlyphText::nominal() false) is shaped with HarfBuzz.
    std::optional<GlyphOutline> outline(const QString &family, const GlyphText &text,
                                        QString *error = nullptr) const;
    /// The first family of the list with a glyph for the code point, or nullopt with *error
    /// naming the character and the families tried.
    std::optional<QString> firstFamilyWith(const QStringList &families, const GlyphText &text,
                                           QString *error = nullptr) const;
    /// firstFamilyWith(), or, when none of the families has the glyph, the installed family
    /// fontconfig finds for it (font fallback, as every text tool does: a CJK or Hebrew letter in a
    /// text set in Latin typefaces); nullopt with firstFamilyWith()'s *error when no installed
    /// family has it. *fellBack tells which it was.
    std::optional<QString> familyFor(const QStringList &families, const GlyphText &text,
                                     QString *error = nullptr, bool *fellBack = nullptr) const;

private:
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace callipack::geometry
