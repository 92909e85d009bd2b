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

#include <functional>
#include <optional>

#include <callipack/io/drawing.h>
#include <callipack/io/export.h>
#include <callipack/io/image_io.h>
#include <callipack/model/project.h>

namespace callipack::plugins { class PluginRegistry; }
namespace callipack::geometry { class GlyphProvider; }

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
int runRun(Context &context);
int runSet(Context &context);

/// Runs `read` (a decode of untrusted bytes: an image, a project with embedded PNGs) with stderr
/// sent to /dev/null: libpng prints its own "libpng error: …" lines there, and a failed run must
/// print one line, ours. CALLIPACK_QT_WARNINGS=1 keeps them.
void withQuietDecoders(const std::function<void()> &read);

/// Prints "callipack-cli: message" to stderr and returns code.
int fail(int code, const QString &message);
/// Writes every output of a run at once (all or none, issue 19 item 7) and prints the main
/// output's absolute path: ExitOk, or ExitFailure with the error printed.
int commitOutputs(io::OutputBatch &outputs, const QString &mainOutput);
/// Parses arguments with the subcommand's options; on --help prints help and returns ExitOk, on
/// an error prints it and returns ExitUsage; nullopt when parsing succeeded.
std::optional<int> parseOrExit(QCommandLineParser &parser, const Context &context,
                               const QString &description, int minPositional = 0,
                               int maxPositional = 0);
/// Refuses (an error, ExitUsage) an output that is written over an input or over another output
/// (issue 19, item 7: `--out` equal to `--project` replaced the project with SVG). `outputs` are
/// the option names that write files; every other option's value and every positional argument
/// that names an existing file is an input, except that the positional arguments may be written
/// back to when `positionalUpdatable` (a project changed in place). nullopt when all is well.
std::optional<int> refuseClashingOutputs(const QCommandLineParser &parser, const QStringList &outputs,
                                         const QString &command, bool positionalUpdatable = false);
/// Reads `--param name=value` options into plugin-id → values, where names are
/// "<plugin-id>.<name>" or, for a single plugin, a bare name for `defaultPlugin`.
std::optional<QMap<QString, QVariantMap>> parseParams(const QStringList &params,
                                                      const QString &defaultPlugin, QString *error);

/// Reads a container image (any polarity; mode is auto, dark, light or alpha) into the model's
/// bi-level form.
std::optional<QImage> readContainer(const QString &fileName, const QString &mode, QString *error);
/// The options that give the text to pack (issue 14): --text, --text-file, --case-policy and
/// --columns.
struct TextOptions {
    QCommandLineOption text{QStringLiteral("text"),
                            QStringLiteral("The text: one word or several, lines separated by line breaks."),
                            QStringLiteral("TEXT")};
    QCommandLineOption file{QStringLiteral("text-file"), QStringLiteral("Read the text from a UTF-8 file instead."),
                            QStringLiteral("FILE")};
    QCommandLineOption casePolicy{QStringLiteral("case-policy"),
                                  QStringLiteral("How glyph cases are chosen: per-text (default: the whole text in "
                                                 "lower case, names and capitals as typed, or all in capitals), "
                                                 "per-word (each word in one case), per-letter (the paper), "
                                                 "as-typed, lower or upper."),
                                  QStringLiteral("POLICY")};
    QCommandLineOption columns{QStringLiteral("columns"),
                               QStringLiteral("Set the text in columns, top to bottom, the first on the right "
                                              "(traditional vertical CJK writing), instead of rows.")};
    QCommandLineOption shape{QStringLiteral("shape"),
                             QStringLiteral("An SVG drawing as a letter, as the editor's Import Shape as Letter "
                                            "(repeatable): each U+FFFC in the text takes the next one; a text "
                                            "without U+FFFC gets them after its last letter; shapes alone need "
                                            "no text."),
                             QStringLiteral("F.svg")};
    QList<QCommandLineOption> all() const { return {text, file, casePolicy, columns, shape}; }
    bool isSet(const QCommandLineParser &parser) const
    {
        return parser.isSet(text) || parser.isSet(file) || parser.isSet(shape);
    }
};
/// The text the options give: exactly one of --text and --text-file (a UTF-8 file of at most
/// 1 MB). nullopt with *error (and *usage set when the options themselves are wrong).
std::optional<QString> readText(const QCommandLineParser &parser, const TextOptions &options, QString *error,
                                bool *usage);
/// Applies --case-policy, when given, to the project's case policy and candidate cases, and
/// --columns to its text flow.
bool applyTextSettings(const QCommandLineParser &parser, const TextOptions &options, model::ProjectData &data,
                     QString *error);
/// The letters of a text (model::lettersForText), refusing what model::textProblem() names and
/// characters no candidate typeface has; with shape files (--shape), each U+FFFC of the text
/// becomes the next shape letter (io::shapeFromSvg), or the shapes follow the text's last letter
/// in its word when it has no U+FFFC (an empty text: the shapes alone, one word). A U+FFFC without
/// a shape, or a shape left over, is an error.
std::optional<QVector<model::Letter>> lettersForWord(const QString &text, const QStringList &typefaces,
                                                     const geometry::GlyphProvider &glyphs, QString *error,
                                                     const QStringList &shapeFiles = {});
/// A side file's bytes (a text, seeds, constraints or patch file): a regular file of at most
/// `limit` bytes — a FIFO, a device (/dev/zero) or a bigger file is refused with *error naming it.
std::optional<QByteArray> readSideFile(const QString &fileName, qint64 limit, const char *what, QString *error);
/// The largest seeds, constraints or patch file read (16 MB).
inline constexpr qint64 kMaxSideFile = qint64(16) << 20;
/// Reads a constraints file (io::parseConstraints) into data.constraints.
bool applyConstraintsFile(const QString &fileName, model::ProjectData &data, QString *error);
/// Parses a comma-separated layer list (container, subregions, glyphs).
bool parseLayers(const QString &list, io::DrawingLayers *layers, QString *error);
/// --layers and --scale (PNG pixels per container pixel, in (0, 16]) into options.
bool parseExportOptions(const QString &layers, const QString &scale, io::ExportOptions *options, QString *error);
/// Applies a seeds file (one entry per letter) to letters.
bool applySeedsFile(const QString &fileName, QVector<model::Letter> &letters, QString *error);

} // namespace callipack::cli
