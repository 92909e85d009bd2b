// SPDX-License-Identifier: GPL-3.0-or-later
// Automatic initial placement of the letters in reading order. This follows the first item of
// the paper's future work (Xu & Kaplan 2007, §6): "distribute letters automatically so that the
// eye is naturally drawn across them in the order in which they are intended to be read".
//
// In short (docs/placement.md has the details and the measured figures):
//   1. On a downscaled mask of the usable pixels, several deterministic starting layouts of n
//      sites (geodesic farthest-point sampling, equal-area sweeps along x, y and the shape's
//      geodesic diameter, rows) are each relaxed by Lloyd's method under the geodesic metric
//      (5-7-11 chamfer distances inside the shape), so protrusions receive sites in proportion
//      to their area; uneven layouts also get a variant whose sites move towards larger
//      neighbours until the region areas even out.
//   2. For each layout the order of its regions is the cheapest path through all of them
//      (Held–Karp for small n, greedy + or-opt/2-opt beyond): consecutive regions should touch,
//      and the path should run left to right and top to bottom.
//   3. Letter i goes to the i-th region of the path: its most interior point near the site,
//      angle 0, the largest scale that keeps it inside the region, capped at the word's median
//      (one type size). The level-set growth of §3.2 is simulated on the working grid, and
//      letters whose clusters grow too large shrink (small ones grow) for a few rounds.
//   4. The layout whose simulated growth reads best, is most even and best spread wins.
#include "reading_order_placement.h"

#include "text_lines.h"
#include "thin_parts.h"
#include "working_grid.h"

#include "raster.h"

#include <opencv2/imgproc.hpp>

#include <QPainter>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace callipack::subdivide {
namespace {

constexpr int kMinPixelsPerLetter = 20;     // full-resolution inside pixels a letter needs
constexpr int kMinLowPixelsPerLetter = 120; // working-grid pixels per letter we aim for
constexpr int kPad = 2;                     // outside border of the working grid (knight moves)
constexpr int kInfinity = std::numeric_limits<int>::max();
constexpr int kUnit = 5;                    // chamfer cost of one orthogonal step

// Costs of the reading path, in units of the letter spacing h = sqrt(area / n).
constexpr double kNotAdjacentCost = 10.0;   // consecutive regions that do not touch
constexpr double kLeftCost = 1.0;           // per h moved to the left
constexpr double kUpCost = 1.0;             // per h moved up
constexpr double kLineBreakDiscount = 0.8;  // of kLeftCost when going down as much as left
constexpr double kLengthCost = 0.1;         // per h of step length (prefers near neighbours)
constexpr double kStartCost = 0.05;         // per h the first letter is from the top left
constexpr double kTouchFraction = 0.3;      // shared boundary (in h) at which regions touch fully
constexpr double kNearGapFraction = 0.03;   // of the longest side: a gap that nearly touches
constexpr double kNearTouch = 0.9;          // how much a corner contact counts as touching
// With line breaks allowed, rows read left to right like text and jump back at their ends.
constexpr double kJumpCostLines = 1.5;      // consecutive regions that do not touch
constexpr double kNewLineCost = 0.5;        // a step down-and-left of at least half a line
constexpr double kBackCostLines = 3.0;      // per h left within a line, or up
constexpr double kDownCostLines = 1.5;      // per h down without going back (a column)
constexpr int kExactOrderLimit = 13;        // Held–Karp up to this many letters
// The choice between layouts, next to the reading cost of the simulated growth.
constexpr double kEvennessWeight = 4.0;     // × coefficient of variation of the cluster areas
constexpr double kSpreadWeight = 8.0;       // × relative excess of the clustering energy
constexpr int kPlacedLayouts = 4;           // layouts the letters are placed into and grown
constexpr double kUnevenLimit = 0.4;        // cluster areas' variation above which …
constexpr double kUnevenPenalty = 20.0;     // … each unit of it costs this much more
// Balancing the simulated growth by letter size.
constexpr int kBalanceRounds = 5;
constexpr double kBalancedCv = 0.1;         // stop balancing below this
constexpr double kSmallestSize = 0.6;       // balancing shrinks a letter to this much at most
constexpr int kSiteBalanceRounds = 20;
constexpr double kUnevenCv = 0.25;          // layouts more uneven than this also try balancing
constexpr double kSitePush = 0.5;           // how far a site moves toward larger neighbours
// Texts set in lines (text_lines.h): which settings are grown, and how their cost counts.
constexpr double kSettingSlack = 1.5;       // settings costing at most this × the best …
constexpr double kSettingMargin = 0.1;      // … plus this (per letter) are grown
constexpr double kSettingWeight = 1.0;      // × letters × the setting's cost per letter
// How strongly a letter's seed keeps to its site against going deeper into its region.
constexpr double kFreePull = 0.5;
constexpr double kTextPull = 2.0;

struct Parameters {
    int iterations = 30;
    int resolution = 160;
    double fill = 0.5;
    bool lineBreaks = false;
    double thinParts = 0.5;
    bool asText = true;
    double wordGap = 0.35;
    int workingPixels = kWorkingPixelsPerLetter;
};

bool boolean(const QVariantMap &parameters, const QString &name, bool fallback)
{
    const QVariant value = parameters.value(name, fallback);
    if (value.typeId() == QMetaType::Bool)
        return value.toBool();
    const QString text = value.toString().trimmed().toLower();
    if (text != QLatin1String("true") && text != QLatin1String("false"))
        throw stages::StageError(QStringLiteral("subdivide-levelset: \"%1\" must be true or false, not \"%2\"")
                                     .arg(name, value.toString()));
    return text == QLatin1String("true");
}

double number(const QVariantMap &parameters, const QString &name, double fallback, double low,
              double high, bool integer)
{
    const QVariant value = parameters.value(name, fallback);
    bool ok = false;
    const double x = value.toDouble(&ok);
    if (!ok || !std::isfinite(x) || x < low || x > high || (integer && x != std::floor(x)))
        throw stages::StageError(
            QStringLiteral("subdivide-levelset: \"%1\" must be %2 in [%3, %4], not \"%5\"")
                .arg(name, integer ? QStringLiteral("an integer") : QStringLiteral("a number"))
                .arg(low)
                .arg(high)
                .arg(value.toString()));
    return x;
}

Parameters readParameters(const QVariantMap &parameters)
{
    // The defaults repeat subdivide_levelset.json; the host normally passes resolved values.
    Parameters p;
    p.iterations = int(number(parameters, QStringLiteral("placementIterations"), p.iterations, 0,
                              200, true));
    p.resolution = int(number(parameters, QStringLiteral("placementResolution"), p.resolution, 32,
                              1024, true));
    p.fill = number(parameters, QStringLiteral("placementFill"), p.fill, 0.05, 1.0, false);
    p.thinParts = number(parameters, QStringLiteral("thinParts"), p.thinParts, 0.0, 2.0, false);
    p.lineBreaks = boolean(parameters, QStringLiteral("placementLineBreaks"), p.lineBreaks);
    p.asText = boolean(parameters, QStringLiteral("placementAsText"), p.asText);
    p.wordGap = number(parameters, QStringLiteral("wordGap"), p.wordGap, 0.0, 2.0, false);
    p.workingPixels = int(number(parameters, QStringLiteral("workingPixels"), p.workingPixels, 0,
                                 100000000, true));
    return p;
}

/// The working grid: a (downscaled) inside mask padded with outside, with geodesic distances
/// along 16 neighbours weighted 5, 7, 11 (Borgefors' chamfer, within ~2 % of Euclidean).
class Grid
{
public:
    explicit Grid(const cv::Mat1b &mask)
        : m_width(mask.cols + 2 * kPad), m_height(mask.rows + 2 * kPad)
    {
        m_inside.assign(size_t(m_width) * m_height, 0);
        for (int y = 0; y < mask.rows; ++y) {
            const uchar *row = mask.ptr<uchar>(y);
            for (int x = 0; x < mask.cols; ++x)
                if (row[x]) {
                    const int i = index(x, y);
                    m_inside[size_t(i)] = 1;
                    m_pixels.push_back(i);
                }
        }
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx) {
                const int ax = std::abs(dx), ay = std::abs(dy);
                Move m;
                m.offset = dy * m_width + dx;
                if (ax + ay == 1) {
                    m.cost = 5;
                } else if (ax == 1 && ay == 1) {
                    // Diagonal: not through a corner where both orthogonal pixels are outside.
                    m.cost = 7;
                    m.via1 = dx;
                    m.via2 = dy * m_width;
                    m.needBoth = false;
                } else if (ax + ay == 3) {
                    // Knight move: both pixels it passes between must be inside.
                    m.cost = 11;
                    if (ax == 2) {
                        m.via1 = dx / 2;
                        m.via2 = dy * m_width + dx / 2;
                    } else {
                        m.via1 = (dy / 2) * m_width;
                        m.via2 = (dy / 2) * m_width + dx;
                    }
                    m.needBoth = true;
                } else {
                    continue;
                }
                m_moves.push_back(m);
            }
    }

    int width() const { return m_width; }
    int rows() const { return m_height; }
    int x(int i) const { return i % m_width - kPad; }
    int y(int i) const { return i / m_width - kPad; }
    int index(int x, int y) const { return (y + kPad) * m_width + x + kPad; }
    bool inside(int i) const { return m_inside[size_t(i)] != 0; }
    const std::vector<int> &pixels() const { return m_pixels; }
    size_t cells() const { return m_inside.size(); }

    /// Geodesic Voronoi diagram of the sites: label[i] = site number, dist[i] = distance × 5.
    void voronoi(const std::vector<int> &sites, std::vector<int> &label,
                 std::vector<int> &dist) const
    {
        std::vector<std::vector<int>> sets;
        for (const int s : sites)
            sets.push_back({s});
        voronoiOfSets(sets, label, dist);
    }

    /// Geodesic Voronoi diagram of sets of source pixels (e.g. rasterised letters): what a
    /// front growing at a constant rate from each set claims. Shared sources go to the first set.
    void voronoiOfSets(const std::vector<std::vector<int>> &sets, std::vector<int> &label,
                       std::vector<int> &dist) const
    {
        label.assign(cells(), -1);
        dist.assign(cells(), kInfinity);
        Buckets buckets;
        for (size_t s = 0; s < sets.size(); ++s)
            for (const int p : sets[s])
                if (dist[size_t(p)] != 0) {
                    dist[size_t(p)] = 0;
                    label[size_t(p)] = int(s);
                    buckets[0].push_back(p);
                }
        propagate(buckets, 0, label, dist);
    }

    /// Lowers dist (and sets label) wherever a new source at `site` is nearer.
    void addSource(int site, int siteLabel, std::vector<int> &label, std::vector<int> &dist) const
    {
        Buckets buckets;
        dist[size_t(site)] = 0;
        label[size_t(site)] = siteLabel;
        buckets[0].push_back(site);
        propagate(buckets, 0, label, dist);
    }

    /// Calls f(q) for every inside pixel q one move away from p.
    template<typename F>
    void forEachNeighbour(int p, F &&f) const
    {
        for (const Move &m : m_moves)
            if (allowed(p, m))
                f(p + m.offset);
    }

private:
    struct Move {
        int offset = 0;
        int cost = 5;
        int via1 = 0;
        int via2 = 0;
        bool needBoth = false;
    };
    using Buckets = std::array<std::vector<int>, 12>; // Dial's circular buckets; costs ≤ 11

    bool allowed(int p, const Move &m) const
    {
        if (!m_inside[size_t(p + m.offset)])
            return false;
        if (m.via1 == 0 && m.via2 == 0)
            return true;
        const bool a = m_inside[size_t(p + m.via1)] != 0;
        const bool b = m_inside[size_t(p + m.via2)] != 0;
        return m.needBoth ? a && b : a || b;
    }

    void propagate(Buckets &buckets, int start, std::vector<int> &label,
                   std::vector<int> &dist) const
    {
        size_t pending = 0;
        for (const auto &b : buckets)
            pending += b.size();
        for (int d = start; pending > 0; ++d) {
            std::vector<int> &bucket = buckets[size_t(d % 12)];
            for (size_t k = 0; k < bucket.size(); ++k) {
                const int p = bucket[k];
                if (dist[size_t(p)] != d)
                    continue; // superseded by a shorter path
                for (const Move &m : m_moves) {
                    if (!allowed(p, m))
                        continue;
                    const int q = p + m.offset;
                    const int nd = d + m.cost;
                    if (nd < dist[size_t(q)]) {
                        dist[size_t(q)] = nd;
                        label[size_t(q)] = label[size_t(p)];
                        buckets[size_t(nd % 12)].push_back(q);
                        ++pending;
                    }
                }
            }
            pending -= bucket.size();
            bucket.clear();
        }
    }

    int m_width;
    int m_height;
    std::vector<uint8_t> m_inside;
    std::vector<int> m_pixels;
    std::vector<Move> m_moves;
};

/// Connected components of the grid under its own moves, each as its pixels.
std::vector<std::vector<int>> components(const Grid &grid)
{
    std::vector<bool> seen(grid.cells(), false);
    std::vector<std::vector<int>> result;
    for (const int p : grid.pixels()) {
        if (seen[size_t(p)])
            continue;
        std::vector<int> members{p};
        seen[size_t(p)] = true;
        for (size_t k = 0; k < members.size(); ++k)
            grid.forEachNeighbour(members[k], [&](int q) {
                if (!seen[size_t(q)]) {
                    seen[size_t(q)] = true;
                    members.push_back(q);
                }
            });
        std::sort(members.begin(), members.end());
        result.push_back(std::move(members));
    }
    return result;
}

/// Splits n letters over the components in proportion to their areas (largest remainder),
/// never more letters than a component has room for.
std::vector<int> allocate(const std::vector<std::vector<int>> &parts, int n, int perLetter)
{
    std::vector<int> count(parts.size(), 0);
    double total = 0;
    for (const auto &c : parts)
        total += double(c.size());
    std::vector<double> quota(parts.size());
    for (size_t c = 0; c < parts.size(); ++c)
        quota[c] = n * double(parts[c].size()) / total;
    for (int k = 0; k < n; ++k) {
        // Give the next letter to the component with the largest unmet quota that has room.
        int best = -1;
        double bestNeed = -std::numeric_limits<double>::infinity();
        for (size_t c = 0; c < parts.size(); ++c) {
            if (double(parts[c].size()) < double(count[c] + 1) * perLetter)
                continue;
            const double need = quota[c] - count[c];
            if (need > bestNeed) {
                bestNeed = need;
                best = int(c);
            }
        }
        if (best < 0) // nothing has room at the nominal density: the largest takes it
            best = int(std::max_element(parts.begin(), parts.end(),
                                        [](const auto &a, const auto &b) {
                                            return a.size() < b.size();
                                        })
                       - parts.begin());
        ++count[size_t(best)];
    }
    return count;
}

/// The member nearest to the mean of `members` (a pixel of the set itself).
int nearestToMean(const Grid &grid, const std::vector<int> &members)
{
    double sx = 0, sy = 0;
    for (const int p : members) {
        sx += grid.x(p);
        sy += grid.y(p);
    }
    sx /= double(members.size());
    sy /= double(members.size());
    int best = members.front();
    double bestD = std::numeric_limits<double>::infinity();
    for (const int p : members) {
        const double d = (grid.x(p) - sx) * (grid.x(p) - sx) + (grid.y(p) - sy) * (grid.y(p) - sy);
        if (d < bestD) {
            bestD = d;
            best = p;
        }
    }
    return best;
}

/// k sites from consecutive equal-count chunks of the members sorted by key.
std::vector<int> sweepSites(const Grid &grid, std::vector<int> members,
                            const std::vector<double> &key, int k)
{
    std::stable_sort(members.begin(), members.end(),
                     [&](int a, int b) { return key[size_t(a)] < key[size_t(b)]; });
    std::vector<int> sites;
    const size_t m = members.size();
    // A part with fewer cells than letters (a speck that took the letters no part had room for)
    // gives one site a cell; the caller fills the rest from free cells. Never an empty band.
    const size_t bands = std::min(m, size_t(std::max(k, 0)));
    for (size_t j = 0; j < bands; ++j) {
        const size_t from = m * j / bands, to = m * (j + 1) / bands;
        sites.push_back(nearestToMean(grid, std::vector<int>(members.begin() + long(from),
                                                             members.begin() + long(to))));
    }
    return sites;
}

/// k sites in r rows: equal-count bands by y, each cut by x.
std::vector<int> rowSites(const Grid &grid, std::vector<int> members, int k, int rows)
{
    std::stable_sort(members.begin(), members.end(),
                     [&](int a, int b) { return grid.y(a) < grid.y(b); });
    std::vector<double> byX(grid.cells(), 0.0);
    for (const int p : members)
        byX[size_t(p)] = grid.x(p);
    std::vector<int> sites;
    int assigned = 0;
    size_t from = 0;
    for (int r = 0; r < rows; ++r) {
        const int inRow = (k - assigned) / (rows - r);
        const size_t to = from + (members.size() - from) * size_t(inRow) / size_t(k - assigned);
        const std::vector<int> band(members.begin() + long(from), members.begin() + long(to));
        if (inRow > 0 && !band.empty()) {
            const std::vector<int> s = sweepSites(grid, band, byX, inRow);
            sites.insert(sites.end(), s.begin(), s.end());
        }
        assigned += inRow;
        from = to;
    }
    return sites;
}

/// k sites by geodesic farthest-point sampling from `first`.
std::vector<int> farthestSites(const Grid &grid, const std::vector<int> &members, int first, int k)
{
    std::vector<int> label, dist;
    std::vector<int> sites{first};
    grid.voronoi(sites, label, dist);
    while (int(sites.size()) < k) {
        int best = -1;
        for (const int p : members)
            if (best < 0 || dist[size_t(p)] > dist[size_t(best)])
                best = p;
        if (best < 0 || dist[size_t(best)] == 0)
            break;
        sites.push_back(best);
        grid.addSource(best, int(sites.size()) - 1, label, dist);
    }
    return sites;
}

/// Cheapest path through all nodes: cost[a][b] for stepping a → b, start[a] for beginning at a.
std::vector<int> cheapestPath(const std::vector<std::vector<double>> &cost,
                              const std::vector<double> &start, double *total)
{
    const int n = int(cost.size());
    if (n == 0) {
        *total = 0;
        return {};
    }
    if (n <= kExactOrderLimit) {
        // Held–Karp over subsets: best[mask][j] = cheapest path visiting mask, ending at j.
        const size_t full = size_t(1) << n;
        std::vector<float> best(full * size_t(n), std::numeric_limits<float>::infinity());
        std::vector<int8_t> from(full * size_t(n), -1);
        for (int j = 0; j < n; ++j)
            best[(size_t(1) << j) * size_t(n) + size_t(j)] = float(start[size_t(j)]);
        for (size_t mask = 1; mask < full; ++mask)
            for (int j = 0; j < n; ++j) {
                if (!(mask & (size_t(1) << j)))
                    continue;
                const float here = best[mask * size_t(n) + size_t(j)];
                if (!std::isfinite(here))
                    continue;
                for (int k = 0; k < n; ++k) {
                    if (mask & (size_t(1) << k))
                        continue;
                    const size_t next = (mask | (size_t(1) << k)) * size_t(n) + size_t(k);
                    const float c = here + float(cost[size_t(j)][size_t(k)]);
                    if (c < best[next]) {
                        best[next] = c;
                        from[next] = int8_t(j);
                    }
                }
            }
        int end = 0;
        for (int j = 1; j < n; ++j)
            if (best[(full - 1) * size_t(n) + size_t(j)] < best[(full - 1) * size_t(n) + size_t(end)])
                end = j;
        *total = best[(full - 1) * size_t(n) + size_t(end)];
        std::vector<int> path;
        size_t mask = full - 1;
        for (int j = end; j >= 0;) {
            path.push_back(j);
            const int previous = from[mask * size_t(n) + size_t(j)];
            mask &= ~(size_t(1) << j);
            j = previous;
        }
        std::reverse(path.begin(), path.end());
        return path;
    }

    // Many letters: greedy paths from the best starts, improved by moving segments of 1–3
    // letters (or-opt) and reversing segments (2-opt) until no move helps. The path is kept as
    // a tour through a virtual node V (index n): V → first costs start[first], last → V nothing.
    const int V = n;
    auto c = [&](int a, int b) {
        return a == V ? start[size_t(b)] : b == V ? 0.0 : cost[size_t(a)][size_t(b)];
    };
    std::vector<int> starts(static_cast<size_t>(n));
    std::iota(starts.begin(), starts.end(), 0);
    std::stable_sort(starts.begin(), starts.end(),
                     [&](int a, int b) { return start[size_t(a)] < start[size_t(b)]; });
    starts.resize(std::min<size_t>(starts.size(), 6));
    std::vector<int> bestTour;
    double bestCost = std::numeric_limits<double>::infinity();
    for (const int first : starts) {
        std::vector<int> t{V, first};
        std::vector<bool> used(size_t(n), false);
        used[size_t(first)] = true;
        while (int(t.size()) < n + 1) {
            int next = -1;
            for (int k = 0; k < n; ++k)
                if (!used[size_t(k)] && (next < 0 || c(t.back(), k) < c(t.back(), next)))
                    next = k;
            used[size_t(next)] = true;
            t.push_back(next);
        }
        const int m = n + 1; // tour length; t[m] means t[0]
        auto at = [&](int k) { return t[size_t(k % m)]; };
        std::vector<double> forward(size_t(m) + 1), backward(size_t(m) + 1);
        for (int pass = 0; pass < 200; ++pass) {
            bool improved = false;
            // Or-opt: move t[i .. i+len) between t[k] and t[k+1].
            for (int len = 1; len <= 3 && !improved; ++len)
                for (int i = 1; i + len <= n && !improved; ++i) {
                    const int a = at(i - 1), s0 = at(i), s1 = at(i + len - 1), b = at(i + len);
                    const double removed = c(a, s0) + c(s1, b) - c(a, b);
                    for (int k = 0; k < m && !improved; ++k) {
                        if (k >= i - 1 && k <= i + len - 1)
                            continue;
                        const int x = at(k), y = at(k + 1);
                        if (c(x, s0) + c(s1, y) - c(x, y) < removed - 1e-9) {
                            std::vector<int> seg(t.begin() + i, t.begin() + i + len);
                            std::vector<int> rest(t.begin(), t.begin() + i);
                            rest.insert(rest.end(), t.begin() + i + len, t.end());
                            const int x_pos = int(std::find(rest.begin(), rest.end(), x) - rest.begin());
                            rest.insert(rest.begin() + x_pos + 1, seg.begin(), seg.end());
                            t = rest;
                            improved = true;
                        }
                    }
                }
            // 2-opt: reverse t[i .. j], with prefix sums of the edges both ways.
            if (!improved) {
                for (int k = 0; k < m; ++k) {
                    forward[size_t(k) + 1] = forward[size_t(k)] + c(at(k), at(k + 1));
                    backward[size_t(k) + 1] = backward[size_t(k)] + c(at(k + 1), at(k));
                }
                for (int i = 1; i < n && !improved; ++i)
                    for (int j = i + 1; j <= n && !improved; ++j) {
                        const double inner = (backward[size_t(j)] - backward[size_t(i)])
                            - (forward[size_t(j)] - forward[size_t(i)]);
                        const double delta = c(at(i - 1), at(j)) + c(at(i), at(j + 1))
                            - c(at(i - 1), at(i)) - c(at(j), at(j + 1)) + inner;
                        if (delta < -1e-9) {
                            std::reverse(t.begin() + i, t.begin() + j + 1);
                            improved = true;
                        }
                    }
            }
            if (!improved)
                break;
        }
        double total = 0;
        for (int k = 0; k < m; ++k)
            total += c(at(k), at(k + 1));
        if (total < bestCost) {
            bestCost = total;
            bestTour = t;
        }
    }
    *total = bestCost;
    return std::vector<int>(bestTour.begin() + 1, bestTour.end());
}

/// Sizes and centroids of the regions of a labelling (grid coordinates).
struct Regions {
    std::vector<int> area;
    std::vector<double> cx, cy;
    double cv = 0.0; ///< coefficient of variation of the areas
};

Regions measureRegions(const Grid &grid, const std::vector<int> &label, size_t n)
{
    Regions r;
    r.area.assign(n, 0);
    r.cx.assign(n, 0.0);
    r.cy.assign(n, 0.0);
    for (const int p : grid.pixels()) {
        const int k = label[size_t(p)];
        if (k < 0)
            continue;
        ++r.area[size_t(k)];
        r.cx[size_t(k)] += grid.x(p);
        r.cy[size_t(k)] += grid.y(p);
    }
    double mean = 0, var = 0;
    for (size_t k = 0; k < n; ++k) {
        if (r.area[k] > 0) {
            r.cx[k] /= r.area[k];
            r.cy[k] /= r.area[k];
        }
        mean += r.area[k];
    }
    mean /= double(n);
    for (const int a : r.area)
        var += (a - mean) * (a - mean);
    r.cv = mean > 0 ? std::sqrt(var / double(n)) / mean : 0.0;
    return r;
}

/// How much each pair of regions touches, in [0, 1]: fully along a shared boundary of
/// kTouchFraction·h or more, partly along a shorter one, and up to kNearTouch across a gap
/// narrower than nearGap (regions meeting at a corner, or across a sliver): the growth may or
/// may not keep such regions in contact.
std::vector<std::vector<double>> touching(const Grid &grid, const std::vector<int> &label,
                                          size_t n, double h, double nearGap)
{
    std::vector<std::vector<int>> border(n, std::vector<int>(n, 0));
    for (const int p : grid.pixels()) {
        const int a = label[size_t(p)];
        for (const int q : {p + 1, p + grid.width()}) {
            const int b = label[size_t(q)];
            if (a >= 0 && b >= 0 && a != b) {
                ++border[size_t(a)][size_t(b)];
                ++border[size_t(b)][size_t(a)];
            }
        }
    }
    std::vector<std::vector<double>> touch(n, std::vector<double>(n, 1.0));
    for (size_t a = 0; a < n; ++a) {
        bool gapsNeeded = false;
        for (size_t b = 0; b < n; ++b) {
            if (b == a)
                continue;
            touch[a][b] = std::min(1.0, border[a][b] / (kTouchFraction * h));
            if (border[a][b] > 0)
                touch[a][b] = std::max(touch[a][b], kNearTouch);
            gapsNeeded = gapsNeeded || border[a][b] == 0;
        }
        if (!gapsNeeded)
            continue;
        // Distance from region a to the pixels of the others, within nearGap of a's box.
        int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = -1, y1 = -1;
        for (const int p : grid.pixels())
            if (label[size_t(p)] == int(a)) {
                x0 = std::min(x0, grid.x(p));
                x1 = std::max(x1, grid.x(p));
                y0 = std::min(y0, grid.y(p));
                y1 = std::max(y1, grid.y(p));
            }
        std::vector<double> gap(n, std::numeric_limits<double>::infinity());
        if (x1 < 0)
            continue;
        const int margin = int(std::ceil(nearGap)) + 2;
        const int wx0 = std::max(-kPad, x0 - margin), wy0 = std::max(-kPad, y0 - margin);
        const int wx1 = std::min(grid.width() - kPad - 1, x1 + margin);
        const int wy1 = std::min(grid.rows() - kPad - 1, y1 + margin);
        cv::Mat1b notA(wy1 - wy0 + 1, wx1 - wx0 + 1, uchar(255));
        for (int y = wy0; y <= wy1; ++y)
            for (int x = wx0; x <= wx1; ++x)
                if (label[size_t(grid.index(x, y))] == int(a))
                    notA(y - wy0, x - wx0) = 0;
        cv::Mat1f toA;
        cv::distanceTransform(notA, toA, cv::DIST_L2, cv::DIST_MASK_5);
        for (int y = wy0; y <= wy1; ++y)
            for (int x = wx0; x <= wx1; ++x) {
                const int b = label[size_t(grid.index(x, y))];
                if (b >= 0 && b != int(a))
                    gap[size_t(b)] = std::min(
                        gap[size_t(b)], std::max(0.0, double(toA(y - wy0, x - wx0)) - 1.0));
            }
        for (size_t b = 0; b < n; ++b)
            if (b != a && border[a][b] == 0 && gap[b] <= nearGap)
                touch[a][b] = kNearTouch * (1.0 - gap[b] / nearGap);
    }
    for (size_t a = 0; a < n; ++a) // symmetric: the larger estimate of either side
        for (size_t b = a + 1; b < n; ++b)
            touch[a][b] = touch[b][a] = std::max(touch[a][b], touch[b][a]);
    return touch;
}

/// The cost of stepping between regions when reading, and of starting at each.
struct ReadingCosts {
    std::vector<std::vector<double>> step;
    std::vector<double> start;
};

ReadingCosts readingCosts(const Regions &r, const std::vector<std::vector<double>> &touch,
                          double h, bool lineBreaks)
{

    const size_t n = r.area.size();
    ReadingCosts c;
    c.step.assign(n, std::vector<double>(n, 0.0));
    c.start.assign(n, 0.0);
    const double minX = *std::min_element(r.cx.begin(), r.cx.end());
    const double minY = *std::min_element(r.cy.begin(), r.cy.end());
    for (size_t a = 0; a < n; ++a) {
        c.start[a] = kStartCost * ((r.cx[a] - minX) + (r.cy[a] - minY)) / h;
        for (size_t b = 0; b < n; ++b) {
            if (a == b)
                continue;
            const double dx = (r.cx[b] - r.cx[a]) / h, dy = (r.cy[b] - r.cy[a]) / h;
            const double left = std::max(0.0, -dx), down = std::max(0.0, dy);
            const double up = std::max(0.0, -dy), length = kLengthCost * std::hypot(dx, dy);
            if (lineBreaks) {
                // Text lines: right along a line; a step down by half a line or more and to
                // the left is a new line; down without going back reads a column.
                double reading = 0.0;
                if (down >= 0.5 && left > 0)
                    reading = kNewLineCost;
                else if (down >= 0.5)
                    reading = kDownCostLines * down;
                else
                    reading = kBackCostLines * (left + up);
                c.step[a][b] = kJumpCostLines * (1.0 - touch[a][b]) + reading + length;
            } else {
                // Going left is reading backwards, unless it comes with going down: then it is
                // the carriage return to the next line, which costs less the steeper it is.
                const double lineBreak = left > 0 ? std::min(1.0, down / left) : 0.0;
                c.step[a][b] = kNotAdjacentCost * (1.0 - touch[a][b])
                    + kLeftCost * left * (1.0 - kLineBreakDiscount * lineBreak) + kUpCost * up
                    + length;
            }
        }
    }
    return c;
}

/// A relaxed layout of sites.
struct Layout {
    std::vector<int> sites;  // grid indices
    std::vector<int> label;  // per grid cell: region (site) number or -1
    Regions regions;
    double energy = 0.0;     // Σ squared geodesic distance to the own site (grid pixels²)
    std::vector<int> order;  // reading order of the regions
    double pathCost = 0.0;   // reading cost of that order over the layout's own regions
    double settingCost = 0.0; // a text setting's cost per letter (text_lines.h), 0 otherwise
    bool text = false;        // a text setting: letters stay on their lines
};

/// Lloyd's method under the geodesic metric: each site moves to the pixel of its region nearest
/// to the region's centroid, until no site moves or `iterations` are done.
Layout relax(const Grid &grid, std::vector<int> sites, int iterations,
             const stages::Progress &progress)
{
    Layout l;
    std::vector<int> dist;
    const size_t n = sites.size();
    for (int it = 0;; ++it) {
        progress.checkCanceled();
        grid.voronoi(sites, l.label, dist);
        l.regions = measureRegions(grid, l.label, n);
        if (it >= iterations)
            break;
        std::vector<int> next = sites;
        std::vector<double> bestD(n, std::numeric_limits<double>::infinity());
        for (const int p : grid.pixels()) {
            const int r = l.label[size_t(p)];
            if (r < 0)
                continue;
            const double dx = grid.x(p) - l.regions.cx[size_t(r)];
            const double dy = grid.y(p) - l.regions.cy[size_t(r)];
            const double d = dx * dx + dy * dy;
            if (d < bestD[size_t(r)]) {
                bestD[size_t(r)] = d;
                next[size_t(r)] = p;
            }
        }
        const bool settled = next == sites;
        sites = next;
        if (settled)
            break;
    }
    l.energy = 0;
    for (const int p : grid.pixels())
        if (l.label[size_t(p)] >= 0) {
            const double d = double(dist[size_t(p)]) / kUnit;
            l.energy += d * d;
        }
    l.sites = sites;
    return l;
}

/// Evens out a layout's region areas by moving its sites: each site moves toward its larger
/// neighbours (weighted by shared boundary and by how much larger they are), so the bisector
/// between them moves into the larger region. Keeps the most even layout seen.
Layout balanceSites(const Grid &grid, Layout layout, const stages::Progress &progress)
{
    const size_t n = layout.sites.size();
    Layout best = layout;
    std::vector<int> dist;
    for (int round = 0; round < kSiteBalanceRounds; ++round) {
        progress.checkCanceled();
        std::vector<std::vector<int>> border(n, std::vector<int>(n, 0));
        for (const int p : grid.pixels()) {
            const int a = layout.label[size_t(p)];
            for (const int q : {p + 1, p + grid.width()}) {
                const int b = layout.label[size_t(q)];
                if (a >= 0 && b >= 0 && a != b) {
                    ++border[size_t(a)][size_t(b)];
                    ++border[size_t(b)][size_t(a)];
                }
            }
        }
        const Regions &r = layout.regions;
        std::vector<int> next = layout.sites;
        for (size_t i = 0; i < n; ++i) {
            const double total = std::accumulate(border[i].begin(), border[i].end(), 0.0);
            if (total <= 0)
                continue;
            double px = 0, py = 0;
            const int si = layout.sites[i];
            for (size_t j = 0; j < n; ++j) {
                if (border[i][j] == 0 || r.area[j] <= r.area[i])
                    continue;
                const double weight = border[i][j] / total * double(r.area[j] - r.area[i])
                    / double(r.area[j] + r.area[i]);
                px += weight * (grid.x(layout.sites[j]) - grid.x(si));
                py += weight * (grid.y(layout.sites[j]) - grid.y(si));
            }
            if (px == 0 && py == 0)
                continue;
            // The pixel of the site's region or of a neighbour's nearest to the target.
            const double tx = grid.x(si) + kSitePush * px, ty = grid.y(si) + kSitePush * py;
            double bestD = std::numeric_limits<double>::infinity();
            for (const int p : grid.pixels()) {
                const int k = layout.label[size_t(p)];
                if (k < 0 || (size_t(k) != i && border[i][size_t(k)] == 0))
                    continue;
                const double d = (grid.x(p) - tx) * (grid.x(p) - tx) + (grid.y(p) - ty) * (grid.y(p) - ty);
                if (d < bestD) {
                    bestD = d;
                    next[i] = p;
                }
            }
        }
        // Keep sites distinct: a site that would land on another's keeps its place.
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j)
                if (j != i && next[i] == next[j])
                    next[i] = layout.sites[i];
        if (next == layout.sites)
            break;
        layout.sites = next;
        grid.voronoi(layout.sites, layout.label, dist);
        layout.regions = measureRegions(grid, layout.label, n);
        if (layout.regions.cv < best.regions.cv) {
            layout.energy = 0;
            for (const int p : grid.pixels())
                if (layout.label[size_t(p)] >= 0) {
                    const double d = double(dist[size_t(p)]) / kUnit;
                    layout.energy += d * d;
                }
            best = layout;
        }
    }
    return best;
}

/// The working room: the usable full-resolution pixels and the downscaled grid over them.
struct Room {
    cv::Mat1b inside;    // full resolution, 255 usable
    cv::Size size;
    cv::Mat1b fit;       // where letters are fitted to their regions: inside, or for a large
    double k = 1;        // container its copy on the subdivision's working grid (fit = full × k)
    cv::Mat1b low;       // working grid mask (unpadded)
    double fx = 1, fy = 1; // low = full × f
    double h = 1;        // letter spacing on the grid, sqrt(usable / n)
    double nearGap = 1;  // grid pixels
    bool lineBreaks = false;
};

/// A layout's regions at full resolution: each usable pixel takes its grid cell's region.
void fullResolutionRegions(const Room &room, const Grid &grid, const std::vector<int> &label,
                           size_t n, cv::Mat1i &labels, std::vector<cv::Rect> &boxes)
{
    labels.create(room.fit.size());
    labels.setTo(-1);
    boxes.assign(n, cv::Rect());
    const double fx = room.fx / room.k, fy = room.fy / room.k;
    for (int y = 0; y < room.fit.rows; ++y) {
        const uchar *in = room.fit.ptr<uchar>(y);
        int *out = labels.ptr<int>(y);
        const int ly = std::min(room.low.rows - 1, int((y + 0.5) * fy));
        for (int x = 0; x < room.fit.cols; ++x) {
            if (!in[x])
                continue;
            const int lx = std::min(room.low.cols - 1, int((x + 0.5) * fx));
            const int r = label[size_t(grid.index(lx, ly))];
            if (r < 0)
                continue;
            out[x] = r;
            cv::Rect &b = boxes[size_t(r)];
            b = b.empty() ? cv::Rect(x, y, 1, 1) : (b | cv::Rect(x, y, 1, 1));
        }
    }
}

/// The letter's seed in its region (full resolution): the most interior pixel near the
/// layout's site, angle 0 (upright letters read best), and the largest scale, up to `fill` of the
/// region's area for the glyph's box, at which 95 % of the rasterised letter lies in the region.
model::Seed fitLetter(const QPainterPath &shape, const cv::Mat1i &labels, int region,
                      const cv::Rect &box, const QPointF &site, double fill, double pull)
{
    // Region mask over its box, with a clear border so the region's edge counts as boundary.
    cv::Mat1b sub = cv::Mat1b::zeros(box.height + 2, box.width + 2);
    int area = 0;
    for (int y = 0; y < box.height; ++y) {
        const int *row = labels.ptr<int>(box.y + y);
        uchar *out = sub.ptr<uchar>(y + 1);
        for (int x = 0; x < box.width; ++x)
            if (row[box.x + x] == region) {
                out[x + 1] = 255;
                ++area;
            }
    }
    double cx = 0, cy = 0;
    // The anchor: the layout's site (the centroid after Lloyd; off it after balancing).
    cx = site.x() - box.x;
    cy = site.y() - box.y;
    cv::Mat1f depth;
    cv::distanceTransform(sub, depth, cv::DIST_L2, cv::DIST_MASK_5);
    cv::Point best{std::clamp(int(cx), 0, box.width - 1), std::clamp(int(cy), 0, box.height - 1)};
    double bestScore = -std::numeric_limits<double>::infinity();
    for (int y = 0; y < box.height; ++y)
        for (int x = 0; x < box.width; ++x) {
            const float r = depth(y + 1, x + 1);
            if (r <= 0)
                continue;
            const double score = r - pull * std::hypot(x - cx, y - cy);
            if (score > bestScore) {
                bestScore = score;
                best = {x, y};
            }
        }
    const double radius = depth(best.y + 1, best.x + 1);

    model::Seed seed;
    seed.position = QPointF(box.x + best.x, box.y + best.y);
    seed.angle = 0.0;
    QRectF em = shape.boundingRect();
    if (em.width() <= 0 || em.height() <= 0)
        em = QRectF(0, 0, 0.6, 0.7); // a blank: any modest box
    const double byArea = std::sqrt(fill * area / (em.width() * em.height())) / 100.0;
    const double byDepth = 2.5 * radius / std::hypot(em.width(), em.height()) / 100.0;
    seed.scale = std::max(1e-3, std::min(byArea, byDepth));

    // Shrink until at least 95 % of the rasterised letter lies in its region.
    for (int attempt = 0; attempt < 40; ++attempt) {
        const QTransform t = letterTransform(shape, seed);
        const QRect device = t.mapRect(shape.boundingRect()).toAlignedRect().adjusted(-1, -1, 1, 1);
        const cv::Mat1b ink = rasterizePath(
            shape, t * QTransform::fromTranslate(-device.x(), -device.y()),
            cv::Size(std::max(1, device.width()), std::max(1, device.height())));
        int total = 0, in = 0;
        for (int y = 0; y < ink.rows; ++y)
            for (int x = 0; x < ink.cols; ++x) {
                if (!ink(y, x))
                    continue;
                ++total;
                const int gx = device.x() + x, gy = device.y() + y;
                if (gx >= 0 && gy >= 0 && gx < labels.cols && gy < labels.rows
                    && labels(gy, gx) == region)
                    ++in;
            }
        if (total == 0 || in >= 0.95 * total || std::max(device.width(), device.height()) <= 4)
            break;
        seed.scale *= 0.9;
    }
    return seed;
}

/// The clusters the level-set growth of §3.2 would grow from the letters, simulated on the
/// working grid: a constant-rate front from each rasterised letter (its seed pixel when the
/// letter is too small to cover a grid pixel). Labels are letter numbers.
std::vector<int> simulateGrowth(const Room &room, const Grid &grid,
                                const QVector<QPainterPath> &shapes,
                                const QVector<model::Seed> &seeds)
{
    std::vector<std::vector<int>> sets(static_cast<size_t>(seeds.size()));
    const QTransform toGrid = QTransform::fromScale(room.fx, room.fy);
    for (int i = 0; i < seeds.size(); ++i) {
        const QTransform t = letterTransform(shapes[i], seeds[i]) * toGrid;
        const QRect device = t.mapRect(shapes[i].boundingRect()).toAlignedRect().adjusted(-1, -1, 1, 1)
                                 & QRect(0, 0, room.low.cols, room.low.rows);
        if (!device.isEmpty() && !shapes[i].isEmpty()) {
            const cv::Mat1b ink =
                rasterizePath(shapes[i], t * QTransform::fromTranslate(-device.x(), -device.y()),
                              cv::Size(device.width(), device.height()));
            for (int y = 0; y < ink.rows; ++y)
                for (int x = 0; x < ink.cols; ++x) {
                    const int p = grid.index(device.x() + x, device.y() + y);
                    if (ink(y, x) && grid.inside(p))
                        sets[size_t(i)].push_back(p);
                }
        }
        if (sets[size_t(i)].empty()) {
            const QPointF c = toGrid.map(seeds[i].position + QPointF(0.5, 0.5));
            int best = grid.pixels().front();
            double bestD = std::numeric_limits<double>::infinity();
            for (const int p : grid.pixels()) {
                const double d = std::hypot(grid.x(p) + 0.5 - c.x(), grid.y(p) + 0.5 - c.y());
                if (d < bestD) {
                    bestD = d;
                    best = p;
                }
            }
            sets[size_t(i)].push_back(best);
        }
    }
    std::vector<int> label, dist;
    grid.voronoiOfSets(sets, label, dist);
    return label;
}

/// The letters placed into one layout, and how their simulated growth turned out.
struct Placement {
    QVector<model::Seed> seeds;
    double cv = std::numeric_limits<double>::infinity(); ///< of the simulated clusters' areas
    double readingCost = 0.0; ///< of the letters' order over the simulated clusters
    double score = std::numeric_limits<double>::infinity();
};

Placement placeIntoLayout(const Room &room, const Grid &grid, const Layout &layout,
                          const QVector<QPainterPath> &shapes, double fill,
                          const stages::Progress &progress)
{
    const int n = int(shapes.size());
    cv::Mat1i labels;
    std::vector<cv::Rect> boxes;
    fullResolutionRegions(room, grid, layout.label, size_t(n), labels, boxes);

    QVector<model::Seed> seeds(n);
    std::vector<double> largest(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        progress.checkCanceled();
        const int region = layout.order[size_t(i)];
        const int p = layout.sites[size_t(region)];
        const QPointF site((grid.x(p) + 0.5) / room.fx - 0.5, (grid.y(p) + 0.5) / room.fy - 0.5);
        if (boxes[size_t(region)].empty()) {
            // The region vanished at full resolution: the letter stays tiny on its site.
            seeds[i].position = site;
            seeds[i].scale = 0.05;
        } else {
            // A text's letters stay near their line's middle; free sites may drift inwards.
            seeds[i] = fitLetter(shapes[i], labels, region, boxes[size_t(region)], site * room.k, fill,
                                 layout.text ? kTextPull : kFreePull);
            seeds[i].position /= room.k;
            seeds[i].scale /= room.k;
        }
        largest[size_t(i)] = seeds[i].scale;
    }
    // One type size for the word: no letter larger than the median fit. A letter much larger
    // than its neighbours reaches its region's edges first and grows into theirs.
    std::vector<double> sorted = largest;
    std::nth_element(sorted.begin(), sorted.begin() + long(n / 2), sorted.end());
    std::vector<double> smallest(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        seeds[i].scale = std::min(largest[size_t(i)], sorted[size_t(n / 2)]);
        smallest[size_t(i)] = kSmallestSize * seeds[i].scale;
    }

    // Balance the growth: a letter whose cluster grows too large shrinks, one whose cluster
    // stays small grows (never beyond its region), for a few rounds; keep the most even.
    Placement best;
    std::vector<int> bestLabel;
    for (int round = 0; round <= kBalanceRounds; ++round) {
        progress.checkCanceled();
        std::vector<int> label = simulateGrowth(room, grid, shapes, seeds);
        const Regions grown = measureRegions(grid, label, size_t(n));
        if (grown.cv < best.cv) {
            best.seeds = seeds;
            best.cv = grown.cv;
            bestLabel = std::move(label);
        }
        if (grown.cv <= kBalancedCv || round == kBalanceRounds)
            break;
        const double mean = std::accumulate(grown.area.begin(), grown.area.end(), 0.0) / n;
        for (int i = 0; i < n; ++i) {
            const double ratio = std::max(0.1, grown.area[size_t(i)] / mean);
            const double factor = std::clamp(1.0 / std::sqrt(ratio), 0.7, 1.3);
            seeds[i].scale = std::clamp(seeds[i].scale * factor, smallest[size_t(i)],
                                        largest[size_t(i)]);
        }
    }
    // How the word reads over the clusters it grows.
    const Regions grown = measureRegions(grid, bestLabel, size_t(n));
    const ReadingCosts costs =
        readingCosts(grown, touching(grid, bestLabel, size_t(n), room.h, room.nearGap), room.h,
                     room.lineBreaks);
    best.readingCost = costs.start[0];
    for (int i = 1; i < n; ++i)
        best.readingCost += costs.step[size_t(i - 1)][size_t(i)];
    return best;
}

/// Word regions (issue 14, Fig. 12 and 17b): each region's words are placed inside its curve and
/// the rest of the text outside every region, each part set as a text of its own.
stages::PlacementResult placeWithWordRegions(const stages::PlacementInput &input, const QVariantMap &parameters,
                                             stages::Progress &progress)
{
    const int n = int(input.letterShapes.size());
    QVector<model::ConstraintCurve> others;
    QVector<const model::ConstraintCurve *> regions;
    for (const model::ConstraintCurve &c : input.constraints) {
        if (c.kind == model::ConstraintCurve::Kind::WordRegion)
            regions.append(&c);
        else
            others.append(c);
    }
    stages::PlacementResult result;
    result.seeds.resize(n);
    const QSize size = input.container.size();
    QImage inRegions(size, QImage::Format_Grayscale8);
    inRegions.fill(0);
    {
        QPainter p(&inRegions);
        p.setPen(Qt::NoPen);
        p.setBrush(Qt::white);
        for (const model::ConstraintCurve *c : regions)
            p.drawPolygon(c->polygon);
    }
    for (int part = 0; part <= regions.size(); ++part) {
        // Part k < regions: region k's words, inside it; the last part: the rest, outside all.
        QVector<int> letters;
        for (int i = 0; i < n; ++i) {
            const int word = input.text.word(i);
            int owner = int(regions.size());
            for (int k = 0; k < regions.size() && owner == regions.size(); ++k)
                if (regions[k]->words.contains(word))
                    owner = k;
            if (owner == part)
                letters.append(i);
        }
        if (letters.isEmpty())
            continue;
        QImage mask(size, QImage::Format_Grayscale8);
        if (part < regions.size()) {
            mask.fill(0);
            QPainter p(&mask);
            p.setPen(Qt::NoPen);
            p.setBrush(Qt::white);
            p.drawPolygon(regions[part]->polygon);
        } else {
            mask = inRegions;
            mask.invertPixels();
        }
        stages::PlacementInput sub;
        sub.container = input.container.copy();
        for (int y = 0; y < size.height(); ++y) {
            uchar *row = sub.container.scanLine(y);
            const uchar *m = mask.constScanLine(y);
            for (int x = 0; x < size.width(); ++x)
                if (m[x] < 128)
                    row[x] = 255; // outside this part
        }
        sub.constraints = others;
        sub.text.rightToLeft = input.text.rightToLeft;
        for (const int i : letters) {
            sub.letterShapes.append(input.letterShapes[i]);
            sub.text.words.append(input.text.word(i));
            sub.text.lines.append(input.text.line(i));
        }
        stages::PlacementResult placed;
        try {
            placed = placeLettersInReadingOrder(sub, parameters, progress);
        } catch (const stages::StageError &e) {
            throw stages::StageError(part < regions.size()
                                         ? QStringLiteral("Word region %1: %2").arg(part + 1).arg(e.message())
                                         : QStringLiteral("Outside the word regions: %1").arg(e.message()));
        }
        for (int k = 0; k < letters.size(); ++k)
            result.seeds[letters[k]] = placed.seeds[k];
        result.exclusions += placed.exclusions;
        for (const QString &note : std::as_const(placed.notes))
            result.notes << (part < regions.size() ? QStringLiteral("word region %1: %2").arg(part + 1).arg(note) : note);
    }
    return result;
}

} // namespace

stages::PlacementResult placeLettersInReadingOrder(const stages::PlacementInput &input,
                                                   const QVariantMap &parameters,
                                                   stages::Progress &progress)
{
    if (std::any_of(input.constraints.begin(), input.constraints.end(), [](const model::ConstraintCurve &c) {
            return c.kind == model::ConstraintCurve::Kind::WordRegion;
        }))
        return placeWithWordRegions(input, parameters, progress);
    const Parameters params = readParameters(parameters);
    const int n = int(input.letterShapes.size());
    if (input.container.isNull() || input.container.width() <= 0)
        throw stages::StageError(QStringLiteral("There is no container to place letters in."));

    // The room: inside the container, outside every exclusion curve.
    Room room;
    room.lineBreaks = params.lineBreaks;
    room.inside = insideMask(input.container);
    room.size = room.inside.size();
    room.inside.setTo(0, constraintMasks(input.constraints, room.size).excluded);
    stages::PlacementResult result;
    if (n > 0 && countSet(room.inside) >= n * kMinPixelsPerLetter) {
        // Thin parts are drawn from the container, not packed (issue 13): left out before the
        // letters are placed, so no letter is placed into a leg and no region spans two.
        const ThinParts thin = findThinParts(room.inside, n, params.thinParts, params.workingPixels);
        if (!thin.curves.isEmpty() && thin.usableAfter >= n * kMinPixelsPerLetter) {
            room.inside.setTo(0, thin.excluded);
            result.exclusions = thin.curves;
            const QString detail = QStringLiteral("narrower than %1 px (%2 of the letter height, %3 px)")
                                       .arg(qRound(thin.width))
                                       .arg(params.thinParts)
                                       .arg(qRound(thin.letterHeight));
            const QString share = QString::number(100.0 * (thin.usableBefore - thin.usableAfter) / std::max(1, thin.usableBefore), 'f', 1);
            result.notes << (thin.curves.size() == 1
                                 ? QStringLiteral("1 thin part of the shape, %1, is drawn from the container: %2 % of the shape").arg(detail, share)
                                 : QStringLiteral("%1 thin parts of the shape, %2, are drawn from the container: %3 % of the shape")
                                       .arg(thin.curves.size())
                                       .arg(detail, share));
        }
    }
    const int usable = countSet(room.inside);
    if (usable == 0)
        throw stages::StageError(QStringLiteral(
            "The container is empty (no inside pixel outside the exclusion curves): there is "
            "nowhere to place letters."));
    if (n == 0)
        return result;
    if (usable < n * kMinPixelsPerLetter)
        throw stages::StageError(
            QStringLiteral("The container has room for at most %1 letters (%2 usable pixels, "
                           "%3 per letter), but the word has %4.")
                .arg(usable / kMinPixelsPerLetter)
                .arg(usable)
                .arg(kMinPixelsPerLetter)
                .arg(n));
    {
        // Room counts only in parts a letter fits in: a field of specks (40,000 one-pixel dots)
        // has usable pixels enough but no place for a single letter (issue 19, item 1).
        cv::Mat labels, stats, centroids;
        const int parts = cv::connectedComponentsWithStats(room.inside, labels, stats, centroids, 8, CV_32S);
        int roomy = 0, largest = 0;
        for (int c = 1; c < parts; ++c) {
            const int area = stats.at<int>(c, cv::CC_STAT_AREA);
            largest = std::max(largest, area);
            if (area >= kMinPixelsPerLetter)
                roomy += area;
        }
        if (roomy < n * kMinPixelsPerLetter)
            throw stages::StageError(
                QStringLiteral("The container has room for at most %1 letters: its %2 usable pixels lie in %3 "
                               "parts, the largest of %4 pixels, and a letter needs about %5 in one part; "
                               "the text has %6.")
                    .arg(roomy / kMinPixelsPerLetter)
                    .arg(usable)
                    .arg(parts - 1)
                    .arg(largest)
                    .arg(kMinPixelsPerLetter)
                    .arg(n));
    }
    const QString message = QStringLiteral("Placing letters in reading order");
    progress.report(0.0, message);

    // The working grid: longest side about `resolution`, finer when the letters need it.
    const cv::Size size = room.size;
    double factor = std::min(1.0, params.resolution / double(std::max(size.width, size.height)));
    factor = std::min(1.0, std::max(factor, std::sqrt(double(n) * kMinLowPixelsPerLetter / usable)));
    if (factor < 1.0) {
        room.low = downscaledMask(room.inside, factor);
        if (countSet(room.low) < n * 4) // downscaling lost too much: work at full resolution
            room.low = room.inside.clone();
    } else {
        room.low = room.inside.clone();
    }
    room.fx = double(room.low.cols) / size.width;
    room.fy = double(room.low.rows) / size.height;
    // Letters are fitted to their regions on the subdivision's working grid (working_grid.h,
    // issue 16): the regions are cells of the placement's grid either way, and a 16 MP
    // container's full-resolution copy of them cost more than the rest of the placement.
    const double target = workingTarget(n, params.workingPixels);
    if (params.workingPixels > 0 && usable > target) {
        room.k = std::sqrt(target / usable);
        room.fit = downscaledMask(room.inside, room.k);
    } else {
        room.fit = room.inside;
    }
    const Grid grid(room.low);
    room.h = std::sqrt(double(grid.pixels().size()) / n);
    room.nearGap = kNearGapFraction * std::max(room.low.cols, room.low.rows);

    // Letters per connected part of the shape, in proportion to area.
    const std::vector<std::vector<int>> parts = components(grid);
    const int lowPerLetter = std::max(1, int(kMinPixelsPerLetter * room.fx * room.fy));
    const std::vector<int> perPart = allocate(parts, n, lowPerLetter);

    // Keys for the deterministic starting layouts.
    cv::Mat1f depth;
    {
        cv::Mat1b padded;
        cv::copyMakeBorder(room.low, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
        cv::distanceTransform(padded, depth, cv::DIST_L2, cv::DIST_MASK_5);
    }
    std::vector<double> keyX(grid.cells(), 0.0), keyY(grid.cells(), 0.0),
        keyG(grid.cells(), 0.0);
    std::vector<int> deepest(parts.size(), -1);
    for (size_t c = 0; c < parts.size(); ++c) {
        for (const int p : parts[c]) {
            keyX[size_t(p)] = grid.x(p);
            keyY[size_t(p)] = grid.y(p);
            if (deepest[c] < 0
                || depth(grid.y(p) + 1, grid.x(p) + 1)
                       > depth(grid.y(deepest[c]) + 1, grid.x(deepest[c]) + 1))
                deepest[c] = p;
        }
        if (perPart[c] == 0)
            continue;
        // Geodesic diameter: the end farthest from the deepest pixel, and the end farthest from
        // that; the sweep runs from whichever end is nearer the top left.
        std::vector<int> label, dist;
        grid.voronoi({deepest[c]}, label, dist);
        int e0 = parts[c].front();
        for (const int p : parts[c])
            if (dist[size_t(p)] > dist[size_t(e0)])
                e0 = p;
        std::vector<int> d0;
        grid.voronoi({e0}, label, d0);
        int e1 = e0;
        for (const int p : parts[c])
            if (d0[size_t(p)] > d0[size_t(e1)])
                e1 = p;
        std::vector<int> d1;
        grid.voronoi({e1}, label, d1);
        const bool fromE0 = grid.x(e0) + grid.y(e0) <= grid.x(e1) + grid.y(e1);
        for (const int p : parts[c])
            keyG[size_t(p)] = fromE0 ? d0[size_t(p)] : d1[size_t(p)];
    }

    enum class Start { Farthest, SweepX, SweepY, Geodesic, Rows2, Rows3 };
    std::vector<Start> starts{Start::Farthest, Start::SweepX, Start::SweepY, Start::Geodesic};
    if (n >= 4)
        starts.push_back(Start::Rows2);
    if (n >= 6)
        starts.push_back(Start::Rows3);

    std::vector<Layout> layouts;
    if (params.asText) {
        // The text set in lines inside the shape (issue 14, text_lines.h): each setting's sites
        // are the letters in text order, so the order is the letters' own.
        std::vector<double> widths;
        for (const QPainterPath &shape : input.letterShapes)
            widths.push_back(shape.isEmpty() ? 0.5 : shape.boundingRect().width());
        TextSettingOptions options;
        options.wordGap = params.wordGap;
        options.best = kPlacedLayouts;
        const std::vector<TextSetting> settings = setText(room.low, widths, input.text, options);
        for (const TextSetting &setting : settings) {
            // Only settings nearly as good as the best go on to be grown and judged.
            if (setting.cost > kSettingSlack * settings.front().cost + kSettingMargin)
                continue;
            std::vector<int> sites;
            std::vector<char> taken(grid.cells(), 0);
            for (const cv::Point &p : setting.sites) {
                int site = grid.index(p.x, p.y);
                if (taken[size_t(site)]) {
                    // Two letters on one working pixel (a tiny run): the nearest free one.
                    double bestD = std::numeric_limits<double>::infinity();
                    for (const int q : grid.pixels()) {
                        const double d = std::hypot(grid.x(q) - p.x, grid.y(q) - p.y);
                        if (!taken[size_t(q)] && d < bestD) {
                            bestD = d;
                            site = q;
                        }
                    }
                }
                taken[size_t(site)] = 1;
                sites.push_back(site);
            }
            Layout l = relax(grid, sites, 0, progress);
            l.settingCost = setting.cost;
            l.text = true;
            l.order.resize(size_t(n));
            std::iota(l.order.begin(), l.order.end(), 0);
            const ReadingCosts costs = readingCosts(
                l.regions, touching(grid, l.label, size_t(n), room.h, room.nearGap), room.h, true);
            l.pathCost = costs.start[0];
            for (int i = 1; i < n; ++i)
                l.pathCost += costs.step[size_t(i - 1)][size_t(i)];
            layouts.push_back(std::move(l));
        }
        if (!layouts.empty()) {
            room.lineBreaks = true; // the growth is judged as lines of text
            starts.clear();
        }
    }
    for (size_t s = 0; s < starts.size(); ++s) {
        std::vector<int> sites;
        for (size_t c = 0; c < parts.size(); ++c) {
            const int k = perPart[c];
            if (k == 0)
                continue;
            std::vector<int> partSites;
            switch (starts[s]) {
            case Start::Farthest: partSites = farthestSites(grid, parts[c], deepest[c], k); break;
            case Start::SweepX: partSites = sweepSites(grid, parts[c], keyX, k); break;
            case Start::SweepY: partSites = sweepSites(grid, parts[c], keyY, k); break;
            case Start::Geodesic: partSites = sweepSites(grid, parts[c], keyG, k); break;
            case Start::Rows2: partSites = rowSites(grid, parts[c], k, std::min(k, 2)); break;
            case Start::Rows3: partSites = rowSites(grid, parts[c], k, std::min(k, 3)); break;
            }
            sites.insert(sites.end(), partSites.begin(), partSites.end());
        }
        // Sites must be distinct pixels; missing ones (tiny parts) take free pixels.
        std::sort(sites.begin(), sites.end());
        sites.erase(std::unique(sites.begin(), sites.end()), sites.end());
        for (const int p : grid.pixels()) {
            if (int(sites.size()) >= n)
                break;
            if (!std::binary_search(sites.begin(), sites.end(), p))
                sites.insert(std::lower_bound(sites.begin(), sites.end(), p), p);
        }
        std::vector<Layout> candidates{relax(grid, sites, params.iterations, progress)};
        if (candidates.front().regions.cv > kUnevenCv)
            candidates.push_back(balanceSites(grid, candidates.front(), progress));
        for (Layout &l : candidates) {
            const ReadingCosts costs = readingCosts(
                l.regions, touching(grid, l.label, size_t(n), room.h, room.nearGap), room.h,
                room.lineBreaks);
            l.order = cheapestPath(costs.step, costs.start, &l.pathCost);
            const bool seen = std::any_of(layouts.begin(), layouts.end(), [&](const Layout &o) {
                std::vector<int> a = o.sites, b = l.sites;
                std::sort(a.begin(), a.end());
                std::sort(b.begin(), b.end());
                return a == b; // another start relaxed to the same layout
            });
            if (!seen)
                layouts.push_back(std::move(l));
        }
        progress.report(0.6 * double(s + 1) / double(starts.size()), message);
    }

    // Place the letters into the most promising layouts (by the same score over the layouts'
    // own regions); keep the one whose growth reads best, is most even and is spread most
    // evenly over the shape.
    double leastEnergy = std::numeric_limits<double>::infinity();
    for (const Layout &l : layouts)
        leastEnergy = std::min(leastEnergy, l.energy);
    auto score = [&](double readingCost, double cv, const Layout &l) {
        return readingCost + kEvennessWeight * cv + kUnevenPenalty * std::max(0.0, cv - kUnevenLimit)
            + kSpreadWeight * (leastEnergy > 0 ? l.energy / leastEnergy - 1.0 : 0.0)
            + kSettingWeight * n * l.settingCost;
    };
    std::stable_sort(layouts.begin(), layouts.end(), [&](const Layout &a, const Layout &b) {
        return score(a.pathCost, a.regions.cv, a) < score(b.pathCost, b.regions.cv, b);
    });
    layouts.resize(std::min(layouts.size(), size_t(kPlacedLayouts)));
    Placement chosen;
    for (size_t i = 0; i < layouts.size(); ++i) {
        Placement p = placeIntoLayout(room, grid, layouts[i], input.letterShapes, params.fill,
                                      progress);
        p.score = score(p.readingCost, p.cv, layouts[i]);
        if (p.score < chosen.score)
            chosen = std::move(p);
        progress.report(0.6 + 0.4 * double(i + 1) / double(layouts.size()), message);
    }
    result.seeds = chosen.seeds;
    return result;
}

} // namespace callipack::subdivide
