// SPDX-License-Identifier: GPL-3.0-or-later
#include "levelset_subdivider.h"

#include "level_set_growth.h"
#include "reading_order_placement.h"
#include "region_paths.h"
#include "relaxation.h"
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
/// Letter k's box at its seed, in pixels (an empty glyph counts as a modest 0.5 × 0.7 em box).
QSizeF letterBox(const QVector<QPainterPath> &shapes, const QVector<model::Seed> &seeds, int k)
{
    const QRectF em = shapes[k].isEmpty() ? QRectF(0, 0, 0.5, 0.7) : shapes[k].boundingRect();
    return QSizeF(em.width(), em.height()) * (seeds[k].scale * 100.0);
}

/// How far a reader goes astray on each step from letter i to i + 1 (issue 14): 0 for a step
/// right along a line or a return to the start of a line below, 0.5 down a column, 1 for any
/// other — judged from the seeds and their letters' boxes as callipack-measure judges glyphs.
std::vector<double> stepCosts(const QVector<model::Seed> &seeds, const QVector<QPainterPath> &shapes,
                              const stages::TextLayout &text)
{
    const int n = int(seeds.size());
    std::vector<double> cost(size_t(std::max(0, n - 1)), 0.0);
    for (int i = 0; i + 1 < n; ++i) {
        const QSizeF a = letterBox(shapes, seeds, i), b = letterBox(shapes, seeds, i + 1);
        const double w = 0.5 * (a.width() + b.width()), h = 0.5 * (a.height() + b.height());
        double dx = seeds[i + 1].position.x() - seeds[i].position.x();
        const double dy = seeds[i + 1].position.y() - seeds[i].position.y();
        if (text.rightToLeft)
            dx = -dx;
        if (dx > 0.2 * w && std::abs(dy) <= 0.5 * h)
            continue; // right
        if (dy >= 0.35 * h && dx < -0.2 * w)
            continue; // return
        if (dy >= 0.35 * h && std::abs(dx) <= 0.2 * w)
            cost[size_t(i)] = 0.5; // down
        else if (!(dx > 0 && dy > 0))
            cost[size_t(i)] = 1.0;
    }
    return cost;
}

/// The steps a reader cannot follow, as a share of the steps (stepCosts summed).
double misreadSteps(const QVector<model::Seed> &seeds, const QVector<QPainterPath> &shapes,
                    const stages::TextLayout &text)
{
    const std::vector<double> cost = stepCosts(seeds, shapes, text);
    return cost.empty() ? 0.0 : std::accumulate(cost.begin(), cost.end(), 0.0) / double(cost.size());
}

/// The seeds moved to their clusters' centroids (a letter with an empty cluster stays): where
/// the glyphs will stand, to judge a growth's reading order by.
QVector<model::Seed> clusterCentres(const cv::Mat1w &labels, const QVector<model::Seed> &seeds)
{
    const int n = int(seeds.size());
    std::vector<double> sx(size_t(n) + 1, 0.0), sy(size_t(n) + 1, 0.0);
    std::vector<long long> count(size_t(n) + 1, 0);
    for (int y = 0; y < labels.rows; ++y) {
        const ushort *row = labels.ptr<ushort>(y);
        for (int x = 0; x < labels.cols; ++x)
            if (row[x] > 0 && row[x] <= n) {
                sx[row[x]] += x + 0.5;
                sy[row[x]] += y + 0.5;
                ++count[row[x]];
            }
    }
    QVector<model::Seed> centres = seeds;
    for (int i = 0; i < n; ++i)
        if (count[size_t(i) + 1] > 0)
            centres[i].position = QPointF(sx[size_t(i) + 1] / count[size_t(i) + 1], sy[size_t(i) + 1] / count[size_t(i) + 1]);
    return centres;
}

/// Issue 15, item 4: relaxation may move the seeds a designer placed, not reorder them. Returns
/// the relaxed seeds with each letter's move (position, scale, angle) from `before` damped —
/// halved, then halved again, at last undone — wherever a step to or from it would read worse
/// than it does at `before` (stepCosts()). Step by step the text never reads worse than the
/// seeds it started from, and a run of k steps is still k runs of one.
QVector<model::Seed> keepReadingOrder(const QVector<model::Seed> &before, const QVector<model::Seed> &relaxed,
                                      const QVector<QPainterPath> &shapes, const stages::TextLayout &text)
{
    const int n = int(before.size());
    const std::vector<double> startCost = stepCosts(before, shapes, text);
    std::vector<double> share(size_t(n), 1.0);
    auto blend = [&] {
        QVector<model::Seed> s = relaxed;
        for (int i = 0; i < n; ++i) {
            const double t = share[size_t(i)];
            if (t >= 1.0)
                continue;
            s[i].position = before[i].position + t * (relaxed[i].position - before[i].position);
            s[i].scale = before[i].scale + t * (relaxed[i].scale - before[i].scale);
            s[i].angle = before[i].angle + t * (relaxed[i].angle - before[i].angle);
        }
        return s;
    };
    // Each round halves the moves of the letters at a worsened step's ends (a share under 1/8
    // becomes 0), so at most 4 rounds a letter reach `before`.
    for (int round = 0; round <= 4 * n; ++round) {
        const QVector<model::Seed> s = blend();
        const std::vector<double> cost = stepCosts(s, shapes, text);
        bool worse = false;
        for (size_t i = 0; i < cost.size(); ++i) {
            if (cost[i] <= startCost[i] + 1e-9)
                continue;
            worse = true;
            for (size_t k : {i, i + 1})
                share[k] = share[k] > 0.2 ? 0.5 * share[k] : 0.0;
        }
        if (!worse)
            return s;
    }
    return before;
}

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
constexpr double kLevelLine = 0.3; // seeds set in lines lie within this × letter height of their line's middle

/// The lines the seeds are set in, and the band of image rows each line grows in.
struct LineZones {
    std::vector<int> letterLine; // per letter; empty when the seeds are not set in lines
    std::vector<int> rowZone;    // per image row
};

/// Reads the seeds as lines of text (issue 14): a new line begins where a letter steps down by
/// a third of a letter height or more and back against the reading direction. With two lines
/// or more, running top to bottom, each line's zone reaches halfway to its neighbours' middle
/// rows; otherwise (one line, or seeds not set in lines) there are no zones.
LineZones lineZones(const QVector<model::Seed> &seeds, const QVector<QPainterPath> &shapes,
                    const stages::TextLayout &text, int height)
{
    const int n = int(seeds.size());
    LineZones z;
    if (n < 2)
        return z;
    auto letterHeight = [&](int k) { return letterBox(shapes, seeds, k).height(); };
    std::vector<int> line(size_t(n), 0);
    std::vector<double> sumY(1, seeds[0].position.y());
    std::vector<int> count(1, 1);
    double meanHeight = letterHeight(0);
    for (int i = 1; i < n; ++i) {
        meanHeight += letterHeight(i);
        const double h = 0.5 * (letterHeight(i) + letterHeight(i - 1));
        double dx = seeds[i].position.x() - seeds[i - 1].position.x();
        const double dy = seeds[i].position.y() - seeds[i - 1].position.y();
        if (text.rightToLeft)
            dx = -dx;
        const bool newLine = dy >= 0.35 * h && dx < 0;
        line[size_t(i)] = line[size_t(i - 1)] + (newLine ? 1 : 0);
        if (newLine) {
            sumY.push_back(0.0);
            count.push_back(0);
        }
        sumY.back() += seeds[i].position.y();
        ++count.back();
    }
    meanHeight /= n;
    const size_t lines = sumY.size();
    if (lines < 2 || n < 1.5 * lines)
        return z; // one line, or a column of single letters: no lines to keep level
    std::vector<double> middle(lines);
    for (size_t k = 0; k < lines; ++k)
        middle[k] = sumY[k] / count[k];
    for (size_t k = 1; k < lines; ++k)
        if (middle[k] < middle[k - 1] + 0.3 * meanHeight)
            return z; // not lines from the top down: the designer placed the letters otherwise
    for (int i = 0; i < n; ++i)
        if (std::abs(seeds[i].position.y() - middle[size_t(line[size_t(i)])]) > kLevelLine * meanHeight)
            return z; // lines that are not level: letters spread over the shape, not set in lines
    z.letterLine = line;
    z.rowZone.assign(size_t(height), 0);
    size_t k = 0;
    for (int y = 0; y < height; ++y) {
        while (k + 1 < lines && y + 0.5 > 0.5 * (middle[k] + middle[k + 1]))
            ++k;
        z.rowZone[size_t(y)] = int(k);
    }
    return z;
}

/// The zones of fixed lines (letterLine from lineZones() of the run's first seeds) around the
/// current seeds' line middles; none when the lines no longer run from the top down.
std::vector<int> zonesAround(const QVector<model::Seed> &seeds, const std::vector<int> &letterLine, int height)
{
    const int lines = letterLine.empty() ? 0 : letterLine.back() + 1;
    std::vector<double> sum(static_cast<size_t>(lines), 0.0);
    std::vector<int> count(static_cast<size_t>(lines), 0);
    for (int i = 0; i < seeds.size(); ++i) {
        sum[size_t(letterLine[size_t(i)])] += seeds[i].position.y();
        ++count[size_t(letterLine[size_t(i)])];
    }
    std::vector<double> middle(static_cast<size_t>(lines));
    for (int k = 0; k < lines; ++k) {
        middle[size_t(k)] = sum[size_t(k)] / std::max(1, count[size_t(k)]);
        if (k > 0 && middle[size_t(k)] <= middle[size_t(k - 1)])
            return {};
    }
    std::vector<int> zone(static_cast<size_t>(height), 0);
    int k = 0;
    for (int y = 0; y < height; ++y) {
        while (k + 1 < lines && y + 0.5 > 0.5 * (middle[size_t(k)] + middle[size_t(k + 1)]))
            ++k;
        zone[size_t(y)] = k;
    }
    return zone;
}

/// The height over which two words' clusters touch counts this much towards the letter height a
/// word gap is measured in: the seeds' letters are often far smaller than the glyphs fitted to
/// the clusters later, and a gap sized by them vanished ("like a bird" in Heart-1 read "likea":
/// 11 px between glyphs 106 px tall). docs/placement.md, § Texts, has the measurements.
constexpr double kGapContactShare = 1.0;
/// … and takes at most this share of either cluster (0.1 left the heart's gap at 0.19 letter
/// heights; 0.25 let the guitar's "a" be pushed up its neck).
constexpr double kMostGapShare = 0.15;

/// Opens the space between words (issue 14): where the last letter of a word and the first of
/// the next on the same line have touching clusters, the pixels of each within half the gap of
/// the other leave both, so the warped glyphs keep a visible space between them. The gap is
/// `wordGap` × the two letters' mean height (see kGapContactShare). Returns the pairs opened.
int openWordGaps(cv::Mat1w &labels, const QVector<model::Seed> &seeds, const QVector<QPainterPath> &shapes,
                 const stages::TextLayout &text, double wordGap)
{
    int opened = 0;
    const int n = int(seeds.size());
    if (wordGap <= 0 || n < 2)
        return 0;
    // Each cluster's bounding box, in one pass over the labels.
    std::vector<cv::Rect> boxes(size_t(n) + 1);
    for (int y = 0; y < labels.rows; ++y) {
        const ushort *row = labels.ptr<ushort>(y);
        for (int x = 0; x < labels.cols; ++x)
            if (row[x] > 0 && row[x] <= n) {
                cv::Rect &b = boxes[row[x]];
                b = b.empty() ? cv::Rect(x, y, 1, 1) : (b | cv::Rect(x, y, 1, 1));
            }
    }
    for (int i = 0; i + 1 < n; ++i) {
        if (text.word(i) == text.word(i + 1) || text.line(i) != text.line(i + 1))
            continue;
        const ushort a = ushort(i + 1), b = ushort(i + 2);
        if (boxes[a].empty() || boxes[b].empty())
            continue;
        const cv::Rect box = boxes[a] | boxes[b];
        const cv::Mat1w sub = labels(box);
        cv::Mat1b notA(sub.size(), uchar(255)), notB(sub.size(), uchar(255));
        notA.setTo(0, sub == a);
        notB.setTo(0, sub == b);
        cv::Mat1f toA, toB;
        cv::distanceTransform(notA, toA, cv::DIST_L2, cv::DIST_MASK_5);
        cv::distanceTransform(notB, toB, cv::DIST_L2, cv::DIST_MASK_5);
        // The rows over which the two clusters touch (about the height of the line there), and
        // the clusters' areas.
        int contactTop = sub.rows, contactBottom = -1, areaA = 0, areaB = 0;
        for (int y = 0; y < sub.rows; ++y)
            for (int x = 0; x < sub.cols; ++x) {
                areaA += sub(y, x) == a;
                areaB += sub(y, x) == b;
                if (sub(y, x) == a && toB(y, x) <= 1.5f) {
                    contactTop = std::min(contactTop, y);
                    contactBottom = std::max(contactBottom, y);
                }
            }
        const double contact = contactBottom >= contactTop ? double(contactBottom - contactTop + 1) : 0.0;
        // The glyphs drawn later fill their clusters, so the gap is measured against the larger
        // of the seeds' letters and kGapContactShare of the contact's height — but it does not
        // reach into either seed's letter (a cluster that runs far along the other, as a plane's
        // wings along its fuselage, would lose the part its letter stands in).
        auto seedHeight = [&](int k) { return letterBox(shapes, seeds, k).height(); };
        const double least = 0.25 * wordGap * (seedHeight(i) + seedHeight(i + 1));
        double half = 0.25 * wordGap * (std::max(seedHeight(i), kGapContactShare * contact)
                                         + std::max(seedHeight(i + 1), kGapContactShare * contact));
        auto clearance = [&](int k, ushort self, const cv::Mat1f &toOther) {
            const QSizeF size = letterBox(shapes, seeds, k);
            const QPointF centre = seeds[k].position - QPointF(box.x, box.y);
            const QRectF letter(centre - QPointF(0.5 * size.width(), 0.5 * size.height()), size);
            float d = std::numeric_limits<float>::infinity();
            const int y0 = std::max(0, int(std::floor(letter.top()))), y1 = std::min(sub.rows, int(std::ceil(letter.bottom())));
            const int x0 = std::max(0, int(std::floor(letter.left()))), x1 = std::min(sub.cols, int(std::ceil(letter.right())));
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x)
                    if (sub(y, x) == self)
                        d = std::min(d, toOther(y, x));
            return double(d);
        };
        half = std::max(least, std::min({half, clearance(i, a, toB), clearance(i + 1, b, toA)}));
        // Nor does it take more than kMostGapShare of either cluster, so neither glyph is pushed
        // into a far part of its cluster (the guitar's neck).
        auto takesTooMuch = [&](double h) {
            int fromA = 0, fromB = 0;
            for (int y = 0; y < sub.rows; ++y)
                for (int x = 0; x < sub.cols; ++x) {
                    fromA += sub(y, x) == a && toB(y, x) <= h;
                    fromB += sub(y, x) == b && toA(y, x) <= h;
                }
            return fromA > kMostGapShare * areaA || fromB > kMostGapShare * areaB;
        };
        if (half > least && takesTooMuch(half)) {
            double lo = least, hi = half;
            for (int step = 0; step < 6; ++step) {
                const double mid = 0.5 * (lo + hi);
                (takesTooMuch(mid) ? hi : lo) = mid;
            }
            half = lo;
        }
        if (half < 0.5)
            continue;
        bool touched = false;
        cv::Mat1w target = labels(box);
        for (int y = 0; y < sub.rows; ++y)
            for (int x = 0; x < sub.cols; ++x) {
                const ushort v = target(y, x);
                if ((v == a && toB(y, x) <= half) || (v == b && toA(y, x) <= half)) {
                    touched = touched || (v == a ? toB(y, x) <= 1.5f : toA(y, x) <= 1.5f);
                    target(y, x) = 0;
                }
            }
        opened += touched ? 1 : 0;
    }
    return opened;
}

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
    const cv::Mat1b inside = insideMask(input.container);
    const ConstraintMasks masks = constraintMasks(input.constraints, inside.size());
    cv::Mat1b usable = inside.clone();
    usable.setTo(0, masks.excluded);
    const int usableCount = countSet(usable);
    if (countSet(inside) == 0)
        throw stages::StageError(tr("The container is empty."));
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
        labels = upsampleLabels(grown.labels, grid, usable, band, pixelArea, letterArea, masks.forced);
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
    result.labels = labelImage(labels);
    result.seeds = seeds;
    progress.report(1.0, tr("Subdivided"));
    return result;
}

} // namespace callipack::subdivide
