// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Rasters shared by the subdivision's parts. Every mask is CV_8U, 255 = set, 0 = clear, in the
// container's pixel frame (no padding: code that needs a border pads itself).
#include <callipack/model/types.h>

#include <QImage>
#include <QPainterPath>
#include <QTransform>

#include <opencv2/core.hpp>

#include <vector>

namespace callipack::subdivide {

/// The inside of a model container (Grayscale8, 0 inside) as a mask.
cv::Mat1b insideMask(const QImage &container);
/// A filled path (odd-even or winding, as the path says) transformed into the pixel frame,
/// rasterised at pixel centres without antialiasing.
cv::Mat1b rasterizePath(const QPainterPath &path, const QTransform &transform, cv::Size size);
/// A filled closed polygon (a constraint curve) in the pixel frame.
cv::Mat1b rasterizePolygon(const QPolygonF &polygon, cv::Size size);
/// The transform that places a letter's em-unit shape at its seed (centre of its bounding box on
/// the seed position; see SubdivisionInput).
QTransform letterTransform(const QPainterPath &shape, const model::Seed &seed);
/// Number of set pixels.
int countSet(const cv::Mat1b &mask);
/// The mask on a grid `scale` times as fine (each side rounded, at least 1): the area average,
/// set where at least half of it was, so the shape keeps its area and its edge to half a pixel.
cv::Mat1b downscaledMask(const cv::Mat1b &mask, double scale);

/// The areas of the 8-connected components of a mask's set pixels, in the order a raster scan
/// first meets them: the same as cv::connectedComponentsWithStats's CC_STAT_AREA, found on the
/// rows' runs (geometry::RowRunParts), so that no label image is needed (96 MB at 24 megapixels;
/// issue 16).
std::vector<int> componentAreas(const cv::Mat1b &mask);

/// A mask of part of the frame: `mask` covers `box` (within the frame) only.
struct BoxedMask {
    cv::Rect box;
    cv::Mat1b mask;
};

/// At most this many forced-cluster curves take part in one subdivision (issue 19, item 5: 2.8 MB
/// of them reached 3.78 GB when each was a full-frame mask); more is a stage error.
inline constexpr int kMaxForcedClusterCurves = 256;

/// The prepared constraint masks of a subdivision.
struct ConstraintMasks {
    cv::Mat1b excluded;                 ///< union of exclusion curves; empty when there is none
    std::vector<BoxedMask> forced;      ///< one per forced-cluster curve, its bounding box only
    std::vector<cv::Mat1b> wordRegions; ///< one per word region (issue 14), in curve order
};
/// Rasterises the constraint curves; throws stages::StageError for more than
/// kMaxForcedClusterCurves forced-cluster curves.
ConstraintMasks constraintMasks(const QVector<model::ConstraintCurve> &curves, cv::Size size);
/// Clears in `mask` the pixels `excluded` marks (a ConstraintMasks::excluded, perhaps empty).
void clearExcluded(cv::Mat1b &mask, const cv::Mat1b &excluded);

} // namespace callipack::subdivide
