// SPDX-License-Identifier: GPL-3.0-or-later
#include "main_window.h"
#include "main_window_common.h"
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

using namespace window;

namespace {

} // namespace


namespace {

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

void MainWindow::updateWordEdit()
{
    if (m_wordEdit && !m_wordEdit->hasFocus())
        m_wordEdit->setText(m_document->project().text().replace(QLatin1Char('\n'), QStringLiteral(" \u21B5 ")));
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

void MainWindow::setHandEditPrompt(HandEditPrompt prompt)
{
    m_handEditPrompt = std::move(prompt);
}

void MainWindow::setLockedGlyphsPrompt(LockedGlyphsPrompt prompt)
{
    m_lockedGlyphsPrompt = std::move(prompt);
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
