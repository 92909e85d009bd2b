// SPDX-License-Identifier: GPL-3.0-or-later
#include "text_order.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace callipack::subdivide {

namespace {

constexpr double kLevelLine = 0.3; // seeds set in lines lie within this × letter height of their line's middle

/// The height over which two words' clusters touch counts this much towards the letter height a
/// word gap is measured in: the seeds' letters are often far smaller than the glyphs fitted to
/// the clusters later, and a gap sized by them vanished ("like a bird" in Heart-1 read "likea":
/// 11 px between glyphs 106 px tall). docs/placement.md, § Texts, has the measurements.
constexpr double kGapContactShare = 1.0;
/// … and takes at most this share of either cluster (0.1 left the heart's gap at 0.19 letter
/// heights; 0.25 let the guitar's "a" be pushed up its neck).
constexpr double kMostGapShare = 0.15;

} // namespace

QSizeF letterBox(const QVector<QPainterPath> &shapes, const QVector<model::Seed> &seeds, int k)
{
    const QRectF em = shapes[k].isEmpty() ? QRectF(0, 0, 0.5, 0.7) : shapes[k].boundingRect();
    return QSizeF(em.width(), em.height()) * (seeds[k].scale * 100.0);
}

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
        if (text.leftward(i))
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

double misreadSteps(const QVector<model::Seed> &seeds, const QVector<QPainterPath> &shapes,
                    const stages::TextLayout &text)
{
    const std::vector<double> cost = stepCosts(seeds, shapes, text);
    return cost.empty() ? 0.0 : std::accumulate(cost.begin(), cost.end(), 0.0) / double(cost.size());
}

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
        if (text.leftward(i - 1))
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

int openWordGaps(cv::Mat1w &labels, const QVector<model::Seed> &seeds, const QVector<QPainterPath> &shapes,
                 const stages::TextLayout &text, double wordGap)
{
    int opened = 0;
    const int n = int(seeds.size());
    if (wordGap <= 0 || n < 2)
        return 0;
    // Only two words side by side on a line have a gap to open: a single word (or one word a
    // line) skips the pass over the labels (85 ms of a 24-megapixel container's subdivision).
    bool anyPair = false;
    for (int i = 0; i + 1 < n && !anyPair; ++i)
        anyPair = text.word(i) != text.word(i + 1) && text.line(i) == text.line(i + 1);
    if (!anyPair)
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

} // namespace callipack::subdivide
