// SPDX-License-Identifier: GPL-3.0-or-later
// §3.1's last step: io::containerFromObjectMask (Gaussian blur, then the designer's threshold)
// and io::strokeMasks (model strokes rasterised for the segmenters).
#include <callipack/io/container_image.h>

#include <QPainter>
#include <QtTest>

#include <cmath>

using callipack::io::containerFromObjectMask;
using callipack::io::insidePixelCount;
using callipack::model::Stroke;

namespace {

/// A 255 disc of radius r on 0, centred in a 200×200 image.
QImage disc(double r)
{
    QImage mask(200, 200, QImage::Format_Grayscale8);
    mask.fill(0);
    QPainter p(&mask);
    p.setRenderHint(QPainter::Antialiasing, false);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255));
    p.drawEllipse(QPointF(100, 100), r, r);
    return mask;
}

/// A 2×2 square object with one-pixel spikes: what a blur should remove.
QImage squareWithSpike()
{
    QImage mask(100, 100, QImage::Format_Grayscale8);
    mask.fill(0);
    for (int y = 30; y < 70; ++y)
        for (int x = 30; x < 70; ++x)
            mask.setPixel(x, y, 255);
    for (int x = 70; x < 90; ++x)
        mask.setPixel(x, 50, 255); // a one-pixel whisker
    return mask;
}

/// The container by the definition containerFromObjectMask documents, one pixel at a time:
/// the object as 0/255, a separable Gaussian (radius ⌈3σ⌉, taps normalised in double, used as
/// float) with 0 beyond the image, each pass adding its taps inside the image in order, then
/// inside where the value rounds to the threshold or more.
QImage referenceContainer(const QImage &mask, double sigma, int threshold)
{
    const int w = mask.width(), h = mask.height();
    const int r = std::max(1, int(std::ceil(3.0 * sigma)));
    std::vector<float> k(size_t(2 * r + 1));
    double sum = 0.0;
    for (int i = -r; i <= r; ++i)
        sum += std::exp(-0.5 * double(i) * i / (sigma * sigma));
    for (int i = -r; i <= r; ++i)
        k[size_t(i + r)] = float(std::exp(-0.5 * double(i) * i / (sigma * sigma)) / sum);
    std::vector<float> horizontal(size_t(w) * size_t(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float a = 0.0f;
            for (int j = -r; j <= r; ++j)
                if (x + j >= 0 && x + j < w)
                    a += k[size_t(j + r)] * (mask.constScanLine(y)[x + j] ? 1.0f : 0.0f);
            horizontal[size_t(y) * size_t(w) + size_t(x)] = a * 255.0f;
        }
    QImage out(w, h, QImage::Format_Grayscale8);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float v = 0.0f;
            for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r); ++yy)
                v += k[size_t(yy - y + r)] * horizontal[size_t(yy) * size_t(w) + size_t(x)];
            out.scanLine(y)[x] = std::lround(v) >= threshold ? 0 : 255;
        }
    return out;
}

} // namespace

class TestContainerFromMask : public QObject
{
    Q_OBJECT

private slots:
    void noBlurKeepsTheObject();
    void insideIsBlackOutsideWhite();
    void thresholdMovesTheBoundary_data();
    void thresholdMovesTheBoundary();
    void blurRemovesWhiskers();
    void nullMaskGivesNull();
    void objectTouchingTheBorderStaysInside();
    void isDeterministic();
    void streamedBlurIsThePixelByPixelBlur_data();
    void streamedBlurIsThePixelByPixelBlur();
    void strokeMasksSeparateTheKinds();
    void strokeWidthIsRespected();
    void emptyStrokesGiveEmptyMasks();
    void brightnessKeepsInteriorDetail();
    void brightnessThresholdAndModeChoice();
};

void TestContainerFromMask::noBlurKeepsTheObject()
{
    const QImage mask = disc(50);
    const QImage container = containerFromObjectMask(mask, 0.0, 128);
    QCOMPARE(container.size(), mask.size());
    QCOMPARE(container.format(), QImage::Format_Grayscale8);
    for (int y = 0; y < mask.height(); ++y)
        for (int x = 0; x < mask.width(); ++x)
            QCOMPARE(container.constScanLine(y)[x] == 0, mask.constScanLine(y)[x] != 0);
}

void TestContainerFromMask::insideIsBlackOutsideWhite()
{
    const QImage container = containerFromObjectMask(disc(50), 2.0, 128);
    QCOMPARE(qGray(container.pixel(100, 100)), 0);
    QCOMPARE(qGray(container.pixel(2, 2)), 255);
    for (int y = 0; y < container.height(); ++y)
        for (int x = 0; x < container.width(); ++x) {
            const uchar v = container.constScanLine(y)[x];
            QVERIFY(v == 0 || v == 255); // bi-level
        }
}

void TestContainerFromMask::thresholdMovesTheBoundary_data()
{
    QTest::addColumn<int>("threshold");
    QTest::addColumn<double>("minRadius");
    QTest::addColumn<double>("maxRadius");
    // A σ = 4 blur of a straight-ish edge: 128 keeps it, 26 (~10%) moves it out by about
    // 1.28σ, 230 (~90%) in by about as much.
    QTest::newRow("128 keeps the boundary") << 128 << 49.0 << 51.0;
    QTest::newRow("low threshold grows") << 26 << 53.0 << 57.0;
    QTest::newRow("high threshold shrinks") << 230 << 43.0 << 47.5;
}

void TestContainerFromMask::thresholdMovesTheBoundary()
{
    QFETCH(int, threshold);
    QFETCH(double, minRadius);
    QFETCH(double, maxRadius);
    const QImage container = containerFromObjectMask(disc(50), 4.0, threshold);
    const double radius = std::sqrt(double(insidePixelCount(container)) / M_PI);
    QVERIFY2(radius >= minRadius && radius <= maxRadius, qPrintable(QString::number(radius)));
}

void TestContainerFromMask::blurRemovesWhiskers()
{
    const QImage container = containerFromObjectMask(squareWithSpike(), 2.0, 128);
    QCOMPARE(qGray(container.pixel(50, 50)), 0);
    QCOMPARE(qGray(container.pixel(80, 50)), 255); // the whisker is gone
}

void TestContainerFromMask::nullMaskGivesNull()
{
    QVERIFY(containerFromObjectMask(QImage(), 2.0, 128).isNull());
}

void TestContainerFromMask::objectTouchingTheBorderStaysInside()
{
    QImage mask(50, 50, QImage::Format_Grayscale8);
    mask.fill(255); // all object
    const QImage container = containerFromObjectMask(mask, 3.0, 128);
    QCOMPARE(qGray(container.pixel(25, 25)), 0);
    QCOMPARE(qGray(container.pixel(0, 25)), 0); // the border is blurred with background but stays
}

void TestContainerFromMask::isDeterministic()
{
    QCOMPARE(containerFromObjectMask(disc(37), 2.5, 100), containerFromObjectMask(disc(37), 2.5, 100));
}

void TestContainerFromMask::streamedBlurIsThePixelByPixelBlur_data()
{
    QTest::addColumn<QSize>("size");
    QTest::addColumn<double>("sigma");
    QTest::addColumn<int>("threshold");
    QTest::newRow("small, one slice") << QSize(61, 47) << 2.0 << 128;
    // Large enough to be cut into row slices on threads, each streaming its own rows.
    QTest::newRow("sliced, sigma 2") << QSize(640, 480) << 2.0 << 128;
    QTest::newRow("sliced, wide kernel") << QSize(500, 420) << 7.5 << 40;
    QTest::newRow("fewer rows than taps") << QSize(900, 9) << 1.5 << 60;
}

void TestContainerFromMask::streamedBlurIsThePixelByPixelBlur()
{
    // The container is streamed row by row, each slice keeping only the rows its kernel needs
    // (issue 16: no two 96 MB float images for a 24-megapixel photo); it must be, bit for bit,
    // the blur it documents.
    QFETCH(QSize, size);
    QFETCH(double, sigma);
    QFETCH(int, threshold);
    QImage mask(size, QImage::Format_Grayscale8);
    mask.fill(0);
    quint32 state = 12345;
    for (int y = 0; y < size.height(); ++y)
        for (int x = 0; x < size.width(); ++x) {
            state = state * 1664525u + 1013904223u;
            const bool blob = std::hypot(x - size.width() / 2.0, y - size.height() / 2.0) < size.height() / 3.0;
            mask.scanLine(y)[x] = (blob != ((state >> 24) < 40)) ? 255 : 0; // a disc with noise
        }
    const QImage ours = containerFromObjectMask(mask, sigma, threshold);
    const QImage reference = referenceContainer(mask, sigma, threshold);
    QCOMPARE(ours.size(), size);
    int differ = 0, inside = 0;
    for (int y = 0; y < size.height(); ++y)
        for (int x = 0; x < size.width(); ++x) {
            differ += ours.constScanLine(y)[x] != reference.constScanLine(y)[x];
            inside += ours.constScanLine(y)[x] == 0;
        }
    QCOMPARE(differ, 0);
    QVERIFY(inside > 0 && inside < size.width() * size.height());
}

void TestContainerFromMask::strokeMasksSeparateTheKinds()
{
    Stroke fg;
    fg.kind = Stroke::Kind::Foreground;
    fg.width = 6;
    fg.points = QPolygonF({QPointF(10, 10), QPointF(90, 10)});
    Stroke bg;
    bg.kind = Stroke::Kind::Background;
    bg.width = 4;
    bg.points = QPolygonF({QPointF(50, 80)}); // a dot
    const auto [f, b] = callipack::io::strokeMasks({fg, bg}, QSize(100, 100));
    QCOMPARE(f.size(), QSize(100, 100));
    QCOMPARE(f.format(), QImage::Format_Grayscale8);
    QCOMPARE(qGray(f.pixel(50, 10)), 255);
    QCOMPARE(qGray(f.pixel(50, 80)), 0);
    QCOMPARE(qGray(b.pixel(50, 80)), 255);
    QCOMPARE(qGray(b.pixel(50, 10)), 0);
}

void TestContainerFromMask::strokeWidthIsRespected()
{
    Stroke s;
    s.width = 10;
    s.points = QPolygonF({QPointF(20, 50), QPointF(80, 50)});
    const QImage f = callipack::io::strokeMasks({s}, QSize(100, 100)).first;
    QCOMPARE(qGray(f.pixel(50, 46)), 255);
    QCOMPARE(qGray(f.pixel(50, 53)), 255);
    QCOMPARE(qGray(f.pixel(50, 40)), 0);
    QCOMPARE(qGray(f.pixel(50, 60)), 0);
}

void TestContainerFromMask::emptyStrokesGiveEmptyMasks()
{
    const auto [f, b] = callipack::io::strokeMasks({}, QSize(30, 20));
    QCOMPARE(f.size(), QSize(30, 20));
    QCOMPARE(b.size(), QSize(30, 20));
    // insidePixelCount counts zeros: every pixel of both masks is unmarked.
    QCOMPARE(insidePixelCount(f), qint64(30 * 20));
    QCOMPARE(insidePixelCount(b), qint64(30 * 20));
}

namespace {

/// A photo of a mid-grey disc (grey 80) of radius 60 with a light spot (grey 235, radius 12) and a
/// dark eye (grey 10, radius 6) in it, on a light background; and the disc as the object mask.
std::pair<QImage, QImage> face()
{
    QImage photo(200, 200, QImage::Format_RGB32);
    photo.fill(QColor(250, 250, 250));
    QPainter p(&photo);
    p.setRenderHint(QPainter::Antialiasing, false);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(80, 80, 80));
    p.drawEllipse(QPointF(100, 100), 60, 60);
    p.setBrush(QColor(235, 235, 235));
    p.drawEllipse(QPointF(80, 90), 12, 12);
    p.setBrush(QColor(10, 10, 10));
    p.drawEllipse(QPointF(125, 90), 6, 6);
    p.end();
    return {photo, disc(60)};
}

} // namespace

void TestContainerFromMask::brightnessKeepsInteriorDetail()
{
    // §3.1 as written (Fig. 3c–d): the object's brightness, blurred and thresholded. The light
    // spot inside the face becomes a hole; the silhouette has none; both outlines agree.
    const auto [photo, mask] = face();
    const QImage bright = callipack::io::containerFromBrightness(photo, mask, 2.0, 32);
    const QImage silhouette = containerFromObjectMask(mask, 2.0, 128);
    QCOMPARE(bright.size(), photo.size());
    QCOMPARE(bright.format(), QImage::Format_Grayscale8);
    QCOMPARE(qGray(bright.pixel(80, 90)), 255);     // the light spot: a hole
    QCOMPARE(qGray(silhouette.pixel(80, 90)), 0);   // the silhouette fills it
    QCOMPARE(qGray(bright.pixel(125, 90)), 0);      // the dark eye: ink
    QCOMPARE(qGray(bright.pixel(100, 140)), 0);     // the mid-grey face: ink
    QCOMPARE(qGray(bright.pixel(10, 10)), 255);     // the background, light or not, is outside
    // Outside the spot the two agree to within the blur's reach.
    int differ = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x)
            if (std::hypot(x - 80.0, y - 90.0) > 18 && qGray(bright.pixel(x, y)) != qGray(silhouette.pixel(x, y)))
                ++differ;
    QVERIFY2(differ < 2 * M_PI * 60 * 2, qPrintable(QString::number(differ)));
    // Without a blur the spot's edge is exact.
    const QImage sharp = callipack::io::containerFromBrightness(photo, mask, 0.0, 32);
    QCOMPARE(qGray(sharp.pixel(80 + 11, 90)), 255);
    QCOMPARE(qGray(sharp.pixel(80 + 14, 90)), 0);
}

void TestContainerFromMask::brightnessThresholdAndModeChoice()
{
    const auto [photo, mask] = face();
    // A threshold above the face's darkness (175) leaves only the eye.
    const QImage eye = callipack::io::containerFromBrightness(photo, mask, 0.0, 200);
    QCOMPARE(qGray(eye.pixel(125, 90)), 0);
    QCOMPARE(qGray(eye.pixel(100, 140)), 255);
    QVERIFY(insidePixelCount(eye) < 200);
    // Sizes that differ, or a missing photo, give no container.
    QVERIFY(callipack::io::containerFromBrightness(photo.copy(0, 0, 100, 100), mask, 2.0, 32).isNull());
    QVERIFY(callipack::io::containerFromBrightness(QImage(), mask, 2.0, 32).isNull());
    // containerFromObject follows the settings' mode.
    callipack::model::ContainerSettings settings;
    QCOMPARE(callipack::io::containerFromObject(photo, mask, settings), containerFromObjectMask(mask, settings.blurSigma, settings.threshold));
    settings.mode = callipack::model::ContainerMode::Brightness;
    settings.threshold = callipack::model::defaultContainerThreshold(settings.mode);
    QCOMPARE(settings.threshold, 32);
    QCOMPARE(callipack::io::containerFromObject(photo, mask, settings), callipack::io::containerFromBrightness(photo, mask, 2.0, 32));
}

QTEST_GUILESS_MAIN(TestContainerFromMask)
#include "tst_container_from_mask.moc"
