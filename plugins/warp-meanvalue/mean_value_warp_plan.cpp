// SPDX-License-Identifier: GPL-3.0-or-later
#include "mean_value_warp_plan.h"

#include "fitted_correspondence.h"
#include "warp_geometry.h"

#include <callipack/geometry/path_utils.h>

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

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

int wrap(int index, int n)
{
    index %= n;
    return index < 0 ? index + n : index;
}

struct Sums {
    double w = 0.0, x = 0.0, y = 0.0;
};

/// Σ w_h, Σ w_h·rx_h, Σ w_h·ry_h over h0 ≤ h < h1 with w_h = (tan_{h−1} + tan_h)·invR_h: the
/// mean value weights of a run of hull samples between two hull sample edges. The hot loop of
/// warp(); built for AVX2 as well where the compiler can dispatch at run time.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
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

/// wrap() for an index in [−n, 2n).
inline int wrapOnce(int index, int n)
{
    return index < 0 ? index + n : (index >= n ? index - n : index);
}

} // namespace

MeanValueWarpPlan::MeanValueWarpPlan(const stages::WarpInput &input, const PlanOptions &options)
{
    m_n = input.samples;
    if (m_n < 3 || m_n > 100000)
        throw StageError(QStringLiteral("warp-meanvalue: the number of samples must be between 3 "
                                        "and 100000, not %1").arg(m_n));
    if (options.matchPoints < 1)
        throw StageError(QStringLiteral("warp-meanvalue: \"matchPoints\" must be at least 1, not %1")
                             .arg(options.matchPoints));
    if (!(options.maxEdgeFraction > 0.0) || !std::isfinite(options.maxEdgeFraction))
        throw StageError(QStringLiteral("warp-meanvalue: \"maxEdge\" must be a positive number"));
    if (!(options.smoothingFraction >= 0.0) || !std::isfinite(options.smoothingFraction))
        throw StageError(QStringLiteral("warp-meanvalue: \"smoothing\" must be 0 or more"));

    // The glyph: its contours without repeated points, and its convex hull C_i.
    QPolygonF allGlyphPoints;
    for (const QPolygonF &contour : input.glyph) {
        if (!isFinite(contour))
            throw StageError(QStringLiteral("warp-meanvalue: the glyph has non-finite coordinates"));
        allGlyphPoints += contour;
    }
    const double glyphTolerance = 1e-12 * diagonal(allGlyphPoints);
    QVector<QPolygonF> contours;
    for (const QPolygonF &contour : input.glyph) {
        const QPolygonF clean = withoutDuplicates(contour, glyphTolerance);
        if (clean.size() >= 3)
            contours.append(clean);
    }
    if (contours.isEmpty())
        throw StageError(QStringLiteral("warp-meanvalue: the glyph is empty (no contour has 3 "
                                        "distinct points)"));
    m_hull = convexHull(contours);
    const double hullDiagonal = diagonal(m_hull);
    if (m_hull.size() < 3 || !(geometry::signedArea(m_hull) > 1e-12 * hullDiagonal * hullDiagonal))
        throw StageError(QStringLiteral("warp-meanvalue: the glyph has no area (its points are "
                                        "collinear)"));
    m_eps = 1e-9 * hullDiagonal;

    // The region R_i, positively oriented.
    if (!isFinite(input.region))
        throw StageError(QStringLiteral("warp-meanvalue: the region has non-finite coordinates"));
    QPolygonF region = withoutDuplicates(input.region, 1e-9 * std::max(1.0, diagonal(input.region)));
    if (region.size() < 3)
        throw StageError(QStringLiteral("warp-meanvalue: the region is too thin to sample: it has "
                                        "%1 distinct points, at least 3 are needed")
                             .arg(region.size()));
    double area = geometry::signedArea(region);
    if (area < 0.0) {
        std::reverse(region.begin(), region.end());
        area = -area;
    }
    if (!(area >= 1.0))
        throw StageError(QStringLiteral("warp-meanvalue: the region is too thin to sample: its area "
                                        "is %1 px², at least 1 px² is needed")
                             .arg(area, 0, 'g', 3));
    m_regionArea = area;

    // §3.3: "we place the same number of sample points evenly around both C_i and R_i".
    m_hullSamples = sampleByArcLength(m_hull, m_n, topmostVertex(m_hull, m_eps));
    m_regionSamples = sampleByArcLength(region, m_n, topmostVertex(region, 1e-9 * diagonal(region)));
    m_hx.resize(size_t(m_n));
    m_hy.resize(size_t(m_n));
    m_rx.resize(size_t(2 * m_n));
    m_ry.resize(size_t(2 * m_n));
    for (int j = 0; j < m_n; ++j) {
        m_hx[size_t(j)] = m_hullSamples[j].x();
        m_hy[size_t(j)] = m_hullSamples[j].y();
        m_rx[size_t(j)] = m_rx[size_t(j + m_n)] = m_regionSamples[j].x();
        m_ry[size_t(j)] = m_ry[size_t(j + m_n)] = m_regionSamples[j].y();
    }

    // §3.3: "we partition R_i into convex pieces using the approximation algorithm of Greene".
    m_partition = convexPartition(m_regionSamples);
    m_whole = m_partition.method == ConvexPartition::Method::Whole;
    buildPieces();
    m_shifts = m_n;
    if (options.fitted)
        buildFitted(options.maxStretch, options.maxTurn);
    else
        buildShifts();
    m_fill = options.fill;
    if (options.fitted) {
        const QRectF box = region.boundingRect();
        // At least one cell per container pixel (thin subregions are a few pixels wide).
        const double scale = std::clamp(256.0 / std::max(1.0, std::max(box.width(), box.height())), 1.0, 8.0);
        m_toMask = QTransform::fromTranslate(-box.left(), -box.top()) * QTransform::fromScale(scale, scale);
        m_regionMask = QImage(int(std::ceil(box.width() * scale)) + 1, int(std::ceil(box.height() * scale)) + 1,
                              QImage::Format_Grayscale8);
        m_regionMask.fill(0);
        QPainter painter(&m_regionMask);
        painter.setTransform(m_toMask);
        QPainterPath inside;
        inside.setFillRule(Qt::OddEvenFill);
        for (const QPolygonF &contour : input.regionContours)
            if (contour.size() >= 3 && isFinite(contour))
                inside.addPolygon(contour), inside.closeSubpath();
        if (inside.isEmpty())
            inside.addPolygon(region);
        painter.fillPath(inside, Qt::white);
        // Dilated by about one cell, so that a point the warp put on R_i's boundary counts as
        // inside (the host cuts the final outline at the subregion's exact boundary).
        painter.strokePath(inside, QPen(Qt::white, 2.0 / scale));
    }

    // §3.3: the outlines "are approximated by piecewise-linear paths"; long straight edges are
    // split so that they bend with the warp instead of staying straight chords.
    const QVector<QPolygonF> dense = densified(contours, options.maxEdgeFraction * hullDiagonal);
    const QPolygonF matchPoints = options.explicitMatchPoints.isEmpty()
        ? pointsAlongContours(contours, options.matchPoints)
        : options.explicitMatchPoints;
    preparePoints(dense, matchPoints);
    if (options.smoothingFraction > 0.0 && !options.fitted) // the fitted blend replaces it
        prepareSmoothing(dense, options.smoothingFraction * hullDiagonal);
    if (options.fitted && options.inscribe > 0.0)
        inscribeFits(options.inscribe);
    if (options.fitted)
        buildInscribed();

    const QVector<int> depths = geometry::nestingDepths(dense);
    for (int c = 0; c < int(dense.size()); ++c) {
        const double orientation = geometry::signedArea(dense[c]) >= 0.0 ? 1.0 : -1.0;
        m_contourSign.push_back(depths[c] % 2 == 0 ? orientation : -orientation);
        m_contourIsInk.push_back(depths[c] % 2 == 0 ? 1 : 0);
    }
    if (options.fitted && options.scoringStride > 1)
        prepareScoring(dense, options.scoringStride);
    m_coarseTurns = options.fitted && options.coarseTurns;
}

void MeanValueWarpPlan::prepareScoring(const QVector<QPolygonF> &contours, int stride)
{
    // Every stride-th point of each contour, a contour of fewer than 4 · stride points whole;
    // the area lost to the thinned contour's chords, as a ratio of the unwarped areas, is put
    // back after the warp (a smooth warp scales both alike).
    int begin = 0;
    for (int c = 0; c < int(contours.size()); ++c) {
        const int end = m_contourEnd[size_t(c)];
        const int step = end - begin < 4 * stride ? 1 : stride;
        QPolygonF thinned;
        for (int i = begin; i < end; i += step) {
            m_scoringPoints.push_back(i);
            thinned.append(QPointF(m_px[size_t(i)], m_py[size_t(i)]));
        }
        const double full = geometry::signedArea(contours[c]);
        const double thin = geometry::signedArea(thinned);
        const double ratio = std::abs(thin) > 1e-9 * std::abs(full) ? full / thin : 1.0;
        m_areaCorrection.push_back(std::isfinite(ratio) && ratio > 0.5 && ratio < 2.0 ? ratio : 1.0);
        begin = end;
    }
    for (int i = m_contourPoints; i < int(m_px.size()); ++i)
        m_scoringPoints.push_back(i);
}

std::vector<int> MeanValueWarpPlan::shiftOrder() const
{
    std::vector<int> order;
    if (!m_coarseTurns || m_fx.empty())
        return order;
    for (int k = m_positive + 1; k < m_shifts; ++k) // −2π(m_shifts − k)/n, ascending
        order.push_back(k);
    for (int k = 0; k <= m_positive && k < m_shifts; ++k)
        order.push_back(k);
    return order;
}

stages::WarpOutput MeanValueWarpPlan::warpForScoring(int shift) const
{
    if (m_scoringPoints.empty() || m_fx.empty() || shift < 0 || shift >= m_shifts)
        return warp(shift);
    return warpFitted(shift, &m_scoringPoints);
}

void MeanValueWarpPlan::buildPieces()
{
    const int n = m_n;
    // Diagonal (u, v), u < v → its index and the pieces along it.
    std::map<std::pair<int, int>, int> diagonalIndex;
    std::vector<std::vector<int>> edgesOfDiagonal;
    for (const QVector<int> &indices : m_partition.pieces) {
        Piece piece;
        piece.chainBegin = int(m_chains.size());
        const int size = int(indices.size());
        if (size >= n) { // the whole sample polygon
            piece.closed = true;
            m_chains.push_back({0, n, n - 1});
            m_edges.push_back({});
            piece.chainEnd = int(m_chains.size());
            m_pieces.push_back(piece);
            continue;
        }
        // Start at a vertex whose predecessor in the piece is not its predecessor on R_i.
        int start = 0;
        while (start < size && indices[wrap(start - 1, size)] == wrap(indices[start] - 1, n))
            ++start;
        std::vector<Chain> chains;
        for (int i = 0; i < size; ++i) {
            const int v = indices[(start + i) % size];
            if (!chains.empty() && wrap(chains.back().last + 1, n) == v) {
                ++chains.back().length;
                chains.back().last = v;
            } else {
                chains.push_back({v, 1, v});
            }
        }
        for (size_t c = 0; c < chains.size(); ++c) {
            const int u = chains[c].last;
            const int v = chains[(c + 1) % chains.size()].first;
            const std::pair<int, int> key(std::min(u, v), std::max(u, v));
            auto found = diagonalIndex.find(key);
            if (found == diagonalIndex.end()) {
                found = diagonalIndex.emplace(key, int(m_diagonals.size())).first;
                m_diagonals.emplace_back(u, v);
                edgesOfDiagonal.emplace_back();
            }
            Edge edge;
            edge.diagonal = found->second;
            edge.side = m_diagonals[size_t(found->second)].first == u ? 1.0 : -1.0;
            edgesOfDiagonal[size_t(found->second)].push_back(int(m_edges.size()));
            m_chains.push_back(chains[c]);
            m_edges.push_back(edge);
        }
        piece.chainEnd = int(m_chains.size());
        m_pieces.push_back(piece);
    }
    // Each diagonal separates two pieces; a lone one (never for a valid partition) is a wall.
    std::vector<int> pieceOfEdge(m_edges.size(), -1);
    for (size_t p = 0; p < m_pieces.size(); ++p)
        for (int e = m_pieces[p].chainBegin; e < m_pieces[p].chainEnd; ++e)
            pieceOfEdge[size_t(e)] = int(p);
    for (const std::vector<int> &edges : edgesOfDiagonal)
        if (edges.size() == 2) {
            m_edges[size_t(edges[0])].neighbour = pieceOfEdge[size_t(edges[1])];
            m_edges[size_t(edges[1])].neighbour = pieceOfEdge[size_t(edges[0])];
        }
}

void MeanValueWarpPlan::buildShifts()
{
    const int n = m_n;
    const size_t diagonals = m_diagonals.size();
    m_lines.assign(size_t(n) * diagonals * 3, 0.0);
    m_degenerate.assign(size_t(n), 0);
    const double hullArea = geometry::signedArea(m_hullSamples);
    const double regionArea = std::abs(geometry::signedArea(m_regionSamples));
    std::vector<double> regionShare;
    for (int p = 0; p < int(m_pieces.size()); ++p)
        regionShare.push_back(std::abs(geometry::signedArea(regionPiece(p))) / regionArea);

    for (int k = 0; k < n; ++k) {
        double *lines = m_lines.data() + size_t(k) * diagonals * 3;
        for (size_t d = 0; d < diagonals; ++d) {
            // The diagonal u → v of R_i joins hull samples u − k → v − k.
            const int a = wrap(m_diagonals[d].first - k, n);
            const int b = wrap(m_diagonals[d].second - k, n);
            const double dx = m_hx[size_t(b)] - m_hx[size_t(a)];
            const double dy = m_hy[size_t(b)] - m_hy[size_t(a)];
            const double length = std::sqrt(dx * dx + dy * dy);
            // Unit normal to the left (the inside of a positively oriented piece running a → b).
            const double nx = -dy / length, ny = dx / length;
            lines[3 * d] = nx;
            lines[3 * d + 1] = ny;
            lines[3 * d + 2] = nx * m_hx[size_t(a)] + ny * m_hy[size_t(a)];
        }
        if (m_whole)
            continue;
        for (int p = 0; p < int(m_pieces.size()); ++p) {
            // A region piece of some size (1 % of R_i or more) whose hull piece has collapsed
            // onto a straight stretch of C_i: the glyph leaves a hole there. Small ears near
            // reflex corners collapse often and harmlessly; they do not count.
            const QVector<int> &indices = m_partition.pieces[p];
            double twice = 0.0;
            for (int i = 0, size = int(indices.size()); i < size; ++i) {
                const size_t a = size_t(wrapOnce(indices[i] - k, n));
                const size_t b = size_t(wrapOnce(indices[i + 1 < size ? i + 1 : 0] - k, n));
                twice += m_hx[a] * m_hy[b] - m_hy[a] * m_hx[b];
            }
            const double share = twice / 2.0 / hullArea;
            if (regionShare[size_t(p)] >= 0.01 && share < 1e-3 * regionShare[size_t(p)])
                m_degenerate[size_t(k)] = 1;
        }
    }
}

void MeanValueWarpPlan::preparePoints(const QVector<QPolygonF> &contours,
                                      const QPolygonF &matchPoints)
{
    for (const QPolygonF &contour : contours) {
        for (const QPointF &p : contour) {
            m_px.push_back(p.x());
            m_py.push_back(p.y());
        }
        m_contourEnd.push_back(int(m_px.size()));
    }
    m_contourPoints = int(m_px.size());
    for (const QPointF &p : matchPoints) {
        m_px.push_back(p.x());
        m_py.push_back(p.y());
    }
    if (!m_fx.empty())
        return; // the fitted warp computes its weights per piece and shift (warpFitted)

    const int n = m_n;
    const size_t count = m_px.size();
    m_boundaryEdge.assign(count, -1);
    m_boundaryT.assign(count, 0.0);
    m_interior.assign(count, -1);
    std::vector<double> invLength(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
        const double ex = m_hx[size_t((j + 1) % n)] - m_hx[size_t(j)];
        const double ey = m_hy[size_t((j + 1) % n)] - m_hy[size_t(j)];
        invLength[size_t(j)] = 1.0 / std::sqrt(ex * ex + ey * ey); // samples are distinct
    }
    const size_t tanStride = size_t(n + 1), invStride = size_t(n);
    m_tan.reserve(count * tanStride);
    m_invR.reserve(count * invStride);
    std::vector<double> dx(size_t(n) + 1), dy(size_t(n) + 1), r(size_t(n) + 1);
    std::vector<double> cross(static_cast<size_t>(n)), dot(static_cast<size_t>(n));
    std::vector<double> tan(tanStride), invR(invStride);
    int rows = 0;
    for (size_t i = 0; i < count; ++i) {
        const double px = m_px[i], py = m_py[i];
        // (Plain loops over arrays, so that they vectorise.)
        for (int j = 0; j < n; ++j) {
            dx[size_t(j)] = m_hx[size_t(j)] - px;
            dy[size_t(j)] = m_hy[size_t(j)] - py;
        }
        dx[size_t(n)] = dx[0];
        dy[size_t(n)] = dy[0];
        for (int j = 0; j <= n; ++j)
            r[size_t(j)] = std::sqrt(dx[size_t(j)] * dx[size_t(j)] + dy[size_t(j)] * dy[size_t(j)]);
        for (int j = 0; j < n; ++j) {
            cross[size_t(j)] = dx[size_t(j)] * dy[size_t(j) + 1] - dy[size_t(j)] * dx[size_t(j) + 1];
            dot[size_t(j)] = dx[size_t(j)] * dx[size_t(j) + 1] + dy[size_t(j)] * dy[size_t(j) + 1];
        }
        bool boundary = false;
        for (int j = 0; j < n; ++j) {
            const size_t s = size_t(j);
            if (r[s] <= m_eps) { // on hull sample j
                m_boundaryEdge[i] = j;
                m_boundaryT[i] = 0.0;
                boundary = true;
                break;
            }
            if (std::abs(cross[s]) * invLength[s] <= m_eps && dot[s] <= 0.0) {
                // On the edge j → j+1, between its ends: every shift maps it linearly onto
                // R_i's edge, and the weights would divide by zero here.
                m_boundaryEdge[i] = j;
                m_boundaryT[i] = std::clamp(r[s] / (r[s] + r[s + 1]), 0.0, 1.0);
                boundary = true;
                break;
            }
        }
        if (boundary)
            continue;
        // §3.3 with Hormann & Floater's weights: tan(α_j/2) of each edge j → j+1 seen from p
        // (tanHalfAngle()'s two forms) and 1/r_j, the parts of every shift's weights that do not
        // depend on the shift. Inside, or just outside where the hull bulges out between two
        // samples: there the piece's coordinates extrapolate, which keeps linear precision.
        for (int j = 0; j < n; ++j) {
            const size_t s = size_t(j);
            const double rr = r[s] * r[s + 1];
            const bool acute = dot[s] > 0.0;
            tan[s + 1] = (acute ? cross[s] : rr - dot[s]) / (acute ? rr + dot[s] : cross[s]);
            invR[s] = 1.0 / r[s];
        }
        tan[0] = tan[size_t(n)]; // edge −1 ≡ edge n − 1
        m_interior[i] = rows++;
        m_tan.insert(m_tan.end(), tan.cbegin(), tan.cend());
        m_invR.insert(m_invR.end(), invR.cbegin(), invR.cend());
    }
}

void MeanValueWarpPlan::prepareSmoothing(const QVector<QPolygonF> &contours, double sigma)
{
    // Gaussian weights over the arc length s of the original contour, truncated at 3σ and
    // normalised per point; a contour shorter than the window wraps round (each neighbour
    // counted once per side). Points on C_i keep their own displacement only.
    m_smoothBegin.assign(1, 0);
    int offset = 0;
    for (const QPolygonF &contour : contours) {
        const int size = int(contour.size());
        std::vector<double> s(size_t(size) + 1, 0.0);
        for (int i = 0; i < size; ++i)
            s[size_t(i) + 1] = s[size_t(i)] + QLineF(contour[i], contour[(i + 1) % size]).length();
        const double length = s[size_t(size)];
        const double reach = std::min(3.0 * sigma, 0.5 * length);
        for (int i = 0; i < size; ++i) {
            const int self = offset + i;
            if (m_boundaryEdge[size_t(self)] >= 0 || !(reach > 0.0)) {
                m_smoothIndex.push_back(self);
                m_smoothWeight.push_back(1.0);
                m_smoothBegin.push_back(int(m_smoothIndex.size()));
                continue;
            }
            const size_t begin = m_smoothWeight.size();
            double total = 0.0;
            auto add = [&](int j, double distance) {
                const double w = std::exp(-0.5 * (distance / sigma) * (distance / sigma));
                m_smoothIndex.push_back(offset + j);
                m_smoothWeight.push_back(w);
                total += w;
            };
            add(i, 0.0);
            for (int step = 1; step < size; ++step) { // forwards
                const int j = (i + step) % size;
                const double d = j > i ? s[size_t(j)] - s[size_t(i)] : length - s[size_t(i)] + s[size_t(j)];
                if (d > reach)
                    break;
                add(j, d);
            }
            for (int step = 1; step < size; ++step) { // backwards
                const int j = wrap(i - step, size);
                const double d = j < i ? s[size_t(i)] - s[size_t(j)] : length - s[size_t(j)] + s[size_t(i)];
                if (d >= reach)
                    break;
                add(j, d);
            }
            for (size_t t = begin; t < m_smoothWeight.size(); ++t)
                m_smoothWeight[t] /= total;
            m_smoothBegin.push_back(int(m_smoothIndex.size()));
        }
        offset += size;
    }
}

QPolygonF MeanValueWarpPlan::regionPiece(int piece) const
{
    QPolygonF polygon;
    for (const int v : m_partition.pieces.at(piece))
        polygon.append(m_regionSamples[v]);
    return polygon;
}

QPolygonF MeanValueWarpPlan::hullPiece(int piece, int shift) const
{
    QPolygonF polygon;
    if (!m_fx.empty()) {
        const size_t offset = size_t(shift) * size_t(m_n);
        for (const int v : m_partition.pieces.at(piece))
            polygon.append(QPointF(m_fx[offset + size_t(v)], m_fy[offset + size_t(v)]));
        return polygon;
    }
    for (const int v : m_partition.pieces.at(piece))
        polygon.append(m_hullSamples[wrap(v - shift, m_n)]);
    return polygon;
}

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
    output.outline.resize(int(m_contourEnd.size()));
    for (int c = 0; c < int(m_contourEnd.size()); ++c)
        output.outline[c].reserve(m_contourEnd[size_t(c)] - (c > 0 ? m_contourEnd[size_t(c - 1)] : 0));
    output.sourcePoints.reserve(int(m_px.size()) - m_contourPoints);
    output.warpedPoints.reserve(int(m_px.size()) - m_contourPoints);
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
        if (i < m_contourPoints) {
            while (i >= m_contourEnd[size_t(contour)])
                ++contour;
            output.outline[contour].append(w);
        } else {
            output.sourcePoints.append(QPointF(m_px[size_t(i)], m_py[size_t(i)]));
            output.warpedPoints.append(w);
        }
    }

    output.folded = output.folded || !finite;
    finish(output);
    return output;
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

void MeanValueWarpPlan::buildFitted(double maxStretch, double maxTurn)
{
    // Shift k turns the glyph by θ_k = 2πk/n (k > n/2: negative), fits the moments, and carries
    // every region sample back onto C_i radially (fitted_correspondence.h). A shift for which
    // that fails keeps the paper's cyclic-shift hull samples.
    const int n = m_n;
    const AreaMoments glyph = areaMoments(m_hull);
    const AreaMoments region = areaMoments(m_regionSamples);
    const QPointF centre(glyph.cx, glyph.cy);
    // Shifts 0 … turns turn by +2πk/n, the rest by −2π(m_shifts − k)/n.
    const int turns = int(std::floor(std::max(0.0, maxTurn) / (2.0 * 3.14159265358979323846 / n) + 1e-9));
    m_shifts = std::min(n, 2 * turns + 1);
    const int positive = m_shifts == n ? n / 2 : turns;
    m_positive = positive;
    m_fx.resize(size_t(m_shifts) * size_t(n));
    m_fy.resize(size_t(m_shifts) * size_t(n));
    const size_t diagonals = m_diagonals.size();
    m_fittedLines.assign(size_t(m_shifts) * diagonals * 3, 0.0);
    m_degenerate.assign(size_t(m_shifts), 0); // collapsed hull pieces are expected here
    QPolygonF points;
    for (int k = 0; k < m_shifts; ++k) {
        const double theta = 2.0 * 3.14159265358979323846 * (k <= positive ? k : k - m_shifts) / n;
        const AffineFit fit = momentFit(glyph, region, theta, maxStretch);
        const QPointF t = fit.map(QPointF(0.0, 0.0));
        m_fits.insert(m_fits.end(), {fit.m00, fit.m01, fit.m10, fit.m11, t.x(), t.y()});
        double *fx = m_fx.data() + size_t(k) * size_t(n);
        double *fy = m_fy.data() + size_t(k) * size_t(n);
        if (radialCorrespondence(m_hull, centre, m_regionSamples, fit, &points)) {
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
        for (const QVector<int> &indices : m_partition.pieces) {
            double twice = 0.0;
            for (int i = 0, size = int(indices.size()); i < size; ++i) {
                const int a = indices[i], b = indices[i + 1 < size ? i + 1 : 0];
                twice += fx[a] * fy[b] - fy[a] * fx[b];
            }
            m_fittedEmpty.push_back(twice / 2.0 <= 1e-9 * std::abs(glyph.area) ? 1 : 0);
        }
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
}

QPointF MeanValueWarpPlan::warpInPiece(int piece, const double *hx, const double *hy, double px,
                                       double py, std::vector<double> &scratch) const
{
    // Hormann–Floater mean value coordinates of p in the hull piece, applied to the region
    // piece's corners (§3.3). Written as plain loops over arrays so that they vectorise; the
    // rare special cases (p on a corner or an edge) are checked after the fact.
    const QVector<int> &indices = m_partition.pieces.at(piece);
    const int size = int(indices.size());
    scratch.resize(size_t(7 * (size + 1)));
    double *dx = scratch.data(), *dy = dx + size + 1, *r = dy + size + 1, *tan = r + size + 1;
    double *qx = tan + size + 1, *qy = qx + size + 1, *cross = qy + size + 1;
    for (int i = 0; i < size; ++i) {
        const int v = indices[i];
        dx[i] = hx[v] - px;
        dy[i] = hy[v] - py;
        qx[i] = m_regionSamples[v].x();
        qy[i] = m_regionSamples[v].y();
    }
    dx[size] = dx[0];
    dy[size] = dy[0];
    for (int i = 0; i <= size; ++i)
        r[i] = std::sqrt(dx[i] * dx[i] + dy[i] * dy[i]);
    bool special = false;
    for (int i = 0; i < size; ++i) {
        const double c = dx[i] * dy[i + 1] - dy[i] * dx[i + 1];
        const double dot = dx[i] * dx[i + 1] + dy[i] * dy[i + 1];
        const double rr = r[i] * r[i + 1];
        cross[i] = c;
        tan[i] = dot > 0.0 ? c / (rr + dot) : (rr - dot) / c; // tanHalfAngle()
        special = special || r[i] <= m_eps || (dot <= 0.0 && std::abs(c) <= m_eps * (r[i] + r[i + 1]));
    }
    if (special) {
        for (int i = 0; i < size; ++i)
            if (r[i] <= m_eps)
                return {qx[i], qy[i]};
        for (int i = 0; i < size; ++i) {
            const int next = i + 1 < size ? i + 1 : 0;
            const double dot = dx[i] * dx[i + 1] + dy[i] * dy[i + 1];
            if (dot <= 0.0 && std::abs(cross[i]) <= m_eps * (r[i] + r[i + 1])) {
                // On the edge: both pieces map it linearly.
                const double t = r[i] / (r[i] + r[i + 1]);
                return {qx[i] + t * (qx[next] - qx[i]), qy[i] + t * (qy[next] - qy[i])};
            }
        }
    }
    double sw = 0.0, sx = 0.0, sy = 0.0;
    const double last = tan[size - 1];
    sw = (last + tan[0]) / r[0];
    sx = sw * qx[0];
    sy = sw * qy[0];
    for (int i = 1; i < size; ++i) {
        const double w = (tan[i - 1] + tan[i]) / r[i];
        sw += w;
        sx += w * qx[i];
        sy += w * qy[i];
    }
    return {sx / sw, sy / sw};
}

stages::WarpOutput MeanValueWarpPlan::warpFitted(int shift, const std::vector<int> *subset) const
{
    const size_t n = size_t(m_n);
    const double *hx = m_fx.data() + size_t(shift) * n, *hy = m_fy.data() + size_t(shift) * n;
    const double *lines = m_fittedLines.data() + size_t(shift) * m_diagonals.size() * 3;
    const double *fit = m_fits.data() + size_t(shift) * 6;
    const char *empty = m_fittedEmpty.data() + size_t(shift) * m_pieces.size();
    std::vector<double> scratch;
    // The hull chords' lengths, once per warp rather than once per point and chord.
    std::vector<double> chordLength(n);
    for (size_t a = 0; a < n; ++a) {
        const size_t b = (a + 1) % n;
        const double ex = hx[b] - hx[a], ey = hy[b] - hy[a];
        chordLength[a] = std::sqrt(ex * ex + ey * ey);
    }
    stages::WarpOutput output;
    output.regionArea = m_regionArea;
    output.folded = m_whole;
    output.outline.resize(int(m_contourEnd.size()));
    int piece = 0, contour = 0;
    bool finite = true;
    const int count = subset ? int(subset->size()) : int(m_px.size());
    for (int k = 0; k < count; ++k) {
        const int i = subset ? (*subset)[size_t(k)] : k;
        const double px = m_px[size_t(i)], py = m_py[size_t(i)];
        piece = locateFitted(px, py, piece, lines, empty);
        QPointF w = warpInPiece(piece, hx, hy, px, py, scratch);
        // A point of C_i between two hull points lies outside their chord, where mean value
        // coordinates extrapolate badly: it goes to the region's chord, where its foot on the
        // hull chord goes (the sliver between chord and hull is flattened onto R_i's boundary).
        {
            const QVector<int> &indices = m_partition.pieces.at(piece);
            const int size = int(indices.size());
            double worst = -m_eps;
            int edge = -1;
            for (int e = 0; e < size; ++e) {
                const int a = indices[e], b = indices[e + 1 < size ? e + 1 : 0];
                if (b != (a + 1) % m_n)
                    continue; // a diagonal
                const double ex = hx[b] - hx[a], ey = hy[b] - hy[a];
                const double length = chordLength[size_t(a)];
                if (!(length > m_eps))
                    continue;
                const double distance = (ex * (py - hy[a]) - ey * (px - hx[a])) / length;
                if (distance < worst) {
                    worst = distance;
                    edge = e;
                }
            }
            if (edge >= 0) {
                const int a = indices[edge], b = indices[edge + 1 < size ? edge + 1 : 0];
                const double ex = hx[b] - hx[a], ey = hy[b] - hy[a];
                const double t = std::clamp(((px - hx[a]) * ex + (py - hy[a]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
                w = m_regionSamples[a] + t * (m_regionSamples[b] - m_regionSamples[a]);
            }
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
        if (i < m_contourPoints) {
            while (i >= m_contourEnd[size_t(contour)])
                ++contour;
            output.outline[contour].append(w);
        } else {
            output.sourcePoints.append(QPointF(px, py));
            output.warpedPoints.append(w);
        }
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
    const int allowed = int(kInscribedOutside * double(ux.size()));
    for (const double aspect : kInscribedAspects) {
        auto fits = [&](double cx, double cy, double s) {
            int outside = 0;
            for (size_t i = 0; i < ux.size(); ++i) {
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

stages::WarpOutput MeanValueWarpPlan::warpInscribed(int which) const
{
    stages::WarpOutput output;
    output.regionArea = m_regionArea;
    output.outline.resize(int(m_contourEnd.size()));
    const std::array<double, 6> &a = m_inscribed[size_t(which)];
    int contour = 0;
    for (int i = 0; i < int(m_px.size()); ++i) {
        const double px = m_px[size_t(i)], py = m_py[size_t(i)];
        const QPointF w(a[0] * px + a[1] * py + a[4], a[2] * px + a[3] * py + a[5]);
        if (i < m_contourPoints) {
            while (i >= m_contourEnd[size_t(contour)])
                ++contour;
            output.outline[contour].append(w);
        } else {
            output.sourcePoints.append(QPointF(px, py));
            output.warpedPoints.append(w);
        }
    }
    finish(output);
    return output;
}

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
    auto blended = [&](const QPointF &w, const QPointF &a) {
        const QPointF d = keep * (a - w);
        const QPointF q0 = m_toMask.map(w);
        const QPointF qd = m_toMask.map(w + d) - q0;
        const double length = std::hypot(qd.x(), qd.y());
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
    for (int j = 0; j < int(output.warpedPoints.size()); ++j) {
        QPointF &w = output.warpedPoints[j];
        w = blended(w, fitted(size_t(m_contourPoints + j)));
    }
}

} // namespace callipack::warp
