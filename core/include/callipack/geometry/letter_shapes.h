// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/model/project.h>

#include <QPainterPath>
#include <QString>
#include <QVector>

#include <optional>

namespace callipack::geometry {

class GlyphProvider;

/// A letter as drawn before matching: the character as typed, in a typeface, em units.
struct LetterShape {
    QString family;
    QPainterPath path;
};

/// The letter's shape in the first of `typefaces` that has a glyph for it; nullopt with *error
/// naming the character when none has.
CALLIPACK_CORE_EXPORT std::optional<LetterShape> letterShape(const QStringList &typefaces, char32_t character,
                                                             const GlyphProvider &glyphs, QString *error);
/// A letter's shape before matching: its imported shape (family empty), or its character's in the
/// first candidate typeface that has it.
CALLIPACK_CORE_EXPORT std::optional<LetterShape> letterShape(const model::Letter &letter, const QStringList &typefaces,
                                                             const GlyphProvider &glyphs, QString *error);
/// The shapes of every letter of a project, in order (what subdivision and placement grow from).
CALLIPACK_CORE_EXPORT std::optional<QVector<QPainterPath>> letterShapes(const model::ProjectData &project,
                                                                        const GlyphProvider &glyphs,
                                                                        QString *error);

} // namespace callipack::geometry
