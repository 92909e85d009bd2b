// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's frame (issue 17): its docks, menus, workflow toolbar and status bar, and
// the layout saved between sessions.
#include "main_window.h"
#include "main_window_common.h"
#include "document_lifecycle.h"
#include "plugin_text.h"

#include "jobs/legibility_watcher.h"
#include "docks/letters_widget.h"

#include "canvas/canvas_scene.h"
#include "canvas/canvas_view.h"
#include "tools/curve_tool.h"
#include "docks/layers_widget.h"
#include "canvas/letter_item.h"
#include "tools/move_letter_tool.h"
#include "jobs/stage_jobs.h"
#include "docks/stage_settings_widget.h"
#include "docks/style_widget.h"
#include "docks/transform_widget.h"

#include <callipack/commands/project_commands.h>
#include <callipack/io/container_image.h>
#include <callipack/geometry/glyph_provider.h>
#include <callipack/model/document.h>
#include <callipack/plugins/plugin_registry.h>

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QSettings>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QUndoView>

#include <algorithm>
#include <cmath>

namespace callipack::app {

using namespace window;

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
    // A new photo or a locked container layer changes what Segment may do, too.
    connect(&m_document->project(), &model::Project::changed, this, [this] { updateStageActions(); });
    connect(m_scene, &CanvasScene::layerStateChanged, this, [this] { updateStageActions(); });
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
    // A right-to-left text starts at the right: the clear button goes to the left, where it does
    // not cover the text's first letters.
    connect(m_wordEdit, &QLineEdit::textChanged, this, [this](const QString &text) {
        m_wordEdit->setLayoutDirection(text.isRightToLeft() ? Qt::RightToLeft : Qt::LeftToRight);
    });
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

} // namespace callipack::app
