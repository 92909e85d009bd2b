// SPDX-License-Identifier: GPL-3.0-or-later
// §3.1 segmentation through the built modules: time per photo of segment-grabcut and
// segment-lazysnapping on the GrabCut database photos with their sparse scribbles
// (tests/data/segmentation), and on one photo scaled to 24 megapixels (6000×4000).
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/progress.h>
#include <callipack/stages/segmenter.h>

#include <benchmark/benchmark.h>

#include <string>

#include <QCoreApplication>
#include <QImage>

namespace {

callipack::plugins::PluginRegistry &registry()
{
    static callipack::plugins::PluginRegistry r;
    static bool discovered = false;
    if (!discovered) {
        r.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
        discovered = true;
    }
    return r;
}

callipack::stages::SegmentationInput input(const char *name, double scale = 1.0)
{
    const QString root = QStringLiteral(CALLIPACK_TEST_DATA "/segmentation/");
    callipack::stages::SegmentationInput in;
    in.photo = QImage(root + QStringLiteral("images/%1.png").arg(QLatin1String(name))).convertToFormat(QImage::Format_RGB32);
    const QImage s = QImage(root + QStringLiteral("scribbles/%1.png").arg(QLatin1String(name))).convertToFormat(QImage::Format_RGB32);
    in.foreground = QImage(s.size(), QImage::Format_Grayscale8);
    in.background = QImage(s.size(), QImage::Format_Grayscale8);
    for (int y = 0; y < s.height(); ++y)
        for (int x = 0; x < s.width(); ++x) {
            const QRgb c = s.pixel(x, y) & 0xffffff;
            in.foreground.scanLine(y)[x] = c == 0xffffcf ? 255 : 0;
            in.background.scanLine(y)[x] = c == 0xdb0000 ? 255 : 0;
        }
    if (scale != 1.0) {
        const QSize size(6000, 4000);
        in.photo = in.photo.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
        in.foreground = in.foreground.scaled(size);
        in.background = in.background.scaled(size);
    }
    return in;
}

void segment(benchmark::State &state, const char *plugin, const char *photo, double scale)
{
    callipack::stages::Segmenter *segmenter = registry().segmenter(QString::fromLatin1(plugin));
    if (!segmenter) {
        state.SkipWithError("plugin not loaded");
        return;
    }
    QString error;
    const QVariantMap parameters = *registry().info(QString::fromLatin1(plugin))->parameters.resolve({}, &error);
    const callipack::stages::SegmentationInput in = input(photo, scale);
    callipack::stages::SimpleProgress progress;
    for (auto _ : state)
        benchmark::DoNotOptimize(segmenter->segment(in, parameters, progress));
    state.counters["megapixels"] = double(in.photo.width()) * in.photo.height() / 1e6;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv); // plugin loading
    for (const char *plugin : {"segment-grabcut", "segment-lazysnapping"}) {
        for (const char *photo : {"21077", "banana1", "book", "ceramic", "flower", "llama", "person1", "sheep"})
            benchmark::RegisterBenchmark((std::string(plugin) + "/" + photo).c_str(), segment, plugin, photo, 1.0)
                ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark((std::string(plugin) + "/llama-24MP").c_str(), segment, plugin, "llama", 2.0)
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    return 0;
}
