// SPDX-License-Identifier: GPL-3.0-or-later
// callipack: the calligraphic packing editor.
#include "canvas_view.h"
#include "main_window.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QTimer>

#include <cstdio>

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Callipack"));
    QApplication::setApplicationName(QStringLiteral("callipack"));
    QApplication::setApplicationDisplayName(QStringLiteral("Callipack"));
    QApplication::setApplicationVersion(QStringLiteral(CALLIPACK_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("org.callipack.Callipack"));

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
    parser.process(app);

    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1)
        parser.showHelp(1);
    const QString screenshot = parser.value(screenshotOption);

    callipack::app::MainWindow window;
    if (screenshot.isEmpty())
        window.readSettings();
    // A file that cannot be opened is reported by the window, which stays on an empty document.
    if (!positional.isEmpty()) {
        const QString fileName = QDir::current().absoluteFilePath(positional.constFirst());
        window.openFile(QDir::cleanPath(fileName));
    }
    window.show();

    if (!screenshot.isEmpty()) {
        QTimer::singleShot(300, &window, [&window, &screenshot] {
            window.canvas()->fitToWindow();
            QApplication::processEvents();
            const bool ok = window.grab().save(screenshot);
            if (!ok)
                std::fprintf(stderr, "callipack: cannot write %s\n", qPrintable(screenshot));
            QApplication::exit(ok ? 0 : 1);
        });
    } else {
        QObject::connect(&app, &QApplication::aboutToQuit, &window,
                         [&window] { window.writeSettings(); });
    }
    return QApplication::exec();
}
