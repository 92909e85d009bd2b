// SPDX-License-Identifier: GPL-3.0-or-later
#include "spine_warp_plan.h"


#include <callipack/geometry/path_utils.h>
#include <callipack/geometry/trace.h>
#include <callipack/stages/stage_error.h>

#include <QPainter>
#include <QPainterPath>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace callipack::spine {

namespace {

/// Pixels along the region raster's larger side (small regions are drawn finer).
constexpr double kRasterSide = 220.0;
/// Strokes keep this far (container pixels) inside R_i's boundary.
constexpr double kMargin = 0.6;
/// The thinnest stroke drawn, container pixels of half-width.
constexpr double kThinnest = 0.6;
/// Weights tried between the largest and 1.
constexpr int kWeightSteps = 5;
/// The centre line may leave this share of its points without room for their stroke.
constexpr double kOutside = 0.01;
/// The placements offered (shifts), as shares of the largest that fits.
constexpr double kSizes[] = {1.0, 0.9, 0.8};

QPainterPath filled(const QVector<QPolygonF> &contours)
{
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    for (const QPolygonF &c : contours)
        if (c.size() >= 3) {
            path.addPolygon(c);
            path.closeSubpath();
        }
    return path;
}

int holeArea(const QImage &drawing)
{
    // Background not connected to the border, 4-connected: the counters' pixels.
    const int w = drawing.width(), h = drawing.height();
    std::vector<unsigned char> outside(size_t(w) * size_t(h), 0);
    std::vector<int> stack;
    auto push = [&](int x, int y) {
        if (x < 0 || y < 0 || x >= w || y >= h)
            return;
        const size_t i = size_t(y) * size_t(w) + size_t(x);
        if (outside[i] || drawing.constScanLine(y)[x] > 127)
            return;
        outside[i] = 1;
        stack.push_back(int(i));
    };
    for (int x = 0; x < w; ++x)
        push(x, 0), push(x, h - 1);
    for (int y = 0; y < h; ++y)
        push(0, y), push(w - 1, y);
    while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        const int x = i % w, y = i / w;
        push(x + 1, y), push(x - 1, y), push(x, y + 1), push(x, y - 1);
    }
    int holes = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            holes += !outside[size_t(y) * size_t(w) + size_t(x)] && drawing.constScanLine(y)[x] <= 127;
    return holes;
}

} // namespace

SpineWarpPlan::SpineWarpPlan(const stages::WarpInput &input, const SpineOptions &options)
    : m_options(options)
{
    m_skeleton = skeletonOf(input.glyph, options.resolution, options.spur);
    if (m_skeleton.isEmpty())
        throw stages::StageError(QStringLiteral("warp-spine: the glyph has no centre line (it has no area)"));
    m_centre = m_skeleton.points;
    m_radius = m_skeleton.radii;
    m_expected = geometry::pathTopology(filled(input.glyph), m_skeleton.scale);

    // R_i's raster and its distance map, in container pixels.
    if (!geometry::isFinitePolygon(input.region) || input.region.size() < 3)
        throw stages::StageError(QStringLiteral("warp-spine: the region is not a usable polygon"));
    const QPainterPath region = filled(input.regionContours.isEmpty() ? QVector<QPolygonF>{input.region} : input.regionContours);
    const QRectF box = region.boundingRect().adjusted(-2, -2, 2, 2);
    m_regionArea = std::abs(geometry::signedArea(input.region));
    if (!(m_regionArea >= 1.0))
        throw stages::StageError(QStringLiteral("warp-spine: the region is too thin: its area is below 1 px²"));
    m_scale = std::clamp(kRasterSide / std::max({box.width(), box.height(), 1.0}), 1.0, 8.0);
    m_toRaster = QTransform::fromTranslate(-box.left(), -box.top()) * QTransform::fromScale(m_scale, m_scale);
    m_rasterSize = QSize(int(std::ceil(box.width() * m_scale)) + 1, int(std::ceil(box.height() * m_scale)) + 1);
    QImage mask(m_rasterSize, QImage::Format_Grayscale8);
    mask.fill(0);
    {
        QPainter p(&mask);
        p.setTransform(m_toRaster);
        p.fillPath(region, Qt::white);
    }
    cv::Mat1b inside(m_rasterSize.height(), m_rasterSize.width());
    for (int y = 0; y < inside.rows; ++y)
        for (int x = 0; x < inside.cols; ++x)
            inside(y, x) = mask.constScanLine(y)[x] > 127 ? 255 : 0;
    cv::Mat1f depth;
    cv::distanceTransform(inside, depth, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    m_depth.assign(depth.begin(), depth.end());
    for (float &d : m_depth)
        d /= float(m_scale);

    // The largest upright placement of the centre line: moved to each of a grid of places in
    // R_i and grown by bisection while every point keeps room for `thinnest` of its stroke
    // (all but kOutside of them).
    const QPointF centre = m_centre.boundingRect().center();
    // The glyph's own size (its centre line may be a single point: a dot).
    const QRectF glyphBox = filled(input.glyph).boundingRect();
    const double glyphSide = std::max({glyphBox.width(), glyphBox.height(), 1e-9});
    const int step = std::max(1, int(m_centre.size()) / 200);
    auto fits = [&](const QPointF &at, double s) {
        int bad = 0, all = 0;
        for (int i = 0; i < m_centre.size(); i += step) {
            ++all;
            const QPointF q = at + s * (m_centre[i] - centre);
            if (room(q) < options.thinnest * m_radius[i] * s + kMargin)
                ++bad;
        }
        return bad <= int(kOutside * all);
    };
    const double largest = 2.0 * std::max(box.width(), box.height()) / glyphSide;
    double best = 0.0;
    QPointF bestAt;
    constexpr int kGrid = 12;
    for (int gy = 0; gy < kGrid; ++gy) {
        for (int gx = 0; gx < kGrid; ++gx) {
            const QPointF at(box.left() + (gx + 0.5) * box.width() / kGrid, box.top() + (gy + 0.5) * box.height() / kGrid);
            if (room(at) <= kMargin)
                continue;
            double lo = best, hi = largest;
            if (!fits(at, std::max(lo, 1e-6)))
                continue;
            for (int refine = 0; refine < 12; ++refine) {
                const double mid = 0.5 * (lo + hi);
                (fits(at, mid) ? lo : hi) = mid;
            }
            if (lo > best) {
                best = lo;
                bestAt = at;
            }
        }
    }
    if (!(best > 0.0))
        throw stages::StageError(QStringLiteral("warp-spine: the region has no room for the letter's centre line"));
    for (const double size : kSizes)
        m_placements.push_back({best * size, bestAt - best * size * centre});
}

SpineWarpPlan::~SpineWarpPlan() = default;

double SpineWarpPlan::room(const QPointF &p) const
{
    const QPointF q = m_toRaster.map(p);
    const int x = int(std::floor(q.x())), y = int(std::floor(q.y()));
    if (x < 0 || y < 0 || x >= m_rasterSize.width() || y >= m_rasterSize.height())
        return 0.0;
    return double(m_depth[size_t(y) * size_t(m_rasterSize.width()) + size_t(x)]);
}

stages::WarpOutput SpineWarpPlan::placed(int shift) const
{
    if (shift < 0 || shift >= shiftCount())
        throw stages::StageError(QStringLiteral("warp-spine: shift %1 is outside [0, %2)").arg(shift).arg(shiftCount()));
    const Placement &p = m_placements[size_t(shift)];
    stages::WarpOutput out;
    out.regionArea = m_regionArea;
    out.sourcePoints = m_centre;
    out.warpedPoints.reserve(m_centre.size());
    for (const QPointF &v : m_centre)
        out.warpedPoints.append(p.offset + p.scale * v);
    return out;
}

QVector<double> SpineWarpPlan::radii(const stages::WarpOutput &points, double weight) const
{
    const QPolygonF &v = points.sourcePoints, &w = points.warpedPoints;
    // The placement is a similarity: its scale is the ratio of any two points' distances.
    const QRectF from = v.boundingRect(), to = w.boundingRect();
    const double scale = std::max(from.width(), from.height()) > 0
        ? std::max(to.width(), to.height()) / std::max(from.width(), from.height())
        : 1.0;
    QVector<double> out(w.size(), kThinnest);
    for (int i = 0; i < w.size(); ++i)
        out[i] = std::max(kThinnest, std::min(weight * m_radius[i] * scale, room(w[i]) - kMargin));
    return out;
}

QImage SpineWarpPlan::draw(const QPolygonF &points, const QVector<double> &radii) const
{
    // A disc at every point of the centre line and, along every link, the tapered band between
    // the two discs (their outer tangents).
    QImage image(m_rasterSize, QImage::Format_Alpha8);
    image.fill(0);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setPen(Qt::NoPen);
    p.setBrush(Qt::black);
    for (int i = 0; i < points.size(); ++i) {
        const double r = radii[i] * m_scale;
        p.drawEllipse(m_toRaster.map(points[i]), r, r);
    }
    for (const auto &[ia, ib] : m_skeleton.links) {
        const QPointF a = m_toRaster.map(points[ia]), b = m_toRaster.map(points[ib]);
        const double ra = radii[ia] * m_scale, rb = radii[ib] * m_scale;
        const QPointF d = b - a;
        const double length = std::hypot(d.x(), d.y());
        if (!(length > std::abs(ra - rb)))
            continue;
        const QPointF u = d / length;
        const double c = (ra - rb) / length, sn = std::sqrt(std::max(0.0, 1.0 - c * c));
        const QPointF n1(c * u.x() - sn * u.y(), c * u.y() + sn * u.x());
        const QPointF n2(c * u.x() + sn * u.y(), c * u.y() - sn * u.x());
        p.drawPolygon(QPolygonF({a + ra * n1, b + rb * n1, b + rb * n2, a + ra * n2}));
    }
    p.end();
    for (int y = 0; y < image.height(); ++y) {
        uchar *row = image.scanLine(y);
        for (int x = 0; x < image.width(); ++x)
            row[x] = row[x] > 127 ? 255 : 0;
    }
    return image;
}

double SpineWarpPlan::strokeArea(const QPolygonF &points, const QVector<double> &radii) const
{
    // Σ link length × the two half-widths, and a disc at each point without links: the strokes'
    // area, their overlaps at the joints aside.
    double area = 0.0;
    std::vector<char> linked(size_t(points.size()), 0);
    for (const auto &[a, b] : m_skeleton.links) {
        area += QLineF(points[a], points[b]).length() * (radii[a] + radii[b]);
        linked[size_t(a)] = linked[size_t(b)] = 1;
    }
    for (int i = 0; i < points.size(); ++i)
        if (!linked[size_t(i)])
            area += 3.14159265358979 * radii[i] * radii[i];
    return area;
}

double SpineWarpPlan::chooseWeight(const stages::WarpOutput &points, QImage *drawing) const
{
    // From the heaviest down: the first weight whose drawing has the letter's pieces and holes
    // and keeps `counters` of the counters' area at the letter's own weight.
    const QImage own = draw(points.warpedPoints, radii(points, 1.0));
    const int ownHoles = holeArea(own);
    for (int step = kWeightSteps; step > 0; --step) {
        const double weight = 1.0 + (m_options.weight - 1.0) * step / kWeightSteps;
        if (!(weight > 1.0))
            break;
        QImage image = draw(points.warpedPoints, radii(points, weight));
        const geometry::Topology t = geometry::rasterTopology(image.constBits(), image.width(), image.height(), image.bytesPerLine());
        if (t != m_expected)
            continue;
        if (ownHoles > 0 && holeArea(image) < m_options.counters * ownHoles)
            continue;
        *drawing = std::move(image);
        return weight;
    }
    *drawing = own;
    return 1.0;
}

stages::WarpOutput SpineWarpPlan::warpForScoring(int shift) const
{
    stages::WarpOutput out = placed(shift);
    out.warpedArea = strokeArea(out.warpedPoints, radii(out, 1.0));
    return out;
}

double SpineWarpPlan::weightOf(int shift) const
{
    QImage drawing;
    return chooseWeight(placed(shift), &drawing);
}

stages::WarpOutput SpineWarpPlan::warp(int shift) const
{
    stages::WarpOutput out = placed(shift);
    QImage drawing;
    chooseWeight(out, &drawing);
    // Traced into smooth curves (potrace), back in the container frame.
    geometry::TraceSettings trace;
    trace.turdSize = 0;
    const QPainterPath traced = geometry::traceBitmap(drawing.constBits(), drawing.width(), drawing.height(),
                                                      drawing.bytesPerLine(), QPointF(0, 0), trace);
    const QPainterPath framed = m_toRaster.inverted().map(traced);
    out.outline = geometry::flattenPath(framed, 0.2);
    double ink = 0.0;
    const QVector<int> depth = geometry::nestingDepths(out.outline);
    for (int c = 0; c < out.outline.size(); ++c)
        ink += (depth[c] % 2 ? -1.0 : 1.0) * std::abs(geometry::signedArea(out.outline[c]));
    out.warpedArea = std::max(0.0, ink);
    return out;
}

} // namespace callipack::spine
