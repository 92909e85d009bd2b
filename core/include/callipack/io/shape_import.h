// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <QByteArray>
#include <QPainterPath>
#include <QString>

#include <optional>

namespace callipack::io {

/// The largest SVG file read as a shape (bytes).
inline constexpr qint64 kMaxShapeFileSize = 16 * 1024 * 1024;

/// A custom "letter" from an SVG drawing (§5: the paper packs musical symbols and seal-script
/// characters as well as letters): QtSvg renders it, what it inks (opaque pixels — or, when the
/// drawing covers its whole canvas, the dark ones) is traced with potrace, and the outline is
/// scaled to the em square of a glyph: 0.7 em high (a capital's height), its base on y = 0, y
/// down, odd-even filled. nullopt with *error for a file that is missing, too large, not SVG, or
/// draws nothing.
CALLIPACK_CORE_EXPORT std::optional<QPainterPath> shapeFromSvg(const QString &fileName, QString *error);
/// The same from the SVG's bytes; `name` heads the error messages.
CALLIPACK_CORE_EXPORT std::optional<QPainterPath> shapeFromSvgData(const QByteArray &svg, const QString &name,
                                                                   QString *error);

} // namespace callipack::io
