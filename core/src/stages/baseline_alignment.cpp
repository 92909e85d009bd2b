// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/stages/baseline_alignment.h>

#include "parallel_for.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace callipack::stages {

namespace {

/// Cells of the subregion's raster on its longer side.
constexpr double kMaskSide = 160.0;
/// At most this many outline points are tested per place.
constexpr int kMostPoints = 300;

} // namespace

BaselineRoom::BaselineRoom(const QPainterPath &glyph, double baseline, const QPainterPath &subregion)
{
    const QRectF box = subregion.boundingRect();
    const QRectF ink = glyph.boundingRect();
    if (glyph.isEmpty() || subregion.isEmpty() || !(box.width() > 0.0) || !(box.height() > 0.0)
        || !std::isfinite(box.width() + box.height() + baseline) || !ink.isValid())
        return;
    constexpr int kMargin = 2;
    m_cellsPerUnit = kMaskSide / std::max(box.width(), box.height());
    const int width = int(std::ceil(box.width() * m_cellsPerUnit)) + 2 * kMargin;
    const int height = int(std::ceil(box.height() * m_cellsPerUnit)) + 2 * kMargin;
    m_toMask.translate(kMargin, kMargin);
    m_toMask.scale(m_cellsPerUnit, m_cellsPerUnit);
    m_toMask.translate(-box.left(), -box.top());
    m_mask = QImage(width, height, QImage::Format_Alpha8);
    m_mask.fill(0);
    QPainter painter(&m_mask);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setPen(Qt::NoPen);
    painter.setBrush(Qt::black);
    painter.setTransform(m_toMask);
    painter.drawPath(subregion);
    painter.end();
    // Each row's inside cells (> 200) as bits, for fits().
    m_words = (size_t(width) + 63) / 64;
    m_rowBits.assign(m_words * size_t(height), 0);
    for (int row = 0; row < height; ++row) {
        const uchar *cells = m_mask.constScanLine(row);
        uint64_t *bits = m_rowBits.data() + size_t(row) * m_words;
        for (int c = 0; c < width; ++c)
            if (cells[c] > 200)
                bits[size_t(c) / 64] |= uint64_t(1) << (c % 64);
    }

    m_reach = box.height();
    m_anchorX = ink.center().x();
    m_anchorY = baseline;
    // The outline's points, no further apart than a cell, at most kMostPoints of them.
    const double spacing = 1.0 / m_cellsPerUnit;
    std::vector<QPointF> points;
    for (const QPolygonF &contour : glyph.toSubpathPolygons()) {
        for (int i = 0; i + 1 < contour.size(); ++i) {
            const QPointF a = contour[i], b = contour[i + 1];
            const int steps = std::max(1, int(std::ceil(std::hypot(b.x() - a.x(), b.y() - a.y()) / spacing)));
            for (int k = 0; k < steps; ++k)
                points.push_back(a + (b - a) * (double(k) / steps));
        }
    }
    const size_t step = std::max<size_t>(1, (points.size() + kMostPoints - 1) / kMostPoints);
    for (size_t i = 0; i < points.size(); i += step) {
        m_x.push_back(points[i].x() - m_anchorX);
        m_y.push_back(points[i].y() - m_anchorY);
    }
}

bool BaselineRoom::fits(double y, double s, double *x) const
{
    // The anchor's column c is free when every point lands inside; tested for all columns at
    // once, point by point, until none is left: the free columns are bits, and a point at a
    // whole number d of cells right of the anchor's column keeps those whose cell c + d of its
    // row is inside (issue 16: a row's inside cells are bits too, shifted and and-ed a word at
    // a time).
    const int width = m_mask.width(), height = m_mask.height();
    const double a = m_cellsPerUnit;
    const QPointF origin = m_toMask.map(QPointF(0.0, y));
    const size_t words = m_words;
    std::vector<uint64_t> free(words, ~uint64_t(0));
    if (width % 64)
        free.back() = (uint64_t(1) << (width % 64)) - 1;
    auto any = [&] { return std::any_of(free.cbegin(), free.cend(), [](uint64_t w) { return w != 0; }); };
    for (size_t k = 0; k < m_x.size() && any(); ++k) {
        const int row = int(std::floor(origin.y() + a * s * m_y[k]));
        if (row < 0 || row >= height)
            return false;
        const uint64_t *inside = m_rowBits.data() + size_t(row) * words;
        const double offset = a * s * m_x[k];
        // Column c of the point is ⌊c + 0.5 + offset⌋: c + ⌊0.5 + offset⌋ unless 0.5 + offset is
        // so near a whole number that the two could round apart, where each column is tested
        // as the sum gives it.
        const double u = 0.5 + offset;
        const double whole = std::floor(u);
        if (!(u - whole > 1e-9 && whole + 1.0 - u > 1e-9)) {
            const uchar *cells = m_mask.constScanLine(row);
            for (int c = 0; c < width; ++c) {
                uint64_t &w = free[size_t(c) / 64];
                const uint64_t bit = uint64_t(1) << (c % 64);
                if (!(w & bit))
                    continue;
                const int column = int(std::floor(c + 0.5 + offset));
                if (column < 0 || column >= width || cells[column] <= 200)
                    w &= ~bit;
            }
            continue;
        }
        // free &= inside >> d (bits beyond the row are outside).
        const long long d = static_cast<long long>(whole);
        if (d >= width || d <= -width) {
            std::fill(free.begin(), free.end(), 0);
            break;
        }
        for (size_t i = 0; i < words; ++i) {
            // Bit c of the shifted row is bit c + d of `inside`.
            const long long first = static_cast<long long>(i) * 64 + d; // the bit that lands on bit 0 of word i
            uint64_t shifted = 0;
            const long long w0 = first >= 0 ? first / 64 : -((-first + 63) / 64);
            const int r = int(first - w0 * 64); // 0..63
            auto word = [&](long long at) -> uint64_t {
                return at >= 0 && at < static_cast<long long>(words) ? inside[size_t(at)] : 0;
            };
            shifted = word(w0) >> r;
            if (r)
                shifted |= word(w0 + 1) << (64 - r);
            free[i] &= shifted;
        }
    }
    if (!any())
        return false;
    // The free column nearest the glyph's own.
    const double own = m_toMask.map(QPointF(m_anchorX, y)).x() - 0.5;
    int best = -1;
    for (int c = 0; c < width; ++c)
        if ((free[size_t(c) / 64] >> (c % 64)) & 1)
            if (best < 0 || std::abs(c - own) < std::abs(best - own))
                best = c;
    // Back to the container frame: the mask is the frame scaled by a and shifted.
    *x = m_anchorX + (best - own) / a;
    return true;
}

double BaselineRoom::fitAt(double y, double least, QTransform *moved) const
{
    if (!isValid() || !std::isfinite(y))
        return 0.0;
    double x = 0.0;
    double s = 1.0;
    if (!fits(y, 1.0, &x)) {
        if (!(least < 1.0) || !fits(y, least, &x))
            return 0.0;
        double lo = least, hi = 1.0, xlo = x;
        for (int refine = 0; refine < 6; ++refine) {
            const double mid = 0.5 * (lo + hi);
            double xm = 0.0;
            if (fits(y, mid, &xm)) {
                lo = mid;
                xlo = xm;
            } else {
                hi = mid;
            }
        }
        s = lo;
        x = xlo;
    }
    if (moved) {
        // p ↦ (x, y) + s·(p − anchor)
        QTransform t;
        t.translate(x, y);
        t.scale(s, s);
        t.translate(-m_anchorX, -m_anchorY);
        *moved = t;
    }
    return s;
}

QVector<BaselineMove> alignBaselines(const QVector<BaselineSlot> &items, int threads)
{
    const int n = items.size();
    QVector<BaselineMove> moves(n);
    for (int i = 0; i < n; ++i)
        moves[i].baseline = items[i].baseline;
    // Runs of neighbours: consecutive letters of one word and line, horizontally close (a word
    // that continues in another part of the shape is two runs).
    std::vector<std::vector<int>> runs;
    for (int i = 0; i < n; ++i) {
        const bool joins = i > 0 && !runs.empty() && [&] {
            const BaselineSlot &a = items[i - 1], &c = items[i];
            if (c.letter != a.letter + 1 || c.line != a.line || c.word != a.word)
                return false;
            const double gap = std::max(c.box.left() - a.box.right(), a.box.left() - c.box.right());
            return gap <= std::max(a.box.height(), c.box.height());
        }();
        if (joins)
            runs.back().push_back(i);
        else
            runs.push_back({i});
    }
    // Each movable glyph's places: baselines from a subregion's height above to one below where
    // it is, and the scale it fits at there (none: nowhere). Where it is, it fits at its own size.
    constexpr int kPlaces = 8; // each way
    // A glyph may shrink to 0.85 of its size to reach the run's baseline, and a place costs half
    // the area it gives up: measured on the shared silhouettes (docs/placement.md, § Baselines),
    // smaller glyphs read in order but leave the shape emptier.
    constexpr double kLeastScale = 0.85;
    constexpr double kShrink = 0.5;
    // A glyph that has dropped out of its line (an "o" grown into a tree's trunk below its word)
    // may shrink further, to half its size, to stand on a neighbour's baseline: at ½ the place
    // costs 0.375, less than staying a line height (cost 1) away from it, more than staying
    // within 0.6 of one (docs/placement.md, § Baselines).
    constexpr double kDroppedScale = 0.5;
    struct Place {
        double y = 0.0, scale = 0.0;
        QTransform transform;
    };
    std::vector<std::vector<Place>> places(static_cast<size_t>(n));
    // Each glyph's places are its own (its room, the run's baselines): on every thread.
    std::vector<std::pair<const std::vector<int> *, int>> movable;
    for (const std::vector<int> &run : runs)
        if (run.size() >= 2)
            for (const int i : run)
                movable.push_back({&run, i});
    parallelFor(movable.size(), threads, [&](size_t m, int) {
        const std::vector<int> &run = *movable[m].first;
        const int i = movable[m].second;
        const BaselineSlot &s = items[i];
        places[size_t(i)].push_back({s.baseline, 1.0, QTransform()});
        if (!s.room || !s.room->isValid())
            return;
        // The other glyphs' baselines (one of them becomes the run's), and a ladder between.
        std::vector<double> tries;
        for (const int j : run)
            if (j != i)
                tries.push_back(items[j].baseline);
        const double reach = s.room->reach();
        for (int k = -kPlaces; k <= kPlaces; ++k)
            if (k != 0)
                tries.push_back(s.baseline + reach * double(k) / kPlaces);
        const size_t neighbours = run.size() - 1; // the first tries are their baselines
        for (size_t k = 0; k < tries.size(); ++k) {
            const double y = tries[k];
            if (std::abs(y - s.baseline) > reach || std::abs(y - s.baseline) < 1e-9)
                continue;
            Place p;
            p.y = y;
            p.scale = s.room->fitAt(p.y, kLeastScale, &p.transform);
            if (!(p.scale > 0.0) && k < neighbours)
                p.scale = s.room->fitAt(p.y, kDroppedScale, &p.transform);
            if (p.scale > 0.0)
                places[size_t(i)].push_back(p);
        }
    });
    // A run's baseline T: of the baselines its glyphs have now, the one that costs least when
    // each glyph takes its cheapest place, ((y − T) / h)² + (1 − s), h the run's mean height.
    for (const std::vector<int> &run : runs) {
        if (run.size() < 2)
            continue;
        double h = 0.0;
        for (const int i : run)
            h += items[i].box.height();
        h /= double(run.size());
        if (!(h > 0.0))
            continue;
        auto cheapest = [&](int i, double target, const Place **best) {
            double least = 0.0;
            *best = nullptr;
            for (const Place &p : places[size_t(i)]) {
                const double off = (p.y - target) / h;
                const double cost = off * off + kShrink * (1.0 - p.scale * p.scale);
                if (!*best || cost < least - 1e-12) {
                    least = cost;
                    *best = &p;
                }
            }
            return least;
        };
        double bestTotal = 0.0, bestTarget = items[run.front()].baseline;
        bool first = true;
        for (const int t : run) {
            const double target = items[t].baseline;
            double total = 0.0;
            const Place *ignored = nullptr;
            for (const int i : run)
                total += cheapest(i, target, &ignored);
            if (first || total < bestTotal - 1e-12) {
                first = false;
                bestTotal = total;
                bestTarget = target;
            }
        }
        for (const int i : run) {
            const Place *p = nullptr;
            cheapest(i, bestTarget, &p);
            if (p)
                moves[i] = {p->y, p->transform, p->scale};
        }
    }
    return moves;
}

} // namespace callipack::stages
