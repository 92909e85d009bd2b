// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// §3.3–3.4 driven for a whole word: every candidate glyph (typeface × case) of every letter is
// warped into the letter's subregion at every cyclic shift of the correspondence, scored, and the
// cheapest kept. Candidates run in parallel.
#include <callipack/core_export.h>
#include <callipack/model/project.h>
#include <callipack/stages/judge.h>
#include <callipack/stages/matcher.h>
#include <callipack/stages/progress.h>
#include <callipack/stages/warper.h>

#include <QHash>
#include <QSet>
#include <QStringList>
#include <QVariantMap>

#include <optional>

namespace callipack::geometry { class GlyphProvider; }

namespace callipack::stages {

/// A warper offered beside MatchSettings::warper, with its plugin id and parameters.
struct AlternativeWarper {
    QString id;
    const Warper *warper = nullptr;
    QVariantMap parameters;
};

/// What the matching of a word uses besides the project.
struct MatchSettings {
    const Warper *warper = nullptr;
    const Matcher *matcher = nullptr;
    QVariantMap warperParameters;   ///< resolved against the warper's schema
    QVariantMap matcherParameters;  ///< resolved against the matcher's schema
    int samples = 100;              ///< n, points on C_i and R_i (§3.3: 100 is adequate)
    double flattenTolerance = 0.25; ///< px: curves of glyphs and subregions become polylines
    int threads = 0;                ///< 0: one per core
    /// Legibility gate on the rotation θ of the least-squares rigid fit (Δo = |θ|/π): shifts
    /// and candidates turned by more than this many radians are taken only when no unfolded one
    /// within it exists, so a glyph is never chosen on its side or upside down when a
    /// near-upright correspondence exists (§3.4: "a rotated letter may turn into a different
    /// letter entirely"). Among the admissible ones the cheapest Δ wins, as in the paper. π (or
    /// more) turns the gate off.
    double maxRotation = 0.25 * 3.14159265358979323846;
    /// A legibility judge (issue 13) and its parameters: with judgeRerank > 0 the first whole
    /// glyph of each of a letter's cheapest judgeRerank candidates is read, and the cheapest
    /// that reads as its letter is drawn. Null or 0: Δ and topology alone decide.
    const Judge *judge = nullptr;
    QVariantMap judgeParameters;
    int judgeRerank = 0;
    /// Further warpers (issue 13: the spine warp): every candidate glyph is also tried with each
    /// of them, and Δ chooses among all; a candidate names the one that drew it
    /// (GlyphCandidate::warper, empty for `warper`).
    QVector<AlternativeWarper> alternativeWarpers;
    /// After matching, glyphs that leave room in their subregions move up or down in it so that
    /// neighbouring letters of a line share a baseline (stages/baseline_alignment.h, issue 14).
    bool alignBaselines = true;
    /// Letters whose candidate is the designer's (issue 18, a locked glyph re-fitted to a new
    /// subregion): only the candidate of the same typeface, glyph and warper is tried for them,
    /// over its shifts, and the result is locked. A candidate no longer available (a typeface
    /// removed, a warper not loaded) fails the letter like a missing glyph.
    QHash<int, model::GlyphCandidate> keptCandidates;
};

/// How a correspondence ranks before its cost (lower is better): 0 unfolded and within
/// maxRotation, 1 unfolded but turned further, 2 folded. Δ decides only within one rank.
CALLIPACK_CORE_EXPORT int correspondenceRank(bool folded, const model::MatchCosts &costs, double maxRotation);

/// The characters tried for a letter: lower and/or upper case (one when they coincide).
CALLIPACK_CORE_EXPORT QVector<char32_t> caseVariants(char32_t letter, bool lower, bool upper);

/// The subregion's outer contour as a polygon in the container frame.
CALLIPACK_CORE_EXPORT QPolygonF regionPolygon(const QPainterPath &subregion, double tolerance);

/// A letter that could not be matched (issue 15: partial results): which, why, and what the
/// designer can do about it.
struct CALLIPACK_CORE_EXPORT LetterFailure {
    int letter = -1;
    QString reason;  ///< e.g. "its subregion is too small or thin to warp a glyph into"
    QString remedy;  ///< e.g. "enlarge its subregion (Nodes tool) or remove a constraint curve that squeezes it"
    /// "letter 13 'm': reason; remedy"
    QString message(const model::ProjectData &project) const;
};

/// Matches the letters of the project that have a subregion (all when `letters` is empty, else
/// those indices): each result's `candidates` holds every candidate's best shift and cost, the
/// chosen one first. The chosen one is the cheapest (rank, then Δ) whose drawn glyph keeps the
/// letter's pieces and holes (geometry/topology.h) — checked for the cheapest few correspondences
/// of the cheapest few candidates — else the cheapest, marked `torn`; with a re-ranking judge,
/// the cheapest whole one that reads. Letters keep hand-edited glyphs only if `letters` names
/// them. With settings.alignBaselines the new glyphs are then moved within their subregions onto
/// their neighbours' baselines (the glyphs kept stay where they are).
///
/// A letter whose subregion is degenerate, whose character no candidate typeface has or none of
/// whose candidates could be warped is, with `failures`, listed there and left out, and the
/// others are matched; without it, it fails the run (nullopt with *error naming the letter).
/// nullopt with *error as well when no letter could be matched, a letter has no subregion
/// (subdivide first) or the settings are unusable. A judge that cannot be used is skipped with
/// a line in *notes. Throws Canceled when progress is canceled.
CALLIPACK_CORE_EXPORT std::optional<QVector<model::WarpedGlyph>>
matchGlyphs(const model::ProjectData &project, const QVector<int> &letters, const geometry::GlyphProvider &glyphs,
            const MatchSettings &settings, Progress &progress, QString *error, QStringList *notes = nullptr,
            QVector<LetterFailure> *failures = nullptr);

/// `glyphs` with `matched` in place of the glyphs of the same letters and without those of the
/// `dropped` letters, in letter order: a partial re-match merged into the project's glyphs.
CALLIPACK_CORE_EXPORT QVector<model::WarpedGlyph> mergeGlyphs(const QVector<model::WarpedGlyph> &glyphs,
                                                              const QVector<model::WarpedGlyph> &matched,
                                                              const QSet<int> &dropped = {});

/// The warped glyph of one candidate at one shift (the candidate browser's choice), aligned to
/// its word's other glyphs as matchGlyphs() aligns it when settings.alignBaselines.
CALLIPACK_CORE_EXPORT std::optional<model::WarpedGlyph>
warpCandidate(const model::ProjectData &project, int letter, const model::GlyphCandidate &candidate,
              const geometry::GlyphProvider &glyphs, const MatchSettings &settings, QString *error);

/// Δ on every point (the drawn glyph's own measure) of each correspondence of `candidate` that
/// its search scored (a non-NaN entry of candidate.shiftCosts; the others stay NaN), rounded as
/// the search stores them, and in *ranks their correspondenceRank(): the candidate browser's
/// Fig. 9 curve, exact where the search ranked on thinned points (WarpPlan::scoresThinned).
CALLIPACK_CORE_EXPORT std::optional<QVector<double>>
exactShiftCosts(const model::ProjectData &project, int letter, const model::GlyphCandidate &candidate,
                const geometry::GlyphProvider &glyphs, const MatchSettings &settings, QByteArray *ranks,
                QString *error = nullptr);

} // namespace callipack::stages
