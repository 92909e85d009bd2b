// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/io/container_image.h>

#include <QPainter>
#include <QPen>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <thread>
#include <vector>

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
    for (int y = 0, rows = argb.height(); y < rows; ++y) {
        const QRgb *row = reinterpret_cast<const QRgb *>(argb.constScanLine(y));
        for (int x = 0, columns = argb.width(); x < columns; ++x)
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
    // Whether a colour is a candidate inside pixel: dark, or opaque in alpha mode.
    auto insideColour = [](QRgb c, InsideMode m) {
        if (m == InsideMode::Alpha)
            return qAlpha(c) >= 128;
        // Transparent pixels count as white paper.
        const int a = qAlpha(c);
        const int grey = (qGray(c) * a + 255 * (255 - a)) / 255;
        return grey < 128; // dark
    };
    const int w = image.width();
    const int h = image.height();
    QImage out(w, h, QImage::Format_Grayscale8);
    const bool onePerByte = image.format() == QImage::Format_Grayscale8 || image.format() == QImage::Format_Indexed8
        || image.format() == QImage::Format_Mono || image.format() == QImage::Format_MonoLSB;
    if (onePerByte) {
        // A grey or palette image (a silhouette is usually one: a 24-megapixel 1-bit PNG): each
        // of at most 256 values classified once, with the same rule as below, and no 32-bit copy
        // of the image (96 MB at 24 megapixels; issue 16).
        const QImage bytes = image.format() == QImage::Format_Mono || image.format() == QImage::Format_MonoLSB
            ? image.convertToFormat(QImage::Format_Indexed8)
            : image;
        const bool grey = bytes.format() == QImage::Format_Grayscale8;
        const QVector<QRgb> table = bytes.colorTable();
        auto colour = [&](int v) { return grey ? qRgb(v, v, v) : (v < table.size() ? table[v] : qRgb(0, 0, 0)); };
        std::array<bool, 256> used{};
        for (int y = 0; y < h; ++y) {
            const uchar *row = bytes.constScanLine(y);
            for (int x = 0; x < w; ++x)
                used[row[x]] = true;
        }
        bool transparent = false;
        for (int v = 0; v < 256; ++v)
            transparent = transparent || (used[size_t(v)] && qAlpha(colour(v)) < 255);
        if (mode == InsideMode::Automatic && transparent)
            mode = InsideMode::Alpha;
        std::array<uchar, 256> value{};
        for (int v = 0; v < 256; ++v)
            value[size_t(v)] = insideColour(colour(v), mode) ? 0 : 255;
        for (int y = 0; y < h; ++y) {
            const uchar *row = bytes.constScanLine(y);
            uchar *o = out.scanLine(y);
            for (int x = 0; x < w; ++x)
                o[x] = value[row[x]];
        }
    } else {
        const QImage argb = image.convertToFormat(QImage::Format_ARGB32);
        if (mode == InsideMode::Automatic && argb.hasAlphaChannel() && hasTransparency(argb))
            mode = InsideMode::Alpha;
        // First pass: "dark" classification (or alpha) into out, 0 = candidate inside.
        for (int y = 0; y < h; ++y) {
            const QRgb *row = reinterpret_cast<const QRgb *>(argb.constScanLine(y));
            uchar *o = out.scanLine(y);
            for (int x = 0; x < w; ++x)
                o[x] = insideColour(row[x], mode) ? 0 : 255;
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
        // An image dark all over is a container filling the whole frame (valid input), not a
        // white shape on black with no shape.
        if (invert && insidePixelCount(out) == qint64(w) * h)
            invert = false;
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
    for (int y = 0, rows = container.height(); y < rows; ++y) {
        const uchar *row = container.constScanLine(y);
        for (int x = 0, columns = container.width(); x < columns; ++x)
            n += row[x] == 0;
    }
    return n;
}

} // namespace callipack::io

namespace callipack::io {

namespace {

/// Normalised 1-D Gaussian taps, radius ceil(3 sigma).
std::vector<float> gaussianKernel(double sigma)
{
    const int radius = std::max(1, int(std::ceil(3.0 * sigma)));
    std::vector<float> k(size_t(2 * radius + 1));
    double sum = 0.0;
    for (int i = -radius; i <= radius; ++i) {
        const double v = std::exp(-0.5 * double(i) * i / (sigma * sigma));
        k[size_t(i + radius)] = float(v);
        sum += v;
    }
    for (float &v : k)
        v = float(v / sum);
    return k;
}

/// Runs body(first, last) over [0, n) in up to four slices on threads of their own when the work
/// is large enough to pay for them (a 2 MP container on 2 cores: about half the time); each
/// slice writes only its own rows, so the result does not depend on the split.
template <typename Body>
void forRowSlices(int n, qint64 work, const Body &body)
{
    const int hardware = int(std::thread::hardware_concurrency());
    const int slices = work < 250000 ? 1 : std::clamp(hardware, 1, 4);
    if (slices <= 1 || n < 2 * slices) {
        body(0, n);
        return;
    }
    std::vector<std::thread> threads;
    threads.reserve(size_t(slices - 1));
    for (int s = 1; s < slices; ++s)
        threads.emplace_back([&, s] { body(n * s / slices, n * (s + 1) / slices); });
    body(0, n / slices);
    for (std::thread &t : threads)
        t.join();
}

/// Fills `row` (w floats) with the unblurred values of row y.
using RowSource = std::function<void(int y, float *row)>;

/// The model container (Grayscale8, 0 inside) where the separable Gaussian blur (radius ⌈3σ⌉) of
/// the values `source` gives rounds to `threshold` or more; without a blur (σ < 0.05) where the
/// value itself does. Outside the image counts as 0 (edge pixels are not replicated, so an object
/// touching the border is not extended beyond it). Each horizontal sum is multiplied by `scale`
/// before the vertical pass.
///
/// Both passes add the taps in the same order for every pixel, tap by tap over a whole row (the
/// horizontal one over a zero-padded copy of the row), so the compiler vectorises the inner
/// loops; a tap that falls outside the image adds an exact 0, so the sums are those of a
/// pixel-by-pixel loop over the taps inside it, bit for bit. The image is streamed: each slice of
/// rows keeps only the 2⌈3σ⌉ + 1 horizontally blurred rows its current row needs, so a
/// 24-megapixel container costs a few hundred kilobytes here, not two 96 MB float images (issue 16).
QImage blurredThreshold(const RowSource &source, int w, int h, double sigma, float scale, int threshold)
{
    QImage out(w, h, QImage::Format_Grayscale8);
    if (out.isNull())
        return out;
    uchar *const bits = out.bits(); // detached here, before any slice's thread writes its rows
    const qsizetype bytesPerLine = out.bytesPerLine();
    auto store = [&](int y, const float *v) {
        uchar *o = bits + qsizetype(y) * bytesPerLine;
        for (int x = 0; x < w; ++x)
            o[x] = std::lround(v[x]) >= threshold ? 0 : 255;
    };
    if (!(sigma >= 0.05)) {
        std::vector<float> row(static_cast<size_t>(w));
        for (int y = 0; y < h; ++y) {
            source(y, row.data());
            for (float &v : row)
                v *= scale;
            store(y, row.data());
        }
        return out;
    }
    const std::vector<float> k = gaussianKernel(sigma);
    const int r = int(k.size() / 2);
    const int taps = int(k.size());
    const qint64 work = qint64(w) * h * taps;
    forRowSlices(h, work, [&](int first, int last) {
        std::vector<float> padded(size_t(w) + size_t(2 * r), 0.0f);
        std::vector<float> acc(static_cast<size_t>(w));
        // ring[yy % taps] holds the horizontal pass of row yy, for yy in [y − r, y + r].
        std::vector<float> ring(size_t(taps) * size_t(w));
        auto horizontal = [&](int yy) {
            source(yy, padded.data() + r);
            std::fill(acc.begin(), acc.end(), 0.0f);
            for (int j = 0; j < taps; ++j) {
                const float weight = k[size_t(j)];
                const float *p = padded.data() + j;
                float *a = acc.data();
                for (int x = 0; x < w; ++x)
                    a[x] += weight * p[x];
            }
            float *dst = ring.data() + size_t(yy % taps) * size_t(w);
            for (int x = 0; x < w; ++x)
                dst[x] = acc[size_t(x)] * scale;
        };
        std::vector<float> column(static_cast<size_t>(w));
        int next = std::max(0, first - r); // the next row whose horizontal pass is due
        for (int y = first; y < last; ++y) {
            const int lo = std::max(0, y - r), hi = std::min(h - 1, y + r);
            for (; next <= hi; ++next)
                horizontal(next);
            std::fill(column.begin(), column.end(), 0.0f);
            for (int yy = lo; yy <= hi; ++yy) {
                const float weight = k[size_t(yy - y + r)];
                const float *src = ring.data() + size_t(yy % taps) * size_t(w);
                for (int x = 0; x < w; ++x)
                    column[size_t(x)] += weight * src[x];
            }
            store(y, column.data());
        }
    });
    return out;
}

} // namespace

QImage containerFromObjectMask(const QImage &objectMask, double sigma, int threshold)
{
    if (objectMask.isNull())
        return {};
    const QImage mask = objectMask.convertToFormat(QImage::Format_Grayscale8);
    const int w = mask.width();
    const int h = mask.height();
    threshold = std::clamp(threshold, 1, 255);
    sigma = std::isfinite(sigma) ? std::clamp(sigma, 0.0, 256.0) : 0.0;
    // The object as 1, the background as 0; blurred (or not: the object itself) and scaled to 0..255.
    return blurredThreshold(
        [&](int y, float *o) {
            const uchar *m = mask.constScanLine(y);
            for (int x = 0; x < w; ++x)
                o[x] = m[x] ? 1.0f : 0.0f;
        },
        w, h, sigma, 255.0f, threshold);
}

QImage containerFromBrightness(const QImage &photo, const QImage &objectMask, double sigma, int threshold)
{
    if (photo.isNull() || objectMask.isNull() || photo.size() != objectMask.size())
        return {};
    const QImage mask = objectMask.convertToFormat(QImage::Format_Grayscale8);
    const QImage grey = photo.convertToFormat(QImage::Format_Grayscale8);
    const int w = mask.width();
    const int h = mask.height();
    threshold = std::clamp(threshold, 1, 255);
    sigma = std::isfinite(sigma) ? std::clamp(sigma, 0.0, 256.0) : 0.0;
    // The extracted object (Fig. 3b) as darkness: 255 − its grey inside the mask, 0 (white) on
    // the background and beyond the image's edge; Fig. 3c: blurred; Fig. 3d: thresholded by
    // brightness — dark enough is inside.
    return blurredThreshold(
        [&](int y, float *d) {
            const uchar *m = mask.constScanLine(y);
            const uchar *g = grey.constScanLine(y);
            for (int x = 0; x < w; ++x)
                d[x] = m[x] ? float(255 - g[x]) : 0.0f;
        },
        w, h, sigma, 1.0f, threshold);
}

QImage containerFromObject(const QImage &photo, const QImage &objectMask, const model::ContainerSettings &settings)
{
    if (settings.mode == model::ContainerMode::Brightness)
        return containerFromBrightness(photo, objectMask, settings.blurSigma, settings.threshold);
    return containerFromObjectMask(objectMask, settings.blurSigma, settings.threshold);
}

std::pair<QImage, QImage> strokeMasks(const QVector<model::Stroke> &strokes, const QSize &size)
{
    QImage fg(size, QImage::Format_Grayscale8);
    QImage bg(size, QImage::Format_Grayscale8);
    fg.fill(0);
    bg.fill(0);
    if (size.isEmpty())
        return {fg, bg};
    QPainter fgPainter(&fg);
    QPainter bgPainter(&bg);
    for (const model::Stroke &s : strokes) {
        if (s.points.isEmpty())
            continue;
        QPainter &p = s.kind == model::Stroke::Kind::Foreground ? fgPainter : bgPainter;
        const double width = std::isfinite(s.width) && s.width > 0.0 ? s.width : 1.0;
        p.setPen(QPen(QColor(255, 255, 255), width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.setBrush(Qt::NoBrush);
        if (s.points.size() == 1)
            p.drawPoint(s.points.first());
        else
            p.drawPolyline(s.points);
    }
    fgPainter.end();
    bgPainter.end();
    return {fg, bg};
}

} // namespace callipack::io
