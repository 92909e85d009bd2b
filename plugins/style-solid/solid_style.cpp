// SPDX-License-Identifier: GPL-3.0-or-later
#include "solid_style.h"

#include <callipack/stages/parameters.h>

#include <cmath>

namespace callipack::plugins {

QVector<stages::StyledPath> SolidStyle::render(const stages::StyleInput &input,
                                               const QVariantMap &parameters) const
{
    // The defaults repeat style_solid.json; the host normally passes resolved values.
    const QVariant colorValue = parameters.value(QStringLiteral("color"),
                                                 QStringLiteral("#000000"));
    QColor color = stages::parameterColor(colorValue);
    if (!color.isValid())
        throw stages::StageError(
            QStringLiteral("style-solid: \"color\" must be #rrggbb or #rrggbbaa, not \"%1\"")
                .arg(colorValue.toString()));

    bool ok = false;
    const double opacity = parameters.value(QStringLiteral("opacity"), 1.0).toDouble(&ok);
    if (!ok || !std::isfinite(opacity) || opacity < 0.0 || opacity > 1.0)
        throw stages::StageError(
            QStringLiteral("style-solid: \"opacity\" must be a number in [0, 1], not \"%1\"")
                .arg(parameters.value(QStringLiteral("opacity")).toString()));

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
