// SPDX-License-Identifier: GPL-3.0-or-later
// Schneider's curve fitting (Graphics Gems, 1990), for closed contours with corners kept.
#include <callipack/geometry/curve_fit.h>

#include <QLineF>
#include <QRectF>

#include <algorithm>
#include <cmath>
#include <limits>

namespace callipack::geometry {

namespace {

double dot(const QPointF &a, const QPointF &b) { return a.x() * b.x() + a.y() * b.y(); }
double length(const QPointF &a) { return std::hypot(a.x(), a.y()); }
QPointF normalized(const QPointF &a)
{
    const double l = length(a);
    return l > 1e-12 ? a / l : QPointF(1, 0);
}

struct Bezier {
    QPointF p[4];
    QPointF at(double t) const
    {
        const double s = 1 - t;
        return s * s * s * p[0] + 3 * s * s * t * p[1] + 3 * s * t * t * p[2] + t * t * t * p[3];
    }
    QPointF d1(double t) const
    {
        const double s = 1 - t;
        return 3 * s * s * (p[1] - p[0]) + 6 * s * t * (p[2] - p[1]) + 3 * t * t * (p[3] - p[2]);
    }
    QPointF d2(double t) const
    {
        return 6 * (1 - t) * (p[2] - 2 * p[1] + p[0]) + 6 * t * (p[3] - 2 * p[2] + p[1]);
    }
};

/// Fits the points d[first..last] (an open run) into segments; finish() merges neighbours that
/// one cubic fits as well and appends them to `out` as cubicTo / lineTo.
class Fitter
{
public:
    Fitter(const QVector<QPointF> &d, double tolerance, const QRectF &box, QPainterPath &out)
        : m_d(d), m_tol(tolerance), m_box(box), m_out(out)
    {
    }

    /// One run between corners (or the whole loop), fitted, merged and written.
    void run(int first, int last, QPointF tHat1, QPointF tHat2)
    {
        m_segments.clear();
        fit(first, last, tHat1, tHat2, 0);
        merge();
        for (const Segment &seg : std::as_const(m_segments)) {
            if (seg.line)
                m_out.lineTo(m_d[seg.last]);
            else
                push(seg.bez);
        }
    }

private:
    struct Segment {
        int first = 0, last = 0;
        bool line = false;
        Bezier bez;
        QPointF t1, t2; // the end tangents it was fitted with
    };

    void fit(int first, int last, QPointF tHat1, QPointF tHat2, int depth)
    {
        const int n = last - first + 1;
        if (n <= 2 || straight(first, last)) {
            m_segments.append(Segment{first, last, true, {}, tHat1, tHat2});
            return;
        }
        Bezier bez;
        int split = 0;
        if (tryFit(first, last, tHat1, tHat2, &bez, &split)) {
            m_segments.append(Segment{first, last, false, bez, tHat1, tHat2});
            return;
        }
        if (depth > 24 || n <= 3) { // give up smoothing here: the points themselves
            for (int i = first; i < last; ++i)
                m_segments.append(Segment{i, i + 1, true, {}, tHat1, tHat2});
            return;
        }
        const QPointF centre = normalized(m_d[split - 1] - m_d[split + 1]);
        fit(first, split, tHat1, centre, depth + 1);
        fit(split, last, -centre, tHat2, depth + 1);
    }

    /// Schneider's fit of one cubic with Newton re-parameterisation; false (and where the error
    /// is worst) when it stays over the tolerance.
    bool tryFit(int first, int last, const QPointF &tHat1, const QPointF &tHat2, Bezier *bez, int *split) const
    {
        QVector<double> u = chordLengths(first, last);
        *bez = generate(first, last, u, tHat1, tHat2);
        double error = maxError(first, last, *bez, u, split);
        if (error <= m_tol)
            return true;
        if (error > 4 * m_tol)
            return false;
        for (int i = 0; i < 8; ++i) {
            reparameterize(first, last, u, *bez);
            *bez = generate(first, last, u, tHat1, tHat2);
            error = maxError(first, last, *bez, u, split);
            if (error <= m_tol)
                return true;
        }
        return false;
    }

    /// Two neighbouring cubics become one where one fits their points within the tolerance
    /// (the greedy splits of fit() leave more nodes than needed), until none can.
    void merge()
    {
        bool merged = true;
        while (merged) {
            merged = false;
            for (int i = 0; i + 1 < m_segments.size(); ++i) {
                const Segment &a = m_segments[i], &b = m_segments[i + 1];
                if (a.line || b.line)
                    continue;
                Bezier bez;
                int split = 0;
                if (tryFit(a.first, b.last, a.t1, b.t2, &bez, &split)) {
                    m_segments[i] = Segment{a.first, b.last, false, bez, a.t1, b.t2};
                    m_segments.removeAt(i + 1);
                    merged = true;
                }
            }
        }
    }

    bool straight(int first, int last) const
    {
        const QLineF chord(m_d[first], m_d[last]);
        const double len = chord.length();
        if (len < 1e-9)
            return false;
        const QPointF dir = (m_d[last] - m_d[first]) / len;
        for (int i = first + 1; i < last; ++i) {
            const QPointF v = m_d[i] - m_d[first];
            const double along = dot(v, dir);
            if (along < -m_tol || along > len + m_tol || std::abs(v.x() * dir.y() - v.y() * dir.x()) > 0.5 * m_tol)
                return false;
        }
        return true;
    }

    QVector<double> chordLengths(int first, int last) const
    {
        QVector<double> u(last - first + 1, 0.0);
        for (int i = first + 1; i <= last; ++i)
            u[i - first] = u[i - first - 1] + length(m_d[i] - m_d[i - 1]);
        const double total = u.last();
        for (double &v : u)
            v = total > 0 ? v / total : 0.0;
        return u;
    }

    Bezier generate(int first, int last, const QVector<double> &u, const QPointF &tHat1, const QPointF &tHat2) const
    {
        const QPointF p0 = m_d[first], p3 = m_d[last];
        double c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
        for (int i = first; i <= last; ++i) {
            const double t = u[i - first], s = 1 - t;
            const double b0 = s * s * s, b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = t * t * t;
            const QPointF a0 = tHat1 * b1, a1 = tHat2 * b2;
            c00 += dot(a0, a0);
            c01 += dot(a0, a1);
            c11 += dot(a1, a1);
            const QPointF tmp = m_d[i] - (p0 * (b0 + b1) + p3 * (b2 + b3));
            x0 += dot(a0, tmp);
            x1 += dot(a1, tmp);
        }
        const double det = c00 * c11 - c01 * c01;
        double alpha1 = std::abs(det) > 1e-12 ? (x0 * c11 - x1 * c01) / det : 0.0;
        double alpha2 = std::abs(det) > 1e-12 ? (c00 * x1 - c01 * x0) / det : 0.0;
        const double segment = length(p3 - p0);
        const double epsilon = 1e-6 * segment;
        if (alpha1 < epsilon || alpha2 < epsilon || alpha1 > 3 * segment || alpha2 > 3 * segment)
            alpha1 = alpha2 = segment / 3.0; // Wu and Barsky's heuristic, as Schneider
        return Bezier{{p0, p0 + tHat1 * alpha1, p3 + tHat2 * alpha2, p3}};
    }

    double maxError(int first, int last, const Bezier &bez, const QVector<double> &u, int *split) const
    {
        double worst = 0.0;
        *split = (first + last) / 2;
        for (int i = first + 1; i < last; ++i) {
            const double e = length(bez.at(u[i - first]) - m_d[i]);
            if (e > worst) {
                worst = e;
                *split = i;
            }
        }
        return worst;
    }

    void reparameterize(int first, int last, QVector<double> &u, const Bezier &bez) const
    {
        for (int i = first; i <= last; ++i) {
            double &t = u[i - first];
            const QPointF q = bez.at(t) - m_d[i], q1 = bez.d1(t), q2 = bez.d2(t);
            const double den = dot(q1, q1) + dot(q, q2);
            if (std::abs(den) > 1e-12)
                t = std::clamp(t - dot(q, q1) / den, 0.0, 1.0);
        }
    }

    /// Appends a cubic, split where it reaches the contour's extent with a handle beyond it: a
    /// node then marks the extreme (as type designers place them) and no handle pokes out of
    /// the contour's box, so a box read from the path data is the true one.
    void push(const Bezier &bez)
    {
        QVector<double> ts;
        for (int axis = 0; axis < 2; ++axis) {
            auto c = [&](int i) { return axis == 0 ? bez.p[i].x() : bez.p[i].y(); };
            const double lo = axis == 0 ? m_box.left() : m_box.top(), hi = axis == 0 ? m_box.right() : m_box.bottom();
            const double slack = 0.05;
            if (c(1) >= lo - slack && c(1) <= hi + slack && c(2) >= lo - slack && c(2) <= hi + slack)
                continue; // the handles stay inside the contour's box
            // d/dt of the cubic, / 3: a t² + b t + c0
            const double a = -c(0) + 3 * c(1) - 3 * c(2) + c(3);
            const double b = 2 * (c(0) - 2 * c(1) + c(2));
            const double c0 = c(1) - c(0);
            if (std::abs(a) < 1e-12) {
                if (std::abs(b) > 1e-12)
                    ts.append(-c0 / b);
            } else {
                const double disc = b * b - 4 * a * c0;
                if (disc >= 0) {
                    const double r = std::sqrt(disc);
                    ts.append((-b + r) / (2 * a));
                    ts.append((-b - r) / (2 * a));
                }
            }
        }
        std::sort(ts.begin(), ts.end());
        Bezier rest = bez;
        double done = 0.0; // the part of bez already written
        for (double t : std::as_const(ts)) {
            if (t <= 0.02 || t >= 0.98 || t - done < 0.02)
                continue;
            const double local = (t - done) / (1.0 - done);
            // de Casteljau at `local`
            const QPointF a = rest.p[0] + local * (rest.p[1] - rest.p[0]);
            const QPointF b = rest.p[1] + local * (rest.p[2] - rest.p[1]);
            const QPointF c = rest.p[2] + local * (rest.p[3] - rest.p[2]);
            const QPointF ab = a + local * (b - a), bc = b + local * (c - b);
            const QPointF mid = ab + local * (bc - ab);
            m_out.cubicTo(a, ab, mid);
            rest = Bezier{{mid, bc, c, rest.p[3]}};
            done = t;
        }
        m_out.cubicTo(rest.p[1], rest.p[2], rest.p[3]);
    }

    const QVector<QPointF> &m_d;
    double m_tol;
    QRectF m_box;
    QPainterPath &m_out;
    QVector<Segment> m_segments;
};

/// The point at arc distance `distance` before (negative) or after vertex i of a closed polygon
/// with cumulative lengths `s` (s[n] the perimeter).
QPointF pointAtArc(const QVector<QPointF> &p, const QVector<double> &s, int i, double distance)
{
    const int n = int(p.size());
    const double perimeter = s[n];
    double target = std::fmod(s[i] + distance, perimeter);
    if (target < 0)
        target += perimeter;
    // The segment holding `target`: binary search over s.
    const int k = int(std::upper_bound(s.begin(), s.end(), target) - s.begin()) - 1;
    const int a = std::clamp(k, 0, n - 1), b = (a + 1) % n;
    const double span = s[a + 1] - s[a];
    const double f = span > 0 ? (target - s[a]) / span : 0.0;
    return p[a] + f * (p[b] - p[a]);
}

} // namespace

QPainterPath fitClosedContour(const QPolygonF &contour, const CurveFitSettings &settings)
{
    QVector<QPointF> p;
    for (const QPointF &q : contour)
        if (p.isEmpty() || length(q - p.last()) > 1e-6)
            p.append(q);
    while (p.size() > 1 && length(p.first() - p.last()) <= 1e-6)
        p.removeLast();
    // Long segments split, so that the fit is checked all along them (the error is measured at
    // the points): a cut along a straight subregion border comes as two far-apart points.
    if (p.size() >= 3) {
        QVector<QPointF> dense;
        const double spacing = std::max(0.25, settings.tolerance);
        for (int i = 0; i < p.size(); ++i) {
            const QPointF a = p[i], b = p[(i + 1) % p.size()];
            dense.append(a);
            const int pieces = int(std::ceil(length(b - a) / spacing));
            for (int k = 1; k < pieces; ++k)
                dense.append(a + (double(k) / pieces) * (b - a));
        }
        p = dense;
    }
    QPainterPath out;
    const int n = int(p.size());
    if (n < 3) {
        if (n > 0)
            out.addPolygon(QPolygonF(p));
        out.closeSubpath();
        return out;
    }
    QVector<double> s(n + 1, 0.0);
    for (int i = 0; i < n; ++i)
        s[i + 1] = s[i] + length(p[(i + 1) % n] - p[i]);
    const double perimeter = s[n];
    const double chord = std::min(settings.cornerChord, perimeter / 8.0);
    // The turn at every vertex, over the chord either side; corners are the local maxima over
    // the limit.
    QVector<double> turn(n, 0.0);
    QVector<QPointF> tangent(n);
    const double limit = settings.cornerAngle * M_PI / 180.0;
    for (int i = 0; i < n; ++i) {
        const QPointF before = pointAtArc(p, s, i, -chord), after = pointAtArc(p, s, i, chord);
        const QPointF in = normalized(p[i] - before), outDir = normalized(after - p[i]);
        turn[i] = std::acos(std::clamp(dot(in, outDir), -1.0, 1.0));
        tangent[i] = normalized(after - before);
    }
    QVector<int> corners;
    for (int i = 0; i < n; ++i) {
        if (turn[i] <= limit)
            continue;
        bool peak = true;
        for (int k = 1; k < n && peak; ++k) { // neighbours within the chord
            const int j = (i + k) % n, m = (i - k + n) % n;
            const double dj = std::fmod(s[j] - s[i] + perimeter, perimeter), dm = std::fmod(s[i] - s[m] + perimeter, perimeter);
            if (dj > chord && dm > chord)
                break;
            if ((dj <= chord && (turn[j] > turn[i] || (turn[j] == turn[i] && j < i)))
                || (dm <= chord && (turn[m] > turn[i] || (turn[m] == turn[i] && m < i))))
                peak = false;
        }
        if (peak)
            corners.append(i);
    }
    // One-sided tangents at a corner: along the polyline over half the chord.
    auto ahead = [&](int i) { return normalized(pointAtArc(p, s, i, 0.5 * chord) - p[i]); };
    auto behind = [&](int i) { return normalized(pointAtArc(p, s, i, -0.5 * chord) - p[i]); };
    if (corners.isEmpty()) {
        // A smooth loop: from vertex 0 round to itself, one tangent both ways.
        QVector<QPointF> d = p;
        d.append(p[0]);
        out.moveTo(d[0]);
        Fitter(d, settings.tolerance, QPolygonF(p).boundingRect(), out).run(0, n, tangent[0], -tangent[0]);
        out.closeSubpath();
        return out;
    }
    // Start at the first corner; each run between corners on its own, corner tangents one-sided.
    QVector<QPointF> d;
    const int start = corners.first();
    for (int k = 0; k <= n; ++k)
        d.append(p[(start + k) % n]);
    QVector<int> at; // corner positions in d
    for (int c : std::as_const(corners))
        at.append((c - start + n) % n);
    at.append(n);
    out.moveTo(d[0]);
    Fitter fitter(d, settings.tolerance, QPolygonF(p).boundingRect(), out);
    for (int k = 0; k + 1 < at.size(); ++k) {
        const int a = at[k], b = at[k + 1];
        fitter.run(a, b, ahead((start + a) % n), behind((start + b) % n));
    }
    out.closeSubpath();
    return out;
}

QPainterPath fitCurves(const QPainterPath &path, const CurveFitSettings &settings)
{
    QPainterPath out;
    out.setFillRule(path.fillRule());
    for (const QPolygonF &polygon : path.toSubpathPolygons())
        out.addPath(fitClosedContour(polygon, settings));
    return out;
}

double outlineDeviation(const QPainterPath &a, const QPainterPath &b, double step)
{
    // Curves flattened finely (Qt flattens at about a device pixel: drawn 16 times larger, its
    // chords stay within 1/16 px of the true curve), so the figure is the paths' own.
    auto fine = [](const QPainterPath &path) {
        constexpr double k = 16.0;
        QList<QPolygonF> polygons = path.toSubpathPolygons(QTransform::fromScale(k, k));
        for (QPolygonF &p : polygons)
            for (QPointF &q : p)
                q /= k;
        return polygons;
    };
    const QList<QPolygonF> pa = fine(a), pb = fine(b);
    auto distanceToB = [&](const QPointF &q) {
        double best = std::numeric_limits<double>::infinity();
        for (const QPolygonF &poly : pb)
            for (int i = 0; i < poly.size(); ++i) {
                const QPointF u = poly[i], v = poly[(i + 1) % poly.size()];
                const QPointF uv = v - u;
                const double l = dot(uv, uv);
                const double t = l > 0 ? std::clamp(dot(q - u, uv) / l, 0.0, 1.0) : 0.0;
                best = std::min(best, length(u + t * uv - q));
            }
        return best;
    };
    double worst = 0.0;
    for (const QPolygonF &poly : pa)
        for (int i = 0; i < poly.size(); ++i) {
            const QPointF u = poly[i], v = poly[(i + 1) % poly.size()];
            const int steps = std::max(1, int(std::ceil(length(v - u) / step)));
            for (int k = 0; k < steps; ++k)
                worst = std::max(worst, distanceToB(u + (double(k) / steps) * (v - u)));
        }
    return worst;
}

} // namespace callipack::geometry
