// SPDX-License-Identifier: GPL-3.0-or-later
#include "raster.h"

#include <callipack/geometry/path_utils.h>
#include <callipack/geometry/row_runs.h>
#include <callipack/stages/stage_error.h>

#include <QPainter>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace callipack::subdivide {

cv::Mat1b insideMask(const QImage &container)
{
    const QImage grey = container.convertToFormat(QImage::Format_Grayscale8);
    // Dark (< 128) is inside: OpenCV's comparison, vectorised and on every core, over a view of
    // the image's own pixels (issue 16: the plain loop took 45 ms of a 24-megapixel container).
    const cv::Mat view(grey.height(), grey.width(), CV_8UC1, const_cast<uchar *>(grey.constBits()), size_t(grey.bytesPerLine()));
    cv::Mat1b mask;
    cv::compare(view, 128, mask, cv::CMP_LT);
    return mask;
}

cv::Mat1b rasterizePath(const QPainterPath &path, const QTransform &transform, cv::Size size)
{
    // QPainter on an 8-bit grey image that shares the cv::Mat's memory.
    cv::Mat1b mask = cv::Mat1b::zeros(size);
    QImage image(mask.data, size.width, size.height, int(mask.step), QImage::Format_Grayscale8);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255));
    painter.setTransform(transform);
    painter.drawPath(path);
    painter.end();
    return mask;
}

cv::Mat1b rasterizePolygon(const QPolygonF &polygon, cv::Size size)
{
    QPainterPath path;
    path.addPolygon(polygon);
    path.closeSubpath();
    path.setFillRule(Qt::WindingFill);
    return rasterizePath(path, QTransform(), size);
}

cv::Mat1b downscaledMask(const cv::Mat1b &mask, double scale)
{
    const cv::Size size(std::max(1, int(std::lround(mask.cols * scale))), std::max(1, int(std::lround(mask.rows * scale))));
    if (mask.empty() || size.width >= mask.cols || size.height >= mask.rows) {
        cv::Mat1b small;
        cv::resize(mask, small, size, 0, 0, cv::INTER_AREA);
        cv::threshold(small, small, 127, 255, cv::THRESH_BINARY);
        return small;
    }
    // The area average set where at least half of a cell is (what cv::resize's INTER_AREA and a
    // threshold at 127 give, up to its float rounding at exactly half), found from the rows' runs
    // of set pixels (issue 16): a 24-megapixel mask is a few runs a row, and INTER_AREA's weights
    // per pixel took 15–35 ms a copy, four copies a packing. Each cell's covered area is the sum of
    // its rows' runs, kept per output row as partial end cells plus a difference array over the
    // cells a run spans whole, so a source row costs its runs, not its width.
    const int W = mask.cols, H = mask.rows, w = size.width, h = size.height;
    const double sx = double(W) / w, sy = double(H) / h;
    std::vector<double> bx(size_t(w) + 1);
    for (int j = 0; j <= w; ++j)
        bx[size_t(j)] = j * sx;
    bx[size_t(w)] = W;
    // The cell holding pixel edge x from the left (bx[j] <= x < bx[j + 1]) and from the right
    // (bx[j] < x <= bx[j + 1]).
    auto cellFrom = [&](double x) {
        int j = std::min(w - 1, int(x / sx));
        while (j > 0 && bx[size_t(j)] > x)
            --j;
        while (j + 1 < w && bx[size_t(j) + 1] <= x)
            ++j;
        return j;
    };
    auto cellTo = [&](double x) {
        int j = std::min(w - 1, std::max(0, int(std::ceil(x / sx)) - 1));
        while (j > 0 && bx[size_t(j)] >= x)
            --j;
        while (j + 1 < w && bx[size_t(j) + 1] < x)
            ++j;
        return j;
    };
    cv::Mat1b small = cv::Mat1b::zeros(size);
    std::vector<double> ends(size_t(w), 0.0), spans(size_t(w) + 1, 0.0);
    const double half = 0.5 * sx * sy * (1.0 - 1e-12);
    for (int i = 0; i < h; ++i) {
        const double top = i * sy, bottom = i + 1 == h ? double(H) : (i + 1) * sy;
        std::fill(ends.begin(), ends.end(), 0.0);
        std::fill(spans.begin(), spans.end(), 0.0);
        for (int y = std::max(0, int(std::floor(top))); y < H && y < bottom; ++y) {
            const double weight = std::min<double>(y + 1, bottom) - std::max<double>(y, top);
            if (weight <= 0.0)
                continue;
            const uchar *row = mask.ptr<uchar>(y);
            for (int x = 0; x < W;) {
                const int end = geometry::runEnd(row, x, W);
                if (row[x]) {
                    const int a = cellFrom(x), b = cellTo(end);
                    if (a == b) {
                        ends[size_t(a)] += weight * (end - x);
                    } else {
                        ends[size_t(a)] += weight * (bx[size_t(a) + 1] - x);
                        ends[size_t(b)] += weight * (end - bx[size_t(b)]);
                        spans[size_t(a) + 1] += weight * sx;
                        spans[size_t(b)] -= weight * sx;
                    }
                }
                x = end;
            }
        }
        uchar *out = small.ptr<uchar>(i);
        double whole = 0.0;
        for (int j = 0; j < w; ++j) {
            whole += spans[size_t(j)];
            if (whole + ends[size_t(j)] >= half)
                out[j] = 255;
        }
    }
    return small;
}

QTransform letterTransform(const QPainterPath &shape, const model::Seed &seed)
{
    return geometry::seedTransform(seed, shape.boundingRect().center());
}

int countSet(const cv::Mat1b &mask)
{
    return cv::countNonZero(mask);
}

void clearExcluded(cv::Mat1b &mask, const cv::Mat1b &excluded)
{
    if (!excluded.empty()) // an empty mask given to setTo would clear every pixel
        mask.setTo(0, excluded);
}

ConstraintMasks constraintMasks(const QVector<model::ConstraintCurve> &curves, cv::Size size)
{
    ConstraintMasks masks;
    const qsizetype forced = std::count_if(curves.begin(), curves.end(), [](const model::ConstraintCurve &c) {
        return c.kind == model::ConstraintCurve::Kind::ForcedCluster;
    });
    if (forced > kMaxForcedClusterCurves)
        throw stages::StageError(QStringLiteral("%1 forced-cluster curves; a subdivision takes at most %2")
                                     .arg(forced)
                                     .arg(kMaxForcedClusterCurves));
    // The exclusions drawn one after the other into one mask (their union, pixel for pixel as
    // each alone): no frame-sized mask per curve (4 × 24 MB for a 24-megapixel elephant's legs),
    // and none at all without an exclusion curve.
    QImage excluded;
    QPainter painter;
    for (const model::ConstraintCurve &c : curves) {
        if (c.kind == model::ConstraintCurve::Kind::Exclusion) {
            if (!painter.isActive()) {
                masks.excluded = cv::Mat1b::zeros(size);
                excluded = QImage(masks.excluded.data, size.width, size.height, int(masks.excluded.step),
                                  QImage::Format_Grayscale8);
                painter.begin(&excluded);
                painter.setRenderHint(QPainter::Antialiasing, false);
                painter.setPen(Qt::NoPen);
                painter.setBrush(QColor(255, 255, 255));
            }
            QPainterPath path;
            path.addPolygon(c.polygon);
            path.closeSubpath();
            path.setFillRule(Qt::WindingFill);
            painter.drawPath(path);
            continue;
        }
        if (c.kind == model::ConstraintCurve::Kind::ForcedCluster) {
            // Only its bounding box (within the frame) is kept.
            const QRectF bounds = c.polygon.boundingRect();
            const cv::Rect box = cv::Rect(int(std::floor(bounds.left())), int(std::floor(bounds.top())),
                                          int(std::ceil(bounds.right()) - std::floor(bounds.left())) + 1,
                                          int(std::ceil(bounds.bottom()) - std::floor(bounds.top())) + 1)
                & cv::Rect(0, 0, size.width, size.height);
            if (box.area() <= 0)
                continue;
            QPainterPath path;
            path.addPolygon(c.polygon);
            path.closeSubpath();
            path.setFillRule(Qt::WindingFill);
            masks.forced.push_back({box, rasterizePath(path, QTransform::fromTranslate(-box.x, -box.y), box.size())});
            continue;
        }
        masks.wordRegions.push_back(rasterizePolygon(c.polygon, size));
    }
    if (painter.isActive())
        painter.end();
    return masks;
}

std::vector<int> componentAreas(const cv::Mat1b &mask)
{
    const geometry::RowRunParts parts(mask.empty() ? nullptr : mask.ptr<uchar>(0), mask.cols, mask.rows,
                                      qsizetype(mask.step[0]), true, geometry::RowRunParts::Connectivity::Eight);
    const std::vector<long long> area = parts.areas();
    std::vector<int> areas;
    for (const std::size_t first : parts.parts())
        areas.push_back(int(area[first]));
    return areas;
}

} // namespace callipack::subdivide
