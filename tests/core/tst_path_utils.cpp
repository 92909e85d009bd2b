// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/path_utils.h>

#include <QTest>

#include <QtMath>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace callipack;
using namespace callipack::geometry;

namespace {

QPolygonF square(double x, double y, double side, bool counterClockwiseYUp = true)
{
    QPolygonF p;
    p << QPointF(x, y) << QPointF(x + side, y) << QPointF(x + side, y + side)
      << QPointF(x, y + side);
    if (!counterClockwiseYUp)
        std::reverse(p.begin(), p.end());
    return p;
}

double distanceToSegment(const QPointF &p, const QPointF &a, const QPointF &b)
{
    const QPointF ab = b - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    const QPointF d = p - (a + t * ab);
    return std::hypot(d.x(), d.y());
}

double distanceToPolygon(const QPointF &p, const QPolygonF &polygon)
{
    double best = std::numeric_limits<double>::max();
    for (int i = 0; i < polygon.size(); ++i)
        best = std::min(best, distanceToSegment(p, polygon[i], polygon[(i + 1) % polygon.size()]));
    return best;
}

// Qt draws an ellipse with four cubics; they stay within 0.03 % of the radius of the circle.
constexpr double kCubicCircleError = 3e-4;

} // namespace

class TestPathUtils : public QObject
{
    Q_OBJECT

private slots:
    void flattenCircle_data();
    void flattenCircle();
    void flattenFinerToleranceGivesMorePoints();
    void flattenPolygonKeepsVerticesWithoutClosingPoint();
    void flattenDropsDegenerateSubpaths();
    void flattenSeparatesSubpaths();
    void signedArea_data();
    void signedArea();
    void nestingDepths_data();
    void nestingDepths();
    void seedTransformMapsPoints_data();
    void seedTransformMapsPoints();
};

void TestPathUtils::flattenCircle_data()
{
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("tolerance");
    QTest::newRow("unit circle, tolerance 0.01") << 1.0 << 0.01;
    QTest::newRow("unit circle, tolerance 0.001") << 1.0 << 0.001;
    QTest::newRow("radius 100, tolerance 0.5") << 100.0 << 0.5;
    QTest::newRow("radius 100, tolerance 0.05") << 100.0 << 0.05;
    QTest::newRow("radius 0.3 (glyph-sized), tolerance 0.002") << 0.3 << 0.002;
}

void TestPathUtils::flattenCircle()
{
    QFETCH(double, radius);
    QFETCH(double, tolerance);
    QPainterPath path;
    path.addEllipse(QPointF(0, 0), radius, radius);
    const QVector<QPolygonF> polygons = flattenPath(path, tolerance);
    QCOMPARE(polygons.size(), 1);
    const QPolygonF &polygon = polygons.first();
    QVERIFY(polygon.size() >= 8);
    const double epsilon = kCubicCircleError * radius + 1e-12;

    // every vertex is on the curve, hence on the circle up to the cubic's own error
    double maxVertexDeviation = 0.0;
    for (const QPointF &p : polygon)
        maxVertexDeviation = std::max(maxVertexDeviation, std::abs(std::hypot(p.x(), p.y()) - radius));
    QVERIFY2(maxVertexDeviation <= epsilon, qPrintable(QString::number(maxVertexDeviation)));

    // every chord stays within the tolerance of the circle (its midpoint is the farthest)
    double maxChordDeviation = 0.0;
    for (int i = 0; i < polygon.size(); ++i) {
        const QPointF mid = (polygon[i] + polygon[(i + 1) % polygon.size()]) * 0.5;
        maxChordDeviation = std::max(maxChordDeviation, radius - std::hypot(mid.x(), mid.y()));
    }
    QVERIFY2(maxChordDeviation <= tolerance + epsilon,
             qPrintable(QStringLiteral("chord deviation %1 > tolerance %2")
                            .arg(maxChordDeviation).arg(tolerance)));

    // and every point of the curve lies within the tolerance of the polygon
    double maxCurveDistance = 0.0;
    for (int i = 0; i <= 2000; ++i) {
        const QPointF p = path.pointAtPercent(i / 2000.0);
        maxCurveDistance = std::max(maxCurveDistance, distanceToPolygon(p, polygon));
    }
    QVERIFY2(maxCurveDistance <= tolerance + 1e-12,
             qPrintable(QString::number(maxCurveDistance)));

    // the closing point is not repeated
    QVERIFY(polygon.first() != polygon.last());
    // the inscribed polygon's area falls short of πr² by at most perimeter × tolerance
    QVERIFY(std::abs(std::abs(geometry::signedArea(polygon)) - M_PI * radius * radius)
            <= 2.0 * M_PI * radius * tolerance);
}

void TestPathUtils::flattenFinerToleranceGivesMorePoints()
{
    QPainterPath path;
    path.addEllipse(QPointF(3, 4), 50, 30);
    int previous = 0;
    for (double tolerance : {1.0, 0.1, 0.01, 0.001}) {
        const QVector<QPolygonF> polygons = flattenPath(path, tolerance);
        QCOMPARE(polygons.size(), 1);
        QVERIFY2(polygons.first().size() > previous,
                 qPrintable(QStringLiteral("tolerance %1: %2 points, not more than %3")
                                .arg(tolerance).arg(polygons.first().size()).arg(previous)));
        previous = int(polygons.first().size());
    }
}

void TestPathUtils::flattenPolygonKeepsVerticesWithoutClosingPoint()
{
    QPainterPath path;
    path.addPolygon(square(0, 0, 2));
    path.closeSubpath();
    const QVector<QPolygonF> polygons = flattenPath(path, 0.01);
    QCOMPARE(polygons.size(), 1);
    QCOMPARE(polygons.first(), square(0, 0, 2));

    // an explicitly repeated closing point is dropped as well
    QPainterPath explicitClose;
    explicitClose.moveTo(0, 0);
    explicitClose.lineTo(1, 0);
    explicitClose.lineTo(1, 1);
    explicitClose.lineTo(0, 0);
    const QVector<QPolygonF> triangle = flattenPath(explicitClose, 0.01);
    QCOMPARE(triangle.size(), 1);
    QCOMPARE(triangle.first().size(), 3);
}

void TestPathUtils::flattenDropsDegenerateSubpaths()
{
    QPainterPath path;
    path.moveTo(10, 10);             // a lone point
    path.moveTo(0, 0);
    path.lineTo(5, 0);               // a segment: two points
    path.moveTo(20, 20);
    path.lineTo(20, 20);             // a repeated point
    path.lineTo(21, 20);
    path.addRect(QRectF(100, 100, 3, 3)); // the one real polygon
    const QVector<QPolygonF> polygons = flattenPath(path, 0.01);
    QCOMPARE(polygons.size(), 1);
    QCOMPARE(polygons.first().size(), 4);
    QCOMPARE(polygons.first().boundingRect(), QRectF(100, 100, 3, 3));
}

void TestPathUtils::flattenSeparatesSubpaths()
{
    QPainterPath path;
    path.addEllipse(QPointF(0, 0), 10, 10);
    path.addEllipse(QPointF(0, 0), 5, 5);
    path.addRect(QRectF(30, 0, 4, 4));
    const QVector<QPolygonF> polygons = flattenPath(path, 0.05);
    QCOMPARE(polygons.size(), 3);
    QCOMPARE(polygons[2].size(), 4);
}

void TestPathUtils::signedArea_data()
{
    QTest::addColumn<QPolygonF>("polygon");
    QTest::addColumn<double>("area");
    QTest::newRow("unit square counter-clockwise (y up)") << square(0, 0, 1) << 1.0;
    QTest::newRow("unit square clockwise (y up)") << square(0, 0, 1, false) << -1.0;
    QTest::newRow("offset 3x3 square") << square(-7, 12, 3) << 9.0;
    QTest::newRow("right triangle 4x3")
        << QPolygonF({QPointF(0, 0), QPointF(4, 0), QPointF(0, 3)}) << 6.0;
    QTest::newRow("L-shaped hexagon")
        << QPolygonF({QPointF(0, 0), QPointF(2, 0), QPointF(2, 1), QPointF(1, 1), QPointF(1, 2),
                      QPointF(0, 2)})
        << 3.0;
    QTest::newRow("degenerate two points") << QPolygonF({QPointF(0, 0), QPointF(1, 1)}) << 0.0;
}

void TestPathUtils::signedArea()
{
    QFETCH(QPolygonF, polygon);
    QFETCH(double, area);
    QCOMPARE(geometry::signedArea(polygon), area);
}

void TestPathUtils::nestingDepths_data()
{
    QTest::addColumn<QVector<QPolygonF>>("contours");
    QTest::addColumn<QVector<int>>("depths");
    QTest::addColumn<int>("holes");
    QTest::newRow("single square") << QVector<QPolygonF>{square(0, 0, 10)} << QVector<int>{0} << 0;
    QTest::newRow("square with a hole (like 'o')")
        << QVector<QPolygonF>{square(0, 0, 10), square(2, 2, 6, false)} << QVector<int>{0, 1} << 1;
    QTest::newRow("two holes side by side (like 'B')")
        << QVector<QPolygonF>{square(0, 0, 10), square(1, 1, 3), square(6, 6, 3)}
        << QVector<int>{0, 1, 1} << 2;
    QTest::newRow("three nested squares: island in a hole")
        << QVector<QPolygonF>{square(0, 0, 10), square(2, 2, 6), square(4, 4, 2)}
        << QVector<int>{0, 1, 2} << 1;
    QTest::newRow("four nested squares, listed inside out")
        << QVector<QPolygonF>{square(3, 3, 1), square(2, 2, 3), square(1, 1, 5), square(0, 0, 7)}
        << QVector<int>{3, 2, 1, 0} << 2;
    QTest::newRow("disjoint squares (like 'i')")
        << QVector<QPolygonF>{square(0, 0, 1), square(0, 3, 1)} << QVector<int>{0, 0} << 0;
}

void TestPathUtils::nestingDepths()
{
    QFETCH(QVector<QPolygonF>, contours);
    QFETCH(QVector<int>, depths);
    QFETCH(int, holes);
    QCOMPARE(geometry::nestingDepths(contours), depths);
    QCOMPARE(holeCount(contours), holes);
}

void TestPathUtils::seedTransformMapsPoints_data()
{
    QTest::addColumn<QPointF>("position");
    QTest::addColumn<double>("angle");
    QTest::addColumn<double>("scale");
    QTest::addColumn<QPointF>("centre");
    QTest::addColumn<QPointF>("emPoint");
    QTest::addColumn<QPointF>("expected");
    QTest::newRow("identity seed: 100 px per em")
        << QPointF(0, 0) << 0.0 << 1.0 << QPointF(0, 0) << QPointF(1, 0) << QPointF(100, 0);
    QTest::newRow("centre lands on position")
        << QPointF(250, 130) << 37.0 << 1.7 << QPointF(0.3, -0.35) << QPointF(0.3, -0.35)
        << QPointF(250, 130);
    QTest::newRow("scale 2: 200 px per em")
        << QPointF(10, 20) << 0.0 << 2.0 << QPointF(0.5, 0.5) << QPointF(1.5, 0.5)
        << QPointF(210, 20);
    QTest::newRow("scale 2, vertical offset")
        << QPointF(10, 20) << 0.0 << 2.0 << QPointF(0.5, 0.5) << QPointF(0.5, -0.5)
        << QPointF(10, -180);
    QTest::newRow("angle 90: (1,0) goes to (0,1), clockwise on screen")
        << QPointF(0, 0) << 90.0 << 1.0 << QPointF(0, 0) << QPointF(1, 0) << QPointF(0, 100);
    QTest::newRow("angle 90: (0,1) goes to (-1,0)")
        << QPointF(0, 0) << 90.0 << 1.0 << QPointF(0, 0) << QPointF(0, 1) << QPointF(-100, 0);
    QTest::newRow("angle 90 about an off-origin centre")
        << QPointF(50, 50) << 90.0 << 0.5 << QPointF(0.5, -0.5) << QPointF(1.5, -0.5)
        << QPointF(50, 100);
    QTest::newRow("angle -90 is counter-clockwise on screen")
        << QPointF(0, 0) << -90.0 << 1.0 << QPointF(0, 0) << QPointF(1, 0) << QPointF(0, -100);
    QTest::newRow("angle 180")
        << QPointF(5, 5) << 180.0 << 1.0 << QPointF(0, 0) << QPointF(0.1, 0.2)
        << QPointF(-5, -15);
}

void TestPathUtils::seedTransformMapsPoints()
{
    QFETCH(QPointF, position);
    QFETCH(double, angle);
    QFETCH(double, scale);
    QFETCH(QPointF, centre);
    QFETCH(QPointF, emPoint);
    QFETCH(QPointF, expected);
    model::Seed seed;
    seed.position = position;
    seed.angle = angle;
    seed.scale = scale;
    const QTransform t = seedTransform(seed, centre);
    const QPointF mapped = t.map(emPoint);
    QVERIFY2(std::hypot(mapped.x() - expected.x(), mapped.y() - expected.y()) < 1e-9,
             qPrintable(QStringLiteral("(%1, %2) instead of (%3, %4)")
                            .arg(mapped.x()).arg(mapped.y()).arg(expected.x()).arg(expected.y())));
    // distances scale by 100 px per em times the seed's scale, whatever the angle
    const QPointF a = t.map(centre);
    const QPointF b = t.map(centre + QPointF(0.6, 0.8));
    QCOMPARE(std::hypot(b.x() - a.x(), b.y() - a.y()), 100.0 * scale);
}

QTEST_GUILESS_MAIN(TestPathUtils)
#include "tst_path_utils.moc"
