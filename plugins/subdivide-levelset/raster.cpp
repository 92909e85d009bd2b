// SPDX-License-Identifier: GPL-3.0-or-later
#include "raster.h"

#include <callipack/geometry/path_utils.h>

#include <QPainter>

namespace callipack::subdivide {

cv::Mat1b insideMask(const QImage &container)
{
    const QImage grey = container.convertToFormat(QImage::Format_Grayscale8);
    cv::Mat1b mask(grey.height(), grey.width());
    for (int y = 0; y < grey.height(); ++y) {
        const uchar *in = grey.constScanLine(y);
        uchar *out = mask.ptr<uchar>(y);
        for (int x = 0; x < grey.width(); ++x)
            out[x] = in[x] < 128 ? 255 : 0;
    }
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

QTransform letterTransform(const QPainterPath &shape, const model::Seed &seed)
{
    return geometry::seedTransform(seed, shape.boundingRect().center());
}

int countSet(const cv::Mat1b &mask)
{
    return cv::countNonZero(mask);
}

ConstraintMasks constraintMasks(const QVector<model::ConstraintCurve> &curves, cv::Size size)
{
    ConstraintMasks masks;
    masks.excluded = cv::Mat1b::zeros(size);
    for (const model::ConstraintCurve &c : curves) {
        const cv::Mat1b m = rasterizePolygon(c.polygon, size);
        if (c.kind == model::ConstraintCurve::Kind::Exclusion)
            masks.excluded |= m;
        else if (c.kind == model::ConstraintCurve::Kind::ForcedCluster)
            masks.forced.push_back(m);
        else
            masks.wordRegions.push_back(m);
    }
    return masks;
}

} // namespace callipack::subdivide
