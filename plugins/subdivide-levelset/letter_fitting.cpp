// SPDX-License-Identifier: GPL-3.0-or-later
#include "letter_fitting.h"

#include "raster.h"
#include "reading_path.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace callipack::subdivide::placement {
namespace {

// Balancing the simulated growth by letter size.
constexpr int kBalanceRounds = 5;
constexpr double kBalancedCv = 0.1;         // stop balancing below this
constexpr double kSmallestSize = 0.6;       // balancing shrinks a letter to this much at most
// How strongly a letter's seed keeps to its site against going deeper into its region.
constexpr double kFreePull = 0.5;
constexpr double kTextPull = 2.0;

} // namespace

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

} // namespace callipack::subdivide::placement
