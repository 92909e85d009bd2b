// SPDX-License-Identifier: GPL-3.0-or-later
#include "main_window.h"
#include "main_window_common.h"
#include "document_lifecycle.h"
#include "dialogs/message_bar.h"

#include "jobs/legibility_watcher.h"
#include "docks/letters_widget.h"
#include "tools/node_edit_tool.h"

#include "canvas/canvas_scene.h"
#include "canvas/canvas_view.h"
#include "tools/curve_tool.h"
#include "canvas/letter_item.h"
#include "tools/move_letter_tool.h"
#include "dialogs/preferences_dialog.h"
#include "jobs/stage_jobs.h"
#include "docks/stage_settings_widget.h"
#include "docks/style_widget.h"

#include <callipack/commands/project_commands.h>
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/model/document.h>
#include <callipack/plugins/plugin_probe.h>
#include <callipack/plugins/plugin_registry.h>

#include <QAction>
#include <QCloseEvent>
#include <QDeadlineTimer>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace callipack::app {

using namespace window;

namespace {
struct PluginProbe {
    QString program;
    QStringList arguments;
};
PluginProbe &pluginProbe()
{
    static PluginProbe probe;
    return probe;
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
    // A plugin that kills the editor while loading is disabled at the next start (issue 19),
    // and with a probe (the editor's own process, main.cpp) it is found in a child first.
    if (const QString guard = pluginCrashGuardFile(); !guard.isEmpty())
        m_registry->setCrashGuard(guard);
    if (!pluginProbe().program.isEmpty()) {
        m_registry->setDeferredLoading(true);
        m_registry->discover();
        plugins::probeInChildren(*m_registry, pluginProbe().program, pluginProbe().arguments,
                                 pluginCrashGuardFile() + QStringLiteral(".probed"));
        m_registry->loadAll(); // the menus and About Plugins list every plugin
    } else {
        m_registry->discover();
    }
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
    // The Letters dock (its candidates, its correspondence plot) follows the path picked.
    m_nodeTool->setPickedLetter([this](int letter) {
        if (m_letters)
            m_letters->setCurrentLetter(letter);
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
    disconnect(m_document.get(), nullptr, this, nullptr); // stateChanged as the stack dies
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
    updateActionStates(); // Revert's rule: a saved file with changes since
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

void MainWindow::setPluginProbe(const QString &program, const QStringList &arguments)
{
    pluginProbe() = {program, arguments};
}

QString MainWindow::pluginCrashGuardFile()
{
    const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return data.isEmpty() ? QString() : data + QStringLiteral("/plugin-loading");
}

bool MainWindow::finishWorkers(int milliseconds, QString *who)
{
    const QDeadlineTimer until(milliseconds);
    if (!m_runner->cancelAndWait(int(std::max<qint64>(0, until.remainingTime())))) {
        if (who)
            *who = tr("a stage plugin");
        return false;
    }
    if (!m_scene->stopStyles(int(std::max<qint64>(0, until.remainingTime())))) {
        if (who)
            *who = tr("a style plugin");
        return false;
    }
    return true;
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (m_exporting) { // its progress dialog offers Cancel; the worker uses this window's plugins
        event->ignore();
        return;
    }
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

void MainWindow::updateWordEdit()
{
    if (m_wordEdit && !m_wordEdit->hasFocus()) {
        m_wordEdit->setText(m_document->project().text().replace(QLatin1Char('\n'), QStringLiteral(" \u21B5 ")));
        // From its start: setText leaves the cursor at the end, and a text longer than the field
        // showed only its last words ("walk on home" of a three-line poem).
        m_wordEdit->setCursorPosition(0);
    }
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
        if (!m_glyphs->familyFor(project.typefaces(), geometry::glyphTextOf(letters, i), &message))
            error = message;
    }
    if (!error.isEmpty()) {
        reportError(tr("Cannot Set the Text"), error);
        updateWordEdit();
        return false;
    }
    m_document->undoStack().push(new commands::SetTextCommand(&m_document->project(), letters));
    m_messageBar->retire(tr("Cannot Set the Text"));
    statusBar()->showMessage(tr("Now place the letters: drag them, or Auto Place"), kStatusMessageTimeout);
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

} // namespace callipack::app
