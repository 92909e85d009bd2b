// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <QImage>
#include <QString>

#include <optional>

namespace callipack::io {

/// Which side of a container image is the inside.
enum class InsideMode {
    Automatic, ///< opaque side when the image has transparency, else the side not dominating the border
    Dark,      ///< dark pixels (luminance < 128) are inside — the paper's black shape on white
    Light,     ///< light pixels are inside — white-on-black masks
    Alpha,     ///< opaque pixels (alpha ≥ 128) are inside
};

/// Parses "auto", "dark", "light" or "alpha".
CALLIPACK_CORE_EXPORT std::optional<InsideMode> insideModeFromString(const QString &text);

/// Turns any image into the model's bi-level container (Grayscale8, 0 inside, 255 outside).
/// nullopt with *error when nothing is inside (an empty container).
CALLIPACK_CORE_EXPORT std::optional<QImage> containerFromImage(const QImage &image, InsideMode mode,
                                                               QString *error);

/// Number of inside pixels of a model container.
CALLIPACK_CORE_EXPORT qint64 insidePixelCount(const QImage &container);

} // namespace callipack::io
