// SPDX-License-Identifier: GPL-3.0-or-later
#include "reading_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace callipack::subdivide::placement {
namespace {

// Costs of the reading path, in units of the letter spacing h = sqrt(area / n).
constexpr double kNotAdjacentCost = 10.0;   // consecutive regions that do not touch
constexpr double kLeftCost = 1.0;           // per h moved to the left
constexpr double kUpCost = 1.0;             // per h moved up
constexpr double kLineBreakDiscount = 0.8;  // of kLeftCost when going down as much as left
constexpr double kLengthCost = 0.1;         // per h of step length (prefers near neighbours)
constexpr double kStartCost = 0.05;         // per h the first letter is from the top left
// With line breaks allowed, rows read left to right like text and jump back at their ends.
constexpr double kJumpCostLines = 1.5;      // consecutive regions that do not touch
constexpr double kNewLineCost = 0.5;        // a step down-and-left of at least half a line
constexpr double kBackCostLines = 3.0;      // per h left within a line, or up
constexpr double kDownCostLines = 1.5;      // per h down without going back (a column)
constexpr int kExactOrderLimit = 13;        // Held–Karp up to this many letters

} // namespace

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

} // namespace callipack::subdivide::placement
