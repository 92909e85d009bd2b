// SPDX-License-Identifier: GPL-3.0-or-later
#include "geodesic_grid.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace callipack::subdivide::placement {
namespace {

constexpr double kTouchFraction = 0.3;      // shared boundary (in h) at which regions touch fully
constexpr double kNearTouch = 0.9;          // how much a corner contact counts as touching

} // namespace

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

} // namespace callipack::subdivide::placement
