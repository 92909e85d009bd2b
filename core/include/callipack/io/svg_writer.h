// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/io/drawing.h>

#include <QByteArray>
#include <QColor>
#include <QString>

namespace callipack::io {

/// How a drawing becomes SVG.
struct SvgOptions {
    DrawingLayers layers;
    QColor background = Qt::white; ///< invalid for a transparent background
};

/// An SVG document with viewBox "0 0 W H" (the container's pixel frame): the container layer
/// `<g id="container">` holding `<path id="container-outline">`; the excluded part
/// `<g id="excluded">`, a `<use>` of that outline clipped to the exclusion curves
/// (`<clipPath id="exclusion-curves">`); subregions as `<path class="subregion" data-index="i">` in
/// `<g id="subregions">`, and glyphs in `<g id="glyphs">`, one
/// `<g class="glyph" data-index data-letter data-glyph data-font>` per letter holding its paths.
CALLIPACK_CORE_EXPORT QByteArray svgDocument(const Drawing &drawing, const SvgOptions &options);
/// SVG path data for a path, absolute coordinates with at most 2 decimals, a command letter
/// only where the command changes ("M0 0L2 0 2 1.5 0 1.5Z", "M0 0C1 0 2 1 2 2Z"); with
/// `axisLines`, horizontal and vertical lines as H and V ("M0 0H2V1.5H0Z": the container's
/// outline; glyphs keep x y pairs for readers that collect points).
CALLIPACK_CORE_EXPORT QByteArray svgPathData(const QPainterPath &path, bool axisLines = false);
/// Writes svgDocument() atomically.
CALLIPACK_CORE_EXPORT bool writeSvg(const Drawing &drawing, const SvgOptions &options,
                                    const QString &fileName, QString *error);

} // namespace callipack::io
