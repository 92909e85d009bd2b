// SPDX-License-Identifier: GPL-3.0-or-later
#include "segmentation_common.h"

#include <callipack/geometry/row_runs.h>

#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <new>

namespace callipack::segment {

namespace {

/// A stroke image as 0/255, any non-zero pixel marked: a view of the image's own bytes when it
/// is Grayscale8 holding only 0 and 255 already (what the command line and the editor pass:
/// no 24 MB copy of each stroke image of a 24-megapixel photo, issue 16), a converted copy
/// otherwise. `storage` keeps the viewed pixels alive.
cv::Mat strokeMat(const QImage &image, QImage &storage)
{
    if (image.format() == QImage::Format_Grayscale8) {
        bool binary = true;
        for (int y = 0; y < image.height() && binary; ++y) {
            const uchar *src = image.constScanLine(y);
            for (int x = 0; x < image.width(); ++x)
                binary = binary && (src[x] == 0 || src[x] == 255);
        }
        if (binary) {
            storage = image;
            return cv::Mat(storage.height(), storage.width(), CV_8UC1, const_cast<uchar *>(storage.constBits()),
                           size_t(storage.bytesPerLine()));
        }
    }
    const QImage grey = image.convertToFormat(QImage::Format_Grayscale8);
    cv::Mat out(grey.height(), grey.width(), CV_8UC1);
    for (int y = 0; y < grey.height(); ++y) {
        const uchar *src = grey.constScanLine(y);
        uchar *dst = out.ptr<uchar>(y);
        for (int x = 0; x < grey.width(); ++x)
            dst[x] = src[x] ? 255 : 0;
    }
    return out;
}

/// Whether some pixel is marked in both 0/255 masks of one size.
bool overlap(const cv::Mat &a, const cv::Mat &b)
{
    for (int y = 0; y < a.rows; ++y) {
        const uchar *p = a.ptr<uchar>(y), *q = b.ptr<uchar>(y);
        for (int x = 0; x < a.cols; ++x)
            if (p[x] & q[x])
                return true;
    }
    return false;
}

} // namespace

SegmentationImages checkedImages(const stages::SegmentationInput &input, const QString &plugin)
{
    auto error = [&](const QString &message) { return stages::StageError(plugin + QStringLiteral(": ") + message); };
    if (input.photo.isNull())
        throw error(QStringLiteral("no photo"));
    const QSize size = input.photo.size();
    auto checkSize = [&](const QImage &strokes, const char *what) {
        if (strokes.size() != size)
            throw error(QStringLiteral("the %1 strokes are %2×%3 but the photo is %4×%5")
                            .arg(QLatin1String(what)).arg(strokes.width()).arg(strokes.height())
                            .arg(size.width()).arg(size.height()));
    };
    checkSize(input.foreground, "foreground");
    checkSize(input.background, "background");

    SegmentationImages out;
    // The photo's own 32-bit pixels, B G R x in memory (QImage::Format_RGB32 on a little-endian
    // machine; converted when the photo is in another format), seen as a 4-channel Mat.
    static_assert(Q_BYTE_ORDER == Q_LITTLE_ENDIAN, "RGB32 is B G R x in memory only on little-endian machines");
    out.pixels = input.photo.convertToFormat(QImage::Format_RGB32);
    const QImage &rgb = out.pixels;
    out.photo = cv::Mat(rgb.height(), rgb.width(), CV_8UC4, const_cast<uchar *>(rgb.constBits()), size_t(rgb.bytesPerLine()));
    bool oneColour = true;
    const QRgb first = rgb.pixel(0, 0) & 0xffffff;
    for (int y = 0; y < rgb.height() && oneColour; ++y) {
        const QRgb *src = reinterpret_cast<const QRgb *>(rgb.constScanLine(y));
        for (int x = 0; x < rgb.width(); ++x)
            oneColour = oneColour && (src[x] & 0xffffff) == first;
    }
    if (oneColour)
        throw error(QStringLiteral("the photo is all one colour; there is nothing to tell the object from"));
    out.foreground = strokeMat(input.foreground, out.foregroundPixels);
    out.background = strokeMat(input.background, out.backgroundPixels);
    if (overlap(out.foreground, out.background)) { // unmark what both mark, on copies of our own
        const cv::Mat both = out.foreground & out.background;
        out.foreground = out.foreground.clone();
        out.background = out.background.clone();
        out.foreground.setTo(0, both);
        out.background.setTo(0, both);
        out.foregroundPixels = QImage();
        out.backgroundPixels = QImage();
    }
    if (cv::countNonZero(out.foreground) == 0)
        throw error(QStringLiteral("no foreground strokes: mark some of the object"));
    if (cv::countNonZero(out.background) == 0)
        throw error(QStringLiteral("no background strokes: mark some of the background"));
    return out;
}

double workingScale(const cv::Size &size, double maxPixels)
{
    const double pixels = double(size.width) * double(size.height);
    return pixels <= maxPixels ? 1.0 : std::sqrt(maxPixels / pixels);
}

SegmentationImages scaledImages(const SegmentationImages &images, double scale)
{
    // The working images are BGR (cv::grabCut takes three channels only).
    auto bgr = [](const cv::Mat &photo) {
        if (photo.channels() == 3)
            return photo;
        cv::Mat out;
        cv::cvtColor(photo, out, cv::COLOR_BGRA2BGR);
        return out;
    };
    if (scale >= 1.0) {
        SegmentationImages out = images;
        out.photo = bgr(images.photo);
        out.pixels = QImage();
        return out;
    }
    const cv::Size size(std::max(1, int(std::lround(images.photo.cols * scale))),
                        std::max(1, int(std::lround(images.photo.rows * scale))));
    SegmentationImages out;
    cv::Mat small;
    cv::resize(images.photo, small, size, 0, 0, cv::INTER_AREA);
    out.photo = bgr(small);
    cv::resize(images.foreground, out.foreground, size, 0, 0, cv::INTER_AREA);
    cv::resize(images.background, out.background, size, 0, 0, cv::INTER_AREA);
    // Marked wherever a stroke covers part of the working pixel, unless both do.
    cv::Mat fg = out.foreground > out.background;
    cv::Mat bg = out.background > out.foreground;
    out.foreground = fg;
    out.background = bg;
    return out;
}

WorkingImages workingImages(const stages::SegmentationInput &input, double workingPixels, const QString &plugin,
                            stages::Progress &progress)
{
    progress.report(0.0, QStringLiteral("Reading the strokes"));
    WorkingImages images;
    images.full = checkedImages(input, plugin);
    images.scale = workingScale(images.full.photo.size(), workingPixels);
    images.work = scaledImages(images.full, images.scale);
    if (cv::countNonZero(images.work.foreground) == 0 || cv::countNonZero(images.work.background) == 0)
        throw stages::StageError(plugin + QStringLiteral(": the strokes vanish at the working size; draw them wider"));
    return images;
}

cv::Mat upscaledMask(const cv::Mat &mask, const cv::Size &size, QImage &storage)
{
    storage = QImage(size.width, size.height, QImage::Format_Grayscale8);
    if (storage.isNull())
        throw std::bad_alloc();
    cv::Mat out(size, CV_8UC1, storage.bits(), size_t(storage.bytesPerLine()));
    cv::resize(mask, out, size, 0, 0, cv::INTER_LINEAR); // into storage's pixels: same size and type
    cv::threshold(out, out, 127, 255, cv::THRESH_BINARY); // ≥ 128 is object
    return out;
}

QImage toQImage(const cv::Mat &mask, const QImage &storage)
{
    if (!storage.isNull() && mask.data == storage.constBits() && mask.cols == storage.width() && mask.rows == storage.height())
        return storage; // already 0/255 in the image's own pixels
    QImage out(mask.cols, mask.rows, QImage::Format_Grayscale8);
    for (int y = 0; y < mask.rows; ++y) {
        const uchar *src = mask.ptr<uchar>(y);
        uchar *dst = out.scanLine(y);
        for (int x = 0; x < mask.cols; ++x)
            dst[x] = src[x] ? 255 : 0;
    }
    return out;
}

namespace {

using geometry::RowRunParts;

/// The parts of a 0/255 mask's pixels that are set (or not), on row runs.
RowRunParts partsOf(const cv::Mat &mask, bool set, RowRunParts::Connectivity connectivity)
{
    return RowRunParts(mask.empty() ? nullptr : mask.ptr<uchar>(0), mask.cols, mask.rows, qsizetype(mask.step[0]), set,
                       connectivity);
}

/// Whether a 0/255 mask marks any pixel of a run.
bool marks(const cv::Mat &strokes, const RowRunParts::Run &r)
{
    const uchar *s = strokes.ptr<uchar>(r.y);
    for (int x = r.x0; x < r.x1; ++x)
        if (s[x])
            return true;
    return false;
}

} // namespace

void keepStrokedComponents(cv::Mat &mask, const cv::Mat &foreground, const cv::Mat &background,
                           double maxHoleArea)
{
    {
        const RowRunParts object = partsOf(mask, true, RowRunParts::Connectivity::Eight);
        const std::vector<RowRunParts::Run> &runs = object.runs();
        std::vector<bool> keep(runs.size(), false);
        for (size_t i = 0; i < runs.size(); ++i)
            if (marks(foreground, runs[i]))
                keep[object.part(i)] = true;
        for (size_t i = 0; i < runs.size(); ++i) {
            uchar *m = mask.ptr<uchar>(runs[i].y);
            std::fill(m + runs[i].x0, m + runs[i].x1, keep[object.part(i)] ? 255 : 0);
        }
    }
    // Holes: background parts (4-connected) not touching the border, small and unmarked.
    const RowRunParts holes = partsOf(mask, false, RowRunParts::Connectivity::Four);
    const std::vector<RowRunParts::Run> &runs = holes.runs();
    std::vector<double> area(runs.size(), 0.0);
    std::vector<bool> keepOpen(runs.size(), false); // touches the border or holds a background stroke
    for (size_t i = 0; i < runs.size(); ++i) {
        const RowRunParts::Run &r = runs[i];
        const size_t p = holes.part(i);
        area[p] += double(r.x1 - r.x0);
        if (r.y == 0 || r.y == mask.rows - 1 || r.x0 == 0 || r.x1 == mask.cols || marks(background, r))
            keepOpen[p] = true;
    }
    for (size_t i = 0; i < runs.size(); ++i) {
        const size_t p = holes.part(i);
        if (!keepOpen[p] && area[p] <= maxHoleArea) {
            uchar *m = mask.ptr<uchar>(runs[i].y);
            std::fill(m + runs[i].x0, m + runs[i].x1, uchar(255));
        }
    }
}

cv::Mat strokeClusters(const cv::Mat &lab, const cv::Mat &strokes, int k, int maxSamples)
{
    std::vector<cv::Point> points;
    cv::findNonZero(strokes, points);
    const size_t stride = std::max<size_t>(1, points.size() / size_t(std::max(1, maxSamples)));
    cv::Mat samples;
    for (size_t i = 0; i < points.size(); i += stride) {
        const cv::Vec3b c = lab.at<cv::Vec3b>(points[i]);
        const float row[3] = {float(c[0]), float(c[1]), float(c[2])};
        samples.push_back(cv::Mat(1, 3, CV_32F, const_cast<float *>(row)).clone());
    }
    k = std::min(k, samples.rows);
    if (k <= 1 || samples.rows < 2) {
        cv::Mat mean;
        cv::reduce(samples, mean, 0, cv::REDUCE_AVG);
        return mean;
    }
    cv::theRNG().state = 0x5eed5eedULL; // deterministic clusters
    cv::Mat labels, centres;
    cv::kmeans(samples, k, labels, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 10, 0.5),
               1, cv::KMEANS_PP_CENTERS, centres);
    return centres;
}

float nearestDistance(const float *colour, const cv::Mat &centres)
{
    float best = std::numeric_limits<float>::max();
    for (int i = 0; i < centres.rows; ++i) {
        const float *c = centres.ptr<float>(i);
        const float d0 = colour[0] - c[0], d1 = colour[1] - c[1], d2 = colour[2] - c[2];
        best = std::min(best, d0 * d0 + d1 * d1 + d2 * d2);
    }
    return best;
}

MinCut::MinCut(int nodes) : m_nodes(nodes), m_source(size_t(nodes), 0.0), m_sink(size_t(nodes), 0.0) {}

void MinCut::addTerminal(int node, double toSource, double toSink)
{
    m_source[size_t(node)] += toSource;
    m_sink[size_t(node)] += toSink;
}

void MinCut::reserveEdges(size_t edges)
{
    m_edges.reserve(edges);
}

void MinCut::addEdge(int a, int b, double capacity)
{
    if (capacity > 0.0 && a != b)
        m_edges.push_back({a, b, capacity});
}

// Boost.Graph's edge iterators trip GCC's -Wmaybe-uninitialized in boykov_kolmogorov_max_flow.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
std::vector<bool> MinCut::solve()
{
    // A compressed sparse row graph: its edges' properties in one array, not one heap block per
    // edge as in an adjacency_list (70 MB → about a third of it for a 1024² tile of a
    // 24-megapixel photo's band, issue 16). The edges are laid out as an adjacency_list would
    // hold them — grouped by source, each source's in the order they are added (terminal links
    // first, then the neighbour pairs) — so the max-flow search visits them in the same order
    // and finds the same cut.
    using Vertex = std::uint32_t;
    using Graph0 = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, boost::no_property,
                                                      boost::no_property, Vertex, Vertex>;
    using EdgeDescriptor = boost::graph_traits<Graph0>::edge_descriptor;
    struct VertexData {
        boost::default_color_type color;
        long distance;
        EdgeDescriptor predecessor;
    };
    struct EdgeData {
        double capacity;
        double residual;
        EdgeDescriptor reverse;
    };
    using Graph = boost::compressed_sparse_row_graph<boost::directedS, VertexData, EdgeData, boost::no_property,
                                                     Vertex, Vertex>;
    const Vertex source = Vertex(m_nodes);
    const Vertex sink = Vertex(m_nodes + 1);
    const size_t vertices = size_t(m_nodes) + 2;

    // The links in the order they are added (each a directed edge and its reverse): terminal
    // links first — only the excess of one terminal weight over the other matters for the cut —
    // then the neighbour pairs.
    auto forEachLink = [&](const auto &link) {
        for (int i = 0; i < m_nodes; ++i) {
            const double common = std::min(m_source[size_t(i)], m_sink[size_t(i)]);
            const double s = m_source[size_t(i)] - common;
            const double t = m_sink[size_t(i)] - common;
            if (s > 0.0)
                link(source, Vertex(i), s, 0.0);
            if (t > 0.0)
                link(Vertex(i), sink, t, 0.0);
        }
        for (const Edge &e : m_edges)
            link(Vertex(e.a), Vertex(e.b), e.capacity, e.capacity);
    };
    // A stable counting sort of the directed edges by source, written straight into the arrays
    // the graph takes over (already sorted, its in-place sort moves nothing).
    std::vector<Vertex> next(vertices + 1, 0);
    forEachLink([&](Vertex a, Vertex b, double, double) {
        ++next[a + 1];
        ++next[b + 1];
    });
    for (size_t v = 0; v < vertices; ++v)
        next[v + 1] += next[v];
    const size_t directed = size_t(next[vertices]);
    std::vector<Vertex> sources(directed), targets(directed);
    std::vector<EdgeData> data(directed);
    forEachLink([&](Vertex a, Vertex b, double ab, double ba) {
        const Vertex e = next[a]++;
        const Vertex r = next[b]++;
        sources[e] = a;
        targets[e] = b;
        sources[r] = b;
        targets[r] = a;
        data[e] = {ab, 0.0, EdgeDescriptor(b, r)};
        data[r] = {ba, 0.0, EdgeDescriptor(a, e)};
    });
    std::vector<Vertex>().swap(next);
    std::vector<Edge>().swap(m_edges);
    Graph g(boost::construct_inplace_from_sources_and_targets, sources, targets, data, vertices);
    std::vector<Vertex>().swap(sources);

    boost::boykov_kolmogorov_max_flow(g, boost::get(&EdgeData::capacity, g), boost::get(&EdgeData::residual, g),
                                      boost::get(&EdgeData::reverse, g), boost::get(&VertexData::predecessor, g),
                                      boost::get(&VertexData::color, g), boost::get(&VertexData::distance, g),
                                      boost::get(boost::vertex_index, g), source, sink);
    std::vector<bool> out(static_cast<size_t>(m_nodes));
    for (int i = 0; i < m_nodes; ++i)
        out[size_t(i)] = g[Vertex(i)].color == boost::black_color; // the source tree
    return out;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace {

/// Refines the band pixels of one tile.
void refineTile(const cv::Mat &bgr, cv::Mat &mask, const cv::Mat &band, const cv::Mat &foreground,
                const cv::Mat &background, const cv::Mat &fgCentres, const cv::Mat &bgCentres,
                const BandRefinement &settings, const cv::Rect &tile)
{
    // The tile plus a one-pixel frame, so that every band pixel sees its neighbours.
    const cv::Rect frame = (tile + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect(0, 0, mask.cols, mask.rows);
    cv::Mat lab;
    if (bgr.channels() == 4) { // the full-size photo, B G R x (checkedImages)
        cv::Mat three;
        cv::cvtColor(bgr(frame), three, cv::COLOR_BGRA2BGR);
        cv::cvtColor(three, lab, cv::COLOR_BGR2Lab);
    } else {
        cv::cvtColor(bgr(frame), lab, cv::COLOR_BGR2Lab);
    }
    cv::Mat index(frame.size(), CV_32S, cv::Scalar(-1));
    int nodes = 0;
    for (int y = tile.y; y < tile.y + tile.height; ++y)
        for (int x = tile.x; x < tile.x + tile.width; ++x)
            if (band.at<uchar>(y, x))
                index.at<int>(y - frame.y, x - frame.x) = nodes++;
    if (nodes == 0)
        return;
    // The mean squared colour difference of neighbours in the band normalises the smoothness.
    static const int dx[4] = {1, 0, 1, -1}, dy[4] = {0, 1, 1, 1};
    double sum = 0.0;
    long count = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            if (index.at<int>(y, x) < 0)
                continue;
            const cv::Vec3b c = lab.at<cv::Vec3b>(y, x);
            for (int k = 0; k < 4; ++k) {
                const int xx = x + dx[k], yy = y + dy[k];
                if (xx < 0 || yy < 0 || xx >= frame.width || yy >= frame.height)
                    continue;
                const cv::Vec3b d = lab.at<cv::Vec3b>(yy, xx);
                const double e = cv::norm(cv::Vec3d(c) - cv::Vec3d(d), cv::NORM_L2SQR);
                sum += e;
                ++count;
            }
        }
    const double meanDiff = count ? std::max(1.0, sum / double(count)) : 1.0;

    MinCut cut(nodes);
    cut.reserveEdges(size_t(nodes) * 4); // each pixel's pairs with 4 of its 8 neighbours
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const int i = index.at<int>(y, x);
            if (i < 0)
                continue;
            const int gx = x + frame.x, gy = y + frame.y;
            if (foreground.at<uchar>(gy, gx))
                cut.addTerminal(i, HardCapacity, 0.0);
            else if (background.at<uchar>(gy, gx))
                cut.addTerminal(i, 0.0, HardCapacity);
            const cv::Vec3b c = lab.at<cv::Vec3b>(y, x);
            const float colour[3] = {float(c[0]), float(c[1]), float(c[2])};
            const double dF = std::sqrt(nearestDistance(colour, fgCentres));
            const double dB = std::sqrt(nearestDistance(colour, bgCentres));
            const double total = dF + dB > 1e-9 ? dF + dB : 1.0;
            // Cost of labelling object is dF/(dF+dB): paid by cutting the sink link.
            cut.addTerminal(i, dB / total, dF / total);
            static const int nx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, ny[8] = {0, 0, 1, -1, 1, -1, 1, -1};
            for (int k = 0; k < 8; ++k) {
                const int xx = x + nx[k], yy = y + ny[k];
                if (xx < 0 || yy < 0 || xx >= frame.width || yy >= frame.height)
                    continue;
                const int j = index.at<int>(yy, xx);
                if (j >= 0 && j < i)
                    continue; // the pair was added from the other side
                const cv::Vec3b d = lab.at<cv::Vec3b>(yy, xx);
                const double e = cv::norm(cv::Vec3d(c) - cv::Vec3d(d), cv::NORM_L2SQR);
                const double w = settings.lambda / (1.0 + e / meanDiff) / std::hypot(double(nx[k]), double(ny[k]));
                if (j >= 0)
                    cut.addEdge(i, j, w);
                else if (mask.at<uchar>(yy + frame.y, xx + frame.x)) // fixed neighbour: object
                    cut.addTerminal(i, w, 0.0);
                else
                    cut.addTerminal(i, 0.0, w);
            }
        }
    const std::vector<bool> object = cut.solve();
    for (int y = tile.y; y < tile.y + tile.height; ++y)
        for (int x = tile.x; x < tile.x + tile.width; ++x) {
            const int i = index.at<int>(y - frame.y, x - frame.x);
            if (i >= 0)
                mask.at<uchar>(y, x) = object[size_t(i)] ? 255 : 0;
        }
}

} // namespace

void refineBand(const cv::Mat &bgr, cv::Mat &mask, const cv::Mat &foreground, const cv::Mat &background,
                const cv::Mat &fgCentres, const cv::Mat &bgCentres, const BandRefinement &settings)
{
    // The boundary: object pixels with a background 4-neighbour and vice versa, then widened.
    cv::Mat band;
    {
        cv::Mat eroded, dilated; // freed before the band is widened and the tiles are cut
        cv::erode(mask, eroded, cv::Mat());
        cv::dilate(mask, dilated, cv::Mat());
        cv::compare(dilated, eroded, band, cv::CMP_NE);
        eroded.release();
        const int r = std::max(1, settings.radius);
        cv::dilate(band, dilated, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)));
        band = dilated;
    }
    constexpr int tileSize = 1024; // bounds the graph's memory on large photos
    for (int y = 0; y < mask.rows; y += tileSize)
        for (int x = 0; x < mask.cols; x += tileSize) {
            const cv::Rect tile = cv::Rect(x, y, tileSize, tileSize) & cv::Rect(0, 0, mask.cols, mask.rows);
            if (cv::countNonZero(band(tile)) > 0)
                refineTile(bgr, mask, band, foreground, background, fgCentres, bgCentres, settings, tile);
        }
}

cv::Mat geodesicDistance(const cv::Mat &lab, const cv::Mat &seeds, float stepCost, int passes)
{
    const int w = lab.cols, h = lab.rows;
    cv::Mat dist(h, w, CV_32F, cv::Scalar(std::numeric_limits<float>::max()));
    dist.setTo(0.0f, seeds);
    auto step = [&](int x, int y, int xx, int yy, float *d) {
        const cv::Vec3b a = lab.at<cv::Vec3b>(y, x), b = lab.at<cv::Vec3b>(yy, xx);
        const float e0 = float(a[0]) - b[0], e1 = float(a[1]) - b[1], e2 = float(a[2]) - b[2];
        const float diagonal = (x != xx && y != yy) ? 1.41421356f : 1.0f;
        const float c = dist.at<float>(yy, xx) + std::sqrt(e0 * e0 + e1 * e1 + e2 * e2) + stepCost * diagonal;
        if (c < *d)
            *d = c;
    };
    for (int pass = 0; pass < passes; ++pass) {
        for (int y = 0; y < h; ++y) // forward: neighbours above and to the left
            for (int x = 0; x < w; ++x) {
                float *d = &dist.at<float>(y, x);
                if (x > 0) step(x, y, x - 1, y, d);
                if (y > 0) {
                    step(x, y, x, y - 1, d);
                    if (x > 0) step(x, y, x - 1, y - 1, d);
                    if (x + 1 < w) step(x, y, x + 1, y - 1, d);
                }
            }
        for (int y = h - 1; y >= 0; --y) // backward: below and to the right
            for (int x = w - 1; x >= 0; --x) {
                float *d = &dist.at<float>(y, x);
                if (x + 1 < w) step(x, y, x + 1, y, d);
                if (y + 1 < h) {
                    step(x, y, x, y + 1, d);
                    if (x + 1 < w) step(x, y, x + 1, y + 1, d);
                    if (x > 0) step(x, y, x - 1, y + 1, d);
                }
            }
    }
    return dist;
}


} // namespace callipack::segment
