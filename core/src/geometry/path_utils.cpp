// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/path_utils.h>

#include <QtMath>

#include <algorithm>
#include <cmath>

namespace callipack::geometry {

namespace {

/// Deepest subdivision of one cubic: 2^16 pieces, far below any useful tolerance.
constexpr int kMaxDepth = 16;
/// Smallest tolerance honoured; below it the depth cap decides.
constexpr double kMinTolerance = 1e-12;

double distanceToSegment(const QPointF &p, const QPointF &a, const QPointF &b)
{
    const QPointF ab = b - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    double t = 0.0;
    if (len2 > 0.0)
        t = std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0);
    const QPointF d = p - (a + t * ab);
    return std::hypot(d.x(), d.y());
}

void appendPoint(QPolygonF &polygon, const QPointF &p)
{
    if (polygon.isEmpty() || polygon.constLast() != p)
        polygon.append(p);
}

// The curve lies in the convex hull of its control points and the distance to a segment is
// convex, so the largest control-point distance to the chord bounds the curve's deviation.
void flattenCubic(QPolygonF &out, const QPointF &p0, const QPointF &c1, const QPointF &c2,
                  const QPointF &p3, double tolerance, int depth)
{
    const double flatness =
        std::max(distanceToSegment(c1, p0, p3), distanceToSegment(c2, p0, p3));
    if (flatness <= tolerance || depth >= kMaxDepth) {
        appendPoint(out, p3);
        return;
    }
    // de Casteljau split at t = 1/2
    const QPointF p01 = (p0 + c1) * 0.5;
    const QPointF p12 = (c1 + c2) * 0.5;
    const QPointF p23 = (c2 + p3) * 0.5;
    const QPointF p012 = (p01 + p12) * 0.5;
    const QPointF p123 = (p12 + p23) * 0.5;
    const QPointF mid = (p012 + p123) * 0.5;
    flattenCubic(out, p0, p01, p012, mid, tolerance, depth + 1);
    flattenCubic(out, mid, p123, p23, p3, tolerance, depth + 1);
}

void finishPolygon(QVector<QPolygonF> &result, QPolygonF &polygon)
{
    if (polygon.size() > 1 && polygon.constFirst() == polygon.constLast())
        polygon.removeLast();
    if (polygon.size() >= 3)
        result.append(polygon);
    polygon.clear();
}

} // namespace

QVector<QPolygonF> flattenPath(const QPainterPath &path, double tolerance)
{
    const double tol = std::max(tolerance, kMinTolerance);
    QVector<QPolygonF> result;
    QPolygonF current;
    const int count = path.elementCount();
    for (int i = 0; i < count; ++i) {
        const QPainterPath::Element e = path.elementAt(i);
        switch (e.type) {
        case QPainterPath::MoveToElement:
            finishPolygon(result, current);
            current.append(QPointF(e));
            break;
        case QPainterPath::LineToElement:
            appendPoint(current, QPointF(e));
            break;
        case QPainterPath::CurveToElement: {
            if (i + 2 >= count)
                return result; // malformed path; cannot happen with QPainterPath's API
            const QPointF p0 = current.isEmpty() ? QPointF(e) : current.constLast();
            if (current.isEmpty())
                current.append(p0);
            const QPointF c1(e);
            const QPointF c2(path.elementAt(i + 1));
            const QPointF p3(path.elementAt(i + 2));
            flattenCubic(current, p0, c1, c2, p3, tol, 0);
            i += 2;
            break;
        }
        case QPainterPath::CurveToDataElement:
            break; // consumed with its CurveToElement
        }
    }
    finishPolygon(result, current);
    return result;
}

double signedArea(const QPolygonF &polygon)
{
    const int n = int(polygon.size());
    if (n < 3)
        return 0.0;
    double twice = 0.0;
    for (int i = 0; i < n; ++i) {
        const QPointF &a = polygon[i];
        const QPointF &b = polygon[(i + 1) % n];
        twice += a.x() * b.y() - b.x() * a.y();
    }
    return 0.5 * twice;
}

QVector<int> nestingDepths(const QVector<QPolygonF> &contours)
{
    QVector<int> depths(contours.size(), 0);
    for (int i = 0; i < contours.size(); ++i) {
        if (contours[i].isEmpty())
            continue;
        // An on-curve vertex of a glyph contour never lies on another contour of the glyph.
        const QPointF probe = contours[i].constFirst();
        for (int j = 0; j < contours.size(); ++j) {
            if (j != i && contours[j].containsPoint(probe, Qt::OddEvenFill))
                ++depths[i];
        }
    }
    return depths;
}

int holeCount(const QVector<QPolygonF> &contours)
{
    const QVector<int> depths = nestingDepths(contours);
    return int(std::count_if(depths.cbegin(), depths.cend(), [](int d) { return d % 2 == 1; }));
}

double filledArea(const QPainterPath &path, double tolerance)
{
    const QVector<QPolygonF> contours = flattenPath(path, tolerance);
    const QVector<int> depth = nestingDepths(contours);
    double area = 0.0;
    for (int k = 0; k < contours.size(); ++k)
        area += (depth[k] % 2 ? -1.0 : 1.0) * std::abs(signedArea(contours[k]));
    return area;
}

QTransform seedTransform(const model::Seed &seed, const QPointF &centre)
{
    constexpr double kPixelsPerEm = 100.0;
    const double s = seed.scale * kPixelsPerEm;
    QTransform t;
    // QTransform composes like QPainter: the last call acts on the point first.
    t.translate(seed.position.x(), seed.position.y());
    t.rotate(seed.angle); // clockwise on screen in y-down axes
    t.scale(s, s);
    t.translate(-centre.x(), -centre.y());
    return t;
}

QPainterPath unsharedCopy(const QPainterPath &path)
{
    QPainterPath copy;
    copy.addPath(path); // into an empty path: new data
    copy.setFillRule(path.fillRule());
    return copy;
}

bool isFinitePath(const QPainterPath &path, double limit)
{
    for (int i = 0; i < path.elementCount(); ++i) {
        const QPainterPath::Element e = path.elementAt(i);
        if (!std::isfinite(e.x) || !std::isfinite(e.y) || std::abs(e.x) > limit || std::abs(e.y) > limit)
            return false;
    }
    return true;
}

bool isFinitePolygon(const QPolygonF &polygon, double limit)
{
    for (const QPointF &p : polygon)
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || std::abs(p.x()) > limit || std::abs(p.y()) > limit)
            return false;
    return true;
}

} // namespace callipack::geometry
