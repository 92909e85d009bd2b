// SPDX-License-Identifier: GPL-3.0-or-later
// The designer's choices across a new subdivision (stages/locked_glyphs.h, issue 18): the moment
// map that carries a hand edit, a kept candidate in matchGlyphs (MatchSettings::keptCandidates),
// and restoreLockedGlyphs() keeping, re-fitting or dropping glyphs — with the real warper and
// matcher through the registry and a real typeface through FreeType.
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/model/project.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/locked_glyphs.h>

#include <QTest>

using namespace callipack;
using namespace callipack::stages;

namespace {

QPainterPath rect(double x, double y, double w, double h)
{
    QPainterPath p;
    p.addRect(x, y, w, h);
    return p;
}

QPolygonF polygon(const QRectF &r)
{
    return QPolygonF(r).mid(0, 4);
}

double outsideShare(const QPainterPath &glyph, const QPainterPath &region)
{
    return geometry::filledArea(glyph.subtracted(region)) / geometry::filledArea(glyph);
}

} // namespace

class TestLockedGlyphs : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void momentMapCarriesARegionOntoAnother();
    void refitOutlineKeepsTheNodesAndStaysInside();
    void keptCandidateIsTheOnlyOneTried();
    void lockedGlyphsAreKeptOrRefitted();
    void aCandidateThatCannotBeDrawnIsKept();

private:
    model::ProjectData twoLetters() const;
    MatchSettings settings() const;
    plugins::PluginRegistry m_registry;
    geometry::GlyphProvider m_glyphs;
};

void TestLockedGlyphs::initTestCase()
{
    m_registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
    QVERIFY(m_registry.warper(QStringLiteral("warp-meanvalue")));
    QVERIFY(m_registry.matcher(QStringLiteral("match-shapecontext")));
}

model::ProjectData TestLockedGlyphs::twoLetters() const
{
    model::ProjectData d;
    d.letters = model::lettersForText(QStringLiteral("ab"));
    d.typefaces = {QStringLiteral("DejaVu Serif:bold"), QStringLiteral("Bitstream Vera Sans:bold")};
    d.tryLowerCase = d.tryUpperCase = true;
    d.subregions = {model::Subregion{0, rect(0, 0, 60, 80)}, model::Subregion{1, rect(70, 0, 60, 80)}};
    return d;
}

MatchSettings TestLockedGlyphs::settings() const
{
    MatchSettings s;
    s.warper = m_registry.warper(QStringLiteral("warp-meanvalue"));
    s.matcher = m_registry.matcher(QStringLiteral("match-shapecontext"));
    QString error;
    s.warperParameters = *m_registry.info(QStringLiteral("warp-meanvalue"))->parameters.resolve({}, &error);
    s.matcherParameters = *m_registry.info(QStringLiteral("match-shapecontext"))->parameters.resolve({}, &error);
    s.threads = 2;
    return s;
}

void TestLockedGlyphs::momentMapCarriesARegionOntoAnother()
{
    // Axis-aligned rectangles: a scale by 2 and 3 and a move, corner onto corner.
    const QTransform t = momentMap(polygon(QRectF(0, 0, 20, 10)), polygon(QRectF(100, 50, 40, 30)));
    QVERIFY(qAbs(t.map(QPointF(0, 0)).x() - 100) < 1e-6 && qAbs(t.map(QPointF(0, 0)).y() - 50) < 1e-6);
    QVERIFY(qAbs(t.map(QPointF(20, 10)).x() - 140) < 1e-6 && qAbs(t.map(QPointF(20, 10)).y() - 80) < 1e-6);
    // The same region: the identity. A degenerate one: no change either.
    QVERIFY(momentMap(polygon(QRectF(3, 4, 10, 20)), polygon(QRectF(3, 4, 10, 20))).isIdentity()
            || qAbs(momentMap(polygon(QRectF(3, 4, 10, 20)), polygon(QRectF(3, 4, 10, 20))).map(QPointF(7, 9)).x() - 7) < 1e-9);
    QVERIFY(momentMap(QPolygonF{QPointF(0, 0), QPointF(1, 1), QPointF(2, 2)}, polygon(QRectF(0, 0, 5, 5))).isIdentity());
}

void TestLockedGlyphs::refitOutlineKeepsTheNodesAndStaysInside()
{
    // A designer's glyph filling most of a square, carried into a narrower, lower region.
    QPainterPath glyph;
    glyph.addEllipse(QRectF(5, 5, 50, 50));
    glyph.addEllipse(QRectF(20, 20, 20, 20));
    glyph.setFillRule(Qt::OddEvenFill);
    const QPainterPath from = rect(0, 0, 60, 60);
    // An L-shaped new region: the moment map alone would leave ink outside; shrinking fixes it.
    QPainterPath to = rect(100, 100, 40, 70).united(rect(100, 140, 80, 30));
    const QPainterPath fitted = refitOutline(glyph, from, to);
    QCOMPARE(fitted.elementCount(), glyph.elementCount());
    QVERIFY2(outsideShare(fitted, to) <= 0.011, qPrintable(QString::number(outsideShare(fitted, to))));
    QVERIFY(to.boundingRect().intersects(fitted.boundingRect()));
    // Between the same regions it stays where it is.
    const QPainterPath same = refitOutline(glyph, from, from);
    QCOMPARE(same.boundingRect().center(), glyph.boundingRect().center());
}

void TestLockedGlyphs::keptCandidateIsTheOnlyOneTried()
{
    const model::ProjectData d = twoLetters();
    MatchSettings s = settings();
    SimpleProgress progress;
    QString error;
    const auto free = matchGlyphs(d, {0}, m_glyphs, s, progress, &error);
    QVERIFY2(free && free->size() == 1, qPrintable(error));
    QVERIFY(free->first().candidates.size() >= 4);
    QVERIFY(!free->first().locked);
    // Keep a candidate that is not the cheapest: only it is tried, and the glyph is locked.
    model::GlyphCandidate kept = free->first().candidates.last();
    s.keptCandidates.insert(0, kept);
    const auto locked = matchGlyphs(d, {0}, m_glyphs, s, progress, &error);
    QVERIFY2(locked && locked->size() == 1, qPrintable(error));
    QCOMPARE(locked->first().candidates.size(), 1);
    QVERIFY(locked->first().chosen.sameGlyphAs(kept));
    QVERIFY(locked->first().locked);
    // Its typeface need not be among the candidates any more.
    model::ProjectData other = d;
    other.typefaces = {QStringLiteral("URW Bookman:bold")};
    const auto elsewhere = matchGlyphs(other, {0}, m_glyphs, s, progress, &error);
    QVERIFY2(elsewhere && elsewhere->first().chosen.sameGlyphAs(kept), qPrintable(error));
}

void TestLockedGlyphs::lockedGlyphsAreKeptOrRefitted()
{
    model::ProjectData d = twoLetters();
    const MatchSettings s = settings();
    SimpleProgress progress;
    QString error;
    const auto matched = matchGlyphs(d, {}, m_glyphs, s, progress, &error);
    QVERIFY2(matched && matched->size() == 2, qPrintable(error));
    d.glyphs = *matched;
    // The "a" picked in another typeface and case (locked); the "b" left to the matcher.
    model::WarpedGlyph pick;
    for (const model::GlyphCandidate &c : d.glyphs[0].candidates)
        if (!c.sameGlyphAs(d.glyphs[0].chosen) && c.glyph == U'A')
            pick.chosen = c;
    QVERIFY(pick.chosen.glyph == U'A');
    const auto picked = warpCandidate(d, 0, pick.chosen, m_glyphs, s, &error);
    QVERIFY2(picked, qPrintable(error));
    d.glyphs[0] = *picked;
    d.glyphs[0].locked = true;
    const model::WarpedGlyph before = d.glyphs[0];
    QCOMPARE(lockedGlyphCount(d.glyphs), 1);

    // New subregions: the "a" moves down and narrows.
    const QVector<model::Subregion> old = d.subregions;
    model::ProjectData next = d;
    next.subregions = {model::Subregion{0, rect(0, 40, 45, 70)}, model::Subregion{1, rect(70, 0, 60, 80)}};
    model::ProjectData kept = next;
    LockedGlyphsOutcome o = restoreLockedGlyphs(kept, old, d.glyphs, LockedGlyphPolicy::Keep, &m_glyphs, &s, progress);
    QCOMPARE(o.kept, 1);
    QCOMPARE(o.dropped, 1);
    QCOMPARE(kept.glyphs.size(), 1);
    QCOMPARE(kept.glyphs[0].outline, before.outline);

    model::ProjectData refit = next;
    o = restoreLockedGlyphs(refit, old, d.glyphs, LockedGlyphPolicy::Refit, &m_glyphs, &s, progress);
    QCOMPARE(o.refitted, 1);
    QCOMPARE(o.dropped, 1);
    QVERIFY(o.failed.isEmpty());
    QCOMPARE(refit.glyphs.size(), 1);
    QVERIFY(refit.glyphs[0].locked);
    QVERIFY(refit.glyphs[0].chosen.sameGlyphAs(before.chosen)); // the same typeface and case
    QVERIFY(refit.glyphs[0].outline != before.outline);
    QVERIFY(outsideShare(refit.glyphs[0].outline, next.subregions[0].path) < 0.02);
    QVERIFY(outsideShare(before.outline, next.subregions[0].path) > 0.2); // kept as it was, it would stick out

    // A hand edit is carried by the moment map: its nodes, inside the new subregion.
    model::ProjectData edited = d;
    edited.glyphs[1].handEdited = true;
    edited.glyphs[1].outline = QTransform::fromTranslate(1, 2).map(edited.glyphs[1].outline);
    model::ProjectData moved = edited;
    moved.subregions = {model::Subregion{0, rect(0, 0, 60, 80)}, model::Subregion{1, rect(80, 20, 40, 60)}};
    o = restoreLockedGlyphs(moved, edited.subregions, edited.glyphs, LockedGlyphPolicy::Refit, &m_glyphs, &s, progress);
    QCOMPARE(o.refitted, 1); // the "b"; the "a" (locked, its subregion unchanged) is kept
    QCOMPARE(o.kept, 1);
    QCOMPARE(moved.glyphs.size(), 2);
    QVERIFY(moved.glyphs[1].handEdited);
    QCOMPARE(moved.glyphs[1].outline.elementCount(), edited.glyphs[1].outline.elementCount());
    QVERIFY(outsideShare(moved.glyphs[1].outline, moved.subregions[1].path) <= 0.011);
    QVERIFY(outsideShare(edited.glyphs[1].outline, moved.subregions[1].path) > 0.1);
    QCOMPARE(moved.glyphs[0].outline, edited.glyphs[0].outline);
}

void TestLockedGlyphs::aCandidateThatCannotBeDrawnIsKept()
{
    // A pick drawn by a warper that is not loaded now: kept as it was, and said.
    model::ProjectData d = twoLetters();
    const MatchSettings s = settings();
    SimpleProgress progress;
    QString error;
    const auto matched = matchGlyphs(d, {}, m_glyphs, s, progress, &error);
    QVERIFY2(matched, qPrintable(error));
    d.glyphs = *matched;
    d.glyphs[0].locked = true;
    d.glyphs[0].chosen.warper = QStringLiteral("warp-not-here");
    model::ProjectData next = d;
    next.subregions[0].path = rect(0, 10, 50, 70);
    const LockedGlyphsOutcome o = restoreLockedGlyphs(next, d.subregions, d.glyphs, LockedGlyphPolicy::Refit, &m_glyphs, &s, progress);
    QCOMPARE(o.failed.size(), 1);
    QCOMPARE(o.failed.first().letter, 0);
    QVERIFY2(o.failed.first().reason.contains(QStringLiteral("warp-not-here")), qPrintable(o.failed.first().reason));
    QCOMPARE(next.glyphs.size(), 1);
    QCOMPARE(next.glyphs[0].outline, d.glyphs[0].outline);
}

QTEST_GUILESS_MAIN(TestLockedGlyphs)
#include "tst_locked_glyphs.moc"
