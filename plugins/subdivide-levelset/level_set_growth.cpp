// SPDX-License-Identifier: GPL-3.0-or-later
#include "level_set_growth.h"

#include <callipack/stages/stage_error.h>

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace callipack::subdivide {

namespace {

constexpr int kPad = 2; // the 16-neighbourhood reaches two pixels out
constexpr int32_t kUnreached = std::numeric_limits<int32_t>::max();
constexpr int kMoves = 16;
// 5-7-11 chamfer weights: axial, diagonal, knight.
constexpr int kAxial = 5;
constexpr int kDiagonal = 7;
constexpr int kKnight = 11;
constexpr int kBuckets = kKnight + 1; // Dial's ring must exceed the largest weight

struct Move {
    int dx, dy, weight;
};
constexpr Move kMoveTable[kMoves] = {
    {1, 0, kAxial},     {0, 1, kAxial},      {-1, 0, kAxial},     {0, -1, kAxial},
    {1, 1, kDiagonal},  {-1, 1, kDiagonal},  {-1, -1, kDiagonal}, {1, -1, kDiagonal},
    {2, 1, kKnight},    {1, 2, kKnight},     {-1, 2, kKnight},    {-2, 1, kKnight},
    {-2, -1, kKnight},  {-1, -2, kKnight},   {1, -2, kKnight},    {2, -1, kKnight},
};

constexpr uint8_t kUsable = 1;
constexpr uint8_t kDone = 2;
constexpr uint8_t kOrphan = 4;
constexpr uint8_t kViaStart = 16;
constexpr uint8_t kViaGroup = 17;

int sign(int v) { return (v > 0) - (v < 0); }

// Notes for the user: one context for lupdate and at run time (translations/README.md).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(LevelSetGrowth)
};

// Union-find with path halving over an index array.
int32_t findRoot(std::vector<int32_t> &parent, int32_t i)
{
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

void unite(std::vector<int32_t> &parent, int32_t a, int32_t b)
{
    a = findRoot(parent, a);
    b = findRoot(parent, b);
    if (a == b)
        return;
    if (a < b)
        parent[b] = a;
    else
        parent[a] = b;
}

} // namespace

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
        const uchar *ex = masks.excluded.ptr<uchar>(y);
        Cell *out = &m_cells[size_t(y + kPad) * m_stride + kPad];
        for (int x = 0; x < m_width; ++x)
            out[x].flags = (in[x] && !ex[x]) ? kUsable : 0;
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
