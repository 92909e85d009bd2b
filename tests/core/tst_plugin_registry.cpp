// SPDX-License-Identifier: GPL-3.0-or-later
// The registry against real fixture plugins (tests/fixtures): one good, each of the others broken
// in one way, plus files that are no plugins at all and a statically linked plugin.
#include <callipack/io/drawing.h>
#include <callipack/plugins/plugin_registry.h>

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QRandomGenerator>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtPlugin>
#include <QtTest>

#include <unistd.h>

// qt_add_plugin(STATIC) already links an import in; the explicit one is what a build without
// that help writes, and the registry must list the plugin once all the same.
Q_IMPORT_PLUGIN(StaticFixtureStyle)

using callipack::plugins::PluginInfo;
using callipack::plugins::PluginRegistry;
using callipack::plugins::Stage;

namespace {

const QString kFixtureDir = QStringLiteral(CALLIPACK_FIXTURE_PLUGIN_DIR);
const QString kFolderA = kFixtureDir + QStringLiteral("/a");
const QString kFolderB = kFixtureDir + QStringLiteral("/b");
const QString kFolderC = kFixtureDir + QStringLiteral("/c");

QString fixturePath(const QString &folder, const QString &name)
{
    return QFileInfo(folder + QLatin1Char('/') + name + QStringLiteral(".so")).canonicalFilePath();
}

const PluginInfo *byPath(const PluginRegistry &registry, const QString &path)
{
    for (const PluginInfo &info : registry.plugins()) {
        if (info.path == path)
            return &info;
    }
    return nullptr;
}

/// Restores an environment variable when the test function ends.
class EnvironmentGuard
{
public:
    explicit EnvironmentGuard(const char *name)
        : m_name(name), m_was(qEnvironmentVariableIsSet(name)), m_value(qgetenv(name))
    {
    }
    ~EnvironmentGuard()
    {
        if (m_was)
            qputenv(m_name, m_value);
        else
            qunsetenv(m_name);
    }

private:
    const char *m_name;
    bool m_was;
    QByteArray m_value;
};

} // namespace

class TestPluginRegistry : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void stageNames();
    void loadsTheGoodFixture();
    void refusesBrokenFixtures_data();
    void refusesBrokenFixtures();
    void refusesTheDuplicate();
    void deferredLoadingLoadsOnFirstUse();
    void aHostileStyleFailsItsGlyphWithAMessage_data();
    void aHostileStyleFailsItsGlyphWithAMessage();
    void aGlyphFarLargerThanTheDrawingIsNotStyled();
    void aPluginThatDiedWhileLoadingIsDisabled();
    void worldWritablePluginsAreRefused();
    void everyFileGetsOneInfo();
    void refusesFilesThatAreNoPlugins();
    void staticPluginComesFirst();
    void staticPluginsCanBeLeftOut();
    void refusesRelativeFolders();
    void searchesAFolderOnce();
    void unavailableMessages();
    void defaultSearchPathsOrder();
    void discoverWarnsAboutRelativeEnvironmentEntries();
    void stageForIid_data();
    void stageForIid();
    void readsMetaData_data();
    void readsMetaData();
    void readsMetaDataFiles_data();
    void readsMetaDataFiles();

private:
    PluginRegistry m_registry; // discovered from folders a and b, with the static plugin
};

void TestPluginRegistry::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY2(QFileInfo(kFolderA).isDir(), qPrintable(kFolderA));
    QVERIFY2(QFileInfo(kFolderB).isDir(), qPrintable(kFolderB));
    m_registry.discover({kFolderA, kFolderB});
    for (const PluginInfo &info : m_registry.plugins())
        qDebug().noquote() << info.statusName() << info.path << info.error;
}

void TestPluginRegistry::stageNames()
{
    using namespace callipack::plugins;
    const Stage all[] = {Stage::Segmenter, Stage::Subdivider, Stage::Warper, Stage::Matcher,
                         Stage::RenderStyle, Stage::Judge};
    const char *names[] = {"segment", "subdivide", "warp", "match", "style", "judge"};
    const char *interfaces[] = {"Segmenter", "Subdivider", "Warper", "Matcher", "RenderStyle", "Judge"};
    // Subdivider 2.0: placeLetters() answers a PlacementResult (automatic exclusions); Warper
    // 2.0: warpForScoring(); 2.1: scoresThinned(); 2.2: shiftOrder(). Subdivider 3.1:
    // TextLayout::visual (lines that mix directions); 3.2: TextLayout::breakable (where a line
    // may break inside a word).
    const char *versions[] = {"1.0", "3.2", "2.2", "1.0", "1.0", "1.0"};
    for (int i = 0; i < 6; ++i) {
        QCOMPARE(stageName(all[i]), QString::fromLatin1(names[i]));
        QCOMPARE(stageFromName(QString::fromLatin1(names[i])), std::optional<Stage>(all[i]));
        QCOMPARE(stageInterfaceName(all[i]), QString::fromLatin1(interfaces[i]));
        QCOMPARE(stageIid(all[i]), QStringLiteral("org.callipack.%1/%2").arg(QLatin1String(interfaces[i]), QLatin1String(versions[i])));
    }
    QCOMPARE(stageIid(Stage::Judge), QStringLiteral(CALLIPACK_JUDGE_IID));
    QCOMPARE(stageIid(Stage::RenderStyle), QStringLiteral(CALLIPACK_RENDERSTYLE_IID));
    QVERIFY(!stageFromName(QStringLiteral("Style")));
    QVERIFY(!stageFromName(QString()));
}

void TestPluginRegistry::loadsTheGoodFixture()
{
    const PluginInfo *info = m_registry.info(QStringLiteral("fixture-good"));
    QVERIFY(info);
    QCOMPARE(info->statusName(), QStringLiteral("loaded"));
    QCOMPARE(info->status, PluginInfo::Status::Loaded);
    QVERIFY(info->error.isEmpty());
    QCOMPARE(info->path, fixturePath(kFolderA, QStringLiteral("fixture-good")));
    QVERIFY(QFileInfo(info->path).isAbsolute());
    QVERIFY(!info->isStatic);
    QCOMPARE(info->name, QStringLiteral("Fixture: good"));
    QCOMPARE(info->version, QStringLiteral("1.2.3"));
    QCOMPARE(info->licence, QStringLiteral("GPL-3.0-or-later"));
    QCOMPARE(info->description, QStringLiteral("A trivial style for the registry tests."));
    QCOMPARE(info->stageName, QStringLiteral("style"));
    QCOMPARE(info->stage, std::optional<Stage>(Stage::RenderStyle));
    QCOMPARE(info->iid, QStringLiteral("org.callipack.RenderStyle/1.0"));
    QCOMPARE(info->parameters.specs().size(), 2);
    QCOMPARE(info->parameters.defaults().value(QStringLiteral("width")), QVariant(2.0));
    QCOMPARE(info->parameters.find(QStringLiteral("mode"))->choices,
             (QStringList{QStringLiteral("fill"), QStringLiteral("outline")}));

    callipack::stages::RenderStyle *style = m_registry.renderStyle(QStringLiteral("fixture-good"));
    QVERIFY(style);
    callipack::stages::StyleInput input;
    input.glyph.addEllipse(QPointF(5, 5), 4, 4);
    const QVector<callipack::stages::StyledPath> paths = style->render(input, {});
    QCOMPARE(paths.size(), 1);
    QCOMPARE(paths.first().path, input.glyph);
    QCOMPARE(paths.first().fill, QColor(Qt::black));

    // It is a RenderStyle and nothing else.
    QVERIFY(!m_registry.segmenter(QStringLiteral("fixture-good")));
    QVERIFY(!m_registry.subdivider(QStringLiteral("fixture-good")));
    QVERIFY(!m_registry.warper(QStringLiteral("fixture-good")));
    QVERIFY(!m_registry.matcher(QStringLiteral("fixture-good")));
    QVERIFY(!m_registry.renderStyle(QStringLiteral("no-such-plugin")));
    QCOMPARE(m_registry.loadedIds(Stage::RenderStyle),
             (QStringList{QStringLiteral("fixture-static"), QStringLiteral("fixture-good")}));
    QVERIFY(m_registry.loadedIds(Stage::Warper).isEmpty());
    QVERIFY(m_registry.warnings().isEmpty());
}

void TestPluginRegistry::refusesBrokenFixtures_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("id");
    QTest::addColumn<QString>("error");

    QTest::newRow("foreign IID")
        << "fixture-wrong-iid" << "fixture-wrong-iid"
        << "unknown interface \"org.example.Foo/1.0\"; a Callipack plugin declares one of "
           "org.callipack.Segmenter/1.0, org.callipack.Subdivider/3.2, org.callipack.Warper/2.2, "
           "org.callipack.Matcher/1.0, org.callipack.RenderStyle/1.0, org.callipack.Judge/1.0";
    QTest::newRow("stage does not match IID")
        << "fixture-stage-mismatch" << "fixture-stage-mismatch"
        << "metadata: \"stage\" \"style\" does not match the interface "
           "org.callipack.Segmenter/1.0 (a Segmenter plugin has stage \"segment\")";
    QTest::newRow("interface too new")
        << "fixture-too-new" << "fixture-too-new"
        << "built for org.callipack.RenderStyle/2.0; this Callipack provides "
           "org.callipack.RenderStyle/1.0 (the plugin is newer than this Callipack; use a newer "
           "Callipack or a build of the plugin for this one)";
    QTest::newRow("interface too old")
        << "fixture-too-old" << "fixture-too-old"
        << "built for org.callipack.RenderStyle/0.9; this Callipack provides "
           "org.callipack.RenderStyle/1.0 (the plugin is older than this Callipack; rebuild it "
           "against this version's SDK)";
    QTest::newRow("metadata without id")
        << "fixture-no-id" << "" << "metadata: \"id\" is missing";
    QTest::newRow("default outside range")
        << "fixture-bad-default" << "fixture-bad-default"
        << "metadata: parameters[2].default: 300 is above max 100";
    QTest::newRow("object is no RenderStyle")
        << "fixture-not-style" << "fixture-not-style"
        << "its object (class FixtureNotStyle) does not implement RenderStyle, although it "
           "declares org.callipack.RenderStyle/1.0";
}

void TestPluginRegistry::refusesBrokenFixtures()
{
    QFETCH(QString, file);
    QFETCH(QString, id);
    QFETCH(QString, error);

    const QString path = fixturePath(kFolderA, file);
    QVERIFY2(!path.isEmpty(), qPrintable(file));
    const PluginInfo *info = byPath(m_registry, path);
    QVERIFY(info);
    QCOMPARE(info->statusName(), QStringLiteral("error"));
    QCOMPARE(info->error, error);
    QCOMPARE(info->id, id);
    QVERIFY(!info->isStatic);
    if (!id.isEmpty()) {
        QCOMPARE(m_registry.info(id), info);
        QVERIFY(!m_registry.renderStyle(id));
        QVERIFY(!m_registry.segmenter(id));
        QVERIFY(!m_registry.loadedIds(Stage::RenderStyle).contains(id));
    }
}

void TestPluginRegistry::deferredLoadingLoadsOnFirstUse()
{
    // The command line's registry (issue 16): discovery checks metadata and runs no plugin code;
    // a plugin loads when asked for, and one whose object is the wrong kind is refused then, with
    // the message eager discovery gives it.
    PluginRegistry deferred;
    deferred.setDeferredLoading(true);
    deferred.discover({kFolderA, kFolderB});
    QCOMPARE(deferred.plugins().size(), m_registry.plugins().size());
    const PluginInfo *notStyle = deferred.info(QStringLiteral("fixture-not-style"));
    QVERIFY(notStyle);
    QCOMPARE(notStyle->statusName(), QStringLiteral("loaded")); // valid metadata, not run yet
    QVERIFY(deferred.loadedIds(Stage::RenderStyle).contains(QStringLiteral("fixture-not-style")));
    QVERIFY(!deferred.renderStyle(QStringLiteral("fixture-not-style"))); // loads it: refused
    QCOMPARE(notStyle->statusName(), QStringLiteral("error"));
    QCOMPARE(notStyle->error, QStringLiteral("its object (class FixtureNotStyle) does not implement RenderStyle, "
                                             "although it declares org.callipack.RenderStyle/1.0"));
    QVERIFY(!deferred.loadedIds(Stage::RenderStyle).contains(QStringLiteral("fixture-not-style")));
    QVERIFY(!deferred.ensureLoaded(QStringLiteral("fixture-not-style")));
    // The good one loads on first use, and is the same object after.
    QVERIFY(deferred.ensureLoaded(QStringLiteral("fixture-good")));
    callipack::stages::RenderStyle *good = deferred.renderStyle(QStringLiteral("fixture-good"));
    QVERIFY(good);
    QCOMPARE(deferred.renderStyle(QStringLiteral("fixture-good")), good);
    QVERIFY(!deferred.segmenter(QStringLiteral("fixture-good"))); // another stage: nothing
    // loadAll() settles every plugin: the statuses eager discovery gives, file by file.
    deferred.loadAll();
    for (const PluginInfo &info : m_registry.plugins()) {
        const PluginInfo *same = byPath(deferred, info.path);
        QVERIFY2(same, qPrintable(info.path));
        QCOMPARE(same->statusName(), info.statusName());
        QCOMPARE(same->error, info.error);
    }
}

void TestPluginRegistry::aHostileStyleFailsItsGlyphWithAMessage_data()
{
    QTest::addColumn<QString>("mode");
    QTest::addColumn<QString>("message"); // empty: drawn
    QTest::newRow("well behaved") << "fill" << "";
    QTest::newRow("throws") << "throw" << "style fixture-hostile-style failed on letter 'a' (U+0061): fixture-hostile-style: told to fail";
    QTest::newRow("throws an int") << "throw-int" << "style fixture-hostile-style failed on letter 'a' (U+0061) with an unknown error";
    QTest::newRow("out of memory") << "bad-alloc" << "style fixture-hostile-style failed on letter 'a' (U+0061): std::bad_alloc";
    QTest::newRow("NaN") << "nan" << "style fixture-hostile-style returned invalid geometry for letter 'a'";
    QTest::newRow("NaN dropped by Qt") << "dropped" << "style fixture-hostile-style drew nothing for letter 'a' (U+0061)";
    QTest::newRow("infinite stroke") << "infinite-width" << "style fixture-hostile-style returned invalid geometry for letter 'a'";
    QTest::newRow("enormous stroke") << "wide" << "style fixture-hostile-style asked for a stroke 20000 px wide for letter 'a' (U+0061) (at most 10000)";
    QTest::newRow("too many paths") << "many-paths" << "style fixture-hostile-style drew 50001 paths for letter 'a' (U+0061), more than the 50000 a glyph may have";
    QTest::newRow("too many points") << "many-points" << "style fixture-hostile-style drew more than 1000000 path points for letter 'a' (U+0061) (the limit of a glyph)";
    // Issue 19: a style's wall time (the budget is 0.3 s in this test).
    QTest::newRow("stops at the deadline") << "spin" << "style fixture-hostile-style failed on letter 'a' (U+0061): fixture-hostile-style: stopped at the deadline";
    QTest::newRow("returns after it") << "slow" << "style fixture-hostile-style took ";
}

void TestPluginRegistry::aHostileStyleFailsItsGlyphWithAMessage()
{
    // Issue 17: what a style plugin hands the host is checked — a throw of any kind, non-finite
    // geometry, more paths or points than a glyph may have — and the glyph fails with a message
    // naming the style and the letter, never an abort (a real plugin, tests/fixtures/c).
    QFETCH(QString, mode);
    QFETCH(QString, message);
    PluginRegistry registry;
    registry.discover({kFolderC}, false);
    QVERIFY(registry.renderStyle(QStringLiteral("fixture-hostile-style")));
    callipack::model::ProjectData project;
    callipack::model::Letter letter;
    letter.character = U'a';
    letter.style.styleId = QStringLiteral("fixture-hostile-style");
    letter.style.parameters.insert(QStringLiteral("mode"), mode);
    project.letters.append(letter);
    QPainterPath outline;
    outline.addRect(0, 0, 20, 30);
    QString error;
    const int budget = callipack::io::styleTimeBudgetMs();
    callipack::io::setStyleTimeBudgetMs(300);
    QElapsedTimer timer;
    timer.start();
    const auto paths = callipack::io::renderLetter(project, 0, outline, registry, &error);
    callipack::io::setStyleTimeBudgetMs(budget);
    QVERIFY2(timer.elapsed() < 2000, qPrintable(QString::number(timer.elapsed())));
    if (message.isEmpty()) {
        QVERIFY2(paths, qPrintable(error));
        QCOMPARE(paths->size(), 1);
        return;
    }
    QVERIFY(!paths);
    QVERIFY2(error.startsWith(message), qPrintable(error));
    if (mode == QLatin1String("slow"))
        QVERIFY2(error.endsWith(QStringLiteral(" s on letter 'a' (U+0061), more than the 0.3 s a glyph may take")), qPrintable(error));
}

void TestPluginRegistry::aGlyphFarLargerThanTheDrawingIsNotStyled()
{
    // Issue 19, item 4: a project whose outline spanned 2,000,000 px kept style-streamlines
    // filling a mask of its box for minutes; the host refuses such a glyph before a style sees it.
    PluginRegistry registry;
    registry.discover({kFolderC}, false);
    QVERIFY(registry.renderStyle(QStringLiteral("fixture-hostile-style")));
    callipack::model::ProjectData project;
    project.container = QImage(400, 300, QImage::Format_Grayscale8);
    project.container.fill(0);
    callipack::model::Letter letter;
    letter.character = U'a';
    letter.style.styleId = QStringLiteral("fixture-hostile-style");
    letter.style.parameters.insert(QStringLiteral("mode"), QStringLiteral("fill"));
    project.letters.append(letter);
    QPainterPath huge;
    huge.addRect(0, 0, 2000000, 30);
    QString error;
    QVERIFY(!callipack::io::renderLetter(project, 0, huge, registry, &error));
    QVERIFY2(error.contains(QStringLiteral("its glyph spans 2000000×30 px, more than 4 times the 400×300 px drawing")), qPrintable(error));
    // Four times the drawing is still drawn.
    QPainterPath large;
    large.addRect(-200, -200, 1600, 1200);
    QVERIFY2(callipack::io::renderLetter(project, 0, large, registry, &error), qPrintable(error));
}

void TestPluginRegistry::aPluginThatDiedWhileLoadingIsDisabled()
{
    // Issue 19, item 8: the crash guard's marker names a plugin while its code first runs; one
    // left behind (the process died there) disables that plugin at the next discovery, with
    // the reason, until its file changes.
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("plugins"));
    QVERIFY(QDir().mkpath(folder));
    QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    const QString source = fixturePath(kFolderA, QStringLiteral("fixture-good"));
    const QString plugin = folder + QLatin1Char('/') + QFileInfo(source).fileName();
    QVERIFY(QFile::copy(source, plugin));
    const QString marker = dir.filePath(QStringLiteral("state/plugin-loading"));
    {
        // A normal start loads it and leaves no marker.
        PluginRegistry registry;
        registry.setCrashGuard(marker);
        registry.discover({folder}, false);
        QVERIFY(registry.info(QStringLiteral("fixture-good")));
        QCOMPARE(registry.plugins().first().status, PluginInfo::Status::Loaded);
        QVERIFY(QFileInfo::exists(QFileInfo(marker).absolutePath())); // the guard did write there
        QVERIFY(QDir(QFileInfo(marker).absolutePath()).entryList({QStringLiteral("plugin-loading.*")}, QDir::Files).isEmpty());
    }
    {
        // Another process loading it right now (its marker, its pid alive: this test's parent
        // here) is no crash.
        QFile m(marker + QLatin1Char('.') + QString::number(::getppid()));
        QVERIFY(m.open(QIODevice::WriteOnly));
        m.write(QFileInfo(plugin).canonicalFilePath().toUtf8());
        m.close();
        PluginRegistry registry;
        registry.setCrashGuard(marker);
        registry.discover({folder}, false);
        QCOMPARE(registry.plugins().first().status, PluginInfo::Status::Loaded);
        QVERIFY(m.exists());
        m.remove();
    }
    {
        // A process died while loading it: its marker stays behind. (Pid 2^22 + 1 is beyond
        // Linux's pid_max, so no process has it.)
        QFile m(marker + QStringLiteral(".4194305"));
        QVERIFY(m.open(QIODevice::WriteOnly));
        m.write(QFileInfo(plugin).canonicalFilePath().toUtf8());
    }
    for (int start = 0; start < 2; ++start) { // disabled at the next start, and the one after
        PluginRegistry registry;
        registry.setCrashGuard(marker);
        registry.discover({folder}, false);
        QCOMPARE(registry.plugins().size(), 1);
        QCOMPARE(registry.plugins().first().status, PluginInfo::Status::Error);
        QVERIFY2(registry.plugins().first().error.startsWith(QStringLiteral("disabled: Callipack stopped while loading it")),
                 qPrintable(registry.plugins().first().error));
        QVERIFY(!registry.renderStyle(QStringLiteral("fixture-good")));
        QCOMPARE(registry.plugins().first().id, QStringLiteral("fixture-good")); // named from its metadata
        QCOMPARE(registry.warnings().size(), start == 0 ? 1 : 0); // said once, when found
        QVERIFY(!QFile::exists(marker + QStringLiteral(".4194305")));
    }
    // A new build of it (another time on the file) is tried again.
    QFile file(plugin);
    QVERIFY(file.open(QIODevice::ReadWrite));
    QVERIFY(file.setFileTime(QDateTime::currentDateTime().addSecs(60), QFileDevice::FileModificationTime));
    file.close();
    PluginRegistry registry;
    registry.setCrashGuard(marker);
    registry.discover({folder}, false);
    QCOMPARE(registry.plugins().first().status, PluginInfo::Status::Loaded);
    QVERIFY(registry.info(QStringLiteral("fixture-good")));
}

void TestPluginRegistry::worldWritablePluginsAreRefused()
{
    // Issue 19, item 8: code anyone may replace is not loaded; the reason is said.
    QTemporaryDir dir;
    const QString source = fixturePath(kFolderA, QStringLiteral("fixture-good"));
    const QString open = dir.filePath(QStringLiteral("open"));
    QVERIFY(QDir().mkpath(open));
    QVERIFY(QFile::copy(source, open + QStringLiteral("/a.so")));
    QVERIFY(QFile::setPermissions(open, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner
                                            | QFileDevice::ReadOther | QFileDevice::WriteOther | QFileDevice::ExeOther));
    PluginRegistry registry;
    registry.discover({open}, false);
    QVERIFY(registry.plugins().isEmpty());
    QCOMPARE(registry.warnings().size(), 1);
    QVERIFY2(registry.warnings().first().contains(QStringLiteral("anyone may write to it")), qPrintable(registry.warnings().first()));

    const QString closed = dir.filePath(QStringLiteral("closed"));
    QVERIFY(QDir().mkpath(closed));
    QFile::setPermissions(closed, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    const QString plugin = closed + QStringLiteral("/a.so");
    QVERIFY(QFile::copy(source, plugin));
    QVERIFY(QFile::setPermissions(plugin, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadOther
                                              | QFileDevice::WriteOther));
    registry.discover({closed}, false);
    QCOMPARE(registry.plugins().size(), 1);
    QCOMPARE(registry.plugins().first().status, PluginInfo::Status::Error);
    QCOMPARE(registry.plugins().first().error, QStringLiteral("refused: anyone may write to the file"));
}

void TestPluginRegistry::refusesTheDuplicate()
{
    const QString path = fixturePath(kFolderB, QStringLiteral("fixture-duplicate"));
    const PluginInfo *duplicate = byPath(m_registry, path);
    QVERIFY(duplicate);
    QCOMPARE(duplicate->status, PluginInfo::Status::Error);
    QCOMPARE(duplicate->id, QStringLiteral("fixture-good"));
    QCOMPARE(duplicate->version, QStringLiteral("9.9.9"));
    QCOMPARE(duplicate->error,
             QStringLiteral("duplicate id \"fixture-good\": %1 already provides it")
                 .arg(fixturePath(kFolderA, QStringLiteral("fixture-good"))));
    // The first one stays the one the id names.
    QCOMPARE(m_registry.info(QStringLiteral("fixture-good"))->version, QStringLiteral("1.2.3"));

    // In the other order, the other one wins.
    PluginRegistry reversed;
    reversed.discover({kFolderB, kFolderA}, false);
    QCOMPARE(reversed.info(QStringLiteral("fixture-good"))->version, QStringLiteral("9.9.9"));
    QCOMPARE(reversed.info(QStringLiteral("fixture-good"))->status, PluginInfo::Status::Loaded);
    QVERIFY(reversed.renderStyle(QStringLiteral("fixture-good")));
    QCOMPARE(byPath(reversed, fixturePath(kFolderA, QStringLiteral("fixture-good")))->error,
             QStringLiteral("duplicate id \"fixture-good\": %1 already provides it").arg(path));
}

void TestPluginRegistry::everyFileGetsOneInfo()
{
    QStringList expected{QStringLiteral("static:StaticFixtureStyle")};
    for (const QString &folder : {kFolderA, kFolderB}) {
        QStringList names = QDir(folder).entryList({QStringLiteral("*.so")}, QDir::Files);
        std::sort(names.begin(), names.end());
        for (const QString &name : names)
            expected << QFileInfo(folder + QLatin1Char('/') + name).canonicalFilePath();
    }
    QStringList actual;
    for (const PluginInfo &info : m_registry.plugins())
        actual << info.path;
    QCOMPARE(actual, expected); // discovery order: static, then each folder sorted by name
    QCOMPARE(actual.size(), 1 + 8 + 1);
    for (const PluginInfo &info : m_registry.plugins()) {
        QCOMPARE(info.error.isEmpty(), info.status == PluginInfo::Status::Loaded);
    }
}

void TestPluginRegistry::refusesFilesThatAreNoPlugins()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    {
        QFile garbage(dir.filePath(QStringLiteral("garbage.so")));
        QVERIFY(garbage.open(QIODevice::WriteOnly));
        QRandomGenerator random(20070528); // fixed: the same bytes every run
        QByteArray bytes(4096, Qt::Uninitialized);
        random.fillRange(reinterpret_cast<quint32 *>(bytes.data()), bytes.size() / 4);
        garbage.write(bytes);
        QFile text(dir.filePath(QStringLiteral("x.so")));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.write("this is not a shared library\n");
        QFile empty(dir.filePath(QStringLiteral("empty.so")));
        QVERIFY(empty.open(QIODevice::WriteOnly));
        QFile ignored(dir.filePath(QStringLiteral("readme.txt"))); // not a library name: skipped
        QVERIFY(ignored.open(QIODevice::WriteOnly));
        ignored.write("hello");
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("folder.so"))); // a folder: skipped
    }
    QVERIFY(QFile::copy(fixturePath(kFolderA, QStringLiteral("fixture-good")),
                        dir.filePath(QStringLiteral("zz-good.so"))));

    PluginRegistry registry;
    registry.discover({dir.path()}, false);
    const QString canonical = QFileInfo(dir.path()).canonicalFilePath();
    QStringList paths;
    for (const PluginInfo &info : registry.plugins())
        paths << info.path;
    QCOMPARE(paths, (QStringList{canonical + QStringLiteral("/empty.so"),
                                 canonical + QStringLiteral("/garbage.so"),
                                 canonical + QStringLiteral("/x.so"),
                                 canonical + QStringLiteral("/zz-good.so")}));
    for (int i = 0; i < 3; ++i) {
        const PluginInfo &info = registry.plugins().at(i);
        QCOMPARE(info.status, PluginInfo::Status::Error);
        QVERIFY2(info.error.startsWith(QStringLiteral("not a Qt plugin: ")), qPrintable(info.error));
        QVERIFY2(info.error.size() > QStringLiteral("not a Qt plugin: ").size() + 5,
                 qPrintable(info.error));
        QVERIFY(info.id.isEmpty());
    }
    QCOMPARE(registry.plugins().at(0).error, QStringLiteral("not a Qt plugin: the file is empty"));
    // The good plugin next to them still loads.
    QCOMPARE(registry.plugins().at(3).status, PluginInfo::Status::Loaded);
    QVERIFY(registry.renderStyle(QStringLiteral("fixture-good")));
}

void TestPluginRegistry::staticPluginComesFirst()
{
    QVERIFY(!m_registry.plugins().isEmpty());
    const PluginInfo &first = m_registry.plugins().constFirst();
    QCOMPARE(first.id, QStringLiteral("fixture-static"));
    QVERIFY(first.isStatic);
    QCOMPARE(first.path, QStringLiteral("static:StaticFixtureStyle"));
    QCOMPARE(first.status, PluginInfo::Status::Loaded);
    QCOMPARE(first.version, QStringLiteral("1.0.0"));
    callipack::stages::RenderStyle *style = m_registry.renderStyle(QStringLiteral("fixture-static"));
    QVERIFY(style);
    QCOMPARE(style->render({}, {}).size(), 1);
    for (qsizetype i = 1; i < m_registry.plugins().size(); ++i)
        QVERIFY(!m_registry.plugins().at(i).isStatic);
}

void TestPluginRegistry::staticPluginsCanBeLeftOut()
{
    PluginRegistry registry;
    registry.discover({kFolderA}, false);
    QVERIFY(!registry.info(QStringLiteral("fixture-static")));
    QCOMPARE(registry.plugins().size(), 8);
    QCOMPARE(registry.loadedIds(Stage::RenderStyle), QStringList{QStringLiteral("fixture-good")});

    // discover() replaces earlier results.
    registry.discover({}, true);
    QCOMPARE(registry.plugins().size(), 1);
    QCOMPARE(registry.plugins().constFirst().id, QStringLiteral("fixture-static"));
}

void TestPluginRegistry::refusesRelativeFolders()
{
    // Even a relative folder that exists from the current directory is never searched.
    const QString relative = QDir::current().relativeFilePath(kFolderA);
    QVERIFY(QDir::isRelativePath(relative));
    QVERIFY(QFileInfo(relative).isDir());
    PluginRegistry registry;
    registry.discover({relative}, false);
    QVERIFY(registry.plugins().isEmpty());
    QCOMPARE(registry.warnings(),
             QStringList{QStringLiteral("ignoring the relative plugin folder \"%1\"").arg(relative)});
}

void TestPluginRegistry::searchesAFolderOnce()
{
    PluginRegistry registry;
    registry.discover({kFolderA, kFolderA + QStringLiteral("/../a"), kFolderA + QLatin1Char('/')},
                      false);
    QCOMPARE(registry.plugins().size(), 8);
    QCOMPARE(registry.info(QStringLiteral("fixture-good"))->status, PluginInfo::Status::Loaded);
}

void TestPluginRegistry::unavailableMessages()
{
    QCOMPARE(m_registry.unavailableMessage(Stage::RenderStyle, QStringLiteral("fixture-good")),
             QString());
    QCOMPARE(m_registry.unavailableMessage(Stage::Subdivider, QStringLiteral("subdivide-levelset")),
             QStringLiteral("no Subdivider plugin 'subdivide-levelset' is loaded; no Subdivider "
                            "plugins are loaded"));
    QCOMPARE(m_registry.unavailableMessage(Stage::RenderStyle, QStringLiteral("style-rough")),
             QStringLiteral("no RenderStyle plugin 'style-rough' is loaded; loaded RenderStyle "
                            "plugins: fixture-static, fixture-good"));
    QCOMPARE(m_registry.unavailableMessage(Stage::RenderStyle, QStringLiteral("fixture-too-new")),
             QStringLiteral("no RenderStyle plugin 'fixture-too-new' is loaded: %1: %2")
                 .arg(fixturePath(kFolderA, QStringLiteral("fixture-too-new")),
                      m_registry.info(QStringLiteral("fixture-too-new"))->error));
    QCOMPARE(m_registry.unavailableMessage(Stage::Warper, QStringLiteral("fixture-good")),
             QStringLiteral("no Warper plugin 'fixture-good' is loaded; 'fixture-good' is a "
                            "RenderStyle plugin"));
}

void TestPluginRegistry::defaultSearchPathsOrder()
{
    EnvironmentGuard guard("CALLIPACK_PLUGIN_PATH");
    const QString buildPlugins =
        QDir::cleanPath(QStringLiteral(CALLIPACK_BINARY_DIR) + QStringLiteral("/lib/callipack/plugins"));
    const QString user = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)
        + QStringLiteral("/plugins");
    QVERIFY(!user.startsWith(QStringLiteral("/plugins")));

    qputenv("CALLIPACK_PLUGIN_PATH", "");
    QCOMPARE(PluginRegistry::defaultSearchPaths(), (QStringList{buildPlugins, user}));
    QCOMPARE(QDir::cleanPath(QCoreApplication::applicationDirPath()
                             + QStringLiteral("/../lib/callipack/plugins")),
             buildPlugins);

    qputenv("CALLIPACK_PLUGIN_PATH",
            QByteArray("/opt/one:relative/two::") + kFolderB.toUtf8() + "/:/opt/one");
    QCOMPARE(PluginRegistry::defaultSearchPaths(),
             (QStringList{buildPlugins, user, QStringLiteral("/opt/one"), kFolderB}));
}

void TestPluginRegistry::discoverWarnsAboutRelativeEnvironmentEntries()
{
    EnvironmentGuard guard("CALLIPACK_PLUGIN_PATH");
    qputenv("CALLIPACK_PLUGIN_PATH", QByteArray("relative/dir::") + kFolderB.toUtf8()
                                         + ":/nonexistent-callipack-folder");
    PluginRegistry registry;
    registry.discover();
    QCOMPARE(registry.warnings(),
             (QStringList{QStringLiteral("CALLIPACK_PLUGIN_PATH: ignoring the relative folder "
                                         "\"relative/dir\"; give absolute paths"),
                          QStringLiteral("CALLIPACK_PLUGIN_PATH: the folder "
                                         "\"/nonexistent-callipack-folder\" does not exist")}));
    // The absolute entry is searched, after the static plugins and the default folders.
    const PluginInfo *duplicate =
        byPath(registry, fixturePath(kFolderB, QStringLiteral("fixture-duplicate")));
    QVERIFY(duplicate);
    QCOMPARE(registry.plugins().constFirst().path, QStringLiteral("static:StaticFixtureStyle"));
    QCOMPARE(registry.plugins().constLast().path, duplicate->path);
}

void TestPluginRegistry::stageForIid_data()
{
    QTest::addColumn<QString>("iid");
    QTest::addColumn<int>("stage"); // -1: refused
    QTest::addColumn<QString>("errorStart");
    QTest::newRow("segmenter") << "org.callipack.Segmenter/1.0" << int(Stage::Segmenter) << "";
    QTest::newRow("subdivider") << "org.callipack.Subdivider/3.2" << int(Stage::Subdivider) << "";
    QTest::newRow("warper") << "org.callipack.Warper/2.2" << int(Stage::Warper) << "";
    QTest::newRow("warper 2.0 (before scoresThinned)")
        << "org.callipack.Warper/2.0" << -1
        << "built for org.callipack.Warper/2.0; this Callipack provides org.callipack.Warper/2.2 (the plugin is older";
    QTest::newRow("judge") << "org.callipack.Judge/1.0" << int(Stage::Judge) << "";
    QTest::newRow("subdivider 1.0 (before automatic exclusions)")
        << "org.callipack.Subdivider/1.0" << -1
        << "built for org.callipack.Subdivider/1.0; this Callipack provides org.callipack.Subdivider/3.2 (the plugin is older";
    QTest::newRow("matcher") << "org.callipack.Matcher/1.0" << int(Stage::Matcher) << "";
    QTest::newRow("style") << "org.callipack.RenderStyle/1.0" << int(Stage::RenderStyle) << "";
    QTest::newRow("newer minor") << "org.callipack.Warper/2.3" << -1
                                 << "built for org.callipack.Warper/2.3; this Callipack provides "
                                    "org.callipack.Warper/2.2 (the plugin is newer";
    QTest::newRow("warper 2.1 (before shiftOrder)")
        << "org.callipack.Warper/2.1" << -1
        << "built for org.callipack.Warper/2.1; this Callipack provides org.callipack.Warper/2.2 (the plugin is older";
    QTest::newRow("older") << "org.callipack.Matcher/0.1" << -1
                           << "built for org.callipack.Matcher/0.1; this Callipack provides "
                              "org.callipack.Matcher/1.0 (the plugin is older";
    QTest::newRow("foreign") << "org.qt-project.Qt.QImageIOHandlerFactoryInterface" << -1
                             << "unknown interface \"org.qt-project.Qt."
                                "QImageIOHandlerFactoryInterface\"; a Callipack plugin declares";
    QTest::newRow("empty") << "" << -1 << "the plugin declares no interface id (IID)";
}

void TestPluginRegistry::stageForIid()
{
    QFETCH(QString, iid);
    QFETCH(int, stage);
    QFETCH(QString, errorStart);
    QString error;
    const std::optional<Stage> result = callipack::plugins::stageForIid(iid, &error);
    if (stage < 0) {
        QVERIFY(!result);
        QVERIFY2(error.startsWith(errorStart), qPrintable(error));
    } else {
        QCOMPARE(result, std::optional<Stage>(Stage(stage)));
    }
}

void TestPluginRegistry::readsMetaData_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("error"); // empty: accepted

    const auto row = [](const char *name, const char *json, const char *error) {
        QTest::newRow(name) << QByteArray(json) << QString::fromUtf8(error);
    };
    row("complete",
        R"({"id": "style-x", "name": "X", "version": "1", "stage": "style", "licence": "MIT",
            "description": "d", "parameters": [{"name": "a", "type": "int", "default": 1}],
            "extra": "ignored"})",
        "");
    row("no parameters", R"({"id": "a-1", "name": "A", "version": "0.1", "stage": "warp"})", "");
    row("id missing", R"({"name": "A", "version": "1", "stage": "warp"})",
        "metadata: \"id\" is missing");
    row("id not a string", R"({"id": 7, "name": "A", "version": "1", "stage": "warp"})",
        "metadata: \"id\" must be a non-empty string");
    row("id empty", R"({"id": "", "name": "A", "version": "1", "stage": "warp"})",
        "metadata: \"id\" must be a non-empty string");
    row("id with capitals", R"({"id": "Warp_X", "name": "A", "version": "1", "stage": "warp"})",
        "metadata: \"id\" \"Warp_X\" may hold only lowercase letters, digits and '-'");
    row("name missing", R"({"id": "a", "version": "1", "stage": "warp"})",
        "metadata: \"name\" is missing");
    row("version not a string", R"({"id": "a", "name": "A", "version": 1, "stage": "warp"})",
        "metadata: \"version\" must be a non-empty string");
    row("stage missing", R"({"id": "a", "name": "A", "version": "1"})",
        "metadata: \"stage\" is missing");
    row("stage unknown", R"({"id": "a", "name": "A", "version": "1", "stage": "render"})",
        "metadata: unknown \"stage\" \"render\"; expected one of segment, subdivide, warp, match, "
        "style, judge");
    row("licence not a string",
        R"({"id": "a", "name": "A", "version": "1", "stage": "warp", "licence": ["MIT"]})",
        "metadata: \"licence\" must be a string");
    row("parameters not an array",
        R"({"id": "a", "name": "A", "version": "1", "stage": "warp", "parameters": {}})",
        "metadata: parameters: must be an array of objects");
    row("parameter default out of range",
        R"({"id": "a", "name": "A", "version": "1", "stage": "warp",
            "parameters": [{"name": "n", "type": "int", "default": 0, "min": 1}]})",
        "metadata: parameters[0].default: 0 is below min 1");
}

void TestPluginRegistry::readsMetaData()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, error);
    const QJsonObject object = QJsonDocument::fromJson(json).object();
    QVERIFY(!object.isEmpty());
    PluginInfo info;
    const bool ok = callipack::plugins::readPluginMetaData(object, &info);
    QCOMPARE(info.error, error);
    QCOMPARE(ok, error.isEmpty());
    if (ok) {
        QCOMPARE(info.id, object.value(QStringLiteral("id")).toString());
        QCOMPARE(info.stageName, object.value(QStringLiteral("stage")).toString());
        QVERIFY(info.stage);
    }
}

void TestPluginRegistry::readsMetaDataFiles_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("error");
    QTest::newRow("valid") << QByteArray(R"({"id": "a", "name": "A", "version": "1",
                                            "stage": "match"})")
                           << QString();
    QTest::newRow("trailing comma")
        << QByteArray("{\n  \"id\": \"a\",\n  \"name\": \"A\",\n}")
        << QStringLiteral("metadata: JSON syntax error at line 4, column 2: "
                          "object is missing after a comma");
    QTest::newRow("truncated") << QByteArray("{\"id\": \"a\"")
                               << QStringLiteral("metadata: JSON syntax error at line 1, column 11: "
                                                 "unterminated string");
    QTest::newRow("an array") << QByteArray("[1, 2]")
                              << QStringLiteral("metadata: must be a JSON object");
    QTest::newRow("the real style-solid file") << QByteArray() << QString();
}

void TestPluginRegistry::readsMetaDataFiles()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, error);
    if (json.isEmpty()) {
        QFile file(QStringLiteral(CALLIPACK_SOURCE_DIR) + QStringLiteral("/plugins/style-solid/"
                                                                         "style_solid.json"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        json = file.readAll();
    }
    PluginInfo info;
    const bool ok = callipack::plugins::readPluginMetaDataFile(json, &info);
    QCOMPARE(info.error, error);
    QCOMPARE(ok, error.isEmpty());
}

QTEST_GUILESS_MAIN(TestPluginRegistry)
#include "tst_plugin_registry.moc"
