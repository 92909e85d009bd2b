// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli.h"

#include <callipack/plugins/plugin_registry.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

namespace callipack::cli {

int runPlugins(Context &context)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"),
                                  QStringLiteral("Print a JSON array of {id, name, stage, version, status, path, error}."));
    parser.addOption(json);
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Lists the stage plugins found, in discovery order.")))
        return *exit;

    context.registry.loadAll(); // loading was deferred (main.cpp): the list says what loads
    const auto &plugins = context.registry.plugins();
    QTextStream out(stdout);
    if (parser.isSet(json)) {
        QJsonArray array;
        for (const plugins::PluginInfo &p : plugins) {
            QJsonObject o{{QStringLiteral("id"), p.id},
                          {QStringLiteral("name"), p.name},
                          {QStringLiteral("stage"), p.stageName},
                          {QStringLiteral("version"), p.version},
                          {QStringLiteral("status"), p.statusName()},
                          {QStringLiteral("path"), p.path},
                          {QStringLiteral("error"), p.error.isEmpty() ? QJsonValue(QJsonValue::Null) : QJsonValue(p.error)}};
            array.append(o);
        }
        out << QJsonDocument(array).toJson(QJsonDocument::Indented);
    } else {
        for (const plugins::PluginInfo &p : plugins) {
            out << (p.id.isEmpty() ? QStringLiteral("?") : p.id).leftJustified(24) << ' '
                << p.stageName.leftJustified(10) << ' ' << p.version.leftJustified(8) << ' '
                << p.statusName().leftJustified(7) << ' ' << p.path << '\n';
            if (!p.error.isEmpty())
                out << "    " << p.error << '\n';
        }
        if (plugins.isEmpty())
            out << "no plugins found\n";
    }
    // The registry's warnings (e.g. a relative CALLIPACK_PLUGIN_PATH entry) reach stderr through
    // its logging category.
    return ExitOk;
}

} // namespace callipack::cli
