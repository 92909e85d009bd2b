// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One relaxation step of §3.2 in the style of the modified Lloyd's method of Hiller et al.
// (2003): each letter moves to the centroid of its cluster and is rescaled to fit snugly in it.
#include <callipack/model/types.h>

#include <QPainterPath>
#include <QVector>

#include <opencv2/core.hpp>

namespace callipack::subdivide {

/// How a relaxation step moves and scales the letters.
struct RelaxationSettings {
    double snugness = 0.85;  ///< fraction of the largest fitting scale a letter is given
    bool autoOrient = false; ///< turn letters to their clusters' principal axes
    bool oneTypeSize = true; ///< cap every letter at the word's median fitting scale
};

/// What one relaxation step produced.
struct RelaxationStep {
    QVector<model::Seed> seeds; ///< moved, rescaled (and turned when auto-orienting)
    double movement = 0.0;      ///< largest distance a seed moved, pixels
};

/// Moves each letter i to the centroid of the pixels labelled i + 1 (or, when the centroid
/// falls outside the cluster, to the cluster pixel nearest to it among the deeper half of the
/// cluster), then gives it snugness × the largest scale at which its rotated bounding box fits
/// inside the cluster. Letters with an empty cluster keep their seed. Preconditions:
/// shapes.size() == seeds.size(), labels of CV_16U.
RelaxationStep relaxSeeds(const cv::Mat1w &labels, const QVector<QPainterPath> &shapes,
                          const QVector<model::Seed> &seeds, const RelaxationSettings &settings);

/// The largest scale (1 = 100 px per em) at which a box of emSize em units, centred at
/// position and turned by angleDegrees, lies inside the pixels labelled label (at most 1 % of
/// the box outside), searched up to maxScale (e.g. what the cluster's bounding box allows);
/// 0 when not even a tiny box fits.
double largestFittingScale(const cv::Mat1w &labels, ushort label, const QPointF &position,
                           double angleDegrees, const QSizeF &emSize, double maxScale);

/// The angle in degrees (clockwise, y down, in [−90°, 90°)) that turns a shape's principal axis
/// onto a cluster's, both given as axis angles in degrees; keeps letters upright-ish.
double uprightAngle(double clusterAxisDegrees, double shapeAxisDegrees);

} // namespace callipack::subdivide
