// SPDX-License-Identifier: GPL-3.0-or-later
// match-shapecontext figures (§3.4) for m = 100 points of a real glyph: plan() once per
// candidate glyph, cost() once per candidate and cyclic shift (8 letters × 8 candidates × 100
// shifts per packing).
// Run: build/tests/bench_match --benchmark_min_time=0.5
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/plugins/plugin_registry.h>

#include <QLineF>
#include <QTransform>

#include <benchmark/benchmark.h>

#include <opencv2/shape/shape_distance.hpp>

#include <cstdio>
#include <cstdlib>
#include <random>

using namespace callipack;

namespace {

constexpr int kSamples = 100;

const stages::Matcher &matcher()
{
    static plugins::PluginRegistry registry;
    static const stages::Matcher *found = [] {
        registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
        const stages::Matcher *m = registry.matcher(QStringLiteral("match-shapecontext"));
        if (!m) {
            fprintf(stderr, "%s\n",
                    qPrintable(registry.unavailableMessage(plugins::Stage::Matcher,
                                                           QStringLiteral("match-shapecontext"))));
            std::abort();
        }
        return m;
    }();
    return *found;
}

/// The outline of DejaVu Serif 'a' at 100 px per em, resampled to n points by arc length.
QPolygonF glyphPoints(int n)
{
    geometry::GlyphProvider provider;
    const auto outline = provider.outline(QStringLiteral("DejaVu Serif"), U'a');
    if (!outline)
        std::abort();
    const QVector<QPolygonF> contours =
        geometry::flattenPath(outline->path * QTransform::fromScale(100, 100), 0.1);
    double total = 0.0;
    for (const QPolygonF &c : contours)
        for (int i = 0; i < c.size(); ++i)
            total += QLineF(c[i], c[(i + 1) % c.size()]).length();
    QPolygonF points;
    double next = 0.0;
    double walked = 0.0;
    for (const QPolygonF &c : contours) {
        for (int i = 0; i < c.size(); ++i) {
            const QPointF a = c[i];
            const QPointF b = c[(i + 1) % c.size()];
            const double length = QLineF(a, b).length();
            while (next < walked + length && points.size() < n) {
                points << a + (next - walked) / length * (b - a);
                next += total / n;
            }
            walked += length;
        }
    }
    return points;
}

/// A plausible warp: turned, sheared and jittered with a fixed seed.
QPolygonF warped(const QPolygonF &v, unsigned seed)
{
    std::mt19937 random(seed);
    QTransform t;
    t.rotate(12.0).shear(0.2, 0.0).scale(1.3, 0.9);
    QPolygonF w = t.map(v);
    for (QPointF &p : w)
        p += QPointF(double(random()) / random.max() - 0.5, double(random()) / random.max() - 0.5);
    return w;
}

void BM_MatchPlan(benchmark::State &state)
{
    const QPolygonF v = glyphPoints(int(state.range(0)));
    for (auto _ : state)
        benchmark::DoNotOptimize(matcher().plan(v, {}));
}
BENCHMARK(BM_MatchPlan)->Arg(kSamples)->Unit(benchmark::kMicrosecond);

void BM_MatchCost(benchmark::State &state)
{
    const QPolygonF v = glyphPoints(int(state.range(0)));
    const std::unique_ptr<stages::MatchPlan> plan = matcher().plan(v, {});
    const QPolygonF w = warped(v, 1);
    for (auto _ : state)
        benchmark::DoNotOptimize(plan->cost(w, 0.7, 1.0));
}
BENCHMARK(BM_MatchCost)->Arg(kSamples)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MatchCost)->Arg(kSamples)->Threads(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MatchCost)->Arg(200)->Unit(benchmark::kMicrosecond);

void BM_MatchCostRotationInvariant(benchmark::State &state)
{
    const QPolygonF v = glyphPoints(kSamples);
    const std::unique_ptr<stages::MatchPlan> plan =
        matcher().plan(v, {{QStringLiteral("rotationInvariant"), true}});
    const QPolygonF w = warped(v, 1);
    for (auto _ : state)
        benchmark::DoNotOptimize(plan->cost(w, 0.7, 1.0));
}
BENCHMARK(BM_MatchCostRotationInvariant)->Unit(benchmark::kMicrosecond);

/// One candidate as the match stage scores it: one plan, then every cyclic shift.
void BM_MatchCandidateAllShifts(benchmark::State &state)
{
    const QPolygonF v = glyphPoints(kSamples);
    const QPolygonF w = warped(v, 2);
    QVector<QPolygonF> shifts;
    for (int k = 0; k < kSamples; ++k) {
        QPolygonF s;
        for (int i = 0; i < kSamples; ++i)
            s << w[(i + k) % kSamples];
        shifts << s;
    }
    for (auto _ : state) {
        const std::unique_ptr<stages::MatchPlan> plan = matcher().plan(v, {});
        for (const QPolygonF &s : shifts)
            benchmark::DoNotOptimize(plan->cost(s, 0.7, 1.0));
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * kSamples);
}
BENCHMARK(BM_MatchCandidateAllShifts)->Unit(benchmark::kMillisecond);

/// The reference issue 16 measures a one-letter re-match against (BM_RematchOneLetter in
/// bench_pack): OpenCV's shape context distance between two 100-point contours, with its
/// defaults (shape contexts, Hungarian matching, a thin plate spline, 3 iterations).
void BM_OpenCVShapeContextDistance(benchmark::State &state)
{
    const QPolygonF v = glyphPoints(kSamples);
    const QPolygonF w = warped(v, 2);
    std::vector<cv::Point2f> a, b;
    for (const QPointF &p : v)
        a.emplace_back(float(p.x()), float(p.y()));
    for (const QPointF &p : w)
        b.emplace_back(float(p.x()), float(p.y()));
    const cv::Ptr<cv::ShapeContextDistanceExtractor> extractor = cv::createShapeContextDistanceExtractor();
    for (auto _ : state)
        benchmark::DoNotOptimize(extractor->computeDistance(a, b));
}
BENCHMARK(BM_OpenCVShapeContextDistance)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

// main(): bench_main.cpp
