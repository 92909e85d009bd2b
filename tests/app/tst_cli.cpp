// SPDX-License-Identifier: GPL-3.0-or-later
// callipack-cli as a user runs it: real processes, real files, real readers of what it writes.
#include <callipack/io/image_io.h>
#include <callipack/io/project_file.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace callipack;

namespace {

struct Run {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

Run cli(const QStringList &args, const QString &pluginPath = QString())
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("CALLIPACK_PLUGIN_PATH"), pluginPath);
    env.insert(QStringLiteral("XDG_DATA_HOME"), QStringLiteral("/nonexistent-callipack-test"));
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

QString discContainer(const QTemporaryDir &dir)
{
    QImage img(120, 80, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setPen(Qt::NoPen);
    p.setBrush(Qt::black);
    p.drawEllipse(QRect(10, 10, 100, 60));
    p.end();
    const QString path = dir.filePath(QStringLiteral("disc.png"));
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
    QTest::newRow("segment") << QStringList{QStringLiteral("segment"), QStringLiteral("--method"), QStringLiteral("grabcut")}
                             << QStringLiteral("no Segmenter plugin 'segment-grabcut'");
    QTest::newRow("subdivide") << QStringList{QStringLiteral("subdivide")} << QStringLiteral("no Subdivider plugin 'subdivide-levelset'");
    QTest::newRow("pack") << QStringList{QStringLiteral("pack")} << QStringLiteral("no Subdivider plugin 'subdivide-levelset'");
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
    QVERIFY(bytes.contains("data-font=\"URW Bookman\""));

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
    QTest::newRow("character no font has") << QStringList{QStringLiteral("new"), QStringLiteral("--container"), QStringLiteral("@DISC@"), QStringLiteral("--text"), QString(QChar(0x4E00)), QStringLiteral("--out"), out}
                                           << 1 << QStringLiteral("U+4E00");
    QTest::newRow("empty text") << QStringList{QStringLiteral("new"), QStringLiteral("--container"), QStringLiteral("@DISC@"), QStringLiteral("--text"), QString(), QStringLiteral("--out"), out}
                                << 1 << QStringLiteral("the text is empty");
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
    for (QString &a : args) {
        a.replace(QStringLiteral("@OUT@"), out);
        a.replace(QStringLiteral("@OUTSVG@"), outSvg);
        a.replace(QStringLiteral("@WHITE@"), dir.filePath(QStringLiteral("white.png")));
        a.replace(QStringLiteral("@TEXT@"), text);
        a.replace(QStringLiteral("@DISC@"), discContainer(dir));
        a.replace(QStringLiteral("@SEEDS@"), dir.filePath(QStringLiteral("seeds.json")));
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

QTEST_GUILESS_MAIN(tst_Cli)
#include "tst_cli.moc"
