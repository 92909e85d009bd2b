// SPDX-License-Identifier: GPL-3.0-or-later
// The level-set growth of §3.2: constant-rate fronts from the letters' clusters over the usable
// pixels (Dial's buckets, 5-7-11 chamfer), within word regions and line zones when set. The
// starting clusters and connected regions are level_set_seeding.cpp.
#include "level_set_growth.h"
#include "level_set_moves.h"

#include <callipack/stages/stage_error.h>

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace callipack::subdivide {

using namespace growth;

LevelSetGrowth::LevelSetGrowth(const QImage &container,
                               const QVector<model::ConstraintCurve> &constraints)
{
    const cv::Mat1b inside = container.isNull() ? cv::Mat1b() : insideMask(container);
    m_width = inside.cols;
    m_height = inside.rows;
    m_stride = m_width + 2 * kPad;
    const size_t total = size_t(m_stride) * size_t(m_height + 2 * kPad);
    m_cells.assign(total, Cell{kUnreached, 0, 0, 0});
    m_group.assign(total, -1);
    for (int k = 0; k < kMoves; ++k) {
        const Move &m = kMoveTable[k];
        m_offset[k] = m.dy * m_stride + m.dx;
        // A knight move must pass by a usable pixel, so fronts never jump a one-pixel wall.
        if (std::abs(m.dx) == 2) {
            m_between[k][0] = sign(m.dx);
            m_between[k][1] = m.dy * m_stride + sign(m.dx);
        } else if (std::abs(m.dy) == 2) {
            m_between[k][0] = sign(m.dy) * m_stride;
            m_between[k][1] = sign(m.dy) * m_stride + m.dx;
        }
    }
    if (inside.empty())
        return;
    m_insideCount = countSet(inside);

    // Exclusion curves (Fig. 6): their pixels take no part in the subdivision.
    const ConstraintMasks masks = constraintMasks(constraints, inside.size());
    for (int y = 0; y < m_height; ++y) {
        const uchar *in = inside.ptr<uchar>(y);
        const uchar *ex = masks.excluded.empty() ? nullptr : masks.excluded.ptr<uchar>(y);
        Cell *out = &m_cells[size_t(y + kPad) * m_stride + kPad];
        for (int x = 0; x < m_width; ++x)
            out[x].flags = (in[x] && !(ex && ex[x])) ? kUsable : 0;
    }

    // Word regions (issue 14): the area each pixel belongs to (the first region holding it).
    m_wordRegions = int(std::min<size_t>(masks.wordRegions.size(), 254));
    m_area.assign(total, 0);
    for (int k = m_wordRegions - 1; k >= 0; --k)
        for (int y = 0; y < m_height; ++y) {
            const uchar *w = masks.wordRegions[size_t(k)].ptr<uchar>(y);
            for (int x = 0; x < m_width; ++x)
                if (w[x])
                    m_area[size_t(y + kPad) * m_stride + kPad + x] = uint8_t(k + 1);
        }

    // Forced-cluster curves (Fig. 5): overlapping curves must end in the same cluster, so they
    // join into one group.
    const int curves = int(masks.forced.size());
    std::vector<int32_t> curveParent(static_cast<size_t>(curves));
    std::iota(curveParent.begin(), curveParent.end(), 0);
    for (int k = 0; k < curves; ++k) {
        const BoxedMask &forced = masks.forced[size_t(k)];
        for (int by = 0; by < forced.box.height; ++by) {
            const int y = forced.box.y + by;
            const uchar *f = forced.mask.ptr<uchar>(by) - forced.box.x; // indexed by frame x
            for (int x = forced.box.x; x < forced.box.x + forced.box.width; ++x) {
                const size_t idx = size_t(y + kPad) * m_stride + kPad + x;
                if (!f[x] || !(m_cells[idx].flags & kUsable))
                    continue;
                if (m_group[idx] < 0)
                    m_group[idx] = k;
                else
                    unite(curveParent, m_group[idx], k);
            }
        }
    }
    std::vector<int32_t> compact(size_t(curves), -1);
    for (int y = 0; y < m_height; ++y) {
        for (int x = 0; x < m_width; ++x) {
            const size_t idx = size_t(y + kPad) * m_stride + kPad + x;
            if (m_cells[idx].flags & kUsable)
                m_usableList.push_back(int32_t(idx));
            if (m_group[idx] < 0)
                continue;
            const int32_t root = findRoot(curveParent, m_group[idx]);
            if (compact[size_t(root)] < 0) {
                compact[size_t(root)] = int32_t(m_groupPixels.size());
                m_groupPixels.emplace_back();
            }
            m_group[idx] = compact[size_t(root)];
            m_groupPixels[size_t(m_group[idx])].push_back(int32_t(idx));
        }
    }

    m_ownerDistance.assign(total, 0.0f);
    m_mark.assign(total, 0);
}

cv::Mat1b LevelSetGrowth::usableMask() const
{
    cv::Mat1b mask(m_height, m_width);
    for (int y = 0; y < m_height; ++y) {
        const Cell *in = &m_cells[size_t(y + kPad) * m_stride + kPad];
        uchar *out = mask.ptr<uchar>(y);
        for (int x = 0; x < m_width; ++x)
            out[x] = (in[x].flags & kUsable) ? 255 : 0;
    }
    return mask;
}

bool LevelSetGrowth::isUsable(int x, int y) const
{
    if (x < 0 || y < 0 || x >= m_width || y >= m_height)
        return false;
    return (m_cells[size_t(y + kPad) * m_stride + kPad + x].flags & kUsable) != 0;
}

cv::Point LevelSetGrowth::nearestUsablePixel(const QPointF &position) const
{
    cv::Point best(-1, -1);
    double bestD2 = std::numeric_limits<double>::infinity();
    const double px = std::isfinite(position.x()) ? position.x() : m_width / 2.0;
    const double py = std::isfinite(position.y()) ? position.y() : m_height / 2.0;
    for (const int32_t idx : m_usableList) {
        const int x = idx % m_stride - kPad;
        const int y = idx / m_stride - kPad;
        const double d2 = (x + 0.5 - px) * (x + 0.5 - px) + (y + 0.5 - py) * (y + 0.5 - py);
        if (d2 < bestD2) {
            bestD2 = d2;
            best = {x, y};
        }
    }
    return best;
}

GrowthResult LevelSetGrowth::grow(const QVector<QPainterPath> &shapes,
                                  const QVector<model::Seed> &seeds,
                                  const stages::Progress *progress, bool enforceConnectivity)
{
    Q_ASSERT(shapes.size() == seeds.size() && !seeds.isEmpty() && seeds.size() < 65535);
    const int n = int(seeds.size());
    GrowthResult result;
    result.areas.assign(size_t(n), 0);
    result.starts.assign(size_t(n), cv::Point(-1, -1));

    for (Cell &cell : m_cells) {
        cell.dist = kUnreached;
        cell.label = 0;
        cell.flags &= kUsable;
        cell.via = 0;
    }
    m_groupAssigned.assign(m_groupPixels.size(), 0);
    for (auto &bucket : m_buckets)
        bucket.clear();

    seedClusters(shapes, seeds, result);
    if (progress)
        progress->checkCanceled();
    const bool zoned = !m_letterLine.empty() && int(m_letterLine.size()) == n;
    if (!m_letterArea.empty() && int(m_letterArea.size()) != n)
        m_letterArea.clear();
    propagate(progress, zoned);
    if (zoned) {
        // What no line reached inside its zone goes to the nearest cluster, from every edge of
        // the grown clusters at once.
        for (auto &bucket : m_buckets)
            bucket.clear();
        bool open = false;
        for (const int32_t p : m_usableList) {
            Cell &c = m_cells[size_t(p)];
            if (!c.label)
                continue;
            for (int k = 0; k < 8; ++k) {
                const Cell &q = m_cells[size_t(p + m_offset[k])];
                if ((q.flags & kUsable) && !q.label) {
                    c.flags &= uint8_t(~kDone);
                    c.dist = 0;
                    m_buckets[0].push_back(p);
                    open = true;
                    break;
                }
            }
        }
        if (open)
            propagate(progress, false);
    }

    std::vector<int32_t> startIndex(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        startIndex[size_t(i)] =
            int32_t(size_t(result.starts[size_t(i)].y + kPad) * m_stride + kPad
                    + result.starts[size_t(i)].x);
    if (enforceConnectivity && hasBrokenKnightLinks())
        makeRegionsConnected(n, startIndex);

    result.labels.create(m_height, m_width);
    for (int y = 0; y < m_height; ++y) {
        const Cell *in = &m_cells[size_t(y + kPad) * m_stride + kPad];
        ushort *out = result.labels.ptr<ushort>(y);
        for (int x = 0; x < m_width; ++x) {
            out[x] = in[x].label;
            if (in[x].label)
                ++result.areas[size_t(in[x].label - 1)];
            else if (in[x].flags & kUsable)
                ++result.unreachable;
        }
    }
    return result;
}

void LevelSetGrowth::setLetterAreas(std::vector<int> letterArea)
{
    m_letterArea = m_wordRegions > 0 ? std::move(letterArea) : std::vector<int>{};
}

void LevelSetGrowth::setLineZones(std::vector<int> letterLine, std::vector<int> rowZone)
{
    m_letterLine = std::move(letterLine);
    m_zoneOfPaddedRow.assign(size_t(m_height + 2 * kPad), -1);
    if (m_letterLine.empty() || int(rowZone.size()) != m_height) {
        m_letterLine.clear();
        return;
    }
    for (int y = 0; y < m_height; ++y)
        m_zoneOfPaddedRow[size_t(y + kPad)] = rowZone[size_t(y)];
}

void LevelSetGrowth::propagate(const stages::Progress *progress, bool zoned)
{
    // §3.2: "Each cluster claims the pixels adjacent to its boundary … the subregion boundaries
    // grow at a roughly constant rate until they encounter one another and consume the
    // container." Every pixel takes the label of the front that reaches it first.
    Cell *cells = m_cells.data();
    int32_t current = 0;
    int emptyRun = 0;
    size_t popped = 0;
    while (emptyRun < kBuckets) {
        std::vector<int32_t> &bucket = m_buckets[size_t(current % kBuckets)];
        if (bucket.empty()) {
            ++emptyRun;
            ++current;
            continue;
        }
        emptyRun = 0;
        // The bucket may grow while it is processed (a forced group joins at this distance);
        // pushes of the moves go to other buckets, as every weight is below kBuckets.
        for (size_t b = 0; b < bucket.size(); ++b) {
            const int32_t p = bucket[b];
            Cell &cp = cells[p];
            if ((cp.flags & kDone) || cp.dist != current)
                continue;
            cp.flags |= kDone;
            if ((++popped & 0xffff) == 0 && progress)
                progress->checkCanceled();
            const uint16_t l = cp.label;
            const int32_t g = m_group[size_t(p)];
            if (g >= 0 && !m_groupAssigned[size_t(g)]) {
                // Forced cluster (Fig. 5) as a super-node: the first front to touch it takes
                // all of it at once and continues from all of it.
                m_groupAssigned[size_t(g)] = 1;
                for (const int32_t q : m_groupPixels[size_t(g)]) {
                    Cell &cq = cells[q];
                    if (cq.flags & kDone)
                        continue;
                    cq.dist = current;
                    cq.label = l;
                    cq.via = kViaGroup;
                    bucket.push_back(q);
                }
            }
            for (int k = 0; k < kMoves; ++k) {
                const int32_t q = p + m_offset[k];
                Cell &cq = cells[q];
                if ((cq.flags & (kUsable | kDone)) != kUsable)
                    continue;
                const int32_t nd = current + kMoveTable[k].weight;
                if (nd >= cq.dist)
                    continue;
                if (k >= 8 && !(cells[p + m_between[k][0]].flags & kUsable)
                    && !(cells[p + m_between[k][1]].flags & kUsable))
                    continue;
                if (zoned) {
                    const int zone = m_zoneOfPaddedRow[size_t(q / m_stride)];
                    if (zone >= 0 && zone != m_letterLine[size_t(l - 1)])
                        continue;
                }
                if (!m_letterArea.empty() && m_area[size_t(q)] != m_letterArea[size_t(l - 1)])
                    continue; // a word region's letters stay in it, the others outside it
                cq.dist = nd;
                cq.label = l;
                cq.via = uint8_t(k);
                m_buckets[size_t(nd % kBuckets)].push_back(q);
            }
        }
        bucket.clear();
        ++current;
    }
}

} // namespace callipack::subdivide
