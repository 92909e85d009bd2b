// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit of the plugin that includes CGAL (it is slow to compile).
#include "convex_partition.h"

#include "warp_geometry.h"

#include <CGAL/Barycentric_coordinates_2/Mean_value_coordinates_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/exceptions.h>
#include <CGAL/partition_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <list>
#include <map>
#include <utility>
#include <vector>

namespace callipack::warp {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Traits = CGAL::Partition_traits_2<Kernel>;
using PiecePolygon = Traits::Polygon_2;

double cross(const QPointF &a, const QPointF &b, const QPointF &c)
{
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

double length(const QPointF &a, const QPointF &b)
{
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    return std::sqrt(dx * dx + dy * dy);
}

/// Whether b adds nothing between a and c: it repeats a or c, or lies on the line through them.
bool isRedundant(const QPointF &a, const QPointF &b, const QPointF &c, double tolerance)
{
    if (length(a, b) <= tolerance || length(b, c) <= tolerance)
        return true;
    const double ac = length(a, c);
    if (ac <= tolerance) // a spike out and back
        return true;
    return std::abs(cross(a, c, b)) / ac <= tolerance;
}

/// Indices of the vertices that remain once duplicate and collinear ones are dropped.
std::vector<int> essentialVertices(const QPolygonF &polygon, double tolerance)
{
    std::vector<int> kept(size_t(polygon.size()));
    for (int i = 0; i < int(polygon.size()); ++i)
        kept[size_t(i)] = i;
    bool changed = true;
    while (changed && kept.size() >= 3) {
        changed = false;
        std::vector<int> out;
        out.reserve(kept.size());
        for (const int v : kept) {
            while (out.size() >= 2
                   && isRedundant(polygon[out[out.size() - 2]], polygon[out.back()], polygon[v],
                                  tolerance)) {
                out.pop_back();
                changed = true;
            }
            out.push_back(v);
        }
        // The seam between the last and the first vertex.
        while (out.size() >= 3) {
            const size_t m = out.size();
            if (isRedundant(polygon[out[m - 2]], polygon[out[m - 1]], polygon[out[0]], tolerance)) {
                out.pop_back();
            } else if (isRedundant(polygon[out[m - 1]], polygon[out[0]], polygon[out[1]],
                                   tolerance)) {
                out.erase(out.begin());
            } else {
                break;
            }
            changed = true;
        }
        kept = std::move(out);
    }
    return kept;
}

double signedArea(const QPolygonF &polygon, const QVector<int> &indices)
{
    double twice = 0.0;
    const int m = int(indices.size());
    for (int i = 0; i < m; ++i) {
        const QPointF &a = polygon[indices[i]];
        const QPointF &b = polygon[indices[(i + 1) % m]];
        twice += a.x() * b.y() - a.y() * b.x();
    }
    return twice / 2.0;
}

/// Checks pieces given as indices into `cleaned`: at least 3 corners, convex, counter-clockwise,
/// indices increasing cyclically (rotated here to start at the smallest), each boundary edge
/// once, areas summing to the polygon's.
bool isValidPartition(const QPolygonF &cleaned, QVector<QVector<int>> &pieces, double tolerance)
{
    const int m = int(cleaned.size());
    const double area = signedArea(cleaned, [m] {
        QVector<int> all(m);
        for (int i = 0; i < m; ++i)
            all[i] = i;
        return all;
    }());
    std::vector<int> boundaryUses(size_t(m), 0);
    double sum = 0.0;
    for (QVector<int> &piece : pieces) {
        const int size = int(piece.size());
        if (size < 3)
            return false;
        std::rotate(piece.begin(), std::min_element(piece.begin(), piece.end()), piece.end());
        for (int i = 0; i + 1 < size; ++i)
            if (piece[i] >= piece[i + 1])
                return false;
        for (int i = 0; i < size; ++i) {
            const QPointF &a = cleaned[piece[i]];
            const QPointF &b = cleaned[piece[(i + 1) % size]];
            const QPointF &c = cleaned[piece[(i + 2) % size]];
            const double ab = length(a, b);
            if (ab > 0.0 && cross(a, b, c) / ab < -tolerance)
                return false;
            if (piece[(i + 1) % size] == (piece[i] + 1) % m)
                ++boundaryUses[size_t(piece[i])];
        }
        sum += signedArea(cleaned, piece);
    }
    if (std::any_of(boundaryUses.cbegin(), boundaryUses.cend(), [](int uses) { return uses != 1; }))
        return false;
    return std::abs(sum - area) <= 1e-9 * std::abs(area) + 1e-12;
}

/// Maps CGAL's piece polygons back to vertex indices (their corners are input points, copied).
QVector<QVector<int>> indexPieces(const std::list<PiecePolygon> &polygons,
                                  const std::map<std::pair<double, double>, int> &index)
{
    QVector<QVector<int>> pieces;
    for (const PiecePolygon &polygon : polygons) {
        QVector<int> piece;
        for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v) {
            const auto found = index.find({v->x(), v->y()});
            if (found == index.end())
                return {};
            piece.append(found->second);
        }
        pieces.append(piece);
    }
    return pieces;
}

/// Removes the diagonals whose two pieces together are still convex (Hertel & Mehlhorn's rule),
/// until none is left: Greene's pieces are not minimal (an L comes out in three).
void mergeInessentialDiagonals(const QPolygonF &polygon, QVector<QVector<int>> &pieces,
                               double tolerance)
{
    auto turnsLeft = [&](int a, int b, int c) {
        const QPointF &pa = polygon[a], &pb = polygon[b], &pc = polygon[c];
        const double ab = length(pa, pb);
        return ab > 0.0 && cross(pa, pb, pc) / ab >= -tolerance;
    };
    bool merged = true;
    while (merged) {
        merged = false;
        // Directed edge u → v of a piece, keyed by (u, v) → (piece, position of u).
        std::map<std::pair<int, int>, std::pair<int, int>> edges;
        for (int p = 0; p < int(pieces.size()); ++p)
            for (int i = 0; i < int(pieces[p].size()); ++i)
                edges[{pieces[p][i], pieces[p][(i + 1) % pieces[p].size()]}] = {p, i};
        for (const auto &[edge, where] : edges) {
            const auto other = edges.find({edge.second, edge.first});
            if (other == edges.end() || other->second.first <= where.first)
                continue; // a boundary edge, or the pair seen from its other side
            const QVector<int> &a = pieces[where.first];  // runs u → v
            const QVector<int> &b = pieces[other->second.first]; // runs v → u
            const int sa = int(a.size()), sb = int(b.size());
            const int ia = where.second, ib = other->second.second; // positions of u in a, v in b
            const int u = edge.first, v = edge.second;
            // In the union, u is entered from a and left along b; v is entered from b, left along a.
            const int beforeU = a[(ia + sa - 1) % sa], afterU = b[(ib + 2) % sb];
            const int beforeV = b[(ib + sb - 1) % sb], afterV = a[(ia + 2) % sa];
            if (!turnsLeft(beforeU, u, afterU) || !turnsLeft(beforeV, v, afterV))
                continue;
            QVector<int> joined;
            for (int k = 0; k < sa; ++k) // v … u along a
                joined.append(a[(ia + 1 + k) % sa]);
            for (int k = 2; k < sb; ++k) // after u, along b, up to before v
                joined.append(b[(ib + k) % sb]);
            const int first = where.first, second = other->second.first;
            pieces[first] = joined;
            pieces.remove(second);
            merged = true;
            break;
        }
    }
}

/// Triangles by ear clipping (the polygon is simple and counter-clockwise).
QVector<QVector<int>> earClipping(const QPolygonF &polygon)
{
    QVector<QVector<int>> triangles;
    QVector<int> left(polygon.size());
    for (int i = 0; i < int(polygon.size()); ++i)
        left[i] = i;
    int guard = 0;
    while (left.size() > 3 && guard < 4 * int(polygon.size()) * int(polygon.size())) {
        const int m = int(left.size());
        bool clipped = false;
        for (int i = 0; i < m && !clipped; ++i) {
            const int a = left[(i + m - 1) % m], b = left[i], c = left[(i + 1) % m];
            if (cross(polygon[a], polygon[b], polygon[c]) <= 0.0)
                continue;
            bool empty = true;
            for (const int v : left) {
                if (v == a || v == b || v == c)
                    continue;
                const QPointF &p = polygon[v];
                if (cross(polygon[a], polygon[b], p) >= 0.0 && cross(polygon[b], polygon[c], p) >= 0.0
                    && cross(polygon[c], polygon[a], p) >= 0.0) {
                    empty = false;
                    break;
                }
            }
            if (empty) {
                triangles.append({a, b, c});
                left.remove(i);
                clipped = true;
            }
        }
        if (!clipped)
            return {};
        ++guard;
    }
    if (left.size() == 3)
        triangles.append(left);
    return triangles;
}

} // namespace

const char *methodName(ConvexPartition::Method method)
{
    switch (method) {
    case ConvexPartition::Method::Greene: return "greene";
    case ConvexPartition::Method::HertelMehlhorn: return "hertel-mehlhorn";
    case ConvexPartition::Method::EarClipping: return "ear-clipping";
    case ConvexPartition::Method::Whole: return "whole";
    }
    return "?";
}

QPolygonF convexHull(const QVector<QPolygonF> &contours)
{
    std::vector<Point> points;
    for (const QPolygonF &contour : contours)
        for (const QPointF &p : contour)
            points.emplace_back(p.x(), p.y());
    std::vector<Point> hull;
    CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
    QPolygonF result;
    result.reserve(int(hull.size()));
    for (const Point &p : hull)
        result.append(QPointF(p.x(), p.y()));
    return result;
}

bool isSimple(const QPolygonF &polygon)
{
    if (polygon.size() < 3)
        return false;
    std::vector<Point> points;
    points.reserve(size_t(polygon.size()));
    for (const QPointF &p : polygon)
        points.emplace_back(p.x(), p.y());
    try {
        return CGAL::is_simple_2(points.begin(), points.end(), Kernel());
    } catch (const CGAL::Failure_exception &) {
        return false;
    }
}

ConvexPartition convexPartition(const QPolygonF &polygon, double tolerance,
                                ConvexPartition::Method first)
{
    using Method = ConvexPartition::Method;
    const int n = int(polygon.size());
    ConvexPartition result;
    QVector<int> all(n);
    for (int i = 0; i < n; ++i)
        all[i] = i;
    result.pieces = {all};
    result.method = ConvexPartition::Method::Whole;
    if (tolerance < 0.0)
        tolerance = 1e-9 * diagonal(polygon);

    const std::vector<int> kept = essentialVertices(polygon, tolerance);
    const int m = int(kept.size());
    if (m < 3)
        return result;
    QPolygonF cleaned;
    cleaned.reserve(m);
    std::map<std::pair<double, double>, int> index;
    std::vector<Point> points;
    points.reserve(size_t(m));
    for (int i = 0; i < m; ++i) {
        const QPointF &p = polygon[kept[size_t(i)]];
        cleaned.append(p);
        points.emplace_back(p.x(), p.y());
        index.emplace(std::make_pair(p.x(), p.y()), i);
    }
    if (int(index.size()) != m || !isSimple(cleaned))
        return result;
    if (CGAL::orientation_2(points.begin(), points.end(), Kernel()) != CGAL::COUNTERCLOCKWISE)
        return result;

    QVector<QVector<int>> pieces;
    // §3.3: "we partition R_i into convex pieces using the approximation algorithm of Greene".
    // CGAL throws Failure_exception on a failed check (when checks are compiled in); any failure
    // falls through to the next method.
    if (first == Method::Greene) {
        try {
            std::list<PiecePolygon> out;
            CGAL::greene_approx_convex_partition_2(points.begin(), points.end(),
                                                   std::back_inserter(out));
            pieces = indexPieces(out, index);
            mergeInessentialDiagonals(cleaned, pieces, tolerance);
            if (!pieces.isEmpty() && isValidPartition(cleaned, pieces, tolerance))
                result.method = Method::Greene;
        } catch (const std::exception &) {
        }
    }
    if (result.method == Method::Whole && first != Method::EarClipping) {
        try {
            std::list<PiecePolygon> out;
            CGAL::approx_convex_partition_2(points.begin(), points.end(), std::back_inserter(out));
            pieces = indexPieces(out, index);
            if (!pieces.isEmpty() && isValidPartition(cleaned, pieces, tolerance))
                result.method = Method::HertelMehlhorn;
        } catch (const std::exception &) {
        }
    }
    if (result.method == Method::Whole) {
        pieces = earClipping(cleaned);
        mergeInessentialDiagonals(cleaned, pieces, tolerance);
        if (!pieces.isEmpty() && isValidPartition(cleaned, pieces, tolerance))
            result.method = Method::EarClipping;
    }
    if (result.method == Method::Whole)
        return result;

    // Back to the polygon's own indices, with the dropped vertices put back into the boundary
    // edges they lie on (cleaned edge i → i+1 spans the original vertices kept[i] … kept[i+1]).
    result.pieces.clear();
    for (const QVector<int> &piece : pieces) {
        QVector<int> full;
        const int size = int(piece.size());
        for (int i = 0; i < size; ++i) {
            const int a = piece[i];
            const int b = piece[(i + 1) % size];
            full.append(kept[size_t(a)]);
            if (b == (a + 1) % m)
                for (int v = (kept[size_t(a)] + 1) % n; v != kept[size_t(b)]; v = (v + 1) % n)
                    full.append(v);
        }
        std::rotate(full.begin(), std::min_element(full.begin(), full.end()), full.end());
        result.pieces.append(full);
    }
    return result;
}

QVector<double> cgalMeanValueCoordinates(const QPolygonF &polygon, const QPointF &p)
{
    std::vector<Point> points;
    points.reserve(size_t(polygon.size()));
    for (const QPointF &v : polygon)
        points.emplace_back(v.x(), v.y());
    std::vector<double> coordinates;
    coordinates.reserve(points.size());
    CGAL::Barycentric_coordinates::mean_value_coordinates_2(points, Point(p.x(), p.y()),
                                                            std::back_inserter(coordinates));
    return QVector<double>(coordinates.cbegin(), coordinates.cend());
}

} // namespace callipack::warp
