// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "jobs/stage_runner.h"

#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/locked_glyphs.h>

#include <QCoreApplication>
#include <QPainterPath>
#include <QVariantMap>
#include <QVector>

#include <memory>
#include <optional>

namespace callipack::geometry { class GlyphProvider; }
namespace callipack::stages { class Segmenter; class Subdivider; }

namespace callipack::app {

/// The editor's stage runs as StageRunner work, the same steps the CLI takes (§3.2–3.4). Each
/// captures what it needs by value (plugins and the glyph provider by pointer: they must outlive
/// the run) and changes only the parts it names.
class StageJobs
{
    Q_DECLARE_TR_FUNCTIONS(StageJobs)
public:
    /// Automatic placement: new seeds for every letter (parts: Letters).
    static StageRunner::Work placement(const stages::Subdivider *subdivider,
                                       QVector<QPainterPath> letterShapes, QVariantMap parameters);
    /// What a re-subdivision does with the locked glyphs (issue 18): the policy, and for Refit
    /// the match settings and glyph provider that re-warp picked candidates. `outcome` is filled
    /// on the worker thread and read after the run finishes.
    struct LockedGlyphs {
        stages::LockedGlyphPolicy policy = stages::LockedGlyphPolicy::Keep;
        std::optional<stages::MatchSettings> settings;
        const geometry::GlyphProvider *glyphs = nullptr;
        std::shared_ptr<stages::LockedGlyphsOutcome> outcome;
    };
    /// Subdivision from the current seeds with at most `iterations` relaxation steps: relaxed
    /// seeds and one subregion per letter; the warped glyphs, fitted to the old subregions, are
    /// dropped, but for the locked ones, which `locked` keeps or re-fits (parts: Letters |
    /// Subregions | Glyphs).
    static StageRunner::Work subdivision(const stages::Subdivider *subdivider,
                                         QVector<QPainterPath> letterShapes, QVariantMap parameters,
                                         int iterations, std::optional<LockedGlyphs> locked = std::nullopt);
    /// §3.1: the object mask from the photo and the strokes, and the container it gives with the
    /// project's blur σ and threshold (parts: ObjectMask | Container).
    static StageRunner::Work segmentation(const stages::Segmenter *segmenter, QVariantMap parameters);
    /// Warp & match of the given letters (all when empty); the other letters keep their glyphs
    /// (parts: Glyphs). A letter that cannot be matched keeps what it had and is listed in
    /// *failures (filled on the worker thread, read after the run finishes), the others are
    /// matched (issue 15).
    static StageRunner::Work matching(stages::MatchSettings settings,
                                      const geometry::GlyphProvider *glyphs, QVector<int> letters,
                                      std::shared_ptr<QVector<stages::LetterFailure>> failures);
};

} // namespace callipack::app
