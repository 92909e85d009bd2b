// SPDX-License-Identifier: GPL-3.0-or-later
#include "solid_style.h"

#include <callipack/stages/parameters.h>


namespace callipack::plugins {

QVector<stages::StyledPath> SolidStyle::render(const stages::StyleInput &input,
                                               const QVariantMap &parameters) const
{
    // The defaults repeat style_solid.json; the host normally passes resolved values.
    QColor color = stages::colorParameter(parameters, QStringLiteral("color"), QStringLiteral("#000000"),
                                          QStringLiteral("style-solid"));
    const double opacity =
        stages::numberParameter(parameters, QStringLiteral("opacity"), 1.0, 0.0, 1.0, QStringLiteral("style-solid"));

    if (input.glyph.isEmpty())
        return {};
    color.setAlphaF(float(color.alphaF() * opacity));

    stages::StyledPath styled;
    styled.path = input.glyph;
    styled.path.setFillRule(Qt::OddEvenFill); // counters of o, e, a … stay empty
    styled.fill = color;
    return {styled};
}

} // namespace callipack::plugins
