// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/model/types.h>
#include <callipack/stages/progress.h>
#include <callipack/stages/stage_error.h>

#include <QImage>
#include <QPainterPath>
#include <QVariantMap>
#include <QtPlugin>

namespace callipack::stages {

/// Where each letter stands in the text (issue 14): its word and line (model::Letter::word and
/// ::line), and the text's direction.
struct TextLayout {
    QVector<int> words;                   ///< per letter; empty: all letters are one word
    QVector<int> lines;                   ///< per letter; empty: one line
    bool rightToLeft = false;             ///< the text reads right to left (Hebrew, Arabic)
    /// Per letter, where it stands along its line, left to right (model::visualRanks), when a
    /// line mixes directions ("2007" in a Hebrew line reads left to right); empty when every
    /// line runs one way, the text's.
    QVector<int> visual;
    /// Per letter, whether a line may end before it inside its word: Unicode's line-breaking
    /// opportunities (UAX #14, QTextBoundaryFinder::Line) — between most CJK characters, not
    /// before a closing bracket, 、 or 。 nor after an opening bracket (kinsoku), after a hyphen;
    /// never inside a Latin word. Empty: only between words.
    QVector<bool> breakable;
    /// word / line of letter i (0 when not given)
    int word(int i) const { return i < words.size() ? words[i] : 0; }
    int line(int i) const { return i < lines.size() ? lines[i] : 0; }
    /// Whether a line may end between letters i − 1 and i of one word (`breakable`).
    bool mayBreakBefore(int i) const { return i >= 0 && i < breakable.size() && breakable[i]; }
    /// Whether the reader's eye goes left from letter i to letter i + 1 on one line: the text's
    /// direction, or in a line that mixes directions, where the two are drawn.
    bool leftward(int i) const
    {
        if (i >= 0 && i + 1 < visual.size() && line(i) == line(i + 1))
            return visual[i + 1] < visual[i];
        return rightToLeft;
    }
};

/// The text layout of a project's letters (words, lines, the direction: right to left when
/// most of its letters are of a right-to-left script, the visual order of lines that mix
/// directions, and where a line may break inside a word).
CALLIPACK_CORE_EXPORT TextLayout textLayoutOf(const QVector<model::Letter> &letters);

/// What automatic letter placement works on.
struct PlacementInput {
    QImage container;                     ///< Grayscale8, 0 inside, 255 outside
    QVector<QPainterPath> letterShapes;   ///< each letter's glyph in em units (see SubdivisionInput)
    QVector<model::ConstraintCurve> constraints; ///< exclusions are not placed into
    TextLayout text;                      ///< the letters' words and lines
};

/// What automatic placement decides: the seeds, and the parts of the container it leaves out of
/// the packing.
struct PlacementResult {
    QVector<model::Seed> seeds;           ///< one per letter, container pixel frame
    /// Exclusion curves the placement chose (issue 13: thin parts — legs, tails, antennae too
    /// narrow for a letter — drawn from the container, as the paper draws Mona Lisa's nose).
    /// The host keeps them as the project's automatic exclusion curves, replacing those of an
    /// earlier placement; the designer may edit or delete them like their own.
    QVector<QPolygonF> exclusions;
    QStringList notes;                    ///< what the placement decided, for the user
};

/// What a subdivision works on (§3.2).
struct SubdivisionInput {
    QImage container;                     ///< Grayscale8, 0 inside, 255 outside
    QVector<model::Seed> seeds;           ///< one per letter, container pixel frame
    /// Each letter's glyph in em units at the origin; it is placed at its seed with
    /// geometry::seedTransform(seed, letterShapes[i].boundingRect().center()).
    QVector<QPainterPath> letterShapes;
    QVector<model::ConstraintCurve> constraints;
    int iterations = 0;                   ///< relaxation steps to run at most; 0 grows once
    TextLayout text;                      ///< the letters' words and lines (gaps between words)
};

/// What a subdivision produces.
struct SubdivisionResult {
    QVector<model::Seed> seeds;           ///< after relaxation (moved to centroids, rescaled)
    QImage labels;                        ///< Grayscale16 of the container's size: 0 no letter
                                          ///< (outside or excluded), i + 1 letter i
    QVector<QPainterPath> subregions;     ///< one closed path per letter, container frame
    int iterationsRun = 0;                ///< relaxation steps done (< iterations when converged)
    double lastMovement = 0.0;            ///< largest seed movement in the last step, pixels
    QStringList notes;                    ///< corrections made to the input, for the user
};

/// Divides the container among the letters (level-set growth + Lloyd relaxation, …).
class Subdivider
{
public:
    virtual ~Subdivider() = default;
    /// Initial seeds for the letters when the designer gives none: inside the container, spread
    /// over it, in reading order, and the parts of the container too thin for letters, left out
    /// as exclusions. `input.constraints` holds the designer's curves only (earlier automatic
    /// exclusions removed). Throws StageError when the letters cannot be placed.
    virtual PlacementResult placeLetters(const PlacementInput &input, const QVariantMap &parameters,
                                         Progress &progress) const = 0;
    /// Grows one subregion per seed until the container is consumed, relaxing the seeds
    /// `input.iterations` times at most (stopping early when they settle). Throws StageError for
    /// unusable input, Canceled on cancel.
    virtual SubdivisionResult subdivide(const SubdivisionInput &input,
                                        const QVariantMap &parameters,
                                        Progress &progress) const = 0;
};

} // namespace callipack::stages

#define CALLIPACK_SUBDIVIDER_IID "org.callipack.Subdivider/3.2"
Q_DECLARE_INTERFACE(callipack::stages::Subdivider, CALLIPACK_SUBDIVIDER_IID)
