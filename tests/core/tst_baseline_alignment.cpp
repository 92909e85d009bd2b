// SPDX-License-Identifier: GPL-3.0-or-later
// Letters of a word on one baseline (stages/baseline_alignment.h, issue 14): where a drawn glyph
// can go in its subregion, and which places a word's glyphs take.
#include <callipack/stages/baseline_alignment.h>

#include <QTest>

#include <cmath>

using namespace callipack;
using namespace callipack::stages;

class TestBaselineAlignment : public QObject
{
    Q_OBJECT

private slots:
    void roomMovesAGlyphUpAndDown();
    void roomShrinksAGlyphWhereTheSubregionNarrows();
    void emptyShapesHaveNoRoom();
    void aWordComesToOneBaseline();
    void onlyNeighboursOfOneWordAndLineAlign();
    void aGlyphWithoutRoomStays();
};

namespace {

QPainterPath rect(double x, double y, double w, double h)
{
    QPainterPath p;
    p.addRect(x, y, w, h);
    return p;
}

QPainterPath disc(double x, double y, double d)
{
    QPainterPath p;
    p.addEllipse(QRectF(x, y, d, d));
    return p;
}

/// A glyph that is a disc of diameter 30 standing on `baseline` at x = 10..40 in a 50 × 200
/// column, and its room.
struct Column {
    QPainterPath subregion = rect(0, 0, 50, 200);
    QPainterPath glyph;
    BaselineRoom room;
    explicit Column(double baseline)
        : glyph(disc(10, baseline - 30, 30)), room(glyph, baseline, subregion)
    {
    }
};

BaselineSlot slot(int letter, double baseline, const BaselineRoom *room, int word = 0, int line = 0, double x = -1)
{
    BaselineSlot s;
    s.letter = letter;
    s.word = word;
    s.line = line;
    const double left = x >= 0 ? x : 40.0 * letter;
    s.box = QRectF(left, baseline - 30, 30, 30);
    s.baseline = baseline;
    s.room = room;
    return s;
}

} // namespace

void TestBaselineAlignment::roomMovesAGlyphUpAndDown()
{
    const Column c(180);
    QVERIFY(c.room.isValid());
    QCOMPARE(c.room.reach(), 200.0);
    QTransform t;
    // Up to baseline 80: it fits there at its own size, and the move takes its foot there.
    QCOMPARE(c.room.fitAt(80, 0.85, &t), 1.0);
    const QRectF moved = t.map(c.glyph).boundingRect();
    QVERIFY2(std::abs(moved.bottom() - 80) < 0.5, qPrintable(QString::number(moved.bottom())));
    QVERIFY(std::abs(moved.width() - 30) < 0.5);
    // Where it is, it stays put.
    QCOMPARE(c.room.fitAt(180, 0.85, &t), 1.0);
    QVERIFY(std::abs(t.map(QPointF(25, 165)).x() - 25) < 1.0);
    // Beyond the subregion's foot or head it fits nowhere.
    QCOMPARE(c.room.fitAt(210, 0.85, &t), 0.0);
    QCOMPARE(c.room.fitAt(20, 0.85, &t), 0.0);
}

void TestBaselineAlignment::roomShrinksAGlyphWhereTheSubregionNarrows()
{
    // A subregion wide at its foot (100) and narrow at its head (50): a disc of 80 standing at
    // the foot fits at the head only at about 50/80 of its size.
    const QPainterPath subregion = rect(0, 100, 100, 100).united(rect(25, 0, 50, 100));
    const QPainterPath glyph = disc(10, 110, 80);
    const BaselineRoom room(glyph, 190, subregion);
    QTransform t;
    QCOMPARE(room.fitAt(190, 0.5, &t), 1.0);
    const double s = room.fitAt(90, 0.5, &t);
    QVERIFY2(s > 0.55 && s <= 0.625, qPrintable(QString::number(s)));
    const QRectF moved = t.map(glyph).boundingRect();
    QVERIFY(moved.left() >= 25 - 0.5 && moved.right() <= 75 + 0.5);
    QVERIFY(std::abs(moved.bottom() - 90) < 0.5);
    // Not at all when it may not shrink that far.
    QCOMPARE(room.fitAt(90, 0.85, &t), 0.0);
}

void TestBaselineAlignment::emptyShapesHaveNoRoom()
{
    QTransform t;
    QVERIFY(!BaselineRoom(QPainterPath(), 10, rect(0, 0, 10, 10)).isValid());
    QVERIFY(!BaselineRoom(disc(0, 0, 5), 5, QPainterPath()).isValid());
    QCOMPARE(BaselineRoom(QPainterPath(), 10, rect(0, 0, 10, 10)).fitAt(5, 0.5, &t), 0.0);
    QVERIFY(alignBaselines({}).isEmpty());
}

void TestBaselineAlignment::aWordComesToOneBaseline()
{
    // Two glyphs that hold still on baseline 100 and one between them on 160 that may move: it
    // comes to 100, at its own size.
    const Column middle(160);
    const QVector<BaselineMove> moves = alignBaselines({slot(0, 100, nullptr), slot(1, 160, &middle.room), slot(2, 100, nullptr)});
    QCOMPARE(moves.size(), 3);
    QCOMPARE(moves[0].baseline, 100.0);
    QCOMPARE(moves[2].baseline, 100.0);
    QVERIFY2(std::abs(moves[1].baseline - 100) < 1.0, qPrintable(QString::number(moves[1].baseline)));
    QCOMPARE(moves[1].scale, 1.0);
    QVERIFY(std::abs(moves[1].transform.map(middle.glyph).boundingRect().bottom() - 100) < 0.5);
    QVERIFY(moves[0].transform.isIdentity());
}

void TestBaselineAlignment::onlyNeighboursOfOneWordAndLineAlign()
{
    const Column c(160);
    // Another word, another line, or far away (a word continued in another part of the shape):
    // nothing to align with.
    for (const BaselineSlot &other : {slot(1, 160, &c.room, 1), slot(1, 160, &c.room, 0, 1), slot(1, 160, &c.room, 0, 0, 400)}) {
        const QVector<BaselineMove> moves = alignBaselines({slot(0, 100, nullptr), other});
        QCOMPARE(moves[1].baseline, 160.0);
        QVERIFY(moves[1].transform.isIdentity());
    }
    // Letters that are not consecutive are not neighbours either.
    const QVector<BaselineMove> moves = alignBaselines({slot(0, 100, nullptr), slot(2, 160, &c.room)});
    QCOMPARE(moves[1].baseline, 160.0);
}

void TestBaselineAlignment::aGlyphWithoutRoomStays()
{
    // A glyph that fills its subregion (a warped one) cannot move; the movable one joins it.
    const QPainterPath full = rect(0, 0, 30, 30);
    const BaselineRoom none(full, 30, full);
    QTransform t;
    QCOMPARE(none.fitAt(20, 0.85, &t), 0.0);
    const Column c(160);
    const QVector<BaselineMove> moves = alignBaselines({slot(0, 30, &none), slot(1, 160, &c.room)});
    QCOMPARE(moves[0].baseline, 30.0);
    QVERIFY(moves[0].transform.isIdentity());
    // 30 is above the column's head for a disc of 30 (its top would be at 0: it just fits).
    QVERIFY2(std::abs(moves[1].baseline - 30) < 26, qPrintable(QString::number(moves[1].baseline)));
}

QTEST_MAIN(TestBaselineAlignment)
#include "tst_baseline_alignment.moc"
