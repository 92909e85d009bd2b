// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/stages/parameters.h>

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <optional>

namespace callipack::plugins {

/// The five kinds of stage a plugin can provide.
enum class Stage { Segmenter, Subdivider, Warper, Matcher, RenderStyle, Judge };

/// The stage's name as written in plugin metadata: segment, subdivide, warp, match, style, judge.
CALLIPACK_CORE_EXPORT QString stageName(Stage stage);
/// The stage for a metadata name, or nullopt.
CALLIPACK_CORE_EXPORT std::optional<Stage> stageFromName(const QString &name);
/// The interface id this build of Callipack provides for a stage, e.g.
/// "org.callipack.RenderStyle/1.0".
CALLIPACK_CORE_EXPORT QString stageIid(Stage stage);
/// The interface's class name for messages: Segmenter, Subdivider, Warper, Matcher, RenderStyle,
/// Judge.
CALLIPACK_CORE_EXPORT QString stageInterfaceName(Stage stage);

/// What the registry knows about one plugin file (or static plugin), loaded or not.
struct CALLIPACK_CORE_EXPORT PluginInfo {
    enum class Status { Loaded, Error };
    QString id;
    QString name;
    QString version;
    QString licence;
    QString description;
    QString stageName;             ///< as the metadata says (may be unknown when status is Error)
    std::optional<Stage> stage;
    QString iid;
    QString path;                  ///< absolute file path, or "static:<class>" for static plugins
    bool isStatic = false;
    Status status = Status::Error;
    QString error;                 ///< why status is Error; empty when Loaded
    stages::ParameterSchema parameters;

    /// "loaded" or "error".
    QString statusName() const;
};

/// The stage whose interface an IID names, when this build provides exactly that IID; nullopt
/// with *error set for an unknown interface, or for a known one in another version ("built for
/// org.callipack.RenderStyle/2.0; this Callipack provides org.callipack.RenderStyle/1.0 …").
CALLIPACK_CORE_EXPORT std::optional<Stage> stageForIid(const QString &iid, QString *error);

/// Checks a plugin's "MetaData" object (the JSON file named in Q_PLUGIN_METADATA) and copies it
/// into info: string id ([a-z0-9-]+), name, version and stage, optional licence and description,
/// and a valid "parameters" schema. False with info->error set (e.g. `metadata: "id" is
/// missing`) when it does not fit; the fields that could be read are still copied.
CALLIPACK_CORE_EXPORT bool readPluginMetaData(const QJsonObject &metaData, PluginInfo *info);

/// readPluginMetaData() on the text of a metadata file, reporting JSON syntax errors too
/// (moc refuses those at build time; this is for tools and tests).
CALLIPACK_CORE_EXPORT bool readPluginMetaDataFile(const QByteArray &json, PluginInfo *info);

} // namespace callipack::plugins
