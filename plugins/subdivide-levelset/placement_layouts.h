// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The automatic placement's layouts of sites (docs/placement.md, steps 1–4): letters per part,
// deterministic starting layouts, geodesic Lloyd relaxation and the evening-out of uneven ones.
#include "geodesic_grid.h"

#include <callipack/stages/progress.h>

#include <vector>

namespace callipack::subdivide::placement {

/// Splits n letters over the components in proportion to their areas (largest remainder),
/// never more letters than a component has room for.
std::vector<int> allocate(const std::vector<std::vector<int>> &parts, int n, int perLetter);

/// The member nearest to the mean of `members` (a pixel of the set itself).
int nearestToMean(const Grid &grid, const std::vector<int> &members);

/// k sites from consecutive equal-count chunks of the members sorted by key.
std::vector<int> sweepSites(const Grid &grid, std::vector<int> members,
                            const std::vector<double> &key, int k);

/// k sites in r rows: equal-count bands by y, each cut by x.
std::vector<int> rowSites(const Grid &grid, std::vector<int> members, int k, int rows);

/// k sites by geodesic farthest-point sampling from `first`.
std::vector<int> farthestSites(const Grid &grid, const std::vector<int> &members, int first, int k);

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
             const stages::Progress &progress);

/// Evens out a layout's region areas by moving its sites: each site moves toward its larger
/// neighbours (weighted by shared boundary and by how much larger they are), so the bisector
/// between them moves into the larger region. Keeps the most even layout seen.
Layout balanceSites(const Grid &grid, Layout layout, const stages::Progress &progress);

} // namespace callipack::subdivide::placement
