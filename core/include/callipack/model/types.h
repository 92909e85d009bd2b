// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Value types of the Callipack document. They carry no behaviour beyond comparison so the
// undo commands can store before/after copies and tests can compare them.
#include <callipack/core_export.h>

#include <QColor>
#include <QPainterPath>
#include <QPointF>
#include <QPolygonF>
#include <QString>
#include <QVariantMap>
#include <QVector>

#include <optional>

namespace callipack::model {

/// Where and how a letter starts (§3.2): position in the container's pixel frame, angle in
/// degrees (clockwise, y down), and a scale where 1 means one em = 100 px.
struct Seed {
    QPointF position;
    double angle = 0.0;
    double scale = 1.0;
    friend bool operator==(const Seed &a, const Seed &b)
    {
        return a.position == b.position && a.angle == b.angle && a.scale == b.scale;
    }
    friend bool operator!=(const Seed &a, const Seed &b) { return !(a == b); }
};

/// How one glyph is drawn: a RenderStyle plugin id, its parameters, and the stroke-direction
/// guide curves (§4) the designer drew for it, in the container's pixel frame.
struct GlyphStyle {
    QString styleId = QStringLiteral("style-solid");
    QVariantMap parameters;
    QVector<QPolygonF> guideCurves;
    friend bool operator==(const GlyphStyle &a, const GlyphStyle &b)
    {
        return a.styleId == b.styleId && a.parameters == b.parameters
            && a.guideCurves == b.guideCurves;
    }
    friend bool operator!=(const GlyphStyle &a, const GlyphStyle &b) { return !(a == b); }
};

/// One letter of the text: a grapheme cluster of the NFC text (its first code point, the
/// character, and the code points after it, the marks), the word and line of the text it belongs
/// to, its seed and the style its glyph is drawn with. The style lives with the letter so it
/// survives re-matching.
struct Letter {
    char32_t character = U'a';
    /// The cluster's code points after the first: combining marks with no precomposed character
    /// ("n̈", Devanagari vowel signs), a variation selector… Empty for most letters. The glyph is
    /// the cluster shaped with HarfBuzz (geometry::GlyphText); a case variant changes the
    /// character only.
    QString marks;
    /// Index of the letter's word in the text (0-based, in text order over all lines), and of its
    /// line (0-based). Over a project's letters both never decrease and grow by at most one from
    /// one letter to the next; a new line starts a new word (see model::lettersForText).
    int word = 0;
    int line = 0;
    Seed seed;
    GlyphStyle style;
    /// A custom "letter" (the paper's musical symbols and seal-script characters, §5): an
    /// imported shape, in em units with y down and its base on y = 0 like a glyph outline,
    /// warped and drawn instead of a glyph (no typefaces, no cases). Empty for a character.
    /// A shape letter's character is kShapeCharacter.
    QPainterPath shape;
    QString shapeName; ///< what the shape is called (the file it came from), for display
    bool isShape() const { return !shape.isEmpty(); }
    friend bool operator==(const Letter &a, const Letter &b)
    {
        return a.character == b.character && a.marks == b.marks && a.word == b.word && a.line == b.line
            && a.seed == b.seed && a.style == b.style && a.shape == b.shape
            && a.shapeName == b.shapeName;
    }
    friend bool operator!=(const Letter &a, const Letter &b) { return !(a == b); }
};

/// The character that stands for a shape letter in the word's text: U+FFFC OBJECT REPLACEMENT
/// CHARACTER.
inline constexpr char32_t kShapeCharacter = U'\uFFFC';

/// How the text runs through the shape (issue 14): in rows, or in top-to-bottom columns read
/// from right to left (traditional vertical CJK writing).
enum class TextFlow { Rows, Columns };

/// A foreground or background mark the designer made on the photo (§3.1).
struct Stroke {
    enum class Kind { Foreground, Background };
    Kind kind = Kind::Foreground;
    double width = 8.0;
    QPolygonF points;
    friend bool operator==(const Stroke &a, const Stroke &b)
    {
        return a.kind == b.kind && a.width == b.width && a.points == b.points;
    }
    friend bool operator!=(const Stroke &a, const Stroke &b) { return !(a == b); }
};

/// A closed curve constraining the subdivision (§3.2, Fig. 5 and 6), or giving words of the
/// text a part of the figure of their own (issue 14, Fig. 12 and 17b: a word region).
struct ConstraintCurve {
    enum class Kind { ForcedCluster, Exclusion, WordRegion };
    Kind kind = Kind::ForcedCluster;
    QPolygonF polygon;
    /// Drawn by automatic placement, not by the designer (a thin part left out of the packing):
    /// placing the letters again replaces it. Editing it makes it the designer's.
    bool automatic = false;
    /// A word region's words (0-based indices into the text's words, ascending): they are placed,
    /// grown and relaxed only inside the curve, the rest of the text only outside. Empty for
    /// the other kinds.
    QVector<int> words{};
    friend bool operator==(const ConstraintCurve &a, const ConstraintCurve &b)
    {
        return a.kind == b.kind && a.polygon == b.polygon && a.automatic == b.automatic
            && a.words == b.words;
    }
    friend bool operator!=(const ConstraintCurve &a, const ConstraintCurve &b) { return !(a == b); }
};

/// The subregion R_i a letter's glyph is warped into: an editable closed path.
struct Subregion {
    int letter = -1;
    QPainterPath path;
    friend bool operator==(const Subregion &a, const Subregion &b)
    {
        return a.letter == b.letter && a.path == b.path;
    }
    friend bool operator!=(const Subregion &a, const Subregion &b) { return !(a == b); }
};

/// The cost terms of §3.4: Δ = αΔg + βΔo + γΔa.
struct MatchCosts {
    double shape = 0.0;       ///< Δg, mean χ² distance of shape contexts
    double orientation = 0.0; ///< Δo = |θ|/π
    double area = 0.0;        ///< Δa = 1 − A_w/A_r
    double total = 0.0;       ///< Δ
    friend bool operator==(const MatchCosts &a, const MatchCosts &b)
    {
        return a.shape == b.shape && a.orientation == b.orientation && a.area == b.area
            && a.total == b.total;
    }
    friend bool operator!=(const MatchCosts &a, const MatchCosts &b) { return !(a == b); }
};

/// One glyph tried for a letter: a typeface, the character drawn (after the case choice), the
/// best cyclic shift k of the correspondence and the costs at that shift.
/// Equal Δ curves, NaN equal to NaN.
inline bool sameCosts(const QVector<double> &a, const QVector<double> &b)
{
    if (a.size() != b.size())
        return false;
    for (qsizetype i = 0; i < a.size(); ++i)
        if (!(a[i] == b[i] || (a[i] != a[i] && b[i] != b[i])))
            return false;
    return true;
}

struct GlyphCandidate {
    QString fontFamily;
    char32_t glyph = U'a';
    int shift = 0;
    MatchCosts costs;
    /// The matcher drew this candidate and its cheapest correspondences and each lost pieces or
    /// holes of the letter (a stroke cut at the subregion's border, a fold): it is offered after
    /// every candidate that was not found torn.
    bool torn = false;
    /// The warper plugin that draws this candidate, when it is not the project's default one
    /// (the hull warp): e.g. "warp-spine". Empty for the default.
    QString warper;
    /// Fig. 9 (issue 15): Δ at every shift k (the correspondence of hull sample j with region
    /// sample j + k), rounded to 1e-4, NaN where it was not scored (a folded warp once an
    /// unfolded one was found, or no finite cost); empty when not recorded. shiftRanks[k] is
    /// the shift's rank (0 upright and unfolded, 1 turned too far, 2 folded, 3 not scored).
    QVector<double> shiftCosts;
    QByteArray shiftRanks;
    /// The same typeface, glyph and warper: the same candidate at whatever shift.
    bool sameGlyphAs(const GlyphCandidate &other) const
    {
        return fontFamily == other.fontFamily && glyph == other.glyph && warper == other.warper;
    }
    friend bool operator==(const GlyphCandidate &a, const GlyphCandidate &b)
    {
        return a.fontFamily == b.fontFamily && a.glyph == b.glyph && a.shift == b.shift
            && a.costs == b.costs && a.torn == b.torn && a.warper == b.warper
            && a.shiftRanks == b.shiftRanks && sameCosts(a.shiftCosts, b.shiftCosts);
    }
    friend bool operator!=(const GlyphCandidate &a, const GlyphCandidate &b) { return !(a == b); }
};

/// The result of warping and matching one letter (§3.3–3.4).
struct WarpedGlyph {
    int letter = -1;
    GlyphCandidate chosen;    ///< the candidate drawn
    int sampleCount = 100;    ///< n, samples on C_i and R_i; the correspondence is (n, chosen.shift)
    QPainterPath outline;     ///< the warped outline in the container frame (holes by odd-even)
    bool handEdited = false;  ///< the designer edited the outline by hand
    /// The designer's choice (issue 18, "choices are locks"): a candidate picked in the browser
    /// or a glyph locked from the letters list. Later runs keep it — Warp & Match leaves it,
    /// re-subdividing keeps or re-fits it, a subregion edit re-warps the same candidate — until
    /// the designer unlocks it. A hand-edited glyph is locked whatever this says (isLocked()).
    bool locked = false;
    bool isLocked() const { return locked || handEdited; }
    QVector<GlyphCandidate> candidates; ///< every candidate's best shift and cost, best first
    friend bool operator==(const WarpedGlyph &a, const WarpedGlyph &b)
    {
        return a.letter == b.letter && a.chosen == b.chosen && a.sampleCount == b.sampleCount
            && a.outline == b.outline && a.handEdited == b.handEdited && a.locked == b.locked
            && a.candidates == b.candidates;
    }
    friend bool operator!=(const WarpedGlyph &a, const WarpedGlyph &b) { return !(a == b); }
};

/// Container extraction settings (§3.1): Gaussian blur σ in pixels and brightness threshold.
/// How §3.1 turns a segmented photo into a container (issue 15): the blurred object mask
/// thresholded (a plain silhouette), or the blurred object thresholded by brightness (the paper's
/// Fig. 3, interior dark detail kept).
enum class ContainerMode { Silhouette, Brightness };

/// The threshold a container mode starts from: 128 keeps a silhouette's edge where the mask's
/// is; for brightness, a darkness of 32 and more is ink (docs/segmentation.md § Brightness).
inline int defaultContainerThreshold(ContainerMode mode) { return mode == ContainerMode::Brightness ? 32 : 128; }

struct ContainerSettings {
    double blurSigma = 2.0;
    int threshold = 128;
    ContainerMode mode = ContainerMode::Silhouette; ///< files without a mode read as silhouette
    friend bool operator==(const ContainerSettings &a, const ContainerSettings &b)
    {
        return a.blurSigma == b.blurSigma && a.threshold == b.threshold && a.mode == b.mode;
    }
    friend bool operator!=(const ContainerSettings &a, const ContainerSettings &b) { return !(a == b); }
};

/// How the case of each letter's glyph is chosen (issue 14). The project's lower/upper flags say
/// which cases are candidates; the policy says how a glyph's case is picked among them.
enum class CasePolicy {
    PerLetter, ///< each letter takes the case that fits its subregion best (the paper, §3.4)
    PerWord,   ///< each word takes the case whose glyphs cost least summed over the word
    AsTyped,   ///< every letter as typed (the candidate cases are not used)
    PerText,   ///< the text in one way: each word in its own form (lower case, a name as typed,
               ///< capitals as typed) or all in capitals, whichever costs least summed over the text
};
/// "per-letter", "per-word", "as-typed", "per-text".
CALLIPACK_CORE_EXPORT QString casePolicyName(CasePolicy policy);
/// The policy of a name casePolicyName() gives, or nullopt.
CALLIPACK_CORE_EXPORT std::optional<CasePolicy> casePolicyFromName(const QString &name);

/// Printable form of a code point for messages: 'é' (U+00E9).
CALLIPACK_CORE_EXPORT QString describeCodePoint(char32_t c);
/// A letter as the interface names it: its character, or its shape's name.
CALLIPACK_CORE_EXPORT QString letterText(const Letter &letter);
/// A letter for messages: describeCodePoint() of its character, or "shape ‘name’".
CALLIPACK_CORE_EXPORT QString describeLetter(const Letter &letter);
/// The string holding one code point.
CALLIPACK_CORE_EXPORT QString codePointToString(char32_t c);
/// The code points of a string, in order.
CALLIPACK_CORE_EXPORT QVector<char32_t> codePointsOf(const QString &text);

} // namespace callipack::model
