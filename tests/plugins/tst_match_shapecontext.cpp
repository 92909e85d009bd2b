// SPDX-License-Identifier: GPL-3.0-or-later
// match-shapecontext as the application uses it: the built module, found and loaded by the
// registry, scoring warps of real glyph outlines (Xu & Kaplan 2007, §3.4). The shape-context
// helpers are compiled in as well, to test the histograms themselves.
#include "shape_context.h"

#include <support/plugin_test_support.h>

#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/matcher.h>

#include <QFile>
#include <QTransform>
#include <QtTest>

#include <cmath>
#include <numeric>
#include <random>
#include <thread>

using callipack::match::kDegenerateCost;
using callipack::match::ShapeContextBins;
using callipack::match::ShapeContexts;
using callipack::model::MatchCosts;
using callipack::plugins::PluginInfo;
using callipack::plugins::PluginRegistry;
using callipack::stages::MatchPlan;
using callipack::stages::ParameterSpec;
using callipack::stages::StageError;

Q_DECLARE_METATYPE(QPolygonF)

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSamples = 100; // §3.3: "100 points is an adequate trade-off"

/// n points spaced evenly by arc length around all the closed contours together.
QPolygonF resample(const QVector<QPolygonF> &contours, int n)
{
    double total = 0.0;
    for (const QPolygonF &c : contours)
        for (int i = 0; i < c.size(); ++i)
            total += QLineF(c[i], c[(i + 1) % c.size()]).length();
    QPolygonF points;
    const double step = total / n;
    double next = 0.0; // arc length of the next sample
    double walked = 0.0;
    for (const QPolygonF &c : contours) {
        for (int i = 0; i < c.size() && points.size() < n; ++i) {
            const QPointF a = c[i];
            const QPointF b = c[(i + 1) % c.size()];
            const double length = QLineF(a, b).length();
            while (next < walked + length && points.size() < n) {
                const double t = (next - walked) / length;
                points << a + t * (b - a);
                next += step;
            }
            walked += length;
        }
    }
    return points;
}

/// A glyph's outline at 100 px per em, flattened and resampled to n points.
QPolygonF glyphPoints(char32_t character, int n = kSamples)
{
    static callipack::geometry::GlyphProvider provider;
    QString error;
    const auto outline = provider.outline(QStringLiteral("DejaVu Serif"), character, &error);
    if (!outline)
        qFatal("%s", qPrintable(error));
    const QPainterPath path = outline->path * QTransform::fromScale(100, 100);
    return resample(callipack::geometry::flattenPath(path, 0.1), n);
}

QPolygonF circle(int n, double radius = 40.0)
{
    QPolygonF points;
    for (int i = 0; i < n; ++i) {
        const double t = 2 * kPi * i / n;
        points << QPointF(50 + radius * std::cos(t), 50 + radius * std::sin(t));
    }
    return points;
}

/// A fixed-seed uniform number in [−1, 1]: mt19937's sequence is fixed by the standard, unlike
/// the <random> distributions'.
double uniform(std::mt19937 &random)
{
    return double(random()) / double(std::mt19937::max()) * 2.0 - 1.0;
}

QPolygonF cloud(int n, unsigned seed)
{
    std::mt19937 random(seed);
    QPolygonF points;
    for (int i = 0; i < n; ++i) {
        const double x = 50 * uniform(random);
        points << QPointF(x, 50 * uniform(random));
    }
    return points;
}

QPointF centroid(const QPolygonF &points)
{
    return std::accumulate(points.begin(), points.end(), QPointF()) / double(points.size());
}

/// The points turned by `degrees` (QTransform's sense) about their centroid, then scaled and
/// moved.
QPolygonF turned(const QPolygonF &points, double degrees, double scale = 1.0,
                 QPointF offset = QPointF())
{
    const QPointF c = centroid(points);
    QTransform t;
    t.translate(c.x() + offset.x(), c.y() + offset.y());
    t.rotate(degrees);
    t.scale(scale, scale);
    t.translate(-c.x(), -c.y());
    return t.map(points);
}

QPolygonF sheared(const QPolygonF &points, double amount)
{
    const QPointF c = centroid(points);
    QPolygonF out;
    for (const QPointF &p : points)
        out << QPointF(p.x() + amount * (p.y() - c.y()), p.y());
    return out;
}

/// Every point moved by amplitude × the same fixed random offsets, whatever the amplitude.
QPolygonF jittered(const QPolygonF &points, double amplitude, unsigned seed = 7)
{
    std::mt19937 random(seed);
    QPolygonF out;
    for (const QPointF &p : points) {
        const double dx = uniform(random);
        out << p + amplitude * QPointF(dx, uniform(random));
    }
    return out;
}

QPolygonF squashed(const QPolygonF &points, double amount)
{
    const QPointF c = centroid(points);
    QPolygonF out;
    for (const QPointF &p : points)
        out << QPointF(c.x() + (p.x() - c.x()) * (1 + amount), c.y() + (p.y() - c.y()) / (1 + amount));
    return out;
}

QByteArray describe(const MatchCosts &c)
{
    return QStringLiteral("Δg %1 Δo %2 Δa %3 Δ %4")
        .arg(c.shape, 0, 'g', 10)
        .arg(c.orientation, 0, 'g', 10)
        .arg(c.area, 0, 'g', 10)
        .arg(c.total, 0, 'g', 10)
        .toUtf8();
}

} // namespace

class TestMatchShapeContext : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void isLoadedFromTheBuildTree();
    void declaresItsParameters();
    void identicalShapesCostNothing_data();
    void identicalShapesCostNothing();
    void shapeTermIgnoresScaleAndTranslation_data();
    void shapeTermIgnoresScaleAndTranslation();
    void shapeTermGrowsWithDistortion_data();
    void shapeTermGrowsWithDistortion();
    void knownCorrespondenceIsTheBestShift();
    void orientationOfAKnownRotation_data();
    void orientationOfAKnownRotation();
    void mirrorImageHasAProperRotation();
    void rotationInvariantShapeTerm();
    void areaTerm_data();
    void areaTerm();
    void totalIsTheWeightedSum_data();
    void totalIsTheWeightedSum();
    void degenerateWarpsCostTheMost_data();
    void degenerateWarpsCostTheMost();
    void warpOfTheWrongSizeIsRefused();
    void refusesBadPlans_data();
    void refusesBadPlans();
    void concurrentCostsEqualSerial();
    void histogramsSumToOne_data();
    void histogramsSumToOne();
    void farPointsAreCountedNowhere();
    void radialBinEdges_data();
    void radialBinEdges();
    void angularBinsClearTheAxes_data();
    void angularBinsClearTheAxes();
    void chiSquaredValues();
    void uprightUnfoldedCorrespondencesRankFirst();

private:
    std::unique_ptr<MatchPlan> plan(const QPolygonF &original,
                                    const QVariantMap &parameters = {}) const;

    PluginRegistry m_registry;
    callipack::stages::Matcher *m_matcher = nullptr;
};

void TestMatchShapeContext::initTestCase()
{
    m_registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
    const PluginInfo *info = m_registry.info(QStringLiteral("match-shapecontext"));
    QVERIFY2(info, CALLIPACK_BUILT_PLUGIN_DIR);
    QVERIFY2(info->status == PluginInfo::Status::Loaded, qPrintable(info->error));
    m_matcher = m_registry.matcher(QStringLiteral("match-shapecontext"));
    QVERIFY(m_matcher);
}

std::unique_ptr<MatchPlan> TestMatchShapeContext::plan(const QPolygonF &original,
                                                       const QVariantMap &parameters) const
{
    // As the application does: the schema's defaults overridden by the given values.
    QString error;
    const auto resolved = m_registry.info(QStringLiteral("match-shapecontext"))
                              ->parameters.resolve(parameters, &error);
    if (!resolved)
        qFatal("parameters refused: %s", qPrintable(error));
    return m_matcher->plan(original, *resolved);
}

void TestMatchShapeContext::isLoadedFromTheBuildTree()
{
    const PluginInfo *info = m_registry.info(QStringLiteral("match-shapecontext"));
    QCOMPARE(info->path,
             QFileInfo(QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR "/match-shapecontext.so"))
                 .canonicalFilePath());
    QCOMPARE(info->stage, std::optional(callipack::plugins::Stage::Matcher));
    QCOMPARE(info->iid, QStringLiteral(CALLIPACK_MATCHER_IID));
    QCOMPARE(info->licence, QStringLiteral("GPL-3.0-or-later"));
    QVERIFY(m_registry.loadedIds(callipack::plugins::Stage::Matcher)
                .contains(QStringLiteral("match-shapecontext")));
}

void TestMatchShapeContext::declaresItsParameters()
{
    const callipack::stages::ParameterSchema &schema =
        m_registry.info(QStringLiteral("match-shapecontext"))->parameters;
    const QVariantMap defaults = schema.defaults();
    QCOMPARE(defaults.size(), 8);
    QCOMPARE(defaults.value(QStringLiteral("alpha")), QVariant(0.6)); // §3.4's weights
    QCOMPARE(defaults.value(QStringLiteral("beta")), QVariant(0.2));
    QCOMPARE(defaults.value(QStringLiteral("gamma")), QVariant(0.2));
    QCOMPARE(defaults.value(QStringLiteral("radialBins")), QVariant(5)); // Belongie et al.
    QCOMPARE(defaults.value(QStringLiteral("angularBins")), QVariant(12));
    QCOMPARE(defaults.value(QStringLiteral("innerRadius")), QVariant(0.125));
    QCOMPARE(defaults.value(QStringLiteral("outerRadius")), QVariant(2.0));
    QCOMPARE(defaults.value(QStringLiteral("rotationInvariant")), QVariant(false));
    QCOMPARE(schema.find(QStringLiteral("radialBins"))->type, ParameterSpec::Type::Int);
    QCOMPARE(schema.find(QStringLiteral("rotationInvariant"))->type, ParameterSpec::Type::Bool);

    // The schema the module carries is the one in the source tree.
    const QString mismatch = callipack::testing::schemaMatchesSource(
        m_registry, QStringLiteral("match-shapecontext"), QStringLiteral(CALLIPACK_MATCH_SHAPECONTEXT_JSON));
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));

    // The built-in defaults of plan() are the schema's.
    const QPolygonF v = glyphPoints(U'a');
    const QPolygonF w = jittered(turned(v, 20), 2.0);
    QCOMPARE(m_matcher->plan(v, {})->cost(w, 0.6, 1.0), plan(v)->cost(w, 0.6, 1.0));
}

void TestMatchShapeContext::identicalShapesCostNothing_data()
{
    QTest::addColumn<QPolygonF>("points");
    QTest::addColumn<QVariantMap>("parameters");
    QTest::newRow("DejaVu Serif a") << glyphPoints(U'a') << QVariantMap();
    QTest::newRow("DejaVu Serif g") << glyphPoints(U'g') << QVariantMap();
    QTest::newRow("circle") << circle(kSamples) << QVariantMap();
    QTest::newRow("random cloud") << cloud(kSamples, 1) << QVariantMap();
    QTest::newRow("a, 3 x 7 bins") << glyphPoints(U'a')
                                   << QVariantMap{{QStringLiteral("radialBins"), 3},
                                                  {QStringLiteral("angularBins"), 7}};
    QTest::newRow("a, rotation-invariant")
        << glyphPoints(U'a') << QVariantMap{{QStringLiteral("rotationInvariant"), true}};
    QTest::newRow("ten points") << circle(10) << QVariantMap();
}

void TestMatchShapeContext::identicalShapesCostNothing()
{
    QFETCH(QPolygonF, points);
    QFETCH(QVariantMap, parameters);
    const MatchCosts c = plan(points, parameters)->cost(points, 250.0, 250.0);
    QVERIFY2(c.shape < 1e-9, describe(c));
    QVERIFY2(c.orientation < 1e-9, describe(c));
    QCOMPARE(c.area, 0.0);
    QVERIFY2(c.total < 1e-9, describe(c));
}

void TestMatchShapeContext::shapeTermIgnoresScaleAndTranslation_data()
{
    QTest::addColumn<double>("scale");
    QTest::addColumn<QPointF>("offset");
    QTest::newRow("twice the size") << 2.0 << QPointF();
    QTest::newRow("moved") << 1.0 << QPointF(123.456, -78.9);
    QTest::newRow("1.7 times, moved") << 1.7 << QPointF(-30.25, 12.5);
    QTest::newRow("0.31 times, far away") << 0.31 << QPointF(4096.1, 2048.7);
    QTest::newRow("25 times") << 25.0 << QPointF(1.0, 1.0);
}

void TestMatchShapeContext::shapeTermIgnoresScaleAndTranslation()
{
    QFETCH(double, scale);
    QFETCH(QPointF, offset);
    for (const QPolygonF &v : {glyphPoints(U'a'), glyphPoints(U'k'), cloud(kSamples, 3)}) {
        const MatchCosts c = plan(v)->cost(turned(v, 0.0, scale, offset), 1.0, 1.0);
        QVERIFY2(c.shape < 1e-6, describe(c));
        QVERIFY2(c.orientation < 1e-9, describe(c));
    }
}

void TestMatchShapeContext::shapeTermGrowsWithDistortion_data()
{
    QTest::addColumn<QString>("distortion");
    QTest::addColumn<QVector<double>>("amounts");
    QTest::newRow("shear") << QStringLiteral("shear") << QVector<double>{0.1, 0.25, 0.5, 1.0, 2.0};
    QTest::newRow("noise (px, glyph about 50 px)")
        << QStringLiteral("noise") << QVector<double>{0.5, 1.5, 4.0, 10.0, 25.0};
    QTest::newRow("squash") << QStringLiteral("squash") << QVector<double>{0.1, 0.3, 0.7, 1.5, 3.0};
}

void TestMatchShapeContext::shapeTermGrowsWithDistortion()
{
    QFETCH(QString, distortion);
    QFETCH(QVector<double>, amounts);
    for (char32_t letter : {U'a', U'e', U'R'}) {
        const QPolygonF v = glyphPoints(letter);
        const std::unique_ptr<MatchPlan> p = plan(v);
        double previous = 0.0;
        QByteArray trace;
        for (double amount : amounts) {
            const QPolygonF w = distortion == QLatin1String("shear") ? sheared(v, amount)
                : distortion == QLatin1String("noise")               ? jittered(v, amount)
                                                                     : squashed(v, amount);
            const double shape = p->cost(w, 1.0, 1.0).shape;
            trace += QByteArray::number(shape, 'g', 4) + ' ';
            QVERIFY2(shape > previous, trace);
            QVERIFY2(shape <= 1.0, trace);
            previous = shape;
        }
        QVERIFY2(previous > 0.2, trace); // a heavy distortion is far from the original
    }
}

void TestMatchShapeContext::knownCorrespondenceIsTheBestShift()
{
    // As the warp stage uses it: the same warp under each cyclic shift of the correspondence.
    // The shift that pairs each point with its own image must win.
    const QPolygonF v = glyphPoints(U'a');
    const QPolygonF w = jittered(sheared(v, 0.2), 1.0);
    const std::unique_ptr<MatchPlan> p = plan(v);
    const double correct = p->cost(w, 0.8, 1.0).total;
    for (int k = 1; k < v.size(); ++k) {
        QPolygonF shifted;
        for (int i = 0; i < w.size(); ++i)
            shifted << w[(i + k) % w.size()];
        const double other = p->cost(shifted, 0.8, 1.0).total;
        QVERIFY2(other > correct,
                 qPrintable(QStringLiteral("shift %1: %2 ≤ %3").arg(k).arg(other).arg(correct)));
    }
}

void TestMatchShapeContext::orientationOfAKnownRotation_data()
{
    QTest::addColumn<double>("degrees");
    QTest::addColumn<double>("scale");
    QTest::newRow("0°") << 0.0 << 1.0;
    QTest::newRow("30°") << 30.0 << 1.0;
    QTest::newRow("−30°") << -30.0 << 1.0;
    QTest::newRow("30°, 1.8 times") << 30.0 << 1.8;
    QTest::newRow("−30°, 0.4 times") << -30.0 << 0.4;
    QTest::newRow("90°") << 90.0 << 1.0;
    QTest::newRow("−135°") << -135.0 << 1.3;
    QTest::newRow("180°") << 180.0 << 1.0;
    QTest::newRow("half-turn, 0.5 times") << 180.0 << 0.5;
}

void TestMatchShapeContext::orientationOfAKnownRotation()
{
    QFETCH(double, degrees);
    QFETCH(double, scale);
    for (const QPolygonF &v : {glyphPoints(U'a'), glyphPoints(U'm'), cloud(kSamples, 5)}) {
        const MatchCosts c = plan(v)->cost(turned(v, degrees, scale, QPointF(40, -15)), 1.0, 1.0);
        QVERIFY2(std::abs(c.orientation - std::abs(degrees) / 180.0) < 1e-6, describe(c));
    }
}

void TestMatchShapeContext::mirrorImageHasAProperRotation()
{
    // A reflection is no rotation; Umeyama's fit still returns the nearest proper one, so the
    // cost is a real one, not the degenerate one.
    const QPolygonF v = glyphPoints(U'R');
    const QPointF c = centroid(v);
    QPolygonF mirrored;
    for (const QPointF &p : v)
        mirrored << QPointF(2 * c.x() - p.x(), p.y());
    const MatchCosts costs = plan(v)->cost(mirrored, 1.0, 1.0);
    QVERIFY2(std::isfinite(costs.orientation) && costs.orientation >= 0.0
                 && costs.orientation <= 1.0,
             describe(costs));
    QVERIFY2(costs.shape > 0.1, describe(costs)); // an R is no mirrored R
    QVERIFY2(costs.total < 10.0, describe(costs));
}

void TestMatchShapeContext::rotationInvariantShapeTerm()
{
    const QPolygonF v = glyphPoints(U'a');
    const QPolygonF w = turned(v, 30.0, 1.2, QPointF(5, 5));
    const MatchCosts framed = plan(v)->cost(w, 1.0, 1.0);
    const MatchCosts invariant =
        plan(v, {{QStringLiteral("rotationInvariant"), true}})->cost(w, 1.0, 1.0);
    QVERIFY2(framed.shape > 0.05, describe(framed)); // bins are 30° wide: a 30° turn shows
    QVERIFY2(invariant.shape < 1e-3, describe(invariant));
    QVERIFY2(std::abs(invariant.orientation - 30.0 / 180.0) < 1e-6, describe(invariant));
    QCOMPARE(invariant.orientation, framed.orientation);
}

void TestMatchShapeContext::areaTerm_data()
{
    QTest::addColumn<double>("warpedArea");
    QTest::addColumn<double>("regionArea");
    QTest::addColumn<double>("expected");
    QTest::newRow("fills the region") << 500.0 << 500.0 << 0.0;
    QTest::newRow("fills half") << 250.0 << 500.0 << 0.5;
    QTest::newRow("fills a quarter") << 0.25 << 1.0 << 0.75;
    QTest::newRow("fills 90 %") << 900.0 << 1000.0 << 0.1;
    QTest::newRow("no area") << 0.0 << 500.0 << 1.0;
    QTest::newRow("larger than the region: no reward") << 800.0 << 500.0 << 0.0;
    QTest::newRow("negative (inside-out) area") << -100.0 << 500.0 << 1.0;
}

void TestMatchShapeContext::areaTerm()
{
    QFETCH(double, warpedArea);
    QFETCH(double, regionArea);
    QFETCH(double, expected);
    const QPolygonF v = glyphPoints(U'a');
    const MatchCosts c = plan(v)->cost(v, warpedArea, regionArea);
    QVERIFY2(std::abs(c.area - expected) < 1e-12, describe(c));
    QVERIFY2(std::abs(c.total - 0.2 * expected) < 1e-9, describe(c));
}

void TestMatchShapeContext::totalIsTheWeightedSum_data()
{
    QTest::addColumn<double>("alpha");
    QTest::addColumn<double>("beta");
    QTest::addColumn<double>("gamma");
    QTest::newRow("the paper's 0.6, 0.2, 0.2") << 0.6 << 0.2 << 0.2;
    QTest::newRow("shape only") << 1.0 << 0.0 << 0.0;
    QTest::newRow("orientation only") << 0.0 << 1.0 << 0.0;
    QTest::newRow("area only") << 0.0 << 0.0 << 1.0;
    QTest::newRow("1, 2, 3") << 1.0 << 2.0 << 3.0;
    QTest::newRow("heavy") << 10.0 << 7.5 << 0.25;
}

void TestMatchShapeContext::totalIsTheWeightedSum()
{
    QFETCH(double, alpha);
    QFETCH(double, beta);
    QFETCH(double, gamma);
    const QPolygonF v = glyphPoints(U'g');
    const QPolygonF w = jittered(sheared(turned(v, 25.0, 0.9), 0.3), 2.0);
    const MatchCosts reference = plan(v)->cost(w, 300.0, 400.0);
    const MatchCosts c = plan(v, {{QStringLiteral("alpha"), alpha},
                                  {QStringLiteral("beta"), beta},
                                  {QStringLiteral("gamma"), gamma}})
                             ->cost(w, 300.0, 400.0);
    // The weights change the total only.
    QCOMPARE(c.shape, reference.shape);
    QCOMPARE(c.orientation, reference.orientation);
    QCOMPARE(c.area, reference.area);
    QVERIFY2(c.shape > 0.01 && c.orientation > 0.05 && c.area > 0.2, describe(c));
    QVERIFY2(std::abs(c.total - (alpha * c.shape + beta * c.orientation + gamma * c.area)) < 1e-12,
             describe(c));
}

void TestMatchShapeContext::degenerateWarpsCostTheMost_data()
{
    const QPolygonF v = glyphPoints(U'a');
    QTest::addColumn<QPolygonF>("warped");
    QTest::addColumn<double>("regionArea");
    QPolygonF collapsed(v.size(), QPointF(3, 4));
    QPolygonF notANumber = v;
    notANumber[17].setX(std::nan(""));
    QPolygonF infinite = v;
    infinite[0].setY(HUGE_VAL);
    QTest::newRow("collapsed to a point") << collapsed << 100.0;
    QTest::newRow("a NaN point") << notANumber << 100.0;
    QTest::newRow("an infinite point") << infinite << 100.0;
    QTest::newRow("no region area") << v << 0.0;
    QTest::newRow("negative region area") << v << -5.0;
    QTest::newRow("NaN region area") << v << std::nan("");
}

void TestMatchShapeContext::degenerateWarpsCostTheMost()
{
    QFETCH(QPolygonF, warped);
    QFETCH(double, regionArea);
    const QPolygonF v = glyphPoints(U'a');
    MatchCosts c;
    try {
        c = plan(v)->cost(warped, 50.0, regionArea);
    } catch (const StageError &e) {
        QFAIL(qPrintable(e.message()));
    }
    QCOMPARE(c.total, kDegenerateCost);
    for (double term : {c.shape, c.orientation, c.area})
        QVERIFY2(std::isfinite(term) && term >= 0.0 && term <= 1.0, describe(c));
    // Above the worst real warp at the largest weights.
    const MatchCosts worst = plan(v, {{QStringLiteral("alpha"), 10.0},
                                      {QStringLiteral("beta"), 10.0},
                                      {QStringLiteral("gamma"), 10.0}})
                                 ->cost(turned(jittered(v, 30.0), 180.0), 0.0, 1.0);
    QVERIFY2(worst.total < kDegenerateCost, describe(worst));
}

void TestMatchShapeContext::warpOfTheWrongSizeIsRefused()
{
    const QPolygonF v = glyphPoints(U'a');
    QVERIFY_THROWS_EXCEPTION(StageError, plan(v)->cost(v.mid(1), 1.0, 1.0));
    QVERIFY_THROWS_EXCEPTION(StageError, plan(v)->cost(QPolygonF(), 1.0, 1.0));
}

void TestMatchShapeContext::refusesBadPlans_data()
{
    QTest::addColumn<QPolygonF>("points");
    QTest::addColumn<QVariantMap>("parameters");
    const QPolygonF a = glyphPoints(U'a');
    QPolygonF notANumber = a;
    notANumber[3].setY(std::nan(""));
    QTest::newRow("3 points") << circle(3) << QVariantMap();
    QTest::newRow("9 points") << circle(9) << QVariantMap();
    QTest::newRow("no points") << QPolygonF() << QVariantMap();
    QTest::newRow("a NaN point") << notANumber << QVariantMap();
    QTest::newRow("all coincident") << QPolygonF(50, QPointF(1, 1)) << QVariantMap();
    QTest::newRow("inner radius not below outer")
        << a << QVariantMap{{QStringLiteral("innerRadius"), 1.0}, {QStringLiteral("outerRadius"), 1.0}};
    QTest::newRow("no radial bins") << a << QVariantMap{{QStringLiteral("radialBins"), 0}};
    QTest::newRow("negative weight") << a << QVariantMap{{QStringLiteral("alpha"), -0.5}};
    QTest::newRow("bins not a number")
        << a << QVariantMap{{QStringLiteral("angularBins"), QStringLiteral("twelve")}};
    QTest::newRow("rotationInvariant not a bool")
        << a << QVariantMap{{QStringLiteral("rotationInvariant"), QStringLiteral("maybe")}};
}

void TestMatchShapeContext::refusesBadPlans()
{
    QFETCH(QPolygonF, points);
    QFETCH(QVariantMap, parameters);
    QVERIFY_THROWS_EXCEPTION(StageError, m_matcher->plan(points, parameters));
}

void TestMatchShapeContext::concurrentCostsEqualSerial()
{
    const QPolygonF v = glyphPoints(U'a');
    const std::unique_ptr<MatchPlan> p = plan(v);
    QVector<QPolygonF> warps;
    for (int k = 0; k < 64; ++k)
        warps << jittered(sheared(turned(v, 3.0 * k), 0.01 * k), 0.2 * k, unsigned(100 + k));
    QVector<MatchCosts> serial;
    for (const QPolygonF &w : warps)
        serial << p->cost(w, 0.7, 1.0);

    // Both threads score every warp, in opposite orders, at the same time.
    QVector<MatchCosts> first(warps.size());
    QVector<MatchCosts> second(warps.size());
    std::thread a([&] {
        for (int round = 0; round < 5; ++round)
            for (int k = 0; k < warps.size(); ++k)
                first[k] = p->cost(warps[k], 0.7, 1.0);
    });
    std::thread b([&] {
        for (int round = 0; round < 5; ++round)
            for (int k = int(warps.size()) - 1; k >= 0; --k)
                second[k] = p->cost(warps[k], 0.7, 1.0);
    });
    a.join();
    b.join();
    for (int k = 0; k < warps.size(); ++k) {
        QVERIFY2(first[k] == serial[k], QByteArray(describe(first[k]) + " vs " + describe(serial[k])));
        QVERIFY2(second[k] == serial[k], QByteArray(describe(second[k]) + " vs " + describe(serial[k])));
    }
    QVERIFY(serial.first() != serial.last());
}

void TestMatchShapeContext::histogramsSumToOne_data()
{
    QTest::addColumn<QPolygonF>("points");
    QTest::addColumn<int>("radial");
    QTest::addColumn<int>("angular");
    QTest::newRow("a, 5 x 12") << glyphPoints(U'a') << 5 << 12;
    QTest::newRow("g, 5 x 12") << glyphPoints(U'g') << 5 << 12;
    QTest::newRow("circle, 3 x 7") << circle(kSamples) << 3 << 7;
    QTest::newRow("cloud, 1 x 1") << cloud(40, 9) << 1 << 1;
}

void TestMatchShapeContext::histogramsSumToOne()
{
    QFETCH(QPolygonF, points);
    QFETCH(int, radial);
    QFETCH(int, angular);
    ShapeContextBins bins;
    bins.radial = radial;
    bins.angular = angular;
    QVERIFY(bins.problem().isEmpty());
    const ShapeContexts contexts(bins);
    const std::vector<float> h = contexts.compute(points);
    QCOMPARE(h.size(), size_t(points.size()) * size_t(bins.count()));
    for (int i = 0; i < points.size(); ++i) {
        const float *row = h.data() + size_t(i) * size_t(bins.count());
        const double sum = std::accumulate(row, row + bins.count(), 0.0);
        QVERIFY2(std::abs(sum - 1.0) < 1e-5, qPrintable(QStringLiteral("point %1: %2").arg(i).arg(sum)));
        QVERIFY(std::all_of(row, row + bins.count(), [](float x) { return x >= 0.0f; }));
    }
}

void TestMatchShapeContext::farPointsAreCountedNowhere()
{
    // 30 points on a small circle and one far away: the mean distance is about 9 (the outlier's
    // 30 distances of 100 over 465 pairs), so every distance to the outlier is beyond 2 × mean.
    QPolygonF points = circle(30, 2.0);
    points << QPointF(150, 50);
    const ShapeContexts contexts{ShapeContextBins()};
    const std::vector<float> h = contexts.compute(points);
    const int n = ShapeContextBins().count();
    QCOMPARE(h.size(), size_t(31 * n));
    const float *outlier = h.data() + size_t(30 * n);
    QVERIFY(std::all_of(outlier, outlier + n, [](float x) { return x == 0.0f; }));
    for (int i = 0; i < 30; ++i) {
        const float *row = h.data() + size_t(i * n);
        QVERIFY(std::abs(std::accumulate(row, row + n, 0.0) - 1.0) < 1e-5);
        // 29 neighbours counted, the outlier not: every value a multiple of 1/29.
        for (int k = 0; k < n; ++k)
            QVERIFY(std::abs(row[k] * 29.0 - std::round(row[k] * 29.0)) < 1e-4);
    }
}

void TestMatchShapeContext::radialBinEdges_data()
{
    QTest::addColumn<double>("distance");
    QTest::addColumn<int>("bin");
    // Edges 1/8, 1/4, 1/2, 1, 2 (Belongie et al.'s logspace(1/8, 2, 5)).
    QTest::newRow("coincident") << 0.0 << 0;
    QTest::newRow("below the inner radius") << 0.1 << 0;
    QTest::newRow("at 1/8") << 0.125 << 1;
    QTest::newRow("0.3") << 0.3 << 2;
    QTest::newRow("just below 1") << 0.999 << 3;
    QTest::newRow("the mean distance") << 1.0 << 4;
    QTest::newRow("just below 2") << 1.999 << 4;
    QTest::newRow("at the outer radius: nowhere") << 2.0 << 5;
    QTest::newRow("far: nowhere") << 100.0 << 5;
}

void TestMatchShapeContext::radialBinEdges()
{
    QFETCH(double, distance);
    QFETCH(int, bin);
    QCOMPARE(ShapeContexts(ShapeContextBins()).radialBin(distance), bin);
}

void TestMatchShapeContext::angularBinsClearTheAxes_data()
{
    QTest::addColumn<QPointF>("direction");
    QTest::addColumn<int>("bin");
    // Twelve bins of 30° from +x towards +y (down on screen), bin k spanning [30k − 22.5°,
    // 30k + 7.5°): no edge on an axis or a diagonal.
    const auto at = [](double degrees) {
        return QPointF(std::cos(degrees * kPi / 180), std::sin(degrees * kPi / 180));
    };
    QTest::newRow("+x") << QPointF(1, 0) << 0;
    QTest::newRow("7° below +x") << at(7.0) << 0;
    QTest::newRow("8° below +x") << at(8.0) << 1;
    QTest::newRow("22° above +x") << at(-22.0) << 0;
    QTest::newRow("23° above +x") << at(-23.0) << 11;
    QTest::newRow("45°") << QPointF(1, 1) << 2;
    QTest::newRow("+y") << QPointF(0, 3) << 3;
    QTest::newRow("135°") << QPointF(-1, 1) << 5;
    QTest::newRow("−x") << QPointF(-2, 0) << 6;
    QTest::newRow("−x, a hair below") << QPointF(-2, 1e-12) << 6;
    QTest::newRow("−x, a hair above") << QPointF(-2, -1e-12) << 6;
    QTest::newRow("200°") << at(200.0) << 7;
    QTest::newRow("−y") << QPointF(0, -1) << 9;
    QTest::newRow("−45°") << QPointF(1, -1) << 11;
    QTest::newRow("coincident (as +y)") << QPointF(0, 0) << 3;
}

void TestMatchShapeContext::angularBinsClearTheAxes()
{
    QFETCH(QPointF, direction);
    QFETCH(int, bin);
    const ShapeContexts contexts{ShapeContextBins()};
    QCOMPARE(contexts.angularBin(direction.x(), direction.y()), bin);
    // Scale does not move a direction to another bin.
    QCOMPARE(contexts.angularBin(1e3 * direction.x(), 1e3 * direction.y()), bin);
}

void TestMatchShapeContext::chiSquaredValues()
{
    using callipack::match::chiSquared;
    const float a[4] = {0.5f, 0.5f, 0.0f, 0.0f};
    const float b[4] = {0.5f, 0.0f, 0.5f, 0.0f};
    const float c[4] = {0.0f, 0.0f, 0.25f, 0.75f};
    const float empty[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    QCOMPARE(chiSquared(a, a, 4), 0.0);
    QCOMPARE(chiSquared(empty, empty, 4), 0.0);
    QCOMPARE(chiSquared(a, c, 4), 1.0);     // disjoint
    QCOMPARE(chiSquared(a, b, 4), 0.5);     // ½ (0.25/0.5 + 0.25/0.5)
    QCOMPARE(chiSquared(a, empty, 4), 0.5); // Belongie's normalisation: an empty histogram
    QCOMPARE(chiSquared(a, b, 4), chiSquared(b, a, 4));
    const float rows1[8] = {0.5f, 0.5f, 0.0f, 0.0f, 0.5f, 0.5f, 0.0f, 0.0f};
    const float rows2[8] = {0.5f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.25f, 0.75f};
    QCOMPARE(callipack::match::meanChiSquared(rows1, rows2, 2, 4), 0.75);
}

QTEST_GUILESS_MAIN(TestMatchShapeContext)
void TestMatchShapeContext::uprightUnfoldedCorrespondencesRankFirst()
{
    // The legibility gate of matchGlyphs(): rank before Δ; Δo = |θ|/π.
    using callipack::stages::correspondenceRank;
    constexpr double pi = 3.14159265358979323846;
    callipack::model::MatchCosts upright;
    upright.orientation = 0.1; // 18°
    callipack::model::MatchCosts turned;
    turned.orientation = 0.5; // a quarter turn
    callipack::model::MatchCosts limit;
    limit.orientation = 0.25; // exactly 45°
    QCOMPARE(correspondenceRank(false, upright, pi / 4), 0);
    QCOMPARE(correspondenceRank(false, limit, pi / 4), 0);
    QCOMPARE(correspondenceRank(false, turned, pi / 4), 1);
    QCOMPARE(correspondenceRank(true, upright, pi / 4), 2);
    QCOMPARE(correspondenceRank(true, turned, pi / 4), 2);
    // A limit of π or more turns the gate off: only folding ranks.
    QCOMPARE(correspondenceRank(false, turned, pi), 0);
    callipack::model::MatchCosts halfTurn;
    halfTurn.orientation = 1.0;
    QCOMPARE(correspondenceRank(false, halfTurn, pi), 0);
    QCOMPARE(callipack::stages::MatchSettings().maxRotation, pi / 4);
}

#include "tst_match_shapecontext.moc"
