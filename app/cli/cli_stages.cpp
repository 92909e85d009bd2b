// SPDX-License-Identifier: GPL-3.0-or-later
// `segment` and `subdivide`, and what the stage subcommands share (cli_stage_support.h); `pack`
// is cli_pack.cpp. Each first checks that the stage plugins it needs are loaded and exits 2
// naming the missing one.
#include "cli.h"
#include "cli_stage_support.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/stages/subdivision_run.h>
#include <callipack/io/container_image.h>
#include <callipack/io/image_io.h>
#include <callipack/io/project_file.h>
#include <callipack/io/seeds_file.h>
#include <callipack/io/svg_writer.h>
#include <callipack/plugins/plugin_registry.h>

#include <QFileInfo>
#include <algorithm>
#include <QTextStream>


namespace callipack::cli {

/// ExitUsage with the registry's explanation when one of the plugins is not loaded.
std::optional<int> requirePlugins(const Context &context, const QString &subcommand,
                                  const QVector<Requirement> &requirements)
{
    for (const Requirement &r : requirements) {
        context.registry.ensureLoaded(r.id); // deferred until now (main.cpp)
        const plugins::PluginInfo *info = context.registry.info(r.id);
        if (!info || info->status != plugins::PluginInfo::Status::Loaded || info->stage != r.stage)
            return fail(ExitUsage, subcommand + QStringLiteral(": ")
                                       + context.registry.unavailableMessage(r.stage, r.id));
    }
    return std::nullopt;
}

QString segmenterId(const QString &method)
{
    if (method == QLatin1String("lazy-snapping"))
        return QStringLiteral("segment-lazysnapping");
    if (method == QLatin1String("grabcut"))
        return QStringLiteral("segment-grabcut");
    return method; // any other segmenter plugin by id
}

/// The plugin's parameters: its schema's defaults overridden by `--param` values given for it.
std::optional<QVariantMap> resolveParameters(const Context &context, const QString &pluginId,
                                             const QMap<QString, QVariantMap> &given, QString *error)
{
    const plugins::PluginInfo *info = context.registry.info(pluginId);
    QString message;
    const std::optional<QVariantMap> values = info->parameters.resolve(given.value(pluginId), &message);
    if (!values)
        *error = QStringLiteral("--param for %1: %2").arg(pluginId, message);
    return values;
}

/// Refuses `--param` values for plugins the subcommand does not run.
bool onlyKnownPlugins(const QMap<QString, QVariantMap> &given, const QStringList &plugins, QString *error)
{
    for (auto it = given.constBegin(); it != given.constEnd(); ++it) {
        if (!plugins.contains(it.key())) {
            *error = QStringLiteral("--param names the plugin '%1', which this subcommand does not use (it uses %2)")
                         .arg(it.key(), plugins.join(QStringLiteral(", ")));
            return false;
        }
    }
    return true;
}

void printNotes(const QStringList &notes)
{
    for (const QString &note : notes)
        QTextStream(stderr) << "callipack-cli: note: " << note << '\n';
}

/// §3.2 on a project whose container and letters are set: places the letters when `place`,
/// subdivides with the plugin's "iterations", and stores the relaxed seeds and the subregions.
stages::SubdivisionResult subdivideProject(model::ProjectData &data, const QVector<QPainterPath> &shapes,
                                           const stages::Subdivider &subdivider, const QVariantMap &parameters,
                                           bool place, stages::Progress &progress)
{
    QStringList notes;
    if (place)
        notes = stages::placeLettersInto(data, shapes, subdivider, parameters, progress).notes;
    stages::SubdivisionResult result = stages::subdivideInto(
        data, shapes, subdivider, parameters, parameters.value(QStringLiteral("iterations"), 0).toInt(), progress);
    result.notes = notes + result.notes;
    return result;
}

std::optional<QImage> readStrokes(const QString &fileName, const QSize &photoSize, const char *what, QString *error)
{
    std::optional<QImage> image;
    withQuietDecoders([&] { image = io::readImage(fileName, error); });
    if (!image)
        return std::nullopt;
    if (image->size() != photoSize) {
        *error = QStringLiteral("%1: the %2 strokes are %3×%4 pixels but the photo is %5×%6")
                     .arg(fileName, QLatin1String(what)).arg(image->width()).arg(image->height())
                     .arg(photoSize.width()).arg(photoSize.height());
        return std::nullopt;
    }
    // Marked: opaque enough and not black. Converted a strip of rows at a time, so a 24-megapixel
    // stroke image costs no 96 MB ARGB copy (issue 16).
    QImage mask(image->size(), QImage::Format_Grayscale8);
    constexpr int stripRows = 64;
    for (int y0 = 0; y0 < image->height(); y0 += stripRows) {
        const int rows = std::min(stripRows, image->height() - y0);
        const QImage argb = image->copy(0, y0, image->width(), rows).convertToFormat(QImage::Format_ARGB32);
        for (int y = 0; y < rows; ++y) {
            const QRgb *src = reinterpret_cast<const QRgb *>(argb.constScanLine(y));
            uchar *dst = mask.scanLine(y0 + y);
            for (int x = 0; x < argb.width(); ++x)
                dst[x] = (qAlpha(src[x]) >= 128 && (src[x] & 0xffffff) != 0) ? 255 : 0;
        }
    }
    return mask;
}

std::optional<int> segmentPhoto(const Context &context, const QCommandLineParser &parser, const PhotoOptions &options,
                                const QString &method, const QVariantMap &parameters, const QString &subcommand,
                                model::ProjectData &data)
{
    bool ok = false;
    const double sigma = parser.value(options.blur).toDouble(&ok);
    if (!ok || !std::isfinite(sigma) || sigma < 0.0 || sigma > 100.0)
        return fail(ExitUsage, subcommand + QStringLiteral(": --blur must be a number in [0, 100]"));
    const QString modeName = parser.value(options.mode);
    if (modeName != QLatin1String("silhouette") && modeName != QLatin1String("brightness"))
        return fail(ExitUsage, subcommand + QStringLiteral(": --container-mode must be silhouette or brightness"));
    const model::ContainerMode mode = modeName == QLatin1String("brightness") ? model::ContainerMode::Brightness : model::ContainerMode::Silhouette;
    const int threshold = parser.isSet(options.threshold) ? parser.value(options.threshold).toInt(&ok) : model::defaultContainerThreshold(mode);
    if ((parser.isSet(options.threshold) && !ok) || threshold < 1 || threshold > 255)
        return fail(ExitUsage, subcommand + QStringLiteral(": --threshold must be an integer in [1, 255]"));
    QString error;
    std::optional<QImage> photo;
    withQuietDecoders([&] { photo = io::readImage(parser.value(options.image), &error); });
    if (!photo)
        return fail(ExitFailure, subcommand + QStringLiteral(": ") + error);
    stages::SegmentationInput input;
    input.photo = model::normalizedPhoto(*photo);
    QImage object;
    if (parser.isSet(options.mask)) {
        // A matte made elsewhere: its inside, as a container image's (black on white), inverted
        // into the object mask (255 = object).
        const std::optional<QImage> mask = readContainer(parser.value(options.mask), QStringLiteral("auto"), &error);
        if (!mask)
            return fail(ExitFailure, subcommand + QStringLiteral(": ") + error);
        if (mask->size() != input.photo.size())
            return fail(ExitFailure, QStringLiteral("%1: %2: the mask is %3×%4 pixels but the photo is %5×%6")
                                         .arg(subcommand, parser.value(options.mask)).arg(mask->width()).arg(mask->height())
                                         .arg(input.photo.width()).arg(input.photo.height()));
        object = mask->convertToFormat(QImage::Format_Grayscale8);
        object.invertPixels();
    } else {
        const std::optional<QImage> fg = readStrokes(parser.value(options.foreground), input.photo.size(), "foreground", &error);
        if (!fg)
            return fail(ExitFailure, subcommand + QStringLiteral(": ") + error);
        const std::optional<QImage> bg = readStrokes(parser.value(options.background), input.photo.size(), "background", &error);
        if (!bg)
            return fail(ExitFailure, subcommand + QStringLiteral(": ") + error);
        input.foreground = *fg;
        input.background = *bg;
        stages::SimpleProgress progress;
        if (!guarded(subcommand, &error, // the plugin names itself in its messages
                     [&] { object = context.registry.segmenter(method)->segment(input, parameters, progress); }))
            return fail(ExitFailure, error);
        if (object.size() != input.photo.size())
            return fail(ExitFailure, QStringLiteral("%1: %2 returned a mask of the wrong size").arg(subcommand, method));
    }
    data.sourceImage = input.photo;
    data.objectMask = object.convertToFormat(QImage::Format_Grayscale8);
    data.containerSettings.blurSigma = sigma;
    data.containerSettings.threshold = threshold;
    data.containerSettings.mode = mode;
    data.container = io::containerFromObject(data.sourceImage, data.objectMask, data.containerSettings);
    if (io::insidePixelCount(data.container) == 0)
        return fail(ExitFailure, QStringLiteral("%1: the container is empty (the object vanishes at --container-mode %2 --blur %3 --threshold %4)")
                                     .arg(subcommand, modeName).arg(sigma).arg(threshold));
    return std::nullopt;
}

int runSegment(Context &context)
{
    QCommandLineParser parser;
    const PhotoOptions photo;
    photo.addTo(parser);
    const QCommandLineOption paramOpt(QStringLiteral("param"), QStringLiteral("A segmenter parameter, name=value (repeatable); see `callipack-cli plugins`."), QStringLiteral("name=value"));
    const QCommandLineOption outOpt(QStringLiteral("out"), QStringLiteral("The container mask to write (8-bit PNG, black object on white)."), QStringLiteral("MASK.png"));
    const QCommandLineOption projectOpt(QStringLiteral("project"), QStringLiteral("Also write a project with the photo, object mask, container settings and container."), QStringLiteral("P.callipack"));
    parser.addOptions({paramOpt, outOpt, projectOpt});
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Extracts a container from a photo and strokes (§3.1).")))
        return *exit;
    if (auto exit = refuseClashingOutputs(parser, {QStringLiteral("out"), QStringLiteral("project")}, QStringLiteral("segment")))
        return *exit;
    const QString method = segmenterId(parser.value(photo.method));
    if (auto exit = requirePlugins(context, QStringLiteral("segment"), {{plugins::Stage::Segmenter, method}}))
        return *exit;
    if (!parser.isSet(photo.image) || !photo.hasObject(parser) || !parser.isSet(outOpt))
        return fail(ExitUsage, QStringLiteral("segment: --image, --fg-strokes and --bg-strokes (or --mask), and --out are required"));
    QString error;
    const std::optional<QMap<QString, QVariantMap>> given = parseParams(parser.values(paramOpt), method, &error);
    if (!given)
        return fail(ExitUsage, QStringLiteral("segment: ") + error);
    if (!onlyKnownPlugins(*given, {method}, &error))
        return fail(ExitUsage, QStringLiteral("segment: ") + error);
    const std::optional<QVariantMap> parameters = resolveParameters(context, method, *given, &error);
    if (!parameters)
        return fail(ExitUsage, QStringLiteral("segment: ") + error);
    model::ProjectData data;
    if (!given->value(method).isEmpty())
        data.stageParameters.insert(method, given->value(method));
    if (const std::optional<int> exit = segmentPhoto(context, parser, photo, method, *parameters,
                                                     QStringLiteral("segment"), data))
        return *exit;
    // Everything is computed; every output is written, or none (issue 19, item 7).
    const std::optional<QByteArray> mask = io::encodeImage(data.container, parser.value(outOpt), &error);
    if (!mask)
        return fail(ExitFailure, error);
    io::OutputBatch outputs;
    if (parser.isSet(projectOpt))
        outputs.add(parser.value(projectOpt), io::serializeProject(data));
    outputs.add(parser.value(outOpt), *mask);
    return commitOutputs(outputs, parser.value(outOpt));
}

int runSubdivide(Context &context)
{
    QCommandLineParser parser;
    const ContainerOptions containerOpts;
    const QCommandLineOption &containerOpt = containerOpts.container, &insideOpt = containerOpts.inside,
                             &seedsOpt = containerOpts.seeds;
    const TextOptions textOpts;
    const QCommandLineOption methodOpt(QStringLiteral("method"), QStringLiteral("Subdivider plugin id (default subdivide-levelset)."), QStringLiteral("ID"), QStringLiteral("subdivide-levelset"));
    const QCommandLineOption paramOpt(QStringLiteral("param"), QStringLiteral("A subdivider parameter, name=value (repeatable); see `callipack-cli plugins`."), QStringLiteral("name=value"));
    const QCommandLineOption outOpt(QStringLiteral("out"), QStringLiteral("The subregions as SVG (viewBox = the container's pixels)."), QStringLiteral("regions.svg"));
    const QCommandLineOption labelsOpt(QStringLiteral("labels"), QStringLiteral("Also write the label image: 16-bit PNG, 0 = no letter, i + 1 = letter i."), QStringLiteral("labels.png"));
    const QCommandLineOption projectOpt(QStringLiteral("project"), QStringLiteral("Also write a project with the container, letters and subregions."), QStringLiteral("P.callipack"));
    const QCommandLineOption seedsOutOpt(QStringLiteral("seeds-out"), QStringLiteral("Also write the final seeds (JSON)."), QStringLiteral("FILE"));
    const QCommandLineOption constraintsOpt(QStringLiteral("constraints"),
                                            QStringLiteral("Forced-cluster and exclusion curves and word regions: [{\"kind\": \"forced-cluster\"|\"exclusion\", \"points\": [x0, y0, …]} or {\"kind\": \"words\", \"words\": [i, …], \"points\": […]}, …]."),
                                            QStringLiteral("FILE"));
    parser.addOptions({containerOpt, insideOpt, textOpts.text, textOpts.file, textOpts.columns, textOpts.shape, seedsOpt, methodOpt, paramOpt, outOpt, labelsOpt, projectOpt, seedsOutOpt, constraintsOpt});
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Divides a container among the letters of a text (§3.2).")))
        return *exit;
    if (auto exit = refuseClashingOutputs(parser, {QStringLiteral("out"), QStringLiteral("project"), QStringLiteral("labels"), QStringLiteral("seeds-out")}, QStringLiteral("subdivide")))
        return *exit;
    const QString method = parser.value(methodOpt);
    if (auto exit = requirePlugins(context, QStringLiteral("subdivide"), {{plugins::Stage::Subdivider, method}}))
        return *exit;
    if (!parser.isSet(containerOpt) || !textOpts.isSet(parser) || !parser.isSet(outOpt))
        return fail(ExitUsage, QStringLiteral("subdivide: --container, --text (or --text-file) and --out are required"));
    if (QFileInfo(parser.value(outOpt)).suffix().toLower() != QLatin1String("svg"))
        return fail(ExitUsage, QStringLiteral("subdivide: --out must end in .svg"));
    if (!io::insideModeFromString(parser.value(insideOpt)))
        return fail(ExitUsage, QStringLiteral("subdivide: --inside must be auto, dark, light or alpha"));

    QString error;
    const std::optional<QMap<QString, QVariantMap>> given = parseParams(parser.values(paramOpt), method, &error);
    if (!given || !onlyKnownPlugins(*given, {method}, &error))
        return fail(ExitUsage, error);
    const std::optional<QVariantMap> parameters = resolveParameters(context, method, *given, &error);
    if (!parameters)
        return fail(ExitUsage, error);

    model::ProjectData data;
    const std::optional<QImage> container = readContainer(parser.value(containerOpt), parser.value(insideOpt), &error);
    if (!container)
        return fail(ExitFailure, error);
    data.container = *container;
    if (!applyTextSettings(parser, textOpts, data, &error))
        return fail(ExitUsage, QStringLiteral("subdivide: ") + error);
    geometry::GlyphProvider glyphs;
    bool usage = false;
    const std::optional<QString> text = readText(parser, textOpts, &error, &usage);
    if (!text)
        return fail(usage ? ExitUsage : ExitFailure, QStringLiteral("subdivide: ") + error);
    std::optional<QVector<model::Letter>> letters = lettersForWord(*text, data.typefaces, glyphs, &error, parser.values(textOpts.shape));
    if (!letters)
        return fail(ExitFailure, error);
    data.letters = *letters;
    if (parser.isSet(seedsOpt) && !applySeedsFile(parser.value(seedsOpt), data.letters, &error))
        return fail(ExitFailure, error);
    if (parser.isSet(constraintsOpt) && !applyConstraintsFile(parser.value(constraintsOpt), data, &error))
        return fail(ExitFailure, error);
    const std::optional<QVector<QPainterPath>> shapes = geometry::letterShapes(data, glyphs, &error);
    if (!shapes)
        return fail(ExitFailure, error);

    stages::SimpleProgress progress;
    stages::SubdivisionResult result;
    if (!guarded(QStringLiteral("subdivide"), &error, [&] {
            result = subdivideProject(data, *shapes, *context.registry.subdivider(method), *parameters,
                                      !parser.isSet(seedsOpt), progress);
        }))
        return fail(ExitFailure, error);
    printNotes(result.notes);

    // Everything is computed; every output is written, or none (issue 19, item 7).
    io::OutputBatch outputs;
    if (parser.isSet(labelsOpt)) {
        const std::optional<QByteArray> labels = io::encodeImage(result.labels, parser.value(labelsOpt), &error);
        if (!labels)
            return fail(ExitFailure, error);
        outputs.add(parser.value(labelsOpt), *labels);
    }
    if (parser.isSet(seedsOutOpt)) {
        QVector<model::Seed> seeds;
        for (const model::Letter &l : data.letters)
            seeds.append(l.seed);
        outputs.add(parser.value(seedsOutOpt), io::serializeSeeds(seeds));
    }
    if (parser.isSet(projectOpt))
        outputs.add(parser.value(projectOpt), io::serializeProject(data));
    io::SvgOptions options;
    options.layers = {true, true, true};
    io::Drawing drawing;
    if (context.registry.renderStyle(QStringLiteral("style-solid"))) {
        const std::optional<io::Drawing> built = io::buildDrawing(data, context.registry, glyphs, &error);
        if (!built)
            return fail(ExitFailure, error);
        drawing = *built;
    } else { // the letters are a courtesy; the subregions are the result
        drawing.size = data.container.size();
        drawing.container = data.container;
        for (const model::Subregion &s : data.subregions)
            drawing.subregions.append({s.letter, data.letters[s.letter].character, s.path});
        options.layers.glyphs = false;
    }
    outputs.add(parser.value(outOpt), io::svgDocument(drawing, options));
    return commitOutputs(outputs, parser.value(outOpt));
}

} // namespace callipack::cli
