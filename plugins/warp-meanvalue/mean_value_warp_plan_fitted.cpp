// SPDX-License-Identifier: GPL-3.0-or-later
// Beyond the paper (docs/warping-and-matching.md): the fitted correspondence — each hull sample
// moved towards a fit of the glyph to the region — its warp, the inscribed copies of the glyph,
// and the blend of a warp towards its fit.
#include "mean_value_warp_plan.h"

#include "cpu_clones.h"
#include "fitted_correspondence.h"
#include "mean_value_kernel.h"
#include "plan_indices.h"
#include "warp_geometry.h"

#include <algorithm>
#include <numeric>
#include <cmath>
#include <limits>

namespace callipack::warp {

using stages::StageError;

namespace {

/// The inscribed fit is never shrunk below this share of the moment fit's size: a region that
/// holds even less of the glyph gets the flattened glyph instead of a speck.
constexpr double kSmallestInscribedScale = 0.5;
/// The inscribed copy may leave this share of its outline points outside R_i (its raster's
/// staircase; the host trims the rest).
constexpr double kInscribedOutside = 0.005;
/// The inscribed copies' height over width, relative to the glyph's own. Taller copies (1.2, 1.4)
/// were tried: Δ (§3.4) never chose one over the copy at its own proportions, whose Δg is 0.
constexpr double kInscribedAspects[] = {1.0};

/// Whether all but `allowed` of the points (cx + s·ux_i, cy + sa·uy_i), mapped to the mask by
/// (m11·x + dx, m22·y + dy), fall on mask cells above 127: the inscribed copy's test, the hot
/// loop of its search. Counted without a branch on the mask (whether a point is inside is
/// unpredictable), four points a block, stopping after the block where the count first exceeds
/// `allowed` — the count only grows, so the answer is the one a point-by-point stop gives. Built
/// for AVX2 as well (cpu_clones.h: std::floor is one instruction there); four points a lane with
/// AVX2 intrinsics measured no faster, the mask's loads being what is left.
CALLIPACK_AVX2_CLONES
bool copyFits(const double *ux, const double *uy, size_t points, double cx, double cy, double s, double sa,
              double m11, double dx, double m22, double dy, const uchar *mask, qsizetype stride, int width,
              int height, int allowed)
{
    int outside = 0;
    for (size_t start = 0; start < points; start += 4) {
        const size_t end = std::min(points, start + 4);
        for (size_t i = start; i < end; ++i) {
            const double x = cx + s * ux[i], y = cy + sa * uy[i];
            const int ix = int(std::floor(m11 * x + dx)), iy = int(std::floor(m22 * y + dy));
            const bool onMask = unsigned(ix) < unsigned(width) && unsigned(iy) < unsigned(height);
            const qsizetype at = onMask ? qsizetype(iy) * stride + ix : 0;
            outside += int(!(onMask & (mask[at] > 127)));
        }
        if (outside > allowed)
            return false;
    }
    return true;
}

} // namespace

int MeanValueWarpPlan::locateFitted(double px, double py, int start, const double *lines,
                                    const char *empty) const
{
    // The fitted hull pieces may have collapsed to segments or points (samples that share a hull
    // point); such pieces receive no points, so the dual-tree walk cannot pass through them.
    // Pieces are few: test the last one, then all, by their diagonals only (a point of C_i may
    // lie just outside a hull chord).
    auto inside = [&](int q) {
        double worst = std::numeric_limits<double>::infinity();
        const Piece &p = m_pieces[size_t(q)];
        if (p.closed)
            return worst;
        for (int e = p.chainBegin; e < p.chainEnd; ++e) {
            const Edge &edge = m_edges[size_t(e)];
            if (edge.neighbour < 0)
                continue;
            const double *line = lines + 3 * edge.diagonal;
            worst = std::min(worst, edge.side * (line[0] * px + line[1] * py - line[2]));
        }
        return worst;
    };
    if (!empty[start] && inside(start) >= -m_eps)
        return start;
    int best = start;
    double bestDistance = -std::numeric_limits<double>::infinity();
    for (int q = 0; q < int(m_pieces.size()); ++q) {
        if (empty[q])
            continue;
        const double distance = inside(q);
        if (distance >= -m_eps)
            return q;
        if (distance > bestDistance) {
            bestDistance = distance;
            best = q;
        }
    }
    return best;
}

void MeanValueWarpPlan::buildFitted(double maxStretch, double maxTurn)
{
    // Shift k turns the glyph by θ_k = 2πk/n (k > n/2: negative), fits the moments, and carries
    // every region sample back onto C_i radially (fitted_correspondence.h, buildTurn). A shift
    // for which that fails keeps the paper's cyclic-shift hull samples.
    const int n = m_n;
    const AreaMoments glyph = areaMoments(m_hull);
    const AreaMoments region = areaMoments(m_regionSamples);
    m_glyphCentre = QPointF(glyph.cx, glyph.cy);
    m_glyphArea = glyph.area;
    // Shifts 0 … turns turn by +2πk/n, the rest by −2π(m_shifts − k)/n.
    const int turns = int(std::floor(std::max(0.0, maxTurn) / (2.0 * 3.14159265358979323846 / n) + 1e-9));
    m_shifts = std::min(n, 2 * turns + 1);
    const int positive = m_shifts == n ? n / 2 : turns;
    m_positive = positive;
    m_fx.resize(size_t(m_shifts) * size_t(n));
    m_fy.resize(size_t(m_shifts) * size_t(n));
    m_fittedLines.assign(size_t(m_shifts) * m_diagonals.size() * 3, 0.0);
    m_fittedEmpty.assign(size_t(m_shifts) * size_t(m_partition.pieces.size()), 0);
    m_degenerate.assign(size_t(m_shifts), 0); // collapsed hull pieces are expected here
    m_turnBuilt.reset(new std::once_flag[size_t(m_shifts)]);
    for (int k = 0; k < m_shifts; ++k) {
        const double theta = 2.0 * 3.14159265358979323846 * (k <= positive ? k : k - m_shifts) / n;
        const AffineFit fit = momentFit(glyph, region, theta, maxStretch);
        const QPointF t = fit.map(QPointF(0.0, 0.0));
        m_fits.insert(m_fits.end(), {fit.m00, fit.m01, fit.m10, fit.m11, t.x(), t.y()});
        m_turnFits.push_back(fit);
    }
}

void MeanValueWarpPlan::buildTurn(int k) const
{
    const int n = m_n;
    const AffineFit &fit = m_turnFits[size_t(k)];
    double *fx = m_fx.data() + size_t(k) * size_t(n);
    double *fy = m_fy.data() + size_t(k) * size_t(n);
    QPolygonF points;
    if (radialCorrespondence(m_hull, m_glyphCentre, m_regionSamples, fit, &points)) {
        for (int j = 0; j < n; ++j) {
            fx[j] = points[j].x();
            fy[j] = points[j].y();
        }
    } else {
        for (int j = 0; j < n; ++j) {
            fx[j] = m_hx[size_t(wrap(j - k, n))];
            fy[j] = m_hy[size_t(wrap(j - k, n))];
        }
    }
    char *empty = m_fittedEmpty.data() + size_t(k) * size_t(m_partition.pieces.size());
    for (const QVector<int> &indices : m_partition.pieces) {
        double twice = 0.0;
        for (int i = 0, size = int(indices.size()); i < size; ++i) {
            const int a = indices[i], b = indices[i + 1 < size ? i + 1 : 0];
            twice += fx[a] * fy[b] - fy[a] * fx[b];
        }
        *empty++ = twice / 2.0 <= 1e-9 * std::abs(m_glyphArea) ? 1 : 0;
    }
    const size_t diagonals = m_diagonals.size();
    double *lines = m_fittedLines.data() + size_t(k) * diagonals * 3;
    for (size_t d = 0; d < diagonals; ++d) {
        const int a = m_diagonals[d].first, b = m_diagonals[d].second;
        const double dx = fx[b] - fx[a], dy = fy[b] - fy[a];
        const double length = std::sqrt(dx * dx + dy * dy);
        if (!(length > m_eps))
            continue; // collapsed: (0, 0, 0) is never crossed
        const double nx = -dy / length, ny = dx / length;
        lines[3 * d] = nx;
        lines[3 * d + 1] = ny;
        lines[3 * d + 2] = nx * fx[a] + ny * fy[a];
    }
}

QPointF MeanValueWarpPlan::warpInPiece(const double *hx, const double *hy, const double *qx, const double *qy,
                                       int size, double px, double py, std::vector<double> &scratch) const
{
    // Hormann–Floater mean value coordinates of p in the hull piece, applied to the region
    // piece's corners (§3.3; meanValueInPiece). The piece's corners come contiguous, gathered once
    // per warp rather than once per point; the rare special cases (p on a corner or an edge)
    // are checked after the fact.
    scratch.resize(size_t(5 * (size + 1)));
    static const MeanValueKernel kernel = bestMeanValueKernel();
    double out[2];
    if (meanValueInPiece(kernel, hx, hy, qx, qy, size, px, py, m_eps, false, scratch.data(), out))
        return {out[0], out[1]};
    double *dx = scratch.data(), *dy = dx + size + 1, *r = dy + size + 1;
    for (int i = 0; i < size; ++i)
        if (r[i] <= m_eps)
            return {qx[i], qy[i]};
    for (int i = 0; i < size; ++i) {
        const int next = i + 1 < size ? i + 1 : 0;
        const double c = dx[i] * dy[i + 1] - dy[i] * dx[i + 1];
        const double dot = dx[i] * dx[i + 1] + dy[i] * dy[i + 1];
        if (dot <= 0.0 && std::abs(c) <= m_eps * (r[i] + r[i + 1])) {
            // On the edge: both pieces map it linearly.
            const double t = r[i] / (r[i] + r[i + 1]);
            return {qx[i] + t * (qx[next] - qx[i]), qy[i] + t * (qy[next] - qy[i])};
        }
    }
    // Not reached (the special cases are those two), but the sum keeps it total.
    meanValueInPiece(kernel, hx, hy, qx, qy, size, px, py, m_eps, true, scratch.data(), out);
    return {out[0], out[1]};
}

stages::WarpOutput MeanValueWarpPlan::warpFitted(int shift, const std::vector<int> *subset) const
{
    ensureTurn(shift);
    const size_t n = size_t(m_n);
    const double *hx = m_fx.data() + size_t(shift) * n, *hy = m_fy.data() + size_t(shift) * n;
    const double *lines = m_fittedLines.data() + size_t(shift) * m_diagonals.size() * 3;
    const double *fit = m_fits.data() + size_t(shift) * 6;
    const char *empty = m_fittedEmpty.data() + size_t(shift) * m_pieces.size();
    std::vector<double> scratch;
    // Each piece's corners on C_i (this shift) and on R_i, contiguous, once per warp.
    const QVector<QVector<int>> &pieces = m_partition.pieces;
    std::vector<size_t> cornerStart(size_t(pieces.size()) + 1, 0);
    for (int p = 0; p < pieces.size(); ++p)
        cornerStart[size_t(p) + 1] = cornerStart[size_t(p)] + size_t(pieces[p].size());
    std::vector<double> corners(4 * cornerStart.back());
    double *cornerHx = corners.data(), *cornerHy = cornerHx + cornerStart.back();
    double *cornerRx = cornerHy + cornerStart.back(), *cornerRy = cornerRx + cornerStart.back();
    for (int p = 0; p < pieces.size(); ++p) {
        size_t at = cornerStart[size_t(p)];
        for (const int v : pieces[p]) {
            cornerHx[at] = hx[v];
            cornerHy[at] = hy[v];
            cornerRx[at] = m_regionSamples[v].x();
            cornerRy[at] = m_regionSamples[v].y();
            ++at;
        }
    }
    // The hull chords (C_i's sample edges a → a + 1), once per warp rather than once per point
    // and chord; which of a piece's edges they are is the plan's (m_chordStart …).
    std::vector<double> chordX(n), chordY(n), chordLength(n);
    for (size_t a = 0; a < n; ++a) {
        const size_t b = (a + 1) % n;
        chordX[a] = hx[b] - hx[a];
        chordY[a] = hy[b] - hy[a];
        chordLength[a] = std::sqrt(chordX[a] * chordX[a] + chordY[a] * chordY[a]);
    }
    // How far C_i reaches beyond its farthest chord (the largest sagitta, over C_i's vertices): a
    // point deeper inside C_i than that cannot lie beyond any chord — the ray from it away from a
    // chord's line leaves C_i no farther out than C_i's farthest vertex — so its chords are not
    // looked at (most points of a glyph, a tenth of a 200-letter pack).
    const int hullSize = int(m_hull.size());
    std::vector<double> hullX(static_cast<size_t>(hullSize)), hullY(static_cast<size_t>(hullSize));
    for (int v = 0; v < hullSize; ++v) {
        hullX[size_t(v)] = m_hull[v].x();
        hullY[size_t(v)] = m_hull[v].y();
    }
    double sagitta = 0.0;
    for (size_t a = 0; a < n; ++a) {
        if (!(chordLength[a] > m_eps))
            continue;
        const double cx = chordX[a], cy = chordY[a], ax = hx[a], ay = hy[a];
        double beyond = 0.0; // the largest −(cross product), divided by the length once
        for (int v = 0; v < hullSize; ++v)
            beyond = std::max(beyond, cy * (hullX[size_t(v)] - ax) - cx * (hullY[size_t(v)] - ay));
        sagitta = std::max(sagitta, beyond / chordLength[a]);
    }
    stages::WarpOutput output;
    output.regionArea = m_regionArea;
    output.folded = m_whole;
    reserveOutput(output, subset != nullptr);
    int piece = 0, contour = 0;
    bool finite = true;
    const int count = subset ? int(subset->size()) : int(m_px.size());
    for (int k = 0; k < count; ++k) {
        const int i = subset ? (*subset)[size_t(k)] : k;
        const double px = m_px[size_t(i)], py = m_py[size_t(i)];
        piece = locateFitted(px, py, piece, lines, empty);
        // A point of C_i between two hull points lies outside their chord, where mean value
        // coordinates extrapolate badly: it goes to the region's chord, where its foot on the
        // hull chord goes (the sliver between chord and hull is flattened onto R_i's boundary).
        // Tested first: such a point needs no mean value coordinates.
        QPointF w;
        bool beyondChord = false;
        if (!(m_hullDepth[size_t(i)] > sagitta)) {
            double worst = -m_eps;
            int edge = -1;
            for (int t = m_chordStart[size_t(piece)]; t < m_chordStart[size_t(piece) + 1]; ++t) {
                const size_t a = size_t(m_chordFrom[size_t(t)]);
                if (!(chordLength[a] > m_eps))
                    continue; // a chord of no length
                const double distance = (chordX[a] * (py - hy[a]) - chordY[a] * (px - hx[a])) / chordLength[a];
                if (distance < worst) {
                    worst = distance;
                    edge = m_chordEdge[size_t(t)];
                }
            }
            if (edge >= 0) {
                const QVector<int> &indices = pieces[piece];
                const int size = int(indices.size());
                const int a = indices[edge], b = indices[edge + 1 < size ? edge + 1 : 0];
                const double ex = hx[b] - hx[a], ey = hy[b] - hy[a];
                const double t = std::clamp(((px - hx[a]) * ex + (py - hy[a]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
                w = m_regionSamples[a] + t * (m_regionSamples[b] - m_regionSamples[a]);
                beyondChord = true;
            }
        }
        if (!beyondChord) {
            const size_t at = cornerStart[size_t(piece)];
            w = warpInPiece(cornerHx + at, cornerHy + at, cornerRx + at, cornerRy + at,
                            int(cornerStart[size_t(piece) + 1] - at), px, py, scratch);
        }
        if (!std::isfinite(w.x()) || !std::isfinite(w.y())) {
            finite = false;
            size_t nearest = 0;
            double best = std::numeric_limits<double>::infinity();
            for (size_t h = 0; h < n; ++h) {
                const double d = (hx[h] - px) * (hx[h] - px) + (hy[h] - py) * (hy[h] - py);
                if (d < best) {
                    best = d;
                    nearest = h;
                }
            }
            w = m_regionSamples[int(nearest)];
        }
        place(output, i, contour, w);
    }
    output.folded = output.folded || !finite;
    blendTowardsFit(output, fit, subset);
    finish(output, subset != nullptr);
    return output;
}

void MeanValueWarpPlan::inscribeFits(double share)
{
    // The outline points, thinned to a few hundred: the share inside is an average.
    const int count = m_contourPoints;
    if (count <= 0 || m_regionMask.isNull())
        return;
    const int step = std::max(1, count / 400);
    const int width = m_regionMask.width(), height = m_regionMask.height();
    const uchar *mask = m_regionMask.constBits();
    const qsizetype stride = m_regionMask.bytesPerLine();
    const AreaMoments glyph = areaMoments(m_hull);
    for (size_t k = 0; k < size_t(m_shifts); ++k) {
        double *fit = m_fits.data() + 6 * k;
        // The glyph's centroid goes to the region's centroid; shrinking keeps it there.
        const double cx = fit[0] * glyph.cx + fit[1] * glyph.cy + fit[4];
        const double cy = fit[2] * glyph.cx + fit[3] * glyph.cy + fit[5];
        auto insideShare = [&](double s) {
            int in = 0, all = 0;
            for (int i = 0; i < count; i += step) {
                const double px = m_px[size_t(i)], py = m_py[size_t(i)];
                const double x = cx + s * (fit[0] * px + fit[1] * py + fit[4] - cx);
                const double y = cy + s * (fit[2] * px + fit[3] * py + fit[5] - cy);
                const QPointF q = m_toMask.map(QPointF(x, y));
                const int ix = int(std::floor(q.x())), iy = int(std::floor(q.y()));
                in += ix >= 0 && iy >= 0 && ix < width && iy < height && mask[iy * stride + ix] > 127;
                ++all;
            }
            return double(in) / std::max(all, 1);
        };
        if (insideShare(1.0) >= share)
            continue;
        double lo = kSmallestInscribedScale, hi = 1.0;
        if (insideShare(lo) >= share) {
            for (int refine = 0; refine < 8; ++refine) {
                const double mid = 0.5 * (lo + hi);
                (insideShare(mid) >= share ? lo : hi) = mid;
            }
        }
        // p ↦ c + s·(M·p + t − c)
        for (int e = 0; e < 4; ++e)
            fit[e] *= lo;
        fit[4] = cx + lo * (fit[4] - cx);
        fit[5] = cy + lo * (fit[5] - cy);
    }
}

void MeanValueWarpPlan::buildInscribed()
{
    // The glyph upright at its own proportions (and made taller, kInscribedAspects: a reader —
    // and OCR — takes a condensed letter far better than an extended one), moved to each of a
    // grid of places in R_i and grown by bisection while all but kInscribedOutside of its outline
    // points stay inside R_i's raster; the largest wins, one shift per aspect.
    const int count = m_contourPoints;
    if (count <= 0 || m_regionMask.isNull() || m_fits.size() < 6)
        return;
    const int step = std::max(1, count / 300);
    const int width = m_regionMask.width(), height = m_regionMask.height();
    const uchar *mask = m_regionMask.constBits();
    const qsizetype stride = m_regionMask.bytesPerLine();
    const QTransform fromMask = m_toMask.inverted();
    const AreaMoments glyph = areaMoments(m_hull);
    // Turn 0's fit gives the reference size: s = 1 is the moment fit's size.
    const double *fit0 = m_fits.data();
    const double unit = std::sqrt(std::abs(fit0[0] * fit0[3] - fit0[1] * fit0[2]));
    if (!(unit > 0.0) || !std::isfinite(unit))
        return;
    std::vector<double> ux, uy; // outline points about the glyph's centroid, at scale 1
    for (int i = 0; i < count; i += step) {
        ux.push_back(unit * (m_px[size_t(i)] - glyph.cx));
        uy.push_back(unit * (m_py[size_t(i)] - glyph.cy));
    }
    // Farthest from the centroid first: a copy that does not fit leaves R_i there first, so
    // fits() below stops after a few points (it counts every point outside, so the order does
    // not change what it answers).
    {
        std::vector<size_t> byRadius(ux.size());
        std::iota(byRadius.begin(), byRadius.end(), size_t(0));
        std::stable_sort(byRadius.begin(), byRadius.end(), [&](size_t a, size_t b) {
            return ux[a] * ux[a] + uy[a] * uy[a] > ux[b] * ux[b] + uy[b] * uy[b];
        });
        std::vector<double> sx(ux.size()), sy(uy.size());
        for (size_t i = 0; i < byRadius.size(); ++i) {
            sx[i] = ux[byRadius[i]];
            sy[i] = uy[byRadius[i]];
        }
        ux.swap(sx);
        uy.swap(sy);
    }
    const int allowed = int(kInscribedOutside * double(ux.size()));
    for (const double aspect : kInscribedAspects) {
        // m_toMask is a scale and a shift: mapped as QTransform::map does it, inline (the
        // copies' search makes ~10^6 of these per candidate).
        const bool scaleOnly = m_toMask.type() <= QTransform::TxScale;
        const double m11 = m_toMask.m11(), m22 = m_toMask.m22(), dx = m_toMask.dx(), dy = m_toMask.dy();
        const size_t points = ux.size();
        auto fits = [&](double cx, double cy, double s) {
            if (scaleOnly)
                return copyFits(ux.data(), uy.data(), points, cx, cy, s, s * aspect, m11, dx, m22, dy, mask, stride,
                                width, height, allowed);
            int outside = 0;
            for (size_t i = 0; i < points; ++i) {
                const QPointF q = m_toMask.map(QPointF(cx + s * ux[i], cy + s * aspect * uy[i]));
                const int ix = int(std::floor(q.x())), iy = int(std::floor(q.y()));
                if (!(ix >= 0 && iy >= 0 && ix < width && iy < height && mask[iy * stride + ix] > 127)
                    && ++outside > allowed)
                    return false;
            }
            return true;
        };
        double best = 0.0, bestX = 0.0, bestY = 0.0;
        // The copy at c, when it fits there at size `least`, grown by bisection between `from`
        // and 1.5; true when it is larger there than the best so far, which it then becomes.
        auto growAt = [&](const QPointF &c, double least, double from, int refinements) {
            if (!fits(c.x(), c.y(), least))
                return false;
            double lo = from, hi = 1.5;
            for (int refine = 0; refine < refinements; ++refine) {
                const double mid = 0.5 * (lo + hi);
                (fits(c.x(), c.y(), mid) ? lo : hi) = mid;
            }
            if (!(lo > best))
                return false;
            best = lo;
            bestX = c.x();
            bestY = c.y();
            return true;
        };
        constexpr int kGrid = 12;
        for (int gy = 0; gy < kGrid; ++gy) {
            for (int gx = 0; gx < kGrid; ++gx) {
                const int mx = int((gx + 0.5) * width / kGrid), my = int((gy + 0.5) * height / kGrid);
                if (mask[my * stride + mx] <= 127)
                    continue;
                growAt(fromMask.map(QPointF(mx + 0.5, my + 0.5)), std::max(best, 1e-3), best, 10);
            }
        }
        // The largest place is rarely a grid point: a pattern search from the best one, the step
        // halved each round, moves the copy while it can grow (issue 13: larger inscribed copies
        // are chosen more often and read better, docs/legibility.md).
        constexpr int kNeighbours[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
        double step = 0.5 * std::max(width, height) / kGrid; // mask cells
        for (int round = 0; round < 5 && best > 0.0; ++round, step *= 0.5) {
            bool moved = true;
            for (int tries = 0; moved && tries < 6; ++tries) {
                moved = false;
                const QPointF at = m_toMask.map(QPointF(bestX, bestY));
                for (const auto &n : kNeighbours)
                    moved = growAt(fromMask.map(QPointF(at.x() + n[0] * step, at.y() + n[1] * step)), best * 1.002, best * 1.002, 8)
                            || moved;
            }
        }
        if (!(best > 0.0))
            continue;
        const double sx = best * unit, sy = best * unit * aspect;
        // p ↦ diag(sx, sy)·(p − g) + c
        m_inscribed.push_back({sx, 0.0, 0.0, sy, bestX - sx * glyph.cx, bestY - sy * glyph.cy});
    }
}

stages::WarpOutput MeanValueWarpPlan::warpInscribed(int which, const std::vector<int> *subset) const
{
    stages::WarpOutput output;
    output.regionArea = m_regionArea;
    reserveOutput(output, false);
    const std::array<double, 6> &a = m_inscribed[size_t(which)];
    int contour = 0;
    const int count = subset ? int(subset->size()) : int(m_px.size());
    for (int k = 0; k < count; ++k) {
        const int i = subset ? (*subset)[size_t(k)] : k;
        const double px = m_px[size_t(i)], py = m_py[size_t(i)];
        const QPointF w(a[0] * px + a[1] * py + a[4], a[2] * px + a[3] * py + a[5]);
        place(output, i, contour, w);
    }
    finish(output);
    return output;
}

CALLIPACK_AVX2_CLONES
void MeanValueWarpPlan::blendTowardsFit(stages::WarpOutput &output, const double *fit, const std::vector<int> *subset) const
{
    // Each point moves from where the warp puts it, w, towards where the moment fit puts it, a,
    // by t ≤ 1 − fill, and only as far as the segment stays inside R_i (bisection on the
    // region's raster): where the fit sticks out of R_i the glyph keeps the warp's shape, and
    // elsewhere it keeps its own instead of being stretched into every lobe. The match points
    // move alike, so that Δ (§3.4) measures the glyph as drawn. (One t for the whole glyph, or
    // t smoothed along the contour, were tried and read much worse: docs/warping-and-matching.md.)
    const double keep = 1.0 - m_fill;
    // How far each point goes: along w → w + keep·(a − w) until it would first leave R_i,
    // marched in steps of about two raster cells and refined by bisection in the last one (a
    // segment may leave R_i and enter it again across a notch; bisection alone could land in
    // either part and shatter the outline). A point the warp put on R_i's boundary counts as
    // inside.
    const double cell = 2.0;  // mask cells
    const int width = m_regionMask.width(), height = m_regionMask.height();
    const uchar *mask = m_regionMask.constBits();
    const qsizetype stride = m_regionMask.bytesPerLine();
    // The march runs in the mask's frame (m_toMask is a scale and a shift), so each test is
    // two multiply-adds and a lookup.
    auto inside = [&](double x, double y) {
        const int ix = int(std::floor(x)), iy = int(std::floor(y));
        return ix >= 0 && iy >= 0 && ix < width && iy < height && mask[iy * stride + ix] > 127;
    };
    // m_toMask is a scale and a shift: mapped as QTransform::map does it, inline (twice per
    // point of every scoring warp).
    const bool scaleOnly = m_toMask.type() <= QTransform::TxScale;
    const double m11 = m_toMask.m11(), m22 = m_toMask.m22(), dx = m_toMask.dx(), dy = m_toMask.dy();
    auto toMask = [&](const QPointF &p) {
        return scaleOnly ? QPointF(m11 * p.x() + dx, m22 * p.y() + dy) : m_toMask.map(p);
    };
    auto blended = [&](const QPointF &w, const QPointF &a) {
        const QPointF d = keep * (a - w);
        const QPointF q0 = toMask(w);
        const QPointF qd = toMask(w + d) - q0;
        // √(x² + y²) rather than std::hypot (5 % of a re-match), unless it lies so near a
        // whole number of steps that the two could round to different counts.
        double length = std::sqrt(qd.x() * qd.x() + qd.y() * qd.y());
        if (!std::isfinite(length) || std::abs(length / cell - std::round(length / cell)) < 1e-9 * (1.0 + length))
            length = std::hypot(qd.x(), qd.y());
        const int steps = std::max(1, int(std::ceil(length / cell)));
        double lo = 0.0;
        for (int step = 1; step <= steps; ++step) {
            const double t = double(step) / steps;
            if (!inside(q0.x() + t * qd.x(), q0.y() + t * qd.y())) {
                double hi = t;
                for (int refine = 0; refine < 5; ++refine) {
                    const double mid = 0.5 * (lo + hi);
                    (inside(q0.x() + mid * qd.x(), q0.y() + mid * qd.y()) ? lo : hi) = mid;
                }
                return w + lo * d;
            }
            lo = t;
        }
        return w + d;
    };
    auto fitted = [&](size_t i) {
        const double px = m_px[i], py = m_py[i];
        return QPointF(fit[0] * px + fit[1] * py + fit[4], fit[2] * px + fit[3] * py + fit[5]);
    };
    size_t k = 0; // the outline's points are the first ones of `subset`, when there is one
    for (QPolygonF &contour : output.outline)
        for (QPointF &w : contour) {
            w = blended(w, fitted(subset ? size_t((*subset)[k]) : k));
            ++k;
        }
    // … then the match points (with a subset, those of them it holds).
    for (int j = 0; j < int(output.warpedPoints.size()); ++j) {
        QPointF &w = output.warpedPoints[j];
        w = blended(w, fitted(subset ? size_t((*subset)[k + size_t(j)]) : size_t(m_contourPoints + j)));
    }
}

} // namespace callipack::warp
