// SPDX-License-Identifier: GPL-3.0-or-later
#include "working_grid.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <new>
#include <thread>

namespace callipack::subdivide {

namespace {

/// From this many container pixels the labels are upsampled on two threads.
constexpr qint64 kTwoThreadPixels = 2000000;

// Scaling may lose at most this share of the usable pixels (thresholding a shape's area average
// keeps its area to well under 1 %; specks and hairlines vanish).
constexpr double kMostLostShare = 0.02;

} // namespace

model::Seed WorkingGrid::toWorking(const model::Seed &seed) const
{
    model::Seed s = seed;
    s.position = QPointF(seed.position.x() * sx, seed.position.y() * sy);
    s.scale = seed.scale * std::sqrt(sx * sy);
    return s;
}

model::Seed WorkingGrid::toContainer(const model::Seed &seed) const
{
    model::Seed s = seed;
    s.position = QPointF(seed.position.x() / sx, seed.position.y() / sy);
    s.scale = seed.scale / std::sqrt(sx * sy);
    return s;
}

double WorkingGrid::toContainerLength(double length) const
{
    return length * 0.5 * (1.0 / sx + 1.0 / sy);
}

WorkingGrid workingGrid(const QImage &container, const QVector<model::ConstraintCurve> &constraints,
                        const cv::Mat1b &usable, int letters, int pixelsPerLetter)
{
    WorkingGrid same;
    same.container = container;
    same.constraints = constraints;
    const int usableCount = countSet(usable);
    if (pixelsPerLetter <= 0 || usableCount <= 0)
        return same;
    const double target = workingTarget(letters, pixelsPerLetter);
    if (usableCount <= target)
        return same;
    // The container's inside is the usable mask itself unless exclusion curves took from it.
    const bool exclusions = std::any_of(constraints.begin(), constraints.end(), [](const model::ConstraintCurve &c) {
        return c.kind == model::ConstraintCurve::Kind::Exclusion;
    });
    const cv::Mat1b inside = downscaledMask(exclusions ? insideMask(container) : usable, std::sqrt(target / usableCount));
    const cv::Size size = inside.size();
    WorkingGrid grid;
    grid.sx = double(size.width) / container.width();
    grid.sy = double(size.height) / container.height();
    QImage small(size.width, size.height, QImage::Format_Grayscale8);
    for (int y = 0; y < size.height; ++y) {
        const uchar *in = inside.ptr<uchar>(y);
        uchar *out = small.scanLine(y);
        for (int x = 0; x < size.width; ++x)
            out[x] = in[x] ? 0 : 255;
    }
    grid.container = small;
    grid.constraints = constraints;
    for (model::ConstraintCurve &c : grid.constraints)
        for (QPointF &p : c.polygon)
            p = QPointF(p.x() * grid.sx, p.y() * grid.sy);
    // What the working grid can use, against the container's usable pixels.
    cv::Mat1b workingUsable = inside.clone();
    clearExcluded(workingUsable, constraintMasks(grid.constraints, size).excluded);
    const double kept = countSet(workingUsable) / (grid.sx * grid.sy);
    if (kept < (1.0 - kMostLostShare) * usableCount)
        return same;
    return grid;
}

cv::Mat1w upsampleLabels(const cv::Mat1w &working, const WorkingGrid &grid, const cv::Mat1b &usable,
                         int band, const std::vector<uint8_t> &pixelArea,
                         const std::vector<int> &letterArea, const std::vector<BoxedMask> &forced, QImage *storage)
{
    const int width = usable.cols, height = usable.rows;
    const int ww = working.cols, wh = working.rows;
    cv::Mat1w labels;
    if (storage) {
        *storage = QImage(width, height, QImage::Format_Grayscale16);
        if (storage->isNull())
            throw std::bad_alloc();
        storage->fill(0);
        labels = cv::Mat1w(height, width, reinterpret_cast<ushort *>(storage->bits()), size_t(storage->bytesPerLine()));
    } else {
        labels = cv::Mat1w::zeros(height, width);
    }
    if (working.empty() || width == 0 || height == 0)
        return labels;
    const bool areas = !pixelArea.empty() && !letterArea.empty();
    auto allowed = [&](ushort label, size_t idx) {
        return label != 0
            && (!areas || (label <= letterArea.size() && letterArea[label - 1u] == pixelArea[idx]));
    };
    // The four working pixels around each container pixel's centre, per column and per row.
    struct Tap {
        int i0, i1;
        float f; // weight of i1
    };
    auto taps = [](int count, int workingCount, double scale) {
        std::vector<Tap> t(static_cast<size_t>(count));
        for (int i = 0; i < count; ++i) {
            const double u = (i + 0.5) * scale - 0.5;
            const int u0 = int(std::floor(u));
            Tap &tap = t[size_t(i)];
            tap.i0 = std::clamp(u0, 0, workingCount - 1);
            tap.i1 = std::clamp(u0 + 1, 0, workingCount - 1);
            tap.f = float(std::clamp(u - u0, 0.0, 1.0));
        }
        return t;
    };
    const std::vector<Tap> across = taps(width, ww, grid.sx), down = taps(height, wh, grid.sy);
    // Each row on its own: a large container's rows split between two threads (issue 16).
    auto vote = [&](int firstRow, int endRow) {
        for (int y = firstRow; y < endRow; ++y) {
            const Tap &ty = down[size_t(y)];
            const ushort *r0 = working.ptr<ushort>(ty.i0), *r1 = working.ptr<ushort>(ty.i1);
            const uchar *u = usable.ptr<uchar>(y);
            ushort *out = labels.ptr<ushort>(y);
            for (int x = 0; x < width; ++x) {
                if (!u[x])
                    continue;
                const size_t idx = size_t(y) * size_t(width) + size_t(x);
                const Tap &tx = across[size_t(x)];
                const ushort l[4] = {r0[tx.i0], r0[tx.i1], r1[tx.i0], r1[tx.i1]};
                if (l[0] == l[1] && l[0] == l[2] && l[0] == l[3]) {
                    out[x] = allowed(l[0], idx) ? l[0] : 0;
                    continue;
                }
                const float w[4] = {(1 - tx.f) * (1 - ty.f), tx.f * (1 - ty.f), (1 - tx.f) * ty.f,
                                    tx.f * ty.f};
                ushort best = 0;
                float bestWeight = 0.0f;
                for (int k = 0; k < 4; ++k) {
                    if (!allowed(l[k], idx))
                        continue;
                    float sum = 0.0f;
                    for (int j = 0; j < 4; ++j)
                        sum += l[j] == l[k] ? w[j] : 0.0f;
                    if (sum > bestWeight) {
                        bestWeight = sum;
                        best = l[k];
                    }
                }
                out[x] = best;
            }
        }
    };
    if (qint64(width) * height >= kTwoThreadPixels && std::thread::hardware_concurrency() > 1) {
        std::thread other(vote, height / 2, height);
        vote(0, height / 2);
        other.join();
    } else {
        vote(0, height);
    }

    // The band at the container's full-resolution edge: usable pixels no working pixel around
    // them labelled are grown into from their labelled neighbours, at most `band` pixels deep.
    std::vector<int> front, next;
    for (int y = 0; y < height; ++y) {
        const ushort *row = labels.ptr<ushort>(y);
        for (int x = 0; x < width; ++x) {
            if (!row[x])
                continue;
            const bool edge = (x > 0 && !row[x - 1] && usable(y, x - 1))
                || (x + 1 < width && !row[x + 1] && usable(y, x + 1))
                || (y > 0 && !labels(y - 1, x) && usable(y - 1, x))
                || (y + 1 < height && !labels(y + 1, x) && usable(y + 1, x));
            if (edge)
                front.push_back(y * width + x);
        }
    }
    for (int layer = 0; layer < band && !front.empty(); ++layer) {
        next.clear();
        for (const int idx : front) {
            const int x = idx % width, y = idx / width;
            const ushort label = labels(y, x);
            const int nx[4] = {x - 1, x + 1, x, x};
            const int ny[4] = {y, y, y - 1, y + 1};
            for (int k = 0; k < 4; ++k) {
                if (nx[k] < 0 || ny[k] < 0 || nx[k] >= width || ny[k] >= height)
                    continue;
                ushort &target = labels(ny[k], nx[k]);
                const size_t nidx = size_t(ny[k]) * size_t(width) + size_t(nx[k]);
                if (target || !usable(ny[k], nx[k]) || !allowed(label, nidx))
                    continue;
                target = label;
                next.push_back(int(nidx));
            }
        }
        front.swap(next);
    }

    // A forced-cluster curve's pixels end in one cluster (Fig. 5), as on the working grid.
    for (const BoxedMask &f : forced) {
        std::vector<int> count;
        for (int by = 0; by < f.box.height; ++by)
            for (int bx = 0; bx < f.box.width; ++bx) {
                const ushort label = labels(f.box.y + by, f.box.x + bx);
                if (!f.mask(by, bx) || !label)
                    continue;
                if (count.size() <= label)
                    count.resize(size_t(label) + 1, 0);
                ++count[label];
            }
        if (count.empty())
            continue;
        const ushort majority = ushort(std::max_element(count.begin(), count.end()) - count.begin());
        for (int by = 0; by < f.box.height; ++by)
            for (int bx = 0; bx < f.box.width; ++bx) {
                const int x = f.box.x + bx, y = f.box.y + by;
                if (f.mask(by, bx) && usable(y, x))
                    labels(y, x) = majority;
            }
    }
    return labels;
}

} // namespace callipack::subdivide
