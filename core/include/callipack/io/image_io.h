// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <QByteArray>
#include <QImage>
#include <QString>

#include <optional>

namespace callipack::io {

/// The largest image Callipack accepts: each side and the pixel count. Checked from the file
/// header before any pixel is decoded, so a file that claims 40000×40000 is refused cheaply.
struct ImageLimits {
    static constexpr int maxSide = 16384;
    static constexpr qint64 maxPixels = 64LL * 1024 * 1024;
};

/// Reads an image file (any format Qt reads), refusing missing, empty, corrupt and oversized
/// files with a one-line message naming the file.
CALLIPACK_CORE_EXPORT std::optional<QImage> readImage(const QString &fileName, QString *error);
/// Decodes image bytes; `what` names the data in messages (a file name or a project field).
CALLIPACK_CORE_EXPORT std::optional<QImage> decodeImage(const QByteArray &data, const QString &what,
                                                        QString *error);
/// PNG bytes of an image (deterministic for equal images).
CALLIPACK_CORE_EXPORT QByteArray encodePng(const QImage &image);
/// Writes bytes atomically (QSaveFile): on failure the file at fileName is untouched.
CALLIPACK_CORE_EXPORT bool writeFileAtomically(const QString &fileName, const QByteArray &bytes,
                                               QString *error);
/// Writes an image atomically in the format its suffix names (png, jpg, …).
CALLIPACK_CORE_EXPORT bool writeImage(const QImage &image, const QString &fileName, QString *error);

} // namespace callipack::io
