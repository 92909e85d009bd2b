// SPDX-License-Identifier: GPL-3.0-or-later
// The project file (docs/project-format.md): the whole document written as JSON and read back
// strictly, every field checked, versions 1 and 2 accepted; its values' encodings are
// project_json.h's.
#include <callipack/io/image_io.h>
#include <callipack/io/project_file.h>

#include "json_reader.h"
#include "project_json.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

#include <algorithm>
#include <tuple>

namespace callipack::io {

using namespace callipack::model;
using detail::JsonError;
using detail::ObjectReader;
using detail::indexPath;
using namespace detail;

namespace {

ProjectData parseRoot(const QJsonValue &rootValue)
{
    ObjectReader root(rootValue, QString());
    const QString format = root.string(QStringLiteral("format"));
    if (format != QLatin1String(ProjectFormatName))
        fail(QStringLiteral("format"), QStringLiteral("\"%1\" is not a Callipack project (expected \"%2\")")
                                           .arg(format, QLatin1String(ProjectFormatName)));
    const QJsonValue versionValue = root.required(QStringLiteral("version"));
    const int version = detail::readInt(versionValue, QStringLiteral("version"), 0, 1 << 30);
    if (version > ProjectFormatVersion)
        fail(QStringLiteral("version"), QStringLiteral("the file has format version %1, written by a newer Callipack; "
                                                       "this one reads up to version %2")
                                            .arg(version).arg(ProjectFormatVersion));
    if (version < 1)
        fail(QStringLiteral("version"), QStringLiteral("unknown format version %1").arg(version));

    ProjectData d;
    d.sourceImage = normalizedPhoto(imageFromJson(root.required(QStringLiteral("photo")), QStringLiteral("photo")));

    const QJsonArray strokes = root.array(QStringLiteral("strokes"));
    checkCount(strokes.size(), ProjectLimits::strokes, QStringLiteral("strokes"), QStringLiteral("strokes"));
    qint64 strokePoints = 0;
    for (qsizetype i = 0; i < strokes.size(); ++i) {
        ObjectReader o(strokes[i], indexPath(QStringLiteral("strokes"), i));
        Stroke s;
        const QString kind = o.string(QStringLiteral("kind"));
        if (kind == kForeground)
            s.kind = Stroke::Kind::Foreground;
        else if (kind == kBackground)
            s.kind = Stroke::Kind::Background;
        else
            fail(o.pathOf(QStringLiteral("kind")), QStringLiteral("expected \"foreground\" or \"background\", found \"%1\"").arg(kind));
        s.width = o.number(QStringLiteral("width"), 0.1, 1000);
        s.points = pointsFromJson(o.required(QStringLiteral("points")), o.pathOf(QStringLiteral("points")), 1);
        strokePoints += s.points.size();
        checkCount(strokePoints, ProjectLimits::strokePoints, o.pathOf(QStringLiteral("points")), QStringLiteral("stroke points so far"));
        o.finish();
        d.strokes.append(s);
    }

    d.objectMask = normalizedMask(imageFromJson(root.required(QStringLiteral("objectMask")), QStringLiteral("objectMask")));
    checkSameSize(d.sourceImage, QStringLiteral("the photo"), d.objectMask, QStringLiteral("objectMask"));

    {
        ObjectReader o = root.object(QStringLiteral("container"));
        d.containerSettings.blurSigma = o.number(QStringLiteral("blurSigma"), 0, 500);
        d.containerSettings.threshold = o.integer(QStringLiteral("threshold"), 0, 255);
        // Version 4 (issue 15); older files made silhouettes.
        d.containerSettings.mode = ContainerMode::Silhouette;
        if (o.has(QStringLiteral("mode"))) {
            const QString mode = o.string(QStringLiteral("mode"));
            if (mode == QLatin1String("brightness"))
                d.containerSettings.mode = ContainerMode::Brightness;
            else if (mode != QLatin1String("silhouette"))
                fail(o.pathOf(QStringLiteral("mode")),
                     QStringLiteral("expected \"silhouette\" or \"brightness\", found \"%1\"").arg(mode));
        }
        d.container = normalizedContainer(imageFromJson(o.required(QStringLiteral("image")), o.pathOf(QStringLiteral("image"))));
        o.finish();
        checkSameSize(d.objectMask, QStringLiteral("objectMask"), d.container, QStringLiteral("container.image"));
    }

    const QJsonArray letters = root.array(QStringLiteral("letters"));
    if (letters.size() > ProjectLimits::letters)
        fail(QStringLiteral("letters"), QStringLiteral("more than %1 letters").arg(ProjectLimits::letters));
    for (qsizetype i = 0; i < letters.size(); ++i) {
        ObjectReader o(letters[i], indexPath(QStringLiteral("letters"), i));
        Letter l;
        std::tie(l.character, l.marks) = clusterFromJson(o.required(QStringLiteral("character")), o.pathOf(QStringLiteral("character")));
        l.seed.position = QPointF(coordinate(o.required(QStringLiteral("x")), o.pathOf(QStringLiteral("x"))),
                                  coordinate(o.required(QStringLiteral("y")), o.pathOf(QStringLiteral("y"))));
        l.seed.angle = o.number(QStringLiteral("angle"), -36000, 36000);
        // Version 3: the letter's word and line; absent, every letter is in word 0 on line 0.
        if (o.has(QStringLiteral("word")))
            l.word = o.integer(QStringLiteral("word"), 0, 10000);
        if (o.has(QStringLiteral("line")))
            l.line = o.integer(QStringLiteral("line"), 0, 10000);
        if (!d.letters.isEmpty()) {
            const Letter &p = d.letters.last();
            if (l.word != p.word && l.word != p.word + 1)
                fail(o.pathOf(QStringLiteral("word")), QStringLiteral("must be %1 or %2 (the previous letter's word or the next one), found %3")
                                                             .arg(p.word).arg(p.word + 1).arg(l.word));
            if (l.line != p.line && l.line != p.line + 1)
                fail(o.pathOf(QStringLiteral("line")), QStringLiteral("must be %1 or %2 (the previous letter's line or the next one), found %3")
                                                             .arg(p.line).arg(p.line + 1).arg(l.line));
            if (l.line != p.line && l.word == p.word)
                fail(o.pathOf(QStringLiteral("word")), QStringLiteral("a letter on a new line starts a new word (%1), found %2")
                                                             .arg(p.word + 1).arg(l.word));
        } else if (l.word != 0 || l.line != 0) {
            fail(o.pathOf(l.word != 0 ? QStringLiteral("word") : QStringLiteral("line")),
                 QStringLiteral("the first letter is in word 0 on line 0"));
        }
        const double scale = o.number(QStringLiteral("scale"));
        if (!(scale > 0.0) || scale > 1000.0)
            fail(o.pathOf(QStringLiteral("scale")), QStringLiteral("must be greater than 0 and at most 1000, found %1").arg(scale));
        l.seed.scale = scale;
        l.style = styleFromJson(o.required(QStringLiteral("style")), o.pathOf(QStringLiteral("style")));
        // A shape letter (optional fields): its outline and name; its character is U+FFFC.
        if (o.has(QStringLiteral("shape"))) {
            l.shape = pathFromJson(o.required(QStringLiteral("shape")), o.pathOf(QStringLiteral("shape")));
            // An imported shape is traced at 600 px: a few thousand elements (a million hung the editor).
            checkCount(l.shape.elementCount(), ProjectLimits::shapeElements, o.pathOf(QStringLiteral("shape")),
                       QStringLiteral("shape elements"));
            if (l.shape.isEmpty())
                fail(o.pathOf(QStringLiteral("shape")), QStringLiteral("must not be empty"));
            if (l.character != kShapeCharacter)
                fail(o.pathOf(QStringLiteral("character")), QStringLiteral("must be U+FFFC for a shape letter"));
            l.shapeName = o.has(QStringLiteral("shapeName")) ? o.string(QStringLiteral("shapeName")) : QString();
        } else if (l.character == kShapeCharacter) {
            fail(o.pathOf(QStringLiteral("shape")), QStringLiteral("missing field (the letter is U+FFFC, a shape)"));
        }
        o.finish();
        d.letters.append(l);
    }
    const int n = d.letters.size();

    const QJsonArray constraints = root.array(QStringLiteral("constraints"));
    checkCount(constraints.size(), ProjectLimits::constraintCurves, QStringLiteral("constraints"), QStringLiteral("constraint curves"));
    qint64 constraintPoints = 0;
    for (qsizetype i = 0; i < constraints.size(); ++i) {
        ObjectReader o(constraints[i], indexPath(QStringLiteral("constraints"), i));
        ConstraintCurve c;
        const QString kind = o.string(QStringLiteral("kind"));
        if (kind == kForced)
            c.kind = ConstraintCurve::Kind::ForcedCluster;
        else if (kind == kExclusion)
            c.kind = ConstraintCurve::Kind::Exclusion;
        else if (kind == QLatin1String("words")) // version 3
            c.kind = ConstraintCurve::Kind::WordRegion;
        else
            fail(o.pathOf(QStringLiteral("kind")), QStringLiteral("expected \"forced-cluster\", \"exclusion\" or \"words\", found \"%1\"").arg(kind));
        c.polygon = pointsFromJson(o.required(QStringLiteral("points")), o.pathOf(QStringLiteral("points")), 3);
        constraintPoints += c.polygon.size();
        checkCount(constraintPoints, ProjectLimits::constraintPoints, o.pathOf(QStringLiteral("points")), QStringLiteral("constraint curve points so far"));
        if (c.kind == ConstraintCurve::Kind::WordRegion) {
            const QJsonArray words = o.array(QStringLiteral("words"));
            const QString path = o.pathOf(QStringLiteral("words"));
            const int wordCount = d.letters.isEmpty() ? 0 : d.letters.last().word + 1;
            if (words.isEmpty())
                fail(path, QStringLiteral("names no word"));
            for (qsizetype k = 0; k < words.size(); ++k) {
                const int w = detail::readInt(words[k], indexPath(path, k), 0, 10000);
                if (w >= wordCount)
                    fail(indexPath(path, k), QStringLiteral("word %1 does not exist (the text has %2 words)").arg(w).arg(wordCount));
                if (!c.words.isEmpty() && w <= c.words.last())
                    fail(indexPath(path, k), QStringLiteral("word indices must be distinct and ascending"));
                c.words.append(w);
            }
        }
        if (o.has(QStringLiteral("automatic"))) // version 2
            c.automatic = o.boolean(QStringLiteral("automatic"));
        o.finish();
        d.constraints.append(c);
    }

    auto letterIndex = [n](ObjectReader &o, QSet<int> &seen) {
        const QString p = o.pathOf(QStringLiteral("letter"));
        if (n == 0)
            fail(p, QStringLiteral("there are no letters to refer to"));
        const int letter = o.integer(QStringLiteral("letter"), 0, n - 1);
        if (seen.contains(letter))
            fail(p, QStringLiteral("letter %1 appears twice").arg(letter));
        seen.insert(letter);
        return letter;
    };

    QSet<int> seenSubregions;
    const QJsonArray subregions = root.array(QStringLiteral("subregions"));
    for (qsizetype i = 0; i < subregions.size(); ++i) {
        ObjectReader o(subregions[i], indexPath(QStringLiteral("subregions"), i));
        Subregion s;
        s.letter = letterIndex(o, seenSubregions);
        s.path = pathFromJson(o.required(QStringLiteral("path")), o.pathOf(QStringLiteral("path")));
        o.finish();
        d.subregions.append(s);
    }

    QSet<int> seenGlyphs;
    const QJsonArray glyphs = root.array(QStringLiteral("glyphs"));
    for (qsizetype i = 0; i < glyphs.size(); ++i) {
        ObjectReader o(glyphs[i], indexPath(QStringLiteral("glyphs"), i));
        WarpedGlyph g;
        g.letter = letterIndex(o, seenGlyphs);
        g.sampleCount = o.integer(QStringLiteral("samples"), 3, 100000);
        g.chosen = candidateFromJson(o.required(QStringLiteral("chosen")), o.pathOf(QStringLiteral("chosen")), g.sampleCount);
        if ((g.chosen.glyph == kShapeCharacter) != d.letters[g.letter].isShape())
            fail(o.pathOf(QStringLiteral("chosen")), d.letters[g.letter].isShape()
                                                      ? QStringLiteral("letter %1 is a shape: its glyph must be U+FFFC").arg(g.letter)
                                                      : QStringLiteral("letter %1 is no shape: its glyph cannot be U+FFFC").arg(g.letter));
        g.outline = pathFromJson(o.required(QStringLiteral("outline")), o.pathOf(QStringLiteral("outline")));
        g.handEdited = o.boolean(QStringLiteral("handEdited"));
        g.locked = o.has(QStringLiteral("locked")) && o.boolean(QStringLiteral("locked")); // issue 18
        const QJsonArray candidates = o.array(QStringLiteral("candidates"));
        checkCount(candidates.size(), ProjectLimits::candidatesPerGlyph, o.pathOf(QStringLiteral("candidates")), QStringLiteral("candidates"));
        for (qsizetype k = 0; k < candidates.size(); ++k)
            g.candidates.append(candidateFromJson(candidates[k], indexPath(o.pathOf(QStringLiteral("candidates")), k), g.sampleCount));
        o.finish();
        d.glyphs.append(g);
    }

    {
        ObjectReader o = root.object(QStringLiteral("candidates"));
        const QJsonArray faces = o.array(QStringLiteral("typefaces"));
        checkCount(faces.size(), ProjectLimits::typefaces, o.pathOf(QStringLiteral("typefaces")), QStringLiteral("typefaces"));
        d.typefaces.clear();
        for (qsizetype i = 0; i < faces.size(); ++i) {
            const QString p = indexPath(o.pathOf(QStringLiteral("typefaces")), i);
            const QString family = detail::readString(faces[i], p);
            if (family.trimmed().isEmpty())
                fail(p, QStringLiteral("must name a font family"));
            d.typefaces.append(family);
        }
        d.tryLowerCase = o.boolean(QStringLiteral("lowerCase"));
        d.tryUpperCase = o.boolean(QStringLiteral("upperCase"));
        // Version 3; an older file chose each letter's case on its own.
        d.casePolicy = CasePolicy::PerLetter;
        if (o.has(QStringLiteral("casePolicy"))) {
            const QString name = o.string(QStringLiteral("casePolicy"));
            const std::optional<CasePolicy> policy = casePolicyFromName(name);
            if (!policy)
                fail(o.pathOf(QStringLiteral("casePolicy")),
                     QStringLiteral("expected \"per-letter\", \"per-word\", \"per-text\" or \"as-typed\", found \"%1\"").arg(name));
            d.casePolicy = *policy;
        }
        o.finish();
    }

    {
        const QJsonValue value = root.required(QStringLiteral("stageParameters"));
        ObjectReader o(value, QStringLiteral("stageParameters"));
        const QJsonObject obj = value.toObject();
        for (auto it = obj.constBegin(); it != obj.constEnd(); ++it) {
            if (!isPluginId(it.key()))
                fail(o.pathOf(it.key()), QStringLiteral("\"%1\" is not a plugin id").arg(it.key()));
            const QVariantMap values = parametersFromJson(o.required(it.key()), o.pathOf(it.key()));
            if (!values.isEmpty())
                d.stageParameters.insert(it.key(), values);
        }
        o.finish();
    }
    // Version 4; an older file's text runs in rows.
    d.textFlow = TextFlow::Rows;
    if (root.has(QStringLiteral("textFlow"))) {
        const QString name = root.string(QStringLiteral("textFlow"));
        if (name == QLatin1String("columns"))
            d.textFlow = TextFlow::Columns;
        else if (name != QLatin1String("rows"))
            fail(QStringLiteral("textFlow"),
                 QStringLiteral("expected \"rows\" or \"columns\", found \"%1\"").arg(name));
    }
    // Version 5 (issue 18): the editor's layers hidden and locked when the file was saved.
    if (root.has(QStringLiteral("view"))) {
        ObjectReader o(root.required(QStringLiteral("view")), QStringLiteral("view"));
        static const QStringList kLayers = {QStringLiteral("photo"), QStringLiteral("container"), QStringLiteral("subregions"),
                                            QStringLiteral("glyphs"), QStringLiteral("letters"), QStringLiteral("strokes"),
                                            QStringLiteral("constraints"), QStringLiteral("guides")};
        auto layers = [&](const QString &key) {
            QStringList names;
            if (!o.has(key))
                return names;
            const QJsonArray array = o.array(key);
            for (qsizetype i = 0; i < array.size(); ++i) {
                const QString name = detail::readString(array[i], indexPath(o.pathOf(key), i));
                if (!kLayers.contains(name))
                    fail(indexPath(o.pathOf(key), i), QStringLiteral("\"%1\" is not a layer (%2)").arg(name, kLayers.join(QStringLiteral(", "))));
                if (!names.contains(name))
                    names.append(name);
            }
            std::sort(names.begin(), names.end());
            return names;
        };
        d.hiddenLayers = layers(QStringLiteral("hidden"));
        d.lockedLayers = layers(QStringLiteral("locked"));
        o.finish();
    }
    root.finish();
    return d;
}

} // namespace

QByteArray serializeProject(const ProjectData &d)
{
    QJsonObject root;
    root.insert(QStringLiteral("format"), QLatin1String(ProjectFormatName));
    root.insert(QStringLiteral("version"), ProjectFormatVersion);
    root.insert(QStringLiteral("photo"), imageToJson(d.sourceImage));
    QJsonArray strokes;
    for (const Stroke &s : d.strokes)
        strokes.append(QJsonObject{{QStringLiteral("kind"), s.kind == Stroke::Kind::Foreground ? kForeground : kBackground},
                                   {QStringLiteral("width"), s.width},
                                   {QStringLiteral("points"), pointsToJson(s.points)}});
    root.insert(QStringLiteral("strokes"), strokes);
    root.insert(QStringLiteral("objectMask"), imageToJson(d.objectMask));
    root.insert(QStringLiteral("container"),
                QJsonObject{{QStringLiteral("blurSigma"), d.containerSettings.blurSigma},
                            {QStringLiteral("threshold"), d.containerSettings.threshold},
                            {QStringLiteral("mode"), d.containerSettings.mode == ContainerMode::Brightness ? QStringLiteral("brightness")
                                                                                                          : QStringLiteral("silhouette")},
                            {QStringLiteral("image"), imageToJson(d.container)}});
    QJsonArray letters;
    for (const Letter &l : d.letters) {
        QJsonObject letter{{QStringLiteral("character"), QString(codePointToString(l.character) + l.marks)},
                           {QStringLiteral("x"), l.seed.position.x()},
                           {QStringLiteral("y"), l.seed.position.y()},
                           {QStringLiteral("angle"), l.seed.angle},
                           {QStringLiteral("word"), l.word},
                           {QStringLiteral("line"), l.line},
                           {QStringLiteral("scale"), l.seed.scale},
                           {QStringLiteral("style"), styleToJson(l.style)}};
        if (l.isShape()) {
            letter.insert(QStringLiteral("shape"), pathToJson(l.shape));
            letter.insert(QStringLiteral("shapeName"), l.shapeName);
        }
        letters.append(letter);
    }
    root.insert(QStringLiteral("letters"), letters);
    root.insert(QStringLiteral("textFlow"), d.textFlow == TextFlow::Columns ? QStringLiteral("columns") : QStringLiteral("rows"));
    QJsonArray constraints;
    for (const ConstraintCurve &c : d.constraints) {
        QJsonObject curve{{QStringLiteral("kind"), c.kind == ConstraintCurve::Kind::ForcedCluster ? kForced
                                                   : c.kind == ConstraintCurve::Kind::Exclusion   ? kExclusion
                                                                                                  : QStringLiteral("words")},
                          {QStringLiteral("points"), pointsToJson(c.polygon)}};
        if (c.kind == ConstraintCurve::Kind::WordRegion) {
            QJsonArray words;
            for (const int w : c.words)
                words.append(w);
            curve.insert(QStringLiteral("words"), words);
        }
        if (c.automatic)
            curve.insert(QStringLiteral("automatic"), true);
        constraints.append(curve);
    }
    root.insert(QStringLiteral("constraints"), constraints);
    QJsonArray subregions;
    for (const Subregion &s : d.subregions)
        subregions.append(QJsonObject{{QStringLiteral("letter"), s.letter}, {QStringLiteral("path"), pathToJson(s.path)}});
    root.insert(QStringLiteral("subregions"), subregions);
    QJsonArray glyphs;
    for (const WarpedGlyph &g : d.glyphs) {
        QJsonArray candidates;
        for (const GlyphCandidate &c : g.candidates)
            candidates.append(candidateToJson(c));
        QJsonObject glyph{{QStringLiteral("letter"), g.letter},
                          {QStringLiteral("samples"), g.sampleCount},
                          {QStringLiteral("chosen"), candidateToJson(g.chosen)},
                          {QStringLiteral("outline"), pathToJson(g.outline)},
                          {QStringLiteral("handEdited"), g.handEdited},
                          {QStringLiteral("candidates"), candidates}};
        // Written only when true, so files without locks stay as before.
        if (g.locked)
            glyph.insert(QStringLiteral("locked"), true);
        glyphs.append(glyph);
    }
    root.insert(QStringLiteral("glyphs"), glyphs);
    root.insert(QStringLiteral("candidates"),
                QJsonObject{{QStringLiteral("typefaces"), QJsonArray::fromStringList(d.typefaces)},
                            {QStringLiteral("lowerCase"), d.tryLowerCase},
                            {QStringLiteral("casePolicy"), casePolicyName(d.casePolicy)},
                            {QStringLiteral("upperCase"), d.tryUpperCase}});
    QJsonObject stage;
    for (auto it = d.stageParameters.constBegin(); it != d.stageParameters.constEnd(); ++it)
        stage.insert(it.key(), parametersToJson(it.value()));
    root.insert(QStringLiteral("stageParameters"), stage);
    if (!d.hiddenLayers.isEmpty() || !d.lockedLayers.isEmpty()) { // version 5; absent: all shown
        QStringList hidden = d.hiddenLayers, locked = d.lockedLayers;
        std::sort(hidden.begin(), hidden.end());
        std::sort(locked.begin(), locked.end());
        QJsonObject view;
        if (!hidden.isEmpty())
            view.insert(QStringLiteral("hidden"), QJsonArray::fromStringList(hidden));
        if (!locked.isEmpty())
            view.insert(QStringLiteral("locked"), QJsonArray::fromStringList(locked));
        root.insert(QStringLiteral("view"), view);
    }
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::optional<ProjectData> parseProject(const QByteArray &bytes, QString *error)
{
    auto setError = [&](const QString &message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (bytes.isEmpty())
        return setError(QStringLiteral("the file is empty"));
    if (bytes.size() > maxFileBytes)
        return setError(QStringLiteral("larger than %1 MB (ProjectLimits::fileBytes)").arg(maxFileBytes / (1024 * 1024)));
    // JSON values cost Qt about 16 bytes each however short they are written: a file of millions
    // of tiny numbers is refused by counting its separators before it is parsed (the budget of
    // points allows 4 million points, 8 million numbers, and the elements around them).
    constexpr qsizetype kMaxValues = 24'000'000;
    if (const qsizetype values = bytes.count(','); values > kMaxValues)
        return setError(QStringLiteral("holds over %1 JSON values (%2); a project holds at most %3 points")
                            .arg(kMaxValues)
                            .arg(values)
                            .arg(ProjectLimits::points));
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return setError(QStringLiteral("not valid JSON at byte %1: %2").arg(parseError.offset).arg(parseError.errorString()));
    if (!doc.isObject())
        return setError(QStringLiteral("expected a JSON object at the top level"));
    resetPointCount();
    try {
        return parseRoot(doc.object());
    } catch (const JsonError &e) {
        return setError(e.text());
    }
}

bool saveProject(const ProjectData &project, const QString &fileName, QString *error)
{
    return writeFileAtomically(fileName, serializeProject(project), error);
}

std::optional<ProjectData> loadProject(const QString &fileName, QString *error)
{
    QFile file(fileName);
    auto setError = [&](const QString &message) {
        if (error)
            *error = fileName + QStringLiteral(": ") + message;
        return std::nullopt;
    };
    if (!QFileInfo(fileName).isFile())
        return setError(QStringLiteral("no such file"));
    if (!file.open(QIODevice::ReadOnly))
        return setError(QStringLiteral("cannot open (%1)").arg(file.errorString()));
    if (file.size() > maxFileBytes)
        return setError(QStringLiteral("the file is larger than %1 MB (ProjectLimits::fileBytes)").arg(maxFileBytes / (1024 * 1024)));
    const QByteArray bytes = file.readAll();
    QString message;
    std::optional<ProjectData> data = parseProject(bytes, &message);
    if (!data)
        return setError(message);
    return data;
}

} // namespace callipack::io
