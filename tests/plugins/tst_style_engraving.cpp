// SPDX-License-Identifier: GPL-3.0-or-later
// style-engraving through the registry, as the application uses it: the built module. Its marks
// come from the SDK's style helpers, so this also checks them where a style uses them.
#include <support/plugin_test_support.h>
#include <support/style_test_support.h>

#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/render_style.h>
#include <callipack/stages/stage_error.h>

#include <QtTest>

using callipack::plugins::PluginRegistry;
using callipack::stages::StyledPath;
using callipack::stages::StyleInput;
using namespace callipack::testing;

namespace {

const QString kId = QStringLiteral("style-engraving");

/// A thick ring: outer radius 70 around (100, 100), a counter of radius 30 (a glyph "o"),
/// winding on purpose (the style must leave the counter empty whatever rule comes in).
StyleInput ring()
{
    StyleInput input;
    input.glyph.addEllipse(QPointF(100, 100), 70, 70);
    input.glyph.addEllipse(QPointF(100, 100), 30, 30);
    input.glyph.setFillRule(Qt::WindingFill);
    input.seed = 5;
    return input;
}

QPainterPath oddEven(QPainterPath p)
{
    p.setFillRule(Qt::OddEvenFill);
    return p;
}

/// Whether (x, y) or a pixel next to it is ink: a mark whose edge runs along the area's edge
/// may rasterise into the boundary pixels the area's own fill leaves out.
bool nearInk(const QImage &image, int x, int y)
{
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u >= 0 && v >= 0 && u < image.width() && v < image.height() && isInk(image, u, v))
                return true;
        }
    return false;
}

/// Ink of `styled` in `area`, ink further than a pixel outside it, and the share of the area inked.
struct InkIn {
    int inside = 0, outside = 0, area = 0;
    double share() const { return area ? double(inside) / area : 0.0; }
};
InkIn inkIn(const QImage &styled, const QImage &area)
{
    InkIn r;
    for (int y = 0; y < styled.height(); ++y)
        for (int x = 0; x < styled.width(); ++x) {
            const bool a = isInk(area, x, y), s = isInk(styled, x, y);
            r.area += a;
            r.inside += a && s;
            r.outside += s && !nearInk(area, x, y);
        }
    return r;
}

} // namespace

class TestStyleEngraving : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void declaresItsParameters();
    void patternsInkTheGlyphAndLeaveTheCounter_data();
    void patternsInkTheGlyphAndLeaveTheCounter();
    void inkStaysInsideTheSubregion_data();
    void inkStaysInsideTheSubregion();
    void crossHatchingInksMoreThanHatching();
    void wavesBendTheLines();
    void sameSeedSameMarks();
    void anotherSeedOtherMarks();
    void outlineDoesNotMoveTheMarks();
    void refusesBadParameters_data();
    void refusesBadParameters();
    void tooFineASpacingFailsWithAMessage();
    void aGlyphThinnerThanAMarkIsFilled();
    void emptyGlyphDrawsNothing();

private:
    QVector<StyledPath> render(const StyleInput &input, const QVariantMap &parameters) const;

    PluginRegistry m_registry;
    callipack::stages::RenderStyle *m_style = nullptr;
};

void TestStyleEngraving::initTestCase()
{
    const QString error = loadBuiltPlugin(m_registry, QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR), kId);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    m_style = m_registry.renderStyle(kId);
    QVERIFY(m_style);
}

QVector<StyledPath> TestStyleEngraving::render(const StyleInput &input, const QVariantMap &parameters) const
{
    return callipack::testing::renderWithSchema(m_registry, kId, input, parameters);
}

void TestStyleEngraving::declaresItsParameters()
{
    const auto &schema = m_registry.info(kId)->parameters;
    for (const char *name : {"color", "pattern", "spacing", "angle", "width", "jitter", "wave", "outline", "seed"})
        QVERIFY2(schema.find(QString::fromLatin1(name)), name);
    QCOMPARE(schema.find(QStringLiteral("pattern"))->choices,
             QStringList({QStringLiteral("hatch"), QStringLiteral("cross-hatch"), QStringLiteral("stipple")}));
    const QString error = schemaMatchesSource(m_registry, kId, QStringLiteral(CALLIPACK_STYLE_ENGRAVING_JSON));
    QVERIFY2(error.isEmpty(), qPrintable(error));
}

void TestStyleEngraving::patternsInkTheGlyphAndLeaveTheCounter_data()
{
    QTest::addColumn<QString>("pattern");
    QTest::addColumn<double>("least");
    QTest::addColumn<double>("most");
    // Defaults: lines 1.2 px wide every 3 px ink about 40 % (the outline band adds to it);
    // dots 1.2 px across at least 3 px apart, a few per cent plus the band.
    QTest::newRow("hatch") << "hatch" << 0.3 << 0.7;
    QTest::newRow("cross-hatch") << "cross-hatch" << 0.5 << 0.9;
    QTest::newRow("stipple") << "stipple" << 0.05 << 0.4;
}

void TestStyleEngraving::patternsInkTheGlyphAndLeaveTheCounter()
{
    QFETCH(QString, pattern);
    QFETCH(double, least);
    QFETCH(double, most);
    const StyleInput input = ring();
    const QImage styled = paintPaths(render(input, {{QStringLiteral("pattern"), pattern}}));
    const InkIn ink = inkIn(styled, paintFill(oddEven(input.glyph)));
    QVERIFY2(ink.share() > least && ink.share() < most, qPrintable(QString::number(ink.share())));
    QCOMPARE(ink.outside, 0); // the counter and the outside stay paper
    // Marks all over the glyph, not in one corner: ink in each quadrant of the ring's body.
    for (const QPoint corner : {QPoint(40, 40), QPoint(140, 40), QPoint(40, 140), QPoint(140, 140)}) {
        int inked = 0;
        for (int y = corner.y(); y < corner.y() + 20; ++y)
            for (int x = corner.x(); x < corner.x() + 20; ++x)
                inked += isInk(styled, x, y);
        QVERIFY2(inked > 10, qPrintable(QStringLiteral("%1 at (%2, %3)").arg(inked).arg(corner.x()).arg(corner.y())));
    }
}

void TestStyleEngraving::inkStaysInsideTheSubregion_data()
{
    QTest::addColumn<QString>("pattern");
    QTest::addColumn<double>("wave");
    QTest::newRow("hatch") << "hatch" << 0.0;
    QTest::newRow("wavy hatch") << "hatch" << 1.0; // polylines cut by clipPolylines
    QTest::newRow("cross-hatch") << "cross-hatch" << 0.0;
    QTest::newRow("wavy cross-hatch") << "cross-hatch" << 0.5;
    QTest::newRow("stipple") << "stipple" << 0.0;
}

void TestStyleEngraving::inkStaysInsideTheSubregion()
{
    QFETCH(QString, pattern);
    QFETCH(double, wave);
    StyleInput input = ring();
    input.subregion.addRect(QRectF(0, 0, 120, 200)); // cuts the ring's right side off
    const QVariantMap parameters{{QStringLiteral("pattern"), pattern}, {QStringLiteral("width"), 3.0},
                                 {QStringLiteral("spacing"), 5.0}, {QStringLiteral("wave"), wave}};
    const QImage styled = paintPaths(render(input, parameters), QSize(200, 200), true);
    QPainterPath allowed = oddEven(input.glyph).intersected(input.subregion);
    const QImage area = paintFill(allowed);
    int outside = 0, inked = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x) {
            // Antialiased: any tint counts as ink here, so nothing may even touch the outside.
            const bool tinted = qRed(styled.pixel(x, y)) < 250;
            inked += tinted;
            outside += tinted && !nearInk(area, x, y);
        }
    QVERIFY(inked > 2000);
    QVERIFY2(outside == 0, qPrintable(QStringLiteral("%1 of %2").arg(outside).arg(inked)));
    for (int y = 0; y < 200; ++y)
        for (int x = 122; x < 200; ++x)
            QVERIFY2(qRed(styled.pixel(x, y)) == 255, qPrintable(QStringLiteral("ink at (%1, %2)").arg(x).arg(y)));
}

void TestStyleEngraving::crossHatchingInksMoreThanHatching()
{
    const QVariantMap hatch{{QStringLiteral("outline"), false}};
    QVariantMap cross = hatch;
    cross[QStringLiteral("pattern")] = QStringLiteral("cross-hatch");
    const QImage area = paintFill(oddEven(ring().glyph));
    const double one = inkIn(paintPaths(render(ring(), hatch)), area).share();
    const double two = inkIn(paintPaths(render(ring(), cross)), area).share();
    QVERIFY2(two > 1.3 * one, qPrintable(QStringLiteral("%1 vs %2").arg(two).arg(one)));
}

void TestStyleEngraving::wavesBendTheLines()
{
    const QVariantMap straight{{QStringLiteral("outline"), false}, {QStringLiteral("jitter"), 0.0}};
    QVariantMap wavy = straight;
    wavy[QStringLiteral("wave")] = 1.0;
    const QImage area = paintFill(oddEven(ring().glyph));
    const QVector<StyledPath> a = render(ring(), straight), b = render(ring(), wavy);
    QCOMPARE(b.size(), 1);
    // More points than straight lines' two a line, and about as much ink over the glyph.
    QVERIFY(b.first().path.elementCount() > 5 * a.first().path.elementCount());
    const double one = inkIn(paintPaths(a), area).share(), two = inkIn(paintPaths(b), area).share();
    QVERIFY2(two > 0.7 * one && two < 1.5 * one, qPrintable(QStringLiteral("%1 vs %2").arg(two).arg(one)));
    QVERIFY(inkOverlap(paintPaths(a), paintPaths(b)).iou() < 0.8);
}

void TestStyleEngraving::sameSeedSameMarks()
{
    for (const QString &pattern : {QStringLiteral("hatch"), QStringLiteral("stipple")}) {
        const QVariantMap parameters{{QStringLiteral("pattern"), pattern}, {QStringLiteral("seed"), 3}};
        QCOMPARE(render(ring(), parameters), render(ring(), parameters));
    }
}

void TestStyleEngraving::anotherSeedOtherMarks()
{
    for (const QString &pattern : {QStringLiteral("hatch"), QStringLiteral("stipple")}) {
        const QVariantMap parameters{{QStringLiteral("pattern"), pattern}, {QStringLiteral("outline"), false}};
        StyleInput other = ring();
        other.seed = 6; // the next glyph
        const InkOverlap o = inkOverlap(paintPaths(render(ring(), parameters)), paintPaths(render(other, parameters)));
        QVERIFY2(o.iou() < 0.9, qPrintable(QStringLiteral("%1: %2").arg(pattern).arg(o.iou())));
        // With no jitter every hatched glyph is alike (the lines are anchored to the drawing).
        if (pattern == QLatin1String("hatch")) {
            QVariantMap still = parameters;
            still[QStringLiteral("jitter")] = 0.0;
            QCOMPARE(render(ring(), still), render(other, still));
        }
    }
}

void TestStyleEngraving::outlineDoesNotMoveTheMarks()
{
    // Each pass draws from its own random stream: the outline on or off leaves the dots as they are.
    const QVariantMap with{{QStringLiteral("pattern"), QStringLiteral("stipple")}, {QStringLiteral("outline"), true}};
    QVariantMap without = with;
    without[QStringLiteral("outline")] = false;
    const QVector<StyledPath> a = render(ring(), with), b = render(ring(), without);
    QCOMPARE(a.size(), 2);
    QCOMPARE(b.size(), 1);
    QCOMPARE(a.last(), b.first());
    QVERIFY(a.first().stroke.isValid()); // the band is a stroke of the shrunk outline
}

void TestStyleEngraving::refusesBadParameters_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QVariant>("value");
    QTest::newRow("pattern") << "pattern" << QVariant(QStringLiteral("zigzag"));
    QTest::newRow("spacing 0") << "spacing" << QVariant(0.0);
    QTest::newRow("width NaN") << "width" << QVariant(std::nan(""));
    QTest::newRow("jitter 2") << "jitter" << QVariant(2.0);
    QTest::newRow("colour") << "color" << QVariant(QStringLiteral("black"));
}

void TestStyleEngraving::refusesBadParameters()
{
    QFETCH(QString, name);
    QFETCH(QVariant, value);
    // The host resolves the schema first; the style checks again for callers that do not.
    QVERIFY_THROWS_EXCEPTION(callipack::stages::StageError, render(ring(), {{name, value}}));
    QVERIFY_THROWS_EXCEPTION(callipack::stages::StageError, m_style->render(ring(), {{name, value}}));
}

void TestStyleEngraving::tooFineASpacingFailsWithAMessage()
{
    StyleInput huge;
    huge.glyph.addRect(QRectF(0, 0, 3000, 3000));
    try {
        m_style->render(huge, {{QStringLiteral("pattern"), QStringLiteral("stipple")}, {QStringLiteral("spacing"), 1.0}});
        QFAIL("a stipple of about 6 million dots was drawn");
    } catch (const callipack::stages::StageError &e) {
        QVERIFY2(e.message().startsWith(kId) && e.message().contains(QStringLiteral("larger spacing")), qPrintable(e.message()));
    }
}

void TestStyleEngraving::aGlyphThinnerThanAMarkIsFilled()
{
    // Strokes 2 px wide, marks 3 px: nothing would fit inside, so the glyph is filled, not lost.
    StyleInput thin;
    thin.glyph.addRect(QRectF(50, 20, 2, 150));
    const QVector<StyledPath> paths = render(thin, {{QStringLiteral("width"), 3.0}});
    QCOMPARE(paths.size(), 1);
    QVERIFY(paths.first().fill.isValid());
    const InkIn ink = inkIn(paintPaths(paths), paintFill(thin.glyph));
    QVERIFY2(ink.share() > 0.9, qPrintable(QString::number(ink.share())));
    QCOMPARE(ink.outside, 0);
}

void TestStyleEngraving::emptyGlyphDrawsNothing()
{
    QVERIFY(render(StyleInput(), {}).isEmpty());
    StyleInput apart = ring();
    apart.subregion.addRect(QRectF(500, 500, 10, 10)); // the subregion misses the glyph
    QVERIFY(render(apart, {}).isEmpty());
}

QTEST_GUILESS_MAIN(TestStyleEngraving)
#include "tst_style_engraving.moc"
