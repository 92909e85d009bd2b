// SPDX-License-Identifier: GPL-3.0-or-later
// The editor as a real process, killed with SIGKILL mid-edit: the next start recovers the work,
// with at most one autosave interval lost (issue 8, crash safety); and one whose style plugin
// never returns still quits (issue 19).
#include <callipack/io/project_file.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>

using namespace callipack;

class TestCrashRecovery : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void killedEditorIsRecoveredOnNextStart();
    void anEditorWithAHungStyleStillQuits();
    void aPluginThatCrashesWhileLoadingDoesNotKillTheEditor();
};

namespace {

QStringList autosaves(const QString &dataHome)
{
    return QDir(dataHome + QStringLiteral("/Callipack/callipack/autosave"))
        .entryList({QStringLiteral("autosave-*.callipack")}, QDir::Files, QDir::Time);
}

} // namespace

void TestCrashRecovery::killedEditorIsRecoveredOnNextStart()
{
    QTemporaryDir home;
    QVERIFY(home.isValid());
    const QString config = home.filePath(QStringLiteral("config")), data = home.filePath(QStringLiteral("data"));
    QVERIFY(QDir().mkpath(config + QStringLiteral("/Callipack")));
    {
        QSettings settings(config + QStringLiteral("/Callipack/callipack.conf"), QSettings::IniFormat);
        settings.setValue(QStringLiteral("autosave/intervalSeconds"), 1);
    }
    QTemporaryDir work;
    // The sample with its letters moved off their automatic places: Auto Place then changes it.
    const QString project = work.filePath(QStringLiteral("elephant.callipack"));
    QString error;
    std::optional<model::ProjectData> saved = io::loadProject(QStringLiteral(CALLIPACK_SAMPLE), &error);
    QVERIFY2(saved, qPrintable(error));
    for (model::Letter &letter : saved->letters)
        letter.seed.position += QPointF(7.0, -5.0);
    QVERIFY2(io::saveProject(*saved, project, &error), qPrintable(error));

    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), config);
    env.insert(QStringLiteral("XDG_DATA_HOME"), data);
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));

    // 1. Open the project, edit it (a new word), and kill the editor once it autosaved.
    QProcess editor;
    editor.setProcessEnvironment(env);
    editor.start(QStringLiteral(CALLIPACK_EDITOR), {project, QStringLiteral("--run"), QStringLiteral("autoPlaceAction")});
    QVERIFY2(editor.waitForStarted(10000), qPrintable(editor.errorString()));
    QTRY_VERIFY_WITH_TIMEOUT(!autosaves(data).isEmpty(), 20000);
    QTest::qWait(1500); // one more interval: the autosave holds the edit's final state
    ::kill(pid_t(editor.processId()), SIGKILL);
    QVERIFY(editor.waitForFinished(10000));
    QCOMPARE(editor.exitStatus(), QProcess::CrashExit);
    const QStringList left = autosaves(data);
    QCOMPARE(left.size(), 1);
    const QString orphan = data + QStringLiteral("/Callipack/callipack/autosave/") + left.first();
    const std::optional<model::ProjectData> autosaved = io::loadProject(orphan, &error);
    QVERIFY2(autosaved, qPrintable(error));
    QVERIFY(*autosaved != *saved); // the auto placement is in it
    QVERIFY2(io::loadProject(project, &error) == saved, "the project file itself was not touched");

    // 2. The next start recovers it (scripted: --recover), under its own name, and exits after
    //    a screenshot; the recovered work is autosaved again by the new process.
    QProcess second;
    second.setProcessEnvironment(env);
    const QString shot = work.filePath(QStringLiteral("recovered.png"));
    second.start(QStringLiteral(CALLIPACK_EDITOR), {QStringLiteral("--recover"), QStringLiteral("--screenshot"), shot});
    QVERIFY(second.waitForFinished(30000));
    QCOMPARE(second.exitCode(), 0);
    QVERIFY(QFile::exists(shot));
    QVERIFY2(!QFile::exists(orphan), "the recovered autosave is gone");
    const QStringList now = autosaves(data);
    QCOMPARE(now.size(), 1); // the second process's own, written on recovery
    const std::optional<model::ProjectData> again =
        io::loadProject(data + QStringLiteral("/Callipack/callipack/autosave/") + now.first(), &error);
    QVERIFY2(again, qPrintable(error));
    QVERIFY(*again == *autosaved);
}

void TestCrashRecovery::anEditorWithAHungStyleStillQuits()
{
    // Every letter drawn by the fixture style in its "hang" mode (it sleeps an hour, ignoring
    // its 5 s deadline): the editor opens the project, takes its screenshot and quits. Before,
    // its exit waited for the style's worker thread — an hour.
    QTemporaryDir home, work;
    QVERIFY(home.isValid() && work.isValid());
    QString error;
    std::optional<model::ProjectData> sample = io::loadProject(QStringLiteral(CALLIPACK_SAMPLE), &error);
    QVERIFY2(sample, qPrintable(error));
    for (model::Letter &letter : sample->letters) {
        letter.style.styleId = QStringLiteral("fixture-hostile-style");
        letter.style.parameters = {{QStringLiteral("mode"), QStringLiteral("hang")}};
    }
    const QString project = work.filePath(QStringLiteral("hung.callipack"));
    QVERIFY2(io::saveProject(*sample, project, &error), qPrintable(error));
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home.filePath(QStringLiteral("config")));
    env.insert(QStringLiteral("XDG_DATA_HOME"), home.filePath(QStringLiteral("data")));
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("CALLIPACK_PLUGIN_PATH"), QStringLiteral(CALLIPACK_FIXTURE_STYLES));
    const QString shot = work.filePath(QStringLiteral("hung.png"));
    QProcess editor;
    editor.setProcessEnvironment(env);
    QElapsedTimer clock;
    clock.start();
    editor.start(QStringLiteral(CALLIPACK_EDITOR), {project, QStringLiteral("--screenshot"), shot});
    QVERIFY(editor.waitForStarted(10000));
    const bool ended = editor.waitForFinished(30000);
    if (!ended) {
        editor.kill();
        editor.waitForFinished(5000);
    }
    const QString stderrText = QString::fromUtf8(editor.readAllStandardError());
    QVERIFY2(ended, qPrintable(QStringLiteral("still running after 30 s; stderr: ") + stderrText));
    QCOMPARE(editor.exitStatus(), QProcess::NormalExit);
    QCOMPARE(editor.exitCode(), 0);
    QVERIFY(QFile::exists(shot));
    QVERIFY2(stderrText.contains(QStringLiteral("a style plugin is still running after its deadline")), qPrintable(stderrText));
    QVERIFY2(clock.elapsed() < 20000, qPrintable(QString::number(clock.elapsed())));
}

void TestCrashRecovery::aPluginThatCrashesWhileLoadingDoesNotKillTheEditor()
{
    // Issue 19, item 8: a plugin whose library crashes as it loads (a SIGSEGV in a static
    // constructor) killed the editor at its first start, and only the next start disabled it.
    // The editor now loads new plugin files in a child process first: the child dies, the
    // plugin is disabled, and the editor starts at once, saying so.
    QTemporaryDir home, work;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home.filePath(QStringLiteral("config")));
    env.insert(QStringLiteral("XDG_DATA_HOME"), home.filePath(QStringLiteral("data")));
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("CALLIPACK_PLUGIN_PATH"), QStringLiteral(CALLIPACK_FIXTURE_CRASHING));
    for (int start = 0; start < 2; ++start) {
        const QString shot = work.filePath(QStringLiteral("start%1.png").arg(start));
        QProcess editor;
        editor.setProcessEnvironment(env);
        editor.start(QStringLiteral(CALLIPACK_EDITOR), {QStringLiteral("--screenshot"), shot});
        QVERIFY(editor.waitForFinished(60000));
        const QString err = QString::fromUtf8(editor.readAllStandardError());
        QCOMPARE(editor.exitStatus(), QProcess::NormalExit);
        QVERIFY2(editor.exitCode() == 0, qPrintable(err));
        QVERIFY(QFile::exists(shot));
        // The first start says why the plugin is off; the second only lists it in About Plugins.
        QCOMPARE(err.contains(QStringLiteral("fixture-crash-on-load.so made Callipack stop while loading it")), start == 0);
    }
    QVERIFY(QFile::exists(home.filePath(QStringLiteral("data/Callipack/callipack/plugin-loading.disabled"))));
}

QTEST_GUILESS_MAIN(TestCrashRecovery)
#include "tst_crash_recovery.moc"
