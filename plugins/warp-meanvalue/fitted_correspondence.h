// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QPolygonF>

namespace callipack::warp {

/// Area moments of a simple closed polygon: signed area, centroid and the central second
/// moments divided by the area (the covariance of a uniform distribution over the polygon).
struct AreaMoments {
    double area = 0.0;
    double cx = 0.0, cy = 0.0;
    double xx = 0.0, xy = 0.0, yy = 0.0;
};

/// The polygon's area moments (closing edge included). Precondition: non-zero area.
AreaMoments areaMoments(const QPolygonF &polygon);

/// The linear part M and translation of an affine map p ↦ M·(p − from) + to.
struct AffineFit {
    double m00 = 1.0, m01 = 0.0, m10 = 0.0, m11 = 1.0;
    double fromX = 0.0, fromY = 0.0, toX = 0.0, toY = 0.0;
    QPointF map(const QPointF &p) const;
    QPointF unmap(const QPointF &q) const; ///< the inverse (M is invertible by construction)
};

/// The affine map that turns the glyph by `theta` and then stretches it along the region's
/// principal axes until the second moments along those axes match the region's, centroid onto
/// centroid. The ratio of the two stretches is limited to [1/maxStretch, maxStretch] (their
/// product, the area scale, kept), so that a thin letter is not blown up into a blob by a round
/// region: what the stretch leaves the correspondence takes up near the boundary only.
AffineFit momentFit(const AreaMoments &glyph, const AreaMoments &region, double theta,
                    double maxStretch);

/// The points on a convex polygon C (positively oriented, `centre` strictly inside) that
/// correspond to the region samples (positively oriented, in order): each sample is carried back
/// into the glyph's frame by fit.unmap(), and its direction seen from `centre` picks the point
/// of C's boundary in that direction (a convex polygon is star-shaped from any interior point,
/// so the point is unique). Where the region's boundary turns back on itself as seen from the
/// centre (lobes, notches), the directions are made monotone by least squares (pool adjacent
/// violators) so that the points stay in C's cyclic order: those samples then share a point of C
/// and the region's notch receives none of the glyph instead of a fold.
///
/// Returns false, leaving `out` untouched, when the carried-back samples do not wind exactly
/// once around the centre (the region's preimage does not contain it).
bool radialCorrespondence(const QPolygonF &convex, const QPointF &centre, const QPolygonF &regionSamples,
                          const AffineFit &fit, QPolygonF *out);

} // namespace callipack::warp
