// SPDX-License-Identifier: GPL-3.0-or-later
// The SDK's helpers for rendering styles (callipack/stages/style_helpers.h, issue 17 item 3):
// random numbers, ink areas, clipping, hatch lines and points inside a glyph — each checked
// against what it promises, on shapes with holes and parts.
#include <callipack/stages/stage_error.h>
#include <callipack/stages/style_helpers.h>

#include <QtTest>

#include <cmath>

using namespace callipack::stages;

namespace {

/// A ring: outer radius 60 around (100, 100), a hole of radius 25 (a glyph "o").
QPainterPath ring()
{
    QPainterPath p;
    p.addEllipse(QPointF(100, 100), 60, 60);
    p.addEllipse(QPointF(100, 100), 25, 25);
    p.setFillRule(Qt::OddEvenFill);
    return p;
}

/// Two squares apart: a glyph in two parts ("i").
QPainterPath twoSquares()
{
    QPainterPath p;
    p.addRect(0, 0, 40, 40);
    p.addRect(100, 0, 40, 40);
    p.setFillRule(Qt::OddEvenFill);
    return p;
}

bool inRing(QPointF p, double slack = 1e-6)
{
    const double r = std::hypot(p.x() - 100, p.y() - 100);
    return r <= 60 + slack && r >= 25 - slack;
}

} // namespace

class TestStyleHelpers : public QObject
{
    Q_OBJECT

private slots:
    void randomIsSplitMix64();
    void randomIsTheSameForTheSameGlyph();
    void randomDiffersBetweenGlyphsSeedsAndStreams();
    void uniformAndBelowStayInRange();
    void normalHasUnitSpread();
    void inkAreaIsTheGlyphInsideItsSubregion();
    void insetAreaShrinksEverySide();
    void insideSpansSkipTheHole();
    void clipPolylineCutsAtTheBoundary();
    void clipPolylineKeepsALineWhollyInside();
    void hatchLinesFillTheAreaAndNotTheHole();
    void hatchLinesOfNeighboursLineUp();
    void hatchLinesRefuseTooFineASpacing();
    void pointsAreInsideAndApart();
    void pointsCoverEveryPart();
    void pointsAreDeterministic();
    void pointsRefuseTooManyOrBadSpacing();
};

void TestStyleHelpers::randomIsSplitMix64()
{
    // SplitMix64's published first outputs from state 0 (Vigna's splitmix64.c).
    StyleRandom r = StyleRandom::fromState(0);
    QCOMPARE(r.next(), Q_UINT64_C(0xe220a8397b1dcdaf));
    QCOMPARE(r.next(), Q_UINT64_C(0x6e789e6aa1b965f4));
    QCOMPARE(r.next(), Q_UINT64_C(0x06c45d188009454f));
}

void TestStyleHelpers::randomIsTheSameForTheSameGlyph()
{
    StyleRandom a(42, 7, 1), b(42, 7, 1);
    for (int i = 0; i < 100; ++i)
        QCOMPARE(a.next(), b.next());
}

void TestStyleHelpers::randomDiffersBetweenGlyphsSeedsAndStreams()
{
    const quint64 base = StyleRandom(42, 7, 1).next();
    QVERIFY(StyleRandom(43, 7, 1).next() != base);
    QVERIFY(StyleRandom(42, 8, 1).next() != base);
    QVERIFY(StyleRandom(42, 7, 2).next() != base);
    // Consecutive glyph seeds give unrelated sequences: no shared outputs among the first 64.
    QSet<quint64> seen;
    for (quint32 g = 0; g < 8; ++g) {
        StyleRandom r(g);
        for (int i = 0; i < 8; ++i)
            seen.insert(r.next());
    }
    QCOMPARE(seen.size(), 64);
}

void TestStyleHelpers::uniformAndBelowStayInRange()
{
    StyleRandom r(1);
    double sum = 0.0;
    QVector<int> counts(5, 0);
    for (int i = 0; i < 20000; ++i) {
        const double u = r.uniform();
        QVERIFY(u >= 0.0 && u < 1.0);
        sum += u;
        const double v = r.uniform(-3.0, 2.0);
        QVERIFY(v >= -3.0 && v < 2.0);
        const int k = r.below(5);
        QVERIFY(k >= 0 && k < 5);
        ++counts[k];
    }
    QVERIFY(std::abs(sum / 20000 - 0.5) < 0.01);
    for (const int c : counts)
        QVERIFY2(std::abs(c - 4000) < 250, qPrintable(QString::number(c)));
    QCOMPARE(r.below(1), 0);
    QCOMPARE(r.below(0), 0);
}

void TestStyleHelpers::normalHasUnitSpread()
{
    StyleRandom r(9);
    double sum = 0.0, squares = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const double x = r.normal();
        QVERIFY(std::isfinite(x));
        sum += x;
        squares += x * x;
    }
    QVERIFY(std::abs(sum / n) < 0.03);
    QVERIFY(std::abs(squares / n - 1.0) < 0.05);
}

void TestStyleHelpers::inkAreaIsTheGlyphInsideItsSubregion()
{
    StyleInput input;
    input.glyph = ring();
    input.glyph.setFillRule(Qt::WindingFill); // the helper makes the counter a hole whatever came in
    QPainterPath half;
    half.addRect(0, 0, 100, 200); // the left half
    input.subregion = half;
    const QPainterPath area = inkArea(input);
    QVERIFY(area.contains(QPointF(50, 100)));   // left of the ring's body
    QVERIFY(!area.contains(QPointF(150, 100))); // right: outside the subregion
    QVERIFY(!area.contains(QPointF(90, 100)));  // the counter
    QVERIFY(!area.contains(QPointF(30, 30)));   // outside the ring
    input.subregion = QPainterPath();
    QVERIFY(inkArea(input).contains(QPointF(150, 100)));
    QVERIFY(!inkArea(input).contains(QPointF(100, 100)));
}

void TestStyleHelpers::insetAreaShrinksEverySide()
{
    QPainterPath square;
    square.addRect(0, 0, 100, 100);
    const QPainterPath inset = insetArea(square, 10);
    const QRectF box = inset.boundingRect();
    QVERIFY2(std::abs(box.left() - 10) < 0.5 && std::abs(box.right() - 90) < 0.5, qPrintable(QString::number(box.left())));
    QVERIFY(inset.contains(QPointF(50, 50)));
    QVERIFY(!inset.contains(QPointF(5, 50)));
    // The ring's hole grows, its outside shrinks.
    const QPainterPath r = insetArea(ring(), 5);
    QVERIFY(r.contains(QPointF(100 + 42, 100)));
    QVERIFY(!r.contains(QPointF(100 + 57, 100)));
    QVERIFY(!r.contains(QPointF(100 + 27, 100)));
    // A glyph cut by its subregion shrinks at the cut too (Qt's intersection leaves a sliver
    // along the cut that kept the clipper from moving that edge).
    StyleInput cut;
    cut.glyph = ring();
    cut.subregion.addRect(0, 0, 120, 200);
    const QPainterPath shrunk = insetArea(inkArea(cut), 1.5);
    QVERIFY(shrunk.contains(QPointF(118.0, 50)));
    QVERIFY(!shrunk.contains(QPointF(118.8, 50)));
    QVERIFY(shrunk.boundingRect().right() < 118.6);
    QCOMPARE(insetArea(square, 0), square);
    QVERIFY(insetArea(square, 60).isEmpty());
}

void TestStyleHelpers::insideSpansSkipTheHole()
{
    QPolygonF outer, hole;
    outer << QPointF(0, 0) << QPointF(100, 0) << QPointF(100, 100) << QPointF(0, 100);
    hole << QPointF(40, 40) << QPointF(60, 40) << QPointF(60, 60) << QPointF(40, 60);
    const auto spans = insideSpans({outer, hole}, QPointF(0, 50), QPointF(1, 0));
    QCOMPARE(spans.size(), 2);
    QCOMPARE(spans[0].first, 0.0);
    QCOMPARE(spans[0].second, 40.0);
    QCOMPARE(spans[1].first, 60.0);
    QCOMPARE(spans[1].second, 100.0);
    // Through a vertex: counted once, still an even number of hits.
    const auto diagonal = insideSpans({outer}, QPointF(0, 0), QPointF(1, 1) / std::sqrt(2.0));
    QCOMPARE(diagonal.size(), 1);
    QVERIFY(std::abs(diagonal[0].second - diagonal[0].first - 100 * std::sqrt(2.0)) < 1e-6);
}

void TestStyleHelpers::clipPolylineCutsAtTheBoundary()
{
    // A zig-zag across the ring: the pieces lie in the ring, each end on its boundary or at the
    // line's own ends, and together they are all of the line that is inside.
    QPolygonF line;
    line << QPointF(20, 90) << QPointF(100, 110) << QPointF(180, 95);
    const QVector<QPolygonF> pieces = clipPolyline(line, ring());
    QCOMPARE(pieces.size(), 2); // left body, right body: the hole splits it
    double inside = 0.0;
    for (const QPolygonF &piece : pieces) {
        for (int i = 0; i + 1 < piece.size(); ++i) {
            QVERIFY(inRing((piece[i] + piece[i + 1]) / 2));
            inside += QLineF(piece[i], piece[i + 1]).length();
        }
        for (const QPointF &end : {piece.front(), piece.back()}) {
            const double r = std::hypot(end.x() - 100, end.y() - 100);
            QVERIFY2(std::abs(r - 60) < 0.5 || std::abs(r - 25) < 0.5, qPrintable(QString::number(r)));
        }
    }
    // The same length by dense sampling.
    double sampled = 0.0;
    for (int s = 0; s + 1 < line.size(); ++s) {
        const int steps = 20000;
        const double step = QLineF(line[s], line[s + 1]).length() / steps;
        for (int k = 0; k < steps; ++k)
            sampled += inRing(line[s] + (line[s + 1] - line[s]) * ((k + 0.5) / steps), 0) ? step : 0.0;
    }
    QVERIFY2(std::abs(inside - sampled) < 0.6, qPrintable(QStringLiteral("%1 vs %2").arg(inside).arg(sampled)));
}

void TestStyleHelpers::clipPolylineKeepsALineWhollyInside()
{
    QPolygonF line;
    line << QPointF(45, 100) << QPointF(50, 85) << QPointF(48, 75);
    const QVector<QPolygonF> pieces = clipPolyline(line, ring());
    QCOMPARE(pieces.size(), 1);
    QCOMPARE(pieces.front(), line);
    QPolygonF outside;
    outside << QPointF(95, 95) << QPointF(105, 105); // in the counter
    QVERIFY(clipPolyline(outside, ring()).isEmpty());
}

void TestStyleHelpers::hatchLinesFillTheAreaAndNotTheHole()
{
    QPainterPath square;
    square.addRect(0, 0, 100, 100);
    const QVector<QLineF> flat = hatchLines(square, 10, 0, 0.5);
    QCOMPARE(flat.size(), 10); // y = 5, 15, … 95
    for (int i = 0; i < flat.size(); ++i) {
        QVERIFY(std::abs(flat[i].length() - 100) < 1e-6);
        QVERIFY(std::abs(flat[i].p1().y() - (5 + 10 * i)) < 1e-6);
    }
    const QVector<QLineF> lines = hatchLines(ring(), 3, 30);
    QVERIFY(lines.size() > 45); // 40 across the diameter, those through the counter in two
    double length = 0.0;
    for (const QLineF &l : lines) {
        QVERIFY(inRing(l.center(), 0.1));
        QVERIFY(inRing(l.p1(), 0.1) && inRing(l.p2(), 0.1));
        const QPointF along = (l.p2() - l.p1()) / l.length(); // 30° counter-clockwise on screen
        QVERIFY(std::abs(along.x() * -0.5 - along.y() * std::sqrt(3.0) / 2) < 1e-9);
        length += l.length();
    }
    // Lines every 3 px over the ring's area (π (60² − 25²)) have about area / 3 of length.
    const double expected = M_PI * (60 * 60 - 25 * 25) / 3;
    QVERIFY2(std::abs(length - expected) < 0.03 * expected, qPrintable(QStringLiteral("%1 vs %2").arg(length).arg(expected)));
}

void TestStyleHelpers::hatchLinesOfNeighboursLineUp()
{
    // Anchored to the drawing: the lines of two glyphs side by side continue each other.
    const QVector<QLineF> lines = hatchLines(twoSquares(), 7, 0, 0.25);
    QSet<int> left, right;
    for (const QLineF &l : lines)
        (l.p1().x() < 50 ? left : right).insert(int(std::lround(l.p1().y() * 100)));
    QVERIFY(!left.isEmpty());
    QCOMPARE(left, right);
}

void TestStyleHelpers::hatchLinesRefuseTooFineASpacing()
{
    QPainterPath huge;
    huge.addRect(0, 0, 200000, 200000);
    QVERIFY_THROWS_EXCEPTION(StageError, hatchLines(huge, 1.0, 45));
    QVERIFY_THROWS_EXCEPTION(StageError, hatchLines(ring(), 0.0, 45));
    QVERIFY_THROWS_EXCEPTION(StageError, hatchLines(ring(), std::nan(""), 45));
    QVERIFY(hatchLines(QPainterPath(), 3, 45).isEmpty());
}

void TestStyleHelpers::pointsAreInsideAndApart()
{
    StyleRandom r(3);
    const QVector<QPointF> points = samplePointsInside(ring(), 5, r);
    // Random sequential adsorption keeps ~0.7 points per spacing²: π (60² − 25²) / 25 ≈ 374 × 0.7.
    QVERIFY2(points.size() > 200 && points.size() < 400, qPrintable(QString::number(points.size())));
    for (const QPointF &p : points)
        QVERIFY(inRing(p, 0.2));
    double nearest = 1e9;
    for (int i = 0; i < points.size(); ++i)
        for (int j = i + 1; j < points.size(); ++j)
            nearest = std::min(nearest, QLineF(points[i], points[j]).length());
    QVERIFY(nearest >= 5.0);
    // Nearly maximal (candidates on a grid of spacing / 2): no spot of the ring away from its
    // edges is more than 1.25 spacings from a point.
    for (int y = 45; y <= 155; y += 5)
        for (int x = 45; x <= 155; x += 5) {
            const QPointF q(x, y);
            const double rr = std::hypot(x - 100, y - 100);
            if (rr < 28 || rr > 57)
                continue;
            double d = 1e9;
            for (const QPointF &p : points)
                d = std::min(d, QLineF(p, q).length());
            QVERIFY2(d < 6.25, qPrintable(QStringLiteral("(%1, %2) is %3 from a point").arg(x).arg(y).arg(d)));
        }
}

void TestStyleHelpers::pointsCoverEveryPart()
{
    StyleRandom r(4);
    const QVector<QPointF> points = samplePointsInside(twoSquares(), 4, r);
    int left = 0, right = 0;
    for (const QPointF &p : points) {
        QVERIFY((p.x() >= 0 && p.x() <= 40) || (p.x() >= 100 && p.x() <= 140));
        (p.x() < 50 ? left : right)++;
    }
    QVERIFY(left > 40 && right > 40);
    QVERIFY(std::abs(left - right) < 0.25 * left);
}

void TestStyleHelpers::pointsAreDeterministic()
{
    StyleRandom a(11, 2), b(11, 2), c(12, 2);
    const QVector<QPointF> pa = samplePointsInside(ring(), 6, a);
    QCOMPARE(samplePointsInside(ring(), 6, b), pa);
    QVERIFY(samplePointsInside(ring(), 6, c) != pa);
}

void TestStyleHelpers::pointsRefuseTooManyOrBadSpacing()
{
    StyleRandom r(1);
    QVERIFY_THROWS_EXCEPTION(StageError, samplePointsInside(ring(), 0.05, r));
    QVERIFY_THROWS_EXCEPTION(StageError, samplePointsInside(ring(), 2, r, 100));
    QVERIFY_THROWS_EXCEPTION(StageError, samplePointsInside(ring(), -1, r));
    QVERIFY(samplePointsInside(QPainterPath(), 3, r).isEmpty());
    try {
        samplePointsInside(ring(), 2, r, 100);
    } catch (const StageError &e) {
        QVERIFY2(e.message().contains(QStringLiteral("spacing of 2 px")), qPrintable(e.message()));
    }
}

QTEST_GUILESS_MAIN(TestStyleHelpers)
#include "tst_style_helpers.moc"
