// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's actions (issue 17): declared in one table — the member that keeps each,
// its object name (tests and --run find it by it), text, shortcut, icon, tips, handler and
// enabled-when rule — and made from it; after the table, what a table row does not say (undo and redo from the stack,
// the layer toggles, the tool group, the settings an action remembers).
#include "main_window.h"
#include "main_window_common.h"

#include "canvas/canvas_scene.h"
#include "canvas/canvas_view.h"
#include "tools/curve_tool.h"
#include "tools/move_letter_tool.h"
#include "tools/node_edit_tool.h"

#include <callipack/commands/project_commands.h>
#include <callipack/model/document.h>
#include <callipack/plugins/plugin_registry.h>

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QFileDialog>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QUndoStack>

#include <utility>

namespace callipack::app {

using namespace window;

namespace {

/// One action of the window.
struct ActionSpec {
    QAction *MainWindow::*member;        ///< where the window keeps it
    const char *name;                    ///< objectName
    QString text;                        ///< menu text
    QKeySequence shortcut;
    QString statusTip;
    QString toolTip;                     ///< empty: the text
    const char *icon = nullptr;          ///< freedesktop icon name, or none
    QStyle::StandardPixmap fallback = QStyle::SP_CustomBase; ///< when the theme has no icon
    bool checkable = false;              ///< a tool: one of the tool group
    std::function<void()> handler = {};  ///< on triggered (tools: the group's handler)
    QString iconText = {};               ///< the workflow toolbar's short name, or the text
    QAction::MenuRole role = QAction::NoRole;
    std::function<ActionState()> enabledWhen = {}; ///< none: always enabled
};

} // namespace

void MainWindow::createActions()
{
    const QKeySequence preferencesKey = QKeySequence::keyBindings(QKeySequence::Preferences).isEmpty()
        ? QKeySequence(Qt::CTRL | Qt::Key_Comma)
        : QKeySequence(QKeySequence::Preferences);
    const QString images = tr("Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.webp)");
    auto startFrom = [this, images](const QString &title, bool isContainer) {
        if (!maybeSave()) // asked once, before the dialog
            return;
        const QString file = QFileDialog::getOpenFileName(this, title, dialogDirectory(), images);
        if (!file.isEmpty())
            startFromImage(file, isContainer);
    };
    // Enabled-when rules (updateActionStates() evaluates them): a stage needs its plugins and no
    // other run under way; what is missing is the action's tooltip.
    auto stageRule = [this](std::function<QString()> missing) {
        return [this, missing] {
            const QString why = missing();
            return ActionState{!m_runner->isRunning() && why.isEmpty(), why};
        };
    };
    const auto subdivider = stageRule(
        [this] { return m_registry->unavailableMessage(plugins::Stage::Subdivider, kSubdividerId); });
    const auto matching = stageRule([this] {
        const QString warper = m_registry->unavailableMessage(plugins::Stage::Warper, kWarperId);
        return warper.isEmpty() ? m_registry->unavailableMessage(plugins::Stage::Matcher, kMatcherId) : warper;
    });
    const auto notRunning = [this] { return ActionState{!m_runner->isRunning(), {}}; };
    // Segment: a photo, a segmenter, no run, and the container layer unlocked (a locked layer keeps
    // its container).
    const auto segmentable = [this] {
        return ActionState{!m_document->project().sourceImage().isNull() && m_segmenterCombo
                               && m_segmenterCombo->count() > 0 && !m_runner->isRunning()
                               && !m_scene->isLayerLocked(CanvasScene::Layer::Container),
                           {}};
    };
    const auto revertible = [this] {
        return ActionState{!m_document->fileName().isEmpty() && m_document->isModified(), {}};
    };
    const ActionSpec table[] = {
        // File
        {&MainWindow::m_newAction, "newAction", tr("&New"), QKeySequence::New, tr("Start a new project"), {},
         "document-new", QStyle::SP_FileIcon, false, [this] { newFile(); }},
        {&MainWindow::m_newFromPhotoAction, "newFromPhotoAction", tr("New from &Photo…"), {},
         tr("Start a project from a photo to segment"), {}, nullptr, QStyle::SP_CustomBase, false,
         [startFrom] { startFrom(tr("New from Photo"), false); }},
        {&MainWindow::m_newFromContainerAction, "newFromContainerAction", tr("New from &Container Image…"), {},
         tr("Start a project from a silhouette (dark or opaque inside)"), {}, nullptr, QStyle::SP_CustomBase, false,
         [startFrom] { startFrom(tr("New from Container Image"), true); }},
        {&MainWindow::m_openAction, "openAction", tr("&Open…"), QKeySequence::Open, tr("Open a project file"), {},
         "document-open", QStyle::SP_DialogOpenButton, false, [this] { open(); }},
        {&MainWindow::m_saveAction, "saveAction", tr("&Save"), QKeySequence::Save, tr("Save the project"), {},
         "document-save", QStyle::SP_DialogSaveButton, false, [this] { save(); }},
        {&MainWindow::m_saveAsAction, "saveAsAction", tr("Save &As…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S),
         tr("Save the project under a new name"), {}, "document-save-as", QStyle::SP_DialogSaveButton, false,
         [this] { saveAs(); }},
        {&MainWindow::m_revertAction, "revertAction", tr("Re&vert"), {},
         tr("Reload the saved file, dropping the unsaved changes"), {}, nullptr, QStyle::SP_CustomBase, false,
         [this] {
             if (m_document->fileName().isEmpty())
                 return;
             if (isWindowModified()
                 && QMessageBox::question(this, tr("Revert"),
                                          tr("Drop the unsaved changes and reload “%1”?").arg(documentName()),
                                          QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel)
                        != QMessageBox::Discard)
                 return;
             revertToSaved();
         }, {}, QAction::NoRole, revertible},
        {&MainWindow::m_importShapeAction, "importShapeAction", tr("&Import Shape as Letter…"), {},
         tr("Add an SVG drawing (a symbol, a seal character) to the word as a letter"), {}, nullptr,
         QStyle::SP_CustomBase, false,
         [this] {
             const QString file = QFileDialog::getOpenFileName(this, tr("Import Shape as Letter"), dialogDirectory(),
                                                               tr("SVG drawings (*.svg)"));
             if (!file.isEmpty())
                 importShape(file);
         }},
        {&MainWindow::m_exportAction, "exportAction", tr("&Export…"), QKeySequence(Qt::CTRL | Qt::Key_E),
         tr("Export the drawing as SVG, PDF, PostScript, EPS or PNG"), tr("Export the drawing (Ctrl+E)"), nullptr,
         QStyle::SP_CustomBase, false, [this] { exportDrawing(); }, {}, QAction::NoRole, notRunning},
        {&MainWindow::m_quitAction, "quitAction", tr("&Quit"), QKeySequence(Qt::CTRL | Qt::Key_Q), tr("Quit Callipack"), {},
         "application-exit", QStyle::SP_DialogCloseButton, false, [this] { close(); }, {}, QAction::QuitRole},
        // Edit and Stages
        {&MainWindow::m_preferencesAction, "preferencesAction", tr("Pre&ferences…"), preferencesKey,
         tr("Typefaces and matching weights for new projects, autosave"), {}, nullptr, QStyle::SP_CustomBase, false,
         [this] { showPreferences(); }, {}, QAction::PreferencesRole},
        {&MainWindow::m_candidatesAction, "candidatesAction", tr("&Typefaces && Cases…"), {},
         tr("The typefaces and cases this project's letters are matched with"), {}, nullptr, QStyle::SP_CustomBase,
         false, [this] { editCandidates(); }},
        {&MainWindow::m_clearConstraintsAction, "clearConstraintsAction", tr("Clear Constraint C&urves"), {},
         tr("Remove every forced-cluster and exclusion curve"), {}, nullptr, QStyle::SP_CustomBase, false,
         [this] {
             model::Project &project = m_document->project();
             if (project.constraints().isEmpty())
                 return;
             const int count = int(project.constraints().size());
             auto *macro = new QUndoCommand(count == 1 ? tr("Clear 1 constraint curve")
                                                       : tr("Clear %1 constraint curves").arg(count));
             for (int i = int(project.constraints().size()) - 1; i >= 0; --i)
                 new commands::RemoveConstraintCommand(&project, i, macro);
             m_document->undoStack().push(macro);
         }},
        // View
        {&MainWindow::m_zoomInAction, "zoomInAction", tr("Zoom &In"), QKeySequence::ZoomIn, {}, {}, "zoom-in",
         QStyle::SP_ArrowUp, false, [this] { m_canvas->zoomIn(); }},
        {&MainWindow::m_zoomOutAction, "zoomOutAction", tr("Zoom &Out"), QKeySequence::ZoomOut, {}, {}, "zoom-out",
         QStyle::SP_ArrowDown, false, [this] { m_canvas->zoomOut(); }},
        {&MainWindow::m_fitAction, "fitAction", tr("&Fit to Window"), QKeySequence(Qt::CTRL | Qt::Key_0), {}, {},
         "zoom-fit-best", QStyle::SP_TitleBarMaxButton, false, [this] { m_canvas->fitToWindow(); }},
        {&MainWindow::m_actualSizeAction, "actualSizeAction", tr("&Actual Size (100%)"), QKeySequence(Qt::CTRL | Qt::Key_1),
         {}, {}, "zoom-original", QStyle::SP_TitleBarNormalButton, false, [this] { m_canvas->actualSize(); }},
        // The workflow: step 1 to 4
        {&MainWindow::m_segmentAction, "segmentAction", tr("&Segment"), QKeySequence(Qt::Key_F5),
         tr("Cut the object your brush strokes mark out of the photo: it becomes the container"),
         tr("Segment the photo with the chosen method (F5)"), nullptr, QStyle::SP_CustomBase, false,
         [this] { segment(); }, {}, QAction::NoRole, segmentable},
        {&MainWindow::m_autoPlaceAction, "autoPlaceAction", tr("Auto &Place"), {},
         tr("Spread the letters over the container in reading order"), {}, nullptr, QStyle::SP_CustomBase, false,
         [this] { autoPlaceLetters(); }, {}, QAction::NoRole, subdivider},
        {&MainWindow::m_stepAction, "subdivideStepAction", tr("S&tep"), QKeySequence(Qt::Key_F6),
         tr("Subdivide the container with one relaxation step"), tr("Subdivide with one relaxation step (F6)"),
         nullptr, QStyle::SP_CustomBase, false, [this] { subdivideStep(); }, {}, QAction::NoRole, subdivider},
        {&MainWindow::m_runAction, "subdivideRunAction", tr("&Run"), QKeySequence(Qt::SHIFT | Qt::Key_F6),
         tr("Subdivide, relaxing until the letters settle"),
         tr("Subdivide, relaxing until the letters settle (Shift+F6)"), nullptr, QStyle::SP_CustomBase, false,
         [this] { subdivideRun(); }, {}, QAction::NoRole, subdivider},
        {&MainWindow::m_matchAction, "warpMatchAction", tr("&Warp && Match"), QKeySequence(Qt::Key_F7),
         tr("Warp and match the selected letters, or all when none is selected"),
         tr("Warp and match the selected letters, or all (F7)"), nullptr, QStyle::SP_CustomBase, false,
         [this] { warpAndMatch(); }, tr("Warp && Match"), QAction::NoRole, matching},
        // The tools (one checked at a time)
        {&MainWindow::m_moveToolAction, "moveToolAction", tr("&Move Letters"), QKeySequence(Qt::Key_V),
         tr("Drag letters to move them; Ctrl+wheel scales, Ctrl+Shift+wheel turns"),
         tr("Move, scale and turn letters (V)"), nullptr, QStyle::SP_CustomBase, true, {}, tr("Move")},
        {&MainWindow::m_objectBrushAction, "objectBrushAction", tr("&Object Brush"), QKeySequence(Qt::Key_F),
         tr("Paint over the object to extract (red strokes)"), tr("Mark the object on the photo (F)"), nullptr,
         QStyle::SP_CustomBase, true},
        {&MainWindow::m_backgroundBrushAction, "backgroundBrushAction", tr("&Background Brush"), QKeySequence(Qt::Key_B),
         tr("Paint over the background around the object (blue strokes)"), tr("Mark the background on the photo (B)"),
         nullptr, QStyle::SP_CustomBase, true},
        {&MainWindow::m_nodeAction, "editNodesAction", tr("Edit &Nodes"), QKeySequence(Qt::Key_N),
         tr("Click a glyph or a subregion, then drag its nodes; double-click its outline "
            "to add a node, Delete removes one, S makes it smooth or a corner; editing a "
            "subregion re-matches its letter"),
         tr("Edit the nodes of subregions and glyphs (N)"), nullptr, QStyle::SP_CustomBase, true, {}, tr("Nodes")},
        {&MainWindow::m_clusterLassoAction, "clusterLassoAction", tr("&Cluster Lasso"), QKeySequence(Qt::Key_C),
         tr("Draw round an area one letter must take whole (a forced cluster)"),
         tr("Force an area into one letter's subregion (C)"), nullptr, QStyle::SP_CustomBase, true, {}, tr("Cluster")},
        {&MainWindow::m_exclusionLassoAction, "exclusionLassoAction", tr("E&xclusion Lasso"), QKeySequence(Qt::Key_X),
         tr("Draw round an area no letter may enter; it is drawn solid from the container"),
         tr("Keep letters out of an area (X)"), nullptr, QStyle::SP_CustomBase, true, {}, tr("Exclude")},
        {&MainWindow::m_wordRegionLassoAction, "wordRegionLassoAction", tr("&Word Region Lasso"), QKeySequence(Qt::Key_W),
         tr("Draw round the letters of one or more words: they are packed in that part of the figure, and only they"),
         tr("Give words a part of the figure of their own (W)"), nullptr, QStyle::SP_CustomBase, true, {}, tr("Words")},
        {&MainWindow::m_guideCurveAction, "guideCurveAction", tr("&Guide Curve"), QKeySequence(Qt::Key_G),
         tr("Drag across a glyph along the direction its strokes should follow (Streamlines style)"),
         tr("Steer the strokes of a glyph's style (G)"), nullptr, QStyle::SP_CustomBase, true, {}, tr("Guide")},
        // Help
        {&MainWindow::m_userGuideAction, "userGuideAction", tr("&User Guide"), QKeySequence::HelpContents,
         tr("The user guide, with the steps, the tools and what each setting does"), {}, nullptr,
         QStyle::SP_CustomBase, false, [this] { showUserGuide(); }},
        {&MainWindow::m_aboutPluginsAction, "aboutPluginsAction", tr("About &Plugins…"), {}, {}, {}, nullptr,
         QStyle::SP_CustomBase, false, [this] { showAboutPlugins(); }},
        {&MainWindow::m_aboutAction, "aboutAction", tr("&About Callipack"), {}, {}, {}, "help-about",
         QStyle::SP_MessageBoxInformation, false, [this] { showAbout(); }, {}, QAction::AboutRole},
    };
    const QStyle *s = style();
    for (const ActionSpec &spec : table) {
        auto *action = new QAction(spec.text, this);
        action->setObjectName(QLatin1String(spec.name));
        if (spec.icon)
            action->setIcon(QIcon::fromTheme(QString::fromLatin1(spec.icon), s->standardIcon(spec.fallback)));
        action->setShortcut(spec.shortcut);
        if (!spec.statusTip.isEmpty())
            action->setStatusTip(spec.statusTip);
        if (!spec.toolTip.isEmpty())
            action->setToolTip(spec.toolTip);
        if (!spec.iconText.isEmpty())
            action->setIconText(spec.iconText);
        action->setCheckable(spec.checkable);
        action->setMenuRole(spec.role);
        if (spec.handler)
            connect(action, &QAction::triggered, this, [handler = spec.handler] { handler(); });
        this->*spec.member = action;
        if (spec.enabledWhen)
            m_enabledWhen.emplace_back(action, spec.enabledWhen);
    }

    // Undo and redo come from the stack, which keeps their text and state.
    QUndoStack *stack = &m_document->undoStack();
    m_undoAction = stack->createUndoAction(this, tr("&Undo"));
    m_undoAction->setIcon(QIcon::fromTheme(QStringLiteral("edit-undo"), s->standardIcon(QStyle::SP_ArrowBack)));
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_redoAction = stack->createRedoAction(this, tr("&Redo"));
    m_redoAction->setIcon(QIcon::fromTheme(QStringLiteral("edit-redo"), s->standardIcon(QStyle::SP_ArrowForward)));
    m_redoAction->setShortcut(QKeySequence::Redo);

    // View › Layers, top first as the Layers dock lists them; both follow the scene.
    for (const CanvasScene::Layer layer : CanvasScene::layersTopFirst()) {
        auto *action = new QAction(CanvasScene::layerName(layer), this);
        action->setCheckable(true);
        action->setChecked(m_scene->isLayerVisible(layer));
        connect(action, &QAction::toggled, this, [this, layer](bool on) { m_scene->setLayerVisible(layer, on); });
        connect(m_scene, &CanvasScene::layerStateChanged, action, [this, action, layer](CanvasScene::Layer changed) {
            if (changed == layer)
                action->setChecked(m_scene->isLayerVisible(layer));
        });
        m_layerActions.append(action);
    }

    // The tools: one at a time, the move tool first.
    auto *tools = new QActionGroup(this);
    for (QAction *a : {m_moveToolAction, m_objectBrushAction, m_backgroundBrushAction, m_nodeAction,
                       m_clusterLassoAction, m_exclusionLassoAction, m_wordRegionLassoAction, m_guideCurveAction})
        tools->addAction(a);
    m_moveToolAction->setChecked(true);
    connect(tools, &QActionGroup::triggered, this, &MainWindow::useTool);

    // Stages › Re-run on Setting Changes: remembered, and a change runs again after a pause.
    m_rerunAction = new QAction(tr("Re-run on Setting &Changes"), this);
    m_rerunAction->setObjectName(QStringLiteral("rerunAction"));
    m_rerunAction->setStatusTip(tr("A change in Stage Settings runs again what it makes out of date: "
                                   "the subdivision and the matching, or the matching"));
    m_rerunAction->setCheckable(true);
    m_rerunAction->setChecked(QSettings().value(QStringLiteral("stages/rerunOnChange"), true).toBool());
    connect(m_rerunAction, &QAction::toggled, this,
            [](bool on) { QSettings().setValue(QStringLiteral("stages/rerunOnChange"), on); });
    m_rerunTimer = new QTimer(this);
    m_rerunTimer->setSingleShot(true);
    m_rerunTimer->setInterval(600);
    connect(m_rerunTimer, &QTimer::timeout, this, &MainWindow::rerunInvalidated);
}

void MainWindow::useTool(QAction *action)
{
    m_canvas->setTool(nullptr);
    if (action != m_nodeAction)
        m_nodeTool->clearSelection();
    CanvasTool *tool = m_moveTool.get();
    if (action == m_nodeAction)
        tool = m_nodeTool.get();
    else if (action != m_moveToolAction) {
        using Mode = CurveTool::Mode;
        m_curveTool->setMode(action == m_objectBrushAction       ? Mode::ForegroundStroke
                             : action == m_backgroundBrushAction ? Mode::BackgroundStroke
                             : action == m_clusterLassoAction    ? Mode::ForcedClusterLasso
                             : action == m_exclusionLassoAction  ? Mode::ExclusionLasso
                             : action == m_wordRegionLassoAction ? Mode::WordRegionLasso
                                                                 : Mode::GuideCurve);
        tool = m_curveTool.get();
    }
    m_canvas->setTool(tool);
    // A tool on a hidden layer would seem to do nothing (issue 18): its layer is shown.
    using Layer = CanvasScene::Layer;
    QVector<Layer> needed;
    if (action == m_objectBrushAction || action == m_backgroundBrushAction)
        needed = {Layer::Strokes};
    else if (action == m_clusterLassoAction || action == m_exclusionLassoAction || action == m_wordRegionLassoAction)
        needed = {Layer::Constraints};
    else if (action == m_guideCurveAction)
        needed = {Layer::Guides};
    else if (action == m_nodeAction)
        needed = {Layer::Subregions, Layer::Glyphs};
    else if (action == m_moveToolAction)
        needed = {Layer::Letters};
    QStringList shown;
    for (Layer layer : std::as_const(needed))
        if (!m_scene->isLayerVisible(layer)) {
            m_scene->setLayerVisible(layer, true);
            shown << QString(CanvasScene::layerName(layer)).remove(QLatin1Char('&'));
        }
    statusBar()->showMessage(shown.isEmpty()      ? action->statusTip()
                             : shown.size() == 1 ? tr("%1 (the %2 layer was hidden: shown)").arg(action->statusTip(), shown.first())
                                                 : tr("%1 (the %2 layers were hidden: shown)").arg(action->statusTip(), shown.join(tr(" and "))));
}

} // namespace callipack::app
