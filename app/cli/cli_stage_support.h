// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the stage subcommands share (`segment`, `subdivide`, `pack` in cli_stages.cpp, `run` in
// cli_run.cpp): the plugins they need, their parameters, and calls into stage plugins.
#include "cli.h"

#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/stage_error.h>
#include <callipack/stages/subdivider.h>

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
