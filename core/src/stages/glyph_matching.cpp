// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/curve_fit.h>
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/geometry/topology.h>
#include <callipack/stages/baseline_alignment.h>
#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/legibility.h>

#include <QLineF>
#include <QMap>
#include <QSet>

#include <algorithm>
#include <limits>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <map>
#include <mutex>
#include <thread>

namespace callipack::stages {

using namespace callipack::model;

QVector<char32_t> caseVariants(char32_t letter, bool lower, bool upper)
{
    QVector<char32_t> out;
    if (lower)
        out.append(QChar::toLower(letter));
    if (upper && !out.contains(QChar::toUpper(letter)))
        out.append(QChar::toUpper(letter));
    if (out.isEmpty())
        out.append(letter);
    return out;
}

QPolygonF regionPolygon(const QPainterPath &subregion, double tolerance)
{
    // Potrace paths may carry holes or stray islands; the warp needs the one outer boundary.
    const QVector<QPolygonF> contours = geometry::flattenPath(subregion, tolerance);
    QPolygonF best;
    double bestArea = 0.0;
    for (const QPolygonF &c : contours) {
        const double a = std::abs(geometry::signedArea(c));
        if (a > bestArea) {
            bestArea = a;
            best = c;
        }
    }
    return best;
}

int correspondenceRank(bool folded, const MatchCosts &costs, double maxRotation)
{
    if (folded)
        return 2;
    // Δo = |θ|/π; a small margin so that a rotation of exactly maxRotation is admitted.
    return costs.orientation * 3.14159265358979323846 <= maxRotation + 1e-9 ? 0 : 1;
}

namespace {

/// How many of a candidate's cheapest correspondences are drawn and checked for the letter's
/// topology before the cheapest one is taken torn.
constexpr int kTopologyChecks = 4;
/// With a thinned scoring outline (WarpPlan::scoresThinned), how many of a candidate's cheapest
/// correspondences are scored again on the whole outline.
constexpr int kExactRescores = 3;
/// Coarse to fine along a warper's shift order (WarpPlan::shiftOrder, issue 16): every
/// kCoarseStep-th shift, then all within kCoarseStep − 1 of the cheapest kRefineAround of them.
/// On the shared silhouettes (their class names, "freedom and slavery" in each, a 200-letter text
/// in the elephant: 5,104 candidates) this finds the exhaustive search's shift for every one,
/// scoring 62 % of the turns (docs/warping-and-matching.md).
constexpr int kCoarseStep = 3;
constexpr int kRefineAround = 2;
/// How many candidates of a letter, cheapest first, are drawn and checked before the cheapest
/// one is taken torn.
constexpr int kCandidatesChecked = 4;
/// At most this many more drawings of a letter look for a whole glyph among the other
/// correspondences when none of the cheapest is whole.
constexpr int kFallbackDrawings = 60;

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
};

// The glyph in em units scaled so its size matches the region's, so that one flattening
// tolerance in pixels suits both (the warp itself is scale-free: it maps C_i onto R_i).
QVector<QPolygonF> glyphContours(const QPainterPath &em, const QPolygonF &region, double tolerance)
{
    const QRectF g = em.boundingRect();
    const QRectF r = region.boundingRect();
    const double s = std::max(1.0, std::sqrt(std::max(r.width() * r.height(), 1.0) / std::max(g.width() * g.height(), 1e-9)));
    return geometry::flattenPath(em * QTransform::fromScale(s, s), tolerance);
}

QPainterPath outlinePath(const QVector<QPolygonF> &contours)
{
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    for (const QPolygonF &c : contours) {
        if (c.size() < 3)
            continue;
        path.moveTo(c.first());
        for (int i = 1; i < c.size(); ++i)
            path.lineTo(c[i]);
        path.closeSubpath();
    }
    return path;
}

// The glyph as drawn: the warp's outline cut at its subregion, so that no ink leaves it (a chord
// of R_i's samples may cut across a notch or a thin neck).
QPainterPath cutOutline(const QVector<QPolygonF> &outline, const QPainterPath &subregionPath)
{
    QPainterPath subregion = subregionPath;
    subregion.setFillRule(Qt::OddEvenFill);
    QPainterPath drawn = outlinePath(outline).intersected(subregion);
    drawn.setFillRule(Qt::OddEvenFill);
    return drawn;
}

// Clean vectors (issue 18, item 4): the drawn outline as a few cubic Béziers within
// kCurveTolerance px of the warp's polyline, corners kept (geometry/curve_fit.h). Kept as the
// polyline where the curves would cross the subregion's border by more than a sliver, or change
// the glyph's pieces and holes.
constexpr double kCurveTolerance = 0.45;

QPainterPath smoothOutline(const QPainterPath &drawn, const QPainterPath &subregionPath)
{
    // Where the glyph hugs its subregion's border the curves may cross it by a sliver (at most
    // the tolerance, between the polyline's points); more than a tenth of a pixel on average
    // along the outline, or other pieces or holes, and a tighter fit is tried, then the
    // polyline kept.
    QPainterPath subregion = subregionPath;
    subregion.setFillRule(Qt::OddEvenFill);
    double perimeter = 0.0;
    for (const QPolygonF &c : drawn.toSubpathPolygons())
        for (int i = 0; i + 1 < c.size(); ++i)
            perimeter += QLineF(c[i], c[i + 1]).length();
    const geometry::Topology topology = geometry::pathTopology(drawn);
    for (const double tolerance : {kCurveTolerance, 0.5 * kCurveTolerance}) {
        geometry::CurveFitSettings fit;
        fit.tolerance = tolerance;
        QPainterPath fitted = geometry::fitCurves(drawn, fit);
        fitted.setFillRule(Qt::OddEvenFill);
        if (fitted.isEmpty() || !geometry::isFinitePath(fitted))
            return drawn;
        if (geometry::filledArea(fitted.subtracted(subregion)) <= 0.1 * perimeter
            && geometry::pathTopology(fitted) == topology)
            return fitted;
    }
    return drawn;
}

/// The warper's shift order if it is usable (distinct shifts in range, enough of them to save
/// anything), else empty: every shift is scored.
std::vector<int> searchOrder(const WarpPlan &plan, int shifts)
{
    std::vector<int> order = plan.shiftOrder();
    if (int(order.size()) < 3 * kCoarseStep)
        return {};
    std::vector<char> seen(size_t(shifts), 0);
    for (const int k : order) {
        if (k < 0 || k >= shifts || seen[size_t(k)])
            return {}; // a plugin's bad order: no shortcut
        seen[size_t(k)] = 1;
    }
    return order;
}

// Every shift of one candidate (§3.4: "We compute Δ for every possible correspondence"), or,
// along a warper's shift order, those a coarse-to-fine search reaches; the job keeps its
// cheapest few, best first.
void evaluate(Job &job, const MatchSettings &settings, const Progress &progress)
{
    try {
        WarpInput input{job.contours, *job.region, settings.samples, *job.regionContours};
        const std::unique_ptr<WarpPlan> plan = job.warper->plan(input, *job.warperParameters);
        const int shifts = plan->shiftCount();
        if (shifts <= 0)
            throw StageError(QStringLiteral("the warper offers no correspondence"));
        if (shifts > 100000)
            throw StageError(QStringLiteral("the warper offers %1 correspondences (at most 100000)").arg(shifts));
        const WarpOutput first = plan->warpForScoring(0);
        const std::unique_ptr<MatchPlan> match = settings.matcher->plan(first.sourcePoints, settings.matcherParameters);
        // A warp whose pieces fold over themselves draws a self-overlapping glyph that no cost
        // term sees well, and one turned on its side reads as another letter or none: shifts
        // are ranked first (correspondenceRank), and Δ decides within the best rank present.
        int bestRank = 3;
        std::vector<Scored> order;
        // Fig. 9: the cost over every correspondence, for the candidate browser's plot.
        job.candidate.shiftCosts = QVector<double>(shifts, std::numeric_limits<double>::quiet_NaN());
        job.candidate.shiftRanks = QByteArray(shifts, '3');
        int scored = 0;
        auto score = [&](int k) {
            if ((scored++ & 15) == 0)
                progress.checkCanceled();
            const WarpOutput out = k == 0 ? first : plan->warpForScoring(k);
            if (out.folded && bestRank < 2)
                return; // cannot win: skip the matcher
            if (!geometry::isFinitePolygon(out.warpedPoints) || !std::isfinite(out.warpedArea)
                || !std::isfinite(out.regionArea))
                return; // a warper's garbage is no correspondence
            const MatchCosts c = match->cost(out.warpedPoints, out.warpedArea, out.regionArea);
            if (!std::isfinite(c.total) || !std::isfinite(c.shape) || !std::isfinite(c.orientation)
                || !std::isfinite(c.area))
                return;
            const int rank = correspondenceRank(out.folded, c, settings.maxRotation);
            order.push_back({k, rank, c});
            job.candidate.shiftCosts[k] = std::round(c.total * 1e4) / 1e4;
            job.candidate.shiftRanks[k] = char('0' + rank);
            bestRank = std::min(bestRank, rank);
        };
        const std::vector<int> along = searchOrder(*plan, shifts);
        if (along.empty()) {
            for (int k = 0; k < shifts; ++k)
                score(k);
        } else {
            // Coarse to fine along the warper's order (issue 16): the shifts it does not order,
            // every kCoarseStep-th of those it does, then the neighbours of the cheapest
            // kRefineAround of those. Shifts not scored keep a NaN cost (Fig. 9 skips them).
            std::vector<char> done(size_t(shifts), 0);
            std::vector<int> position(size_t(shifts), -1);
            for (int i = 0; i < int(along.size()); ++i)
                position[size_t(along[size_t(i)])] = i;
            auto scoreOnce = [&](int k) {
                if (!done[size_t(k)]) {
                    done[size_t(k)] = 1;
                    score(k);
                }
            };
            for (int k = 0; k < shifts; ++k)
                if (position[size_t(k)] < 0)
                    scoreOnce(k);
            const int last = int(along.size()) - 1;
            for (int i = 0; i <= last; i += kCoarseStep)
                scoreOnce(along[size_t(i)]);
            scoreOnce(along[size_t(last)]);
            std::vector<Scored> coarse;
            for (const Scored &s : order)
                if (position[size_t(s.shift)] >= 0)
                    coarse.push_back(s);
            std::stable_sort(coarse.begin(), coarse.end(), [](const Scored &a, const Scored &b) {
                return a.rank != b.rank ? a.rank < b.rank : a.costs.total < b.costs.total;
            });
            for (size_t c = 0; c < coarse.size() && c < size_t(kRefineAround); ++c) {
                const int i = position[size_t(coarse[c].shift)];
                for (int j = std::max(0, i - kCoarseStep + 1); j <= std::min(last, i + kCoarseStep - 1); ++j)
                    scoreOnce(along[size_t(j)]);
            }
        }
        if (order.empty())
            throw StageError(QStringLiteral("no correspondence gave a finite cost"));
        auto cheaper = [](const Scored &a, const Scored &b) {
            return a.rank != b.rank ? a.rank < b.rank : a.costs.total < b.costs.total;
        };
        std::stable_sort(order.begin(), order.end(), cheaper);
        // Issue 16: a warper may score on a thinned outline (warpForScoring); the cheapest few
        // are scored again on the whole one, so the correspondence kept and its Δ are exact
        // whenever the best is among them (its Δ within a fraction of a percent of the thinned
        // one's). Free when the scoring warp is the drawn one.
        if (plan->scoresThinned()) {
            const size_t again = std::min(order.size(), size_t(kExactRescores));
            for (size_t i = 0; i < again; ++i) {
                Scored &s = order[i];
                const WarpOutput out = plan->warp(s.shift);
                if (!geometry::isFinitePolygon(out.warpedPoints) || !std::isfinite(out.warpedArea))
                    continue;
                const MatchCosts c = match->cost(out.warpedPoints, out.warpedArea, out.regionArea);
                if (!std::isfinite(c.total) || !std::isfinite(c.shape) || !std::isfinite(c.orientation) || !std::isfinite(c.area))
                    continue;
                s.costs = c;
                s.rank = correspondenceRank(out.folded, c, settings.maxRotation);
                job.candidate.shiftCosts[s.shift] = std::round(c.total * 1e4) / 1e4;
                job.candidate.shiftRanks[s.shift] = char('0' + s.rank);
            }
            std::stable_sort(order.begin(), order.end(), cheaper);
        }
        // Only correspondences of the best rank are kept: the rotation and fold gate is never
        // traded for wholeness.
        size_t keep = 0;
        while (keep < order.size() && keep < size_t(kTopologyChecks) && order[keep].rank == order.front().rank)
            ++keep;
        job.rest.assign(order.begin() + qsizetype(keep), order.end());
        order.resize(keep);
        job.best = std::move(order);
        job.candidate.shift = job.best.front().shift;
        job.candidate.costs = job.best.front().costs;
        job.rank = job.best.front().rank;
        job.done = true;
    } catch (const Canceled &) {
        throw;
    } catch (const StageError &e) {
        job.error = e.message();
    } catch (const std::exception &e) {
        job.error = QString::fromLocal8Bit(e.what());
    } catch (...) {
        job.error = QStringLiteral("unknown error");
    }
}

int threadCount(int threads)
{
    return threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
}

/// Runs body(i, thread) for i in [0, count) on up to `threads` threads (thread in [0, threads));
/// the first exception thrown stops the others from starting more and is rethrown.
template <typename Body>
void parallelFor(size_t count, int threads, Body &&body)
{
    threads = threadCount(threads);
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&](int thread) {
        for (size_t i = next++; i < count; i = next++) {
            try {
                body(i, thread);
            } catch (...) {
                std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure)
                    failure = std::current_exception();
                next = count;
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min<int>(threads, int(count)); ++t)
        pool.emplace_back(worker, t);
    worker(0);
    for (std::thread &t : pool)
        t.join();
    if (failure)
        std::rethrow_exception(failure);
}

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

// The choice for one letter (issue 13): candidates in (rank, Δ) order, and of each its cheapest
// correspondences, until one draws a glyph with the letter's own pieces and holes — a stroke cut
// where the warp crosses the subregion's border, or a fold, tears a letter into something else.
// When none of the first few candidates is whole, the cheapest one stands, marked torn. With a
// judge that re-ranks, the first whole glyph of each of the cheapest `rerank` candidates is read,
// and the cheapest one that reads as its letter wins (else the cheapest whole one).
Choice choose(const std::vector<const Job *> &ranked, const MatchSettings &settings, JudgeSession *judge,
              const Progress &progress)
{
    struct Option {
        const Job *job;
        Scored scored;
        QPainterPath outline;
    };
    std::vector<Option> whole;
    const int rerank = judge ? std::max(0, settings.judgeRerank) : 0;
    const int wanted = std::max(1, rerank);
    Choice choice;
    // The first whole drawing among `shifts` of `job`, or false; `budget` counts the drawings.
    int budget = kFallbackDrawings;
    // Each tried candidate's match plan, to score what is drawn on its whole outline (a warper
    // may rank on a thinned one: WarpPlan::scoresThinned); made here, not kept in the jobs, so
    // that memory does not grow with the letters.
    std::map<const Job *, std::unique_ptr<MatchPlan>> matchPlans;
    auto firstWhole = [&](const Job *job, const std::vector<Scored> &shifts, const WarpPlan &plan) {
        for (const Scored &scored : shifts) {
            if (budget-- <= 0)
                return false;
            WarpOutput out;
            try {
                out = plan.warp(scored.shift);
            } catch (const StageError &e) {
                choice.error = e.message();
                continue;
            }
            if (!std::all_of(out.outline.cbegin(), out.outline.cend(),
                             [](const QPolygonF &c) { return geometry::isFinitePolygon(c); })) {
                choice.error = QStringLiteral("the warper returned points that are not finite");
                continue;
            }
            QPainterPath drawn = cutOutline(out.outline, *job->subregion);
            const bool isWhole = geometry::pathTopology(drawn) == job->expected;
            // Δ of the glyph as drawn, on its whole outline (the ranking may have used a
            // thinned one).
            Scored exact = scored;
            std::unique_ptr<MatchPlan> &match = matchPlans[job];
            if (!match && plan.scoresThinned()) {
                try {
                    match = settings.matcher->plan(out.sourcePoints, settings.matcherParameters);
                } catch (const StageError &) {
                    // scored as ranked
                }
            }
            if (match && geometry::isFinitePolygon(out.warpedPoints) && std::isfinite(out.warpedArea)) {
                const MatchCosts c = match->cost(out.warpedPoints, out.warpedArea, out.regionArea);
                if (std::isfinite(c.total) && std::isfinite(c.shape) && std::isfinite(c.orientation) && std::isfinite(c.area))
                    exact.costs = c;
            }
            if (!choice.job) { // the cheapest, kept in case none is whole
                choice.job = job;
                choice.scored = exact;
                choice.outline = drawn;
            }
            if (isWhole) {
                whole.push_back({job, exact, std::move(drawn)});
                return true;
            }
        }
        return false;
    };
    auto planOf = [&](const Job *job) -> std::unique_ptr<WarpPlan> {
        try {
            return job->warper->plan({job->contours, *job->region, settings.samples, *job->regionContours},
                                     *job->warperParameters);
        } catch (const StageError &e) {
            choice.error = e.message();
        }
        return nullptr;
    };
    std::vector<const Job *> tried;
    for (const Job *job : ranked) {
        if (int(tried.size()) >= std::max(kCandidatesChecked, rerank) || int(whole.size()) >= wanted)
            break;
        progress.checkCanceled();
        tried.push_back(job);
        budget = std::max(budget, int(job->best.size())); // the cheapest few are always drawn
        const std::unique_ptr<WarpPlan> plan = planOf(job);
        if (plan && !firstWhole(job, job->best, *plan))
            choice.torn.append(job);
        else if (!plan)
            choice.torn.append(job);
    }
    // None of the cheapest correspondences is whole: the candidates' other ones, cheapest
    // first, within a budget of drawings — among them the warper's unwarped, inscribed copy
    // when it offers one, which a cut can only trim (issue 13: "pick another correspondence").
    if (whole.empty()) {
        budget = kFallbackDrawings;
        for (const Job *job : tried) {
            progress.checkCanceled();
            const std::unique_ptr<WarpPlan> plan = planOf(job);
            if (plan && firstWhole(job, job->rest, *plan)) {
                choice.torn.removeAll(job);
                break;
            }
        }
    }
    if (whole.empty())
        return choice;
    const Option *best = &whole.front();
    if (rerank > 0) {
        for (const Option &o : whole) {
            progress.checkCanceled();
            QString ignored;
            const Verdict v = judgeGlyph(*judge, o.outline, o.job->candidate.glyph, &ignored);
            ++choice.judged;
            if (&o == &whole.front())
                choice.verdict = v;
            if (v.reading == Verdict::Reading::Right) {
                best = &o;
                choice.verdict = v;
                break;
            }
        }
    }
    choice.job = best->job;
    choice.scored = best->scored;
    choice.outline = best->outline;
    choice.whole = true;
    // Candidates passed over for one that reads are not torn.
    choice.torn.removeAll(best->job);
    return choice;
}

QString letterLabel(const ProjectData &project, int letter)
{
    return QStringLiteral("letter %1 %2").arg(letter).arg(describeLetter(project.letters[letter]));
}

/// Failed letters for a message: "letter 3 'm': reason; letter 7 …".
QString failureList(const ProjectData &project, const QVector<LetterFailure> &failed)
{
    QStringList parts;
    for (const LetterFailure &f : failed)
        parts << QStringLiteral("%1: %2").arg(letterLabel(project, f.letter), f.reason);
    return parts.join(QStringLiteral("; "));
}

} // namespace

namespace {

/// 0 for a caseless glyph (a digit, a mark, a CJK character), 1 lower case, 2 upper case.
int letterCase(char32_t glyph)
{
    if (QChar::toLower(glyph) == QChar::toUpper(glyph))
        return 0;
    return glyph == QChar::toUpper(glyph) ? 2 : 1;
}

/// The per-word case policy (issue 14): each word's letters keep only the candidates of one
/// case, the one every cased letter of the word can take whose best candidates cost least summed
/// over the word (Δ, plus one per rank below upright and unfolded); caseless letters keep theirs.
/// When some of the word's letters are not matched now (re-matching one letter), the case most
/// of their glyphs have is kept, so the word stays in one case. A word typed in capitals (two or
/// more, no lower case) stays in capitals.
void keepOneCasePerWord(const ProjectData &project, const QVector<int> &wanted,
                        std::vector<std::vector<const Job *>> &ranked,
                        const QHash<int, GlyphCandidate> &keptCandidates)
{
    struct Vote {
        int cased = 0;                    // letters being matched that have a cased candidate
        std::array<int, 3> able{};        // … that have one of that case
        std::array<double, 3> sum{};      // summed best cost of that case
        std::array<int, 3> kept{};        // glyphs of the word not matched now, by case
        int typedLower = 0, typedUpper = 0; // the word's letters as typed
    };
    QMap<int, Vote> votes;
    for (int w = 0; w < wanted.size(); ++w) {
        Vote &v = votes[project.letters[wanted[w]].word];
        // A locked letter (issue 18) keeps its case: it counts as a glyph kept, not a vote.
        if (const auto kept = keptCandidates.constFind(wanted[w]); kept != keptCandidates.cend()) {
            ++v.kept[size_t(letterCase(kept->glyph))];
            continue;
        }
        std::array<double, 3> best{0.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
        for (const Job *job : ranked[size_t(w)]) {
            const int c = letterCase(job->candidate.glyph);
            if (c > 0)
                best[size_t(c)] = std::min(best[size_t(c)], job->candidate.costs.total + job->rank);
        }
        if (std::isfinite(best[1]) || std::isfinite(best[2]))
            ++v.cased;
        for (size_t c = 1; c <= 2; ++c)
            if (std::isfinite(best[c])) {
                ++v.able[c];
                v.sum[c] += best[c];
            }
    }
    for (auto it = votes.begin(); it != votes.end(); ++it)
        for (const Letter &l : project.letters)
            if (l.word == it.key() && !l.isShape()) {
                it->typedLower += letterCase(l.character) == 1 ? 1 : 0;
                it->typedUpper += letterCase(l.character) == 2 ? 1 : 0;
            }
    for (const WarpedGlyph &g : project.glyphs)
        if (g.letter >= 0 && g.letter < project.letters.size() && !wanted.contains(g.letter)) {
            auto it = votes.find(project.letters[g.letter].word);
            if (it != votes.end())
                ++it->kept[size_t(letterCase(g.chosen.glyph))];
        }
    QMap<int, int> keep; // per word: the case kept, 0 for no restriction
    for (auto it = votes.cbegin(); it != votes.cend(); ++it) {
        const Vote &v = it.value();
        int c = 0;
        for (int k = 1; k <= 2; ++k) {
            if (v.cased == 0 || v.able[size_t(k)] < v.cased)
                continue; // a letter of the word has no glyph of this case
            if (c == 0)
                c = k;
            else if (v.kept[size_t(k)] != v.kept[size_t(c)] ? v.kept[size_t(k)] > v.kept[size_t(c)]
                                                             : v.sum[size_t(k)] < v.sum[size_t(c)])
                c = k;
        }
        // A word typed in capitals ("GI", "NASA") is an acronym: it stays in capitals.
        if (v.typedUpper >= 2 && v.typedLower == 0 && v.cased > 0 && v.able[2] == v.cased)
            c = 2;
        keep.insert(it.key(), c);
    }
    for (int w = 0; w < wanted.size(); ++w) {
        const int c = keep.value(project.letters[wanted[w]].word);
        if (c == 0)
            continue;
        std::vector<const Job *> kept;
        for (const Job *job : ranked[size_t(w)])
            if (letterCase(job->candidate.glyph) == 0 || letterCase(job->candidate.glyph) == c)
                kept.push_back(job);
        if (!kept.empty())
            ranked[size_t(w)] = std::move(kept);
    }
}

/// Where a drawn glyph's baseline is: the unwarped glyph's baseline at the same share of its
/// height (exact for an upright copy, an estimate for a warped one). nullopt for a shape letter
/// or a glyph the typefaces no longer have.
std::optional<double> drawnBaseline(const ProjectData &project, const WarpedGlyph &g,
                                    const geometry::GlyphProvider &glyphs)
{
    if (g.letter < 0 || g.letter >= project.letters.size() || project.letters[g.letter].isShape()
        || g.chosen.fontFamily.isEmpty())
        return std::nullopt;
    const std::optional<geometry::GlyphOutline> outline =
        glyphs.outline(g.chosen.fontFamily, geometry::glyphTextOf(project.letters, g.letter, g.chosen.glyph));
    if (!outline)
        return std::nullopt;
    const QRectF em = outline->path.boundingRect(), drawn = g.outline.boundingRect();
    if (!(em.height() > 0.0) || !(drawn.height() > 0.0))
        return std::nullopt;
    // Em units run down from the baseline at y = 0 (a descender is below it).
    return drawn.top() + drawn.height() * (0.0 - em.top()) / em.height();
}

/// The newly matched glyphs that leave room in their subregions moved onto their neighbours'
/// baselines (stages/baseline_alignment.h); the project's other glyphs, torn ones and hand
/// edits hold still and are what the new ones align to.
void alignToBaselines(const ProjectData &project, const geometry::GlyphProvider &glyphs,
                      const QHash<int, QPainterPath> &subregions, QVector<WarpedGlyph> &matched)
{
    QMap<int, int> fresh; // letter → index in `matched`
    for (int m = 0; m < matched.size(); ++m)
        fresh.insert(matched[m].letter, m);
    QMap<int, const WarpedGlyph *> byLetter;
    for (const WarpedGlyph &g : project.glyphs)
        if (!fresh.contains(g.letter))
            byLetter.insert(g.letter, &g);
    for (const WarpedGlyph &g : matched)
        byLetter.insert(g.letter, &g);
    QVector<BaselineSlot> items;
    QVector<int> itemGlyph; // index in `matched`, or −1 for a glyph that holds still
    std::vector<std::unique_ptr<BaselineRoom>> rooms;
    for (auto it = byLetter.cbegin(); it != byLetter.cend(); ++it) {
        const WarpedGlyph &g = **it;
        const std::optional<double> baseline = drawnBaseline(project, g, glyphs);
        if (!baseline)
            continue;
        BaselineSlot slot;
        slot.letter = g.letter;
        slot.line = project.letters[g.letter].line;
        slot.word = project.letters[g.letter].word;
        slot.box = g.outline.boundingRect();
        slot.baseline = *baseline;
        const int m = fresh.value(g.letter, -1);
        if (m >= 0 && !g.chosen.torn && !g.handEdited && subregions.contains(g.letter)) {
            rooms.push_back(std::make_unique<BaselineRoom>(g.outline, *baseline, subregions.value(g.letter)));
            slot.room = rooms.back().get();
        }
        items.append(slot);
        itemGlyph.append(m);
    }
    const QVector<BaselineMove> moves = alignBaselines(items);
    for (int i = 0; i < items.size(); ++i) {
        if (itemGlyph[i] < 0 || moves[i].transform.isIdentity())
            continue;
        WarpedGlyph &g = matched[itemGlyph[i]];
        // The move keeps the drawing; cut at the subregion as every glyph is, it must lose
        // nothing visible (the raster's rounding at most) and keep its pieces and holes, or the
        // glyph stays where it was.
        const QPainterPath moved = moves[i].transform.map(g.outline);
        const QPainterPath cut = cutOutline(geometry::flattenPath(moved, 0.25), subregions.value(g.letter));
        const double before = geometry::filledArea(moved), after = geometry::filledArea(cut);
        if (before > 0.0 && after >= 0.995 * before && geometry::pathTopology(cut) == geometry::pathTopology(g.outline))
            g.outline = cut;
    }
}

} // namespace

QString LetterFailure::message(const ProjectData &project) const
{
    return remedy.isEmpty() ? QStringLiteral("%1: %2").arg(letterLabel(project, letter), reason)
                            : QStringLiteral("%1: %2; %3").arg(letterLabel(project, letter), reason, remedy);
}

std::optional<QVector<WarpedGlyph>> matchGlyphs(const ProjectData &project, const QVector<int> &letters,
                                                const geometry::GlyphProvider &glyphs, const MatchSettings &settings,
                                                Progress &progress, QString *error, QStringList *notes,
                                                QVector<LetterFailure> *failures)
{
    auto setError = [&](const QString &message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    // A letter that cannot be matched: left out with `failures`, else the run's error.
    QVector<LetterFailure> failed;
    QSet<int> failedLetters;
    auto fail = [&](int letter, const QString &reason, const QString &remedy) {
        failed.append(LetterFailure{letter, reason, remedy});
        failedLetters.insert(letter);
        return failures != nullptr;
    };
    auto dropFailed = [&](QVector<int> &list) {
        list.erase(std::remove_if(list.begin(), list.end(), [&](int i) { return failedLetters.contains(i); }), list.end());
    };
    if (!settings.warper || !settings.matcher)
        return setError(QStringLiteral("no warper or matcher to match with"));
    QVector<int> wanted = letters;
    if (wanted.isEmpty())
        for (int i = 0; i < project.letters.size(); ++i)
            wanted.append(i);
    // Typefaces are needed for the characters; shape letters bring their own outline.
    for (int i : wanted)
        if (i >= 0 && i < project.letters.size() && !project.letters[i].isShape() && project.typefaces.isEmpty()
            && !settings.keptCandidates.contains(i))
            return setError(QStringLiteral("no candidate typefaces are chosen"));

    // Regions first: a degenerate one fails the whole run before any work.
    QHash<int, QPolygonF> regions;
    QHash<int, QVector<QPolygonF>> regionContours;
    QHash<int, QPainterPath> subregionPaths;
    for (int i : wanted) {
        if (i < 0 || i >= project.letters.size())
            return setError(QStringLiteral("there is no letter %1").arg(i));
        const Subregion *s = nullptr;
        for (const Subregion &r : project.subregions)
            if (r.letter == i)
                s = &r;
        if (!s)
            return setError(QStringLiteral("%1 has no subregion; subdivide first").arg(letterLabel(project, i)));
        const QPolygonF region = regionPolygon(s->path, settings.flattenTolerance);
        if (region.size() < 3 || std::abs(geometry::signedArea(region)) < 4.0) {
            if (fail(i, QStringLiteral("its subregion is too small or thin to warp a glyph into"),
                     QStringLiteral("enlarge its subregion (Nodes tool), or remove a constraint curve that squeezes it, and match it again")))
                continue;
            return setError(failed.last().message(project));
        }
        regions.insert(i, region);
        regionContours.insert(i, geometry::flattenPath(s->path, settings.flattenTolerance));
        subregionPaths.insert(i, s->path);
    }

    dropFailed(wanted);

    std::vector<Job> jobs;
    // One job per candidate and warper: the default warper's, then each alternative's.
    // A kept candidate (issue 18) is tried alone: its typeface, glyph and warper.
    auto keeps = [&](const Job &job, const QString &warperId) {
        const auto kept = settings.keptCandidates.constFind(job.letter);
        return kept == settings.keptCandidates.cend()
            || (kept->fontFamily == job.candidate.fontFamily && kept->glyph == job.candidate.glyph && kept->warper == warperId);
    };
    auto addJobs = [&](Job job) {
        job.warper = settings.warper;
        job.warperParameters = &settings.warperParameters;
        const bool any = keeps(job, QString());
        if (any)
            jobs.push_back(job);
        for (const AlternativeWarper &alternative : settings.alternativeWarpers) {
            if (!alternative.warper || !keeps(job, alternative.id))
                continue;
            Job other = job;
            other.warper = alternative.warper;
            other.warperParameters = &alternative.parameters;
            other.candidate.warper = alternative.id;
            jobs.push_back(std::move(other));
        }
    };
    auto jobsOf = [&](int letter) {
        return std::count_if(jobs.begin(), jobs.end(), [&](const Job &j) { return j.letter == letter; });
    };
    for (int i : wanted) {
        const char32_t c = project.letters[i].character;
        if (project.letters[i].isShape()) {
            // A shape letter has one candidate, itself: no typefaces, no cases (§5's symbols).
            Job job;
            job.letter = i;
            job.candidate.glyph = c;
            job.region = &regions[i];
            job.regionContours = &regionContours[i];
            job.subregion = &subregionPaths[i];
            job.expected = geometry::glyphTopology(project.letters[i].shape);
            job.contours = glyphContours(project.letters[i].shape, *job.region, settings.flattenTolerance);
            addJobs(std::move(job));
            continue;
        }
        bool any = false;
        const auto kept = settings.keptCandidates.constFind(i);
        const bool keptOne = kept != settings.keptCandidates.cend();
        // A kept candidate is tried in its own typeface and case, even where the candidate
        // typefaces or the case policy changed since it was chosen.
        const QVector<char32_t> variants = keptOne ? QVector<char32_t>{kept->glyph}
            : project.casePolicy == CasePolicy::AsTyped
            ? QVector<char32_t>{c}
            : caseVariants(c, project.tryLowerCase, project.tryUpperCase);
        const QStringList families = keptOne ? QStringList{kept->fontFamily} : project.typefaces;
        for (char32_t variant : variants) {
            for (const QString &family : families) {
                const geometry::GlyphText text = geometry::glyphTextOf(project.letters, i, variant);
                if (!glyphs.hasGlyph(family, text))
                    continue;
                QString message;
                const std::optional<geometry::GlyphOutline> outline = glyphs.outline(family, text, &message);
                if (!outline || outline->path.isEmpty())
                    continue; // e.g. a font that maps the character to an empty glyph
                Job job;
                job.letter = i;
                job.candidate.fontFamily = family;
                job.candidate.glyph = variant;
                job.region = &regions[i];
                job.regionContours = &regionContours[i];
                job.subregion = &subregionPaths[i];
                job.expected = geometry::glyphTopology(outline->path);
                job.contours = glyphContours(outline->path, *job.region, settings.flattenTolerance);
                addJobs(std::move(job));
                any = jobsOf(i) > 0;
            }
        }
        if (!any && keptOne) {
            if (fail(i, QStringLiteral("its locked glyph (%1 %2%3) can no longer be drawn")
                            .arg(kept->fontFamily, describeCodePoint(kept->glyph),
                                 kept->warper.isEmpty() ? QString() : QStringLiteral(", %1").arg(kept->warper)),
                     QStringLiteral("install the typeface or load the warper again, or unlock the letter and re-match it")))
                continue;
            return setError(failed.last().message(project));
        }
        if (!any) {
            if (fail(i, QStringLiteral("none of the candidate typefaces (%1) has a glyph for it").arg(project.typefaces.join(QStringLiteral(", "))),
                     QStringLiteral("add a typeface that has it (Stages › Typefaces & Cases, pack --fonts)")))
                continue;
            return setError(failed.last().message(project));
        }
    }
    dropFailed(wanted);
    if (wanted.isEmpty())
        return setError(QStringLiteral("no letter could be matched: %1").arg(failureList(project, failed)));

    progress.report(0.0, QStringLiteral("Matching %1 candidate glyphs").arg(jobs.size()));
    parallelFor(jobs.size(), settings.threads, [&](size_t j, int) { evaluate(jobs[j], settings, progress); });

    // Each letter's candidates in the order of their best correspondence: the same ranking
    // across candidates as across shifts, so an upright unfolded candidate beats a cheaper one
    // that had to be turned or folded.
    std::vector<std::vector<const Job *>> ranked(size_t(wanted.size()));
    std::vector<QStringList> jobErrors(size_t(wanted.size()));
    for (int w = 0; w < wanted.size(); ++w) {
        for (const Job &job : jobs) {
            if (job.letter != wanted[w])
                continue;
            if (job.done)
                ranked[size_t(w)].push_back(&job);
            else
                jobErrors[size_t(w)] << QStringLiteral("%1 %2%3: %4")
                                           .arg(job.candidate.fontFamily, describeCodePoint(job.candidate.glyph),
                                                job.candidate.warper.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(job.candidate.warper),
                                                job.error);
        }
        if (ranked[size_t(w)].empty()) {
            if (fail(wanted[w], QStringLiteral("no candidate could be warped (%1)").arg(jobErrors[size_t(w)].join(QStringLiteral("; "))),
                     QStringLiteral("enlarge its subregion or give it a simpler shape")))
                continue;
            return setError(failed.last().message(project));
        }
        std::stable_sort(ranked[size_t(w)].begin(), ranked[size_t(w)].end(), [](const Job *a, const Job *b) {
            return a->rank != b->rank ? a->rank < b->rank : a->candidate.costs.total < b->candidate.costs.total;
        });
    }
    // Letters none of whose candidates could be warped are left out (with `failures`).
    for (int w = int(wanted.size()) - 1; w >= 0; --w)
        if (failedLetters.contains(wanted[w])) {
            wanted.removeAt(w);
            ranked.erase(ranked.begin() + w);
        }
    if (wanted.isEmpty())
        return setError(QStringLiteral("no letter could be matched: %1").arg(failureList(project, failed)));
    // The browser lists every candidate; the case policy only narrows what is chosen from.
    const std::vector<std::vector<const Job *>> listed = ranked;
    if (project.casePolicy == CasePolicy::PerWord)
        keepOneCasePerWord(project, wanted, ranked, settings.keptCandidates);
    std::vector<Choice> choices(size_t(wanted.size()));
    JudgeSessions sessions(settings.judgeRerank > 0 ? settings.judge : nullptr, settings.judgeParameters,
                           threadCount(settings.threads));
    parallelFor(choices.size(), settings.threads, [&](size_t w, int thread) {
        choices[w] = choose(ranked[w], settings, sessions.session(thread), progress);
    });
    if (notes && !sessions.error().isEmpty())
        notes->append(QStringLiteral("the legibility judge is not used: %1").arg(sessions.error()));

    QVector<WarpedGlyph> out;
    for (int w = 0; w < wanted.size(); ++w) {
        const Choice &choice = choices[size_t(w)];
        if (failedLetters.contains(wanted[w]))
            continue;
        if (!choice.job) {
            if (fail(wanted[w], choice.error, QString()))
                continue;
            return setError(failed.last().message(project));
        }
        WarpedGlyph g;
        g.letter = wanted[w];
        g.sampleCount = settings.samples;
        g.chosen = choice.job->candidate;
        g.chosen.shift = choice.scored.shift;
        g.chosen.costs = choice.scored.costs;
        g.chosen.torn = !choice.whole;
        g.outline = choice.outline;
        g.locked = settings.keptCandidates.contains(g.letter);
        // The browser's list: the chosen first, then the others in rank order, those drawn torn
        // after every one that was not.
        g.candidates.append(g.chosen);
        QVector<GlyphCandidate> tornOnes;
        for (const Job *job : listed[size_t(w)]) {
            if (job == choice.job)
                continue;
            GlyphCandidate c = job->candidate;
            c.torn = choice.torn.contains(job);
            (c.torn ? tornOnes : g.candidates).append(c);
        }
        g.candidates += tornOnes;
        out.append(g);
    }
    // A text in columns stands on no shared baseline (its letters are stacked).
    if (settings.alignBaselines && project.textFlow == TextFlow::Rows)
        alignToBaselines(project, glyphs, subregionPaths, out);
    // The outlines as drawn, in their final places: a few curves each (issue 18).
    for (WarpedGlyph &g : out)
        g.outline = smoothOutline(g.outline, subregionPaths[g.letter]);
    if (out.isEmpty() && !failed.isEmpty())
        return setError(QStringLiteral("no letter could be matched: %1").arg(failureList(project, failed)));
    if (failures)
        *failures = failed;
    progress.report(1.0, QStringLiteral("Matched %1 letters").arg(out.size()));
    return out;
}

QVector<WarpedGlyph> mergeGlyphs(const QVector<WarpedGlyph> &glyphs, const QVector<WarpedGlyph> &matched, const QSet<int> &dropped)
{
    QSet<int> redone = dropped;
    for (const WarpedGlyph &g : matched)
        redone.insert(g.letter);
    QVector<WarpedGlyph> kept;
    for (const WarpedGlyph &g : glyphs)
        if (!redone.contains(g.letter))
            kept.append(g);
    kept += matched;
    std::stable_sort(kept.begin(), kept.end(), [](const WarpedGlyph &a, const WarpedGlyph &b) { return a.letter < b.letter; });
    return kept;
}

std::optional<WarpedGlyph> warpCandidate(const ProjectData &project, int letter, const GlyphCandidate &candidate,
                                         const geometry::GlyphProvider &glyphs, const MatchSettings &settings,
                                         QString *error)
{
    auto setError = [&](const QString &message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    const Subregion *s = nullptr;
    for (const Subregion &r : project.subregions)
        if (r.letter == letter)
            s = &r;
    if (!s || letter < 0 || letter >= project.letters.size())
        return setError(QStringLiteral("letter %1 has no subregion").arg(letter));
    const QPolygonF region = regionPolygon(s->path, settings.flattenTolerance);
    QString message;
    QPainterPath source;
    if (project.letters[letter].isShape()) {
        source = project.letters[letter].shape;
    } else {
        const std::optional<geometry::GlyphOutline> outline =
            glyphs.outline(candidate.fontFamily, geometry::glyphTextOf(project.letters, letter, candidate.glyph), &message);
        if (!outline)
            return setError(message);
        source = outline->path;
    }
    const Warper *warper = settings.warper;
    const QVariantMap *parameters = &settings.warperParameters;
    if (!candidate.warper.isEmpty()) {
        warper = nullptr;
        for (const AlternativeWarper &alternative : settings.alternativeWarpers)
            if (alternative.id == candidate.warper) {
                warper = alternative.warper;
                parameters = &alternative.parameters;
            }
        if (!warper)
            return setError(QStringLiteral("%1: its candidate is drawn by the warper '%2', which is not loaded or not in use")
                                .arg(letterLabel(project, letter), candidate.warper));
    }
    if (!warper)
        return setError(QStringLiteral("no warper to warp with"));
    try {
        const std::unique_ptr<WarpPlan> plan = warper->plan(
            {glyphContours(source, region, settings.flattenTolerance), region, settings.samples,
             geometry::flattenPath(s->path, settings.flattenTolerance)},
            *parameters);
        if (candidate.shift < 0 || candidate.shift >= plan->shiftCount())
            return setError(QStringLiteral("shift %1 is out of range").arg(candidate.shift));
        const WarpOutput out = plan->warp(candidate.shift);
        for (const QPolygonF &contour : out.outline)
            if (!geometry::isFinitePolygon(contour))
                throw StageError(QStringLiteral("the warper returned points that are not finite"));
        WarpedGlyph g;
        g.letter = letter;
        g.chosen = candidate;
        g.sampleCount = settings.samples;
        // The costs of this very correspondence: the browser may pick any shift (Fig. 9), not
        // only the one matching found cheapest.
        if (settings.matcher) {
            const WarpOutput scored = plan->warpForScoring(candidate.shift);
            const std::unique_ptr<MatchPlan> match = settings.matcher->plan(scored.sourcePoints, settings.matcherParameters);
            if (geometry::isFinitePolygon(scored.warpedPoints) && std::isfinite(scored.warpedArea) && std::isfinite(scored.regionArea)) {
                const MatchCosts c = match->cost(scored.warpedPoints, scored.warpedArea, scored.regionArea);
                if (std::isfinite(c.total) && std::isfinite(c.shape) && std::isfinite(c.orientation) && std::isfinite(c.area))
                    g.chosen.costs = c;
            }
        }
        // The glyph never leaves its subregion: what of it a warp puts across R_i's boundary (a
        // chord of R_i's samples that cuts a notch, a thin neck) is cut off there.
        g.outline = cutOutline(out.outline, s->path);
        // Drawn as matching draws it: on its word's baseline, the other glyphs holding still,
        // so that choosing a letter's own candidate again gives back the glyph it had.
        if (settings.alignBaselines && project.textFlow == TextFlow::Rows) {
            QVector<WarpedGlyph> one{g};
            alignToBaselines(project, glyphs, {{letter, s->path}}, one);
            g = one.front();
        }
        g.outline = smoothOutline(g.outline, s->path);
        return g;
    } catch (const StageError &e) {
        return setError(QStringLiteral("%1: %2").arg(letterLabel(project, letter), e.message()));
    } catch (const std::exception &e) {
        return setError(QStringLiteral("%1: %2").arg(letterLabel(project, letter), QString::fromLocal8Bit(e.what())));
    }
}

} // namespace callipack::stages
