// SPDX-License-Identifier: GPL-3.0-or-later
#include "warp_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace callipack::warp {

namespace {

double distance(const QPointF &a, const QPointF &b)
{
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    return std::sqrt(dx * dx + dy * dy);
}

QPointF lerp(const QPointF &a, const QPointF &b, double t)
{
    return a + (b - a) * t;
}

} // namespace

double perimeter(const QPolygonF &closed)
{
    double length = 0.0;
    const int count = int(closed.size());
    for (int i = 0; i < count; ++i)
        length += distance(closed[i], closed[(i + 1) % count]);
    return length;
}

int topmostVertex(const QPolygonF &polygon, double tolerance)
{
    if (polygon.isEmpty())
        return -1;
    double top = polygon.first().y();
    for (const QPointF &p : polygon)
        top = std::min(top, p.y());
    int best = -1;
    for (int i = 0; i < int(polygon.size()); ++i)
        if (polygon[i].y() <= top + tolerance && (best < 0 || polygon[i].x() < polygon[best].x()))
            best = i;
    return best;
}

QPolygonF sampleByArcLength(const QPolygonF &closed, int count, int start)
{
    QPolygonF samples;
    const int size = int(closed.size());
    if (count <= 0 || size == 0)
        return samples;
    samples.reserve(count);
    const double length = perimeter(closed);
    const double step = length / count;
    // Walk the edges from `start`; sample j sits at arc length j·step.
    int edge = 0;          // edges walked so far
    double edgeStart = 0.0; // arc length at the start of the current edge
    for (int j = 0; j < count; ++j) {
        const double s = j * step;
        while (edge < size) {
            const QPointF &a = closed[(start + edge) % size];
            const QPointF &b = closed[(start + edge + 1) % size];
            const double edgeLength = distance(a, b);
            if (s < edgeStart + edgeLength || edge == size - 1) {
                const double t = edgeLength > 0.0 ? std::clamp((s - edgeStart) / edgeLength, 0.0, 1.0)
                                                  : 0.0;
                samples.append(lerp(a, b, t));
                break;
            }
            edgeStart += edgeLength;
            ++edge;
        }
    }
    return samples;
}

QPolygonF pointsAlongContours(const QVector<QPolygonF> &contours, int count)
{
    QPolygonF points;
    double total = 0.0;
    for (const QPolygonF &contour : contours)
        total += perimeter(contour);
    if (count <= 0 || !(total > 0.0))
        return points;
    points.reserve(count);
    const double step = total / count;
    int i = 0;
    double before = 0.0; // arc length of the contours already walked
    for (const QPolygonF &contour : contours) {
        const int size = int(contour.size());
        double edgeStart = before;
        for (int e = 0; e < size && i < count; ++e) {
            const QPointF &a = contour[e];
            const QPointF &b = contour[(e + 1) % size];
            const double edgeLength = distance(a, b);
            while (i < count && (i + 0.5) * step < edgeStart + edgeLength) {
                points.append(lerp(a, b, ((i + 0.5) * step - edgeStart) / edgeLength));
                ++i;
            }
            edgeStart += edgeLength;
        }
        before += perimeter(contour);
    }
    // Rounding may leave the last point unplaced: it belongs at the very end.
    while (i < count && !contours.isEmpty()) {
        for (auto it = contours.crbegin(); it != contours.crend(); ++it)
            if (!it->isEmpty()) {
                points.append(it->first());
                break;
            }
        ++i;
    }
    return points;
}

QVector<QPolygonF> densified(const QVector<QPolygonF> &contours, double maxEdge)
{
    QVector<QPolygonF> result;
    result.reserve(contours.size());
    for (const QPolygonF &contour : contours) {
        QPolygonF dense;
        const int size = int(contour.size());
        dense.reserve(size);
        for (int e = 0; e < size; ++e) {
            const QPointF &a = contour[e];
            const QPointF &b = contour[(e + 1) % size];
            dense.append(a);
            const double pieces = std::ceil(distance(a, b) / maxEdge);
            if (pieces > 1.0 && pieces < 1e6)
                for (int k = 1; k < int(pieces); ++k)
                    dense.append(lerp(a, b, k / pieces));
        }
        result.append(dense);
    }
    return result;
}

QPolygonF withoutDuplicates(const QPolygonF &polygon, double tolerance)
{
    QPolygonF result;
    result.reserve(polygon.size());
    for (const QPointF &p : polygon)
        if (result.isEmpty() || distance(result.last(), p) > tolerance)
            result.append(p);
    while (result.size() > 1 && distance(result.last(), result.first()) <= tolerance)
        result.removeLast();
    return result;
}

bool isFinite(const QPolygonF &polygon)
{
    return std::all_of(polygon.cbegin(), polygon.cend(), [](const QPointF &p) {
        return std::isfinite(p.x()) && std::isfinite(p.y());
    });
}

double diagonal(const QPolygonF &polygon)
{
    if (polygon.isEmpty())
        return 0.0;
    const QRectF box = polygon.boundingRect();
    return std::hypot(box.width(), box.height());
}

QVector<double> meanValueCoordinates(const QPolygonF &polygon, const QPointF &p)
{
    // Hormann & Floater, "Mean value coordinates for arbitrary planar polygons" (2006), eq. 6:
    // w_i = (tan(α_{i−1}/2) + tan(α_i/2)) / r_i, with signed angles α_i at p.
    const int count = int(polygon.size());
    QVector<double> coordinates(count, 0.0);
    if (count == 0)
        return coordinates;
    QVector<double> sx(count), sy(count), r(count);
    for (int i = 0; i < count; ++i) {
        sx[i] = polygon[i].x() - p.x();
        sy[i] = polygon[i].y() - p.y();
        r[i] = std::hypot(sx[i], sy[i]);
        if (r[i] == 0.0) { // on a vertex
            coordinates[i] = 1.0;
            return coordinates;
        }
    }
    QVector<double> t(count);
    for (int i = 0; i < count; ++i) {
        const int j = (i + 1) % count;
        const double cross = sx[i] * sy[j] - sy[i] * sx[j];
        const double dot = sx[i] * sx[j] + sy[i] * sy[j];
        if (cross == 0.0 && dot < 0.0) { // on edge i: linear interpolation
            const double total = r[i] + r[j];
            coordinates[i] = r[j] / total;
            coordinates[j] = r[i] / total;
            return coordinates;
        }
        t[i] = tanHalfAngle(sx[i], sy[i], sx[j], sy[j], r[i], r[j]);
    }
    double sum = 0.0;
    for (int i = 0; i < count; ++i) {
        coordinates[i] = (t[(i + count - 1) % count] + t[i]) / r[i];
        sum += coordinates[i];
    }
    for (double &c : coordinates)
        c /= sum;
    return coordinates;
}

} // namespace callipack::warp
