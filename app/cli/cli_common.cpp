// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli.h"

#include <QTextStream>

#include <cstdio>

namespace callipack::cli {

int fail(int code, const QString &message)
{
    QTextStream(stderr) << "callipack-cli: " << message << '\n';
    return code;
}

std::optional<int> parseOrExit(QCommandLineParser &parser, const Context &context,
                               const QString &description, int minPositional, int maxPositional)
{
    parser.setApplicationDescription(description);
    const QCommandLineOption help = parser.addHelpOption();
    if (!parser.parse(context.arguments))
        return fail(ExitUsage, parser.errorText() + QStringLiteral(" (see --help)"));
    if (parser.isSet(help)) {
        QTextStream(stdout) << parser.helpText();
        return ExitOk;
    }
    const int n = int(parser.positionalArguments().size());
    if (n < minPositional)
        return fail(ExitUsage, QStringLiteral("missing argument (see --help)"));
    if (n > maxPositional)
        return fail(ExitUsage, QStringLiteral("unexpected argument '%1' (see --help)")
                                   .arg(parser.positionalArguments().at(maxPositional)));
    return std::nullopt;
}

std::optional<QMap<QString, QVariantMap>> parseParams(const QStringList &params,
                                                      const QString &defaultPlugin, QString *error)
{
    QMap<QString, QVariantMap> out;
    for (const QString &p : params) {
        const qsizetype eq = p.indexOf(QLatin1Char('='));
        if (eq <= 0) {
            *error = QStringLiteral("--param '%1': expected name=value").arg(p);
            return std::nullopt;
        }
        const QString name = p.left(eq);
        const QString value = p.mid(eq + 1);
        const qsizetype dot = name.indexOf(QLatin1Char('.'));
        QString plugin = defaultPlugin;
        QString key = name;
        if (dot > 0) {
            plugin = name.left(dot);
            key = name.mid(dot + 1);
        } else if (plugin.isEmpty()) {
            *error = QStringLiteral("--param '%1': name the plugin as <plugin-id>.%2").arg(p, name);
            return std::nullopt;
        }
        if (key.isEmpty()) {
            *error = QStringLiteral("--param '%1': empty parameter name").arg(p);
            return std::nullopt;
        }
        out[plugin].insert(key, value);
    }
    return out;
}

} // namespace callipack::cli
