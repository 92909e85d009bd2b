// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What happens to the designer's choices when the subregions are made again (issue 18,
// "nothing is lost silently", "choices are locks"): a locked glyph — a candidate picked in the
// browser, a glyph edited by hand — survives a re-subdivision, kept as it was or re-fitted to its
// letter's new subregion. This goes beyond the paper, whose pipeline (§3) runs forward only.
#include <callipack/core_export.h>
#include <callipack/model/project.h>
#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/progress.h>

#include <QPainterPath>
#include <QTransform>

namespace callipack::geometry { class GlyphProvider; }

namespace callipack::stages {

/// What a re-subdivision does with the locked glyphs.
enum class LockedGlyphPolicy {
    Keep,  ///< put back as they were (they may no longer fit their new subregions)
    Refit, ///< a picked candidate re-warped into the new subregion (same typeface, glyph and
           ///< warper, best shift); a hand-edited outline carried onto it by an affine map
};

/// "keep" or "refit".
CALLIPACK_CORE_EXPORT QString lockedGlyphPolicyName(LockedGlyphPolicy policy);
/// The policy of a name lockedGlyphPolicyName() gives, or nullopt.
CALLIPACK_CORE_EXPORT std::optional<LockedGlyphPolicy> lockedGlyphPolicyFromName(const QString &name);

/// The affine map that carries one region onto another by their moments: the first region's
/// centroid onto the second's, and its inertia ellipse onto the second's (no turn: both square
/// roots are symmetric). The identity for a degenerate region.
CALLIPACK_CORE_EXPORT QTransform momentMap(const QPolygonF &from, const QPolygonF &to);

/// A hand-edited outline carried from its old subregion into the new one: momentMap() of the
/// two, then shrunk about its own centre — or moved onto the region's most interior point where
/// the region bends away from that centre — in steps of 4 %, down to half, until at most 1 % of
/// its ink lies outside `to`. The outline's nodes, and so the designer's edit, are kept.
CALLIPACK_CORE_EXPORT QPainterPath refitOutline(const QPainterPath &outline, const QPainterPath &from,
                                                const QPainterPath &to, double tolerance = 0.25);

struct LockedGlyphsOutcome {
    int kept = 0;      ///< locked glyphs put back as they were
    int refitted = 0;  ///< locked glyphs re-fitted to their new subregions
    int dropped = 0;   ///< unlocked glyphs dropped (they were fitted to the old subregions)
    /// Locked glyphs that could not be re-fitted (their candidate no longer warps, say): kept as
    /// they were, and listed here.
    QVector<LetterFailure> failed;
};

/// After a re-subdivision (`data` holds the new subregions), the glyphs of `before` (those of
/// the old subregions `oldSubregions`) become `data.glyphs`: the locked ones kept or re-fitted
/// by `policy`, the others dropped. Refit needs `glyphs` and `settings` (the match settings,
/// for the picked candidates' re-warp); without them it keeps. A letter without a new subregion
/// keeps its glyph as it was. Throws Canceled when progress is canceled.
CALLIPACK_CORE_EXPORT LockedGlyphsOutcome restoreLockedGlyphs(model::ProjectData &data,
                                                             const QVector<model::Subregion> &oldSubregions,
                                                             const QVector<model::WarpedGlyph> &before,
                                                             LockedGlyphPolicy policy,
                                                             const geometry::GlyphProvider *glyphs,
                                                             const MatchSettings *settings, Progress &progress);

/// The number of locked glyphs in `glyphs`.
CALLIPACK_CORE_EXPORT int lockedGlyphCount(const QVector<model::WarpedGlyph> &glyphs);

} // namespace callipack::stages
