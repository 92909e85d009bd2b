// SPDX-License-Identifier: GPL-3.0-or-later
// Zhang–Suen thinning is written here: OpenCV has it only in the contrib module ximgproc, which
// Debian packages apart (libopencv-contrib-dev, with many more dependencies) — docs/warping-and-
// matching.md § The spine warp.
#include "skeleton.h"

#include <QPainter>
#include <QPainterPath>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace callipack::spine {

namespace {

constexpr int kMargin = 3;

// The 8 neighbours in Zhang & Suen's order P2 … P9 (N, NE, E, SE, S, SW, W, NW).
constexpr int kDx[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr int kDy[8] = {-1, -1, 0, 1, 1, 1, 0, -1};

/// The crossing number: how many separate runs of set pixels surround (x, y) — 1 at a stroke's
/// end, 2 along it (a staircase pixel included), 3 or more at a junction.
int crossings(const cv::Mat1b &m, int x, int y)
{
    int runs = 0, set = 0;
    for (int k = 0; k < 8; ++k) {
        const bool here = m(y + kDy[k], x + kDx[k]) != 0;
        const bool next = m(y + kDy[(k + 1) % 8], x + kDx[(k + 1) % 8]) != 0;
        runs += !here && next;
        set += here;
    }
    return set == 8 ? 0 : (set > 0 && runs == 0 ? 1 : runs);
}

} // namespace

void thin(cv::Mat1b &image)
{
    // Zhang, T. Y. & Suen, C. Y. (1984), "A fast parallel algorithm for thinning digital
    // patterns", CACM 27(3): two sub-iterations, each removing the boundary pixels that have
    // 2…6 set neighbours, exactly one 0 → 1 transition around them, and (first) P2·P4·P6 = 0,
    // P4·P6·P8 = 0 or (second) P2·P4·P8 = 0, P2·P6·P8 = 0.
    std::vector<cv::Point> remove;
    bool changed = true;
    while (changed) {
        changed = false;
        for (int pass = 0; pass < 2; ++pass) {
            remove.clear();
            for (int y = 1; y + 1 < image.rows; ++y) {
                for (int x = 1; x + 1 < image.cols; ++x) {
                    if (!image(y, x))
                        continue;
                    int p[8];
                    for (int k = 0; k < 8; ++k)
                        p[k] = image(y + kDy[k], x + kDx[k]) != 0;
                    const int b = p[0] + p[1] + p[2] + p[3] + p[4] + p[5] + p[6] + p[7];
                    if (b < 2 || b > 6)
                        continue;
                    int a = 0;
                    for (int k = 0; k < 8; ++k)
                        a += !p[k] && p[(k + 1) % 8];
                    if (a != 1)
                        continue;
                    // P2 = p[0], P4 = p[2], P6 = p[4], P8 = p[6]
                    if (pass == 0 ? (p[0] * p[2] * p[4] == 0 && p[2] * p[4] * p[6] == 0)
                                  : (p[0] * p[2] * p[6] == 0 && p[0] * p[4] * p[6] == 0))
                        remove.emplace_back(x, y);
                }
            }
            for (const cv::Point &q : remove)
                image(q) = 0;
            changed = changed || !remove.empty();
        }
    }
}

namespace {

bool isEnd(const cv::Mat1b &m, int x, int y)
{
    return m(y, x) && crossings(m, x, y) == 1;
}

/// Removes the branches shorter than `length` pixels from a one-pixel-wide skeleton (see its
/// caller).
void prune(cv::Mat1b &skeleton, int length)
{
    if (length <= 0)
        return;
    const cv::Mat1b original = skeleton.clone();
    cv::Mat1b eaten = skeleton.clone();
    std::vector<cv::Point> ends;
    for (int round = 0; round < length; ++round) {
        ends.clear();
        for (int y = 1; y + 1 < eaten.rows; ++y)
            for (int x = 1; x + 1 < eaten.cols; ++x)
                if (isEnd(eaten, x, y))
                    ends.emplace_back(x, y);
        if (ends.empty())
            break;
        for (const cv::Point &p : ends)
            eaten(p) = 0;
    }
    // The surviving ends grow back along the original skeleton.
    cv::Mat1b grown = cv::Mat1b::zeros(skeleton.size());
    for (int y = 1; y + 1 < eaten.rows; ++y)
        for (int x = 1; x + 1 < eaten.cols; ++x)
            if (isEnd(eaten, x, y))
                grown(y, x) = 255;
    for (int round = 0; round < length; ++round) {
        cv::Mat1b wider;
        cv::dilate(grown, wider, cv::Mat());
        wider &= original;
        wider &= ~eaten;
        grown |= wider;
    }
    skeleton = eaten | grown;
    // A piece of the skeleton eaten whole stays as it was.
    cv::Mat1i labels;
    const int count = cv::connectedComponents(original, labels, 8, CV_32S);
    std::vector<char> survived(size_t(count), 0);
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x)
            if (skeleton(y, x))
                survived[size_t(labels(y, x))] = 1;
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x)
            if (labels(y, x) > 0 && !survived[size_t(labels(y, x))])
                skeleton(y, x) = 255;
}

/// Zhang–Suen erases a 2 × 2 block whole (all four pixels pass in one sub-iteration): a piece
/// of the glyph that thins to nothing — a small dot, a short hairline — gets its deepest pixel
/// back, so that no piece of the letter is lost.
void keepEveryPiece(const cv::Mat1b &ink, const cv::Mat1f &depth, cv::Mat1b &skeleton)
{
    cv::Mat1i labels;
    const int count = cv::connectedComponents(ink, labels, 8, CV_32S);
    std::vector<char> kept(size_t(count), 0);
    std::vector<cv::Point> deepest(size_t(count), cv::Point(-1, -1));
    for (int y = 0; y < ink.rows; ++y) {
        for (int x = 0; x < ink.cols; ++x) {
            const int l = labels(y, x);
            if (l <= 0)
                continue;
            kept[size_t(l)] = kept[size_t(l)] || skeleton(y, x) != 0;
            cv::Point &d = deepest[size_t(l)];
            if (d.x < 0 || depth(y, x) > depth(d))
                d = cv::Point(x, y);
        }
    }
    for (int l = 1; l < count; ++l)
        if (!kept[size_t(l)] && deepest[size_t(l)].x >= 0)
            skeleton(deepest[size_t(l)]) = 255;
}

} // namespace

Skeleton skeletonOf(const QVector<QPolygonF> &contours, int resolution, double spur)
{
    Skeleton out;
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    for (const QPolygonF &c : contours) {
        if (c.size() >= 3) {
            path.addPolygon(c);
            path.closeSubpath();
        }
    }
    const QRectF box = path.boundingRect();
    if (path.isEmpty() || !(box.width() > 0) || !(box.height() > 0))
        return out;
    const double scale = resolution / std::max(box.width(), box.height());
    const int w = int(std::ceil(box.width() * scale)) + 2 * kMargin;
    const int h = int(std::ceil(box.height() * scale)) + 2 * kMargin;
    QImage image(w, h, QImage::Format_Alpha8);
    image.fill(0);
    {
        QPainter p(&image);
        p.setRenderHint(QPainter::Antialiasing, true);
        p.translate(kMargin, kMargin);
        p.scale(scale, scale);
        p.translate(-box.topLeft());
        p.fillPath(path, Qt::black);
    }
    cv::Mat1b ink(h, w);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            ink(y, x) = image.constScanLine(y)[x] > 127 ? 255 : 0;
    if (cv::countNonZero(ink) == 0)
        return out;
    cv::Mat1f depth;
    cv::distanceTransform(ink, depth, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    cv::Mat1b skeleton = ink.clone();
    thin(skeleton);
    keepEveryPiece(ink, depth, skeleton);

    // Prune spurs (serifs, terminals, the little branches thinning leaves at corners): every
    // branch end is eaten back `length` pixels, then the ends that survive grow back along the
    // skeleton as far — a branch shorter than that is gone, every longer stroke keeps its length
    // (the classic pruning of Gonzalez & Woods, §9.5.8). `length` is `spur` half-widths of the
    // glyph's typical stroke. A piece of the skeleton shorter than that is kept whole (a hyphen,
    // the dot of an "i").
    if (spur > 0.0) {
        std::vector<double> radii;
        for (int y = 0; y < skeleton.rows; ++y)
            for (int x = 0; x < skeleton.cols; ++x)
                if (skeleton(y, x))
                    radii.push_back(depth(y, x));
        if (!radii.empty()) {
            std::nth_element(radii.begin(), radii.begin() + long(radii.size() / 2), radii.end());
            prune(skeleton, int(std::lround(spur * radii[radii.size() / 2])));
        }
    }

    // The graph, in glyph units: one point per skeleton pixel.
    cv::Mat1i index(skeleton.size(), -1);
    for (int y = 1; y + 1 < skeleton.rows; ++y) {
        for (int x = 1; x + 1 < skeleton.cols; ++x) {
            if (!skeleton(y, x))
                continue;
            index(y, x) = int(out.points.size());
            out.points.append(QPointF((x - kMargin + 0.5) / scale + box.left(), (y - kMargin + 0.5) / scale + box.top()));
            out.radii.append(std::max(0.5, double(depth(y, x))) / scale);
        }
    }
    for (int y = 1; y + 1 < skeleton.rows; ++y) {
        for (int x = 1; x + 1 < skeleton.cols; ++x) {
            const int a = index(y, x);
            if (a < 0)
                continue;
            if (index(y, x + 1) >= 0) // east
                out.links.append({a, index(y, x + 1)});
            if (index(y + 1, x) >= 0) // south
                out.links.append({a, index(y + 1, x)});
            if (index(y + 1, x + 1) >= 0 && index(y, x + 1) < 0 && index(y + 1, x) < 0) // south-east
                out.links.append({a, index(y + 1, x + 1)});
            if (index(y + 1, x - 1) >= 0 && index(y, x - 1) < 0 && index(y + 1, x) < 0) // south-west
                out.links.append({a, index(y + 1, x - 1)});
        }
    }
    // The stroke's half-width, evened out: the distance map peaks where strokes meet or bend
    // (a junction's disc is wider than either stroke), which would draw knots there. Each radius
    // is at most 1.15 × the median radius, and at least 0.5 × it.
    std::vector<double> all(out.radii.cbegin(), out.radii.cend());
    if (!all.empty()) {
        std::nth_element(all.begin(), all.begin() + long(all.size() / 2), all.end());
        const double median = all[all.size() / 2];
        for (double &r : out.radii)
            r = std::clamp(r, 0.5 * median, 1.15 * median);
    }
    out.scale = scale;
    return out;
}

int Skeleton::pieces() const
{
    std::vector<int> parent(size_t(points.size()));
    for (size_t i = 0; i < parent.size(); ++i)
        parent[i] = int(i);
    auto find = [&](int i) {
        while (parent[size_t(i)] != i)
            i = parent[size_t(i)] = parent[size_t(parent[size_t(i)])];
        return i;
    };
    int count = int(points.size());
    for (const auto &[a, b] : links) {
        const int ra = find(a), rb = find(b);
        if (ra != rb) {
            parent[size_t(ra)] = rb;
            --count;
        }
    }
    return count;
}

} // namespace callipack::spine
