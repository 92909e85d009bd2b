// SPDX-License-Identifier: GPL-3.0-or-later
// judge-tesseract as the application uses it: the built module through the registry, reading
// real glyphs (FreeType outlines drawn by stages::judgeImage) with Tesseract (issue 13, item 4).
#include <callipack/geometry/glyph_provider.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/judge.h>
#include <callipack/stages/legibility.h>

#include <QPainter>
#include <QtTest>

using callipack::plugins::PluginInfo;
using callipack::plugins::PluginRegistry;
using callipack::stages::JudgeSession;
using callipack::stages::Verdict;

class TestJudgeTesseract : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void isLoadedFromTheBuildTree();
    void readsCleanLetters_data();
    void readsCleanLetters();
    void caseIsIgnored();
    void aSansLAndICanOnlyBeToldApartByTheWord();
    void wrongLettersAreWrong_data();
    void wrongLettersAreWrong();
    void scriptsWithoutDataAreUnknown();
    void badInput();
    void badLanguage_data();
    void badLanguage();
    void isDeterministic();

private:
    QImage glyphImage(const QString &family, char32_t c, double size = 120.0) const;
    std::unique_ptr<JudgeSession> open(const QVariantMap &parameters = {}) const;

    PluginRegistry m_registry;
    callipack::stages::Judge *m_judge = nullptr;
    callipack::geometry::GlyphProvider m_glyphs;
};

void TestJudgeTesseract::initTestCase()
{
    m_registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
    const PluginInfo *info = m_registry.info(QStringLiteral("judge-tesseract"));
    QVERIFY2(info, CALLIPACK_BUILT_PLUGIN_DIR);
    QVERIFY2(info->status == PluginInfo::Status::Loaded, qPrintable(info->error));
    m_judge = m_registry.judge(QStringLiteral("judge-tesseract"));
    QVERIFY(m_judge);
}

std::unique_ptr<JudgeSession> TestJudgeTesseract::open(const QVariantMap &parameters) const
{
    QString error;
    const auto resolved = m_registry.info(QStringLiteral("judge-tesseract"))->parameters.resolve(parameters, &error);
    if (!resolved)
        qFatal("parameters refused: %s", qPrintable(error));
    return m_judge->open(*resolved);
}

QImage TestJudgeTesseract::glyphImage(const QString &family, char32_t c, double size) const
{
    QString error;
    const auto glyph = m_glyphs.outline(family, c, &error);
    if (!glyph)
        qFatal("%s", qPrintable(error));
    return callipack::stages::judgeImage(glyph->path * QTransform::fromScale(size, size));
}

void TestJudgeTesseract::isLoadedFromTheBuildTree()
{
    const PluginInfo *info = m_registry.info(QStringLiteral("judge-tesseract"));
    QCOMPARE(info->stage, std::optional(callipack::plugins::Stage::Judge));
    QCOMPARE(info->iid, QStringLiteral(CALLIPACK_JUDGE_IID));
    QCOMPARE(info->licence, QStringLiteral("GPL-3.0-or-later"));
    QVERIFY(info->parameters.find(QStringLiteral("language")));
    QVERIFY(info->parameters.find(QStringLiteral("rerank")));
}

void TestJudgeTesseract::readsCleanLetters_data()
{
    QTest::addColumn<QString>("family");
    QTest::addColumn<uint>("letter");
    const QString sans = QStringLiteral("DejaVu Sans:bold");
    for (const char32_t c : {U'a', U'k', U'E', U'w', U'G', U'T'})
        QTest::addRow("%s", QString::fromUcs4(&c, 1).toUtf8().constData()) << sans << uint(c);
    QTest::addRow("Bookman h") << QStringLiteral("URW Bookman:bold") << uint(U'h');
    // Tesseract reads nothing from these as a single character; as a word of one letter it does.
    QTest::addRow("Bookman e") << QStringLiteral("URW Bookman:bold") << uint(U'e');
    QTest::addRow("Vera e") << QStringLiteral("Bitstream Vera Sans:bold") << uint(U'e');
}

void TestJudgeTesseract::readsCleanLetters()
{
    QFETCH(QString, family);
    QFETCH(uint, letter);
    const auto session = open();
    const Verdict v = session->judge(glyphImage(family, char32_t(letter)), char32_t(letter));
    QVERIFY2(v.reading == Verdict::Reading::Right, qPrintable(QStringLiteral("read \"%1\"").arg(v.read)));
    QCOMPARE(v.read.toCaseFolded(), QString::fromUcs4(reinterpret_cast<const char32_t *>(&letter), 1).toCaseFolded());
    QVERIFY2(v.confidence > 0.5, qPrintable(QString::number(v.confidence)));
}

void TestJudgeTesseract::caseIsIgnored()
{
    // A capital glyph drawn for a lower-case letter of the word reads right: the case is the
    // matcher's choice, not a misreading.
    const auto session = open();
    QCOMPARE(session->judge(glyphImage(QStringLiteral("DejaVu Sans:bold"), U'K'), U'k').reading,
             Verdict::Reading::Right);
}

void TestJudgeTesseract::aSansLAndICanOnlyBeToldApartByTheWord()
{
    // In a sans face "l" and "I" are one bar: read either way it is right (a reader tells them
    // apart by the word; the judge sees the glyph alone, so it takes either for either). Any
    // other letter read for it is still wrong.
    const auto session = open();
    for (const char32_t c : {U'l', U'I'}) {
        const Verdict v = session->judge(glyphImage(QStringLiteral("Bitstream Vera Sans:bold"), c), c == U'l' ? U'l' : U'i');
        QVERIFY2(v.reading == Verdict::Reading::Right, qPrintable(QStringLiteral("read \"%1\"").arg(v.read)));
    }
    QCOMPARE(session->judge(glyphImage(QStringLiteral("DejaVu Sans:bold"), U'I'), U'x').reading, Verdict::Reading::Wrong);
}

void TestJudgeTesseract::wrongLettersAreWrong_data()
{
    QTest::addColumn<QImage>("image");
    QTest::addColumn<uint>("expected");
    QTest::newRow("an a asked as x") << glyphImage(QStringLiteral("DejaVu Sans:bold"), U'a') << uint(U'x');
    QTest::newRow("a W asked as m") << glyphImage(QStringLiteral("DejaVu Sans:bold"), U'W') << uint(U'm');
    QImage blob(140, 140, QImage::Format_Grayscale8);
    blob.fill(255);
    {
        QPainter p(&blob);
        p.setRenderHint(QPainter::Antialiasing);
        p.setBrush(Qt::black);
        p.setPen(Qt::NoPen);
        p.drawEllipse(QRectF(20, 20, 100, 100)); // an "o" torn shut: no counter
    }
    QTest::newRow("a filled disc asked as o") << blob << uint(U'o');
    QImage white(60, 60, QImage::Format_Grayscale8);
    white.fill(255);
    QTest::newRow("no ink") << white << uint(U'a');
}

void TestJudgeTesseract::wrongLettersAreWrong()
{
    QFETCH(QImage, image);
    QFETCH(uint, expected);
    const auto session = open();
    const Verdict v = session->judge(image, char32_t(expected));
    QCOMPARE(v.reading, Verdict::Reading::Wrong);
}

void TestJudgeTesseract::scriptsWithoutDataAreUnknown()
{
    // English data has no Han or Devanagari classes: no opinion, whatever the image.
    const auto session = open();
    const QImage a = glyphImage(QStringLiteral("DejaVu Sans:bold"), U'a');
    for (const char32_t c : {U'\u4E2D', U'\u0915'}) {
        const Verdict v = session->judge(a, c);
        QCOMPARE(v.reading, Verdict::Reading::Unknown);
        QVERIFY(v.read.isEmpty());
    }
    // A mark alone — a period, a hyphen, a comma — cannot be told from a blot once cropped to
    // its ink: no opinion either, even drawn cleanly (a hyphen's crop was read as "p").
    for (const char32_t c : {U'.', U'-', U',', U'!'}) {
        const Verdict v = session->judge(glyphImage(QStringLiteral("DejaVu Sans:bold"), c), c);
        QCOMPARE(v.reading, Verdict::Reading::Unknown);
    }
    // Digits and letters are still read.
    QCOMPARE(session->judge(glyphImage(QStringLiteral("DejaVu Sans:bold"), U'7'), U'7').reading, Verdict::Reading::Right);
}

void TestJudgeTesseract::badInput()
{
    const auto session = open();
    QVERIFY_THROWS_EXCEPTION(callipack::stages::StageError, session->judge(QImage(), U'a'));
    QImage huge(5000, 10, QImage::Format_Grayscale8);
    huge.fill(255);
    QVERIFY_THROWS_EXCEPTION(callipack::stages::StageError, session->judge(huge, U'a'));
    // Through the host's helper an error is an Unknown verdict with a message: it never stops
    // the work.
    QString error;
    QPainterPath nothing;
    const Verdict v = callipack::stages::judgeGlyph(*session, nothing, U'a', &error);
    QCOMPARE(v.reading, Verdict::Reading::Unknown);
    QVERIFY(!error.isEmpty());
}

void TestJudgeTesseract::badLanguage_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("message");
    QTest::newRow("missing data") << QStringLiteral("xyz") << QStringLiteral("cannot load the Tesseract language data 'xyz'");
    QTest::newRow("a path") << QStringLiteral("../../etc/passwd") << QStringLiteral("must name Tesseract language data");
    QTest::newRow("empty") << QString() << QStringLiteral("must name Tesseract language data");
}

void TestJudgeTesseract::badLanguage()
{
    QFETCH(QString, language);
    QFETCH(QString, message);
    try {
        open({{QStringLiteral("language"), language}});
        QFAIL("no StageError");
    } catch (const callipack::stages::StageError &e) {
        QVERIFY2(e.message().contains(message), qPrintable(e.message()));
    }
    // Through the host's sessions: no session, and the reason.
    callipack::stages::JudgeSessions sessions(m_judge, {{QStringLiteral("language"), language}}, 2);
    QVERIFY(!sessions.session(0));
    QVERIFY(!sessions.session(1));
    QVERIFY2(sessions.error().contains(message), qPrintable(sessions.error()));
}

void TestJudgeTesseract::isDeterministic()
{
    const QImage e = glyphImage(QStringLiteral("DejaVu Serif:bold"), U'e', 60);
    const auto one = open();
    const auto two = open();
    const Verdict a = one->judge(e, U'e');
    QCOMPARE(one->judge(e, U'e'), a);
    QCOMPARE(two->judge(e, U'e'), a);
}

QTEST_MAIN(TestJudgeTesseract)
#include "tst_judge_tesseract.moc"
