// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 8, item 8: a stage plugin that throws or answers garbage (NaN, huge numbers, the wrong
// number of results) yields an error and never reaches the model. Each fake stage here stands
// for a broken third-party plugin; the real loaded ones are tested elsewhere.
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/io/drawing.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/judge.h>
#include <callipack/stages/progress.h>
#include <callipack/stages/stage_error.h>
#include <callipack/stages/subdivision_run.h>

#include <QTest>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace callipack;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Misbehaviour { Throw, ThrowInt, NaN, Huge, TooMany, Folded, BadCurve };

// A warper whose plans misbehave as told (Folded: a fine warp, to check the rest works).
class FakeWarpPlan : public stages::WarpPlan
{
public:
    FakeWarpPlan(const stages::WarpInput &in, Misbehaviour m) : m_in(in), m_m(m) {}
    int shiftCount() const override { return m_m == Misbehaviour::TooMany ? 1000000000 : 4; }
    stages::WarpOutput warp(int) const override
    {
        if (m_m == Misbehaviour::ThrowInt)
            throw 42;
        stages::WarpOutput out;
        const double bad = m_m == Misbehaviour::NaN ? kNaN : 1e300;
        for (QPolygonF c : m_in.glyph) {
            if (m_m == Misbehaviour::NaN || m_m == Misbehaviour::Huge)
                c[0] = QPointF(bad, bad);
            out.outline.append(c);
        }
        out.sourcePoints = m_in.region;
        out.warpedPoints = m_in.region;
        if (m_m == Misbehaviour::NaN || m_m == Misbehaviour::Huge)
            out.warpedPoints[0] = QPointF(bad, 0);
        out.warpedArea = out.regionArea = 1.0;
        return out;
    }

private:
    stages::WarpInput m_in;
    Misbehaviour m_m;
};

class FakeWarper : public stages::Warper
{
public:
    explicit FakeWarper(Misbehaviour m) : m_m(m) {}
    std::unique_ptr<stages::WarpPlan> plan(const stages::WarpInput &in, const QVariantMap &) const override
    {
        if (m_m == Misbehaviour::Throw)
            throw std::runtime_error("warper exploded");
        return std::make_unique<FakeWarpPlan>(in, m_m);
    }
    Misbehaviour m_m;
};

class FakeMatchPlan : public stages::MatchPlan
{
public:
    explicit FakeMatchPlan(Misbehaviour m) : m_m(m) {}
    model::MatchCosts cost(const QPolygonF &, double, double) const override
    {
        if (m_m == Misbehaviour::Throw)
            throw std::runtime_error("matcher exploded");
        model::MatchCosts c;
        c.total = 0.5;
        if (m_m == Misbehaviour::NaN)
            c.shape = kNaN; // a finite total with a NaN term is garbage too
        return c;
    }
    Misbehaviour m_m;
};

class FakeMatcher : public stages::Matcher
{
public:
    explicit FakeMatcher(Misbehaviour m) : m_m(m) {}
    std::unique_ptr<stages::MatchPlan> plan(const QPolygonF &, const QVariantMap &) const override
    {
        return std::make_unique<FakeMatchPlan>(m_m);
    }
    Misbehaviour m_m;
};

class FakeSubdivider : public stages::Subdivider
{
public:
    explicit FakeSubdivider(Misbehaviour m) : m_m(m) {}
    stages::PlacementResult placeLetters(const stages::PlacementInput &in, const QVariantMap &,
                                         stages::Progress &) const override
    {
        QVector<model::Seed> seeds(in.letterShapes.size());
        if (m_m == Misbehaviour::TooMany)
            seeds.append(model::Seed());
        if (m_m == Misbehaviour::NaN)
            seeds[0].position = QPointF(kNaN, 3);
        if (m_m == Misbehaviour::Huge)
            seeds[0].scale = 1e12;
        if (m_m == Misbehaviour::Throw)
            throw std::runtime_error("placement exploded");
        stages::PlacementResult result{seeds, {}, {}};
        if (m_m == Misbehaviour::BadCurve) // a usable seed list with an unusable exclusion
            result.exclusions.append(QPolygonF({QPointF(0, 0), QPointF(kNaN, 5), QPointF(5, 5)}));
        return result;
    }
    stages::SubdivisionResult subdivide(const stages::SubdivisionInput &in, const QVariantMap &,
                                        stages::Progress &) const override
    {
        if (m_m == Misbehaviour::Throw)
            throw std::runtime_error("subdivider exploded");
        stages::SubdivisionResult r;
        r.seeds = in.seeds;
        for (int i = 0; i < in.seeds.size(); ++i) {
            QPainterPath p;
            p.addRect(10.0 * i, 0, 8, 8);
            r.subregions.append(p);
        }
        if (m_m == Misbehaviour::TooMany)
            r.subregions.append(QPainterPath());
        if (m_m == Misbehaviour::NaN)
            r.subregions[0] = QPainterPath(QPointF(kNaN, 0));
        if (m_m == Misbehaviour::Huge)
            r.seeds[0].position = QPointF(1e300, 0);
        return r;
    }
    Misbehaviour m_m;
};

// A legibility judge that fails as told: when opening, or on every glyph (issue 13, bad input:
// "a judge plugin that crashes or is missing its data").
enum class BadJudge { OpenThrows, OpenThrowsInt, OpenGivesNothing, JudgeThrows, JudgeGarbage };

class FakeJudgeSession : public stages::JudgeSession
{
public:
    explicit FakeJudgeSession(BadJudge b) : m_b(b) {}
    stages::Verdict judge(const QImage &, char32_t) override
    {
        if (m_b == BadJudge::JudgeThrows)
            throw std::runtime_error("judge exploded");
        stages::Verdict v;
        v.reading = stages::Verdict::Reading::Right;
        v.read = QString(100000, QLatin1Char('x'));
        v.confidence = kNaN;
        return v;
    }
    BadJudge m_b;
};

class FakeJudge : public stages::Judge
{
public:
    explicit FakeJudge(BadJudge b) : m_b(b) {}
    std::unique_ptr<stages::JudgeSession> open(const QVariantMap &) const override
    {
        if (m_b == BadJudge::OpenThrows)
            throw stages::StageError(QStringLiteral("no language data here"));
        if (m_b == BadJudge::OpenThrowsInt)
            throw 7;
        if (m_b == BadJudge::OpenGivesNothing)
            return nullptr;
        return std::make_unique<FakeJudgeSession>(m_b);
    }
    BadJudge m_b;
};

// Two letters, each with a square subregion: enough for the matcher to run.
model::ProjectData project()
{
    model::ProjectData d;
    d.container = QImage(64, 32, QImage::Format_Grayscale8);
    d.container.fill(0);
    d.letters = model::lettersForText(QStringLiteral("ab"));
    for (int i = 0; i < 2; ++i) {
        QPainterPath p;
        p.addRect(2 + 32 * i, 2, 28, 28);
        d.subregions.append({i, p});
    }
    d.typefaces = {QStringLiteral("DejaVu Sans")};
    d.tryUpperCase = false;
    return d;
}

} // namespace

class TestHostileStages : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void garbageFromTheWarperOrMatcherIsAnError_data();
    void garbageFromTheWarperOrMatcherIsAnError();
    void garbageFromTheSubdividerIsAnError_data();
    void garbageFromTheSubdividerIsAnError();
    void aWellBehavedFakeStillWorks();
    void aBrokenJudgeNeverStopsMatching_data();
    void aBrokenJudgeNeverStopsMatching();
};

void TestHostileStages::garbageFromTheWarperOrMatcherIsAnError_data()
{
    QTest::addColumn<int>("warper");
    QTest::addColumn<int>("matcher");
    QTest::addColumn<QString>("message");
    const int fine = int(Misbehaviour::Folded);
    QTest::newRow("warper throws") << int(Misbehaviour::Throw) << fine << QStringLiteral("warper exploded");
    QTest::newRow("warper throws an int") << int(Misbehaviour::ThrowInt) << fine << QStringLiteral("unknown error");
    QTest::newRow("warper answers NaN") << int(Misbehaviour::NaN) << fine << QStringLiteral("finite");
    QTest::newRow("warper answers 1e300") << int(Misbehaviour::Huge) << fine << QStringLiteral("finite");
    QTest::newRow("warper offers 1e9 shifts") << int(Misbehaviour::TooMany) << fine << QStringLiteral("at most 100000");
    QTest::newRow("matcher throws") << fine << int(Misbehaviour::Throw) << QStringLiteral("matcher exploded");
    QTest::newRow("matcher answers NaN") << fine << int(Misbehaviour::NaN) << QStringLiteral("finite cost");
}

void TestHostileStages::garbageFromTheWarperOrMatcherIsAnError()
{
    QFETCH(int, warper);
    QFETCH(int, matcher);
    QFETCH(QString, message);
    const geometry::GlyphProvider glyphs;
    const FakeWarper w{Misbehaviour(warper)};
    const FakeMatcher m{Misbehaviour(matcher)};
    stages::MatchSettings settings;
    settings.warper = &w;
    settings.matcher = &m;
    settings.samples = 24;
    const model::ProjectData data = project();
    stages::SimpleProgress progress;
    QString error;
    const auto matched = stages::matchGlyphs(data, {}, glyphs, settings, progress, &error);
    QVERIFY(!matched);
    QVERIFY2(error.contains(message), qPrintable(error));
}

void TestHostileStages::garbageFromTheSubdividerIsAnError_data()
{
    QTest::addColumn<int>("misbehaviour");
    QTest::addColumn<bool>("placement");
    for (const auto &[m, name] : {std::pair{Misbehaviour::Throw, "throws"}, std::pair{Misbehaviour::NaN, "NaN"},
                                  std::pair{Misbehaviour::Huge, "huge"}, std::pair{Misbehaviour::TooMany, "too many"}}) {
        QTest::addRow("placement: %s", name) << int(m) << true;
        QTest::addRow("subdivision: %s", name) << int(m) << false;
    }
    QTest::addRow("placement: a NaN exclusion curve") << int(Misbehaviour::BadCurve) << true;
}

void TestHostileStages::garbageFromTheSubdividerIsAnError()
{
    QFETCH(int, misbehaviour);
    QFETCH(bool, placement);
    const FakeSubdivider s{Misbehaviour(misbehaviour)};
    const model::ProjectData before = project();
    model::ProjectData data = before; // what a stage run works on: a copy of the model
    QVector<QPainterPath> shapes(2);
    for (QPainterPath &p : shapes)
        p.addRect(0, -0.7, 0.5, 0.7);
    stages::SimpleProgress progress;
    bool refused = false;
    try {
        if (placement)
            stages::placeLettersInto(data, shapes, s, {}, progress);
        else
            stages::subdivideInto(data, shapes, s, {}, 10, progress);
    } catch (const stages::StageError &) {
        refused = true; // garbage, found by the host
    } catch (const std::exception &e) {
        refused = QString::fromLocal8Bit(e.what()).contains(QStringLiteral("exploded")); // the plugin's own
    }
    QVERIFY(refused);
    // Nothing of a refused answer is left in the copy either.
    for (const model::Letter &l : data.letters)
        QVERIFY(std::isfinite(l.seed.position.x()) && l.seed.scale < 1000);
    for (const model::Subregion &r : data.subregions)
        QVERIFY(geometry::isFinitePath(r.path));
    QCOMPARE(data.constraints, before.constraints);
}

void TestHostileStages::aWellBehavedFakeStillWorks()
{
    // The fakes are not broken in themselves: well-behaved, they give an answer.
    const FakeSubdivider s{Misbehaviour::Folded};
    model::ProjectData data = project();
    QVector<QPainterPath> shapes(2);
    stages::SimpleProgress progress;
    stages::subdivideInto(data, shapes, s, {}, 1, progress);
    QCOMPARE(data.subregions.size(), 2);
    const geometry::GlyphProvider glyphs;
    const FakeWarper w{Misbehaviour::Folded};
    const FakeMatcher m{Misbehaviour::Folded};
    stages::MatchSettings settings;
    settings.warper = &w;
    settings.matcher = &m;
    settings.samples = 24;
    QString error;
    const auto matched = stages::matchGlyphs(project(), {}, glyphs, settings, progress, &error);
    QVERIFY2(matched, qPrintable(error));
    QCOMPARE(matched->size(), 2);
}

void TestHostileStages::aBrokenJudgeNeverStopsMatching_data()
{
    QTest::addColumn<int>("judge");
    QTest::addColumn<QString>("note"); // what the matcher says, empty when it says nothing
    QTest::newRow("open throws (no data)") << int(BadJudge::OpenThrows) << QStringLiteral("no language data here");
    QTest::newRow("open throws an int") << int(BadJudge::OpenThrowsInt) << QStringLiteral("judge failed to open");
    QTest::newRow("open gives no session") << int(BadJudge::OpenGivesNothing) << QStringLiteral("opened no session");
    QTest::newRow("every glyph throws") << int(BadJudge::JudgeThrows) << QString();
    QTest::newRow("garbage verdicts") << int(BadJudge::JudgeGarbage) << QString();
}

void TestHostileStages::aBrokenJudgeNeverStopsMatching()
{
    // Re-ranking by a judge that fails: the letters are matched as without it, and the matcher
    // says why the judge is not used.
    QFETCH(int, judge);
    QFETCH(QString, note);
    const geometry::GlyphProvider glyphs;
    const FakeWarper w{Misbehaviour::Folded};
    const FakeMatcher m{Misbehaviour::Folded};
    const FakeJudge j{BadJudge(judge)};
    stages::MatchSettings settings;
    settings.warper = &w;
    settings.matcher = &m;
    settings.samples = 24;
    stages::SimpleProgress progress;
    QString error;
    const auto plain = stages::matchGlyphs(project(), {}, glyphs, settings, progress, &error);
    QVERIFY2(plain, qPrintable(error));
    settings.judge = &j;
    settings.judgeRerank = 3;
    QStringList notes;
    const auto matched = stages::matchGlyphs(project(), {}, glyphs, settings, progress, &error, &notes);
    QVERIFY2(matched, qPrintable(error));
    QCOMPARE(matched->size(), 2);
    for (int i = 0; i < 2; ++i) {
        QVERIFY(geometry::isFinitePath((*matched)[i].outline));
        QCOMPARE((*matched)[i].chosen.shift, (*plain)[i].chosen.shift);
    }
    if (note.isEmpty()) {
        QVERIFY2(notes.filter(QStringLiteral("judge")).isEmpty(), qPrintable(notes.join(QLatin1Char('\n'))));
    } else {
        QCOMPARE(notes.filter(QStringLiteral("the legibility judge is not used")).size(), 1);
        QVERIFY2(notes.join(QLatin1Char('\n')).contains(note), qPrintable(notes.join(QLatin1Char('\n'))));
    }
}

QTEST_GUILESS_MAIN(TestHostileStages)
#include "tst_hostile_stages.moc"
