// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Smooth curves from dense polylines (issue 18, "clean vectors"): a warped glyph comes out of the
// mean value map as hundreds of short segments; designers edit and export it as a few cubic
// Béziers with its corners kept. Philip J. Schneider's algorithm ("An Algorithm for Automatically
// Fitting Digitized Curves", Graphics Gems, 1990): least-squares cubics with Newton
// re-parameterisation, split at the worst point, between corners found by the turn of the
// polyline over a short chord. Written here: no Debian library fits Béziers to polylines
// (potrace traces bitmaps only; OpenCV simplifies to polylines).
#include <callipack/core_export.h>

#include <QPainterPath>
#include <QPolygonF>
#include <QVector>

namespace callipack::geometry {

struct CurveFitSettings {
    double tolerance = 0.45;   ///< px: largest distance of a polyline point from its curve
    double cornerAngle = 50.0; ///< degrees: a turn sharper than this over `cornerChord` is a corner
    double cornerChord = 2.0;  ///< px on either side over which a turn is measured
};

/// One closed contour (the last point need not repeat the first) as a closed path of cubic
/// Béziers and straight segments, every polyline point within settings.tolerance of it; corners
/// stay corners, and every curve has nodes at its horizontal and vertical extrema (as type
/// designers draw them). A contour of fewer than 3 points comes back as a polygon.
CALLIPACK_CORE_EXPORT QPainterPath fitClosedContour(const QPolygonF &contour,
                                                    const CurveFitSettings &settings = CurveFitSettings());

/// Every closed subpath of `path` fitted (fitClosedContour); the fill rule kept. Paths that
/// already hold curves are flattened first.
CALLIPACK_CORE_EXPORT QPainterPath fitCurves(const QPainterPath &path,
                                             const CurveFitSettings &settings = CurveFitSettings());

/// The largest distance from a point of `a` (sampled every `step` px along its outline) to the
/// outline of `b`: with a and b swapped, the Hausdorff distance of two outlines.
CALLIPACK_CORE_EXPORT double outlineDeviation(const QPainterPath &a, const QPainterPath &b, double step = 0.25);

} // namespace callipack::geometry
