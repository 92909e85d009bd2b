// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: io::parseProject on arbitrary bytes. Any input must give either a project or
// an error message — never a crash, a sanitizer report, a hang or an unbounded allocation.
#include <callipack/io/project_file.h>

#include <QtGlobal>

#include <cstddef>
#include <cstdint>
#include <cstdlib>

// Qt's warnings (libpng's complaints, JSON errors) would flood the log and slow every run.
extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    qInstallMessageHandler([](QtMsgType, const QMessageLogContext &, const QString &) {});
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    QString error;
    const auto project = callipack::io::parseProject(bytes, &error);
    if (!project && error.isEmpty())
        std::abort(); // a rejection must say why
    if (project) {
        // What we accepted must serialize and read back.
        QString again;
        const QByteArray out = callipack::io::serializeProject(*project);
        if (!callipack::io::parseProject(out, &again))
            std::abort();
    }
    return 0;
}
