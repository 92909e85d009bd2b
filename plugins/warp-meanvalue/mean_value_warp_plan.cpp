// SPDX-License-Identifier: GPL-3.0-or-later
// The mean value warp's plan (§3.3), what is built once per region and glyph: the hull and the
// region sampled, the convex pieces carried onto the hull, the cyclic shifts, the glyph's points
// and their smoothing. The warp itself is mean_value_warp_plan_warp.cpp; the fitted
// correspondence and the inscribed copies (beyond the paper) mean_value_warp_plan_fitted.cpp.
#include "mean_value_warp_plan.h"

#include "plan_indices.h"
#include "warp_geometry.h"

#include <callipack/geometry/path_utils.h>

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace callipack::warp {

namespace {
/// The longest side of a plan's raster of R_i, in cells.
constexpr double kMaxMaskSide = 1024.0;
} // namespace

using stages::StageError;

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
    // What depends on R_i alone — its samples, their convex partition and pieces, its raster —
    // is the same for every candidate of a letter (typefaces × cases, and the plans the host
    // makes again to draw the cheapest): built once and shared (issue 16).
    const RegionKey key{input.region, input.regionContours, m_n, options.fitted};
    if (const std::shared_ptr<const RegionParts> parts = regionParts().find(key)) {
        m_regionSamples = parts->samples;
        m_rx = parts->rx;
        m_ry = parts->ry;
        m_partition = parts->partition;
        m_whole = parts->whole;
        m_chains = parts->chains;
        m_edges = parts->edges;
        m_pieces = parts->pieces;
        m_diagonals = parts->diagonals;
        m_chordStart = parts->chordStart;
        m_chordEdge = parts->chordEdge;
        m_chordFrom = parts->chordFrom;
        m_toMask = parts->toMask;
        m_regionMask = parts->mask;
    } else {
        m_regionSamples = sampleByArcLength(region, m_n, topmostVertex(region, 1e-9 * diagonal(region)));
        m_rx.resize(size_t(2 * m_n));
        m_ry.resize(size_t(2 * m_n));
        for (int j = 0; j < m_n; ++j) {
            m_rx[size_t(j)] = m_rx[size_t(j + m_n)] = m_regionSamples[j].x();
            m_ry[size_t(j)] = m_ry[size_t(j + m_n)] = m_regionSamples[j].y();
        }
        // §3.3: "we partition R_i into convex pieces using the approximation algorithm of Greene".
        m_partition = convexPartition(m_regionSamples);
        m_whole = m_partition.method == ConvexPartition::Method::Whole;
        buildPieces();
        buildChords();
        if (options.fitted)
            buildRegionMask(region, input.regionContours);
        auto made = std::make_shared<RegionParts>();
        made->samples = m_regionSamples;
        made->rx = m_rx;
        made->ry = m_ry;
        made->partition = m_partition;
        made->whole = m_whole;
        made->chains = m_chains;
        made->edges = m_edges;
        made->pieces = m_pieces;
        made->diagonals = m_diagonals;
        made->chordStart = m_chordStart;
        made->chordEdge = m_chordEdge;
        made->chordFrom = m_chordFrom;
        made->toMask = m_toMask;
        made->mask = m_regionMask;
        regionParts().insert(key, std::move(made));
    }
    m_hx.resize(size_t(m_n));
    m_hy.resize(size_t(m_n));
    for (int j = 0; j < m_n; ++j) {
        m_hx[size_t(j)] = m_hullSamples[j].x();
        m_hy[size_t(j)] = m_hullSamples[j].y();
    }
    m_shifts = m_n;
    if (options.fitted)
        buildFitted(options.maxStretch, options.maxTurn);
    else
        buildShifts();
    m_fill = options.fill;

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
    if (options.fitted && (options.scoringStride > 1 || options.scoringMatchStride > 1))
        prepareScoring(dense, options.scoringStride, options.scoringMatchStride);
    m_coarseTurns = options.fitted && options.coarseTurns;
}

namespace {
/// Rows filled at a time (buildRegionMask), for rasters of at most kFillBands bands.
constexpr int kFillBand = 32;
constexpr int kFillBands = 16;
} // namespace

void MeanValueWarpPlan::buildRegionMask(const QPolygonF &region, const QVector<QPolygonF> &regionContours)
{
    const QRectF box = region.boundingRect();
    // At least one cell per container pixel (thin subregions are a few pixels wide), but at
    // most kMaxMaskSide cells a side: a subregion of a 24-megapixel container is thousands of
    // pixels wide, and every search on this raster (the inscribed copy, the blend's march)
    // would grow with it (issue 16; the shared silhouettes' regions stay below it).
    const double side = std::max(1.0, std::max(box.width(), box.height()));
    const double scale = std::min(std::clamp(256.0 / side, 1.0, 8.0), kMaxMaskSide / side);
    m_toMask = QTransform::fromTranslate(-box.left(), -box.top()) * QTransform::fromScale(scale, scale);
    m_regionMask = QImage(int(std::ceil(box.width() * scale)) + 1, int(std::ceil(box.height() * scale)) + 1,
                          QImage::Format_Grayscale8);
    m_regionMask.fill(0);
    QPainter painter(&m_regionMask);
    painter.setTransform(m_toMask);
    QPainterPath inside;
    inside.setFillRule(Qt::OddEvenFill);
    for (const QPolygonF &contour : regionContours)
        if (contour.size() >= 3 && isFinite(contour))
            inside.addPolygon(contour), inside.closeSubpath();
    if (inside.isEmpty())
        inside.addPolygon(region);
    // Band by band: Qt 6.4's raster engine hands a fill of more than about a hundred spans to
    // its global thread pool and waits for it, which cost more than the fill (issue 16; bands of
    // 48 rows were handed over, of 40 not); a clip of whole rows leaves every pixel as the one
    // fill draws it.
    const QPen pen(Qt::white, 2.0 / scale);
    // A raster of many rows is one fill (each band would rasterise the whole outline again).
    const int band = m_regionMask.height() <= kFillBands * kFillBand ? kFillBand : m_regionMask.height();
    for (int top = 0; top < m_regionMask.height(); top += band) {
        painter.resetTransform();
        painter.setClipRect(QRect(0, top, m_regionMask.width(), band));
        painter.setTransform(m_toMask);
        painter.fillPath(inside, Qt::white);
        // Dilated by about one cell, so that a point the warp put on R_i's boundary counts as
        // inside (the host cuts the final outline at the subregion's exact boundary).
        painter.strokePath(inside, pen);
    }
}

MeanValueWarpPlan::RegionCache &MeanValueWarpPlan::regionParts()
{
    static RegionCache cache;
    return cache;
}

std::shared_ptr<const MeanValueWarpPlan::RegionParts> MeanValueWarpPlan::RegionCache::find(const RegionKey &key)
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    for (auto it = m_entries.begin(); it != m_entries.end(); ++it)
        if (it->first == key) {
            std::shared_ptr<const RegionParts> found = it->second;
            m_entries.splice(m_entries.begin(), m_entries, it); // most recently used first
            return found;
        }
    return nullptr;
}

void MeanValueWarpPlan::RegionCache::insert(const RegionKey &key, std::shared_ptr<const RegionParts> parts)
{
    const std::lock_guard<std::mutex> lock(m_mutex);
    for (const auto &entry : m_entries)
        if (entry.first == key)
            return; // another thread built it meanwhile
    m_entries.emplace_front(key, std::move(parts));
    while (m_entries.size() > kEntries)
        m_entries.pop_back();
}

void MeanValueWarpPlan::prepareScoring(const QVector<QPolygonF> &contours, int stride, int matchStride)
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
        m_scoringContourSize.push_back(int(thinned.size()));
        const double full = geometry::signedArea(contours[c]);
        const double thin = geometry::signedArea(thinned);
        const double ratio = std::abs(thin) > 1e-9 * std::abs(full) ? full / thin : 1.0;
        m_areaCorrection.push_back(std::isfinite(ratio) && ratio > 0.5 && ratio < 2.0 ? ratio : 1.0);
        begin = end;
    }
    // Every matchStride-th match point (all of them when there are few).
    const int matchPoints = int(m_px.size()) - m_contourPoints;
    const int matchStep = matchPoints < 16 * matchStride ? 1 : matchStride;
    for (int i = m_contourPoints; i < int(m_px.size()); i += matchStep) {
        m_scoringPoints.push_back(i);
        ++m_scoringMatchPoints;
    }
    if (matchStep > 1) {
        for (int i = 0; i < m_contourPoints; ++i)
            m_inscribedScoringPoints.push_back(i);
        for (int i = m_contourPoints; i < int(m_px.size()); i += matchStep)
            m_inscribedScoringPoints.push_back(i);
    }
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
    if (m_scoringPoints.empty() || m_fx.empty() || shift < 0 || shift >= shiftCount())
        return warp(shift);
    if (shift >= m_shifts) // an inscribed copy: its whole outline, the turns' match points
        return m_inscribedScoringPoints.empty() ? warp(shift) : warpInscribed(shift - m_shifts, &m_inscribedScoringPoints);
    return warpFitted(shift, &m_scoringPoints);
}

void MeanValueWarpPlan::buildChords()
{
    const QVector<QVector<int>> &pieces = m_partition.pieces;
    m_chordStart.assign(size_t(pieces.size()) + 1, 0);
    for (int p = 0; p < pieces.size(); ++p) {
        const QVector<int> &indices = pieces[p];
        const int size = int(indices.size());
        for (int e = 0; e < size; ++e) {
            const int a = indices[e], b = indices[e + 1 < size ? e + 1 : 0];
            if (b != (a + 1) % m_n)
                continue; // a diagonal
            m_chordEdge.push_back(e);
            m_chordFrom.push_back(a);
        }
        m_chordStart[size_t(p) + 1] = int(m_chordEdge.size());
    }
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
    if (!m_fx.empty()) {
        // The fitted warp computes its weights per piece and shift (warpFitted); it needs each
        // point's depth in C_i (the distance to C_i's nearest edge line; ≤ 0 outside), which
        // tells it which points cannot lie beyond a hull chord.
        const int h = int(m_hull.size());
        double twiceArea = 0.0;
        for (int a = 0; a < h; ++a) {
            const QPointF &u = m_hull[a], &v = m_hull[(a + 1) % h];
            twiceArea += u.x() * v.y() - v.x() * u.y();
        }
        const double inward = twiceArea >= 0.0 ? 1.0 : -1.0;
        m_hullDepth.assign(m_px.size(), std::numeric_limits<double>::infinity());
        for (int a = 0; a < h; ++a) {
            const QPointF &u = m_hull[a], &v = m_hull[(a + 1) % h];
            const double ex = v.x() - u.x(), ey = v.y() - u.y();
            const double length = std::sqrt(ex * ex + ey * ey);
            if (!(length > 0.0))
                continue;
            const double nx = -inward * ey / length, ny = inward * ex / length;
            for (size_t i = 0; i < m_px.size(); ++i)
                m_hullDepth[i] = std::min(m_hullDepth[i], nx * (m_px[i] - u.x()) + ny * (m_py[i] - u.y()));
        }
        return;
    }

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
        ensureTurn(shift);
        const size_t offset = size_t(shift) * size_t(m_n);
        for (const int v : m_partition.pieces.at(piece))
            polygon.append(QPointF(m_fx[offset + size_t(v)], m_fy[offset + size_t(v)]));
        return polygon;
    }
    for (const int v : m_partition.pieces.at(piece))
        polygon.append(m_hullSamples[wrap(v - shift, m_n)]);
    return polygon;
}

} // namespace callipack::warp
