// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>

#include <QChar>

namespace callipack::geometry {

GlyphText glyphTextOf(const QVector<model::Letter> &letters, int i, char32_t drawn, model::TextFlow flow)
{
    // The joining is the letter's as typed: case variants exist only in scripts that do not join.
    const model::Joining joins = model::joiningOf(letters, i);
    // A bracket in a right-to-left run is drawn mirrored (UAX #9, L4): "(" opens to the left.
    if (drawn == letters[i].character && QChar::hasMirrored(drawn)
        && model::bidiLevels(letters, model::readsRightToLeft(letters))[i] % 2)
        drawn = QChar::mirroredChar(drawn);
    GlyphText t(drawn);
    t.marks = letters[i].marks;
    t.joinsBefore = joins.before;
    t.joinsAfter = joins.after;
    t.vertical = flow == model::TextFlow::Columns && (QChar::isPunct(drawn) || QChar::isSymbol(drawn));
    return t;
}

GlyphText glyphTextOf(const QVector<model::Letter> &letters, int i, model::TextFlow flow)
{
    return glyphTextOf(letters, i, letters[i].character, flow);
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
                                       const GlyphProvider &glyphs, QString *error, model::TextFlow flow)
{
    if (letters[i].isShape())
        return LetterShape{QString(), letters[i].shape};
    return letterShape(typefaces, glyphTextOf(letters, i, flow), glyphs, error);
}

std::optional<QVector<QPainterPath>> letterShapes(const model::ProjectData &project, const GlyphProvider &glyphs,
                                                  QString *error)
{
    QVector<QPainterPath> shapes;
    shapes.reserve(project.letters.size());
    for (int i = 0; i < project.letters.size(); ++i) {
        const std::optional<LetterShape> shape =
            letterShape(project.letters, i, project.typefaces, glyphs, error, project.textFlow);
        if (!shape)
            return std::nullopt;
        shapes.append(shape->path);
    }
    return shapes;
}

} // namespace callipack::geometry
