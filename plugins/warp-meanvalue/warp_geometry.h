// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QPointF>
#include <QPolygonF>
#include <QVector>

namespace callipack::warp {

// Orientation convention of this plugin: every closed polygon it builds (hull, samples, pieces)
// has a positive shoelace area in the coordinates as given, i.e. counter-clockwise in y-up
// (CGAL's) terms, which is clockwise on a y-down screen.

/// The polygon's perimeter, closing edge included.
double perimeter(const QPolygonF &closed);

/// The vertex sampling starts from: the topmost one (smallest y; among those within `tolerance`
/// of it, the smallest x). On both C_i and R_i, so that shift 0 pairs their tops.
int topmostVertex(const QPolygonF &polygon, double tolerance = 0.0);

/// `count` points evenly spaced by arc length around a closed polygon (closing edge included),
/// the first on vertex `start`, in the polygon's vertex order. Precondition: count ≥ 1 and a
/// positive perimeter.
QPolygonF sampleByArcLength(const QPolygonF &closed, int count, int start = 0);

/// `count` points evenly spaced by arc length along all contours taken one after the other (each
/// closed), at arc lengths (i + ½)·L/count: each contour receives points in proportion to its
/// length. Precondition: a positive total length.
QPolygonF pointsAlongContours(const QVector<QPolygonF> &contours, int count);

/// The contours with points inserted evenly into every edge longer than maxEdge (> 0).
QVector<QPolygonF> densified(const QVector<QPolygonF> &contours, double maxEdge);

/// The polygon without consecutive points closer than `tolerance` (the closing pair included).
QPolygonF withoutDuplicates(const QPolygonF &polygon, double tolerance);

/// Whether every coordinate is finite.
bool isFinite(const QPolygonF &polygon);

/// The polygon's bounding-box diagonal (0 for an empty polygon).
double diagonal(const QPolygonF &polygon);

/// Hormann–Floater mean value coordinates of p with respect to the vertices of a closed polygon
/// (any simple polygon; positive inside a convex one), summing to 1; exact linear interpolation
/// on the boundary. Own implementation with the tan(α/2) formula; see
/// cgalMeanValueCoordinates() for CGAL's.
QVector<double> meanValueCoordinates(const QPolygonF &polygon, const QPointF &p);

/// The tangent of half the angle the edge a→b subtends at the origin, given a, b relative to the
/// query point and their lengths ra, rb: (ra·rb − a·b)/(a×b) or, where that cancels,
/// (a×b)/(ra·rb + a·b). Positive when the edge turns counter-clockwise around the point.
inline double tanHalfAngle(double ax, double ay, double bx, double by, double ra, double rb)
{
    const double dot = ax * bx + ay * by;
    const double cross = ax * by - ay * bx;
    return dot > 0.0 ? cross / (ra * rb + dot) : (ra * rb - dot) / cross;
}

} // namespace callipack::warp
