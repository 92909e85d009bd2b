// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The reading order of a layout's regions (docs/placement.md, step 5): what each step from one
// region to another costs a reader, and the cheapest path through all of them.
#include "geodesic_grid.h"

#include <vector>

namespace callipack::subdivide::placement {

/// Cheapest path through all nodes: cost[a][b] for stepping a → b, start[a] for beginning at a.
std::vector<int> cheapestPath(const std::vector<std::vector<double>> &cost,
                              const std::vector<double> &start, double *total);

/// The cost of stepping between regions when reading, and of starting at each.
struct ReadingCosts {
    std::vector<std::vector<double>> step;
    std::vector<double> start;
};

/// The step and start costs over regions `r` that touch as `touch` says (touching()), in units of
/// the letter spacing `h`; `lineBreaks` reads rows as text lines that jump back at their ends.
ReadingCosts readingCosts(const Regions &r, const std::vector<std::vector<double>> &touch,
                          double h, bool lineBreaks);

} // namespace callipack::subdivide::placement
