// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/model/types.h>

#include <QByteArray>
#include <QString>
#include <QVector>

#include <optional>

namespace callipack::io {

/// Parses a seeds file: `[{"x": …, "y": …, "angle": degrees, "scale": …}, …]`, one entry per
/// letter in the container's pixel frame; angle defaults to 0 and scale to 1. nullopt with
/// *error naming the bad entry, or when the count is not `letterCount`.
CALLIPACK_CORE_EXPORT std::optional<QVector<model::Seed>> parseSeeds(const QByteArray &json,
                                                                     int letterCount, QString *error);
/// Parses a constraints file: `[{"kind": "forced-cluster"|"exclusion", "points": [x0, y0, x1, y1,
/// …]}, …]`, closed polygons of at least 3 points in the container's pixel frame (§3.2, Fig. 5
/// and 6). nullopt with *error naming the bad entry.
CALLIPACK_CORE_EXPORT std::optional<QVector<model::ConstraintCurve>> parseConstraints(const QByteArray &json,
                                                                                      QString *error);
/// The seeds as such a file.
CALLIPACK_CORE_EXPORT QByteArray serializeSeeds(const QVector<model::Seed> &seeds);

} // namespace callipack::io
