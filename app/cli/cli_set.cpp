// SPDX-License-Identifier: GPL-3.0-or-later
// `set`: what the editor's docks set on a letter — its style and style parameters, its guide
// curves, its glyph's typeface and case among the matched candidates — and the stage parameters,
// from a JSON patch file (issue 15, CLI parity). All of the patch or none of it.
#include "cli.h"
#include "cli_stage_support.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/io/project_file.h>
#include <callipack/stages/glyph_matching.h>

#include <QChar>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QTextStream>

#include <cmath>

namespace callipack::cli {

namespace {

constexpr int kMaxGuides = 1000;        // guide curves per letter
constexpr int kMaxGuidePoints = 10000;  // points per guide curve

/// *error = "patch: <where>: <what>"; false.
bool refuse(QString *error, const QString &where, const QString &what)
{
    *error = QStringLiteral("%1: %2").arg(where, what);
    return false;
}

bool onlyKeys(const QJsonObject &object, const QStringList &keys, const QString &where, QString *error)
{
    for (auto it = object.constBegin(); it != object.constEnd(); ++it)
        if (!keys.contains(it.key()))
            return refuse(error, where, QStringLiteral("there is no field \"%1\" (fields: %2)").arg(it.key(), keys.join(QStringLiteral(", "))));
    return true;
}

/// Plugin parameters from JSON, checked against the plugin's declared parameters.
std::optional<QVariantMap> checkedParameters(const Context &context, const QString &pluginId, const QJsonValue &value,
                                             const QVariantMap &base, const QString &where, QString *error)
{
    if (!value.isObject()) {
        refuse(error, where, QStringLiteral("expected an object of parameter values"));
        return std::nullopt;
    }
    const plugins::PluginInfo *info = context.registry.info(pluginId);
    if (!info || info->status != plugins::PluginInfo::Status::Loaded) {
        refuse(error, where, QStringLiteral("there is no loaded plugin '%1'").arg(pluginId));
        return std::nullopt;
    }
    QVariantMap merged = base;
    const QVariantMap given = value.toObject().toVariantMap();
    for (auto it = given.constBegin(); it != given.constEnd(); ++it)
        merged.insert(it.key(), it.value());
    QString message;
    if (!info->parameters.resolve(merged, &message)) {
        refuse(error, where, message);
        return std::nullopt;
    }
    return merged;
}

std::optional<QVector<QPolygonF>> guideCurves(const QJsonValue &value, const QString &where, QString *error)
{
    if (!value.isArray() || value.toArray().size() > kMaxGuides) {
        refuse(error, where, QStringLiteral("expected an array of at most %1 curves, each [x0, y0, x1, y1, …]").arg(kMaxGuides));
        return std::nullopt;
    }
    QVector<QPolygonF> curves;
    for (const QJsonValue &c : value.toArray()) {
        const QJsonArray numbers = c.toArray();
        if (!c.isArray() || numbers.size() < 4 || numbers.size() % 2 != 0 || numbers.size() > 2 * kMaxGuidePoints) {
            refuse(error, where, QStringLiteral("curve %1 must list 2 to %2 points as [x0, y0, x1, y1, …]").arg(curves.size()).arg(kMaxGuidePoints));
            return std::nullopt;
        }
        QPolygonF polygon;
        for (int k = 0; k < numbers.size(); k += 2) {
            const double x = numbers[k].toDouble(NAN), y = numbers[k + 1].toDouble(NAN);
            if (!numbers[k].isDouble() || !numbers[k + 1].isDouble() || !std::isfinite(x) || !std::isfinite(y)
                || std::abs(x) > 1e6 || std::abs(y) > 1e6) {
                refuse(error, where, QStringLiteral("curve %1 has a coordinate that is not a finite number").arg(curves.size()));
                return std::nullopt;
            }
            polygon << QPointF(x, y);
        }
        curves << polygon;
    }
    return curves;
}

/// Applies one letter's entry of the patch to `data`.
bool applyLetter(const Context &context, const QJsonObject &entry, model::ProjectData &data,
                 const geometry::GlyphProvider &glyphs, const stages::MatchSettings &settings, QString *error)
{
    const QString where0 = QStringLiteral("letters");
    if (!entry.value(QStringLiteral("index")).isDouble())
        return refuse(error, where0, QStringLiteral("each entry needs an \"index\", the letter's 0-based place in the text"));
    const double number = entry.value(QStringLiteral("index")).toDouble();
    if (number != std::floor(number) || number < 0 || number >= data.letters.size())
        return refuse(error, where0, QStringLiteral("there is no letter %1 (the text has %2 letters, 0 to %3)")
                                         .arg(number).arg(data.letters.size()).arg(data.letters.size() - 1));
    const int index = int(number);
    model::Letter &letter = data.letters[index];
    const QString where = QStringLiteral("letter %1 %2").arg(index).arg(model::describeLetter(letter));
    if (!onlyKeys(entry, {QStringLiteral("index"), QStringLiteral("style"), QStringLiteral("styleParameters"), QStringLiteral("guides"),
                          QStringLiteral("typeface"), QStringLiteral("case"), QStringLiteral("shift")},
                  where, error))
        return false;
    if (entry.contains(QStringLiteral("style"))) {
        const QString id = entry.value(QStringLiteral("style")).toString();
        if (!context.registry.renderStyle(id))
            return refuse(error, where, QStringLiteral("there is no loaded style '%1' (loaded: %2)")
                                            .arg(id, context.registry.loadedIds(plugins::Stage::RenderStyle).join(QStringLiteral(", "))));
        if (id != letter.style.styleId) {
            letter.style.styleId = id;
            letter.style.parameters.clear(); // another style's parameters mean nothing to this one
        }
    }
    if (entry.contains(QStringLiteral("styleParameters"))) {
        const std::optional<QVariantMap> values = checkedParameters(context, letter.style.styleId, entry.value(QStringLiteral("styleParameters")),
                                                                    letter.style.parameters, where + QStringLiteral(": styleParameters"), error);
        if (!values)
            return false;
        letter.style.parameters = *values;
    }
    if (entry.contains(QStringLiteral("guides"))) {
        const std::optional<QVector<QPolygonF>> curves = guideCurves(entry.value(QStringLiteral("guides")), where + QStringLiteral(": guides"), error);
        if (!curves)
            return false;
        letter.style.guideCurves = *curves;
    }
    if (!entry.contains(QStringLiteral("typeface")) && !entry.contains(QStringLiteral("case")) && !entry.contains(QStringLiteral("shift")))
        return true;
    // The candidate: as the candidate browser chooses one, among those matching found.
    int g = -1;
    for (int k = 0; k < data.glyphs.size(); ++k)
        if (data.glyphs[k].letter == index)
            g = k;
    if (g < 0)
        return refuse(error, where, QStringLiteral("it has no glyph to choose a candidate for; run --from warp first"));
    const model::WarpedGlyph &current = data.glyphs[g];
    const QString family = entry.contains(QStringLiteral("typeface")) ? entry.value(QStringLiteral("typeface")).toString()
                                                                      : current.chosen.fontFamily;
    const QString wantedCase = entry.value(QStringLiteral("case")).toString();
    if (entry.contains(QStringLiteral("case")) && wantedCase != QLatin1String("lower") && wantedCase != QLatin1String("upper"))
        return refuse(error, where, QStringLiteral("\"case\" is lower or upper"));
    auto caseOf = [](char32_t c) {
        return QChar::isUpper(c) ? QStringLiteral("upper") : QChar::isLower(c) ? QStringLiteral("lower") : QString();
    };
    const QString targetCase = entry.contains(QStringLiteral("case")) ? wantedCase : caseOf(current.chosen.glyph);
    const model::GlyphCandidate *pick = nullptr;
    QStringList offered;
    for (const model::GlyphCandidate &c : current.candidates) {
        offered << QStringLiteral("%1 %2").arg(c.fontFamily, caseOf(c.glyph).isEmpty() ? QStringLiteral("(no case)") : caseOf(c.glyph));
        if (!pick && c.fontFamily == family && caseOf(c.glyph) == targetCase && c.warper == current.chosen.warper)
            pick = &c;
    }
    if (!pick)
        for (const model::GlyphCandidate &c : current.candidates)
            if (!pick && c.fontFamily == family && caseOf(c.glyph) == targetCase)
                pick = &c;
    if (!pick) {
        offered.removeDuplicates();
        return refuse(error, where, QStringLiteral("no candidate is %1 in %2 case (its candidates: %3)")
                                        .arg(family, targetCase.isEmpty() ? QStringLiteral("no") : targetCase, offered.join(QStringLiteral(", "))));
    }
    model::GlyphCandidate chosen = *pick;
    if (entry.contains(QStringLiteral("shift"))) { // Fig. 9: any correspondence, not only the best
        const double shift = entry.value(QStringLiteral("shift")).toDouble(-1);
        const int shifts = pick->shiftCosts.isEmpty() ? current.sampleCount : int(pick->shiftCosts.size());
        if (!entry.value(QStringLiteral("shift")).isDouble() || shift != std::floor(shift) || shift < 0 || shift >= shifts)
            return refuse(error, where, QStringLiteral("\"shift\" is a correspondence from 0 to %1").arg(shifts - 1));
        chosen.shift = int(shift);
    }
    QString message;
    const std::optional<model::WarpedGlyph> warped = stages::warpCandidate(data, index, chosen, glyphs, settings, &message);
    if (!warped)
        return refuse(error, where, message);
    model::WarpedGlyph next = *warped;
    next.candidates = current.candidates; // as the browser, every candidate stays on offer
    next.locked = true;                   // as the browser, the designer's choice is a lock (issue 18)
    data.glyphs[g] = next;
    return true;
}

} // namespace

int runSet(Context &context)
{
    QCommandLineParser parser;
    const QCommandLineOption patchOpt(QStringLiteral("patch"),
                                      QStringLiteral("The changes, JSON: {\"letters\": [{\"index\": i, \"style\": id, \"styleParameters\": {…}, \"guides\": [[x0, y0, …], …], \"typeface\": family, \"case\": \"lower\"|\"upper\", \"shift\": k}, …], \"stageParameters\": {\"plugin-id\": {…}, …}}."),
                                      QStringLiteral("FILE.json"));
    const QCommandLineOption outOpt(QStringLiteral("out"), QStringLiteral("Write the changed project here instead of over the one given."), QStringLiteral("P2.callipack"));
    parser.addOptions({patchOpt, outOpt});
    parser.addPositionalArgument(QStringLiteral("project"), QStringLiteral("The project file (.callipack)."));
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Changes letters' styles, guide curves and glyph candidates, and stage parameters, from a JSON patch."), 1, 1))
        return *exit;
    if (auto exit = refuseClashingOutputs(parser, {QStringLiteral("out")}, QStringLiteral("set"), true))
        return *exit;
    if (!parser.isSet(patchOpt))
        return fail(ExitUsage, QStringLiteral("set: --patch is required"));
    const QString input = parser.positionalArguments().first();
    const QString out = parser.isSet(outOpt) ? parser.value(outOpt) : input;
    QString error;
    const std::optional<QByteArray> bytes = readSideFile(parser.value(patchOpt), kMaxSideFile, "patch file", &error);
    if (!bytes)
        return fail(ExitFailure, QStringLiteral("set: ") + error);
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(*bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError || !document.isObject())
        return fail(ExitFailure, QStringLiteral("set: %1: not a JSON object (%2 at byte %3)")
                                     .arg(parser.value(patchOpt), parseError.errorString()).arg(parseError.offset));
    const QJsonObject patch = document.object();
    const QString file = parser.value(patchOpt);
    if (!onlyKeys(patch, {QStringLiteral("letters"), QStringLiteral("stageParameters")}, file, &error))
        return fail(ExitFailure, QStringLiteral("set: ") + error);

    std::optional<model::ProjectData> loaded;
    withQuietDecoders([&] { loaded = io::loadProject(input, &error); });
    if (!loaded)
        return fail(ExitFailure, error);
    model::ProjectData data = *loaded;

    if (patch.contains(QStringLiteral("stageParameters"))) {
        const QJsonValue value = patch.value(QStringLiteral("stageParameters"));
        if (!value.isObject())
            return fail(ExitFailure, QStringLiteral("set: %1: stageParameters: expected {\"plugin-id\": {…}, …}").arg(file));
        const QJsonObject byPlugin = value.toObject();
        for (auto it = byPlugin.constBegin(); it != byPlugin.constEnd(); ++it) {
            const std::optional<QVariantMap> values = checkedParameters(context, it.key(), it.value(), data.stageParameters.value(it.key()),
                                                                        QStringLiteral("stageParameters: %1").arg(it.key()), &error);
            if (!values)
                return fail(ExitFailure, QStringLiteral("set: %1: %2").arg(file, error));
            data.stageParameters.insert(it.key(), *values);
        }
    }

    // Warping a chosen candidate uses the project's warp and match settings, as the editor does.
    const geometry::GlyphProvider glyphs;
    stages::MatchSettings settings;
    const QString warperId = QStringLiteral("warp-meanvalue");
    settings.warper = context.registry.warper(warperId);
    settings.matcher = context.registry.matcher(QStringLiteral("match-shapecontext"));
    if (const std::optional<QVariantMap> values = resolveParameters(context, QStringLiteral("match-shapecontext"), data.stageParameters, &error);
        values && settings.matcher)
        settings.matcherParameters = *values;
    if (const std::optional<QVariantMap> values = resolveParameters(context, warperId, data.stageParameters, &error); values && settings.warper)
        settings.warperParameters = *values;
    for (const QString &id : context.registry.loadedIds(plugins::Stage::Warper)) {
        QString ignored;
        const std::optional<QVariantMap> values = id == warperId ? std::nullopt : resolveParameters(context, id, data.stageParameters, &ignored);
        stages::Warper *warper = values ? context.registry.warper(id) : nullptr; // loads it
        if (warper)
            settings.alternativeWarpers.append({id, warper, *values});
    }
    const QJsonValue letters = patch.value(QStringLiteral("letters"));
    if (patch.contains(QStringLiteral("letters")) && !letters.isArray())
        return fail(ExitFailure, QStringLiteral("set: %1: letters: expected an array of letter entries").arg(file));
    QSet<int> seen;
    for (const QJsonValue &entry : letters.toArray()) {
        if (!entry.isObject())
            return fail(ExitFailure, QStringLiteral("set: %1: letters: each entry is an object with an \"index\"").arg(file));
        const int index = entry.toObject().value(QStringLiteral("index")).toInt(-1);
        if (seen.contains(index))
            return fail(ExitFailure, QStringLiteral("set: %1: letters: letter %2 is listed twice").arg(file).arg(index));
        seen.insert(index);
        if (!applyLetter(context, entry.toObject(), data, glyphs, settings, &error))
            return fail(ExitFailure, QStringLiteral("set: %1: %2").arg(file, error));
    }
    if (!io::saveProject(data, out, &error))
        return fail(ExitFailure, error);
    QTextStream(stdout) << QFileInfo(out).absoluteFilePath() << '\n';
    return ExitOk;
}

} // namespace callipack::cli
