// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/glyph_provider.h>

#include "font_lookup.h"

#include <callipack/model/project.h>
#include <callipack/model/types.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <hb-ft.h>
#include <hb.h>

#include <QFile>

#include <map>
#include <mutex>
#include <tuple>
#include <utility>

namespace callipack::geometry {

using fonts::FaceLocation;
using fonts::FamilyLookup;
using fonts::familyCovering;
using fonts::lookUpFamily;

namespace {

/// FT_Outline_Decompose callbacks writing a QPainterPath in em units, y down.
struct Decomposer {
    QPainterPath path;
    double scale = 1.0; ///< em per font unit
    double dx = 0.0, dy = 0.0; ///< where the glyph is drawn, font units (y up)
    QPointF last;
    bool open = false;

    QPointF toEm(const FT_Vector *v) const
    {
        return QPointF((double(v->x) + dx) * scale, -(double(v->y) + dy) * scale);
    }

    static Decomposer *of(void *user) { return static_cast<Decomposer *>(user); }

    static int moveTo(const FT_Vector *to, void *user)
    {
        Decomposer *d = of(user);
        if (d->open)
            d->path.closeSubpath();
        d->last = d->toEm(to);
        d->path.moveTo(d->last);
        d->open = true;
        return 0;
    }
    static int lineTo(const FT_Vector *to, void *user)
    {
        Decomposer *d = of(user);
        d->last = d->toEm(to);
        d->path.lineTo(d->last);
        return 0;
    }
    static int conicTo(const FT_Vector *control, const FT_Vector *to, void *user)
    {
        // A quadratic is exactly the cubic with its control points 2/3 of the way to q.
        Decomposer *d = of(user);
        const QPointF q = d->toEm(control);
        const QPointF p = d->toEm(to);
        const QPointF c1 = d->last + (q - d->last) * (2.0 / 3.0);
        const QPointF c2 = p + (q - p) * (2.0 / 3.0);
        d->path.cubicTo(c1, c2, p);
        d->last = p;
        return 0;
    }
    static int cubicTo(const FT_Vector *control1, const FT_Vector *control2,
                       const FT_Vector *to, void *user)
    {
        Decomposer *d = of(user);
        d->last = d->toEm(to);
        d->path.cubicTo(d->toEm(control1), d->toEm(control2), d->last);
        return 0;
    }
};

} // namespace

struct GlyphProvider::Private {
    std::mutex mutex;
    FT_Library library = nullptr;
    QString initError;
    std::map<QString, FamilyLookup> families;
    std::map<FaceLocation, FT_Face> faces;
    std::map<FaceLocation, QString> faceErrors;
    std::map<std::pair<QString, char32_t>, GlyphOutline> outlines;
    std::map<std::pair<QString, GlyphText>, GlyphOutline> shaped;
    std::map<FT_Face, hb_font_t *> hbFonts;

    const FamilyLookup &family(const QString &name)
    {
        auto it = families.find(name);
        if (it == families.end())
            it = families.emplace(name, lookUpFamily(name)).first;
        return it->second;
    }

    /// The FreeType face of a family, or nullptr with *error.
    FT_Face face(const QString &familyName, QString *error)
    {
        const FamilyLookup &lookup = family(familyName);
        if (!lookup.face) {
            if (error)
                *error = lookup.error;
            return nullptr;
        }
        if (!library) {
            if (error)
                *error = initError;
            return nullptr;
        }
        const FaceLocation &location = *lookup.face;
        if (const auto it = faces.find(location); it != faces.end())
            return it->second;
        if (const auto it = faceErrors.find(location); it != faceErrors.end()) {
            if (error)
                *error = it->second;
            return nullptr;
        }
        FT_Face ftFace = nullptr;
        const QByteArray path = QFile::encodeName(location.file);
        if (FT_New_Face(library, path.constData(), location.index, &ftFace) != 0) {
            const QString message = QStringLiteral("cannot read font file '%1' of family '%2'")
                                        .arg(location.file, familyName);
            faceErrors.emplace(location, message);
            if (error)
                *error = message;
            return nullptr;
        }
        FT_Select_Charmap(ftFace, FT_ENCODING_UNICODE); // Type 1 faces get a synthesised one
        faces.emplace(location, ftFace);
        return ftFace;
    }

    /// The outline of glyph `index` of a face drawn at (dx, dy) font units, em units y down;
    /// nullopt with *error.
    static std::optional<QPainterPath> glyphPath(FT_Face ftFace, FT_UInt index, double dx, double dy,
                                                 const QString &what, const QString &familyName,
                                                 QString *error)
    {
        const FT_Int32 flags = FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP;
        if (FT_Load_Glyph(ftFace, index, flags) != 0
            || ftFace->glyph->format != FT_GLYPH_FORMAT_OUTLINE) {
            if (error)
                *error = QStringLiteral("cannot load the outline of %1 from %2").arg(what, familyName);
            return std::nullopt;
        }
        Decomposer decomposer;
        decomposer.scale = 1.0 / double(ftFace->units_per_EM);
        decomposer.dx = dx;
        decomposer.dy = dy;
        FT_Outline_Funcs funcs{};
        funcs.move_to = &Decomposer::moveTo;
        funcs.line_to = &Decomposer::lineTo;
        funcs.conic_to = &Decomposer::conicTo;
        funcs.cubic_to = &Decomposer::cubicTo;
        funcs.shift = 0;
        funcs.delta = 0;
        if (FT_Outline_Decompose(&ftFace->glyph->outline, &funcs, &decomposer) != 0) {
            if (error)
                *error = QStringLiteral("cannot decompose the outline of %1 in %2").arg(what, familyName);
            return std::nullopt;
        }
        if (decomposer.open)
            decomposer.path.closeSubpath();
        decomposer.path.setFillRule(Qt::OddEvenFill);
        return decomposer.path;
    }

    std::optional<GlyphOutline> load(const QString &familyName, char32_t character,
                                     QString *error)
    {
        const auto key = std::make_pair(familyName, character);
        if (const auto it = outlines.find(key); it != outlines.end())
            return it->second;
        FT_Face ftFace = face(familyName, error);
        if (!ftFace)
            return std::nullopt;
        const FT_UInt index = FT_Get_Char_Index(ftFace, FT_ULong(character));
        if (index == 0) {
            if (error)
                *error = QStringLiteral("%1 has no glyph for %2")
                             .arg(familyName, model::describeCodePoint(character));
            return std::nullopt;
        }
        if (ftFace->units_per_EM == 0) {
            if (error)
                *error = QStringLiteral("%1 is not a scalable font").arg(familyName);
            return std::nullopt;
        }
        const std::optional<QPainterPath> path =
            glyphPath(ftFace, index, 0.0, 0.0, model::describeCodePoint(character), familyName, error);
        if (!path)
            return std::nullopt;
        GlyphOutline outline;
        outline.family = familyName;
        outline.fontFile = family(familyName).face->file;
        outline.character = character;
        outline.path = *path;
        outline.advance = double(ftFace->glyph->metrics.horiAdvance) / double(ftFace->units_per_EM);
        outlines.emplace(key, outline);
        return outline;
    }

    /// HarfBuzz's font for a FreeType face (font units: its scale is the em).
    hb_font_t *hbFont(FT_Face ftFace)
    {
        if (const auto it = hbFonts.find(ftFace); it != hbFonts.end())
            return it->second;
        hb_face_t *hbFace = hb_ft_face_create_referenced(ftFace);
        hb_font_t *font = hb_font_create(hbFace); // OpenType functions, scale = units per em
        hb_face_destroy(hbFace);
        hbFonts.emplace(ftFace, font);
        return font;
    }

    /// A cluster or a contextual form, shaped with HarfBuzz: the glyphs it shapes to, each at
    /// its position, as one outline.
    std::optional<GlyphOutline> shape(const QString &familyName, const GlyphText &text, QString *error)
    {
        const auto key = std::make_pair(familyName, text);
        if (const auto it = shaped.find(key); it != shaped.end())
            return it->second;
        FT_Face ftFace = face(familyName, error);
        if (!ftFace)
            return std::nullopt;
        if (ftFace->units_per_EM == 0) {
            if (error)
                *error = QStringLiteral("%1 is not a scalable font").arg(familyName);
            return std::nullopt;
        }
        const QString cluster = text.text();
        const QString what = QStringLiteral("'%1'").arg(cluster);
        for (const char32_t c : model::codePointsOf(cluster))
            if (FT_Get_Char_Index(ftFace, FT_ULong(c)) == 0) {
                if (error)
                    *error = QStringLiteral("%1 has no glyph for %2").arg(familyName, model::describeCodePoint(c));
                return std::nullopt;
            }
        // The neighbours are context only (HarfBuzz's pre- and post-context): a zero width
        // joiner stands for a joining letter, so the cluster takes its contextual form and
        // stays one glyph (no ligature across letters).
        QString all;
        if (text.joinsBefore)
            all += QChar(0x200D);
        const int offset = int(all.size());
        all += cluster;
        if (text.joinsAfter)
            all += QChar(0x200D);
        hb_buffer_t *buffer = hb_buffer_create();
        hb_buffer_add_utf16(buffer, reinterpret_cast<const uint16_t *>(all.utf16()), int(all.size()),
                            unsigned(offset), int(cluster.size()));
        hb_buffer_guess_segment_properties(buffer);
        if (text.vertical)
            hb_buffer_set_direction(buffer, HB_DIRECTION_TTB); // the vertical forms (vert, vrt2)
        hb_shape(hbFont(ftFace), buffer, nullptr, 0);
        unsigned count = 0;
        const hb_glyph_info_t *infos = hb_buffer_get_glyph_infos(buffer, &count);
        const hb_glyph_position_t *positions = hb_buffer_get_glyph_positions(buffer, &count);
        QPainterPath path;
        path.setFillRule(Qt::OddEvenFill);
        double pen = 0.0;
        bool ok = count > 0;
        for (unsigned g = 0; ok && g < count; ++g) {
            if (infos[g].codepoint == 0) {
                if (error)
                    *error = QStringLiteral("%1 cannot shape %2").arg(familyName, what);
                ok = false;
                break;
            }
            // Top to bottom, the offsets are from the glyph's vertical origin: the glyphs are
            // drawn as a horizontal run instead (one glyph, in practice: a bracket or a dash).
            const double dx = text.vertical ? 0.0 : positions[g].x_offset;
            const double dy = text.vertical ? 0.0 : positions[g].y_offset;
            const std::optional<QPainterPath> piece =
                glyphPath(ftFace, infos[g].codepoint, pen + dx, dy, what, familyName, error);
            if (!piece) {
                ok = false;
                break;
            }
            // A mark drawn over its base is merged with it (odd-even fill would cut it out).
            if (!path.isEmpty() && path.intersects(*piece)) {
                path = path.united(*piece).simplified();
                path.setFillRule(Qt::OddEvenFill);
            } else {
                path.addPath(*piece);
            }
            pen += text.vertical ? hb_font_get_glyph_h_advance(hbFont(ftFace), infos[g].codepoint)
                                 : positions[g].x_advance;
        }
        hb_buffer_destroy(buffer);
        if (!ok)
            return std::nullopt;
        GlyphOutline outline;
        outline.family = familyName;
        outline.fontFile = family(familyName).face->file;
        outline.character = text.character;
        outline.path = path;
        outline.advance = pen / double(ftFace->units_per_EM);
        shaped.emplace(key, outline);
        return outline;
    }

    std::optional<GlyphOutline> outline(const QString &familyName, const GlyphText &text, QString *error)
    {
        return text.nominal() ? load(familyName, text.character, error) : shape(familyName, text, error);
    }

    /// Whether the face has a glyph for every code point of the text.
    static bool covers(FT_Face ftFace, const GlyphText &text)
    {
        if (!ftFace)
            return false;
        if (text.marks.isEmpty())
            return FT_Get_Char_Index(ftFace, FT_ULong(text.character)) != 0;
        for (const char32_t c : model::codePointsOf(text.text()))
            if (FT_Get_Char_Index(ftFace, FT_ULong(c)) == 0)
                return false;
        return true;
    }
};

GlyphText GlyphText::inWord(char32_t character, const QString &marks, char32_t before, char32_t after)
{
    GlyphText t(character);
    t.marks = marks;
    const model::Joining joins = model::joiningOf(character, before, after);
    t.joinsBefore = joins.before;
    t.joinsAfter = joins.after;
    return t;
}

QString GlyphText::text() const
{
    return model::codePointToString(character) + marks;
}

GlyphProvider::GlyphProvider()
    : d(std::make_unique<Private>())
{
    if (FT_Init_FreeType(&d->library) != 0) {
        d->library = nullptr;
        d->initError = QStringLiteral("cannot initialise FreeType");
    }
}

GlyphProvider::~GlyphProvider()
{
    for (auto &entry : d->hbFonts)
        hb_font_destroy(entry.second);
    for (auto &entry : d->faces)
        FT_Done_Face(entry.second);
    if (d->library)
        FT_Done_FreeType(d->library);
}

std::optional<QString> GlyphProvider::fontFile(const QString &family, QString *error) const
{
    const std::lock_guard<std::mutex> lock(d->mutex);
    const FamilyLookup &lookup = d->family(family);
    if (!lookup.face) {
        if (error)
            *error = lookup.error;
        return std::nullopt;
    }
    return lookup.face->file;
}

bool GlyphProvider::hasGlyph(const QString &family, const GlyphText &text) const
{
    const std::lock_guard<std::mutex> lock(d->mutex);
    return Private::covers(d->face(family, nullptr), text);
}

std::optional<GlyphOutline> GlyphProvider::outline(const QString &family, const GlyphText &text,
                                                   QString *error) const
{
    const std::lock_guard<std::mutex> lock(d->mutex);
    return d->outline(family, text, error);
}

std::optional<QString> GlyphProvider::firstFamilyWith(const QStringList &families,
                                                      const GlyphText &text, QString *error) const
{
    const std::lock_guard<std::mutex> lock(d->mutex);
    QStringList missing;
    for (const QString &family : families) {
        FT_Face ftFace = d->face(family, nullptr);
        if (!ftFace) {
            missing << family;
            continue;
        }
        if (Private::covers(ftFace, text))
            return family;
    }
    const QString character = text.marks.isEmpty() ? model::describeCodePoint(text.character)
                                                   : QStringLiteral("'%1'").arg(text.text());
    if (error) {
        if (families.isEmpty()) {
            *error = QStringLiteral("no font families to look for %1 in").arg(character);
        } else {
            *error = QStringLiteral("none of the families %1 has a glyph for %2")
                         .arg(families.join(QStringLiteral(", ")), character);
            if (!missing.isEmpty())
                *error += QStringLiteral(" (not installed: %1)")
                              .arg(missing.join(QStringLiteral(", ")));
            if (const QString other = familyCovering(text); !other.isEmpty())
                *error += QStringLiteral("; the installed family '%1' has it: add it to the candidate typefaces").arg(other);
        }
    }
    return std::nullopt;
}

std::optional<QString> GlyphProvider::familyFor(const QStringList &families, const GlyphText &text, QString *error,
                                                bool *fellBack) const
{
    if (fellBack)
        *fellBack = false;
    QString message;
    if (std::optional<QString> family = firstFamilyWith(families, text, &message))
        return family;
    const QString other = familyCovering(text);
    if (!other.isEmpty() && hasGlyph(other, text)) {
        if (fellBack)
            *fellBack = true;
        return other;
    }
    if (error)
        *error = message;
    return std::nullopt;
}

} // namespace callipack::geometry
