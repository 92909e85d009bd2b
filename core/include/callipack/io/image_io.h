// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <QByteArray>
#include <QImage>
#include <QPair>
#include <QString>
#include <QVector>

#include <optional>

namespace callipack::io {

/// The largest image Callipack accepts: each side and the pixel count. Checked from the file
/// header before any pixel is decoded, so a file that claims 40000×40000 is refused cheaply.
struct ImageLimits {
    static constexpr int maxSide = 16384;
    static constexpr qint64 maxPixels = 64LL * 1024 * 1024;
    /// Pixels a file may declare per byte it holds. A real picture compresses less (a 24 MP
    /// silhouette: JPEG 150, PNG 1,200, lossless WebP 8,700 pixels a byte); a 35-byte GIF that
    /// declares 16000 × 4000 pixels (1.8 million a byte) is a decompression bomb.
    static constexpr qint64 maxPixelsPerByte = 100000;
    /// The largest SVG read as an image or a shape (after any decompression: gzip is refused).
    static constexpr qint64 maxSvgBytes = 16LL * 1024 * 1024;
};

/// Reads an image file (any format Qt reads), refusing missing, empty, corrupt and oversized
/// files, decompression bombs, gzip-compressed data and SVG that refers to anything outside
/// itself (svgProblem), with a one-line message naming the file.
CALLIPACK_CORE_EXPORT std::optional<QImage> readImage(const QString &fileName, QString *error);
/// Decodes image bytes as readImage() does; `what` names the data in messages (a file name or a
/// project field). With `pngOnly`, anything but PNG data is refused (a project's images).
CALLIPACK_CORE_EXPORT std::optional<QImage> decodeImage(const QByteArray &data, const QString &what,
                                                        QString *error, bool pngOnly = false);
/// Why SVG bytes are not read, or empty when they may be (issue 19, item 2): not well-formed
/// XML, gzip-compressed (its size is not known before inflating), larger than
/// ImageLimits::maxSvgBytes, an entity declaration, an `<image>` or `<feImage>` element, an
/// `href` that is not a fragment of the document itself ("#id"), or a CSS `url()` that is not.
CALLIPACK_CORE_EXPORT QString svgProblem(const QByteArray &svg);
/// PNG bytes of an image (deterministic for equal images).
CALLIPACK_CORE_EXPORT QByteArray encodePng(const QImage &image);
/// Writes bytes atomically (QSaveFile): on failure the file at fileName is untouched.
CALLIPACK_CORE_EXPORT bool writeFileAtomically(const QString &fileName, const QByteArray &bytes,
                                               QString *error);
/// Writes an image atomically in the format its suffix names (png, jpg, …).
CALLIPACK_CORE_EXPORT bool writeImage(const QImage &image, const QString &fileName, QString *error);
/// The bytes writeImage() would write for `fileName`'s suffix; nullopt with *error when the
/// image cannot be encoded so.
CALLIPACK_CORE_EXPORT std::optional<QByteArray> encodeImage(const QImage &image, const QString &fileName,
                                                            QString *error);

/// Several files written as one (issue 19, item 7): each goes to a temporary file beside its
/// path, and only when every one is written in full are they renamed into place; if one fails,
/// every path is left as it was, and the error names the file and the cause (a full disk with
/// the space free and needed, a permission, …). Two outputs to one path are refused.
class CALLIPACK_CORE_EXPORT OutputBatch
{
public:
    /// Adds a file to write; the bytes are kept until commit().
    void add(const QString &fileName, const QByteArray &bytes);
    /// Writes them all or none.
    bool commit(QString *error);

private:
    QVector<QPair<QString, QByteArray>> m_files;
};

/// Why a write of `bytes` bytes to `fileName` failed, from the file's error string and the
/// space free where it goes (`freeBefore`, measured before writing, or now when negative):
/// "the disk is full (10 kB free, 2 MB needed)", a read-only file system, a missing folder, no
/// permission.
CALLIPACK_CORE_EXPORT QString writeFailure(const QString &fileName, qint64 bytes, const QString &errorString,
                                           qint64 freeBefore = -1);

} // namespace callipack::io
