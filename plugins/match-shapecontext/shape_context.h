// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shape contexts (Belongie, Malik & Puzicha, "Shape Matching and Object Recognition Using Shape
// Contexts", PAMI 24(4), 2002), as Xu & Kaplan 2007 §3.4 use them: one log-polar histogram per
// sample point, compared point by point through the known correspondence.

#include <QPolygonF>
#include <QString>

#include <vector>

namespace callipack::match {

/// Fewest points plan() accepts: below it a shape context has almost nothing to count.
inline constexpr int kMinimumPoints = 10;
/// The total of a warp that cannot be scored (a non-finite or collapsed warp, no region area):
/// finite, so it can be saved and compared, and above the total of every real warp (each term
/// lies in [0, 1] and each weight in [0, 10]).
inline constexpr double kDegenerateCost = 1.0e6;

/// The log-polar bins of a shape context. Distances are in units of the shape's mean pairwise
/// distance, so histograms do not change with the shape's scale. The radial edges are
/// `radial` values spaced evenly in log r from innerRadius to outerRadius (1/8, 1/4, 1/2, 1, 2 by
/// default); as in Belongie et al.'s code, points nearer than innerRadius fall in the innermost
/// bin and points at or beyond outerRadius in none. Angles are measured in the shape's own frame
/// (x right, y down): the histograms are not rotation-invariant. With w = 2π/angular, angular
/// bin k spans [(k − ¾)w, (k + ¼)w), so +x lies in bin 0 and, for a multiple of 4 bins (the
/// default 12), no edge falls on a multiple of 45°: the horizontal, vertical and diagonal
/// strokes fonts are made of stay clear of the edges, where rounding (in a moved or scaled copy)
/// would flip them to the next bin.
struct ShapeContextBins {
    int radial = 5;
    int angular = 12;
    double innerRadius = 0.125;
    double outerRadius = 2.0;

    /// Bins of one histogram: radial × angular.
    int count() const { return radial * angular; }
    /// Why these bins cannot be used (e.g. "innerRadius 2 is not below outerRadius 2"; at most
    /// 12 radial and 360 angular bins), or an empty string when they can.
    QString problem() const;
};

/// Reusable buffers of ShapeContexts::compute(); one per thread.
struct ShapeContextScratch {
    std::vector<float> x;
    std::vector<float> y;
    std::vector<float> counts;
    std::vector<int> forward;
    std::vector<int> backward;
};

/// Computes the shape contexts of point sets with one choice of bins.
class ShapeContexts
{
public:
    /// Precondition: bins.problem() is empty.
    explicit ShapeContexts(const ShapeContextBins &bins);

    /// The bins this computes with.
    const ShapeContextBins &bins() const { return m_bins; }
    /// The radial bin of a distance in units of the mean pairwise distance: 0 … radial − 1, or
    /// radial when it is at or beyond the outer radius (counted nowhere).
    int radialBin(double normalisedDistance) const;
    /// The angular bin of the direction (dx, dy), 0 … angular − 1, angles measured from +x
    /// towards +y (see ShapeContextBins). The angle is a polynomial approximation of atan2 in
    /// float, within 1e-5 rad, so the bin edges are as exact as that.
    int angularBin(double dx, double dy) const;
    /// The histograms of the m points (x[i], y[i]) into out, row i (bins().count() floats) for
    /// point i over the other m − 1 points, each row normalised to sum 1; a row stays all zero
    /// when no other point lies within the outer radius. False, with out unspecified, when a
    /// coordinate is not finite or the points all coincide. Works in float on the points
    /// centred and scaled in double, so moved and scaled copies give the same histograms.
    /// Allocates only to grow scratch.
    bool compute(const double *x, const double *y, int m, float *out,
                 ShapeContextScratch &scratch) const;
    /// The same for a polygon's vertices: m × bins().count() values, or empty when compute()
    /// fails.
    std::vector<float> compute(const QPolygonF &points) const;

private:
    ShapeContextBins m_bins;
    std::vector<double> m_edges; ///< radial bin edges, ascending; the last is the outer radius
    float m_binsPerRadian = 0.0f;
};

/// χ² distance ½ Σ_k (a_k − b_k)² / (a_k + b_k) over the bins with a_k + b_k > 0, between two
/// histograms of n bins each summing to 1 (or all zero): 0 for equal ones, 1 for disjoint ones.
double chiSquared(const float *a, const float *b, int n);
/// Mean over m points of the χ² distance of their histograms (n bins each, row after row):
/// Δg of §3.4.
double meanChiSquared(const float *a, const float *b, int m, int n);

} // namespace callipack::match
