// SPDX-License-Identifier: GPL-3.0-or-later
// GlyphProvider against the paper's four typefaces, installed from Debian packages
// (fonts-urw-base35, ttf-bitstream-vera, fonts-dejavu-core); no font is bundled.
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/model/project.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/geometry/topology.h>

#include <QFileInfo>
#include <QTest>

#include <cmath>
#include <thread>
#include <vector>

using namespace callipack::geometry;

Q_DECLARE_METATYPE(char32_t)

namespace {

const QString kBookman = QStringLiteral("URW Bookman");
const QString kVera = QStringLiteral("Bitstream Vera Sans");
const QString kNimbusMono = QStringLiteral("Nimbus Mono PS");
const QString kDejaVuSerif = QStringLiteral("DejaVu Serif");
const QString kMissingFamily = QStringLiteral("No Such Family 12345");

QStringList paperFamilies()
{
    return {kBookman, kVera, kNimbusMono, kDejaVuSerif};
}

/// U+10FFFD: the last private-use code point of plane 16; no font here maps it.
constexpr char32_t kPrivateUse = 0x10FFFD;
/// U+4E00 '一': `fc-list ':charset=4e00'` lists none of the four families.
constexpr char32_t kCjkOne = 0x4E00;

QString rowName(const QString &family, char32_t c)
{
    const QString hex = QString::number(quint32(c), 16).toUpper().rightJustified(4, QLatin1Char('0'));
    return QStringLiteral("%1 U+%2").arg(family, hex);
}

/// The subpaths of a path as lists of its elements.
QVector<QVector<QPainterPath::Element>> subpaths(const QPainterPath &path)
{
    QVector<QVector<QPainterPath::Element>> result;
    for (int i = 0; i < path.elementCount(); ++i) {
        const QPainterPath::Element e = path.elementAt(i);
        if (e.isMoveTo() || result.isEmpty())
            result.append(QVector<QPainterPath::Element>());
        result.last().append(e);
    }
    return result;
}

} // namespace

class TestGlyphProvider : public QObject
{
    Q_OBJECT

private slots:
    void fontFile_data();
    void fontFile();
    void holeCount_data();
    void holeCount();
    void metrics_data();
    void metrics();
    void contoursAreClosedCubicSubpaths_data();
    void contoursAreClosedCubicSubpaths();
    void trueTypeConicsBecomeExactCubics_data();
    void trueTypeConicsBecomeExactCubics();
    void missingFamily_data();
    void missingFamily();
    void missingCodePoint_data();
    void missingCodePoint();
    void presentCodePoint_data();
    void presentCodePoint();
    void firstFamilyWith_data();
    void firstFamilyWith();
    void firstFamilyWithNoneErrorNamesEverything();
    void familyForFallsBackToAnInstalledFamily();
    void cachingReturnsIdenticalOutlines();
    void concurrentCallsAgree();
    void joiningNeighbours();
    void arabicContextualForms();
    void verticalFormsInColumns();
    void clusterIsOneOutlineWithItsMarks();
    void clusterWithoutMarkGlyph();
};

void TestGlyphProvider::fontFile_data()
{
    QTest::addColumn<QString>("family");
    QTest::addColumn<QString>("expectedFileName");
    // URW Bookman comes in Light and Demi only: Light is the weight closest to regular, and
    // the OpenType file wins over the Type 1 copies of the same face.
    QTest::newRow("URW Bookman picks Light .otf") << kBookman << QStringLiteral("URWBookman-Light.otf");
    QTest::newRow("Bitstream Vera Sans picks Roman") << kVera << QStringLiteral("Vera.ttf");
    QTest::newRow("Nimbus Mono PS picks Regular .otf")
        << kNimbusMono << QStringLiteral("NimbusMonoPS-Regular.otf");
    QTest::newRow("DejaVu Serif picks Book, not Condensed")
        << kDejaVuSerif << QStringLiteral("DejaVuSerif.ttf");
    QTest::newRow("family names ignore case")
        << QStringLiteral("dejavu serif") << QStringLiteral("DejaVuSerif.ttf");
    // fontconfig's style suffix: the defaults are the bold faces of the four typefaces.
    QTest::newRow("URW Bookman:bold picks Demi .otf")
        << QStringLiteral("URW Bookman:bold") << QStringLiteral("URWBookman-Demi.otf");
    QTest::newRow("Bitstream Vera Sans:bold") << QStringLiteral("Bitstream Vera Sans:bold") << QStringLiteral("VeraBd.ttf");
    QTest::newRow("Nimbus Mono PS:bold")
        << QStringLiteral("Nimbus Mono PS:bold") << QStringLiteral("NimbusMonoPS-Bold.otf");
    QTest::newRow("DejaVu Serif:bold") << QStringLiteral("DejaVu Serif:bold") << QStringLiteral("DejaVuSerif-Bold.ttf");
    QTest::newRow("DejaVu Serif:bold:italic")
        << QStringLiteral("DejaVu Serif:bold:italic") << QStringLiteral("DejaVuSerif-BoldItalic.ttf");
}

void TestGlyphProvider::fontFile()
{
    QFETCH(QString, family);
    QFETCH(QString, expectedFileName);
    GlyphProvider provider;
    QString error;
    const std::optional<QString> file = provider.fontFile(family, &error);
    QVERIFY2(file, qPrintable(error));
    QVERIFY2(QFileInfo(*file).isFile(), qPrintable(*file));
    QCOMPARE(QFileInfo(*file).fileName(), expectedFileName);
}

void TestGlyphProvider::holeCount_data()
{
    QTest::addColumn<QString>("family");
    QTest::addColumn<char32_t>("character");
    QTest::addColumn<int>("holes");
    // Counts checked for each of the four fonts; 'g' and 'Q' differ between them (URW
    // Bookman's 'g' is double-storey, its 'Q' tail makes a separate inner contour).
    const QVector<QPair<char32_t, int>> expected{
        {U'A', 1}, {U'a', 1}, {U'B', 2}, {U'b', 1}, {U'D', 1}, {U'd', 1}, {U'E', 0}, {U'e', 1},
        {U'H', 0}, {U'i', 0}, {U'L', 0}, {U'l', 0}, {U'O', 1}, {U'o', 1}, {U'P', 1}, {U'p', 1}};
    for (const QString &family : paperFamilies()) {
        for (const auto &[c, holes] : expected) {
            QTest::newRow(qPrintable(QStringLiteral("%1 '%2'").arg(family, QChar(char16_t(c)))))
                << family << c << holes;
        }
    }
}

void TestGlyphProvider::holeCount()
{
    QFETCH(QString, family);
    QFETCH(char32_t, character);
    QFETCH(int, holes);
    GlyphProvider provider;
    QString error;
    const std::optional<GlyphOutline> outline = provider.outline(family, character, &error);
    QVERIFY2(outline, qPrintable(error));
    const QVector<QPolygonF> contours = flattenPath(outline->path, 0.002);
    QVERIFY(!contours.isEmpty());
    QCOMPARE(callipack::geometry::holeCount(contours), holes);
}

void TestGlyphProvider::metrics_data()
{
    QTest::addColumn<QString>("family");
    for (const QString &family : paperFamilies())
        QTest::newRow(qPrintable(family)) << family;
}

void TestGlyphProvider::metrics()
{
    QFETCH(QString, family);
    GlyphProvider provider;
    QString error;
    const std::optional<GlyphOutline> h = provider.outline(family, U'H', &error);
    QVERIFY2(h, qPrintable(error));
    const std::optional<GlyphOutline> x = provider.outline(family, U'x', &error);
    QVERIFY2(x, qPrintable(error));

    QCOMPARE(h->family, family);
    QCOMPARE(h->character, U'H');
    QCOMPARE(h->fontFile, provider.fontFile(family).value_or(QString()));
    QVERIFY2(QFileInfo(h->fontFile).isFile(), qPrintable(h->fontFile));

    const QRectF hBounds = h->path.boundingRect();
    const QRectF xBounds = x->path.boundingRect();
    // y grows downward: the top of 'H' is above the baseline, at negative y
    QVERIFY2(hBounds.top() < 0, qPrintable(QString::number(hBounds.top())));
    const double capHeight = -hBounds.top();
    QVERIFY2(capHeight >= 0.5 && capHeight <= 0.85, qPrintable(QString::number(capHeight)));
    // the baseline is y = 0: 'H' and 'x' sit on it
    QVERIFY2(std::abs(xBounds.bottom()) <= 0.02, qPrintable(QString::number(xBounds.bottom())));
    QVERIFY2(std::abs(hBounds.bottom()) <= 0.02, qPrintable(QString::number(hBounds.bottom())));
    // x-height below cap height; the pen starts near x = 0 and the glyph fits its advance
    QVERIFY(-xBounds.top() < capHeight);
    QVERIFY(hBounds.left() >= -0.05 && hBounds.left() < 0.3);
    QVERIFY(h->advance > 0.3 && h->advance < 1.2);
    QVERIFY(hBounds.right() <= h->advance + 0.05);
    QVERIFY(x->advance > 0);
}

void TestGlyphProvider::contoursAreClosedCubicSubpaths_data()
{
    QTest::addColumn<QString>("family");
    QTest::addColumn<char32_t>("character");
    QTest::addColumn<int>("contours");
    QTest::addColumn<int>("curved"); // 1 has curves, 0 has none, -1 either
    for (const QString &family : paperFamilies()) {
        QTest::newRow(qPrintable(family + QStringLiteral(" 'o'"))) << family << U'o' << 2 << 1;
        QTest::newRow(qPrintable(family + QStringLiteral(" 'B'"))) << family << U'B' << 3 << 1;
        QTest::newRow(qPrintable(family + QStringLiteral(" 'S'"))) << family << U'S' << 1 << 1;
        QTest::newRow(qPrintable(family + QStringLiteral(" 'i'"))) << family << U'i' << 2 << -1;
    }
    // straight outlines: lines stay lines
    QTest::newRow("Bitstream Vera Sans 'E' (straight)") << kVera << U'E' << 1 << 0;
    QTest::newRow("Bitstream Vera Sans 'i' (straight)") << kVera << U'i' << 2 << 0;
}

void TestGlyphProvider::contoursAreClosedCubicSubpaths()
{
    QFETCH(QString, family);
    QFETCH(char32_t, character);
    QFETCH(int, contours);
    QFETCH(int, curved);
    GlyphProvider provider;
    const std::optional<GlyphOutline> outline = provider.outline(family, character);
    QVERIFY(outline);
    const auto parts = subpaths(outline->path);
    QCOMPARE(parts.size(), contours);
    bool hasCurve = false;
    for (const auto &part : parts) {
        QVERIFY(part.first().isMoveTo());
        QVERIFY(part.size() >= 3);
        QCOMPARE(QPointF(part.last()), QPointF(part.first())); // closed
        for (const QPainterPath::Element &e : part)
            hasCurve = hasCurve || e.isCurveTo();
    }
    // quadratic (TrueType) and cubic (CFF) curves both arrive as CurveTo elements
    if (curved >= 0)
        QCOMPARE(hasCurve, curved == 1);
    QCOMPARE(outline->path.fillRule(), Qt::OddEvenFill);
}

void TestGlyphProvider::trueTypeConicsBecomeExactCubics_data()
{
    QTest::addColumn<QString>("family");
    QTest::addColumn<char32_t>("character");
    for (const QString &family : {kVera, kDejaVuSerif}) {
        for (char32_t c : {U'o', U'S', U'g', U'&'})
            QTest::newRow(qPrintable(rowName(family, c))) << family << c;
    }
}

void TestGlyphProvider::trueTypeConicsBecomeExactCubics()
{
    // A quadratic p0, q, p3 raised to a cubic has c1 = p0 + 2/3 (q − p0) and
    // c2 = p3 + 2/3 (q − p3): both control points lead back to the same q.
    QFETCH(QString, family);
    QFETCH(char32_t, character);
    GlyphProvider provider;
    const std::optional<GlyphOutline> outline = provider.outline(family, character);
    QVERIFY(outline);
    QVERIFY2(provider.fontFile(family).value_or(QString()).endsWith(QLatin1String(".ttf")),
             "expected a TrueType font");
    const QPainterPath &path = outline->path;
    int curves = 0;
    for (int i = 1; i + 2 < path.elementCount(); ++i) {
        if (!path.elementAt(i).isCurveTo())
            continue;
        ++curves;
        const QPointF p0(path.elementAt(i - 1));
        const QPointF c1(path.elementAt(i));
        const QPointF c2(path.elementAt(i + 1));
        const QPointF p3(path.elementAt(i + 2));
        const QPointF q1 = p0 + (c1 - p0) * 1.5;
        const QPointF q2 = p3 + (c2 - p3) * 1.5;
        QVERIFY2(std::hypot(q1.x() - q2.x(), q1.y() - q2.y()) < 1e-9,
                 qPrintable(QStringLiteral("curve at element %1").arg(i)));
        i += 2;
    }
    QVERIFY(curves > 0);
}

void TestGlyphProvider::missingFamily_data()
{
    QTest::addColumn<QString>("family");
    QTest::newRow("made-up family") << kMissingFamily;
    QTest::newRow("family fontconfig would alias to another") << QStringLiteral("Helvetica Neue XYZ");
    QTest::newRow("a style name, not a family") << QStringLiteral("DejaVu Serif Bold Italic Extra");
    QTest::newRow("a style on a made-up family") << QStringLiteral("No Such Family XYZ:bold");
    QTest::newRow("an empty family before the style") << QStringLiteral(":bold");
}

void TestGlyphProvider::missingFamily()
{
    QFETCH(QString, family);
    GlyphProvider provider;
    QString error;
    QVERIFY(!provider.fontFile(family, &error));
    QVERIFY2(error.contains(QStringLiteral("'%1'").arg(family)), qPrintable(error));
    QVERIFY2(error.contains(QLatin1String("no installed font")), qPrintable(error));

    QString outlineError;
    QVERIFY(!provider.outline(family, U'a', &outlineError));
    QCOMPARE(outlineError, error);
    QVERIFY(!provider.hasGlyph(family, U'a'));
    QVERIFY(!provider.outline(family, U'a')); // a null error pointer is fine
}

void TestGlyphProvider::missingCodePoint_data()
{
    QTest::addColumn<QString>("family");
    QTest::addColumn<char32_t>("character");
    QTest::addColumn<QString>("hex");
    for (const QString &family : paperFamilies()) {
        QTest::newRow(qPrintable(rowName(family, kPrivateUse) + QStringLiteral(" (plane-16 private use)")))
            << family << kPrivateUse << QStringLiteral("U+10FFFD");
        QTest::newRow(qPrintable(rowName(family, kCjkOne) + QStringLiteral(" (CJK ideograph)")))
            << family << kCjkOne << QStringLiteral("U+4E00");
    }
    // Vera has neither Greek nor Cyrillic
    QTest::newRow("Bitstream Vera Sans 'λ'") << kVera << char32_t(0x03BB) << QStringLiteral("U+03BB");
    QTest::newRow("Bitstream Vera Sans 'ж'") << kVera << char32_t(0x0436) << QStringLiteral("U+0436");
}

void TestGlyphProvider::missingCodePoint()
{
    QFETCH(QString, family);
    QFETCH(char32_t, character);
    QFETCH(QString, hex);
    GlyphProvider provider;
    QVERIFY(provider.fontFile(family)); // the family itself is there
    QVERIFY(!provider.hasGlyph(family, character));
    QString error;
    QVERIFY(!provider.outline(family, character, &error));
    QVERIFY2(error.contains(hex), qPrintable(error));
    QVERIFY2(error.contains(family), qPrintable(error));
    QVERIFY2(error.contains(QLatin1String("no glyph")), qPrintable(error));
}

void TestGlyphProvider::presentCodePoint_data()
{
    QTest::addColumn<QString>("family");
    QTest::addColumn<char32_t>("character");
    for (const QString &family : paperFamilies()) {
        for (char32_t c : {char32_t(0x00E9), char32_t(0x00DF), U'&', U'7'})
            QTest::newRow(qPrintable(rowName(family, c))) << family << c;
    }
    QTest::newRow("DejaVu Serif Greek 'λ'") << kDejaVuSerif << char32_t(0x03BB);
    QTest::newRow("DejaVu Serif Cyrillic 'ж'") << kDejaVuSerif << char32_t(0x0436);
    QTest::newRow("URW Bookman Greek 'λ'") << kBookman << char32_t(0x03BB);
    QTest::newRow("DejaVu Serif astral '𝔸' (U+1D538)") << kDejaVuSerif << char32_t(0x1D538);
}

void TestGlyphProvider::presentCodePoint()
{
    QFETCH(QString, family);
    QFETCH(char32_t, character);
    GlyphProvider provider;
    QVERIFY(provider.hasGlyph(family, character));
    QString error;
    const std::optional<GlyphOutline> outline = provider.outline(family, character, &error);
    QVERIFY2(outline, qPrintable(error));
    QCOMPARE(outline->character, character);
    QVERIFY(!outline->path.isEmpty());
    QVERIFY(outline->advance > 0);
    QVERIFY(!flattenPath(outline->path, 0.002).isEmpty());
}

void TestGlyphProvider::firstFamilyWith_data()
{
    QTest::addColumn<QStringList>("families");
    QTest::addColumn<char32_t>("character");
    QTest::addColumn<QString>("expected");
    QTest::newRow("first family has it") << paperFamilies() << U'a' << kBookman;
    QTest::newRow("skips Vera for 'ж'")
        << QStringList{kVera, kDejaVuSerif} << char32_t(0x0436) << kDejaVuSerif;
    QTest::newRow("skips a family that is not installed")
        << QStringList{kMissingFamily, kNimbusMono} << U'a' << kNimbusMono;
}

void TestGlyphProvider::firstFamilyWith()
{
    QFETCH(QStringList, families);
    QFETCH(char32_t, character);
    QFETCH(QString, expected);
    GlyphProvider provider;
    QString error;
    const std::optional<QString> family = provider.firstFamilyWith(families, character, &error);
    QVERIFY2(family, qPrintable(error));
    QCOMPARE(*family, expected);
}

void TestGlyphProvider::firstFamilyWithNoneErrorNamesEverything()
{
    GlyphProvider provider;
    QStringList families = paperFamilies();
    families << kMissingFamily;
    QString error;
    QVERIFY(!provider.firstFamilyWith(families, kPrivateUse, &error));
    QVERIFY2(error.contains(QLatin1String("U+10FFFD")), qPrintable(error));
    for (const QString &family : families)
        QVERIFY2(error.contains(family), qPrintable(error));

    QVERIFY2(!error.contains(QLatin1String("has it")), qPrintable(error)); // no font has U+10FFFD

    QVERIFY(!provider.firstFamilyWith({}, U'a', &error));
    QVERIFY2(error.contains(QLatin1String("U+0061")), qPrintable(error));

    // A CJK letter the paper's typefaces lack: the error names an installed family that has it
    // (packaging/debian-packages.txt installs WenQuanYi Micro Hei).
    QVERIFY(!provider.firstFamilyWith(paperFamilies(), U'\u9CE5', &error));
    QVERIFY2(error.contains(QLatin1String("the installed family 'WenQuanYi Micro Hei' has it")), qPrintable(error));
}

void TestGlyphProvider::familyForFallsBackToAnInstalledFamily()
{
    // Font fallback: a letter none of the candidate typefaces has is drawn in the installed
    // family fontconfig finds for it; one that they have comes from them, and one that no
    // installed family has is still an error naming the families tried.
    GlyphProvider provider;
    bool fellBack = true;
    QString error;
    std::optional<QString> family = provider.familyFor(paperFamilies(), U'a', &error, &fellBack);
    QVERIFY2(family, qPrintable(error));
    QCOMPARE(*family, kBookman);
    QVERIFY(!fellBack);
    family = provider.familyFor(paperFamilies(), U'\u9CE5', &error, &fellBack);
    QVERIFY2(family, qPrintable(error));
    QCOMPARE(*family, QStringLiteral("WenQuanYi Micro Hei")); // packaging/debian-packages.txt installs it
    QVERIFY(fellBack);
    QVERIFY(provider.hasGlyph(*family, U'\u9CE5'));
    QVERIFY(!provider.familyFor(paperFamilies(), kPrivateUse, &error, &fellBack));
    QVERIFY2(error.contains(QLatin1String("U+10FFFD")) && error.contains(kBookman), qPrintable(error));
}

void TestGlyphProvider::cachingReturnsIdenticalOutlines()
{
    GlyphProvider provider;
    for (const QString &family : paperFamilies()) {
        const std::optional<GlyphOutline> first = provider.outline(family, U'R');
        const std::optional<GlyphOutline> second = provider.outline(family, U'R');
        QVERIFY(first && second);
        QCOMPARE(second->path, first->path);
        QCOMPARE(second->advance, first->advance);
        QCOMPARE(second->fontFile, first->fontFile);
        // a fresh provider (no cache) loads the very same outline
        GlyphProvider fresh;
        const std::optional<GlyphOutline> third = fresh.outline(family, U'R');
        QVERIFY(third);
        QCOMPARE(third->path, first->path);
        QCOMPARE(third->advance, first->advance);
    }
}

void TestGlyphProvider::concurrentCallsAgree()
{
    struct Job {
        QString family;
        char32_t character;
    };
    std::vector<Job> jobs;
    for (const QString &family : paperFamilies()) {
        for (char32_t c : {U'a', U'B', U'e', U'g', U'Q', U'&', char32_t(0x00E9), kPrivateUse})
            jobs.push_back({family, c});
    }
    jobs.push_back({kMissingFamily, U'a'});

    GlyphProvider reference;
    std::vector<std::optional<GlyphOutline>> expected;
    for (const Job &job : jobs)
        expected.push_back(reference.outline(job.family, job.character));

    GlyphProvider shared;
    constexpr int kThreads = 4;
    std::vector<std::vector<std::optional<GlyphOutline>>> results(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
        threads.emplace_back([&, t] {
            // each thread walks the jobs from a different start, three times over
            for (int round = 0; round < 3; ++round) {
                results[t].assign(jobs.size(), std::nullopt);
                for (size_t k = 0; k < jobs.size(); ++k) {
                    const size_t i = (k + size_t(t) * 7) % jobs.size();
                    results[t][i] = shared.outline(jobs[i].family, jobs[i].character);
                    shared.hasGlyph(jobs[i].family, jobs[i].character);
                    shared.fontFile(jobs[i].family);
                }
            }
        });
    }
    for (std::thread &thread : threads)
        thread.join();

    for (int t = 0; t < kThreads; ++t) {
        for (size_t i = 0; i < jobs.size(); ++i) {
            const QByteArray what = rowName(jobs[i].family, jobs[i].character).toUtf8();
            QVERIFY2(results[t][i].has_value() == expected[i].has_value(), what.constData());
            if (expected[i]) {
                QVERIFY2(results[t][i]->path == expected[i]->path, what.constData());
                QCOMPARE(results[t][i]->advance, expected[i]->advance);
            }
        }
    }
}

void TestGlyphProvider::joiningNeighbours()
{
    // Arabic beh (dual joining) between two behs joins both; alef (right joining) joins only the
    // letter before it; Hebrew and Latin letters never join.
    const GlyphText medial = GlyphText::inWord(U'\u0628', {}, U'\u0628', U'\u0628');
    QVERIFY(medial.joinsBefore && medial.joinsAfter && !medial.nominal());
    const GlyphText alef = GlyphText::inWord(U'\u0627', {}, U'\u0628', U'\u0628');
    QVERIFY(alef.joinsBefore && !alef.joinsAfter);
    const GlyphText afterAlef = GlyphText::inWord(U'\u0628', {}, U'\u0627', 0);
    QVERIFY(!afterAlef.joinsBefore && !afterAlef.joinsAfter && afterAlef.nominal());
    QVERIFY(GlyphText::inWord(U'\u05E9', {}, U'\u05DC', U'\u05DD').nominal());
    QVERIFY(GlyphText::inWord(U'a', {}, U'b', U'c').nominal());
    QVERIFY(!GlyphText::inWord(U'n', QStringLiteral("\u0308"), 0, 0).nominal());
}

void TestGlyphProvider::arabicContextualForms()
{
    // The four forms of beh, shaped with HarfBuzz in DejaVu Sans: four different outlines, the
    // isolated one the font's nominal glyph, each one piece with its dot (two pieces).
    GlyphProvider provider;
    const QString family = QStringLiteral("DejaVu Sans");
    QString error;
    GlyphText isolated(U'\u0628'), initial(U'\u0628'), medial(U'\u0628'), final_(U'\u0628');
    initial.joinsAfter = true;
    medial.joinsBefore = medial.joinsAfter = true;
    final_.joinsBefore = true;
    QVector<QPainterPath> paths;
    for (const GlyphText &t : {isolated, initial, medial, final_}) {
        const std::optional<GlyphOutline> o = provider.outline(family, t, &error);
        QVERIFY2(o, qPrintable(error));
        QVERIFY(!o->path.isEmpty());
        QCOMPARE(o->character, U'\u0628');
        QCOMPARE(callipack::geometry::glyphTopology(o->path).pieces, 2);
        paths.append(o->path);
    }
    for (int i = 0; i < paths.size(); ++i)
        for (int j = i + 1; j < paths.size(); ++j)
            QVERIFY2(paths[i] != paths[j], qPrintable(QStringLiteral("forms %1 and %2 are the same").arg(i).arg(j)));
    // The initial form is narrower than the isolated one (its tail is the join).
    QVERIFY(paths[1].boundingRect().width() < paths[0].boundingRect().width());
}

void TestGlyphProvider::verticalFormsInColumns()
{
    // Issue 14, columns: a corner bracket and a parenthesis shaped top to bottom take the font's
    // vertical forms (OpenType vert in WenQuanYi Micro Hei): the parenthesis lies on its side
    // (wider than tall, where the upright one is taller than wide). An ideograph is unchanged,
    // and glyphTextOf marks only punctuation, and only in columns.
    GlyphProvider provider;
    const QString family = QStringLiteral("WenQuanYi Micro Hei");
    QString error;
    for (const char32_t c : {U'\uff08', U'\u300c'}) {
        GlyphText upright(c), vertical(c);
        vertical.vertical = true;
        const std::optional<GlyphOutline> a = provider.outline(family, upright, &error);
        const std::optional<GlyphOutline> b = provider.outline(family, vertical, &error);
        QVERIFY2(a && b, qPrintable(error));
        const QRectF ra = a->path.boundingRect(), rb = b->path.boundingRect();
        QVERIFY2(ra.height() > ra.width() && rb.width() > rb.height(),
                 qPrintable(QStringLiteral("U+%1: %2 x %3 upright, %4 x %5 in a column").arg(uint(c), 4, 16)
                                .arg(ra.width()).arg(ra.height()).arg(rb.width()).arg(rb.height())));
        QVERIFY(b->advance > 0.5);
    }
    GlyphText bird(U'\u9ce5');
    bird.vertical = true;
    QCOMPARE(provider.outline(family, bird, &error)->path, provider.outline(family, GlyphText(U'\u9ce5'), &error)->path);

    using callipack::model::TextFlow;
    const QVector<callipack::model::Letter> letters = callipack::model::lettersForText(QStringLiteral("\u300c\u9ce5\u300d"));
    QVERIFY(callipack::geometry::glyphTextOf(letters, 0, TextFlow::Columns).vertical);
    QVERIFY(!callipack::geometry::glyphTextOf(letters, 1, TextFlow::Columns).vertical);
    QVERIFY(!callipack::geometry::glyphTextOf(letters, 0, TextFlow::Rows).vertical);
}

void TestGlyphProvider::clusterIsOneOutlineWithItsMarks()
{
    // n + U+0308 (no precomposed character): the n and the two dots of the diaeresis above it,
    // placed by the font's mark positioning, in one outline.
    GlyphProvider provider;
    const QString family = QStringLiteral("DejaVu Sans");
    GlyphText cluster(U'n');
    cluster.marks = QStringLiteral("\u0308");
    QVERIFY(provider.hasGlyph(family, cluster));
    QString error;
    const std::optional<GlyphOutline> n = provider.outline(family, U'n', &error);
    const std::optional<GlyphOutline> withMarks = provider.outline(family, cluster, &error);
    QVERIFY2(n && withMarks, qPrintable(error));
    QCOMPARE(callipack::geometry::glyphTopology(n->path).pieces, 1);
    QCOMPARE(callipack::geometry::glyphTopology(withMarks->path).pieces, 3);
    const QRectF a = n->path.boundingRect(), b = withMarks->path.boundingRect();
    QVERIFY2(b.top() < a.top() - 0.1, "the diaeresis is above the n");
    QVERIFY(std::abs(b.left() - a.left()) < 0.05 && std::abs(b.right() - a.right()) < 0.05);
    QCOMPARE(withMarks->advance, n->advance);
    // Vera has an n but no combining diaeresis: the cluster is drawn in the next family.
    QVERIFY(provider.hasGlyph(kVera, U'n') && !provider.hasGlyph(kVera, cluster));
    QCOMPARE(provider.firstFamilyWith({kVera, family}, cluster, &error).value_or(QString()), family);
}

void TestGlyphProvider::clusterWithoutMarkGlyph()
{
    // A cluster whose mark the family lacks (U+20DD COMBINING ENCLOSING CIRCLE is not in Vera):
    // no glyph, and the error names the mark.
    GlyphProvider provider;
    GlyphText cluster(U'a');
    cluster.marks = QStringLiteral("\u20DD");
    QVERIFY(!provider.hasGlyph(kVera, cluster));
    QString error;
    QVERIFY(!provider.outline(kVera, cluster, &error));
    QVERIFY2(error.contains(QLatin1String("U+20DD")), qPrintable(error));
    QVERIFY(!provider.firstFamilyWith({kVera}, cluster, &error));
    QVERIFY2(error.contains(QStringLiteral("'a\u20DD'")), qPrintable(error));
}

QTEST_APPLESS_MAIN(TestGlyphProvider)
#include "tst_glyph_provider.moc"
