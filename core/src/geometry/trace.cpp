// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/trace.h>

#include <potracelib.h>

#include <climits>
#include <memory>
#include <vector>

namespace callipack::geometry {

namespace {

struct PotraceParamDeleter {
    void operator()(potrace_param_t *p) const { potrace_param_free(p); }
};
struct PotraceStateDeleter {
    void operator()(potrace_state_t *s) const { potrace_state_free(s); }
};

QPointF point(const potrace_dpoint_t &p, const QPointF &offset)
{
    return QPointF(p.x + offset.x(), p.y + offset.y());
}

} // namespace

QPainterPath traceBitmap(const unsigned char *bits, int width, int height, qsizetype bytesPerLine,
                         const QPointF &offset, const TraceSettings &settings)
{
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    if (!bits || width <= 0 || height <= 0)
        return path;
    constexpr int kBits = int(sizeof(potrace_word) * CHAR_BIT);
    potrace_bitmap_t bitmap;
    bitmap.w = width;
    bitmap.h = height;
    bitmap.dy = (width + kBits - 1) / kBits;
    std::vector<potrace_word> words(size_t(bitmap.dy) * size_t(bitmap.h), 0);
    bitmap.map = words.data();
    // Potrace reads scanline n as y = n with y up and writes coordinates in that frame. Storing
    // the rows top to bottom in scanlines 0, 1, … therefore gives coordinates in the bitmap's own
    // y-down frame — the mirror image only flips each curve's orientation, which the odd-even
    // fill does not care about.
    for (int y = 0; y < height; ++y) {
        const unsigned char *row = bits + qsizetype(y) * bytesPerLine;
        potrace_word *line = words.data() + size_t(y) * size_t(bitmap.dy);
        for (int x = 0; x < width; ++x)
            if (row[x])
                line[x / kBits] |= potrace_word(1) << (kBits - 1 - x % kBits);
    }
    std::unique_ptr<potrace_param_t, PotraceParamDeleter> param(potrace_param_default());
    if (!param)
        return path;
    param->turdsize = settings.turdSize;
    param->alphamax = settings.cornerThreshold;
    param->opticurve = settings.curveTolerance > 0 ? 1 : 0;
    param->opttolerance = settings.curveTolerance;
    std::unique_ptr<potrace_state_t, PotraceStateDeleter> state(potrace_trace(param.get(), &bitmap));
    if (!state || state->status != POTRACE_STATUS_OK)
        return path;
    // Every path of the list — the outline and its holes (sign '-') — as one subpath; the
    // holes come out by odd-even filling.
    for (const potrace_path_t *p = state->plist; p; p = p->next) {
        const potrace_curve_t &curve = p->curve;
        if (curve.n <= 0)
            continue;
        path.moveTo(point(curve.c[curve.n - 1][2], offset));
        for (int i = 0; i < curve.n; ++i) {
            const potrace_dpoint_t *c = curve.c[i];
            if (curve.tag[i] == POTRACE_CURVETO) {
                path.cubicTo(point(c[0], offset), point(c[1], offset), point(c[2], offset));
            } else { // POTRACE_CORNER: c[1] is the corner, c[2] the segment's end
                path.lineTo(point(c[1], offset));
                path.lineTo(point(c[2], offset));
            }
        }
        path.closeSubpath();
    }
    return path;
}

} // namespace callipack::geometry
