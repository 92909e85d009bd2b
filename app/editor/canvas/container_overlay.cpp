// SPDX-License-Identifier: GPL-3.0-or-later
#include "canvas/container_overlay.h"

namespace callipack::app {

QColor containerTintColor()
{
    return QColor(40, 110, 230, 110);
}

QImage containerOverlay(const QImage &container, ContainerLook look)
{
    if (container.isNull())
        return {};
    const QImage grey = container.format() == QImage::Format_Grayscale8
        ? container
        : container.convertToFormat(QImage::Format_Grayscale8);

    QRgb inside = 0;
    QRgb outside = 0;
    if (look == ContainerLook::Tint) {
        inside = containerTintColor().rgba();
        outside = qRgba(0, 0, 0, 0);
    } else {
        // The exports' look: a light container on white paper, so ink drawn on it reads.
        inside = qRgba(0xe0, 0xe0, 0xe0, 255);
        outside = qRgba(255, 255, 255, 255);
    }
    inside = qPremultiply(inside);
    outside = qPremultiply(outside);

    QImage result(grey.size(), QImage::Format_ARGB32_Premultiplied);
    for (int y = 0; y < grey.height(); ++y) {
        const uchar *src = grey.constScanLine(y);
        auto *dst = reinterpret_cast<QRgb *>(result.scanLine(y));
        for (int x = 0; x < grey.width(); ++x)
            dst[x] = src[x] < 128 ? inside : outside;
    }
    return result;
}

} // namespace callipack::app
