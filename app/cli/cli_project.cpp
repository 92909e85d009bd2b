// SPDX-License-Identifier: GPL-3.0-or-later
// `new` and `render`.
#include "cli.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/io/container_image.h>
#include <callipack/io/drawing.h>
#include <callipack/io/export.h>
#include <callipack/io/image_io.h>
#include <callipack/io/project_file.h>
#include <callipack/io/seeds_file.h>
#include <callipack/io/svg_writer.h>
#include <callipack/plugins/plugin_registry.h>

#include <QFile>
#include <QFileInfo>
#include <QTextStream>

namespace callipack::cli {

using namespace callipack::model;

int runNew(Context &context)
{
    QCommandLineParser parser;
    const QCommandLineOption containerOpt(QStringLiteral("container"),
                                          QStringLiteral("Container image (any format; see --inside)."), QStringLiteral("IMAGE"));
    const QCommandLineOption photoOpt(QStringLiteral("photo"), QStringLiteral("Photo to extract the container from later."), QStringLiteral("IMAGE"));
    const QCommandLineOption insideOpt(QStringLiteral("inside"),
                                       QStringLiteral("Which side of the container image is inside: auto (default), dark, light, alpha."),
                                       QStringLiteral("MODE"), QStringLiteral("auto"));
    const TextOptions textOpts;
    const QCommandLineOption seedsOpt(QStringLiteral("seeds"),
                                      QStringLiteral("Letter seeds: [{\"x\":…,\"y\":…,\"angle\":degrees,\"scale\":…}, …], one per letter."),
                                      QStringLiteral("FILE"));
    const QCommandLineOption outOpt(QStringLiteral("out"), QStringLiteral("The project file to write (.callipack)."), QStringLiteral("FILE"));
    parser.addOptions({containerOpt, photoOpt, insideOpt, textOpts.text, textOpts.file, textOpts.casePolicy, textOpts.columns, textOpts.shape, seedsOpt, outOpt});
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Makes a project from a container or photo and a text.")))
        return *exit;
    if (auto exit = refuseClashingOutputs(parser, {QStringLiteral("out")}, QStringLiteral("new")))
        return *exit;
    if (!parser.isSet(outOpt))
        return fail(ExitUsage, QStringLiteral("new: --out is required"));
    if (!parser.isSet(containerOpt) && !parser.isSet(photoOpt))
        return fail(ExitUsage, QStringLiteral("new: give --container or --photo"));
    ProjectData data;
    QString error;
    if (parser.isSet(photoOpt)) {
        std::optional<QImage> photo;
        withQuietDecoders([&] { photo = io::readImage(parser.value(photoOpt), &error); });
        if (!photo)
            return fail(ExitFailure, error);
        data.sourceImage = normalizedPhoto(*photo);
    }
    if (parser.isSet(containerOpt)) {
        if (!io::insideModeFromString(parser.value(insideOpt)))
            return fail(ExitUsage, QStringLiteral("new: --inside must be auto, dark, light or alpha"));
        const std::optional<QImage> container = readContainer(parser.value(containerOpt), parser.value(insideOpt), &error);
        if (!container)
            return fail(ExitFailure, error);
        if (!data.sourceImage.isNull() && data.sourceImage.size() != container->size())
            return fail(ExitFailure, QStringLiteral("the container is %1×%2 pixels but the photo is %3×%4")
                                         .arg(container->width()).arg(container->height())
                                         .arg(data.sourceImage.width()).arg(data.sourceImage.height()));
        data.container = *container;
    }
    geometry::GlyphProvider glyphs;
    if (!applyTextSettings(parser, textOpts, data, &error))
        return fail(ExitUsage, QStringLiteral("new: ") + error);
    if (textOpts.isSet(parser)) {
        bool usage = false;
        const std::optional<QString> text = readText(parser, textOpts, &error, &usage);
        if (!text)
            return fail(usage ? ExitUsage : ExitFailure, QStringLiteral("new: ") + error);
        std::optional<QVector<Letter>> letters = lettersForWord(*text, data.typefaces, glyphs, &error, parser.values(textOpts.shape));
        if (!letters)
            return fail(ExitFailure, error);
        data.letters = *letters;
    }
    if (parser.isSet(seedsOpt) && !applySeedsFile(parser.value(seedsOpt), data.letters, &error))
        return fail(ExitFailure, error);
    if (!io::saveProject(data, parser.value(outOpt), &error))
        return fail(ExitFailure, error);
    QTextStream(stdout) << QFileInfo(parser.value(outOpt)).absoluteFilePath() << '\n';
    return ExitOk;
}

int runRender(Context &context)
{
    QCommandLineParser parser;
    const QCommandLineOption outOpt(QStringLiteral("out"), QStringLiteral("Output file: .svg, .pdf, .ps, .eps or .png."), QStringLiteral("FILE"));
    const QCommandLineOption layersOpt(QStringLiteral("layers"),
                                       QStringLiteral("Comma-separated layers: container, subregions, glyphs (default container,glyphs)."),
                                       QStringLiteral("LIST"), QStringLiteral("container,glyphs"));
    const QCommandLineOption backgroundOpt(QStringLiteral("background"),
                                           QStringLiteral("Background colour (#rrggbb) or 'none' (default white)."),
                                           QStringLiteral("COLOR"), QStringLiteral("#ffffff"));
    const QCommandLineOption scaleOpt(QStringLiteral("scale"), QStringLiteral("PNG pixels per container pixel (default 1; 2 doubles the resolution)."),
                                      QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption styleOpt(QStringLiteral("style"),
                                      QStringLiteral("Draw every glyph with this style plugin instead of each letter's own (the project is not changed)."),
                                      QStringLiteral("ID"));
    const QCommandLineOption paramOpt(QStringLiteral("param"),
                                      QStringLiteral("A style parameter for every letter, style.<name>=value (the --style one) or <style-id>.<name>=value (repeatable)."),
                                      QStringLiteral("style.name=value"));
    parser.addOptions({outOpt, layersOpt, backgroundOpt, scaleOpt, styleOpt, paramOpt});
    parser.addPositionalArgument(QStringLiteral("project"), QStringLiteral("The project file (.callipack)."));
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Draws a project with its glyph styles."), 1, 1))
        return *exit;
    if (auto exit = refuseClashingOutputs(parser, {QStringLiteral("out")}, QStringLiteral("render")))
        return *exit;
    if (!parser.isSet(outOpt))
        return fail(ExitUsage, QStringLiteral("render: --out is required"));
    const QString out = parser.value(outOpt);
    if (!io::isExportFileName(out))
        return fail(ExitUsage, QStringLiteral("render: --out must end in .svg, .pdf, .ps, .eps or .png"));

    io::ExportOptions options;
    QString error;
    if (!parseLayers(parser.value(layersOpt), &options.layers, &error))
        return fail(ExitUsage, QStringLiteral("render: ") + error);
    const QString background = parser.value(backgroundOpt);
    if (background == QLatin1String("none")) {
        options.background = QColor();
    } else {
        options.background = QColor::fromString(background);
        if (!options.background.isValid())
            return fail(ExitUsage, QStringLiteral("render: '%1' is not a colour").arg(background));
    }
    bool scaleOk = false;
    options.scale = parser.value(scaleOpt).toDouble(&scaleOk);
    if (!scaleOk || !(options.scale > 0.0) || options.scale > 16.0)
        return fail(ExitUsage, QStringLiteral("render: --scale must be a number in (0, 16]"));

    // --style and --param: checked before the project is read, as pack checks them.
    const QString forcedStyle = parser.value(styleOpt).trimmed();
    if (parser.isSet(styleOpt)) {
        if (!context.registry.renderStyle(forcedStyle)) // loads it (deferred: main.cpp)
            return fail(ExitUsage, QStringLiteral("render: ") + context.registry.unavailableMessage(plugins::Stage::RenderStyle, forcedStyle));
    }
    std::optional<QMap<QString, QVariantMap>> given = parseParams(parser.values(paramOpt), QString(), &error);
    if (!given)
        return fail(ExitUsage, QStringLiteral("render: ") + error);
    if (given->contains(QStringLiteral("style"))) {
        if (forcedStyle.isEmpty())
            return fail(ExitUsage, QStringLiteral("render: --param style.<name> needs --style (or name the style: <style-id>.<name>)"));
        QVariantMap &target = (*given)[forcedStyle];
        const QVariantMap values = given->take(QStringLiteral("style"));
        for (auto it = values.constBegin(); it != values.constEnd(); ++it)
            target.insert(it.key(), it.value());
    }
    for (auto it = given->constBegin(); it != given->constEnd(); ++it) {
        const plugins::PluginInfo *info = context.registry.info(it.key());
        if (!info || info->stage != plugins::Stage::RenderStyle || !context.registry.renderStyle(it.key()))
            return fail(ExitUsage, QStringLiteral("render: --param: ") + context.registry.unavailableMessage(plugins::Stage::RenderStyle, it.key()));
        QString message;
        if (!info->parameters.resolve(it.value(), &message))
            return fail(ExitUsage, QStringLiteral("render: --param for %1: %2").arg(it.key(), message));
    }

    std::optional<ProjectData> project;
    withQuietDecoders([&] { project = io::loadProject(parser.positionalArguments().first(), &error); });
    if (!project)
        return fail(ExitFailure, error);
    if (!forcedStyle.isEmpty())
        for (model::Letter &letter : project->letters)
            if (letter.style.styleId != forcedStyle) {
                letter.style.styleId = forcedStyle;
                letter.style.parameters.clear(); // another style's values mean nothing to this one
            }
    for (auto it = given->constBegin(); it != given->constEnd(); ++it) {
        QVariantMap &values = project->stageParameters[it.key()];
        for (auto v = it.value().constBegin(); v != it.value().constEnd(); ++v)
            values.insert(v.key(), v.value());
        // A letter's own value would win over the project's: the command line wins here.
        for (model::Letter &letter : project->letters)
            if (letter.style.styleId == it.key())
                for (auto v = it.value().constBegin(); v != it.value().constEnd(); ++v)
                    letter.style.parameters.remove(v.key());
    }
    // A style the project names that is not installed is the same usage error as for pack
    // (exit 2); a style that fails on a glyph is a failure (exit 1).
    QStringList styles;
    for (const model::Letter &letter : std::as_const(project->letters))
        if (!styles.contains(letter.style.styleId))
            styles << letter.style.styleId;
    for (const QString &id : std::as_const(styles))
        if (!context.registry.renderStyle(id))
            return fail(ExitUsage, QStringLiteral("render: ") + context.registry.unavailableMessage(plugins::Stage::RenderStyle, id));
    geometry::GlyphProvider glyphs;
    const std::optional<io::Drawing> drawing = io::buildDrawing(*project, context.registry, glyphs, &error);
    if (!drawing)
        return fail(ExitFailure, error);
    if (!io::exportDrawing(*drawing, out, options, &error))
        return fail(ExitFailure, error);
    QTextStream(stdout) << QFileInfo(out).absoluteFilePath() << '\n';
    return ExitOk;
}

} // namespace callipack::cli
