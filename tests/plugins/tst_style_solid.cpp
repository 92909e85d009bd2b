// SPDX-License-Identifier: GPL-3.0-or-later
// style-solid as the application uses it: the built module, found and loaded by the registry.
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
using callipack::stages::ParameterSpec;
using callipack::stages::StyledPath;
using callipack::stages::StyleInput;

namespace {

/// A ring: two concentric circles drawn in the same direction, so only odd-even filling leaves
/// the hole empty (the input's own rule is winding on purpose).
StyleInput ring()
{
    StyleInput input;
    input.glyph.addEllipse(QPointF(50, 50), 40, 40);
    input.glyph.addEllipse(QPointF(50, 50), 20, 20);
    input.glyph.setFillRule(Qt::WindingFill);
    return input;
}

bool near(QRgb actual, QColor expected, int tolerance = 2)
{
    return qAbs(qRed(actual) - expected.red()) <= tolerance
        && qAbs(qGreen(actual) - expected.green()) <= tolerance
        && qAbs(qBlue(actual) - expected.blue()) <= tolerance;
}

QByteArray describe(QRgb pixel)
{
    return QColor::fromRgba(pixel).name(QColor::HexArgb).toLatin1();
}

} // namespace

class TestStyleSolid : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void isLoadedFromTheBuildTree();
    void declaresItsParameters();
    void ringHasInkAndAHole();
    void colourIsRespected_data();
    void colourIsRespected();
    void opacityBlends();
    void refusesBadParameters_data();
    void refusesBadParameters();
    void emptyGlyphDrawsNothing();
    void isDeterministic();

private:
    QVector<StyledPath> render(const QVariantMap &parameters) const;

    PluginRegistry m_registry;
    callipack::stages::RenderStyle *m_style = nullptr;
};

void TestStyleSolid::initTestCase()
{
    const QString error = callipack::testing::loadBuiltPlugin(m_registry, QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR),
                                                              QStringLiteral("style-solid"));
    QVERIFY2(error.isEmpty(), qPrintable(error));
    m_style = m_registry.renderStyle(QStringLiteral("style-solid"));
    QVERIFY(m_style);
}

QVector<StyledPath> TestStyleSolid::render(const QVariantMap &parameters) const
{
    // As the application does: the schema's defaults overridden by the given values.
    QString error;
    const auto resolved =
        m_registry.info(QStringLiteral("style-solid"))->parameters.resolve(parameters, &error);
    if (!resolved)
        qFatal("parameters refused: %s", qPrintable(error));
    return m_style->render(ring(), *resolved);
}

void TestStyleSolid::isLoadedFromTheBuildTree()
{
    const PluginInfo *info = m_registry.info(QStringLiteral("style-solid"));
    QCOMPARE(info->path, QFileInfo(QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR "/style-solid.so"))
                             .canonicalFilePath());
    QVERIFY(!info->isStatic);
    QCOMPARE(m_registry.info(QStringLiteral("style-solid"))->stage, std::optional(callipack::plugins::Stage::RenderStyle));
    QCOMPARE(info->iid, QStringLiteral(CALLIPACK_RENDERSTYLE_IID));
    QVERIFY(!info->name.isEmpty());
    QCOMPARE(info->licence, QStringLiteral("GPL-3.0-or-later"));
    QVERIFY(m_registry.loadedIds(callipack::plugins::Stage::RenderStyle)
                .contains(QStringLiteral("style-solid")));
}

void TestStyleSolid::declaresItsParameters()
{
    const callipack::stages::ParameterSchema &schema =
        m_registry.info(QStringLiteral("style-solid"))->parameters;
    QCOMPARE(schema.specs().size(), 2);
    const ParameterSpec *color = schema.find(QStringLiteral("color"));
    QVERIFY(color);
    QCOMPARE(color->type, ParameterSpec::Type::Color);
    QCOMPARE(color->defaultValue, QVariant(QStringLiteral("#000000")));
    const ParameterSpec *opacity = schema.find(QStringLiteral("opacity"));
    QVERIFY(opacity);
    QCOMPARE(opacity->type, ParameterSpec::Type::Double);
    QCOMPARE(opacity->defaultValue, QVariant(1.0));
    QCOMPARE(opacity->minimum, QVariant(0.0));
    QCOMPARE(opacity->maximum, QVariant(1.0));

    // The schema the module carries is the one in the source tree.
    const QString mismatch = callipack::testing::schemaMatchesSource(
        m_registry, QStringLiteral("style-solid"), QStringLiteral(CALLIPACK_STYLE_SOLID_JSON));
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
}

void TestStyleSolid::ringHasInkAndAHole()
{
    const QVector<StyledPath> paths = m_style->render(ring(), {}); // built-in defaults
    QCOMPARE(paths.size(), 1);
    QCOMPARE(paths.first().path.fillRule(), Qt::OddEvenFill);
    QVERIFY(!paths.first().stroke.isValid());
    QCOMPARE(paths.first().fill, QColor(Qt::black));
    QCOMPARE(render({}), paths); // the same through the schema's defaults

    const QImage image = callipack::testing::paintPaths(paths, QSize(100, 100), true);
    for (const QPoint ink : {QPoint(50, 20), QPoint(50, 80), QPoint(20, 50), QPoint(80, 50),
                             QPoint(28, 28)})
        QVERIFY2(near(image.pixel(ink), Qt::black), describe(image.pixel(ink)));
    for (const QPoint paper : {QPoint(50, 50), QPoint(45, 55), QPoint(2, 2), QPoint(97, 50)})
        QVERIFY2(near(image.pixel(paper), Qt::white), describe(image.pixel(paper)));
}

void TestStyleSolid::colourIsRespected_data()
{
    QTest::addColumn<QString>("color");
    QTest::addColumn<QColor>("expected");
    QTest::newRow("red") << "#ff0000" << QColor(255, 0, 0);
    QTest::newRow("upper-case teal") << "#008080" << QColor(0, 128, 128);
    QTest::newRow("half-transparent blue") << "#0000FF80" << QColor(127, 127, 255);
}

void TestStyleSolid::colourIsRespected()
{
    QFETCH(QString, color);
    QFETCH(QColor, expected);
    const QImage image = callipack::testing::paintPaths(render({{QStringLiteral("color"), color}}), QSize(100, 100), true);
    QVERIFY2(near(image.pixel(50, 20), expected), describe(image.pixel(50, 20)));
    QVERIFY2(near(image.pixel(50, 50), Qt::white), describe(image.pixel(50, 50)));
}

void TestStyleSolid::opacityBlends()
{
    const QVector<StyledPath> paths = render({{QStringLiteral("opacity"), QStringLiteral("0.5")}});
    QCOMPARE(paths.first().fill.alpha(), 128);
    const QImage image = callipack::testing::paintPaths(paths, QSize(100, 100), true);
    QVERIFY2(near(image.pixel(50, 20), QColor(127, 127, 127)), describe(image.pixel(50, 20)));

    const QImage invisible = callipack::testing::paintPaths(render({{QStringLiteral("opacity"), 0.0}}), QSize(100, 100), true);
    QVERIFY2(near(invisible.pixel(50, 20), Qt::white), describe(invisible.pixel(50, 20)));
}

void TestStyleSolid::refusesBadParameters_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QVariant>("value");
    QTest::newRow("colour by name") << "color" << QVariant(QStringLiteral("red"));
    QTest::newRow("opacity above 1") << "opacity" << QVariant(2.0);
    QTest::newRow("opacity not a number") << "opacity" << QVariant(QStringLiteral("half"));
}

void TestStyleSolid::refusesBadParameters()
{
    QFETCH(QString, name);
    QFETCH(QVariant, value);
    QVERIFY_THROWS_EXCEPTION(callipack::stages::StageError,
                             m_style->render(ring(), {{name, value}}));
}

void TestStyleSolid::emptyGlyphDrawsNothing()
{
    QVERIFY(m_style->render(StyleInput(), {}).isEmpty());
}

void TestStyleSolid::isDeterministic()
{
    const QVariantMap parameters{{QStringLiteral("color"), QStringLiteral("#336699")}};
    QCOMPARE(render(parameters), render(parameters));
    QCOMPARE(callipack::testing::paintPaths(render(parameters), QSize(100, 100), true), callipack::testing::paintPaths(render(parameters), QSize(100, 100), true));
}

QTEST_GUILESS_MAIN(TestStyleSolid)
#include "tst_style_solid.moc"
