// SPDX-License-Identifier: GPL-3.0-or-later
// `pack`: every stage in one run, from a container (or a photo with strokes or a matte) and a
// text to a packing, with its side outputs (project, report, labels) written only when all of it
// succeeded.
#include "cli.h"
#include "cli_stage_support.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/io/drawing.h>
#include <callipack/io/export.h>
#include <callipack/stages/allocator.h>
#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/legibility.h>
#include <callipack/stages/subdivision_run.h>
#include <callipack/io/container_image.h>
#include <callipack/io/image_io.h>
#include <callipack/io/project_file.h>
#include <callipack/io/seeds_file.h>
#include <callipack/plugins/plugin_registry.h>

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <cmath>
#include <future>

namespace callipack::cli {

int runPack(Context &context)
{
    QCommandLineParser parser;
    const ContainerOptions containerOpts;
    const QCommandLineOption &containerOpt = containerOpts.container, &insideOpt = containerOpts.inside,
                             &seedsOpt = containerOpts.seeds;
    const TextOptions textOpts;
    const QCommandLineOption constraintsOpt(QStringLiteral("constraints"),
                                            QStringLiteral("Forced-cluster and exclusion curves and word regions: [{\"kind\": \"forced-cluster\"|\"exclusion\", \"points\": [x0, y0, …]} or {\"kind\": \"words\", \"words\": [i, …], \"points\": […]}, …]."),
                                            QStringLiteral("FILE"));
    const QCommandLineOption fontsOpt(QStringLiteral("fonts"), QStringLiteral("Candidate typefaces, comma-separated font families (default: the paper's four)."), QStringLiteral("\"A,B\""));
    const QCommandLineOption casesOpt(QStringLiteral("cases"), QStringLiteral("Candidate cases: lower, upper or lower,upper (default)."), QStringLiteral("LIST"), QStringLiteral("lower,upper"));
    const QCommandLineOption styleOpt(QStringLiteral("style"), QStringLiteral("Rendering style plugin id for every glyph (default style-solid)."), QStringLiteral("ID"), QStringLiteral("style-solid"));
    const QCommandLineOption paramOpt(QStringLiteral("param"), QStringLiteral("A stage parameter, <stage>.<name>=value with stage subdivide, warp, match or style, or <plugin-id>.<name>=value (repeatable)."), QStringLiteral("stage.name=value"));
    const QCommandLineOption outOpt(QStringLiteral("out"), QStringLiteral("Output: .svg, .pdf, .ps, .eps or .png."), QStringLiteral("FILE"));
    const QCommandLineOption layersOpt(QStringLiteral("layers"), QStringLiteral("Comma-separated layers: container, subregions, glyphs (default container,glyphs, as render)."), QStringLiteral("LIST"), QStringLiteral("container,glyphs"));
    const QCommandLineOption scaleOpt(QStringLiteral("scale"), QStringLiteral("PNG pixels per container pixel (default 1)."), QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption projectOpt(QStringLiteral("project"), QStringLiteral("Also write the project (.callipack)."), QStringLiteral("P.callipack"));
    const QCommandLineOption reportOpt(QStringLiteral("report"), QStringLiteral("Also write a JSON report: per glyph its typeface, case, shift, costs, areas, pieces and holes, and what the judge reads; per stage its time."), QStringLiteral("R.json"));
    const QCommandLineOption warpersOpt(QStringLiteral("warpers"), QStringLiteral("Warper plugin ids, comma-separated (default warp-meanvalue; e.g. warp-meanvalue,warp-spine): every candidate glyph is tried with each and the cheapest drawn; warp.<name> sets the first one's parameters, <id>.<name> any one's."), QStringLiteral("LIST"));
    const QCommandLineOption judgeOpt(QStringLiteral("judge"), QStringLiteral("Legibility judge plugin id, or none (default judge-tesseract when it is loaded): reads each glyph for --report and, with judge.rerank=N, re-ranks each letter's N cheapest candidates."), QStringLiteral("ID"));
    const QCommandLineOption freeBaselinesOpt(QStringLiteral("no-baseline-alignment"), QStringLiteral("Leave each glyph where its warp put it, instead of moving (and at most slightly shrinking) the glyphs that leave room in their subregions onto their word's baseline."));
    const QCommandLineOption strictOpt(QStringLiteral("strict"), QStringLiteral("Fail (exit 1, nothing written) when a letter cannot be matched, instead of packing the others with a warning."));
    parser.addOptions({containerOpt, insideOpt, textOpts.text, textOpts.file, textOpts.casePolicy, textOpts.columns, textOpts.shape, seedsOpt, constraintsOpt, fontsOpt, casesOpt, styleOpt, paramOpt, outOpt, layersOpt, scaleOpt, projectOpt, reportOpt, warpersOpt, judgeOpt, freeBaselinesOpt, strictOpt});
    const PhotoOptions photo; // §3.1 in place of --container: segment.<name>=value parameters
    photo.addTo(parser);
    if (auto exit = parseOrExit(parser, context, QStringLiteral("Packs a text into a container: placement, subdivision, warping and matching, style (§3.2–§4).")))
        return *exit;
    if (auto exit = refuseClashingOutputs(parser, {QStringLiteral("out"), QStringLiteral("project"), QStringLiteral("report")}, QStringLiteral("pack")))
        return *exit;
    const QString subdividerId = QStringLiteral("subdivide-levelset");
    // The hull warp alone by default (it reads better than with the spine warp beside it:
    // docs/legibility.md § 3); another loaded warper is offered too when
    // its "offer" parameter is set (--param warp-spine.offer=true).
    QStringList warperIds = parser.isSet(warpersOpt)
        ? parser.value(warpersOpt).split(QLatin1Char(','), Qt::SkipEmptyParts)
        : QStringList{QStringLiteral("warp-meanvalue")};
    if (!parser.isSet(warpersOpt)) {
        for (const QString &id : context.registry.loadedIds(plugins::Stage::Warper)) {
            if (warperIds.contains(id))
                continue;
            for (const QString &p : parser.values(paramOpt))
                if (p.trimmed() == id + QStringLiteral(".offer=true"))
                    warperIds.append(id);
        }
    }
    for (QString &id : warperIds)
        id = id.trimmed();
    warperIds.removeAll(QString());
    warperIds.removeDuplicates();
    if (warperIds.isEmpty())
        return fail(ExitUsage, QStringLiteral("pack: --warpers names no warper"));
    const QString warperId = warperIds.first();
    const QString matcherId = QStringLiteral("match-shapecontext");
    const QString styleId = parser.value(styleOpt);
    const bool fromPhoto = parser.isSet(photo.image);
    const QString segmenter = segmenterId(parser.value(photo.method));
    QVector<Requirement> requirements{{plugins::Stage::Subdivider, subdividerId},
                                      {plugins::Stage::Matcher, matcherId},
                                      {plugins::Stage::RenderStyle, styleId}};
    if (fromPhoto)
        requirements.prepend({plugins::Stage::Segmenter, segmenter});
    for (const QString &id : std::as_const(warperIds))
        requirements.append({plugins::Stage::Warper, id});
    // The judge: the one named, or the bundled one when it is loaded (it is optional: without it
    // nothing is read, and the report says so).
    QString judgeId = parser.isSet(judgeOpt) ? parser.value(judgeOpt).trimmed() : QStringLiteral("judge-tesseract");
    if (judgeId == QLatin1String("none"))
        judgeId.clear();
    if (parser.isSet(judgeOpt) && !judgeId.isEmpty())
        requirements.append({plugins::Stage::Judge, judgeId});
    else if (!judgeId.isEmpty() && !offered(context.registry, judgeId, plugins::Stage::Judge))
        judgeId.clear(); // not installed: nothing is read, and the report says so
    if (auto exit = requirePlugins(context, QStringLiteral("pack"), requirements))
        return *exit;
    if (fromPhoto == parser.isSet(containerOpt))
        return fail(ExitUsage, QStringLiteral("pack: give either --container or --image (with --fg-strokes and --bg-strokes, or --mask)"));
    if (fromPhoto && !photo.hasObject(parser))
        return fail(ExitUsage, QStringLiteral("pack: --image needs --fg-strokes and --bg-strokes, or --mask"));
    if (!textOpts.isSet(parser) || !parser.isSet(outOpt))
        return fail(ExitUsage, QStringLiteral("pack: --container (or --image), --text (or --text-file) and --out are required"));
    const QString out = parser.value(outOpt);
    if (!io::isExportFileName(out))
        return fail(ExitUsage, QStringLiteral("pack: --out must end in .svg, .pdf, .ps, .eps or .png"));
    if (!io::insideModeFromString(parser.value(insideOpt)))
        return fail(ExitUsage, QStringLiteral("pack: --inside must be auto, dark, light or alpha"));
    QString error;
    io::ExportOptions exportOptions;
    if (!parseExportOptions(parser.value(layersOpt), parser.value(scaleOpt), &exportOptions, &error))
        return fail(ExitUsage, QStringLiteral("pack: ") + error);

    // Parameters: "<stage>.<name>" or "<plugin-id>.<name>".
    std::optional<QMap<QString, QVariantMap>> given = parseParams(parser.values(paramOpt), QString(), &error);
    if (!given)
        return fail(ExitUsage, error);
    QMap<QString, QString> stageToPlugin{{QStringLiteral("subdivide"), subdividerId},
                                         {QStringLiteral("warp"), warperId},
                                         {QStringLiteral("match"), matcherId},
                                         {QStringLiteral("style"), styleId}};
    if (fromPhoto)
        stageToPlugin.insert(QStringLiteral("segment"), segmenter);
    if (!judgeId.isEmpty())
        stageToPlugin.insert(QStringLiteral("judge"), judgeId);
    QStringList usedPlugins = stageToPlugin.values();
    for (const QString &id : std::as_const(warperIds))
        if (!usedPlugins.contains(id))
            usedPlugins.append(id);
    QMap<QString, QVariantMap> byPlugin;
    for (auto it = given->constBegin(); it != given->constEnd(); ++it) {
        QVariantMap &target = byPlugin[stageToPlugin.value(it.key(), it.key())];
        for (auto v = it.value().constBegin(); v != it.value().constEnd(); ++v)
            target.insert(v.key(), v.value());
    }
    if (!onlyKnownPlugins(byPlugin, usedPlugins, &error))
        return fail(ExitUsage, error);
    QMap<QString, QVariantMap> parameters;
    for (const QString &id : std::as_const(usedPlugins)) {
        const std::optional<QVariantMap> values = resolveParameters(context, id, byPlugin, &error);
        if (!values)
            return fail(ExitUsage, error);
        parameters.insert(id, *values);
    }

    model::ProjectData data;
    if (parser.isSet(fontsOpt)) {
        data.typefaces.clear();
        for (const QString &f : parser.value(fontsOpt).split(QLatin1Char(','), Qt::SkipEmptyParts))
            data.typefaces.append(f.trimmed());
        if (data.typefaces.isEmpty())
            return fail(ExitUsage, QStringLiteral("pack: --fonts names no typeface"));
    }
    const QStringList cases = parser.value(casesOpt).split(QLatin1Char(','), Qt::SkipEmptyParts);
    data.tryLowerCase = cases.contains(QLatin1String("lower"));
    data.tryUpperCase = cases.contains(QLatin1String("upper"));
    for (const QString &c : cases)
        if (c != QLatin1String("lower") && c != QLatin1String("upper"))
            return fail(ExitUsage, QStringLiteral("pack: --cases takes lower, upper or lower,upper"));
    if (!data.tryLowerCase && !data.tryUpperCase)
        return fail(ExitUsage, QStringLiteral("pack: --cases takes lower, upper or lower,upper"));
    if (!applyTextSettings(parser, textOpts, data, &error))
        return fail(ExitUsage, QStringLiteral("pack: ") + error);
    bool usage = false;
    const std::optional<QString> text = readText(parser, textOpts, &error, &usage);
    if (!text)
        return fail(usage ? ExitUsage : ExitFailure, QStringLiteral("pack: ") + error);

    geometry::GlyphProvider glyphs;
    for (const QString &family : data.typefaces)
        if (!glyphs.fontFile(family, &error))
            return fail(ExitFailure, QStringLiteral("pack: ") + error);
    // The report's judge loads its language data (a quarter of a second for Tesseract) on a
    // thread of its own while the stages run; the report waits for it (docs/legibility.md).
    const stages::Judge *reportJudge = parser.isSet(reportOpt) && !judgeId.isEmpty() ? context.registry.judge(judgeId) : nullptr;
    stages::JudgeSessions judging(reportJudge, reportJudge ? parameters.value(judgeId) : QVariantMap{}, 1);
    std::future<void> judgeOpened;
    if (reportJudge)
        judgeOpened = std::async(std::launch::async, [&judging] { judging.session(0); });
    QElapsedTimer clock;
    clock.start();
    QJsonObject times;
    auto lap = [&](const char *stage) {
        times.insert(QLatin1String(stage), double(clock.nsecsElapsed()) / 1e9);
        clock.restart();
    };

    if (fromPhoto) {
        if (const std::optional<int> exit = segmentPhoto(context, parser, photo, segmenter, parameters[segmenter],
                                                         QStringLiteral("pack"), data))
            return *exit;
        // Past the container no stage reads the photo or the object mask; unless the project
        // is written (it holds both), they go: 120 MB of a 24-megapixel photo (issue 16).
        if (!parser.isSet(projectOpt)) {
            data.sourceImage = QImage();
            data.objectMask = QImage();
        }
        lap("segment");
    } else {
        const std::optional<QImage> container = readContainer(parser.value(containerOpt), parser.value(insideOpt), &error);
        if (!container)
            return fail(ExitFailure, error);
        data.container = *container;
    }
    io::traceContainerAhead(data.container); // for the drawing at the end, beside the stages
    std::optional<QVector<model::Letter>> letters = lettersForWord(*text, data.typefaces, glyphs, &error, parser.values(textOpts.shape));
    if (!letters)
        return fail(ExitFailure, error);
    data.letters = *letters;
    if (parser.isSet(constraintsOpt) && !applyConstraintsFile(parser.value(constraintsOpt), data, &error))
        return fail(ExitFailure, error);
    for (model::Letter &l : data.letters) {
        l.style.styleId = styleId;
        l.style.parameters = byPlugin.value(styleId);
    }
    if (parser.isSet(seedsOpt) && !applySeedsFile(parser.value(seedsOpt), data.letters, &error))
        return fail(ExitFailure, error);
    const std::optional<QVector<QPainterPath>> shapes = geometry::letterShapes(data, glyphs, &error);
    if (!shapes)
        return fail(ExitFailure, error);
    lap("input");

    stages::SimpleProgress progress;
    stages::SubdivisionResult subdivision;
    if (!guarded(QStringLiteral("pack: subdivide"), &error, [&] {
            subdivision = subdivideProject(data, *shapes, *context.registry.subdivider(subdividerId),
                                           parameters[subdividerId], !parser.isSet(seedsOpt), progress);
        }))
        return fail(ExitFailure, error);
    printNotes(subdivision.notes);
    lap("subdivide");

    stages::MatchSettings settings;
    settings.warper = context.registry.warper(warperId);
    settings.matcher = context.registry.matcher(matcherId);
    settings.warperParameters = parameters[warperId];
    settings.matcherParameters = parameters[matcherId];
    for (int w = 1; w < warperIds.size(); ++w)
        settings.alternativeWarpers.append({warperIds[w], context.registry.warper(warperIds[w]), parameters[warperIds[w]]});
    settings.alignBaselines = !parser.isSet(freeBaselinesOpt);
    if (!judgeId.isEmpty()) {
        settings.judgeParameters = parameters[judgeId];
        settings.judgeRerank = settings.judgeParameters.value(QStringLiteral("rerank"), 0).toInt();
        // Loaded only to re-rank (the report's reading loads it above): 20 ms of start-up.
        if (settings.judgeRerank > 0) {
            settings.judge = context.registry.judge(judgeId);
            if (!settings.judge)
                return fail(ExitUsage, QStringLiteral("pack: ") + context.registry.unavailableMessage(plugins::Stage::Judge, judgeId));
        }
    }
    std::optional<QVector<model::WarpedGlyph>> matched;
    QStringList matchNotes;
    QVector<stages::LetterFailure> unmatched;
    if (!guarded(QStringLiteral("pack: warp and match"), &error,
                 [&] { matched = stages::matchGlyphs(data, {}, glyphs, settings, progress, &error, &matchNotes, &unmatched); }))
        return fail(ExitFailure, error);
    if (!matched)
        return fail(ExitFailure, QStringLiteral("pack: ") + error);
    // Issue 15: a letter that cannot be matched does not block the others; --strict makes it fail.
    if (!unmatched.isEmpty() && parser.isSet(strictOpt))
        return fail(ExitFailure, QStringLiteral("pack: %1 (--strict: nothing written)").arg(unmatched.first().message(data)));
    QSet<int> omitted;
    for (const stages::LetterFailure &f : std::as_const(unmatched)) {
        omitted.insert(f.letter);
        QTextStream(stderr) << QStringLiteral("pack: warning: %1; the packing leaves it out\n").arg(f.message(data));
    }
    data.glyphs = *matched;
    printNotes(matchNotes);
    lap("match");

    const std::optional<io::Drawing> drawing = io::buildDrawing(data, context.registry, glyphs, &error, omitted);
    if (!drawing)
        return fail(ExitFailure, QStringLiteral("pack: ") + error);
    const std::optional<QByteArray> bytes = io::exportBytes(*drawing, QFileInfo(out).suffix(), exportOptions, &error);
    if (!bytes)
        return fail(ExitFailure, QStringLiteral("pack: ") + error);
    lap("render");

    io::OutputBatch outputs; // every output written, or none (issue 19, item 7)
    if (parser.isSet(projectOpt))
        outputs.add(parser.value(projectOpt), io::serializeProject(data));
    if (parser.isSet(reportOpt)) {
        // Every glyph's topology, and what the judge reads it as (one session: the report is
        // written once).
        if (judgeOpened.valid())
            judgeOpened.get();
        stages::JudgeSession *reader = judging.session(0);
        QJsonArray glyphRows;
        int torn = 0, right = 0, judged = 0;
        for (const model::WarpedGlyph &g : data.glyphs) {
            const QChar::Category cat = QChar::category(g.chosen.glyph);
            const double regionArea = std::abs(geometry::signedArea(stages::regionPolygon(data.subregions[g.letter].path, 0.25)));
            const double inkArea = geometry::filledArea(g.outline);
            QJsonObject row{
                {QStringLiteral("index"), g.letter},
                {QStringLiteral("letter"), QString(model::codePointToString(data.letters[g.letter].character) + data.letters[g.letter].marks)},
                {QStringLiteral("word"), data.letters[g.letter].word},
                {QStringLiteral("line"), data.letters[g.letter].line},
                {QStringLiteral("glyph"), QString(model::codePointToString(g.chosen.glyph) + data.letters[g.letter].marks)},
                {QStringLiteral("typeface"), g.chosen.fontFamily},
                {QStringLiteral("warper"), g.chosen.warper.isEmpty() ? warperId : g.chosen.warper},
                {QStringLiteral("case"), cat == QChar::Letter_Uppercase ? QStringLiteral("upper") : cat == QChar::Letter_Lowercase ? QStringLiteral("lower") : QStringLiteral("none")},
                {QStringLiteral("shift"), g.chosen.shift},
                {QStringLiteral("shape"), g.chosen.costs.shape},
                {QStringLiteral("orientation"), g.chosen.costs.orientation},
                {QStringLiteral("area"), g.chosen.costs.area},
                {QStringLiteral("total"), g.chosen.costs.total},
                {QStringLiteral("glyphArea"), inkArea},
                {QStringLiteral("regionArea"), regionArea},
                {QStringLiteral("candidates"), g.candidates.size()}};
            // Every candidate's best fit, cheapest first as offered (Fig. 10: each typeface and
            // case in the same subregion).
            QJsonArray alternatives;
            for (const model::GlyphCandidate &c : g.candidates) {
                const QChar::Category cc = QChar::category(c.glyph);
                QJsonObject alternative{
                    {QStringLiteral("typeface"), c.fontFamily},
                    {QStringLiteral("glyph"), model::codePointToString(c.glyph)},
                    {QStringLiteral("case"), cc == QChar::Letter_Uppercase ? QStringLiteral("upper") : cc == QChar::Letter_Lowercase ? QStringLiteral("lower") : QStringLiteral("none")},
                    {QStringLiteral("shift"), c.shift},
                    {QStringLiteral("total"), c.costs.total},
                    {QStringLiteral("torn"), c.torn}};
                if (!c.warper.isEmpty())
                    alternative.insert(QStringLiteral("warper"), c.warper);
                alternatives.append(alternative);
            }
            row.insert(QStringLiteral("alternatives"), alternatives);
            if (const std::optional<stages::GlyphCheck> check = stages::checkGlyph(data, g, glyphs)) {
                row.insert(QStringLiteral("pieces"), check->drawn.pieces);
                row.insert(QStringLiteral("holes"), check->drawn.holes);
                row.insert(QStringLiteral("letterPieces"), check->expected.pieces);
                row.insert(QStringLiteral("letterHoles"), check->expected.holes);
                row.insert(QStringLiteral("whole"), check->whole());
                torn += !check->whole();
            }
            if (reader) {
                QString judgeError;
                const stages::Verdict v = stages::judgeGlyph(*reader, g.outline, g.chosen.glyph, &judgeError);
                row.insert(QStringLiteral("reading"), v.reading == stages::Verdict::Reading::Right ? QStringLiteral("right")
                                                      : v.reading == stages::Verdict::Reading::Wrong ? QStringLiteral("wrong")
                                                                                                      : QStringLiteral("unknown"));
                row.insert(QStringLiteral("read"), v.read);
                row.insert(QStringLiteral("confidence"), v.confidence);
                if (!judgeError.isEmpty())
                    row.insert(QStringLiteral("judgeError"), judgeError);
                judged += v.reading != stages::Verdict::Reading::Unknown;
                right += v.reading == stages::Verdict::Reading::Right;
            }
            glyphRows.append(row);
        }
        QJsonObject summary{{QStringLiteral("glyphs"), data.glyphs.size()}, {QStringLiteral("torn"), torn}};
        if (reader) {
            summary.insert(QStringLiteral("judge"), judgeId);
            summary.insert(QStringLiteral("judged"), judged);
            summary.insert(QStringLiteral("readRight"), right);
        } else if (judgeId.isEmpty()) {
            summary.insert(QStringLiteral("judge"), QStringLiteral("none"));
        } else {
            // The judge could not be opened: no reading, and why.
            summary.insert(QStringLiteral("judge"), judgeId);
            summary.insert(QStringLiteral("judgeError"), judging.error());
            if (!matchNotes.join(QLatin1Char('\n')).contains(QLatin1String("legibility judge")))
                printNotes({QStringLiteral("the legibility judge is not used: %1").arg(judging.error())});
        }
        // The text's words and lines, each with its letters (the glyphs' "index").
        QJsonArray words, lines;
        for (int i = 0; i < data.letters.size(); ++i) {
            const model::Letter &l = data.letters[i];
            const int last = i + 1 == data.letters.size() ? -1 : i + 1;
            const bool wordEnds = last < 0 || data.letters[last].word != l.word;
            const bool lineEnds = last < 0 || data.letters[last].line != l.line;
            if (!wordEnds)
                continue;
            int first = i;
            while (first > 0 && data.letters[first - 1].word == l.word)
                --first;
            QString text;
            QJsonArray letters;
            for (int k = first; k <= i; ++k) {
                text += model::codePointToString(data.letters[k].character) + data.letters[k].marks;
                letters.append(k);
            }
            words.append(QJsonObject{{QStringLiteral("text"), text}, {QStringLiteral("line"), l.line},
                                     {QStringLiteral("letters"), letters}});
            if (!lineEnds)
                continue;
            QStringList lineWords;
            QJsonArray wordIndices, lineLetters;
            for (int w = 0; w < words.size(); ++w) {
                const QJsonObject o = words[w].toObject();
                if (o.value(QStringLiteral("line")).toInt() != l.line)
                    continue;
                lineWords << o.value(QStringLiteral("text")).toString();
                wordIndices.append(w);
            }
            for (int k = 0; k <= i; ++k)
                if (data.letters[k].line == l.line)
                    lineLetters.append(k);
            lines.append(QJsonObject{{QStringLiteral("text"), lineWords.join(QLatin1Char(' '))},
                                     {QStringLiteral("words"), wordIndices},
                                     {QStringLiteral("letters"), lineLetters}});
        }
        QJsonArray unmatchedRows;
        for (const stages::LetterFailure &f : std::as_const(unmatched))
            unmatchedRows.append(QJsonObject{{QStringLiteral("index"), f.letter},
                                             {QStringLiteral("letter"), QString(model::codePointToString(data.letters[f.letter].character) + data.letters[f.letter].marks)},
                                             {QStringLiteral("reason"), f.reason},
                                             {QStringLiteral("remedy"), f.remedy}});
        const QJsonObject report{{QStringLiteral("word"), data.text()},
                                 {QStringLiteral("text"), data.text()},
                                 {QStringLiteral("words"), words},
                                 {QStringLiteral("lines"), lines},
                                 {QStringLiteral("casePolicy"), model::casePolicyName(data.casePolicy)},
                                 {QStringLiteral("textFlow"), data.textFlow == model::TextFlow::Columns ? QStringLiteral("columns") : QStringLiteral("rows")},
                                 {QStringLiteral("container"), QJsonArray{data.container.width(), data.container.height()}},
                                 {QStringLiteral("glyphs"), glyphRows},
                                 {QStringLiteral("legibility"), summary},
                                 {QStringLiteral("seconds"), times},
                                 {QStringLiteral("hugePages"), stages::heapUsesHugePages()},
                                 {QStringLiteral("unmatched"), unmatchedRows},
                                 {QStringLiteral("notes"), QJsonArray::fromStringList(subdivision.notes + matchNotes)}};
        outputs.add(parser.value(reportOpt), QJsonDocument(report).toJson(QJsonDocument::Indented));
    }
    outputs.add(out, *bytes);
    return commitOutputs(outputs, out);
}

} // namespace callipack::cli
