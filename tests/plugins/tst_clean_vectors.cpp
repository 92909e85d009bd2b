// SPDX-License-Identifier: GPL-3.0-or-later
// Clean vectors (issue 18, item 4): warped glyphs as a few cubic Béziers (geometry/curve_fit.h,
// Schneider 1990) within 0.5 px of the polyline they replace, corners kept — on shapes with a
// known answer and on real glyphs warped by the real mean value warper — and the container
// exported as potrace curves, not pixel runs.
#include <callipack/geometry/curve_fit.h>
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/geometry/trace.h>
#include <callipack/io/drawing.h>
#include <callipack/io/svg_writer.h>
#include <callipack/model/project.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/warper.h>

#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <QTest>

#include <cmath>

using namespace callipack;

namespace {

/// Nodes a designer sees: one per segment end (moveTo, lineTo, and the end of each cubic).
int nodeCount(const QPainterPath &path)
{
    int nodes = 0;
    for (int i = 0; i < path.elementCount(); ++i)
        nodes += path.elementAt(i).type == QPainterPath::CurveToDataElement ? 0 : 1;
    return nodes;
}

bool hasCurves(const QPainterPath &path)
{
    for (int i = 0; i < path.elementCount(); ++i)
        if (path.elementAt(i).isCurveTo())
            return true;
    return false;
}

QPainterPath polylinePath(const QVector<QPolygonF> &contours)
{
    QPainterPath p;
    p.setFillRule(Qt::OddEvenFill);
    for (const QPolygonF &c : contours) {
        p.moveTo(c.first());
        for (int i = 1; i < c.size(); ++i)
            p.lineTo(c[i]);
        p.closeSubpath();
    }
    return p;
}

double hausdorff(const QPainterPath &a, const QPainterPath &b)
{
    return std::max(geometry::outlineDeviation(a, b), geometry::outlineDeviation(b, a));
}

} // namespace

class TestCleanVectors : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void aCircleBecomesAFewCurves();
    void aSquareKeepsItsCorners();
    void degenerateContoursComeBackAsTheyAre();
    void warpedGlyphsAreFewNodesWithinHalfAPixel();
    void matchedGlyphsAreCurves();
    void theContainerIsTracedNotStepped();
    void aSteppedContainerGetsFewNodes();
    void aContainerIsTracedOnceAndAgainWhenItChanges();
    void theExcludedPartIsTheFramesTracing();

private:
    plugins::PluginRegistry m_registry;
    geometry::GlyphProvider m_glyphs;
};

void TestCleanVectors::initTestCase()
{
    m_registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
    QVERIFY(m_registry.warper(QStringLiteral("warp-meanvalue")));
    QVERIFY(m_registry.matcher(QStringLiteral("match-shapecontext")));
}

void TestCleanVectors::aCircleBecomesAFewCurves()
{
    QPolygonF circle;
    for (int i = 0; i < 400; ++i)
        circle << QPointF(100 + 50 * std::cos(2 * M_PI * i / 400), 100 + 50 * std::sin(2 * M_PI * i / 400));
    const QPainterPath fitted = geometry::fitClosedContour(circle);
    QVERIFY(hasCurves(fitted));
    QVERIFY2(nodeCount(fitted) <= 12, qPrintable(QString::number(nodeCount(fitted))));
    QPainterPath polygon;
    polygon.addPolygon(circle);
    polygon.closeSubpath();
    QVERIFY2(hausdorff(fitted, polygon) <= 0.5, qPrintable(QString::number(hausdorff(fitted, polygon))));
}

void TestCleanVectors::aSquareKeepsItsCorners()
{
    // A square sampled every half pixel: four straight sides, the corners exactly where they were.
    QPolygonF square;
    const QPointF corners[4] = {QPointF(10, 10), QPointF(60, 10), QPointF(60, 60), QPointF(10, 60)};
    for (int side = 0; side < 4; ++side)
        for (int k = 0; k < 100; ++k)
            square << corners[side] + (k / 100.0) * (corners[(side + 1) % 4] - corners[side]);
    const QPainterPath fitted = geometry::fitClosedContour(square);
    QCOMPARE(nodeCount(fitted), 5); // moveTo and the four sides, the last back to the start
    QVERIFY(!hasCurves(fitted));
    for (const QPointF &c : corners) {
        bool found = false;
        for (int i = 0; i < fitted.elementCount(); ++i)
            found = found || QLineF(QPointF(fitted.elementAt(i)), c).length() < 1e-9;
        QVERIFY2(found, "a corner was rounded off");
    }
}

void TestCleanVectors::degenerateContoursComeBackAsTheyAre()
{
    QVERIFY(geometry::fitClosedContour(QPolygonF()).isEmpty());
    const QPainterPath two = geometry::fitClosedContour(QPolygonF{QPointF(0, 0), QPointF(5, 5)});
    QVERIFY(nodeCount(two) <= 3);
    // Repeated points and a closing repeat are no trouble.
    const QPainterPath tri = geometry::fitClosedContour(
        QPolygonF{QPointF(0, 0), QPointF(0, 0), QPointF(10, 0), QPointF(10, 0), QPointF(5, 8), QPointF(0, 0)});
    QVERIFY(geometry::filledArea(tri) > 35 && geometry::filledArea(tri) < 45);
}

void TestCleanVectors::warpedGlyphsAreFewNodesWithinHalfAPixel()
{
    // Issue 18's figure: a warped lower-case glyph has at most 40 nodes (the mean value map's
    // polyline has 110–260) and stays within 0.5 px of that polyline. Eighteen glyphs 120 px
    // tall warped into a lobed region: every one within 0.5 px, their median at most 40 nodes;
    // the two-storey "g" and the "m" take more (up to 50 here), and no glyph more than 55.
    QVector<int> nodes;
    for (const char *family : {"DejaVu Serif:bold", "URW Bookman:bold", "Bitstream Vera Sans:bold"}) {
        for (const char letter : {'a', 'e', 'g', 's', 'm', 'k'}) {
            QString error;
            const auto outline = m_glyphs.outline(QString::fromLatin1(family), geometry::GlyphText(char32_t(letter)), &error);
            QVERIFY2(outline, qPrintable(error));
            QPolygonF region;
            for (int i = 0; i < 100; ++i) {
                const double t = 2 * M_PI * i / 100;
                const double r = 60 + 12 * std::sin(3 * t) + 6 * std::cos(5 * t);
                region << QPointF(200 + 1.1 * r * std::cos(t), 200 + r * std::sin(t));
            }
            const QRectF g = outline->path.boundingRect();
            const double scale = 120.0 / std::max(g.width(), g.height());
            stages::WarpInput input;
            input.glyph = geometry::flattenPath(outline->path * QTransform::fromScale(scale, scale), 0.25);
            input.region = region;
            const QVariantMap parameters = *m_registry.info(QStringLiteral("warp-meanvalue"))->parameters.resolve({}, &error);
            const auto plan = m_registry.warper(QStringLiteral("warp-meanvalue"))->plan(input, parameters);
            QVERIFY(plan);
            const QPainterPath polyline = polylinePath(plan->warp(0).outline);
            const QPainterPath fitted = geometry::fitCurves(polyline);
            const double deviation = hausdorff(fitted, polyline);
            qInfo("%s %c: %d nodes → %d, %.3f px", family, letter, nodeCount(polyline), nodeCount(fitted), deviation);
            QVERIFY(nodeCount(polyline) > 150);
            QVERIFY2(deviation <= 0.5, qPrintable(QString::number(deviation)));
            QVERIFY2(nodeCount(fitted) <= 55, qPrintable(QString::number(nodeCount(fitted))));
            if (letter == 'e' || letter == 's' || letter == 'k')
                QVERIFY2(nodeCount(fitted) <= 40, qPrintable(QString::number(nodeCount(fitted))));
            QCOMPARE(fitted.fillRule(), Qt::OddEvenFill);
            nodes << nodeCount(fitted);
        }
    }
    std::sort(nodes.begin(), nodes.end());
    QVERIFY2(nodes[nodes.size() / 2] <= 40, qPrintable(QString::number(nodes[nodes.size() / 2])));
}

void TestCleanVectors::matchedGlyphsAreCurves()
{
    // What matching draws (and the editor's Nodes tool shows, and every export writes).
    model::ProjectData d;
    d.letters = model::lettersForText(QStringLiteral("ag"));
    d.typefaces = {QStringLiteral("DejaVu Serif:bold")};
    d.tryLowerCase = true;
    d.tryUpperCase = false;
    QPainterPath left, right;
    left.addEllipse(QRectF(0, 0, 70, 90));
    right.addEllipse(QRectF(80, 0, 60, 95));
    d.subregions = {model::Subregion{0, left}, model::Subregion{1, right}};
    stages::MatchSettings s;
    s.warper = m_registry.warper(QStringLiteral("warp-meanvalue"));
    s.matcher = m_registry.matcher(QStringLiteral("match-shapecontext"));
    QString error;
    s.warperParameters = *m_registry.info(QStringLiteral("warp-meanvalue"))->parameters.resolve({}, &error);
    s.matcherParameters = *m_registry.info(QStringLiteral("match-shapecontext"))->parameters.resolve({}, &error);
    stages::SimpleProgress progress;
    const auto matched = stages::matchGlyphs(d, {}, m_glyphs, s, progress, &error);
    QVERIFY2(matched && matched->size() == 2, qPrintable(error));
    for (const model::WarpedGlyph &g : *matched) {
        QVERIFY(hasCurves(g.outline));
        QVERIFY2(nodeCount(g.outline) <= 40, qPrintable(QString::number(nodeCount(g.outline))));
        QPainterPath region = d.subregions[g.letter].path;
        QVERIFY(geometry::filledArea(g.outline.subtracted(region)) <= 0.1 * region.length());
    }
}

void TestCleanVectors::theContainerIsTracedNotStepped()
{
    // A disc: potrace curves, a handful of them, covering the pixels to within a pixel along the
    // edge; the old export was one rectangle per pixel step.
    QImage container(200, 160, QImage::Format_Grayscale8);
    container.fill(255);
    {
        QPainter p(&container);
        p.setPen(Qt::NoPen);
        p.setBrush(Qt::black);
        p.drawEllipse(QRectF(20, 20, 160, 120));
        p.setBrush(Qt::white);
        p.drawEllipse(QRectF(80, 60, 40, 40)); // a hole
    }
    const QPainterPath path = io::containerPath(container);
    QVERIFY(hasCurves(path));
    QVERIFY2(nodeCount(path) < 40, qPrintable(QString::number(nodeCount(path))));
    QCOMPARE(path.fillRule(), Qt::OddEvenFill);
    QVERIFY(!path.contains(QPointF(100, 80)));  // the hole stays a hole
    QVERIFY(path.contains(QPointF(40, 80)));
    int inside = 0;
    for (int y = 0; y < container.height(); ++y)
        for (int x = 0; x < container.width(); ++x)
            inside += container.pixelColor(x, y).black() > 127 ? 1 : 0;
    QVERIFY(std::abs(geometry::filledArea(path) - inside) < 0.02 * inside);

    // A checkerboard's boundary (about a million pixel sides here) is no shape to curve, and
    // potrace would follow it for minutes: it comes as exact pixel runs, quickly.
    QImage checker(720, 720, QImage::Format_Grayscale8);
    for (int y = 0; y < checker.height(); ++y)
        for (int x = 0; x < checker.width(); ++x)
            checker.scanLine(y)[x] = (x + y) % 2 ? 255 : 0;
    QElapsedTimer timer;
    timer.start();
    const QPainterPath cells = io::containerPath(checker);
    QVERIFY2(timer.elapsed() < 20000, qPrintable(QString::number(timer.elapsed())));
    QVERIFY(!hasCurves(cells));
    QVERIFY(cells.contains(QPointF(0.5, 0.5)) && !cells.contains(QPointF(1.5, 0.5)));

    // Issue 19, item 5: exported, a 1024 x 1024 board (half a million squares) was quadratic
    // per row and written as L pairs: now a linear merge of the runs, written as H and V
    // (1.2 s and 10.8 MB on the 2-core machine; 2048 x 2048 in 4.9 s, 49 MB, 411 MB resident).
    QImage board(1024, 1024, QImage::Format_Grayscale8);
    for (int y = 0; y < board.height(); ++y)
        for (int x = 0; x < board.width(); ++x)
            board.scanLine(y)[x] = (x + y) % 2 ? 255 : 0;
    io::Drawing drawing;
    drawing.size = board.size();
    drawing.container = board;
    timer.restart();
    const QByteArray svg = io::svgDocument(drawing, io::SvgOptions());
    QVERIFY2(timer.elapsed() < 10000, qPrintable(QString::number(timer.elapsed())));
    QVERIFY2(svg.size() < 12 * 1024 * 1024, qPrintable(QString::number(svg.size())));
    QVERIFY(svg.contains("M0 0H1V1H0ZM2 0H3V1H2Z"));
}

void TestCleanVectors::aSteppedContainerGetsFewNodes()
{
    // A scanned silhouette blown up to a photo's size steps like a staircase; potrace follows
    // every step (about 650 nodes on this heart). Refitted, the outline has a tenth of them and
    // stays on the pixels: within a pixel of potrace's curve, within half a pixel of the pixels'
    // edge on average (area between them over the boundary length).
    QImage heart(QStringLiteral(CALLIPACK_TEST_DATA "/silhouettes/Heart-1.png"));
    QVERIFY(!heart.isNull());
    heart = heart.convertToFormat(QImage::Format_Grayscale8).scaled(heart.size() * 2); // nearest neighbour
    QImage container(heart.size(), QImage::Format_Grayscale8); // white object on black: inverted
    QImage inside(heart.size(), QImage::Format_Grayscale8);
    qint64 edges = 0;
    for (int y = 0; y < heart.height(); ++y)
        for (int x = 0; x < heart.width(); ++x) {
            const bool in = heart.constScanLine(y)[x] > 127;
            container.scanLine(y)[x] = in ? 0 : 255;
            inside.scanLine(y)[x] = in ? 1 : 0;
            edges += (x > 0 && in != (heart.constScanLine(y)[x - 1] > 127)) + (y > 0 && in != (heart.constScanLine(y - 1)[x] > 127));
        }
    geometry::TraceSettings raw;
    raw.turdSize = 0;
    const QPainterPath traced = geometry::traceBitmap(inside.constBits(), inside.width(), inside.height(),
                                                      inside.bytesPerLine(), QPointF(), raw);
    const QPainterPath path = io::containerPath(container);
    QVERIFY2(nodeCount(traced) > 400, qPrintable(QString::number(nodeCount(traced))));
    QVERIFY2(nodeCount(path) <= 120, qPrintable(QString::number(nodeCount(path))));
    QVERIFY2(geometry::outlineDeviation(path, traced) <= io::kContainerFitTolerance + 0.1,
             qPrintable(QString::number(geometry::outlineDeviation(path, traced))));
    // The area between the outline and the pixels, counted on a 4x grid.
    const int s = 4;
    QImage drawn(heart.size() * s, QImage::Format_Grayscale8);
    drawn.fill(0);
    QPainter p(&drawn);
    p.scale(s, s);
    p.setPen(Qt::NoPen);
    p.setBrush(Qt::white);
    p.drawPath(path);
    p.end();
    qint64 differ = 0;
    for (int y = 0; y < drawn.height(); ++y)
        for (int x = 0; x < drawn.width(); ++x)
            differ += (drawn.constScanLine(y)[x] > 127) != (inside.constScanLine(y / s)[x / s] != 0);
    const double meanDeviation = double(differ) / (s * s) / double(edges);
    QVERIFY2(meanDeviation < 0.5, qPrintable(QString::number(meanDeviation)));
}

namespace {

QImage discContainer(QSize size)
{
    QImage container(size, QImage::Format_Grayscale8);
    container.fill(255);
    QPainter p(&container);
    p.setPen(Qt::NoPen);
    p.setBrush(Qt::black);
    p.drawEllipse(QRectF(QPointF(10, 10), QSizeF(size) - QSizeF(20, 20)));
    return container;
}

bool samePath(const QPainterPath &a, const QPainterPath &b)
{
    if (a.elementCount() != b.elementCount() || a.fillRule() != b.fillRule())
        return false;
    for (int i = 0; i < a.elementCount(); ++i) {
        const QPainterPath::Element e = a.elementAt(i), f = b.elementAt(i);
        if (e.type != f.type || e.x != f.x || e.y != f.y)
            return false;
    }
    return true;
}

} // namespace

void TestCleanVectors::aContainerIsTracedOnceAndAgainWhenItChanges()
{
    // Issue 16: the outline is remembered by the image's cache key (traced ahead on a thread of
    // its own by the command line); the same pixels give the same outline, and an image whose
    // pixels changed is traced again.
    QImage container = discContainer(QSize(300, 200));
    const QImage same = container.copy(); // the same pixels, another image: traced by itself
    io::traceContainerAhead(container);
    const QPainterPath ahead = io::containerPath(container);
    QVERIFY(samePath(ahead, io::containerPath(same)));
    QVERIFY(samePath(ahead, io::containerPath(container))); // remembered
    {
        QPainter p(&container); // a hole: the cache key changes
        p.setPen(Qt::NoPen);
        p.setBrush(Qt::white);
        p.drawRect(QRectF(140, 90, 20, 20));
    }
    const QPainterPath changed = io::containerPath(container);
    QVERIFY(!samePath(ahead, changed));
    QVERIFY(!changed.contains(QPointF(150, 100)));
    QVERIFY(ahead.contains(QPointF(150, 100)));
}

void TestCleanVectors::theExcludedPartIsTheFramesTracing()
{
    // The part of the container inside an exclusion curve is traced on the curves' box only: the
    // same outline as tracing the whole frame, moved to where the box is.
    model::ProjectData project;
    project.container = discContainer(QSize(400, 300));
    model::ConstraintCurve leg;
    leg.kind = model::ConstraintCurve::Kind::Exclusion;
    leg.polygon = QPolygonF({QPointF(250.3, 120.7), QPointF(395, 100), QPointF(395, 260.2), QPointF(240, 250)});
    project.constraints = {leg};
    QString error;
    const std::optional<io::Drawing> drawing = io::buildDrawing(project, m_registry, m_glyphs, &error);
    QVERIFY2(drawing, qPrintable(error));
    QImage frame(project.container.size(), QImage::Format_Grayscale8);
    frame.fill(255);
    {
        QPainter p(&frame);
        p.setPen(Qt::NoPen);
        p.setBrush(Qt::black);
        p.drawPolygon(leg.polygon);
    }
    for (int y = 0; y < frame.height(); ++y)
        for (int x = 0; x < frame.width(); ++x)
            frame.scanLine(y)[x] = frame.constScanLine(y)[x] == 0 && project.container.constScanLine(y)[x] == 0 ? 0 : 255;
    const QPainterPath whole = io::containerPath(frame);
    QVERIFY(!whole.isEmpty());
    QCOMPARE(drawing->excluded.elementCount(), whole.elementCount());
    QVERIFY(geometry::outlineDeviation(drawing->excluded, whole) < 1e-6);
    QVERIFY(geometry::outlineDeviation(whole, drawing->excluded) < 1e-6);
    QCOMPARE(drawing->exclusionAreas.size(), 1);
}

QTEST_GUILESS_MAIN(TestCleanVectors)
#include "tst_clean_vectors.moc"
