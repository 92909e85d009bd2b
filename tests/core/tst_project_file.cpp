// SPDX-License-Identifier: GPL-3.0-or-later
// Project files: byte-identical round trips, strict validation naming the bad field, atomic writes.
#include "test_projects.h"

#include <callipack/io/image_io.h>
#include <callipack/io/project_file.h>
#include <callipack/model/document.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <functional>

using namespace callipack;
using namespace callipack::model;

using Mutate = std::function<void(QJsonObject &)>;
Q_DECLARE_METATYPE(Mutate)

namespace {

QJsonObject richJson()
{
    return QJsonDocument::fromJson(io::serializeProject(tests::richProject())).object();
}

// Applies f to the object at a path of keys and indexes inside root.
void edit(QJsonObject &root, const QStringList &path, const std::function<void(QJsonValueRef)> &f)
{
    std::function<void(QJsonValueRef, int)> walk = [&](QJsonValueRef ref, int depth) {
        if (depth == path.size()) {
            f(ref);
            return;
        }
        bool isIndex = false;
        const int index = path[depth].toInt(&isIndex);
        if (isIndex) {
            QJsonArray a = ref.toArray();
            walk(a[index], depth + 1);
            ref = a;
        } else {
            QJsonObject o = ref.toObject();
            walk(o[path[depth]], depth + 1);
            ref = o;
        }
    };
    QJsonValue rootValue(root);
    QJsonObject holder{{QStringLiteral("r"), root}};
    walk(holder[QStringLiteral("r")], 0);
    root = holder[QStringLiteral("r")].toObject();
}

Mutate setAt(const QStringList &path, const QJsonValue &value)
{
    return [=](QJsonObject &root) { edit(root, path, [&](QJsonValueRef ref) { ref = value; }); };
}

Mutate removeAt(const QStringList &path)
{
    return [=](QJsonObject &root) {
        QStringList parent = path;
        const QString key = parent.takeLast();
        edit(root, parent, [&](QJsonValueRef ref) {
            QJsonObject o = ref.toObject();
            o.remove(key);
            ref = o;
        });
    };
}

} // namespace

class tst_ProjectFile : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void roundTripIsByteIdentical();
    void roundTripKeepsEveryField();
    void emptyProjectRoundTrips();
    void clustersAndColumnsRoundTrip();
    void bundledSampleRoundTrips();
    void versionOneFileOpensUnchanged();
    void rejectsMalformedDocuments_data();
    void rejectsMalformedDocuments();
    void rejectsMalformedFields_data();
    void rejectsMalformedFields();
    void rejectsStringsNoFileCanHold_data();
    void rejectsStringsNoFileCanHold();
    void millionsOfTinyValuesAreRefusedBeforeParsing();
    void locksAndViewRoundTrip();
    void saveIsAtomic();
    void documentTracksCleanState();
};

void tst_ProjectFile::roundTripIsByteIdentical()
{
    const QByteArray first = io::serializeProject(tests::richProject());
    QString error;
    const std::optional<ProjectData> loaded = io::parseProject(first, &error);
    QVERIFY2(loaded, qPrintable(error));
    const QByteArray second = io::serializeProject(*loaded);
    QCOMPARE(second, first);

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.callipack"));
    QVERIFY2(io::saveProject(*loaded, path, &error), qPrintable(error));
    const std::optional<ProjectData> reread = io::loadProject(path, &error);
    QVERIFY2(reread, qPrintable(error));
    QCOMPARE(io::serializeProject(*reread), first);
}

void tst_ProjectFile::roundTripKeepsEveryField()
{
    const ProjectData original = tests::richProject();
    QString error;
    const std::optional<ProjectData> loaded = io::parseProject(io::serializeProject(original), &error);
    QVERIFY2(loaded, qPrintable(error));
    QCOMPARE(loaded->sourceImage, original.sourceImage);
    QCOMPARE(loaded->strokes, original.strokes);
    QCOMPARE(loaded->objectMask, original.objectMask);
    QCOMPARE(loaded->container, original.container);
    QVERIFY(loaded->containerSettings == original.containerSettings);
    QVERIFY(loaded->letters == original.letters);
    QCOMPARE(loaded->text(), QStringLiteral("añ\U0001D49C"));
    QVERIFY(loaded->constraints == original.constraints);
    QVERIFY(loaded->subregions == original.subregions);
    QCOMPARE(loaded->glyphs[0].candidates[1].shiftCosts.size(), 100);
    QVERIFY(std::isnan(loaded->glyphs[0].candidates[1].shiftCosts[40]));
    QCOMPARE(loaded->glyphs[0].candidates[1].shiftRanks, original.glyphs[0].candidates[1].shiftRanks);
    QVERIFY(loaded->glyphs == original.glyphs);
    QCOMPARE(loaded->glyphs[0].outline.fillRule(), Qt::OddEvenFill);
    QCOMPARE(loaded->typefaces, original.typefaces);
    QCOMPARE(loaded->tryUpperCase, false);
    QVERIFY(loaded->stageParameters == original.stageParameters);
    QVERIFY(*loaded == original);
}

void tst_ProjectFile::clustersAndColumnsRoundTrip()
{
    // Version 4: a letter of two code points (n + U+0308, no precomposed form) and columns.
    ProjectData d = tests::richProject();
    d.letters = lettersForText(QStringLiteral("n\u0308a q"));
    d.subregions.clear();
    d.glyphs.clear();
    d.constraints.clear();
    d.textFlow = TextFlow::Columns;
    const QByteArray bytes = io::serializeProject(d);
    QVERIFY(bytes.contains("\"textFlow\": \"columns\""));
    QString error;
    const std::optional<ProjectData> loaded = io::parseProject(bytes, &error);
    QVERIFY2(loaded, qPrintable(error));
    QCOMPARE(loaded->letters[0].character, U'n');
    QCOMPARE(loaded->letters[0].marks, QStringLiteral("\u0308"));
    QCOMPARE(loaded->text(), QStringLiteral("n\u0308a q"));
    QCOMPARE(loaded->textFlow, TextFlow::Columns);
    QVERIFY(*loaded == d);
    // A file without the field (version 3 and older) runs in rows.
    QJsonObject root = QJsonDocument::fromJson(bytes).object();
    root.remove(QStringLiteral("textFlow"));
    root[QStringLiteral("version")] = 3;
    const std::optional<ProjectData> older = io::parseProject(QJsonDocument(root).toJson(), &error);
    QVERIFY2(older, qPrintable(error));
    QCOMPARE(older->textFlow, TextFlow::Rows);
    // Version 4: a container made by brightness (issue 15); a file without a mode made a silhouette.
    d.containerSettings.mode = ContainerMode::Brightness;
    d.containerSettings.threshold = 32;
    const QByteArray bright = io::serializeProject(d);
    QVERIFY(bright.contains("\"mode\": \"brightness\""));
    const std::optional<ProjectData> reloaded = io::parseProject(bright, &error);
    QVERIFY2(reloaded, qPrintable(error));
    QVERIFY(reloaded->containerSettings == d.containerSettings);
    QCOMPARE(older->containerSettings.mode, ContainerMode::Silhouette);
}

void tst_ProjectFile::emptyProjectRoundTrips()
{
    const QByteArray bytes = io::serializeProject(ProjectData());
    QString error;
    const std::optional<ProjectData> loaded = io::parseProject(bytes, &error);
    QVERIFY2(loaded, qPrintable(error));
    QVERIFY(*loaded == ProjectData());
    QCOMPARE(io::serializeProject(*loaded), bytes);
}

void tst_ProjectFile::bundledSampleRoundTrips()
{
    QFile file(QStringLiteral(CALLIPACK_SOURCE_DIR "/resources/sample/sample.callipack"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    QString error;
    const std::optional<ProjectData> sample = io::parseProject(bytes, &error);
    QVERIFY2(sample, qPrintable(error));
    QVERIFY(!sample->container.isNull());
    QCOMPARE(sample->text(), QStringLiteral("elephant"));
    const QByteArray again = io::serializeProject(*sample);
    if (again != bytes) {
        QFile out(QDir::temp().filePath(QStringLiteral("sample-roundtrip.callipack")));
        if (out.open(QIODevice::WriteOnly))
            out.write(again);
        qWarning("round trip written to %s", qPrintable(out.fileName()));
    }
    QCOMPARE(again, bytes);
}

void tst_ProjectFile::versionOneFileOpensUnchanged()
{
    // A file of format version 1, written by Callipack before issue 13 (`callipack-cli pack
    // --project` of "ab" in an ellipse): it opens as it was — no automatic curves, no candidate
    // marked torn, every letter in word 0 on line 0, rows — and is saved as version 4, which opens to
    // the same project.
    QFile file(QStringLiteral(CALLIPACK_TEST_DATA "/projects/version1.callipack"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    QVERIFY(bytes.contains("\"version\": 1"));
    QString error;
    const std::optional<ProjectData> old = io::parseProject(bytes, &error);
    QVERIFY2(old, qPrintable(error));
    QCOMPARE(old->text(), QStringLiteral("ab"));
    QCOMPARE(old->subregions.size(), 2);
    QCOMPARE(old->glyphs.size(), 2);
    for (const ConstraintCurve &c : old->constraints)
        QVERIFY(!c.automatic);
    for (const WarpedGlyph &g : old->glyphs) {
        QVERIFY(!g.chosen.torn);
        QVERIFY(!g.candidates.isEmpty());
        for (const GlyphCandidate &c : g.candidates)
            QVERIFY(!c.torn);
    }
    const QByteArray saved = io::serializeProject(*old);
    for (const Letter &l : old->letters) {
        QCOMPARE(l.word, 0);
        QCOMPARE(l.line, 0);
    }
    QVERIFY(saved.contains("\"version\": 5"));
    QVERIFY(!saved.contains("\"view\"") && !saved.contains("\"locked\"")); // version 5's fields only when set
    QVERIFY(saved.contains("\"textFlow\": \"rows\""));
    const std::optional<ProjectData> again = io::parseProject(saved, &error);
    QVERIFY2(again, qPrintable(error));
    QVERIFY(*again == *old);
}

void tst_ProjectFile::locksAndViewRoundTrip()
{
    // Version 5 (issue 18): a glyph's lock and the editor's layers.
    ProjectData d = tests::richProject();
    d.glyphs[0].locked = true;
    d.hiddenLayers = {QStringLiteral("strokes"), QStringLiteral("photo")};
    d.lockedLayers = {QStringLiteral("container")};
    const QByteArray bytes = io::serializeProject(d);
    QVERIFY(bytes.contains("\"locked\": true"));
    QVERIFY(bytes.contains("\"view\""));
    QString error;
    const std::optional<ProjectData> loaded = io::parseProject(bytes, &error);
    QVERIFY2(loaded, qPrintable(error));
    QVERIFY(loaded->glyphs[0].locked);
    QCOMPARE(loaded->hiddenLayers, (QStringList{QStringLiteral("photo"), QStringLiteral("strokes")})); // sorted
    QCOMPARE(loaded->lockedLayers, QStringList{QStringLiteral("container")});
    QCOMPARE(io::serializeProject(*loaded), bytes);
    // A layer the editor does not have is refused, named.
    QJsonObject root = QJsonDocument::fromJson(bytes).object();
    QJsonObject view = root.value(QStringLiteral("view")).toObject();
    view.insert(QStringLiteral("hidden"), QJsonArray{QStringLiteral("photo"), QStringLiteral("sketches")});
    root.insert(QStringLiteral("view"), view);
    QVERIFY(!io::parseProject(QJsonDocument(root).toJson(), &error));
    QVERIFY2(error.contains(QStringLiteral("view.hidden[1]")) && error.contains(QStringLiteral("not a layer")), qPrintable(error));
}

void tst_ProjectFile::rejectsMalformedDocuments_data()
{
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("message");
    QTest::newRow("zero bytes") << QByteArray() << QStringLiteral("the file is empty");
    QTest::newRow("invalid json") << QByteArray("{\"format\": ") << QStringLiteral("not valid JSON at byte");
    QTest::newRow("array at top") << QByteArray("[1, 2]") << QStringLiteral("expected a JSON object at the top level");
    QTest::newRow("wrong shape") << QByteArray("{\"hello\": 1}") << QStringLiteral("format: missing field");
    QTest::newRow("other format") << QByteArray("{\"format\": \"svg\", \"version\": 1}")
                                  << QStringLiteral("format: \"svg\" is not a Callipack project");
    QTest::newRow("future version") << QByteArray("{\"format\": \"callipack-project\", \"version\": 7}")
                                    << QStringLiteral("version: the file has format version 7, written by a newer Callipack");
    QTest::newRow("version zero") << QByteArray("{\"format\": \"callipack-project\", \"version\": 0}")
                                  << QStringLiteral("version: unknown format version 0");
    QTest::newRow("binary garbage") << QByteArray("\x89PNG\r\n\x1a\n\0\0\0", 11) << QStringLiteral("not valid JSON");
}

void tst_ProjectFile::rejectsMalformedDocuments()
{
    QFETCH(QByteArray, bytes);
    QFETCH(QString, message);
    QString error;
    QVERIFY(!io::parseProject(bytes, &error));
    QVERIFY2(error.contains(message), qPrintable(error));
}

void tst_ProjectFile::rejectsMalformedFields_data()
{
    QTest::addColumn<Mutate>("mutate");
    QTest::addColumn<QString>("message");
    auto S = [](const char *s) { return QString::fromUtf8(s); };
    QTest::newRow("letters deleted") << removeAt({S("letters")}) << S("letters: missing field");
    QTest::newRow("letters not array") << setAt({S("letters")}, S("abc")) << S("letters: expected an array, found a string");
    QTest::newRow("scale deleted") << removeAt({S("letters"), S("1"), S("scale")}) << S("letters[1].scale: missing field");
    QTest::newRow("scale negative") << setAt({S("letters"), S("1"), S("scale")}, -2) << S("letters[1].scale: must be greater than 0");
    QTest::newRow("scale zero") << setAt({S("letters"), S("0"), S("scale")}, 0) << S("letters[0].scale: must be greater than 0");
    QTest::newRow("x huge") << setAt({S("letters"), S("0"), S("x")}, 1e300) << S("letters[0].x: 1e+300 is outside the allowed range");
    QTest::newRow("x string") << setAt({S("letters"), S("0"), S("x")}, S("12")) << S("letters[0].x: expected a number, found a string");
    QTest::newRow("x null (NaN)") << setAt({S("letters"), S("0"), S("x")}, QJsonValue::Null) << S("letters[0].x: expected a number, found null");
    QTest::newRow("character two") << setAt({S("letters"), S("0"), S("character")}, S("ab")) << S("letters[0].character: must hold one letter (one grapheme cluster), found \"ab\"");
    QTest::newRow("character not NFC") << setAt({S("letters"), S("0"), S("character")}, S("e\u0301")) << S("letters[0].character: must be in Unicode normalisation form C");
    QTest::newRow("candidate glyph two") << setAt({S("glyphs"), S("0"), S("chosen"), S("glyph")}, S("n\u0308")) << S("glyphs[0].chosen.glyph: must hold exactly one character, found 2");
    QTest::newRow("text flow") << setAt({S("textFlow")}, S("spiral")) << S("textFlow: expected \"rows\" or \"columns\", found \"spiral\"");
    QTest::newRow("container mode") << setAt({S("container"), S("mode")}, S("posterised")) << S("container.mode: expected \"silhouette\" or \"brightness\", found \"posterised\"");
    QTest::newRow("character space") << setAt({S("letters"), S("0"), S("character")}, S(" ")) << S("letters[0].character: ' ' (U+0020) is not a letter");
    QTest::newRow("unknown field") << setAt({S("letters"), S("0"), S("colour")}, 1) << S("letters[0].colour: unknown field");
    QTest::newRow("style id bad") << setAt({S("letters"), S("2"), S("style"), S("id")}, S("../evil")) << S("letters[2].style.id: \"../evil\" is not a plugin id");
    QTest::newRow("style param object") << setAt({S("letters"), S("2"), S("style"), S("parameters"), S("amplitude")}, QJsonObject())
                                        << S("letters[2].style.parameters.amplitude: a parameter value must be a number");
    QTest::newRow("guide curve one point") << setAt({S("letters"), S("2"), S("style"), S("guideCurves"), S("0")}, QJsonArray{1, 2})
                                           << S("letters[2].style.guideCurves[0]: needs at least 2 points");
    QTest::newRow("odd points") << setAt({S("strokes"), S("0"), S("points")}, QJsonArray{1, 2, 3}) << S("strokes[0].points: expected x, y pairs");
    QTest::newRow("stroke kind") << setAt({S("strokes"), S("1"), S("kind")}, S("middle")) << S("strokes[1].kind: expected \"foreground\" or \"background\"");
    QTest::newRow("stroke width zero") << setAt({S("strokes"), S("1"), S("width")}, 0) << S("strokes[1].width: 0 is outside");
    QTest::newRow("threshold fraction") << setAt({S("container"), S("threshold")}, 12.5) << S("container.threshold: must be a whole number");
    QTest::newRow("threshold huge") << setAt({S("container"), S("threshold")}, 256) << S("container.threshold: 256 is outside the allowed range [0, 255]");
    QTest::newRow("truncated image") << Mutate([](QJsonObject &root) {
        QJsonObject c = root[QStringLiteral("container")].toObject();
        const QByteArray png = QByteArray::fromBase64(c[QStringLiteral("image")].toString().toLatin1());
        c[QStringLiteral("image")] = QString::fromLatin1(png.left(png.size() / 2).toBase64());
        root[QStringLiteral("container")] = c;
    }) << S("container.image: cannot decode the image");
    QTest::newRow("image not base64") << setAt({S("photo")}, S("@@@@")) << S("photo: not valid base64 image data");
    QTest::newRow("image not an image") << setAt({S("photo")}, S("aGVsbG8gd29ybGQ=")) << S("photo: not PNG data (a project holds its images as PNG)");
    // Issue 19, item 2: an SVG (which could show a local file) where the format says PNG.
    QTest::newRow("photo an SVG") << setAt({S("photo")}, QString::fromLatin1(QByteArray("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"64\" height=\"48\"/>").toBase64()))
                                  << S("photo: not PNG data");
    QTest::newRow("mask size mismatch") << Mutate([](QJsonObject &root) {
        QImage small(8, 8, QImage::Format_Grayscale8);
        small.fill(0);
        root[QStringLiteral("objectMask")] = QString::fromLatin1(io::encodePng(small).toBase64());
    }) << S("objectMask: is 8×8 pixels but the photo is 64×48");
    QTest::newRow("subregion letter out of range") << setAt({S("subregions"), S("0"), S("letter")}, 3) << S("subregions[0].letter: 3 is outside the allowed range [0, 2]");
    QTest::newRow("subregion letter twice") << setAt({S("subregions"), S("1"), S("letter")}, 0) << S("subregions[1].letter: letter 0 appears twice");
    QTest::newRow("path bad operator") << setAt({S("subregions"), S("0"), S("path"), S("elements"), S("1")}, QJsonArray{S("Q"), 1, 2, 3, 4})
                                       << S("subregions[0].path.elements[1][0]: unknown path operator \"Q\"");
    QTest::newRow("path cubic short") << setAt({S("subregions"), S("0"), S("path"), S("elements"), S("1")}, QJsonArray{S("C"), 1, 2})
                                      << S("subregions[0].path.elements[1]: \"C\" takes 6 numbers, found 2");
    QTest::newRow("path starts with line") << setAt({S("subregions"), S("0"), S("path"), S("elements"), S("0")}, QJsonArray{S("L"), 1, 2})
                                           << S("subregions[0].path.elements[0]: a path must start with \"M\"");
    QTest::newRow("fill rule") << setAt({S("glyphs"), S("0"), S("outline"), S("fillRule")}, S("even")) << S("glyphs[0].outline.fillRule: expected \"odd-even\" or \"nonzero\"");
    QTest::newRow("shift costs too few") << setAt({S("glyphs"), S("0"), S("candidates"), S("1"), S("shiftCosts")}, S("0.1 0.2")) << S("glyphs[0].candidates[1].shiftRanks: holds 100 ranks for 2 shifts");
    QTest::newRow("shift costs too many") << setAt({S("glyphs"), S("0"), S("candidates"), S("1"), S("shiftCosts")}, QStringList(101, S("0.5")).join(QLatin1Char(' '))) << S("glyphs[0].candidates[1].shiftCosts: holds 101 values; a warper offers 1 to 100 shifts");
    QTest::newRow("shift cost not a number") << setAt({S("glyphs"), S("0"), S("candidates"), S("1"), S("shiftCosts")}, S("0.1 nan")) << S("glyphs[0].candidates[1].shiftCosts: value 1, \"nan\", is not a number or \"-\"");
    QTest::newRow("shift costs an array") << setAt({S("glyphs"), S("0"), S("candidates"), S("1"), S("shiftCosts")}, QJsonArray{0.1}) << S("glyphs[0].candidates[1].shiftCosts: expected a string");
    QTest::newRow("shift rank not a digit") << setAt({S("glyphs"), S("0"), S("candidates"), S("1"), S("shiftRanks")}, QString(100, QLatin1Char('x'))) << S("glyphs[0].candidates[1].shiftRanks: expected one digit 0-3 per shift");
    QTest::newRow("shift costs without ranks") << removeAt({S("glyphs"), S("0"), S("candidates"), S("1"), S("shiftRanks")}) << S("glyphs[0].candidates[1].shiftRanks: missing field");
    QTest::newRow("shift beyond samples") << setAt({S("glyphs"), S("0"), S("chosen"), S("shift")}, 100) << S("glyphs[0].chosen.shift: 100 is outside the allowed range [0, 99]");
    QTest::newRow("costs deleted") << removeAt({S("glyphs"), S("0"), S("candidates"), S("1"), S("costs")}) << S("glyphs[0].candidates[1].costs: missing field");
    QTest::newRow("hand edited number") << setAt({S("glyphs"), S("0"), S("handEdited")}, 1) << S("glyphs[0].handEdited: expected true or false, found a number");
    QTest::newRow("typeface empty") << setAt({S("candidates"), S("typefaces"), S("0")}, S(" ")) << S("candidates.typefaces[0]: must name a font family");
    QTest::newRow("stage plugin id") << setAt({S("stageParameters"), S("Bad Id")}, QJsonObject()) << S("stageParameters.Bad Id: \"Bad Id\" is not a plugin id");
    QTest::newRow("constraint two points") << setAt({S("constraints"), S("0"), S("points")}, QJsonArray{1, 2, 3, 4}) << S("constraints[0].points: needs at least 3 points, found 2");
    QTest::newRow("top-level unknown") << setAt({S("extra")}, true) << S("extra: unknown field");
    // Issue 19, item 5: budgets, named with the count, before the editor or a stage meets them.
    auto repeated = [](const QStringList &path, int copies) {
        return Mutate([=](QJsonObject &root) {
            edit(root, path, [&](QJsonValueRef ref) {
                const QJsonArray one = ref.toArray();
                QJsonArray many;
                for (int i = 0; i < copies; ++i)
                    many.append(one.first());
                ref = many;
            });
        });
    };
    QTest::newRow("2001 constraint curves") << repeated({S("constraints")}, 2001) << S("constraints: 2001 constraint curves; a project holds at most 2000");
    QTest::newRow("257 candidates") << repeated({S("glyphs"), S("0"), S("candidates")}, 257) << S("glyphs[0].candidates: 257 candidates; a project holds at most 256");
    QTest::newRow("65 typefaces") << repeated({S("candidates"), S("typefaces")}, 65) << S("candidates.typefaces: 65 typefaces");
    QTest::newRow("101 guide curves") << repeated({S("letters"), S("2"), S("style"), S("guideCurves")}, 101) << S("letters[2].style.guideCurves: 101 guide curves");
    {
        QJsonArray points;
        for (int i = 0; i < 250001; ++i)
            points << 1 << 2;
        QTest::newRow("250001 stroke points") << setAt({S("strokes"), S("0"), S("points")}, points)
                                               << S("strokes[0].points: 250001 stroke points so far; a project holds at most 250000");
    }
    QTest::newRow("automatic not a boolean") << setAt({S("constraints"), S("2"), S("automatic")}, S("yes")) << S("constraints[2].automatic: expected true or false, found a string");
    QTest::newRow("torn not a boolean") << setAt({S("glyphs"), S("0"), S("candidates"), S("1"), S("torn")}, 1) << S("glyphs[0].candidates[1].torn: expected true or false, found a number");
    QTest::newRow("word skips") << setAt({S("letters"), S("1"), S("word")}, 2) << S("letters[1].word: must be 0 or 1 (the previous letter's word or the next one), found 2");
    QTest::newRow("word negative") << setAt({S("letters"), S("1"), S("word")}, -1) << S("letters[1].word: -1 is outside the allowed range");
    QTest::newRow("first word not 0") << setAt({S("letters"), S("0"), S("word")}, 1) << S("letters[0].word: the first letter is in word 0 on line 0");
    QTest::newRow("line without word") << setAt({S("letters"), S("1"), S("line")}, 1) << S("letters[1].word: a letter on a new line starts a new word (1), found 0");
    QTest::newRow("line text") << setAt({S("letters"), S("2"), S("line")}, S("2")) << S("letters[2].line: expected a number, found a string");
    QTest::newRow("word region without words") << setAt({S("constraints"), S("0"), S("kind")}, S("words")) << S("constraints[0].words: missing field");
    QTest::newRow("word region, no such word") << Mutate([](QJsonObject &root) {
        QJsonArray curves = root[QStringLiteral("constraints")].toArray();
        QJsonObject c = curves[0].toObject();
        c[QStringLiteral("kind")] = QStringLiteral("words");
        c[QStringLiteral("words")] = QJsonArray{0, 7};
        curves[0] = c;
        root[QStringLiteral("constraints")] = curves;
    }) << S("constraints[0].words[1]: word 7 does not exist (the text has 1 words)");
    QTest::newRow("version 6") << setAt({S("version")}, 6) << S("version: the file has format version 6, written by a newer Callipack; this one reads up to version 5");
}

void tst_ProjectFile::rejectsMalformedFields()
{
    QFETCH(Mutate, mutate);
    QFETCH(QString, message);
    QJsonObject root = richJson();
    mutate(root);
    QString error;
    const std::optional<ProjectData> loaded = io::parseProject(QJsonDocument(root).toJson(), &error);
    QVERIFY2(!loaded, "a malformed project was accepted");
    QVERIFY2(error.startsWith(message), qPrintable(QStringLiteral("got: ") + error));
}

void tst_ProjectFile::rejectsStringsNoFileCanHold_data()
{
    // Issue 19, item 9: a typeface name with a lone surrogate became broken SVG attributes, and
    // control characters were dropped silently; such strings are refused on reading, naming
    // the field. Written as JSON escapes, as a hostile file would hold them.
    QTest::addColumn<QByteArray>("from");
    QTest::addColumn<QByteArray>("to");
    QTest::addColumn<QString>("message");
    QTest::newRow("lone surrogate") << QByteArray("\"DejaVu Serif\"") << QByteArray("\"x\\udc00y\"")
                                    << QStringLiteral("candidates.typefaces[0]: the string holds an unpaired surrogate (U+DC00 at character 1)");
    QTest::newRow("control character") << QByteArray("\"DejaVu Serif\"") << QByteArray("\"x\\u0001y\"")
                                       << QStringLiteral("candidates.typefaces[0]: the string holds the control character U+0001 at character 1");
    QTest::newRow("NUL") << QByteArray("\"DejaVu Serif\"") << QByteArray("\"x\\u0000\"")
                         << QStringLiteral("candidates.typefaces[0]: the string holds the control character U+0000");
    QTest::newRow("non-character") << QByteArray("\"DejaVu Serif\"") << QByteArray("\"x\\uffff\"")
                                   << QStringLiteral("candidates.typefaces[0]: the string holds the non-character U+FFFF");
}

void tst_ProjectFile::rejectsStringsNoFileCanHold()
{
    QFETCH(QByteArray, from);
    QFETCH(QByteArray, to);
    QFETCH(QString, message);
    QByteArray json = io::serializeProject(tests::richProject());
    const qsizetype at = json.indexOf(from);
    QVERIFY(at >= 0);
    json.replace(at, from.size(), to);
    QString error;
    QVERIFY2(!io::parseProject(json, &error), "a project with an unwritable string was accepted");
    QVERIFY2(error.startsWith(message), qPrintable(QStringLiteral("got: ") + error));
    // Tab and line breaks are text, not refused.
    json = io::serializeProject(tests::richProject());
    json.replace(json.indexOf(from), from.size(), QByteArray("\"Deja\\tVu\\nSerif\""));
    QVERIFY2(io::parseProject(json, &error), qPrintable(error));
}

void tst_ProjectFile::millionsOfTinyValuesAreRefusedBeforeParsing()
{
    // 24 MB of "0," would cost Qt's JSON parser about 400 MB: refused by counting separators.
    QByteArray json("{\"letters\": [");
    json += QByteArray(24'000'001, ',');
    json += "]}";
    QElapsedTimer timer;
    timer.start();
    QString error;
    QVERIFY(!io::parseProject(json, &error));
    QVERIFY2(error.startsWith(QStringLiteral("holds over 24000000 JSON values")), qPrintable(error));
    QVERIFY2(timer.elapsed() < 2000, qPrintable(QString::number(timer.elapsed())));
}

void tst_ProjectFile::saveIsAtomic()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("keep.callipack"));
    QString error;
    QVERIFY(io::saveProject(tests::richProject(), path, &error));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray before = file.readAll();
    file.close();

    // A folder that does not exist: the save fails, nothing is written anywhere.
    const QString missing = dir.filePath(QStringLiteral("no/such/folder/p.callipack"));
    QVERIFY(!io::saveProject(ProjectData(), missing, &error));
    QVERIFY2(error.startsWith(missing), qPrintable(error));
    QVERIFY(!QFile::exists(missing));

    // A read-only folder holding the file: QSaveFile cannot create its temporary, the old file stays.
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner);
    const bool writable = QFileInfo(dir.path()).isWritable(); // root ignores permissions
    const bool saved = io::saveProject(ProjectData(), path, &error);
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    if (!writable)
        QVERIFY(!saved);
    if (!saved) {
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), before);
        file.close();
    }
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
}

void tst_ProjectFile::documentTracksCleanState()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("doc.callipack"));
    QString error;
    QVERIFY(io::saveProject(tests::richProject(), path, &error));
    Document doc;
    QVERIFY(!doc.isModified());
    QVERIFY2(doc.load(path, &error), qPrintable(error));
    QCOMPARE(doc.fileName(), path);
    QVERIFY(!doc.isModified());
    doc.project().setSeed(0, Seed{QPointF(1, 1), 0, 1}); // not through the stack: not tracked
    QVERIFY(!doc.isModified());
    QVERIFY(!doc.load(dir.filePath(QStringLiteral("missing.callipack")), &error));
    QCOMPARE(doc.fileName(), path); // a failed load leaves the document as it was
    QVERIFY(error.contains(QStringLiteral("no such file")));
}

QTEST_GUILESS_MAIN(tst_ProjectFile)
#include "tst_project_file.moc"
