// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/io/image_io.h>
#include <callipack/io/project_file.h>

#include "json_reader.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QLocale>
#include <QRegularExpression>
#include <QTextBoundaryFinder>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace callipack::io {

using namespace callipack::model;
using detail::JsonError;
using detail::ObjectReader;
using detail::indexPath;

namespace {

// Bounds that keep every later stage's arithmetic sane; far beyond any real project.
constexpr double maxCoordinate = 1e6;
constexpr int maxPoints = 1'000'000; // in one point list or path
constexpr qint64 maxFileBytes = ProjectLimits::fileBytes;

/// The points read so far from the project being parsed (one parse per thread at a time).
thread_local qint64 g_pointsRead = 0;

void countPoints(qsizetype n, const QString &path)
{
    g_pointsRead += n;
    if (g_pointsRead > ProjectLimits::points)
        throw detail::JsonError{path, QStringLiteral("the project holds more than %1 points in all (curves, strokes, "
                                                     "paths and glyphs together)")
                                          .arg(ProjectLimits::points)};
}

void checkCount(qsizetype n, qint64 limit, const QString &path, const QString &what)
{
    if (n > limit)
        throw detail::JsonError{path, QStringLiteral("%1 %2; a project holds at most %3").arg(n).arg(what).arg(limit)};
}

const QString kForeground = QStringLiteral("foreground");
const QString kBackground = QStringLiteral("background");
const QString kForced = QStringLiteral("forced-cluster");
const QString kExclusion = QStringLiteral("exclusion");
const QString kOddEven = QStringLiteral("odd-even");
const QString kNonZero = QStringLiteral("nonzero");

[[noreturn]] void fail(const QString &path, const QString &message)
{
    throw JsonError{path, message};
}

bool isPluginId(const QString &id)
{
    static const QRegularExpression re(QStringLiteral("^[a-z0-9][a-z0-9-]*$"));
    return re.match(id).hasMatch();
}

// ---------------------------------------------------------------- writing

QJsonValue imageToJson(const QImage &image)
{
    if (image.isNull())
        return QJsonValue::Null;
    return QString::fromLatin1(encodePng(image).toBase64());
}

QJsonArray pointsToJson(const QPolygonF &points)
{
    QJsonArray a;
    for (const QPointF &p : points) {
        a.append(p.x());
        a.append(p.y());
    }
    return a;
}

QJsonObject pathToJson(const QPainterPath &path)
{
    QJsonArray elements;
    for (int i = 0; i < path.elementCount(); ++i) {
        const QPainterPath::Element e = path.elementAt(i);
        switch (e.type) {
        case QPainterPath::MoveToElement:
            elements.append(QJsonArray{QStringLiteral("M"), e.x, e.y});
            break;
        case QPainterPath::LineToElement:
            elements.append(QJsonArray{QStringLiteral("L"), e.x, e.y});
            break;
        case QPainterPath::CurveToElement: {
            const QPainterPath::Element c2 = path.elementAt(i + 1);
            const QPainterPath::Element end = path.elementAt(i + 2);
            elements.append(QJsonArray{QStringLiteral("C"), e.x, e.y, c2.x, c2.y, end.x, end.y});
            i += 2;
            break;
        }
        case QPainterPath::CurveToDataElement:
            break; // consumed with its CurveTo
        }
    }
    return QJsonObject{{QStringLiteral("fillRule"), path.fillRule() == Qt::OddEvenFill ? kOddEven : kNonZero},
                       {QStringLiteral("elements"), elements}};
}

QJsonObject costsToJson(const MatchCosts &c)
{
    return QJsonObject{{QStringLiteral("shape"), c.shape},
                       {QStringLiteral("orientation"), c.orientation},
                       {QStringLiteral("area"), c.area},
                       {QStringLiteral("total"), c.total}};
}

QJsonObject candidateToJson(const GlyphCandidate &c)
{
    QJsonObject o{{QStringLiteral("font"), c.fontFamily},
                  {QStringLiteral("glyph"), codePointToString(c.glyph)},
                  {QStringLiteral("shift"), c.shift},
                  {QStringLiteral("costs"), costsToJson(c.costs)}};
    if (c.torn) // version 2; absent means not found torn
        o.insert(QStringLiteral("torn"), true);
    if (!c.warper.isEmpty()) // version 2; absent means the default warper
        o.insert(QStringLiteral("warper"), c.warper);
    if (!c.shiftCosts.isEmpty()) { // version 4: Δ over every shift ("-": not scored), one line
        QStringList costs;
        for (double v : c.shiftCosts)
            costs << (std::isfinite(v) ? QString::number(v, 'g', QLocale::FloatingPointShortest) : QStringLiteral("-"));
        o.insert(QStringLiteral("shiftCosts"), costs.join(QLatin1Char(' ')));
        o.insert(QStringLiteral("shiftRanks"), QString::fromLatin1(c.shiftRanks));
    }
    return o;
}

QJsonObject parametersToJson(const QVariantMap &values)
{
    return QJsonObject::fromVariantMap(values);
}

QJsonObject styleToJson(const GlyphStyle &s)
{
    QJsonArray curves;
    for (const QPolygonF &c : s.guideCurves)
        curves.append(pointsToJson(c));
    return QJsonObject{{QStringLiteral("id"), s.styleId},
                       {QStringLiteral("parameters"), parametersToJson(s.parameters)},
                       {QStringLiteral("guideCurves"), curves}};
}

// ---------------------------------------------------------------- reading

QImage imageFromJson(const QJsonValue &value, const QString &path)
{
    if (value.isNull())
        return {};
    const QString text = detail::readString(value, path);
    const auto decoded = QByteArray::fromBase64Encoding(text.toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
    if (!decoded)
        fail(path, QStringLiteral("not valid base64 image data"));
    QString error;
    std::optional<QImage> image = decodeImage(*decoded, path, &error, /*pngOnly=*/true);
    if (!image)
        throw JsonError{QString(), error};
    return *image;
}

double coordinate(const QJsonValue &v, const QString &path)
{
    return detail::readNumber(v, path, -maxCoordinate, maxCoordinate);
}

QPolygonF pointsFromJson(const QJsonValue &value, const QString &path, int minPoints)
{
    const QJsonArray a = detail::readArray(value, path);
    if (a.size() % 2 != 0)
        fail(path, QStringLiteral("expected x, y pairs, found an odd count of %1 numbers").arg(a.size()));
    if (a.size() / 2 < minPoints)
        fail(path, QStringLiteral("needs at least %1 points, found %2").arg(minPoints).arg(a.size() / 2));
    if (a.size() / 2 > maxPoints)
        fail(path, QStringLiteral("has more than %1 points").arg(maxPoints));
    countPoints(a.size() / 2, path);
    QPolygonF points;
    points.reserve(a.size() / 2);
    for (qsizetype i = 0; i < a.size(); i += 2)
        points.append(QPointF(coordinate(a[i], indexPath(path, i)), coordinate(a[i + 1], indexPath(path, i + 1))));
    return points;
}

QPainterPath pathFromJson(const QJsonValue &value, const QString &path)
{
    ObjectReader o(value, path);
    QPainterPath out;
    const QString rule = o.string(QStringLiteral("fillRule"));
    if (rule == kOddEven)
        out.setFillRule(Qt::OddEvenFill);
    else if (rule == kNonZero)
        out.setFillRule(Qt::WindingFill);
    else
        fail(o.pathOf(QStringLiteral("fillRule")), QStringLiteral("expected \"odd-even\" or \"nonzero\", found \"%1\"").arg(rule));
    const QJsonArray elements = o.array(QStringLiteral("elements"));
    const QString ePath = o.pathOf(QStringLiteral("elements"));
    if (elements.size() > maxPoints)
        fail(ePath, QStringLiteral("has more than %1 elements").arg(maxPoints));
    countPoints(elements.size(), ePath);
    for (qsizetype i = 0; i < elements.size(); ++i) {
        const QString p = indexPath(ePath, i);
        const QJsonArray e = detail::readArray(elements[i], p);
        if (e.isEmpty())
            fail(p, QStringLiteral("empty path element"));
        const QString op = detail::readString(e[0], indexPath(p, 0));
        auto num = [&](int k) { return coordinate(e[k], indexPath(p, k)); };
        auto expectSize = [&](int n) {
            if (e.size() != n)
                fail(p, QStringLiteral("\"%1\" takes %2 numbers, found %3").arg(op).arg(n - 1).arg(e.size() - 1));
        };
        if (i == 0 && op != QLatin1String("M"))
            fail(p, QStringLiteral("a path must start with \"M\""));
        if (op == QLatin1String("M")) {
            expectSize(3);
            out.moveTo(num(1), num(2));
        } else if (op == QLatin1String("L")) {
            expectSize(3);
            out.lineTo(num(1), num(2));
        } else if (op == QLatin1String("C")) {
            expectSize(7);
            out.cubicTo(num(1), num(2), num(3), num(4), num(5), num(6));
        } else {
            fail(indexPath(p, 0), QStringLiteral("unknown path operator \"%1\" (expected M, L or C)").arg(op));
        }
    }
    o.finish();
    return out;
}

/// A drawable code point: not a control, surrogate or separator.
void checkDrawable(char32_t c, const QString &path)
{
    const QChar::Category cat = QChar::category(c);
    if (cat == QChar::Other_Control || cat == QChar::Other_Surrogate || cat == QChar::Separator_Space
        || cat == QChar::Separator_Line || cat == QChar::Separator_Paragraph)
        fail(path, QStringLiteral("%1 is not a letter that can be drawn").arg(describeCodePoint(c)));
}

char32_t characterFromJson(const QJsonValue &value, const QString &path)
{
    const QString s = detail::readString(value, path);
    const QVector<char32_t> cps = codePointsOf(s);
    if (cps.size() != 1)
        fail(path, QStringLiteral("must hold exactly one character, found %1").arg(cps.size()));
    checkDrawable(cps.first(), path);
    return cps.first();
}

/// A letter's grapheme cluster (version 4: more than one code point): its first code point and
/// the marks after it.
std::pair<char32_t, QString> clusterFromJson(const QJsonValue &value, const QString &path)
{
    const QString s = detail::readString(value, path);
    const QVector<char32_t> cps = codePointsOf(s);
    if (cps.isEmpty())
        fail(path, QStringLiteral("must hold a character, found none"));
    if (cps.size() > 16)
        fail(path, QStringLiteral("must hold one letter (a grapheme cluster of at most 16 code points), found %1 code points").arg(cps.size()));
    QTextBoundaryFinder finder(QTextBoundaryFinder::Grapheme, s);
    if (cps.size() > 1 && s.normalized(QString::NormalizationForm_C) != s)
        fail(path, QStringLiteral("must be in Unicode normalisation form C"));
    if (cps.size() > 1 && finder.toNextBoundary() != s.size())
        fail(path, QStringLiteral("must hold one letter (one grapheme cluster), found \"%1\"").arg(s));
    checkDrawable(cps.first(), path);
    for (const char32_t c : cps)
        if (QChar::category(c) == QChar::Other_Control || QChar::category(c) == QChar::Other_Surrogate)
            fail(path, QStringLiteral("%1 is not a letter that can be drawn").arg(describeCodePoint(c)));
    return {cps.first(), s.mid(QString::fromUcs4(&cps.first(), 1).size())};
}

MatchCosts costsFromJson(const QJsonValue &value, const QString &path)
{
    ObjectReader o(value, path);
    MatchCosts c;
    c.shape = o.number(QStringLiteral("shape"), -1e9, 1e9);
    c.orientation = o.number(QStringLiteral("orientation"), -1e9, 1e9);
    c.area = o.number(QStringLiteral("area"), -1e9, 1e9);
    c.total = o.number(QStringLiteral("total"), -1e9, 1e9);
    o.finish();
    return c;
}

GlyphCandidate candidateFromJson(const QJsonValue &value, const QString &path, int samples)
{
    ObjectReader o(value, path);
    GlyphCandidate c;
    c.fontFamily = o.string(QStringLiteral("font"));
    c.glyph = characterFromJson(o.required(QStringLiteral("glyph")), o.pathOf(QStringLiteral("glyph")));
    // A shape letter's one candidate is the shape itself (glyph U+FFFC): no font.
    if (c.fontFamily.trimmed().isEmpty() && c.glyph != kShapeCharacter)
        fail(o.pathOf(QStringLiteral("font")), QStringLiteral("must name a font family"));
    if (!c.fontFamily.isEmpty() && c.glyph == kShapeCharacter)
        fail(o.pathOf(QStringLiteral("font")), QStringLiteral("must be empty for a shape (glyph U+FFFC)"));
    c.shift = o.integer(QStringLiteral("shift"), 0, samples - 1);
    c.costs = costsFromJson(o.required(QStringLiteral("costs")), o.pathOf(QStringLiteral("costs")));
    if (o.has(QStringLiteral("torn")))
        c.torn = o.boolean(QStringLiteral("torn"));
    if (o.has(QStringLiteral("warper"))) {
        c.warper = o.string(QStringLiteral("warper"));
        if (!isPluginId(c.warper))
            fail(o.pathOf(QStringLiteral("warper")), QStringLiteral("\"%1\" is not a plugin id").arg(c.warper));
    }
    if (o.has(QStringLiteral("shiftCosts")) || o.has(QStringLiteral("shiftRanks"))) {
        // Version 4: one Δ (or "-") and one rank digit per shift the warper offers (≤ samples).
        const QString costsPath = o.pathOf(QStringLiteral("shiftCosts"));
        const QStringList values = o.string(QStringLiteral("shiftCosts")).split(QLatin1Char(' '), Qt::SkipEmptyParts);
        if (values.isEmpty() || values.size() > samples)
            fail(costsPath, QStringLiteral("holds %1 values; a warper offers 1 to %2 shifts").arg(values.size()).arg(samples));
        for (qsizetype k = 0; k < values.size(); ++k) {
            bool ok = false;
            const double v = values[k] == QLatin1String("-") ? std::numeric_limits<double>::quiet_NaN() : values[k].toDouble(&ok);
            if (values[k] != QLatin1String("-") && (!ok || !std::isfinite(v) || std::abs(v) > 1e6))
                fail(costsPath, QStringLiteral("value %1, \"%2\", is not a number or \"-\"").arg(k).arg(values[k].left(20)));
            c.shiftCosts.append(v);
        }
        const QString ranks = o.string(QStringLiteral("shiftRanks"));
        if (ranks.size() != values.size())
            fail(o.pathOf(QStringLiteral("shiftRanks")), QStringLiteral("holds %1 ranks for %2 shifts").arg(ranks.size()).arg(values.size()));
        for (const QChar r : ranks)
            if (r < QLatin1Char('0') || r > QLatin1Char('3'))
                fail(o.pathOf(QStringLiteral("shiftRanks")), QStringLiteral("expected one digit 0-3 per shift"));
        c.shiftRanks = ranks.toLatin1();
    }
    o.finish();
    return c;
}

QVariantMap parametersFromJson(const QJsonValue &value, const QString &path)
{
    ObjectReader o(value, path);
    QVariantMap out;
    const QJsonObject obj = value.toObject();
    for (auto it = obj.constBegin(); it != obj.constEnd(); ++it) {
        const QString p = o.pathOf(it.key());
        const QJsonValue v = o.required(it.key());
        if (it.key().isEmpty())
            fail(p, QStringLiteral("parameter names must not be empty"));
        if (const QString problem = detail::stringProblem(it.key()); !problem.isEmpty())
            fail(p, QStringLiteral("the parameter name ") + problem);
        if (v.isDouble())
            out.insert(it.key(), detail::readNumber(v, p));
        else if (v.isString())
            out.insert(it.key(), detail::readString(v, p));
        else if (v.isBool())
            out.insert(it.key(), v.toVariant());
        else
            fail(p, QStringLiteral("a parameter value must be a number, a boolean or a string, found %1")
                        .arg(detail::describeJsonType(v)));
    }
    o.finish();
    return out;
}

GlyphStyle styleFromJson(const QJsonValue &value, const QString &path)
{
    ObjectReader o(value, path);
    GlyphStyle s;
    s.styleId = o.string(QStringLiteral("id"));
    if (!isPluginId(s.styleId))
        fail(o.pathOf(QStringLiteral("id")), QStringLiteral("\"%1\" is not a plugin id (lower-case letters, digits and '-')").arg(s.styleId));
    s.parameters = parametersFromJson(o.required(QStringLiteral("parameters")), o.pathOf(QStringLiteral("parameters")));
    const QJsonArray curves = o.array(QStringLiteral("guideCurves"));
    checkCount(curves.size(), ProjectLimits::guideCurvesPerLetter, o.pathOf(QStringLiteral("guideCurves")), QStringLiteral("guide curves"));
    for (qsizetype i = 0; i < curves.size(); ++i)
        s.guideCurves.append(pointsFromJson(curves[i], indexPath(o.pathOf(QStringLiteral("guideCurves")), i), 2));
    o.finish();
    return s;
}

void checkSameSize(const QImage &a, const QString &aName, const QImage &b, const QString &bName)
{
    if (!a.isNull() && !b.isNull() && a.size() != b.size())
        fail(bName, QStringLiteral("is %1×%2 pixels but %3 is %4×%5")
                        .arg(b.width()).arg(b.height()).arg(aName).arg(a.width()).arg(a.height()));
}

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
                     QStringLiteral("expected \"per-letter\", \"per-word\" or \"as-typed\", found \"%1\"").arg(name));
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
    g_pointsRead = 0;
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
