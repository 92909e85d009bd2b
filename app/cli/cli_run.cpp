// SPDX-License-Identifier: GPL-3.0-or-later
// `run`: the remaining stages on a saved project (issue 15, CLI parity) — subdivide (§3.2) and/or
// warp and match (§3.3–3.4), then draw with the letters' own styles, keeping the hand edits.
#include "cli.h"
#include "cli_stage_support.h"

#include <callipack/stages/locked_glyphs.h>

#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/io/drawing.h>
#include <callipack/io/export.h>
#include <callipack/io/image_io.h>
#include <callipack/io/project_file.h>
#include <callipack/model/project.h>
#include <callipack/stages/glyph_matching.h>

#include <QFileInfo>
#include <QSet>
#include <QTextStream>


namespace callipack::cli {

namespace {

const QString kSubdividerId = QStringLiteral("subdivide-levelset");
const QString kWarperId = QStringLiteral("warp-meanvalue");
const QString kMatcherId = QStringLiteral("match-shapecontext");
const QString kJudgeId = QStringLiteral("judge-tesseract");

QString letterNames(const model::ProjectData &data, const QVector<int> &letters)
{
    QStringList names;
    for (int i : letters.mid(0, 3))
        names << QStringLiteral("letter %1 %2").arg(i).arg(model::describeLetter(data.letters[i]));
    if (letters.size() > 3)
        names << QStringLiteral("%1 more").arg(letters.size() - 3);
    return names.join(QStringLiteral(", "));
}

} // namespace

int runRun(Context &context)
{
    QCommandLineParser parser;
    const QCommandLineOption fromOpt(QStringLiteral("from"),
                                     QStringLiteral("The first stage to run: subdivide (then warp and match) or warp (warp and match on the project's subregions)."),
                                     QStringLiteral("STAGE"));
    const QCommandLineOption outOpt(QStringLiteral("out"), QStringLiteral("Output: .svg, .pdf, .ps, .eps or .png."), QStringLiteral("FILE"));
    const QCommandLineOption projectOpt(QStringLiteral("project"), QStringLiteral("Also write the resulting project (may be the project given)."), QStringLiteral("P2.callipack"));
    const QCommandLineOption placeOpt(QStringLiteral("place"), QStringLiteral("With --from subdivide: place the letters automatically first, instead of starting from the project's seeds."));
    const QCommandLineOption discardOpt(QStringLiteral("discard-edits"),
                                        QStringLiteral("Locked glyphs (edited by hand, or picked or locked in the editor) are matched again (--from warp) or dropped (--from subdivide); without it --from warp keeps them and --from subdivide refuses to run unless --locked is given."));
    const QCommandLineOption lockedOpt(QStringLiteral("locked"),
                                       QStringLiteral("With --from subdivide: what happens to the locked glyphs, keep (as they are) or refit (a picked candidate warped into its new subregion, a hand edit moved and scaled with it)."),
                                       QStringLiteral("POLICY"));
    const QCommandLineOption paramOpt(QStringLiteral("param"),
                                      QStringLiteral("A stage parameter over the project's own, <stage>.<name>=value with stage subdivide, warp or match, or <plugin-id>.<name>=value (repeatable); the project written keeps it."),
                                      QStringLiteral("stage.name=value"));
    const QCommandLineOption layersOpt(QStringLiteral("layers"), QStringLiteral("Comma-separated layers: container, subregions, glyphs (default container,glyphs)."),
                                       QStringLiteral("LIST"), QStringLiteral("container,glyphs"));
    const QCommandLineOption scaleOpt(QStringLiteral("scale"), QStringLiteral("PNG pixels per container pixel (default 1)."), QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption strictOpt(QStringLiteral("strict"), QStringLiteral("Fail (exit 1, nothing written) when a letter cannot be matched, instead of drawing the others with a warning."));
    const QCommandLineOption freeBaselinesOpt(QStringLiteral("no-baseline-alignment"), QStringLiteral("Leave each glyph where its warp put it, instead of moving the glyphs that leave room onto their word's baseline."));
    parser.addOptions({fromOpt, outOpt, projectOpt, placeOpt, discardOpt, lockedOpt, paramOpt, layersOpt, scaleOpt, strictOpt, freeBaselinesOpt});
    parser.addPositionalArgument(QStringLiteral("project"), QStringLiteral("The project file (.callipack)."));
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Runs the remaining stages on a saved project, keeping its hand edits."), 1, 1))
        return *exit;
    if (auto exit = refuseClashingOutputs(parser, {QStringLiteral("out"), QStringLiteral("project")}, QStringLiteral("run"), true))
        return *exit;
    const QString from = parser.value(fromOpt);
    if (from != QLatin1String("subdivide") && from != QLatin1String("warp"))
        return fail(ExitUsage, QStringLiteral("run: --from must be subdivide or warp"));
    const bool subdivide = from == QLatin1String("subdivide");
    std::optional<stages::LockedGlyphPolicy> lockedPolicy;
    if (parser.isSet(lockedOpt)) {
        lockedPolicy = stages::lockedGlyphPolicyFromName(parser.value(lockedOpt));
        if (!lockedPolicy)
            return fail(ExitUsage, QStringLiteral("run: --locked must be keep or refit"));
        if (!subdivide)
            return fail(ExitUsage, QStringLiteral("run: --locked applies to --from subdivide (--from warp keeps locked glyphs)"));
        if (parser.isSet(discardOpt))
            return fail(ExitUsage, QStringLiteral("run: --locked and --discard-edits contradict each other"));
    }
    if (!parser.isSet(outOpt))
        return fail(ExitUsage, QStringLiteral("run: --out is required"));
    const QString out = parser.value(outOpt);
    if (!io::isExportFileName(out))
        return fail(ExitUsage, QStringLiteral("run: --out must end in .svg, .pdf, .ps, .eps or .png"));
    if (parser.isSet(placeOpt) && !subdivide)
        return fail(ExitUsage, QStringLiteral("run: --place needs --from subdivide"));
    QString error;
    io::ExportOptions exportOptions;
    if (!parseExportOptions(parser.value(layersOpt), parser.value(scaleOpt), &exportOptions, &error))
        return fail(ExitUsage, QStringLiteral("run: ") + error);

    // The plugins: the editor's (the hull warp, plus any loaded warper whose "offer" is on, and
    // the judge when it is loaded).
    QVector<Requirement> requirements{{plugins::Stage::Warper, kWarperId}, {plugins::Stage::Matcher, kMatcherId}};
    if (subdivide)
        requirements.prepend({plugins::Stage::Subdivider, kSubdividerId});
    if (auto exit = requirePlugins(context, QStringLiteral("run"), requirements))
        return *exit;
    const std::optional<QMap<QString, QVariantMap>> given = parseParams(parser.values(paramOpt), QString(), &error);
    if (!given)
        return fail(ExitUsage, QStringLiteral("run: ") + error);
    const QMap<QString, QString> stageToPlugin{{QStringLiteral("subdivide"), kSubdividerId},
                                               {QStringLiteral("warp"), kWarperId},
                                               {QStringLiteral("match"), kMatcherId}};
    QMap<QString, QVariantMap> overrides;
    for (auto it = given->constBegin(); it != given->constEnd(); ++it)
        for (auto v = it.value().constBegin(); v != it.value().constEnd(); ++v)
            overrides[stageToPlugin.value(it.key(), it.key())].insert(v.key(), v.value());
    QStringList used{kWarperId, kMatcherId};
    if (subdivide)
        used.prepend(kSubdividerId);
    for (const QString &id : context.registry.loadedIds(plugins::Stage::Warper))
        if (!used.contains(id))
            used << id;
    if (offered(context.registry, kJudgeId, plugins::Stage::Judge))
        used << kJudgeId;
    if (!onlyKnownPlugins(overrides, used, &error))
        return fail(ExitUsage, QStringLiteral("run: ") + error);

    std::optional<model::ProjectData> loaded;
    const QString input = parser.positionalArguments().first();
    withQuietDecoders([&] { loaded = io::loadProject(input, &error); });
    if (!loaded)
        return fail(ExitFailure, error);
    model::ProjectData data = *loaded;
    for (auto it = overrides.constBegin(); it != overrides.constEnd(); ++it)
        for (auto v = it.value().constBegin(); v != it.value().constEnd(); ++v)
            data.stageParameters[it.key()].insert(v.key(), v.value());
    QMap<QString, QVariantMap> parameters;
    for (const QString &id : std::as_const(used)) {
        const std::optional<QVariantMap> values = resolveParameters(context, id, data.stageParameters, &error);
        if (!values)
            return fail(ExitUsage, QStringLiteral("run: ") + error);
        parameters.insert(id, *values);
    }
    // The project keeps the values given, as the plugin reads them (a number, not its text).
    for (auto it = overrides.constBegin(); it != overrides.constEnd(); ++it)
        for (auto v = it.value().constBegin(); v != it.value().constEnd(); ++v)
            data.stageParameters[it.key()].insert(v.key(), parameters[it.key()].value(v.key(), v.value()));

    // What the stages need from the project, named before any work.
    if (data.container.isNull())
        return fail(ExitFailure, QStringLiteral("run: %1 has no container; make one in the editor or with `segment`").arg(input));
    if (data.letters.isEmpty())
        return fail(ExitFailure, QStringLiteral("run: %1 has no letters; give it a text (`new --text`)").arg(input));
    // Locked glyphs (issue 18): edited by hand, or picked or locked in the editor.
    QVector<int> edited;
    for (const model::WarpedGlyph &g : std::as_const(data.glyphs))
        if (g.isLocked())
            edited << g.letter;
    if (subdivide && !edited.isEmpty() && !parser.isSet(discardOpt) && !lockedPolicy)
        return fail(ExitFailure, QStringLiteral("run --from subdivide: the glyphs of %1 are locked (edited by hand, or picked in the editor) and a new subdivision "
                                                "would discard them; add --locked refit or --locked keep to keep them, run --from warp, or add --discard-edits")
                                     .arg(letterNames(data, edited)));
    const QVector<model::Subregion> oldSubregions = data.subregions;
    const QVector<model::WarpedGlyph> oldGlyphs = data.glyphs;
    if (!subdivide) {
        QSet<int> withRegion;
        for (const model::Subregion &r : std::as_const(data.subregions))
            withRegion.insert(r.letter);
        QVector<int> missing;
        for (int i = 0; i < data.letters.size(); ++i)
            if (!withRegion.contains(i))
                missing << i;
        if (missing.size() == data.letters.size())
            return fail(ExitFailure, QStringLiteral("run --from warp: %1 is not subdivided; run --from subdivide first").arg(input));
        if (!missing.isEmpty())
            return fail(ExitFailure, QStringLiteral("run --from warp: %1 %2 no subregion; run --from subdivide first")
                                         .arg(letterNames(data, missing), missing.size() == 1 ? QStringLiteral("has") : QStringLiteral("have")));
    }

    geometry::GlyphProvider glyphs;
    for (const QString &family : std::as_const(data.typefaces))
        if (!glyphs.fontFile(family, &error))
            return fail(ExitFailure, QStringLiteral("run: ") + error);
    stages::SimpleProgress progress;
    if (subdivide) {
        const std::optional<QVector<QPainterPath>> shapes = geometry::letterShapes(data, glyphs, &error);
        if (!shapes)
            return fail(ExitFailure, QStringLiteral("run: ") + error);
        stages::SubdivisionResult subdivision;
        if (!guarded(QStringLiteral("run: subdivide"), &error, [&] {
                subdivision = subdivideProject(data, *shapes, *context.registry.subdivider(kSubdividerId),
                                               parameters[kSubdividerId], parser.isSet(placeOpt), progress);
            }))
            return fail(ExitFailure, error);
        printNotes(subdivision.notes);
        data.glyphs.clear();
    }

    stages::MatchSettings settings;
    settings.warper = context.registry.warper(kWarperId);
    settings.matcher = context.registry.matcher(kMatcherId);
    settings.warperParameters = parameters[kWarperId];
    settings.matcherParameters = parameters[kMatcherId];
    for (const QString &id : context.registry.loadedIds(plugins::Stage::Warper))
        if (id != kWarperId && parameters[id].value(QStringLiteral("offer"), false).toBool()) {
            stages::Warper *warper = context.registry.warper(id);
            if (!warper)
                return fail(ExitUsage, QStringLiteral("run: ") + context.registry.unavailableMessage(plugins::Stage::Warper, id));
            settings.alternativeWarpers.append({id, warper, parameters[id]});
        }
    if (offered(context.registry, kJudgeId, plugins::Stage::Judge)) {
        settings.judgeParameters = parameters[kJudgeId];
        settings.judgeRerank = settings.judgeParameters.value(QStringLiteral("rerank"), 0).toInt();
        if (settings.judgeRerank > 0) // loaded only to re-rank
            settings.judge = context.registry.judge(kJudgeId);
    }
    settings.alignBaselines = !parser.isSet(freeBaselinesOpt);
    // After a new subdivision the locked glyphs are kept or re-fitted with --locked.
    if (subdivide && lockedPolicy && !edited.isEmpty()) {
        stages::LockedGlyphsOutcome outcome;
        if (!guarded(QStringLiteral("run: locked glyphs"), &error, [&] {
                outcome = stages::restoreLockedGlyphs(data, oldSubregions, oldGlyphs, *lockedPolicy, &glyphs, &settings, progress);
            }))
            return fail(ExitFailure, error);
        QTextStream(stderr) << QStringLiteral("run: %1 the locked glyphs of %2\n")
                                   .arg(*lockedPolicy == stages::LockedGlyphPolicy::Keep ? QStringLiteral("kept") : QStringLiteral("re-fitted"),
                                        letterNames(data, edited));
        for (const stages::LetterFailure &f : std::as_const(outcome.failed))
            QTextStream(stderr) << QStringLiteral("run: warning: %1 (kept as it was)\n").arg(f.message(data));
    }
    // Locked glyphs stay unless --discard-edits (after a new subdivision, only with --locked).
    QSet<int> keptNow;
    for (const model::WarpedGlyph &g : std::as_const(data.glyphs))
        keptNow.insert(g.letter);
    QVector<int> letters;
    for (int i = 0; i < data.letters.size(); ++i)
        if (subdivide ? !keptNow.contains(i) : (parser.isSet(discardOpt) || !edited.contains(i)))
            letters << i;
    QVector<stages::LetterFailure> unmatched;
    if (!letters.isEmpty()) {
        std::optional<QVector<model::WarpedGlyph>> matched;
        QStringList notes;
        if (!guarded(QStringLiteral("run: warp and match"), &error,
                     [&] { matched = stages::matchGlyphs(data, letters, glyphs, settings, progress, &error, &notes, &unmatched); }))
            return fail(ExitFailure, error);
        if (!matched)
            return fail(ExitFailure, QStringLiteral("run: ") + error);
        if (!unmatched.isEmpty() && parser.isSet(strictOpt))
            return fail(ExitFailure, QStringLiteral("run: %1 (--strict: nothing written)").arg(unmatched.first().message(data)));
        printNotes(notes);
        // The glyphs of the letters not matched again stay (in letter order); a letter that
        // could not be matched loses the glyph of its old subregion.
        QSet<int> failedLetters;
        for (const stages::LetterFailure &f : std::as_const(unmatched))
            failedLetters.insert(f.letter);
        data.glyphs = stages::mergeGlyphs(data.glyphs, *matched, failedLetters);
    }
    QSet<int> omitted;
    for (const stages::LetterFailure &f : std::as_const(unmatched)) {
        omitted.insert(f.letter);
        QTextStream(stderr) << QStringLiteral("run: warning: %1; the drawing leaves it out\n").arg(f.message(data));
    }
    if (!edited.isEmpty() && !subdivide && !parser.isSet(discardOpt))
        QTextStream(stderr) << QStringLiteral("run: kept the hand-edited or locked glyphs of %1\n").arg(letterNames(data, edited));

    const std::optional<io::Drawing> drawing = io::buildDrawing(data, context.registry, glyphs, &error, omitted);
    if (!drawing)
        return fail(ExitFailure, QStringLiteral("run: ") + error);
    const std::optional<QByteArray> bytes = io::exportBytes(*drawing, QFileInfo(out).suffix(), exportOptions, &error);
    if (!bytes)
        return fail(ExitFailure, QStringLiteral("run: ") + error);
    io::OutputBatch outputs; // every output written, or none (issue 19, item 7)
    if (parser.isSet(projectOpt))
        outputs.add(parser.value(projectOpt), io::serializeProject(data));
    outputs.add(out, *bytes);
    return commitOutputs(outputs, out);
}

} // namespace callipack::cli
