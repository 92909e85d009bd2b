// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>

namespace callipack::geometry {

std::optional<LetterShape> letterShape(const QStringList &typefaces, char32_t character,
                                       const GlyphProvider &glyphs, QString *error)
{
    const std::optional<QString> family = glyphs.firstFamilyWith(typefaces, character, error);
    if (!family)
        return std::nullopt;
    const std::optional<GlyphOutline> outline = glyphs.outline(*family, character, error);
    if (!outline)
        return std::nullopt;
    LetterShape shape{*family, outline->path};
    shape.path.setFillRule(Qt::OddEvenFill);
    return shape;
}

std::optional<LetterShape> letterShape(const model::Letter &letter, const QStringList &typefaces,
                                       const GlyphProvider &glyphs, QString *error)
{
    if (letter.isShape())
        return LetterShape{QString(), letter.shape};
    return letterShape(typefaces, letter.character, glyphs, error);
}

std::optional<QVector<QPainterPath>> letterShapes(const model::ProjectData &project, const GlyphProvider &glyphs,
                                                  QString *error)
{
    QVector<QPainterPath> shapes;
    shapes.reserve(project.letters.size());
    for (const model::Letter &letter : project.letters) {
        const std::optional<LetterShape> shape = letterShape(letter, project.typefaces, glyphs, error);
        if (!shape)
            return std::nullopt;
        shapes.append(shape->path);
    }
    return shapes;
}

} // namespace callipack::geometry
