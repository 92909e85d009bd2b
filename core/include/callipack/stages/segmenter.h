// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/progress.h>
#include <callipack/stages/stage_error.h>

#include <QImage>
#include <QVariantMap>
#include <QtPlugin>

namespace callipack::stages {

/// What a segmentation works on (§3.1): the photo and the designer's marks.
struct SegmentationInput {
    QImage photo;      ///< RGB32 or ARGB32
    QImage foreground; ///< Grayscale8 of the photo's size, non-zero = marked as object
    QImage background; ///< Grayscale8 of the photo's size, non-zero = marked as background
};

/// Extracts the object the strokes mark from a photo (Lazy Snapping, GrabCut, …).
class Segmenter
{
public:
    virtual ~Segmenter() = default;
    /// The unblurred object mask: Grayscale8 of the photo's size, 255 object, 0 background.
    /// Throws StageError for input it cannot segment, Canceled when progress is canceled.
    virtual QImage segment(const SegmentationInput &input, const QVariantMap &parameters,
                           Progress &progress) const = 0;
};

} // namespace callipack::stages

#define CALLIPACK_SEGMENTER_IID "org.callipack.Segmenter/1.0"
Q_DECLARE_INTERFACE(callipack::stages::Segmenter, CALLIPACK_SEGMENTER_IID)
