// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/render_style.h>

#include <QObject>

namespace callipack::style {

/// Engraving: each glyph filled with hatch lines, cross-hatching or stipple dots (§4 leaves the
/// rendering of a warped glyph to the designer's style; this is the pen-and-ink one), built on
/// the SDK's helpers in callipack/stages/style_helpers.h. Parameters: style_engraving.json.
class EngravingStyle : public QObject, public stages::RenderStyle
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_RENDERSTYLE_IID FILE "style_engraving.json")
    Q_INTERFACES(callipack::stages::RenderStyle)

public:
    /// Up to three paths: the outline band (stroked), the hatch lines (stroked, flat caps) or the
    /// dots (filled); a glyph thinner than one mark is filled instead. Every mark keeps its whole ink inside the glyph ∩ subregion. Values outside
    /// the schema, and a spacing that would need too many marks, throw StageError.
    QVector<stages::StyledPath> render(const stages::StyleInput &input,
                                       const QVariantMap &parameters) const override;
};

} // namespace callipack::style
