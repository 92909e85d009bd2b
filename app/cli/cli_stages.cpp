// SPDX-License-Identifier: GPL-3.0-or-later
// `segment`, `subdivide` and `pack`: the stage subcommands. Each first checks that the stage
// plugins it needs are loaded and exits 2 naming the missing one.
#include "cli.h"

#include <callipack/plugins/plugin_registry.h>

namespace callipack::cli {

namespace {

struct Requirement {
    plugins::Stage stage;
    QString id;
};

/// ExitUsage with the registry's explanation when one of the plugins is not loaded.
std::optional<int> requirePlugins(const Context &context, const QString &subcommand,
                                  const QVector<Requirement> &requirements)
{
    for (const Requirement &r : requirements) {
        const plugins::PluginInfo *info = context.registry.info(r.id);
        if (!info || info->status != plugins::PluginInfo::Status::Loaded || info->stage != r.stage)
            return fail(ExitUsage, subcommand + QStringLiteral(": ")
                                       + context.registry.unavailableMessage(r.stage, r.id));
    }
    return std::nullopt;
}

/// The stage drivers arrive with the issues that bring their plugins (subdivision, warping and
/// matching, segmentation); until then a build that somehow has the plugin says so plainly.
int notYetDriven(const QString &subcommand)
{
    return fail(ExitFailure, subcommand + QStringLiteral(": this version of callipack-cli cannot drive the stage yet"));
}

QCommandLineOption valueOption(const QString &name, const QString &description, const QString &valueName,
                               const QString &defaultValue = QString())
{
    return QCommandLineOption(name, description, valueName, defaultValue);
}

QString segmenterId(const QString &method)
{
    if (method == QLatin1String("lazy-snapping"))
        return QStringLiteral("segment-lazysnapping");
    if (method == QLatin1String("grabcut"))
        return QStringLiteral("segment-grabcut");
    return method; // any other segmenter plugin by id
}

} // namespace

int runSegment(Context &context)
{
    QCommandLineParser parser;
    parser.addOptions({
        valueOption(QStringLiteral("image"), QStringLiteral("The photo."), QStringLiteral("PHOTO")),
        valueOption(QStringLiteral("fg-strokes"), QStringLiteral("Foreground strokes: non-zero pixels are marked."), QStringLiteral("FG.png")),
        valueOption(QStringLiteral("bg-strokes"), QStringLiteral("Background strokes: non-zero pixels are marked."), QStringLiteral("BG.png")),
        valueOption(QStringLiteral("method"), QStringLiteral("lazy-snapping (default), grabcut, or a segmenter plugin id."), QStringLiteral("METHOD"), QStringLiteral("lazy-snapping")),
        valueOption(QStringLiteral("blur"), QStringLiteral("Gaussian blur sigma in pixels."), QStringLiteral("SIGMA")),
        valueOption(QStringLiteral("threshold"), QStringLiteral("Threshold 0-255."), QStringLiteral("T")),
        valueOption(QStringLiteral("param"), QStringLiteral("A plugin parameter (repeatable)."), QStringLiteral("name=value")),
        valueOption(QStringLiteral("out"), QStringLiteral("The container mask to write (PNG, black object on white)."), QStringLiteral("MASK.png")),
        valueOption(QStringLiteral("project"), QStringLiteral("Also write a project file."), QStringLiteral("P.callipack")),
    });
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Extracts a container from a photo and strokes (§3.1).")))
        return *exit;
    if (auto exit = requirePlugins(context, QStringLiteral("segment"),
                                   {{plugins::Stage::Segmenter, segmenterId(parser.value(QStringLiteral("method")))}}))
        return *exit;
    return notYetDriven(QStringLiteral("segment"));
}

int runSubdivide(Context &context)
{
    QCommandLineParser parser;
    parser.addOptions({
        valueOption(QStringLiteral("container"), QStringLiteral("The container image."), QStringLiteral("IMAGE")),
        valueOption(QStringLiteral("text"), QStringLiteral("The word."), QStringLiteral("WORD")),
        valueOption(QStringLiteral("seeds"), QStringLiteral("Letter seeds (JSON)."), QStringLiteral("FILE")),
        valueOption(QStringLiteral("method"), QStringLiteral("Subdivider plugin id (default subdivide-levelset)."), QStringLiteral("ID"), QStringLiteral("subdivide-levelset")),
        valueOption(QStringLiteral("param"), QStringLiteral("A plugin parameter (repeatable)."), QStringLiteral("name=value")),
        valueOption(QStringLiteral("out"), QStringLiteral("Output (.svg or .callipack)."), QStringLiteral("FILE")),
    });
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Divides a container among the letters (§3.2).")))
        return *exit;
    if (auto exit = requirePlugins(context, QStringLiteral("subdivide"),
                                   {{plugins::Stage::Subdivider, parser.value(QStringLiteral("method"))}}))
        return *exit;
    return notYetDriven(QStringLiteral("subdivide"));
}

int runPack(Context &context)
{
    QCommandLineParser parser;
    parser.addOptions({
        valueOption(QStringLiteral("container"), QStringLiteral("The container image."), QStringLiteral("IMAGE")),
        valueOption(QStringLiteral("text"), QStringLiteral("The word."), QStringLiteral("WORD")),
        valueOption(QStringLiteral("seeds"), QStringLiteral("Letter seeds (JSON)."), QStringLiteral("FILE")),
        valueOption(QStringLiteral("style"), QStringLiteral("Rendering style plugin id for every glyph (default style-solid)."), QStringLiteral("ID"), QStringLiteral("style-solid")),
        valueOption(QStringLiteral("param"), QStringLiteral("A plugin parameter (repeatable)."), QStringLiteral("name=value")),
        valueOption(QStringLiteral("out"), QStringLiteral("Output (.svg, .pdf, .ps, .eps, .png or .callipack)."), QStringLiteral("FILE")),
    });
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Packs a word into a container: every stage in order.")))
        return *exit;
    if (auto exit = requirePlugins(context, QStringLiteral("pack"),
                                   {{plugins::Stage::Subdivider, QStringLiteral("subdivide-levelset")},
                                    {plugins::Stage::Warper, QStringLiteral("warp-meanvalue")},
                                    {plugins::Stage::Matcher, QStringLiteral("match-shapecontext")},
                                    {plugins::Stage::RenderStyle, parser.value(QStringLiteral("style"))}}))
        return *exit;
    return notYetDriven(QStringLiteral("pack"));
}

} // namespace callipack::cli
