// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the command line's side files — io::parseSeeds (for 1 to 8 letters, the
// count taken from the first byte) and io::parseConstraints — on arbitrary bytes (issue 19,
// item 7). A refusal must come with a message; accepted seeds must be finite and as many as
// asked for, accepted curves closed polygons of at least 3 finite points.
#include <callipack/io/seeds_file.h>

#include <QtGlobal>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    qInstallMessageHandler([](QtMsgType, const QMessageLogContext &, const QString &) {});
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    const int letters = size > 0 ? 1 + data[0] % 8 : 1;
    QString error;
    const auto seeds = callipack::io::parseSeeds(bytes, letters, &error);
    if (!seeds && error.isEmpty())
        std::abort();
    if (seeds) {
        if (seeds->size() != letters)
            std::abort();
        for (const auto &s : *seeds)
            if (!std::isfinite(s.position.x()) || !std::isfinite(s.position.y()) || !std::isfinite(s.angle)
                || !(s.scale > 0) || !std::isfinite(s.scale))
                std::abort();
        (void)callipack::io::serializeSeeds(*seeds);
    }
    error.clear();
    const auto curves = callipack::io::parseConstraints(bytes, &error);
    if (!curves && error.isEmpty())
        std::abort();
    if (curves)
        for (const auto &c : *curves) {
            if (c.polygon.size() < 3)
                std::abort();
            for (const QPointF &p : c.polygon)
                if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
                    std::abort();
        }
    return 0;
}
