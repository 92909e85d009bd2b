// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/model/types.h>

#include <QPainterPath>
#include <QPolygonF>
#include <QTransform>
#include <QVector>

namespace callipack::geometry {

/// Flattens a path into closed polylines, one per subpath, each within `tolerance` of the
/// curves (adaptive subdivision of the cubics). The closing point is not repeated.
CALLIPACK_CORE_EXPORT QVector<QPolygonF> flattenPath(const QPainterPath &path, double tolerance);
/// Signed area of a closed polygon (shoelace), positive when counter-clockwise in y-up axes.
CALLIPACK_CORE_EXPORT double signedArea(const QPolygonF &polygon);
/// For each contour, how many other contours contain it (by a point test).
CALLIPACK_CORE_EXPORT QVector<int> nestingDepths(const QVector<QPolygonF> &contours);
/// Number of contours nested in an odd number of others: the holes of a glyph.
CALLIPACK_CORE_EXPORT int holeCount(const QVector<QPolygonF> &contours);
/// Area of a path filled odd-even (contours nested in an odd number of others are holes),
/// flattened within `tolerance`.
CALLIPACK_CORE_EXPORT double filledArea(const QPainterPath &path, double tolerance = 0.25);
/// The transform placing an em-unit glyph at a seed: scale 1 = 100 px per em, rotation by the
/// seed's angle (degrees, clockwise on screen), the glyph's centre `centre` (em units) on the
/// seed position.
CALLIPACK_CORE_EXPORT QTransform seedTransform(const model::Seed &seed, const QPointF &centre);

/// True when every element of a path has finite coordinates of at most `limit` in size (what a
/// stage plugin's answer must be before it enters the model: a NaN or 1e300 would poison files,
/// drawings and every later stage).
CALLIPACK_CORE_EXPORT bool isFinitePath(const QPainterPath &path, double limit = 1e7);
/// The same for a polygon.
CALLIPACK_CORE_EXPORT bool isFinitePolygon(const QPolygonF &polygon, double limit = 1e7);

/// A copy of `path` with data of its own, fill rule included. A QPainterPath caches its bounds
/// in its implicitly shared data, so two threads must not read one path's copies at once.
CALLIPACK_CORE_EXPORT QPainterPath unsharedCopy(const QPainterPath &path);

} // namespace callipack::geometry
