// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/render_style.h>

#include <QObject>

namespace callipack::plugins {

/// The plain rendering: each warped glyph filled with one colour, odd-even so its holes show.
/// Parameters (style_solid.json): "color" (#rrggbb[aa], default #000000) and "opacity"
/// (0..1, default 1).
class SolidStyle : public QObject, public stages::RenderStyle
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_RENDERSTYLE_IID FILE "style_solid.json")
    Q_INTERFACES(callipack::stages::RenderStyle)

public:
    /// One filled path: the glyph with odd-even fill, in the colour times the opacity. Missing
    /// parameters take their defaults; values outside the schema throw StageError.
    QVector<stages::StyledPath> render(const stages::StyleInput &input,
                                       const QVariantMap &parameters) const override;
};

} // namespace callipack::plugins
