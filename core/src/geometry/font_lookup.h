// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Finding installed fonts through fontconfig (glyph_provider.cpp's lookups): a typeface name
// ("DejaVu Serif", "URW Bookman:weight=demibold") to the face that draws it, and a family that
// covers a text. Internal to callipack-core.
#include <callipack/geometry/glyph_provider.h>

#include <QString>

#include <optional>
#include <tuple>

namespace callipack::geometry::fonts {

/// A face inside a font file (collections hold several).
struct FaceLocation {
    QString file;
    int index = 0;
    friend bool operator<(const FaceLocation &a, const FaceLocation &b)
    {
        return std::tie(a.file, a.index) < std::tie(b.file, b.index);
    }
};

/// The outcome of looking a family up: a face, or the reason there is none.
struct FamilyLookup {
    std::optional<FaceLocation> face;
    QString error;
};

/// The face of an installed outline font for a typeface name: its family, optionally with
/// fontconfig's style suffix; the regular upright face when no style is given.
FamilyLookup lookUpFamily(const QString &name);

/// An installed outline family with glyphs for every code point of the text (the first by name,
/// for a stable message), or an empty string.
QString familyCovering(const GlyphText &text);

} // namespace callipack::geometry::fonts
