// SPDX-License-Identifier: GPL-3.0-or-later
// Pieces and holes of drawn shapes (geometry/topology.h), the check that a warped glyph is still
// its letter (issue 13), and the legibility helpers around it (stages/legibility.h).
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/topology.h>
#include <callipack/model/project.h>
#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/legibility.h>
#include <callipack/stages/matcher.h>
#include <callipack/stages/progress.h>
#include <callipack/stages/warper.h>

#include <support/fake_stages.h>

#include <QPainter>
#include <QTest>

#include <cmath>
#include <future>
#include <initializer_list>

using namespace callipack;
using namespace callipack::geometry;

class TestTopology : public QObject
{
    Q_OBJECT

private slots:
    void rasters_data();
    void rasters();
    void specksAreIgnored();
    void emptyShapes();
    void letters_data();
    void letters();
    void cutStrokeIsTorn();
    void largeShapesAreDrawnSmaller();
    void judgeImageIsDarkOnWhite();
    void checkGlyphComparesWithTheLetter();
    void openAndSelfIntersectingContours();
    void agreesWithAnAntialiasedFill();
    void rememberedTopologiesSurviveEviction();
    void aSliverIsASpike();
    void lettersHaveNoSpikes();
    void aSpikedDrawingIsPassedOver();

private:
    GlyphProvider m_glyphs;
};

namespace {

/// A raster from rows of '#' (ink) and '.' (background).
QImage raster(const QStringList &rows)
{
    QImage image(int(rows.first().size()), int(rows.size()), QImage::Format_Grayscale8);
    image.fill(0);
    for (int y = 0; y < rows.size(); ++y)
        for (int x = 0; x < rows[y].size(); ++x)
            image.scanLine(y)[x] = rows[y][x] == QLatin1Char('#') ? 255 : 0;
    return image;
}

QStringList lines(std::initializer_list<const char *> rows)
{
    QStringList out;
    for (const char *r : rows)
        out << QString::fromLatin1(r);
    return out;
}

Topology of(const QImage &image, double speck = kTopologySpeck)
{
    return rasterTopology(image.constBits(), image.width(), image.height(), image.bytesPerLine(), speck);
}

} // namespace

void TestTopology::rasters_data()
{
    QTest::addColumn<QStringList>("rows");
    QTest::addColumn<int>("pieces");
    QTest::addColumn<int>("holes");
    QTest::newRow("one block") << lines({"....", ".##.", ".##.", "...."}) << 1 << 0;
    QTest::newRow("ring") << lines({"#####", "#...#", "#...#", "#####"}) << 1 << 1;
    QTest::newRow("two rings") << lines({"#########", "#...#...#", "#########"}) << 1 << 2;
    QTest::newRow("two blocks") << lines({"##..##", "##..##"}) << 2 << 0;
    // Ink is 8-connected: a diagonal step joins.
    QTest::newRow("diagonal") << lines({"##..", "##..", "..##", "..##"}) << 1 << 0;
    // Background is 4-connected: a gap through a diagonal is no way out, the hole stays closed.
    QTest::newRow("diagonal wall") << lines({".###.", "#...#", "#...#", ".###."}) << 1 << 1;
    // The shape touches the raster's edge: the background around it is still the outside.
    QTest::newRow("touching the edge") << lines({"###", "#.#", "###"}) << 1 << 1;
    QTest::newRow("c open at the edge") << lines({"###", "#..", "###"}) << 1 << 0;
}

void TestTopology::rasters()
{
    QFETCH(QStringList, rows);
    QFETCH(int, pieces);
    QFETCH(int, holes);
    const Topology t = of(raster(rows), 0.0);
    QCOMPARE(t.pieces, pieces);
    QCOMPARE(t.holes, holes);
}

void TestTopology::specksAreIgnored()
{
    // A 20 × 20 block (400 pixels of ink) with a one-pixel speck and a one-pixel hole: both are
    // under 1 % of the ink, so the shape counts as one piece without holes; counted with no
    // threshold they show.
    QStringList rows(24, QString(24, QLatin1Char('.')));
    for (int y = 2; y < 22; ++y)
        for (int x = 2; x < 22; ++x)
            rows[y][x] = QLatin1Char('#');
    rows[10][10] = QLatin1Char('.');
    rows[0][0] = QLatin1Char('#');
    QCOMPARE(of(raster(rows)), (Topology{1, 0}));
    QCOMPARE(of(raster(rows), 0.0), (Topology{2, 1}));
}

void TestTopology::emptyShapes()
{
    QCOMPARE(pathTopology(QPainterPath()), (Topology{0, 0}));
    QCOMPARE(of(raster(lines({"...", "..."}))), (Topology{0, 0}));
    QVERIFY(rasterizeFilled(QPainterPath(), 1.0).isNull());
    QPainterPath nan;
    nan.addRect(QRectF(0, 0, qQNaN(), 1));
    QCOMPARE(pathTopology(nan), (Topology{0, 0}));
}

void TestTopology::letters_data()
{
    QTest::addColumn<QString>("family");
    QTest::addColumn<QString>("letter");
    QTest::addColumn<int>("pieces");
    QTest::addColumn<int>("holes");
    const QString serif = QStringLiteral("DejaVu Serif:bold");
    const QString sans = QStringLiteral("Bitstream Vera Sans:bold");
    QTest::newRow("o") << serif << QStringLiteral("o") << 1 << 1;
    QTest::newRow("B") << serif << QStringLiteral("B") << 1 << 2;
    QTest::newRow("i") << serif << QStringLiteral("i") << 2 << 0;
    QTest::newRow("j") << sans << QStringLiteral("j") << 2 << 0;
    QTest::newRow("c") << sans << QStringLiteral("c") << 1 << 0;
    QTest::newRow("g serif") << serif << QStringLiteral("g") << 1 << 1;
    QTest::newRow("8") << sans << QStringLiteral("8") << 1 << 2;
    QTest::newRow("ä") << sans << QStringLiteral("ä") << 3 << 1;
}

void TestTopology::letters()
{
    QFETCH(QString, family);
    QFETCH(QString, letter);
    QFETCH(int, pieces);
    QFETCH(int, holes);
    QString error;
    const auto glyph = m_glyphs.outline(family, letter.toUcs4().first(), &error);
    QVERIFY2(glyph, qPrintable(error));
    const Topology t = glyphTopology(glyph->path);
    QCOMPARE(t.pieces, pieces);
    QCOMPARE(t.holes, holes);
}

void TestTopology::cutStrokeIsTorn()
{
    // An "o" cut by a vertical band, as a subregion's border cuts a stroke: two pieces, no hole.
    QString error;
    const auto o = m_glyphs.outline(QStringLiteral("DejaVu Serif:bold"), U'o', &error);
    QVERIFY2(o, qPrintable(error));
    const QPainterPath drawn = o->path * QTransform::fromScale(100, 100);
    const QRectF box = drawn.boundingRect();
    QPainterPath keep;
    keep.addRect(box.adjusted(-1, -1, 1, 1));
    QPainterPath band;
    band.addRect(QRectF(box.center().x() - 3, box.top() - 2, 6, box.height() + 4));
    const QPainterPath cut = drawn.intersected(keep.subtracted(band));
    QCOMPARE(pathTopology(drawn), (Topology{1, 1}));
    QCOMPARE(pathTopology(cut), (Topology{2, 0}));
}

void TestTopology::largeShapesAreDrawnSmaller()
{
    QPainterPath ring;
    ring.setFillRule(Qt::OddEvenFill);
    ring.addEllipse(QPointF(0, 0), 50000, 50000);
    ring.addEllipse(QPointF(0, 0), 25000, 25000);
    const QImage image = rasterizeFilled(ring, 1.0, 512);
    QVERIFY(image.width() <= 512 && image.height() <= 512);
    QCOMPARE(pathTopology(ring), (Topology{1, 1}));
}

void TestTopology::judgeImageIsDarkOnWhite()
{
    QPainterPath square;
    square.addRect(QRectF(10, 10, 4, 4)); // smaller than the judge's least height
    const QImage image = stages::judgeImage(square);
    QCOMPARE(image.format(), QImage::Format_Grayscale8);
    QVERIFY(image.height() >= 24);
    QCOMPARE(qGray(image.pixel(0, 0)), 255);
    QCOMPARE(qGray(image.pixel(image.width() / 2, image.height() / 2)), 0);
    QVERIFY(stages::judgeImage(QPainterPath()).isNull());
}

void TestTopology::checkGlyphComparesWithTheLetter()
{
    model::ProjectData project;
    model::Letter letter;
    letter.character = U'o';
    project.letters.append(letter);
    QString error;
    const auto o = m_glyphs.outline(QStringLiteral("DejaVu Serif:bold"), U'o', &error);
    QVERIFY2(o, qPrintable(error));
    model::WarpedGlyph g;
    g.letter = 0;
    g.chosen.fontFamily = QStringLiteral("DejaVu Serif:bold");
    g.chosen.glyph = U'o';
    g.outline = o->path * QTransform::fromScale(80, 80);
    auto check = stages::checkGlyph(project, g, m_glyphs);
    QVERIFY(check);
    QVERIFY(check->whole());
    // The counter filled in: one piece, no hole — not the letter any more.
    QPainterPath blob;
    blob.addEllipse(g.outline.boundingRect());
    g.outline = blob;
    check = stages::checkGlyph(project, g, m_glyphs);
    QVERIFY(check);
    QCOMPARE(check->drawn, (Topology{1, 0}));
    QCOMPARE(check->expected, (Topology{1, 1}));
    QVERIFY(!check->whole());
    g.letter = 3;
    QVERIFY(!stages::checkGlyph(project, g, m_glyphs));
}

void TestTopology::openAndSelfIntersectingContours()
{
    // Issue 13, bad input: fonts with open or self-intersecting contours. The count follows the
    // path's own fill rule, as a renderer draws it; an open contour is filled as if closed; a
    // contour without area is no ink; nothing throws.
    // One contour that runs round a square, crosses to an inner square and runs round it the same
    // way, then back: inside the inner square it winds twice.
    QPainterPath loops;
    loops.moveTo(0, 0);
    for (const QPointF p : {QPointF(100, 0), QPointF(100, 100), QPointF(0, 100), QPointF(0, 0), QPointF(30, 30), QPointF(70, 30),
                            QPointF(70, 70), QPointF(30, 70), QPointF(30, 30)})
        loops.lineTo(p);
    loops.closeSubpath();
    loops.setFillRule(Qt::OddEvenFill);
    QCOMPARE(pathTopology(loops), (Topology{1, 1})); // the inner square is a counter
    loops.setFillRule(Qt::WindingFill);
    QCOMPARE(pathTopology(loops), (Topology{1, 0}));
    QPainterPath twice; // a square traced twice: odd-even leaves nothing, winding fills it
    twice.moveTo(0, 0);
    for (int round = 0; round < 2; ++round)
        for (const QPointF p : {QPointF(100, 0), QPointF(100, 100), QPointF(0, 100), QPointF(0, 0)})
            twice.lineTo(p);
    twice.setFillRule(Qt::OddEvenFill);
    QCOMPARE(pathTopology(twice), (Topology{0, 0}));
    twice.setFillRule(Qt::WindingFill);
    QCOMPARE(pathTopology(twice), (Topology{1, 0}));
    QPainterPath open; // a square ring whose outer contour is never closed
    open.moveTo(0, 0);
    open.lineTo(100, 0);
    open.lineTo(100, 100);
    open.lineTo(0, 100);
    open.addRect(30, 30, 40, 40);
    open.setFillRule(Qt::OddEvenFill);
    QCOMPARE(pathTopology(open), (Topology{1, 1}));
    QPainterPath hairline; // no area at all
    hairline.moveTo(0, 0);
    hairline.lineTo(100, 0);
    hairline.lineTo(0, 0);
    QCOMPARE(pathTopology(hairline), (Topology{0, 0}));
    QCOMPARE(glyphTopology(hairline), (Topology{0, 0}));
}

void TestTopology::agreesWithAnAntialiasedFill()
{
    // rasterizeFilled() is its own exact-area fill, not QPainter's (issue 16: Qt's fills wake its
    // thread pool). It must see what an antialiased QPainter fill covers by more than half: on
    // letters of three typefaces, small and large, turned and sheared, in both fill rules, the
    // same pieces and holes, and all but a sliver of the pixels (those covered within a few
    // percent of one half).
    long long ink = 0, differ = 0;
    int shapes = 0;
    for (const QString &family : {QStringLiteral("DejaVu Serif:bold"), QStringLiteral("Bitstream Vera Sans:bold"),
                                  QStringLiteral("URW Bookman")}) {
        for (const char32_t c : U"aBegkmoQRsw&8") {
            if (c == 0)
                continue;
            QString error;
            const auto glyph = m_glyphs.outline(family, c, &error);
            QVERIFY2(glyph, qPrintable(error));
            for (const double size : {30.0, 140.0}) {
                for (int turn = 0; turn < 3; ++turn) {
                    QPainterPath path = glyph->path * QTransform().rotate(31.0 * turn).shear(0.2 * turn, 0.0).scale(size, size);
                    path.setFillRule(turn == 1 ? Qt::OddEvenFill : Qt::WindingFill);
                    const QImage ours = rasterizeFilled(path, 1.0);
                    QVERIFY(!ours.isNull());
                    QImage theirs(ours.size(), QImage::Format_Alpha8);
                    theirs.fill(0);
                    QPainter painter(&theirs);
                    painter.setRenderHint(QPainter::Antialiasing, true);
                    painter.setPen(Qt::NoPen);
                    painter.setBrush(Qt::black);
                    painter.translate(2, 2); // rasterizeFilled's margin
                    painter.translate(-path.boundingRect().topLeft());
                    painter.drawPath(path);
                    painter.end();
                    for (int y = 0; y < ours.height(); ++y)
                        for (int x = 0; x < ours.width(); ++x) {
                            const bool a = ours.constScanLine(y)[x] != 0, b = theirs.constScanLine(y)[x] > 127;
                            ink += b;
                            differ += a != b;
                            if (b)
                                theirs.scanLine(y)[x] = 255;
                            else
                                theirs.scanLine(y)[x] = 0;
                        }
                    const Topology expected = rasterTopology(theirs.constBits(), theirs.width(), theirs.height(), theirs.bytesPerLine());
                    QCOMPARE(pathTopology(path), expected);
                    ++shapes;
                }
            }
        }
    }
    QCOMPARE(shapes, 3 * 13 * 2 * 3);
    QVERIFY2(ink > 100000, qPrintable(QString::number(ink)));
    QVERIFY2(double(differ) <= 0.005 * double(ink), qPrintable(QStringLiteral("%1 of %2 ink pixels differ").arg(differ).arg(ink)));
}

void TestTopology::rememberedTopologiesSurviveEviction()
{
    // glyphTopology() remembers the last 256 outlines, found by a hash of their exact elements:
    // 400 outlines of 1–3 squares, with or without a hole, each a hair apart from the others
    // (every key distinct), asked from two threads at once, then the first ones again (forgotten
    // since) and the last ones (remembered), must each give the pieces and holes it has.
    auto outline = [](int k) {
        QPainterPath p;
        p.setFillRule(Qt::OddEvenFill);
        const double nudge = 1e-6 * k; // a different key for every k, the same shape
        for (int s = 0; s <= k % 3; ++s) {
            p.addRect(QRectF(0.3 * s + nudge, 0.0, 0.2, 0.2));
            if (k % 2)
                p.addRect(QRectF(0.3 * s + 0.05 + nudge, 0.05, 0.1, 0.1));
        }
        return p;
    };
    auto expected = [](int k) { return Topology{k % 3 + 1, k % 2 ? k % 3 + 1 : 0}; };
    auto ask = [&](int from, int to) {
        int wrong = 0;
        for (int k = from; k < to; ++k)
            wrong += glyphTopology(outline(k)) == expected(k) ? 0 : 1;
        return wrong;
    };
    std::future<int> other = std::async(std::launch::async, ask, 200, 400);
    QCOMPARE(ask(0, 200), 0);
    QCOMPARE(other.get(), 0);
    QCOMPARE(ask(0, 50), 0);
    QCOMPARE(ask(350, 400), 0);
    QCOMPARE(ask(0, 400), 0);
}

void TestTopology::aSliverIsASpike()
{
    // A disc of radius 20 (r, a quarter of its deep half width, about 4.6 px) with a one-pixel
    // line 40 px long out of it: the line's end is 40 px from what the opening keeps, about 9 r.
    QImage disc(64, 110, QImage::Format_Grayscale8);
    disc.fill(0);
    for (int y = 0; y < disc.height(); ++y)
        for (int x = 0; x < disc.width(); ++x)
            if (std::hypot(x - 31.5, y - 31.5) <= 20.0)
                disc.scanLine(y)[x] = 255;
    const double round = rasterSpikeReach(disc.constBits(), disc.width(), disc.height(), disc.bytesPerLine());
    QVERIFY2(round < 1.0, qPrintable(QString::number(round)));
    QImage spiked = disc;
    for (int y = 52; y < 92; ++y)
        spiked.scanLine(y)[32] = 255;
    const double reach = rasterSpikeReach(spiked.constBits(), spiked.width(), spiked.height(), spiked.bytesPerLine());
    QVERIFY2(reach > 7.5 && reach < 10.5, qPrintable(QString::number(reach)));
    // A stub as wide as the disc's stroke is part of the shape, not a spike.
    QImage stub = disc;
    for (int y = 48; y < 70; ++y)
        for (int x = 24; x < 40; ++x)
            stub.scanLine(y)[x] = 255;
    QVERIFY(rasterSpikeReach(stub.constBits(), stub.width(), stub.height(), stub.bytesPerLine()) < kSpikeReach);
    QCOMPARE(rasterSpikeReach(nullptr, 0, 0, 0), 0.0);
    QImage empty(8, 8, QImage::Format_Grayscale8);
    empty.fill(0);
    QCOMPARE(rasterSpikeReach(empty.constBits(), 8, 8, empty.bytesPerLine()), 0.0);

    // The same on a path, whatever its size: an "o" with a sliver drawn to a point.
    QString error;
    const auto o = m_glyphs.outline(QStringLiteral("DejaVu Serif:bold"), U'o', &error);
    QVERIFY2(o, qPrintable(error));
    for (const double size : {30.0, 300.0, 3000.0}) {
        const QPainterPath drawn = o->path * QTransform::fromScale(size, size);
        const QRectF box = drawn.boundingRect();
        QPainterPath sliver;
        sliver.moveTo(box.right() - 0.3 * box.width(), box.top() + 0.1 * box.height());
        sliver.lineTo(box.right() - 0.2 * box.width(), box.top() + 0.1 * box.height());
        sliver.lineTo(box.right() + 0.1 * box.width(), box.top() - 0.6 * box.height());
        sliver.closeSubpath();
        QVERIFY2(pathSpikeReach(drawn) < 1.5, qPrintable(QString::number(pathSpikeReach(drawn))));
        const double spike = pathSpikeReach(drawn.united(sliver));
        QVERIFY2(spike > kSpikeReach, qPrintable(QStringLiteral("size %1: %2").arg(size).arg(spike)));
    }
}

void TestTopology::lettersHaveNoSpikes()
{
    // The letters of the default typefaces, unwarped, stay far below a spike: serifs, pointed
    // apexes, the hooks of "a", "f", "j" and the tail of a "Q" reach at most about 1.7.
    double most = 0.0;
    QString worst;
    for (const QString &family : {QStringLiteral("DejaVu Serif:bold"), QStringLiteral("Bitstream Vera Sans:bold"),
                                  QStringLiteral("URW Bookman:bold"), QStringLiteral("Nimbus Mono PS:bold")}) {
        for (const char32_t c : std::u32string(U"abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789")) {
            QString error;
            const auto glyph = m_glyphs.outline(family, c, &error);
            QVERIFY2(glyph, qPrintable(error));
            const double reach = pathSpikeReach(glyph->path);
            if (reach > most) {
                most = reach;
                worst = family + QStringLiteral(" ") + QString::fromUcs4(&c, 1);
            }
        }
    }
    QVERIFY2(most < kSpikeReach - 1.0, qPrintable(QStringLiteral("%1: %2").arg(worst).arg(most)));
}

namespace {

/// A plan with two correspondences: the glyph scaled into its region, shift 0 with a sliver
/// pulled out to the region's corner (when `spikeBoth`, shift 1 too), shift 1 plain; the matcher
/// prices shift 0 lower.
class SliverPlan : public stages::WarpPlan
{
public:
    SliverPlan(const stages::WarpInput &in, bool spikeBoth) : m_in(in), m_spikeBoth(spikeBoth) {}
    int shiftCount() const override { return 2; }
    stages::WarpOutput warp(int shift) const override
    {
        QRectF g;
        for (const QPolygonF &c : m_in.glyph)
            g = g.united(c.boundingRect());
        const QRectF r = m_in.region.boundingRect().adjusted(8, 8, -8, -8);
        QTransform t;
        t.translate(r.left(), r.top() + 0.3 * r.height());
        t.scale(r.width() / g.width(), 0.7 * r.height() / g.height());
        t.translate(-g.left(), -g.top());
        QVector<QPolygonF> outline;
        for (const QPolygonF &c : m_in.glyph)
            outline.append(t.map(c));
        if (shift == 0 || m_spikeBoth) {
            // A sliver from the glyph's top to the region's top right corner, as one more
            // contour overlapping the glyph (the drawing's fill is odd-even: it is unioned).
            QPainterPath drawn;
            drawn.setFillRule(Qt::WindingFill);
            for (const QPolygonF &c : outline)
                drawn.addPolygon(c);
            const QRectF box = t.mapRect(g);
            QPainterPath sliver;
            sliver.moveTo(box.center().x() - 3, box.top() + 6);
            sliver.lineTo(box.center().x() + 3, box.top() + 6);
            sliver.lineTo(r.right(), r.top() - 6);
            sliver.closeSubpath();
            outline = drawn.simplified().united(sliver).toSubpathPolygons();
        }
        return testsupport::madeUpOutput(m_in, outline, 1.0 + shift);
    }

private:
    stages::WarpInput m_in;
    bool m_spikeBoth;
};

class ByAreaPlan : public stages::MatchPlan
{
public:
    model::MatchCosts cost(const QPolygonF &, double warpedArea, double) const override
    {
        model::MatchCosts c;
        c.total = c.area = 0.1 * warpedArea;
        return c;
    }
};

} // namespace

void TestTopology::aSpikedDrawingIsPassedOver()
{
    // Issue 13: a whole glyph with a sliver pulled out to its region's corner is not taken while
    // a drawing without one is found; when every drawing has one, the cheapest is taken, and it
    // is whole, not torn.
    model::ProjectData d;
    d.container = QImage(200, 200, QImage::Format_Grayscale8);
    d.container.fill(0);
    d.letters = model::lettersForText(QStringLiteral("o"));
    QPainterPath region;
    region.addRect(10, 10, 150, 150);
    d.subregions.append({0, region});
    d.typefaces = {QStringLiteral("DejaVu Sans")};
    d.tryUpperCase = false;
    const testsupport::FunctionWarper clean = testsupport::warperOf<SliverPlan>(false);
    const testsupport::FunctionWarper spiked = testsupport::warperOf<SliverPlan>(true);
    const testsupport::FunctionMatcher matcher([](const QPolygonF &) { return std::make_unique<ByAreaPlan>(); });
    QString error;
    auto match = [&](const stages::Warper &warper) {
        stages::MatchSettings settings;
        settings.warper = &warper;
        settings.matcher = &matcher;
        settings.samples = 24;
        stages::SimpleProgress progress;
        return stages::matchGlyphs(d, {}, m_glyphs, settings, progress, &error);
    };
    auto matched = match(clean);
    QVERIFY2(matched && matched->size() == 1, qPrintable(error));
    QCOMPARE(matched->at(0).chosen.shift, 1);
    QVERIFY(!matched->at(0).chosen.torn);
    QVERIFY(pathSpikeReach(matched->at(0).outline) < kSpikeReach);

    matched = match(spiked);
    QVERIFY2(matched && matched->size() == 1, qPrintable(error));
    QCOMPARE(matched->at(0).chosen.shift, 0);
    QVERIFY(!matched->at(0).chosen.torn);
    QVERIFY(pathSpikeReach(matched->at(0).outline) > kSpikeReach);
}

QTEST_MAIN(TestTopology)
#include "tst_topology.moc"
