// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>
#include <callipack/model/types.h>

#include <QImage>
#include <QMap>
#include <QObject>
#include <QStringList>

#include <optional>

namespace callipack::model {

/// Everything a Callipack document holds, as one value (what a project file stores).
///
/// Conventions: all geometry is in the container's pixel frame (x right, y down). The container
/// is an 8-bit grey image, 0 (black) inside and 255 (white) outside — the paper's black shape on
/// white. The object mask is 8-bit grey, 255 object and 0 background, unblurred (§3.1).
/// `subregions` and `glyphs` are keyed by their `letter` index.
struct CALLIPACK_CORE_EXPORT ProjectData {
    QImage sourceImage;              ///< the photo, RGB32 or ARGB32; may be null
    QVector<Stroke> strokes;         ///< fg/bg marks on the photo
    QImage objectMask;               ///< segmentation result (Grayscale8); may be null
    ContainerSettings containerSettings;
    QImage container;                ///< bi-level container (Grayscale8, 0 inside); may be null
    QVector<Letter> letters;         ///< the text, one entry per letter (grapheme cluster)
    QVector<ConstraintCurve> constraints;
    QVector<Subregion> subregions;
    QVector<WarpedGlyph> glyphs;
    QStringList typefaces;           ///< candidate font families (§3.4), in preference order
    bool tryLowerCase = true;        ///< candidates include lower-case glyphs
    bool tryUpperCase = true;        ///< candidates include upper-case glyphs
    /// How a glyph's case is chosen among the candidate cases; files before version 3 read as
    /// PerLetter (what they did).
    CasePolicy casePolicy = CasePolicy::PerText;
    /// Rows (files before version 4), or top-to-bottom columns read right to left.
    TextFlow textFlow = TextFlow::Rows;
    QMap<QString, QVariantMap> stageParameters; ///< per plugin id, values overriding defaults
    /// The editor's view of the document (issue 18, version 5): the canvas layers hidden and
    /// locked when it was saved, by name ("photo", "container", "subregions", "glyphs",
    /// "letters", "strokes", "constraints", "guides"). Not an edit: no undo step changes it;
    /// Project::setView() sets it, saving writes it, opening applies it.
    QStringList hiddenLayers;
    QStringList lockedLayers;

    ProjectData();
    /// The text the letters spell: a word's letters together, words on a line separated by one
    /// space, lines by a line feed.
    QString text() const;
    friend CALLIPACK_CORE_EXPORT bool operator==(const ProjectData &a, const ProjectData &b);
    friend bool operator!=(const ProjectData &a, const ProjectData &b) { return !(a == b); }
};

/// The paper's four typefaces (§3.4): URW Bookman, Bitstream Vera Sans, Courier (as Nimbus Mono
/// PS) and DejaVu Serif, in their bold faces ("Family:bold", fontconfig's style syntax): a bold
/// glyph inks more of its subregion, which lets the fitted warp keep the letter's own shape
/// (docs/warping-and-matching.md). Any installed family, with or without a style, may be chosen.
CALLIPACK_CORE_EXPORT QStringList defaultTypefaces();

/// Most letters a text may have (a short poem has 300; the project format allows 10000).
inline constexpr int kMaxTextLetters = 2000;

/// What makes a text unusable as the letters of a packing, or an empty string when it is fine:
/// unpaired surrogates, control characters other than tabs and line breaks, no letter at all,
/// more than kMaxTextLetters letters, a letter (a grapheme cluster of the NFC text) of more than
/// 16 code points.
CALLIPACK_CORE_EXPORT QString textProblem(const QString &text);

/// Letters for a text (issue 14): the text is normalised to NFC; a letter is a grapheme cluster
/// (QTextBoundaryFinder), words are separated by white space, lines by line breaks (LF, CR LF,
/// CR, U+2028, U+2029); empty lines and runs of spaces count once. Each letter knows its word
/// and line. Seeds are laid out as the text reads, default style. Characters textProblem()
/// rejects are left out.
CALLIPACK_CORE_EXPORT QVector<Letter> lettersForText(const QString &text);

/// Whether a letter joins the letter before it and the one after it in its word, by the Unicode
/// joining types of the three (Arabic, Syriac, N'Ko, Mongolian; 0 for no neighbour): what
/// chooses an Arabic letter's contextual form. Letters of other scripts join nothing.
struct Joining {
    bool before = false;
    bool after = false;
    friend bool operator==(const Joining &a, const Joining &b) { return a.before == b.before && a.after == b.after; }
    friend bool operator!=(const Joining &a, const Joining &b) { return !(a == b); }
};
CALLIPACK_CORE_EXPORT Joining joiningOf(char32_t character, char32_t before, char32_t after);
/// The joining of letter `i` with its word's neighbours (shape letters and other words join
/// nothing).
CALLIPACK_CORE_EXPORT Joining joiningOf(const QVector<Letter> &letters, int i);

/// Bidirectional text (issue 14; Unicode's bidi algorithm, UAX #9, for text without explicit
/// embeddings). A text reads right to left when more of its letters are of right-to-left
/// scripts (Hebrew, Arabic: bidi classes R and AL) than of left-to-right ones; that direction is
/// every line's paragraph direction, so a Hebrew line that starts with an English word still
/// runs from the right.
CALLIPACK_CORE_EXPORT bool readsRightToLeft(const QVector<Letter> &letters);
/// The embedding level of each letter (0, 1, 2: even runs left to right, odd right to left), each
/// line resolved as a paragraph of the given direction with a space between words (rules W1–W7,
/// N1–N2, I1–I2): "2007" in a Hebrew line is at level 2, the Hebrew at 1.
CALLIPACK_CORE_EXPORT QVector<int> bidiLevels(const QVector<Letter> &letters, bool rightToLeft);
/// Where each letter is drawn along its line, left to right (0 the leftmost letter of its line;
/// rule L2 on the levels): the visual order a reader sees.
CALLIPACK_CORE_EXPORT QVector<int> visualRanks(const QVector<Letter> &letters, bool rightToLeft);

/// The project with a new text (issue 14): `letters` replace the old ones, and each letter
/// that stays keeps its seed, style and shape, its subregion and its glyph (hand edits
/// included), renumbered. What stays: the unchanged words (longest common subsequence of the
/// words), and between two of them the common letters of the changed stretch when they are at
/// least half of it ("elephant" → "elephants", not "elephant" → "mouse"). Words that change
/// places are new. New letters take their place from `letters`, with no subregion or glyph. A
/// letter stays only with its whole cluster and, in a joining script, its contextual form.
CALLIPACK_CORE_EXPORT ProjectData retext(const ProjectData &before, const QVector<Letter> &letters);

/// Makes the letters' word and line indices valid (see Letter::word): starting at 0, never
/// decreasing, growing by at most one, a new line starting a new word. Keeps the letters'
/// grouping where it is valid.
CALLIPACK_CORE_EXPORT void renumberText(QVector<Letter> &letters);

/// Number of words and of lines of the letters (0 for none).
CALLIPACK_CORE_EXPORT int wordCount(const QVector<Letter> &letters);
CALLIPACK_CORE_EXPORT int lineCount(const QVector<Letter> &letters);

/// Normalises an image to the format the model stores for that role.
CALLIPACK_CORE_EXPORT QImage normalizedPhoto(const QImage &image);
/// 8-bit grey, every pixel 0 or 255.
CALLIPACK_CORE_EXPORT QImage normalizedContainer(const QImage &image);
/// 8-bit grey.
CALLIPACK_CORE_EXPORT QImage normalizedMask(const QImage &image);

/// Whether `p` (container pixel frame) lies on an inside pixel of a normalised container.
CALLIPACK_CORE_EXPORT bool isInsideContainer(const QImage &container, const QPointF &p);
/// `p` itself when it lies inside the container, else the centre of the nearest inside pixel
/// within `maxRadius` pixels (square rings, the nearest by distance in the first ring that has
/// one), or anywhere for a negative `maxRadius` (every pixel looked at); nullopt when there is
/// none (that near), or the container is null.
CALLIPACK_CORE_EXPORT std::optional<QPointF> nearestInsidePoint(const QImage &container, const QPointF &p,
                                                               int maxRadius = 64);

/// The document: owns a ProjectData and tells views what changed. Edits from the user go through
/// the commands in callipack/commands; this class only applies them and emits signals.
class CALLIPACK_CORE_EXPORT Project : public QObject
{
    Q_OBJECT
public:
    enum class Part {
        SourceImage = 0x1,
        Strokes = 0x2,
        ObjectMask = 0x4,
        Container = 0x8,
        Letters = 0x10,
        Constraints = 0x20,
        Subregions = 0x40,
        Glyphs = 0x80,
        Candidates = 0x100, ///< typefaces and cases
        StageParameters = 0x200,
        All = 0x3ff
    };
    Q_DECLARE_FLAGS(Parts, Part)
    Q_FLAG(Parts)

    explicit Project(QObject *parent = nullptr);
    explicit Project(ProjectData data, QObject *parent = nullptr);

    /// The whole document as a value.
    const ProjectData &data() const { return m_data; }
    /// Replaces the whole document; emits changed(All).
    void setData(ProjectData data);
    /// Copies the named parts from data (e.g. Letters | Subregions after a stage run) and emits
    /// changed(parts). Letters covers the letters; Candidates covers typefaces and cases.
    /// The view state saved with the document (ProjectData::hiddenLayers, lockedLayers): not an
    /// edit, no signal.
    void setView(const QStringList &hiddenLayers, const QStringList &lockedLayers)
    {
        m_data.hiddenLayers = hiddenLayers;
        m_data.lockedLayers = lockedLayers;
    }
    void assignParts(const ProjectData &data, Parts parts);

    const QImage &sourceImage() const { return m_data.sourceImage; }
    /// Sets the photo (normalised with normalizedPhoto).
    void setSourceImage(const QImage &image);

    const QVector<Stroke> &strokes() const { return m_data.strokes; }
    void setStrokes(const QVector<Stroke> &strokes);
    /// Inserts a stroke at index (0 ≤ index ≤ count).
    void insertStroke(int index, const Stroke &stroke);
    /// Removes the stroke at index.
    void removeStroke(int index);

    const QImage &objectMask() const { return m_data.objectMask; }
    void setObjectMask(const QImage &mask);

    const ContainerSettings &containerSettings() const { return m_data.containerSettings; }
    void setContainerSettings(const ContainerSettings &settings);

    const QImage &container() const { return m_data.container; }
    /// Sets the bi-level container (normalised with normalizedContainer).
    void setContainer(const QImage &container);

    const QVector<Letter> &letters() const { return m_data.letters; }
    QString text() const { return m_data.text(); }
    /// Replaces the letters; subregions and glyphs that name a letter no longer there are dropped.
    void setLetters(const QVector<Letter> &letters);
    void setSeed(int letter, const Seed &seed);
    void setStyle(int letter, const GlyphStyle &style);

    const QVector<ConstraintCurve> &constraints() const { return m_data.constraints; }
    void setConstraints(const QVector<ConstraintCurve> &constraints);
    void insertConstraint(int index, const ConstraintCurve &curve);
    void removeConstraint(int index);

    const QVector<Subregion> &subregions() const { return m_data.subregions; }
    void setSubregions(const QVector<Subregion> &subregions);
    /// Index into subregions() of the subregion of a letter, or -1.
    int subregionIndexOf(int letter) const;
    /// Sets the path of the subregion at index.
    void setSubregionPath(int index, const QPainterPath &path);

    const QVector<WarpedGlyph> &glyphs() const { return m_data.glyphs; }
    void setGlyphs(const QVector<WarpedGlyph> &glyphs);
    /// Index into glyphs() of the glyph of a letter, or -1.
    int glyphIndexOf(int letter) const;
    /// Replaces the glyph at index.
    void setGlyph(int index, const WarpedGlyph &glyph);

    const QStringList &typefaces() const { return m_data.typefaces; }
    void setCandidateSettings(const QStringList &typefaces, bool lower, bool upper);
    CasePolicy casePolicy() const { return m_data.casePolicy; }
    /// Sets the case policy; emits changed(Candidates).
    void setCasePolicy(CasePolicy policy);
    TextFlow textFlow() const { return m_data.textFlow; }
    /// Rows or columns for the next automatic placement (emits Part::Candidates, the text's
    /// settings, like the case policy).
    void setTextFlow(TextFlow flow);

    /// Parameter overrides for a plugin id (empty when none).
    QVariantMap stageParameters(const QString &pluginId) const;
    void setStageParameters(const QString &pluginId, const QVariantMap &values);

Q_SIGNALS:
    /// Some parts of the document changed.
    void changed(callipack::model::Project::Parts parts);
    /// One letter's seed or style changed (also covered by changed(Letters)).
    void letterChanged(int letter);
    /// One subregion's path changed (index into subregions()).
    void subregionChanged(int index);
    /// One glyph changed (index into glyphs()).
    void glyphChanged(int index);

private:
    void dropOrphans();
    ProjectData m_data;
};

} // namespace callipack::model

Q_DECLARE_OPERATORS_FOR_FLAGS(callipack::model::Project::Parts)
