// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QMainWindow>
#include <QMessageBox>

#include <functional>
#include <memory>

class QAction;
class QDockWidget;
class QLabel;
class QUndoView;

namespace callipack::model { class Document; }
namespace callipack::plugins { class PluginRegistry; }
namespace callipack::geometry { class GlyphProvider; }

namespace callipack::app {

class CanvasScene;
class CanvasView;
class MoveLetterTool;

/// The editor's main window: one document, its canvas, the history dock, menus and status bar.
/// Every path that would drop unsaved changes (New, Open, closing) asks first; file errors are
/// reported in a message box. Both go through replaceable hooks so tests need no modal dialog.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    /// Asked when unsaved changes would be lost; answers Save, Discard or Cancel.
    /// `documentName` is what the title shows ("Untitled" or the file's base name).
    using UnsavedChangesPrompt =
        std::function<QMessageBox::StandardButton(QWidget *parent, const QString &documentName)>;
    /// Shows a failure to the user.
    using ErrorReporter =
        std::function<void(QWidget *parent, const QString &title, const QString &message)>;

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

    /// Replaces the unsaved-changes question (default: a QMessageBox).
    void setUnsavedChangesPrompt(UnsavedChangesPrompt prompt);
    /// Replaces the error display (default: a warning QMessageBox).
    void setErrorReporter(ErrorReporter reporter);

    /// Opens a project file, after asking about unsaved changes. False when cancelled or when
    /// loading failed (reported; the document is left as it was).
    bool openFile(const QString &fileName);
    /// Saves the document to a file, which becomes its file. False on failure (reported).
    bool saveTo(const QString &fileName);

    /// "Untitled" for a new document, else the file's base name.
    QString documentName() const;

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
    /// Help › About Callipack.
    void showAbout();
    /// Help › About Plugins: the plugins found, with status and errors.
    void showAboutPlugins();

protected:
    void closeEvent(QCloseEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void createActions();
    void createMenus();
    void createDocks();
    void createStatusBar();
    /// True when it is fine to drop the document (saved, discarded or unmodified).
    bool maybeSave();
    void updateTitle();
    void updateZoomLabel(double zoom);
    void showCursorPosition(const QPointF &scenePos);
    void reportError(const QString &title, const QString &message);
    QString dialogDirectory() const;
    void rememberDirectory(const QString &fileName);

    std::unique_ptr<plugins::PluginRegistry> m_registry;
    std::unique_ptr<geometry::GlyphProvider> m_glyphs;
    std::unique_ptr<model::Document> m_document;
    std::unique_ptr<MoveLetterTool> m_moveTool;

    CanvasScene *m_scene = nullptr;
    CanvasView *m_canvas = nullptr;
    QDockWidget *m_historyDock = nullptr;
    QUndoView *m_historyView = nullptr;
    QLabel *m_zoomLabel = nullptr;
    QLabel *m_positionLabel = nullptr;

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
    QList<QAction *> m_layerActions;

    UnsavedChangesPrompt m_prompt;
    ErrorReporter m_errorReporter;
    bool m_firstShow = true;
};

} // namespace callipack::app
