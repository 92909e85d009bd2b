// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// §3.2 applied to a project: what the CLI and the editor both do with a Subdivider's answers.
#include <callipack/core_export.h>
#include <callipack/model/project.h>
#include <callipack/stages/subdivider.h>

namespace callipack::stages {

/// What is wrong with the project's word regions (issue 14), or an empty string: a region naming
/// a word the text does not have, a word in two regions, two regions that overlap, a region with
/// no inside pixel of the container or too little room for its letters. Both stage functions
/// below throw it as a StageError.
CALLIPACK_CORE_EXPORT QString wordRegionProblem(const model::ProjectData &data);

/// Places the letters of `data` with the subdivider (reading order when none are given) and stores
/// the seeds, and the placement's exclusions as automatic constraint curves in place of those of
/// an earlier placement. Returns the plugin's result for its notes. Throws StageError when the
/// plugin returns a seed count other than the letters' or unusable seeds or curves.
CALLIPACK_CORE_EXPORT PlacementResult placeLettersInto(model::ProjectData &data, const QVector<QPainterPath> &letterShapes,
                                            const Subdivider &subdivider, const QVariantMap &parameters,
                                            Progress &progress);

/// Subdivides `data` with at most `iterations` relaxation steps and stores the relaxed seeds and
/// the subregions, replacing the old ones (the warped glyphs are left to the caller). Returns the
/// plugin's result for its notes and labels. Throws StageError when the result does not fit the
/// letters or the container.
CALLIPACK_CORE_EXPORT SubdivisionResult subdivideInto(model::ProjectData &data,
                                                      const QVector<QPainterPath> &letterShapes,
                                                      const Subdivider &subdivider, const QVariantMap &parameters,
                                                      int iterations, Progress &progress);

} // namespace callipack::stages
