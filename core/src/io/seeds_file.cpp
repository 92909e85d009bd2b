// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/io/seeds_file.h>

#include "json_reader.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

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
            else
                throw detail::JsonError{o.pathOf(QStringLiteral("kind")),
                                        QStringLiteral("expected \"forced-cluster\" or \"exclusion\", found \"%1\"").arg(kind)};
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
