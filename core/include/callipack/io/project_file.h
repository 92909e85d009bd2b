// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/model/project.h>

#include <QByteArray>
#include <QString>

#include <optional>

namespace callipack::io {

/// The `format` field of every project file.
inline constexpr const char *ProjectFormatName = "callipack-project";
/// The version this build writes; files of a newer version are refused, older ones upgraded.
/// Version 2 adds constraint curves' `automatic` and candidates' `torn`; a version 1 file reads
/// as it always did (neither field, both false). Version 3 adds letters' `word` and `line` (the
/// text of issue 14); an older file's letters are one word on one line, as they always were.
/// Version 4 lets a letter's `character` hold a whole grapheme cluster (a base and its combining
/// marks, NFC) and adds `textFlow` ("rows", or "columns" for vertical text); an
/// older file's text runs in rows.
inline constexpr int ProjectFormatVersion = 5;

/// What a project file may hold (issue 19, item 5; docs/reliability.md § Limits): more is refused
/// on reading with the budget and the count named, before the editor or a stage meets it. A
/// project of the largest photo Callipack reads (64 MP) with a full packing stays well inside.
struct ProjectLimits {
    static constexpr qint64 fileBytes = 256LL * 1024 * 1024;
    static constexpr int letters = 10000;
    /// Points of all point lists and path elements together (strokes, curves, paths, glyphs).
    static constexpr qint64 points = 4000000;
    static constexpr int strokes = 10000;
    static constexpr qint64 strokePoints = 250000;
    static constexpr int constraintCurves = 2000;
    static constexpr qint64 constraintPoints = 200000;
    static constexpr int guideCurvesPerLetter = 100;
    static constexpr int candidatesPerGlyph = 256;
    static constexpr int typefaces = 64;
    /// Path elements of one shape letter (an imported SVG, traced at 600 px).
    static constexpr int shapeElements = 100000;
};

/// The project as a `.callipack` document: indented JSON, keys sorted, images embedded as
/// base64 PNG. Equal projects give identical bytes.
CALLIPACK_CORE_EXPORT QByteArray serializeProject(const model::ProjectData &project);
/// Parses and strictly validates a project document; nullopt with *error naming the bad field
/// (e.g. `letters[2].scale: must be a number greater than 0`).
CALLIPACK_CORE_EXPORT std::optional<model::ProjectData> parseProject(const QByteArray &bytes,
                                                                     QString *error);
/// Writes a project file atomically (QSaveFile).
CALLIPACK_CORE_EXPORT bool saveProject(const model::ProjectData &project, const QString &fileName,
                                       QString *error);
/// Reads a project file; errors start with the file name.
CALLIPACK_CORE_EXPORT std::optional<model::ProjectData> loadProject(const QString &fileName,
                                                                    QString *error);

} // namespace callipack::io
