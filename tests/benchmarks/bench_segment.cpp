// SPDX-License-Identifier: GPL-3.0-or-later
// §3.1 segmentation through the built modules: time per photo of segment-grabcut and
// segment-lazysnapping on the GrabCut database photos with their sparse scribbles
// (tests/data/segmentation), and on one photo scaled to 24 megapixels (6000×4000); and §3.1's
// last step, the container from the object, as a silhouette and by brightness on a 2 MP photo
// (what the editor computes on each change of σ or the threshold).
#include <callipack/io/container_image.h>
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

/// The container from a 2 MP photo (1732×1155, llama scaled) and an elliptical object mask.
void container(benchmark::State &state, callipack::model::ContainerMode mode)
{
    const QSize size(1732, 1155);
    const QImage photo = input("llama").photo.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    QImage mask(size, QImage::Format_Grayscale8);
    mask.fill(0);
    for (int y = 0; y < size.height(); ++y)
        for (int x = 0; x < size.width(); ++x) {
            const double u = (x - 866.0) / 700.0, v = (y - 577.0) / 480.0;
            if (u * u + v * v <= 1.0)
                mask.scanLine(y)[x] = 255;
        }
    callipack::model::ContainerSettings settings;
    settings.mode = mode;
    settings.threshold = callipack::model::defaultContainerThreshold(mode);
    settings.blurSigma = double(state.range(0));
    for (auto _ : state)
        benchmark::DoNotOptimize(callipack::io::containerFromObject(photo, mask, settings));
    state.counters["megapixels"] = double(size.width()) * size.height() / 1e6;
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
    benchmark::RegisterBenchmark("container/silhouette-2MP", container, callipack::model::ContainerMode::Silhouette)
        ->Arg(2)->Arg(8)->Arg(32)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("container/brightness-2MP", container, callipack::model::ContainerMode::Brightness)
        ->Arg(2)->Arg(8)->Arg(32)->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    return 0;
}
