// SPDX-License-Identifier: GPL-3.0-or-later
// warp-meanvalue (§3.3): the geometry it is built from (arc-length sampling, Greene's partition,
// mean value coordinates) checked directly, and the warp as the application uses it, through the
// built module loaded by the registry.
//
// CALLIPACK_WARP_PICTURE=<file.png> writes a picture of a DejaVu Serif 'a' warped into a bean
// at the shift closest to a plain scaling (the panels of the paper's Fig. 7).
#include "convex_partition.h"
#include "fitted_correspondence.h"
#include "mean_value_kernel.h"
#include "mean_value_warp_plan.h"
#include "warp_geometry.h"

#include <support/plugin_test_support.h>

#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/warper.h>

#include <QFile>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QtTest>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <thread>

using callipack::plugins::PluginInfo;
using callipack::plugins::PluginRegistry;
using callipack::stages::ParameterSpec;
using callipack::stages::StageError;
using callipack::stages::WarpInput;
using callipack::stages::WarpOutput;
using callipack::stages::WarpPlan;
using namespace callipack::warp;

namespace {

constexpr double kPi = 3.14159265358979323846;

QPolygonF positive(QPolygonF polygon)
{
    if (callipack::geometry::signedArea(polygon) < 0.0)
        std::reverse(polygon.begin(), polygon.end());
    return polygon;
}

QPolygonF ellipse(QPointF centre, double rx, double ry, int count, double phase = 0.0)
{
    QPolygonF polygon;
    for (int i = 0; i < count; ++i) {
        const double a = phase + 2.0 * kPi * i / count;
        polygon.append(centre + QPointF(rx * std::cos(a), ry * std::sin(a)));
    }
    return positive(polygon);
}

QPolygonF rectangle(double x, double y, double w, double h)
{
    return positive(QPolygonF({QPointF(x, y), QPointF(x + w, y), QPointF(x + w, y + h),
                               QPointF(x, y + h)}));
}

/// An L: a tall bar on the left and a foot to the right.
/// Outline points of `out` outside `region`, counting `*total`; a point within 1.5 px of it is
/// inside (the warp's raster test allows about one pixel at the boundary).
int outlinePointsOutside(const WarpOutput &out, const QPolygonF &region, int *total)
{
    int outside = 0;
    *total = 0;
    for (const QPolygonF &c : out.outline)
        for (const QPointF &p : c) {
            ++*total;
            bool in = region.containsPoint(p, Qt::OddEvenFill);
            for (const QPointF d : {QPointF(1.5, 0), QPointF(-1.5, 0), QPointF(0, 1.5), QPointF(0, -1.5)})
                in = in || region.containsPoint(p + d, Qt::OddEvenFill);
            outside += !in;
        }
    return outside;
}

QPolygonF lShape(double size = 100.0, QPointF origin = QPointF(0, 0))
{
    const double s = size, t = 0.4 * size;
    QPolygonF polygon({QPointF(0, 0), QPointF(t, 0), QPointF(t, s - t), QPointF(s, s - t),
                       QPointF(s, s), QPointF(0, s)});
    polygon.translate(origin);
    return positive(polygon);
}

/// A comb: a spine along the bottom with three teeth upwards.
QPolygonF comb()
{
    return positive(QPolygonF({QPointF(0, 100), QPointF(0, 0), QPointF(20, 0), QPointF(20, 60),
                               QPointF(40, 60), QPointF(40, 0), QPointF(60, 0), QPointF(60, 60),
                               QPointF(80, 60), QPointF(80, 0), QPointF(100, 0),
                               QPointF(100, 100)}));
}

/// A kidney bean lying on its side, dented at the top (y down), about 220 × 130 px.
QPolygonF bean(int count = 200)
{
    QPolygonF polygon;
    for (int i = 0; i < count; ++i) {
        const double a = 2.0 * kPi * i / count;
        const double c = std::cos(a), s = std::sin(a);
        const double dent = 55.0 * std::exp(-c * c / 0.12) * std::max(0.0, -s);
        polygon.append(QPointF(200 + 110 * c, 150 + 65 * s + dent));
    }
    return positive(polygon);
}

/// A figure eight with lobes of different sizes: its outline crosses itself.
QPolygonF figureEight()
{
    QPolygonF polygon;
    for (int i = 0; i < 120; ++i) {
        const double a = 2.0 * kPi * i / 120;
        const double scale = std::sin(a) > 0 ? 60.0 : 35.0;
        polygon.append(QPointF(100 + scale * std::sin(a), 100 + scale * std::sin(a) * std::cos(a)));
    }
    return polygon;
}

/// Distance from p to the closed polygon's boundary.
double boundaryDistance(const QPolygonF &polygon, const QPointF &p)
{
    double best = std::numeric_limits<double>::infinity();
    const int n = int(polygon.size());
    for (int i = 0; i < n; ++i) {
        const QPointF a = polygon[i], b = polygon[(i + 1) % n];
        const QPointF e = b - a;
        const double l2 = QPointF::dotProduct(e, e);
        const double t = l2 > 0 ? std::clamp(QPointF::dotProduct(p - a, e) / l2, 0.0, 1.0) : 0.0;
        const QPointF q = a + t * e - p;
        best = std::min(best, std::hypot(q.x(), q.y()));
    }
    return best;
}

/// Arc length from vertex `start` to p, p on the boundary; −1 when it is not.
double arcPosition(const QPolygonF &polygon, int start, const QPointF &p, double tolerance)
{
    const int n = int(polygon.size());
    double s = 0.0;
    for (int e = 0; e < n; ++e) {
        const QPointF a = polygon[(start + e) % n], b = polygon[(start + e + 1) % n];
        if (boundaryDistance(QPolygonF({a, b}), p) <= tolerance)
            return s + std::hypot(p.x() - a.x(), p.y() - a.y());
        s += std::hypot(b.x() - a.x(), b.y() - a.y());
    }
    return -1.0;
}

bool isConvex(const QPolygonF &polygon, double tolerance)
{
    const int n = int(polygon.size());
    for (int i = 0; i < n; ++i) {
        const QPointF a = polygon[i], b = polygon[(i + 1) % n], c = polygon[(i + 2) % n];
        const QPointF e = b - a, f = c - a;
        const double length = std::hypot(e.x(), e.y());
        if (length > 0 && (e.x() * f.y() - e.y() * f.x()) / length < -tolerance)
            return false;
    }
    return true;
}

QPolygonF indexed(const QPolygonF &polygon, const QVector<int> &indices)
{
    QPolygonF result;
    for (const int i : indices)
        result.append(polygon[i]);
    return result;
}

QVector<QPolygonF> glyph(char32_t character, double tolerance = 0.002)
{
    static callipack::geometry::GlyphProvider provider;
    QString error;
    const auto outline = provider.outline(QStringLiteral("DejaVu Serif"), character, &error);
    if (!outline)
        qFatal("%s", qPrintable(error));
    return callipack::geometry::flattenPath(outline->path, tolerance);
}

QVector<QPolygonF> transformed(const QVector<QPolygonF> &contours, double scale, QPointF offset)
{
    QVector<QPolygonF> result;
    for (const QPolygonF &contour : contours) {
        QPolygonF c;
        for (const QPointF &p : contour)
            c.append(p * scale + offset);
        result.append(c);
    }
    return result;
}

QPainterPath pathOf(const QVector<QPolygonF> &contours)
{
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    for (const QPolygonF &contour : contours) {
        path.addPolygon(contour);
        path.closeSubpath();
    }
    return path;
}

bool sameOutput(const WarpOutput &a, const WarpOutput &b)
{
    return a.outline == b.outline && a.sourcePoints == b.sourcePoints
        && a.warpedPoints == b.warpedPoints && a.warpedArea == b.warpedArea
        && a.regionArea == b.regionArea && a.folded == b.folded;
}

bool allFinite(const WarpOutput &output)
{
    for (const QPolygonF &contour : output.outline)
        if (!isFinite(contour))
            return false;
    return isFinite(output.warpedPoints) && std::isfinite(output.warpedArea);
}

/// Residual of the best fit w ≈ s·v + t (no rotation), relative: how far a warp is from a plain
/// scaling of the glyph. Used to pick a good-looking shift for the picture.
double similarityResidual(const WarpOutput &output)
{
    const int m = int(output.sourcePoints.size());
    QPointF cv, cw;
    for (int i = 0; i < m; ++i) {
        cv += output.sourcePoints[i] / m;
        cw += output.warpedPoints[i] / m;
    }
    double vv = 0, vw = 0, ww = 0;
    for (int i = 0; i < m; ++i) {
        const QPointF v = output.sourcePoints[i] - cv, w = output.warpedPoints[i] - cw;
        vv += QPointF::dotProduct(v, v);
        vw += QPointF::dotProduct(v, w);
        ww += QPointF::dotProduct(w, w);
    }
    if (vw <= 0.0) // s < 0: a half turn, not a scaling
        return 1.0;
    return (ww - vw * vw / vv) / ww;
}

} // namespace

class TestWarpMeanValue : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void isLoadedFromTheBuildTree();
    void declaresItsParameters();

    void sampleByArcLengthSpacesEvenly_data();
    void sampleByArcLengthSpacesEvenly();
    void matchPointsAreProportionalToContourLength();
    void densifiedSplitsLongEdges();

    void partitionIsConvexAndComplete_data();
    void partitionIsConvexAndComplete();
    void fallbackPartitionsAreConvexAndComplete_data();
    void fallbackPartitionsAreConvexAndComplete();
    void partitionOfCrossingPolygonIsWhole();
    void convexHullIsPositive();

    void meanValueCoordinatesAgreeWithCgal_data();
    void meanValueCoordinatesAgreeWithCgal();
    void meanValueKernelsAgree();

    void identityWhenRegionIsTheHull_data();
    void identityWhenRegionIsTheHull();
    void scaledRegionScalesTheGlyph_data();
    void scaledRegionScalesTheGlyph();
    void hullPiecesTileTheHull();
    void warpMatchesCgalMeanValueMap();
    void smoothingRoundsKinksOnly();
    void areaMomentsOfARectangle();
    void momentFitOfEqualShapesIsTheTurn();
    void radialCorrespondenceLiesOnTheHullInOrder();
    void radialCorrespondenceRefusesACentreOutside();
    void fittedIsTheIdentityWhenRegionIsTheHull();
    void fittedKeepsTheGlyphsProportions();
    void fittedStaysInsideTheRegion();
    void thinnedScoringKeepsWhatTheMatcherSees();
    void thinnedMatchPointsAreEveryOtherOne();
    void regionPartsAreSharedOnlyByTheSameRegion();
    void inscribedCopyIsTheGlyphUnwarpedInside();
    void inscribedCopyFindsTheLargestPlace();
    void warpStaysInsideTheRegion_data();
    void warpStaysInsideTheRegion();
    void matchPointsLieOnTheOutline();
    void foldedWhenAPieceCollapses();
    void foldedForACrossingRegion();
    void degenerateInputThrows_data();
    void degenerateInputThrows();
    void refusesBadParameters_data();
    void refusesBadParameters();
    void shiftOutOfRangeThrows();
    void warpIsThreadSafe_data();
    void warpIsThreadSafe();
    void writesPicture();

private:
    static void verifyPartition(const QPolygonF &polygon, const ConvexPartition &partition);
    std::unique_ptr<WarpPlan> plan(const WarpInput &input, const QVariantMap &parameters = {}) const;

    PluginRegistry m_registry;
    callipack::stages::Warper *m_warper = nullptr;
};

void TestWarpMeanValue::initTestCase()
{
    m_registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
    const PluginInfo *info = m_registry.info(QStringLiteral("warp-meanvalue"));
    QVERIFY2(info, CALLIPACK_BUILT_PLUGIN_DIR);
    QVERIFY2(info->status == PluginInfo::Status::Loaded, qPrintable(info->error));
    m_warper = m_registry.warper(QStringLiteral("warp-meanvalue"));
    QVERIFY(m_warper);
}

std::unique_ptr<WarpPlan> TestWarpMeanValue::plan(const WarpInput &input,
                                                  const QVariantMap &parameters) const
{
    // As the application does: the schema's defaults overridden by the given values. Most cases
    // check the paper's map (§3.3), so the correspondence is the arc-length one unless given.
    QVariantMap given = parameters;
    if (!given.contains(QStringLiteral("correspondence")))
        given.insert(QStringLiteral("correspondence"), QStringLiteral("arclength"));
    QString error;
    const auto resolved =
        m_registry.info(QStringLiteral("warp-meanvalue"))->parameters.resolve(given, &error);
    if (!resolved)
        qFatal("parameters refused: %s", qPrintable(error));
    return m_warper->plan(input, *resolved);
}

void TestWarpMeanValue::isLoadedFromTheBuildTree()
{
    const PluginInfo *info = m_registry.info(QStringLiteral("warp-meanvalue"));
    QCOMPARE(info->path, QFileInfo(QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR "/warp-meanvalue.so"))
                             .canonicalFilePath());
    QCOMPARE(info->stage, std::optional(callipack::plugins::Stage::Warper));
    QCOMPARE(info->iid, QStringLiteral(CALLIPACK_WARPER_IID));
    QCOMPARE(info->licence, QStringLiteral("GPL-3.0-or-later"));
    QVERIFY(m_registry.loadedIds(callipack::plugins::Stage::Warper)
                .contains(QStringLiteral("warp-meanvalue")));
}

void TestWarpMeanValue::declaresItsParameters()
{
    const callipack::stages::ParameterSchema &schema =
        m_registry.info(QStringLiteral("warp-meanvalue"))->parameters;
    QVERIFY(!schema.find(QStringLiteral("samples"))); // n comes with the WarpInput
    const ParameterSpec *matchPoints = schema.find(QStringLiteral("matchPoints"));
    QVERIFY(matchPoints);
    QCOMPARE(matchPoints->type, ParameterSpec::Type::Int);
    QCOMPARE(matchPoints->defaultValue, QVariant(100));
    const ParameterSpec *maxEdge = schema.find(QStringLiteral("maxEdge"));
    QVERIFY(maxEdge);
    QCOMPARE(maxEdge->type, ParameterSpec::Type::Double);
    QCOMPARE(maxEdge->defaultValue, QVariant(0.02));
    const ParameterSpec *smoothing = schema.find(QStringLiteral("smoothing"));
    QVERIFY(smoothing);
    QCOMPARE(smoothing->type, ParameterSpec::Type::Double);
    QCOMPARE(smoothing->defaultValue, QVariant(0.0)); // the paper's piecewise map by default

    const QString mismatch = callipack::testing::schemaMatchesSource(
        m_registry, QStringLiteral("warp-meanvalue"), QStringLiteral(CALLIPACK_WARP_MEANVALUE_JSON));
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
}

void TestWarpMeanValue::sampleByArcLengthSpacesEvenly_data()
{
    QTest::addColumn<QPolygonF>("polygon");
    QTest::addColumn<int>("count");
    QTest::addColumn<int>("start");
    QTest::newRow("unit square, one sample per corner") << rectangle(0, 0, 1, 1) << 4 << 0;
    QTest::newRow("unit square, 10 samples") << rectangle(0, 0, 1, 1) << 10 << 0;
    QTest::newRow("thin rectangle, 100 samples") << rectangle(5, 5, 300, 2) << 100 << 2;
    QTest::newRow("triangle, 7 samples from vertex 1")
        << QPolygonF({QPointF(0, 0), QPointF(3, 0), QPointF(0, 4)}) << 7 << 1;
    QTest::newRow("duplicate and collinear vertices")
        << QPolygonF({QPointF(0, 0), QPointF(0, 0), QPointF(5, 0), QPointF(10, 0),
                      QPointF(10, 10), QPointF(10, 10), QPointF(0, 10)})
        << 25 << 0;
    QTest::newRow("ellipse, 100 samples") << ellipse(QPointF(0, 0), 3, 1, 37) << 100 << 5;
    QTest::newRow("bean, 3 samples") << bean() << 3 << 0;
}

void TestWarpMeanValue::sampleByArcLengthSpacesEvenly()
{
    QFETCH(QPolygonF, polygon);
    QFETCH(int, count);
    QFETCH(int, start);
    const QPolygonF samples = sampleByArcLength(polygon, count, start);
    QCOMPARE(int(samples.size()), count);
    QCOMPARE(samples.first(), polygon[start]);
    const double length = perimeter(polygon);
    const double step = length / count;
    const double tolerance = 1e-9 * length;
    double previous = -step;
    for (int j = 0; j < count; ++j) {
        const double s = arcPosition(polygon, start, samples[j], tolerance);
        QVERIFY2(s >= 0, qPrintable(QStringLiteral("sample %1 is off the outline").arg(j)));
        QVERIFY2(std::abs(s - previous - step) <= 1e-9 * length,
                 qPrintable(QStringLiteral("gap before sample %1: %2, not %3")
                                .arg(j).arg(s - previous).arg(step)));
        previous = s;
    }
    // Closing: the last sample is one step before the first.
    QVERIFY(std::abs(length - previous - step) <= 1e-9 * length);
}

void TestWarpMeanValue::matchPointsAreProportionalToContourLength()
{
    // Perimeters 120 and 40: 3 : 1.
    const QVector<QPolygonF> contours = {rectangle(0, 0, 30, 30), rectangle(100, 0, 10, 10)};
    const QPolygonF points = pointsAlongContours(contours, 100);
    QCOMPARE(points.size(), 100);
    int first = 0, second = 0;
    for (const QPointF &p : points) {
        if (boundaryDistance(contours[0], p) < 1e-9)
            ++first;
        else if (boundaryDistance(contours[1], p) < 1e-9)
            ++second;
    }
    QCOMPARE(first, 75);
    QCOMPARE(second, 25);
    // Evenly spaced: 1.6 apart along the first square.
    const double a = arcPosition(contours[0], 0, points[0], 1e-9);
    const double b = arcPosition(contours[0], 0, points[1], 1e-9);
    QCOMPARE(b - a, 1.6);
}

void TestWarpMeanValue::densifiedSplitsLongEdges()
{
    const QVector<QPolygonF> contours = {QPolygonF({QPointF(0, 0), QPointF(10, 0), QPointF(10, 1)})};
    const QVector<QPolygonF> dense = densified(contours, 1.0);
    QCOMPARE(dense.size(), 1);
    const QPolygonF &d = dense.first();
    for (int i = 0; i < int(d.size()); ++i) {
        const QPointF e = d[(i + 1) % d.size()] - d[i];
        QVERIFY(std::hypot(e.x(), e.y()) <= 1.0 + 1e-12);
    }
    for (const QPointF &p : contours.first())
        QVERIFY(d.contains(p));
    QCOMPARE(perimeter(d), perimeter(contours.first()));
}

void TestWarpMeanValue::partitionIsConvexAndComplete_data()
{
    QTest::addColumn<QPolygonF>("polygon");
    QTest::addColumn<int>("maxPieces"); // 0: any number
    QTest::newRow("convex hexagon") << ellipse(QPointF(0, 0), 50, 50, 6) << 1;
    QTest::newRow("ellipse samples") << sampleByArcLength(ellipse(QPointF(0, 0), 80, 30, 64), 100)
                                     << 1;
    QTest::newRow("rectangle samples (collinear runs)")
        << sampleByArcLength(rectangle(0, 0, 200, 50), 100) << 1;
    QTest::newRow("L corners") << lShape() << 2;
    QTest::newRow("L samples (collinear runs)") << sampleByArcLength(lShape(), 100) << 3;
    QPolygonF duplicates = lShape();
    duplicates.insert(3, duplicates[3]);
    duplicates.insert(1, duplicates[1]);
    duplicates.insert(1, duplicates[1]);
    duplicates.append(duplicates.first());
    QTest::newRow("L with duplicate vertices") << duplicates << 2;
    QTest::newRow("comb samples") << sampleByArcLength(comb(), 100) << 0;
    QTest::newRow("bean samples") << sampleByArcLength(bean(), 100) << 0;
    QTest::newRow("bean samples, n = 20") << sampleByArcLength(bean(), 20) << 0;
}

void TestWarpMeanValue::partitionIsConvexAndComplete()
{
    QFETCH(QPolygonF, polygon);
    QFETCH(int, maxPieces);
    const ConvexPartition partition = convexPartition(polygon);
    QCOMPARE(partition.method, ConvexPartition::Method::Greene); // no fallback needed
    if (maxPieces > 0)
        QVERIFY2(int(partition.pieces.size()) <= maxPieces,
                 qPrintable(QStringLiteral("%1 pieces").arg(partition.pieces.size())));
    verifyPartition(polygon, partition);
}

void TestWarpMeanValue::fallbackPartitionsAreConvexAndComplete_data()
{
    QTest::addColumn<QPolygonF>("polygon");
    QTest::addColumn<int>("method");
    for (const auto method : {ConvexPartition::Method::HertelMehlhorn, ConvexPartition::Method::EarClipping}) {
        const char *name = methodName(method);
        QTest::addRow("%s: L corners", name) << lShape() << int(method);
        QTest::addRow("%s: L samples", name) << sampleByArcLength(lShape(), 100) << int(method);
        QTest::addRow("%s: comb samples", name) << sampleByArcLength(comb(), 100) << int(method);
        QTest::addRow("%s: bean samples", name) << sampleByArcLength(bean(), 100) << int(method);
        QTest::addRow("%s: ellipse samples", name)
            << sampleByArcLength(ellipse(QPointF(0, 0), 80, 30, 64), 100) << int(method);
    }
}

void TestWarpMeanValue::fallbackPartitionsAreConvexAndComplete()
{
    QFETCH(QPolygonF, polygon);
    QFETCH(int, method);
    const ConvexPartition partition =
        convexPartition(polygon, -1.0, ConvexPartition::Method(method));
    QCOMPARE(int(partition.method), method);
    verifyPartition(polygon, partition);
}

void TestWarpMeanValue::verifyPartition(const QPolygonF &polygon, const ConvexPartition &partition)
{
    const int n = int(polygon.size());
    const double size = diagonal(polygon);
    QVector<int> uses(n, 0);   // how often each vertex is a corner of a piece
    QVector<int> edges(n, 0);  // how often each boundary edge i → i+1 is a piece's edge
    double area = 0.0;
    for (const QVector<int> &piece : partition.pieces) {
        QVERIFY(piece.size() >= 2);
        for (int i = 0; i + 1 < int(piece.size()); ++i)
            QVERIFY2(piece[i] < piece[i + 1], "indices increase around a piece");
        for (int i = 0; i < int(piece.size()); ++i) {
            ++uses[piece[i]];
            if (piece[(i + 1) % piece.size()] == (piece[i] + 1) % n)
                ++edges[piece[i]];
        }
        const QPolygonF corners = indexed(polygon, piece);
        QVERIFY2(isConvex(corners, 1e-9 * size), "a piece is not convex");
        area += callipack::geometry::signedArea(corners);
    }
    for (int i = 0; i < n; ++i) {
        QVERIFY2(uses[i] >= 1, qPrintable(QStringLiteral("vertex %1 is in no piece").arg(i)));
        QVERIFY2(edges[i] == 1, qPrintable(QStringLiteral("edge %1 is in %2 pieces").arg(i).arg(edges[i])));
    }
    QVERIFY(std::abs(area - callipack::geometry::signedArea(polygon)) <= 1e-9 * size * size);
}

void TestWarpMeanValue::partitionOfCrossingPolygonIsWhole()
{
    const QPolygonF eight = figureEight();
    QVERIFY(!isSimple(eight));
    const ConvexPartition partition = convexPartition(eight);
    QCOMPARE(partition.method, ConvexPartition::Method::Whole);
    QCOMPARE(partition.pieces.size(), 1);
    QCOMPARE(partition.pieces.first().size(), eight.size());
}

void TestWarpMeanValue::convexHullIsPositive()
{
    const QPolygonF hull = convexHull(glyph(U'a'));
    QVERIFY(hull.size() >= 5);
    QVERIFY(callipack::geometry::signedArea(hull) > 0.0);
    QVERIFY(isConvex(hull, 0.0));
    for (const QPolygonF &contour : glyph(U'a'))
        for (const QPointF &p : contour)
            QVERIFY(hull.containsPoint(p, Qt::OddEvenFill) || boundaryDistance(hull, p) < 1e-12);
}

void TestWarpMeanValue::meanValueCoordinatesAgreeWithCgal_data()
{
    QTest::addColumn<QPolygonF>("polygon");
    QTest::newRow("triangle") << positive(QPolygonF({QPointF(0, 0), QPointF(4, 1), QPointF(1, 3)}));
    QTest::newRow("convex pentagon") << ellipse(QPointF(1, 2), 3, 2, 5, 0.3);
    QTest::newRow("ellipse samples") << sampleByArcLength(ellipse(QPointF(0, 0), 0.4, 0.3, 40), 100);
    QTest::newRow("square samples (collinear)") << sampleByArcLength(rectangle(0, 0, 1, 1), 40);
    QTest::newRow("L, not convex") << lShape();
    QTest::newRow("bean, not convex") << sampleByArcLength(bean(), 60);
}

void TestWarpMeanValue::meanValueCoordinatesAgreeWithCgal()
{
    QFETCH(QPolygonF, polygon);
    std::mt19937 random(20070528);
    const QRectF box = polygon.boundingRect();
    std::uniform_real_distribution<double> x(box.left(), box.right()), y(box.top(), box.bottom());
    QVector<QPointF> queries;
    while (queries.size() < 200) {
        const QPointF p(x(random), y(random));
        if (polygon.containsPoint(p, Qt::OddEvenFill))
            queries.append(p);
    }
    queries.append(polygon[2]);                          // a vertex
    queries.append((polygon[0] + polygon[1]) / 2.0);     // an edge
    for (const QPointF &p : queries) {
        const QVector<double> own = meanValueCoordinates(polygon, p);
        const QVector<double> cgal = cgalMeanValueCoordinates(polygon, p);
        QCOMPARE(own.size(), polygon.size());
        QCOMPARE(cgal.size(), polygon.size());
        QPointF reproduced;
        for (int i = 0; i < int(own.size()); ++i) {
            QVERIFY2(std::abs(own[i] - cgal[i]) <= 1e-9,
                     qPrintable(QStringLiteral("λ_%1 at (%2, %3): %4, CGAL %5")
                                    .arg(i).arg(p.x()).arg(p.y()).arg(own[i]).arg(cgal[i])));
            reproduced += own[i] * polygon[i];
        }
        // Linear precision: Σ λ_i v_i = p.
        QVERIFY(std::hypot(reproduced.x() - p.x(), reproduced.y() - p.y()) <= 1e-9 * diagonal(polygon));
    }
}

void TestWarpMeanValue::meanValueKernelsAgree()
{
    // The fitted warp's kernel (mean_value_kernel.h) maps a point of a convex piece by its mean
    // value coordinates (meanValueCoordinates(), itself held to CGAL's above; CGAL's own give NaN
    // for some of these 100-corner pieces), and its SSE2 and AVX2 builds give the same bits;
    // on a corner or an edge it declines (the caller maps such points linearly).
    std::mt19937 random(20261225);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const bool avx2 = meanValueKernelAvailable(MeanValueKernel::Avx2);
    if (!avx2)
        qInfo("no AVX2 here: only the portable kernel is checked");
    int compared = 0;
    for (const int size : {3, 4, 7, 16, 41, 100}) {
        // A convex piece: corners on an ellipse at sorted random angles; its image any polygon.
        std::vector<double> angles(static_cast<size_t>(size));
        for (double &a : angles)
            a = 2.0 * M_PI * unit(random);
        std::sort(angles.begin(), angles.end());
        QPolygonF piece;
        std::vector<double> hx, hy, qx, qy;
        for (const double a : angles) {
            piece.append(QPointF(50.0 + 40.0 * std::cos(a), 30.0 + 25.0 * std::sin(a)));
            hx.push_back(piece.last().x());
            hy.push_back(piece.last().y());
            qx.push_back(200.0 * unit(random));
            qy.push_back(200.0 * unit(random));
        }
        if (QLineF(piece.first(), piece.last()).length() < 1e-3 || std::adjacent_find(angles.begin(), angles.end()) != angles.end())
            continue; // coincident corners: not a polygon
        std::vector<double> scratch(static_cast<size_t>(5 * (size + 1))), other(scratch.size());
        const QRectF box = piece.boundingRect();
        int inside = 0;
        for (int tries = 0; inside < 100 && tries < 10000; ++tries) {
            const QPointF p(box.left() + box.width() * unit(random), box.top() + box.height() * unit(random));
            if (!piece.containsPoint(p, Qt::OddEvenFill))
                continue;
            ++inside;
            double out[2] = {0.0, 0.0};
            QVERIFY(meanValueInPiece(MeanValueKernel::Portable, hx.data(), hy.data(), qx.data(), qy.data(), size,
                                     p.x(), p.y(), 1e-9, false, scratch.data(), out));
            const QVector<double> lambda = meanValueCoordinates(piece, p);
            QCOMPARE(lambda.size(), size);
            double ex = 0.0, ey = 0.0;
            for (int i = 0; i < size; ++i) {
                ex += lambda[i] * qx[size_t(i)];
                ey += lambda[i] * qy[size_t(i)];
            }
            QVERIFY2(std::abs(out[0] - ex) < 1e-7 && std::abs(out[1] - ey) < 1e-7,
                     qPrintable(QStringLiteral("%1 corners: (%2, %3) against (%4, %5)")
                                    .arg(size).arg(out[0], 0, 'g', 17).arg(out[1], 0, 'g', 17)
                                    .arg(ex, 0, 'g', 17).arg(ey, 0, 'g', 17)));
            if (avx2) {
                double wide[2] = {0.0, 0.0};
                QVERIFY(meanValueInPiece(MeanValueKernel::Avx2, hx.data(), hy.data(), qx.data(), qy.data(), size,
                                         p.x(), p.y(), 1e-9, false, other.data(), wide));
                QVERIFY2(std::memcmp(out, wide, sizeof out) == 0,
                         qPrintable(QStringLiteral("%1 corners: AVX2 (%2, %3), SSE2 (%4, %5)")
                                        .arg(size).arg(wide[0], 0, 'g', 17).arg(wide[1], 0, 'g', 17)
                                        .arg(out[0], 0, 'g', 17).arg(out[1], 0, 'g', 17)));
                ++compared;
            }
        }
        QCOMPARE(inside, 100);
        // On a corner and on an edge between two corners: declined by both.
        for (const QPointF &p : {piece[1], (piece[0] + piece[1]) / 2.0})
            for (const MeanValueKernel kernel : {MeanValueKernel::Portable, MeanValueKernel::Avx2}) {
                double out[2];
                QVERIFY(!meanValueInPiece(kernel, hx.data(), hy.data(), qx.data(), qy.data(), size, p.x(), p.y(),
                                          1e-9, false, scratch.data(), out));
            }
    }
    QVERIFY(!avx2 || compared >= 500);
}

void TestWarpMeanValue::identityWhenRegionIsTheHull_data()
{
    QTest::addColumn<QPolygonF>("shape");
    QTest::addColumn<int>("samples");
    QTest::newRow("hexagon") << ellipse(QPointF(40, 50), 30, 30, 6, 0.1) << 100;
    QTest::newRow("ellipse, 64 vertices") << ellipse(QPointF(100, 80), 90, 40, 64) << 100;
    QTest::newRow("ellipse, 7 samples") << ellipse(QPointF(100, 80), 90, 40, 64) << 7;
    QTest::newRow("rectangle with collinear vertices")
        << positive(QPolygonF({QPointF(0, 0), QPointF(50, 0), QPointF(100, 0), QPointF(100, 30),
                               QPointF(0, 30)}))
        << 100;
    QTest::newRow("glyph-sized triangle (em units)")
        << positive(QPolygonF({QPointF(0.1, 0), QPointF(0.6, 0.05), QPointF(0.3, 0.7)})) << 50;
}

void TestWarpMeanValue::identityWhenRegionIsTheHull()
{
    QFETCH(QPolygonF, shape);
    QFETCH(int, samples);
    // The region must have 1 px² at least: em-sized shapes are scaled up, both alike.
    const double scale = callipack::geometry::signedArea(shape) < 1.0 ? 100.0 : 1.0;
    QPolygonF scaled;
    for (const QPointF &p : shape)
        scaled.append(p * scale);
    WarpInput input{{scaled}, scaled, samples, {}};
    const auto warpPlan = plan(input, {{QStringLiteral("maxEdge"), 1.0}}); // no extra vertices
    const WarpOutput out = warpPlan->warp(0);
    const double tolerance = 1e-6 * diagonal(scaled);
    QCOMPARE(out.outline.size(), 1);
    QCOMPARE(out.outline.first().size(), scaled.size());
    for (int i = 0; i < int(scaled.size()); ++i)
        QVERIFY2(std::hypot(out.outline[0][i].x() - scaled[i].x(),
                            out.outline[0][i].y() - scaled[i].y()) <= tolerance,
                 qPrintable(QStringLiteral("vertex %1 moved").arg(i)));
    QCOMPARE(out.sourcePoints.size(), 100);
    for (int i = 0; i < int(out.sourcePoints.size()); ++i)
        QVERIFY(std::hypot(out.warpedPoints[i].x() - out.sourcePoints[i].x(),
                           out.warpedPoints[i].y() - out.sourcePoints[i].y()) <= tolerance);
    QVERIFY(!out.folded);
    QVERIFY(std::abs(out.warpedArea - out.regionArea) <= 1e-6 * out.regionArea);
}

void TestWarpMeanValue::scaledRegionScalesTheGlyph_data()
{
    QTest::addColumn<double>("scale");
    QTest::addColumn<QPointF>("offset");
    QTest::newRow("×2.5 and moved") << 2.5 << QPointF(50, 30);
    QTest::newRow("×0.2 and moved far") << 0.2 << QPointF(-1000, 4000);
    QTest::newRow("moved only") << 1.0 << QPointF(7.25, -3.5);
}

void TestWarpMeanValue::scaledRegionScalesTheGlyph()
{
    QFETCH(double, scale);
    QFETCH(QPointF, offset);
    // A real glyph, at 100 units per em, warped into its own hull (the identity) and into the
    // hull scaled and moved: the second is the first scaled and moved.
    const QVector<QPolygonF> a = transformed(glyph(U'a'), 100.0, QPointF(0, 0));
    const QPolygonF hull = convexHull(a);
    QPolygonF region;
    for (const QPointF &p : hull)
        region.append(p * scale + offset);
    const auto identity = plan({a, hull, 100, {}});
    const auto moved = plan({a, region, 100, {}});
    for (const int k : {0, 13, 50, 99}) {
        const WarpOutput reference = identity->warp(k);
        const WarpOutput out = moved->warp(k);
        const double tolerance = 1e-6 * diagonal(region);
        QCOMPARE(out.outline.size(), reference.outline.size());
        for (int c = 0; c < int(out.outline.size()); ++c) {
            QCOMPARE(out.outline[c].size(), reference.outline[c].size());
            for (int i = 0; i < int(out.outline[c].size()); ++i) {
                const QPointF expected = reference.outline[c][i] * scale + offset;
                QVERIFY2(std::hypot(out.outline[c][i].x() - expected.x(),
                                    out.outline[c][i].y() - expected.y()) <= tolerance,
                         qPrintable(QStringLiteral("shift %1, contour %2, vertex %3")
                                        .arg(k).arg(c).arg(i)));
            }
        }
        QCOMPARE(out.sourcePoints, reference.sourcePoints);
        QVERIFY(std::abs(out.warpedArea - reference.warpedArea * scale * scale)
                <= 1e-6 * out.warpedArea);
        QCOMPARE(out.folded, reference.folded);
    }
    // Shift 0 of the identity is the identity, densified: the ink is the glyph's own.
    const WarpOutput same = identity->warp(0);
    QVERIFY(!same.folded);
    double ink = 0.0;
    const QVector<int> depths = callipack::geometry::nestingDepths(a);
    for (int c = 0; c < int(a.size()); ++c)
        ink += (depths[c] % 2 ? -1.0 : 1.0) * std::abs(callipack::geometry::signedArea(a[c]));
    QVERIFY(std::abs(same.warpedArea - ink) <= 1e-6 * ink);
    for (int i = 0; i < int(same.sourcePoints.size()); ++i)
        QVERIFY(QLineF(same.sourcePoints[i], same.warpedPoints[i]).length() <= 1e-6 * diagonal(hull));
}

void TestWarpMeanValue::hullPiecesTileTheHull()
{
    const MeanValueWarpPlan warpPlan({glyph(U'a'), sampleByArcLength(lShape(120), 300), 100, {}}, {});
    QCOMPARE(warpPlan.partition().method, ConvexPartition::Method::Greene);
    QVERIFY(warpPlan.partition().pieces.size() >= 2);
    const double hullArea = callipack::geometry::signedArea(warpPlan.hullSamples());
    for (int k = 0; k < warpPlan.shiftCount(); k += 7) {
        double sum = 0.0;
        for (int p = 0; p < int(warpPlan.partition().pieces.size()); ++p) {
            const QPolygonF piece = warpPlan.hullPiece(p, k);
            QVERIFY(isConvex(piece, 1e-12));
            sum += callipack::geometry::signedArea(piece);
        }
        QVERIFY(std::abs(sum - hullArea) <= 1e-9 * hullArea);
    }
}

void TestWarpMeanValue::warpMatchesCgalMeanValueMap()
{
    // The plan's precomputed weights against CGAL's coordinates in the piece the point is in.
    const MeanValueWarpPlan warpPlan({glyph(U'a'), bean(), 100, {}}, {});
    const int pieces = int(warpPlan.partition().pieces.size());
    QVERIFY(pieces >= 2);
    const double tolerance = 1e-7 * diagonal(bean());
    int checked = 0;
    for (const int k : {0, 21, 64}) {
        const WarpOutput out = warpPlan.warp(k);
        for (int i = 0; i < int(out.sourcePoints.size()); ++i) {
            const QPointF v = out.sourcePoints[i];
            for (int p = 0; p < pieces; ++p) {
                const QPolygonF hullPiece = warpPlan.hullPiece(p, k);
                if (!hullPiece.containsPoint(v, Qt::OddEvenFill) || boundaryDistance(hullPiece, v) < 1e-6)
                    continue;
                const QVector<double> lambda = cgalMeanValueCoordinates(hullPiece, v);
                const QPolygonF regionPiece = warpPlan.regionPiece(p);
                QPointF expected;
                for (int j = 0; j < int(lambda.size()); ++j)
                    expected += lambda[j] * regionPiece[j];
                QVERIFY2(QLineF(expected, out.warpedPoints[i]).length() <= tolerance,
                         qPrintable(QStringLiteral("shift %1, point %2: %3 from CGAL's")
                                        .arg(k).arg(i)
                                        .arg(QLineF(expected, out.warpedPoints[i]).length())));
                ++checked;
            }
        }
    }
    QVERIFY2(checked > 200, qPrintable(QString::number(checked)));
}

namespace {
/// Σ |turning angle| over every vertex of every contour: a kink adds its whole angle.
double totalTurning(const QVector<QPolygonF> &contours)
{
    double total = 0.0;
    for (const QPolygonF &c : contours)
        for (int i = 0, n = int(c.size()); i < n; ++i) {
            const QPointF a = c[(i + n - 1) % n], b = c[i], d = c[(i + 1) % n];
            const double t1 = std::atan2(b.y() - a.y(), b.x() - a.x());
            const double t2 = std::atan2(d.y() - b.y(), d.x() - b.x());
            total += std::abs(std::remainder(t2 - t1, 2.0 * M_PI));
        }
    return total;
}
} // namespace

void TestWarpMeanValue::smoothingRoundsKinksOnly()
{
    // Identity stays identity: a zero displacement smooths to zero.
    {
        const QPolygonF shape = ellipse(QPointF(100, 80), 90, 40, 64);
        const auto warpPlan = plan({{shape}, shape, 100, {}}, {{QStringLiteral("maxEdge"), 1.0},
                                                          {QStringLiteral("smoothing"), 0.05}});
        const WarpOutput out = warpPlan->warp(0);
        for (int i = 0; i < int(shape.size()); ++i)
            QVERIFY(QLineF(out.outline[0][i], shape[i]).length() <= 1e-6 * diagonal(shape));
    }
    // Into an L, whose partition has diagonals: the drawn outline turns less in total (the
    // kinks are rounded), moves only a little, and the match points, which the energy reads,
    // are the paper's map unchanged.
    const QVector<QPolygonF> a = glyph(U'a');
    const QPolygonF region = sampleByArcLength(lShape(250, QPointF(20, 20)), 200);
    const auto sharp = plan({a, region, 100, {}});
    const auto smooth = plan({a, region, 100, {}}, {{QStringLiteral("smoothing"), 0.03}});
    QVERIFY(MeanValueWarpPlan({a, region, 100, {}}, {}).partition().pieces.size() >= 2);
    int rounder = 0, shifts = 0;
    for (int k = 0; k < sharp->shiftCount(); k += 10, ++shifts) {
        const WarpOutput s0 = sharp->warp(k);
        const WarpOutput s1 = smooth->warp(k);
        QCOMPARE(s1.warpedPoints, s0.warpedPoints);
        QCOMPARE(s1.outline.size(), s0.outline.size());
        double moved = 0.0;
        for (int c = 0; c < int(s0.outline.size()); ++c)
            for (int i = 0; i < int(s0.outline[c].size()); ++i)
                moved = std::max(moved, QLineF(s0.outline[c][i], s1.outline[c][i]).length());
        QVERIFY2(moved <= 0.05 * diagonal(region), qPrintable(QString::number(moved)));
        rounder += totalTurning(s1.outline) < totalTurning(s0.outline);
    }
    QVERIFY2(rounder == shifts, qPrintable(QStringLiteral("%1 of %2").arg(rounder).arg(shifts)));
}

void TestWarpMeanValue::areaMomentsOfARectangle()
{
    // 4 × 2 rectangle at (1, 3): area 8, centroid (3, 4), variances w²/12 and h²/12.
    const AreaMoments m = areaMoments(QPolygonF({{1, 3}, {5, 3}, {5, 5}, {1, 5}}));
    QCOMPARE(m.area, 8.0);
    QCOMPARE(m.cx, 3.0);
    QCOMPARE(m.cy, 4.0);
    QVERIFY(std::abs(m.xx - 16.0 / 12.0) < 1e-12);
    QVERIFY(std::abs(m.yy - 4.0 / 12.0) < 1e-12);
    QVERIFY(std::abs(m.xy) < 1e-12);
}

void TestWarpMeanValue::momentFitOfEqualShapesIsTheTurn()
{
    const QPolygonF e = ellipse({10, 20}, 30, 12, 64);
    const AreaMoments m = areaMoments(e);
    const AffineFit identity = momentFit(m, m, 0.0, 1.0);
    for (const QPointF &p : e)
        QVERIFY(QLineF(identity.map(p), p).length() < 1e-9);
    // A disc turned by θ is the same disc: the fit is the rotation about its centre.
    const QPolygonF disc = ellipse({0, 0}, 10, 10, 256);
    const AreaMoments d = areaMoments(disc);
    const AffineFit turned = momentFit(d, d, 0.5, 1.0);
    const QPointF q = turned.map(QPointF(10, 0));
    QVERIFY(QLineF(q, QPointF(10 * std::cos(0.5), 10 * std::sin(0.5))).length() < 1e-3);
    QVERIFY(QLineF(turned.unmap(q), QPointF(10, 0)).length() < 1e-9);
    // A 3:1 region for a round glyph with maxStretch 1: a similarity (equal singular values).
    const AffineFit similar = momentFit(d, areaMoments(ellipse({0, 0}, 30, 10, 256)), 0.0, 1.0);
    QVERIFY(std::abs(similar.m00 - similar.m11) < 1e-9 && std::abs(similar.m01) < 1e-9);
}

void TestWarpMeanValue::radialCorrespondenceLiesOnTheHullInOrder()
{
    const QPolygonF hull = convexHull({ellipse({0, 0}, 20, 30, 40)});
    const QPolygonF region = sampleByArcLength(lShape(200), 100);
    const AffineFit fit = momentFit(areaMoments(hull), areaMoments(region), 0.0, 1.0);
    QPolygonF points;
    const AreaMoments h = areaMoments(hull);
    QVERIFY(radialCorrespondence(hull, {h.cx, h.cy}, region, fit, &points));
    QCOMPARE(points.size(), region.size());
    double turned = 0.0;
    for (int j = 0; j < points.size(); ++j) {
        // On C's boundary: on one of its edges.
        double nearest = 1e300;
        for (int e = 0; e < hull.size(); ++e) {
            const QPointF a = hull[e], b = hull[(e + 1) % hull.size()];
            const QPointF d = b - a;
            const double t = std::clamp(QPointF::dotProduct(points[j] - a, d) / QPointF::dotProduct(d, d), 0.0, 1.0);
            nearest = std::min(nearest, QLineF(points[j], a + t * d).length());
        }
        QVERIFY2(nearest < 1e-9, qPrintable(QStringLiteral("point %1 is %2 off the hull").arg(j).arg(nearest)));
        // In C's cyclic order: the direction from the centre never turns back.
        const QPointF u = points[j] - QPointF(h.cx, h.cy), v = points[(j + 1) % points.size()] - QPointF(h.cx, h.cy);
        const double step = std::atan2(u.x() * v.y() - u.y() * v.x(), QPointF::dotProduct(u, v));
        QVERIFY2(step >= -1e-9, qPrintable(QStringLiteral("turns back at %1").arg(j)));
        turned += step;
    }
    QVERIFY(std::abs(turned - 2.0 * M_PI) < 1e-6);
}

void TestWarpMeanValue::radialCorrespondenceRefusesACentreOutside()
{
    const QPolygonF hull = convexHull({ellipse({0, 0}, 20, 30, 40)});
    const QPolygonF region = sampleByArcLength(lShape(200), 100);
    AffineFit far;
    far.toX = 5000.0; // the region's samples carried back land far from the hull: no winding
    QPolygonF points({{1, 2}});
    QVERIFY(!radialCorrespondence(hull, {0, 0}, region, far, &points));
    QCOMPARE(points.size(), 1); // untouched
}

void TestWarpMeanValue::fittedIsTheIdentityWhenRegionIsTheHull()
{
    QVector<QPolygonF> a = glyph(U'a');
    for (QPolygonF &c : a)
        c = QTransform::fromScale(400, 400).map(c); // pixels: regions need an area of 1 px²
    const QPolygonF hull = convexHull(a);
    std::unique_ptr<WarpPlan> warpPlan;
    try {
        warpPlan = plan({a, hull, 100, {}}, {{QStringLiteral("correspondence"), QStringLiteral("fitted")}});
    } catch (const StageError &e) {
        QFAIL(qPrintable(e.message()));
    }
    const WarpOutput out = warpPlan->warp(0);
    QVERIFY(!out.folded);
    // Shift 0 turns by 0, the moment fit is the identity, the region samples go back onto
    // themselves; points on C_i are found inside R_i on a raster (≤ 1/16 cell off).
    const double tolerance = 1e-3 * diagonal(hull);
    const QVector<QPolygonF> dense = densified(a, 0.02 * diagonal(hull));
    QCOMPARE(out.outline.size(), dense.size());
    for (int c = 0; c < dense.size(); ++c)
        for (int i = 0; i < dense[c].size(); ++i)
            QVERIFY2(QLineF(out.outline[c][i], dense[c][i]).length() <= tolerance,
                     qPrintable(QStringLiteral("contour %1 vertex %2 moved by %3").arg(c).arg(i).arg(QLineF(out.outline[c][i], dense[c][i]).length())));
}

void TestWarpMeanValue::fittedKeepsTheGlyphsProportions()
{
    // An "o" in a 3:1 ellipse: the paper's map stretches it to fill the ellipse; the fitted one
    // with maxStretch 1 keeps it much rounder, and inside the region.
    const QVector<QPolygonF> o = glyph(U'o');
    const QPolygonF region = ellipse({300, 200}, 150, 50, 200);
    auto aspect = [](const QVector<QPolygonF> &outline) {
        QRectF box;
        for (const QPolygonF &c : outline)
            box = box.united(c.boundingRect());
        return box.width() / box.height();
    };
    const QVector<QPolygonF> paper = plan({o, region, 100, {}})->warp(0).outline;
    const QVector<QPolygonF> fitted = plan({o, region, 100, {region}},
                                           {{QStringLiteral("correspondence"), QStringLiteral("fitted")}})->warp(0).outline;
    const double original = aspect(o);
    // The fit (a similarity of the ellipse's area) is taller than the ellipse: the "o" is
    // flattened where it meets the boundary, but far less stretched than by the paper's map.
    QVERIFY2(aspect(paper) > 2.5 * original, qPrintable(QString::number(aspect(paper) / original)));
    QVERIFY2(aspect(fitted) < 2.0 * original, qPrintable(QString::number(aspect(fitted) / original)));
    for (const QPolygonF &c : fitted)
        for (const QPointF &p : c)
            QVERIFY(region.containsPoint(p, Qt::OddEvenFill) || QLineF(p, QPointF(300, 200)).length() > 45.0);
}

void TestWarpMeanValue::fittedStaysInsideTheRegion()
{
    // The moment fit of an "m" sticks out of an L-shaped region; the blend stops at its boundary.
    const QPolygonF region = lShape(200);
    const auto warpPlan = plan({glyph(U'm'), region, 100, {region}},
                               {{QStringLiteral("correspondence"), QStringLiteral("fitted")}});
    // Turns up to 45° either way in steps of 360°/100: 0 … +12 and −12 … −1; then the
    // inscribed copy.
    QCOMPARE(warpPlan->shiftCount(), 26);
    QVERIFY_THROWS_EXCEPTION(StageError, warpPlan->warp(26));
    for (int k : {0, 3, 24}) {
        const WarpOutput out = warpPlan->warp(k);
        int total = 0;
        const int outside = outlinePointsOutside(out, region, &total);
        QVERIFY2(outside == 0, qPrintable(QStringLiteral("shift %1: %2 of %3 points outside").arg(k).arg(outside).arg(total)));
    }
}

void TestWarpMeanValue::regionPartsAreSharedOnlyByTheSameRegion()
{
    // Issue 16: what a plan takes from R_i alone (samples, convex partition, raster) is built
    // once and shared by the plans of the same region — a letter's candidates. A plan that
    // shares them warps exactly as one that built them, and a plan of another region (or
    // another sample count) never gets them.
    const QVariantMap fitted{{QStringLiteral("correspondence"), QStringLiteral("fitted")}};
    const QPolygonF l = lShape(200);
    for (int k = 0; k < 12; ++k) // other regions: L's parts are no longer kept
        plan({glyph(U'o'), ellipse(QPointF(100, 80), 50 + k, 60, 90), 100, {}}, fitted);
    auto outlines = [](const callipack::stages::WarpPlan &p) {
        QVector<QVector<QPolygonF>> out;
        for (int k = 0; k < p.shiftCount(); ++k)
            out.append(p.warp(k).outline);
        return out;
    };
    const QVector<QVector<QPolygonF>> built = outlines(*plan({glyph(U'a'), l, 100, {l}}, fitted));
    plan({glyph(U'b'), l, 100, {l}}, fitted); // another candidate of the same letter
    const QVector<QVector<QPolygonF>> shared = outlines(*plan({glyph(U'a'), l, 100, {l}}, fitted));
    QVERIFY(built == shared);
    const QPolygonF e = ellipse(QPointF(100, 80), 90, 60, 90);
    QVERIFY(outlines(*plan({glyph(U'a'), e, 100, {e}}, fitted)) != built);
    QVERIFY(outlines(*plan({glyph(U'a'), l, 60, {l}}, fitted)) != built);
}

void TestWarpMeanValue::thinnedScoringKeepsWhatTheMatcherSees()
{
    // Issue 16: with scoringStride 3 each turn is scored on a third of the outline. The match
    // points are warped exactly as in the drawn warp, folds are found alike, and Δa sees A_w
    // within 3 % of R_i's area at worst and 0.5 % typically (the chords' loss is put back; what
    // is left comes where the blend stops the outline at R_i's boundary, as in the L) — for
    // curved, straight and holed letters in a region that bends the blend and one that does not.
    // The host scores the cheapest few again on the whole outline (glyph_matching.cpp).
    const QPolygonF regions[] = {lShape(200), ellipse(QPointF(100, 80), 90, 60, 90)};
    std::vector<double> errors;
    for (const QPolygonF &region : regions) {
        for (char32_t letter : {U'a', U'e', U'm', U'g', U'R', U'o', U'k'}) {
            const QVector<QPolygonF> g = glyph(letter);
            const auto thinned = plan({g, region, 100, {region}}, {{QStringLiteral("correspondence"), QStringLiteral("fitted")},
                                                                   {QStringLiteral("scoringStride"), 3},
                                                                   {QStringLiteral("scoringMatchStride"), 1}});
            const auto whole = plan({g, region, 100, {region}}, {{QStringLiteral("correspondence"), QStringLiteral("fitted")},
                                                                 {QStringLiteral("scoringStride"), 1},
                                                                 {QStringLiteral("scoringMatchStride"), 1}});
            QVERIFY(thinned->scoresThinned());
            QVERIFY(!whole->scoresThinned());
            QCOMPARE(thinned->shiftCount(), whole->shiftCount());
            const QString what = QStringLiteral("'%1'").arg(QString::fromUcs4(&letter, 1));
            int fewer = 0, outline = 0;
            for (int k = 0; k < whole->shiftCount(); ++k) {
                const WarpOutput a = thinned->warpForScoring(k);
                const WarpOutput b = whole->warpForScoring(k);
                const WarpOutput drawn = thinned->warp(k);
                QCOMPARE(a.warpedPoints, b.warpedPoints);
                QCOMPARE(drawn.warpedPoints, b.warpedPoints);
                QCOMPARE(drawn.warpedArea, b.warpedArea); // the drawn warp uses every point
                QCOMPARE(drawn.outline, b.outline);
                QVERIFY2(a.folded == b.folded, qPrintable(QStringLiteral("%1 shift %2").arg(what).arg(k)));
                const double error = std::abs(a.warpedArea - b.warpedArea) / b.regionArea;
                QVERIFY2(error <= 0.03, qPrintable(QStringLiteral("%1 shift %2: area %3 against %4").arg(what).arg(k).arg(a.warpedArea).arg(b.warpedArea)));
                errors.push_back(error);
                for (int c = 0; c < a.outline.size(); ++c) {
                    fewer += int(a.outline[c].size());
                    outline += int(b.outline[c].size());
                }
            }
            QVERIFY2(fewer < outline / 2, qPrintable(QStringLiteral("%1: %2 of %3 points").arg(what).arg(fewer).arg(outline)));
        }
    }
    std::nth_element(errors.begin(), errors.begin() + qsizetype(errors.size() / 2), errors.end());
    QVERIFY2(errors[errors.size() / 2] <= 0.005, qPrintable(QString::number(errors[errors.size() / 2])));
}

void TestWarpMeanValue::thinnedMatchPointsAreEveryOtherOne()
{
    // Issue 16: with scoringMatchStride 2 a turn, and an inscribed copy, is scored on every other
    // match point — each exactly where the drawn warp puts it — and the outline as before (here
    // all of it, so A_w is the drawn warp's to the bit). The host scores the cheapest again on
    // all the points, with a match plan of its own (matching_search.cpp).
    const QPolygonF regions[] = {lShape(200), ellipse(QPointF(100, 80), 90, 60, 90)};
    for (const QPolygonF &region : regions) {
        for (char32_t letter : {U'a', U'm', U'R', U'o'}) {
            const QVector<QPolygonF> g = glyph(letter);
            const QVariantMap fitted{{QStringLiteral("correspondence"), QStringLiteral("fitted")},
                                     {QStringLiteral("scoringStride"), 1},
                                     {QStringLiteral("scoringMatchStride"), 1}};
            QVariantMap halved = fitted;
            halved.insert(QStringLiteral("scoringMatchStride"), 2);
            const auto thinned = plan({g, region, 100, {region}}, halved);
            const auto whole = plan({g, region, 100, {region}}, fitted);
            QVERIFY(thinned->scoresThinned());
            QVERIFY(!whole->scoresThinned());
            const auto *meanValue = dynamic_cast<const MeanValueWarpPlan *>(thinned.get());
            QVERIFY(meanValue);
            QVERIFY(meanValue->inscribedCount() > 0);
            const QString what = QStringLiteral("'%1'").arg(QString::fromUcs4(&letter, 1));
            for (int k = 0; k < thinned->shiftCount(); ++k) {
                const WarpOutput a = thinned->warpForScoring(k);
                const WarpOutput b = whole->warp(k);
                QCOMPARE(thinned->warp(k).warpedPoints, b.warpedPoints); // the drawn warp: every point
                QCOMPARE(a.sourcePoints.size(), (b.sourcePoints.size() + 1) / 2);
                for (int j = 0; j < a.sourcePoints.size(); ++j) {
                    QCOMPARE(a.sourcePoints[j], b.sourcePoints[2 * j]);
                    QVERIFY2(a.warpedPoints[j] == b.warpedPoints[2 * j],
                             qPrintable(QStringLiteral("%1 shift %2 point %3").arg(what).arg(k).arg(j)));
                }
                QCOMPARE(a.outline, b.outline);
                QCOMPARE(a.warpedArea, b.warpedArea);
                QCOMPARE(a.folded, b.folded);
            }
        }
    }
}

void TestWarpMeanValue::inscribedCopyIsTheGlyphUnwarpedInside()
{
    // Issue 13: a dumbbell — two discs and a neck narrower than any stroke of an "o" drawn across
    // it. The last fitted shift draws the "o" as it is (an upright scaled copy, no warp) in one
    // of the discs, as large as fits: the one correspondence a cut at the neck cannot tear.
    QPolygonF region;
    for (int i = 0; i <= 40; ++i) { // left disc, from the neck's top round to its bottom
        const double a = (10 + 340.0 * i / 40) * 3.14159265358979 / 180;
        region << QPointF(100 + 80 * std::cos(a), 100 - 80 * std::sin(a));
    }
    for (int i = 0; i <= 40; ++i) { // right disc, from the neck's bottom round to its top
        const double a = (190 + 340.0 * i / 40) * 3.14159265358979 / 180;
        region << QPointF(300 + 80 * std::cos(a), 100 - 80 * std::sin(a));
    }
    const QVector<QPolygonF> o = glyph(U'o');
    const auto warpPlan = plan({o, region, 100, {region}}, {{QStringLiteral("correspondence"), QStringLiteral("fitted")}});
    const auto *mv = dynamic_cast<const callipack::warp::MeanValueWarpPlan *>(warpPlan.get());
    QVERIFY(mv);
    QCOMPARE(mv->inscribedShift(), warpPlan->shiftCount() - 1);
    const WarpOutput out = warpPlan->warp(mv->inscribedShift());
    QCOMPARE(out.outline.size(), o.size()); // the same contours, densified
    QVERIFY(!out.folded);
    // A similarity of the original: every pair of matched points keeps its distance ratio.
    const double scale = QLineF(out.warpedPoints[0], out.warpedPoints[50]).length()
        / QLineF(out.sourcePoints[0], out.sourcePoints[50]).length();
    QVERIFY(scale > 0);
    for (int i = 1; i < out.sourcePoints.size(); i += 7) {
        const double d = QLineF(out.sourcePoints[0], out.sourcePoints[i]).length();
        QVERIFY(qAbs(QLineF(out.warpedPoints[0], out.warpedPoints[i]).length() - scale * d) < 1e-6 * scale + 1e-9);
        // Upright: the same direction.
        QVERIFY(qAbs(QLineF(out.warpedPoints[0], out.warpedPoints[i]).angleTo(QLineF(out.sourcePoints[0], out.sourcePoints[i]))) < 1e-6
                || qAbs(QLineF(out.warpedPoints[0], out.warpedPoints[i]).angleTo(QLineF(out.sourcePoints[0], out.sourcePoints[i])) - 360) < 1e-6);
    }
    // Inside one disc, nearly filling it (the "o" is about as wide as it is high).
    const QRectF box = out.warpedPoints.boundingRect();
    QVERIFY2(box.right() < 185 || box.left() > 215, "the copy spans the neck");
    QVERIFY2(box.height() > 110, qPrintable(QString::number(box.height())));
    int total = 0;
    const int outside = outlinePointsOutside(out, region, &total); // the host trims these
    QVERIFY2(outside <= total / 200, qPrintable(QStringLiteral("%1 of %2 outside").arg(outside).arg(total)));
    // The paper's correspondence offers no inscribed copy.
    const auto paper = plan({o, region, 100, {region}}, {{QStringLiteral("correspondence"), QStringLiteral("arclength")}});
    QCOMPARE(dynamic_cast<const callipack::warp::MeanValueWarpPlan *>(paper.get())->inscribedShift(), -1);
}

void TestWarpMeanValue::inscribedCopyFindsTheLargestPlace()
{
    // A region with one room the glyph fits well: a narrow rectangle a little larger than an "l"'s
    // box, at the end of a long thin corridor. The largest upright copy sits in the rectangle and
    // fills nearly all of its height — on a grid of places alone it came out a third smaller, since
    // the room's centre is not a grid point (issue 13: larger copies read better and fill more).
    const QVector<QPolygonF> l = glyph(U'l');
    QRectF box;
    for (const QPolygonF &c : l)
        box |= c.boundingRect();
    const double roomH = 160.0, roomW = roomH * box.width() / box.height() * 1.08;
    QPolygonF region;
    region << QPointF(0, 0) << QPointF(roomW, 0) << QPointF(roomW, roomH * 0.47) << QPointF(roomW + 300, roomH * 0.47)
           << QPointF(roomW + 300, roomH * 0.53) << QPointF(roomW, roomH * 0.53) << QPointF(roomW, roomH) << QPointF(0, roomH);
    const auto warpPlan = plan({l, region, 100, {region}}, {{QStringLiteral("correspondence"), QStringLiteral("fitted")}});
    const auto *mv = dynamic_cast<const callipack::warp::MeanValueWarpPlan *>(warpPlan.get());
    QVERIFY(mv && mv->inscribedShift() >= 0);
    const WarpOutput out = warpPlan->warp(mv->inscribedShift());
    QRectF drawn;
    for (const QPolygonF &c : out.outline)
        drawn |= c.boundingRect();
    QVERIFY2(drawn.right() < roomW + 2, "the copy sits in the room");
    QVERIFY2(drawn.height() > 0.95 * roomH, qPrintable(QStringLiteral("%1 of %2").arg(drawn.height()).arg(roomH)));
    QVERIFY2(drawn.height() < roomH + 3, qPrintable(QStringLiteral("%1 of %2").arg(drawn.height()).arg(roomH)));
}

void TestWarpMeanValue::warpStaysInsideTheRegion_data()
{
    QTest::addColumn<QPolygonF>("region");
    QTest::addColumn<QChar>("letter");
    QTest::addColumn<double>("inside"); // the least share of the ink inside R_i
    QTest::newRow("a in a bean") << bean() << QChar(u'a') << 0.99;
    QTest::newRow("g in an ellipse") << ellipse(QPointF(150, 150), 120, 70, 90) << QChar(u'g') << 0.99;
    QTest::newRow("e in an L") << sampleByArcLength(lShape(250, QPointF(20, 20)), 200) << QChar(u'e')
                               << 0.99;
    // The comb's sample polygon cuts across its six sharp reflex corners (the chord between two
    // samples on either side of a corner runs outside), and the glyph follows the samples.
    QTest::newRow("m in a comb") << sampleByArcLength(comb(), 300) << QChar(u'm') << 0.97;
}

void TestWarpMeanValue::warpStaysInsideTheRegion()
{
    QFETCH(QPolygonF, region);
    QFETCH(QChar, letter);
    QFETCH(double, inside);
    const auto warpPlan = plan({glyph(char32_t(letter.unicode())), region, 100, {}});
    const QRectF box = region.boundingRect().adjusted(-20, -20, 20, 20);
    for (int k = 0; k < warpPlan->shiftCount(); k += 9) {
        const WarpOutput out = warpPlan->warp(k);
        QVERIFY(allFinite(out));
        QImage ink(box.size().toSize(), QImage::Format_Grayscale8);
        ink.fill(0);
        QPainter painter(&ink);
        painter.translate(-box.topLeft());
        painter.fillPath(pathOf(out.outline), Qt::white);
        painter.end();
        QImage outside = ink;
        painter.begin(&outside);
        painter.translate(-box.topLeft());
        painter.fillPath(pathOf({region}), Qt::black);
        painter.end();
        qint64 total = 0, out_ = 0;
        for (int y = 0; y < ink.height(); ++y)
            for (int x = 0; x < ink.width(); ++x) {
                total += qGray(ink.pixel(x, y));
                out_ += qGray(outside.pixel(x, y));
            }
        QVERIFY(total > 0);
        QVERIFY2(out_ <= (1.0 - inside) * total,
                 qPrintable(QStringLiteral("shift %1: %2 % of the ink is outside")
                                .arg(k).arg(100.0 * out_ / total)));
        // The area is the area: A_w against the raster's (within a few edge pixels).
        QVERIFY2(std::abs(out.warpedArea - total / 255.0) <= 0.03 * out.warpedArea + 50,
                 qPrintable(QStringLiteral("shift %1: A_w %2, raster %3")
                                .arg(k).arg(out.warpedArea).arg(total / 255.0)));
        QVERIFY(out.warpedArea < out.regionArea);
    }
}

void TestWarpMeanValue::matchPointsLieOnTheOutline()
{
    const QVector<QPolygonF> a = glyph(U'a');
    for (const int count : {8, 100, 333}) {
        const auto warpPlan = plan({a, bean(), 100, {}}, {{QStringLiteral("matchPoints"), count}});
        const WarpOutput out = warpPlan->warp(3);
        QCOMPARE(out.sourcePoints.size(), count);
        QCOMPARE(out.warpedPoints.size(), count);
        for (const QPointF &v : out.sourcePoints) {
            double distance = std::numeric_limits<double>::infinity();
            for (const QPolygonF &contour : a)
                distance = std::min(distance, boundaryDistance(contour, v));
            QVERIFY(distance <= 1e-9);
        }
    }
}

void TestWarpMeanValue::foldedWhenAPieceCollapses()
{
    // A triangle's hull has three straight sides; the knob on the long bar is a convex piece
    // spanning a few samples. A shift that lays all the knob's samples along one side of the
    // triangle collapses its hull piece: nothing of the glyph reaches the knob, and that warp is
    // flagged. Shifts that bend the knob's samples round a corner of the triangle are not.
    const QPolygonF triangle = positive(QPolygonF({QPointF(0, 0), QPointF(1, 0), QPointF(0.5, 0.8)}));
    const QPolygonF bar = positive(QPolygonF({QPointF(0, 30), QPointF(140, 30), QPointF(140, 10),
                                              QPointF(160, 10), QPointF(160, 30), QPointF(300, 30),
                                              QPointF(300, 60), QPointF(0, 60)}));
    const QPolygonF region = sampleByArcLength(bar, 350);
    const MeanValueWarpPlan warpPlan({{triangle}, region, 100, {}}, {});
    QVERIFY(warpPlan.partition().pieces.size() >= 2);
    int folded = 0, plain = 0;
    for (int k = 0; k < warpPlan.shiftCount(); ++k) {
        const WarpOutput out = warpPlan.warp(k);
        QVERIFY(allFinite(out));
        QCOMPARE(out.folded, warpPlan.hasDegeneratePiece(k));
        (out.folded ? folded : plain) += 1;
    }
    QVERIFY2(folded > 0, "no shift collapses a piece");
    QVERIFY2(plain > 0, "every shift collapses a piece");

    // The warp into the triangle itself never folds.
    const QPolygonF big = QTransform::fromScale(100, 100).map(triangle);
    const MeanValueWarpPlan self({{big}, big, 100, {}}, {});
    for (int k = 0; k < self.shiftCount(); ++k)
        QVERIFY(!self.warp(k).folded);
}

void TestWarpMeanValue::foldedForACrossingRegion()
{
    // A twisted region (its outline crosses itself) cannot be cut into convex pieces: one
    // mean value map over the whole outline, every shift folded, nothing NaN.
    const auto warpPlan = plan({glyph(U'a'), figureEight(), 100, {}});
    for (int k = 0; k < warpPlan->shiftCount(); k += 5) {
        const WarpOutput out = warpPlan->warp(k);
        QVERIFY(out.folded);
        QVERIFY(allFinite(out));
    }
}

void TestWarpMeanValue::degenerateInputThrows_data()
{
    QTest::addColumn<QVector<QPolygonF>>("glyph");
    QTest::addColumn<QPolygonF>("region");
    QTest::addColumn<int>("samples");
    QTest::addColumn<QString>("message");
    const QVector<QPolygonF> a = glyph(U'a');
    const QPolygonF good = bean();
    QTest::newRow("region of two points")
        << a << QPolygonF({QPointF(0, 0), QPointF(10, 0), QPointF(10, 0), QPointF(0, 0)}) << 100
        << "too thin";
    QTest::newRow("region on a line")
        << a << QPolygonF({QPointF(0, 0), QPointF(10, 0), QPointF(20, 0)}) << 100 << "too thin";
    QTest::newRow("region of half a pixel") << a << rectangle(0, 0, 1, 0.5) << 100 << "too thin";
    QTest::newRow("empty region") << a << QPolygonF() << 100 << "too thin";
    QTest::newRow("empty glyph") << QVector<QPolygonF>() << good << 100 << "empty";
    QTest::newRow("glyph of empty contours") << QVector<QPolygonF>({QPolygonF(), QPolygonF({QPointF(1, 1)})})
                                             << good << 100 << "empty";
    QTest::newRow("glyph on a line")
        << QVector<QPolygonF>({QPolygonF({QPointF(0, 0), QPointF(1, 1), QPointF(2, 2)})}) << good
        << 100 << "no area";
    QPolygonF nan = a.first();
    nan[3].setX(std::numeric_limits<double>::quiet_NaN());
    QTest::newRow("NaN in the glyph") << QVector<QPolygonF>({nan}) << good << 100 << "non-finite";
    QPolygonF infinite = good;
    infinite[7].setY(std::numeric_limits<double>::infinity());
    QTest::newRow("infinity in the region") << a << infinite << 100 << "non-finite";
    QTest::newRow("two samples") << a << good << 2 << "samples";
}

void TestWarpMeanValue::degenerateInputThrows()
{
    QFETCH(QVector<QPolygonF>, glyph);
    QFETCH(QPolygonF, region);
    QFETCH(int, samples);
    QFETCH(QString, message);
    try {
        plan({glyph, region, samples, {}});
        QFAIL("no StageError");
    } catch (const StageError &error) {
        QVERIFY2(error.message().contains(message), qPrintable(error.message()));
        QVERIFY(error.message().startsWith(QStringLiteral("warp-meanvalue: ")));
    }
}

void TestWarpMeanValue::refusesBadParameters_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QVariant>("value");
    QTest::newRow("matchPoints below 8") << "matchPoints" << QVariant(3);
    QTest::newRow("matchPoints not a number") << "matchPoints" << QVariant(QStringLiteral("many"));
    QTest::newRow("maxEdge 0") << "maxEdge" << QVariant(0.0);
    QTest::newRow("maxEdge NaN") << "maxEdge" << QVariant(std::numeric_limits<double>::quiet_NaN());
    QTest::newRow("smoothing negative") << "smoothing" << QVariant(-0.01);
    QTest::newRow("smoothing too wide") << "smoothing" << QVariant(0.5);
    QTest::newRow("correspondence unknown") << "correspondence" << QVariant(QStringLiteral("nearest"));
    QTest::newRow("maxStretch below 1") << "maxStretch" << QVariant(0.5);
    QTest::newRow("maxStretch NaN") << "maxStretch" << QVariant(std::numeric_limits<double>::quiet_NaN());
    QTest::newRow("fill above 1") << "fill" << QVariant(1.5);
    QTest::newRow("fill negative") << "fill" << QVariant(-0.1);
    QTest::newRow("scoringStride 0") << "scoringStride" << QVariant(0);
    QTest::newRow("scoringMatchStride 0") << "scoringMatchStride" << QVariant(0);
    QTest::newRow("scoringMatchStride 5") << "scoringMatchStride" << QVariant(5);
    QTest::newRow("scoringMatchStride not a number") << "scoringMatchStride" << QVariant(QStringLiteral("half"));
}

void TestWarpMeanValue::refusesBadParameters()
{
    QFETCH(QString, name);
    QFETCH(QVariant, value);
    QVERIFY_THROWS_EXCEPTION(StageError, m_warper->plan({glyph(U'a'), bean(), 100, {}}, {{name, value}}));
}

void TestWarpMeanValue::shiftOutOfRangeThrows()
{
    const auto warpPlan = plan({glyph(U'a'), bean(), 40, {}});
    QCOMPARE(warpPlan->shiftCount(), 40);
    QVERIFY_THROWS_EXCEPTION(StageError, warpPlan->warp(40));
    QVERIFY_THROWS_EXCEPTION(StageError, warpPlan->warp(-1));
}

void TestWarpMeanValue::warpIsThreadSafe_data()
{
    QTest::addColumn<QString>("correspondence");
    QTest::newRow("arclength") << QStringLiteral("arclength");
    // The fitted correspondence builds each turn when it is first warped: two threads warp a
    // plan nothing has warped yet, so they race for every turn.
    QTest::newRow("fitted") << QStringLiteral("fitted");
}

void TestWarpMeanValue::warpIsThreadSafe()
{
    QFETCH(QString, correspondence);
    const WarpInput input{glyph(U'a'), sampleByArcLength(lShape(200), 400), 100, {}};
    const QVariantMap parameters{{QStringLiteral("correspondence"), correspondence}};
    const auto reference = plan(input, parameters);
    const int n = reference->shiftCount();
    QVERIFY(n > 1);
    std::vector<WarpOutput> serial;
    for (int k = 0; k < n; ++k)
        serial.push_back(reference->warp(k));
    const auto warpPlan = plan(input, parameters);
    QCOMPARE(warpPlan->shiftCount(), n);
    // One thread scores every shift in order while the other draws them from the last: they meet
    // and race in the middle, and turns are built in another order than the reference's.
    std::vector<WarpOutput> drawn(static_cast<size_t>(n)), scored(static_cast<size_t>(n));
    std::thread scoring([&] {
        for (int k = 0; k < n; ++k)
            scored[size_t(k)] = warpPlan->warpForScoring(k);
    });
    std::thread drawing([&] {
        for (int k = n - 1; k >= 0; --k)
            drawn[size_t(k)] = warpPlan->warp(k);
    });
    scoring.join();
    drawing.join();
    for (int k = 0; k < n; ++k) {
        QVERIFY2(sameOutput(serial[size_t(k)], drawn[size_t(k)]), qPrintable(QStringLiteral("shift %1 differs").arg(k)));
        QVERIFY2(scored[size_t(k)].warpedPoints == reference->warpForScoring(k).warpedPoints,
                 qPrintable(QStringLiteral("shift %1 scores differently").arg(k)));
    }
}

void TestWarpMeanValue::writesPicture()
{
    const QString file = qEnvironmentVariable("CALLIPACK_WARP_PICTURE");
    if (file.isEmpty())
        QSKIP("set CALLIPACK_WARP_PICTURE=<file.png> to draw the warp");
    const QVector<QPolygonF> a = glyph(U'a');
    // CALLIPACK_WARP_PICTURE_REGION=l|comb|ellipse draws another region than the bean.
    const QString which = qEnvironmentVariable("CALLIPACK_WARP_PICTURE_REGION");
    const QPolygonF region = which == QLatin1String("l")         ? sampleByArcLength(lShape(250), 300)
                             : which == QLatin1String("comb")    ? sampleByArcLength(comb(), 300)
                             : which == QLatin1String("ellipse") ? ellipse(QPointF(0, 0), 120, 70, 90)
                                                                 : bean();
    const MeanValueWarpPlan warpPlan({a, region, 100, {}}, {});
    int best = 0;
    double bestResidual = std::numeric_limits<double>::infinity();
    for (int k = 0; k < warpPlan.shiftCount(); ++k) {
        const WarpOutput out = warpPlan.warp(k);
        const double residual = similarityResidual(out) + (out.folded ? 1.0 : 0.0);
        if (residual < bestResidual) {
            bestResidual = residual;
            best = k;
        }
    }
    const WarpOutput out = warpPlan.warp(best);

    // Fig. 7's panels: (a) the letter and its hull, (b) the partitioned region, (c) the
    // partition carried onto the hull, (d) the warped letter in the region.
    const double glyphScale = 280.0; // px per em in panels (a) and (c)
    const QPointF glyphOffset(40, 260);
    const QRectF regionBox = region.boundingRect();
    const double regionScale = std::min(520.0 / regionBox.width(), 300.0 / regionBox.height());
    const QPointF regionOffset = QPointF(300, 185) - regionBox.center() * regionScale;
    QImage image(1200, 700, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    const QVector<QColor> colours = {QColor(255, 200, 200), QColor(200, 230, 255),
                                     QColor(210, 255, 200), QColor(255, 240, 180),
                                     QColor(230, 210, 255), QColor(200, 255, 245)};
    auto toPanel = [&](const QPolygonF &polygon, QPointF offset, double scale) {
        QPolygonF result;
        for (const QPointF &p : polygon)
            result.append(p * scale + offset);
        return result;
    };
    const int pieces = int(warpPlan.partition().pieces.size());
    for (int panel = 0; panel < 4; ++panel) {
        const QPointF panelOffset((panel % 2) * 600, (panel / 2) * 350);
        painter.setPen(Qt::black);
        painter.drawText(panelOffset + QPointF(10, 20),
                         QStringLiteral("(%1)").arg(QChar(u'a' + panel)));
        const bool glyphSpace = panel == 0 || panel == 2;
        const QPointF offset = glyphSpace ? panelOffset + glyphOffset : panelOffset + regionOffset;
        const double scale = glyphSpace ? glyphScale : regionScale;
        if (panel == 1 || panel == 2 || panel == 3)
            for (int p = 0; p < pieces; ++p) {
                const QPolygonF piece = panel == 2 ? warpPlan.hullPiece(p, best) : warpPlan.regionPiece(p);
                painter.setPen(QPen(Qt::darkGray, 1));
                painter.setBrush(colours[p % colours.size()]);
                painter.drawPolygon(toPanel(piece, offset, scale));
            }
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(Qt::blue, 1.5));
        painter.drawPolygon(toPanel(glyphSpace ? warpPlan.hull() : region, offset, scale));
        QPainterPath ink;
        ink.setFillRule(Qt::OddEvenFill);
        for (const QPolygonF &contour : panel == 3 ? out.outline : a) {
            ink.addPolygon(toPanel(contour, offset, scale));
            ink.closeSubpath();
        }
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(0, 0, 0, panel == 3 ? 255 : 190));
        if (panel != 1)
            painter.drawPath(ink);
        // Sample 0 of both outlines, paired by shift 0; the match points.
        painter.setBrush(Qt::red);
        const QPointF s0 = glyphSpace ? warpPlan.hullSamples()[0] : warpPlan.regionSamples()[best];
        painter.drawEllipse(s0 * scale + offset, 4, 4);
        painter.setBrush(QColor(255, 120, 0));
        for (const QPointF &p : panel == 3 ? out.warpedPoints : (panel == 0 ? out.sourcePoints : QPolygonF()))
            painter.drawEllipse(p * scale + offset, 1.8, 1.8);
    }
    painter.setPen(Qt::black);
    painter.drawText(QPointF(640, 370), QStringLiteral("shift %1 of %2, %3 pieces (%4), A_w/A_r = %5%6")
                                          .arg(best).arg(warpPlan.shiftCount()).arg(pieces)
                                          .arg(QLatin1String(methodName(warpPlan.partition().method)))
                                          .arg(out.warpedArea / out.regionArea, 0, 'f', 3)
                                          .arg(out.folded ? QStringLiteral(", folded") : QString()));
    painter.end();
    QVERIFY(image.save(file));
}

QTEST_MAIN(TestWarpMeanValue)
#include "tst_warp_meanvalue.moc"
