// SPDX-License-Identifier: GPL-3.0-or-later
#include "relaxation.h"

#include "cpu_clones.h"
#include "raster.h"
#include "two_threads.h"

#include <callipack/geometry/path_utils.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

namespace callipack::subdivide {

namespace {

/// From this many letters the seeds of a step are relaxed on two threads.
constexpr int kTwoThreadLetters = 32;

constexpr double kPixelsPerEm = 100.0;
constexpr double kPi = 3.14159265358979323846;
// A box "fits" with at most this fraction of its samples outside the cluster: tolerant of
// staircase boundaries and single-pixel notches.
constexpr double kOutsideAllowed = 0.01;
// Elongation (ratio of the moments' eigenvalues) below which an axis is too vague to follow.
constexpr double kMinElongation = 1.15;

struct ClusterMoments {
    double count = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    int x0 = INT_MAX, y0 = INT_MAX, x1 = -1, y1 = -1;
};

/// Axis angle in degrees of second moments, or NaN when the shape is about round.
double axisAngle(double mu20, double mu02, double mu11)
{
    const double mean = (mu20 + mu02) / 2.0;
    const double spread = std::sqrt((mu20 - mu02) * (mu20 - mu02) / 4.0 + mu11 * mu11);
    const double major = mean + spread;
    const double minor = mean - spread;
    if (!(major > 0) || (minor > 0 && major / minor < kMinElongation))
        return std::numeric_limits<double>::quiet_NaN();
    // y down: a positive angle turns clockwise on screen, as a Seed's angle does.
    return 0.5 * std::atan2(2.0 * mu11, mu20 - mu02) * 180.0 / kPi;
}

/// The principal axis of a letter's ink at angle 0 (90° for a tall letter); 90 when round.
double shapeAxis(const QPainterPath &shape)
{
    model::Seed seed;
    seed.position = QPointF(64, 64);
    seed.scale = 1.0;
    const cv::Mat1b mask = rasterizePath(shape, letterTransform(shape, seed), cv::Size(128, 128));
    const cv::Moments m = cv::moments(mask, true);
    if (m.m00 <= 0)
        return 90.0;
    const double a = axisAngle(m.mu20 / m.m00, m.mu02 / m.m00, m.mu11 / m.m00);
    return std::isnan(a) ? 90.0 : a;
}

/// Distance of every labelled pixel to the nearest pixel of another label (or none).
cv::Mat1f clusterDepth(const cv::Mat1w &labels)
{
    cv::Mat1b interior(labels.size(), uchar(0));
    for (int y = 1; y + 1 < labels.rows; ++y) {
        const ushort *up = labels.ptr<ushort>(y - 1);
        const ushort *row = labels.ptr<ushort>(y);
        const ushort *down = labels.ptr<ushort>(y + 1);
        uchar *out = interior.ptr<uchar>(y);
        for (int x = 1; x + 1 < labels.cols; ++x) {
            const ushort l = row[x];
            out[x] = (l && row[x - 1] == l && row[x + 1] == l && up[x] == l && down[x] == l) ? 255
                                                                                           : 0;
        }
    }
    cv::Mat1f depth;
    cv::distanceTransform(interior, depth, cv::DIST_L2, cv::DIST_MASK_3);
    return depth;
}

} // namespace

double uprightAngle(double clusterAxisDegrees, double shapeAxisDegrees)
{
    double a = std::fmod(clusterAxisDegrees - shapeAxisDegrees, 180.0);
    if (a < -90.0)
        a += 180.0;
    if (a >= 90.0)
        a -= 180.0;
    return a;
}

// Built for AVX2 as well (cpu_clones.h: std::floor and std::ceil are one instruction there).
CALLIPACK_AVX2_CLONES
double largestFittingScale(const cv::Mat1w &labels, ushort label, const QPointF &position,
                           double angleDegrees, const QSizeF &emSize, double maxScale)
{
    const double w = std::max(emSize.width(), 1e-3);
    const double h = std::max(emSize.height(), 1e-3);
    const double c = std::cos(angleDegrees * kPi / 180.0);
    const double s = std::sin(angleDegrees * kPi / 180.0);
    auto fits = [&](double scale) {
        const double a = w * kPixelsPerEm * scale / 2.0;
        const double b = h * kPixelsPerEm * scale / 2.0;
        const int nu = std::clamp(int(std::ceil(2 * a)), 2, 32);
        const int nv = std::clamp(int(std::ceil(2 * b)), 2, 32);
        const int total = (nu + 1) * (nv + 1);
        const int allowed = int(kOutsideAllowed * total);
        int outside = 0;
        for (int j = 0; j <= nv; ++j) {
            const double v = -b + 2.0 * b * j / nv;
            for (int i = 0; i <= nu; ++i) {
                const double u = -a + 2.0 * a * i / nu;
                const int x = int(std::floor(position.x() + u * c - v * s));
                const int y = int(std::floor(position.y() + u * s + v * c));
                if (x < 0 || y < 0 || x >= labels.cols || y >= labels.rows
                    || labels(y, x) != label) {
                    if (++outside > allowed)
                        return false;
                }
            }
        }
        return true;
    };
    double lo = 0.0;
    double hi = std::min(maxScale, std::hypot(labels.cols, labels.rows) / (kPixelsPerEm * std::max(w, h)));
    if (!(hi > 0) || !fits(1e-6))
        return 0.0;
    if (fits(hi))
        return hi;
    for (int step = 0; step < 16; ++step) { // to 1/65536 of the range: far below a pixel
        const double mid = (lo + hi) / 2.0;
        (fits(mid) ? lo : hi) = mid;
    }
    return lo;
}

RelaxationStep relaxSeeds(const cv::Mat1w &labels, const QVector<QPainterPath> &shapes,
                          const QVector<model::Seed> &seeds, const RelaxationSettings &settings)
{
    const int n = int(seeds.size());
    std::vector<ClusterMoments> moments(static_cast<size_t>(n));
    for (int y = 0; y < labels.rows; ++y) {
        const ushort *row = labels.ptr<ushort>(y);
        for (int x = 0; x < labels.cols; ++x) {
            const ushort l = row[x];
            if (!l || l > n)
                continue;
            ClusterMoments &m = moments[size_t(l - 1)];
            const double px = x + 0.5;
            const double py = y + 0.5;
            m.count += 1;
            m.sx += px;
            m.sy += py;
            m.sxx += px * px;
            m.syy += py * py;
            m.sxy += px * py;
            m.x0 = std::min(m.x0, x);
            m.x1 = std::max(m.x1, x);
            m.y0 = std::min(m.y0, y);
            m.y1 = std::max(m.y1, y);
        }
    }

    RelaxationStep step;
    step.seeds = seeds;
    model::Seed *seedData = step.seeds.data(); // detached here, before any thread writes to it
    std::vector<double> fitted(size_t(n), 0.0); // largest fitting scale per letter, 0 if none
    std::vector<double> movement(size_t(n), 0.0);
    cv::Mat1f depth;
    std::once_flag depthMade;
    auto relaxOne = [&](int i) {
        const ClusterMoments &m = moments[size_t(i)];
        if (m.count <= 0)
            return;
        const ushort label = ushort(i + 1);
        model::Seed &seed = seedData[i];
        // §3.2: "moving each letter to the centroid of its cluster" (Hiller et al.'s Lloyd).
        QPointF target(m.sx / m.count, m.sy / m.count);
        const int cx = int(std::floor(target.x()));
        const int cy = int(std::floor(target.y()));
        if (cx < 0 || cy < 0 || cx >= labels.cols || cy >= labels.rows || labels(cy, cx) != label) {
            // A bent cluster's centroid lies outside it: take the cluster pixel nearest to the
            // centroid among those at least half as deep as the cluster's deepest pixel, so the
            // letter does not land on the cluster's edge.
            std::call_once(depthMade, [&] { depth = clusterDepth(labels); });
            float deepest = 0.0f;
            for (int y = 0; y < labels.rows; ++y) {
                const ushort *row = labels.ptr<ushort>(y);
                const float *d = depth.ptr<float>(y);
                for (int x = 0; x < labels.cols; ++x)
                    if (row[x] == label)
                        deepest = std::max(deepest, d[x]);
            }
            double best = std::numeric_limits<double>::infinity();
            QPointF chosen = target;
            for (int y = 0; y < labels.rows; ++y) {
                const ushort *row = labels.ptr<ushort>(y);
                const float *d = depth.ptr<float>(y);
                for (int x = 0; x < labels.cols; ++x) {
                    if (row[x] != label || d[x] < deepest / 2.0f)
                        continue;
                    const double dx = x + 0.5 - target.x();
                    const double dy = y + 0.5 - target.y();
                    if (dx * dx + dy * dy < best) {
                        best = dx * dx + dy * dy;
                        chosen = QPointF(x + 0.5, y + 0.5);
                    }
                }
            }
            target = chosen;
        }
        movement[size_t(i)] = std::hypot(target.x() - seed.position.x(), target.y() - seed.position.y());
        seed.position = target;

        if (shapes[i].isEmpty())
            return;
        // A copy of its own: a QPainterPath caches its bounds in its shared data, and two letters
        // of one glyph share theirs.
        const QPainterPath shape = geometry::unsharedCopy(shapes[i]);
        if (settings.autoOrient) {
            const double mx = m.sx / m.count;
            const double my = m.sy / m.count;
            const double axis = axisAngle(m.sxx / m.count - mx * mx, m.syy / m.count - my * my,
                                          m.sxy / m.count - mx * my);
            if (!std::isnan(axis))
                seed.angle = uprightAngle(axis, shapeAxis(shape));
        }
        // §3.2: "Each letter is scaled so that it fits more snugly into its cluster." Criterion:
        // the letter's bounding box, centred on the seed at the letter's angle, must lie inside
        // the cluster; the letter gets `snugness` of the largest such scale.
        // A box whose longer side exceeds the cluster's bounding-box diagonal cannot fit.
        const QSizeF em = shape.boundingRect().size();
        const double maxScale = std::hypot(m.x1 - m.x0 + 1, m.y1 - m.y0 + 1)
            / (kPixelsPerEm * std::max({em.width(), em.height(), 1e-3}));
        fitted[size_t(i)] = largestFittingScale(labels, label, seed.position, seed.angle, em, maxScale);
    };
    // Each letter on its own (reads the labels and its own seed); a long text's on two threads.
    alternateOverTwoThreads(n, twoThreads(n >= kTwoThreadLetters), [&](int i, bool) { relaxOne(i); });
    for (const double d : movement)
        step.movement = std::max(step.movement, d);
    // One type size for the word: a letter may not exceed the median fitting size, else a big
    // cluster gets a big letter, which claims a bigger cluster in the next growth, and the
    // areas drift apart step after step (measured: area CV 0.12 → 0.94 in ten steps on a
    // beetle). With it off, each letter gets its own fit, as the paper words it.
    double cap = std::numeric_limits<double>::infinity();
    if (settings.oneTypeSize) {
        std::vector<double> positive;
        for (double f : fitted)
            if (f > 0)
                positive.push_back(f);
        if (!positive.empty()) {
            std::nth_element(positive.begin(), positive.begin() + long(positive.size() / 2), positive.end());
            cap = positive[positive.size() / 2];
        }
    }
    for (int i = 0; i < n; ++i)
        if (fitted[size_t(i)] > 0)
            seedData[i].scale = settings.snugness * std::min(fitted[size_t(i)], cap);
    return step;
}

} // namespace callipack::subdivide
