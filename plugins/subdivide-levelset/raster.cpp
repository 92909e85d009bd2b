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
    cv::Mat1b small;
    cv::resize(mask, small,
               cv::Size(std::max(1, int(std::lround(mask.cols * scale))), std::max(1, int(std::lround(mask.rows * scale)))),
               0, 0, cv::INTER_AREA);
    cv::threshold(small, small, 127, 255, cv::THRESH_BINARY);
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
