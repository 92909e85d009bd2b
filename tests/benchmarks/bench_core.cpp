// SPDX-License-Identifier: GPL-3.0-or-later
// Core figures: project files, glyph outlines, drawing and SVG export of the bundled sample.
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/geometry/topology.h>
#include <callipack/io/drawing.h>
#include <callipack/io/project_file.h>
#include <callipack/io/svg_writer.h>
#include <callipack/plugins/plugin_registry.h>


#include <benchmark/benchmark.h>

#include <cstdlib>

using namespace callipack;

namespace {

const model::ProjectData &sample()
{
    static const model::ProjectData data = [] {
        QString error;
        std::optional<model::ProjectData> d = io::loadProject(QStringLiteral(CALLIPACK_SAMPLE), &error);
        if (!d) {
            fprintf(stderr, "%s\n", qPrintable(error));
            std::abort();
        }
        return *d;
    }();
    return data;
}

void BM_SerializeSample(benchmark::State &state)
{
    for (auto _ : state)
        benchmark::DoNotOptimize(io::serializeProject(sample()));
}
BENCHMARK(BM_SerializeSample)->Unit(benchmark::kMillisecond);

void BM_ParseSample(benchmark::State &state)
{
    const QByteArray bytes = io::serializeProject(sample());
    QString error;
    for (auto _ : state)
        benchmark::DoNotOptimize(io::parseProject(bytes, &error));
    state.SetBytesProcessed(int64_t(state.iterations()) * bytes.size());
}
BENCHMARK(BM_ParseSample)->Unit(benchmark::kMillisecond);

void BM_GlyphOutlineUncached(benchmark::State &state)
{
    const QStringList faces = model::defaultTypefaces();
    for (auto _ : state) {
        state.PauseTiming();
        geometry::GlyphProvider provider; // fresh cache each round
        state.ResumeTiming();
        for (const QString &face : faces)
            for (char32_t c = U'a'; c <= U'z'; ++c)
                benchmark::DoNotOptimize(provider.outline(face, c));
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * faces.size() * 26);
}
BENCHMARK(BM_GlyphOutlineUncached)->Unit(benchmark::kMillisecond);

void BM_GlyphOutlineCached(benchmark::State &state)
{
    geometry::GlyphProvider provider;
    provider.outline(QStringLiteral("DejaVu Serif"), U'g');
    for (auto _ : state)
        benchmark::DoNotOptimize(provider.outline(QStringLiteral("DejaVu Serif"), U'g'));
}
BENCHMARK(BM_GlyphOutlineCached);

void BM_FlattenGlyph(benchmark::State &state)
{
    geometry::GlyphProvider provider;
    const QPainterPath path = provider.outline(QStringLiteral("URW Bookman"), U'g')->path * QTransform::fromScale(100, 100);
    for (auto _ : state)
        benchmark::DoNotOptimize(geometry::flattenPath(path, 0.25));
}
BENCHMARK(BM_FlattenGlyph)->Unit(benchmark::kMicrosecond);

void BM_GlyphTopology(benchmark::State &state)
{
    // The check matching makes of every drawn glyph (issue 13): a "g" 120 px tall, the size of
    // the bundled elephant's letters, filled and its pieces and holes counted.
    geometry::GlyphProvider provider;
    const QPainterPath path = provider.outline(QStringLiteral("URW Bookman"), U'g')->path * QTransform::fromScale(120, 120);
    for (auto _ : state)
        benchmark::DoNotOptimize(geometry::pathTopology(path));
}
BENCHMARK(BM_GlyphTopology)->Unit(benchmark::kMicrosecond);

void BM_DrawAndExportSample(benchmark::State &state)
{
    plugins::PluginRegistry registry;
    registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
    geometry::GlyphProvider glyphs;
    QString error;
    for (auto _ : state) {
        std::optional<io::Drawing> drawing = io::buildDrawing(sample(), registry, glyphs, &error);
        if (!drawing) {
            state.SkipWithError(qPrintable(error));
            break;
        }
        benchmark::DoNotOptimize(io::svgDocument(*drawing, io::SvgOptions()));
    }
}
BENCHMARK(BM_DrawAndExportSample)->Unit(benchmark::kMillisecond);

} // namespace

// main(): bench_main.cpp
