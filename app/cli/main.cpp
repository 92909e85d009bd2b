// SPDX-License-Identifier: GPL-3.0-or-later
// callipack-cli: batch jobs on Callipack projects. `callipack-cli help` lists the subcommands.
#include "cli.h"

#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/allocator.h>

#include <QCoreApplication>
#include <QImageReader>
#include <QStandardPaths>
#include <QStringDecoder>
#include <QTextStream>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <new>
#include <vector>

namespace {

struct Subcommand {
    const char *name;
    int (*run)(callipack::cli::Context &);
    const char *summary;
};

const Subcommand subcommands[] = {
    {"plugins", callipack::cli::runPlugins, "list the stage plugins found, with status and errors"},
    {"new", callipack::cli::runNew, "make a project from a container (or photo) and a word"},
    {"render", callipack::cli::runRender, "draw a project to SVG or PNG with its glyph styles"},
    {"segment", callipack::cli::runSegment, "extract a container from a photo and strokes (§3.1)"},
    {"subdivide", callipack::cli::runSubdivide, "divide a container among the letters (§3.2)"},
    {"pack", callipack::cli::runPack, "run every stage: container and word to a packing"},
    {"run", callipack::cli::runRun, "run the remaining stages on a saved project, keeping hand edits"},
    {"set", callipack::cli::runSet, "change letters' styles, guides and candidates, and stage parameters"},
};

void printUsage(FILE *to)
{
    QTextStream out(to);
    out << "Usage: callipack-cli <subcommand> [options]\n\n"
           "Calligraphic packing from the command line (Xu & Kaplan, GI 2007).\n\nSubcommands:\n";
    for (const Subcommand &s : subcommands)
        out << "  " << QString::fromLatin1(s.name).leftJustified(10) << ' ' << s.summary << '\n';
    out << "\n`callipack-cli <subcommand> --help` describes its options.\n";
}

// Qt's and its image plugins' own warnings ("libpng error: Read Error") would add lines to the
// one-line error a failed run prints: the CLI keeps them out of stderr unless asked for
// (CALLIPACK_QT_WARNINGS=1). Critical and fatal messages always show.
void messageHandler(QtMsgType type, const QMessageLogContext &context, const QString &message)
{
    // Warnings about plugin folders and files (a relative or world-writable folder, a plugin
    // disabled) always reach stderr (issue 19, item 8); Qt's own chatter only on request.
    if (type == QtWarningMsg && context.category && qstrcmp(context.category, "callipack.plugins") == 0) {
        QTextStream(stderr) << "callipack-cli: warning: " << message << '\n';
        return;
    }
    static const bool verbose = qEnvironmentVariableIntValue("CALLIPACK_QT_WARNINGS") != 0;
    if (!verbose && (type == QtDebugMsg || type == QtInfoMsg || type == QtWarningMsg))
        return;
    QTextStream(stderr) << message << '\n';
}

/// The most pixels an image named by --container or --image has (its header read only), or 0.
qint64 largestInputImage(const std::vector<char *> &argv)
{
    qint64 most = 0;
    for (size_t i = 1; i < argv.size() && argv[i]; ++i) {
        const QByteArray arg(argv[i]);
        QByteArray path;
        for (const char *option : {"--container", "--image"}) {
            const QByteArray withValue = QByteArray(option) + '=';
            if (arg == option && i + 1 < argv.size() && argv[i + 1])
                path = argv[i + 1];
            else if (arg.startsWith(withValue))
                path = arg.mid(withValue.size());
        }
        if (path.isEmpty())
            continue;
        const QSize size = QImageReader(QString::fromUtf8(path)).size();
        if (size.isValid())
            most = std::max(most, qint64(size.width()) * size.height());
    }
    return most;
}

/// From this many pixels a container or photo pays for starting again with huge pages
/// (stages::restartWithHugePages): the elephant at 1 MP packs in 0.566 s against 0.572 s without
/// (even), at 24 MP in 1.18 s against 1.45 s (docs/figures.md).
constexpr qint64 kHugePagesFrom = 2000000;

} // namespace

int main(int argc, char *argv[])
{
    callipack::stages::keepLargeBuffersInTheHeap();
    qInstallMessageHandler(messageHandler);
    const std::vector<char *> arguments(argv, argv + argc + 1); // as given (and null-ended), for a restart
    QCoreApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("Callipack"));
    QCoreApplication::setApplicationName(QStringLiteral("callipack"));
    QCoreApplication::setApplicationVersion(QStringLiteral(CALLIPACK_VERSION));

    // Arguments are UTF-8 text: a byte sequence that is not would be packed as U+FFFD (a text)
    // or name no file (a path); refused instead, naming the argument (issue 19, item 9).
    for (int i = 1; i < argc; ++i) {
        QStringDecoder utf8(QStringDecoder::Utf8, QStringDecoder::Flag::Stateless);
        const QString decoded = utf8(QByteArrayView(argv[i]));
        if (utf8.hasError()) {
            QTextStream(stderr) << "callipack-cli: argument " << i << " is not valid UTF-8 text (\""
                                << decoded.left(40) << "\"); give texts and paths in UTF-8\n";
            return callipack::cli::ExitUsage;
        }
    }
    // A large image: the heap on huge pages, by starting again (issue 16).
    if (!callipack::stages::heapUsesHugePages() && largestInputImage(arguments) >= kHugePagesFrom)
        callipack::stages::restartWithHugePages(const_cast<char **>(arguments.data()));
    QStringList args = QCoreApplication::arguments();
    if (args.size() < 2 || args[1] == QLatin1String("help") || args[1] == QLatin1String("--help")
        || args[1] == QLatin1String("-h")) {
        printUsage(args.size() < 2 ? stderr : stdout);
        return args.size() < 2 ? callipack::cli::ExitUsage : callipack::cli::ExitOk;
    }
    if (args[1] == QLatin1String("--version")) {
        QTextStream(stdout) << "callipack-cli " << CALLIPACK_VERSION << '\n';
        return 0;
    }
    const QString name = args[1];
    for (const Subcommand &s : subcommands) {
        if (name != QLatin1String(s.name))
            continue;
        callipack::plugins::PluginRegistry registry;
        // Only the plugins a subcommand asks for are loaded (a pack without --report never maps
        // Tesseract): `plugins` loads them all to say which load (docs/plugins.md).
        registry.setDeferredLoading(true);
        // A plugin that kills the process while loading is disabled the next time (issue 19).
        if (const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation); !data.isEmpty())
            registry.setCrashGuard(data + QStringLiteral("/plugin-loading"));
        registry.discover();
        args.removeAt(1);
        args[0] = QStringLiteral("callipack-cli ") + name;
        callipack::cli::Context context{args, registry};
        // The last line (issue 19): the stages catch what they throw; anything that still gets
        // here (an allocation failing while writing, a plugin's stray exception) is one message
        // and exit 1, never an abort. Outputs are written all at once at the end, so none is
        // half-written.
        try {
            return s.run(context);
        } catch (const std::bad_alloc &) {
            return callipack::cli::fail(callipack::cli::ExitFailure,
                                        QStringLiteral("%1: out of memory (nothing written)").arg(name));
        } catch (const std::exception &e) {
            return callipack::cli::fail(callipack::cli::ExitFailure,
                                        QStringLiteral("%1: %2 (nothing written)").arg(name, QString::fromLocal8Bit(e.what())));
        } catch (...) {
            return callipack::cli::fail(callipack::cli::ExitFailure,
                                        QStringLiteral("%1: an unknown error (nothing written)").arg(name));
        }
    }
    callipack::cli::fail(callipack::cli::ExitUsage,
                         QStringLiteral("unknown subcommand '%1' (see callipack-cli help)").arg(name));
    return callipack::cli::ExitUsage;
}
