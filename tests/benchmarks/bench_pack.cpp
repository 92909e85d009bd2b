// SPDX-License-Identifier: GPL-3.0-or-later
// The packing pipeline per stage on the bundled sample (the 8-letter "elephant"): subdivision,
// warp & match of every letter, re-matching one letter after its subregion changed (the
// editor's hand edit), and drawing + SVG export. Plugins are the built modules.
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/io/drawing.h>
#include <callipack/io/project_file.h>
#include <callipack/io/svg_writer.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/glyph_matching.h>


#include <benchmark/benchmark.h>

#include <cstdlib>

using namespace callipack;

namespace {

struct Fixture {
    model::ProjectData sample;
    plugins::PluginRegistry registry;
    geometry::GlyphProvider glyphs;
    stages::MatchSettings settings;
    QVector<QPainterPath> shapes;

    Fixture()
    {
        QString error;
        std::optional<model::ProjectData> d = io::loadProject(QStringLiteral(CALLIPACK_SAMPLE), &error);
        if (!d) {
            fprintf(stderr, "%s\n", qPrintable(error));
            std::abort();
        }
        sample = *d;
        registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
        settings.warper = registry.warper(QStringLiteral("warp-meanvalue"));
        settings.matcher = registry.matcher(QStringLiteral("match-shapecontext"));
        if (!settings.warper || !settings.matcher || !registry.subdivider(QStringLiteral("subdivide-levelset"))) {
            fprintf(stderr, "the stage plugins are not built in %s\n", CALLIPACK_BUILT_PLUGIN_DIR);
            std::abort();
        }
        settings.warperParameters = registry.info(QStringLiteral("warp-meanvalue"))->parameters.defaults();
        settings.matcherParameters = registry.info(QStringLiteral("match-shapecontext"))->parameters.defaults();
        shapes = *geometry::letterShapes(sample, glyphs, &error);
    }
};

Fixture &fixture()
{
    static Fixture f;
    return f;
}

void BM_SubdivideSample(benchmark::State &state)
{
    Fixture &f = fixture();
    stages::SubdivisionInput input;
    input.container = f.sample.container;
    for (const model::Letter &l : f.sample.letters)
        input.seeds.append(l.seed);
    input.letterShapes = f.shapes;
    input.iterations = int(state.range(0));
    const QVariantMap parameters = f.registry.info(QStringLiteral("subdivide-levelset"))->parameters.defaults();
    stages::SimpleProgress progress;
    for (auto _ : state)
        benchmark::DoNotOptimize(f.registry.subdivider(QStringLiteral("subdivide-levelset"))->subdivide(input, parameters, progress));
}
BENCHMARK(BM_SubdivideSample)->Arg(0)->Arg(10)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MatchAllLetters(benchmark::State &state)
{
    Fixture &f = fixture();
    stages::SimpleProgress progress;
    QString error;
    for (auto _ : state)
        benchmark::DoNotOptimize(stages::matchGlyphs(f.sample, {}, f.glyphs, f.settings, progress, &error));
    state.counters["candidates"] = double(f.sample.letters.size() * f.sample.typefaces.size() * 2);
}
BENCHMARK(BM_MatchAllLetters)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RematchOneLetter(benchmark::State &state)
{
    // A hand edit: letter 3's subregion moves by a pixel, and only that letter is matched again.
    // Each run moves it a little further, as a drag does, so that nothing the warper keeps
    // from one region (its parts shared by a letter's candidates) serves the next.
    Fixture &f = fixture();
    const int index = 3;
    std::vector<model::ProjectData> drags;
    for (int k = 0; k < 32; ++k) {
        drags.push_back(f.sample);
        for (model::Subregion &s : drags.back().subregions)
            if (s.letter == index)
                s.path.translate(1.0 + 0.01 * k, 0.5);
    }
    stages::SimpleProgress progress;
    QString error;
    size_t k = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(stages::matchGlyphs(drags[k++ % drags.size()], {index}, f.glyphs, f.settings, progress, &error));
}
BENCHMARK(BM_RematchOneLetter)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ExactCorrespondenceCurve(benchmark::State &state)
{
    // The candidate browser's Fig. 9 curve of letter 3's chosen candidate: every correspondence
    // its search scored, Δ on every point (what the editor computes when the letter is shown).
    Fixture &f = fixture();
    const int index = 3;
    stages::SimpleProgress progress;
    QString error;
    const auto matched = stages::matchGlyphs(f.sample, {index}, f.glyphs, f.settings, progress, &error);
    if (!matched || matched->isEmpty() || matched->first().candidates.isEmpty()) {
        state.SkipWithError(qPrintable(error));
        return;
    }
    const model::GlyphCandidate candidate = matched->first().candidates.first();
    QByteArray ranks;
    for (auto _ : state)
        benchmark::DoNotOptimize(stages::exactShiftCosts(f.sample, index, candidate, f.glyphs, f.settings, &ranks, &error));
}
BENCHMARK(BM_ExactCorrespondenceCurve)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DrawAndExportPacking(benchmark::State &state)
{
    Fixture &f = fixture();
    plugins::PluginRegistry styles;
    styles.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
    QString error;
    for (auto _ : state) {
        const std::optional<io::Drawing> drawing = io::buildDrawing(f.sample, styles, f.glyphs, &error);
        benchmark::DoNotOptimize(io::svgDocument(*drawing, io::SvgOptions()));
    }
}
BENCHMARK(BM_DrawAndExportPacking)->Unit(benchmark::kMillisecond);

} // namespace

// main(): bench_main.cpp
