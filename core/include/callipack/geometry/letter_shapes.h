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
struct GlyphText;

/// What letter `i` of a text draws with `drawn` as its first code point (its character, or a
/// case variant of it): its cluster, and whether its word's letters beside it join it (the
/// contextual form of Arabic letters); in a right-to-left run a bracket is mirrored, and in
/// columns (`flow`) punctuation takes its vertical form. Undefined for a shape letter.
CALLIPACK_CORE_EXPORT GlyphText glyphTextOf(const QVector<model::Letter> &letters, int i, char32_t drawn,
                                            model::TextFlow flow = model::TextFlow::Rows);
/// The same with the letter's own character.
CALLIPACK_CORE_EXPORT GlyphText glyphTextOf(const QVector<model::Letter> &letters, int i,
                                            model::TextFlow flow = model::TextFlow::Rows);

/// A letter as drawn before matching: the character as typed, in a typeface, em units.
struct LetterShape {
    QString family;
    QPainterPath path;
};

/// The letter's shape in the first of `typefaces` that has a glyph for it; nullopt with *error
/// naming the character when none has.
CALLIPACK_CORE_EXPORT std::optional<LetterShape> letterShape(const QStringList &typefaces, const GlyphText &text,
                                                             const GlyphProvider &glyphs, QString *error);
/// Letter `i`'s shape before matching: its imported shape (family empty), or its glyph (in its
/// word's context and the text's flow) in the first candidate typeface that has it.
CALLIPACK_CORE_EXPORT std::optional<LetterShape> letterShape(const QVector<model::Letter> &letters, int i,
                                                             const QStringList &typefaces,
                                                             const GlyphProvider &glyphs, QString *error,
                                                             model::TextFlow flow = model::TextFlow::Rows);
/// The shapes of every letter of a project, in order (what subdivision and placement grow from).
CALLIPACK_CORE_EXPORT std::optional<QVector<QPainterPath>> letterShapes(const model::ProjectData &project,
                                                                        const GlyphProvider &glyphs,
                                                                        QString *error);

} // namespace callipack::geometry
