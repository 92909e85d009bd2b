// SPDX-License-Identifier: GPL-3.0-or-later
// Automatic initial placement of the letters in reading order. This follows the first item of
// the paper's future work (Xu & Kaplan 2007, §6): "distribute letters automatically so that the
// eye is naturally drawn across them in the order in which they are intended to be read".
//
// In short (docs/placement.md has the details and the measured figures):
//   1. On a downscaled mask of the usable pixels, several deterministic starting layouts of n
//      sites (geodesic farthest-point sampling, equal-area sweeps along x, y and the shape's
//      geodesic diameter, rows) are each relaxed by Lloyd's method under the geodesic metric
//      (5-7-11 chamfer distances inside the shape), so protrusions receive sites in proportion
//      to their area; uneven layouts also get a variant whose sites move towards larger
//      neighbours until the region areas even out.
//   2. For each layout the order of its regions is the cheapest path through all of them
//      (Held–Karp for small n, greedy + or-opt/2-opt beyond): consecutive regions should touch,
//      and the path should run left to right and top to bottom.
//   3. Letter i goes to the i-th region of the path: its most interior point near the site,
//      angle 0, the largest scale that keeps it inside the region, capped at the word's median
//      (one type size). The level-set growth of §3.2 is simulated on the working grid, and
//      letters whose clusters grow too large shrink (small ones grow) for a few rounds.
//   4. The layout whose simulated growth reads best, is most even and best spread wins.
#include "reading_order_placement.h"

#include "geodesic_grid.h"
#include "letter_fitting.h"
#include "placement_layouts.h"
#include "reading_path.h"
#include "text_lines.h"
#include "thin_parts.h"
#include "two_threads.h"
#include "working_grid.h"

#include "raster.h"

#include <callipack/geometry/path_utils.h>

#include <opencv2/imgproc.hpp>

#include <QPainter>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace callipack::subdivide {

// The grid, the layouts, the reading path and the fitting of letters are this file's parts
// (geodesic_grid.h, placement_layouts.h, reading_path.h, letter_fitting.h).
using namespace placement;

namespace {

constexpr int kMinPixelsPerLetter = 20;     // full-resolution inside pixels a letter needs
constexpr int kMinLowPixelsPerLetter = 120; // working-grid pixels per letter we aim for
constexpr double kNearGapFraction = 0.03;   // of the longest side: a gap that nearly touches
// The choice between layouts, next to the reading cost of the simulated growth.
constexpr double kEvennessWeight = 4.0;     // × coefficient of variation of the cluster areas
constexpr double kSpreadWeight = 8.0;       // × relative excess of the clustering energy
constexpr int kPlacedLayouts = 4;           // layouts the letters are placed into and grown
constexpr int kTwoThreadLetters = 2;        // … on two threads from this many letters
constexpr double kUnevenLimit = 0.4;        // cluster areas' variation above which …
constexpr double kUnevenPenalty = 20.0;     // … each unit of it costs this much more
constexpr double kUnevenCv = 0.25;          // layouts more uneven than this also try balancing
// Texts set in lines (text_lines.h): which settings are grown, and how their cost counts.
constexpr double kSettingSlack = 1.5;       // settings costing at most this × the best …
constexpr double kSettingMargin = 0.1;      // … plus this (per letter) are grown
constexpr double kSettingWeight = 1.0;      // × letters × the setting's cost per letter

struct Parameters {
    int iterations = 30;
    int resolution = 160;
    double fill = 0.5;
    bool lineBreaks = false;
    double thinParts = 0.5;
    bool asText = true;
    double wordGap = 0.35;
    int workingPixels = kWorkingPixelsPerLetter;
};

bool boolean(const QVariantMap &parameters, const QString &name, bool fallback)
{
    const QVariant value = parameters.value(name, fallback);
    if (value.typeId() == QMetaType::Bool)
        return value.toBool();
    const QString text = value.toString().trimmed().toLower();
    if (text != QLatin1String("true") && text != QLatin1String("false"))
        throw stages::StageError(QStringLiteral("subdivide-levelset: \"%1\" must be true or false, not \"%2\"")
                                     .arg(name, value.toString()));
    return text == QLatin1String("true");
}

double number(const QVariantMap &parameters, const QString &name, double fallback, double low,
              double high, bool integer)
{
    const QVariant value = parameters.value(name, fallback);
    bool ok = false;
    const double x = value.toDouble(&ok);
    if (!ok || !std::isfinite(x) || x < low || x > high || (integer && x != std::floor(x)))
        throw stages::StageError(
            QStringLiteral("subdivide-levelset: \"%1\" must be %2 in [%3, %4], not \"%5\"")
                .arg(name, integer ? QStringLiteral("an integer") : QStringLiteral("a number"))
                .arg(low)
                .arg(high)
                .arg(value.toString()));
    return x;
}

Parameters readParameters(const QVariantMap &parameters)
{
    // The defaults repeat subdivide_levelset.json; the host normally passes resolved values.
    Parameters p;
    p.iterations = int(number(parameters, QStringLiteral("placementIterations"), p.iterations, 0,
                              200, true));
    p.resolution = int(number(parameters, QStringLiteral("placementResolution"), p.resolution, 32,
                              1024, true));
    p.fill = number(parameters, QStringLiteral("placementFill"), p.fill, 0.05, 1.0, false);
    p.thinParts = number(parameters, QStringLiteral("thinParts"), p.thinParts, 0.0, 2.0, false);
    p.lineBreaks = boolean(parameters, QStringLiteral("placementLineBreaks"), p.lineBreaks);
    p.asText = boolean(parameters, QStringLiteral("placementAsText"), p.asText);
    p.wordGap = number(parameters, QStringLiteral("wordGap"), p.wordGap, 0.0, 2.0, false);
    p.workingPixels = int(number(parameters, QStringLiteral("workingPixels"), p.workingPixels, 0,
                                 100000000, true));
    return p;
}


/// Word regions (issue 14, Fig. 12 and 17b): each region's words are placed inside its curve and
/// the rest of the text outside every region, each part set as a text of its own.
stages::PlacementResult placeWithWordRegions(const stages::PlacementInput &input, const QVariantMap &parameters,
                                             stages::Progress &progress)
{
    const int n = int(input.letterShapes.size());
    QVector<model::ConstraintCurve> others;
    QVector<const model::ConstraintCurve *> regions;
    for (const model::ConstraintCurve &c : input.constraints) {
        if (c.kind == model::ConstraintCurve::Kind::WordRegion)
            regions.append(&c);
        else
            others.append(c);
    }
    stages::PlacementResult result;
    result.seeds.resize(n);
    const QSize size = input.container.size();
    QImage inRegions(size, QImage::Format_Grayscale8);
    inRegions.fill(0);
    {
        QPainter p(&inRegions);
        p.setPen(Qt::NoPen);
        p.setBrush(Qt::white);
        for (const model::ConstraintCurve *c : regions)
            p.drawPolygon(c->polygon);
    }
    for (int part = 0; part <= regions.size(); ++part) {
        // Part k < regions: region k's words, inside it; the last part: the rest, outside all.
        QVector<int> letters;
        for (int i = 0; i < n; ++i) {
            const int word = input.text.word(i);
            int owner = int(regions.size());
            for (int k = 0; k < regions.size() && owner == regions.size(); ++k)
                if (regions[k]->words.contains(word))
                    owner = k;
            if (owner == part)
                letters.append(i);
        }
        if (letters.isEmpty())
            continue;
        QImage mask(size, QImage::Format_Grayscale8);
        if (part < regions.size()) {
            mask.fill(0);
            QPainter p(&mask);
            p.setPen(Qt::NoPen);
            p.setBrush(Qt::white);
            p.drawPolygon(regions[part]->polygon);
        } else {
            mask = inRegions;
            mask.invertPixels();
        }
        stages::PlacementInput sub;
        sub.container = input.container.copy();
        for (int y = 0; y < size.height(); ++y) {
            uchar *row = sub.container.scanLine(y);
            const uchar *m = mask.constScanLine(y);
            for (int x = 0; x < size.width(); ++x)
                if (m[x] < 128)
                    row[x] = 255; // outside this part
        }
        sub.constraints = others;
        sub.text.rightToLeft = input.text.rightToLeft;
        for (const int i : letters) {
            sub.letterShapes.append(input.letterShapes[i]);
            sub.text.words.append(input.text.word(i));
            sub.text.lines.append(input.text.line(i));
            if (!input.text.visual.isEmpty())
                sub.text.visual.append(input.text.visual[i]); // the order along a line is kept
        }
        stages::PlacementResult placed;
        try {
            placed = placeLettersInReadingOrder(sub, parameters, progress);
        } catch (const stages::StageError &e) {
            throw stages::StageError(part < regions.size()
                                         ? QStringLiteral("Word region %1: %2").arg(part + 1).arg(e.message())
                                         : QStringLiteral("Outside the word regions: %1").arg(e.message()));
        }
        for (int k = 0; k < letters.size(); ++k)
            result.seeds[letters[k]] = placed.seeds[k];
        result.exclusions += placed.exclusions;
        for (const QString &note : std::as_const(placed.notes))
            result.notes << (part < regions.size() ? QStringLiteral("word region %1: %2").arg(part + 1).arg(note) : note);
    }
    return result;
}

} // namespace

stages::PlacementResult placeLettersInReadingOrder(const stages::PlacementInput &input,
                                                   const QVariantMap &parameters,
                                                   stages::Progress &progress)
{
    if (std::any_of(input.constraints.begin(), input.constraints.end(), [](const model::ConstraintCurve &c) {
            return c.kind == model::ConstraintCurve::Kind::WordRegion;
        }))
        return placeWithWordRegions(input, parameters, progress);
    const Parameters params = readParameters(parameters);
    const int n = int(input.letterShapes.size());
    if (input.container.isNull() || input.container.width() <= 0)
        throw stages::StageError(QStringLiteral("There is no container to place letters in."));

    // The room: inside the container, outside every exclusion curve.
    Room room;
    room.lineBreaks = params.lineBreaks;
    room.inside = insideMask(input.container);
    room.size = room.inside.size();
    clearExcluded(room.inside, constraintMasks(input.constraints, room.size).excluded);
    stages::PlacementResult result;
    if (n > 0 && countSet(room.inside) >= n * kMinPixelsPerLetter) {
        // Thin parts are drawn from the container, not packed (issue 13): left out before the
        // letters are placed, so no letter is placed into a leg and no region spans two.
        const ThinParts thin = findThinParts(room.inside, n, params.thinParts, params.workingPixels);
        if (!thin.curves.isEmpty() && thin.usableAfter >= n * kMinPixelsPerLetter) {
            room.inside.setTo(0, thin.excluded);
            result.exclusions = thin.curves;
            const QString detail = QStringLiteral("narrower than %1 px (%2 of the letter height, %3 px)")
                                       .arg(qRound(thin.width))
                                       .arg(params.thinParts)
                                       .arg(qRound(thin.letterHeight));
            const QString share = QString::number(100.0 * (thin.usableBefore - thin.usableAfter) / std::max(1, thin.usableBefore), 'f', 1);
            result.notes << (thin.curves.size() == 1
                                 ? QStringLiteral("1 thin part of the shape, %1, is drawn from the container: %2 % of the shape").arg(detail, share)
                                 : QStringLiteral("%1 thin parts of the shape, %2, are drawn from the container: %3 % of the shape")
                                       .arg(thin.curves.size())
                                       .arg(detail, share));
        }
    }
    const int usable = countSet(room.inside);
    if (usable == 0)
        throw stages::StageError(QStringLiteral(
            "The container is empty (no inside pixel outside the exclusion curves): there is "
            "nowhere to place letters."));
    if (n == 0)
        return result;
    if (usable < n * kMinPixelsPerLetter)
        throw stages::StageError(
            QStringLiteral("The container has room for at most %1 letters (%2 usable pixels, "
                           "%3 per letter), but the word has %4.")
                .arg(usable / kMinPixelsPerLetter)
                .arg(usable)
                .arg(kMinPixelsPerLetter)
                .arg(n));
    {
        // Room counts only in parts a letter fits in: a field of specks (40,000 one-pixel dots)
        // has usable pixels enough but no place for a single letter (issue 19, item 1).
        const std::vector<int> areas = componentAreas(room.inside);
        const int parts = int(areas.size()) + 1;
        int roomy = 0, largest = 0;
        for (const int area : areas) {
            largest = std::max(largest, area);
            if (area >= kMinPixelsPerLetter)
                roomy += area;
        }
        if (roomy < n * kMinPixelsPerLetter)
            throw stages::StageError(
                QStringLiteral("The container has room for at most %1 letters: its %2 usable pixels lie in %3 "
                               "parts, the largest of %4 pixels, and a letter needs about %5 in one part; "
                               "the text has %6.")
                    .arg(roomy / kMinPixelsPerLetter)
                    .arg(usable)
                    .arg(parts - 1)
                    .arg(largest)
                    .arg(kMinPixelsPerLetter)
                    .arg(n));
    }
    const QString message = QStringLiteral("Placing letters in reading order");
    progress.report(0.0, message);

    // The working grid: longest side about `resolution`, finer when the letters need it.
    const cv::Size size = room.size;
    double factor = std::min(1.0, params.resolution / double(std::max(size.width, size.height)));
    factor = std::min(1.0, std::max(factor, std::sqrt(double(n) * kMinLowPixelsPerLetter / usable)));
    if (factor < 1.0) {
        room.low = downscaledMask(room.inside, factor);
        if (countSet(room.low) < n * 4) // downscaling lost too much: work at full resolution
            room.low = room.inside.clone();
    } else {
        room.low = room.inside.clone();
    }
    room.fx = double(room.low.cols) / size.width;
    room.fy = double(room.low.rows) / size.height;
    // Letters are fitted to their regions on the subdivision's working grid (working_grid.h,
    // issue 16): the regions are cells of the placement's grid either way, and a 16 MP
    // container's full-resolution copy of them cost more than the rest of the placement.
    const double target = workingTarget(n, params.workingPixels);
    if (params.workingPixels > 0 && usable > target) {
        room.k = std::sqrt(target / usable);
        room.fit = downscaledMask(room.inside, room.k);
    } else {
        room.fit = room.inside;
    }
    const Grid grid(room.low);
    room.h = std::sqrt(double(grid.pixels().size()) / n);
    room.nearGap = kNearGapFraction * std::max(room.low.cols, room.low.rows);

    // Letters per connected part of the shape, in proportion to area.
    const std::vector<std::vector<int>> parts = components(grid);
    const int lowPerLetter = std::max(1, int(kMinPixelsPerLetter * room.fx * room.fy));
    const std::vector<int> perPart = allocate(parts, n, lowPerLetter);

    // Keys for the deterministic starting layouts.
    cv::Mat1f depth;
    {
        cv::Mat1b padded;
        cv::copyMakeBorder(room.low, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
        cv::distanceTransform(padded, depth, cv::DIST_L2, cv::DIST_MASK_5);
    }
    std::vector<double> keyX(grid.cells(), 0.0), keyY(grid.cells(), 0.0),
        keyG(grid.cells(), 0.0);
    std::vector<int> deepest(parts.size(), -1);
    for (size_t c = 0; c < parts.size(); ++c) {
        for (const int p : parts[c]) {
            keyX[size_t(p)] = grid.x(p);
            keyY[size_t(p)] = grid.y(p);
            if (deepest[c] < 0
                || depth(grid.y(p) + 1, grid.x(p) + 1)
                       > depth(grid.y(deepest[c]) + 1, grid.x(deepest[c]) + 1))
                deepest[c] = p;
        }
        if (perPart[c] == 0)
            continue;
        // Geodesic diameter: the end farthest from the deepest pixel, and the end farthest from
        // that; the sweep runs from whichever end is nearer the top left.
        std::vector<int> label, dist;
        grid.voronoi({deepest[c]}, label, dist);
        int e0 = parts[c].front();
        for (const int p : parts[c])
            if (dist[size_t(p)] > dist[size_t(e0)])
                e0 = p;
        std::vector<int> d0;
        grid.voronoi({e0}, label, d0);
        int e1 = e0;
        for (const int p : parts[c])
            if (d0[size_t(p)] > d0[size_t(e1)])
                e1 = p;
        std::vector<int> d1;
        grid.voronoi({e1}, label, d1);
        const bool fromE0 = grid.x(e0) + grid.y(e0) <= grid.x(e1) + grid.y(e1);
        for (const int p : parts[c])
            keyG[size_t(p)] = fromE0 ? d0[size_t(p)] : d1[size_t(p)];
    }

    enum class Start { Farthest, SweepX, SweepY, Geodesic, Rows2, Rows3 };
    std::vector<Start> starts{Start::Farthest, Start::SweepX, Start::SweepY, Start::Geodesic};
    if (n >= 4)
        starts.push_back(Start::Rows2);
    if (n >= 6)
        starts.push_back(Start::Rows3);

    std::vector<Layout> layouts;
    if (params.asText) {
        // The text set in lines inside the shape (issue 14, text_lines.h): each setting's sites
        // are the letters in text order, so the order is the letters' own.
        std::vector<double> widths;
        for (const QPainterPath &shape : input.letterShapes)
            widths.push_back(shape.isEmpty() ? 0.5 : shape.boundingRect().width());
        TextSettingOptions options;
        options.wordGap = params.wordGap;
        options.best = kPlacedLayouts;
        options.progress = &progress;
        options.report = [&](double share) { progress.report(0.5 * share, QStringLiteral("Setting the text in lines")); };
        const std::vector<TextSetting> settings = setText(room.low, widths, input.text, options);
        for (const TextSetting &setting : settings) {
            // Only settings nearly as good as the best go on to be grown and judged.
            if (setting.cost > kSettingSlack * settings.front().cost + kSettingMargin)
                continue;
            std::vector<int> sites;
            std::vector<char> taken(grid.cells(), 0);
            for (const cv::Point &p : setting.sites) {
                int site = grid.index(p.x, p.y);
                if (taken[size_t(site)]) {
                    // Two letters on one working pixel (a tiny run): the nearest free one.
                    double bestD = std::numeric_limits<double>::infinity();
                    for (const int q : grid.pixels()) {
                        const double d = std::hypot(grid.x(q) - p.x, grid.y(q) - p.y);
                        if (!taken[size_t(q)] && d < bestD) {
                            bestD = d;
                            site = q;
                        }
                    }
                }
                taken[size_t(site)] = 1;
                sites.push_back(site);
            }
            Layout l = relax(grid, sites, 0, progress);
            l.settingCost = setting.cost;
            l.text = true;
            l.order.resize(size_t(n));
            std::iota(l.order.begin(), l.order.end(), 0);
            const ReadingCosts costs = readingCosts(
                l.regions, touching(grid, l.label, size_t(n), room.h, room.nearGap), room.h, true);
            l.pathCost = costs.start[0];
            for (int i = 1; i < n; ++i)
                l.pathCost += costs.step[size_t(i - 1)][size_t(i)];
            layouts.push_back(std::move(l));
        }
        if (!layouts.empty()) {
            room.lineBreaks = true; // the growth is judged as lines of text
            starts.clear();
        }
    }
    for (size_t s = 0; s < starts.size(); ++s) {
        std::vector<int> sites;
        for (size_t c = 0; c < parts.size(); ++c) {
            const int k = perPart[c];
            if (k == 0)
                continue;
            std::vector<int> partSites;
            switch (starts[s]) {
            case Start::Farthest: partSites = farthestSites(grid, parts[c], deepest[c], k); break;
            case Start::SweepX: partSites = sweepSites(grid, parts[c], keyX, k); break;
            case Start::SweepY: partSites = sweepSites(grid, parts[c], keyY, k); break;
            case Start::Geodesic: partSites = sweepSites(grid, parts[c], keyG, k); break;
            case Start::Rows2: partSites = rowSites(grid, parts[c], k, std::min(k, 2)); break;
            case Start::Rows3: partSites = rowSites(grid, parts[c], k, std::min(k, 3)); break;
            }
            sites.insert(sites.end(), partSites.begin(), partSites.end());
        }
        // Sites must be distinct pixels; missing ones (tiny parts) take free pixels.
        std::sort(sites.begin(), sites.end());
        sites.erase(std::unique(sites.begin(), sites.end()), sites.end());
        for (const int p : grid.pixels()) {
            if (int(sites.size()) >= n)
                break;
            if (!std::binary_search(sites.begin(), sites.end(), p))
                sites.insert(std::lower_bound(sites.begin(), sites.end(), p), p);
        }
        std::vector<Layout> candidates{relax(grid, sites, params.iterations, progress)};
        if (candidates.front().regions.cv > kUnevenCv)
            candidates.push_back(balanceSites(grid, candidates.front(), progress));
        for (Layout &l : candidates) {
            const ReadingCosts costs = readingCosts(
                l.regions, touching(grid, l.label, size_t(n), room.h, room.nearGap), room.h,
                room.lineBreaks);
            l.order = cheapestPath(costs.step, costs.start, &l.pathCost);
            const bool seen = std::any_of(layouts.begin(), layouts.end(), [&](const Layout &o) {
                std::vector<int> a = o.sites, b = l.sites;
                std::sort(a.begin(), a.end());
                std::sort(b.begin(), b.end());
                return a == b; // another start relaxed to the same layout
            });
            if (!seen)
                layouts.push_back(std::move(l));
        }
        progress.report(0.6 * double(s + 1) / double(starts.size()), message);
    }

    // Place the letters into the most promising layouts (by the same score over the layouts'
    // own regions); keep the one whose growth reads best, is most even and is spread most
    // evenly over the shape.
    double leastEnergy = std::numeric_limits<double>::infinity();
    for (const Layout &l : layouts)
        leastEnergy = std::min(leastEnergy, l.energy);
    auto score = [&](double readingCost, double cv, const Layout &l) {
        return readingCost + kEvennessWeight * cv + kUnevenPenalty * std::max(0.0, cv - kUnevenLimit)
            + kSpreadWeight * (leastEnergy > 0 ? l.energy / leastEnergy - 1.0 : 0.0)
            + kSettingWeight * n * l.settingCost;
    };
    std::stable_sort(layouts.begin(), layouts.end(), [&](const Layout &a, const Layout &b) {
        return score(a.pathCost, a.regions.cv, a) < score(b.pathCost, b.regions.cv, b);
    });
    layouts.resize(std::min(layouts.size(), size_t(kPlacedLayouts)));
    // Each layout grown on its own; a long text's on two threads, the second with its own copy
    // of the letters' shapes (a QPainterPath caches its bounds in its shared data). The same
    // placements either way, compared in the layouts' order.
    std::vector<Placement> placed(layouts.size());
    const bool split = twoThreads(n >= kTwoThreadLetters && layouts.size() >= 2);
    QVector<QPainterPath> shapes; // the second thread's
    if (split)
        for (const QPainterPath &shape : input.letterShapes)
            shapes.append(geometry::unsharedCopy(shape));
    alternateOverTwoThreads(int(layouts.size()), split, [&](int i, bool second) {
        placed[size_t(i)] = placeIntoLayout(room, grid, layouts[size_t(i)], second ? shapes : input.letterShapes,
                                            params.fill, progress);
        if (!second)
            progress.report(0.6 + 0.4 * double(i + 1) / double(layouts.size()), message);
    });
    Placement chosen;
    for (size_t i = 0; i < layouts.size(); ++i) {
        Placement &p = placed[i];
        p.score = score(p.readingCost, p.cv, layouts[i]);
        if (p.score < chosen.score)
            chosen = std::move(p);
    }
    result.seeds = chosen.seeds;
    return result;
}

} // namespace callipack::subdivide
