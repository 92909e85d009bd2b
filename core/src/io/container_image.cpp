// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/io/container_image.h>

namespace callipack::io {

std::optional<InsideMode> insideModeFromString(const QString &text)
{
    if (text == QLatin1String("auto"))
        return InsideMode::Automatic;
    if (text == QLatin1String("dark"))
        return InsideMode::Dark;
    if (text == QLatin1String("light"))
        return InsideMode::Light;
    if (text == QLatin1String("alpha"))
        return InsideMode::Alpha;
    return std::nullopt;
}

namespace {

bool hasTransparency(const QImage &argb)
{
    for (int y = 0; y < argb.height(); ++y) {
        const QRgb *row = reinterpret_cast<const QRgb *>(argb.constScanLine(y));
        for (int x = 0; x < argb.width(); ++x)
            if (qAlpha(row[x]) < 255)
                return true;
    }
    return false;
}

} // namespace

std::optional<QImage> containerFromImage(const QImage &image, InsideMode mode, QString *error)
{
    if (image.isNull()) {
        if (error)
            *error = QStringLiteral("the container image is empty");
        return std::nullopt;
    }
    const QImage argb = image.convertToFormat(QImage::Format_ARGB32);
    if (mode == InsideMode::Automatic && argb.hasAlphaChannel() && hasTransparency(argb))
        mode = InsideMode::Alpha;

    const int w = argb.width();
    const int h = argb.height();
    QImage out(w, h, QImage::Format_Grayscale8);
    // First pass: "dark" classification (or alpha) into out, 0 = candidate inside.
    for (int y = 0; y < h; ++y) {
        const QRgb *row = reinterpret_cast<const QRgb *>(argb.constScanLine(y));
        uchar *o = out.scanLine(y);
        for (int x = 0; x < w; ++x) {
            bool inside;
            if (mode == InsideMode::Alpha) {
                inside = qAlpha(row[x]) >= 128;
            } else {
                // Transparent pixels count as white paper.
                const int a = qAlpha(row[x]);
                const int grey = (qGray(row[x]) * a + 255 * (255 - a)) / 255;
                inside = grey < 128; // dark
            }
            o[x] = inside ? 0 : 255;
        }
    }
    bool invert = mode == InsideMode::Light;
    if (mode == InsideMode::Automatic) {
        // The background dominates the image border: if most border pixels are dark, the
        // shape is the light side (white-on-black masks).
        qint64 dark = 0;
        qint64 total = 0;
        auto count = [&](int x, int y) {
            ++total;
            dark += out.constScanLine(y)[x] == 0;
        };
        for (int x = 0; x < w; ++x) {
            count(x, 0);
            count(x, h - 1);
        }
        for (int y = 0; y < h; ++y) {
            count(0, y);
            count(w - 1, y);
        }
        invert = 2 * dark > total;
    }
    if (invert)
        out.invertPixels();
    if (insidePixelCount(out) == 0) {
        if (error)
            *error = QStringLiteral("the container is empty: no pixel is inside the shape");
        return std::nullopt;
    }
    return out;
}

qint64 insidePixelCount(const QImage &container)
{
    qint64 n = 0;
    for (int y = 0; y < container.height(); ++y) {
        const uchar *row = container.constScanLine(y);
        for (int x = 0; x < container.width(); ++x)
            n += row[x] == 0;
    }
    return n;
}

} // namespace callipack::io
