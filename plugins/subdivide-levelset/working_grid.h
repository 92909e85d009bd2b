// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The subdivision's working grid (issue 16, item 2): growth and relaxation run on a grid sized by
// the letter count, not by the photograph — a 16 MP container and its 0.5 MP copy give the same
// clusters, one a 30th of the work — and one full-resolution pass then puts the clusters back in
// the container's frame: a label per pixel from the working labels around it (bilinear votes, so
// boundaries do not come out as stairs), the container's own edge and exclusions at full
// resolution, and a narrow band at that edge grown into from the clusters beside it. Our own
// code: resampling a label image with votes is not something OpenCV offers (cv::resize
// interpolates values, which mixes label numbers).
#include "raster.h"

#include <callipack/model/types.h>

#include <QImage>
#include <QVector>

#include <opencv2/core.hpp>

#include <vector>

namespace callipack::subdivide {

/// Working-grid inside pixels per letter aimed at (the `workingPixels` parameter's default), and
/// the fewest letters counted: a working grid has at least kLeastWorkingLetters × that.
inline constexpr int kWorkingPixelsPerLetter = 20000;
inline constexpr int kLeastWorkingLetters = 10;

/// The inside pixels a working grid for `letters` letters aims at, pixelsPerLetter each
/// (0: none, the container is used as it is).
inline double workingTarget(int letters, int pixelsPerLetter)
{
    return double(letters < kLeastWorkingLetters ? kLeastWorkingLetters : letters) * pixelsPerLetter;
}

/// A container and its curves on the working grid, and the map between the two frames.
struct WorkingGrid {
    double sx = 1.0;                          ///< working pixels per container pixel, across
    double sy = 1.0;                          ///< … and down
    QImage container;                         ///< working frame, Grayscale8, 0 inside
    QVector<model::ConstraintCurve> constraints; ///< working frame
    /// Whether the working grid is smaller than the container (false: the container itself).
    bool scaled() const { return sx < 1.0 || sy < 1.0; }
    /// The seed in the working frame (position and size scaled, angle kept), and back.
    model::Seed toWorking(const model::Seed &seed) const;
    model::Seed toContainer(const model::Seed &seed) const;
    /// A length of the working frame in container pixels (the mean of the two axes).
    double toContainerLength(double length) const;
};

/// The working grid of a container whose usable pixels are `usable` (its inside less the
/// exclusion curves among `constraints`, insideMask and constraintMasks), for `letters` letters and
/// workingTarget(letters, pixelsPerLetter) working pixels (0: full resolution). Not scaled when
/// the container has no more usable pixels than that, or when scaling would lose more than
/// 2 % of the usable pixels (a container of many specks or hairlines).
WorkingGrid workingGrid(const QImage &container, const QVector<model::ConstraintCurve> &constraints,
                        const cv::Mat1b &usable, int letters, int pixelsPerLetter);

/// The working labels (CV_16U, 0 none, i + 1 letter i) in the container's frame: each pixel
/// takes the label with the largest bilinear weight among the four working pixels around its
/// centre, labels 0 not voting; pixels not in `usable` get 0; usable pixels left without a label
/// within `band` pixels of a labelled one take the label of the nearest (4-connected), so the
/// clusters reach the container's full-resolution edge. With pixelArea non-empty (word regions:
/// the area of each pixel, row-major) and letterArea (per letter), a pixel takes only a label of
/// its own area. Forced-cluster masks (container frame, boxed) each end in one cluster, the one
/// holding most of their pixels. With `storage` the labels are written into the pixels of a new
/// Grayscale16 image there (what the subdivision returns, so a 24-megapixel container's 48 MB of
/// labels are not copied; issue 16); std::bad_alloc when it cannot be had.
cv::Mat1w upsampleLabels(const cv::Mat1w &working, const WorkingGrid &grid, const cv::Mat1b &usable,
                         int band, const std::vector<uint8_t> &pixelArea,
                         const std::vector<int> &letterArea, const std::vector<BoxedMask> &forced,
                         QImage *storage = nullptr);

} // namespace callipack::subdivide
