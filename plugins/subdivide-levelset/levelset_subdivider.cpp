// SPDX-License-Identifier: GPL-3.0-or-later
#include "levelset_subdivider.h"

#include "level_set_growth.h"
#include "reading_order_placement.h"
#include "region_paths.h"
#include "relaxation.h"
#include "text_order.h"
#include "working_grid.h"

#include <callipack/stages/stage_error.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <numeric>
#include <cmath>

namespace callipack::subdivide {

stages::PlacementResult LevelSetSubdivider::placeLetters(const stages::PlacementInput &input,
                                                         const QVariantMap &parameters,
                                                         stages::Progress &progress) const
{
    return placeLettersInReadingOrder(input, parameters, progress);
}

// subdivide(): see below.

} // namespace callipack::subdivide

// ---------------------------------------------------------------------------------------------
// subdivide(): §3.2 — level-set growth, Lloyd relaxation, regions to paths.

namespace callipack::subdivide {

namespace {

// How uneven a subdivision is, lower is better: the coefficient of variation of the cluster
// areas plus the share of consecutive letters whose clusters do not touch (reading order, §6).
double unevenness(const GrowthResult &grown, int n, const stages::TextLayout &text)
{
    if (n <= 1)
        return 0.0;
    double mean = 0.0;
    for (int a : grown.areas)
        mean += a;
    mean /= n;
    double variance = 0.0;
    for (int a : grown.areas)
        variance += (a - mean) * (a - mean);
    const double cv = mean > 0 ? std::sqrt(variance / n) / mean : 0.0;
    std::vector<char> touches(size_t(n), 0); // touches[i]: label i+1 meets label i+2
    const cv::Mat1w &labels = grown.labels;
    for (int y = 0; y < labels.rows; ++y) {
        const ushort *row = labels.ptr<ushort>(y);
        const ushort *below = y + 1 < labels.rows ? labels.ptr<ushort>(y + 1) : nullptr;
        for (int x = 0; x < labels.cols; ++x) {
            const int a = row[x];
            if (a == 0)
                continue;
            auto check = [&](int b) {
                if (b == 0)
                    return;
                if (b == a + 1)
                    touches[size_t(a - 1)] = 1;
                else if (b + 1 == a)
                    touches[size_t(b - 1)] = 1;
            };
            if (x + 1 < labels.cols)
                check(row[x + 1]);
            if (below)
                check(below[x]);
        }
    }
    // Consecutive letters of one word should touch; words are apart on purpose (issue 14).
    int apart = 0;
    for (int i = 0; i + 1 < n; ++i)
        apart += !touches[size_t(i)] && text.word(i) == text.word(i + 1);
    return cv + double(apart) / (n - 1);
}

// How much a step that breaks the reading order counts against a relaxation step, per share of
// the steps (issue 14): more than the whole unevenness of a typical subdivision.
constexpr double kMisreadWeight = 2.0;
constexpr double kInOrder = 0.2; // seeds misread at most this much are in reading order

// Below this many usable pixels per letter a cluster cannot hold a readable letter (and the
// smoothing would erase it).
constexpr int kMinPixelsPerLetter = 20;

double doubleParameter(const QVariantMap &parameters, const QString &name, double fallback,
                       double lo, double hi)
{
    const QVariant value = parameters.value(name);
    if (!value.isValid())
        return fallback;
    bool ok = false;
    const double v = value.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw stages::StageError(
            LevelSetSubdivider::tr("Parameter %1 must be a number, not \"%2\".")
                .arg(name, value.toString()));
    return std::clamp(v, lo, hi);
}

int intParameter(const QVariantMap &parameters, const QString &name, int fallback, int lo, int hi)
{
    return int(std::lround(doubleParameter(parameters, name, fallback, lo, hi)));
}

QString pointText(const QPointF &p)
{
    return QStringLiteral("(%1, %2)").arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1);
}

void addNotes(QStringList &notes, const QStringList &more)
{
    for (const QString &note : more)
        if (!notes.contains(note))
            notes << note;
}

QImage labelImage(const cv::Mat1w &labels)
{
    QImage image(labels.cols, labels.rows, QImage::Format_Grayscale16);
    for (int y = 0; y < labels.rows; ++y)
        std::copy_n(labels.ptr<ushort>(y), labels.cols,
                    reinterpret_cast<quint16 *>(image.scanLine(y)));
    return image;
}

} // namespace

stages::SubdivisionResult LevelSetSubdivider::subdivide(const stages::SubdivisionInput &input,
                                                        const QVariantMap &parameters,
                                                        stages::Progress &progress) const
{
    if (input.container.isNull() || input.container.width() <= 0 || input.container.height() <= 0)
        throw stages::StageError(tr("The container is empty."));
    const int n = int(input.letterShapes.size());
    if (n == 0)
        throw stages::StageError(tr("There are no letters to divide the container among."));
    if (input.seeds.size() != n)
        throw stages::StageError(tr("%1 seeds were given for %2 letters; every letter needs "
                                    "exactly one seed.")
                                     .arg(input.seeds.size())
                                     .arg(n));
    if (n >= 65535)
        throw stages::StageError(tr("At most 65534 letters can be subdivided, not %1.").arg(n));

    RelaxationSettings relax;
    relax.snugness = doubleParameter(parameters, QStringLiteral("snugness"), 0.85, 0.1, 1.0);
    relax.autoOrient = parameters.value(QStringLiteral("autoOrient"), false).toBool();
    relax.oneTypeSize = parameters.value(QStringLiteral("oneTypeSize"), true).toBool();
    const double tolerance = doubleParameter(parameters, QStringLiteral("tolerance"), 0.5, 0.0, 1e9);
    RegionPathSettings trace;
    trace.smoothIterations = intParameter(parameters, QStringLiteral("smoothIterations"), 2, 0, 10);
    trace.smoothKernel = intParameter(parameters, QStringLiteral("smoothKernel"), 5, 1, 51);
    trace.gapKernel = intParameter(parameters, QStringLiteral("gapKernel"), 3, 1, 51);
    trace.curveTolerance = doubleParameter(parameters, QStringLiteral("curveTolerance"), 0.2, 0, 5);
    trace.cornerThreshold =
        doubleParameter(parameters, QStringLiteral("cornerThreshold"), 1.0, 0, 1.3334);
    const int iterations = std::max(0, input.iterations);

    progress.report(0.0, tr("Preparing the container"));
    // The container's usable pixels at full resolution; the growth and relaxation run on the
    // working grid (working_grid.h, issue 16), which is the container itself unless it is large.
    cv::Mat1b usable = insideMask(input.container);
    const ConstraintMasks masks = constraintMasks(input.constraints, usable.size());
    if (countSet(usable) == 0)
        throw stages::StageError(tr("The container is empty."));
    clearExcluded(usable, masks.excluded);
    const int usableCount = countSet(usable);
    if (usableCount == 0)
        throw stages::StageError(tr("The exclusion curves cover the whole container."));
    const int room = usableCount / kMinPixelsPerLetter;
    if (n > room)
        throw stages::StageError(tr("The container has room for at most %1 letters of the %2 "
                                    "given (%3 usable pixels; each letter needs about %4).")
                                     .arg(room)
                                     .arg(n)
                                     .arg(usableCount)
                                     .arg(kMinPixelsPerLetter));
    const WorkingGrid grid =
        workingGrid(input.container, input.constraints, usable, n,
                    intParameter(parameters, QStringLiteral("workingPixels"), kWorkingPixelsPerLetter,
                                 0, 100000000));
    LevelSetGrowth growth(grid.container, grid.constraints);
    if (growth.usableCount() < n)
        throw stages::StageError(tr("The container has room for at most %1 letters of the %2 "
                                    "given.")
                                     .arg(growth.usableCount())
                                     .arg(n));

    stages::SubdivisionResult result;
    QVector<model::Seed> seeds = input.seeds;
    for (int i = 0; i < n; ++i) {
        model::Seed &seed = seeds[i];
        if (!std::isfinite(seed.angle))
            seed.angle = 0.0;
        if (!std::isfinite(seed.scale) || seed.scale <= 0) {
            result.notes << tr("Letter %1 had no usable scale; it starts at 1 (a documented "
                               "correction).")
                                .arg(i + 1);
            seed.scale = 1.0;
        }
        seed = grid.toWorking(seed);
        const QPointF p = seed.position;
        const bool finite = std::isfinite(p.x()) && std::isfinite(p.y());
        if (finite && growth.isUsable(int(std::floor(p.x())), int(std::floor(p.y()))))
            continue;
        const cv::Point nearest = growth.nearestUsablePixel(p);
        seed.position = QPointF(nearest.x + 0.5, nearest.y + 0.5);
        result.notes << tr("Letter %1's seed %2 is outside the container or inside an exclusion "
                           "curve; it was moved to the nearest usable pixel %3 (a documented "
                           "correction).")
                            .arg(i + 1)
                            .arg(finite ? pointText(input.seeds[i].position) : tr("(not a number)"))
                            .arg(pointText(grid.toContainer(seed).position));
    }

    // §3.2: grow, then "move each letter to the centroid of its cluster", rescale and regrow
    // until the letters settle. Every growth is the same function of its seeds (clean-up
    // included), so a run of k steps equals k runs of one step.
    const double steps = iterations + 2.0;
    // Letters set in lines (issue 14) keep their lines through the run: the seeds given are read
    // as lines once, and each growth keeps every line in the band around its seeds' middle.
    // Word regions (issue 14): each letter grows in its word's region, or outside them all.
    std::vector<int> letterArea;
    if (growth.wordRegionCount() > 0) {
        std::vector<int> area(size_t(n), 0);
        int k = 0;
        for (const model::ConstraintCurve &c : input.constraints) {
            if (c.kind != model::ConstraintCurve::Kind::WordRegion)
                continue;
            ++k;
            for (int i = 0; i < n; ++i)
                if (c.words.contains(input.text.word(i)) && area[size_t(i)] == 0)
                    area[size_t(i)] = k;
        }
        letterArea = area;
        growth.setLetterAreas(std::move(area));
    }
    const LineZones lines = parameters.value(QStringLiteral("lineZones"), true).toBool() && growth.wordRegionCount() == 0
        ? lineZones(seeds, input.letterShapes, input.text, growth.size().height)
        : LineZones{};
    auto grow = [&](const QVector<model::Seed> &s) {
        if (!lines.letterLine.empty()) {
            std::vector<int> zone = zonesAround(s, lines.letterLine, growth.size().height);
            growth.setLineZones(zone.empty() ? std::vector<int>{} : lines.letterLine, std::move(zone));
        }
        return growth.grow(input.letterShapes, s, &progress);
    };
    // What a step is worth: even areas, touching neighbours, and the text still reading in order.
    // Seeds in reading order — a designer's or the automatic placement's — keep it (issue 15,
    // keepOrder): each relaxation step from seeds in order is damped where it would reorder them
    // (keepReadingOrder), and a step's score counts how much worse than the seeds given the text
    // reads where its glyphs will stand, at the clusters' centroids. Without keepOrder, only
    // seeds set in lines count how their seeds read (issue 14), and the steps are the paper's.
    const bool keepOrder = parameters.value(QStringLiteral("keepOrder"), true).toBool();
    const double misreadAtStart = misreadSteps(seeds, input.letterShapes, input.text);
    const bool inOrder = misreadAtStart <= kInOrder && (keepOrder || !lines.letterLine.empty());
    auto scoreOf = [&](const GrowthResult &g, const QVector<model::Seed> &s) {
        const double misread = inOrder
            ? std::max(0.0, misreadSteps(keepOrder ? clusterCentres(g.labels, s) : s, input.letterShapes, input.text) - misreadAtStart)
            : 0.0;
        return unevenness(g, n, input.text) + kMisreadWeight * misread;
    };
    progress.report(0.5 / steps, tr("Growing clusters"));
    GrowthResult grown = grow(seeds);
    addNotes(result.notes, grown.notes);
    // Lloyd steps can drift (a letter pulled out of a leg leaves it to a neighbour), so a run of
    // several steps keeps the most even subdivision it met — the "until the user is satisfied"
    // of §3.2 made automatic. A single step (the editor's Step) is always taken.
    const bool keepBest = iterations > 1 && parameters.value(QStringLiteral("keepBest"), true).toBool();
    GrowthResult best = grown;
    QVector<model::Seed> bestSeeds = seeds;
    double bestScore = scoreOf(grown, seeds);
    for (int step = 1; step <= iterations; ++step) {
        progress.checkCanceled();
        progress.report(step / steps, tr("Relaxation step %1 of at most %2").arg(step).arg(iterations));
        const RelaxationStep relaxed = relaxSeeds(grown.labels, input.letterShapes, seeds, relax);
        double movement = relaxed.movement; // working pixels
        if (keepOrder && misreadSteps(seeds, input.letterShapes, input.text) <= kInOrder) {
            const QVector<model::Seed> kept = keepReadingOrder(seeds, relaxed.seeds, input.letterShapes, input.text);
            movement = 0.0;
            for (int i = 0; i < n; ++i)
                movement = std::max(movement, QLineF(seeds[i].position, kept[i].position).length());
            seeds = kept;
        } else {
            seeds = relaxed.seeds;
        }
        movement = grid.toContainerLength(movement);
        result.lastMovement = movement;
        result.iterationsRun = step;
        const bool last = step == iterations || movement < tolerance;
        grown = grow(seeds);
        const double score = scoreOf(grown, seeds);
        if (score <= bestScore) { // ties go to the later, more relaxed step
            bestScore = score;
            best = grown;
            bestSeeds = seeds;
        }
        if (last) {
            addNotes(result.notes, grown.notes);
            break;
        }
    }
    if (keepBest) {
        grown = best;
        seeds = bestSeeds;
    }
    // Back in the container's frame: the seeds, and the clusters by one full-resolution pass.
    for (model::Seed &seed : seeds)
        seed = grid.toContainer(seed);
    cv::Mat1w labels = grown.labels;
    QImage labelPixels; // what `labels` points into when they are upsampled (no copy at the end)
    int unreachable = grown.unreachable;
    if (grid.scaled()) {
        std::vector<uint8_t> pixelArea;
        if (!letterArea.empty()) {
            pixelArea.assign(size_t(usable.rows) * size_t(usable.cols), 0);
            for (int k = int(std::min<size_t>(masks.wordRegions.size(), 254)) - 1; k >= 0; --k)
                for (int y = 0; y < usable.rows; ++y) {
                    const uchar *w = masks.wordRegions[size_t(k)].ptr<uchar>(y);
                    for (int x = 0; x < usable.cols; ++x)
                        if (w[x])
                            pixelArea[size_t(y) * size_t(usable.cols) + size_t(x)] = uint8_t(k + 1);
                }
        }
        const int band = int(std::ceil(1.5 / std::min(grid.sx, grid.sy))) + 2;
        labels = upsampleLabels(grown.labels, grid, usable, band, pixelArea, letterArea, masks.forced, &labelPixels);
        unreachable = usableCount - cv::countNonZero(labels);
    }
    if (unreachable > 0)
        result.notes << tr("%n container pixel(s) cannot be reached from any letter (a part of "
                           "the container with no letter in it) and stay unassigned.",
                           nullptr, unreachable);

    openWordGaps(labels, seeds, input.letterShapes, input.text,
                 doubleParameter(parameters, QStringLiteral("wordGap"), 0.35, 0.0, 2.0));

    progress.checkCanceled();
    progress.report((iterations + 1.0) / steps, tr("Tracing subregions"));
    QVector<QPointF> positions;
    positions.reserve(n);
    for (const model::Seed &seed : seeds)
        positions << seed.position;
    QStringList traceNotes;
    result.subregions = regionPaths(labels, usable, positions, trace, &traceNotes, &progress);
    addNotes(result.notes, traceNotes);
    result.labels = !labelPixels.isNull() && labels.data == labelPixels.constBits() ? labelPixels : labelImage(labels);
    result.seeds = seeds;
    progress.report(1.0, tr("Subdivided"));
    return result;
}

} // namespace callipack::subdivide
