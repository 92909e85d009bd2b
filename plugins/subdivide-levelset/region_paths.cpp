// SPDX-License-Identifier: GPL-3.0-or-later
#include "region_paths.h"

#include <QCoreApplication>

#include <opencv2/imgproc.hpp>

#include <callipack/geometry/row_runs.h>
#include <callipack/geometry/trace.h>

#include <algorithm>
#include <climits>
#include <memory>
#include <vector>

namespace callipack::subdivide {

namespace {

// Notes for the user: one context for lupdate and at run time (translations/README.md).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(RegionPaths)
};

cv::Mat ellipse(int diameter)
{
    const int d = std::max(1, diameter);
    return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(d, d));
}

} // namespace

void smoothRegion(cv::Mat1b &mask, const cv::Mat1b &allowed, const RegionPathSettings &settings)
{
    const cv::Point anchor(-1, -1);
    const cv::Scalar clear(0);
    // §3.2: "We smooth the boundaries of the subregions by applying a few iterations of the Open
    // and Close morphological operations." Closing may bridge over the container's edge or an
    // exclusion, so each pass is cut back to the usable pixels.
    const cv::Mat smooth = ellipse(settings.smoothKernel);
    for (int i = 0; i < settings.smoothIterations; ++i) {
        cv::morphologyEx(mask, mask, cv::MORPH_OPEN, smooth, anchor, 1, cv::BORDER_CONSTANT, clear);
        cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, smooth, anchor, 1, cv::BORDER_CONSTANT, clear);
        cv::bitwise_and(mask, allowed, mask);
    }
    // §3.2: "We finish by applying Open three more times to shrink the subregion boundaries and
    // create space between them." An opening is idempotent — repeating it with one kernel
    // neither shrinks a region nor opens gaps — so the three opens grow (gapKernel, then 2× and
    // 3× its radius), dropping ever thicker spurs and rounding corners, and one erosion by the gap
    // kernel does the shrinking: every region loses (gapKernel − 1)/2 pixels along its edge, so
    // neighbours end gapKernel − 1 pixels apart and the traced paths stay inside the container.
    // A fixed small shrink keeps thin shapes (a bottle's neck, a 60-pixel bell) covered.
    for (int i = 1; i <= 3; ++i) {
        const cv::Mat open = ellipse(1 + i * (settings.gapKernel - 1));
        cv::morphologyEx(mask, mask, cv::MORPH_OPEN, open, anchor, 1, cv::BORDER_CONSTANT, clear);
    }
    cv::erode(mask, mask, ellipse(settings.gapKernel), anchor, 1, cv::BORDER_CONSTANT, clear);
}

cv::Mat1b keepOnePieceByLabels(const cv::Mat1b &mask, cv::Point seed)
{
    cv::Mat1i pieces;
    cv::Mat stats;
    cv::Mat centroids;
    const int count = cv::connectedComponentsWithStats(mask, pieces, stats, centroids, 4, CV_32S);
    if (count <= 2) // background and at most one piece
        return mask.clone();
    int largest = 1;
    for (int c = 2; c < count; ++c)
        if (stats.at<int>(c, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA))
            largest = c;
    int chosen = largest;
    if (seed.x >= 0 && seed.y >= 0 && seed.x < mask.cols && seed.y < mask.rows) {
        const int atSeed = pieces(seed.y, seed.x);
        // The piece the letter sits on, unless it is a sliver next to the region's body.
        if (atSeed > 0
            && 2 * stats.at<int>(atSeed, cv::CC_STAT_AREA) >= stats.at<int>(largest, cv::CC_STAT_AREA))
            chosen = atSeed;
    }
    cv::Mat1b kept;
    cv::compare(pieces, chosen, kept, cv::CMP_EQ);
    return kept;
}

cv::Mat1b keepOnePiece(const cv::Mat1b &mask, cv::Point seed)
{
    // The pieces on the rows' runs (geometry::RowRunParts): a region of a 24-megapixel
    // container is a few runs a row, and a 32-bit label per pixel cost more than the tracing.
    const geometry::RowRunParts parts(mask.empty() ? nullptr : mask.ptr<uchar>(0), mask.cols, mask.rows,
                                      qsizetype(mask.step[0]), true, geometry::RowRunParts::Connectivity::Four);
    const std::vector<std::size_t> firsts = parts.parts();
    if (firsts.size() <= 1)
        return mask.clone();
    const std::vector<long long> area = parts.areas();
    std::size_t largest = firsts.front();
    int tied = 0;
    for (const std::size_t p : firsts) {
        if (area[p] > area[largest]) {
            largest = p;
            tied = 0;
        } else if (p != largest && area[p] == area[largest]) {
            ++tied;
        }
    }
    if (tied > 0)
        return keepOnePieceByLabels(mask, seed);
    std::size_t chosen = largest;
    if (seed.x >= 0 && seed.y >= 0 && seed.x < mask.cols && seed.y < mask.rows && mask(seed.y, seed.x)) {
        // The piece the letter sits on, unless it is a sliver next to the region's body.
        const std::vector<geometry::RowRunParts::Run> &runs = parts.runs();
        const auto row = std::lower_bound(runs.begin(), runs.end(), seed, [](const geometry::RowRunParts::Run &r, cv::Point p) {
            return r.y < p.y || (r.y == p.y && r.x1 <= p.x);
        });
        const std::size_t atSeed = parts.part(std::size_t(row - runs.begin()));
        if (2 * area[atSeed] >= area[largest])
            chosen = atSeed;
    }
    cv::Mat1b kept = cv::Mat1b::zeros(mask.size());
    const std::vector<geometry::RowRunParts::Run> &runs = parts.runs();
    for (std::size_t i = 0; i < runs.size(); ++i)
        if (parts.part(i) == chosen) {
            uchar *k = kept.ptr<uchar>(runs[i].y);
            std::fill(k + runs[i].x0, k + runs[i].x1, uchar(255));
        }
    return kept;
}

QPainterPath traceMask(const cv::Mat1b &mask, const QPointF &offset, double curveTolerance,
                       double cornerThreshold, int turdSize)
{
    if (mask.empty()) {
        QPainterPath empty;
        empty.setFillRule(Qt::OddEvenFill);
        return empty;
    }
    return geometry::traceBitmap(mask.ptr<uchar>(0), mask.cols, mask.rows, qsizetype(mask.step[0]), offset,
                                 {curveTolerance, cornerThreshold, turdSize});
}

QVector<QPainterPath> regionPaths(const cv::Mat1w &labels, const cv::Mat1b &usable,
                                  const QVector<QPointF> &seeds,
                                  const RegionPathSettings &settings, QStringList *notes,
                                  const stages::Progress *progress)
{
    const int n = int(seeds.size());
    // One pass for every region's bounding box, so each is smoothed on a small crop.
    std::vector<int> x0(size_t(n), INT_MAX), y0(size_t(n), INT_MAX), x1(size_t(n), -1),
        y1(size_t(n), -1);
    for (int y = 0; y < labels.rows; ++y) {
        const ushort *row = labels.ptr<ushort>(y);
        for (int x = 0; x < labels.cols; ++x) {
            const int l = row[x];
            if (!l || l > n)
                continue;
            const size_t i = size_t(l - 1);
            x0[i] = std::min(x0[i], x);
            x1[i] = std::max(x1[i], x);
            y0[i] = std::min(y0[i], y);
            y1[i] = std::max(y1[i], y);
        }
    }
    const int pad = std::max({settings.smoothKernel, settings.gapKernel, 1}) + 2;
    const cv::Rect image(0, 0, labels.cols, labels.rows);

    QVector<QPainterPath> paths(n);
    std::vector<int> tracedRaw; // letters (1-based) traced unsmoothed
    for (int i = 0; i < n; ++i) {
        if (progress)
            progress->checkCanceled();
        const ushort label = ushort(i + 1);
        const QPointF seed = seeds[i];
        if (x1[size_t(i)] < 0) {
            // No pixel at all (cannot happen after a growth; kept so every letter has a path).
            QPainterPath dot;
            dot.addRect(QRectF(std::floor(seed.x()), std::floor(seed.y()), 1, 1));
            paths[i] = dot;
            continue;
        }
        const cv::Rect crop(x0[size_t(i)] - pad, y0[size_t(i)] - pad,
                            x1[size_t(i)] - x0[size_t(i)] + 1 + 2 * pad,
                            y1[size_t(i)] - y0[size_t(i)] + 1 + 2 * pad);
        const cv::Rect inImage = crop & image;
        const cv::Rect local = inImage - crop.tl();
        cv::Mat1b region = cv::Mat1b::zeros(crop.size());
        cv::Mat1b allowed = cv::Mat1b::zeros(crop.size());
        cv::compare(labels(inImage), cv::Scalar(label), region(local), cv::CMP_EQ);
        usable(inImage).copyTo(allowed(local));
        const cv::Mat1b raw = region.clone();
        const cv::Point seedInCrop(int(std::floor(seed.x())) - crop.x,
                                   int(std::floor(seed.y())) - crop.y);
        const QPointF offset(crop.x, crop.y);

        smoothRegion(region, allowed, settings);
        QPainterPath path;
        if (cv::countNonZero(region) > 0)
            path = traceMask(keepOnePiece(region, seedInCrop), offset, settings.curveTolerance,
                             settings.cornerThreshold);
        if (path.isEmpty()) {
            tracedRaw.push_back(i + 1);
            path = traceMask(keepOnePiece(raw, seedInCrop), offset, settings.curveTolerance,
                             settings.cornerThreshold, 0);
        }
        if (path.isEmpty()) {
            path.addRect(QRectF(std::floor(seed.x()), std::floor(seed.y()), 1, 1));
            path.setFillRule(Qt::OddEvenFill);
        }
        paths[i] = path;
    }
    // One note for them all: a text too long for its shape had a thousand of them.
    if (notes && tracedRaw.size() == 1) {
        *notes << Text::tr("Letter %1's subregion is too small to survive smoothing; its "
                           "unsmoothed region is traced instead.")
                      .arg(tracedRaw.front());
    } else if (notes && tracedRaw.size() > 1) {
        constexpr size_t kNamed = 12;
        QStringList named;
        for (size_t k = 0; k < std::min(tracedRaw.size(), kNamed); ++k)
            named << QString::number(tracedRaw[k]);
        const QString which = tracedRaw.size() > kNamed
            ? Text::tr("%1 and %n more", nullptr, int(tracedRaw.size() - kNamed)).arg(named.join(QStringLiteral(", ")))
            : named.join(QStringLiteral(", "));
        *notes << Text::tr("%n letters' subregions are too small to survive smoothing (letters %1); their "
                           "unsmoothed regions are traced instead.",
                           nullptr, int(tracedRaw.size()))
                      .arg(which);
    }
    return paths;
}

} // namespace callipack::subdivide
