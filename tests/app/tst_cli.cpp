// SPDX-License-Identifier: GPL-3.0-or-later
// callipack-cli as a user runs it: real processes, real files, real readers of what it writes.
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/io/image_io.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/io/project_file.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QStandardPaths>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QBuffer>
#include <QTest>

#include <tuple>

using namespace callipack;

namespace {

struct Run {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

Run cli(const QStringList &args, const QString &pluginPath = QString(), const QMap<QString, QString> &extraEnvironment = {})
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("CALLIPACK_PLUGIN_PATH"), pluginPath);
    env.insert(QStringLiteral("XDG_DATA_HOME"), QStringLiteral("/nonexistent-callipack-test"));
    for (auto it = extraEnvironment.cbegin(); it != extraEnvironment.cend(); ++it)
        env.insert(it.key(), it.value());
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(CALLIPACK_CLI), args);
    if (!p.waitForFinished(60000))
        return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

QString writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    if (f.open(QIODevice::WriteOnly))
        f.write(bytes);
    return path;
}

QByteArray readFile(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QJsonObject pluginById(const QJsonArray &list, const QString &key, const QString &value)
{
    for (const QJsonValue &v : list)
        if (v.toObject().value(key).toString() == value)
            return v.toObject();
    return {};
}

/// `pack` of a text into a container of tests/data with the judge off, and the project it
/// saved (nullopt, *error saying why, when either failed).
std::optional<model::ProjectData> packed(const QTemporaryDir &dir, const QString &silhouette, const QString &text,
                                         const QStringList &extra, QString *error)
{
    const QString projectFile = dir.filePath(QStringLiteral("packed.callipack"));
    const Run r = cli(QStringList{QStringLiteral("pack"), QStringLiteral("--container"),
                                  QStringLiteral(CALLIPACK_TEST_DATA "/silhouettes/") + silhouette, QStringLiteral("--text"), text,
                                  QStringLiteral("--judge"), QStringLiteral("none"), QStringLiteral("--out"),
                                  dir.filePath(QStringLiteral("packed.svg")), QStringLiteral("--project"), projectFile}
                      + extra);
    if (r.exitCode != 0) {
        *error = QString::fromUtf8(r.err);
        return std::nullopt;
    }
    return io::loadProject(projectFile, error);
}

/// Each letter's glyph box (empty for a letter with no glyph).
QVector<QRectF> glyphBoxes(const model::ProjectData &project)
{
    QVector<QRectF> boxes(project.letters.size());
    for (const model::WarpedGlyph &g : project.glyphs)
        if (g.letter >= 0 && g.letter < boxes.size())
            boxes[g.letter] = g.outline.boundingRect();
    return boxes;
}

/// A black ellipse 10 px inside a white image of the given size, saved in `dir` as `name`.
QString ellipseContainer(const QTemporaryDir &dir, QSize size, const QString &name)
{
    QImage img(size, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setPen(Qt::NoPen);
    p.setBrush(Qt::black);
    p.drawEllipse(QRect(QPoint(10, 10), size - QSize(20, 20)));
    p.end();
    const QString path = dir.filePath(name);
    img.save(path);
    return path;
}

QString discContainer(const QTemporaryDir &dir)
{
    return ellipseContainer(dir, QSize(120, 80), QStringLiteral("disc.png"));
}

/// A 360×240 image holding a black 340×220 rectangle: room for a text of a few lines.
QString wideContainer(const QTemporaryDir &dir)
{
    QImage img(360, 240, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.fillRect(QRect(10, 10, 340, 220), Qt::black);
    p.end();
    const QString path = dir.filePath(QStringLiteral("wide.png"));
    img.save(path);
    return path;
}

} // namespace

class tst_Cli : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void helpAndUnknownSubcommand();
    void pluginsJsonListsStyleSolid();
    void brokenPluginFilesAreListedAsErrors();
    void missingStagePluginExitsTwo_data();
    void missingStagePluginExitsTwo();
    void newAndRenderSvg();
    void renderPng();
    void renderBundledSample();
    void badInputFailsCleanly_data();
    void badInputFailsCleanly();
    void argumentsThatAreNotUtf8AreRefused();
    void failedOutputsLeaveEveryPathAsItWas();
    void outputsThatClashAreRefused();
    void pluginPathWarningsReachStderr();
    void aPluginThatCrashesWhileLoadingIsDisabledNextTime();
    void aPluginThatHangsOrExitsWhileLoadingIsDisabled();
    void subdivideWritesEveryOutput();
    void wholeFrameContainerPacks();
    void packAndRenderAgree();
    void packMatchesGoldenSvg();
    void thinLeggedShapeKeepsEveryGlyphWhole();
    void pinchedRegionKeepsTheGlyphWhole();
    void reportReadsEveryGlyph();
    void largeImagesRunOnHugePages();
    void judgeOption_data();
    void judgeOption();
    void packFormats_data();
    void packFormats();
    void packBadInput_data();
    void packBadInput();
    void segmentWritesMaskAndProject_data();
    void segmentWritesMaskAndProject();
    void segmentBadInput_data();
    void segmentBadInput();
    void packFromPhoto();
    void packText();
    void wordsOnALineKeepAVisibleGap();
    void packWordRegions();
    void perWordCaseKeepsWordsInOneCase();
    void perTextCaseSetsTheTextOneWay();
    void wordsStandOnOneBaseline();
    void columnsAndRightToLeft();
    void aNumberInAHebrewLineReadsLeftToRight();
    void aNarrowShapeTakesMoreLinesThanSqueezedOnes();
    void aJapaneseLineNeverStartsWithAStopOrAClosingBracket();
    void punctuationIsDrawnAtTheSizeOfTheText();
    void aLetterThatDroppedOutOfItsLineRejoinsIt();
    void aLetterNoTypefaceHasIsDrawnInOneThatHasIt();
    void unmatchedLetterIsLeftOutOrFailsStrict();
    void runRerunsTheRemainingStages();
    void runRefusesWhatItCannotDo();
    void setChangesLettersAndParameters();
    void setRefusesABadPatch_data();
    void setRefusesABadPatch();
    void shapeLettersAndGivenMasks();
    void thinnedScoringChoosesAsTheExhaustiveSearch();
    void renderTakesAStyleAndItsParameters();
};

void tst_Cli::helpAndUnknownSubcommand()
{
    Run r = cli({QStringLiteral("help")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("plugins"));
    QVERIFY(r.out.contains("render"));
    r = cli({QStringLiteral("frobnicate")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("unknown subcommand 'frobnicate'"));
    r = cli({});
    QCOMPARE(r.exitCode, 2);
    r = cli({QStringLiteral("render"), QStringLiteral("--no-such-option")});
    QCOMPARE(r.exitCode, 2);
    r = cli({QStringLiteral("render"), QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("--layers"));
    // The usage line names the command, not the path the program was started as.
    QVERIFY2(r.out.startsWith("Usage: callipack-cli render [options] project"), r.out.left(80).constData());
}

void tst_Cli::pluginsJsonListsStyleSolid()
{
    const Run r = cli({QStringLiteral("plugins"), QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    QJsonParseError e;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out, &e);
    QVERIFY2(e.error == QJsonParseError::NoError, qPrintable(e.errorString()));
    QVERIFY(doc.isArray());
    const QJsonObject solid = pluginById(doc.array(), QStringLiteral("id"), QStringLiteral("style-solid"));
    QCOMPARE(solid.value(QStringLiteral("status")).toString(), QStringLiteral("loaded"));
    QCOMPARE(solid.value(QStringLiteral("stage")).toString(), QStringLiteral("style"));
    QVERIFY(solid.value(QStringLiteral("error")).isNull());
    QVERIFY(solid.value(QStringLiteral("path")).toString().endsWith(QStringLiteral("/lib/callipack/plugins/style-solid.so")));
    for (const char *key : {"id", "name", "stage", "version", "status", "path", "error"})
        QVERIFY2(solid.contains(QLatin1String(key)), key);
}

void tst_Cli::brokenPluginFilesAreListedAsErrors()
{
    QTemporaryDir dir;
    QByteArray garbage(8192, '\0');
    quint32 x = 12345;
    for (char &c : garbage) {
        x = x * 1103515245u + 12345u;
        c = char(x >> 24);
    }
    const QString garbagePath = writeFile(dir.filePath(QStringLiteral("garbage.so")), garbage);
    const QString textPath = writeFile(dir.filePath(QStringLiteral("notes.so")), "this is a text file\n");
    const Run r = cli({QStringLiteral("plugins"), QStringLiteral("--json")}, dir.path());
    QCOMPARE(r.exitCode, 0);
    const QJsonArray list = QJsonDocument::fromJson(r.out).array();
    for (const QString &path : {garbagePath, textPath}) {
        const QJsonObject o = pluginById(list, QStringLiteral("path"), path);
        QVERIFY2(!o.isEmpty(), qPrintable(path));
        QCOMPARE(o.value(QStringLiteral("status")).toString(), QStringLiteral("error"));
        QVERIFY(!o.value(QStringLiteral("error")).toString().isEmpty());
    }
    QCOMPARE(pluginById(list, QStringLiteral("id"), QStringLiteral("style-solid")).value(QStringLiteral("status")).toString(),
             QStringLiteral("loaded"));
}

void tst_Cli::missingStagePluginExitsTwo_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("segment") << QStringList{QStringLiteral("segment"), QStringLiteral("--method"), QStringLiteral("segment-nonesuch")}
                             << QStringLiteral("no Segmenter plugin 'segment-nonesuch'");
    QTest::newRow("subdivide") << QStringList{QStringLiteral("subdivide"), QStringLiteral("--method"), QStringLiteral("subdivide-voronoi")}
                               << QStringLiteral("no Subdivider plugin 'subdivide-voronoi'");
    QTest::newRow("subdivide with a style") << QStringList{QStringLiteral("subdivide"), QStringLiteral("--method"), QStringLiteral("style-solid")}
                                            << QStringLiteral("'style-solid' is a RenderStyle plugin");
    QTest::newRow("pack") << QStringList{QStringLiteral("pack"), QStringLiteral("--style"), QStringLiteral("style-fur")}
                          << QStringLiteral("no RenderStyle plugin 'style-fur'");
}

void tst_Cli::missingStagePluginExitsTwo()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Run r = cli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
}

void tst_Cli::newAndRenderSvg()
{
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("p.callipack"));
    writeFile(dir.filePath(QStringLiteral("seeds.json")), R"([{"x": 40, "y": 40}, {"x": 80, "y": 40, "angle": 20, "scale": 0.5}])");
    Run r = cli({QStringLiteral("new"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("ok"),
                 QStringLiteral("--seeds"), dir.filePath(QStringLiteral("seeds.json")), QStringLiteral("--out"), project});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QString error;
    const std::optional<model::ProjectData> data = io::loadProject(project, &error);
    QVERIFY2(data, qPrintable(error));
    QCOMPARE(data->text(), QStringLiteral("ok"));
    QCOMPARE(data->letters[1].seed.angle, 20.0);
    QCOMPARE(data->container.size(), QSize(120, 80));

    const QString svg = dir.filePath(QStringLiteral("p.svg"));
    r = cli({QStringLiteral("render"), project, QStringLiteral("--out"), svg});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(QString::fromUtf8(r.out.trimmed()), svg);
    const QByteArray bytes = readFile(svg);
    QVERIFY(bytes.contains("viewBox=\"0 0 120 80\""));
    QCOMPARE(bytes.count("class=\"glyph\""), 2);
    QVERIFY(bytes.contains("data-letter=\"o\""));
    QVERIFY(bytes.contains("data-font=\"URW Bookman:bold\"")); // the first default typeface

    // The SVG renders in a real renderer, with ink where the letters are.
    const QString png = dir.filePath(QStringLiteral("p.png"));
    QProcess rsvg;
    rsvg.start(QStringLiteral("rsvg-convert"), {svg, QStringLiteral("-o"), png});
    QVERIFY(rsvg.waitForFinished(30000));
    QCOMPARE(rsvg.exitCode(), 0);
    const std::optional<QImage> image = io::readImage(png, &error);
    QVERIFY2(image, qPrintable(error));
    int dark = 0;
    for (int y = 20; y < 60; ++y)
        for (int x = 20; x < 60; ++x)
            dark += qGray(image->pixel(x, y)) < 100;
    QVERIFY2(dark > 100, "no ink around the first letter's seed");
}

void tst_Cli::renderPng()
{
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("p.callipack"));
    Run r = cli({QStringLiteral("new"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("x"),
                 QStringLiteral("--out"), project});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QString png = dir.filePath(QStringLiteral("p.png"));
    r = cli({QStringLiteral("render"), project, QStringLiteral("--out"), png, QStringLiteral("--scale"), QStringLiteral("2"),
             QStringLiteral("--background"), QStringLiteral("none")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QString error;
    const std::optional<QImage> image = io::readImage(png, &error);
    QVERIFY2(image, qPrintable(error));
    QCOMPARE(image->size(), QSize(240, 160));
    QCOMPARE(qAlpha(image->pixel(1, 1)), 0); // transparent background
}

void tst_Cli::renderBundledSample()
{
    QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("sample.svg"));
    const Run r = cli({QStringLiteral("render"), QStringLiteral(CALLIPACK_SAMPLE), QStringLiteral("--out"), svg});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(readFile(svg).count("class=\"glyph\""), 8);
}

void tst_Cli::badInputFailsCleanly_data()
{
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message");
    const QString out = QStringLiteral("@OUT@");
    QTest::newRow("missing container file") << QStringList{QStringLiteral("new"), QStringLiteral("--container"), QStringLiteral("/nonexistent.png"), QStringLiteral("--text"), QStringLiteral("a"), QStringLiteral("--out"), out}
                                            << 1 << QStringLiteral("/nonexistent.png: no such file");
    QTest::newRow("empty container") << QStringList{QStringLiteral("new"), QStringLiteral("--container"), QStringLiteral("@WHITE@"), QStringLiteral("--inside"), QStringLiteral("dark"), QStringLiteral("--text"), QStringLiteral("a"), QStringLiteral("--out"), out}
                                     << 1 << QStringLiteral("the container is empty");
    QTest::newRow("text as container") << QStringList{QStringLiteral("new"), QStringLiteral("--container"), QStringLiteral("@TEXT@"), QStringLiteral("--text"), QStringLiteral("a"), QStringLiteral("--out"), out}
                                       << 1 << QStringLiteral("not an image Callipack can read");
    // (A private-use code point: a CJK letter is drawn in an installed family that has it.)
    const char32_t privateUse = 0x10FFFD;
    QTest::newRow("character no font has") << QStringList{QStringLiteral("new"), QStringLiteral("--container"), QStringLiteral("@DISC@"), QStringLiteral("--text"), QString::fromUcs4(&privateUse, 1), QStringLiteral("--out"), out}
                                           << 1 << QStringLiteral("U+10FFFD");
    QTest::newRow("empty text") << QStringList{QStringLiteral("new"), QStringLiteral("--container"), QStringLiteral("@DISC@"), QStringLiteral("--text"), QString(), QStringLiteral("--out"), out}
                                << 1 << QStringLiteral("the text has no letters");
    // Texts (issue 14): what a text may not be.
    auto pack = [](const QStringList &more) {
        return QStringList{QStringLiteral("pack"), QStringLiteral("--container"), QStringLiteral("@DISC@"), QStringLiteral("--out"), QStringLiteral("@OUTSVG@")} + more;
    };
    QTest::newRow("text of spaces") << pack({QStringLiteral("--text"), QStringLiteral("  \n ")}) << 1 << QStringLiteral("the text has no letters");
    QTest::newRow("control character") << pack({QStringLiteral("--text"), QStringLiteral("a\u0007b")}) << 1 << QStringLiteral("control character U+0007");
    QTest::newRow("text file not UTF-8") << pack({QStringLiteral("--text-file"), QStringLiteral("@LATIN1@")}) << 1 << QStringLiteral("not valid UTF-8");
    QTest::newRow("text file missing") << pack({QStringLiteral("--text-file"), QStringLiteral("/nonexistent.txt")}) << 1 << QStringLiteral("/nonexistent.txt: cannot open");
    QTest::newRow("text and text file") << pack({QStringLiteral("--text"), QStringLiteral("a"), QStringLiteral("--text-file"), QStringLiteral("@LATIN1@")}) << 2 << QStringLiteral("either --text or --text-file");
    QTest::newRow("case policy") << pack({QStringLiteral("--text"), QStringLiteral("a"), QStringLiteral("--case-policy"), QStringLiteral("title")}) << 2 << QStringLiteral("--case-policy must be");
    QTest::newRow("10,000 letters") << pack({QStringLiteral("--text"), QString(10000, QLatin1Char('a'))}) << 1 << QStringLiteral("more than 2000 letters");
    QTest::newRow("more letters than room") << pack({QStringLiteral("--text"), QString(400, QLatin1Char('a'))}) << 1 << QStringLiteral("room for at most");
    QTest::newRow("constraints missing") << pack({QStringLiteral("--text"), QStringLiteral("ab"), QStringLiteral("--constraints"), QStringLiteral("/nonexistent.json")}) << 1 << QStringLiteral("/nonexistent.json: cannot open");
    QTest::newRow("seeds count") << QStringList{QStringLiteral("new"), QStringLiteral("--container"), QStringLiteral("@DISC@"), QStringLiteral("--text"), QStringLiteral("abc"), QStringLiteral("--seeds"), QStringLiteral("@SEEDS@"), QStringLiteral("--out"), out}
                                 << 1 << QStringLiteral("seeds: 1 seeds for 3 letters");
    QTest::newRow("bad inside mode") << QStringList{QStringLiteral("new"), QStringLiteral("--container"), QStringLiteral("@DISC@"), QStringLiteral("--inside"), QStringLiteral("up"), QStringLiteral("--out"), out}
                                     << 2 << QStringLiteral("--inside must be");
    QTest::newRow("render malformed project") << QStringList{QStringLiteral("render"), QStringLiteral("@TEXT@"), QStringLiteral("--out"), QStringLiteral("@OUTSVG@")}
                                              << 1 << QStringLiteral("not valid JSON");
    QTest::newRow("render unknown layer") << QStringList{QStringLiteral("render"), QStringLiteral("@TEXT@"), QStringLiteral("--layers"), QStringLiteral("fur"), QStringLiteral("--out"), QStringLiteral("@OUTSVG@")}
                                          << 2 << QStringLiteral("unknown layer 'fur'");
    QTest::newRow("unwritable output") << QStringList{QStringLiteral("new"), QStringLiteral("--container"), QStringLiteral("@DISC@"), QStringLiteral("--text"), QStringLiteral("a"), QStringLiteral("--out"), QStringLiteral("/nonexistent-dir/p.callipack")}
                                       << 1 << QStringLiteral("/nonexistent-dir/p.callipack: cannot write");
    QTest::newRow("zero-byte container") << QStringList{QStringLiteral("pack"), QStringLiteral("--container"), QStringLiteral("@ZERO@"), QStringLiteral("--text"), QStringLiteral("a"), QStringLiteral("--out"), QStringLiteral("@OUTSVG@")}
                                         << 1 << QStringLiteral("zero.png");
    QTest::newRow("truncated PNG container") << QStringList{QStringLiteral("pack"), QStringLiteral("--container"), QStringLiteral("@TRUNCATED@"), QStringLiteral("--text"), QStringLiteral("a"), QStringLiteral("--out"), QStringLiteral("@OUTSVG@")}
                                             << 1 << QStringLiteral("truncated.png");
    QTest::newRow("1x1 container") << QStringList{QStringLiteral("pack"), QStringLiteral("--container"), QStringLiteral("@ONE@"), QStringLiteral("--inside"), QStringLiteral("dark"), QStringLiteral("--text"), QStringLiteral("ab"), QStringLiteral("--out"), QStringLiteral("@OUTSVG@")}
                                   << 1 << QStringLiteral("callipack-cli: ");
    // Issue 19, item 1: 40,000 one-pixel specks have pixels enough but room for no letter; this
    // crashed placement (SIGSEGV) when the largest speck was given every letter.
    for (const char *command : {"pack", "subdivide"})
        QTest::addRow("a field of specks (%s)", command)
            << QStringList{QString::fromLatin1(command), QStringLiteral("--container"), QStringLiteral("@SPECKS@"), QStringLiteral("--text"), QStringLiteral("hello"), QStringLiteral("--out"), QStringLiteral("@OUTSVG@")}
            << 1 << QStringLiteral("the largest of 1 pixels");
}

void tst_Cli::badInputFailsCleanly()
{
    QFETCH(QStringList, args);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("out.callipack"));
    const QString outSvg = dir.filePath(QStringLiteral("out.svg"));
    writeFile(out, "previous contents"); // an existing output must stay untouched
    writeFile(outSvg, "previous contents");
    QImage white(30, 30, QImage::Format_RGB32);
    white.fill(Qt::white);
    white.save(dir.filePath(QStringLiteral("white.png")));
    writeFile(dir.filePath(QStringLiteral("seeds.json")), R"([{"x": 1, "y": 2}])");
    const QString text = writeFile(dir.filePath(QStringLiteral("text.png")), "plain text\n");
    {
        // A real PNG cut in half, and a 1×1 black image.
        QImage disc(QImage(discContainer(dir)));
        QByteArray png;
        QBuffer buffer(&png);
        buffer.open(QIODevice::WriteOnly);
        disc.save(&buffer, "PNG");
        writeFile(dir.filePath(QStringLiteral("truncated.png")), png.left(png.size() / 2));
        QImage one(1, 1, QImage::Format_RGB32);
        one.fill(Qt::black);
        one.save(dir.filePath(QStringLiteral("one.png")));
        QImage specks(800, 800, QImage::Format_Grayscale8);
        specks.fill(255);
        for (int y = 0; y < specks.height(); y += 4)
            for (int x = 0; x < specks.width(); x += 4)
                specks.scanLine(y)[x] = 0;
        specks.save(dir.filePath(QStringLiteral("specks.png")));
    }
    for (QString &a : args) {
        a.replace(QStringLiteral("@OUT@"), out);
        a.replace(QStringLiteral("@OUTSVG@"), outSvg);
        a.replace(QStringLiteral("@WHITE@"), dir.filePath(QStringLiteral("white.png")));
        a.replace(QStringLiteral("@TEXT@"), text);
        a.replace(QStringLiteral("@DISC@"), discContainer(dir));
        a.replace(QStringLiteral("@SEEDS@"), dir.filePath(QStringLiteral("seeds.json")));
        a.replace(QStringLiteral("@ZERO@"), writeFile(dir.filePath(QStringLiteral("zero.png")), ""));
        a.replace(QStringLiteral("@TRUNCATED@"), dir.filePath(QStringLiteral("truncated.png")));
        a.replace(QStringLiteral("@ONE@"), dir.filePath(QStringLiteral("one.png")));
        a.replace(QStringLiteral("@SPECKS@"), dir.filePath(QStringLiteral("specks.png")));
        a.replace(QStringLiteral("@LATIN1@"), writeFile(dir.filePath(QStringLiteral("latin1.txt")), "caf\xe9 cr\xe8me\n"));
    }
    const Run r = cli(args);
    QCOMPARE(r.exitCode, exitCode);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains(message), qPrintable(err));
    QVERIFY2(err.startsWith(QStringLiteral("callipack-cli: ")), qPrintable(err));
    QCOMPARE(err.count(QLatin1Char('\n')), 1); // one line
    QCOMPARE(readFile(out), QByteArray("previous contents"));
    QCOMPARE(readFile(outSvg), QByteArray("previous contents"));
}

void tst_Cli::argumentsThatAreNotUtf8AreRefused()
{
    // Issue 19, item 9: a text of invalid UTF-8 was packed as U+FFFD. QProcess can only pass
    // valid text, so the bytes go through the shell's printf.
    QTemporaryDir dir;
    const QString out = writeFile(dir.filePath(QStringLiteral("out.svg")), "previous contents");
    QProcess p;
    p.start(QStringLiteral("/bin/sh"),
            {QStringLiteral("-c"), QStringLiteral("exec \"$0\" pack --container \"$1\" --text \"$(printf 'a\\377b')\" --out \"$2\""),
             QStringLiteral(CALLIPACK_CLI), discContainer(dir), out});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);
    QCOMPARE(p.exitCode(), 2);
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QVERIFY2(err.startsWith(QStringLiteral("callipack-cli: argument 5 is not valid UTF-8")), qPrintable(err));
    QCOMPARE(readFile(out), QByteArray("previous contents"));
}

void tst_Cli::failedOutputsLeaveEveryPathAsItWas()
{
    // Issue 19, item 7: when the main output cannot be written, pack had already replaced
    // --project and --report, subdivide its --labels, --seeds-out and --project. Now every
    // output is written, or none, and the message names the cause.
    QTemporaryDir dir;
    const QString project = writeFile(dir.filePath(QStringLiteral("p.callipack")), "previous project");
    const QString report = writeFile(dir.filePath(QStringLiteral("r.json")), "previous report");
    const QString labels = writeFile(dir.filePath(QStringLiteral("labels.png")), "previous labels");
    const QString seeds = writeFile(dir.filePath(QStringLiteral("seeds.json")), "previous seeds");
    const QString unwritable = dir.filePath(QStringLiteral("no-such-folder/out.svg"));
    Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("ab"),
                 QStringLiteral("--project"), project, QStringLiteral("--report"), report, QStringLiteral("--judge"), QStringLiteral("none"),
                 QStringLiteral("--out"), unwritable});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("the folder ") + dir.filePath(QStringLiteral("no-such-folder")) + QStringLiteral(" does not exist")),
             r.err.constData());
    QCOMPARE(readFile(project), QByteArray("previous project"));
    QCOMPARE(readFile(report), QByteArray("previous report"));
    r = cli({QStringLiteral("subdivide"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("ab"),
             QStringLiteral("--project"), project, QStringLiteral("--labels"), labels, QStringLiteral("--seeds-out"), seeds,
             QStringLiteral("--out"), unwritable});
    QCOMPARE(r.exitCode, 1);
    QCOMPARE(readFile(project), QByteArray("previous project"));
    QCOMPARE(readFile(labels), QByteArray("previous labels"));
    QCOMPARE(readFile(seeds), QByteArray("previous seeds"));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 5); // no temporaries left: the four and the disc
    // And when all can be written, all are.
    const QString out = dir.filePath(QStringLiteral("out.svg"));
    r = cli({QStringLiteral("subdivide"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("ab"),
             QStringLiteral("--project"), project, QStringLiteral("--labels"), labels, QStringLiteral("--seeds-out"), seeds,
             QStringLiteral("--out"), out});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(readFile(project).startsWith("{"));
    QVERIFY(readFile(labels).startsWith("\x89PNG"));
    QVERIFY(readFile(seeds).startsWith("["));
    QVERIFY(readFile(out).contains("<svg"));
}

void tst_Cli::outputsThatClashAreRefused()
{
    // `--out` equal to `--project` replaced the project with SVG; an output over an input lost it.
    QTemporaryDir dir;
    const QString disc = discContainer(dir);
    const QByteArray discBytes = readFile(disc);
    const QString same = writeFile(dir.filePath(QStringLiteral("x.svg")), "previous");
    Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), disc, QStringLiteral("--text"), QStringLiteral("ab"),
                 QStringLiteral("--project"), same, QStringLiteral("--out"), same});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--out and --project name the same file"), r.err.constData());
    QCOMPARE(readFile(same), QByteArray("previous"));
    // Through another spelling of the same path.
    r = cli({QStringLiteral("segment"), QStringLiteral("--image"), disc, QStringLiteral("--mask"), disc,
             QStringLiteral("--out"), dir.path() + QStringLiteral("/./") + QFileInfo(disc).fileName()});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("would write over"), r.err.constData());
    r = cli({QStringLiteral("subdivide"), QStringLiteral("--container"), disc, QStringLiteral("--text"), QStringLiteral("ab"),
             QStringLiteral("--labels"), disc, QStringLiteral("--out"), dir.filePath(QStringLiteral("r.svg"))});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--labels would write over") && r.err.contains("the --container input"), r.err.constData());
    QCOMPARE(readFile(disc), discBytes);
    // A project changed in place stays allowed (set without --out, run --project P).
    const QString project = dir.filePath(QStringLiteral("p.callipack"));
    QCOMPARE(cli({QStringLiteral("pack"), QStringLiteral("--container"), disc, QStringLiteral("--text"), QStringLiteral("ab"),
                  QStringLiteral("--project"), project, QStringLiteral("--judge"), QStringLiteral("none"), QStringLiteral("--out"), dir.filePath(QStringLiteral("p.svg"))}).exitCode, 0);
    r = cli({QStringLiteral("run"), project, QStringLiteral("--from"), QStringLiteral("warp"), QStringLiteral("--project"), project,
             QStringLiteral("--out"), dir.filePath(QStringLiteral("q.svg"))});
    QVERIFY2(r.exitCode == 0, r.err.constData());
}

void tst_Cli::pluginPathWarningsReachStderr()
{
    // Issue 19, item 8: the warning for a relative CALLIPACK_PLUGIN_PATH entry was swallowed
    // (the CLI quiets Qt's warnings); warnings about plugin folders always reach stderr.
    QTemporaryDir dir;
    const QString open = dir.filePath(QStringLiteral("open"));
    QVERIFY(QDir().mkpath(open));
    QVERIFY(QFile::setPermissions(open, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner
                                            | QFileDevice::ReadOther | QFileDevice::WriteOther | QFileDevice::ExeOther));
    const Run r = cli({QStringLiteral("plugins")}, QStringLiteral("relative/folder:") + open);
    QCOMPARE(r.exitCode, 0);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains(QStringLiteral("callipack-cli: warning: CALLIPACK_PLUGIN_PATH: ignoring the relative folder \"relative/folder\"")),
             qPrintable(err));
    QVERIFY2(err.contains(QStringLiteral("callipack-cli: warning: ignoring the plugin folder \"") + QFileInfo(open).canonicalFilePath()
                          + QStringLiteral("\": anyone may write to it")),
             qPrintable(err));
}

void tst_Cli::aPluginThatCrashesWhileLoadingIsDisabledNextTime()
{
    // Issue 19, item 8: a plugin whose library crashes as it loads made every `plugins` die
    // with SIGSEGV. `plugins` now loads the plugins' code in a child first: the child dies, its
    // crash guard marker disables the plugin, and `plugins` itself lists it as disabled with the
    // reason (a real crash: the fixture raises SIGSEGV in a static constructor). Later runs keep
    // it disabled, said in the list only.
    QTemporaryDir home;
    auto plugins = [&](const QStringList &extra = {}) {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("CALLIPACK_PLUGIN_PATH"), QStringLiteral(CALLIPACK_FIXTURE_PLUGIN_DIR "/d"));
        env.insert(QStringLiteral("XDG_DATA_HOME"), home.path());
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(CALLIPACK_CLI), QStringList{QStringLiteral("plugins")} + extra);
        p.waitForFinished(60000);
        return std::make_tuple(p.exitStatus(), p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
                               QString::fromUtf8(p.readAllStandardError()));
    };
    // The fixture does crash (so this test can fail): the probe that loads it in this process is
    // killed by SIGSEGV, or, under AddressSanitizer, which reports the signal, exits 1. (It
    // leaves a marker too: this HOME is used for that only.)
    {
        QTemporaryDir probeHome;
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("CALLIPACK_PLUGIN_PATH"), QStringLiteral(CALLIPACK_FIXTURE_PLUGIN_DIR "/d"));
        env.insert(QStringLiteral("XDG_DATA_HOME"), probeHome.path());
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(CALLIPACK_CLI), {QStringLiteral("plugins"), QStringLiteral("--probe")});
        p.waitForFinished(60000);
        QVERIFY(p.exitStatus() == QProcess::CrashExit || p.exitCode() != 0);
    }
    const auto [status1, code1, out1, err1] = plugins();
    QCOMPARE(status1, QProcess::NormalExit);
    QVERIFY2(code1 == 0, qPrintable(err1));
    QVERIFY2(out1.contains(QStringLiteral("disabled: Callipack stopped while loading it")), qPrintable(out1));
    QVERIFY2(out1.contains(QStringLiteral("style-solid")) && out1.contains(QStringLiteral("loaded")), qPrintable(out1));
    QVERIFY2(err1.contains(QStringLiteral("callipack-cli: warning: ")) && err1.contains(QStringLiteral("disabled until the file changes")),
             qPrintable(err1));
    // And the time after: still disabled, said in the list only.
    const auto [status2, code2, out2, err2] = plugins({QStringLiteral("--json")});
    QCOMPARE(status2, QProcess::NormalExit);
    QCOMPARE(code2, 0);
    QVERIFY(out2.contains(QStringLiteral("disabled: Callipack stopped while loading it")));
    QVERIFY2(!err2.contains(QStringLiteral("disabled until")), qPrintable(err2));
}

void tst_Cli::aPluginThatHangsOrExitsWhileLoadingIsDisabled()
{
    // Issue 19, item 8: a plugin whose library hangs as it loads hung `plugins`; one that ends
    // the process with status 0 made it "succeed" with no output. The probe children meet both:
    // the one that ends early had not said "probed", the one that hangs is killed after the
    // probe's time (1 s here), and both are listed disabled by a `plugins` that exits 0.
    QTemporaryDir home;
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("CALLIPACK_PLUGIN_PATH"), QStringLiteral(CALLIPACK_FIXTURE_PLUGIN_DIR "/e"));
    env.insert(QStringLiteral("XDG_DATA_HOME"), home.path());
    env.insert(QStringLiteral("CALLIPACK_PLUGIN_PROBE_MS"), QStringLiteral("1000"));
    p.setProcessEnvironment(env);
    QElapsedTimer clock;
    clock.start();
    p.start(QStringLiteral(CALLIPACK_CLI), {QStringLiteral("plugins")});
    QVERIFY(p.waitForFinished(60000));
    const QString out = QString::fromUtf8(p.readAllStandardOutput()), err = QString::fromUtf8(p.readAllStandardError());
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);
    QVERIFY2(p.exitCode() == 0, qPrintable(err));
    QVERIFY2(clock.elapsed() < 20000, qPrintable(QString::number(clock.elapsed())));
    for (const QString &id : {QStringLiteral("fixture-hang-on-load"), QStringLiteral("fixture-exit-on-load")}) {
        const int at = out.indexOf(id);
        QVERIFY2(at >= 0, qPrintable(out));
        const int next = out.indexOf(QLatin1Char('\n'), out.indexOf(QLatin1Char('\n'), at) + 1);
        QVERIFY2(out.mid(at, next - at).contains(QStringLiteral("disabled: Callipack stopped while loading it")), qPrintable(out));
    }
    QVERIFY2(out.contains(QStringLiteral("style-solid")), qPrintable(out)); // the others load
}

void tst_Cli::subdivideWritesEveryOutput()
{
    QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("regions.svg"));
    const QString labels = dir.filePath(QStringLiteral("labels.png"));
    const QString project = dir.filePath(QStringLiteral("p.callipack"));
    const QString seeds = dir.filePath(QStringLiteral("seeds.json"));
    const Run r = cli({QStringLiteral("subdivide"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"),
                       QStringLiteral("ok"), QStringLiteral("--param"), QStringLiteral("iterations=3"), QStringLiteral("--out"), svg,
                       QStringLiteral("--labels"), labels, QStringLiteral("--project"), project, QStringLiteral("--seeds-out"), seeds});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QByteArray bytes = readFile(svg);
    QVERIFY(bytes.contains("viewBox=\"0 0 120 80\""));
    QCOMPARE(bytes.count("class=\"subregion\""), 2);
    QVERIFY(bytes.contains("data-index=\"1\" data-letter=\"k\""));

    QString error;
    const std::optional<QImage> labelImage = io::readImage(labels, &error);
    QVERIFY2(labelImage, qPrintable(error));
    QCOMPARE(labelImage->size(), QSize(120, 80));
    const QImage grey16 = labelImage->convertToFormat(QImage::Format_Grayscale16);
    QSet<int> values;
    for (int y = 0; y < grey16.height(); ++y)
        for (int x = 0; x < grey16.width(); ++x)
            values.insert(reinterpret_cast<const quint16 *>(grey16.constScanLine(y))[x]);
    QCOMPARE(values, QSet<int>({0, 1, 2}));

    const std::optional<model::ProjectData> data = io::loadProject(project, &error);
    QVERIFY2(data, qPrintable(error));
    QCOMPARE(data->subregions.size(), 2);
    QCOMPARE(data->text(), QStringLiteral("ok"));
    QVERIFY(readFile(seeds).contains("\"x\""));

    // Bad parameters are a usage error, and nothing is written.
    const QString other = dir.filePath(QStringLiteral("other.svg"));
    Run bad = cli({QStringLiteral("subdivide"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"),
                   QStringLiteral("ok"), QStringLiteral("--param"), QStringLiteral("colour=red"), QStringLiteral("--out"), other});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY2(bad.err.contains("colour"), bad.err.constData());
    bad = cli({QStringLiteral("subdivide"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"),
               QStringLiteral("ok"), QStringLiteral("--param"), QStringLiteral("iterations=-4"), QStringLiteral("--out"), other});
    QCOMPARE(bad.exitCode, 2);
    // Sixty letters cannot share a 10×10 container.
    QImage tiny(10, 10, QImage::Format_RGB32);
    tiny.fill(Qt::black);
    tiny.save(dir.filePath(QStringLiteral("tiny.png")));
    bad = cli({QStringLiteral("subdivide"), QStringLiteral("--container"), dir.filePath(QStringLiteral("tiny.png")),
               QStringLiteral("--inside"), QStringLiteral("dark"), QStringLiteral("--text"), QString(60, QLatin1Char('a')),
               QStringLiteral("--out"), other});
    QCOMPARE(bad.exitCode, 1);
    QVERIFY2(bad.err.startsWith("callipack-cli: subdivide: "), bad.err.constData());
    QVERIFY(!QFile::exists(other));
}

void tst_Cli::wholeFrameContainerPacks()
{
    // A container that is the whole frame is valid input (in the automatic polarity too).
    QTemporaryDir dir;
    QImage black(160, 100, QImage::Format_RGB32);
    black.fill(Qt::black);
    QVERIFY(black.save(dir.filePath(QStringLiteral("full.png"))));
    const QString svg = dir.filePath(QStringLiteral("full.svg"));
    const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), dir.filePath(QStringLiteral("full.png")),
                       QStringLiteral("--text"), QStringLiteral("ab"), QStringLiteral("--out"), svg});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(readFile(svg).count("class=\"glyph\""), 2);
}

namespace {

/// A 640 × 480 animal in black on white: a body, a head, four legs 16 px wide and a tail.
QString leggedAnimal(const QTemporaryDir &dir)
{
    QImage img(640, 480, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setPen(Qt::NoPen);
    p.setBrush(Qt::black);
    p.drawRect(QRect(120, 100, 380, 150));
    p.drawRect(QRect(470, 40, 110, 100));
    for (const int x : {140, 190, 420, 470})
        p.drawRect(QRect(x, 240, 16, 200));
    p.drawRect(QRect(40, 120, 90, 8));
    p.end();
    const QString path = dir.filePath(QStringLiteral("animal.png"));
    img.save(path);
    return path;
}

/// Two discs joined by a neck 16 px wide.
QString dumbbell(const QTemporaryDir &dir)
{
    QImage img(400, 200, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(Qt::black);
    p.drawEllipse(QPointF(100, 100), 80, 80);
    p.drawEllipse(QPointF(300, 100), 80, 80);
    p.drawRect(QRectF(100, 92, 200, 16));
    p.end();
    const QString path = dir.filePath(QStringLiteral("dumbbell.png"));
    img.save(path);
    return path;
}

QJsonObject packReport(const QStringList &args, QString *error)
{
    QTemporaryDir dir;
    const QString report = dir.filePath(QStringLiteral("r.json"));
    const Run r = cli(QStringList{QStringLiteral("pack")} + args
                      + QStringList{QStringLiteral("--out"), dir.filePath(QStringLiteral("p.svg")), QStringLiteral("--report"), report});
    if (r.exitCode != 0) {
        *error = QString::fromUtf8(r.err);
        return {};
    }
    return QJsonDocument::fromJson(readFile(report)).object();
}

} // namespace

void tst_Cli::thinLeggedShapeKeepsEveryGlyphWhole()
{
    // Issue 13: legs and a tail far thinner than a letter. They are drawn from the container
    // (class "excluded") and every glyph keeps the pieces and holes of its letter.
    QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("animal.svg"));
    const QString report = dir.filePath(QStringLiteral("r.json"));
    const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), leggedAnimal(dir), QStringLiteral("--text"),
                       QStringLiteral("horses"), QStringLiteral("--out"), svg, QStringLiteral("--report"), report});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("thin part"), r.err.constData());
    QVERIFY(readFile(svg).contains("class=\"excluded\""));
    const QJsonObject rep = QJsonDocument::fromJson(readFile(report)).object();
    const QJsonArray glyphs = rep.value(QStringLiteral("glyphs")).toArray();
    QCOMPARE(glyphs.size(), 6);
    for (const QJsonValue &g : glyphs) {
        const QJsonObject o = g.toObject();
        QVERIFY2(o.value(QStringLiteral("whole")).toBool(),
                 qPrintable(QStringLiteral("%1: %2 pieces, %3 holes; the letter has %4 and %5")
                                .arg(o.value(QStringLiteral("glyph")).toString())
                                .arg(o.value(QStringLiteral("pieces")).toInt())
                                .arg(o.value(QStringLiteral("holes")).toInt())
                                .arg(o.value(QStringLiteral("letterPieces")).toInt())
                                .arg(o.value(QStringLiteral("letterHoles")).toInt())));
    }
    QCOMPARE(rep.value(QStringLiteral("legibility")).toObject().value(QStringLiteral("torn")).toInt(), 0);
}

void tst_Cli::pinchedRegionKeepsTheGlyphWhole()
{
    // One "o" for a dumbbell, its neck left in (thin parts off): every warp across the neck is
    // cut in two there, so the glyph drawn is the inscribed copy in one disc — one piece, one
    // hole — never a torn one.
    QTemporaryDir dir;
    QString error;
    const QJsonObject rep = packReport({QStringLiteral("--container"), dumbbell(dir), QStringLiteral("--text"), QStringLiteral("o"),
                                        QStringLiteral("--param"), QStringLiteral("subdivide.thinParts=0")},
                                       &error);
    QVERIFY2(!rep.isEmpty(), qPrintable(error));
    const QJsonObject o = rep.value(QStringLiteral("glyphs")).toArray().first().toObject();
    QCOMPARE(o.value(QStringLiteral("pieces")).toInt(), 1);
    QCOMPARE(o.value(QStringLiteral("holes")).toInt(), 1);
    QVERIFY(o.value(QStringLiteral("whole")).toBool());
}

void tst_Cli::reportReadsEveryGlyph()
{
    // With the bundled judge loaded, the report says what it reads each glyph as.
    QTemporaryDir dir;
    QString error;
    const QJsonObject rep = packReport({QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("Ox")}, &error);
    QVERIFY2(!rep.isEmpty(), qPrintable(error));
    for (const QJsonValue &g : rep.value(QStringLiteral("glyphs")).toArray()) {
        const QJsonObject o = g.toObject();
        QVERIFY(QStringList({QStringLiteral("right"), QStringLiteral("wrong")}).contains(o.value(QStringLiteral("reading")).toString()));
        QVERIFY(o.contains(QStringLiteral("read")));
        const double confidence = o.value(QStringLiteral("confidence")).toDouble(-1);
        QVERIFY(confidence >= 0 && confidence <= 1);
    }
    const QJsonObject summary = rep.value(QStringLiteral("legibility")).toObject();
    QCOMPARE(summary.value(QStringLiteral("judge")).toString(), QStringLiteral("judge-tesseract"));
    QCOMPARE(summary.value(QStringLiteral("judged")).toInt(), 2);
}

void tst_Cli::largeImagesRunOnHugePages()
{
    // Issue 16: from two megapixels on, the CLI starts again with glibc's heap on transparent huge
    // pages (where the kernel offers them on request); small images do not pay for the restart,
    // a GLIBC_TUNABLES of the user's that names the setting is left alone, and the packing is
    // the same either way.
    QTemporaryDir dir;
    const QString large = ellipseContainer(dir, QSize(1600, 1300), QStringLiteral("large.png"));
    QVERIFY(QFile::exists(large));
    QFile mode(QStringLiteral("/sys/kernel/mm/transparent_hugepage/enabled"));
    const bool offered = mode.open(QIODevice::ReadOnly) && !mode.readAll().contains("[never]");
    const bool userSet = qEnvironmentVariable("GLIBC_TUNABLES").contains(QLatin1String("glibc.malloc.hugetlb"));
    auto pack = [&](const QString &container, const QString &name, const QMap<QString, QString> &env) {
        const QString svg = dir.filePath(name + QStringLiteral(".svg")), report = dir.filePath(name + QStringLiteral(".json"));
        const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), container, QStringLiteral("--text"), QStringLiteral("ox"),
                           QStringLiteral("--judge"), QStringLiteral("none"), QStringLiteral("--out"), svg, QStringLiteral("--report"), report},
                          QString(), env);
        return std::make_pair(r.exitCode, std::make_pair(readFile(svg), QJsonDocument::fromJson(readFile(report)).object()));
    };
    const auto restarted = pack(large, QStringLiteral("restarted"), {});
    QCOMPARE(restarted.first, 0);
    if (!userSet)
        QCOMPARE(restarted.second.second.value(QStringLiteral("hugePages")).toBool(), offered);
    const auto asGiven = pack(large, QStringLiteral("as-given"), {{QStringLiteral("GLIBC_TUNABLES"), QStringLiteral("glibc.malloc.hugetlb=0")}});
    QCOMPARE(asGiven.first, 0);
    QCOMPARE(asGiven.second.second.value(QStringLiteral("hugePages")).toBool(), false);
    QCOMPARE(asGiven.second.first, restarted.second.first); // the same packing
    const auto small = pack(discContainer(dir), QStringLiteral("small"), {});
    QCOMPARE(small.first, 0);
    if (!userSet)
        QCOMPARE(small.second.second.value(QStringLiteral("hugePages")).toBool(), false);
}

void tst_Cli::judgeOption_data()
{
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("judge"); // the report's summary, or the error
    QTest::newRow("none") << QStringList{QStringLiteral("--judge"), QStringLiteral("none")} << 0 << QStringLiteral("none");
    QTest::newRow("re-ranking") << QStringList{QStringLiteral("--param"), QStringLiteral("judge.rerank=3")} << 0 << QStringLiteral("judge-tesseract");
    QTest::newRow("missing") << QStringList{QStringLiteral("--judge"), QStringLiteral("judge-nothing")} << 2 << QStringLiteral("no Judge plugin 'judge-nothing' is loaded");
    QTest::newRow("not a judge") << QStringList{QStringLiteral("--judge"), QStringLiteral("style-solid")} << 2 << QStringLiteral("'style-solid' is a RenderStyle plugin");
    QTest::newRow("bad language") << QStringList{QStringLiteral("--param"), QStringLiteral("judge.language=../x")} << 0
                                  << QStringLiteral("judge-tesseract");
    QTest::newRow("bad language, re-ranking") << QStringList{QStringLiteral("--param"), QStringLiteral("judge.language=xyz"), QStringLiteral("--param"), QStringLiteral("judge.rerank=2")} << 0
                                              << QStringLiteral("judge-tesseract");
}

void tst_Cli::judgeOption()
{
    QFETCH(QStringList, extra);
    QFETCH(int, exitCode);
    QFETCH(QString, judge);
    QTemporaryDir dir;
    const QString report = dir.filePath(QStringLiteral("r.json"));
    const Run r = cli(QStringList{QStringLiteral("pack"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"),
                                  QStringLiteral("ab"), QStringLiteral("--out"), dir.filePath(QStringLiteral("p.svg")),
                                  QStringLiteral("--report"), report}
                      + extra);
    QCOMPARE(r.exitCode, exitCode);
    if (exitCode != 0) {
        QVERIFY2(r.err.contains(judge.toUtf8()), r.err.constData());
        QVERIFY(!QFile::exists(report));
        return;
    }
    const QJsonObject rep = QJsonDocument::fromJson(readFile(report)).object();
    QVERIFY2(rep.value(QStringLiteral("legibility")).toObject().value(QStringLiteral("judge")).toString().startsWith(judge),
             qPrintable(rep.value(QStringLiteral("legibility")).toObject().value(QStringLiteral("judge")).toString()));
    // A judge that cannot be opened is not used, and a note says why (stderr and the report);
    // the packing is done without it.
    if (extra.join(QLatin1Char(' ')).contains(QStringLiteral("language="))) {
        QVERIFY2(r.err.contains("callipack-cli: note: the legibility judge is not used: judge-tesseract: "), r.err.constData());
        QVERIFY(!rep.value(QStringLiteral("legibility")).toObject().value(QStringLiteral("judgeError")).toString().isEmpty());
        for (const QJsonValue &g : rep.value(QStringLiteral("glyphs")).toArray())
            QVERIFY(!g.toObject().contains(QStringLiteral("reading")));
    } else if (judge == QLatin1String("none")) {
        for (const QJsonValue &g : rep.value(QStringLiteral("glyphs")).toArray())
            QVERIFY(!g.toObject().contains(QStringLiteral("reading")));
    }
}

void tst_Cli::packAndRenderAgree()
{
    QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("pack.svg"));
    const QString project = dir.filePath(QStringLiteral("pack.callipack"));
    const QString report = dir.filePath(QStringLiteral("report.json"));
    const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("Ox"),
                       QStringLiteral("--fonts"), QStringLiteral("DejaVu Serif,URW Bookman"), QStringLiteral("--out"), svg,
                       QStringLiteral("--project"), project, QStringLiteral("--report"), report});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QByteArray bytes = readFile(svg);
    QCOMPARE(bytes.count("class=\"glyph\""), 2);
    QVERIFY(bytes.contains("data-letter=\"O\""));
    QVERIFY(bytes.contains("data-warped=\"true\""));
    QVERIFY(!bytes.contains("data-warped=\"false\""));

    const QJsonObject rep = QJsonDocument::fromJson(readFile(report)).object();
    QCOMPARE(rep.value(QStringLiteral("word")).toString(), QStringLiteral("Ox"));
    const QJsonArray rows = rep.value(QStringLiteral("glyphs")).toArray();
    QCOMPARE(rows.size(), 2);
    for (const QJsonValue &row : rows) {
        const QJsonObject o = row.toObject();
        QVERIFY(QStringList({QStringLiteral("DejaVu Serif"), QStringLiteral("URW Bookman")}).contains(o.value(QStringLiteral("typeface")).toString()));
        QCOMPARE(o.value(QStringLiteral("candidates")).toInt(), 4); // 2 typefaces × 2 cases
        const double total = o.value(QStringLiteral("total")).toDouble();
        const double expected = 0.6 * o.value(QStringLiteral("shape")).toDouble() + 0.2 * o.value(QStringLiteral("orientation")).toDouble()
            + 0.2 * o.value(QStringLiteral("area")).toDouble();
        QVERIFY(std::abs(total - expected) < 1e-9);
        QVERIFY(o.value(QStringLiteral("glyphArea")).toDouble() > 0);
        QVERIFY(o.value(QStringLiteral("glyphArea")).toDouble() < o.value(QStringLiteral("regionArea")).toDouble() * 1.02);
    }
    for (const char *stage : {"subdivide", "match", "render"})
        QVERIFY(rep.value(QStringLiteral("seconds")).toObject().contains(QLatin1String(stage)));

    // render redraws the saved project byte for byte.
    const QString again = dir.filePath(QStringLiteral("again.svg"));
    const Run rr = cli({QStringLiteral("render"), project, QStringLiteral("--out"), again});
    QVERIFY2(rr.exitCode == 0, rr.err.constData());
    QCOMPARE(readFile(again), bytes);
}

void tst_Cli::packMatchesGoldenSvg()
{
    // One small packing, byte for byte. After an intended change to any stage, regenerate with
    // CALLIPACK_REGENERATE_GOLDEN=1 and look at the picture before committing it.
    QTemporaryDir dir;
    writeFile(dir.filePath(QStringLiteral("seeds.json")), R"([{"x": 40, "y": 40}, {"x": 80, "y": 40}])");
    const QString svg = dir.filePath(QStringLiteral("golden.svg"));
    const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("ab"),
                       QStringLiteral("--seeds"), dir.filePath(QStringLiteral("seeds.json")), QStringLiteral("--fonts"),
                       QStringLiteral("DejaVu Serif"), QStringLiteral("--cases"), QStringLiteral("lower"), QStringLiteral("--out"), svg});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QString golden = QStringLiteral(CALLIPACK_TEST_DATA "/golden/pack-ab.svg");
    const QByteArray actual = readFile(svg);
    if (qEnvironmentVariableIsSet("CALLIPACK_REGENERATE_GOLDEN")) {
        writeFile(golden, actual);
        QSKIP("golden SVG regenerated");
    }
    const QByteArray expected = readFile(golden);
    QVERIFY2(!expected.isEmpty(), "tests/data/golden/pack-ab.svg is missing (CALLIPACK_REGENERATE_GOLDEN=1 makes it)");
    if (actual != expected) {
        const QString kept = QDir::temp().filePath(QStringLiteral("pack-ab.actual.svg"));
        writeFile(kept, actual);
        QFAIL(qPrintable(QStringLiteral("the packing differs from %1; the actual SVG is in %2").arg(golden, kept)));
    }
}

void tst_Cli::packFormats_data()
{
    QTest::addColumn<QString>("suffix");
    QTest::addColumn<QByteArray>("magic");
    QTest::newRow("pdf") << QStringLiteral("pdf") << QByteArray("%PDF-");
    QTest::newRow("ps") << QStringLiteral("ps") << QByteArray("%!PS-Adobe-3.0\n");
    QTest::newRow("eps") << QStringLiteral("eps") << QByteArray("%!PS-Adobe-3.0 EPSF-3.0");
    QTest::newRow("png") << QStringLiteral("png") << QByteArray("\x89PNG");
}

void tst_Cli::packFormats()
{
    QFETCH(QString, suffix);
    QFETCH(QByteArray, magic);
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("pack.") + suffix);
    const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("ab"),
                       QStringLiteral("--fonts"), QStringLiteral("DejaVu Serif"), QStringLiteral("--cases"), QStringLiteral("lower"),
                       QStringLiteral("--out"), out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(readFile(out).startsWith(magic));
}

void tst_Cli::packBadInput_data()
{
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message");
    QTest::newRow("font not installed") << QStringList{QStringLiteral("--fonts"), QStringLiteral("No Such Family 123")} << 1
                                        << QStringLiteral("no installed font of family 'No Such Family 123'");
    QTest::newRow("bad case list") << QStringList{QStringLiteral("--cases"), QStringLiteral("title")} << 2 << QStringLiteral("--cases");
    QTest::newRow("unknown stage parameter") << QStringList{QStringLiteral("--param"), QStringLiteral("match.colour=2")} << 2
                                             << QStringLiteral("--param for match-shapecontext");
    QTest::newRow("parameter for another plugin") << QStringList{QStringLiteral("--param"), QStringLiteral("segment-grabcut.iterations=2")} << 2
                                                  << QStringLiteral("which this subcommand does not use");
    QTest::newRow("bad extension") << QStringList{QStringLiteral("--out"), QStringLiteral("@DIR@/x.tiff")} << 2 << QStringLiteral("--out must end in");
    // Side files are regular files (issue 19): a device would be read without end.
    QTest::newRow("seeds from a device") << QStringList{QStringLiteral("--seeds"), QStringLiteral("/dev/zero")} << 1
                                         << QStringLiteral("/dev/zero: the seeds file is not a regular file");
    QTest::newRow("constraints from a device") << QStringList{QStringLiteral("--constraints"), QStringLiteral("/dev/urandom")} << 1
                                               << QStringLiteral("/dev/urandom: the constraints file is not a regular file");
}

void tst_Cli::packBadInput()
{
    QFETCH(QStringList, extra);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("keep.svg"));
    writeFile(out, "previous");
    QStringList args{QStringLiteral("pack"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("ab")};
    if (!extra.contains(QStringLiteral("--out")))
        args << QStringLiteral("--out") << out;
    for (QString &e : extra)
        e.replace(QStringLiteral("@DIR@"), dir.path());
    const Run r = cli(args + extra);
    QCOMPARE(r.exitCode, exitCode);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    QCOMPARE(readFile(out), QByteArray("previous"));
}

namespace {

/// A synthetic photo (a red disc on a textured blue-grey ground, 160×120) and its strokes: a
/// foreground line inside the disc, a background line along the left edge. Paths in dir.
struct StrokedPhoto {
    QString photo, foreground, background;
};

StrokedPhoto strokedPhoto(const QTemporaryDir &dir)
{
    QImage photo(160, 120, QImage::Format_RGB32);
    for (int y = 0; y < photo.height(); ++y)
        for (int x = 0; x < photo.width(); ++x)
            photo.setPixel(x, y, qRgb(60 + (x * 7 + y * 3) % 20, 80 + (x * 5) % 15, 140 + (y * 11) % 25));
    QPainter p(&photo);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(200, 40, 30));
    p.drawEllipse(QPointF(80, 60), 40, 35);
    p.end();
    QImage fg(photo.size(), QImage::Format_Grayscale8), bg(photo.size(), QImage::Format_Grayscale8);
    fg.fill(0);
    bg.fill(0);
    for (int x = 65; x < 95; ++x)
        fg.setPixel(x, 60, 255);
    for (int y = 10; y < 110; ++y)
        bg.setPixel(8, y, 255);
    StrokedPhoto out{dir.filePath(QStringLiteral("photo.png")), dir.filePath(QStringLiteral("fg.png")),
                     dir.filePath(QStringLiteral("bg.png"))};
    photo.save(out.photo);
    fg.save(out.foreground);
    bg.save(out.background);
    return out;
}

} // namespace

void tst_Cli::segmentWritesMaskAndProject_data()
{
    QTest::addColumn<QString>("method");
    QTest::newRow("lazy-snapping") << QStringLiteral("lazy-snapping");
    QTest::newRow("grabcut") << QStringLiteral("grabcut");
}

void tst_Cli::segmentWritesMaskAndProject()
{
    QFETCH(QString, method);
    QTemporaryDir dir;
    const StrokedPhoto in = strokedPhoto(dir);
    const QString out = dir.filePath(QStringLiteral("mask.png"));
    const QString project = dir.filePath(QStringLiteral("p.callipack"));
    const Run r = cli({QStringLiteral("segment"), QStringLiteral("--image"), in.photo, QStringLiteral("--fg-strokes"), in.foreground,
                       QStringLiteral("--bg-strokes"), in.background, QStringLiteral("--method"), method,
                       QStringLiteral("--blur"), QStringLiteral("1.5"), QStringLiteral("--out"), out,
                       QStringLiteral("--project"), project});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QImage mask(out);
    QCOMPARE(mask.size(), QSize(160, 120));
    QVERIFY(mask.isGrayscale());
    QCOMPARE(qGray(mask.pixel(80, 60)), 0);    // black object
    QCOMPARE(qGray(mask.pixel(150, 10)), 255); // on white
    QCOMPARE(qGray(mask.pixel(80, 30)), 0);    // the disc is whole, not just the stroke
    QCOMPARE(qGray(mask.pixel(80, 100)), 255);
    QVERIFY(QFileInfo::exists(project));
    const Run again = cli({QStringLiteral("segment"), QStringLiteral("--image"), in.photo, QStringLiteral("--fg-strokes"), in.foreground,
                           QStringLiteral("--bg-strokes"), in.background, QStringLiteral("--method"), method,
                           QStringLiteral("--blur"), QStringLiteral("1.5"), QStringLiteral("--out"), dir.filePath(QStringLiteral("b.png"))});
    QCOMPARE(again.exitCode, 0);
    QCOMPARE(readFile(dir.filePath(QStringLiteral("b.png"))), readFile(out)); // deterministic
    // By brightness (§3.1, Fig. 3) the dark red disc is ink as well, and the project says so.
    const QString bright = dir.filePath(QStringLiteral("bright.png"));
    const Run b = cli({QStringLiteral("segment"), QStringLiteral("--image"), in.photo, QStringLiteral("--fg-strokes"), in.foreground,
                       QStringLiteral("--bg-strokes"), in.background, QStringLiteral("--method"), method, QStringLiteral("--container-mode"),
                       QStringLiteral("brightness"), QStringLiteral("--out"), bright, QStringLiteral("--project"), project});
    QVERIFY2(b.exitCode == 0, b.err.constData());
    const QImage byBrightness(bright);
    QCOMPARE(qGray(byBrightness.pixel(80, 60)), 0);
    QCOMPARE(qGray(byBrightness.pixel(150, 10)), 255);
    QString error;
    const std::optional<callipack::model::ProjectData> saved = callipack::io::loadProject(project, &error);
    QVERIFY2(saved, qPrintable(error));
    QCOMPARE(saved->containerSettings.mode, callipack::model::ContainerMode::Brightness);
    QCOMPARE(saved->containerSettings.threshold, 32);
}

void tst_Cli::segmentBadInput_data()
{
    QTest::addColumn<QString>("fault");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message");
    QTest::newRow("strokes of another size") << "size" << 1 << "strokes are 10×10 pixels but the photo is 160×120";
    QTest::newRow("no foreground strokes") << "nofg" << 1 << "no foreground strokes";
    QTest::newRow("no background strokes") << "nobg" << 1 << "no background strokes";
    QTest::newRow("unreadable photo") << "corrupt" << 1 << "photo.png";
    QTest::newRow("40000x40000 header") << "huge" << 1 << "too large";
    QTest::newRow("one-colour photo") << "flat" << 1 << "all one colour";
    QTest::newRow("missing photo") << "missing" << 1 << "no-such-photo.png";
    QTest::newRow("bad threshold") << "threshold" << 2 << "--threshold must be";
    QTest::newRow("bad blur") << "blur" << 2 << "--blur must be";
    QTest::newRow("bad container mode") << "mode" << 2 << "--container-mode must be silhouette or brightness";
    // The red disc's darkness is about 168: a brightness threshold of 200 leaves no container.
    QTest::newRow("brightness leaves nothing") << "dark" << 1 << "the container is empty";
    QTest::newRow("no output") << "noout" << 2 << "are required";
    QTest::newRow("unknown parameter") << "param" << 2 << "unknown parameter";
}

void tst_Cli::segmentBadInput()
{
    QFETCH(QString, fault);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    QTemporaryDir dir;
    StrokedPhoto in = strokedPhoto(dir);
    QImage blank(160, 120, QImage::Format_Grayscale8);
    blank.fill(0);
    if (fault == QLatin1String("size"))
        blank.scaled(10, 10).save(in.foreground);
    else if (fault == QLatin1String("nofg"))
        blank.save(in.foreground);
    else if (fault == QLatin1String("nobg"))
        blank.save(in.background);
    else if (fault == QLatin1String("corrupt"))
        writeFile(in.photo, QByteArray("\x89PNG\r\n\x1a\n garbage", 17));
    else if (fault == QLatin1String("flat")) {
        QImage flat(160, 120, QImage::Format_RGB32);
        flat.fill(QColor(40, 80, 120));
        flat.save(in.photo);
    } else if (fault == QLatin1String("huge")) {
        // A PNG whose header claims 40000×40000: refused before any pixel is decoded.
        auto chunk = [](const QByteArray &type, const QByteArray &data) -> QByteArray {
            auto be32 = [](quint32 v) -> QByteArray {
                QByteArray out;
                for (int shift = 24; shift >= 0; shift -= 8)
                    out.append(char((v >> shift) & 0xff));
                return out;
            };
            quint32 crc = 0xffffffffu; // PNG's CRC-32 over the chunk type and data
            const QByteArray covered = type + data;
            for (const char c : covered) {
                crc ^= quint8(c);
                for (int k = 0; k < 8; ++k)
                    crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
            }
            return be32(quint32(data.size())) + type + data + be32(crc ^ 0xffffffffu);
        };
        const QByteArray header = QByteArray::fromHex("00009c4000009c400802000000"); // 40000², RGB 8-bit
        writeFile(in.photo, QByteArray("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", header)
                                + chunk("IDAT", qCompress(QByteArray(64, '\0')).mid(4)) + chunk("IEND", {}));
    } else if (fault == QLatin1String("missing"))
        in.photo = dir.filePath(QStringLiteral("no-such-photo.png"));
    const QString out = dir.filePath(QStringLiteral("keep.png"));
    writeFile(out, "previous");
    const QString project = dir.filePath(QStringLiteral("p.callipack"));
    QStringList args{QStringLiteral("segment"), QStringLiteral("--image"), in.photo, QStringLiteral("--fg-strokes"), in.foreground,
                     QStringLiteral("--bg-strokes"), in.background, QStringLiteral("--project"), project};
    if (fault != QLatin1String("noout"))
        args << QStringLiteral("--out") << out;
    if (fault == QLatin1String("threshold"))
        args << QStringLiteral("--threshold") << QStringLiteral("300");
    if (fault == QLatin1String("mode"))
        args << QStringLiteral("--container-mode") << QStringLiteral("posterised");
    if (fault == QLatin1String("dark"))
        args << QStringLiteral("--container-mode") << QStringLiteral("brightness") << QStringLiteral("--threshold") << QStringLiteral("200");
    if (fault == QLatin1String("blur"))
        args << QStringLiteral("--blur") << QStringLiteral("-1");
    if (fault == QLatin1String("param"))
        args << QStringLiteral("--param") << QStringLiteral("nonsense=1");
    for (const QString &method : {QStringLiteral("lazy-snapping"), QStringLiteral("grabcut")}) {
        const Run r = cli(args + QStringList{QStringLiteral("--method"), method});
        QCOMPARE(r.exitCode, exitCode);
        QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
        QCOMPARE(r.err.count("callipack-cli:"), 1); // one line of ours (libpng may add its own)
        QCOMPARE(readFile(out), QByteArray("previous"));
        QVERIFY(!QFileInfo::exists(project));
    }
}

void tst_Cli::packFromPhoto()
{
    QTemporaryDir dir;
    const StrokedPhoto in = strokedPhoto(dir);
    const QString out = dir.filePath(QStringLiteral("pack.svg"));
    const Run r = cli({QStringLiteral("pack"), QStringLiteral("--image"), in.photo, QStringLiteral("--fg-strokes"), in.foreground,
                       QStringLiteral("--bg-strokes"), in.background, QStringLiteral("--method"), QStringLiteral("grabcut"),
                       QStringLiteral("--param"), QStringLiteral("segment.iterations=3"),
                       QStringLiteral("--text"), QStringLiteral("ab"), QStringLiteral("--out"), out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(readFile(out).contains("<svg"));
    // --container and --image together are refused.
    const Run both = cli({QStringLiteral("pack"), QStringLiteral("--image"), in.photo, QStringLiteral("--container"), discContainer(dir),
                          QStringLiteral("--fg-strokes"), in.foreground, QStringLiteral("--bg-strokes"), in.background,
                          QStringLiteral("--text"), QStringLiteral("ab"), QStringLiteral("--out"), dir.filePath(QStringLiteral("x.svg"))});
    QCOMPARE(both.exitCode, 2);
    QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("x.svg"))));
}

void tst_Cli::packText()
{
    // Issue 14: a text of two lines read from a UTF-8 file, packed as a reader reads it; every
    // glyph names its word and line; the report lists words and lines; as typed keeps the case.
    QTemporaryDir dir;
    const QString container = wideContainer(dir);
    const QString textFile = writeFile(dir.filePath(QStringLiteral("text.txt")), "\xEF\xBB\xBFGo now\r\nCaf\xC3\xA9\n");
    const QString svg = dir.filePath(QStringLiteral("t.svg"));
    const QString report = dir.filePath(QStringLiteral("t.json"));
    const QString projectFile = dir.filePath(QStringLiteral("t.callipack"));
    const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), container, QStringLiteral("--text-file"), textFile,
                       QStringLiteral("--case-policy"), QStringLiteral("as-typed"), QStringLiteral("--judge"), QStringLiteral("none"),
                       QStringLiteral("--out"), svg, QStringLiteral("--report"), report, QStringLiteral("--project"), projectFile});
    QVERIFY2(r.exitCode == 0, r.err.constData());

    // Glyphs in text order with their word and line, their centres read as lines of text.
    const QString svgText = QString::fromUtf8(readFile(svg));
    struct G { QString letter; int word, line; QRectF box; };
    QVector<G> glyphs;
    const QRegularExpression attributes(QStringLiteral("class=\"glyph\"[^>]*data-letter=\"([^\"]+)\" data-word=\"(\\d+)\" data-line=\"(\\d+)\""));
    for (const QRegularExpressionMatch &m : attributes.globalMatch(svgText))
        glyphs.append({m.captured(1), m.captured(2).toInt(), m.captured(3).toInt(), QRectF()});
    QString error;
    const std::optional<model::ProjectData> project = io::loadProject(projectFile, &error);
    QVERIFY2(project, qPrintable(error));
    QCOMPARE(project->glyphs.size(), glyphs.size());
    for (const model::WarpedGlyph &g : project->glyphs)
        glyphs[g.letter].box = g.outline.boundingRect();
    QCOMPARE(glyphs.size(), 9);
    QString letters;
    for (const G &g : glyphs)
        letters += g.letter + QString::number(g.word) + QString::number(g.line);
    QCOMPARE(letters, QString::fromUtf8("G00o00n10o10w10C21a21f21é21"));
    for (int i = 0; i + 1 < glyphs.size(); ++i) {
        const QPointF a = glyphs[i].box.center(), b = glyphs[i + 1].box.center();
        if (glyphs[i].line == glyphs[i + 1].line) {
            // Along the line (within a glyph's height: an x-height glyph may sit high or low in
            // its subregion, a known gap in docs/placement.md "Texts").
            QVERIFY2(b.x() > a.x(), qPrintable(QStringLiteral("glyph %1 is not right of glyph %2").arg(i + 1).arg(i)));
            QVERIFY(std::abs(b.y() - a.y()) < std::max(glyphs[i].box.height(), glyphs[i + 1].box.height()));
        } else {
            QVERIFY2(b.y() > a.y() + 0.35 * glyphs[i].box.height(), "the second line is not below the first");
            QVERIFY(b.x() < a.x());
        }
    }
    // A visible space between "Go" and "now": wider than the gaps inside the words.
    const double between = glyphs[2].box.left() - glyphs[1].box.right();
    const double inside = std::max(glyphs[1].box.left() - glyphs[0].box.right(), glyphs[3].box.left() - glyphs[2].box.right());
    QVERIFY2(between > inside, qPrintable(QStringLiteral("word gap %1 px, letter gap %2 px").arg(between).arg(inside)));

    const QJsonObject rep = QJsonDocument::fromJson(readFile(report)).object();
    QCOMPARE(rep.value(QStringLiteral("text")).toString(), QString::fromUtf8("Go now\nCafé"));
    QCOMPARE(rep.value(QStringLiteral("casePolicy")).toString(), QStringLiteral("as-typed"));
    const QJsonArray words = rep.value(QStringLiteral("words")).toArray();
    QCOMPARE(words.size(), 3);
    QCOMPARE(words[1].toObject().value(QStringLiteral("text")).toString(), QStringLiteral("now"));
    QCOMPARE(words[1].toObject().value(QStringLiteral("letters")).toArray(), (QJsonArray{2, 3, 4}));
    const QJsonArray lines = rep.value(QStringLiteral("lines")).toArray();
    QCOMPARE(lines.size(), 2);
    QCOMPARE(lines[0].toObject().value(QStringLiteral("text")).toString(), QStringLiteral("Go now"));
    QCOMPARE(lines[1].toObject().value(QStringLiteral("words")).toArray(), (QJsonArray{2}));
    // As typed: the glyphs drawn are the letters typed.
    for (const QJsonValue &g : rep.value(QStringLiteral("glyphs")).toArray())
        QCOMPARE(g.toObject().value(QStringLiteral("glyph")).toString(), g.toObject().value(QStringLiteral("letter")).toString());
}

void tst_Cli::packWordRegions()
{
    // Issue 14, item 3 (Fig. 17b): "cry" gets the right part of the figure, "laugh" the rest;
    // every glyph's ink lies in its part. Bad regions are refused with a clear message.
    QTemporaryDir dir;
    const QString container = wideContainer(dir);
    const QString constraints = writeFile(dir.filePath(QStringLiteral("c.json")),
                                          R"([{"kind": "words", "words": [1], "points": [190, 0, 360, 0, 360, 240, 190, 240]}])");
    const QString project = dir.filePath(QStringLiteral("p.callipack"));
    const QString svg = dir.filePath(QStringLiteral("p.svg"));
    Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), container, QStringLiteral("--text"), QStringLiteral("laugh cry"),
                 QStringLiteral("--constraints"), constraints, QStringLiteral("--judge"), QStringLiteral("none"),
                 QStringLiteral("--out"), svg, QStringLiteral("--project"), project});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QString error;
    const std::optional<model::ProjectData> data = io::loadProject(project, &error);
    QVERIFY2(data, qPrintable(error));
    QCOMPARE(data->glyphs.size(), 8);
    QCOMPARE(data->constraints.size(), 1);
    QCOMPARE(data->constraints[0].kind, model::ConstraintCurve::Kind::WordRegion);
    QCOMPARE(data->constraints[0].words, QVector<int>{1});
    QPainterPath region;
    region.addRect(QRectF(190, 0, 170, 240));
    for (const model::WarpedGlyph &g : data->glyphs) {
        const bool cry = data->letters[g.letter].word == 1;
        const QPainterPath stray = cry ? g.outline.subtracted(region) : g.outline.intersected(region);
        const QRectF box = stray.boundingRect();
        QVERIFY2(box.width() * box.height() < 1.0,
                 qPrintable(QStringLiteral("letter %1 has ink %2 its word's part").arg(g.letter).arg(cry ? QStringLiteral("outside") : QStringLiteral("inside"))));
    }

    // Refused: a word the text does not have, overlapping regions, a region off the container.
    const struct {
        const char *json;
        const char *message;
    } bad[] = {
        {R"([{"kind": "words", "words": [2], "points": [190, 0, 360, 0, 360, 240]}])", "word region 1 names word 2, but the text has 2 words"},
        {R"([{"kind": "words", "words": [0], "points": [0, 0, 200, 0, 200, 240]}, {"kind": "words", "words": [1], "points": [150, 0, 360, 0, 360, 240]}])", "word regions 1 and 2 overlap"},
        {R"([{"kind": "words", "words": [1], "points": [400, 400, 500, 400, 500, 500]}])", "word region 1 lies outside the container"},
        {R"([{"kind": "words", "words": [], "points": [0, 0, 10, 0, 10, 10]}])", "names no word"},
        {R"([{"kind": "words", "words": [0, 0], "points": [0, 0, 10, 0, 10, 10]}])", "word 0 appears twice"},
    };
    for (const auto &b : bad) {
        const QString out = dir.filePath(QStringLiteral("bad.svg"));
        r = cli({QStringLiteral("pack"), QStringLiteral("--container"), container, QStringLiteral("--text"), QStringLiteral("laugh cry"),
                 QStringLiteral("--constraints"), writeFile(dir.filePath(QStringLiteral("bad.json")), b.json),
                 QStringLiteral("--judge"), QStringLiteral("none"), QStringLiteral("--out"), out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(b.message), r.err.constData());
        QVERIFY(!QFile::exists(out));
    }
}

void tst_Cli::perWordCaseKeepsWordsInOneCase()
{
    // Issue 14, item 4: by default (per text since 2026-12-25, one case per word before) each
    // word takes one case — "GI" typed in capitals stays an acronym, "cow" is all lower or all
    // upper, never mixed.
    QTemporaryDir dir;
    const QString report = dir.filePath(QStringLiteral("r.json"));
    const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"),
                       QStringLiteral("GI cow 7"), QStringLiteral("--judge"), QStringLiteral("none"), QStringLiteral("--out"),
                       dir.filePath(QStringLiteral("o.svg")), QStringLiteral("--report"), report});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject rep = QJsonDocument::fromJson(readFile(report)).object();
    QCOMPARE(rep.value(QStringLiteral("casePolicy")).toString(), QStringLiteral("per-text"));
    QString drawn;
    QSet<QString> cowCases;
    for (const QJsonValue &g : rep.value(QStringLiteral("glyphs")).toArray()) {
        const QJsonObject o = g.toObject();
        drawn += o.value(QStringLiteral("glyph")).toString();
        if (o.value(QStringLiteral("word")).toInt() == 1)
            cowCases.insert(o.value(QStringLiteral("case")).toString());
    }
    QVERIFY2(drawn.startsWith(QStringLiteral("GI")), qPrintable(drawn));
    QCOMPARE(cowCases.size(), 1);
    QVERIFY(drawn.endsWith(QLatin1Char('7')));

    // A word typed as a name keeps its capital: "Da Vinci Code" is set with capital D, V and C
    // (or a word in capitals), never "da vinci code" — which the cattle (tests/data) got before,
    // the lower-case glyphs costing less.
    const Run names = cli({QStringLiteral("pack"), QStringLiteral("--container"),
                           QStringLiteral(CALLIPACK_TEST_DATA "/silhouettes/cattle-2.png"), QStringLiteral("--text"),
                           QStringLiteral("Da Vinci Code"), QStringLiteral("--judge"), QStringLiteral("none"),
                           QStringLiteral("--out"), dir.filePath(QStringLiteral("n.svg")), QStringLiteral("--report"), report});
    QVERIFY2(names.exitCode == 0, names.err.constData());
    QMap<int, QString> words;
    for (const QJsonValue &g : QJsonDocument::fromJson(readFile(report)).object().value(QStringLiteral("glyphs")).toArray())
        words[g.toObject().value(QStringLiteral("word")).toInt()] += g.toObject().value(QStringLiteral("glyph")).toString();
    QCOMPARE(words.size(), 3);
    for (const QString &word : std::as_const(words)) {
        QVERIFY2(word.at(0).isUpper(), qPrintable(word));
        QVERIFY2(word.mid(1) == word.mid(1).toLower() || word == word.toUpper(), qPrintable(word)); // as typed, or capitals
    }
}

void tst_Cli::perTextCaseSetsTheTextOneWay()
{
    // The per-text policy: the whole text in lower case (a name as typed, an acronym in
    // capitals) or the whole text in capitals. In the guitar the poem came out "the sun IS WARM /
    // the WIND is cold / WE walk on home" one case per word — a ransom note.
    QTemporaryDir dir;
    const QString report = dir.filePath(QStringLiteral("r.json"));
    auto wordsOf = [&](const QString &text, const QString &policy) {
        const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"),
                           QStringLiteral(CALLIPACK_TEST_DATA "/silhouettes/guitar-1.png"), QStringLiteral("--text"), text,
                           QStringLiteral("--case-policy"), policy, QStringLiteral("--judge"), QStringLiteral("none"),
                           QStringLiteral("--out"), dir.filePath(QStringLiteral("o.svg")), QStringLiteral("--report"), report});
        QMap<int, QString> words;
        if (r.exitCode != 0) {
            qWarning("%s", r.err.constData());
            return words;
        }
        const QJsonObject rep = QJsonDocument::fromJson(readFile(report)).object();
        if (rep.value(QStringLiteral("casePolicy")).toString() != policy)
            return QMap<int, QString>();
        for (const QJsonValue &g : rep.value(QStringLiteral("glyphs")).toArray())
            words[g.toObject().value(QStringLiteral("word")).toInt()] += g.toObject().value(QStringLiteral("glyph")).toString();
        return words;
    };
    const QString poem = QStringLiteral("the sun is warm\nthe wind is cold\nwe walk on home");
    const QMap<int, QString> perWord = wordsOf(poem, QStringLiteral("per-word"));
    QCOMPARE(perWord.size(), 12);
    int capitalWords = 0;
    for (const QString &w : perWord)
        capitalWords += w == w.toUpper() ? 1 : 0;
    QVERIFY2(capitalWords > 0 && capitalWords < perWord.size(), "the guitar's poem is in mixed case per word");
    const QMap<int, QString> perText = wordsOf(poem, QStringLiteral("per-text"));
    QCOMPARE(perText.size(), 12);
    const bool capitals = perText.first() == perText.first().toUpper();
    for (const QString &w : perText)
        QVERIFY2(w == (capitals ? w.toUpper() : w.toLower()), qPrintable(QStringList(perText.values()).join(QLatin1Char(' '))));

    // Names and acronyms keep their capitals in the lower-case form.
    const QMap<int, QString> named = wordsOf(QStringLiteral("GI Mona code"), QStringLiteral("per-text"));
    QCOMPARE(named.size(), 3);
    QCOMPARE(named.value(0), QStringLiteral("GI"));
    const bool allCapitals = named.value(1) == QStringLiteral("MONA");
    QVERIFY2(allCapitals ? named.value(2) == QStringLiteral("CODE")
                         : named.value(1) == QStringLiteral("Mona") && named.value(2) == QStringLiteral("code"),
             qPrintable(QStringList(named.values()).join(QLatin1Char(' '))));
}

void tst_Cli::wordsStandOnOneBaseline()
{
    // Issue 14: in the bell (tests/data/silhouettes) "Mona Lisa" gets tall subregions in which
    // the upright glyphs have room; the glyphs of a word come to one baseline as far as their
    // subregions allow. None of these letters has a descender, so a baseline is a glyph's foot.
    // Without the alignment the glyphs stand wherever their subregions let them grow largest,
    // up to two letter heights apart, and "Lisa" is ragged. (The teddy was this test's shape
    // until its "Mona" went on two lines, 2026-12-24: docs/placement.md, Narrow shapes.)
    QTemporaryDir dir;
    auto feet = [&](const QStringList &extra, QVector<QRectF> *boxes) {
        QString error;
        const std::optional<model::ProjectData> project = packed(dir, QStringLiteral("bell-2.png"), QStringLiteral("Mona Lisa"), extra, &error);
        QVERIFY2(project, qPrintable(error));
        QCOMPARE(project->glyphs.size(), 8);
        *boxes = glyphBoxes(*project);
    };
    // The steps between neighbours' feet within a word, in their mean height: the largest and
    // the mean.
    auto steps = [](const QVector<QRectF> &b) {
        double worst = 0.0, sum = 0.0;
        int count = 0;
        for (int i = 0; i + 1 < b.size(); ++i) {
            if (i == 3)
                continue; // "a" → "L" is the line break
            const double step = std::abs(b[i + 1].bottom() - b[i].bottom()) / (0.5 * (b[i].height() + b[i + 1].height()));
            worst = std::max(worst, step);
            sum += step;
            ++count;
        }
        return std::make_pair(worst, sum / count);
    };
    QVector<QRectF> aligned, free;
    feet({}, &aligned);
    feet({QStringLiteral("--no-baseline-alignment")}, &free);
    const auto [freeWorst, freeMean] = steps(free);
    const auto [alignedWorst, alignedMean] = steps(aligned);
    const QString figures = QStringLiteral("largest step %1 → %2, mean %3 → %4").arg(freeWorst).arg(alignedWorst).arg(freeMean).arg(alignedMean);
    qInfo("%s", qPrintable(figures));
    QVERIFY2(freeWorst > 1.0, qPrintable(figures));
    // The words come to their baselines as far as 0.85 of each glyph's size allows.
    QVERIFY2(alignedWorst < 0.8 * freeWorst, qPrintable(figures));
    QVERIFY2(alignedMean < 0.8 * freeMean, qPrintable(figures));
    for (int i = 4; i < 7; ++i)
        QVERIFY2(std::abs(aligned[i + 1].bottom() - aligned[i].bottom()) < 0.3 * aligned[i + 1].height(),
                 qPrintable(QStringLiteral("letters %1 and %2 of \"Mona Lisa\" stand %3 px apart").arg(i).arg(i + 1).arg(aligned[i + 1].bottom() - aligned[i].bottom())));
    // Nothing left its subregion or shrank below 0.85 of its size.
    for (int i = 0; i < 8; ++i)
        QVERIFY(aligned[i].height() >= 0.85 * free[i].height() - 0.5);
}

void tst_Cli::wordsOnALineKeepAVisibleGap()
{
    // Issue 14: "like a bird" in the heart (tests/data) sets "like a" on the first line; the gap
    // between "e" and "a" is measured against the glyphs' size, not the seeds' smaller letters,
    // so it stays visible (it was 11 px between glyphs 106 px tall: "likea").
    QTemporaryDir dir;
    const QString projectFile = dir.filePath(QStringLiteral("g.callipack"));
    const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), QStringLiteral(CALLIPACK_TEST_DATA "/silhouettes/Heart-1.png"),
                       QStringLiteral("--text"), QStringLiteral("like a bird"), QStringLiteral("--judge"), QStringLiteral("none"),
                       QStringLiteral("--out"), dir.filePath(QStringLiteral("g.svg")), QStringLiteral("--project"), projectFile});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QString error;
    const std::optional<model::ProjectData> project = io::loadProject(projectFile, &error);
    QVERIFY2(project, qPrintable(error));
    QCOMPARE(project->glyphs.size(), 9);
    QRectF box[9];
    for (const model::WarpedGlyph &g : project->glyphs)
        box[g.letter] = g.outline.boundingRect();
    const QRectF e = box[3], a = box[4];
    QVERIFY2(std::abs(e.center().y() - a.center().y()) < 0.5 * e.height(), "\"e\" and \"a\" are not on one line");
    const double gap = a.left() - e.right(), height = 0.5 * (e.height() + a.height());
    QVERIFY2(gap >= 0.25 * height, qPrintable(QStringLiteral("gap %1 px between glyphs %2 px tall").arg(gap).arg(height)));
}

void tst_Cli::aLetterNoTypefaceHasIsDrawnInOneThatHasIt()
{
    // Font fallback (issue 14, item 5): "go 鳥" with the default (Latin) typefaces was refused
    // ("none of the families … has a glyph for '鳥'; the installed family 'WenQuanYi Micro Hei'
    // has it: add it"). Now the bird is drawn in that family, said in a note, and the Latin
    // letters keep the candidate typefaces.
    QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("bird.svg"));
    const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), QStringLiteral(CALLIPACK_TEST_DATA "/silhouettes/Heart-1.png"),
                       QStringLiteral("--text"), QStringLiteral("go 鳥"), QStringLiteral("--judge"), QStringLiteral("none"),
                       QStringLiteral("--out"), svg});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("U+9CE5) is in none of the candidate typefaces; it is drawn in WenQuanYi Micro Hei"), r.err.constData());
    QFile file(svg);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    QMap<QString, QString> fonts;
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.attributes().hasAttribute(QStringLiteral("data-font")))
            fonts.insert(xml.attributes().value(QStringLiteral("data-letter")).toString(),
                         xml.attributes().value(QStringLiteral("data-font")).toString());
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(fonts.size(), 3);
    QCOMPARE(fonts.value(QStringLiteral("鳥")), QStringLiteral("WenQuanYi Micro Hei"));
    for (const QString &latin : {QStringLiteral("g"), QStringLiteral("o")})
        QVERIFY2(model::defaultTypefaces().contains(fonts.value(latin)), qPrintable(fonts.value(latin)));
}

void tst_Cli::columnsAndRightToLeft()
{
    // Issue 14, scripts: "鳥鳥鳥 山水花" with --columns runs down the heart (tests/data) in
    // columns, the first on the right; in rows (the default) it runs left to right (a CJK line
    // or column may break between any two of its characters, so a word may go on in the next).
    // An Arabic text runs right to left and its letters are drawn in their contextual forms.
    QTemporaryDir dir;
    const QString container = QStringLiteral(CALLIPACK_TEST_DATA "/silhouettes/Heart-1.png");
    auto seeds = [&](const QString &text, const QString &font, const QStringList &extra, model::ProjectData *out) {
        const QString projectFile = dir.filePath(QStringLiteral("s.callipack"));
        QFile::remove(projectFile);
        const Run r = cli(QStringList{QStringLiteral("pack"), QStringLiteral("--container"), container, QStringLiteral("--text"), text,
                                      QStringLiteral("--fonts"), font, QStringLiteral("--judge"), QStringLiteral("none"),
                                      QStringLiteral("--out"), dir.filePath(QStringLiteral("s.svg")),
                                      QStringLiteral("--project"), projectFile} + extra);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QString error;
        const std::optional<model::ProjectData> project = io::loadProject(projectFile, &error);
        QVERIFY2(project, qPrintable(error));
        *out = *project;
    };
    const QString cjk = QStringLiteral("鳥鳥鳥 山水花"), cjkFont = QStringLiteral("WenQuanYi Micro Hei");
    model::ProjectData columns, rows;
    seeds(cjk, cjkFont, {QStringLiteral("--columns")}, &columns);
    seeds(cjk, cjkFont, {}, &rows);
    QCOMPARE(columns.textFlow, model::TextFlow::Columns);
    QCOMPARE(rows.textFlow, model::TextFlow::Rows);
    QCOMPARE(columns.glyphs.size(), 6);
    auto at = [](const model::ProjectData &d, int i) { return d.letters[i].seed.position; };
    int columnsStarted = 0;
    for (int i = 0; i + 1 < 6; ++i) {
        // Down the column (further down than sideways), or on to the next column on the left
        // (further left than down).
        const QPointF c = at(columns, i + 1) - at(columns, i);
        const bool down = c.y() > std::abs(c.x()), next = -c.x() > c.y();
        QVERIFY2(down || next, qPrintable(QStringLiteral("letter %1 in columns").arg(i + 1)));
        columnsStarted += next;
        // In rows: on to the right (further than up or down), or back to a line below on the left.
        const QPointF r = at(rows, i + 1) - at(rows, i);
        QVERIFY2(r.x() > std::abs(r.y()) || (r.y() > 0 && r.x() < 0), qPrintable(QStringLiteral("letter %1 in rows").arg(i + 1)));
    }
    QVERIFY(columnsStarted >= 1);
    QVERIFY2(at(columns, 0).x() > at(columns, 5).x(), "the first column is on the right");


    // Arabic: right to left on each line, and "س" (initial form, joined to the "ل" after it) is not
    // drawn as the isolated letter: its unwarped shape is narrower.
    model::ProjectData arabic;
    seeds(QStringLiteral("سلام"), QStringLiteral("DejaVu Sans"), {}, &arabic);
    QCOMPARE(arabic.glyphs.size(), 4);
    for (int i = 0; i < 3; ++i)
        if (std::abs(at(arabic, i + 1).y() - at(arabic, i).y()) < 20)
            QVERIFY2(at(arabic, i + 1).x() < at(arabic, i).x(), qPrintable(QStringLiteral("letter %1 is not left of letter %2").arg(i + 1).arg(i)));
    geometry::GlyphProvider glyphs;
    const std::optional<geometry::LetterShape> initial =
        geometry::letterShape(arabic.letters, 0, {QStringLiteral("DejaVu Sans")}, glyphs, nullptr);
    const std::optional<geometry::GlyphOutline> isolated = glyphs.outline(QStringLiteral("DejaVu Sans"), U'\u0633');
    QVERIFY(initial && isolated);
    QVERIFY(initial->path.boundingRect().width() < 0.9 * isolated->path.boundingRect().width());
}

void tst_Cli::aNumberInAHebrewLineReadsLeftToRight()
{
    // Issue 14, mixed directions (UAX #9): in "שנת 2007" ("the year 2007") the Hebrew word runs
    // right to left and the number left to right, "2007" not "7002"; before, the whole text took
    // the Hebrew direction.
    QTemporaryDir dir;
    QString error;
    const std::optional<model::ProjectData> project =
        packed(dir, QStringLiteral("cattle-1.png"), QStringLiteral("\u05e9\u05e0\u05ea 2007"),
               {QStringLiteral("--fonts"), QStringLiteral("DejaVu Sans:bold")}, &error);
    QVERIFY2(project, qPrintable(error));
    QCOMPARE(project->glyphs.size(), 7);
    // Each glyph's centre; steps between letters on about one line go the way they are read.
    const QVector<QRectF> box = glyphBoxes(*project);
    QVector<QPointF> centre(7);
    QVector<double> height(7);
    for (int i = 0; i < 7; ++i) {
        centre[i] = box[i].center();
        height[i] = box[i].height();
    }
    int steps = 0;
    for (int i = 0; i + 1 < 7; ++i) {
        if (std::abs(centre[i + 1].y() - centre[i].y()) > 0.5 * std::max(height[i], height[i + 1]))
            continue; // a new line
        const bool hebrew = i + 1 <= 2, digits = i >= 3;
        if (!hebrew && !digits)
            continue; // from the word to the number: where the number starts depends on its line
        ++steps;
        if (hebrew)
            QVERIFY2(centre[i + 1].x() < centre[i].x(), qPrintable(QStringLiteral("letter %1 is not left of letter %2").arg(i + 1).arg(i)));
        else
            QVERIFY2(centre[i + 1].x() > centre[i].x(), qPrintable(QStringLiteral("digit %1 is not right of digit %2").arg(i + 1).arg(i)));
    }
    QVERIFY2(steps >= 4, "the word and the number each run along a line");
}

void tst_Cli::aNarrowShapeTakesMoreLinesThanSqueezedOnes()
{
    // Issue 14: a letter cannot be squeezed, only made smaller, so a setting whose letters are
    // squeezed to a fraction of their width at the band's height is the wrong size. In the bell
    // (tests/data) "Mona Lisa" was set in two bands with "Mona" squeezed into the narrow top
    // and scrambled ("On M a"); now each word runs along one line, left to right.
    QTemporaryDir dir;
    QString error;
    const std::optional<model::ProjectData> project =
        packed(dir, QStringLiteral("bell-2.png"), QStringLiteral("Mona Lisa"), {}, &error);
    QVERIFY2(project, qPrintable(error));
    QCOMPARE(project->glyphs.size(), 8);
    const QVector<QRectF> box = glyphBoxes(*project);
    for (int i = 0; i + 1 < 8; ++i) {
        if (project->letters[i].word != project->letters[i + 1].word)
            continue;
        const double h = 0.5 * (box[i].height() + box[i + 1].height());
        QVERIFY2(std::abs(box[i + 1].center().y() - box[i].center().y()) < 0.5 * h,
                 qPrintable(QStringLiteral("letter %1 is not on the line of letter %2").arg(i + 1).arg(i)));
        QVERIFY2(box[i + 1].center().x() > box[i].center().x(),
                 qPrintable(QStringLiteral("letter %1 is not right of letter %2").arg(i + 1).arg(i)));
    }
}

void tst_Cli::aJapaneseLineNeverStartsWithAStopOrAClosingBracket()
{
    // Issue 14, kinsoku: a Japanese text has no spaces, and its lines may break between most of
    // its characters (Unicode's line-breaking rules, TextLayout::breakable) but never before
    // 」、。 nor after 「. In the shoe (tests/data) the setting used to start its second line
    // with 」; now every such letter stands on the line of the letter before it.
    QTemporaryDir dir;
    QString error;
    const QString text = QStringLiteral("「春の海」ひねもす、のたりのたりかな。");
    const std::optional<model::ProjectData> project =
        packed(dir, QStringLiteral("shoe-2.png"), text, {QStringLiteral("--fonts"), QStringLiteral("WenQuanYi Micro Hei")}, &error);
    QVERIFY2(project, qPrintable(error));
    const int n = int(project->letters.size());
    QCOMPARE(n, int(text.size()));
    const QVector<QRectF> box = glyphBoxes(*project);
    auto sameLine = [&](int a, int b) { // letter b follows letter a on its line
        const double h = std::max(box[a].height(), box[b].height());
        return std::abs(box[b].center().y() - box[a].center().y()) < 0.5 * h && box[b].center().x() > box[a].center().x();
    };
    const QString noStart = QStringLiteral("」、。"), noEnd = QStringLiteral("「");
    int checked = 0;
    for (int i = 0; i < n; ++i) {
        const QChar c(char16_t(project->letters[i].character));
        if (i > 0 && noStart.contains(c)) {
            QVERIFY2(sameLine(i - 1, i), qPrintable(QStringLiteral("letter %1 %2 starts a line").arg(i).arg(c)));
            ++checked;
        }
        if (i + 1 < n && noEnd.contains(c)) {
            QVERIFY2(sameLine(i, i + 1), qPrintable(QStringLiteral("letter %1 %2 ends a line").arg(i).arg(c)));
            ++checked;
        }
    }
    QCOMPARE(checked, 4);
}

void tst_Cli::punctuationIsDrawnAtTheSizeOfTheText()
{
    // Issue 14: a comma or a stop is a letter with a subregion of its own, and the warp grew it
    // to fill it: 、 as a stroke as tall as the letters, 。 as a ring larger than them, "," as a
    // blot. Now each mark is drawn unwarped at the size of the letters beside it, at the foot of
    // its line, as a typesetter sets it.
    for (const auto &[text, font, marks] : {std::tuple{QStringLiteral("「春の海」ひねもす、のたりのたりかな。"), QStringLiteral("WenQuanYi Micro Hei"), QStringLiteral("、。")},
                                            std::tuple{QStringLiteral("Hello, world."), QStringLiteral("URW Bookman"), QStringLiteral(",.")}}) {
        QTemporaryDir dir;
        QString error;
        const std::optional<model::ProjectData> project =
            packed(dir, QStringLiteral("shoe-2.png"), text, {QStringLiteral("--fonts"), font}, &error);
        QVERIFY2(project, qPrintable(error));
        const QVector<QRectF> box = glyphBoxes(*project);
        std::vector<double> heights;
        for (int i = 0; i < project->letters.size(); ++i)
            if (!QChar::isPunct(project->letters[i].character) && !box[i].isEmpty())
                heights.push_back(box[i].height());
        QVERIFY(heights.size() >= 8);
        std::sort(heights.begin(), heights.end());
        const double letterHeight = heights[heights.size() / 2];
        int checked = 0;
        for (int i = 1; i < project->letters.size(); ++i) {
            const QChar c(char16_t(project->letters[i].character));
            if (!marks.contains(c))
                continue;
            QVERIFY2(!box[i].isEmpty(), qPrintable(QStringLiteral("%1 has no glyph").arg(c)));
            QVERIFY2(box[i].height() < 0.5 * letterHeight,
                     qPrintable(QStringLiteral("%1 is %2 px tall, the letters %3 px").arg(c).arg(box[i].height()).arg(letterHeight)));
            QVERIFY2(box[i].center().y() > box[i - 1].center().y(),
                     qPrintable(QStringLiteral("%1 stands higher than the letter before it").arg(c)));
            ++checked;
        }
        QCOMPARE(checked, 2);
    }
}

void tst_Cli::aLetterThatDroppedOutOfItsLineRejoinsIt()
{
    // Issue 14, baselines: in the tree (tests/data) the "o" of "world" got the trunk with its
    // place on the second line, and its glyph, largest in the trunk, stood two lines below its
    // word ("w rld! / o"). A glyph that far from its line's baseline may now shrink to half its
    // size to stand on it.
    QTemporaryDir dir;
    QString error;
    const std::optional<model::ProjectData> project =
        packed(dir, QStringLiteral("tree-1.png"), QStringLiteral("Hello, world!"), {}, &error);
    QVERIFY2(project, qPrintable(error));
    const QVector<QRectF> box = glyphBoxes(*project);
    QCOMPARE(project->letters[7].character, U'o');
    for (const int neighbour : {6, 8}) {
        const double h = std::max(box[7].height(), box[neighbour].height());
        QVERIFY2(std::abs(box[7].bottom() - box[neighbour].bottom()) < 0.5 * h,
                 qPrintable(QStringLiteral("the o stands %1 px below letter %2, whose height is %3 px")
                                .arg(box[7].bottom() - box[neighbour].bottom()).arg(neighbour).arg(h)));
    }
}

void tst_Cli::unmatchedLetterIsLeftOutOrFailsStrict()
{
    // Issue 15, partial results: a letter seeded into a speck of the container gets a subregion
    // too small to warp into. pack leaves it out with a warning naming it and a report row, and
    // packs the others; --strict fails instead and writes nothing.
    QTemporaryDir dir;
    QImage img(240, 120, QImage::Format_RGB32);
    img.fill(Qt::white);
    {
        QPainter p(&img);
        p.setPen(Qt::NoPen);
        p.setBrush(Qt::black);
        p.drawEllipse(QRect(10, 10, 160, 100));
        p.fillRect(QRect(220, 60, 2, 2), Qt::black);
    }
    const QString container = dir.filePath(QStringLiteral("speck.png"));
    QVERIFY(img.save(container));
    const QString seeds = writeFile(dir.filePath(QStringLiteral("seeds.json")),
                                    R"([{"x": 50, "y": 60}, {"x": 221, "y": 61}, {"x": 120, "y": 60}])");
    const QString svg = dir.filePath(QStringLiteral("p.svg"));
    const QString report = dir.filePath(QStringLiteral("r.json"));
    const QStringList args{QStringLiteral("pack"), QStringLiteral("--container"), container, QStringLiteral("--text"), QStringLiteral("abc"),
                           QStringLiteral("--seeds"), seeds, QStringLiteral("--out"), svg, QStringLiteral("--report"), report};

    const Run strict = cli(args + QStringList{QStringLiteral("--strict")});
    QCOMPARE(strict.exitCode, 1);
    QVERIFY2(strict.err.contains("letter 1 'b'") && strict.err.contains("too small"), strict.err.constData());
    QVERIFY(!QFile::exists(svg));
    QVERIFY(!QFile::exists(report));

    const Run r = cli(args);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("warning: letter 1 'b'") && r.err.contains("leaves it out"), r.err.constData());
    const QJsonObject rep = QJsonDocument::fromJson(readFile(report)).object();
    const QJsonArray unmatched = rep.value(QStringLiteral("unmatched")).toArray();
    QCOMPARE(unmatched.size(), 1);
    QCOMPARE(unmatched.first().toObject().value(QStringLiteral("index")).toInt(), 1);
    QCOMPARE(unmatched.first().toObject().value(QStringLiteral("letter")).toString(), QStringLiteral("b"));
    QVERIFY(!unmatched.first().toObject().value(QStringLiteral("remedy")).toString().isEmpty());
    QStringList drawn;
    for (const QJsonValue &g : rep.value(QStringLiteral("glyphs")).toArray())
        drawn << g.toObject().value(QStringLiteral("letter")).toString();
    QCOMPARE(drawn, (QStringList{QStringLiteral("a"), QStringLiteral("c")}));
    const QByteArray svgBytes = readFile(svg);
    QVERIFY(svgBytes.contains("data-letter=\"a\""));
    QVERIFY(svgBytes.contains("data-letter=\"c\""));
    QVERIFY(!svgBytes.contains("data-letter=\"b\""));
}

void tst_Cli::runRerunsTheRemainingStages()
{
    // Issue 15, CLI parity: `run` warps and matches a saved project again keeping a hand-edited
    // glyph, refuses to subdivide over it unless told, and keeps the parameters it was given.
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("p.callipack"));
    const Run packed = cli({QStringLiteral("pack"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("Ox"),
                            QStringLiteral("--judge"), QStringLiteral("none"), QStringLiteral("--out"), dir.filePath(QStringLiteral("p.svg")),
                            QStringLiteral("--project"), project});
    QVERIFY2(packed.exitCode == 0, packed.err.constData());
    QString error;
    std::optional<callipack::model::ProjectData> data = callipack::io::loadProject(project, &error);
    QVERIFY2(data && data->glyphs.size() == 2, qPrintable(error));
    QPainterPath edited;
    edited.addRect(30, 30, 12, 14); // the designer's "O": a box, as unlike a warp as can be
    data->glyphs[0].outline = edited;
    data->glyphs[0].handEdited = true;
    QVERIFY2(callipack::io::saveProject(*data, project, &error), qPrintable(error));
    const QByteArray before = readFile(project);

    const QString warped = dir.filePath(QStringLiteral("w.callipack"));
    const Run w = cli({QStringLiteral("run"), project, QStringLiteral("--from"), QStringLiteral("warp"), QStringLiteral("--out"),
                       dir.filePath(QStringLiteral("w.svg")), QStringLiteral("--project"), warped});
    QVERIFY2(w.exitCode == 0, w.err.constData());
    QVERIFY2(w.err.contains("kept the hand-edited or locked glyphs of letter 0 'O'"), w.err.constData());
    const std::optional<callipack::model::ProjectData> afterWarp = callipack::io::loadProject(warped, &error);
    QVERIFY2(afterWarp && afterWarp->glyphs.size() == 2, qPrintable(error));
    QVERIFY(afterWarp->glyphs[0].handEdited);
    QCOMPARE(afterWarp->glyphs[0].outline.boundingRect(), edited.boundingRect());
    QCOMPARE(afterWarp->glyphs[1].letter, 1);
    QVERIFY(!afterWarp->glyphs[1].outline.isEmpty());
    QVERIFY(readFile(dir.filePath(QStringLiteral("w.svg"))).contains("data-letter=\"x\"")
            || readFile(dir.filePath(QStringLiteral("w.svg"))).contains("data-letter=\"X\""));

    // Subdividing would throw the edit away: refused, nothing written, the project unchanged.
    const QString out = dir.filePath(QStringLiteral("s.svg"));
    const Run refused = cli({QStringLiteral("run"), project, QStringLiteral("--from"), QStringLiteral("subdivide"), QStringLiteral("--out"), out,
                             QStringLiteral("--project"), project});
    QCOMPARE(refused.exitCode, 1);
    QVERIFY2(refused.err.contains("edited by hand") && refused.err.contains("--discard-edits"), refused.err.constData());
    QVERIFY(!QFile::exists(out));
    QCOMPARE(readFile(project), before);

    // --locked keeps them (issue 18): as they are, or re-fitted to the new subregions.
    const QString keptProject = dir.filePath(QStringLiteral("k.callipack"));
    const Run keep = cli({QStringLiteral("run"), project, QStringLiteral("--from"), QStringLiteral("subdivide"), QStringLiteral("--locked"), QStringLiteral("keep"),
                          QStringLiteral("--param"), QStringLiteral("subdivide.iterations=2"), QStringLiteral("--out"), out,
                          QStringLiteral("--project"), keptProject});
    QVERIFY2(keep.exitCode == 0, keep.err.constData());
    QVERIFY2(keep.err.contains("kept the locked glyphs of letter 0 'O'"), keep.err.constData());
    const std::optional<callipack::model::ProjectData> afterKeep = callipack::io::loadProject(keptProject, &error);
    QVERIFY2(afterKeep && afterKeep->glyphs.size() == 2, qPrintable(error));
    QVERIFY(afterKeep->glyphs[0].handEdited);
    QCOMPARE(afterKeep->glyphs[0].outline, edited);
    QVERIFY(!afterKeep->glyphs[1].isLocked()); // matched afresh in its new subregion
    const QString refitProject = dir.filePath(QStringLiteral("f.callipack"));
    const Run refit = cli({QStringLiteral("run"), project, QStringLiteral("--from"), QStringLiteral("subdivide"), QStringLiteral("--place"),
                           QStringLiteral("--locked"), QStringLiteral("refit"), QStringLiteral("--out"), out, QStringLiteral("--project"), refitProject});
    QVERIFY2(refit.exitCode == 0, refit.err.constData());
    const std::optional<callipack::model::ProjectData> afterRefit = callipack::io::loadProject(refitProject, &error);
    QVERIFY2(afterRefit && afterRefit->glyphs.size() == 2, qPrintable(error));
    QVERIFY(afterRefit->glyphs[0].handEdited);
    QCOMPARE(afterRefit->glyphs[0].outline.elementCount(), edited.elementCount()); // the designer's box, carried
    const QPainterPath region0 = afterRefit->subregions[0].letter == 0 ? afterRefit->subregions[0].path : afterRefit->subregions[1].path;
    QVERIFY(callipack::geometry::filledArea(afterRefit->glyphs[0].outline.subtracted(region0))
            <= 0.011 * callipack::geometry::filledArea(afterRefit->glyphs[0].outline) + 1.0);
    const Run badPolicy = cli({QStringLiteral("run"), project, QStringLiteral("--from"), QStringLiteral("subdivide"), QStringLiteral("--locked"),
                               QStringLiteral("maybe"), QStringLiteral("--out"), out});
    QCOMPARE(badPolicy.exitCode, 2);
    QVERIFY2(badPolicy.err.contains("--locked must be keep or refit"), badPolicy.err.constData());
    QCOMPARE(readFile(project), before);

    const QString redone = dir.filePath(QStringLiteral("s.callipack"));
    const Run s = cli({QStringLiteral("run"), project, QStringLiteral("--from"), QStringLiteral("subdivide"), QStringLiteral("--discard-edits"),
                       QStringLiteral("--param"), QStringLiteral("subdivide.iterations=2"), QStringLiteral("--out"), out,
                       QStringLiteral("--project"), redone});
    QVERIFY2(s.exitCode == 0, s.err.constData());
    const std::optional<callipack::model::ProjectData> afterSubdivide = callipack::io::loadProject(redone, &error);
    QVERIFY2(afterSubdivide && afterSubdivide->glyphs.size() == 2, qPrintable(error));
    QVERIFY(!afterSubdivide->glyphs[0].handEdited);
    QCOMPARE(afterSubdivide->stageParameters.value(QStringLiteral("subdivide-levelset")).value(QStringLiteral("iterations")).toInt(), 2);
    QVERIFY(readFile(out).startsWith("<?xml"));
}

void tst_Cli::runRefusesWhatItCannotDo()
{
    // A project missing an earlier stage's result, a stage that does not exist, a parameter for a
    // stage that does not run: a clear error, exit 1 or 2, nothing written.
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("n.callipack"));
    QCOMPARE(cli({QStringLiteral("new"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("ab"),
                  QStringLiteral("--out"), project}).exitCode, 0);
    const QString out = dir.filePath(QStringLiteral("x.svg"));
    struct Case {
        QStringList args;
        int exit;
        const char *message;
    } cases[] = {
        {{QStringLiteral("--from"), QStringLiteral("warp")}, 1, "is not subdivided; run --from subdivide first"},
        {{QStringLiteral("--from"), QStringLiteral("style")}, 2, "--from must be subdivide or warp"},
        {{QStringLiteral("--from"), QStringLiteral("warp"), QStringLiteral("--param"), QStringLiteral("subdivide.iterations=3")}, 2, "does not use"},
        {{QStringLiteral("--from"), QStringLiteral("warp"), QStringLiteral("--place")}, 2, "--place needs --from subdivide"},
        {{QStringLiteral("--from"), QStringLiteral("subdivide"), QStringLiteral("--param"), QStringLiteral("subdivide.iterations=zero")}, 2, "iterations"},
    };
    for (const Case &c : cases) {
        const Run r = cli(QStringList{QStringLiteral("run"), project, QStringLiteral("--out"), out} + c.args);
        QVERIFY2(r.exitCode == c.exit, qPrintable(c.args.join(QLatin1Char(' ')) + QStringLiteral(": ") + QString::fromUtf8(r.err)));
        QVERIFY2(r.err.contains(c.message), r.err.constData());
        QVERIFY(!QFile::exists(out));
    }
    const Run missing = cli({QStringLiteral("run"), dir.filePath(QStringLiteral("none.callipack")), QStringLiteral("--from"), QStringLiteral("warp"),
                             QStringLiteral("--out"), out});
    QCOMPARE(missing.exitCode, 1);
    QVERIFY(!QFile::exists(out));
}

namespace {

/// A packed "Ox" in the disc, saved as dir/p.callipack (its path).
QString packedProject(const QTemporaryDir &dir)
{
    const QString project = dir.filePath(QStringLiteral("p.callipack"));
    const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), discContainer(dir), QStringLiteral("--text"), QStringLiteral("Ox"),
                       QStringLiteral("--judge"), QStringLiteral("none"), QStringLiteral("--out"), dir.filePath(QStringLiteral("p.svg")),
                       QStringLiteral("--project"), project});
    return r.exitCode == 0 ? project : QString();
}

} // namespace

void tst_Cli::setChangesLettersAndParameters()
{
    // Issue 15, CLI parity: a letter's style and its parameters, its guide curves, its glyph's
    // typeface and case among the candidates, and a stage parameter, from one patch file.
    QTemporaryDir dir;
    const QString project = packedProject(dir);
    QVERIFY(!project.isEmpty());
    QString error;
    const std::optional<callipack::model::ProjectData> before = callipack::io::loadProject(project, &error);
    QVERIFY2(before, qPrintable(error));
    const callipack::model::WarpedGlyph &x = before->glyphs[1];
    // Another candidate for the "x": the first of another typeface, in the other case.
    const bool upper = QChar::isUpper(x.chosen.glyph);
    QString family;
    for (const callipack::model::GlyphCandidate &c : x.candidates)
        if (c.fontFamily != x.chosen.fontFamily && family.isEmpty())
            family = c.fontFamily;
    QVERIFY(!family.isEmpty());
    const QString patch = writeFile(dir.filePath(QStringLiteral("patch.json")),
        QStringLiteral(R"({"letters": [{"index": 0, "style": "style-rough", "styleParameters": {"amplitude": 2.5}, "guides": [[20, 20, 60, 40, 90, 30]]},
                                        {"index": 1, "typeface": "%1", "case": "%2", "shift": 7}],
                           "stageParameters": {"subdivide-levelset": {"iterations": 4}}})")
            .arg(family, upper ? QStringLiteral("lower") : QStringLiteral("upper")).toUtf8());
    const QString changed = dir.filePath(QStringLiteral("q.callipack"));
    const Run r = cli({QStringLiteral("set"), project, QStringLiteral("--patch"), patch, QStringLiteral("--out"), changed});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const std::optional<callipack::model::ProjectData> after = callipack::io::loadProject(changed, &error);
    QVERIFY2(after, qPrintable(error));
    QCOMPARE(after->letters[0].style.styleId, QStringLiteral("style-rough"));
    QCOMPARE(after->letters[0].style.parameters.value(QStringLiteral("amplitude")).toDouble(), 2.5);
    QCOMPARE(after->letters[0].style.guideCurves.size(), 1);
    QCOMPARE(after->letters[0].style.guideCurves[0].size(), 3);
    QCOMPARE(after->glyphs[1].chosen.fontFamily, family);
    QCOMPARE(bool(QChar::isUpper(after->glyphs[1].chosen.glyph)), !upper);
    QCOMPARE(after->glyphs[1].chosen.shift, 7); // any correspondence, with its own costs (Fig. 9)
    QVERIFY(after->glyphs[1].outline != x.outline);
    QCOMPARE(after->glyphs[1].candidates, x.candidates);
    QCOMPARE(after->glyphs[0].outline, before->glyphs[0].outline);
    QCOMPARE(after->stageParameters.value(QStringLiteral("subdivide-levelset")).value(QStringLiteral("iterations")).toInt(), 4);
    // The project given is untouched (--out), and render draws the change.
    QCOMPARE(*callipack::io::loadProject(project, &error), *before);
    const Run drawn = cli({QStringLiteral("render"), changed, QStringLiteral("--out"), dir.filePath(QStringLiteral("q.svg"))});
    QVERIFY2(drawn.exitCode == 0, drawn.err.constData());
    const QByteArray drawnSvg = readFile(dir.filePath(QStringLiteral("q.svg")));
    QVERIFY(drawnSvg.startsWith("<?xml") && drawnSvg != readFile(dir.filePath(QStringLiteral("p.svg"))));
}

void tst_Cli::setRefusesABadPatch_data()
{
    QTest::addColumn<QByteArray>("patch");
    QTest::addColumn<QString>("message");
    QTest::newRow("no such letter") << QByteArray(R"({"letters": [{"index": 7}]})") << "there is no letter 7";
    QTest::newRow("no such field") << QByteArray(R"({"letters": [{"index": 1, "colour": "red"}]})") << "no field \"colour\"";
    QTest::newRow("no such top field") << QByteArray(R"({"glyphs": []})") << "no field \"glyphs\"";
    QTest::newRow("no such style") << QByteArray(R"({"letters": [{"index": 0, "style": "style-none"}]})") << "no loaded style 'style-none'";
    QTest::newRow("no such style parameter") << QByteArray(R"({"letters": [{"index": 0, "styleParameters": {"nope": 1}}]})") << "nope";
    QTest::newRow("bad stage parameter") << QByteArray(R"({"stageParameters": {"subdivide-levelset": {"iterations": "x"}}})") << "iterations";
    QTest::newRow("no such plugin") << QByteArray(R"({"stageParameters": {"subdivide-magic": {}}})") << "no loaded plugin 'subdivide-magic'";
    QTest::newRow("no such candidate") << QByteArray(R"({"letters": [{"index": 1, "typeface": "Comic Sans"}]})") << "no candidate is Comic Sans";
    QTest::newRow("bad shift") << QByteArray(R"({"letters": [{"index": 1, "shift": 100}]})") << "is a correspondence from 0 to";
    QTest::newRow("bad case") << QByteArray(R"({"letters": [{"index": 1, "case": "title"}]})") << "lower or upper";
    QTest::newRow("guide of one point") << QByteArray(R"({"letters": [{"index": 1, "guides": [[1, 2]]}]})") << "2 to";
    QTest::newRow("guide not finite") << QByteArray(R"({"letters": [{"index": 1, "guides": [[1, 2, "a", 4]]}]})") << "not a finite number";
    QTest::newRow("twice") << QByteArray(R"({"letters": [{"index": 1}, {"index": 1}]})") << "listed twice";
    QTest::newRow("not json") << QByteArray("{letters") << "not a JSON object";
    // The second entry fails: the first is not applied either.
    QTest::newRow("all or nothing") << QByteArray(R"({"letters": [{"index": 0, "style": "style-rough"}, {"index": 9}]})") << "there is no letter 9";
}

void tst_Cli::setRefusesABadPatch()
{
    QFETCH(QByteArray, patch);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString project = packedProject(dir);
    QVERIFY(!project.isEmpty());
    const QByteArray before = readFile(project);
    const QString file = writeFile(dir.filePath(QStringLiteral("patch.json")), patch);
    const Run r = cli({QStringLiteral("set"), project, QStringLiteral("--patch"), file});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    QCOMPARE(readFile(project), before);
}

void tst_Cli::shapeLettersAndGivenMasks()
{
    // Issue 15 item 6 (the gallery's Figs. 11, 12, 14, 15): a photo with a matte made elsewhere
    // (--mask) in place of strokes, and SVG drawings as letters (--shape) from the command line.
    QTemporaryDir dir;
    const StrokedPhoto in = strokedPhoto(dir);
    QImage matte(160, 120, QImage::Format_RGB32); // black object on white: the disc and a margin
    matte.fill(Qt::white);
    {
        QPainter p(&matte);
        p.setPen(Qt::NoPen);
        p.setBrush(Qt::black);
        p.drawEllipse(QPointF(80, 60), 44, 39);
    }
    const QString mask = dir.filePath(QStringLiteral("matte.png"));
    matte.save(mask);
    const QString out = dir.filePath(QStringLiteral("c.png"));
    const QString project = dir.filePath(QStringLiteral("m.callipack"));
    const Run r = cli({QStringLiteral("segment"), QStringLiteral("--image"), in.photo, QStringLiteral("--mask"), mask,
                       QStringLiteral("--container-mode"), QStringLiteral("brightness"), QStringLiteral("--out"), out,
                       QStringLiteral("--project"), project});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QString error;
    const std::optional<model::ProjectData> segmented = io::loadProject(project, &error);
    QVERIFY2(segmented, qPrintable(error));
    QCOMPARE(qGray(segmented->objectMask.pixel(80, 60)), 255); // the matte is the object
    QCOMPARE(qGray(segmented->objectMask.pixel(80, 97)), 255);
    QCOMPARE(qGray(segmented->objectMask.pixel(5, 5)), 0);
    const QImage container(out);
    QCOMPARE(qGray(container.pixel(80, 60)), 0);   // the dark red disc is ink
    QCOMPARE(qGray(container.pixel(80, 96)), 0);   // so is the bluish margin inside the matte
    QCOMPARE(qGray(container.pixel(5, 5)), 255);   // not the photo outside it
    // A matte of another size, or with strokes as well: refused, nothing written.
    const QString small = dir.filePath(QStringLiteral("small.png"));
    matte.scaled(80, 60).save(small);
    const QString none = dir.filePath(QStringLiteral("none.png"));
    const Run wrongSize = cli({QStringLiteral("segment"), QStringLiteral("--image"), in.photo, QStringLiteral("--mask"), small,
                               QStringLiteral("--out"), none});
    QCOMPARE(wrongSize.exitCode, 1);
    QVERIFY2(wrongSize.err.contains("the mask is 80×60 pixels but the photo is 160×120"), wrongSize.err.constData());
    const Run both = cli({QStringLiteral("segment"), QStringLiteral("--image"), in.photo, QStringLiteral("--mask"), mask,
                          QStringLiteral("--fg-strokes"), in.foreground, QStringLiteral("--bg-strokes"), in.background,
                          QStringLiteral("--out"), none});
    QCOMPARE(both.exitCode, 2);
    QVERIFY(!QFileInfo::exists(none));

    // Shapes: an SVG drawing is a letter; U+FFFC marks where each goes, or they follow the text.
    const QString svg = writeFile(dir.filePath(QStringLiteral("star.svg")),
                                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"100\">"
                                  "<path d=\"M50 5 L61 38 L95 38 L67 58 L78 92 L50 71 L22 92 L33 58 L5 38 L39 38 Z\"/></svg>");
    const QString wide = wideContainer(dir);
    struct Case { QString text; int shapes; int exitCode; int letters; int shapeAt; QByteArray message; };
    const QVector<Case> cases{
        {QString(), 2, 0, 2, 0, {}},                                       // shapes alone
        {QStringLiteral("ab"), 1, 0, 3, 2, {}},                            // after the text
        {QStringLiteral("a") + QChar(0xFFFC) + QStringLiteral("b"), 1, 0, 3, 1, {}}, // in its place
        {QStringLiteral("a") + QChar(0xFFFC), 2, 1, 0, 0, "the text has 1 U+FFFC"},  // one left over
    };
    for (const Case &c : cases) {
        QStringList args{QStringLiteral("pack"), QStringLiteral("--container"), wide, QStringLiteral("--judge"), QStringLiteral("none")};
        if (!c.text.isEmpty())
            args << QStringLiteral("--text") << c.text;
        for (int i = 0; i < c.shapes; ++i)
            args << QStringLiteral("--shape") << svg;
        const QString packed = dir.filePath(QStringLiteral("s.callipack"));
        const QString report = dir.filePath(QStringLiteral("s.json"));
        QFile::remove(packed);
        args << QStringLiteral("--out") << dir.filePath(QStringLiteral("s.svg")) << QStringLiteral("--project") << packed
             << QStringLiteral("--report") << report;
        const Run p = cli(args);
        QVERIFY2(p.exitCode == c.exitCode, p.err.constData());
        if (c.exitCode != 0) {
            QVERIFY2(p.err.contains(c.message), p.err.constData());
            QVERIFY(!QFileInfo::exists(packed));
            continue;
        }
        const std::optional<model::ProjectData> data = io::loadProject(packed, &error);
        QVERIFY2(data, qPrintable(error));
        QCOMPARE(data->letters.size(), c.letters);
        QCOMPARE(data->glyphs.size(), c.letters);
        QVERIFY(data->letters[c.shapeAt].isShape());
        QCOMPARE(data->letters[c.shapeAt].shapeName, QStringLiteral("star"));
        QCOMPARE(data->letters[c.shapeAt].word, 0);
        // The report lists every candidate's fit (Fig. 10).
        const QJsonObject json = QJsonDocument::fromJson(readFile(report)).object();
        const QJsonArray rows = json.value(QStringLiteral("glyphs")).toArray();
        QCOMPARE(rows.size(), c.letters);
        for (const QJsonValue &row : rows) {
            const QJsonArray alternatives = row.toObject().value(QStringLiteral("alternatives")).toArray();
            QCOMPARE(alternatives.size(), row.toObject().value(QStringLiteral("candidates")).toInt());
            QVERIFY(!alternatives.isEmpty());
            QCOMPARE(alternatives.first().toObject().value(QStringLiteral("total")).toDouble(),
                     row.toObject().value(QStringLiteral("total")).toDouble());
        }
    }
}

void tst_Cli::thinnedScoringChoosesAsTheExhaustiveSearch()
{
    // Issue 16: ranking the turns on a thinned outline (warp-meanvalue's scoringStride 5, the
    // default) with the cheapest three scored again on the whole one, and searching the turns
    // coarse to fine (coarseTurns, the default), picks what the exhaustive search (scoringStride
    // 1, every turn) picks — typeface, case, shift and Δ of every glyph — on shared silhouettes,
    // among them the three where the thinned Δ alone picked another near-tie.
    QTemporaryDir dir;
    for (const char *shape : {"Heart-2", "cattle-2", "teddy-2", "key-1", "guitar-1", "bell-2"}) {
        const QString container = QStringLiteral(CALLIPACK_TEST_DATA "/silhouettes/%1.png").arg(QLatin1String(shape));
        const QString word = QString::fromLatin1(shape).section(QLatin1Char('-'), 0, 0).toLower();
        QJsonArray rows[2];
        for (int stride : {1, 5}) {
            const QString report = dir.filePath(QStringLiteral("%1-%2.json").arg(QLatin1String(shape)).arg(stride));
            const Run r = cli({QStringLiteral("pack"), QStringLiteral("--container"), container, QStringLiteral("--text"), word,
                               QStringLiteral("--judge"), QStringLiteral("none"), QStringLiteral("--param"),
                               QStringLiteral("warp.scoringStride=%1").arg(stride), QStringLiteral("--param"),
                               QStringLiteral("warp.coarseTurns=%1").arg(stride > 1 ? QStringLiteral("true") : QStringLiteral("false")),
                               QStringLiteral("--out"), dir.filePath(QStringLiteral("p.svg")), QStringLiteral("--report"), report});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            rows[stride > 1] = QJsonDocument::fromJson(readFile(report)).object().value(QStringLiteral("glyphs")).toArray();
        }
        QCOMPARE(rows[1].size(), rows[0].size());
        for (int i = 0; i < rows[0].size(); ++i) {
            const QJsonObject a = rows[0][i].toObject(), b = rows[1][i].toObject();
            const QString where = QStringLiteral("%1 letter %2").arg(QLatin1String(shape)).arg(i);
            QVERIFY2(a.value(QStringLiteral("typeface")) == b.value(QStringLiteral("typeface")), qPrintable(where));
            QVERIFY2(a.value(QStringLiteral("glyph")) == b.value(QStringLiteral("glyph")), qPrintable(where));
            QVERIFY2(a.value(QStringLiteral("shift")) == b.value(QStringLiteral("shift")), qPrintable(where));
            QVERIFY2(std::abs(a.value(QStringLiteral("total")).toDouble() - b.value(QStringLiteral("total")).toDouble()) < 1e-9,
                     qPrintable(where));
        }
    }
}

void tst_Cli::renderTakesAStyleAndItsParameters()
{
    // Issue 17: render --style ID [--param …] draws every glyph with another style without
    // changing the project; a missing style or a refused value is exit 2, as for pack.
    QTemporaryDir dir;
    const QString project = QStringLiteral(CALLIPACK_SAMPLE);
    const QString before = QString::fromUtf8(readFile(project));
    auto render = [&](const QStringList &extra, const QString &name) {
        return cli(QStringList{QStringLiteral("render"), project, QStringLiteral("--out"), dir.filePath(name)} + extra);
    };
    const Run solid = render({}, QStringLiteral("solid.svg"));
    QVERIFY2(solid.exitCode == 0, solid.err.constData());
    const Run rough = render({QStringLiteral("--style"), QStringLiteral("style-rough")}, QStringLiteral("rough.svg"));
    QVERIFY2(rough.exitCode == 0, rough.err.constData());
    QVERIFY(readFile(dir.filePath(QStringLiteral("rough.svg"))) != readFile(dir.filePath(QStringLiteral("solid.svg"))));
    const Run calm = render({QStringLiteral("--style"), QStringLiteral("style-rough"), QStringLiteral("--param"), QStringLiteral("style.amplitude=0"),
                             QStringLiteral("--param"), QStringLiteral("style.color=#336699")},
                            QStringLiteral("calm.svg"));
    QVERIFY2(calm.exitCode == 0, calm.err.constData());
    const QByteArray calmSvg = readFile(dir.filePath(QStringLiteral("calm.svg")));
    QVERIFY(calmSvg.contains("#336699"));
    QVERIFY(calmSvg != readFile(dir.filePath(QStringLiteral("rough.svg"))));
    QCOMPARE(QString::fromUtf8(readFile(project)), before); // the project is not changed

    struct Bad { QStringList args; QByteArray message; };
    const QVector<Bad> bad{
        {{QStringLiteral("--style"), QStringLiteral("style-missing")}, "style-missing"},
        {{QStringLiteral("--param"), QStringLiteral("style.amplitude=2")}, "needs --style"},
        {{QStringLiteral("--style"), QStringLiteral("style-rough"), QStringLiteral("--param"), QStringLiteral("style.amplitude=900")}, "amplitude"},
        {{QStringLiteral("--param"), QStringLiteral("style-missing.width=2")}, "style-missing"},
    };
    for (const Bad &b : bad) {
        const QString out = dir.filePath(QStringLiteral("bad.svg"));
        const Run r = render(b.args, QStringLiteral("bad.svg"));
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(b.message), r.err.constData());
        QVERIFY(!QFileInfo::exists(out));
    }
}

QTEST_GUILESS_MAIN(tst_Cli)
#include "tst_cli.moc"
