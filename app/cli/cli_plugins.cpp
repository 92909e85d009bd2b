// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli.h"

#include <callipack/plugins/plugin_probe.h>
#include <callipack/plugins/plugin_registry.h>

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>


namespace callipack::cli {

int runPlugins(Context &context)
{
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"),
                                  QStringLiteral("Print a JSON array of {id, name, stage, interface, version, licence, description, static, status, path, error, parameters: [{name, type, default, min, max, choices, label, description}]}."));
    parser.addOption(json);
    QCommandLineOption probe(QStringLiteral("probe"), QStringLiteral("(internal) load every plugin, printing each path."));
    probe.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(probe);
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Lists the stage plugins found, in discovery order.")))
        return *exit;

    // A plugin whose code crashes, hangs or ends the process while it loads is found in a
    // child first and listed as disabled (issue 19, item 8; plugin_probe.h).
    if (parser.isSet(probe))
        return plugins::probeHere(context.registry);
    plugins::probeInChildren(context.registry, QCoreApplication::applicationFilePath(),
                             {QStringLiteral("plugins"), QStringLiteral("--probe")});
    context.registry.loadAll(); // loading was deferred (main.cpp): the list says what loads
    const auto &plugins = context.registry.plugins();
    QTextStream out(stdout);
    if (parser.isSet(json)) {
        QJsonArray array;
        for (const plugins::PluginInfo &p : plugins) {
            // Everything a plugin author or a front end needs to see what was found: the
            // interface it declares, its metadata and its parameters' schema (issue 17).
            QJsonArray parameters;
            for (const stages::ParameterSpec &spec : p.parameters.specs()) {
                QJsonObject q{{QStringLiteral("name"), spec.name},
                              {QStringLiteral("type"), stages::ParameterSpec::typeName(spec.type)},
                              {QStringLiteral("default"), QJsonValue::fromVariant(spec.defaultValue)}};
                if (spec.minimum.isValid())
                    q.insert(QStringLiteral("min"), QJsonValue::fromVariant(spec.minimum));
                if (spec.maximum.isValid())
                    q.insert(QStringLiteral("max"), QJsonValue::fromVariant(spec.maximum));
                if (!spec.choices.isEmpty())
                    q.insert(QStringLiteral("choices"), QJsonArray::fromStringList(spec.choices));
                if (!spec.label.isEmpty())
                    q.insert(QStringLiteral("label"), spec.label);
                if (!spec.description.isEmpty())
                    q.insert(QStringLiteral("description"), spec.description);
                parameters.append(q);
            }
            QJsonObject o{{QStringLiteral("id"), p.id},
                          {QStringLiteral("name"), p.name},
                          {QStringLiteral("stage"), p.stageName},
                          {QStringLiteral("interface"), p.iid},
                          {QStringLiteral("version"), p.version},
                          {QStringLiteral("licence"), p.licence},
                          {QStringLiteral("description"), p.description},
                          {QStringLiteral("static"), p.isStatic},
                          {QStringLiteral("status"), p.statusName()},
                          {QStringLiteral("path"), p.path},
                          {QStringLiteral("error"), p.error.isEmpty() ? QJsonValue(QJsonValue::Null) : QJsonValue(p.error)},
                          {QStringLiteral("parameters"), parameters}};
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
