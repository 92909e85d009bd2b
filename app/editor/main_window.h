// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "document_lifecycle.h"
#include "jobs/container_job.h"
#include "jobs/stage_runner.h"

#include <callipack/io/export.h>
#include <callipack/stages/glyph_matching.h>
#include <callipack/stages/locked_glyphs.h>

#include <QMainWindow>
#include <QMessageBox>
#include <QPainterPath>
#include <QPointer>
#include <QVariantMap>

class QDialog;

#include <functional>
#include <memory>
#include <optional>

class QAction;
class QMenu;
class QTimer;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QDockWidget;
class QLabel;
class QLineEdit;
class QProgressBar;
class QToolButton;
class QUndoView;

namespace callipack::model { class Document; }
namespace callipack::plugins { class PluginRegistry; }
namespace callipack::geometry { class GlyphProvider; }

namespace callipack::app {

class CanvasScene;
class CanvasView;
class MoveLetterTool;
class NodeEditTool;
class CurveTool;
class LegibilityWatcher;
class LettersWidget;
class StageSettingsWidget;
class StyleWidget;
class TransformWidget;
class MessageBar;
struct Preferences;
class LayersWidget;

/// Whether one of the main window's actions can be used now, and why not when that is worth its
/// tooltip (a missing plugin); each action's rule is its row of the action table
/// (main_window_actions.cpp).
struct ActionState {
    bool enabled = true;
    QString reason;
};

/// The editor's main window: one document, its canvas, the history dock, menus and status bar.
/// Every path that would drop unsaved changes (New, Open, closing) asks first; file errors are
/// reported in a message box. Both go through replaceable hooks so tests need no modal dialog.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    /// Asked when unsaved changes would be lost; answers Save, Discard or Cancel.
    /// `documentName` is what the title shows ("Untitled" or the file's base name).
    using UnsavedChangesPrompt = DocumentLifecycle::UnsavedChangesPrompt;
    /// Shows a failure to the user.
    using ErrorReporter =
        std::function<void(QWidget *parent, const QString &title, const QString &message)>;

    /// Asked before Warp & Match replaces glyphs edited by hand (`letters` names them): Yes
    /// re-matches them too, No matches only the others, Cancel nothing.
    using HandEditPrompt = std::function<QMessageBox::StandardButton(QWidget *parent, const QStringList &letters)>;
    /// Asked before Subdivide makes new subregions under `locked` locked glyphs (issue 18):
    /// re-fit them, keep them as they are, or nullopt to cancel; *remember true to not ask again.
    using LockedGlyphsPrompt =
        std::function<std::optional<stages::LockedGlyphPolicy>(QWidget *parent, int locked, bool *remember)>;
    /// A window on a new, empty document; discovers the plugins.
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    /// The document the window edits.
    model::Document &document() { return *m_document; }
    /// The plugins found at start-up.
    const plugins::PluginRegistry &pluginRegistry() const { return *m_registry; }
    /// The canvas (objectName "canvas").
    CanvasView *canvas() const { return m_canvas; }
    /// The canvas's scene.
    CanvasScene *scene() const { return m_scene; }
    /// The history list (objectName "historyView") in the dock "historyDock".
    QUndoView *historyView() const { return m_historyView; }

    /// The move tool (Edit › Move Letters, the default tool).
    MoveLetterTool *moveTool() const { return m_moveTool.get(); }
    /// The node editing tool (Edit › Edit Nodes, objectName of its action "editNodesAction").
    NodeEditTool *nodeTool() const { return m_nodeTool.get(); }
    /// The "Word & letters" dock's contents (objectName "letters", dock "lettersDock"): the
    /// letters' costs and the candidate browser.
    LettersWidget *letters() const { return m_letters; }
    /// The "Stage settings" form (objectName "stageSettings") in the dock "stageSettingsDock".
    StageSettingsWidget *stageSettings() const { return m_stageSettings; }
    /// The "Style" dock's contents (objectName "style", dock "styleDock").
    StyleWidget *styleWidget() const { return m_style; }
    /// The strip above the canvas where mistakes and warnings are said (objectName "messageBar").
    MessageBar *messageBar() const { return m_messageBar; }
    /// The "Transform" dock's contents (objectName "transform", dock "transformDock").
    TransformWidget *transformWidget() const { return m_transform; }
    /// The "Layers" dock's contents (objectName "layers", dock "layersDock").
    LayersWidget *layers() const { return m_layers; }
    /// Runs the workflow's stages off the GUI thread, one at a time.
    StageRunner *stageRunner() const { return m_runner; }
    /// True while a stage runs (the stage actions are disabled meanwhile).
    bool isStageRunning() const { return m_runner->isRunning(); }
    /// Cancels a stage run and the style drawings under way and waits for their threads at most
    /// `milliseconds` in all: false when a plugin is still running then (it ignores its
    /// deadline and the cancel request; the host cannot stop a thread it does not own), which
    /// `*who` then names. The editor's exit asks this before the window goes (main.cpp).
    bool finishWorkers(int milliseconds, QString *who = nullptr);
    /// Derives the container off the GUI thread while σ, the threshold or the mode move.
    ContainerJob *containerJob() const { return m_containerJob; }
    /// The letters selected on the canvas, in letter order.
    QVector<int> selectedLetters() const;

    /// Writes the document's drawing to a file in the format its suffix names (svg, pdf, ps,
    /// eps, png). False on failure (reported).
    bool exportTo(const QString &fileName, const io::ExportOptions &options);

    /// Replaces the unsaved-changes question (default: a QMessageBox).
    void setUnsavedChangesPrompt(UnsavedChangesPrompt prompt);
    /// Replaces the hand-edit question (default: a QMessageBox).
    void setHandEditPrompt(HandEditPrompt prompt);
    /// Replaces the locked-glyphs question (default: a QMessageBox with a "do not ask again" box).
    void setLockedGlyphsPrompt(LockedGlyphsPrompt prompt);
    /// Replaces the error display (default: a warning QMessageBox).
    void setErrorReporter(ErrorReporter reporter);
    /// Why the subregions or glyphs no longer follow from the container and the settings (issue
    /// 18: a setting changed with Re-run off or over locked glyphs, the container changed after
    /// subdividing), empty when they do. The stale letters carry a badge on the canvas and a mark
    /// in the letters list.
    QString staleReason() const { return m_staleReason; }

    /// Opens a project file, after asking about unsaved changes. False when cancelled or when
    /// loading failed (reported; the document is left as it was).
    bool openFile(const QString &fileName);
    /// The file name Save As and Export suggest, without folder or suffix: the document's own,
    /// else the photo's or container image's it was started from, else the text's first word,
    /// else "Untitled" (issue 18).
    QString suggestedBaseName() const;
    /// Saves the document to a file, which becomes its file. False on failure (reported).
    bool saveTo(const QString &fileName);

    /// File › Revert: reloads the document's file, dropping the unsaved changes (no question;
    /// the menu action asks first). False without a file or when loading fails (reported).
    bool revertToSaved();
    /// Autosave (§ crash safety): every `seconds` (0: off; default from the settings, 120 s) a
    /// modified document is written atomically to autosaveFile() in the per-user data folder,
    /// with the file it belongs to; saving, reverting, New, Open and a normal close remove it.
    void setAutosaveInterval(int seconds);
    int autosaveInterval() const;
    /// Writes the autosave now if the document is modified. False when nothing was written.
    bool autosaveNow();
    /// This window's autosave file (it need not exist).
    QString autosaveFile() const { return m_lifecycle->autosaveFile(); }
    /// Autosaves left behind by windows that did not close normally (a crash, a kill), newest
    /// first; those of other running processes are not listed.
    static QStringList orphanedAutosaves();
    /// Windows made after this load their plugins' code in a child process first (`program`
    /// with `arguments`, which runs plugins::probeHere(): main.cpp's --probe-plugins), so a plugin
    /// that crashes or hangs while loading is disabled instead of killing the editor (issue 19;
    /// plugin_probe.h). Files that loaded before are not probed again until they change. Off
    /// unless set (tests construct windows in their own process).
    static void setPluginProbe(const QString &program, const QStringList &arguments);
    /// The crash guard's marker file of the plugins (in the per-user data folder); empty when
    /// there is no such folder.
    static QString pluginCrashGuardFile();
    /// Opens an orphaned autosave as unsaved work: the file it belongs to (if any) is loaded and
    /// the autosaved state pushed as one undo entry "Recover unsaved changes", so undo shows the
    /// saved file and Save writes the recovered work there. The autosave is then removed.
    bool recoverAutosave(const QString &autosave);
    /// Asks (through the recovery prompt) about each orphaned autosave: recover it or drop it.
    void offerRecovery();
    /// Replaces the recovery question (default: a QMessageBox): true to recover.
    void setRecoveryPrompt(std::function<bool(QWidget *parent, const QString &description)> prompt);

    /// Stores preferences (QSettings) and applies what applies at once (the autosave interval);
    /// the rest is what New and New from … start with.
    void applyPreferences(const Preferences &preferences);
    /// What New starts with: the preferred typefaces (those installed), cases and weights.
    model::ProjectData newProjectTemplate() const;
    /// Sets this project's candidate typefaces and cases (one undo entry "Set typefaces").
    /// False when unchanged or refused (an unusable typeface is reported).
    bool setCandidates(const QStringList &typefaces, bool lower, bool upper);
    /// Empty when a typeface (a fontconfig name) is installed, else why not.
    QString typefaceProblem(const QString &typeface) const;
    /// File › Open Recent: the remembered project files, most recent first (at most 8).
    QStringList recentFiles() const;

    /// "Untitled" for a new document, else the file's base name.
    QString documentName() const;

    /// Help › User Guide (F1): the installed guide (userGuideFile()) in a window of its own.
    /// False, reported, when it is not installed.
    bool showUserGuide();
    /// The installed user guide, share/doc/callipack/user-guide.md beside bin/; empty if none.
    static QString userGuideFile();

    /// Restores the window geometry and dock layout saved by writeSettings().
    void readSettings();
    /// Saves the window geometry and dock layout (QSettings).
    void writeSettings() const;

public Q_SLOTS:
    /// File › New: asks about unsaved changes, then starts an empty document. False if cancelled.
    bool newFile();
    /// File › Open…: asks about unsaved changes, picks a file with a dialog, opens it.
    void open();
    /// File › Save: saves to the document's file, or asks for one. False on failure or cancel.
    bool save();
    /// File › Save As…: picks a file with a dialog and saves there. False on failure or cancel.
    bool saveAs();
    /// Step 2: replaces the text (issue 14: words, lines), keeping what was made of the letters
    /// that stay (model::retext), in one undo entry. False when unchanged or refused (reported).
    bool setWord(const QString &word);
    /// File › Import Shape as Letter: an SVG drawing traced into a shape letter appended to the
    /// word (§5's symbols), one undo entry. False when the file is refused (reported).
    bool importShape(const QString &fileName);
    /// Step 2, Auto place: spreads the letters over the container in reading order, on the
    /// worker thread. False when no run started (reported, or another run is in progress).
    bool autoPlaceLetters();
    /// Step 3, Step: one relaxation step of the subdivision. False when no run started.
    bool subdivideStep();
    /// Step 3, Run: as many relaxation steps as the subdivider's "iterations" setting.
    bool subdivideRun();
    /// Letters list › Unlock and Re-match (issue 18): the letters' glyphs matched afresh over
    /// every candidate, locked or edited ones included. False when no run started.
    bool unlockAndRematch(const QVector<int> &letters);
    /// Letters list › Lock Glyph / Unlock Glyph: one undo entry. A hand-edited glyph stays
    /// locked (Unlock and Re-match replaces it). False when nothing changed.
    bool setGlyphsLocked(const QVector<int> &letters, bool locked);
    /// Step 1: segments the photo with the strokes (the method chosen in the toolbar), on the
    /// worker thread; the container follows from blur σ and threshold. False when no run started.
    bool segment();
    /// File › New from Photo / from Container Image: a new document starting from an image file
    /// (a photo to segment, or a container whose dark or opaque side is inside). False when
    /// cancelled or the file is refused (reported; the document is left as it was).
    bool newFromImage(const QString &fileName, bool isContainer);
    /// newFromImage() and openFile() once unsaved changes have been asked about (File › Open and
    /// New from Photo ask before their file dialog, once).
    bool startFromImage(const QString &fileName, bool isContainer);
    bool loadFile(const QString &fileName);
    /// Step 4: warps and matches the selected letters, or all when none is selected.
    bool warpAndMatch();
    /// Step 6, Export…: asks for a file and the options, then exports.
    void exportDrawing();
    /// Cancels the running stage (the model stays as it was).
    void cancelStage();
    /// Help › About Callipack.
    void showAbout();
    /// Help › About Plugins: the plugins found, with status and errors.
    void showAboutPlugins();
    /// Edit › Preferences…: typefaces, cases and α β γ for new projects; the autosave interval.
    void showPreferences();
    /// Stages › Typefaces & Cases…: this project's candidates, one undo entry.
    void editCandidates();

Q_SIGNALS:
    /// A stage run ended; `applied` when its result was pushed as one undo command (false when
    /// canceled, failed or discarded).
    void stageFinished(bool applied);

protected:
    void closeEvent(QCloseEvent *event) override;
    void showEvent(QShowEvent *event) override;
    /// Drops of a project file open it; of an image start a new document from it (a two-level
    /// image as the container, anything else as the photo).
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createActions(); // main_window_actions.cpp: the table of actions
    /// A tool chosen (the tool group's action): the canvas uses it, and its layer is shown.
    void useTool(QAction *action);
    void createMenus();
    void createDocks();
    void createStatusBar();
    void createWorkflowToolBar();
    /// Starts a stage run on a copy of the project; `failureTitle` heads its error message.
    bool startStage(const QString &failureTitle, model::Project::Parts parts, StageRunner::Work work);
    void onStageStarted();
    void onStageProgress(double fraction, const QString &message);
    void onStageFinished(const StageRunner::Outcome &outcome);
    /// The stage actions' states after a run starts or ends: the actions' rules and the
    /// container's controls.
    void updateStageActions();
    /// Evaluates every action's enabled-when rule again.
    void updateActionStates();
    std::vector<std::pair<QAction *, std::function<ActionState()>>> m_enabledWhen;
    /// What warping and matching use now (the stage plugins and their resolved parameters), or
    /// nullopt with *error.
    std::optional<stages::MatchSettings> matchSettings(QString *error) const;
    /// Gives the legibility watcher the judge and its current settings.
    void updateLegibilityJudge();
    /// The canvas's context menu (delete a constraint curve, pack a thin part after all).
    void showCanvasMenu(const QPointF &scenePos, const QPoint &globalPos);
    void removeConstraint(int index);
public:
    /// Tests: instead of opening the canvas menu, hand it to `hook` (nullptr: open it).
    void setCanvasMenuHook(std::function<void(QMenu *)> hook) { m_canvasMenuHook = std::move(hook); }
private:
    std::function<void(QMenu *)> m_canvasMenuHook;
public:
    /// How each glyph reads (the canvas badges and the letters dock's "Reads" column).
    LegibilityWatcher *legibility() const { return m_legibility.get(); }
private:
    /// A plugin's parameters: its defaults overridden by the project's values.
    std::optional<QVariantMap> resolvedParameters(const QString &pluginId, QString *error) const;
    /// What a placement or subdivision run takes: the letter shapes and the subdivider's
    /// resolved parameters, or nullopt (reported under failureTitle).
    struct SubdivisionInput {
        QVector<QPainterPath> shapes;
        QVariantMap parameters;
    };
    std::optional<SubdivisionInput> subdivisionInput(const QString &failureTitle);
    bool runSubdivision(int iterations);
    /// Stage Settings changed a plugin's settings: schedules a re-run of what they invalidate.
    void onStageSettingsChanged(const QString &pluginId);
    void rerunInvalidated();
    /// Warp & match again the letters that have glyphs (all after a re-run subdivision).
    bool rematchExistingGlyphs();
    void updateWordEdit();
    void updateContainerControls();
    /// Warp & Match names what it will do: all the letters, or the selected ones (issue 18).
    void updateMatchScope();
    /// True when it is fine to drop the document (saved, discarded or unmodified).
    bool maybeSave();
    void updateTitle();
    void updateZoomLabel(double zoom);
    void showCursorPosition(const QPointF &scenePos);
    void reportError(const QString &title, const QString &message);
    QString dialogDirectory() const;

    std::unique_ptr<plugins::PluginRegistry> m_registry;
    std::unique_ptr<geometry::GlyphProvider> m_glyphs;
    std::unique_ptr<model::Document> m_document;
    std::unique_ptr<DocumentLifecycle> m_lifecycle; ///< New, Open, Save, Revert, autosave, recovery
    /// How each glyph reads (badges on the canvas, the letters dock): after the document, so it
    /// stops watching before the document goes.
    std::unique_ptr<LegibilityWatcher> m_legibility;
    bool m_legibilityJudged = false;
    const stages::Judge *m_legibilityJudge = nullptr;
    QVariantMap m_legibilityParameters;
    std::unique_ptr<MoveLetterTool> m_moveTool;
    std::unique_ptr<NodeEditTool> m_nodeTool;
    std::unique_ptr<CurveTool> m_curveTool;

    CanvasScene *m_scene = nullptr;
    CanvasView *m_canvas = nullptr;
    QDockWidget *m_historyDock = nullptr;
    QUndoView *m_historyView = nullptr;
    QLabel *m_zoomLabel = nullptr;
    QLabel *m_positionLabel = nullptr;
    QDockWidget *m_stageSettingsDock = nullptr;
    QDockWidget *m_lettersDock = nullptr;
    LettersWidget *m_letters = nullptr;
    StageSettingsWidget *m_stageSettings = nullptr;
    QDockWidget *m_styleDock = nullptr;
    StyleWidget *m_style = nullptr;
    QDockWidget *m_transformDock = nullptr;
    MessageBar *m_messageBar = nullptr;
    TransformWidget *m_transform = nullptr;
    QDockWidget *m_layersDock = nullptr;
    LayersWidget *m_layers = nullptr;
    StageRunner *m_runner = nullptr;
    ContainerJob *m_containerJob = nullptr;
    /// The container request the controls wait for (0: none): its answer becomes one undo
    /// step if the photo and mask are still the ones it was asked for.
    quint64 m_containerRequest = 0;
    qint64 m_containerPhotoKey = 0;
    qint64 m_containerMaskKey = 0;
    QProgressBar *m_stageProgress = nullptr;
    QToolButton *m_stageCancelButton = nullptr;
    QLabel *m_stylesLabel = nullptr;
    QToolButton *m_stylesCancelButton = nullptr;
    QLineEdit *m_wordEdit = nullptr;
    QAction *m_autoPlaceAction = nullptr;
    QAction *m_stepAction = nullptr;
    QAction *m_runAction = nullptr;
    QAction *m_matchAction = nullptr;
    QAction *m_nodeAction = nullptr;
    QAction *m_clusterLassoAction = nullptr;
    QAction *m_exclusionLassoAction = nullptr;
    QAction *m_wordRegionLassoAction = nullptr;
    QAction *m_guideCurveAction = nullptr;
    QAction *m_clearConstraintsAction = nullptr;
    QAction *m_preferencesAction = nullptr;
    QAction *m_importShapeAction = nullptr;
    QAction *m_rerunAction = nullptr;
    QTimer *m_rerunTimer = nullptr;
    enum Rerun { RerunSubdivision = 1, RerunMatching = 2 };
    int m_pendingRerun = 0;
    bool m_matchAfterSubdivision = false;
    /// The letters the Warp & Match in progress could not match (filled by its worker).
    std::shared_ptr<QVector<stages::LetterFailure>> m_matchFailures;
    QAction *m_candidatesAction = nullptr;
    QAction *m_moveToolAction = nullptr;
    QAction *m_objectBrushAction = nullptr;
    QAction *m_backgroundBrushAction = nullptr;
    QAction *m_segmentAction = nullptr;
    QAction *m_newFromPhotoAction = nullptr;
    QAction *m_newFromContainerAction = nullptr;
    QAction *m_revertAction = nullptr;
    QSpinBox *m_brushSize = nullptr;
    QComboBox *m_segmenterCombo = nullptr;
    QDoubleSpinBox *m_blurSigma = nullptr;
    QSpinBox *m_threshold = nullptr;
    QComboBox *m_containerMode = nullptr;
    QAction *m_exportAction = nullptr;
    QString m_stageFailureTitle;
    bool m_changedDuringRun = false;
    io::ExportOptions m_exportOptions;

    QAction *m_newAction = nullptr;
    QAction *m_openAction = nullptr;
    QAction *m_saveAction = nullptr;
    QAction *m_saveAsAction = nullptr;
    QAction *m_quitAction = nullptr;
    QAction *m_undoAction = nullptr;
    QAction *m_redoAction = nullptr;
    QAction *m_zoomInAction = nullptr;
    QAction *m_zoomOutAction = nullptr;
    QAction *m_fitAction = nullptr;
    QAction *m_actualSizeAction = nullptr;
    QAction *m_aboutAction = nullptr;
    QAction *m_aboutPluginsAction = nullptr;
    QAction *m_userGuideAction = nullptr;
    QPointer<QDialog> m_guide;
    QList<QAction *> m_layerActions;

    HandEditPrompt m_handEditPrompt;
    LockedGlyphsPrompt m_lockedGlyphsPrompt;
    ErrorReporter m_errorReporter;
    /// What the subregions and the glyphs were made from (issue 18, stale results): the
    /// subdivider's settings and the container, the warp and match settings and candidates.
    struct MadeWith {
        QVariantMap subdivision;
        qint64 container = 0;
        QVariantMap matching;
    };
    MadeWith m_madeWith;
    model::Project::Parts m_pendingMadeWith;   ///< what the stage run in progress makes …
    MadeWith m_pendingMadeWithValues;          ///< … and from what (taken when it started)
    QString m_staleReason;
    MadeWith currentMadeWith() const;
    /// The match settings when the project can be matched (subdivided, settings usable), else
    /// nullopt with the reason reported.
    std::optional<stages::MatchSettings> readyToMatch();
    /// Warp & Match of `letters` on the worker; `wholeText`: the run makes every unlocked glyph,
    /// so its settings are what the glyphs are made from.
    bool startMatching(const stages::MatchSettings &settings, const QVector<int> &letters, bool wholeText);
    void updateStale();
    /// The locked glyphs of the subdivision in progress: how they were kept or re-fitted.
    std::shared_ptr<stages::LockedGlyphsOutcome> m_lockedOutcome;
    /// What the Warp & Match in progress left alone (locked glyphs), said when it is done.
    QString m_keptLockedMessage;
    bool m_firstShow = true;
    bool m_exporting = false; ///< an export's worker is drawing (exportTo() waits for it)
};

} // namespace callipack::app
