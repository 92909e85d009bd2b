// SPDX-License-Identifier: GPL-3.0-or-later
// callipack: the calligraphic packing editor.
#include "canvas/canvas_view.h"
#include "jobs/legibility_watcher.h"
#include "main_window.h"

#include <callipack/i18n/translations.h>
#include <callipack/plugins/plugin_probe.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/allocator.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QIcon>
#include <QTimer>
#include <QAction>

#include <functional>

#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char *argv[])
{
    callipack::stages::keepLargeBuffersInTheHeap();
    // The plugin probe (issue 19; MainWindow::setPluginProbe): a child with no window that loads
    // the plugins' code as the editor would, so that one crashing while it loads kills the child.
    if (argc == 2 && std::strcmp(argv[1], "--probe-plugins") == 0) {
        QCoreApplication probe(argc, argv);
        QCoreApplication::setOrganizationName(QStringLiteral("Callipack"));
        QCoreApplication::setApplicationName(QStringLiteral("callipack"));
        callipack::plugins::PluginRegistry registry;
        const QString guard = callipack::app::MainWindow::pluginCrashGuardFile();
        if (guard.isEmpty())
            return 1;
        registry.setCrashGuard(guard);
        registry.setDeferredLoading(true);
        registry.discover();
        return callipack::plugins::probeHere(registry, guard + QStringLiteral(".probed"));
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Callipack"));
    QApplication::setApplicationName(QStringLiteral("callipack"));
    QApplication::setApplicationDisplayName(QStringLiteral("Callipack"));
    QApplication::setApplicationVersion(QStringLiteral(CALLIPACK_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("org.callipack.Callipack"));
    // The installed theme icon where there is one, else the copy built into the program.
    QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("org.callipack.Callipack"),
                                                 QIcon(QStringLiteral(":/icons/org.callipack.Callipack.svg"))));
    // The system locale's language (LANG, LANGUAGE, …) when Callipack has it, else English.
    callipack::i18n::installTranslators();

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QApplication::translate("main", "Calligraphic packing editor."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QApplication::translate("main", "A project file to open."),
                                 QStringLiteral("[project]"));
    // For documentation and checks: grab the window once shown, write it as an image, quit.
    QCommandLineOption screenshotOption(
        QStringLiteral("screenshot"),
        QApplication::translate("main", "Save a picture of the window to <file> and quit."),
        QStringLiteral("file"));
    screenshotOption.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(screenshotOption);
    // For documentation: trigger workflow actions (object names, comma-separated) one after
    // the other once shown, each after the previous stage run ended; the screenshot follows.
    QCommandLineOption runOption(
        QStringLiteral("run"),
        QApplication::translate("main", "Trigger these workflow actions in turn (comma-separated)."),
        QStringLiteral("actions"));
    runOption.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(runOption);
    // With --run: grab the window while the last action's stage is still running.
    QCommandLineOption duringOption(
        QStringLiteral("screenshot-during-run"),
        QApplication::translate("main", "Take the screenshot while the last stage runs."));
    duringOption.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(duringOption);
    // Scripted recovery (tests, kiosks): take the newest orphaned autosave without asking.
    QCommandLineOption recoverOption(
        QStringLiteral("recover"),
        QApplication::translate("main", "Recover the newest unsaved work a crash left, without asking."));
    recoverOption.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(recoverOption);
    parser.process(app);

    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1)
        parser.showHelp(1);
    const QString screenshot = parser.value(screenshotOption);

    callipack::app::MainWindow::setPluginProbe(QCoreApplication::applicationFilePath(), {QStringLiteral("--probe-plugins")});
    callipack::app::MainWindow window;
    if (screenshot.isEmpty())
        window.readSettings();
    // Scripted (documentation, checks): an error goes to stderr instead of a message box nobody
    // will close, and the run ends with status 1 after its screenshot.
    bool reportedError = false;
    if (!screenshot.isEmpty()) {
        window.setErrorReporter([&reportedError](QWidget *, const QString &title, const QString &message) {
            reportedError = true;
            std::fprintf(stderr, "callipack: %s: %s\n", qPrintable(title), qPrintable(message));
        });
    }
    // A file that cannot be opened is reported by the window, which stays on an empty document.
    if (!positional.isEmpty()) {
        const QString fileName = QDir::current().absoluteFilePath(positional.constFirst());
        window.openFile(QDir::cleanPath(fileName));
    }
    if (parser.isSet(recoverOption)) {
        const QStringList orphans = callipack::app::MainWindow::orphanedAutosaves();
        if (!orphans.isEmpty())
            window.recoverAutosave(orphans.first());
    }
    window.show();
    // Work a crash or a kill left behind: offered once the window is up (not when scripted).
    if (screenshot.isEmpty() && !parser.isSet(runOption) && !parser.isSet(recoverOption))
        QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });

    QStringList pending = parser.value(runOption).split(QLatin1Char(','), Qt::SkipEmptyParts);
    const bool duringRun = parser.isSet(duringOption);
    auto takeScreenshot = [&window, &screenshot, &reportedError] {
        if (screenshot.isEmpty())
            return;
        // The picture shows what the glyphs read as (the Reads column, the badges), as a
        // designer sees it a moment after opening.
        if (window.legibility())
            window.legibility()->waitUntilIdle(30000);
        QApplication::processEvents();
        const bool ok = window.grab().save(screenshot);
        if (!ok)
            std::fprintf(stderr, "callipack: cannot write %s\n", qPrintable(screenshot));
        QApplication::exit(ok && !reportedError ? 0 : 1);
    };
    // Triggers the next pending action; the screenshot once none is left.
    std::function<void()> runNext = [&] {
        if (pending.isEmpty()) {
            takeScreenshot();
            return;
        }
        const QString name = pending.takeFirst().trimmed();
        auto *action = window.findChild<QAction *>(name);
        if (!action || !action->isEnabled()) {
            std::fprintf(stderr, "callipack: no enabled action %s\n", qPrintable(name));
            pending.clear();
            runNext();
            return;
        }
        action->trigger();
        if (!window.isStageRunning())
            QTimer::singleShot(0, &window, runNext);
        else if (pending.isEmpty() && duringRun)
            QTimer::singleShot(20, &window, takeScreenshot);
    };
    QObject::connect(&window, &callipack::app::MainWindow::stageFinished, &window, [&] {
        if (!(pending.isEmpty() && duringRun))
            QTimer::singleShot(0, &window, runNext);
    });

    if (!screenshot.isEmpty() || !pending.isEmpty()) {
        QTimer::singleShot(300, &window, [&window, &runNext] {
            window.canvas()->fitToWindow();
            runNext();
        });
    }
    if (screenshot.isEmpty()) {
        QObject::connect(&app, &QApplication::aboutToQuit, &window,
                         [&window] { window.writeSettings(); });
    }
    const int status = QApplication::exec();
    // Every document is closed by now (closing asked about unsaved work) and the settings are
    // written. A plugin that ignores its deadline and the cancel request keeps its worker
    // thread, and the window's destructor would wait for it for ever (issue 19): after 3 s the
    // editor ends without waiting — nothing of the designer's is left to lose.
    QString who;
    if (!window.finishWorkers(3000, &who)) {
        std::fprintf(stderr, "callipack: %s is still running after its deadline; quitting without waiting for it\n",
                     qPrintable(who));
        std::fflush(stderr);
        std::_Exit(status);
    }
    return status;
}
