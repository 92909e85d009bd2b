// SPDX-License-Identifier: GPL-3.0-or-later
// The search of one letter's candidates (matching_internal.h): each candidate's correspondences
// scored, coarse to fine along a warper's shift order (issue 16), and the choice among the
// cheapest of a glyph that keeps the letter's pieces and holes (issue 13).
#include "matching_internal.h"

#include <callipack/geometry/curve_fit.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/stages/legibility.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>

namespace callipack::stages::matching {

using namespace callipack::model;

namespace {

/// How many of a candidate's cheapest correspondences are drawn and checked for the letter's
/// topology before the cheapest one is taken torn.
constexpr int kTopologyChecks = 4;
/// With a thinned scoring outline (WarpPlan::scoresThinned), how many of a candidate's cheapest
/// correspondences are scored again on the whole outline (3 until 2026-12-24; 2 gives the same
/// glyphs on 145 packings, 1 changes the 200-letter text's: docs/warping-and-matching.md).
constexpr int kExactRescores = 2;
/// … and this many when the matcher's points were thinned too (WarpPlan::scoresThinned).
constexpr int kThinnedMatchRescores = 3;
/// Coarse to fine along a warper's shift order (WarpPlan::shiftOrder, issue 16): every
/// kCoarseStep-th shift, then all within kCoarseStep − 1 of the cheapest kRefineAround of them,
/// each after the first only when its Δ is within kSecondStart of the first's (and of its rank).
/// On the shared silhouettes (their class names, "freedom and slavery" in each, a 200-letter text
/// in the elephant: 5,104 candidates) this finds the exhaustive search's shift for every one,
/// scoring 62 % of the turns, 54 % with kSecondStart (6,688 candidates, "like a bird" in 22
/// other silhouettes with them; docs/warping-and-matching.md).
constexpr int kCoarseStep = 3;
constexpr int kRefineAround = 2;
constexpr double kSecondStart = 0.1;
/// How many candidates of a letter, cheapest first, are drawn and checked before the cheapest
/// one is taken torn.
constexpr int kCandidatesChecked = 4;
/// At most this many more drawings of a letter look for a whole glyph among the other
/// correspondences when none of the cheapest is whole (with kTopologyChecks, the budget of the
/// cheapest whole drawing's search).
constexpr int kFallbackDrawings = 60;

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

// Clean vectors (issue 18, item 4): the drawn outline as a few cubic Béziers within
// kCurveTolerance px of the warp's polyline, corners kept (geometry/curve_fit.h). Kept as the
// polyline where the curves would cross the subregion's border by more than a sliver, or change
// the glyph's pieces and holes.
constexpr double kCurveTolerance = 0.45;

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

} // namespace

QVector<QPolygonF> glyphContours(const QPainterPath &em, const QPolygonF &region, double tolerance)
{
    const QRectF g = em.boundingRect();
    const QRectF r = region.boundingRect();
    const double s = std::max(1.0, std::sqrt(std::max(r.width() * r.height(), 1.0) / std::max(g.width() * g.height(), 1e-9)));
    return geometry::flattenPath(em * QTransform::fromScale(s, s), tolerance);
}

QPainterPath cutOutline(const QVector<QPolygonF> &outline, const QPainterPath &subregionPath)
{
    QPainterPath subregion = subregionPath;
    subregion.setFillRule(Qt::OddEvenFill);
    QPainterPath drawn = outlinePath(outline).intersected(subregion);
    drawn.setFillRule(Qt::OddEvenFill);
    return drawn;
}

QPainterPath smoothOutline(const QPainterPath &drawn, const QPainterPath &subregionPath, bool spareThread)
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
    // With a thread to spare (one glyph, a re-match), the polyline's pieces and holes are
    // counted beside the first fit, and the fit's beside its border test, each on a copy of its
    // own (a QPainterPath caches its bounds in its shared data).
    std::future<geometry::Topology> counted;
    if (spareThread)
        counted = std::async(std::launch::async, [copy = geometry::unsharedCopy(drawn)] { return geometry::pathTopology(copy); });
    std::optional<geometry::Topology> topology;
    for (const double tolerance : {kCurveTolerance, 0.5 * kCurveTolerance}) {
        geometry::CurveFitSettings fit;
        fit.tolerance = tolerance;
        QPainterPath fitted = geometry::fitCurves(drawn, fit);
        fitted.setFillRule(Qt::OddEvenFill);
        if (fitted.isEmpty() || !geometry::isFinitePath(fitted))
            return drawn;
        std::future<geometry::Topology> fittedCount;
        if (spareThread)
            fittedCount = std::async(std::launch::async, [copy = geometry::unsharedCopy(fitted)] { return geometry::pathTopology(copy); });
        const bool inside = geometry::filledArea(fitted.subtracted(subregion)) <= 0.1 * perimeter;
        if (!topology)
            topology = counted.valid() ? counted.get() : geometry::pathTopology(drawn);
        if (inside && (fittedCount.valid() ? fittedCount.get() : geometry::pathTopology(fitted)) == *topology)
            return fitted;
    }
    return drawn;
}

void evaluate(Job &job, const MatchSettings &settings, const Progress &progress)
{
    try {
        WarpInput input{job.contours, *job.region, settings.samples, *job.regionContours};
        const std::shared_ptr<WarpPlan> plan = job.warper->plan(input, *job.warperParameters);
        const int shifts = plan->shiftCount();
        if (shifts <= 0)
            throw StageError(QStringLiteral("the warper offers no correspondence"));
        if (shifts > 100000)
            throw StageError(QStringLiteral("the warper offers %1 correspondences (at most 100000)").arg(shifts));
        const WarpOutput first = plan->warpForScoring(0);
        const std::unique_ptr<MatchPlan> match = settings.matcher->plan(first.sourcePoints, settings.matcherParameters);
        // A scoring warp may thin the matcher's points (WarpPlan::scoresThinned); a warp of all
        // of them (an inscribed copy, the exact rescoring) is scored by a plan of its own points.
        std::unique_ptr<MatchPlan> whole;
        auto matchFor = [&](const WarpOutput &out) -> const MatchPlan & {
            if (out.sourcePoints.size() == first.sourcePoints.size())
                return *match;
            if (!whole)
                whole = settings.matcher->plan(out.sourcePoints, settings.matcherParameters);
            return *whole;
        };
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
            const MatchCosts c = matchFor(out).cost(out.warpedPoints, out.warpedArea, out.regionArea);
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
            // kRefineAround of those (the second only when it is nearly as cheap: kSecondStart).
            // Shifts not scored keep a NaN cost (Fig. 9 skips them).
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
                if (c > 0 && !(coarse[c].rank == coarse[0].rank
                               && coarse[c].costs.total <= coarse[0].costs.total * (1.0 + kSecondStart)))
                    continue;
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
            std::vector<char> exact(size_t(shifts), 0);
            auto rescore = [&](Scored &s) {
                exact[size_t(s.shift)] = 1;
                const WarpOutput out = plan->warp(s.shift);
                if (!geometry::isFinitePolygon(out.warpedPoints) || !std::isfinite(out.warpedArea))
                    return;
                const MatchCosts c = matchFor(out).cost(out.warpedPoints, out.warpedArea, out.regionArea);
                if (!std::isfinite(c.total) || !std::isfinite(c.shape) || !std::isfinite(c.orientation) || !std::isfinite(c.area))
                    return;
                s.costs = c;
                s.rank = correspondenceRank(out.folded, c, settings.maxRotation);
                job.candidate.shiftCosts[s.shift] = std::round(c.total * 1e4) / 1e4;
                job.candidate.shiftRanks[s.shift] = char('0' + s.rank);
            };
            const size_t again = std::min(order.size(), size_t(kExactRescores));
            for (size_t i = 0; i < again; ++i)
                rescore(order[i]);
            std::stable_sort(order.begin(), order.end(), cheaper);
            if (whole) {
                // The matcher's points were thinned too, which moves Δ more (by 0.01–0.016: χ²
                // of fewer points): one more of the cheapest is scored on every point.
                bool changed = false;
                for (size_t i = 0; i < std::min(order.size(), size_t(kThinnedMatchRescores)); ++i)
                    if (!exact[size_t(order[i].shift)]) {
                        rescore(order[i]);
                        changed = true;
                    }
                if (changed)
                    std::stable_sort(order.begin(), order.end(), cheaper);
            }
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
        if (job.keepPlan)
            job.plan = plan;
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
    // A whole drawing with a spike (a sliver the warp pulled out to its region's corner: the
    // 24 MP elephant's "p", a hand's "a"; geometry::rasterSpikeReach) is passed over for the next
    // whole one, and taken only when none is found; a candidate with only such drawings is not
    // torn. The unwarped glyph's own reach (a serif, a pointed apex) is allowed for.
    std::optional<Option> spikedWhole;
    std::set<const Job *> spiked;
    bool lastSpiked = false;
    std::map<const Job *, double> cleanReach;
    auto isSpiked = [&](const Job *job, const QPainterPath &drawn) {
        const double reach = geometry::pathSpikeReach(drawn);
        if (reach <= geometry::kSpikeReach)
            return false;
        auto clean = cleanReach.find(job);
        if (clean == cleanReach.end())
            clean = cleanReach.emplace(job, geometry::pathSpikeReach(outlinePath(job->contours))).first;
        return reach > clean->second + geometry::kSpikeMargin;
    };
    auto firstWhole = [&](const Job *job, const std::vector<Scored> &shifts, const WarpPlan &plan) {
        lastSpiked = false;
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
            if (isWhole && isSpiked(job, drawn)) {
                spiked.insert(job);
                lastSpiked = true;
                if (!spikedWhole)
                    spikedWhole = Option{job, exact, std::move(drawn)};
                continue;
            }
            if (isWhole) {
                whole.push_back({job, exact, std::move(drawn)});
                return true;
            }
        }
        return false;
    };
    auto planOf = [&](const Job *job) -> std::shared_ptr<WarpPlan> {
        if (job->plan)
            return job->plan;
        try {
            return job->warper->plan({job->contours, *job->region, settings.samples, *job->regionContours},
                                     *job->warperParameters);
        } catch (const StageError &e) {
            choice.error = e.message();
        }
        return nullptr;
    };
    std::vector<const Job *> tried;
    if (rerank == 0) {
        // The cheapest whole drawing among the first kCandidatesChecked candidates'
        // correspondences, all of them in (rank, Δ) order across the candidates, within a
        // budget of drawings — not the first whole one among each candidate's cheapest few,
        // which depends on which few they are.
        struct Entry {
            const Job *job;
            Scored scored;
        };
        std::vector<Entry> merged;
        for (const Job *job : ranked) {
            if (int(tried.size()) >= kCandidatesChecked)
                break;
            tried.push_back(job);
            for (const Scored &s : job->best)
                merged.push_back({job, s});
            for (const Scored &s : job->rest)
                merged.push_back({job, s});
        }
        std::stable_sort(merged.begin(), merged.end(), [](const Entry &a, const Entry &b) {
            return a.scored.rank != b.scored.rank ? a.scored.rank < b.scored.rank
                                                  : a.scored.costs.total < b.scored.costs.total;
        });
        std::map<const Job *, std::shared_ptr<WarpPlan>> plans;
        std::map<const Job *, bool> drawnTorn;
        budget = kFallbackDrawings + kTopologyChecks;
        for (const Entry &e : merged) {
            if (budget <= 0 || !whole.empty())
                break;
            progress.checkCanceled();
            auto found = plans.find(e.job);
            if (found == plans.end())
                found = plans.emplace(e.job, planOf(e.job)).first;
            if (!found->second) {
                drawnTorn[e.job] = true; // its plan could not be made again (choice.error says why)
                continue;
            }
            if (firstWhole(e.job, {e.scored}, *found->second))
                break;
            if (!lastSpiked)
                drawnTorn[e.job] = true;
        }
        for (const Job *job : tried)
            if (drawnTorn.count(job) && (whole.empty() || whole.front().job != job))
                choice.torn.append(job);
    } else {
        // With a judge that re-ranks: the first whole drawing of each of the cheapest candidates.
        for (const Job *job : ranked) {
            if (int(tried.size()) >= std::max(kCandidatesChecked, rerank) || int(whole.size()) >= wanted)
                break;
            progress.checkCanceled();
            tried.push_back(job);
            budget = std::max(budget, int(job->best.size())); // the cheapest few are always drawn
            const std::shared_ptr<WarpPlan> plan = planOf(job);
            if (!plan || (!firstWhole(job, job->best, *plan) && !spiked.count(job)))
                choice.torn.append(job);
        }
        // None of the cheapest correspondences is whole: the candidates' other ones, cheapest
        // first, within a budget of drawings — among them the warper's unwarped, inscribed copy
        // when it offers one, which a cut can only trim (issue 13: "pick another correspondence").
        if (whole.empty()) {
            budget = kFallbackDrawings;
            for (const Job *job : tried) {
                progress.checkCanceled();
                const std::shared_ptr<WarpPlan> plan = planOf(job);
                if (plan && firstWhole(job, job->rest, *plan)) {
                    choice.torn.removeAll(job);
                    break;
                }
            }
        }
    }
    if (whole.empty() && spikedWhole) {
        whole.push_back(std::move(*spikedWhole));
        choice.torn.removeAll(whole.front().job);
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

} // namespace callipack::stages::matching

namespace callipack::stages {

int threadCount(int threads)
{
    // Asked once: glibc reads /sys for it on every call (0.8 % of a one-letter re-match).
    static const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));
    return threads > 0 ? threads : hardware;
}

} // namespace callipack::stages
