// SPDX-License-Identifier: GPL-3.0-or-later
// style-rough through the registry, as the application uses it: the built module.
#include <support/plugin_test_support.h>
#include <support/style_test_support.h>

#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/render_style.h>

#include <QFile>
#include <QImage>
#include <QPainter>
#include <QtTest>

using callipack::plugins::PluginInfo;
using callipack::plugins::PluginRegistry;
using callipack::stages::StyledPath;
using callipack::stages::StyleInput;
using namespace callipack::testing;

namespace {

/// A thick ring (a hole in the middle) of outer radius 60 around (100, 100).
StyleInput ring()
{
    StyleInput input;
    input.glyph.addEllipse(QPointF(100, 100), 60, 60);
    input.glyph.addEllipse(QPointF(100, 100), 25, 25);
    input.glyph.setFillRule(Qt::OddEvenFill);
    input.seed = 7;
    return input;
}

} // namespace

class TestStyleRough : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void declaresItsParameters();
    void sameSeedSamePaths();
    void differentSeedDifferentPaths_data();
    void differentSeedDifferentPaths();
    void amplitudeZeroIsTheGlyph();
    void boundaryIsPerturbed();
    void inkStaysInsideTheSubregion();
    void holesAreKept();
    void refusesBadParameters_data();
    void refusesBadParameters();
    void emptyGlyphDrawsNothing();

private:
    QVector<StyledPath> render(const StyleInput &input, const QVariantMap &parameters) const;

    PluginRegistry m_registry;
    callipack::stages::RenderStyle *m_style = nullptr;
};

void TestStyleRough::initTestCase()
{
    const QString error = callipack::testing::loadBuiltPlugin(m_registry, QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR),
                                                              QStringLiteral("style-rough"));
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QCOMPARE(m_registry.info(QStringLiteral("style-rough"))->stage, std::optional(callipack::plugins::Stage::RenderStyle));
    m_style = m_registry.renderStyle(QStringLiteral("style-rough"));
    QVERIFY(m_style);
}

QVector<StyledPath> TestStyleRough::render(const StyleInput &input,
                                           const QVariantMap &parameters) const
{
    return callipack::testing::renderWithSchema(m_registry, QStringLiteral("style-rough"), input, parameters);
}

void TestStyleRough::declaresItsParameters()
{
    const auto &schema = m_registry.info(QStringLiteral("style-rough"))->parameters;
    for (const char *name : {"color", "amplitude", "wavelength", "octaves", "seed"})
        QVERIFY2(schema.find(QString::fromLatin1(name)), name);
    const QString mismatch = callipack::testing::schemaMatchesSource(
        m_registry, QStringLiteral("style-rough"), QStringLiteral(CALLIPACK_STYLE_ROUGH_JSON));
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
}

void TestStyleRough::sameSeedSamePaths()
{
    const QVariantMap parameters{{QStringLiteral("seed"), 3}, {QStringLiteral("amplitude"), 4.0}};
    const auto a = render(ring(), parameters);
    const auto b = render(ring(), parameters);
    QCOMPARE(a.size(), 1);
    QCOMPARE(a, b);
    QCOMPARE(paintPaths(a), paintPaths(b));
}

void TestStyleRough::differentSeedDifferentPaths_data()
{
    QTest::addColumn<int>("parameterSeed");
    QTest::addColumn<quint32>("inputSeed");
    QTest::newRow("parameter seed") << 4 << quint32(7);
    QTest::newRow("glyph seed") << 3 << quint32(8);
}

void TestStyleRough::differentSeedDifferentPaths()
{
    QFETCH(int, parameterSeed);
    QFETCH(quint32, inputSeed);
    const QVariantMap base{{QStringLiteral("seed"), 3}, {QStringLiteral("amplitude"), 4.0}};
    QVariantMap other = base;
    other[QStringLiteral("seed")] = parameterSeed;
    StyleInput input = ring();
    input.seed = inputSeed;
    const auto a = render(ring(), base);
    const auto b = render(input, other);
    QVERIFY(a.first().path != b.first().path);
    const InkOverlap o = inkOverlap(paintPaths(a), paintPaths(b));
    QVERIFY2(o.a + o.b - 2 * o.both > 200, qPrintable(QString::number(o.a + o.b - 2 * o.both)));
}

void TestStyleRough::amplitudeZeroIsTheGlyph()
{
    const auto paths = render(ring(), {{QStringLiteral("amplitude"), 0.0}});
    QCOMPARE(paths.size(), 1);
    QCOMPARE(paths.first().fill, QColor(Qt::black));
    const InkOverlap o = inkOverlap(paintPaths(paths), paintFill(ring().glyph));
    const double iou = double(o.both) / (o.a + o.b - o.both);
    QVERIFY2(iou > 0.995, qPrintable(QString::number(iou)));
}

void TestStyleRough::boundaryIsPerturbed()
{
    // The default amplitude moves the edge visibly, but the shape stays the glyph's.
    const auto paths = render(ring(), {{QStringLiteral("amplitude"), 4.0}});
    const InkOverlap o = inkOverlap(paintPaths(paths), paintFill(ring().glyph));
    const double iou = double(o.both) / (o.a + o.b - o.both);
    QVERIFY2(iou < 0.97 && iou > 0.8, qPrintable(QString::number(iou)));
}

void TestStyleRough::inkStaysInsideTheSubregion()
{
    StyleInput input = ring();
    // A subregion hugging the glyph tightly: the rough edge would leave it without clipping.
    input.subregion.addEllipse(QPointF(100, 100), 61, 61);
    input.subregion.addRect(QRectF(90, 0, 20, 200)); // overlapping parts, winding rule
    input.subregion.setFillRule(Qt::WindingFill);
    const QImage styled = paintPaths(render(input, {{QStringLiteral("amplitude"), 6.0}}));
    const QImage region = paintFill(input.subregion);
    const QImage unclipped = paintPaths(render(ring(), {{QStringLiteral("amplitude"), 6.0}}));
    int outside = 0, outsideUnclipped = 0, inked = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x) {
            inked += isInk(styled, x, y);
            outside += isInk(styled, x, y) && !isInk(region, x, y);
            outsideUnclipped += isInk(unclipped, x, y) && !isInk(region, x, y);
        }
    QVERIFY(inked > 5000);
    QVERIFY2(outsideUnclipped > 50, "the test needs a subregion the rough edge crosses");
    // Only edge pixels may differ (the clipped path's curves are flattened): under 0.1 % of ink.
    QVERIFY2(outside * 1000 <= inked, qPrintable(QStringLiteral("%1 of %2").arg(outside).arg(inked)));
}

void TestStyleRough::holesAreKept()
{
    StyleInput input = ring();
    input.subregion.addRect(QRectF(0, 0, 200, 200));
    for (const QVariantMap &parameters :
         {QVariantMap{{QStringLiteral("amplitude"), 4.0}},
          QVariantMap{{QStringLiteral("amplitude"), 4.0}, {QStringLiteral("wavelength"), 40.0}}}) {
        for (const StyleInput &in : {ring(), input}) {
            const auto paths = render(in, parameters);
            QCOMPARE(paths.first().path.fillRule(), Qt::OddEvenFill);
            const QImage image = paintPaths(paths);
            QVERIFY(!isInk(image, 100, 100)); // the counter
            QVERIFY(!isInk(image, 110, 95));
            QVERIFY(isInk(image, 100, 58));   // the ring itself
            QVERIFY(isInk(image, 142, 100));
            QVERIFY(!isInk(image, 5, 5));
        }
    }
}

void TestStyleRough::refusesBadParameters_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QVariant>("value");
    QTest::newRow("colour by name") << "color" << QVariant(QStringLiteral("red"));
    QTest::newRow("negative amplitude") << "amplitude" << QVariant(-1.0);
    QTest::newRow("zero wavelength") << "wavelength" << QVariant(0.0);
    QTest::newRow("octaves not a number") << "octaves" << QVariant(QStringLiteral("many"));
}

void TestStyleRough::refusesBadParameters()
{
    QFETCH(QString, name);
    QFETCH(QVariant, value);
    QVERIFY_THROWS_EXCEPTION(callipack::stages::StageError,
                             m_style->render(ring(), {{name, value}}));
}

void TestStyleRough::emptyGlyphDrawsNothing()
{
    QVERIFY(m_style->render(StyleInput(), {}).isEmpty());
}

QTEST_GUILESS_MAIN(TestStyleRough)
#include "tst_style_rough.moc"
