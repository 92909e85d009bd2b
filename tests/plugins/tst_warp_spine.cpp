// SPDX-License-Identifier: GPL-3.0-or-later
// warp-spine (issue 13, item 3): the glyph's centre line and the letter drawn again around it —
// through the registry as the application loads it, and its skeleton and plan directly.
#include "skeleton.h"
#include "spine_warp_plan.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/geometry/topology.h>
#include <callipack/plugins/plugin_registry.h>

#include <QPainterPath>
#include <QtTest>

#include <opencv2/imgproc.hpp>

using callipack::plugins::PluginInfo;
using callipack::plugins::PluginRegistry;
using callipack::stages::StageError;
using callipack::stages::WarpInput;
using callipack::stages::WarpOutput;
using namespace callipack;

namespace {

QPolygonF ellipse(QPointF centre, double rx, double ry, int n = 160)
{
    QPolygonF p;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * 3.14159265358979 * i / n;
        p << centre + QPointF(rx * std::cos(a), ry * std::sin(a));
    }
    return p;
}

QPainterPath filled(const QVector<QPolygonF> &contours)
{
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    for (const QPolygonF &c : contours) {
        path.addPolygon(c);
        path.closeSubpath();
    }
    return path;
}

} // namespace

class TestWarpSpine : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void isLoadedFromTheBuildTree();
    void thinningKeepsPiecesAndHoles_data();
    void thinningKeepsPiecesAndHoles();
    void skeletonOfLetters_data();
    void skeletonOfLetters();
    void serifsArePruned();
    void degenerateGlyphs_data();
    void degenerateGlyphs();
    void letterIsDrawnWholeInsideItsRegion_data();
    void letterIsDrawnWholeInsideItsRegion();
    void heavierWhereThereIsRoomButCountersStayOpen();
    void largerThanTheHullWarpsInscribedCopy();
    void badInput_data();
    void badInput();
    void isDeterministic();

private:
    QVector<QPolygonF> glyph(const QString &family, char32_t c, double size = 100.0) const;
    std::unique_ptr<callipack::stages::WarpPlan> plan(const WarpInput &input, const QVariantMap &parameters = {}) const;

    PluginRegistry m_registry;
    callipack::stages::Warper *m_warper = nullptr;
    geometry::GlyphProvider m_glyphs;
};

void TestWarpSpine::initTestCase()
{
    m_registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
    const PluginInfo *info = m_registry.info(QStringLiteral("warp-spine"));
    QVERIFY2(info, CALLIPACK_BUILT_PLUGIN_DIR);
    QVERIFY2(info->status == PluginInfo::Status::Loaded, qPrintable(info->error));
    m_warper = m_registry.warper(QStringLiteral("warp-spine"));
    QVERIFY(m_warper);
}

QVector<QPolygonF> TestWarpSpine::glyph(const QString &family, char32_t c, double size) const
{
    QString error;
    const auto outline = m_glyphs.outline(family, c, &error);
    if (!outline)
        qFatal("%s", qPrintable(error));
    return geometry::flattenPath(outline->path * QTransform::fromScale(size, size), 0.05);
}

std::unique_ptr<callipack::stages::WarpPlan> TestWarpSpine::plan(const WarpInput &input, const QVariantMap &parameters) const
{
    QString error;
    const auto resolved = m_registry.info(QStringLiteral("warp-spine"))->parameters.resolve(parameters, &error);
    if (!resolved)
        qFatal("parameters refused: %s", qPrintable(error));
    return m_warper->plan(input, *resolved);
}

void TestWarpSpine::isLoadedFromTheBuildTree()
{
    const PluginInfo *info = m_registry.info(QStringLiteral("warp-spine"));
    QCOMPARE(info->stage, std::optional(callipack::plugins::Stage::Warper));
    QCOMPARE(info->iid, QStringLiteral(CALLIPACK_WARPER_IID));
    for (const char *name : {"offer", "weight", "counters", "spur", "thinnest"})
        QVERIFY2(info->parameters.find(QLatin1String(name)), name);
    // Not offered unless asked for: the hull warp alone reads better (docs).
    QCOMPARE(info->parameters.find(QStringLiteral("offer"))->defaultValue.toBool(), false);
}

void TestWarpSpine::thinningKeepsPiecesAndHoles_data()
{
    QTest::addColumn<int>("shape");
    QTest::newRow("ring") << 0;
    QTest::newRow("two bars") << 1;
    QTest::newRow("figure eight") << 2;
    QTest::newRow("thick plus") << 3;
}

void TestWarpSpine::thinningKeepsPiecesAndHoles()
{
    QFETCH(int, shape);
    cv::Mat1b image = cv::Mat1b::zeros(120, 160);
    switch (shape) {
    case 0: cv::circle(image, {80, 60}, 40, 255, -1); cv::circle(image, {80, 60}, 18, 0, -1); break;
    case 1: cv::rectangle(image, {10, 10}, {60, 30}, 255, -1); cv::rectangle(image, {80, 50}, {150, 80}, 255, -1); break;
    case 2:
        cv::circle(image, {55, 60}, 35, 255, -1);
        cv::circle(image, {110, 60}, 35, 255, -1);
        cv::circle(image, {55, 60}, 12, 0, -1);
        cv::circle(image, {110, 60}, 12, 0, -1);
        break;
    case 3: cv::rectangle(image, {60, 10}, {100, 110}, 255, -1); cv::rectangle(image, {10, 40}, {150, 80}, 255, -1); break;
    }
    const geometry::Topology before = geometry::rasterTopology(image.data, image.cols, image.rows, image.step, 0.0);
    const int ink = cv::countNonZero(image);
    spine::thin(image);
    const geometry::Topology after = geometry::rasterTopology(image.data, image.cols, image.rows, image.step, 0.0);
    QCOMPARE(after, before);
    QVERIFY(cv::countNonZero(image) < ink / 5); // one pixel wide
    // No pixel of the skeleton is a removable corner: 4-neighbour blocks of 2 × 2 are gone.
    for (int y = 1; y + 1 < image.rows; ++y)
        for (int x = 1; x + 1 < image.cols; ++x)
            QVERIFY(!(image(y, x) && image(y + 1, x) && image(y, x + 1) && image(y + 1, x + 1)));
}

void TestWarpSpine::skeletonOfLetters_data()
{
    QTest::addColumn<QString>("family");
    QTest::addColumn<QString>("letter");
    QTest::addColumn<int>("loops"); // independent loops of the centre line: the counters
    QTest::addColumn<int>("pieces");
    const QString sans = QStringLiteral("DejaVu Sans:bold");
    QTest::newRow("o") << sans << "o" << 1 << 1;
    QTest::newRow("l") << sans << "l" << 0 << 1;
    QTest::newRow("i") << sans << "i" << 0 << 2;
    QTest::newRow("B") << sans << "B" << 2 << 1;
    QTest::newRow("g serif") << QStringLiteral("DejaVu Serif:bold") << "g" << 1 << 1;
}

void TestWarpSpine::skeletonOfLetters()
{
    QFETCH(QString, family);
    QFETCH(QString, letter);
    QFETCH(int, loops);
    QFETCH(int, pieces);
    const QVector<QPolygonF> g = glyph(family, letter.toUcs4().first());
    const spine::Skeleton s = spine::skeletonOf(g);
    QVERIFY(!s.isEmpty());
    QCOMPARE(s.loops(), loops);
    QCOMPARE(s.pieces(), pieces);
    // Every centre-line point lies inside the glyph, with a positive half-width no larger than
    // the glyph.
    const QPainterPath ink = filled(g);
    const QRectF box = ink.boundingRect();
    QCOMPARE(s.points.size(), s.radii.size());
    int outside = 0;
    for (int i = 0; i < s.points.size(); ++i) {
        outside += !ink.contains(s.points[i]);
        QVERIFY(s.radii[i] > 0 && s.radii[i] < std::max(box.width(), box.height()) / 2);
    }
    QVERIFY2(outside <= s.points.size() / 50, qPrintable(QStringLiteral("%1 of %2 points outside").arg(outside).arg(s.points.size())));
}

void TestWarpSpine::serifsArePruned()
{
    // A stem with a short knob on its side (a serif, a terminal): thinning gives the knob a
    // branch of its own, pruning takes it away and keeps the stem whole.
    auto ends = [](const spine::Skeleton &s) {
        QVector<int> degree(s.points.size(), 0);
        for (const auto &[a, b] : s.links)
            ++degree[a], ++degree[b];
        return int(std::count(degree.cbegin(), degree.cend(), 1));
    };
    const QVector<QPolygonF> stem{QPolygonF(QRectF(0, 0, 20, 120)).united(QPolygonF(QRectF(18, 50, 9, 9)))};
    const spine::Skeleton raw = spine::skeletonOf(stem, 128, 0.0);
    const spine::Skeleton pruned = spine::skeletonOf(stem, 128, 1.6);
    QVERIFY2(ends(raw) >= 3, qPrintable(QString::number(ends(raw))));
    QCOMPARE(ends(pruned), 2);
    QCOMPARE(pruned.pieces(), 1);
    QVERIFY(pruned.points.boundingRect().height() > 90); // the stem is not shortened away
}

void TestWarpSpine::degenerateGlyphs_data()
{
    QTest::addColumn<QVector<QPolygonF>>("contours");
    QTest::addColumn<int>("pieces");
    QTest::newRow("a period") << glyph(QStringLiteral("DejaVu Sans:bold"), U'.') << 1;
    QTest::newRow("a colon") << glyph(QStringLiteral("DejaVu Sans:bold"), U':') << 2;
    QTest::newRow("a hairline") << QVector<QPolygonF>{QPolygonF(QRectF(0, 0, 80, 0.6))} << 1;
    QTest::newRow("a tiny dot") << QVector<QPolygonF>{ellipse(QPointF(5, 5), 0.8, 0.8)} << 1;
}

void TestWarpSpine::degenerateGlyphs()
{
    // A skeleton that degenerates (a dot, a hairline) still gives a centre line, and the
    // letter is drawn with its pieces.
    QFETCH(QVector<QPolygonF>, contours);
    QFETCH(int, pieces);
    const spine::Skeleton s = spine::skeletonOf(contours);
    QVERIFY(!s.isEmpty());
    const QPolygonF region = ellipse(QPointF(200, 150), 120, 90);
    const auto p = plan({contours, region, 100, {region}});
    const WarpOutput out = p->warp(0);
    QVERIFY(!out.outline.isEmpty());
    QCOMPARE(geometry::pathTopology(filled(out.outline)).pieces, pieces);
}

void TestWarpSpine::letterIsDrawnWholeInsideItsRegion_data()
{
    QTest::addColumn<QString>("letter");
    QTest::addColumn<QPolygonF>("region");
    QTest::newRow("a in an ellipse") << QStringLiteral("a") << ellipse(QPointF(150, 120), 110, 80);
    QTest::newRow("B in a tall ellipse") << QStringLiteral("B") << ellipse(QPointF(100, 150), 60, 130);
    QTest::newRow("m in a wide ellipse") << QStringLiteral("m") << ellipse(QPointF(200, 80), 180, 60);
}

void TestWarpSpine::letterIsDrawnWholeInsideItsRegion()
{
    QFETCH(QString, letter);
    QFETCH(QPolygonF, region);
    const QVector<QPolygonF> g = glyph(QStringLiteral("URW Bookman:bold"), letter.toUcs4().first());
    const auto p = plan({g, region, 100, {region}});
    QCOMPARE(p->shiftCount(), 3);
    QPainterPath inside;
    inside.addPolygon(region);
    for (int k = 0; k < p->shiftCount(); ++k) {
        const WarpOutput out = p->warp(k);
        const QPainterPath drawn = filled(out.outline);
        QCOMPARE(geometry::pathTopology(drawn), geometry::glyphTopology(filled(g) * QTransform::fromScale(0.01, 0.01)));
        const QPainterPath outside = drawn.subtracted(inside);
        double spill = 0.0;
        for (const QPolygonF &c : geometry::flattenPath(outside, 0.25))
            spill += std::abs(geometry::signedArea(c));
        QVERIFY2(spill < 0.005 * out.warpedArea, qPrintable(QStringLiteral("shift %1: %2 px² outside").arg(k).arg(spill)));
        // Scoring sees the same points as the drawing, without drawing.
        const WarpOutput scored = p->warpForScoring(k);
        QVERIFY(scored.outline.isEmpty());
        QCOMPARE(scored.warpedPoints, out.warpedPoints);
        QVERIFY(scored.warpedArea > 0 && scored.warpedArea <= scored.regionArea);
    }
    // The sizes go down: shift 0 is the largest placement.
    QVERIFY(p->warp(0).warpedPoints.boundingRect().width() > p->warp(2).warpedPoints.boundingRect().width());
}

void TestWarpSpine::heavierWhereThereIsRoomButCountersStayOpen()
{
    // A sans "o" in a wide ring-shaped room: the strokes may grow to `weight`, but the counter
    // keeps at least `counters` of its area at the letter's own weight.
    const QVector<QPolygonF> o = glyph(QStringLiteral("DejaVu Sans:bold"), U'o');
    const QPolygonF region = ellipse(QPointF(150, 150), 110, 110);
    const auto own = plan({o, region, 100, {region}}, {{QStringLiteral("weight"), 1.0}});
    const auto heavy = plan({o, region, 100, {region}}, {{QStringLiteral("weight"), 1.6}, {QStringLiteral("counters"), 0.5}});
    const auto *spine = dynamic_cast<const spine::SpineWarpPlan *>(heavy.get());
    QVERIFY(spine);
    QVERIFY(spine->weightOf(0) > 1.0);
    const WarpOutput a = own->warp(0), b = heavy->warp(0);
    QVERIFY2(b.warpedArea > 1.05 * a.warpedArea, qPrintable(QStringLiteral("%1 vs %2").arg(b.warpedArea).arg(a.warpedArea)));
    auto counter = [](const WarpOutput &out) {
        const QVector<int> depth = geometry::nestingDepths(out.outline);
        double holes = 0.0;
        for (int c = 0; c < out.outline.size(); ++c)
            if (depth[c] % 2)
                holes += std::abs(geometry::signedArea(out.outline[c]));
        return holes;
    };
    QVERIFY(counter(a) > 0);
    QVERIFY2(counter(b) >= 0.45 * counter(a), qPrintable(QStringLiteral("%1 of %2").arg(counter(b)).arg(counter(a))));
    QCOMPARE(geometry::pathTopology(filled(b.outline)), (geometry::Topology{1, 1}));
}

void TestWarpSpine::largerThanTheHullWarpsInscribedCopy()
{
    // Only the centre line must keep room inside (strokes near the boundary are drawn
    // thinner): the letter is placed larger than a copy whose whole outline fits.
    const QVector<QPolygonF> g = glyph(QStringLiteral("DejaVu Sans:bold"), U'T');
    const QPolygonF region = ellipse(QPointF(150, 150), 100, 100);
    const WarpOutput out = plan({g, region, 100, {region}})->warp(0);
    QPainterPath inside;
    inside.addPolygon(region);
    // The largest upright copy of the outline that fits: shrink the glyph until it does.
    const QPainterPath ink = filled(g);
    double largest = 0.0;
    for (double s = 3.0; s > 0.1 && largest == 0.0; s -= 0.01) {
        QTransform t;
        t.translate(150, 150);
        t.scale(s, s);
        t.translate(-ink.boundingRect().center().x(), -ink.boundingRect().center().y());
        if (inside.contains(t.map(ink)))
            largest = s * ink.boundingRect().height();
    }
    QVERIFY(largest > 0);
    QVERIFY2(out.warpedPoints.boundingRect().height() > 1.05 * largest * 0.8,
             qPrintable(QStringLiteral("%1 vs %2").arg(out.warpedPoints.boundingRect().height()).arg(largest)));
}

void TestWarpSpine::badInput_data()
{
    QTest::addColumn<QVector<QPolygonF>>("glyph");
    QTest::addColumn<QPolygonF>("region");
    QTest::addColumn<QVariantMap>("parameters");
    QTest::addColumn<QString>("message");
    const QVector<QPolygonF> a = glyph(QStringLiteral("DejaVu Sans:bold"), U'a');
    const QPolygonF region = ellipse(QPointF(100, 100), 60, 60);
    QTest::newRow("no glyph") << QVector<QPolygonF>{} << region << QVariantMap() << QStringLiteral("no centre line");
    QTest::newRow("collinear glyph") << QVector<QPolygonF>{QPolygonF({{0, 0}, {5, 0}, {10, 0}})} << region << QVariantMap()
                                     << QStringLiteral("no centre line");
    QTest::newRow("region without area") << a << QPolygonF({{0, 0}, {1, 0}, {2, 0}}) << QVariantMap() << QStringLiteral("too thin");
    QTest::newRow("NaN region") << a << QPolygonF({{0, 0}, {qQNaN(), 0}, {2, 3}}) << QVariantMap() << QStringLiteral("not a usable polygon");
    QTest::newRow("weight out of range") << a << region << QVariantMap{{QStringLiteral("weight"), 9}} << QStringLiteral("\"weight\" must be");
    QTest::newRow("counters not a number") << a << region << QVariantMap{{QStringLiteral("counters"), QStringLiteral("many")}}
                                           << QStringLiteral("\"counters\" must be");
}

void TestWarpSpine::badInput()
{
    QFETCH(QVector<QPolygonF>, glyph);
    QFETCH(QPolygonF, region);
    QFETCH(QVariantMap, parameters);
    QFETCH(QString, message);
    try {
        m_warper->plan({glyph, region, 100, {region}}, parameters);
        QFAIL("no StageError");
    } catch (const StageError &e) {
        QVERIFY2(e.message().contains(message), qPrintable(e.message()));
    }
}

void TestWarpSpine::isDeterministic()
{
    const QVector<QPolygonF> g = glyph(QStringLiteral("URW Bookman:bold"), U'g');
    const QPolygonF region = ellipse(QPointF(120, 120), 90, 100);
    const WarpOutput a = plan({g, region, 100, {region}})->warp(1);
    const WarpOutput b = plan({g, region, 100, {region}})->warp(1);
    QCOMPARE(a.outline, b.outline);
    QCOMPARE(a.warpedPoints, b.warpedPoints);
}

QTEST_MAIN(TestWarpSpine)
#include "tst_warp_spine.moc"
