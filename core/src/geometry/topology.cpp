// SPDX-License-Identifier: GPL-3.0-or-later
// A flood fill over a small raster, written here rather than taken from OpenCV, which the core
// library does not link (its SDK users get Qt, FreeType and fontconfig only); OpenCV's
// connectedComponentsWithStats gives the same counts (tst_topology checks them against the
// definitions on known letters).
#include <callipack/geometry/topology.h>


#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <iterator>
#include <list>
#include <mutex>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace callipack::geometry {

namespace {

/// Sizes of the connected components of the cells where `member` is 1 (8- or 4-connected). The
/// grid's outermost ring must not be members, so that neighbours need no bounds checks.
std::vector<int> componentSizes(std::vector<unsigned char> &member, int width, bool eight)
{
    const int w = width;
    const int four[4] = {-1, 1, -w, w};
    const int all[8] = {-1, 1, -w, w, -w - 1, -w + 1, w - 1, w + 1};
    const int *steps = eight ? all : four;
    const int stepCount = eight ? 8 : 4;
    std::vector<int> sizes;
    std::vector<int> stack;
    for (size_t start = 0; start < member.size(); ++start) {
        if (member[start] != 1)
            continue;
        int count = 0;
        member[start] = 2; // seen
        stack.push_back(int(start));
        while (!stack.empty()) {
            const int p = stack.back();
            stack.pop_back();
            ++count;
            for (int k = 0; k < stepCount; ++k) {
                const int q = p + steps[k];
                if (member[size_t(q)] == 1) {
                    member[size_t(q)] = 2;
                    stack.push_back(q);
                }
            }
        }
        sizes.push_back(count);
    }
    return sizes;
}

} // namespace

Topology rasterTopology(const uchar *bits, int width, int height, qsizetype bytesPerLine, double speck)
{
    Topology t;
    if (!bits || width <= 0 || height <= 0)
        return t;
    // Padded by two cells: the outer ring belongs to neither pass (no bounds checks), the inner
    // one is background, so the background around the shape is one component.
    const int w = width + 4, h = height + 4;
    std::vector<unsigned char> ink(size_t(w) * size_t(h), 0), background(size_t(w) * size_t(h), 0);
    for (int y = 1; y < h - 1; ++y)
        std::fill(background.begin() + qsizetype(y) * w + 1, background.begin() + qsizetype(y) * w + w - 1, 1);
    long long inkCount = 0;
    for (int y = 0; y < height; ++y) {
        const uchar *row = bits + y * bytesPerLine;
        for (int x = 0; x < width; ++x) {
            if (row[x]) {
                const size_t i = size_t(y + 2) * size_t(w) + size_t(x + 2);
                ink[i] = 1;
                background[i] = 0;
                ++inkCount;
            }
        }
    }
    if (inkCount == 0)
        return t;
    const double least = speck * double(inkCount);
    for (const int s : componentSizes(ink, w, true))
        t.pieces += s >= least;
    // The first background component found starts in the inner padding ring: the outside, not
    // a hole.
    const std::vector<int> gaps = componentSizes(background, w, false);
    for (size_t i = 1; i < gaps.size(); ++i)
        t.holes += gaps[i] >= least;
    return t;
}

namespace {

/// Adds the signed area a line segment (in raster coordinates) sweeps to the left of it, cell by
/// cell, to `acc` (rows of width + 2 cells): the exact-area accumulation of font-rs and
/// stb_truetype's second rasterizer. A row's running sum is then the winding number integrated
/// over each pixel: its coverage.
void accumulateLine(std::vector<float> &acc, int width, int height, QPointF p0, QPointF p1)
{
    if (!(p0.y() != p1.y()) || !std::isfinite(p0.x()) || !std::isfinite(p1.x()))
        return;
    double direction = 1.0;
    if (p0.y() > p1.y()) {
        std::swap(p0, p1);
        direction = -1.0;
    }
    const int stride = width + 2;
    const double dxdy = (p1.x() - p0.x()) / (p1.y() - p0.y());
    double x = p0.x();
    int first = int(std::floor(p0.y()));
    if (first < 0) {
        x -= p0.y() * dxdy;
        first = 0;
    }
    const int last = std::min(height, int(std::ceil(p1.y())));
    for (int y = first; y < last; ++y) {
        float *row = acc.data() + size_t(y) * size_t(stride);
        const double dy = std::min(double(y + 1), p1.y()) - std::max(double(y), p0.y());
        const double next = x + dxdy * dy;
        const double d = dy * direction;
        const double x0 = std::clamp(std::min(x, next), 0.0, double(width));
        const double x1 = std::clamp(std::max(x, next), 0.0, double(width));
        const double x0floor = std::floor(x0);
        const int x0i = int(x0floor);
        const double x1ceil = std::ceil(x1);
        const int x1i = int(x1ceil);
        if (x1i <= x0i + 1) {
            const double middle = 0.5 * (x0 + x1) - x0floor;
            row[x0i] += float(d - d * middle);
            row[x0i + 1] += float(d * middle);
        } else {
            const double s = 1.0 / (x1 - x0);
            const double x0f = x0 - x0floor;
            const double a0 = 0.5 * s * (1.0 - x0f) * (1.0 - x0f);
            const double x1f = x1 - x1ceil + 1.0;
            const double am = 0.5 * s * x1f * x1f;
            row[x0i] += float(d * a0);
            if (x1i == x0i + 2) {
                row[x0i + 1] += float(d * (1.0 - a0 - am));
            } else {
                const double a1 = s * (1.5 - x0f);
                row[x0i + 1] += float(d * (a1 - a0));
                for (int xi = x0i + 2; xi < x1i - 1; ++xi)
                    row[xi] += float(d * s);
                const double a2 = a1 + double(x1i - x0i - 3) * s;
                row[x1i - 1] += float(d * (1.0 - a2 - am));
            }
            row[x1i] += float(d * am);
        }
        x = next;
    }
}

} // namespace

QImage rasterizeFilled(const QPainterPath &path, double pixelsPerUnit, int maxSide)
{
    const QRectF box = path.boundingRect();
    if (path.isEmpty() || !box.isValid() || !(pixelsPerUnit > 0.0) || !std::isfinite(pixelsPerUnit))
        return {};
    constexpr int kMargin = 2;
    double scale = pixelsPerUnit;
    const double side = std::max(box.width(), box.height()) * scale;
    if (!std::isfinite(side))
        return {};
    if (side > maxSide - 2 * kMargin - 1)
        scale *= (maxSide - 2 * kMargin - 1) / side; // one pixel spare for the rounding up
    const int w = std::max(1, int(std::ceil(box.width() * scale)) + 2 * kMargin);
    const int h = std::max(1, int(std::ceil(box.height() * scale)) + 2 * kMargin);
    // Not QPainter (issue 16): Qt 6.4's raster engine hands the spans of every fill of more
    // than a few rows to its global thread pool and waits, which made a 120-pixel glyph cost
    // 0.23 ms, mostly waking threads; this exact-area fill costs a tenth of it and agrees with
    // the antialiased one on all but pixels covered within a few percent of one half
    // (tst_topology::agreesWithAnAntialiasedFill).
    std::vector<float> acc(size_t(w + 2) * size_t(h), 0.0f);
    // Curves flattened four times finer than Qt's default, in raster pixels.
    constexpr double kFiner = 4.0;
    const QTransform toRaster = QTransform::fromTranslate(-box.left(), -box.top()) * QTransform::fromScale(scale, scale)
        * QTransform::fromTranslate(kMargin, kMargin) * QTransform::fromScale(kFiner, kFiner);
    for (const QPolygonF &polygon : path.toSubpathPolygons(toRaster)) {
        for (int i = 0; i + 1 < polygon.size(); ++i)
            accumulateLine(acc, w, h, polygon[i] / kFiner, polygon[i + 1] / kFiner);
        if (polygon.size() > 2 && polygon.first() != polygon.last()) // an open subpath closes
            accumulateLine(acc, w, h, polygon.last() / kFiner, polygon.first() / kFiner);
    }
    const bool oddEven = path.fillRule() == Qt::OddEvenFill;
    QImage image(w, h, QImage::Format_Alpha8);
    for (int y = 0; y < h; ++y) {
        const float *cells = acc.data() + size_t(y) * size_t(w + 2);
        uchar *row = image.scanLine(y);
        double winding = 0.0;
        for (int x = 0; x < w; ++x) {
            winding += cells[x];
            // Odd-even: the distance to the nearest even winding (a pixel half in winding 1,
            // half in 2 is half covered); non-zero: the winding's size, at most 1.
            const double coverage = oddEven ? std::abs(winding - 2.0 * std::round(0.5 * winding))
                                            : std::min(1.0, std::abs(winding));
            row[x] = coverage > 0.5 ? 255 : 0;
        }
    }
    return image;
}

Topology pathTopology(const QPainterPath &path, double pixelsPerUnit, double speck)
{
    // At most 512 pixels a side: a glyph of a 24-megapixel container is 2,000 px tall, and
    // pieces and holes under 1 % of the ink are ignored anyway (issue 16: matching checks up to
    // a dozen drawings a letter; the shared silhouettes' glyphs stay far below it).
    const QImage image = rasterizeFilled(path, pixelsPerUnit, 512);
    if (image.isNull())
        return {};
    return rasterTopology(image.constBits(), image.width(), image.height(), image.bytesPerLine(), speck);
}

Topology glyphTopology(const QPainterPath &emOutline, double speck)
{
    // Remembered for the last few outlines (issue 16: re-matching one letter asks it of the same
    // eight candidate glyphs on every mouse move, 0.3 ms each), found by a hash of the key (a
    // 200-letter text asks it 1,600 times: a scan of the list under the lock kept the second
    // thread waiting). The key is the outline's exact elements and fill rule: QPainterPath's ==
    // is fuzzy.
    struct Entry {
        std::vector<double> key;
        size_t hash = 0;
        Topology topology;
    };
    static std::mutex mutex;
    static std::list<Entry> recent;
    static std::unordered_multimap<size_t, std::list<Entry>::iterator> index;
    constexpr size_t kRemembered = 256;
    std::vector<double> key;
    key.reserve(size_t(emOutline.elementCount()) * 3 + 2);
    key.push_back(speck);
    key.push_back(double(emOutline.fillRule()));
    for (int i = 0; i < emOutline.elementCount(); ++i) {
        const QPainterPath::Element e = emOutline.elementAt(i);
        key.push_back(double(e.type));
        key.push_back(e.x);
        key.push_back(e.y);
    }
    const size_t hash = std::hash<std::string_view>()(
        std::string_view(reinterpret_cast<const char *>(key.data()), key.size() * sizeof(double)));
    auto same = [&](const Entry &entry) {
        return entry.hash == hash && entry.key.size() == key.size()
            && std::memcmp(entry.key.data(), key.data(), key.size() * sizeof(double)) == 0;
    };
    auto find = [&]() -> std::list<Entry>::iterator {
        const auto range = index.equal_range(hash);
        for (auto it = range.first; it != range.second; ++it)
            if (same(*it->second))
                return it->second;
        return recent.end();
    };
    {
        const std::lock_guard<std::mutex> lock(mutex);
        const auto found = find();
        if (found != recent.end()) {
            recent.splice(recent.begin(), recent, found); // iterators stay valid
            return found->topology;
        }
    }
    const Topology topology = pathTopology(emOutline, 150.0, speck);
    const std::lock_guard<std::mutex> lock(mutex);
    if (find() == recent.end()) {
        recent.push_front({std::move(key), hash, topology});
        index.emplace(hash, recent.begin());
        if (recent.size() > kRemembered) {
            const auto last = std::prev(recent.end());
            const auto range = index.equal_range(last->hash);
            for (auto it = range.first; it != range.second; ++it)
                if (it->second == last) {
                    index.erase(it);
                    break;
                }
            recent.pop_back();
        }
    }
    return topology;
}

namespace {

/// Buffers of rasterSpikeReach, kept by each thread (a drawing is checked per letter matched: a
/// fresh grid each time was faulted in and zeroed, most of the cost).
struct SpikeScratch {
    std::vector<char> ink, target;
    std::vector<int> depth, toCore, depths;
};

/// Chamfer steps (Borgefors' 3-4 mask: across, diagonally), three to a pixel.
constexpr int kAcross = 3, kDiagonal = 4;

/// Distance from every pixel to the nearest pixel where `target` is set, in thirds of a pixel
/// (within 8 % of the Euclidean), into `out`: two passes of the 3-4 chamfer mask over all but a
/// one-pixel frame (the frame keeps its start: a target pixel or far).
void distanceTo(const std::vector<char> &target, int w, int h, std::vector<int> &out)
{
    constexpr int far = 1 << 28;
    out.resize(target.size());
    for (size_t i = 0; i < target.size(); ++i)
        out[i] = target[i] ? 0 : far;
    const ptrdiff_t W = w;
    for (int y = 1; y < h - 1; ++y) {
        int *row = out.data() + y * W;
        const int *up = row - W;
        // The row above first (no dependency along the row: vectorised), then the left neighbour.
        for (int x = 1; x < w - 1; ++x)
            row[x] = std::min({row[x], up[x] + kAcross, up[x - 1] + kDiagonal, up[x + 1] + kDiagonal});
        for (int x = 1; x < w - 1; ++x)
            row[x] = std::min(row[x], row[x - 1] + kAcross);
    }
    for (int y = h - 2; y >= 1; --y) {
        int *row = out.data() + y * W;
        const int *down = row + W;
        for (int x = 1; x < w - 1; ++x)
            row[x] = std::min({row[x], down[x] + kAcross, down[x - 1] + kDiagonal, down[x + 1] + kDiagonal});
        for (int x = w - 2; x >= 1; --x)
            row[x] = std::min(row[x], row[x + 1] + kAcross);
    }
}

} // namespace

double rasterSpikeReach(const uchar *bits, int width, int height, qsizetype bytesPerLine)
{
    if (!bits || width <= 0 || height <= 0)
        return 0.0;
    thread_local SpikeScratch s;
    // A frame of background around the raster, for the chamfer mask's reach.
    const int w = width + 2, h = height + 2;
    const size_t n = size_t(w) * size_t(h);
    s.ink.assign(n, 0);
    int inked = 0;
    for (int y = 0; y < height; ++y) {
        const uchar *row = bits + y * bytesPerLine;
        char *out = s.ink.data() + size_t(y + 1) * size_t(w) + 1;
        for (int x = 0; x < width; ++x)
            if (row[x]) {
                out[x] = 1;
                ++inked;
            }
    }
    if (inked == 0)
        return 0.0;
    s.target.resize(n);
    for (size_t i = 0; i < n; ++i)
        s.target[i] = !s.ink[i]; // the background
    distanceTo(s.target, w, h, s.depth);
    s.depths.clear();
    for (size_t i = 0; i < n; ++i)
        if (s.ink[i])
            s.depths.push_back(s.depth[i]);
    const size_t at = std::min(s.depths.size() - 1, size_t(0.95 * double(s.depths.size())));
    std::nth_element(s.depths.begin(), s.depths.begin() + qsizetype(at), s.depths.end());
    const double radius = std::max(1.0, 0.25 * s.depths[at] / kAcross); // px
    const double steps = radius * kAcross;
    // Opening by the disc: the ink deeper than the radius (the core), grown back by it. The
    // distance from what the opening keeps is the distance from the core less the radius.
    for (size_t i = 0; i < n; ++i)
        s.target[i] = s.ink[i] && s.depth[i] > steps;
    distanceTo(s.target, w, h, s.toCore);
    int reach = 0;
    for (size_t i = 0; i < n; ++i)
        if (s.ink[i])
            reach = std::max(reach, s.toCore[i]);
    return std::max(0.0, reach - steps) / steps;
}

double pathSpikeReach(const QPainterPath &path)
{
    const QRectF box = path.boundingRect();
    const double side = std::max(box.width(), box.height());
    if (path.isEmpty() || !(side > 0.0) || !std::isfinite(side))
        return 0.0;
    const QImage image = rasterizeFilled(path, (kSpikeRasterSide - 5) / side, kSpikeRasterSide);
    if (image.isNull())
        return 0.0;
    return rasterSpikeReach(image.constBits(), image.width(), image.height(), image.bytesPerLine());
}

} // namespace callipack::geometry
