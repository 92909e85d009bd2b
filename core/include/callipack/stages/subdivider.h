// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/model/types.h>
#include <callipack/stages/progress.h>
#include <callipack/stages/stage_error.h>

#include <QImage>
#include <QPainterPath>
#include <QVariantMap>
#include <QtPlugin>

namespace callipack::stages {

/// What a subdivision works on (§3.2).
struct SubdivisionInput {
    QImage container;                     ///< Grayscale8, 0 inside, 255 outside
    QVector<model::Seed> seeds;           ///< one per letter
    QVector<QPainterPath> letterShapes;   ///< each letter's glyph in em units at the origin;
                                          ///< model::seedTransform(seed) places it
    QVector<model::ConstraintCurve> constraints;
    int iterations = 0;                   ///< relaxation steps to run; 0 grows once, no relaxing
};

/// What a subdivision produces.
struct SubdivisionResult {
    QVector<model::Seed> seeds;           ///< after relaxation (moved to centroids, rescaled)
    QImage labels;                        ///< Grayscale16: 0 no letter, i + 1 letter i
    QVector<QPainterPath> subregions;     ///< one closed path per letter, container frame
    int iterationsRun = 0;
    double lastMovement = 0.0;            ///< largest seed movement in the last step, pixels
};

/// Divides the container among the letters (level-set growth + Lloyd relaxation, …).
class Subdivider
{
public:
    virtual ~Subdivider() = default;
    /// Grows one subregion per seed until the container is consumed, relaxing the seeds
    /// `input.iterations` times. Throws StageError for unusable input, Canceled on cancel.
    virtual SubdivisionResult subdivide(const SubdivisionInput &input,
                                        const QVariantMap &parameters,
                                        Progress &progress) const = 0;
};

} // namespace callipack::stages

#define CALLIPACK_SUBDIVIDER_IID "org.callipack.Subdivider/1.0"
Q_DECLARE_INTERFACE(callipack::stages::Subdivider, CALLIPACK_SUBDIVIDER_IID)
