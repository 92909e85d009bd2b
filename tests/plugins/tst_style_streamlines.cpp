// SPDX-License-Identifier: GPL-3.0-or-later
// style-streamlines: the built module through the registry, and its direction field and tracer
// compiled in to test them directly.
#include "direction_field.h"
#include "streamline_tracer.h"

#include <support/plugin_test_support.h>
#include <support/style_test_support.h>

#include <callipack/io/drawing.h>
#include <callipack/io/export.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/render_style.h>
#include <callipack/stages/stage_error.h>

#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using callipack::plugins::PluginInfo;
using callipack::plugins::PluginRegistry;
using callipack::stages::StyledPath;
using callipack::stages::StyleInput;
using namespace callipack::style;

namespace {

constexpr double kPi = 3.14159265358979323846;

double degrees(double radians) { return radians * 180.0 / kPi; }

/// The difference of two axial angles, in [0, 90] degrees.
double axialDifference(double a, double b)
{
    double d = std::fmod(std::abs(a - b), kPi);
    if (d > kPi / 2)
        d = kPi - d;
    return degrees(d);
}

QPainterPath square()
{
    QPainterPath path;
    path.addRect(QRectF(20, 20, 160, 160));
    return path;
}

/// An ellipse 160×50 around (100, 100) whose major axis is at `angle` degrees (screen axes).
QPainterPath ellipse(double angle)
{
    QPainterPath path;
    path.addEllipse(QPointF(0, 0), 80, 25);
    return QTransform().translate(100, 100).rotate(angle).map(path);
}

/// A ring with a hole: outer radius 80, inner 30, around (100, 100).
QPainterPath ring()
{
    QPainterPath path;
    path.addEllipse(QPointF(100, 100), 80, 80);
    path.addEllipse(QPointF(100, 100), 30, 30);
    path.setFillRule(Qt::OddEvenFill);
    return path;
}

/// Every segment of every path's polylines, with its length.
struct Segment { QPointF a, b; };
QVector<Segment> segments(const QVector<StyledPath> &paths)
{
    QVector<Segment> out;
    for (const StyledPath &styled : paths) {
        const QPainterPath &path = styled.path;
        for (int i = 1; i < path.elementCount(); ++i) {
            const auto e = path.elementAt(i);
            if (e.isLineTo())
                out.append({QPointF(path.elementAt(i - 1)), QPointF(e)});
        }
    }
    return out;
}

/// Length-weighted mean axial difference (degrees) between the strokes and `angle`.
double meanDeviation(const QVector<StyledPath> &paths, double angle)
{
    double sum = 0, total = 0;
    for (const Segment &s : segments(paths)) {
        const QLineF line(s.a, s.b);
        if (line.length() < 1e-9)
            continue;
        sum += line.length() * axialDifference(std::atan2(line.dy(), line.dx()), angle);
        total += line.length();
    }
    return total > 0 ? sum / total : 1e9;
}

QImage mask(const QPainterPath &path, QSize size = QSize(200, 200))
{
    QImage image(size, QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    QPainterPath p = path;
    painter.fillPath(p, Qt::black);
    return image;
}

} // namespace

class TestStyleStreamlines : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void declaresItsParameters();
    void straightGuideGivesParallelLines_data();
    void straightGuideGivesParallelLines();
    void guideDirectionIsAxial();
    void noGuidesFollowPrincipalAxis_data();
    void noGuidesFollowPrincipalAxis();
    void curvedGuidesBendTheField();
    void linesKeepTheirDistance();
    void everySampleInsideTheGlyph();
    void inkStaysInsideTheSubregion();
    void outputIsStrokes();
    void isDeterministic();
    void refusesBadParameters_data();
    void refusesBadParameters();
    void svgAndPdfInkInsideTheGlyph();
    void stopsAtTheHostsDeadline();

private:
    QVector<StyledPath> render(const StyleInput &input, const QVariantMap &parameters = {}) const;

    PluginRegistry m_registry;
    callipack::stages::RenderStyle *m_style = nullptr;
};

void TestStyleStreamlines::initTestCase()
{
    const QString error = callipack::testing::loadBuiltPlugin(m_registry, QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR),
                                                              QStringLiteral("style-streamlines"));
    QVERIFY2(error.isEmpty(), qPrintable(error));
    m_style = m_registry.renderStyle(QStringLiteral("style-streamlines"));
    QVERIFY(m_style);
}

QVector<StyledPath> TestStyleStreamlines::render(const StyleInput &input,
                                                 const QVariantMap &parameters) const
{
    return callipack::testing::renderWithSchema(m_registry, QStringLiteral("style-streamlines"), input, parameters);
}

void TestStyleStreamlines::declaresItsParameters()
{
    const auto &schema = m_registry.info(QStringLiteral("style-streamlines"))->parameters;
    for (const char *name : {"color", "width", "d_sep", "d_test", "step", "integrator", "taper",
                             "min_length", "kernel", "kernel_scale"})
        QVERIFY2(schema.find(QString::fromLatin1(name)), name);
    QCOMPARE(schema.find(QStringLiteral("kernel"))->choices,
             QStringList({QStringLiteral("gaussian"), QStringLiteral("thin-plate"),
                          QStringLiteral("multiquadric")}));
    const QString mismatch = callipack::testing::schemaMatchesSource(
        m_registry, QStringLiteral("style-streamlines"), QStringLiteral(CALLIPACK_STYLE_STREAMLINES_JSON));
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
}

void TestStyleStreamlines::straightGuideGivesParallelLines_data()
{
    QTest::addColumn<QString>("kernel");
    QTest::addColumn<double>("angle");
    QTest::newRow("thin-plate 30°") << "thin-plate" << 30.0;
    QTest::newRow("gaussian 30°") << "gaussian" << 30.0;
    QTest::newRow("multiquadric -60°") << "multiquadric" << -60.0;
    QTest::newRow("thin-plate 90°") << "thin-plate" << 90.0;
}

void TestStyleStreamlines::straightGuideGivesParallelLines()
{
    QFETCH(QString, kernel);
    QFETCH(double, angle);
    const double theta = angle * kPi / 180.0;
    const QPointF d(std::cos(theta), std::sin(theta));
    StyleInput input;
    input.glyph = square();
    input.guideCurves = {QPolygonF({QPointF(100, 100) - 50 * d, QPointF(100, 100) + 50 * d})};

    // The field itself, everywhere in the square.
    const DirectionField field = DirectionField::fromGuides(
        input.guideCurves, *rbfKernelFromName(kernel), 40.0, 8.0, 0.0);
    QVERIFY(field.sampleCount() > 3);
    for (int y = 25; y < 180; y += 20)
        for (int x = 25; x < 180; x += 20)
            QVERIFY2(axialDifference(field.angle(QPointF(x, y)), theta) < 0.5,
                     qPrintable(QStringLiteral("%1 at (%2, %3)")
                                    .arg(degrees(field.angle(QPointF(x, y)))).arg(x).arg(y)));

    // The strokes drawn.
    const auto paths = render(input, {{QStringLiteral("kernel"), kernel}});
    QVERIFY(!paths.isEmpty());
    const double deviation = meanDeviation(paths, theta);
    QVERIFY2(deviation < 2.0, qPrintable(QString::number(deviation)));
}

void TestStyleStreamlines::guideDirectionIsAxial()
{
    // θ and θ+180°: the same guide drawn both ways gives the same field and the same strokes.
    const QPolygonF forward({QPointF(40, 60), QPointF(100, 90), QPointF(160, 80)});
    QPolygonF backward = forward;
    std::reverse(backward.begin(), backward.end());
    const QPolygonF other({QPointF(50, 150), QPointF(150, 170)});
    const auto a = DirectionField::fromGuides({forward, other}, RbfKernel::ThinPlate, 40, 8, 0);
    const auto b = DirectionField::fromGuides({backward, other}, RbfKernel::ThinPlate, 40, 8, 0);
    for (int y = 25; y < 180; y += 15)
        for (int x = 25; x < 180; x += 15)
            QVERIFY(axialDifference(a.angle(QPointF(x, y)), b.angle(QPointF(x, y))) < 1.0);

    // Two guides in opposite senses along one line do not cancel: the field still follows them.
    const auto opposed = DirectionField::fromGuides(
        {QPolygonF({QPointF(20, 100), QPointF(90, 100)}),
         QPolygonF({QPointF(180, 101), QPointF(110, 101)})}, RbfKernel::Gaussian, 40, 8, 1.0);
    for (int x = 30; x < 180; x += 10)
        QVERIFY2(axialDifference(opposed.angle(QPointF(x, 100)), 0.0) < 1.0,
                 qPrintable(QString::number(degrees(opposed.angle(QPointF(x, 100))))));

    StyleInput one, two;
    one.glyph = two.glyph = square();
    one.guideCurves = {forward, other};
    two.guideCurves = {backward, other};
    // The strokes of both follow the same field (sampling starts at the other end, so the
    // lines themselves may sit a little apart).
    for (const auto &paths : {render(one), render(two)}) {
        double sum = 0, total = 0;
        for (const Segment &s : segments(paths)) {
            const QLineF line(s.a, s.b);
            sum += line.length()
                * axialDifference(std::atan2(line.dy(), line.dx()), a.angle(line.center()));
            total += line.length();
        }
        QVERIFY(total > 1000);
        QVERIFY2(sum / total < 2.0, qPrintable(QString::number(sum / total)));
    }
}

void TestStyleStreamlines::noGuidesFollowPrincipalAxis_data()
{
    QTest::addColumn<double>("angle");
    QTest::newRow("20°") << 20.0;
    QTest::newRow("-45°") << -45.0;
    QTest::newRow("90°") << 90.0;
}

void TestStyleStreamlines::noGuidesFollowPrincipalAxis()
{
    QFETCH(double, angle);
    const double theta = angle * kPi / 180.0;
    QVERIFY2(axialDifference(principalAxisAngle(ellipse(angle)), theta) < 0.5,
             qPrintable(QString::number(degrees(principalAxisAngle(ellipse(angle))))));
    StyleInput input;
    input.glyph = ellipse(angle);
    const auto paths = render(input);
    QVERIFY(!paths.isEmpty());
    const double deviation = meanDeviation(paths, theta);
    QVERIFY2(deviation < 1.0, qPrintable(QString::number(deviation)));
    // A hole does not count as area: a ring's axis comes from what is left.
    QPainterPath holed = ellipse(angle);
    holed.addEllipse(QPointF(100, 100), 10, 10);
    holed.setFillRule(Qt::OddEvenFill);
    QVERIFY(axialDifference(principalAxisAngle(holed), theta) < 0.5);
}

void TestStyleStreamlines::curvedGuidesBendTheField()
{
    // A quarter circle: tangents turn by 90°, and so do the lines near it.
    QPolygonF arc;
    for (int i = 0; i <= 20; ++i) {
        const double t = kPi / 2 * i / 20;
        arc << QPointF(20 + 140 * std::cos(t), 180 - 140 * std::sin(t));
    }
    const auto field = DirectionField::fromGuides({arc}, RbfKernel::ThinPlate, 40, 6, 0);
    for (int i = 1; i < 20; ++i) {
        const double t = kPi / 2 * i / 20;
        const QPointF p(20 + 140 * std::cos(t), 180 - 140 * std::sin(t));
        QVERIFY(axialDifference(field.angle(p), kPi / 2 - t) < 3.0); // tangent (−sin t, −cos t)
    }
}

void TestStyleStreamlines::linesKeepTheirDistance()
{
    const DirectionField field = DirectionField::fromGuides(
        {QPolygonF({QPointF(30, 40), QPointF(100, 120), QPointF(170, 60)})},
        RbfKernel::ThinPlate, 40, 8, 0);
    const StreamlineDomain domain(ring(), QPainterPath(), 0.8);
    StreamlineSettings settings;
    settings.separation = 6.0;
    settings.testFraction = 0.5;
    const QVector<QPolygonF> lines = traceStreamlines(field, domain, settings);
    QVERIFY2(lines.size() > 10, qPrintable(QString::number(lines.size())));
    const double dTest = settings.testFraction * settings.separation;
    double closest = 1e9;
    for (int i = 0; i < lines.size(); ++i)
        for (int j = i + 1; j < lines.size(); ++j) {
            if (!lines[i].boundingRect().adjusted(-dTest, -dTest, dTest, dTest)
                     .intersects(lines[j].boundingRect()))
                continue;
            for (const QPointF &p : lines[i])
                for (const QPointF &q : lines[j])
                    closest = std::min(closest, QLineF(p, q).length());
        }
    QVERIFY2(closest >= dTest - 1e-9, qPrintable(QString::number(closest)));
    // And the glyph is filled: most of it lies within d_sep of some line.
    int covered = 0, inside = 0;
    for (int y = 22; y < 180; y += 4)
        for (int x = 22; x < 180; x += 4) {
            const QPointF p(x, y);
            if (!domain.contains(p))
                continue;
            ++inside;
            bool near = false;
            for (const QPolygonF &line : lines) {
                for (const QPointF &q : line)
                    if (QLineF(p, q).length() < settings.separation) {
                        near = true;
                        break;
                    }
                if (near)
                    break;
            }
            covered += near;
        }
    QVERIFY2(covered > 0.95 * inside, qPrintable(QStringLiteral("%1 / %2").arg(covered).arg(inside)));
}

void TestStyleStreamlines::everySampleInsideTheGlyph()
{
    StyleInput input;
    input.glyph = ring();
    input.guideCurves = {QPolygonF({QPointF(20, 20), QPointF(180, 180)})};
    const double width = 2.0;
    const auto paths = render(input, {{QStringLiteral("width"), width}});
    QVERIFY(!paths.isEmpty());
    const QPainterPath inner = [] {
        QPainterPath p;
        p.addEllipse(QPointF(100, 100), 30, 30);
        return p;
    }();
    int samples = 0;
    for (const StyledPath &styled : paths)
        for (int i = 0; i < styled.path.elementCount(); ++i) {
            const QPointF p = styled.path.elementAt(i);
            ++samples;
            QVERIFY2(input.glyph.contains(p), qPrintable(QStringLiteral("(%1, %2)").arg(p.x()).arg(p.y())));
            // Half the stroke width from the boundary: the ink, not just the centre line, is inside.
            const double r = QLineF(p, QPointF(100, 100)).length();
            QVERIFY2(r <= 80 - width / 2 + 1e-6 && r >= 30 + width / 2 - 1e-6, qPrintable(QString::number(r)));
        }
    QVERIFY(samples > 200);
}

void TestStyleStreamlines::inkStaysInsideTheSubregion()
{
    StyleInput input;
    input.glyph = square();
    input.subregion.addEllipse(QPointF(100, 100), 70, 50);
    const auto paths = render(input);
    QVERIFY(!paths.isEmpty());
    QImage ink(200, 200, QImage::Format_ARGB32);
    ink.fill(Qt::white);
    QPainter painter(&ink);
    callipack::stages::paintStyledPaths(painter, paths);
    painter.end();
    const QImage region = mask(input.subregion);
    int inked = 0, outside = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x) {
            const bool i = qRed(ink.pixel(x, y)) < 128;
            inked += i;
            outside += i && qRed(region.pixel(x, y)) >= 128;
        }
    QVERIFY(inked > 2000);
    QCOMPARE(outside, 0);
}

void TestStyleStreamlines::outputIsStrokes()
{
    StyleInput input;
    input.glyph = ring();
    const auto paths = render(input);
    QVERIFY(paths.size() >= 2); // the bodies and the tapered ends
    for (const StyledPath &styled : paths) {
        QVERIFY(styled.stroke.isValid());
        QVERIFY(!styled.fill.isValid());
        QVERIFY(styled.strokeWidth > 0);
        for (int i = 0; i < styled.path.elementCount(); ++i)
            QVERIFY(styled.path.elementAt(i).isMoveTo() || styled.path.elementAt(i).isLineTo());
    }
    QCOMPARE(paths.first().strokeWidth, 1.6);
    for (int i = 1; i < paths.size(); ++i) // the taper narrows
        QVERIFY(paths[i].strokeWidth < paths[i - 1].strokeWidth);
    const auto blunt = render(input, {{QStringLiteral("taper"), 0.0}});
    QCOMPARE(blunt.size(), 1);
}

void TestStyleStreamlines::isDeterministic()
{
    StyleInput input;
    input.glyph = ring();
    input.guideCurves = {QPolygonF({QPointF(30, 40), QPointF(100, 120), QPointF(170, 60)})};
    QCOMPARE(render(input), render(input));
    QCOMPARE(render(input, {{QStringLiteral("integrator"), QStringLiteral("rk2")}}),
             render(input, {{QStringLiteral("integrator"), QStringLiteral("rk2")}}));
}

void TestStyleStreamlines::refusesBadParameters_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QVariant>("value");
    QTest::newRow("unknown kernel") << "kernel" << QVariant(QStringLiteral("cubic"));
    QTest::newRow("zero separation") << "d_sep" << QVariant(0.0);
    QTest::newRow("d_test above 1") << "d_test" << QVariant(1.5);
    QTest::newRow("unknown integrator") << "integrator" << QVariant(QStringLiteral("euler"));
    QTest::newRow("colour by name") << "color" << QVariant(QStringLiteral("red"));
}

void TestStyleStreamlines::refusesBadParameters()
{
    QFETCH(QString, name);
    QFETCH(QVariant, value);
    StyleInput input;
    input.glyph = ring();
    QVERIFY_THROWS_EXCEPTION(callipack::stages::StageError, m_style->render(input, {{name, value}}));
}

void TestStyleStreamlines::svgAndPdfInkInsideTheGlyph()
{
    // A streamlined ring exported as SVG and PDF, rasterised by independent renderers.
    callipack::io::Drawing drawing;
    drawing.size = QSize(200, 200);
    callipack::io::DrawnGlyph glyph;
    StyleInput input;
    input.glyph = ring();
    input.guideCurves = {QPolygonF({QPointF(30, 40), QPointF(100, 120), QPointF(170, 60)})};
    glyph.paths = render(input, {{QStringLiteral("width"), 2.0}});
    glyph.warped = true;
    drawing.glyphs << glyph;
    callipack::io::ExportOptions options;
    options.layers.container = false;
    QTemporaryDir dir;
    QString error;
    const QString svg = dir.filePath(QStringLiteral("ring.svg"));
    const QString pdf = dir.filePath(QStringLiteral("ring.pdf"));
    QVERIFY2(callipack::io::exportDrawing(drawing, svg, options, &error), qPrintable(error));
    QVERIFY2(callipack::io::exportDrawing(drawing, pdf, options, &error), qPrintable(error));
    QFile svgFile(svg);
    QVERIFY(svgFile.open(QIODevice::ReadOnly));
    const QByteArray svgText = svgFile.readAll();
    QVERIFY(svgText.contains("stroke-width"));
    QVERIFY(!svgText.contains("<image"));

    const QImage glyphMask = mask(input.glyph);
    struct Raster { QString program; QStringList arguments; QString output; };
    const QVector<Raster> rasters{
        {QStringLiteral("rsvg-convert"),
         {QStringLiteral("-w"), QStringLiteral("200"), QStringLiteral("-h"), QStringLiteral("200"),
          QStringLiteral("-b"), QStringLiteral("white"), QStringLiteral("-o"),
          dir.filePath(QStringLiteral("svg.png")), svg},
         dir.filePath(QStringLiteral("svg.png"))},
        {QStringLiteral("pdftoppm"),
         {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("72"),
          QStringLiteral("-singlefile"), pdf, dir.filePath(QStringLiteral("pdf"))},
         dir.filePath(QStringLiteral("pdf.png"))}};
    for (const Raster &raster : rasters) {
        if (QStandardPaths::findExecutable(raster.program).isEmpty())
            QSKIP(qPrintable(raster.program + QStringLiteral(" is not installed")));
        QProcess process;
        process.start(raster.program, raster.arguments);
        QVERIFY(process.waitForFinished(30000));
        QVERIFY2(process.exitCode() == 0, process.readAllStandardError().constData());
        QImage image(raster.output);
        QVERIFY2(!image.isNull(), qPrintable(raster.output));
        image = image.convertToFormat(QImage::Format_ARGB32);
        QCOMPARE(image.size(), QSize(200, 200));
        int inked = 0, outside = 0;
        for (int y = 0; y < 200; ++y)
            for (int x = 0; x < 200; ++x) {
                const bool dark = qGray(image.pixel(x, y)) < 160;
                inked += dark;
                outside += dark && qRed(glyphMask.pixel(x, y)) >= 128;
            }
        QVERIFY2(inked > 3000, qPrintable(raster.program + QString::number(inked)));
        QVERIFY2(outside == 0, qPrintable(raster.program + QStringLiteral(": %1 dark pixels outside").arg(outside)));
    }
}

void TestStyleStreamlines::stopsAtTheHostsDeadline()
{
    // Issue 19: a glyph the style would spend minutes on (a 3000 px square at d_sep 0.5) stops
    // when the host's deadline passes, with a StageError saying what to change.
    StyleInput input;
    input.glyph.addRect(0, 0, 3000, 3000);
    input.deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
    QElapsedTimer timer;
    timer.start();
    QVERIFY_THROWS_EXCEPTION(callipack::stages::StageError,
                             render(input, {{QStringLiteral("d_sep"), 0.5}, {QStringLiteral("step"), 0.1}}));
    QVERIFY2(timer.elapsed() < 3000, qPrintable(QString::number(timer.elapsed())));
    // The same style, a normal glyph and the default (no) deadline: drawn.
    StyleInput normal;
    normal.glyph.addRect(0, 0, 40, 60);
    QVERIFY(!render(normal).isEmpty());
}

QTEST_GUILESS_MAIN(TestStyleStreamlines)
#include "tst_style_streamlines.moc"
