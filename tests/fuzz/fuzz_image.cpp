// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the container image loader — io::decodeImage, then io::containerFromImage
// with InsideMode::Automatic — on arbitrary bytes. No QGuiApplication is needed for QImage
// decoding of the built-in formats (PNG, BMP, GIF, JPEG, PPM, XBM, XPM).
#include <callipack/io/container_image.h>
#include <callipack/io/image_io.h>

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
    const auto image = callipack::io::decodeImage(bytes, QStringLiteral("fuzz input"), &error);
    if (!image) {
        if (error.isEmpty())
            std::abort();
        return 0;
    }
    QString containerError;
    const auto container = callipack::io::containerFromImage(
        *image, callipack::io::InsideMode::Automatic, &containerError);
    if (!container && containerError.isEmpty())
        std::abort();
    if (container)
        (void)callipack::io::insidePixelCount(*container);
    return 0;
}
