// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/segmenter.h>

#include <QObject>

namespace callipack::segment {

/// The `segment-lazysnapping` plugin: Lazy Snapping (Li, Sun, Tang & Shum, SIGGRAPH 2004), the
/// segmentation the paper uses (§3.1). A watershed over-segmentation into small regions; K-means
/// clusters of the foreground and background stroke colours; a graph cut over the regions
/// (likelihood d_F/(d_F+d_B), smoothness 1/(1+‖ΔC‖²) along shared boundaries, strokes as hard
/// constraints) with Boost.Graph's boykov_kolmogorov_max_flow; then a pixel graph cut in a band
/// along the boundary (docs/segmentation.md).
class LazySnappingSegmenter : public QObject, public stages::Segmenter
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_SEGMENTER_IID FILE "segment_lazysnapping.json")
    Q_INTERFACES(callipack::stages::Segmenter)
public:
    /// The unblurred object mask (Grayscale8, 255 object); StageError for bad input.
    QImage segment(const stages::SegmentationInput &input, const QVariantMap &parameters,
                   stages::Progress &progress) const override;
};

} // namespace callipack::segment
