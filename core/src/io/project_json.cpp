// SPDX-License-Identifier: GPL-3.0-or-later
#include "project_json.h"

#include <callipack/io/image_io.h>

#include <QLocale>
#include <QRegularExpression>
#include <QTextBoundaryFinder>

#include <algorithm>
#include <cmath>
#include <limits>

namespace callipack::io::detail {

namespace {

/// The points read so far from the project being parsed (one parse per thread at a time).
thread_local qint64 g_pointsRead = 0;

} // namespace

void resetPointCount() { g_pointsRead = 0; }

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


} // namespace callipack::io::detail
