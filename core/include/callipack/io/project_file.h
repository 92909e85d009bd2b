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
