// SPDX-License-Identifier: GPL-3.0-or-later
// §3.1's last step: io::containerFromObjectMask (Gaussian blur, then the designer's threshold)
// and io::strokeMasks (model strokes rasterised for the segmenters).
#include <callipack/io/container_image.h>

#include <QPainter>
#include <QtTest>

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
    void strokeMasksSeparateTheKinds();
    void strokeWidthIsRespected();
    void emptyStrokesGiveEmptyMasks();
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

QTEST_GUILESS_MAIN(TestContainerFromMask)
#include "tst_container_from_mask.moc"
