// SPDX-License-Identifier: GPL-3.0-or-later
#include "font_lookup.h"

#include <callipack/model/project.h>
#include <callipack/model/types.h>

#include <fontconfig/fontconfig.h>

#include <QFile>

#include <map>
#include <utility>

namespace callipack::geometry::fonts {

namespace {

const FcChar8 *fcString(const QByteArray &utf8)
{
    return reinterpret_cast<const FcChar8 *>(utf8.constData());
}

QString fromFc(const FcChar8 *s)
{
    return QString::fromUtf8(reinterpret_cast<const char *>(s));
}

/// Whether one of the pattern's family names equals `family`, ignoring case.
bool hasFamily(FcPattern *pattern, const QString &family)
{
    FcChar8 *name = nullptr;
    for (int i = 0; FcPatternGetString(pattern, FC_FAMILY, i, &name) == FcResultMatch; ++i) {
        if (fromFc(name).compare(family, Qt::CaseInsensitive) == 0)
            return true;
    }
    return false;
}

int integerOf(FcPattern *pattern, const char *object, int fallback)
{
    int value = fallback;
    if (FcPatternGetInteger(pattern, object, 0, &value) != FcResultMatch)
        return fallback;
    return value;
}

/// Outline formats FreeType reads natively rank before Type 1, which is kept as a fallback.
int formatRank(FcPattern *pattern)
{
    FcChar8 *format = nullptr;
    if (FcPatternGetString(pattern, FC_FONTFORMAT, 0, &format) != FcResultMatch)
        return 2;
    const QString f = fromFc(format);
    if (f == QLatin1String("CFF") || f == QLatin1String("TrueType"))
        return 0;
    if (f == QLatin1String("Type 1"))
        return 1;
    return 2;
}

std::optional<FaceLocation> locationOf(FcPattern *pattern)
{
    FcChar8 *file = nullptr;
    if (FcPatternGetString(pattern, FC_FILE, 0, &file) != FcResultMatch)
        return std::nullopt;
    return FaceLocation{fromFc(file), integerOf(pattern, FC_INDEX, 0)};
}

/// Among the installed faces with the same family and style as `match`, the one in the
/// preferred format, ties broken by path: URW ships each style as .otf, .t1 and .pfb.
std::optional<FaceLocation> preferredFileOfStyle(const QString &family, FcPattern *match)
{
    const QByteArray familyUtf8 = family.toUtf8();
    FcPattern *pattern = FcPatternCreate();
    FcPatternAddString(pattern, FC_FAMILY, fcString(familyUtf8));
    FcPatternAddInteger(pattern, FC_SLANT, integerOf(match, FC_SLANT, FC_SLANT_ROMAN));
    FcPatternAddInteger(pattern, FC_WEIGHT, integerOf(match, FC_WEIGHT, FC_WEIGHT_REGULAR));
    FcPatternAddInteger(pattern, FC_WIDTH, integerOf(match, FC_WIDTH, FC_WIDTH_NORMAL));
    FcPatternAddBool(pattern, FC_OUTLINE, FcTrue);
    FcObjectSet *objects = FcObjectSetBuild(FC_FAMILY, FC_FILE, FC_INDEX, FC_FONTFORMAT,
                                            static_cast<char *>(nullptr));
    FcFontSet *fonts = FcFontList(nullptr, pattern, objects);
    std::optional<std::tuple<int, QString, int>> best;
    if (fonts) {
        for (int i = 0; i < fonts->nfont; ++i) {
            FcPattern *font = fonts->fonts[i];
            if (!hasFamily(font, family))
                continue;
            const std::optional<FaceLocation> location = locationOf(font);
            if (!location)
                continue;
            const auto key = std::make_tuple(formatRank(font), location->file, location->index);
            if (!best || key < *best)
                best = key;
        }
        FcFontSetDestroy(fonts);
    }
    FcObjectSetDestroy(objects);
    FcPatternDestroy(pattern);
    if (!best)
        return std::nullopt;
    return FaceLocation{std::get<1>(*best), std::get<2>(*best)};
}

} // namespace

FamilyLookup lookUpFamily(const QString &name)
{
    if (name.trimmed().isEmpty())
        return {std::nullopt, QStringLiteral("no font family given")};
    const QString notInstalled = QStringLiteral("no installed font of family '%1'").arg(name);
    // A typeface is a family name, optionally with fontconfig's style suffix ("DejaVu Serif:bold",
    // "URW Bookman:weight=demibold", "Nimbus Mono PS:bold:italic"): the regular upright face
    // unless the suffix says otherwise.
    const qsizetype colon = name.indexOf(QLatin1Char(':'));
    const QString family = (colon < 0 ? name : name.left(colon)).trimmed();
    FcPattern *pattern = nullptr;
    if (colon >= 0) {
        pattern = FcNameParse(fcString(name.toUtf8()));
        if (!pattern)
            return {std::nullopt, QStringLiteral("'%1' is not a valid font name (family:style)").arg(name)};
        FcPatternDel(pattern, FC_FAMILY);
    } else {
        pattern = FcPatternCreate();
    }
    const QByteArray familyUtf8 = family.toUtf8();
    FcPatternAddString(pattern, FC_FAMILY, fcString(familyUtf8));
    FcValue unused;
    if (FcPatternGet(pattern, FC_SLANT, 0, &unused) != FcResultMatch)
        FcPatternAddInteger(pattern, FC_SLANT, FC_SLANT_ROMAN);
    if (FcPatternGet(pattern, FC_WEIGHT, 0, &unused) != FcResultMatch)
        FcPatternAddInteger(pattern, FC_WEIGHT, FC_WEIGHT_REGULAR);
    if (FcPatternGet(pattern, FC_WIDTH, 0, &unused) != FcResultMatch)
        FcPatternAddInteger(pattern, FC_WIDTH, FC_WIDTH_NORMAL);
    FcPatternAddBool(pattern, FC_OUTLINE, FcTrue);
    FcPatternAddBool(pattern, FC_SCALABLE, FcTrue);
    FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result = FcResultNoMatch;
    FcPattern *match = FcFontMatch(nullptr, pattern, &result);
    FcPatternDestroy(pattern);
    if (!match)
        return {std::nullopt, notInstalled};

    FamilyLookup lookup;
    FcBool outline = FcFalse;
    // fontconfig always answers with some font: a substitute of another family is no match.
    if (!hasFamily(match, family)) {
        lookup.error = notInstalled;
    } else if (FcPatternGetBool(match, FC_OUTLINE, 0, &outline) == FcResultMatch && !outline) {
        lookup.error = QStringLiteral("the font of family '%1' has no outlines").arg(family);
    } else {
        lookup.face = preferredFileOfStyle(family, match);
        if (!lookup.face)
            lookup.face = locationOf(match);
        if (!lookup.face)
            lookup.error = notInstalled;
    }
    FcPatternDestroy(match);
    return lookup;
}

QString familyCovering(const GlyphText &text)
{
    FcCharSet *chars = FcCharSetCreate();
    for (const char32_t c : model::codePointsOf(text.text()))
        FcCharSetAddChar(chars, FcChar32(c));
    FcPattern *pattern = FcPatternCreate();
    FcPatternAddCharSet(pattern, FC_CHARSET, chars);
    FcPatternAddBool(pattern, FC_OUTLINE, FcTrue);
    FcObjectSet *objects = FcObjectSetBuild(FC_FAMILY, static_cast<char *>(nullptr));
    FcFontSet *fonts = FcFontList(nullptr, pattern, objects);
    QString best;
    if (fonts) {
        for (int i = 0; i < fonts->nfont; ++i) {
            FcChar8 *name = nullptr;
            if (FcPatternGetString(fonts->fonts[i], FC_FAMILY, 0, &name) == FcResultMatch) {
                const QString family = fromFc(name);
                if (best.isEmpty() || family < best)
                    best = family;
            }
        }
        FcFontSetDestroy(fonts);
    }
    FcObjectSetDestroy(objects);
    FcPatternDestroy(pattern);
    FcCharSetDestroy(chars);
    return best;
}

} // namespace callipack::geometry::fonts
