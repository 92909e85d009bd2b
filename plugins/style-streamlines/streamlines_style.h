// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/render_style.h>

#include <QObject>

namespace callipack::style {

/// §4's stroke streamlines: the guide curves' directions interpolated by radial basis functions
/// on the doubled angle (the principal axis without guides), evenly-spaced Jobard–Lefer
/// streamlines inside the glyph ∩ subregion, drawn as stroked open paths with tapered ends.
/// Parameters: style_streamlines.json.
class StreamlinesStyle : public QObject, public stages::RenderStyle
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_RENDERSTYLE_IID FILE "style_streamlines.json")
    Q_INTERFACES(callipack::stages::RenderStyle)

public:
    /// Stroked paths only (no fill): one of the full width with every line's body, then one per
    /// taper level with the lines' ends. Every stroke keeps half its width from the glyph's and
    /// the subregion's boundary. Deterministic; values outside the schema throw StageError.
    QVector<stages::StyledPath> render(const stages::StyleInput &input,
                                       const QVariantMap &parameters) const override;
};

} // namespace callipack::style
