// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/io/container_image.h>
#include <callipack/io/image_io.h>
#include <callipack/io/seeds_file.h>
#include <callipack/io/shape_import.h>

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QStringDecoder>
#include <QTextStream>

#include <cstdio>

#include <fcntl.h>
#include <unistd.h>

namespace callipack::cli {

void withQuietDecoders(const std::function<void()> &read)
{
    if (qEnvironmentVariableIntValue("CALLIPACK_QT_WARNINGS") != 0) {
        read();
        return;
    }
    std::fflush(stderr);
    const int saved = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved >= 0 && null >= 0)
        ::dup2(null, STDERR_FILENO);
    if (null >= 0)
        ::close(null);
    read();
    std::fflush(stderr);
    if (saved >= 0) {
        ::dup2(saved, STDERR_FILENO);
        ::close(saved);
    }
}

int fail(int code, const QString &message)
{
    QTextStream(stderr) << "callipack-cli: " << message << '\n';
    return code;
}

int commitOutputs(io::OutputBatch &outputs, const QString &mainOutput)
{
    QString error;
    if (!outputs.commit(&error))
        return fail(ExitFailure, error);
    QTextStream(stdout) << QFileInfo(mainOutput).absoluteFilePath() << '\n';
    return ExitOk;
}

std::optional<int> parseOrExit(QCommandLineParser &parser, const Context &context,
                               const QString &description, int minPositional, int maxPositional)
{
    parser.setApplicationDescription(description);
    const QCommandLineOption help = parser.addHelpOption();
    if (!parser.parse(context.arguments))
        return fail(ExitUsage, parser.errorText() + QStringLiteral(" (see --help)"));
    if (parser.isSet(help)) {
        // Qt names the program by the path it was started as ("Usage: build/bin/callipack-cli
        // [options]"); the usage line names the command instead ("callipack-cli pack").
        QString text = parser.helpText();
        const QString started = QStringLiteral("Usage: ") + QCoreApplication::arguments().value(0);
        if (text.startsWith(started) && !context.arguments.isEmpty())
            text.replace(0, started.size(), QStringLiteral("Usage: ") + context.arguments.first());
        QTextStream(stdout) << text;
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

std::optional<int> refuseClashingOutputs(const QCommandLineParser &parser, const QStringList &outputs,
                                         const QString &command, bool positionalUpdatable)
{
    // One key per file: the real path of what exists (symbolic links followed), else the
    // absolute path it would get.
    auto key = [](const QString &path) -> QString {
        const QFileInfo info(path);
        if (info.exists())
            return info.canonicalFilePath();
        const QString dir = QFileInfo(info.absolutePath()).canonicalFilePath();
        return (dir.isEmpty() ? info.absolutePath() : dir) + QLatin1Char('/') + info.fileName();
    };
    QMap<QString, QString> written; // key → the option writing it
    for (const QString &name : outputs) {
        if (!parser.isSet(name))
            continue;
        const QString path = parser.value(name);
        const QString k = key(path);
        if (written.contains(k))
            return fail(ExitUsage, QStringLiteral("%1: --%2 and --%3 name the same file, %4; give each output its own")
                                       .arg(command, written.value(k), name, path));
        written.insert(k, name);
    }
    auto check = [&](const QString &what, const QString &path) -> std::optional<int> {
        if (path.isEmpty() || !QFileInfo(path).isFile())
            return std::nullopt;
        const QString k = key(path);
        if (written.contains(k))
            return fail(ExitUsage, QStringLiteral("%1: --%2 would write over %3, the %4; give the output another name")
                                       .arg(command, written.value(k), path, what));
        return std::nullopt;
    };
    for (const QString &name : parser.optionNames()) {
        if (outputs.contains(name) || name == QLatin1String("text") || name == QLatin1String("param"))
            continue;
        for (const QString &value : parser.values(name))
            if (const std::optional<int> exit = check(QStringLiteral("--%1 input").arg(name), value))
                return exit;
    }
    if (!positionalUpdatable)
        for (const QString &value : parser.positionalArguments())
            if (const std::optional<int> exit = check(QStringLiteral("input"), value))
                return exit;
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

std::optional<QImage> readContainer(const QString &fileName, const QString &mode, QString *error)
{
    const std::optional<io::InsideMode> inside = io::insideModeFromString(mode);
    if (!inside) {
        *error = QStringLiteral("--inside must be auto, dark, light or alpha, not '%1'").arg(mode);
        return std::nullopt;
    }
    std::optional<QImage> image;
    withQuietDecoders([&] { image = io::readImage(fileName, error); });
    if (!image)
        return std::nullopt;
    QString message;
    const std::optional<QImage> container = io::containerFromImage(*image, *inside, &message);
    if (!container) {
        *error = fileName + QStringLiteral(": ") + message;
        return std::nullopt;
    }
    return container;
}

std::optional<QString> readText(const QCommandLineParser &parser, const TextOptions &options, QString *error,
                                bool *usage)
{
    *usage = false;
    if (!parser.isSet(options.text) && !parser.isSet(options.file) && parser.isSet(options.shape))
        return QString(); // shapes alone
    if (parser.isSet(options.text) == parser.isSet(options.file)) {
        *usage = true;
        *error = QStringLiteral("give the text with either --text or --text-file");
        return std::nullopt;
    }
    if (parser.isSet(options.text))
        return parser.value(options.text);
    const QString fileName = parser.value(options.file);
    const std::optional<QByteArray> read = readSideFile(fileName, qint64(1) << 20, "text file", error);
    if (!read)
        return std::nullopt;
    const QByteArray &bytes = *read;
    QStringDecoder decoder(QStringDecoder::Utf8, QStringDecoder::Flag::Stateless);
    const QString text = decoder(bytes.startsWith("\xEF\xBB\xBF") ? bytes.mid(3) : bytes);
    if (decoder.hasError()) {
        *error = QStringLiteral("%1: the text file is not valid UTF-8").arg(fileName);
        return std::nullopt;
    }
    return text;
}

bool applyTextSettings(const QCommandLineParser &parser, const TextOptions &options, model::ProjectData &data,
                     QString *error)
{
    if (parser.isSet(options.columns))
        data.textFlow = model::TextFlow::Columns;
    if (!parser.isSet(options.casePolicy))
        return true;
    const QString name = parser.value(options.casePolicy);
    if (name == QLatin1String("lower") || name == QLatin1String("upper")) {
        data.casePolicy = model::CasePolicy::PerLetter;
        data.tryLowerCase = name == QLatin1String("lower");
        data.tryUpperCase = !data.tryLowerCase;
        return true;
    }
    const std::optional<model::CasePolicy> policy = model::casePolicyFromName(name);
    if (!policy) {
        *error = QStringLiteral("--case-policy must be as-typed, per-word, per-text, per-letter, lower or upper, not '%1'").arg(name);
        return false;
    }
    data.casePolicy = *policy;
    return true;
}

std::optional<QByteArray> readSideFile(const QString &fileName, qint64 limit, const char *what, QString *error)
{
    const QFileInfo info(fileName);
    if (info.exists() && !info.isFile()) {
        *error = QStringLiteral("%1: the %2 is not a regular file").arg(fileName, QLatin1String(what));
        return std::nullopt;
    }
    QFile file(fileName);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: cannot open (%2)").arg(fileName, file.errorString());
        return std::nullopt;
    }
    const QByteArray bytes = file.read(limit + 1);
    if (bytes.size() > limit) {
        *error = QStringLiteral("%1: the %2 is larger than %3 MB").arg(fileName, QLatin1String(what)).arg(limit >> 20);
        return std::nullopt;
    }
    return bytes;
}

bool applyConstraintsFile(const QString &fileName, model::ProjectData &data, QString *error)
{
    const std::optional<QByteArray> bytes = readSideFile(fileName, kMaxSideFile, "constraints file", error);
    if (!bytes)
        return false;
    const std::optional<QVector<model::ConstraintCurve>> curves = io::parseConstraints(*bytes, error);
    if (!curves) {
        *error = fileName + QStringLiteral(": ") + *error;
        return false;
    }
    data.constraints = *curves;
    return true;
}

std::optional<QVector<model::Letter>> lettersForWord(const QString &text, const QStringList &typefaces,
                                                     const geometry::GlyphProvider &glyphs, QString *error,
                                                     const QStringList &shapeFiles)
{
    const QChar placeholder(char16_t(model::kShapeCharacter));
    const int placeholders = int(text.count(placeholder));
    if (placeholders > 0 && placeholders != shapeFiles.size()) {
        *error = QStringLiteral("the text has %1 U+FFFC (a shape letter's place) but %2 --shape file(s) were given")
                     .arg(placeholders).arg(shapeFiles.size());
        return std::nullopt;
    }
    // Shapes alone: one word of placeholders.
    const QString typed = text.isEmpty() && !shapeFiles.isEmpty() ? QString(shapeFiles.size(), placeholder) : text;
    const QString problem = model::textProblem(typed);
    if (!problem.isEmpty()) {
        *error = problem;
        return std::nullopt;
    }
    QVector<model::Letter> letters = model::lettersForText(typed);
    QVector<model::Letter> shapes;
    for (const QString &file : shapeFiles) {
        const std::optional<QPainterPath> shape = io::shapeFromSvg(file, error);
        if (!shape)
            return std::nullopt;
        model::Letter letter;
        letter.character = model::kShapeCharacter;
        letter.shape = *shape;
        letter.shapeName = QFileInfo(file).completeBaseName();
        shapes.append(letter);
    }
    if (placeholders == 0 && !text.isEmpty()) {
        // After the text's last letter, in its word and line (as the editor's import does).
        for (model::Letter &s : shapes) {
            s.word = letters.last().word;
            s.line = letters.last().line;
            letters.append(s);
        }
        shapes.clear();
    }
    for (int i = 0; i < letters.size(); ++i) {
        if (letters[i].character == model::kShapeCharacter) {
            if (letters[i].shape.isEmpty()) { // a placeholder: the next shape (counted above)
                const model::Letter shape = shapes.takeFirst();
                letters[i].shape = shape.shape;
                letters[i].shapeName = shape.shapeName;
            }
            continue;
        }
        if (!glyphs.familyFor(typefaces, geometry::glyphTextOf(letters, i), error))
            return std::nullopt;
    }
    return letters;
}

bool parseExportOptions(const QString &layers, const QString &scale, io::ExportOptions *options, QString *error)
{
    if (!parseLayers(layers, &options->layers, error))
        return false;
    bool ok = false;
    options->scale = scale.toDouble(&ok);
    if (!ok || !(options->scale > 0.0) || options->scale > 16.0) {
        *error = QStringLiteral("--scale must be a number in (0, 16]");
        return false;
    }
    return true;
}

bool parseLayers(const QString &list, io::DrawingLayers *layers, QString *error)
{
    *layers = {false, false, false};
    for (const QString &layer : list.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QString l = layer.trimmed();
        if (l == QLatin1String("container"))
            layers->container = true;
        else if (l == QLatin1String("subregions"))
            layers->subregions = true;
        else if (l == QLatin1String("glyphs"))
            layers->glyphs = true;
        else {
            *error = QStringLiteral("unknown layer '%1' (container, subregions, glyphs)").arg(l);
            return false;
        }
    }
    return true;
}

bool applySeedsFile(const QString &fileName, QVector<model::Letter> &letters, QString *error)
{
    const std::optional<QByteArray> bytes = readSideFile(fileName, kMaxSideFile, "seeds file", error);
    if (!bytes)
        return false;
    QString message;
    const std::optional<QVector<model::Seed>> seeds = io::parseSeeds(*bytes, int(letters.size()), &message);
    if (!seeds) {
        *error = fileName + QStringLiteral(": ") + message;
        return false;
    }
    for (int i = 0; i < seeds->size(); ++i)
        letters[i].seed = seeds->at(i);
    return true;
}

} // namespace callipack::cli
