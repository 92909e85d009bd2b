// SPDX-License-Identifier: GPL-3.0-or-later
// warp-meanvalue figures (§3.3) for n = 100 samples and 100 match points: plan() once per
// (glyph, region) pair, warp() once per shift (8 letters × 8 candidates × 100 cyclic shifts, or
// 25 turns of the fitted correspondence, per packing), for a DejaVu Serif 'a' into an ellipse (one convex piece) and an L (two pieces).
// Run: build/tests/bench_warp --benchmark_min_time=0.5
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/plugins/plugin_registry.h>

#include <QTransform>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace callipack;

namespace {

constexpr int kSamples = 100;

const stages::Warper &warper()
{
    static plugins::PluginRegistry registry;
    static const stages::Warper *found = [] {
        registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
        const stages::Warper *w = registry.warper(QStringLiteral("warp-meanvalue"));
        if (!w) {
            fprintf(stderr, "%s\n",
                    qPrintable(registry.unavailableMessage(plugins::Stage::Warper,
                                                           QStringLiteral("warp-meanvalue"))));
            std::abort();
        }
        return w;
    }();
    return *found;
}

/// DejaVu Serif 'a' in em units, flattened to within 0.001 em (0.1 px at 100 px per em).
const QVector<QPolygonF> &glyph()
{
    static const QVector<QPolygonF> contours = [] {
        geometry::GlyphProvider provider;
        const auto outline = provider.outline(QStringLiteral("DejaVu Serif"), U'a');
        if (!outline)
            std::abort();
        return geometry::flattenPath(outline->path, 0.001);
    }();
    return contours;
}

int vertexCount(const QVector<QPolygonF> &contours)
{
    int count = 0;
    for (const QPolygonF &c : contours)
        count += int(c.size());
    return count;
}

QPolygonF ellipseRegion()
{
    QPolygonF polygon;
    for (int i = 0; i < 160; ++i) {
        const double a = 2.0 * M_PI * i / 160;
        polygon.append(QPointF(300 + 70 * std::cos(a), 200 + 90 * std::sin(a)));
    }
    return polygon;
}

QPolygonF lRegion()
{
    // A potrace-like outline: the corners plus points along the edges.
    const QPolygonF corners({QPointF(0, 0), QPointF(60, 0), QPointF(60, 100), QPointF(150, 100),
                             QPointF(150, 160), QPointF(0, 160)});
    QPolygonF polygon;
    for (int i = 0; i < corners.size(); ++i)
        for (int k = 0; k < 20; ++k)
            polygon.append(corners[i] + (corners[(i + 1) % corners.size()] - corners[i]) * (k / 20.0));
    return polygon;
}

stages::WarpInput input(bool lShaped)
{
    const QPolygonF region = lShaped ? lRegion() : ellipseRegion();
    return {glyph(), region, kSamples, {region}};
}

/// Argument F: 0 the paper's cyclic shifts (100 per pair), 1 the plugin's default fitted
/// correspondence (25 turns per pair, blended towards the moment fit).
QVariantMap parameters(const benchmark::State &state)
{
    return {{QStringLiteral("correspondence"),
             state.range(1) != 0 ? QStringLiteral("fitted") : QStringLiteral("arclength")},
            {QStringLiteral("fill"), 0.0}, {QStringLiteral("maxStretch"), 1.0}, {QStringLiteral("maxTurn"), 45.0}};
}

void BM_Plan(benchmark::State &state)
{
    const stages::WarpInput in = input(state.range(0) != 0);
    for (auto _ : state)
        benchmark::DoNotOptimize(warper().plan(in, parameters(state)));
    state.SetLabel(QStringLiteral("%1 glyph vertices").arg(vertexCount(glyph())).toStdString());
}
BENCHMARK(BM_Plan)->ArgNames({"L", "F"})->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

void BM_Warp(benchmark::State &state)
{
    const auto plan = warper().plan(input(state.range(0) != 0), parameters(state));
    int shift = 0;
    int points = 0;
    for (auto _ : state) {
        const stages::WarpOutput out = plan->warp(shift);
        points = vertexCount(out.outline) + int(out.warpedPoints.size());
        benchmark::DoNotOptimize(out);
        shift = (shift + 1) % plan->shiftCount();
    }
    state.SetLabel(QStringLiteral("%1 points warped").arg(points).toStdString());
}
BENCHMARK(BM_Warp)->ArgNames({"L", "F"})->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

/// What a packing does per letter and candidate glyph: one plan, every shift.
void BM_PlanAndAllShifts(benchmark::State &state)
{
    const stages::WarpInput in = input(state.range(0) != 0);
    for (auto _ : state) {
        const auto plan = warper().plan(in, parameters(state));
        for (int k = 0; k < plan->shiftCount(); ++k)
            benchmark::DoNotOptimize(plan->warp(k));
    }
}
BENCHMARK(BM_PlanAndAllShifts)->ArgNames({"L", "F"})->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);

} // namespace

// main(): bench_main.cpp
