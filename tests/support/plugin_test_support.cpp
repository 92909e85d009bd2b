// SPDX-License-Identifier: GPL-3.0-or-later
#include "plugin_test_support.h"

#include <callipack/plugins/plugin_info.h>

#include <QFile>

namespace callipack::testing {

QString loadBuiltPlugin(plugins::PluginRegistry &registry, const QString &directory, const QString &id)
{
    registry.discover({directory}, false);
    const plugins::PluginInfo *info = registry.info(id);
    if (!info)
        return QStringLiteral("no plugin %1 in %2").arg(id, directory);
    if (info->status != plugins::PluginInfo::Status::Loaded)
        return QStringLiteral("%1 did not load: %2").arg(id, info->error);
    return {};
}

QString schemaMatchesSource(const plugins::PluginRegistry &registry, const QString &id, const QString &jsonPath)
{
    const plugins::PluginInfo *info = registry.info(id);
    if (!info)
        return QStringLiteral("no plugin %1").arg(id);
    QFile file(jsonPath);
    if (!file.open(QIODevice::ReadOnly))
        return QStringLiteral("cannot read %1").arg(jsonPath);
    plugins::PluginInfo fromSource;
    if (!plugins::readPluginMetaDataFile(file.readAll(), &fromSource))
        return QStringLiteral("%1: %2").arg(jsonPath, fromSource.error);
    if (fromSource.id != id)
        return QStringLiteral("%1 names the plugin %2, not %3").arg(jsonPath, fromSource.id, id);
    const auto built = info->parameters.specs(), source = fromSource.parameters.specs();
    if (built.size() != source.size())
        return QStringLiteral("%1 declares %2 parameters, the built module %3").arg(jsonPath).arg(source.size()).arg(built.size());
    for (int i = 0; i < int(built.size()); ++i)
        if (!(built[i] == source[i]))
            return QStringLiteral("parameter %1 (%2) differs between %3 and the built module")
                .arg(i).arg(source[i].name, jsonPath);
    return {};
}

} // namespace callipack::testing
