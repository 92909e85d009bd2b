// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers for rendering styles (style_helpers.h). Written here rather than taken from a library:
// Qt gives the boolean operations on paths (clipFill, insetArea) and those are used; what Qt has
// no call for — clipping an *open* polyline to a filled path, spans of a line inside a path,
// Poisson-disc points in a path — is a few dozen lines each on the flattened contours.
#include <callipack/stages/style_helpers.h>

#include <callipack/geometry/path_utils.h>
#include <callipack/stages/stage_error.h>

#include <QCoreApplication>
#include <QPainterPathStroker>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace callipack::stages {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFlatten = 0.1; // px: how closely the helpers follow curves

// The helpers' messages: one context for lupdate and at run time.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(callipack::stages::StyleHelpers)
};

void checkSpacing(double spacing, const char *what)
{
    if (!std::isfinite(spacing) || spacing <= 0.0)
        throw StageError(Text::tr("%1: the spacing must be a positive number of pixels, not %2")
                             .arg(QString::fromLatin1(what)).arg(spacing));
}

quint64 mix64(quint64 z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

double cross(QPointF a, QPointF b) { return a.x() * b.y() - a.y() * b.x(); }

/// The flattened contours' edges bucketed by rows, so a point test or a segment's crossings look
/// at the edges near its rows only: the odd-even inside test and the cuts of an open polyline.
class EdgeIndex
{
public:
    explicit EdgeIndex(const QVector<QPolygonF> &contours)
    {
        for (const QPolygonF &c : contours)
            for (int i = 0; i < c.size(); ++i)
                m_edges.push_back({c[i], c[(i + 1) % c.size()]});
        if (m_edges.empty())
            return;
        m_top = m_edges.front().a.y();
        double bottom = m_top;
        for (const Edge &e : m_edges) {
            m_top = std::min({m_top, e.a.y(), e.b.y()});
            bottom = std::max({bottom, e.a.y(), e.b.y()});
        }
        const int buckets = std::clamp(int(std::sqrt(double(m_edges.size()))) * 2, 1, 4096);
        m_height = std::max(1e-9, (bottom - m_top) / buckets);
        m_buckets.resize(size_t(buckets));
        for (int i = 0; i < int(m_edges.size()); ++i) {
            const Edge &e = m_edges[size_t(i)];
            for (int k = bucketOf(std::min(e.a.y(), e.b.y())); k <= bucketOf(std::max(e.a.y(), e.b.y())); ++k)
                m_buckets[size_t(k)].push_back(i);
        }
    }

    /// Odd-even: whether p is inside the contours.
    bool contains(QPointF p) const
    {
        if (m_buckets.empty() || p.y() < m_top || p.y() > m_top + m_height * double(m_buckets.size()))
            return false;
        bool inside = false;
        for (const int i : m_buckets[size_t(bucketOf(p.y()))]) {
            const Edge &e = m_edges[size_t(i)];
            if ((e.a.y() > p.y()) == (e.b.y() > p.y()))
                continue; // also every horizontal edge
            const double x = e.a.x() + (p.y() - e.a.y()) * (e.b.x() - e.a.x()) / (e.b.y() - e.a.y());
            if (x > p.x())
                inside = !inside;
        }
        return inside;
    }

    /// The parameters t in (0, 1) where the segment p + t·r crosses an edge, unsorted (an edge in
    /// several of the segment's buckets may give its crossing twice).
    void crossings(QPointF p, QPointF r, std::vector<double> &out) const
    {
        if (m_buckets.empty())
            return;
        const QRectF box = QRectF(p, p + r).normalized();
        if (box.bottom() < m_top || box.top() > m_top + m_height * double(m_buckets.size()))
            return;
        for (int k = bucketOf(box.top()); k <= bucketOf(box.bottom()); ++k)
            for (const int i : m_buckets[size_t(k)]) {
                const Edge &edge = m_edges[size_t(i)];
                const QPointF q = edge.a, e = edge.b - edge.a;
                if (std::max(q.x(), edge.b.x()) < box.left() || std::min(q.x(), edge.b.x()) > box.right()
                    || std::max(q.y(), edge.b.y()) < box.top() || std::min(q.y(), edge.b.y()) > box.bottom())
                    continue;
                const double denominator = cross(r, e);
                if (std::abs(denominator) < 1e-12)
                    continue; // parallel: no single crossing
                const double t = cross(q - p, e) / denominator, u = cross(q - p, r) / denominator;
                if (t > 0.0 && t < 1.0 && u >= 0.0 && u < 1.0)
                    out.push_back(t);
            }
    }

private:
    struct Edge { QPointF a, b; };
    int bucketOf(double y) const
    {
        return std::clamp(int(std::floor((y - m_top) / m_height)), 0, int(m_buckets.size()) - 1);
    }
    std::vector<Edge> m_edges;
    std::vector<std::vector<int>> m_buckets;
    double m_top = 0.0, m_height = 1.0;
};

QVector<QPolygonF> contoursOf(const QPainterPath &area)
{
    QVector<QPolygonF> contours = geometry::flattenPath(area, kFlatten);
    contours.erase(std::remove_if(contours.begin(), contours.end(), [](const QPolygonF &c) { return c.size() < 3; }),
                   contours.end());
    return contours;
}

} // namespace

// ------------------------------------------------------------------------------- StyleRandom

StyleRandom::StyleRandom(quint32 glyphSeed, quint32 styleSeed, quint32 stream)
    : m_state(mix64((quint64(styleSeed) << 32 | glyphSeed) + 0x9e3779b97f4a7c15ULL)
              ^ (quint64(stream) * 0xd1b54a32d192ed03ULL))
{
}

StyleRandom StyleRandom::fromState(quint64 state)
{
    StyleRandom r;
    r.m_state = state;
    return r;
}

quint64 StyleRandom::next()
{
    m_state += 0x9e3779b97f4a7c15ULL;
    return mix64(m_state);
}

double StyleRandom::uniform() { return double(next() >> 11) * 0x1.0p-53; }

double StyleRandom::uniform(double low, double high) { return low + (high - low) * uniform(); }

int StyleRandom::below(int n)
{
    if (n <= 1)
        return 0;
    return std::min(n - 1, int(uniform() * n));
}

double StyleRandom::normal()
{
    const double u1 = 1.0 - uniform(); // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

// ------------------------------------------------------------------------------- areas

QPainterPath clipFill(const QPainterPath &fill, const QPainterPath &area)
{
    QPainterPath a = fill, b = area;
    a.setFillRule(Qt::OddEvenFill);
    b.setFillRule(Qt::OddEvenFill);
    QPainterPath out = a.intersected(b);
    out.setFillRule(Qt::OddEvenFill); // the clipper's contours do not overlap: holes stay holes
    return out;
}

QPainterPath inkArea(const StyleInput &input)
{
    QPainterPath glyph = input.glyph;
    glyph.setFillRule(Qt::OddEvenFill);
    if (input.subregion.isEmpty() || glyph.isEmpty())
        return glyph;
    return clipFill(glyph, input.subregion);
}

QPainterPath insetArea(const QPainterPath &area, double distance)
{
    QPainterPath a = area;
    a.setFillRule(Qt::OddEvenFill);
    if (!(distance > 0.0) || a.isEmpty())
        return a;
    // Simplified first: the result of an intersection (inkArea) can hold zero-width slivers
    // along a cut, and Qt's clipper then leaves the cut edge where it was (seen: a glyph cut by
    // its subregion kept its full width at the cut).
    a = a.simplified();
    a.setFillRule(Qt::OddEvenFill);
    QPainterPathStroker stroker;
    stroker.setWidth(2.0 * distance);
    stroker.setJoinStyle(Qt::RoundJoin);
    stroker.setCapStyle(Qt::RoundCap);
    QPainterPath out = a.subtracted(stroker.createStroke(a).simplified());
    out.setFillRule(Qt::OddEvenFill);
    return out;
}

// ------------------------------------------------------------------------------- lines

QVector<QPair<double, double>> insideSpans(const QVector<QPolygonF> &contours, QPointF origin, QPointF direction)
{
    QVector<double> hits;
    const QPointF n(-direction.y(), direction.x());
    for (const QPolygonF &contour : contours)
        for (int i = 0; i < contour.size(); ++i) {
            const QPointF a = contour[i], b = contour[(i + 1) % contour.size()];
            const double sa = QPointF::dotProduct(a - origin, n), sb = QPointF::dotProduct(b - origin, n);
            if ((sa < 0) == (sb < 0))
                continue; // the edge does not cross the line (half-open: a vertex counts once)
            const QPointF x = a + (b - a) * (sa / (sa - sb));
            hits << QPointF::dotProduct(x - origin, direction);
        }
    std::sort(hits.begin(), hits.end());
    QVector<QPair<double, double>> spans;
    for (int i = 0; i + 1 < hits.size(); i += 2)
        if (hits[i + 1] > hits[i])
            spans.append({hits[i], hits[i + 1]});
    return spans;
}

QVector<QPolygonF> clipPolylines(const QVector<QPolygonF> &lines, const QPainterPath &area)
{
    QVector<QPolygonF> pieces;
    const QVector<QPolygonF> contours = contoursOf(area);
    if (contours.isEmpty())
        return pieces;
    const EdgeIndex edges(contours);
    std::vector<double> cuts;
    for (const QPolygonF &line : lines) {
        QPolygonF current;
        auto finish = [&] {
            if (current.size() >= 2)
                pieces << current;
            current.clear();
        };
        for (int s = 0; s + 1 < line.size(); ++s) {
            const QPointF p = line[s], r = line[s + 1] - line[s];
            if (r.isNull())
                continue;
            cuts.assign({0.0, 1.0});
            edges.crossings(p, r, cuts);
            std::sort(cuts.begin(), cuts.end());
            for (size_t k = 0; k + 1 < cuts.size(); ++k) {
                const double t0 = cuts[k], t1 = cuts[k + 1];
                if (t1 - t0 < 1e-12)
                    continue;
                if (edges.contains(p + r * (0.5 * (t0 + t1)))) {
                    if (current.isEmpty())
                        current << p + r * t0;
                    current << p + r * t1;
                } else {
                    finish();
                }
            }
        }
        finish();
    }
    return pieces;
}

QVector<QPolygonF> clipPolyline(const QPolygonF &line, const QPainterPath &area)
{
    return clipPolylines({line}, area);
}

QVector<QLineF> hatchLines(const QPainterPath &area, double spacing, double angleDegrees, double phase)
{
    checkSpacing(spacing, "hatchLines");
    QVector<QLineF> lines;
    const QVector<QPolygonF> contours = contoursOf(area);
    if (contours.isEmpty() || !std::isfinite(angleDegrees) || !std::isfinite(phase))
        return lines;
    const double a = angleDegrees * kPi / 180.0;
    const QPointF d(std::cos(a), -std::sin(a)); // counter-clockwise on screen (y down)
    const QPointF n(-d.y(), d.x());
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const QPolygonF &c : contours)
        for (const QPointF &p : c) {
            low = std::min(low, QPointF::dotProduct(p, n));
            high = std::max(high, QPointF::dotProduct(p, n));
        }
    // Lines where n·x = (k + phase) · spacing: anchored to the drawing, not to the glyph, so the
    // hatching of neighbouring glyphs lines up as one engraved field.
    const double f = phase - std::floor(phase);
    const double first = std::ceil(low / spacing - f), last = std::floor(high / spacing - f);
    if (last - first + 1 > kMaxStyleHelperItems)
        throw StageError(Text::tr("hatchLines: a spacing of %1 px would need %2 lines across this glyph, more than %3")
                             .arg(spacing).arg(last - first + 1, 0, 'f', 0).arg(kMaxStyleHelperItems));
    for (double k = first; k <= last; k += 1.0) {
        const QPointF origin = n * ((k + f) * spacing);
        for (const auto &[t0, t1] : insideSpans(contours, origin, d))
            lines << QLineF(origin + d * t0, origin + d * t1);
    }
    return lines;
}

// ------------------------------------------------------------------------------- points

QVector<QPointF> samplePointsInside(const QPainterPath &area, double spacing, StyleRandom &random, int maxPoints)
{
    checkSpacing(spacing, "samplePointsInside");
    QVector<QPointF> points;
    const QVector<QPolygonF> contours = contoursOf(area);
    if (contours.isEmpty() || maxPoints <= 0)
        return points;
    QRectF box = contours.front().boundingRect();
    for (const QPolygonF &c : contours)
        box = box.united(c.boundingRect());
    const double cell = spacing / 2.0; // candidates: a jittered grid, four a spacing²
    const double columns = std::ceil(box.width() / cell), rows = std::ceil(box.height() / cell);
    auto tooMany = [&](double count) {
        return StageError(Text::tr("samplePointsInside: a spacing of %1 px would put about %2 points in this glyph, more than %3")
                              .arg(spacing).arg(count, 0, 'f', 0).arg(maxPoints));
    };
    // Dart throwing keeps about 0.7 points a spacing², a sixth of the candidates.
    if (columns * rows > 64.0 * maxPoints)
        throw tooMany(0.18 * columns * rows);
    const EdgeIndex inside(contours);
    std::vector<QPointF> candidates;
    for (int j = 0; j < int(rows); ++j)
        for (int i = 0; i < int(columns); ++i) {
            const QPointF p(box.left() + (i + random.uniform()) * cell, box.top() + (j + random.uniform()) * cell);
            if (inside.contains(p))
                candidates.push_back(p);
        }
    if (0.18 * double(candidates.size()) > maxPoints)
        throw tooMany(0.18 * double(candidates.size()));
    for (size_t i = candidates.size(); i > 1; --i) // Fisher–Yates
        std::swap(candidates[i - 1], candidates[size_t(random.below(int(i)))]);

    // Accept a candidate when no accepted point is within `spacing`: a grid of spacing / √2
    // holds at most one point a cell, so the cells two around a candidate's hold all it can meet.
    const double g = spacing / std::sqrt(2.0);
    const qint64 stride = qint64(std::ceil(box.width() / g)) + 5;
    std::unordered_map<qint64, int> grid;
    grid.reserve(candidates.size() / 4 + 16);
    const double r2 = spacing * spacing;
    for (const QPointF &p : candidates) {
        const qint64 cx = qint64(std::floor((p.x() - box.left()) / g)) + 2;
        const qint64 cy = qint64(std::floor((p.y() - box.top()) / g)) + 2;
        bool free = true;
        for (qint64 y = cy - 2; y <= cy + 2 && free; ++y)
            for (qint64 x = cx - 2; x <= cx + 2; ++x) {
                const auto it = grid.find(y * stride + x);
                if (it == grid.end())
                    continue;
                const QPointF q = points[it->second];
                const double dx = q.x() - p.x(), dy = q.y() - p.y();
                if (dx * dx + dy * dy < r2) {
                    free = false;
                    break;
                }
            }
        if (!free)
            continue;
        if (points.size() >= maxPoints)
            throw tooMany(double(points.size()) + 1);
        grid.emplace(cy * stride + cx, int(points.size()));
        points << p;
    }
    return points;
}

} // namespace callipack::stages
