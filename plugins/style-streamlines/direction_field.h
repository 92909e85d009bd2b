// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QPainterPath>
#include <QPointF>
#include <QPolygonF>
#include <QVector>

#include <optional>

namespace callipack::style {

/// Radial basis function kernels for the direction field.
enum class RbfKernel { Gaussian, ThinPlate, Multiquadric };

/// The kernel a parameter value names ("gaussian", "thin-plate", "multiquadric"), or nullopt.
std::optional<RbfKernel> rbfKernelFromName(const QString &name);

/// An axial direction field (a direction and its opposite are the same): RBF interpolation of the
/// doubled tangent angle (cos 2θ, sin 2θ) sampled along guide curves, halved on evaluation (§4);
/// or a constant direction.
class DirectionField
{
public:
    /// The constant field along `angle` (radians, in the path's own axes).
    static DirectionField constant(double angle);
    /// The field interpolating the tangents of `guides`, sampled every `spacing` px (at most
    /// `maxSamples` samples; the spacing grows to fit), with `kernel` of shape parameter `scale`
    /// px (Gaussian width, multiquadric offset; unused by thin-plate) plus an affine term.
    /// Guides shorter than a sample give no samples; with no samples it is constant(fallback).
    static DirectionField fromGuides(const QVector<QPolygonF> &guides, RbfKernel kernel,
                                     double scale, double spacing, double fallbackAngle,
                                     int maxSamples = 160);

    /// The unit direction at p (sign arbitrary); the fallback where the field vanishes.
    QPointF direction(const QPointF &p) const;
    /// The direction's angle at p, in (-π/2, π/2].
    double angle(const QPointF &p) const;
    /// How many samples the RBF system was solved for (0 for a constant field).
    int sampleCount() const { return int(m_centres.size()); }

private:
    double kernel(double r) const;

    RbfKernel m_kernel = RbfKernel::ThinPlate;
    double m_scale = 1.0;
    QPointF m_origin;          // centre and size of the samples, to condition the affine term
    double m_extent = 1.0;
    QVector<QPointF> m_centres;
    QVector<QPointF> m_weights; // per centre: weights for (cos 2θ, sin 2θ)
    QPointF m_affine[3];        // constant, x and y coefficients (normalised coordinates)
    double m_fallbackAngle = 0.0;
};

/// The angle (radians, in the path's own axes, in (-π/2, π/2]) of the principal axis of the
/// region `glyph` fills with the odd-even rule, from its area's second moments; 0 for a disc.
double principalAxisAngle(const QPainterPath &glyph);

} // namespace callipack::style
