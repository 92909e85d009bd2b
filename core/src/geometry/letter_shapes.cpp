// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>

namespace callipack::geometry {

GlyphText glyphTextOf(const QVector<model::Letter> &letters, int i, char32_t drawn)
{
    // The joining is the letter's as typed: case variants exist only in scripts that do not join.
    const model::Joining joins = model::joiningOf(letters, i);
    GlyphText t(drawn);
    t.marks = letters[i].marks;
    t.joinsBefore = joins.before;
    t.joinsAfter = joins.after;
    return t;
}

GlyphText glyphTextOf(const QVector<model::Letter> &letters, int i)
{
    return glyphTextOf(letters, i, letters[i].character);
}

std::optional<LetterShape> letterShape(const QStringList &typefaces, const GlyphText &text,
                                       const GlyphProvider &glyphs, QString *error)
{
    // A letter none of the typefaces has is drawn in an installed family that has it (font
    // fallback), as matching does.
    const std::optional<QString> family = glyphs.familyFor(typefaces, text, error);
    if (!family)
        return std::nullopt;
    const std::optional<GlyphOutline> outline = glyphs.outline(*family, text, error);
    if (!outline)
        return std::nullopt;
    LetterShape shape{*family, outline->path};
    shape.path.setFillRule(Qt::OddEvenFill);
    return shape;
}

std::optional<LetterShape> letterShape(const QVector<model::Letter> &letters, int i, const QStringList &typefaces,
                                       const GlyphProvider &glyphs, QString *error)
{
    if (letters[i].isShape())
        return LetterShape{QString(), letters[i].shape};
    return letterShape(typefaces, glyphTextOf(letters, i), glyphs, error);
}

std::optional<QVector<QPainterPath>> letterShapes(const model::ProjectData &project, const GlyphProvider &glyphs,
                                                  QString *error)
{
    QVector<QPainterPath> shapes;
    shapes.reserve(project.letters.size());
    for (int i = 0; i < project.letters.size(); ++i) {
        const std::optional<LetterShape> shape = letterShape(project.letters, i, project.typefaces, glyphs, error);
        if (!shape)
            return std::nullopt;
        shapes.append(shape->path);
    }
    return shapes;
}

} // namespace callipack::geometry
