// SPDX-License-Identifier: GPL-3.0-or-later
// Matching (§3.4): for each letter its candidates (typefaces × cases) prepared and searched in
// parallel, one case per word, the chosen glyphs drawn, cut to their subregions and aligned to
// their neighbours' baselines. The search and the word rules are matching_internal.h's parts.
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/geometry/topology.h>
#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/legibility.h>

#include "matching_internal.h"

#include <QLineF>
#include <QMap>
#include <QSet>

#include <algorithm>
#include <cmath>
#include <limits>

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

using namespace matching;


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
            job.em = project.letters[i].shape;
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
        QStringList families = keptOne ? QStringList{kept->fontFamily} : project.typefaces;
        if (!keptOne) {
            // Font fallback: a letter none of the candidate typefaces has (a CJK or Hebrew letter
            // in a text set in the paper's Latin faces) is matched in the installed family that
            // has it, said once per character, instead of failing the letter.
            bool covered = false;
            for (char32_t variant : variants)
                for (const QString &family : families)
                    covered = covered || glyphs.hasGlyph(family, geometry::glyphTextOf(project.letters, i, variant, project.textFlow));
            bool fellBack = false;
            const std::optional<QString> fallback = covered ? std::nullopt
                : glyphs.familyFor(families, geometry::glyphTextOf(project.letters, i, project.textFlow), nullptr, &fellBack);
            if (fallback && fellBack) {
                families = {*fallback};
                const QString note = QStringLiteral("%1 is in none of the candidate typefaces; it is drawn in %2, an "
                                                    "installed family that has it (add a typeface to choose another)")
                                         .arg(describeCodePoint(c), *fallback);
                if (notes && !notes->contains(note))
                    notes->append(note);
            }
        }
        for (char32_t variant : variants) {
            for (const QString &family : families) {
                const geometry::GlyphText text = geometry::glyphTextOf(project.letters, i, variant, project.textFlow);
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
                job.em = outline->path;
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

    // Each candidate's pieces and holes and its outline at the region's scale, on every thread
    // (a job's em outline is its own copy: a QPainterPath caches its bounds in shared data).
    parallelFor(jobs.size(), settings.threads, [&](size_t j, int) {
        Job &job = jobs[j];
        job.em = geometry::unsharedCopy(job.em);
        job.expected = geometry::glyphTopology(job.em);
        job.contours = glyphContours(job.em, *job.region, settings.flattenTolerance);
        job.em = QPainterPath();
    });
    for (Job &job : jobs)
        job.keepPlan = jobs.size() <= kJobsKeepingPlans;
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
    if (project.casePolicy == CasePolicy::PerWord || project.casePolicy == CasePolicy::PerText)
        keepOneCasePerWord(project, wanted, ranked, settings.keptCandidates,
                           project.casePolicy == CasePolicy::PerText);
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
    punctuationAtTextSize(project, glyphs, subregionPaths, out);
    // A text in columns stands on no shared baseline (its letters are stacked).
    if (settings.alignBaselines && project.textFlow == TextFlow::Rows)
        alignToBaselines(project, glyphs, subregionPaths, out, settings.threads);
    // The outlines as drawn, in their final places: a few curves each (issue 18), glyph by
    // glyph on every thread (each glyph in its own subregion).
    const QHash<int, QPainterPath> &paths = subregionPaths;
    WarpedGlyph *const drawn = out.data();
    parallelFor(size_t(out.size()), settings.threads, [&](size_t i, int) {
        WarpedGlyph &g = drawn[i];
        g.outline = smoothOutline(g.outline, paths.value(g.letter), out.size() == 1 && threadCount(settings.threads) > 1);
    });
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

namespace {

/// What warpCandidate() and exactShiftCosts() warp: one candidate's plan in its letter's subregion.
struct CandidatePlan {
    std::unique_ptr<WarpPlan> plan;
    QPainterPath subregion;
};

std::optional<CandidatePlan> candidatePlan(const ProjectData &project, int letter, const GlyphCandidate &candidate,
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
            glyphs.outline(candidate.fontFamily, geometry::glyphTextOf(project.letters, letter, candidate.glyph, project.textFlow), &message);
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
    CandidatePlan made;
    made.subregion = s->path;
    made.plan = warper->plan({glyphContours(source, region, settings.flattenTolerance), region, settings.samples,
                              geometry::flattenPath(s->path, settings.flattenTolerance)},
                             *parameters);
    return made;
}

/// Δ of one warp on every point (a warper may rank on thinned ones: WarpPlan::scoresThinned).
std::optional<MatchCosts> exactCosts(const WarpOutput &out, const MatchSettings &settings)
{
    if (!settings.matcher || !geometry::isFinitePolygon(out.warpedPoints) || !std::isfinite(out.warpedArea)
        || !std::isfinite(out.regionArea))
        return std::nullopt;
    const std::unique_ptr<MatchPlan> match = settings.matcher->plan(out.sourcePoints, settings.matcherParameters);
    const MatchCosts c = match->cost(out.warpedPoints, out.warpedArea, out.regionArea);
    if (!std::isfinite(c.total) || !std::isfinite(c.shape) || !std::isfinite(c.orientation) || !std::isfinite(c.area))
        return std::nullopt;
    return c;
}

/// body(plan, fail) on `candidate`'s plan, where fail(message) returns nullopt with *error set;
/// a plan that cannot be made or a stage error reports the letter.
template <typename Result, typename Body>
std::optional<Result> onCandidatePlan(const ProjectData &project, int letter, const GlyphCandidate &candidate,
                                      const geometry::GlyphProvider &glyphs, const MatchSettings &settings,
                                      QString *error, Body &&body)
{
    auto fail = [&](const QString &message) -> std::optional<Result> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    try {
        QString message;
        const std::optional<CandidatePlan> made = candidatePlan(project, letter, candidate, glyphs, settings, &message);
        if (!made)
            return fail(message);
        return body(*made, fail);
    } catch (const StageError &e) {
        return fail(QStringLiteral("%1: %2").arg(letterLabel(project, letter), e.message()));
    } catch (const std::exception &e) {
        return fail(QStringLiteral("%1: %2").arg(letterLabel(project, letter), QString::fromLocal8Bit(e.what())));
    }
}

} // namespace

std::optional<WarpedGlyph> warpCandidate(const ProjectData &project, int letter, const GlyphCandidate &candidate,
                                         const geometry::GlyphProvider &glyphs, const MatchSettings &settings,
                                         QString *error)
{
    return onCandidatePlan<WarpedGlyph>(project, letter, candidate, glyphs, settings, error,
                                        [&](const CandidatePlan &made, auto &&fail) -> std::optional<WarpedGlyph> {
        const WarpPlan &plan = *made.plan;
        if (candidate.shift < 0 || candidate.shift >= plan.shiftCount())
            return fail(QStringLiteral("shift %1 is out of range").arg(candidate.shift));
        const WarpOutput out = plan.warp(candidate.shift);
        for (const QPolygonF &contour : out.outline)
            if (!geometry::isFinitePolygon(contour))
                throw StageError(QStringLiteral("the warper returned points that are not finite"));
        WarpedGlyph g;
        g.letter = letter;
        g.chosen = candidate;
        g.sampleCount = settings.samples;
        // The costs of this very correspondence, on every point as for every drawn glyph: the
        // browser may pick any shift (Fig. 9), not only the one matching found cheapest.
        if (const std::optional<MatchCosts> c = exactCosts(out, settings))
            g.chosen.costs = *c;
        // The glyph never leaves its subregion: what of it a warp puts across R_i's boundary (a
        // chord of R_i's samples that cuts a notch, a thin neck) is cut off there.
        g.outline = cutOutline(out.outline, made.subregion);
        // Drawn as matching draws it — a punctuation mark at the size of the text, on its word's
        // baseline, the other glyphs holding still — so that choosing a letter's own candidate
        // again gives back the glyph it had.
        QVector<WarpedGlyph> one{g};
        punctuationAtTextSize(project, glyphs, {{letter, made.subregion}}, one);
        if (settings.alignBaselines && project.textFlow == TextFlow::Rows)
            alignToBaselines(project, glyphs, {{letter, made.subregion}}, one);
        g = one.front();
        g.outline = smoothOutline(g.outline, made.subregion);
        return g;
    });
}

std::optional<QVector<double>> exactShiftCosts(const ProjectData &project, int letter, const GlyphCandidate &candidate,
                                               const geometry::GlyphProvider &glyphs, const MatchSettings &settings,
                                               QByteArray *ranks, QString *error)
{
    return onCandidatePlan<QVector<double>>(project, letter, candidate, glyphs, settings, error,
                                            [&](const CandidatePlan &made, auto &&fail) -> std::optional<QVector<double>> {
        const WarpPlan &plan = *made.plan;
        if (candidate.shiftCosts.size() != plan.shiftCount())
            return fail(QStringLiteral("%1: the candidate has %2 correspondences, its warper now %3")
                            .arg(letterLabel(project, letter)).arg(candidate.shiftCosts.size()).arg(plan.shiftCount()));
        QVector<double> costs = candidate.shiftCosts;
        QByteArray rankOf = candidate.shiftRanks;
        if (rankOf.size() != costs.size())
            rankOf = QByteArray(costs.size(), '3');
        // One matcher plan for every shift (the points warped are the same glyph's).
        std::unique_ptr<MatchPlan> match;
        for (int k = 0; k < costs.size(); ++k) {
            if (!std::isfinite(costs[k]))
                continue; // not scored by the search: left out of the curve, as it was
            const WarpOutput out = plan.warp(k);
            costs[k] = std::numeric_limits<double>::quiet_NaN();
            rankOf[k] = '3';
            if (!settings.matcher || !geometry::isFinitePolygon(out.warpedPoints) || !std::isfinite(out.warpedArea)
                || !std::isfinite(out.regionArea))
                continue;
            if (!match)
                match = settings.matcher->plan(out.sourcePoints, settings.matcherParameters);
            const MatchCosts c = match->cost(out.warpedPoints, out.warpedArea, out.regionArea);
            if (!std::isfinite(c.total))
                continue;
            // Rounded as the search stores them, so that the drawn glyph's own shift reads the same.
            costs[k] = std::round(c.total * 1e4) / 1e4;
            rankOf[k] = char('0' + correspondenceRank(out.folded, c, settings.maxRotation));
        }
        if (ranks)
            *ranks = rankOf;
        return costs;
    });
}

} // namespace callipack::stages
