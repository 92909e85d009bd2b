// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QPointF>
#include <QPolygonF>
#include <QVector>

namespace callipack::warp {

/// The convex pieces of a polygon, each a list of indices into the polygon's vertices.
struct ConvexPartition {
    /// How the pieces were found.
    enum class Method {
        Greene,         ///< CGAL::greene_approx_convex_partition_2 (the paper's choice, §3.3)
        HertelMehlhorn, ///< CGAL::approx_convex_partition_2, when Greene's failed
        EarClipping,    ///< triangles, merged by Hertel–Mehlhorn's rule, when both failed
        Whole,          ///< one piece, the polygon itself: it is not simple
    };
    /// Vertex indices of each piece, counter-clockwise (positive area), increasing cyclically.
    QVector<QVector<int>> pieces;
    Method method = Method::Whole;
};

/// The method's name for messages and tests: "greene", "hertel-mehlhorn", "ear-clipping", "whole".
const char *methodName(ConvexPartition::Method method);

/// The convex hull of all points of the contours with CGAL::convex_hull_2: positive shoelace
/// area (counter-clockwise in y-up terms), no collinear vertices; fewer than 3 points when the
/// points are collinear.
QPolygonF convexHull(const QVector<QPolygonF> &contours);

/// Whether a closed polygon is simple (CGAL::is_simple_2): no two edges meet except consecutive
/// ones at their shared vertex. Duplicate consecutive vertices make it non-simple.
bool isSimple(const QPolygonF &polygon);

/// Partitions a closed polygon with positive area into convex pieces whose corners are its own
/// vertices (§3.3: Greene's algorithm, as the paper, then every diagonal whose two pieces are
/// convex together is removed, Hertel–Mehlhorn's rule). Greene asserts on duplicate and collinear
/// consecutive vertices, so those are removed first (within `tolerance`, default 1e-9 of the
/// polygon's diagonal) and put back into the boundary edges of the pieces afterwards: every
/// vertex index appears in a piece, and every boundary edge (i, i+1) in exactly one. The result
/// is checked (convex pieces, areas summing to the polygon's); when Greene's fails, Hertel–
/// Mehlhorn's, then ear clipping are tried. A polygon that is not simple gives Method::Whole.
/// `first` starts the chain later (tests of the fallbacks).
ConvexPartition convexPartition(const QPolygonF &polygon, double tolerance = -1.0,
                                ConvexPartition::Method first = ConvexPartition::Method::Greene);

/// Mean value coordinates by CGAL::Barycentric_coordinates::mean_value_coordinates_2: the
/// reference the own meanValueCoordinates() is tested against.
QVector<double> cgalMeanValueCoordinates(const QPolygonF &polygon, const QPointF &p);

} // namespace callipack::warp
