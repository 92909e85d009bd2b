// SPDX-License-Identifier: GPL-3.0-or-later
// subdivide-levelset figures (§3.2): one level-set growth, and a whole subdivide() call (growth,
// 10 relaxation steps, smoothing and potrace) through the built module, against the container's
// size (an ellipse filling a side² image) and the letter count.
// Run: build/tests/bench_subdivide --benchmark_min_time=0.5
#include "level_set_growth.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/subdivider.h>

#include <QPainter>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>

using namespace callipack;

namespace {

QImage ellipseContainer(int side)
{
    QImage image(side, side, QImage::Format_Grayscale8);
    image.fill(255);
    QPainter painter(&image);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0, 0, 0));
    painter.drawEllipse(QRectF(2, 2, side - 4, side - 4));
    painter.end();
    return image;
}

/// Letters A, B, … in DejaVu Serif, seeded on a grid inside the ellipse, sized to their share.
stages::SubdivisionInput input(int side, int letters)
{
    static geometry::GlyphProvider glyphs;
    stages::SubdivisionInput in;
    in.container = ellipseContainer(side);
    const int grid = int(std::ceil(std::sqrt(letters * 4.0 / 3.14159)));
    const double cell = double(side) / grid;
    for (int j = 0; j < grid && in.seeds.size() < letters; ++j)
        for (int i = 0; i < grid && in.seeds.size() < letters; ++i) {
            const QPointF p((i + 0.5) * cell, (j + 0.5) * cell);
            if (std::hypot(p.x() - side / 2.0, p.y() - side / 2.0) > side / 2.0 - cell / 3)
                continue;
            model::Seed seed;
            seed.position = p;
            seed.scale = 0.4 * cell / 100.0;
            in.seeds << seed;
        }
    // The ring of grid cells may hold fewer than asked: fill up along the diagonal.
    for (int k = 0; in.seeds.size() < letters; ++k) {
        model::Seed seed;
        seed.position = QPointF(side * (0.3 + 0.05 * k), side * (0.3 + 0.05 * k));
        seed.scale = 0.2 * cell / 100.0;
        in.seeds << seed;
    }
    for (int k = 0; k < letters; ++k)
        in.letterShapes << glyphs.outline(QStringLiteral("DejaVu Serif"), char32_t(U'A' + k % 26))->path;
    return in;
}

void sizes(benchmark::internal::Benchmark *b)
{
    for (int side : {200, 400, 700})
        for (int letters : {4, 8, 16})
            b->Args({side, letters});
}

void BM_Growth(benchmark::State &state)
{
    const stages::SubdivisionInput in = input(int(state.range(0)), int(state.range(1)));
    subdivide::LevelSetGrowth growth(in.container, in.constraints);
    for (auto _ : state)
        benchmark::DoNotOptimize(growth.grow(in.letterShapes, in.seeds, nullptr));
    state.counters["pixels"] = growth.usableCount();
}
BENCHMARK(BM_Growth)->Apply(sizes)->Unit(benchmark::kMillisecond);

/// The built subdivide-levelset module, loaded once, and its default parameters.
plugins::PluginRegistry &registry()
{
    static plugins::PluginRegistry r;
    static const bool discovered = [] {
        r.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
        return true;
    }();
    Q_UNUSED(discovered);
    return r;
}

stages::Subdivider *subdividerOrSkip(benchmark::State &state)
{
    stages::Subdivider *subdivider = registry().subdivider(QStringLiteral("subdivide-levelset"));
    if (!subdivider)
        state.SkipWithError("subdivide-levelset is not loaded");
    return subdivider;
}

void BM_Subdivide10Steps(benchmark::State &state)
{
    stages::Subdivider *subdivider = subdividerOrSkip(state);
    if (!subdivider)
        return;
    stages::SubdivisionInput in = input(int(state.range(0)), int(state.range(1)));
    in.iterations = 10;
    QVariantMap parameters = registry().info(QStringLiteral("subdivide-levelset"))->parameters.defaults();
    parameters[QStringLiteral("tolerance")] = 0.0; // always all 10 steps
    stages::SimpleProgress progress;
    int steps = 0;
    for (auto _ : state) {
        const stages::SubdivisionResult result = subdivider->subdivide(in, parameters, progress);
        steps = result.iterationsRun;
        benchmark::DoNotOptimize(result.subregions.data());
    }
    state.counters["steps"] = steps;
}
BENCHMARK(BM_Subdivide10Steps)->Apply(sizes)->Unit(benchmark::kMillisecond);

/// A photograph-sized container (issue 16, item 2): 8 letters in a side² ellipse, 10 steps, on
/// the working grid (the default, range(1) = 1) or at full resolution throughout (0).
void BM_SubdivideLarge(benchmark::State &state)
{
    stages::Subdivider *subdivider = subdividerOrSkip(state);
    if (!subdivider)
        return;
    stages::SubdivisionInput in = input(int(state.range(0)), 8);
    in.iterations = 10;
    QVariantMap parameters = registry().info(QStringLiteral("subdivide-levelset"))->parameters.defaults();
    parameters[QStringLiteral("tolerance")] = 0.0; // always all 10 steps
    if (state.range(1) == 0)
        parameters[QStringLiteral("workingPixels")] = 0;
    stages::SimpleProgress progress;
    for (auto _ : state) {
        const stages::SubdivisionResult result = subdivider->subdivide(in, parameters, progress);
        benchmark::DoNotOptimize(result.subregions.data());
    }
    state.counters["megapixels"] = double(state.range(0)) * double(state.range(0)) / 1e6;
}
BENCHMARK(BM_SubdivideLarge)
    ->ArgsProduct({{1000, 2000, 4000}, {1, 0}})
    ->ArgNames({"side", "working"})
    ->Unit(benchmark::kMillisecond);

} // namespace

// main(): bench_main.cpp
