// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>

namespace callipack::geometry {

GlyphText glyphTextOf(const QVector<model::Letter> &letters, int i, char32_t drawn)
{
    const auto neighbour = [&](int j) -> char32_t {
        if (j < 0 || j >= letters.size() || letters[j].word != letters[i].word || letters[j].isShape())
            return 0;
        return letters[j].character;
    };
    return GlyphText::inWord(drawn, letters[i].marks, neighbour(i - 1), neighbour(i + 1));
}

GlyphText glyphTextOf(const QVector<model::Letter> &letters, int i)
{
    return glyphTextOf(letters, i, letters[i].character);
}

std::optional<LetterShape> letterShape(const QStringList &typefaces, const GlyphText &text,
                                       const GlyphProvider &glyphs, QString *error)
{
    const std::optional<QString> family = glyphs.firstFamilyWith(typefaces, text, error);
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
