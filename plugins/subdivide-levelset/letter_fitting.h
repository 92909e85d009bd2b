// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Letters into a layout's regions (docs/placement.md, steps 6–7): each letter fitted to its
// region at full resolution (or the subdivision's working grid), one type size, and the
// level-set growth of §3.2 simulated on the placement's grid to balance the letters' sizes.
#include "placement_layouts.h"

#include <callipack/model/project.h>
#include <callipack/stages/progress.h>

#include <QPainterPath>
#include <QVector>

#include <opencv2/core.hpp>

#include <limits>
#include <vector>

namespace callipack::subdivide::placement {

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
                           size_t n, cv::Mat1i &labels, std::vector<cv::Rect> &boxes);

/// The letter's seed in its region (full resolution): the most interior pixel near the
/// layout's site, angle 0 (upright letters read best), and the largest scale, up to `fill` of the
/// region's area for the glyph's box, at which 95 % of the rasterised letter lies in the region.
model::Seed fitLetter(const QPainterPath &shape, const cv::Mat1i &labels, int region,
                      const cv::Rect &box, const QPointF &site, double fill, double pull);

/// The clusters the level-set growth of §3.2 would grow from the letters, simulated on the
/// working grid: a constant-rate front from each rasterised letter (its seed pixel when the
/// letter is too small to cover a grid pixel). Labels are letter numbers.
std::vector<int> simulateGrowth(const Room &room, const Grid &grid,
                                const QVector<QPainterPath> &shapes,
                                const QVector<model::Seed> &seeds);

/// The letters placed into one layout, and how their simulated growth turned out.
struct Placement {
    QVector<model::Seed> seeds;
    double cv = std::numeric_limits<double>::infinity(); ///< of the simulated clusters' areas
    double readingCost = 0.0; ///< of the letters' order over the simulated clusters
    double score = std::numeric_limits<double>::infinity();
};

/// The letters `shapes` placed into `layout` (letter i into region layout.order[i]), their sizes
/// balanced over a few rounds of simulated growth; the most even round, with its reading cost.
Placement placeIntoLayout(const Room &room, const Grid &grid, const Layout &layout,
                          const QVector<QPainterPath> &shapes, double fill,
                          const stages::Progress &progress);

} // namespace callipack::subdivide::placement
