// SPDX-License-Identifier: GPL-3.0-or-later
// A flood fill over a small raster, written here rather than taken from OpenCV, which the core
// library does not link (its SDK users get Qt, FreeType and fontconfig only); OpenCV's
// connectedComponentsWithStats gives the same counts (tst_topology checks them against the
// definitions on known letters).
#include <callipack/geometry/topology.h>

#include <QPainter>

#include <algorithm>
#include <cmath>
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
    QImage image(w, h, QImage::Format_Alpha8);
    image.fill(0);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setPen(Qt::NoPen);
    painter.setBrush(Qt::black);
    painter.translate(kMargin, kMargin);
    painter.scale(scale, scale);
    painter.translate(-box.topLeft());
    painter.drawPath(path);
    painter.end();
    for (int y = 0; y < h; ++y) {
        uchar *row = image.scanLine(y);
        for (int x = 0; x < w; ++x)
            row[x] = row[x] > 127 ? 255 : 0;
    }
    return image;
}

Topology pathTopology(const QPainterPath &path, double pixelsPerUnit, double speck)
{
    // At most 1024 pixels a side: a glyph of a 24-megapixel container is 2,000 px tall, and
    // pieces and holes under 1 % of the ink are ignored anyway (issue 16: matching checks up to
    // a dozen drawings a letter; the shared silhouettes' glyphs stay far below it).
    const QImage image = rasterizeFilled(path, pixelsPerUnit, 1024);
    if (image.isNull())
        return {};
    return rasterTopology(image.constBits(), image.width(), image.height(), image.bytesPerLine(), speck);
}

Topology glyphTopology(const QPainterPath &emOutline, double speck)
{
    return pathTopology(emOutline, 150.0, speck);
}

} // namespace callipack::geometry
