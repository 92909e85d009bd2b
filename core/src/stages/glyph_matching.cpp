// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/stages/glyph_matching.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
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

struct Job {
    int letter = 0;                 // index into project.letters
    GlyphCandidate candidate;       // costs and shift filled in by the job
    QVector<QPolygonF> contours;    // the glyph, flattened at the region's scale
    const QPolygonF *region = nullptr;
    const QVector<QPolygonF> *regionContours = nullptr;
    QString error;
    bool done = false;
    int rank = 2;                   // correspondenceRank() of the best shift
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

// Every shift of one candidate (§3.4: "We compute Δ for every possible correspondence").
void evaluate(Job &job, const MatchSettings &settings, const Progress &progress)
{
    try {
        WarpInput input{job.contours, *job.region, settings.samples, *job.regionContours};
        const std::unique_ptr<WarpPlan> plan = settings.warper->plan(input, settings.warperParameters);
        const int shifts = plan->shiftCount();
        if (shifts <= 0)
            throw StageError(QStringLiteral("the warper offers no correspondence"));
        if (shifts > 100000)
            throw StageError(QStringLiteral("the warper offers %1 correspondences (at most 100000)").arg(shifts));
        const WarpOutput first = plan->warp(0);
        const std::unique_ptr<MatchPlan> match = settings.matcher->plan(first.sourcePoints, settings.matcherParameters);
        // A warp whose pieces fold over themselves draws a self-overlapping glyph that no cost
        // term sees well, and one turned on its side reads as another letter or none: shifts
        // are ranked first (correspondenceRank), and Δ decides within the best rank present.
        MatchCosts best;
        int bestShift = -1;
        int bestRank = 3;
        for (int k = 0; k < shifts; ++k) {
            if ((k & 15) == 0)
                progress.checkCanceled();
            const WarpOutput out = k == 0 ? first : plan->warp(k);
            if (out.folded && bestRank < 2)
                continue; // cannot win: skip the matcher
            if (!geometry::isFinitePolygon(out.warpedPoints) || !std::isfinite(out.warpedArea)
                || !std::isfinite(out.regionArea))
                continue; // a warper's garbage is no correspondence
            const MatchCosts c = match->cost(out.warpedPoints, out.warpedArea, out.regionArea);
            if (!std::isfinite(c.total) || !std::isfinite(c.shape) || !std::isfinite(c.orientation)
                || !std::isfinite(c.area))
                continue;
            const int rank = correspondenceRank(out.folded, c, settings.maxRotation);
            if (bestShift < 0 || rank < bestRank || (rank == bestRank && c.total < best.total)) {
                best = c;
                bestShift = k;
                bestRank = rank;
            }
        }
        if (bestShift < 0)
            throw StageError(QStringLiteral("no correspondence gave a finite cost"));
        job.candidate.shift = bestShift;
        job.candidate.costs = best;
        job.rank = bestRank;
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

void runParallel(std::vector<Job> &jobs, const MatchSettings &settings, Progress &progress)
{
    const int threads = settings.threads > 0 ? settings.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    std::atomic<size_t> next{0};
    std::atomic<size_t> finished{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&] {
        for (size_t i = next++; i < jobs.size(); i = next++) {
            try {
                evaluate(jobs[i], settings, progress);
            } catch (...) {
                std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure)
                    failure = std::current_exception();
                next = jobs.size();
                return;
            }
            ++finished;
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min<int>(threads, int(jobs.size())); ++t)
        pool.emplace_back(worker);
    worker();
    for (std::thread &t : pool)
        t.join();
    if (failure)
        std::rethrow_exception(failure);
}

QString letterLabel(const ProjectData &project, int letter)
{
    return QStringLiteral("letter %1 %2").arg(letter).arg(describeLetter(project.letters[letter]));
}

} // namespace

std::optional<QVector<WarpedGlyph>> matchGlyphs(const ProjectData &project, const QVector<int> &letters,
                                                const geometry::GlyphProvider &glyphs, const MatchSettings &settings,
                                                Progress &progress, QString *error)
{
    auto setError = [&](const QString &message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (!settings.warper || !settings.matcher)
        return setError(QStringLiteral("no warper or matcher to match with"));
    QVector<int> wanted = letters;
    if (wanted.isEmpty())
        for (int i = 0; i < project.letters.size(); ++i)
            wanted.append(i);
    // Typefaces are needed for the characters; shape letters bring their own outline.
    for (int i : wanted)
        if (i >= 0 && i < project.letters.size() && !project.letters[i].isShape() && project.typefaces.isEmpty())
            return setError(QStringLiteral("no candidate typefaces are chosen"));

    // Regions first: a degenerate one fails the whole run before any work.
    QHash<int, QPolygonF> regions;
    QHash<int, QVector<QPolygonF>> regionContours;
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
        if (region.size() < 3 || std::abs(geometry::signedArea(region)) < 4.0)
            return setError(QStringLiteral("%1: its subregion is too small or thin to warp a glyph into").arg(letterLabel(project, i)));
        regions.insert(i, region);
        regionContours.insert(i, geometry::flattenPath(s->path, settings.flattenTolerance));
    }

    std::vector<Job> jobs;
    for (int i : wanted) {
        const char32_t c = project.letters[i].character;
        if (project.letters[i].isShape()) {
            // A shape letter has one candidate, itself: no typefaces, no cases (§5's symbols).
            Job job;
            job.letter = i;
            job.candidate.glyph = c;
            job.region = &regions[i];
            job.regionContours = &regionContours[i];
            job.contours = glyphContours(project.letters[i].shape, *job.region, settings.flattenTolerance);
            jobs.push_back(std::move(job));
            continue;
        }
        bool any = false;
        for (char32_t variant : caseVariants(c, project.tryLowerCase, project.tryUpperCase)) {
            for (const QString &family : project.typefaces) {
                if (!glyphs.hasGlyph(family, variant))
                    continue;
                QString message;
                const std::optional<geometry::GlyphOutline> outline = glyphs.outline(family, variant, &message);
                if (!outline || outline->path.isEmpty())
                    continue; // e.g. a font that maps the character to an empty glyph
                Job job;
                job.letter = i;
                job.candidate.fontFamily = family;
                job.candidate.glyph = variant;
                job.region = &regions[i];
                job.regionContours = &regionContours[i];
                job.contours = glyphContours(outline->path, *job.region, settings.flattenTolerance);
                jobs.push_back(std::move(job));
                any = true;
            }
        }
        if (!any)
            return setError(QStringLiteral("%1: none of the candidate typefaces (%2) has a glyph for it")
                                .arg(letterLabel(project, i), project.typefaces.join(QStringLiteral(", "))));
    }

    progress.report(0.0, QStringLiteral("Matching %1 candidate glyphs").arg(jobs.size()));
    runParallel(jobs, settings, progress);

    QVector<WarpedGlyph> out;
    for (int i : wanted) {
        WarpedGlyph g;
        g.letter = i;
        g.sampleCount = settings.samples;
        QStringList failures;
        std::vector<std::pair<int, GlyphCandidate>> ranked;
        for (const Job &job : jobs) {
            if (job.letter != i)
                continue;
            if (job.done)
                ranked.emplace_back(job.rank, job.candidate);
            else
                failures << QStringLiteral("%1 %2: %3").arg(job.candidate.fontFamily, describeCodePoint(job.candidate.glyph), job.error);
        }
        if (ranked.empty())
            return setError(QStringLiteral("%1: no candidate could be warped (%2)").arg(letterLabel(project, i), failures.join(QStringLiteral("; "))));
        // The same ranking across candidates as across shifts: an upright unfolded candidate
        // beats a cheaper one that had to be turned or folded.
        std::stable_sort(ranked.begin(), ranked.end(), [](const auto &a, const auto &b) {
            return a.first != b.first ? a.first < b.first : a.second.costs.total < b.second.costs.total;
        });
        for (const auto &entry : ranked)
            g.candidates.append(entry.second);
        g.chosen = g.candidates.first();
        QString message;
        const std::optional<WarpedGlyph> warped = warpCandidate(project, i, g.chosen, glyphs, settings, &message);
        if (!warped)
            return setError(message);
        g.outline = warped->outline;
        out.append(g);
    }
    progress.report(1.0, QStringLiteral("Matched %1 letters").arg(out.size()));
    return out;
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
        const std::optional<geometry::GlyphOutline> outline = glyphs.outline(candidate.fontFamily, candidate.glyph, &message);
        if (!outline)
            return setError(message);
        source = outline->path;
    }
    try {
        const std::unique_ptr<WarpPlan> plan = settings.warper->plan(
            {glyphContours(source, region, settings.flattenTolerance), region, settings.samples,
             geometry::flattenPath(s->path, settings.flattenTolerance)},
            settings.warperParameters);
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
        // The glyph never leaves its subregion: what of it a warp puts across R_i's boundary (a
        // chord of R_i's samples that cuts a notch, a thin neck) is cut off there.
        QPainterPath subregion = s->path;
        subregion.setFillRule(Qt::OddEvenFill);
        g.outline = outlinePath(out.outline).intersected(subregion);
        g.outline.setFillRule(Qt::OddEvenFill);
        return g;
    } catch (const StageError &e) {
        return setError(QStringLiteral("%1: %2").arg(letterLabel(project, letter), e.message()));
    } catch (const std::exception &e) {
        return setError(QStringLiteral("%1: %2").arg(letterLabel(project, letter), QString::fromLocal8Bit(e.what())));
    }
}

} // namespace callipack::stages
