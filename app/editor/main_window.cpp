// SPDX-License-Identifier: GPL-3.0-or-later
#include "main_window.h"

#include "canvas_scene.h"
#include "canvas_view.h"
#include "move_letter_tool.h"
#include "plugins_dialog.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/model/document.h>
#include <callipack/plugins/plugin_registry.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>

#include <cmath>

namespace callipack::app {

namespace {

constexpr const char *kProjectSuffix = "callipack";
constexpr int kStatusMessageTimeout = 4000;

QString projectFilter()
{
    return MainWindow::tr("Callipack projects (*.callipack)") + QStringLiteral(";;")
        + MainWindow::tr("All files (*)");
}

QIcon themeIcon(const char *name, QStyle::StandardPixmap fallback, const QStyle *style)
{
    return QIcon::fromTheme(QString::fromLatin1(name), style->standardIcon(fallback));
}

QMessageBox::StandardButton askAboutUnsavedChanges(QWidget *parent, const QString &documentName)
{
    QMessageBox box(QMessageBox::Warning, MainWindow::tr("Unsaved Changes"),
                    MainWindow::tr("The document “%1” has unsaved changes.").arg(documentName),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, parent);
    box.setInformativeText(MainWindow::tr("Do you want to save your changes?"));
    box.setDefaultButton(QMessageBox::Save);
    box.setObjectName(QStringLiteral("unsavedChangesBox"));
    return static_cast<QMessageBox::StandardButton>(box.exec());
}

void showErrorBox(QWidget *parent, const QString &title, const QString &message)
{
    QMessageBox::warning(parent, title, message);
}

} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent),
      m_registry(std::make_unique<plugins::PluginRegistry>()),
      m_glyphs(std::make_unique<geometry::GlyphProvider>()),
      m_document(std::make_unique<model::Document>()),
      m_prompt(askAboutUnsavedChanges),
      m_errorReporter(showErrorBox)
{
    setObjectName(QStringLiteral("mainWindow"));
    m_registry->discover();

    m_scene = new CanvasScene(m_glyphs.get(), this);
    m_scene->setObjectName(QStringLiteral("canvasScene"));
    m_canvas = new CanvasView(m_scene, this);
    setCentralWidget(m_canvas);
    m_moveTool = std::make_unique<MoveLetterTool>(&m_document->project(), &m_document->undoStack(),
                                                  m_scene);
    m_canvas->setTool(m_moveTool.get());
    m_scene->setProject(&m_document->project());

    createActions();
    createDocks();
    createMenus();
    createStatusBar();

    connect(m_document.get(), &model::Document::stateChanged, this, &MainWindow::updateTitle);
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
    // The canvas and the history view are child widgets, deleted after the members: detach
    // them from the document first.
    m_canvas->setTool(nullptr);
    m_scene->setProject(nullptr);
    m_historyView->setStack(nullptr);
}

void MainWindow::createActions()
{
    const QStyle *s = style();
    m_newAction = new QAction(themeIcon("document-new", QStyle::SP_FileIcon, s), tr("&New"), this);
    m_newAction->setShortcut(QKeySequence::New);
    m_newAction->setStatusTip(tr("Start a new project"));
    connect(m_newAction, &QAction::triggered, this, &MainWindow::newFile);

    m_openAction = new QAction(themeIcon("document-open", QStyle::SP_DialogOpenButton, s),
                               tr("&Open…"), this);
    m_openAction->setShortcut(QKeySequence::Open);
    m_openAction->setStatusTip(tr("Open a project file"));
    connect(m_openAction, &QAction::triggered, this, &MainWindow::open);

    m_saveAction = new QAction(themeIcon("document-save", QStyle::SP_DialogSaveButton, s),
                               tr("&Save"), this);
    m_saveAction->setShortcut(QKeySequence::Save);
    m_saveAction->setStatusTip(tr("Save the project"));
    connect(m_saveAction, &QAction::triggered, this, &MainWindow::save);

    m_saveAsAction = new QAction(themeIcon("document-save-as", QStyle::SP_DialogSaveButton, s),
                                 tr("Save &As…"), this);
    m_saveAsAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    m_saveAsAction->setStatusTip(tr("Save the project under a new name"));
    connect(m_saveAsAction, &QAction::triggered, this, &MainWindow::saveAs);

    m_quitAction = new QAction(themeIcon("application-exit", QStyle::SP_DialogCloseButton, s),
                               tr("&Quit"), this);
    m_quitAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));
    m_quitAction->setMenuRole(QAction::QuitRole);
    m_quitAction->setStatusTip(tr("Quit Callipack"));
    connect(m_quitAction, &QAction::triggered, this, &QWidget::close);

    QUndoStack *stack = &m_document->undoStack();
    m_undoAction = stack->createUndoAction(this, tr("&Undo"));
    m_undoAction->setIcon(themeIcon("edit-undo", QStyle::SP_ArrowBack, s));
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_redoAction = stack->createRedoAction(this, tr("&Redo"));
    m_redoAction->setIcon(themeIcon("edit-redo", QStyle::SP_ArrowForward, s));
    m_redoAction->setShortcut(QKeySequence::Redo);

    m_zoomInAction = new QAction(themeIcon("zoom-in", QStyle::SP_ArrowUp, s), tr("Zoom &In"), this);
    m_zoomInAction->setShortcut(QKeySequence::ZoomIn);
    connect(m_zoomInAction, &QAction::triggered, m_canvas, &CanvasView::zoomIn);
    m_zoomOutAction = new QAction(themeIcon("zoom-out", QStyle::SP_ArrowDown, s), tr("Zoom &Out"),
                                  this);
    m_zoomOutAction->setShortcut(QKeySequence::ZoomOut);
    connect(m_zoomOutAction, &QAction::triggered, m_canvas, &CanvasView::zoomOut);
    m_fitAction = new QAction(themeIcon("zoom-fit-best", QStyle::SP_TitleBarMaxButton, s),
                              tr("&Fit to Window"), this);
    m_fitAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    connect(m_fitAction, &QAction::triggered, m_canvas, &CanvasView::fitToWindow);
    m_actualSizeAction = new QAction(themeIcon("zoom-original", QStyle::SP_TitleBarNormalButton, s),
                                     tr("&Actual Size (100%)"), this);
    m_actualSizeAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
    connect(m_actualSizeAction, &QAction::triggered, m_canvas, &CanvasView::actualSize);

    const std::pair<CanvasScene::Layer, QString> layers[] = {
        {CanvasScene::Layer::Photo, tr("&Photo")},
        {CanvasScene::Layer::Container, tr("&Container")},
        {CanvasScene::Layer::Subregions, tr("&Subregions")},
        {CanvasScene::Layer::Glyphs, tr("&Warped Glyphs")},
        {CanvasScene::Layer::Letters, tr("&Letters")},
    };
    for (const auto &[layer, text] : layers) {
        auto *action = new QAction(text, this);
        action->setCheckable(true);
        action->setChecked(m_scene->isLayerVisible(layer));
        const CanvasScene::Layer l = layer;
        connect(action, &QAction::toggled, this,
                [this, l](bool on) { m_scene->setLayerVisible(l, on); });
        m_layerActions.append(action);
    }

    m_aboutAction = new QAction(themeIcon("help-about", QStyle::SP_MessageBoxInformation, s),
                                tr("&About Callipack"), this);
    m_aboutAction->setMenuRole(QAction::AboutRole);
    connect(m_aboutAction, &QAction::triggered, this, &MainWindow::showAbout);
    m_aboutPluginsAction = new QAction(tr("About &Plugins…"), this);
    connect(m_aboutPluginsAction, &QAction::triggered, this, &MainWindow::showAboutPlugins);
}

void MainWindow::createDocks()
{
    m_historyDock = new QDockWidget(tr("History"), this);
    m_historyDock->setObjectName(QStringLiteral("historyDock"));
    m_historyView = new QUndoView(&m_document->undoStack(), m_historyDock);
    m_historyView->setObjectName(QStringLiteral("historyView"));
    m_historyView->setEmptyLabel(tr("<New document>"));
    m_historyDock->setWidget(m_historyView);
    addDockWidget(Qt::RightDockWidgetArea, m_historyDock);
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(m_newAction);
    file->addAction(m_openAction);
    file->addSeparator();
    file->addAction(m_saveAction);
    file->addAction(m_saveAsAction);
    file->addSeparator();
    file->addAction(m_quitAction);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);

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
    help->addAction(m_aboutAction);
    help->addAction(m_aboutPluginsAction);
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
    statusBar()->addPermanentWidget(m_positionLabel);
    statusBar()->addPermanentWidget(m_zoomLabel);
}

void MainWindow::setUnsavedChangesPrompt(UnsavedChangesPrompt prompt)
{
    m_prompt = prompt ? std::move(prompt) : UnsavedChangesPrompt(askAboutUnsavedChanges);
}

void MainWindow::setErrorReporter(ErrorReporter reporter)
{
    m_errorReporter = reporter ? std::move(reporter) : ErrorReporter(showErrorBox);
}

QString MainWindow::documentName() const
{
    const QString fileName = m_document->fileName();
    return fileName.isEmpty() ? tr("Untitled") : QFileInfo(fileName).completeBaseName();
}

void MainWindow::updateTitle()
{
    // "[*]" becomes "*" while modified; the platform appends the application's display name.
    setWindowTitle(documentName() + QStringLiteral("[*]"));
    setWindowModified(m_document->isModified());
    setWindowFilePath(m_document->fileName());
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
    if (!m_document->isModified())
        return true;
    switch (m_prompt(this, documentName())) {
    case QMessageBox::Save:
        return save();
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

bool MainWindow::newFile()
{
    if (!maybeSave())
        return false;
    m_document->clear();
    m_historyView->setEmptyLabel(tr("<New document>"));
    updateTitle();
    m_canvas->fitToWindow();
    statusBar()->showMessage(tr("New project"), kStatusMessageTimeout);
    return true;
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    const QString fileName = QFileDialog::getOpenFileName(this, tr("Open Project"),
                                                          dialogDirectory(), projectFilter());
    if (fileName.isEmpty())
        return;
    openFile(fileName);
}

bool MainWindow::openFile(const QString &fileName)
{
    if (!maybeSave())
        return false;
    QString error;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const bool ok = m_document->load(fileName, &error);
    QApplication::restoreOverrideCursor();
    if (!ok) {
        reportError(tr("Cannot Open Project"),
                    error.isEmpty() ? tr("Cannot open “%1”.").arg(QDir::toNativeSeparators(fileName))
                                    : error);
        return false;
    }
    rememberDirectory(fileName);
    m_historyView->setEmptyLabel(tr("<Opened %1>").arg(documentName()));
    updateTitle();
    m_canvas->fitToWindow();
    statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(fileName)),
                             kStatusMessageTimeout);
    return true;
}

bool MainWindow::save()
{
    if (m_document->fileName().isEmpty())
        return saveAs();
    return saveTo(m_document->fileName());
}

bool MainWindow::saveAs()
{
    QString suggestion = m_document->fileName();
    if (suggestion.isEmpty())
        suggestion = QDir(dialogDirectory()).filePath(tr("Untitled") + QLatin1Char('.')
                                                      + QLatin1String(kProjectSuffix));
    QFileDialog dialog(this, tr("Save Project As"), suggestion, projectFilter());
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setDefaultSuffix(QLatin1String(kProjectSuffix));
    dialog.selectFile(suggestion);
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
        return false;
    return saveTo(dialog.selectedFiles().constFirst());
}

bool MainWindow::saveTo(const QString &fileName)
{
    QString error;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const bool ok = m_document->save(fileName, &error);
    QApplication::restoreOverrideCursor();
    if (!ok) {
        reportError(tr("Cannot Save Project"),
                    error.isEmpty() ? tr("Cannot save “%1”.").arg(QDir::toNativeSeparators(fileName))
                                    : error);
        return false;
    }
    rememberDirectory(fileName);
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(fileName)),
                             kStatusMessageTimeout);
    return true;
}

QString MainWindow::dialogDirectory() const
{
    const QString fileName = m_document->fileName();
    if (!fileName.isEmpty())
        return QFileInfo(fileName).absolutePath();
    const QString last = QSettings().value(QStringLiteral("files/lastDirectory")).toString();
    if (!last.isEmpty() && QFileInfo(last).isDir())
        return last;
    return QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
}

void MainWindow::rememberDirectory(const QString &fileName)
{
    QSettings().setValue(QStringLiteral("files/lastDirectory"), QFileInfo(fileName).absolutePath());
}

void MainWindow::readSettings()
{
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::writeSettings() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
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

void MainWindow::showAboutPlugins()
{
    PluginsDialog dialog(*m_registry, this);
    dialog.exec();
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (maybeSave())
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

} // namespace callipack::app
