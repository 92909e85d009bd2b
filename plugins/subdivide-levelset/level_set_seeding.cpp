// SPDX-License-Identifier: GPL-3.0-or-later
// The level-set growth's starting clusters (§3.2: each letter's rasterised outline, forced-cluster
// curves joining pixels into one group, exclusions) and, after the growth, each region made one
// connected piece.
#include "level_set_growth.h"
#include "level_set_moves.h"

#include <callipack/stages/stage_error.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace callipack::subdivide {

using namespace growth;

void LevelSetGrowth::seedClusters(const QVector<QPainterPath> &shapes,
                                  const QVector<model::Seed> &seeds, GrowthResult &result)
{
    // §3.2: "We initialize n clusters to the rasterized outlines of the letters."
    const int n = int(seeds.size());
    std::vector<std::vector<int32_t>> raster(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        const model::Seed &seed = seeds[i];
        const QPainterPath &shape = shapes[i];
        if (shape.isEmpty() || !(seed.scale > 0) || !std::isfinite(seed.scale)
            || !std::isfinite(seed.angle) || !std::isfinite(seed.position.x())
            || !std::isfinite(seed.position.y()))
            continue;
        const QTransform transform = letterTransform(shape, seed);
        const QRectF box = transform.mapRect(shape.boundingRect());
        const int x0 = std::max(0, int(std::floor(box.left())));
        const int y0 = std::max(0, int(std::floor(box.top())));
        const int x1 = std::min(m_width, int(std::ceil(box.right())) + 1);
        const int y1 = std::min(m_height, int(std::ceil(box.bottom())) + 1);
        if (x1 <= x0 || y1 <= y0)
            continue;
        const cv::Mat1b mask = rasterizePath(shape, transform * QTransform::fromTranslate(-x0, -y0),
                                             cv::Size(x1 - x0, y1 - y0));
        const double sx = seed.position.x();
        const double sy = seed.position.y();
        for (int y = 0; y < mask.rows; ++y) {
            const uchar *m = mask.ptr<uchar>(y);
            for (int x = 0; x < mask.cols; ++x) {
                if (!m[x])
                    continue;
                const int32_t idx = int32_t(size_t(y0 + y + kPad) * m_stride + kPad + x0 + x);
                if (!(m_cells[size_t(idx)].flags & kUsable))
                    continue;
                if (int(m_letterArea.size()) == n && m_area[size_t(idx)] != m_letterArea[size_t(i)])
                    continue; // outside the letter's word region (or inside another's)
                raster[size_t(i)].push_back(idx);
                const double dx = x0 + x + 0.5 - sx;
                const double dy = y0 + y + 0.5 - sy;
                const float d2 = float(dx * dx + dy * dy);
                // Where two letters' outlines overlap, the pixel goes to the nearer seed.
                if (m_cells[size_t(idx)].label == 0 || d2 < m_ownerDistance[size_t(idx)]) {
                    m_cells[size_t(idx)].label = uint16_t(i + 1);
                    m_ownerDistance[size_t(idx)] = d2;
                }
            }
        }
    }

    // A forced-cluster group holding the starts of several letters goes whole to the letter with
    // the most start pixels in it; the others start from their part outside it.
    const size_t groups = m_groupPixels.size();
    std::vector<int> winner(groups, -1);
    if (groups > 0) {
        std::vector<int> count(groups * size_t(n), 0);
        for (int i = 0; i < n; ++i)
            for (const int32_t idx : raster[size_t(i)])
                if (m_cells[size_t(idx)].label == i + 1 && m_group[size_t(idx)] >= 0)
                    ++count[size_t(m_group[size_t(idx)]) * size_t(n) + size_t(i)];
        for (size_t g = 0; g < groups; ++g) {
            int best = -1;
            QStringList losers;
            for (int i = 0; i < n; ++i) {
                const int c = count[g * size_t(n) + size_t(i)];
                if (c == 0)
                    continue;
                if (best < 0 || c > count[g * size_t(n) + size_t(best)]) {
                    if (best >= 0)
                        losers << QString::number(best + 1);
                    best = i;
                } else {
                    losers << QString::number(i + 1);
                }
            }
            winner[g] = best;
            if (losers.isEmpty())
                continue;
            for (const int32_t idx : m_groupPixels[g])
                if (m_cells[size_t(idx)].label != 0 && m_cells[size_t(idx)].label != best + 1)
                    m_cells[size_t(idx)].label = 0;
            result.notes << Text::tr("Letters %1 and %2 start inside the same forced-cluster area; it "
                                     "goes to letter %1, which has the most of its outline inside, and "
                                     "the others grow from outside it (a documented correction).")
                                .arg(best + 1)
                                .arg(losers.join(QStringLiteral(", ")));
        }
    }

    // Each start keeps its largest 8-connected piece (pixels of a forced group it won count as
    // one piece); the rest — an i's dot, a piece cut off by a neighbour's outline — is left to
    // the growth, so every cluster starts connected.
    std::fill(m_mark.begin(), m_mark.end(), 0);
    std::vector<uint8_t> groupVisited(groups, 0);
    std::vector<int32_t> queue;
    int32_t component = 0;
    for (int i = 0; i < n; ++i) {
        const uint16_t label = uint16_t(i + 1);
        int32_t bestComponent = 0;
        size_t bestSize = 0;
        std::fill(groupVisited.begin(), groupVisited.end(), uint8_t(0));
        for (const int32_t first : raster[size_t(i)]) {
            if (m_cells[size_t(first)].label != label || m_mark[size_t(first)] != 0)
                continue;
            ++component;
            queue.clear();
            queue.push_back(first);
            m_mark[size_t(first)] = component;
            for (size_t head = 0; head < queue.size(); ++head) {
                const int32_t p = queue[head];
                auto visit = [&](int32_t q) {
                    if (m_cells[size_t(q)].label == label && m_mark[size_t(q)] == 0) {
                        m_mark[size_t(q)] = component;
                        queue.push_back(q);
                    }
                };
                for (int k = 0; k < 8; ++k)
                    visit(p + kMoveTable[k].dy * m_stride + kMoveTable[k].dx);
                const int32_t g = m_group[size_t(p)];
                if (g >= 0 && !groupVisited[size_t(g)]) {
                    groupVisited[size_t(g)] = 1;
                    for (const int32_t q : m_groupPixels[size_t(g)])
                        visit(q);
                }
            }
            if (queue.size() > bestSize) {
                bestSize = queue.size();
                bestComponent = component;
            }
        }
        for (const int32_t idx : raster[size_t(i)])
            if (m_cells[size_t(idx)].label == label && m_mark[size_t(idx)] != bestComponent)
                m_cells[size_t(idx)].label = 0;
    }

    // Starts: the kept pieces, or for a letter left without one (too small or thin to cover a
    // pixel centre, or wholly under others) the seed's pixel or the nearest free pixel to it.
    for (int i = 0; i < n; ++i) {
        const uint16_t label = uint16_t(i + 1);
        for (const int32_t idx : raster[size_t(i)]) {
            if (m_cells[size_t(idx)].label != label)
                continue;
            if (result.starts[size_t(i)].x < 0)
                result.starts[size_t(i)] = {idx % m_stride - kPad, idx / m_stride - kPad};
            m_cells[size_t(idx)].dist = 0;
            m_cells[size_t(idx)].via = kViaStart;
            m_buckets[0].push_back(idx);
            const int32_t g = m_group[size_t(idx)];
            if (g >= 0 && winner[size_t(g)] < 0)
                winner[size_t(g)] = i;
        }
        if (result.starts[size_t(i)].x >= 0)
            continue;
        auto isFree = [&](int32_t idx) {
            if (!(m_cells[size_t(idx)].flags & kUsable) || m_cells[size_t(idx)].label != 0)
                return false;
            const int32_t g = m_group[size_t(idx)];
            return g < 0 || winner[size_t(g)] < 0 || winner[size_t(g)] == i;
        };
        const QPointF position = seeds[i].position;
        const double px = std::isfinite(position.x()) ? position.x() : m_width / 2.0;
        const double py = std::isfinite(position.y()) ? position.y() : m_height / 2.0;
        const int sx = int(std::floor(px));
        const int sy = int(std::floor(py));
        int32_t chosen = -1;
        if (sx >= 0 && sy >= 0 && sx < m_width && sy < m_height) {
            const int32_t idx = int32_t(size_t(sy + kPad) * m_stride + kPad + sx);
            if (isFree(idx))
                chosen = idx;
        }
        if (chosen < 0) {
            double bestD2 = std::numeric_limits<double>::infinity();
            for (const int32_t idx : m_usableList) {
                if (!isFree(idx))
                    continue;
                const double dx = idx % m_stride - kPad + 0.5 - px;
                const double dy = idx / m_stride - kPad + 0.5 - py;
                if (dx * dx + dy * dy < bestD2) {
                    bestD2 = dx * dx + dy * dy;
                    chosen = idx;
                }
            }
            if (chosen < 0)
                throw stages::StageError(
                    Text::tr("The forced-cluster curves leave letter %1 no pixel to grow from.")
                        .arg(i + 1));
            result.notes << Text::tr("Letter %1 has no free pixel under its outline; its cluster grows "
                                     "from the nearest free pixel to its seed instead (a documented "
                                     "correction).")
                                .arg(i + 1);
        }
        m_cells[size_t(chosen)].label = label;
        m_cells[size_t(chosen)].dist = 0;
        m_cells[size_t(chosen)].via = kViaStart;
        m_buckets[0].push_back(chosen);
        result.starts[size_t(i)] = {chosen % m_stride - kPad, chosen / m_stride - kPad};
        const int32_t g = m_group[size_t(chosen)];
        if (g >= 0 && winner[size_t(g)] < 0)
            winner[size_t(g)] = i;
    }
}

bool LevelSetGrowth::hasBrokenKnightLinks() const
{
    // Each pixel joins its cluster through the move that reached it; axial and diagonal moves
    // are 8-adjacencies, a knight move is one only through a pixel it passes by that ended in
    // the same cluster. When every link holds, every cluster is 8-connected (forced groups as
    // one piece) and no clean-up is needed — the usual case.
    for (const int32_t q : m_usableList) {
        const Cell &c = m_cells[size_t(q)];
        if (!c.label || c.via < 8 || c.via >= kMoves)
            continue;
        const int32_t p = q - m_offset[c.via];
        if (m_cells[size_t(p + m_between[c.via][0])].label != c.label
            && m_cells[size_t(p + m_between[c.via][1])].label != c.label)
            return true;
    }
    return false;
}

void LevelSetGrowth::makeRegionsConnected(int letterCount, const std::vector<int32_t> &startIndex)
{
    // A knight move can step past a corner of another cluster, which leaves a piece that is not
    // 8-connected to the rest. Such pieces are rare and small; they go to the cluster that
    // touches them.
    std::vector<int32_t> &parent = m_mark;
    for (const int32_t p : m_usableList)
        parent[size_t(p)] = p;
    const int forward[4] = {1, m_stride - 1, m_stride, m_stride + 1};
    for (const int32_t p : m_usableList) {
        const uint16_t l = m_cells[size_t(p)].label;
        if (!l)
            continue;
        for (const int f : forward)
            if (m_cells[size_t(p + f)].label == l)
                unite(parent, p, p + f);
    }
    for (const auto &pixels : m_groupPixels)
        for (const int32_t q : pixels)
            if (m_cells[size_t(q)].label
                && m_cells[size_t(q)].label == m_cells[size_t(pixels.front())].label)
                unite(parent, pixels.front(), q);

    std::vector<int32_t> mainRoot(static_cast<size_t>(letterCount));
    for (int i = 0; i < letterCount; ++i)
        mainRoot[size_t(i)] = findRoot(parent, startIndex[size_t(i)]);
    size_t orphans = 0;
    for (const int32_t p : m_usableList) {
        Cell &c = m_cells[size_t(p)];
        if (c.label && findRoot(parent, p) != mainRoot[size_t(c.label - 1)]) {
            c.flags |= kOrphan;
            c.label = 0;
            ++orphans;
        }
    }
    if (orphans == 0)
        return;
    auto isOrphan = [&](int32_t q) { return (m_cells[size_t(q)].flags & kOrphan) != 0; };
    std::vector<int32_t> queue;
    for (const int32_t p : m_usableList) {
        if (!m_cells[size_t(p)].label)
            continue;
        for (int k = 0; k < 8; ++k) {
            if (isOrphan(p + m_offset[k])) {
                queue.push_back(p);
                break;
            }
        }
    }
    for (size_t head = 0; head < queue.size(); ++head) {
        const int32_t p = queue[head];
        const uint16_t l = m_cells[size_t(p)].label;
        auto take = [&](int32_t q) {
            if (!isOrphan(q))
                return;
            m_cells[size_t(q)].flags &= uint8_t(~kOrphan);
            m_cells[size_t(q)].label = l;
            queue.push_back(q);
        };
        for (int k = 0; k < 8; ++k) {
            const int32_t q = p + m_offset[k];
            if (!isOrphan(q))
                continue;
            take(q);
            const int32_t g = m_group[size_t(q)];
            if (g >= 0)
                for (const int32_t r : m_groupPixels[size_t(g)])
                    take(r);
        }
    }
}

} // namespace callipack::subdivide
