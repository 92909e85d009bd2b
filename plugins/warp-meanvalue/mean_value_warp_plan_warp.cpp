// SPDX-License-Identifier: GPL-3.0-or-later
// The mean value warp of §3.3 for one cyclic shift: each glyph point located in its convex piece
// and carried by the piece's mean value coordinates onto the hull's piece, then finished
// (thinned points dropped, contours closed).
#include "mean_value_warp_plan.h"

#include "cpu_clones.h"
#include "plan_indices.h"
#include "warp_geometry.h"

#include <callipack/geometry/path_utils.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace callipack::warp {

using stages::StageError;

namespace {

struct Sums {
    double w = 0.0, x = 0.0, y = 0.0;
};

/// Σ w_h, Σ w_h·rx_h, Σ w_h·ry_h over h0 ≤ h < h1 with w_h = (tan_{h−1} + tan_h)·invR_h: the
/// mean value weights of a run of hull samples between two hull sample edges. The hot loop of
/// warp(); built for AVX2 as well where the compiler can dispatch at run time.
CALLIPACK_AVX2_CLONES
Sums weightedRun(const double *tan, const double *invR, const double *rx, const double *ry, int h0,
                 int h1)
{
    double sw = 0.0, sx = 0.0, sy = 0.0;
#pragma omp simd reduction(+ : sw, sx, sy)
    for (int h = h0; h < h1; ++h) {
        const double w = (tan[h - 1] + tan[h]) * invR[h];
        sw += w;
        sx += w * rx[h];
        sy += w * ry[h];
    }
    return {sw, sx, sy};
}

} // namespace

int MeanValueWarpPlan::locate(double px, double py, int start, const double *lines) const
{
    // Walk the dual tree of the hull pieces: leave the piece across any diagonal the point is
    // beyond. The pieces tile a convex polygon, so each step gets closer and the walk ends in at
    // most one step per piece.
    int piece = start;
    for (size_t steps = 0; steps <= m_pieces.size(); ++steps) {
        const Piece &p = m_pieces[size_t(piece)];
        if (p.closed)
            return piece;
        int next = -1;
        for (int e = p.chainBegin; e < p.chainEnd; ++e) {
            const Edge &edge = m_edges[size_t(e)];
            if (edge.neighbour < 0)
                continue;
            const double *line = lines + 3 * edge.diagonal;
            if (edge.side * (line[0] * px + line[1] * py - line[2]) < -m_eps) {
                next = edge.neighbour;
                break;
            }
        }
        if (next < 0)
            return piece;
        piece = next;
    }
    // Not reached in exact arithmetic; take the piece the point is least outside of.
    int best = 0;
    double bestDistance = -std::numeric_limits<double>::infinity();
    for (int q = 0; q < int(m_pieces.size()); ++q) {
        double worst = std::numeric_limits<double>::infinity();
        for (int e = m_pieces[size_t(q)].chainBegin; e < m_pieces[size_t(q)].chainEnd; ++e) {
            const Edge &edge = m_edges[size_t(e)];
            if (m_pieces[size_t(q)].closed || edge.neighbour < 0)
                continue;
            const double *line = lines + 3 * edge.diagonal;
            worst = std::min(worst, edge.side * (line[0] * px + line[1] * py - line[2]));
        }
        if (worst > bestDistance) {
            bestDistance = worst;
            best = q;
        }
    }
    return best;
}

QPointF MeanValueWarpPlan::warpInterior(int point, int piece, int shift, const double *lines,
                                        const double *rx, const double *ry,
                                        std::vector<double> &tangents) const
{
    const int n = m_n;
    const double px = m_px[size_t(point)], py = m_py[size_t(point)];
    const size_t row = size_t(m_interior[size_t(point)]);
    const double *tan = m_tan.data() + row * size_t(n + 1) + 1; // tan[-1] is edge n − 1
    const double *invR = m_invR.data() + row * size_t(n);
    // rx[h], ry[h]: where hull sample h goes (region sample h + shift).
    const Piece &p = m_pieces[size_t(piece)];

    // §3.3: "we apply the geometric warp of Hormann and Floater inside each convex piece": the
    // point's mean value coordinates in its hull piece, applied to the region piece's corners.
    // Runs of consecutive hull samples h0 … h1 − 1 whose edges on both sides are hull sample
    // edges add (tan(α_{h−1}/2) + tan(α_h/2)) / r_h each.
    double sw = 0.0, sx = 0.0, sy = 0.0;
    auto addRun = [&](int h0, int h1) {
        const Sums run = weightedRun(tan, invR, rx, ry, h0, h1);
        sw += run.w;
        sx += run.x;
        sy += run.y;
    };
    auto addVertex = [&](int h, double in, double out) {
        const double w = (in + out) * invR[h];
        sw += w;
        sx += w * rx[h];
        sy += w * ry[h];
    };
    if (p.closed) {
        addRun(0, n);
        return {sx / sw, sy / sw};
    }

    const int chains = p.chainEnd - p.chainBegin;
    if (tangents.size() < size_t(chains))
        tangents.resize(size_t(chains));
    for (int c = 0; c < chains; ++c) {
        // The diagonal from this chain's last sample u to the next chain's first v.
        const Chain &chain = m_chains[size_t(p.chainBegin + c)];
        const Edge &edge = m_edges[size_t(p.chainBegin + c)];
        const int a = wrapOnce(chain.last - shift, n);
        const int b = wrapOnce(m_chains[size_t(p.chainBegin + (c + 1 < chains ? c + 1 : 0))].first
                                   - shift, n);
        const double *line = lines + 3 * edge.diagonal;
        const double distance = edge.side * (line[0] * px + line[1] * py - line[2]);
        const double ax = m_hx[size_t(a)] - px, ay = m_hy[size_t(a)] - py;
        const double bx = m_hx[size_t(b)] - px, by = m_hy[size_t(b)] - py;
        if (distance <= m_eps) {
            // On the diagonal, which both its pieces map linearly onto R_i's diagonal u → v.
            const double ex = bx - ax, ey = by - ay;
            const double t = std::clamp(-(ax * ex + ay * ey) / (ex * ex + ey * ey), 0.0, 1.0);
            return {rx[a] + t * (rx[b] - rx[a]), ry[a] + t * (ry[b] - ry[a])};
        }
        const double ra = 1.0 / invR[a], rb = 1.0 / invR[b];
        tangents[size_t(c)] = tanHalfAngle(ax, ay, bx, by, ra, rb);
    }
    for (int c = 0; c < chains; ++c) {
        const Chain &chain = m_chains[size_t(p.chainBegin + c)];
        const double in = tangents[size_t(c > 0 ? c - 1 : chains - 1)];
        const double out = tangents[size_t(c)];
        const int first = wrapOnce(chain.first - shift, n);
        if (chain.length == 1) {
            addVertex(first, in, out);
            continue;
        }
        const int last = wrapOnce(chain.last - shift, n);
        addVertex(first, in, tan[first]);
        addVertex(last, tan[last - 1], out);
        // The samples strictly between, split where the hull index wraps round.
        const int begin = first + 1, end = first + chain.length - 1;
        if (end <= n) {
            addRun(begin, end);
        } else {
            addRun(begin, n);
            addRun(0, end - n);
        }
    }
    return {sx / sw, sy / sw};
}

stages::WarpOutput MeanValueWarpPlan::warp(int shift) const
{
    if (shift < 0 || shift >= shiftCount())
        throw StageError(QStringLiteral("warp-meanvalue: shift %1 is outside [0, %2)")
                             .arg(shift)
                             .arg(shiftCount()));
    if (shift >= m_shifts)
        return warpInscribed(shift - m_shifts);
    if (!m_fx.empty())
        return warpFitted(shift);
    const double *lines = m_lines.data() + size_t(shift) * m_diagonals.size() * 3;
    std::vector<double> tangents;
    tangents.reserve(16);

    stages::WarpOutput output;
    output.regionArea = m_regionArea;
    output.folded = m_whole || m_degenerate[size_t(shift)] != 0;
    reserveOutput(output, false);
    // Hull sample h goes to region sample h + shift < 2n: the region arrays are doubled.
    const double *rx = m_rx.data() + shift;
    const double *ry = m_ry.data() + shift;
    int piece = 0; // consecutive points mostly share a piece: start each walk at the last one
    int contour = 0;
    bool finite = true;
    for (int i = 0; i < int(m_px.size()); ++i) {
        QPointF w;
        const int edge = m_boundaryEdge[size_t(i)];
        if (edge >= 0) {
            const int a = edge, b = edge + 1 < m_n ? edge + 1 : 0;
            const double t = m_boundaryT[size_t(i)];
            w = QPointF(rx[a] + t * (rx[b] - rx[a]), ry[a] + t * (ry[b] - ry[a]));
        } else {
            piece = locate(m_px[size_t(i)], m_py[size_t(i)], piece, lines);
            w = warpInterior(i, piece, shift, lines, rx, ry, tangents);
        }
        if (!std::isfinite(w.x()) || !std::isfinite(w.y())) {
            // Never hand out NaN: a point the weights cannot place (a degenerate hull piece)
            // goes where its nearest hull sample goes, and the warp counts as folded.
            finite = false;
            const double *invR = m_invR.data() + size_t(m_interior[size_t(i)]) * size_t(m_n);
            const int nearest = int(std::max_element(invR, invR + m_n) - invR);
            w = m_regionSamples[wrapOnce(nearest + shift, m_n)];
        }
        place(output, i, contour, w);
    }

    output.folded = output.folded || !finite;
    finish(output);
    return output;
}

void MeanValueWarpPlan::reserveOutput(stages::WarpOutput &output, bool thinned) const
{
    output.outline.resize(int(m_contourEnd.size()));
    for (size_t c = 0; c < m_contourEnd.size(); ++c)
        output.outline[int(c)].reserve(thinned && c < m_scoringContourSize.size()
                                           ? m_scoringContourSize[c]
                                           : m_contourEnd[c] - (c > 0 ? m_contourEnd[c - 1] : 0));
    const int matchPoints = thinned && !m_scoringPoints.empty() ? m_scoringMatchPoints : int(m_px.size()) - m_contourPoints;
    output.sourcePoints.reserve(matchPoints);
    output.warpedPoints.reserve(matchPoints);
}

void MeanValueWarpPlan::finish(stages::WarpOutput &output, bool thinned) const
{
    if (!m_smoothBegin.empty()) {
        // Smooth the displacement along each contour (see the class comment).
        const size_t contourPoints = static_cast<size_t>(m_contourPoints);
        std::vector<double> dx(contourPoints), dy(contourPoints);
        for (int c = 0, i = 0; c < int(output.outline.size()); ++c)
            for (const QPointF &w : std::as_const(output.outline[c])) {
                dx[size_t(i)] = w.x() - m_px[size_t(i)];
                dy[size_t(i)] = w.y() - m_py[size_t(i)];
                ++i;
            }
        for (int c = 0, i = 0; c < int(output.outline.size()); ++c)
            for (QPointF &w : output.outline[c]) {
                double sx = 0.0, sy = 0.0;
                for (int t = m_smoothBegin[size_t(i)]; t < m_smoothBegin[size_t(i) + 1]; ++t) {
                    const double weight = m_smoothWeight[size_t(t)];
                    sx += weight * dx[size_t(m_smoothIndex[size_t(t)])];
                    sy += weight * dy[size_t(m_smoothIndex[size_t(t)])];
                }
                w = QPointF(m_px[size_t(i)] + sx, m_py[size_t(i)] + sy);
                ++i;
            }
    }

    // A_w: the odd-even area, each contour's signed area turned into ink (+) or counter (−) by
    // the original's nesting and orientation. An orientation-preserving warp keeps both; a
    // contour that turned over is a fold, and its area then counts against the ink.
    double ink = 0.0;
    for (int c = 0; c < int(output.outline.size()); ++c) {
        const double signedArea = geometry::signedArea(output.outline[c]) * (thinned ? m_areaCorrection[size_t(c)] : 1.0);
        const double contribution = m_contourSign[size_t(c)] * signedArea;
        ink += contribution;
        const bool wasInk = m_contourIsInk[size_t(c)] != 0;
        if ((contribution > 0.0) != wasInk && std::abs(signedArea) > 1e-9 * m_regionArea)
            output.folded = true;
    }
    output.warpedArea = std::max(0.0, ink);
}

} // namespace callipack::warp
