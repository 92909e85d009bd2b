// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: Import Shape as Letter — io::shapeFromSvgData (the SVG scan, Qt SVG's
// renderer, potrace) on arbitrary bytes (issue 19, item 7). A refusal must come with a message;
// an accepted shape must be a non-empty path of finite points.
#include <callipack/io/shape_import.h>

#include <QGuiApplication>
#include <QtGlobal>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

// fontconfig (not instrumented) keeps its caches until exit: LeakSanitizer reported them once
// the 10-minute campaign ended (56 kB in 1,652 allocations, all inside libfontconfig).
extern "C" const char *__lsan_default_suppressions()
{
    return "leak:libfontconfig\n";
}

extern "C" int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    qInstallMessageHandler([](QtMsgType, const QMessageLogContext &, const QString &) {});
    // Text in an SVG needs fonts, and fonts a QGuiApplication (offscreen: no display).
    qputenv("QT_QPA_PLATFORM", "offscreen");
    static QGuiApplication app(*argc, *argv);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    QString error;
    const auto shape = callipack::io::shapeFromSvgData(bytes, QStringLiteral("fuzz input"), &error);
    if (!shape) {
        if (error.isEmpty())
            std::abort();
        return 0;
    }
    if (shape->isEmpty())
        std::abort();
    for (int i = 0; i < shape->elementCount(); ++i)
        if (!std::isfinite(shape->elementAt(i).x) || !std::isfinite(shape->elementAt(i).y))
            std::abort();
    return 0;
}
