// SPDX-License-Identifier: GPL-3.0-or-later
#include "main_window.h"
#include "document_lifecycle.h"
#include "dialogs/guide_browser.h"
#include "message_bar.h"
#include "plugin_text.h"

#include "jobs/legibility_watcher.h"
#include "docks/letters_widget.h"
#include "tools/node_edit_tool.h"

#include "canvas/canvas_scene.h"
#include "canvas/canvas_view.h"
#include "tools/curve_tool.h"
#include "dialogs/export_dialog.h"
#include "docks/layers_widget.h"
#include "canvas/letter_item.h"
#include "tools/move_letter_tool.h"
#include "dialogs/plugins_dialog.h"
#include "dialogs/preferences_dialog.h"
#include "jobs/stage_jobs.h"
#include "docks/stage_settings_widget.h"
#include "docks/style_widget.h"
#include "docks/transform_widget.h"

#include <callipack/commands/project_commands.h>
#include <callipack/io/container_image.h>
#include <callipack/io/image_io.h>
#include <callipack/io/project_file.h>
#include <callipack/io/shape_import.h>
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/io/drawing.h>
#include <callipack/model/document.h>
#include <callipack/plugins/plugin_registry.h>

#include <QAction>
#include <QDialog>
#include <QVBoxLayout>
#include <QTextBrowser>
#include <QCheckBox>
#include <QPushButton>
#include <QItemSelectionModel>
#include <QTreeWidget>
#include <QActionGroup>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QSet>
#include <QUrl>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QKeyEvent>
#include <QUndoView>

#include <algorithm>
#include <cmath>

namespace callipack::app {

namespace {

} // namespace


namespace {

constexpr int kStatusMessageTimeout = 4000;
// The stage plugins the workflow runs (the CLI's defaults).
const QString kSubdividerId = QStringLiteral("subdivide-levelset");
// The dock and toolbar layout's version (saveState): 2 added the Style and Layers docks and the
// steps 5 and 6 on the workflow toolbar.
constexpr int kLayoutVersion = 2;
const QString kWarperId = QStringLiteral("warp-meanvalue");
const QString kMatcherId = QStringLiteral("match-shapecontext");
const QString kJudgeId = QStringLiteral("judge-tesseract");

QString exportFilter()
{
    return MainWindow::tr("SVG (*.svg)") + QStringLiteral(";;") + MainWindow::tr("PDF (*.pdf)")
        + QStringLiteral(";;") + MainWindow::tr("PostScript (*.ps)") + QStringLiteral(";;")
        + MainWindow::tr("Encapsulated PostScript (*.eps)") + QStringLiteral(";;")
        + MainWindow::tr("PNG image (*.png)");
}

// A plain type name in the signature: lupdate files the tr() calls below under MainWindow's
// context only then (a qualified QMessageBox::StandardButton misleads it).
using StandardButton = QMessageBox::StandardButton;

StandardButton askAboutHandEdits(QWidget *parent, const QStringList &letters)
{
    QMessageBox box(QMessageBox::Question, MainWindow::tr("Re-match Locked Glyphs?"),
                    MainWindow::tr("The glyphs of %1 are locked: you picked, locked or edited them by hand. "
                                   "Warp and match them again, replacing them?").arg(letters.join(QStringLiteral(", "))),
                    QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel, parent);
    box.button(QMessageBox::Yes)->setText(MainWindow::tr("Unlock and Re-match"));
    box.button(QMessageBox::No)->setText(MainWindow::tr("Keep Them"));
    box.setDefaultButton(QMessageBox::No);
    return StandardButton(box.exec());
}

/// Re-subdividing over locked glyphs (issue 18): re-fit them, keep them, or cancel; the
/// check box remembers the answer (Preferences changes it back).
std::optional<stages::LockedGlyphPolicy> askAboutLockedGlyphs(QWidget *parent, int locked, bool *remember)
{
    QMessageBox box(QMessageBox::Question, MainWindow::tr("Keep Your Locked Glyphs?"),
                    locked == 1 ? MainWindow::tr("One glyph is locked: you picked it in the candidate browser, locked it "
                                                 "or edited it by hand. Subdividing again makes new subregions.")
                                : MainWindow::tr("%1 glyphs are locked: you picked them in the candidate browser, locked "
                                                 "them or edited them by hand. Subdividing again makes new subregions.").arg(locked),
                    QMessageBox::Cancel, parent);
    box.setObjectName(QStringLiteral("lockedGlyphsBox"));
    box.setInformativeText(MainWindow::tr("Re-fit keeps each choice and fits it to its letter's new subregion (a "
                                          "hand edit is moved and scaled with it); Keep leaves the glyphs exactly as "
                                          "they are. The other glyphs are dropped: Warp & Match draws them again."));
    QPushButton *refit = box.addButton(MainWindow::tr("Re-fit to New Subregions"), QMessageBox::AcceptRole);
    QPushButton *keep = box.addButton(MainWindow::tr("Keep As They Are"), QMessageBox::AcceptRole);
    box.setDefaultButton(refit);
    auto *check = new QCheckBox(MainWindow::tr("Do not ask again (Preferences changes it)"), &box);
    box.setCheckBox(check);
    box.exec();
    if (remember)
        *remember = check->isChecked();
    if (box.clickedButton() == refit)
        return stages::LockedGlyphPolicy::Refit;
    if (box.clickedButton() == keep)
        return stages::LockedGlyphPolicy::Keep;
    return std::nullopt;
}

/// A mistake or failure: said in the message bar above the canvas, not in a modal box (issue 18,
/// item 8) — the designer reads it and goes on.
void showErrorBox(QWidget *parent, const QString &title, const QString &message)
{
    if (auto *window = qobject_cast<MainWindow *>(parent); window && window->messageBar()) {
        window->messageBar()->showMessage(MessageBar::Kind::Error, title, message);
        return;
    }
    QMessageBox::warning(parent, title, message);
}

} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent),
      m_registry(std::make_unique<plugins::PluginRegistry>()),
      m_glyphs(std::make_unique<geometry::GlyphProvider>()),
      m_document(std::make_unique<model::Document>()),
      m_lifecycle(std::make_unique<DocumentLifecycle>(
          m_document.get(),
          DocumentLifecycle::Host{
              this, [this](const QString &title, const QString &message) { reportError(title, message); },
              [this] { m_document->project().setView(m_scene->hiddenLayerKeys(), m_scene->lockedLayerKeys()); },
              [this] { return newProjectTemplate(); }})),
      m_handEditPrompt(askAboutHandEdits),
      m_lockedGlyphsPrompt(askAboutLockedGlyphs),
      m_errorReporter(showErrorBox)
{
    setObjectName(QStringLiteral("mainWindow"));
    // A plugin that kills the editor while loading is disabled at the next start (issue 19).
    if (const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation); !data.isEmpty())
        m_registry->setCrashGuard(data + QStringLiteral("/plugin-loading"));
    m_registry->discover();
    // The first document starts like every New: with the preferred typefaces and weights.
    m_document->clear(newProjectTemplate());

    m_scene = new CanvasScene(m_glyphs.get(), this);
    m_scene->setObjectName(QStringLiteral("canvasScene"));
    m_canvas = new CanvasView(m_scene, this);
    connect(m_canvas, &CanvasView::contextMenuRequested, this, &MainWindow::showCanvasMenu);
    // Files dropped anywhere on the window, the canvas included, reach dropEvent().
    m_canvas->setAcceptDrops(false);
    m_canvas->viewport()->setAcceptDrops(false);
    setAcceptDrops(true);
    // The message bar above the canvas (issue 18, item 8), then the canvas.
    auto *centre = new QWidget(this);
    centre->setObjectName(QStringLiteral("centre"));
    m_messageBar = new MessageBar(centre);
    auto *centreLayout = new QVBoxLayout(centre);
    centreLayout->setContentsMargins(0, 0, 0, 0);
    centreLayout->setSpacing(0);
    centreLayout->addWidget(m_messageBar);
    centreLayout->addWidget(m_canvas, 1);
    setCentralWidget(centre);
    m_moveTool = std::make_unique<MoveLetterTool>(&m_document->project(), &m_document->undoStack(),
                                                  m_scene);
    m_canvas->setTool(m_moveTool.get());
    m_curveTool = std::make_unique<CurveTool>(&m_document->project(), &m_document->undoStack(), m_scene);
    m_curveTool->setNotifier([this](const QString &message) { statusBar()->showMessage(message, 5000); });
    m_scene->setStyleRegistry(m_registry.get());
    m_nodeTool = std::make_unique<NodeEditTool>(
        &m_document->project(), &m_document->undoStack(), m_scene, m_glyphs.get(),
        [this](QString *error) { return matchSettings(error); },
        [this](const QString &message) { statusBar()->showMessage(message, 5000); });
    m_nodeTool->setHandEditQuestion([this](const QString &letter) {
        return m_handEditPrompt(this, {letter}) == QMessageBox::Yes;
    });
    m_scene->setProject(&m_document->project());
    m_legibility = std::make_unique<LegibilityWatcher>(*m_glyphs);
    m_legibility->setProject(&m_document->project());
    m_scene->setLegibility(m_legibility.get());
    updateLegibilityJudge();
    connect(&m_document->project(), &model::Project::changed, this, [this](model::Project::Parts parts) {
        if (parts & model::Project::Part::StageParameters)
            updateLegibilityJudge();
    });
    // After every change (an edit, undo, another file) the node handles follow the model.
    connect(&m_document->project(), &model::Project::changed, this, [this] {
        if (m_nodeTool->selectedTarget() != NodeEditTool::Target::None)
            m_nodeTool->select(m_nodeTool->selectedTarget(), m_nodeTool->selectedIndex());
    });
    m_runner = new StageRunner(this);
    m_runner->setObjectName(QStringLiteral("stageRunner"));
    m_containerJob = new ContainerJob(this);
    m_containerJob->setObjectName(QStringLiteral("containerJob"));

    createActions();
    createDocks();
    createMenus();
    createWorkflowToolBar();
    createStatusBar();

    connect(m_runner, &StageRunner::started, this, &MainWindow::onStageStarted);
    connect(m_runner, &StageRunner::progressed, this, &MainWindow::onStageProgress);
    connect(m_runner, &StageRunner::finished, this, &MainWindow::onStageFinished);
    connect(&m_document->project(), &model::Project::changed, this,
            [this](model::Project::Parts parts) {
                if (m_runner->isRunning() && (parts & ~model::Project::Parts(model::Project::Part::StageParameters)))
                    m_changedDuringRun = true;
                if (parts & model::Project::Part::Letters)
                    updateWordEdit();
                // A new, opened or reverted document: its results are taken as made from what
                // it holds (a file records no more).
                if (parts == model::Project::Parts(model::Project::Part::All)) {
                    m_madeWith = currentMadeWith();
                    // Its own view: every layer shown but those it was saved with hidden.
                    m_scene->applyView(m_document->project().data().hiddenLayers, m_document->project().data().lockedLayers);
                }
                using P = model::Project::Part;
                if (parts & (P::Container | P::StageParameters | P::Candidates | P::Subregions | P::Glyphs))
                    updateStale();
            });
    m_madeWith = currentMadeWith();
    updateStageActions();
    updateWordEdit();

    connect(m_document.get(), &model::Document::stateChanged, this, &MainWindow::updateTitle);
    // What the document's lifecycle (New, Open, Save, Revert, Recover) says, shown here.
    connect(m_lifecycle.get(), &DocumentLifecycle::titleChanged, this, &MainWindow::updateTitle);
    connect(m_lifecycle.get(), &DocumentLifecycle::status, this,
            [this](const QString &message) { statusBar()->showMessage(message, kStatusMessageTimeout); });
    connect(m_lifecycle.get(), &DocumentLifecycle::replaced, this, [this](const QString &historyLabel, bool fit) {
        if (!historyLabel.isNull())
            m_historyView->setEmptyLabel(historyLabel);
        if (fit)
            m_canvas->fitToWindow();
    });
    connect(&m_document->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(m_canvas, &CanvasView::zoomChanged, this, &MainWindow::updateZoomLabel);
    connect(m_canvas, &CanvasView::cursorMoved, this, &MainWindow::showCursorPosition);
    connect(m_canvas, &CanvasView::cursorLeft, m_positionLabel, &QLabel::clear);

    resize(1200, 800);
    updateTitle();
    updateZoomLabel(m_canvas->zoom());
}

MainWindow::~MainWindow()
{
    // Child widgets are deleted by ~QWidget, after this object stopped being a MainWindow; a
    // signal they emit then (the text field's editingFinished as it loses focus) must not reach
    // the lambdas that use `this` (UBSan: member access of a destroyed MainWindow).
    for (QObject *child : findChildren<QObject *>())
        disconnect(child, nullptr, this, nullptr);
    // The worker may use the plugins and the glyph provider, members destroyed before the
    // children: stop it first. Then detach the child widgets from the document.
    m_runner->shutdown();
    m_scene->stopStyles(); // style drawings under way use the plugins too
    // The document outlives some members (it is declared first): its stack and project must not
    // call back into a window being torn down (the undo stack emits cleanChanged as it dies).
    disconnect(&m_document->undoStack(), nullptr, this, nullptr);
    disconnect(&m_document->project(), nullptr, this, nullptr);
    m_letters->setProject(nullptr, nullptr);
    m_letters->setLegibility(nullptr);
    m_scene->setLegibility(nullptr);
    m_legibility->setProject(nullptr);
    m_stageSettings->setProject(nullptr, nullptr);
    m_style->setProject(nullptr, nullptr);
    m_canvas->setTool(nullptr);
    m_nodeTool->clearSelection();
    m_curveTool->cancel(m_canvas);
    m_scene->setProject(nullptr);
    m_historyView->setStack(nullptr);
}

QString MainWindow::typefaceProblem(const QString &typeface) const
{
    QString error;
    return m_glyphs->fontFile(typeface, &error) ? QString() : error;
}

model::ProjectData MainWindow::newProjectTemplate() const
{
    const Preferences preferences = Preferences::load(*m_registry);
    model::ProjectData data;
    QStringList usable;
    for (const QString &t : preferences.typefaces)
        if (typefaceProblem(t).isEmpty())
            usable.append(t);
    if (!usable.isEmpty())
        data.typefaces = usable;
    data.tryLowerCase = preferences.tryLowerCase;
    data.tryUpperCase = preferences.tryUpperCase;
    // Only weights that differ from the matcher's defaults are project settings.
    if (const plugins::PluginInfo *info = m_registry->info(kMatcherId)) {
        QVariantMap weights;
        const std::pair<const char *, double> values[] = {
            {"alpha", preferences.alpha}, {"beta", preferences.beta}, {"gamma", preferences.gamma}};
        for (const auto &[name, value] : values)
            if (const stages::ParameterSpec *spec = info->parameters.find(QLatin1String(name)))
                if (std::abs(spec->defaultValue.toDouble() - value) > 1e-12)
                    weights.insert(QLatin1String(name), value);
        if (!weights.isEmpty())
            data.stageParameters.insert(kMatcherId, weights);
    }
    return data;
}

void MainWindow::applyPreferences(const Preferences &preferences)
{
    preferences.save();
    setAutosaveInterval(preferences.autosaveSeconds);
}

void MainWindow::showPreferences()
{
    PreferencesDialog dialog(Preferences::load(*m_registry), *m_registry,
                             [this](const QString &t) { return typefaceProblem(t); }, this);
    if (dialog.exec() == QDialog::Accepted)
        applyPreferences(dialog.preferences());
}

bool MainWindow::setCandidates(const QStringList &typefaces, bool lower, bool upper)
{
    const model::Project &project = m_document->project();
    if (typefaces.isEmpty() || (!lower && !upper))
        return false;
    for (const QString &t : typefaces)
        if (const QString problem = typefaceProblem(t); !problem.isEmpty()) {
            reportError(tr("Cannot Use This Typeface"), tr("“%1”: %2").arg(t, problem));
            return false;
        }
    if (typefaces == project.typefaces() && lower == project.data().tryLowerCase && upper == project.data().tryUpperCase)
        return false;
    m_document->undoStack().push(
        new commands::SetCandidateSettingsCommand(&m_document->project(), typefaces, lower, upper));
    return true;
}

void MainWindow::editCandidates()
{
    const model::Project &project = m_document->project();
    CandidatesDialog dialog(project.typefaces(), project.data().tryLowerCase, project.data().tryUpperCase,
                            [this](const QString &t) { return typefaceProblem(t); }, this);
    if (dialog.exec() == QDialog::Accepted)
        setCandidates(dialog.typefaces(), dialog.tryLowerCase(), dialog.tryUpperCase());
}

namespace {

/// Keeps History's keyboard navigation from undoing everything by accident (issue 18): Home and
/// a Page Up that would reach the top land on the first edit, not on the empty document above
/// it; Up from there (or a click) still gets to it on purpose.
class HistoryKeys : public QObject
{
public:
    using QObject::QObject;
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        auto *view = qobject_cast<QUndoView *>(watched);
        if (!view || event->type() != QEvent::KeyPress)
            return false;
        const auto *key = static_cast<QKeyEvent *>(event);
        const int rows = view->model() ? view->model()->rowCount() : 0;
        if (rows < 2 || !view->stack())
            return false;
        const int current = view->stack()->index();
        const int page = std::max(1, view->viewport()->height() / std::max(1, view->sizeHintForRow(0)));
        if (key->key() == Qt::Key_Home || (key->key() == Qt::Key_PageUp && current - page <= 0 && current > 1)) {
            view->stack()->setIndex(1);
            return true;
        }
        return false;
    }
};

} // namespace

void MainWindow::createDocks()
{
    m_historyDock = new QDockWidget(tr("History"), this);
    m_historyDock->setObjectName(QStringLiteral("historyDock"));
    m_historyView = new QUndoView(&m_document->undoStack(), m_historyDock);
    m_historyView->setObjectName(QStringLiteral("historyView"));
    m_historyView->setEmptyLabel(tr("<New document>"));
    m_historyView->installEventFilter(new HistoryKeys(m_historyView));
    m_historyDock->setWidget(m_historyView);
    m_stageSettingsDock = new QDockWidget(tr("Stage Settings"), this);
    m_stageSettingsDock->setObjectName(QStringLiteral("stageSettingsDock"));
    m_stageSettings = new StageSettingsWidget(*m_registry, m_stageSettingsDock);
    m_stageSettings->setProject(&m_document->project(), &m_document->undoStack());
    m_stageSettingsDock->setWidget(m_stageSettings);
    connect(m_stageSettings, &StageSettingsWidget::settingsChanged, this, &MainWindow::onStageSettingsChanged);
    m_lettersDock = new QDockWidget(tr("Text"), this);
    m_lettersDock->setObjectName(QStringLiteral("lettersDock"));
    m_letters = new LettersWidget(*m_glyphs, [this](QString *error) { return matchSettings(error); }, m_lettersDock);
    m_letters->setObjectName(QStringLiteral("letters"));
    m_letters->setProject(&m_document->project(), &m_document->undoStack());
    m_letters->setLegibility(m_legibility.get());
    connect(m_letters, &LettersWidget::failed, this,
            [this](const QString &message) { reportError(tr("Cannot Use This Candidate"), message); });
    connect(m_letters, &LettersWidget::textEntered, this, [this](const QString &text) { setWord(text); });
    // Locks (issue 18): the table's context menu, on the letters selected on the canvas when
    // the clicked one is among them, else on the clicked one.
    connect(m_letters, &LettersWidget::lockRequested, this,
            [this](const QVector<int> &letters, bool locked) { setGlyphsLocked(letters, locked); });
    connect(m_letters, &LettersWidget::unlockAndRematchRequested, this,
            [this](const QVector<int> &letters) { unlockAndRematch(letters); });
    // Rows selected in the letters list select those letters on the canvas (issue 18, item 3).
    connect(m_letters, &LettersWidget::selectionEdited, this, [this](const QVector<int> &letters) {
        const QSignalBlocker block(m_scene);
        for (LetterItem *item : m_scene->letterItems())
            item->setSelected(letters.contains(item->index()));
        Q_EMIT m_scene->selectionChanged(); // once, for the docks and the scope
    });
    m_letters->letterTable()->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(m_letters->letterTable(), &QWidget::customContextMenuRequested, this, [this](const QPoint &pos) {
        QTreeWidget *table = m_letters->letterTable();
        // A row outside the selection becomes the selection; within it, the selection stays.
        if (QTreeWidgetItem *item = table->itemAt(pos))
            table->setCurrentItem(item, 0, item->isSelected() ? QItemSelectionModel::NoUpdate : QItemSelectionModel::ClearAndSelect);
        if (m_letters->currentLetter() < 0)
            return;
        QMenu *menu = m_letters->contextMenu(this, m_letters->chosenLetters());
        menu->setObjectName(QStringLiteral("lettersMenu"));
        if (m_canvasMenuHook)
            m_canvasMenuHook(menu);
        else
            menu->exec(table->viewport()->mapToGlobal(pos));
        delete menu;
    });
    m_lettersDock->setWidget(m_letters);
    m_styleDock = new QDockWidget(tr("Style"), this);
    m_styleDock->setObjectName(QStringLiteral("styleDock"));
    m_style = new StyleWidget(*m_registry, m_styleDock);
    m_style->setProject(&m_document->project(), &m_document->undoStack());
    m_styleDock->setWidget(m_style);
    m_transformDock = new QDockWidget(tr("Transform"), this);
    m_transformDock->setObjectName(QStringLiteral("transformDock"));
    m_transform = new TransformWidget(m_transformDock);
    m_transform->setProject(&m_document->project(), &m_document->undoStack());
    m_transformDock->setWidget(m_transform);
    connect(m_scene, &QGraphicsScene::selectionChanged, this, [this] {
        const QVector<int> selected = selectedLetters();
        updateMatchScope();
        m_style->setSelection(selected);
        m_transform->setSelection(selected);
        m_letters->setSelectedLetters(selected);
        m_moveTool->updateHandles();
        // The letters dock shows the candidates of the letter picked on the canvas.
        if (selected.size() == 1)
            m_letters->setCurrentLetter(selected.first());
    });
    connect(&m_document->project(), &model::Project::changed, this, [this] {
        m_moveTool->updateHandles();
        updateMatchScope();
    });
    updateMatchScope();
    connect(&m_document->project(), &model::Project::letterChanged, this, [this] { m_moveTool->updateHandles(); });
    connect(m_scene, &CanvasScene::layerStateChanged, this, [this] { m_moveTool->updateHandles(); });
    m_layersDock = new QDockWidget(tr("Layers"), this);
    m_layersDock->setObjectName(QStringLiteral("layersDock"));
    m_layers = new LayersWidget(m_scene, m_layersDock);
    m_layersDock->setWidget(m_layers);

    // Left: the word. Right: the stage and style settings above, history and layers below.
    addDockWidget(Qt::LeftDockWidgetArea, m_lettersDock);
    addDockWidget(Qt::RightDockWidgetArea, m_stageSettingsDock);
    addDockWidget(Qt::RightDockWidgetArea, m_historyDock);
    splitDockWidget(m_stageSettingsDock, m_historyDock, Qt::Vertical);
    tabifyDockWidget(m_stageSettingsDock, m_styleDock);
    tabifyDockWidget(m_styleDock, m_transformDock);
    tabifyDockWidget(m_historyDock, m_layersDock);
    m_stageSettingsDock->raise();
    m_historyDock->raise();
    resizeDocks({m_stageSettingsDock, m_historyDock}, {540, 220}, Qt::Vertical);
    resizeDocks({m_lettersDock, m_stageSettingsDock}, {300, 330}, Qt::Horizontal);
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(m_newAction);
    file->addAction(m_newFromPhotoAction);
    file->addAction(m_newFromContainerAction);
    file->addAction(m_openAction);
    QMenu *recent = file->addMenu(tr("Open &Recent"));
    recent->setObjectName(QStringLiteral("recentMenu"));
    m_lifecycle->setRecentMenu(recent);
    file->addSeparator();
    file->addAction(m_saveAction);
    file->addAction(m_saveAsAction);
    file->addAction(m_revertAction);
    file->addSeparator();
    file->addAction(m_importShapeAction);
    file->addAction(m_exportAction);
    file->addSeparator();
    file->addAction(m_quitAction);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);
    edit->addSeparator();
    edit->addAction(m_moveToolAction);
    edit->addAction(m_objectBrushAction);
    edit->addAction(m_backgroundBrushAction);
    edit->addAction(m_clusterLassoAction);
    edit->addAction(m_exclusionLassoAction);
    edit->addAction(m_wordRegionLassoAction);
    edit->addAction(m_nodeAction);
    edit->addAction(m_guideCurveAction);
    edit->addSeparator();
    // Select All / Select None (issue 18): the letters, on the canvas and for Warp & Match. A
    // focused text field keeps Ctrl+A for its own text (Qt gives it the shortcut first).
    auto *selectAll = new QAction(tr("Select &All Letters"), this);
    selectAll->setObjectName(QStringLiteral("selectAllAction"));
    selectAll->setShortcut(QKeySequence::SelectAll);
    selectAll->setStatusTip(tr("Select every letter"));
    connect(selectAll, &QAction::triggered, this, [this] {
        for (LetterItem *item : m_scene->letterItems())
            item->setSelected(true);
    });
    auto *selectNone = new QAction(tr("&Deselect All Letters"), this);
    selectNone->setObjectName(QStringLiteral("selectNoneAction"));
    selectNone->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
    selectNone->setStatusTip(tr("Select no letter (Warp & Match then works on all)"));
    connect(selectNone, &QAction::triggered, this, [this] { m_scene->clearSelection(); });
    edit->addAction(selectAll);
    edit->addAction(selectNone);

    QToolBar *toolBar = addToolBar(tr("Main Toolbar"));
    toolBar->setObjectName(QStringLiteral("mainToolBar"));
    toolBar->addAction(m_newAction);
    toolBar->addAction(m_openAction);
    toolBar->addAction(m_saveAction);
    toolBar->addSeparator();
    toolBar->addAction(m_undoAction);
    toolBar->addAction(m_redoAction);
    // Zoom lives in the View menu and on the wheel: without an icon theme Qt's fallback
    // pixmaps for it are arrows, which read as something else.

    QMenu *view = menuBar()->addMenu(tr("&View"));
    QAction *historyToggle = m_historyDock->toggleViewAction();
    historyToggle->setText(tr("&History"));
    historyToggle->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_H));
    view->addAction(historyToggle);
    QAction *settingsToggle = m_stageSettingsDock->toggleViewAction();
    settingsToggle->setText(tr("&Stage Settings"));
    view->addAction(settingsToggle);
    QAction *lettersToggle = m_lettersDock->toggleViewAction();
    lettersToggle->setText(tr("&Word && Letters"));
    view->addAction(lettersToggle);
    QAction *styleToggle = m_styleDock->toggleViewAction();
    styleToggle->setText(tr("St&yle"));
    view->addAction(styleToggle);
    QAction *transformToggle = m_transformDock->toggleViewAction();
    transformToggle->setText(tr("T&ransform"));
    view->addAction(transformToggle);
    QAction *layersToggle = m_layersDock->toggleViewAction();
    layersToggle->setText(tr("Layers &Dock"));
    view->addAction(layersToggle);
    QAction *toolBarToggle = toolBar->toggleViewAction();
    toolBarToggle->setText(tr("&Toolbar"));
    view->addAction(toolBarToggle);
    view->addSeparator();
    QMenu *layers = view->addMenu(tr("&Layers"));
    layers->addActions(m_layerActions);
    view->addSeparator();
    view->addAction(m_zoomInAction);
    view->addAction(m_zoomOutAction);
    view->addAction(m_fitAction);
    view->addAction(m_actualSizeAction);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(m_userGuideAction);
    help->addSeparator();
    help->addAction(m_aboutAction);
    help->addAction(m_aboutPluginsAction);
    edit->addSeparator();
    edit->addAction(m_preferencesAction);
}

void MainWindow::createStatusBar()
{
    m_positionLabel = new QLabel(this);
    m_positionLabel->setObjectName(QStringLiteral("positionLabel"));
    m_positionLabel->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("x 00000, y 00000")));
    m_zoomLabel = new QLabel(this);
    m_zoomLabel->setObjectName(QStringLiteral("zoomLabel"));
    m_zoomLabel->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("0000%")));
    m_zoomLabel->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_stageProgress = new QProgressBar(this);
    m_stageProgress->setObjectName(QStringLiteral("stageProgress"));
    m_stageProgress->setRange(0, 1000);
    m_stageProgress->setMaximumWidth(260);
    m_stageProgress->setVisible(false);
    m_stageCancelButton = new QToolButton(this);
    m_stageCancelButton->setObjectName(QStringLiteral("stageCancelButton"));
    m_stageCancelButton->setText(tr("Cancel"));
    m_stageCancelButton->setToolTip(tr("Stop the running stage; the project stays as it was"));
    m_stageCancelButton->setVisible(false);
    connect(m_stageCancelButton, &QToolButton::clicked, this, &MainWindow::cancelStage);
    // Styles drawn in the background (a slow style, issue 19): how many are left, and a way to
    // stop waiting for them.
    m_stylesLabel = new QLabel(this);
    m_stylesLabel->setObjectName(QStringLiteral("stylesPendingLabel"));
    m_stylesLabel->setVisible(false);
    m_stylesCancelButton = new QToolButton(this);
    m_stylesCancelButton->setObjectName(QStringLiteral("stylesCancelButton"));
    m_stylesCancelButton->setText(tr("Stop Drawing Styles"));
    m_stylesCancelButton->setToolTip(tr("Show the glyphs still being styled as plain ink; each is styled again when "
                                        "its style, glyph or subregion changes"));
    m_stylesCancelButton->setVisible(false);
    connect(m_stylesCancelButton, &QToolButton::clicked, m_scene, &CanvasScene::cancelStyles);
    connect(m_scene, &CanvasScene::stylesPendingChanged, this, [this](int pending) {
        m_stylesLabel->setText(pending == 1 ? tr("Drawing the style of 1 glyph…")
                                            : tr("Drawing the style of %1 glyphs…").arg(pending));
        m_stylesLabel->setVisible(pending > 0);
        m_stylesCancelButton->setVisible(pending > 0);
    });
    statusBar()->addPermanentWidget(m_stylesLabel);
    statusBar()->addPermanentWidget(m_stylesCancelButton);
    statusBar()->addPermanentWidget(m_stageProgress);
    statusBar()->addPermanentWidget(m_stageCancelButton);
    statusBar()->addPermanentWidget(m_positionLabel);
    statusBar()->addPermanentWidget(m_zoomLabel);
}

void MainWindow::setUnsavedChangesPrompt(UnsavedChangesPrompt prompt)
{
    m_lifecycle->setUnsavedChangesPrompt(std::move(prompt));
}

void MainWindow::setErrorReporter(ErrorReporter reporter)
{
    m_errorReporter = reporter ? std::move(reporter) : ErrorReporter(showErrorBox);
}

QString MainWindow::documentName() const
{
    return m_lifecycle->documentName();
}

void MainWindow::updateTitle()
{
    // "[*]" becomes "*" while modified; the platform appends the application's display name.
    setWindowTitle(documentName() + QStringLiteral("[*]"));
    setWindowModified(m_document->isModified());
    setWindowFilePath(m_document->fileName());
    if (m_revertAction)
        m_revertAction->setEnabled(!m_document->fileName().isEmpty() && m_document->isModified());
}

void MainWindow::updateZoomLabel(double zoom)
{
    m_zoomLabel->setText(tr("%1%").arg(qRound(zoom * 100.0)));
}

void MainWindow::showCursorPosition(const QPointF &scenePos)
{
    m_positionLabel->setText(tr("x %1, y %2")
                                 .arg(int(std::floor(scenePos.x())))
                                 .arg(int(std::floor(scenePos.y()))));
}

void MainWindow::reportError(const QString &title, const QString &message)
{
    m_errorReporter(this, title, message);
}

bool MainWindow::maybeSave()
{
    return m_lifecycle->maybeSave();
}

bool MainWindow::newFile()
{
    return m_lifecycle->newFile();
}

void MainWindow::open()
{
    m_lifecycle->open();
}

bool MainWindow::openFile(const QString &fileName)
{
    return m_lifecycle->openFile(fileName);
}

bool MainWindow::loadFile(const QString &fileName)
{
    return m_lifecycle->loadFile(fileName);
}


void MainWindow::setAutosaveInterval(int seconds)
{
    m_lifecycle->setAutosaveInterval(seconds);
}

int MainWindow::autosaveInterval() const
{
    return m_lifecycle->autosaveInterval();
}

bool MainWindow::autosaveNow()
{
    return m_lifecycle->autosaveNow();
}


QStringList MainWindow::orphanedAutosaves()
{
    return DocumentLifecycle::orphanedAutosaves();
}

bool MainWindow::recoverAutosave(const QString &autosave)
{
    return m_lifecycle->recoverAutosave(autosave);
}

void MainWindow::offerRecovery()
{
    m_lifecycle->offerRecovery();
}

void MainWindow::setRecoveryPrompt(std::function<bool(QWidget *, const QString &)> prompt)
{
    m_lifecycle->setRecoveryPrompt(std::move(prompt));
}

bool MainWindow::revertToSaved()
{
    return m_lifecycle->revertToSaved();
}

QStringList MainWindow::recentFiles() const
{
    return m_lifecycle->recentFiles();
}



void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.first().isLocalFile()) {
        const QString suffix = QFileInfo(urls.first().toLocalFile()).suffix().toLower();
        static const QStringList accepted{QStringLiteral("callipack"), QStringLiteral("png"), QStringLiteral("jpg"),
                                          QStringLiteral("jpeg"), QStringLiteral("bmp"), QStringLiteral("tif"),
                                          QStringLiteral("tiff"), QStringLiteral("webp")};
        if (accepted.contains(suffix)) {
            event->acceptProposedAction();
            return;
        }
    }
    event->ignore();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() != 1 || !urls.first().isLocalFile())
        return;
    const QString file = urls.first().toLocalFile();
    event->acceptProposedAction();
    if (QFileInfo(file).suffix().compare(QLatin1String("callipack"), Qt::CaseInsensitive) == 0) {
        openFile(file);
        return;
    }
    // Two grey levels (or two alpha levels) is a silhouette: the container; else a photo.
    QString error;
    const std::optional<QImage> image = io::readImage(file, &error);
    if (!image) {
        reportError(tr("Cannot Open Image"), error);
        return;
    }
    const QImage probe = image->scaled(std::min(image->width(), 256), std::min(image->height(), 256))
                             .convertToFormat(QImage::Format_ARGB32);
    QSet<QRgb> levels;
    for (int y = 0; y < probe.height() && levels.size() <= 2; ++y)
        for (int x = 0; x < probe.width() && levels.size() <= 2; ++x)
            levels.insert(probe.pixel(x, y));
    newFromImage(file, levels.size() <= 2);
}

bool MainWindow::save()
{
    return m_lifecycle->save();
}

QString MainWindow::suggestedBaseName() const
{
    return m_lifecycle->suggestedBaseName();
}

bool MainWindow::saveAs()
{
    return m_lifecycle->saveAs();
}

bool MainWindow::saveTo(const QString &fileName)
{
    return m_lifecycle->saveTo(fileName);
}

QString MainWindow::dialogDirectory() const
{
    return m_lifecycle->dialogDirectory();
}


void MainWindow::readSettings()
{
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    // A layout saved by an editor with other docks or toolbars is not restored: the default
    // layout is better than docks of that one put where these no longer fit.
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray(), kLayoutVersion);
}

void MainWindow::writeSettings() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState(kLayoutVersion));
}

void MainWindow::showAbout()
{
    QMessageBox::about(
        this, tr("About Callipack"),
        tr("<h3>Callipack %1</h3>"
           "<p>An editor for calligraphic packings: the letters of a word, warped so that "
           "together they fill a shape.</p>"
           "<p>After J. Xu and C. S. Kaplan, “Calligraphic Packing”, "
           "<i>Graphics Interface 2007</i>.</p>"
           "<p>Licensed under the GNU General Public License, version 3 or later.</p>")
            .arg(QApplication::applicationVersion()));
}

QString MainWindow::userGuideFile()
{
    // Installed: <prefix>/share/doc/callipack beside <prefix>/bin; the build tree has the same.
    const QDir bin(QCoreApplication::applicationDirPath());
    for (const QString &candidate : {bin.filePath(QStringLiteral("../share/doc/callipack/user-guide.md")),
                                     bin.filePath(QStringLiteral("../../share/doc/callipack/user-guide.md"))}) {
        const QFileInfo info(candidate);
        if (info.isFile())
            return info.canonicalFilePath();
    }
    return {};
}

bool MainWindow::showUserGuide()
{
    const QString file = userGuideFile();
    if (file.isEmpty()) {
        reportError(tr("No User Guide"),
                    tr("The user guide is not installed: it is share/doc/callipack/user-guide.md beside the program's bin folder (%1).")
                        .arg(QDir::toNativeSeparators(QCoreApplication::applicationDirPath())));
        return false;
    }
    if (!m_guide) {
        // A window of its own, beside the editor (not modal): the guide as Markdown, its
        // pictures from its folder.
        m_guide = new QDialog(this, Qt::Window);
        m_guide->setObjectName(QStringLiteral("userGuide"));
        m_guide->setWindowTitle(tr("Callipack User Guide"));
        auto *browser = new GuideBrowser(m_guide);
        browser->setObjectName(QStringLiteral("userGuideBrowser"));
        auto *layout = new QVBoxLayout(m_guide);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->addWidget(browser);
        m_guide->resize(900, 760);
        browser->openGuide(file);
    }
    m_guide->show();
    m_guide->raise();
    m_guide->activateWindow();
    return true;
}

void MainWindow::showAboutPlugins()
{
    PluginsDialog dialog(*m_registry, this);
    dialog.exec();
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (m_lifecycle->close())
        event->accept();
    else
        event->ignore();
}

void MainWindow::showEvent(QShowEvent *event)
{
    QMainWindow::showEvent(event);
    if (m_firstShow) {
        m_firstShow = false;
        m_canvas->fitToWindow();
    }
}

void MainWindow::createWorkflowToolBar()
{
    // Step 1 shares the first row with the file actions; steps 2–6 have the second row.
    QToolBar *containerBar = addToolBar(tr("Container"));
    containerBar->setObjectName(QStringLiteral("containerToolBar"));
    containerBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    addToolBarBreak();
    QToolBar *bar = containerBar;
    QToolBar *workflow = addToolBar(tr("Workflow"));
    workflow->setObjectName(QStringLiteral("workflowToolBar"));
    workflow->setToolButtonStyle(Qt::ToolButtonTextOnly);
    auto stepLabel = [&bar](const QString &text, const char *name) {
        auto *label = new QLabel(text, bar);
        label->setObjectName(QLatin1String(name));
        label->setContentsMargins(8, 0, 4, 0);
        QFont font = label->font();
        font.setBold(true);
        label->setFont(font);
        bar->addWidget(label);
    };
    stepLabel(tr("1 Container"), "containerStepLabel");
    bar->addAction(m_objectBrushAction);
    bar->addAction(m_backgroundBrushAction);
    m_brushSize = new QSpinBox(bar);
    m_brushSize->setObjectName(QStringLiteral("brushSize"));
    m_brushSize->setRange(1, 200);
    m_brushSize->setValue(12);
    m_brushSize->setSuffix(tr(" px"));
    m_brushSize->setToolTip(tr("Brush size, in photo pixels"));
    m_curveTool->setWidth(12);
    connect(m_brushSize, &QSpinBox::valueChanged, this, [this](int v) { m_curveTool->setWidth(v); });
    bar->addWidget(m_brushSize);
    m_segmenterCombo = new QComboBox(bar);
    m_segmenterCombo->setObjectName(QStringLiteral("segmenterCombo"));
    m_segmenterCombo->setToolTip(tr("The segmentation method"));
    for (const QString &id : m_registry->loadedIds(plugins::Stage::Segmenter))
        m_segmenterCombo->addItem(pluginText(m_registry->info(id)->name), id);
    bar->addWidget(m_segmenterCombo);
    bar->addAction(m_segmentAction);
    m_blurSigma = new QDoubleSpinBox(bar);
    m_blurSigma->setObjectName(QStringLiteral("blurSigma"));
    m_blurSigma->setRange(0.0, 64.0);
    m_blurSigma->setDecimals(1);
    m_blurSigma->setSingleStep(0.5);
    m_blurSigma->setPrefix(tr("σ "));
    m_blurSigma->setToolTip(tr("Blur of the object before the threshold, in pixels: more smooths the container's outline"));
    m_threshold = new QSpinBox(bar);
    m_threshold->setObjectName(QStringLiteral("threshold"));
    m_threshold->setRange(1, 255);
    m_threshold->setPrefix(tr("threshold "));
    m_threshold->setToolTip(tr("Lower grows the container, higher shrinks it (128 keeps the mask's edge)"));
    // §3.1: the container as a silhouette of the object, or the object thresholded by brightness
    // (Fig. 3), which keeps its interior detail.
    m_containerMode = new QComboBox(bar);
    m_containerMode->setObjectName(QStringLiteral("containerMode"));
    m_containerMode->addItem(tr("Silhouette"), int(model::ContainerMode::Silhouette));
    m_containerMode->addItem(tr("Brightness"), int(model::ContainerMode::Brightness));
    m_containerMode->setToolTip(tr("Silhouette: the blurred object mask. Brightness: the blurred object thresholded by how dark it "
                                   "is, so lighter parts inside it become holes (Xu & Kaplan, Fig. 3)"));
    // The value is applied when it is settled (Return, focus out, an arrow step), not per typed
    // digit: typing 135 is one change (issue 18).
    m_blurSigma->setKeyboardTracking(false);
    m_threshold->setKeyboardTracking(false);
    auto applyContainerSettings = [this] {
        const model::Project &project = m_document->project();
        model::ContainerSettings settings{m_blurSigma->value(), m_threshold->value(),
                                          model::ContainerMode(m_containerMode->currentData().toInt())};
        // Another mode starts from its own threshold: one undo step changes both.
        if (settings.mode != project.containerSettings().mode) {
            settings.threshold = model::defaultContainerThreshold(settings.mode);
            const QSignalBlocker block(m_threshold);
            m_threshold->setValue(settings.threshold);
        }
        if (project.objectMask().isNull()) {
            m_containerRequest = 0;
            updateContainerControls();
            return;
        }
        if (settings == project.containerSettings()) {
            m_containerRequest = 0; // back where it was: a pending answer is not wanted
            return;
        }
        // Derived on the container job's thread (about 50 ms for 2 MP on 2 cores); the controls
        // keep the new values meanwhile and the answer becomes one undo step.
        m_containerPhotoKey = project.sourceImage().cacheKey();
        m_containerMaskKey = project.objectMask().cacheKey();
        m_containerRequest = m_containerJob->request(project.sourceImage(), project.objectMask(), settings);
    };
    connect(m_containerJob, &ContainerJob::ready, this,
            [this](quint64 number, const model::ContainerSettings &settings, const QImage &container) {
                if (number != m_containerRequest)
                    return; // superseded, or the document changed under it
                m_containerRequest = 0;
                const model::Project &project = m_document->project();
                if (project.sourceImage().cacheKey() != m_containerPhotoKey || project.objectMask().cacheKey() != m_containerMaskKey
                    || settings == project.containerSettings()) {
                    updateContainerControls();
                    return;
                }
                if (io::insidePixelCount(container) == 0) {
                    statusBar()->showMessage(tr("That would leave the container empty"), kStatusMessageTimeout);
                    updateContainerControls();
                    return;
                }
                m_document->undoStack().push(
                    new commands::SetContainerSettingsCommand(&m_document->project(), settings, container, true));
            });
    // An undo, redo or any other edit while a container is on its way: the controls show the
    // project again and the answer is dropped.
    connect(&m_document->undoStack(), &QUndoStack::indexChanged, this, [this] {
        if (m_containerRequest) {
            m_containerRequest = 0;
            updateContainerControls();
        }
    });
    connect(m_blurSigma, &QDoubleSpinBox::valueChanged, this, applyContainerSettings);
    connect(m_threshold, &QSpinBox::valueChanged, this, applyContainerSettings);
    connect(m_containerMode, &QComboBox::currentIndexChanged, this, applyContainerSettings);
    bar->addWidget(m_containerMode);
    bar->addWidget(m_blurSigma);
    bar->addWidget(m_threshold);
    connect(&m_document->project(), &model::Project::changed, this, [this] { updateContainerControls(); });
    connect(m_scene, &CanvasScene::layerStateChanged, this, [this] { updateContainerControls(); });
    updateContainerControls();
    bar = workflow;
    stepLabel(tr("2 Letters"), "lettersStepLabel");
    bar->addAction(m_moveToolAction);
    m_wordEdit = new QLineEdit(bar);
    m_wordEdit->setObjectName(QStringLiteral("wordEdit"));
    m_wordEdit->setPlaceholderText(tr("Text"));
    m_wordEdit->setToolTip(tr("The text to pack; Enter sets it. “↵” separates lines (the Text dock edits them as lines)."));
    m_wordEdit->setClearButtonEnabled(true);
    // Wide enough for a word and the clear button however crowded the toolbar is (it was
    // squeezed to "phant" for "elephant"); longer texts scroll, the Text dock shows them whole.
    m_wordEdit->setMinimumWidth(m_wordEdit->fontMetrics().horizontalAdvance(QStringLiteral("elephants"))
                                + m_wordEdit->style()->pixelMetric(QStyle::PM_SmallIconSize) + 12);
    m_wordEdit->setMaximumWidth(std::max(160, m_wordEdit->minimumWidth()));
    connect(m_wordEdit, &QLineEdit::editingFinished, this, [this] {
        QString text = m_wordEdit->text();
        text.replace(QStringLiteral(" \u21B5 "), QStringLiteral("\n")).replace(QChar(0x21B5), QLatin1Char('\n'));
        if (text != m_document->project().text())
            setWord(text);
    });
    bar->addWidget(m_wordEdit);
    bar->addAction(m_wordRegionLassoAction);
    bar->addAction(m_autoPlaceAction);
    bar->addSeparator();
    stepLabel(tr("3 Subdivide"), "subdivideStepLabel");
    bar->addAction(m_clusterLassoAction);
    bar->addAction(m_exclusionLassoAction);
    bar->addAction(m_stepAction);
    bar->addAction(m_runAction);
    bar->addSeparator();
    stepLabel(tr("4 Warp & match"), "matchStepLabel");
    bar->addAction(m_matchAction);
    bar->addAction(m_nodeAction);
    bar->addSeparator();
    stepLabel(tr("5 Style"), "styleStepLabel");
    bar->addAction(m_guideCurveAction);
    bar->addSeparator();
    stepLabel(tr("6 Export"), "exportStepLabel");
    bar->addAction(m_exportAction);

    QMenu *stages = menuBar()->addMenu(tr("&Stages"));
    stages->addAction(m_autoPlaceAction);
    stages->addSeparator();
    stages->addAction(m_clusterLassoAction);
    stages->addAction(m_exclusionLassoAction);
    stages->addAction(m_wordRegionLassoAction);
    stages->addAction(m_clearConstraintsAction);
    stages->addAction(m_stepAction);
    stages->addAction(m_runAction);
    stages->addSeparator();
    stages->addAction(m_matchAction);
    stages->addAction(m_candidatesAction);
    stages->addSeparator();
    stages->addAction(m_rerunAction);
    // Keep Help last.
    menuBar()->insertMenu(menuBar()->actions().at(menuBar()->actions().size() - 2), stages);
}

void MainWindow::updateWordEdit()
{
    if (m_wordEdit && !m_wordEdit->hasFocus())
        m_wordEdit->setText(m_document->project().text().replace(QLatin1Char('\n'), QStringLiteral(" \u21B5 ")));
}

void MainWindow::updateStageActions()
{
    const bool running = m_runner->isRunning();
    const QString subdivider = m_registry->unavailableMessage(plugins::Stage::Subdivider, kSubdividerId);
    QString matching = m_registry->unavailableMessage(plugins::Stage::Warper, kWarperId);
    if (matching.isEmpty())
        matching = m_registry->unavailableMessage(plugins::Stage::Matcher, kMatcherId);
    const std::pair<QAction *, QString> actions[] = {
        {m_autoPlaceAction, subdivider}, {m_stepAction, subdivider},
        {m_runAction, subdivider}, {m_matchAction, matching}};
    for (const auto &[action, missing] : actions) {
        action->setEnabled(!running && missing.isEmpty());
        // The reason a stage cannot run is what its tooltip says.
        if (!missing.isEmpty())
            action->setToolTip(missing);
    }
    m_exportAction->setEnabled(!running);
    updateContainerControls();
}

std::optional<QVariantMap> MainWindow::resolvedParameters(const QString &pluginId, QString *error) const
{
    const plugins::PluginInfo *info = m_registry->info(pluginId);
    if (!info) {
        *error = tr("no plugin '%1' is loaded").arg(pluginId);
        return std::nullopt;
    }
    QString message;
    std::optional<QVariantMap> values
        = info->parameters.resolve(m_document->project().stageParameters(pluginId), &message);
    if (!values)
        *error = tr("The settings of %1 are not valid: %2").arg(pluginText(info->name), message);
    return values;
}

QVector<int> MainWindow::selectedLetters() const
{
    QVector<int> letters;
    for (const LetterItem *item : m_scene->letterItems())
        if (item->isSelected())
            letters.append(item->index());
    std::sort(letters.begin(), letters.end());
    return letters;
}

bool MainWindow::setWord(const QString &word)
{
    const model::Project &project = m_document->project();
    QString error;
    if (word.trimmed().isEmpty())
        error = tr("Type a text to pack.");
    else if (const QString problem = model::textProblem(word); !problem.isEmpty())
        error = tr("This text cannot be packed: %1.").arg(problem);
    QVector<model::Letter> letters = model::lettersForText(word);
    {
        model::ProjectData typed;
        typed.letters = letters;
        if (error.isEmpty() && typed.text() == project.text())
            return false;
    }
    // U+FFFC stands for an imported shape: the word keeps its shapes, in order.
    QVector<model::Letter> shapes;
    for (const model::Letter &l : project.letters())
        if (l.isShape())
            shapes.append(l);
    for (int i = 0; error.isEmpty() && i < letters.size(); ++i) {
        if (letters[i].character == model::kShapeCharacter) {
            if (shapes.isEmpty()) {
                error = tr("The character U+FFFC stands for an imported shape; add shapes with File › Import Shape as Letter.");
                break;
            }
            const model::Letter shape = shapes.takeFirst();
            letters[i].shape = shape.shape;
            letters[i].shapeName = shape.shapeName;
            letters[i].style = shape.style;
            continue;
        }
        QString message;
        if (!m_glyphs->firstFamilyWith(project.typefaces(), geometry::glyphTextOf(letters, i), &message))
            error = message;
    }
    if (!error.isEmpty()) {
        reportError(tr("Cannot Set the Text"), error);
        updateWordEdit();
        return false;
    }
    m_document->undoStack().push(new commands::SetTextCommand(&m_document->project(), letters));
    statusBar()->showMessage(tr("Now place the letters: drag them, or Auto Place"), kStatusMessageTimeout);
    return true;
}

std::optional<MainWindow::SubdivisionInput> MainWindow::subdivisionInput(const QString &failureTitle)
{
    const model::Project &project = m_document->project();
    QString error;
    if (project.container().isNull())
        error = tr("The project has no container yet.");
    else if (project.letters().isEmpty())
        error = tr("Type a word first.");
    std::optional<QVector<QPainterPath>> shapes;
    if (error.isEmpty())
        shapes = geometry::letterShapes(project.data(), *m_glyphs, &error);
    const std::optional<QVariantMap> parameters = shapes ? resolvedParameters(kSubdividerId, &error) : std::nullopt;
    if (!parameters) {
        reportError(failureTitle, error);
        return std::nullopt;
    }
    return SubdivisionInput{*shapes, *parameters};
}

bool MainWindow::autoPlaceLetters()
{
    const QString title = tr("Cannot Place the Letters");
    if (m_runner->isRunning() || !m_autoPlaceAction->isEnabled())
        return false;
    const std::optional<SubdivisionInput> input = subdivisionInput(title);
    if (!input)
        return false;
    return startStage(title, model::Project::Part::Letters | model::Project::Part::Constraints,
                      StageJobs::placement(m_registry->subdivider(kSubdividerId), input->shapes, input->parameters));
}

bool MainWindow::subdivideStep()
{
    return runSubdivision(1);
}

bool MainWindow::subdivideRun()
{
    QString error;
    const std::optional<QVariantMap> parameters = resolvedParameters(kSubdividerId, &error);
    if (!parameters) {
        reportError(tr("Cannot Subdivide"), error);
        return false;
    }
    return runSubdivision(parameters->value(QStringLiteral("iterations")).toInt());
}

bool MainWindow::runSubdivision(int iterations)
{
    const QString title = tr("Cannot Subdivide");
    if (m_runner->isRunning() || !m_stepAction->isEnabled())
        return false;
    const std::optional<SubdivisionInput> input = subdivisionInput(title);
    if (!input)
        return false;
    // The designer's choices survive new subregions (issue 18): kept or re-fitted, asked once.
    std::optional<StageJobs::LockedGlyphs> locked;
    const int lockedCount = stages::lockedGlyphCount(m_document->project().glyphs());
    if (lockedCount > 0) {
        std::optional<stages::LockedGlyphPolicy> policy = stages::lockedGlyphPolicyFromName(
            QSettings().value(QStringLiteral("stages/lockedGlyphsOnSubdivide")).toString());
        if (!policy) {
            bool remember = false;
            policy = m_lockedGlyphsPrompt(this, lockedCount, &remember);
            if (!policy)
                return false;
            if (remember)
                QSettings().setValue(QStringLiteral("stages/lockedGlyphsOnSubdivide"), stages::lockedGlyphPolicyName(*policy));
        }
        locked = StageJobs::LockedGlyphs{*policy, std::nullopt, m_glyphs.get(),
                                         std::make_shared<stages::LockedGlyphsOutcome>()};
        if (*policy == stages::LockedGlyphPolicy::Refit) {
            QString error;
            locked->settings = matchSettings(&error); // without them the picks are kept as they are
        }
        m_lockedOutcome = locked->outcome;
    }
    using Part = model::Project::Part;
    m_pendingMadeWith = Part::Subregions;
    return startStage(title, Part::Letters | Part::Subregions | Part::Glyphs,
                      StageJobs::subdivision(m_registry->subdivider(kSubdividerId), input->shapes,
                                             input->parameters, iterations, std::move(locked)));
}

std::optional<stages::MatchSettings> MainWindow::readyToMatch()
{
    if (m_document->project().subregions().isEmpty()) {
        reportError(tr("Cannot Warp and Match"), tr("The container is not subdivided yet: run step 3 first."));
        return std::nullopt;
    }
    QString error;
    std::optional<stages::MatchSettings> settings = matchSettings(&error);
    if (!settings)
        reportError(tr("Cannot Warp and Match"), error);
    return settings;
}

bool MainWindow::startMatching(const stages::MatchSettings &settings, const QVector<int> &letters, bool wholeText)
{
    m_matchFailures = std::make_shared<QVector<stages::LetterFailure>>();
    if (wholeText) // what the glyphs are made from (stale results)
        m_pendingMadeWith = model::Project::Part::Glyphs;
    return startStage(tr("Cannot Warp and Match"), model::Project::Part::Glyphs,
                      StageJobs::matching(settings, m_glyphs.get(), letters, m_matchFailures));
}

bool MainWindow::warpAndMatch()
{
    if (m_runner->isRunning() || !m_matchAction->isEnabled())
        return false;
    const std::optional<stages::MatchSettings> settings = readyToMatch();
    if (!settings)
        return false;
    // Locked glyphs (picked, locked or edited by hand, issue 18) are kept by a run over the
    // whole text; letters selected on purpose are re-matched when the designer says so.
    const model::Project &project = m_document->project();
    QVector<int> letters = selectedLetters();
    const bool wholeText = letters.isEmpty();
    if (wholeText)
        for (int i = 0; i < project.letters().size(); ++i)
            letters.append(i);
    QVector<int> untouched;
    QStringList edited;
    for (int letter : std::as_const(letters)) {
        const int g = project.glyphIndexOf(letter);
        if (g >= 0 && (project.glyphs().at(g).isLocked()))
            edited.append(QStringLiteral("‘%1’").arg(model::letterText(project.letters().at(letter))));
        else
            untouched.append(letter);
    }
    if (wholeText && !edited.isEmpty()) {
        if (untouched.isEmpty()) {
            statusBar()->showMessage(tr("Nothing to match: every glyph is locked (Unlock and Re-match in the letters list)"),
                                     kStatusMessageTimeout);
            return false;
        }
        m_keptLockedMessage = edited.size() == 1
            ? tr("1 locked glyph kept (%1); Unlock and Re-match it in the letters list").arg(edited.first())
            : tr("%1 locked glyphs kept (%2); Unlock and Re-match them in the letters list").arg(edited.size()).arg(edited.join(QStringLiteral(", ")));
        letters = untouched;
    } else if (!edited.isEmpty()) {
        switch (m_handEditPrompt(this, edited)) {
        case QMessageBox::Yes:
            break; // re-match them too
        case QMessageBox::No:
            if (untouched.isEmpty()) {
                statusBar()->showMessage(tr("Nothing to match: every chosen glyph was edited by hand"),
                                         kStatusMessageTimeout);
                return false;
            }
            letters = untouched;
            break;
        default:
            return false;
        }
    }
    return startMatching(*settings, letters, wholeText);
}

bool MainWindow::unlockAndRematch(const QVector<int> &letters)
{
    if (m_runner->isRunning() || letters.isEmpty())
        return false;
    const std::optional<stages::MatchSettings> settings = readyToMatch();
    // The fresh glyphs are not locked: every candidate is tried again.
    return settings && startMatching(*settings, letters, false);
}

bool MainWindow::setGlyphsLocked(const QVector<int> &letters, bool locked)
{
    model::Project &project = m_document->project();
    QVector<int> changed;
    for (int letter : letters) {
        const int g = project.glyphIndexOf(letter);
        // A hand edit stays locked: Unlock and Re-match replaces it.
        if (g >= 0 && project.glyphs().at(g).locked != locked && !(project.glyphs().at(g).handEdited && !locked))
            changed.append(letter);
    }
    if (changed.isEmpty())
        return false;
    m_document->undoStack().push(new commands::SetGlyphsLockedCommand(&project, changed, locked));
    return true;
}

bool MainWindow::importShape(const QString &fileName)
{
    QString error;
    const std::optional<QPainterPath> shape = io::shapeFromSvg(fileName, &error);
    if (!shape) {
        reportError(tr("Cannot Import the Shape"), error);
        return false;
    }
    const model::Project &project = m_document->project();
    QVector<model::Letter> letters = project.letters();
    model::Letter letter;
    letter.character = model::kShapeCharacter;
    letter.shape = *shape;
    letter.shapeName = QFileInfo(fileName).completeBaseName();
    // After the word's last letter, as a typed letter would go; alone, in the drawing's middle.
    letter.seed.position = letters.isEmpty() ? m_scene->drawingRect().center()
                                             : letters.last().seed.position + QPointF(80.0, 0.0);
    // Part of the text's last word (a letter's word and line never go back: model::Letter).
    if (!letters.isEmpty()) {
        letter.word = letters.last().word;
        letter.line = letters.last().line;
    }
    letters.append(letter);
    auto *command = new commands::SetTextCommand(&m_document->project(), letters);
    command->setText(tr("Import shape ‘%1’").arg(letter.shapeName));
    m_document->undoStack().push(command);
    DocumentLifecycle::rememberDirectory(fileName);
    statusBar()->showMessage(tr("Imported “%1” as the word's last letter: place it, then subdivide").arg(letter.shapeName),
                             kStatusMessageTimeout);
    return true;
}

void MainWindow::onStageSettingsChanged(const QString &pluginId)
{
    if (!m_rerunAction->isChecked())
        return;
    const plugins::PluginInfo *info = m_registry->info(pluginId);
    if (!info)
        return;
    // What the setting invalidates: the subregions (and the glyphs warped into them), or the
    // glyphs; a style's settings only change the drawing, which redraws by itself.
    if (info->stage == plugins::Stage::Subdivider)
        m_pendingRerun |= RerunSubdivision;
    else if (info->stage == plugins::Stage::Warper || info->stage == plugins::Stage::Matcher)
        m_pendingRerun |= RerunMatching;
    else
        return;
    m_rerunTimer->start(); // after a pause, so a drag of a spin box runs the stage once
}

void MainWindow::rerunInvalidated()
{
    if (!m_pendingRerun)
        return;
    if (m_runner->isRunning()) {
        m_rerunTimer->start(); // try again once the current run is over
        return;
    }
    const model::Project &project = m_document->project();
    const int pending = m_pendingRerun;
    m_pendingRerun = 0;
    // Never re-run over the designer's choices (issue 18): with locked glyphs a subdivision
    // setting marks the results stale (updateStale()) and waits for Subdivide.
    if ((pending & RerunSubdivision) && !project.subregions().isEmpty() && stages::lockedGlyphCount(project.glyphs()) > 0) {
        m_messageBar->showMessage(MessageBar::Kind::Warning, tr("Stale subregions."),
                                  tr("The settings changed and some glyphs are locked, so nothing was run over them. "
                                     "Subdivide again (step 3) when you are ready."),
                                  tr("Subdivide Now"), [this] { subdivideRun(); });
        return;
    }
    if ((pending & RerunSubdivision) && !project.subregions().isEmpty()) {
        // Subdividing drops the glyphs: match again afterwards if there were any.
        m_matchAfterSubdivision = !project.glyphs().isEmpty();
        if (!subdivideRun())
            m_matchAfterSubdivision = false;
        return;
    }
    if ((pending & (RerunSubdivision | RerunMatching)) && !project.glyphs().isEmpty())
        rematchExistingGlyphs();
}

bool MainWindow::rematchExistingGlyphs()
{
    // The letters that have glyphs, but not those edited by hand (kept without asking: the
    // user did not ask for a match).
    const model::Project &project = m_document->project();
    QVector<int> letters;
    for (const model::WarpedGlyph &g : project.glyphs())
        if (!g.isLocked())
            letters.append(g.letter);
    if (m_matchAfterSubdivision) {
        letters.clear();
        for (int i = 0; i < project.letters().size(); ++i) {
            const int g = project.glyphIndexOf(i);
            if (g < 0 || !(project.glyphs().at(g).isLocked()))
                letters.append(i);
        }
    }
    m_matchAfterSubdivision = false;
    if (letters.isEmpty())
        return false;
    const std::optional<stages::MatchSettings> settings = readyToMatch();
    if (!settings)
        return false;
    std::sort(letters.begin(), letters.end());
    return startMatching(*settings, letters, true);
}

void MainWindow::setHandEditPrompt(HandEditPrompt prompt)
{
    m_handEditPrompt = std::move(prompt);
}

void MainWindow::setLockedGlyphsPrompt(LockedGlyphsPrompt prompt)
{
    m_lockedGlyphsPrompt = std::move(prompt);
}

MainWindow::MadeWith MainWindow::currentMadeWith() const
{
    const model::ProjectData &d = m_document->project().data();
    MadeWith made;
    made.subdivision = d.stageParameters.value(kSubdividerId);
    made.container = d.container.cacheKey();
    // Every warper's and matcher's settings (the offered spine warp's too) and the candidates.
    for (auto it = d.stageParameters.cbegin(); it != d.stageParameters.cend(); ++it) {
        const plugins::PluginInfo *info = m_registry->info(it.key());
        if (info && (info->stage == plugins::Stage::Warper || info->stage == plugins::Stage::Matcher))
            made.matching.insert(it.key(), it.value());
    }
    made.matching.insert(QStringLiteral("typefaces"), d.typefaces);
    made.matching.insert(QStringLiteral("lower"), d.tryLowerCase);
    made.matching.insert(QStringLiteral("upper"), d.tryUpperCase);
    made.matching.insert(QStringLiteral("casePolicy"), int(d.casePolicy));
    return made;
}

void MainWindow::updateStale()
{
    const model::Project &project = m_document->project();
    const MadeWith now = currentMadeWith();
    QString reason;
    QSet<int> letters;
    if (!project.subregions().isEmpty()) {
        if (now.container != m_madeWith.container)
            reason = tr("the container changed after the letters were subdivided: subdivide again (step 3)");
        else if (now.subdivision != m_madeWith.subdivision)
            reason = tr("the Subdivision settings changed after the letters were subdivided: subdivide again (step 3)");
        if (!reason.isEmpty())
            for (const model::Subregion &r : project.subregions())
                letters.insert(r.letter);
    }
    if (reason.isEmpty() && !project.glyphs().isEmpty() && now.matching != m_madeWith.matching) {
        // Locked glyphs are the designer's: they are kept whatever the settings.
        for (const model::WarpedGlyph &g : project.glyphs())
            if (!g.isLocked())
                letters.insert(g.letter);
        if (!letters.isEmpty())
            reason = tr("the Warp & Match settings or the candidates changed after matching: Warp & Match again (F7)");
    }
    if (reason == m_staleReason && letters == m_scene->staleLetters())
        return;
    m_staleReason = reason;
    m_scene->setStale(letters, reason);
    m_letters->setStale(letters, reason);
}

bool MainWindow::segment()
{
    const QString title = tr("Cannot Segment");
    if (m_runner->isRunning())
        return false;
    if (m_scene->isLayerLocked(CanvasScene::Layer::Container)) {
        statusBar()->showMessage(tr("The Container layer is locked (Layers dock)"), kStatusMessageTimeout);
        return false;
    }
    const QString id = m_segmenterCombo->currentData().toString();
    const stages::Segmenter *segmenter = m_registry->segmenter(id);
    if (!segmenter) {
        reportError(title, tr("No segmentation plugin is loaded (see Help › About Plugins)."));
        return false;
    }
    QString error;
    const std::optional<QVariantMap> parameters = resolvedParameters(id, &error);
    if (!parameters) {
        reportError(title, error);
        return false;
    }
    return startStage(title, model::Project::Part::ObjectMask | model::Project::Part::Container,
                      StageJobs::segmentation(segmenter, *parameters));
}

bool MainWindow::newFromImage(const QString &fileName, bool isContainer)
{
    return maybeSave() && startFromImage(fileName, isContainer);
}

bool MainWindow::startFromImage(const QString &fileName, bool isContainer)
{
    QString error;
    const std::optional<QImage> image = io::readImage(fileName, &error);
    if (!image) {
        reportError(tr("Cannot Open Image"), error);
        return false;
    }
    std::optional<QImage> container;
    if (isContainer) {
        container = io::containerFromImage(*image, io::InsideMode::Automatic, &error);
        if (!container) {
            reportError(tr("Cannot Use as Container"), QStringLiteral("%1: %2").arg(fileName, error));
            return false;
        }
    }
    m_document->clear(newProjectTemplate());
    m_lifecycle->removeAutosave();
    // The image is the document's starting point, not an edit to undo.
    model::ProjectData data = m_document->project().data();
    if (isContainer)
        data.container = model::normalizedContainer(*container);
    else
        data.sourceImage = model::normalizedPhoto(*image);
    m_document->project().assignParts(data, model::Project::Part::All);
    m_lifecycle->setStartedFrom(QFileInfo(fileName).completeBaseName());
    DocumentLifecycle::rememberDirectory(fileName);
    updateTitle();
    m_canvas->fitToWindow();
    statusBar()->showMessage(isContainer ? tr("New project from the container %1").arg(QFileInfo(fileName).fileName())
                                         : tr("New project from the photo %1: mark the object (F) and the background (B), then Segment (F5)")
                                               .arg(QFileInfo(fileName).fileName()),
                             kStatusMessageTimeout);
    return true;
}

void MainWindow::updateMatchScope()
{
    // Singular and plural as separate strings: the English text has no translation file to
    // supply %n's plural forms.
    const int selected = int(selectedLetters().size());
    const int all = int(m_document->project().letters().size());
    if (selected == 1) {
        m_matchAction->setText(tr("&Warp && Match the Selected Letter"));
        m_matchAction->setToolTip(tr("Warp and match the selected letter (F7); click an empty place to select none"));
    } else if (selected > 1) {
        m_matchAction->setText(tr("&Warp && Match %1 Selected Letters").arg(selected));
        m_matchAction->setToolTip(tr("Warp and match the %1 selected letters (F7); click an empty place to select none").arg(selected));
    } else if (all == 1) {
        m_matchAction->setText(tr("&Warp && Match the Letter"));
        m_matchAction->setToolTip(tr("Warp and match the letter (F7)"));
    } else {
        m_matchAction->setText(tr("&Warp && Match All %1 Letters").arg(all));
        m_matchAction->setToolTip(tr("Warp and match all %1 letters (F7); select letters to match only them").arg(all));
    }
    m_matchAction->setIconText(tr("Warp && Match"));
}

void MainWindow::updateContainerControls()
{
    if (!m_blurSigma)
        return;
    const model::Project &project = m_document->project();
    if (!m_containerRequest) { // a container on its way: the controls keep the values asked for
        const QSignalBlocker a(m_blurSigma), b(m_threshold), c(m_containerMode);
        m_blurSigma->setValue(project.containerSettings().blurSigma);
        m_threshold->setValue(project.containerSettings().threshold);
        m_containerMode->setCurrentIndex(m_containerMode->findData(int(project.containerSettings().mode)));
    }
    // A locked container layer keeps its container: no re-segmentation, no σ or threshold.
    const bool unlocked = !m_scene->isLayerLocked(CanvasScene::Layer::Container);
    const bool hasMask = !project.objectMask().isNull();
    m_blurSigma->setEnabled(hasMask && unlocked);
    m_threshold->setEnabled(hasMask && unlocked);
    m_containerMode->setEnabled(hasMask && unlocked);
    m_segmentAction->setEnabled(!project.sourceImage().isNull() && m_segmenterCombo->count() > 0
                                && !m_runner->isRunning() && unlocked);
}

void MainWindow::showCanvasMenu(const QPointF &scenePos, const QPoint &globalPos)
{
    QMenu menu(this);
    menu.setObjectName(QStringLiteral("canvasMenu"));
    const int curve = m_scene->constraintAt(scenePos);
    if (curve >= 0) {
        const model::ConstraintCurve &c = m_document->project().constraints()[curve];
        const QString text = c.automatic ? tr("Pack This Thin Part Too")
            : c.kind == model::ConstraintCurve::Kind::ForcedCluster ? tr("Delete Forced Cluster")
            : c.kind == model::ConstraintCurve::Kind::WordRegion    ? tr("Delete Word Region")
                                                                     : tr("Delete Exclusion Curve");
        QAction *remove = menu.addAction(text);
        remove->setObjectName(QStringLiteral("removeConstraintAction"));
        remove->setEnabled(!m_scene->isLayerLocked(CanvasScene::Layer::Constraints));
        remove->setStatusTip(c.automatic ? tr("Remove the exclusion Auto Place drew round this part; subdivide again to give it to a letter")
                                         : tr("Remove this curve; subdivide again to see the change"));
        connect(remove, &QAction::triggered, this, [this, curve] { removeConstraint(curve); });
    }
    // A letter's glyph (issue 18): lock it, unlock it, or match it afresh — the selected
    // letters when the one under the pointer is among them.
    const int letter = m_scene->letterAt(scenePos);
    std::unique_ptr<QMenu> glyphMenu;
    if (letter >= 0 && m_document->project().glyphIndexOf(letter) >= 0) {
        QVector<int> letters = selectedLetters();
        if (!letters.contains(letter))
            letters = {letter};
        m_letters->setCurrentLetter(letter);
        glyphMenu.reset(m_letters->contextMenu(this, letters)); // its actions, alive while the menu is
        if (!menu.isEmpty())
            menu.addSeparator();
        menu.addActions(glyphMenu->actions());
    }
    if (menu.isEmpty())
        return;
    if (m_canvasMenuHook)
        m_canvasMenuHook(&menu);
    else
        menu.exec(globalPos);
}

void MainWindow::removeConstraint(int index)
{
    model::Project &project = m_document->project();
    if (index < 0 || index >= project.constraints().size())
        return;
    m_document->undoStack().push(new commands::RemoveConstraintCommand(&project, index));
}

void MainWindow::updateLegibilityJudge()
{
    stages::Judge *judge = m_registry->judge(kJudgeId);
    QString ignored;
    const std::optional<QVariantMap> values = judge ? resolvedParameters(kJudgeId, &ignored) : std::nullopt;
    // Only a change of the judge's own settings re-judges (not every stage setting).
    const QVariantMap shown = values.value_or(QVariantMap());
    if (m_legibilityJudged && m_legibilityParameters == shown && m_legibilityJudge == judge)
        return;
    m_legibilityJudged = true;
    m_legibilityJudge = judge;
    m_legibilityParameters = shown;
    m_legibility->setJudge(values ? judge : nullptr, shown);
}

std::optional<stages::MatchSettings> MainWindow::matchSettings(QString *error) const
{
    const std::optional<QVariantMap> warper = resolvedParameters(kWarperId, error);
    const std::optional<QVariantMap> matcher = warper ? resolvedParameters(kMatcherId, error) : std::nullopt;
    if (!matcher)
        return std::nullopt;
    stages::MatchSettings settings;
    settings.warper = m_registry->warper(kWarperId);
    settings.matcher = m_registry->matcher(kMatcherId);
    settings.warperParameters = *warper;
    settings.matcherParameters = *matcher;
    // Other loaded warpers whose "offer" setting is on (the spine warp): every candidate is
    // tried with them too.
    for (const QString &id : m_registry->loadedIds(plugins::Stage::Warper)) {
        if (id == kWarperId)
            continue;
        QString ignored;
        const std::optional<QVariantMap> values = resolvedParameters(id, &ignored);
        if (values && values->value(QStringLiteral("offer"), false).toBool())
            settings.alternativeWarpers.append({id, m_registry->warper(id), *values});
    }
    // The legibility judge is optional: without it (or with its data missing) Δ and topology
    // decide alone.
    if (stages::Judge *judge = m_registry->judge(kJudgeId)) {
        QString ignored;
        if (const std::optional<QVariantMap> values = resolvedParameters(kJudgeId, &ignored)) {
            settings.judge = judge;
            settings.judgeParameters = *values;
            settings.judgeRerank = values->value(QStringLiteral("rerank"), 0).toInt();
        }
    }
    return settings;
}

bool MainWindow::startStage(const QString &failureTitle, model::Project::Parts parts,
                            StageRunner::Work work)
{
    m_stageFailureTitle = failureTitle;
    m_changedDuringRun = false;
    m_pendingMadeWithValues = currentMadeWith();
    const bool started = m_runner->start(m_document->project().data(), parts, std::move(work));
    if (!started)
        m_pendingMadeWith = {};
    return started;
}

void MainWindow::cancelStage()
{
    m_runner->cancel();
    m_stageCancelButton->setEnabled(false);
    m_stageProgress->setFormat(tr("Canceling…"));
}

void MainWindow::onStageStarted()
{
    statusBar()->clearMessage();
    m_stageProgress->setValue(0);
    m_stageProgress->setFormat(tr("Working… %p%"));
    m_stageProgress->setVisible(true);
    m_stageCancelButton->setEnabled(true);
    m_stageCancelButton->setVisible(true);
    updateStageActions();
}

void MainWindow::onStageProgress(double fraction, const QString &message)
{
    if (!m_stageCancelButton->isEnabled())
        return; // canceling
    m_stageProgress->setValue(int(std::lround(fraction * 1000.0)));
    m_stageProgress->setFormat(message.isEmpty() ? tr("%p%") : message + QStringLiteral(" – %p%"));
    m_stageProgress->setToolTip(message);
}

void MainWindow::onStageFinished(const StageRunner::Outcome &outcome)
{
    m_stageProgress->setVisible(false);
    m_stageCancelButton->setVisible(false);
    updateStageActions();
    bool applied = false;
    switch (outcome.status) {
    case StageRunner::Status::Finished:
        if (m_changedDuringRun) {
            // Its input is gone: applying it would overwrite the newer edits.
            reportError(m_stageFailureTitle,
                        tr("The project changed while “%1” ran; its result was discarded.").arg(outcome.text));
            break;
        }
        // What the new results were made from (issue 18, stale results).
        if (m_pendingMadeWith & model::Project::Part::Subregions) {
            m_madeWith.subdivision = m_pendingMadeWithValues.subdivision;
            m_madeWith.container = m_pendingMadeWithValues.container;
        }
        if (m_pendingMadeWith & model::Project::Part::Glyphs)
            m_madeWith.matching = m_pendingMadeWithValues.matching;
        m_document->undoStack().push(new commands::StageRunCommand(
            &m_document->project(), outcome.text, outcome.parts, outcome.result));
        statusBar()->showMessage(tr("Done: %1").arg(outcome.text), kStatusMessageTimeout);
        applied = true;
        if (!m_keptLockedMessage.isEmpty())
            statusBar()->showMessage(tr("Done: %1; %2").arg(outcome.text, m_keptLockedMessage), 2 * kStatusMessageTimeout);
        if (m_lockedOutcome) {
            const stages::LockedGlyphsOutcome &o = *m_lockedOutcome;
            QString said = o.dropped == 1 ? tr("1 glyph dropped") : tr("%1 glyphs dropped").arg(o.dropped);
            if (o.dropped > 0)
                said += tr(" (Warp & Match draws them in the new subregions)");
            if (!o.failed.isEmpty()) {
                const stages::LetterFailure &f = o.failed.first();
                said += tr("; ‘%1’ could not be re-fitted and is kept as it was: %2")
                            .arg(model::letterText(m_document->project().letters().value(f.letter)), f.reason);
            }
            statusBar()->showMessage(tr("Done: %1; %2").arg(outcome.text, said), 3 * kStatusMessageTimeout);
        }
        if (m_matchFailures && !m_matchFailures->isEmpty()) {
            // Issue 15: the others are matched; these are marked on the canvas with why and
            // what to do, and the status bar names the first.
            QHash<int, QString> reasons;
            for (const stages::LetterFailure &f : std::as_const(*m_matchFailures))
                reasons.insert(f.letter, f.remedy.isEmpty() ? f.reason : tr("%1; %2").arg(f.reason, f.remedy));
            m_scene->setUnmatched(reasons);
            const stages::LetterFailure &first = m_matchFailures->first();
            const QString which = tr("‘%1’ (letter %2)").arg(model::letterText(m_document->project().letters().value(first.letter)))
                                      .arg(first.letter + 1);
            statusBar()->showMessage(m_matchFailures->size() == 1
                                         ? tr("%1 could not be matched: %2 (marked on the canvas)").arg(which, reasons.value(first.letter))
                                         : tr("%1 letters could not be matched, %2 first: %3 (marked on the canvas)")
                                               .arg(m_matchFailures->size()).arg(which, reasons.value(first.letter)),
                                     3 * kStatusMessageTimeout);
        }
        break;
    case StageRunner::Status::Canceled:
        statusBar()->showMessage(tr("Canceled; the project is unchanged"), kStatusMessageTimeout);
        break;
    case StageRunner::Status::Failed:
        reportError(m_stageFailureTitle, outcome.error);
        break;
    }
    m_changedDuringRun = false;
    m_matchFailures.reset();
    m_lockedOutcome.reset();
    m_keptLockedMessage.clear();
    m_pendingMadeWith = {};
    updateStale();
    Q_EMIT stageFinished(applied);
    // A setting change re-ran the subdivision, which dropped the glyphs: match again.
    if (m_matchAfterSubdivision) {
        if (applied)
            QTimer::singleShot(0, this, [this] { rematchExistingGlyphs(); });
        else
            m_matchAfterSubdivision = false;
    }
}

void MainWindow::exportDrawing()
{
    QString suggestion = m_document->fileName();
    suggestion = suggestion.isEmpty()
        ? QDir(dialogDirectory()).filePath(suggestedBaseName() + QStringLiteral(".svg"))
        : QFileInfo(suggestion).absolutePath() + QLatin1Char('/') + QFileInfo(suggestion).completeBaseName()
            + QStringLiteral(".svg");
    QString filter;
    QString fileName = QFileDialog::getSaveFileName(this, tr("Export Drawing"), suggestion,
                                                    exportFilter(), &filter);
    if (fileName.isEmpty())
        return;
    if (!io::isExportFileName(fileName)) {
        // The chosen filter names the format: "PNG image (*.png)" → ".png".
        const int star = filter.indexOf(QStringLiteral("*."));
        fileName += filter.mid(star + 1, filter.indexOf(QLatin1Char(')'), star) - star - 1);
    }
    ExportDialog dialog(fileName, this);
    dialog.setOptions(m_exportOptions);
    dialog.setDrawingSize(m_scene->drawingRect().size().toSize());
    if (dialog.exec() != QDialog::Accepted)
        return;
    m_exportOptions = dialog.options();
    exportTo(fileName, m_exportOptions);
}

bool MainWindow::exportTo(const QString &fileName, const io::ExportOptions &options)
{
    const QString title = tr("Cannot Export");
    const model::Project &project = m_document->project();
    if (project.container().isNull() && project.letters().isEmpty()) {
        reportError(title, tr("There is nothing to export yet."));
        return false;
    }
    QString error;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const std::optional<io::Drawing> drawing = io::buildDrawing(project.data(), *m_registry, *m_glyphs, &error);
    const bool ok = drawing && io::exportDrawing(*drawing, fileName, options, &error);
    QApplication::restoreOverrideCursor();
    if (!ok) {
        reportError(title, error.isEmpty() ? tr("Cannot write “%1”.").arg(QDir::toNativeSeparators(fileName))
                                           : error);
        return false;
    }
    statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(fileName)),
                             kStatusMessageTimeout);
    return true;
}

} // namespace callipack::app
