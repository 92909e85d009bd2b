// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The last paragraph of §3.2: subregions of pixels become editable vector paths — smoothed by
// morphological opening and closing, shrunk apart, and traced (the paper names Autotrace; we use
// potrace, which produces the same kind of Bézier outline).
#include <callipack/stages/progress.h>

#include <QPainterPath>
#include <QPointF>
#include <QStringList>
#include <QVector>

#include <opencv2/core.hpp>

namespace callipack::subdivide {

/// How regions are smoothed and traced.
struct RegionPathSettings {
    int smoothIterations = 2;     ///< open + close passes
    int smoothKernel = 5;         ///< elliptical kernel diameter of those passes, pixels
    int gapKernel = 3;            ///< elliptical kernel diameter of the three shrink passes
    double curveTolerance = 0.2;  ///< potrace opttolerance
    double cornerThreshold = 1.0; ///< potrace alphamax
};

/// One closed path per letter i (label i + 1 of labels, CV_16U) in the container's pixel frame:
/// the region smoothed, shrunk, cut to the one piece holding seeds[i] (or the largest), and
/// traced; holes are subpaths, to be filled odd-even (the path's fill rule). A region that
/// vanishes in smoothing is traced unsmoothed instead, with a note. usable is the mask
/// (255 = usable) the smoothing may not leave. Polls progress (may be null).
QVector<QPainterPath> regionPaths(const cv::Mat1w &labels, const cv::Mat1b &usable,
                                  const QVector<QPointF> &seeds,
                                  const RegionPathSettings &settings, QStringList *notes,
                                  const stages::Progress *progress);

/// Smooths and shrinks one region mask in place (§3.2: open and close smoothIterations times,
/// then three shrink passes), never leaving allowed. The mask needs a clear border of
/// settings.smoothKernel pixels.
void smoothRegion(cv::Mat1b &mask, const cv::Mat1b &allowed, const RegionPathSettings &settings);

/// The 4-connected piece of mask holding pixel seed, unless a piece more than twice its size
/// exists; otherwise (or when seed is on no piece) the largest piece. Empty mask stays empty.
cv::Mat1b keepOnePiece(const cv::Mat1b &mask, cv::Point seed);
/// keepOnePiece by OpenCV's labelling, as it was before issue 16: what keepOnePiece (on row
/// runs) falls back to when the two largest pieces are exactly as large, and its reference.
cv::Mat1b keepOnePieceByLabels(const cv::Mat1b &mask, cv::Point seed);

/// Traces a mask (255 = ink) with potrace into a closed odd-even path, shifted by offset (the
/// mask's top-left corner in the target frame, y down). Empty when potrace finds no outline.
QPainterPath traceMask(const cv::Mat1b &mask, const QPointF &offset, double curveTolerance,
                       double cornerThreshold, int turdSize = 2);

} // namespace callipack::subdivide
