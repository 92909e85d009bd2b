// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/segmenter.h>

#include <QObject>

namespace callipack::segment {

/// The `segment-grabcut` plugin: OpenCV's GrabCut (Rother, Kolmogorov & Blake 2004) seeded from
/// the strokes (docs/segmentation.md). Strokes are definite labels; every other pixel starts as
/// probable object when it is geodesically nearer (in colour) to a foreground stroke than to a
/// background one, else probable background. Large photos are segmented at a working size and
/// refined at full resolution in a band along the boundary.
class GrabCutSegmenter : public QObject, public stages::Segmenter
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_SEGMENTER_IID FILE "segment_grabcut.json")
    Q_INTERFACES(callipack::stages::Segmenter)
public:
    /// The unblurred object mask (Grayscale8, 255 object); StageError for bad input.
    QImage segment(const stages::SegmentationInput &input, const QVariantMap &parameters,
                   stages::Progress &progress) const override;
};

} // namespace callipack::segment
