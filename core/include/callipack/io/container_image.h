// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <callipack/model/types.h>

#include <QImage>
#include <QString>
#include <QVector>

#include <optional>
#include <utility>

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

/// §3.1: the container from an unblurred object mask (Grayscale8, non-zero object). The mask
/// (object 255, background 0) is blurred with a Gaussian of standard deviation `sigma` pixels
/// (0 = no blur) and a pixel is inside when its blurred value is at least `threshold` (1..255):
/// a low threshold grows the shape, a high one shrinks it, 128 keeps the boundary in place.
/// Returns the model's container (Grayscale8, 0 inside, 255 outside) of the mask's size; a null
/// image for a null mask. sigma is clamped to [0, 256], threshold to [1, 255].
CALLIPACK_CORE_EXPORT QImage containerFromObjectMask(const QImage &objectMask, double sigma,
                                                     int threshold);

/// §3.1 as the paper writes it (Fig. 3c–d): the extracted object — the photo's grey inside the
/// mask, white outside it — blurred with a Gaussian of `sigma` pixels and thresholded by
/// brightness: a pixel is inside when its darkness (255 − blurred grey) is at least `threshold`.
/// So dark detail inside the object (a beard, eyes, a mouth on a lighter face) stays ink while
/// parts lighter than the threshold become holes; a lower threshold grows the container, as for
/// containerFromObjectMask. A null image for a null photo or mask or sizes that differ.
CALLIPACK_CORE_EXPORT QImage containerFromBrightness(const QImage &photo, const QImage &objectMask, double sigma,
                                                     int threshold);

/// The container of a segmented photo by its settings' mode: containerFromObjectMask for a
/// silhouette, containerFromBrightness for brightness.
CALLIPACK_CORE_EXPORT QImage containerFromObject(const QImage &photo, const QImage &objectMask,
                                                 const model::ContainerSettings &settings);

/// The designer's strokes rasterised: two Grayscale8 images of `size`, 255 where a foreground
/// (first) or background (second) stroke passes, 0 elsewhere. Each stroke is its polyline drawn
/// with its width, round caps and joins, without antialiasing; a one-point stroke is a dot.
CALLIPACK_CORE_EXPORT std::pair<QImage, QImage> strokeMasks(const QVector<model::Stroke> &strokes,
                                                            const QSize &size);

} // namespace callipack::io
