// SPDX-License-Identifier: GPL-3.0-or-later
// Letters of a word on one baseline (stages/baseline_alignment.h, issue 14): where a drawn glyph
// can go in its subregion, and which places a word's glyphs take. Its fake warper and matcher
// also drive matchGlyphs for a letter that cannot be matched (issue 15: partial results).
#include <callipack/geometry/glyph_provider.h>
#include <callipack/model/project.h>
#include <callipack/stages/baseline_alignment.h>
#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/matcher.h>
#include <callipack/stages/progress.h>
#include <callipack/stages/warper.h>

#include <support/fake_stages.h>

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
    void matchingAndTheCandidateBrowserAlign();
    void punctuationIsSetAtTheSizeOfItsWord();
    void aLetterThatCannotBeMatchedDoesNotBlockTheOthers();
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

/// A warper that draws the glyph upright, 12 units tall, standing on its subregion's foot (as
/// an inscribed copy in a tall subregion may): one correspondence.
class FootPlan : public stages::WarpPlan
{
public:
    explicit FootPlan(const stages::WarpInput &in) : m_in(in) {}
    int shiftCount() const override { return 1; }
    stages::WarpOutput warp(int) const override
    {
        QRectF g;
        for (const QPolygonF &c : m_in.glyph)
            g = g.united(c.boundingRect());
        const QRectF r = m_in.region.boundingRect();
        const double s = 12.0 / g.height();
        QTransform t;
        t.translate(r.center().x(), r.bottom() - 2.0);
        t.scale(s, s);
        t.translate(-g.center().x(), -g.bottom());
        QVector<QPolygonF> outline;
        for (const QPolygonF &c : m_in.glyph)
            outline.append(t.map(c));
        return testsupport::madeUpOutput(m_in, outline);
    }

private:
    stages::WarpInput m_in;
};

class FlatPlan : public stages::MatchPlan
{
public:
    model::MatchCosts cost(const QPolygonF &, double, double) const override
    {
        model::MatchCosts c;
        c.total = 0.5;
        return c;
    }
};

class FlatMatcher : public stages::Matcher
{
public:
    std::unique_ptr<stages::MatchPlan> plan(const QPolygonF &, const QVariantMap &) const override
    {
        return std::make_unique<FlatPlan>();
    }
};

/// Matching with the fake warper and matcher over one 64×64 container, DejaVu Sans lower case.
struct MatchRig {
    model::ProjectData d;
    const geometry::GlyphProvider glyphs;
    const testsupport::FunctionWarper warper = testsupport::warperOf<FootPlan>();
    const FlatMatcher matcher;
    stages::MatchSettings settings;
    stages::SimpleProgress progress;
    QString error;
    MatchRig(const QString &text, const QVector<QPainterPath> &subregions)
    {
        d.container = QImage(64, 64, QImage::Format_Grayscale8);
        d.container.fill(0);
        d.letters = model::lettersForText(text);
        for (int i = 0; i < subregions.size(); ++i)
            d.subregions.append({i, subregions[i]});
        d.typefaces = {QStringLiteral("DejaVu Sans")};
        d.tryUpperCase = false;
        settings.warper = &warper;
        settings.matcher = &matcher;
        settings.samples = 24;
    }
    std::optional<QVector<model::WarpedGlyph>> match(QVector<stages::LetterFailure> *failures = nullptr)
    {
        return stages::matchGlyphs(d, {}, glyphs, settings, progress, &error, nullptr, failures);
    }
};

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

void TestBaselineAlignment::matchingAndTheCandidateBrowserAlign()
{
    // "ab" in two neighbouring columns, the first reaching further down: the warp stands each glyph on its
    // column's foot, 22 units apart. Matching brings the "a" up to the "b"'s baseline (the "b"
    // cannot go lower); the candidate browser's warp of the chosen candidate is that same glyph.
    MatchRig rig(QStringLiteral("ab"), {rect(2, 2, 20, 60), rect(22, 2, 20, 38)});
    const model::ProjectData &d = rig.d;
    stages::MatchSettings &settings = rig.settings;
    QString &error = rig.error;
    settings.alignBaselines = false;
    const auto free = rig.match();
    QVERIFY2(free, qPrintable(error));
    QVERIFY(std::abs(free->at(0).outline.boundingRect().bottom() - 60) < 0.5);
    QVERIFY(std::abs(free->at(1).outline.boundingRect().bottom() - 38) < 0.5);
    settings.alignBaselines = true;
    const auto aligned = rig.match();
    QVERIFY2(aligned, qPrintable(error));
    const QRectF a = aligned->at(0).outline.boundingRect(), b = aligned->at(1).outline.boundingRect();
    QVERIFY2(std::abs(a.bottom() - b.bottom()) < 1.0, qPrintable(QStringLiteral("%1 %2").arg(a.bottom()).arg(b.bottom())));
    QVERIFY(std::abs(b.bottom() - 38) < 0.5);
    QVERIFY(std::abs(a.height() - free->at(0).outline.boundingRect().height()) < 0.5); // the column has room
    rig.d.glyphs = *aligned;
    const auto chosenAgain = stages::warpCandidate(d, 0, aligned->at(0).chosen, rig.glyphs, settings, &error);
    QVERIFY2(chosenAgain, qPrintable(error));
    QVERIFY(std::abs(chosenAgain->outline.boundingRect().bottom() - a.bottom()) < 0.5);
}

void TestBaselineAlignment::punctuationIsSetAtTheSizeOfItsWord()
{
    // "ab." in three equal columns: warped, the stop would fill its column as the letters do;
    // it is drawn at the letters' size instead, standing on their baseline, and the candidate
    // browser's warp of its chosen candidate is that same glyph.
    MatchRig rig(QStringLiteral("ab."), {rect(2, 2, 20, 40), rect(22, 2, 20, 40), rect(42, 2, 20, 40)});
    QString &error = rig.error;
    const auto matched = rig.match();
    QVERIFY2(matched, qPrintable(error));
    QCOMPARE(matched->size(), 3);
    const QRectF a = matched->at(0).outline.boundingRect(), stop = matched->at(2).outline.boundingRect();
    QVERIFY2(stop.height() < 0.5 * a.height(), qPrintable(QStringLiteral("%1 against %2").arg(stop.height()).arg(a.height())));
    QVERIFY2(std::abs(stop.bottom() - a.bottom()) < 0.2 * a.height(), qPrintable(QStringLiteral("%1 against %2").arg(stop.bottom()).arg(a.bottom())));
    rig.d.glyphs = *matched;
    const auto chosenAgain = stages::warpCandidate(rig.d, 2, matched->at(2).chosen, rig.glyphs, rig.settings, &error);
    QVERIFY2(chosenAgain, qPrintable(error));
    const QRectF again = chosenAgain->outline.boundingRect();
    QVERIFY2(std::abs(again.height() - stop.height()) < 0.5 && std::abs(again.bottom() - stop.bottom()) < 0.5,
             qPrintable(QStringLiteral("%1 %2 against %3 %4").arg(again.height()).arg(again.bottom()).arg(stop.height()).arg(stop.bottom())));
}

void TestBaselineAlignment::aLetterThatCannotBeMatchedDoesNotBlockTheOthers()
{
    // "abc" where the "b"'s subregion is a sliver of one square pixel: with a failure list the
    // "a" and the "c" are matched and the "b" is listed with why and what to do; without one the
    // run fails naming it; when every letter fails, the run fails naming them all.
    MatchRig rig(QStringLiteral("abc"), {rect(2, 2, 20, 60), rect(22, 2, 1, 1), rect(30, 2, 20, 38)});
    model::ProjectData &d = rig.d;
    d.tryUpperCase = true;
    const QString &error = rig.error;
    QVector<stages::LetterFailure> failures;
    const auto partial = rig.match(&failures);
    QVERIFY2(partial, qPrintable(error));
    QCOMPARE(partial->size(), 2);
    QCOMPARE(partial->at(0).letter, 0);
    QCOMPARE(partial->at(1).letter, 2);
    QCOMPARE(failures.size(), 1);
    QCOMPARE(failures[0].letter, 1);
    QVERIFY(failures[0].reason.contains(QLatin1String("too small or thin")));
    QVERIFY(failures[0].remedy.contains(QLatin1String("enlarge its subregion")));
    QVERIFY2(failures[0].message(d).startsWith(QLatin1String("letter 1 'b'")), qPrintable(failures[0].message(d)));

    QVERIFY(!rig.match());
    QVERIFY2(error.startsWith(QLatin1String("letter 1 'b'")) && error.contains(QLatin1String("too small")), qPrintable(error));

    d.subregions[0].path = rect(2, 2, 1, 1);
    d.subregions[2].path = rect(30, 2, 1, 1);
    QVERIFY(!rig.match(&failures));
    QVERIFY2(error.startsWith(QLatin1String("no letter could be matched")) && error.contains(QLatin1String("letter 2 'c'")),
             qPrintable(error));
}

QTEST_MAIN(TestBaselineAlignment)
#include "tst_baseline_alignment.moc"
