// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/path_nodes.h"

#include <QLineF>
#include <QVector>

#include <cmath>
#include <limits>

namespace callipack::app {

namespace {

// A subpath as segments: each ends at `end`, starting where the previous one ended (the first
// one at `start`). A cubic has handles c1, c2.
struct Segment {
    bool cubic = false;
    QPointF c1, c2, end;
    int element = -1; // element index of `end` in the source path
};

struct Subpath {
    QPointF start;
    int startElement = -1;
    QVector<Segment> segments;
    bool closed() const
    {
        return !segments.isEmpty() && QLineF(start, segments.last().end).length() < 1e-9;
    }
};

QVector<Subpath> split(const QPainterPath &path)
{
    QVector<Subpath> out;
    for (int i = 0; i < path.elementCount(); ++i) {
        const QPainterPath::Element e = path.elementAt(i);
        const QPointF p(e.x, e.y);
        switch (e.type) {
        case QPainterPath::MoveToElement:
            out.append(Subpath{p, i, {}});
            break;
        case QPainterPath::LineToElement:
            if (out.isEmpty())
                out.append(Subpath{p, i, {}});
            else
                out.last().segments.append(Segment{false, {}, {}, p, i});
            break;
        case QPainterPath::CurveToElement:
            if (i + 2 < path.elementCount() && !out.isEmpty()) {
                const QPainterPath::Element c2 = path.elementAt(i + 1), end = path.elementAt(i + 2);
                out.last().segments.append(Segment{true, p, QPointF(c2.x, c2.y), QPointF(end.x, end.y), i + 2});
                i += 2;
            }
            break;
        case QPainterPath::CurveToDataElement:
            break;
        }
    }
    return out;
}

// Rebuilds a path; `markSub`/`markSegment` name a node (-1 segment: the subpath's start) whose
// element index is returned in *element.
QPainterPath join(const QVector<Subpath> &subpaths, Qt::FillRule rule, int markSub, int markSegment, int *element)
{
    QPainterPath path;
    path.setFillRule(rule);
    for (int s = 0; s < subpaths.size(); ++s) {
        const Subpath &sub = subpaths[s];
        if (s == markSub && markSegment < 0)
            *element = path.elementCount();
        path.moveTo(sub.start);
        for (int k = 0; k < sub.segments.size(); ++k) {
            const Segment &seg = sub.segments[k];
            if (seg.cubic)
                path.cubicTo(seg.c1, seg.c2, seg.end);
            else
                path.lineTo(seg.end);
            if (s == markSub && k == markSegment)
                *element = path.elementCount() - 1;
        }
    }
    return path;
}

QPointF cubicAt(const QPointF &p0, const Segment &s, double t)
{
    const double u = 1 - t;
    return u * u * u * p0 + 3 * u * u * t * s.c1 + 3 * u * t * t * s.c2 + t * t * t * s.end;
}

// Which subpath and segment an on-curve element is the end of (segment -1: the start).
bool locate(const QVector<Subpath> &subs, int element, int *sub, int *segment)
{
    for (int s = 0; s < subs.size(); ++s) {
        if (subs[s].startElement == element) {
            *sub = s;
            // A closed subpath's start is also its last segment's end: name it by that.
            *segment = subs[s].closed() ? int(subs[s].segments.size()) - 1 : -1;
            return true;
        }
        for (int k = 0; k < subs[s].segments.size(); ++k)
            if (subs[s].segments[k].element == element) {
                *sub = s;
                *segment = k;
                return true;
            }
    }
    return false;
}

QPointF segmentStart(const Subpath &sub, int k)
{
    return k == 0 ? sub.start : sub.segments[k - 1].end;
}

// Segments k and `next` of a subpath as one, the node between them gone: a cubic keeping their
// outer handles (a line side gets a handle a third along it), or a line when both were lines.
Segment joinAt(const Subpath &sub, int k, int next)
{
    const Segment &a = sub.segments[k], &b = sub.segments[next];
    const QPointF from = segmentStart(sub, k);
    Segment joined;
    joined.cubic = a.cubic || b.cubic;
    joined.c1 = a.cubic ? a.c1 : from + (a.end - from) / 3;
    joined.c2 = b.cubic ? b.c2 : b.end + (a.end - b.end) / 3;
    joined.end = b.end;
    return joined;
}

QPointF unit(const QPointF &v)
{
    const double l = std::hypot(v.x(), v.y());
    return l > 1e-12 ? v / l : QPointF();
}

} // namespace

bool isOnCurveNode(const QPainterPath &path, int element)
{
    if (element < 0 || element >= path.elementCount())
        return false;
    const QPainterPath::Element e = path.elementAt(element);
    if (e.type == QPainterPath::MoveToElement || e.type == QPainterPath::LineToElement)
        return true;
    return e.type == QPainterPath::CurveToDataElement && element >= 2
        && path.elementAt(element - 2).type == QPainterPath::CurveToElement;
}

std::optional<NodeEdit> insertNode(const QPainterPath &path, const QPointF &at, double tolerance)
{
    QVector<Subpath> subs = split(path);
    int bestSub = -1, bestSeg = -1;
    double bestT = 0, bestDistance = tolerance;
    for (int s = 0; s < subs.size(); ++s)
        for (int k = 0; k < subs[s].segments.size(); ++k) {
            const Segment &seg = subs[s].segments[k];
            const QPointF p0 = segmentStart(subs[s], k);
            // Sampled, then refined by bisection of the parameter step.
            double t = 0, d = std::numeric_limits<double>::max();
            const int samples = seg.cubic ? 64 : 1;
            if (!seg.cubic) {
                const QPointF v = seg.end - p0;
                const double len2 = QPointF::dotProduct(v, v);
                t = len2 > 0 ? std::clamp(QPointF::dotProduct(at - p0, v) / len2, 0.0, 1.0) : 0;
                d = QLineF(p0 + t * v, at).length();
            } else {
                for (int i = 0; i <= samples; ++i) {
                    const double ti = double(i) / samples;
                    const double di = QLineF(cubicAt(p0, seg, ti), at).length();
                    if (di < d) {
                        d = di;
                        t = ti;
                    }
                }
                for (double step = 0.5 / samples; step > 1e-6; step /= 2)
                    for (double ti : {t - step, t + step})
                        if (ti >= 0 && ti <= 1) {
                            const double di = QLineF(cubicAt(p0, seg, ti), at).length();
                            if (di < d) {
                                d = di;
                                t = ti;
                            }
                        }
            }
            if (d <= bestDistance && t > 1e-3 && t < 1 - 1e-3) {
                bestDistance = d;
                bestSub = s;
                bestSeg = k;
                bestT = t;
            }
        }
    if (bestSub < 0)
        return std::nullopt;
    Subpath &sub = subs[bestSub];
    const Segment seg = sub.segments[bestSeg];
    const QPointF p0 = segmentStart(sub, bestSeg);
    Segment first = seg, second = seg;
    if (seg.cubic) {
        // de Casteljau at t: the two halves trace the same curve.
        const double t = bestT;
        const QPointF a = p0 + t * (seg.c1 - p0), b = seg.c1 + t * (seg.c2 - seg.c1), c = seg.c2 + t * (seg.end - seg.c2);
        const QPointF ab = a + t * (b - a), bc = b + t * (c - b);
        const QPointF mid = ab + t * (bc - ab);
        first.c1 = a;
        first.c2 = ab;
        first.end = mid;
        second.c1 = bc;
        second.c2 = c;
    } else {
        first.end = p0 + bestT * (seg.end - p0);
    }
    sub.segments[bestSeg] = first;
    sub.segments.insert(bestSeg + 1, second);
    NodeEdit edit;
    edit.path = join(subs, path.fillRule(), bestSub, bestSeg, &edit.element);
    return edit;
}

std::optional<NodeEdit> deleteNode(const QPainterPath &path, int element)
{
    if (!isOnCurveNode(path, element))
        return std::nullopt;
    QVector<Subpath> subs = split(path);
    int s = -1, k = -1;
    if (!locate(subs, element, &s, &k))
        return std::nullopt;
    Subpath &sub = subs[s];
    const int n = int(sub.segments.size());
    NodeEdit edit;
    if (sub.closed()) {
        if (n <= 3)
            return std::nullopt;
        // The node ends segment k and starts segment k+1 (cyclically): join them.
        const int next = (k + 1) % n;
        const Segment b = sub.segments[next];
        const Segment joined = joinAt(sub, k, next);
        if (next == 0) {
            // The joined segment ends where the subpath starts: start at b's end instead.
            sub.segments.removeAt(k);
            sub.segments.removeFirst();
            sub.start = b.end;
            sub.segments.append(joined);
        } else {
            sub.segments[k] = joined;
            sub.segments.removeAt(next);
        }
        edit.path = join(subs, path.fillRule(), s, -1, &edit.element);
        return edit;
    }
    if (n <= 1)
        return std::nullopt;
    if (k < 0) { // the open start: the second node starts it
        sub.start = sub.segments.first().end;
        sub.segments.removeFirst();
    } else if (k == n - 1) {
        sub.segments.removeLast();
    } else {
        sub.segments[k] = joinAt(sub, k, k + 1);
        sub.segments.removeAt(k + 1);
    }
    edit.path = join(subs, path.fillRule(), s, -1, &edit.element);
    return edit;
}

namespace {

// The handles either side of node (s, k) as (incoming c2 of segment k, outgoing c1 of the next
// segment); false when the node has no segment on one side (an open end).
bool neighbours(const Subpath &sub, int k, int *in, int *out)
{
    const int n = int(sub.segments.size());
    if (k < 0 || k >= n)
        return false;
    *in = k;
    if (k + 1 < n)
        *out = k + 1;
    else if (sub.closed())
        *out = 0;
    else
        return false;
    return true;
}

} // namespace

bool isSmoothNode(const QPainterPath &path, int element)
{
    if (!isOnCurveNode(path, element))
        return false;
    const QVector<Subpath> subs = split(path);
    int s = -1, k = -1, in = -1, out = -1;
    if (!locate(subs, element, &s, &k) || !neighbours(subs[s], k, &in, &out))
        return false;
    const Subpath &sub = subs[s];
    const Segment &a = sub.segments[in], &b = sub.segments[out];
    if (!a.cubic || !b.cubic)
        return false;
    const QPointF p = a.end;
    const QPointF u = unit(p - a.c2), v = unit(b.c1 - p);
    if (u.isNull() || v.isNull())
        return false;
    return QPointF::dotProduct(u, v) > std::cos(2.0 * M_PI / 180.0);
}

std::optional<NodeEdit> toggleSmooth(const QPainterPath &path, int element)
{
    if (!isOnCurveNode(path, element))
        return std::nullopt;
    const bool smooth = isSmoothNode(path, element);
    QVector<Subpath> subs = split(path);
    int s = -1, k = -1, in = -1, out = -1;
    if (!locate(subs, element, &s, &k) || !neighbours(subs[s], k, &in, &out))
        return std::nullopt;
    Subpath &sub = subs[s];
    Segment &a = sub.segments[in];
    Segment &b = sub.segments[out];
    const QPointF p = a.end;
    const QPointF before = segmentStart(sub, in);
    const QPointF after = b.end;
    if (!a.cubic) {
        a.cubic = true;
        a.c1 = before + (p - before) / 3;
        a.c2 = p + (before - p) / 3;
    }
    if (!b.cubic) {
        b.cubic = true;
        b.c1 = p + (after - p) / 3;
        b.c2 = after + (p - after) / 3;
    }
    if (smooth) {
        // Corner: each handle along its chord, a third of the way.
        a.c2 = p + (before - p) / 3;
        b.c1 = p + (after - p) / 3;
    } else {
        // Smooth: handles on the line through p parallel to the neighbours' chord, lengths kept.
        QPointF d = unit(b.c1 - a.c2);
        if (d.isNull())
            d = unit(after - before);
        const double lin = std::max(QLineF(a.c2, p).length(), QLineF(before, p).length() / 3);
        const double lout = std::max(QLineF(p, b.c1).length(), QLineF(p, after).length() / 3);
        a.c2 = p - d * lin;
        b.c1 = p + d * lout;
    }
    NodeEdit edit;
    edit.path = join(subs, path.fillRule(), s, k, &edit.element);
    return edit;
}

} // namespace callipack::app
