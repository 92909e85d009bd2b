// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The automatic placement's working grid (reading_order_placement.cpp; docs/placement.md, "The
// method"): the usable pixels downscaled and padded, geodesic distances over them, and what a
// labelling of the grid measures — region sizes and centroids, how much regions touch.
#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

namespace callipack::subdivide::placement {

constexpr int kPad = 2;                     // outside border of the working grid (knight moves)
constexpr int kInfinity = std::numeric_limits<int>::max();
constexpr int kUnit = 5;                    // chamfer cost of one orthogonal step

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
std::vector<std::vector<int>> components(const Grid &grid);

/// Sizes and centroids of the regions of a labelling (grid coordinates).
struct Regions {
    std::vector<int> area;
    std::vector<double> cx, cy;
    double cv = 0.0; ///< coefficient of variation of the areas
};

/// The regions' sizes and centroids for the labels 0 … n − 1 of `label` (per grid cell, −1 none).
Regions measureRegions(const Grid &grid, const std::vector<int> &label, size_t n);

/// How much each pair of regions touches, in [0, 1]: fully along a shared boundary of
/// kTouchFraction·h or more, partly along a shorter one, and up to kNearTouch across a gap
/// narrower than nearGap (regions meeting at a corner, or across a sliver): the growth may or
/// may not keep such regions in contact.
std::vector<std::vector<double>> touching(const Grid &grid, const std::vector<int> &label,
                                          size_t n, double h, double nearGap);

} // namespace callipack::subdivide::placement
