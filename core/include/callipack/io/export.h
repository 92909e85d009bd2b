// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/io/drawing.h>

#include <QByteArray>
#include <QColor>
#include <QString>
#include <QStringList>

#include <optional>

namespace callipack::io {

/// How a drawing is exported. Every format draws the same layers in the container's pixel
/// frame: SVG (viewBox), PDF (page = frame, 1 px = 1 pt), PostScript and EPS (page / bounding
/// box = frame), PNG (`scale` output pixels per container pixel).
struct ExportOptions {
    DrawingLayers layers;
    QColor background = Qt::white; ///< invalid: transparent (PNG, SVG) or no background (PDF, PS)
    double scale = 1.0;            ///< PNG only
};

/// The formats export() writes, by file suffix: svg, pdf, ps, eps, png.
CALLIPACK_CORE_EXPORT QStringList exportSuffixes();
/// Whether a file name ends in one of exportSuffixes() (case-insensitive).
CALLIPACK_CORE_EXPORT bool isExportFileName(const QString &fileName);

/// The bytes of a drawing in a format (one of exportSuffixes()); nullopt with *error for an
/// unknown format or an image too large to allocate.
CALLIPACK_CORE_EXPORT std::optional<QByteArray> exportBytes(const Drawing &drawing, const QString &format,
                                                            const ExportOptions &options, QString *error);
/// Writes a drawing to a file in the format its suffix names, atomically: on failure the file at
/// fileName is untouched.
CALLIPACK_CORE_EXPORT bool exportDrawing(const Drawing &drawing, const QString &fileName,
                                         const ExportOptions &options, QString *error);

/// A PostScript (Level 2) document of a drawing; `eps` writes EPSF-3.0 with the bounding box.
/// Opacity is not representable in PostScript: translucent colours are drawn opaque.
CALLIPACK_CORE_EXPORT QByteArray postScriptDocument(const Drawing &drawing, const ExportOptions &options,
                                                    bool eps);
/// A vector PDF of a drawing (QPdfWriter), one page the size of the container frame.
CALLIPACK_CORE_EXPORT QByteArray pdfDocument(const Drawing &drawing, const ExportOptions &options);
/// An antialiased raster of a drawing, `options.scale` pixels per container pixel.
CALLIPACK_CORE_EXPORT std::optional<QImage> rasterImage(const Drawing &drawing, const ExportOptions &options,
                                                        QString *error);

} // namespace callipack::io
