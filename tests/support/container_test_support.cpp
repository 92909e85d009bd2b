// SPDX-License-Identifier: GPL-3.0-or-later
#include "container_test_support.h"

#include <callipack/io/container_image.h>

#include <cmath>

namespace callipack::testing {

QImage silhouetteContainer(const QString &file, double factor)
{
    QImage image(QStringLiteral(CALLIPACK_TEST_DATA "/silhouettes/") + file);
    if (image.isNull())
        qFatal("missing test image %s", qPrintable(file));
    if (factor != 1.0)
        image = image.scaled(image.size() * factor, Qt::IgnoreAspectRatio, Qt::FastTransformation);
    QString error;
    const std::optional<QImage> container = io::containerFromImage(image, io::InsideMode::Automatic, &error);
    if (!container)
        qFatal("%s: %s", qPrintable(file), qPrintable(error));
    return *container;
}

QImage drawnContainer(QSize size, const std::function<void(QPainter &)> &draw)
{
    QImage image(size, QImage::Format_Grayscale8);
    image.fill(255);
    QPainter painter(&image);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0, 0, 0));
    draw(painter);
    painter.end();
    return image;
}

QImage ellipseContainer(QSize size, const QRectF &ellipse)
{
    return drawnContainer(size, [&](QPainter &p) { p.drawEllipse(ellipse); });
}

QImage polygonContainer(QSize size, const QPolygonF &polygon)
{
    return drawnContainer(size, [&](QPainter &p) { p.drawPolygon(polygon); });
}

std::vector<int> labelAreas(const QImage &labels, int n)
{
    std::vector<int> areas(static_cast<size_t>(std::max(0, n)), 0);
    for (int y = 0; y < labels.height(); ++y) {
        const auto *row = reinterpret_cast<const quint16 *>(labels.constScanLine(y));
        for (int x = 0; x < labels.width(); ++x)
            if (row[x] > 0 && row[x] <= n)
                ++areas[size_t(row[x] - 1)];
    }
    return areas;
}

double coefficientOfVariation(const std::vector<int> &areas)
{
    double mean = 0;
    for (int a : areas)
        mean += a;
    mean /= double(areas.size());
    double var = 0;
    for (int a : areas)
        var += (a - mean) * (a - mean);
    return std::sqrt(var / double(areas.size())) / mean;
}

} // namespace callipack::testing
