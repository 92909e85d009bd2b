// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/io/seeds_file.h>

#include "json_reader.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>

namespace callipack::io {

namespace {

// The document's top-level array; throws JsonError (at `what`) for anything else.
QJsonArray topLevelArray(const QByteArray &json, const QString &what)
{
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        throw detail::JsonError{QString(), QStringLiteral("not valid JSON at byte %1: %2").arg(parseError.offset).arg(parseError.errorString())};
    return detail::readArray(doc.isArray() ? QJsonValue(doc.array()) : QJsonValue(doc.object()), what);
}

} // namespace

std::optional<QVector<model::Seed>> parseSeeds(const QByteArray &json, int letterCount, QString *error)
{
    try {
        const QJsonArray array = topLevelArray(json, QStringLiteral("seeds"));
        if (array.size() != letterCount)
            throw detail::JsonError{QStringLiteral("seeds"),
                                    QStringLiteral("%1 seeds for %2 letters; give one per letter")
                                        .arg(array.size()).arg(letterCount)};
        QVector<model::Seed> seeds;
        for (qsizetype i = 0; i < array.size(); ++i) {
            detail::ObjectReader o(array[i], detail::indexPath(QStringLiteral("seeds"), i));
            model::Seed s;
            s.position = QPointF(o.number(QStringLiteral("x"), -1e6, 1e6), o.number(QStringLiteral("y"), -1e6, 1e6));
            if (o.has(QStringLiteral("angle")))
                s.angle = o.number(QStringLiteral("angle"), -36000, 36000);
            if (o.has(QStringLiteral("scale"))) {
                s.scale = o.number(QStringLiteral("scale"), 0, 1000);
                if (!(s.scale > 0))
                    throw detail::JsonError{o.pathOf(QStringLiteral("scale")), QStringLiteral("must be greater than 0")};
            }
            o.finish();
            seeds.append(s);
        }
        return seeds;
    } catch (const detail::JsonError &e) {
        if (error)
            *error = e.text();
        return std::nullopt;
    }
}

namespace {

/// A word region's "words": a non-empty array of distinct word indices, kept ascending.
QVector<int> wordList(detail::ObjectReader &o)
{
    const QJsonArray words = o.array(QStringLiteral("words"));
    const QString path = o.pathOf(QStringLiteral("words"));
    if (words.isEmpty())
        throw detail::JsonError{path, QStringLiteral("names no word")};
    QVector<int> out;
    for (qsizetype k = 0; k < words.size(); ++k) {
        const int w = detail::readInt(words[k], detail::indexPath(path, k), 0, 10000);
        if (out.contains(w))
            throw detail::JsonError{detail::indexPath(path, k), QStringLiteral("word %1 appears twice").arg(w)};
        out.append(w);
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

std::optional<QVector<model::ConstraintCurve>> parseConstraints(const QByteArray &json, QString *error)
{
    try {
        const QJsonArray array = topLevelArray(json, QStringLiteral("constraints"));
        QVector<model::ConstraintCurve> curves;
        for (qsizetype i = 0; i < array.size(); ++i) {
            detail::ObjectReader o(array[i], detail::indexPath(QStringLiteral("constraints"), i));
            model::ConstraintCurve c;
            const QString kind = o.string(QStringLiteral("kind"));
            if (kind == QLatin1String("forced-cluster"))
                c.kind = model::ConstraintCurve::Kind::ForcedCluster;
            else if (kind == QLatin1String("exclusion"))
                c.kind = model::ConstraintCurve::Kind::Exclusion;
            else if (kind == QLatin1String("words"))
                c.kind = model::ConstraintCurve::Kind::WordRegion;
            else
                throw detail::JsonError{o.pathOf(QStringLiteral("kind")),
                                        QStringLiteral("expected \"forced-cluster\", \"exclusion\" or \"words\", found \"%1\"").arg(kind)};
            if (c.kind == model::ConstraintCurve::Kind::WordRegion)
                c.words = wordList(o);
            const QJsonArray points = o.array(QStringLiteral("points"));
            const QString path = o.pathOf(QStringLiteral("points"));
            if (points.size() % 2 != 0 || points.size() < 6)
                throw detail::JsonError{path, QStringLiteral("expected at least 3 x, y pairs")};
            for (qsizetype k = 0; k < points.size(); k += 2)
                c.polygon.append(QPointF(detail::readNumber(points[k], detail::indexPath(path, k), -1e6, 1e6),
                                         detail::readNumber(points[k + 1], detail::indexPath(path, k + 1), -1e6, 1e6)));
            o.finish();
            curves.append(c);
        }
        return curves;
    } catch (const detail::JsonError &e) {
        if (error)
            *error = e.text();
        return std::nullopt;
    }
}

QByteArray serializeSeeds(const QVector<model::Seed> &seeds)
{
    QJsonArray array;
    for (const model::Seed &s : seeds)
        array.append(QJsonObject{{QStringLiteral("x"), s.position.x()},
                                 {QStringLiteral("y"), s.position.y()},
                                 {QStringLiteral("angle"), s.angle},
                                 {QStringLiteral("scale"), s.scale}});
    return QJsonDocument(array).toJson(QJsonDocument::Indented);
}

} // namespace callipack::io
