// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/glyph_matching.h>

#include <QPointer>
#include <QSet>
#include <QWidget>

#include <functional>
#include <optional>

class QComboBox;
class QLabel;
class QMenu;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QListWidgetItem;
class QTreeWidget;
class QUndoStack;

namespace callipack::model { class Project; }
namespace callipack::geometry { class GlyphProvider; }

namespace callipack::app {

class CorrespondencePlot;
class LegibilityWatcher;

/// The "Text" dock (issue 14): the text (several words and lines; Set Text or Ctrl+Return sets
/// it), the case policy, then per letter its word, its chosen typeface, glyph (case), shift and the costs
/// Δg, Δo, Δa, Δ of §3.4, and a candidate browser for the current letter — a thumbnail of every
/// candidate's best warp (other typefaces and cases), cheapest first. Activating a candidate
/// (double-click or Enter) draws that warp instead, as one undoable command. Below it, Δ over
/// every correspondence of the selected candidate (Fig. 9): stepping through them shows each
/// warp live, and Use This Correspondence draws it (one undoable command).
class LettersWidget : public QWidget
{
    Q_OBJECT
public:
    /// What warping a candidate needs (the window resolves the stage plugins' parameters);
    /// nullopt with *error when the stages cannot run.
    using SettingsProvider = std::function<std::optional<stages::MatchSettings>(QString *error)>;

    LettersWidget(const geometry::GlyphProvider &glyphs, SettingsProvider settings,
                  QWidget *parent = nullptr);

    /// The document shown and the stack its commands go to (either may be null: empty view).
    void setProject(model::Project *project, QUndoStack *undoStack);
    /// Shows in the table's "Reads" column how each glyph reads (issue 13); null: nothing.
    void setLegibility(const LegibilityWatcher *watcher);

    /// The letter table (objectName "letterTable"): one row per letter, in letter order.
    QTreeWidget *letterTable() const { return m_table; }
    /// The text field (objectName "textEdit"): the project's text, lines as lines.
    QPlainTextEdit *textEdit() const { return m_text; }
    /// The case policy chooser (objectName "casePolicy").
    QComboBox *casePolicyBox() const { return m_casePolicy; }
    /// Rows or columns (objectName "textFlow").
    QComboBox *textFlowBox() const { return m_textFlow; }
    /// The candidate browser (objectName "candidateList") of the current letter.
    QListWidget *candidateList() const { return m_candidates; }
    /// The letter whose candidates are shown, or −1.
    int currentLetter() const;
    /// Shows a letter's candidates (selects its row).
    void setCurrentLetter(int letter);
    /// Draws candidate `row` of the current letter's list instead of the chosen one: one undo
    /// command "Use <typeface> ‘g’ for ‘l’". False when there is nothing to do or it failed
    /// (the reason in *error).
    bool chooseCandidate(int row, QString *error = nullptr);
    /// Draws candidate `row` at correspondence `shift` (Fig. 9): one undo command. False when
    /// there is nothing to do or it failed (the reason in *error).
    bool chooseCorrespondence(int row, int shift, QString *error = nullptr);
    /// The plot of Δ over the shifts of the candidate selected in the browser.
    CorrespondencePlot *correspondencePlot() const { return m_plot; }
    /// "Use This Correspondence" (objectName "useCorrespondence").
    QPushButton *useCorrespondenceButton() const { return m_useShift; }
    /// Marks stale letters (issue 18) in the table: "stale" in the Glyph column, with why.
    void setStale(const QSet<int> &letters, const QString &reason);
    /// Selects the rows of these letters (the canvas selection), without selectionEdited().
    void setSelectedLetters(const QVector<int> &letters);
    /// The letters the table's context menu acts on: the selected rows, else the current one.
    QVector<int> chosenLetters() const;
    /// The glyph menu for `letters` (the caller runs or deletes it): Lock Glyph / Unlock Glyph
    /// and Unlock and Re-match, which emit lockRequested() and unlockAndRematchRequested().
    QMenu *contextMenu(QWidget *parent, const QVector<int> &letters);

Q_SIGNALS:
    /// Choosing a candidate failed; the message says why.
    void failed(const QString &message);
    /// The designer asked to set this text (the window checks it and pushes the command).
    void textEntered(const QString &text);
    /// Lock Glyph / Unlock Glyph (issue 18) for these letters.
    void lockRequested(const QVector<int> &letters, bool locked);
    /// Unlock and Re-match (issue 18) for these letters.
    void unlockAndRematchRequested(const QVector<int> &letters);
    /// The designer selected these rows (issue 18: the canvas selection follows).
    void selectionEdited(const QVector<int> &letters);

private:
    void rebuildTable();
    void updateTextField();
    void rebuildCandidates();
    void fillCandidates();
    void updateReading(int letter);
    void updateCorrespondence();
    void showShift(int shift);
    QIcon thumbnail(const QPainterPath &outline) const;
    /// What the candidate list was last filled from: the letter and the project without what
    /// its thumbnails do not depend on (the letters' styles, the view). A style edit or a row
    /// update of the table then keeps the list instead of warping every candidate again (it did,
    /// 25 ms for each restyled letter of the sample: a restyle of 8 letters took 0.2 s).
    static model::ProjectData candidateInputs(const model::ProjectData &data);
    int m_candidatesLetter = -1;
    std::optional<model::ProjectData> m_candidatesFrom;

    const geometry::GlyphProvider &m_glyphs;
    SettingsProvider m_settings;
    model::Project *m_project = nullptr;
    QUndoStack *m_undoStack = nullptr;
    QTreeWidget *m_table = nullptr;
    QListWidget *m_candidates = nullptr;
    QLabel *m_hint = nullptr;
    CorrespondencePlot *m_plot = nullptr;
    QLabel *m_shiftPreview = nullptr;
    QPushButton *m_useShift = nullptr;
    QPlainTextEdit *m_text = nullptr;
    QPushButton *m_setText = nullptr;
    QComboBox *m_casePolicy = nullptr;
    QComboBox *m_textFlow = nullptr;
    bool m_rebuilding = false;
    QPointer<const LegibilityWatcher> m_legibility;
    QSet<int> m_stale;
    QVector<int> m_selection;
    bool m_settingSelection = false;
    void applySelection();
    QString m_staleReason;
};

} // namespace callipack::app
