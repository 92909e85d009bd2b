// SPDX-License-Identifier: GPL-3.0-or-later
#include "placement_layouts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace callipack::subdivide::placement {
namespace {

constexpr int kSiteBalanceRounds = 20;
constexpr double kSitePush = 0.5;           // how far a site moves toward larger neighbours

} // namespace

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

} // namespace callipack::subdivide::placement
