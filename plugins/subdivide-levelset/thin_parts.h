// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Thin parts of a container — legs, tails, tentacles, antennae too narrow for a letter to be read
// in — found before automatic placement and left out of the packing as exclusion curves, so that
// they are drawn from the container (as the paper draws Mona Lisa's nose and mouth, Fig. 11, and
// the airplane's propellers, Fig. 16b) instead of tearing the letter warped into them (issue 13).
// docs/placement.md § Thin parts.
#include <QPolygonF>
#include <QVector>

#include <opencv2/core.hpp>

namespace callipack::subdivide {

struct ThinParts {
    cv::Mat1b excluded;        ///< the parts' pixels (255), the container's size
    QVector<QPolygonF> curves; ///< one closed exclusion curve per part, container frame
    double letterHeight = 0.0; ///< the letter height the widths were compared with, px
    double width = 0.0;        ///< parts narrower than this were thin, px
    int usableBefore = 0;      ///< usable pixels before and after
    int usableAfter = 0;
};

/// The thin parts of `usable` (255 = inside and outside the designer's exclusions) for `letters`
/// letters: every part of the shape that an opening with a disc of diameter `fraction` × the
/// letter height removes and that reaches out from what remains by more than 1.5 radii (not a
/// rounded corner), and every remaining piece too small for a letter. The letter height is
/// that of a letter whose box covers half of its share of the shape. Nothing when `fraction` is 0,
/// or when leaving the parts out would take more than half of the shape. A container with more
/// usable pixels than workingTarget(letters, workingPixels) is looked at on a working grid of
/// that size (working_grid.h), the curves scaled back.
ThinParts findThinParts(const cv::Mat1b &usable, int letters, double fraction,
                        int workingPixels);

} // namespace callipack::subdivide
