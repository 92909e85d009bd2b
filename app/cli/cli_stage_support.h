// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the stage subcommands share (`segment`, `subdivide`, `pack` in cli_stages.cpp, `run` in
// cli_run.cpp): the plugins they need, their parameters, and calls into stage plugins.
#include "cli.h"

#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/stage_error.h>
#include <callipack/stages/subdivider.h>

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QImage>
#include <QMap>
#include <QVariantMap>

#include <exception>
#include <optional>

namespace callipack::cli {

struct Requirement {
    plugins::Stage stage;
    QString id;
};

/// ExitUsage with the registry's explanation when one of the plugins is not loaded.
std::optional<int> requirePlugins(const Context &context, const QString &subcommand,
                                  const QVector<Requirement> &requirements);

/// True when the registry offers a plugin of that id and stage (its metadata is valid), without
/// loading it (main.cpp defers loading until a plugin is used).
inline bool offered(const plugins::PluginRegistry &registry, const QString &id, plugins::Stage stage)
{
    const plugins::PluginInfo *info = registry.info(id);
    return info && info->status == plugins::PluginInfo::Status::Loaded && info->stage == stage;
}

/// The plugin's parameters: its schema's defaults overridden by the values given for it.
std::optional<QVariantMap> resolveParameters(const Context &context, const QString &pluginId,
                                             const QMap<QString, QVariantMap> &given, QString *error);

/// Refuses `--param` values for plugins the subcommand does not run.
bool onlyKnownPlugins(const QMap<QString, QVariantMap> &given, const QStringList &plugins, QString *error);

/// Prints each note on stderr as "callipack-cli: note: …".
void printNotes(const QStringList &notes);

/// §3.2 on a project whose container and letters are set: places the letters when `place`,
/// subdivides with the plugin's "iterations", and stores the relaxed seeds and the subregions.
stages::SubdivisionResult subdivideProject(model::ProjectData &data, const QVector<QPainterPath> &shapes,
                                           const stages::Subdivider &subdivider, const QVariantMap &parameters,
                                           bool place, stages::Progress &progress);

/// The options that give a container image and the letters' seeds: `subdivide`'s and `pack`'s.
struct ContainerOptions {
    QCommandLineOption container{QStringLiteral("container"), QStringLiteral("The container image (any polarity; see --inside)."), QStringLiteral("IMAGE")};
    QCommandLineOption inside{QStringLiteral("inside"), QStringLiteral("Which side is inside: auto (default), dark, light, alpha."), QStringLiteral("MODE"), QStringLiteral("auto")};
    QCommandLineOption seeds{QStringLiteral("seeds"), QStringLiteral("Letter seeds (JSON, one per letter); placed automatically in reading order when absent."), QStringLiteral("FILE")};
};

/// The segmenter plugin for a `--method` value: lazy-snapping, grabcut, or any plugin id.
QString segmenterId(const QString &method);

/// The options that give a container from a photo and strokes: `segment`'s, and `pack`'s in
/// place of --container.
struct PhotoOptions {
    QCommandLineOption image{QStringLiteral("image"), QStringLiteral("The photo."), QStringLiteral("PHOTO")};
    QCommandLineOption foreground{QStringLiteral("fg-strokes"), QStringLiteral("Foreground strokes, an image of the photo's size: non-zero pixels are marked."), QStringLiteral("FG.png")};
    QCommandLineOption background{QStringLiteral("bg-strokes"), QStringLiteral("Background strokes, an image of the photo's size: non-zero pixels are marked."), QStringLiteral("BG.png")};
    QCommandLineOption method{QStringLiteral("method"), QStringLiteral("lazy-snapping (default), grabcut, or a segmenter plugin id."), QStringLiteral("METHOD"), QStringLiteral("lazy-snapping")};
    QCommandLineOption blur{QStringLiteral("blur"), QStringLiteral("Gaussian blur of the object, sigma in pixels, 0-100 (default 2)."), QStringLiteral("SIGMA"), QString::number(model::ContainerSettings().blurSigma)};
    QCommandLineOption threshold{QStringLiteral("threshold"), QStringLiteral("Inside where the blurred mask (silhouette) or the blurred object's darkness, 255 minus its grey (brightness), is at least T, 1-255 (default 128 for a silhouette, %1 for brightness; lower grows the shape).").arg(model::defaultContainerThreshold(model::ContainerMode::Brightness)), QStringLiteral("T")};
    QCommandLineOption mode{QStringLiteral("container-mode"), QStringLiteral("silhouette (the blurred mask; the default) or brightness (the blurred object thresholded by brightness as in §3.1, Fig. 3: interior detail lighter than the threshold becomes holes)."), QStringLiteral("MODE"), QStringLiteral("silhouette")};

    QCommandLineOption mask{QStringLiteral("mask"), QStringLiteral("The object's mask, an image of the photo's size, in place of strokes and a segmenter (a matte made elsewhere, of any polarity, as a container image)."), QStringLiteral("MASK.png")};
    void addTo(QCommandLineParser &parser) const { parser.addOptions({image, foreground, background, mask, method, blur, threshold, mode}); }
    /// Either both stroke images or a mask, not both.
    bool hasObject(const QCommandLineParser &parser) const
    {
        const bool strokes = parser.isSet(foreground) && parser.isSet(background);
        return parser.isSet(mask) ? !parser.isSet(foreground) && !parser.isSet(background) : strokes;
    }
};

/// A stroke image as a Grayscale8 mask: 255 where any colour channel of an opaque pixel is
/// non-zero. Refuses images of another size than the photo's.
std::optional<QImage> readStrokes(const QString &fileName, const QSize &photoSize, const char *what, QString *error);

/// §3.1 from the command line: reads the photo and strokes, runs the segmenter and derives the
/// container (blur, threshold) into data (photo, object mask, settings, container; the strokes
/// stay images and are not stored). nullopt on success, else the exit code, the error printed.
std::optional<int> segmentPhoto(const Context &context, const QCommandLineParser &parser, const PhotoOptions &options,
                                const QString &method, const QVariantMap &parameters, const QString &subcommand,
                                model::ProjectData &data);

/// Runs a stage call, turning the exceptions a plugin may throw into an error message.
template <typename F>
bool guarded(const QString &what, QString *error, F &&f)
{
    try {
        f();
        return true;
    } catch (const stages::StageError &e) {
        *error = what + QStringLiteral(": ") + e.message();
    } catch (const stages::Canceled &) {
        *error = what + QStringLiteral(": canceled");
    } catch (const std::exception &e) {
        *error = what + QStringLiteral(": ") + QString::fromLocal8Bit(e.what());
    } catch (...) {
        *error = what + QStringLiteral(": unknown error");
    }
    return false;
}

} // namespace callipack::cli
