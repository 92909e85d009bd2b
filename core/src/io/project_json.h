// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The project format's values to and from JSON (project_file.cpp reads and writes the whole
// document with them; docs/project-format.md): images, points, paths, candidates, styles and
// parameters, each read strictly with an error naming the field, within the format's limits.
// Internal to callipack-core.
#include "json_reader.h"

#include <callipack/io/project_file.h>
#include <callipack/model/project.h>

#include <QImage>
#include <QJsonArray>
#include <QJsonObject>
#include <QPainterPath>
#include <QPolygonF>
#include <QVariantMap>

#include <utility>

namespace callipack::io::detail {

using namespace callipack::model;

// Bounds that keep every later stage's arithmetic sane; far beyond any real project.
inline constexpr double maxCoordinate = 1e6;
inline constexpr int maxPoints = 1'000'000; // in one point list or path
inline constexpr qint64 maxFileBytes = ProjectLimits::fileBytes;

inline const QString kForeground = QStringLiteral("foreground");
inline const QString kBackground = QStringLiteral("background");
inline const QString kForced = QStringLiteral("forced-cluster");
inline const QString kExclusion = QStringLiteral("exclusion");
inline const QString kOddEven = QStringLiteral("odd-even");
inline const QString kNonZero = QStringLiteral("nonzero");

/// Starts the count of points read for a new project (one parse per thread at a time).
void resetPointCount();

void countPoints(qsizetype n, const QString &path);

void checkCount(qsizetype n, qint64 limit, const QString &path, const QString &what);

[[noreturn]] void fail(const QString &path, const QString &message);

bool isPluginId(const QString &id);

QJsonValue imageToJson(const QImage &image);

QJsonArray pointsToJson(const QPolygonF &points);

QJsonObject pathToJson(const QPainterPath &path);

QJsonObject costsToJson(const MatchCosts &c);

QJsonObject candidateToJson(const GlyphCandidate &c);

QJsonObject parametersToJson(const QVariantMap &values);

QJsonObject styleToJson(const GlyphStyle &s);

QImage imageFromJson(const QJsonValue &value, const QString &path);

double coordinate(const QJsonValue &v, const QString &path);

QPolygonF pointsFromJson(const QJsonValue &value, const QString &path, int minPoints);

QPainterPath pathFromJson(const QJsonValue &value, const QString &path);

/// A drawable code point: not a control, surrogate or separator.
void checkDrawable(char32_t c, const QString &path);

char32_t characterFromJson(const QJsonValue &value, const QString &path);

/// A letter's grapheme cluster (version 4: more than one code point): its first code point and
/// the marks after it.
std::pair<char32_t, QString> clusterFromJson(const QJsonValue &value, const QString &path);

MatchCosts costsFromJson(const QJsonValue &value, const QString &path);

GlyphCandidate candidateFromJson(const QJsonValue &value, const QString &path, int samples);

QVariantMap parametersFromJson(const QJsonValue &value, const QString &path);

GlyphStyle styleFromJson(const QJsonValue &value, const QString &path);

void checkSameSize(const QImage &a, const QString &aName, const QImage &b, const QString &bName);

} // namespace callipack::io::detail
