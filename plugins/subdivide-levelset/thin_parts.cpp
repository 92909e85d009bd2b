// SPDX-License-Identifier: GPL-3.0-or-later
#include "thin_parts.h"

#include "raster.h"
#include "working_grid.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace callipack::subdivide {

namespace {

/// A thin part must reach this many opening radii beyond what remains: the sliver an opening
/// cuts from a right-angled corner reaches 0.41 of a radius, from a 60° corner one radius.
constexpr double kReach = 1.5;
/// A piece that survives the opening but is smaller than this share of a letter's area holds no
/// readable letter; it is drawn from the container too.
constexpr double kSmallestPiece = 0.25;
/// Leaving out more than this share of the shape would no longer pack the shape.
constexpr double kLargestShare = 0.5;
/// The curves are traced around the part grown by this many pixels (not into what remains), so
/// that rasterising them at pixel centres covers every pixel of the part.
constexpr int kCurveMargin = 2;
/// Tolerance of the curves' polygon simplification, px.
constexpr double kCurveTolerance = 1.0;

cv::Mat1f distanceToZero(const cv::Mat1b &mask)
{
    cv::Mat1f d;
    cv::distanceTransform(mask, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    return d;
}

/// The curve's pixels (at pixel centres) within the frame, or-ed into mask, only over its box.
void addPolygon(cv::Mat1b &mask, const QPolygonF &polygon, const cv::Mat1b &within)
{
    const QRectF bounds = polygon.boundingRect();
    const cv::Rect box = cv::Rect(int(std::floor(bounds.left())) - 1, int(std::floor(bounds.top())) - 1,
                                  int(std::ceil(bounds.width())) + 3, int(std::ceil(bounds.height())) + 3)
        & cv::Rect(0, 0, mask.cols, mask.rows);
    if (box.area() <= 0)
        return;
    QPainterPath path;
    path.addPolygon(polygon);
    path.closeSubpath();
    path.setFillRule(Qt::WindingFill);
    const cv::Mat1b part = rasterizePath(path, QTransform::fromTranslate(-box.x, -box.y), box.size());
    cv::Mat1b target = mask(box);
    target |= part & within(box);
}

ThinParts thinPartsOnThisGrid(const cv::Mat1b &usable, int letters, double fraction);

} // namespace

ThinParts findThinParts(const cv::Mat1b &usable, int letters, double fraction, int workingPixels)
{
    // A large container is looked at on a working grid (working_grid.h; issue 16): the parts are
    // found there and their curves scaled back, so the cost does not grow with the photograph.
    const int usableCount = countSet(usable);
    const double target = workingTarget(letters, workingPixels);
    if (letters > 0 && fraction > 0.0 && workingPixels > 0 && usableCount > target) {
        const cv::Mat1b small = downscaledMask(usable, std::sqrt(target / usableCount));
        const double sx = double(small.cols) / usable.cols, sy = double(small.rows) / usable.rows;
        ThinParts out = thinPartsOnThisGrid(small, letters, fraction);
        out.letterHeight /= std::sqrt(sx * sy);
        out.width /= std::sqrt(sx * sy);
        out.excluded = cv::Mat1b::zeros(usable.size());
        for (QPolygonF &c : out.curves) {
            for (QPointF &p : c)
                p = QPointF(p.x() / sx, p.y() / sy);
            addPolygon(out.excluded, c, usable);
        }
        out.usableBefore = usableCount;
        // addPolygon marks only usable pixels: what is left is the usable count less the marked.
        out.usableAfter = usableCount - countSet(out.excluded);
        return out;
    }
    return thinPartsOnThisGrid(usable, letters, fraction);
}

namespace {

ThinParts thinPartsOnThisGrid(const cv::Mat1b &usable, int letters, double fraction)
{
    ThinParts out;
    out.excluded = cv::Mat1b::zeros(usable.size());
    out.usableBefore = out.usableAfter = countSet(usable);
    if (letters <= 0 || !(fraction > 0.0) || out.usableBefore == 0)
        return out;
    const double share = double(out.usableBefore) / letters;
    out.letterHeight = std::sqrt(0.5 * share);
    out.width = fraction * out.letterHeight;
    const double radius = 0.5 * out.width;
    if (radius < 1.5)
        return out; // a part a pixel or two wide is the container's outline, not a part

    // Opening by a disc of the radius, by distance transforms (exact and linear in the pixels,
    // where a large structuring element costs its area per pixel): erode to the pixels deeper
    // than the radius, then grow them back by it.
    cv::Mat1b padded;
    cv::copyMakeBorder(usable, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
    const cv::Mat1f depth = distanceToZero(padded)(cv::Rect(1, 1, usable.cols, usable.rows));
    cv::Mat1b notDeep = depth <= radius;
    const cv::Mat1f toDeep = distanceToZero(notDeep);
    cv::Mat1b core = (toDeep <= radius) & usable;

    // Pieces of what remains too small for a letter are left out as well.
    cv::Mat1i coreLabels, coreStats;
    cv::Mat1d centroids;
    const int corePieces = cv::connectedComponentsWithStats(core, coreLabels, coreStats, centroids, 8, CV_32S);
    for (int i = 1; i < corePieces; ++i)
        if (coreStats(i, cv::CC_STAT_AREA) < kSmallestPiece * share)
            core.setTo(0, coreLabels == i);

    // Thin parts: what the opening removed and that reaches out from what remains.
    const cv::Mat1b thin = usable & ~core;
    const cv::Mat1f toCore = distanceToZero(~core);
    cv::Mat1i labels, stats;
    const int count = cv::connectedComponentsWithStats(thin, labels, stats, centroids, 8, CV_32S);
    std::vector<float> reach(size_t(std::max(count, 1)), 0.0f);
    for (int y = 0; y < labels.rows; ++y) {
        const int *l = labels.ptr<int>(y);
        const float *d = toCore.ptr<float>(y);
        for (int x = 0; x < labels.cols; ++x)
            if (l[x] > 0)
                reach[size_t(l[x])] = std::max(reach[size_t(l[x])], d[x]);
    }
    const bool anyCore = cv::countNonZero(core) > 0;
    std::vector<int> parts;
    for (int i = 1; i < count; ++i)
        if (!anyCore || reach[size_t(i)] >= kReach * radius)
            parts.push_back(i);
    if (!anyCore)
        return out; // the whole shape is thin: there is nothing else to pack into
    cv::Mat1b excluded = cv::Mat1b::zeros(usable.size());
    for (const int i : parts)
        excluded.setTo(255, labels == i);
    const int left = cv::countNonZero(usable & ~excluded);
    if (left < (1.0 - kLargestShare) * out.usableBefore)
        return out;

    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * kCurveMargin + 1, 2 * kCurveMargin + 1));
    for (const int i : parts) {
        const cv::Rect box(stats(i, cv::CC_STAT_LEFT), stats(i, cv::CC_STAT_TOP), stats(i, cv::CC_STAT_WIDTH),
                           stats(i, cv::CC_STAT_HEIGHT));
        const cv::Rect grown = (box + cv::Size(2 * kCurveMargin + 2, 2 * kCurveMargin + 2)
                                - cv::Point(kCurveMargin + 1, kCurveMargin + 1))
            & cv::Rect(0, 0, usable.cols, usable.rows);
        cv::Mat1b piece = (labels(grown) == i);
        cv::dilate(piece, piece, kernel);
        piece &= ~core(grown);
        cv::Mat1b framed;
        cv::copyMakeBorder(piece, framed, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(framed, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
        for (const std::vector<cv::Point> &c : contours) {
            std::vector<cv::Point> simple;
            cv::approxPolyDP(c, simple, kCurveTolerance, true);
            if (simple.size() < 3)
                continue;
            QPolygonF polygon;
            for (const cv::Point &p : simple)
                polygon.append(QPointF(p.x - 1 + grown.x + 0.5, p.y - 1 + grown.y + 0.5));
            out.curves.append(polygon);
        }
    }
    // What the curves cover is what is excluded (the subdivision rasterises them the same way).
    out.excluded.setTo(0);
    for (const QPolygonF &c : out.curves)
        addPolygon(out.excluded, c, usable);
    out.usableAfter = out.usableBefore - countSet(out.excluded); // addPolygon marks only usable pixels
    return out;
}

} // namespace

} // namespace callipack::subdivide
