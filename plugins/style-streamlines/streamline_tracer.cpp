// SPDX-License-Identifier: GPL-3.0-or-later
#include "streamline_tracer.h"

#include <callipack/stages/stage_error.h>

#include <QHash>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace callipack::style {

StreamlineDomain::StreamlineDomain(const QPainterPath &glyph, const QPainterPath &subregion,
                                   double margin)
{
    m_bounds = glyph.boundingRect();
    if (!subregion.isEmpty())
        m_bounds = m_bounds.intersected(subregion.boundingRect());
    if (m_bounds.isEmpty())
        return;
    const double extent = std::max(m_bounds.width(), m_bounds.height());
    m_scale = std::clamp(1600.0 / extent, 0.5, 4.0); // mask pixels per px
    m_mask = QImage(int(std::ceil(m_bounds.width() * m_scale)) + 2,
                    int(std::ceil(m_bounds.height() * m_scale)) + 2, QImage::Format_Grayscale8);
    m_mask.fill(0);
    QPainter painter(&m_mask);
    painter.scale(m_scale, m_scale);
    painter.translate(-m_bounds.topLeft());
    QPainterPath filled = glyph;
    filled.setFillRule(Qt::OddEvenFill);
    if (!subregion.isEmpty())
        painter.setClipPath(subregion);
    painter.fillPath(filled, Qt::white);
    painter.setClipping(false);
    // Erosion: a pen of width 2·(margin + one mask pixel) along every boundary clears the band.
    const QPen pen(Qt::black, 2.0 * (margin + 1.0 / m_scale), Qt::SolidLine, Qt::RoundCap,
                   Qt::RoundJoin);
    painter.strokePath(glyph, pen);
    if (!subregion.isEmpty())
        painter.strokePath(subregion, pen);
}

bool StreamlineDomain::contains(const QPointF &p) const
{
    if (m_mask.isNull())
        return false;
    const int x = int(std::floor((p.x() - m_bounds.left()) * m_scale));
    const int y = int(std::floor((p.y() - m_bounds.top()) * m_scale));
    if (x < 0 || y < 0 || x >= m_mask.width() || y >= m_mask.height())
        return false;
    return m_mask.constScanLine(y)[x] > 127;
}

namespace {

/// Points of the lines placed so far, bucketed in cells of side d_sep.
class PointGrid
{
public:
    PointGrid(QPointF origin, double cell) : m_origin(origin), m_cell(cell) {}

    void add(const QPointF &p, int line, double arc) { m_cells[key(p)].append({p, line, arc}); }

    /// Whether a point other than those of `line` within `window` of arc length `arc` lies
    /// closer than `radius` (≤ the cell size) to p.
    bool near(const QPointF &p, double radius, int line = -1, double arc = 0.0,
              double window = 0.0) const
    {
        const qint64 cx = cellOf(p.x() - m_origin.x()), cy = cellOf(p.y() - m_origin.y());
        const double r2 = radius * radius;
        for (qint64 dy = -1; dy <= 1; ++dy)
            for (qint64 dx = -1; dx <= 1; ++dx) {
                const auto it = m_cells.constFind(pack(cx + dx, cy + dy));
                if (it == m_cells.constEnd())
                    continue;
                for (const Entry &e : *it) {
                    if (e.line == line && std::abs(e.arc - arc) < window)
                        continue;
                    const QPointF d = e.p - p;
                    if (d.x() * d.x() + d.y() * d.y() < r2)
                        return true;
                }
            }
        return false;
    }

private:
    struct Entry { QPointF p; int line; double arc; };
    qint64 cellOf(double v) const { return qint64(std::floor(v / m_cell)); }
    // In unsigned arithmetic: cells left of or above the origin have negative coordinates, and
    // shifting a negative value left is undefined behaviour (UBSan, asan preset).
    static qint64 pack(qint64 x, qint64 y)
    {
        return qint64((quint64(x) << 32) ^ (quint64(y) & 0xffffffffu));
    }
    qint64 key(const QPointF &p) const
    {
        return pack(cellOf(p.x() - m_origin.x()), cellOf(p.y() - m_origin.y()));
    }

    QPointF m_origin;
    double m_cell;
    QHash<qint64, QVector<Entry>> m_cells;
};

QPointF oriented(const DirectionField &field, const QPointF &p, const QPointF &heading)
{
    const QPointF d = field.direction(p);
    return QPointF::dotProduct(d, heading) < 0 ? -d : d;
}

/// One integration step from p with the current heading; the new heading in *heading.
QPointF advance(const DirectionField &field, const QPointF &p, QPointF *heading, double h, bool rk4)
{
    const QPointF k1 = oriented(field, p, *heading);
    QPointF move;
    if (rk4) {
        const QPointF k2 = oriented(field, p + k1 * (h / 2), k1);
        const QPointF k3 = oriented(field, p + k2 * (h / 2), k2);
        const QPointF k4 = oriented(field, p + k3 * h, k3);
        move = (k1 + 2 * k2 + 2 * k3 + k4) / 6.0;
    } else {
        move = oriented(field, p + k1 * (h / 2), k1);
    }
    const double length = std::hypot(move.x(), move.y());
    if (length < 1e-9)
        return p;
    move /= length;
    *heading = move;
    return p + move * h;
}

} // namespace

QVector<QPolygonF> traceStreamlines(const DirectionField &field, const StreamlineDomain &domain,
                                    const StreamlineSettings &settings)
{
    QVector<QPolygonF> lines;
    const QRectF bounds = domain.bounds();
    if (bounds.isEmpty())
        return lines;
    const double dSep = settings.separation;
    const double dTest = settings.testFraction * dSep;
    const double h = std::min(settings.step, dTest / 2);
    // A line may come back near itself only after this much arc length (loops, U-turns).
    const double selfWindow = 3.0 * dSep;
    const int maxSteps = int(std::min(200000.0, 20.0 * (bounds.width() + bounds.height()) / h));
    PointGrid grid(bounds.topLeft(), dSep);

    // The host's deadline, looked at every 256 lines traced (a line is short work).
    int traced = 0;
    const auto checkDeadline = [&] {
        if ((++traced & 255) == 0 && std::chrono::steady_clock::now() > settings.deadline)
            throw stages::StageError(QStringLiteral("style-streamlines: the glyph takes longer than the time a glyph "
                                                    "may take; use a larger d_sep"));
    };
    const auto trace = [&](const QPointF &seed, int id) {
        checkDeadline();
        QPolygonF line;
        if (!domain.contains(seed) || grid.near(seed, dTest))
            return line;
        PointGrid own(bounds.topLeft(), dSep);
        QVector<QPointF> forward, backward;
        const QPointF start = field.direction(seed);
        for (int pass = 0; pass < 2; ++pass) {
            QVector<QPointF> &out = pass == 0 ? forward : backward;
            QPointF heading = pass == 0 ? start : -start;
            QPointF p = seed;
            double arc = 0.0;
            for (int i = 0; i < maxSteps; ++i) {
                const QPointF previous = heading;
                const QPointF next = advance(field, p, &heading, h, settings.rk4);
                if (next == p || QPointF::dotProduct(previous, heading) < 0.5) // singularity
                    break;
                arc += h;
                const double signedArc = pass == 0 ? arc : -arc;
                if (!domain.contains(next) || grid.near(next, dTest)
                    || own.near(next, dTest, id, signedArc, selfWindow))
                    break;
                own.add(next, id, signedArc);
                out << next;
                p = next;
            }
            if (pass == 0)
                own.add(seed, id, 0.0);
        }
        line.reserve(forward.size() + backward.size() + 1);
        for (int i = int(backward.size()) - 1; i >= 0; --i)
            line << backward[i];
        line << seed;
        line << QPolygonF(forward);
        return line;
    };
    const auto accept = [&](const QPolygonF &line) {
        if (line.size() < 2 || (line.size() - 1) * h < settings.minLength)
            return false;
        const int id = int(lines.size());
        for (int i = 0; i < line.size(); ++i)
            grid.add(line[i], id, i * h);
        lines << line;
        return true;
    };

    // Fallback seeds: a lattice at d_sep/2, nearest the middle first, so the first line runs
    // through the glyph's body and small parts (the dot of an i) still get lines.
    QVector<QPointF> lattice;
    const double spacing = dSep / 2;
    for (double y = bounds.top() + spacing / 2; y < bounds.bottom(); y += spacing) {
        checkDeadline();
        for (double x = bounds.left() + spacing / 2; x < bounds.right(); x += spacing)
            if (domain.contains(QPointF(x, y)))
                lattice << QPointF(x, y);
    }
    const QPointF centre = bounds.center();
    std::stable_sort(lattice.begin(), lattice.end(), [&](const QPointF &a, const QPointF &b) {
        return QLineF(a, centre).length() < QLineF(b, centre).length();
    });

    int queued = 0; // lines before this index have been used as seed sources
    int nextLattice = 0;
    const int stride = std::max(1, int(std::lround(dSep / (2 * h))));
    while (true) {
        if (queued == lines.size()) {
            // Jobard–Lefer's queue is empty: start a new family from the lattice.
            bool started = false;
            while (nextLattice < lattice.size() && !started) {
                const QPointF seed = lattice[nextLattice++];
                if (grid.near(seed, dSep * 0.98))
                    continue;
                started = accept(trace(seed, int(lines.size())));
            }
            if (!started)
                break;
        }
        const QPolygonF source = lines[queued++];
        for (int i = 0; i < source.size(); i += stride) {
            const QPointF a = source[std::max(0, i - 1)];
            const QPointF b = source[std::min(int(source.size()) - 1, i + 1)];
            QPointF tangent = b - a;
            const double length = std::hypot(tangent.x(), tangent.y());
            if (length <= 0.0)
                continue;
            const QPointF normal(-tangent.y() / length, tangent.x() / length);
            for (const double side : {1.0, -1.0}) {
                const QPointF seed = source[i] + normal * (side * dSep);
                if (!domain.contains(seed) || grid.near(seed, dSep * 0.98))
                    continue;
                accept(trace(seed, int(lines.size())));
            }
        }
    }
    return lines;
}

} // namespace callipack::style
