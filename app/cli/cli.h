// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The subcommands of callipack-cli. Each takes its own arguments (after the subcommand name)
// and returns the process exit status: 0 done, 1 bad input or a failed stage, 2 usage error or
// a missing stage plugin.
#include <QCommandLineParser>
#include <QMap>
#include <QVariantMap>
#include <QString>
#include <QStringList>

#include <optional>

namespace callipack::plugins { class PluginRegistry; }

namespace callipack::cli {

enum ExitCode { ExitOk = 0, ExitFailure = 1, ExitUsage = 2 };

/// Everything a subcommand gets: its arguments (argv[0] is "callipack-cli <name>") and the
/// plugin registry, discovered once.
struct Context {
    QStringList arguments;
    plugins::PluginRegistry &registry;
};

int runPlugins(Context &context);
int runNew(Context &context);
int runRender(Context &context);
int runSegment(Context &context);
int runSubdivide(Context &context);
int runPack(Context &context);

/// Prints "callipack-cli: message" to stderr and returns code.
int fail(int code, const QString &message);
/// Parses arguments with the subcommand's options; on --help prints help and returns ExitOk, on
/// an error prints it and returns ExitUsage; nullopt when parsing succeeded.
std::optional<int> parseOrExit(QCommandLineParser &parser, const Context &context,
                               const QString &description, int minPositional = 0,
                               int maxPositional = 0);
/// Reads `--param name=value` options into plugin-id → values, where names are
/// "<plugin-id>.<name>" or, for a single plugin, a bare name for `defaultPlugin`.
std::optional<QMap<QString, QVariantMap>> parseParams(const QStringList &params,
                                                      const QString &defaultPlugin, QString *error);

} // namespace callipack::cli
