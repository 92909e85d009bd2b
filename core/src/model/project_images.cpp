// SPDX-License-Identifier: GPL-3.0-or-later
// A project's images (project.h): the photo, object mask and container normalised to the formats
// the stages read, and points inside the container.
#include <callipack/model/project.h>

#include <QLineF>

#include <algorithm>
#include <cmath>
#include <limits>

namespace callipack::model {

QImage normalizedPhoto(const QImage &image)
{
    if (image.isNull())
        return {};
    const QImage::Format f = image.hasAlphaChannel() ? QImage::Format_ARGB32 : QImage::Format_RGB32;
    return image.format() == f ? image : image.convertToFormat(f);
}

QImage normalizedMask(const QImage &image)
{
    if (image.isNull())
        return {};
    return image.format() == QImage::Format_Grayscale8 ? image
                                                       : image.convertToFormat(QImage::Format_Grayscale8);
}

bool isInsideContainer(const QImage &container, const QPointF &p)
{
    if (container.isNull() || container.format() != QImage::Format_Grayscale8 || !std::isfinite(p.x())
        || !std::isfinite(p.y()))
        return false;
    const double x = std::floor(p.x()), y = std::floor(p.y());
    return x >= 0 && y >= 0 && x < container.width() && y < container.height()
        && container.constScanLine(int(y))[int(x)] == 0;
}

std::optional<QPointF> nearestInsidePoint(const QImage &container, const QPointF &p, int maxRadius)
{
    if (container.isNull() || container.format() != QImage::Format_Grayscale8 || !std::isfinite(p.x())
        || !std::isfinite(p.y()))
        return std::nullopt;
    if (isInsideContainer(container, p))
        return p;
    if (maxRadius < 0) {
        double best = std::numeric_limits<double>::infinity();
        QPointF found;
        for (int y = 0, rows = container.height(); y < rows; ++y) {
            const uchar *row = container.constScanLine(y);
            const double dy = y + 0.5 - p.y();
            if (dy * dy >= best)
                continue;
            for (int x = 0, columns = container.width(); x < columns; ++x) {
                if (row[x] != 0)
                    continue;
                const double dx = x + 0.5 - p.x();
                const double d = dx * dx + dy * dy;
                if (d < best) {
                    best = d;
                    found = QPointF(x + 0.5, y + 0.5);
                }
            }
        }
        if (std::isfinite(best))
            return found;
        return std::nullopt;
    }
    // Rings around the pixel under p, clamped into the image first so a point far outside it
    // searches from the nearest edge pixel.
    const double fx = std::clamp(std::floor(p.x()), -1.0, double(container.width()));
    const double fy = std::clamp(std::floor(p.y()), -1.0, double(container.height()));
    const int px = int(fx), py = int(fy);
    auto inside = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < container.width() && y < container.height() && container.constScanLine(y)[x] == 0;
    };
    for (int radius = 1; radius <= maxRadius; ++radius) {
        double best = std::numeric_limits<double>::infinity();
        QPointF found;
        for (int dy = -radius; dy <= radius; ++dy)
            for (int dx = -radius; dx <= radius; ++dx) {
                if (std::max(std::abs(dx), std::abs(dy)) != radius || !inside(px + dx, py + dy))
                    continue;
                const QPointF c(px + dx + 0.5, py + dy + 0.5);
                const double d = QLineF(p, c).length();
                if (d < best) {
                    best = d;
                    found = c;
                }
            }
        if (std::isfinite(best))
            return found;
    }
    return std::nullopt;
}

QImage normalizedContainer(const QImage &image)
{
    if (image.isNull())
        return {};
    QImage grey = normalizedMask(image);
    bool bilevel = true;
    for (int y = 0, rows = grey.height(); y < rows && bilevel; ++y) {
        const uchar *row = grey.constScanLine(y);
        for (int x = 0, columns = grey.width(); x < columns; ++x) {
            if (row[x] != 0 && row[x] != 255) {
                bilevel = false;
                break;
            }
        }
    }
    if (bilevel)
        return grey;
    grey.detach();
    for (int y = 0, rows = grey.height(); y < rows; ++y) {
        uchar *row = grey.scanLine(y);
        for (int x = 0, columns = grey.width(); x < columns; ++x)
            row[x] = row[x] < 128 ? 0 : 255;
    }
    return grey;
}

} // namespace callipack::model
