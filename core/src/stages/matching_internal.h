// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Matching's parts (glyph_matching.cpp composes them; not installed): the search of one letter's
// candidates — every correspondence scored (§3.4), the choice of a whole glyph among the
// cheapest (issue 13) — in matching_search.cpp, and what a word asks of its letters — one case
// per word, baselines kept (issue 14) — in matching_words.cpp.
#include <callipack/geometry/topology.h>
#include <callipack/stages/glyph_matching.h>

#include "parallel_for.h"

#include <QHash>
#include <QPainterPath>
#include <QPolygonF>
#include <QString>
#include <QVector>

#include <memory>
#include <optional>
#include <vector>

namespace callipack::stages::matching {

using stages::parallelFor;
using stages::threadCount;
using model::GlyphCandidate;
using model::MatchCosts;
using model::ProjectData;
using model::WarpedGlyph;

/// A correspondence of one candidate with its rank and costs.
struct Scored {
    int shift = 0;
    int rank = 2;
    MatchCosts costs;
};

struct Job {
    int letter = 0;                 // index into project.letters
    const Warper *warper = nullptr; // the warper this job tries (candidate.warper names it)
    const QVariantMap *warperParameters = nullptr;
    GlyphCandidate candidate;       // costs and shift filled in by the job
    QPainterPath em;                // the glyph in em units, until contours and expected are made
    QVector<QPolygonF> contours;    // the glyph, flattened at the region's scale
    const QPolygonF *region = nullptr;
    const QVector<QPolygonF> *regionContours = nullptr;
    const QPainterPath *subregion = nullptr;
    geometry::Topology expected;    // the letter's own pieces and holes
    QString error;
    bool done = false;
    int rank = 2;                   // correspondenceRank() of the best shift
    std::vector<Scored> best;       // the cheapest few correspondences of the best rank
    std::vector<Scored> rest;       // every other correspondence, in (rank, Δ) order
    /// The plan the search made, kept for the choice when few candidates are matched (a
    /// re-match: issue 16), else made again there so that memory does not grow with letters.
    bool keepPlan = false;
    std::shared_ptr<WarpPlan> plan;
};

/// Up to this many jobs in one matching keep their plans from the search for the choice.
inline constexpr size_t kJobsKeepingPlans = 16;

// The glyph in em units scaled so its size matches the region's, so that one flattening
// tolerance in pixels suits both (the warp itself is scale-free: it maps C_i onto R_i).
QVector<QPolygonF> glyphContours(const QPainterPath &em, const QPolygonF &region, double tolerance);

// The glyph as drawn: the warp's outline cut at its subregion, so that no ink leaves it (a chord
// of R_i's samples may cut across a notch or a thin neck).
QPainterPath cutOutline(const QVector<QPolygonF> &outline, const QPainterPath &subregionPath);

/// The drawn outline as a few cubic Béziers (issue 18, item 4), or the polyline where curves would
/// leave the subregion or change the glyph's pieces and holes.
/// `spareThread`: counts pieces and holes on a second thread beside the fit (one glyph).
QPainterPath smoothOutline(const QPainterPath &drawn, const QPainterPath &subregionPath, bool spareThread = false);

// Every shift of one candidate (§3.4: "We compute Δ for every possible correspondence"), or,
// along a warper's shift order, those a coarse-to-fine search reaches; the job keeps its
// cheapest few, best first.
void evaluate(Job &job, const MatchSettings &settings, const Progress &progress);

/// What the choice among a letter's candidates found.
struct Choice {
    const Job *job = nullptr;
    Scored scored;
    QPainterPath outline; ///< as drawn: cut at the subregion
    bool whole = false;
    QVector<const Job *> torn; ///< candidates whose best correspondences were all drawn torn
    std::optional<Verdict> verdict; ///< the judge's, when it read the chosen one
    int judged = 0;       ///< glyphs the judge read for this letter
    QString error;
};

// The choice for one letter (issue 13): the correspondences of the cheapest few candidates in
// (rank, Δ) order across them, drawn until one gives a glyph with the letter's own pieces and
// holes — a stroke cut where the warp crosses the subregion's border, or a fold, tears a letter
// into something else: the cheapest whole drawing. When none is whole within the budget, the
// cheapest one stands, marked torn. With a judge that re-ranks, the first whole glyph of each of
// the cheapest `rerank` candidates is read, and the cheapest one that reads as its letter wins
// (else the cheapest whole one).
Choice choose(const std::vector<const Job *> &ranked, const MatchSettings &settings, JudgeSession *judge,
              const Progress &progress);

/// The per-word case policy (issue 14): each word's letters keep only the candidates of one
/// case, the one every cased letter of the word can take whose best candidates cost least summed
/// over the word (Δ, plus one per rank below upright and unfolded); caseless letters keep theirs.
/// When some of the word's letters are not matched now (re-matching one letter), the case most
/// of their glyphs have is kept, so the word stays in one case. A word typed in capitals (two or
/// more, no lower case) stays in capitals; a word typed as a name (a capital, then lower case)
/// is set as typed or in capitals, never all in lower case.
///
/// With `wholeText` (the per-text policy) the words decide together, so that the text is set in
/// one way: either every word in its own form — lower case, or as typed for a name, capitals for
/// a word typed in capitals — or every word in capitals, whichever keeps more of the glyphs kept
/// from before, else costs less summed over the text. A text of one word is decided as per word.
void keepOneCasePerWord(const ProjectData &project, const QVector<int> &wanted,
                        std::vector<std::vector<const Job *>> &ranked,
                        const QHash<int, GlyphCandidate> &keptCandidates, bool wholeText = false);

/// A punctuation mark (Unicode's P categories: . , 、 。 「 」 - …), which a reader expects at the
/// size of the text around it, not grown to fill a letter's place.
bool isPunctuation(const model::Letter &letter);

/// The newly matched punctuation marks that the warp drew larger than the letters beside them on
/// their line drawn unwarped at those letters' size (their median pixels per em) instead: in rows
/// on the baseline of the letters just before and after (or the nearest one up or down where
/// they fit, a little smaller at worst), in columns centred; kept as warped where no letter of
/// the line gives a size or the mark does not fit whole. The number changed.
int punctuationAtTextSize(const ProjectData &project, const geometry::GlyphProvider &glyphs,
                          const QHash<int, QPainterPath> &subregions, QVector<WarpedGlyph> &matched);

/// The newly matched glyphs that leave room in their subregions moved onto their neighbours'
/// baselines (stages/baseline_alignment.h); the project's other glyphs, torn ones and hand
/// edits hold still and are what the new ones align to. `threads` as parallelFor's.
void alignToBaselines(const ProjectData &project, const geometry::GlyphProvider &glyphs,
                      const QHash<int, QPainterPath> &subregions, QVector<WarpedGlyph> &matched, int threads = 1);

} // namespace callipack::stages::matching
