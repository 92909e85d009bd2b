// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/render_style.h>

#include <QObject>

namespace callipack::style {

/// §4's rough outlines: every contour of the glyph (holes included) is flattened, resampled along
/// its arc length and displaced along its normal by periodic value noise; the result is filled
/// odd-even and intersected with the subregion so that no ink leaves it.
/// Parameters (style_rough.json): "color", "amplitude" (px), "wavelength" (px), "octaves", "seed".
class RoughStyle : public QObject, public stages::RenderStyle
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_RENDERSTYLE_IID FILE "style_rough.json")
    Q_INTERFACES(callipack::stages::RenderStyle)

public:
    /// One filled path: the perturbed glyph (odd-even) clipped to the subregion when it is not
    /// empty. Deterministic for the parameters' seed and the input's seed; values outside the
    /// schema throw StageError.
    QVector<stages::StyledPath> render(const stages::StyleInput &input,
                                       const QVariantMap &parameters) const override;
};

/// The glyph's contours perturbed along their normals (no clipping, no filling): `amplitude` px
/// at most, noise lattice every `wavelength` px of arc length, `octaves` layers, seeded by `seed`.
QPainterPath roughOutline(const QPainterPath &glyph, double amplitude, double wavelength,
                          int octaves, quint32 seed);

} // namespace callipack::style
