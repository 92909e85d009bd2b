// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <callipack/model/project.h>

#include <QMessageBox>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>

#include <functional>

class QMenu;
class QTimer;
class QWidget;

namespace callipack::model { class Document; }

namespace callipack::app {

/// A window's document from start to close (issue 17): New, Open, Open Recent, Save and Save As,
/// Revert, the question about unsaved changes, autosave, and recovery after a window that did
/// not close normally. It owns the files and the questions; the window shows what it says
/// (replaced(), status(), titleChanged()) and gives it what only the window knows (the layers'
/// state saved with a document, the template of a new one, how errors are shown).
class DocumentLifecycle : public QObject
{
    Q_OBJECT
public:
    /// Asked when unsaved changes would be lost; answers Save, Discard or Cancel.
    /// `documentName` is what the title shows ("Untitled" or the file's base name).
    using UnsavedChangesPrompt =
        std::function<QMessageBox::StandardButton(QWidget *parent, const QString &documentName)>;
    /// What the lifecycle needs of its window.
    struct Host {
        QWidget *window = nullptr;                                            ///< dialogs' parent
        std::function<void(const QString &title, const QString &message)> report; ///< a failure
        std::function<void()> storeView;           ///< the layers' state into the project
        std::function<model::ProjectData()> newTemplate; ///< what New starts with
    };

    DocumentLifecycle(model::Document *document, Host host, QObject *parent = nullptr);
    ~DocumentLifecycle() override;

    /// "Untitled" for a new document, else the file's base name.
    QString documentName() const;
    /// True when it is fine to drop the document (saved, discarded or unmodified).
    bool maybeSave();
    /// File › New: asks about unsaved changes, then starts an empty document. False if cancelled.
    bool newFile();
    /// File › Open…: asks about unsaved changes, picks a file with a dialog, opens it.
    void open();
    /// Opens a project file after asking about unsaved changes; false when cancelled or when
    /// loading failed (reported; the document is left as it was).
    bool openFile(const QString &fileName);
    /// Opens a project file without asking.
    bool loadFile(const QString &fileName);
    /// File › Save: to the document's file, or Save As. False on failure or cancel.
    bool save();
    /// File › Save As…: picks a file with a dialog and saves there. False on failure or cancel.
    bool saveAs();
    /// Saves the document to a file, which becomes its file. False on failure (reported).
    bool saveTo(const QString &fileName);
    /// File › Revert: reloads the document's file, dropping the unsaved changes (no question).
    bool revertToSaved();
    /// The window is closing: true when it may (asked), and then the autosave goes.
    bool close();

    /// The file name Save As and Export suggest, without folder or suffix: the document's own,
    /// else the image's it was started from (setStartedFrom), else the text's first word, else
    /// "Untitled".
    QString suggestedBaseName() const;
    /// The base name of the image a new document was started from (empty: none).
    void setStartedFrom(const QString &baseName) { m_startedFrom = baseName; }
    /// Where file dialogs open: the document's folder, else the last one used, else Documents.
    QString dialogDirectory() const;
    /// Remembers a file's folder for the next dialog.
    static void rememberDirectory(const QString &fileName);

    /// File › Open Recent: the remembered project files, most recent first (at most 8).
    QStringList recentFiles() const;
    void addRecentFile(const QString &fileName);
    /// The menu that lists them (rebuilt whenever they change).
    void setRecentMenu(QMenu *menu);

    /// Autosave: every `seconds` (0: off) a modified document is written atomically to
    /// autosaveFile() in the per-user data folder, with the file it belongs to; saving,
    /// reverting, New, Open and a normal close remove it.
    void setAutosaveInterval(int seconds);
    int autosaveInterval() const;
    /// Writes the autosave now if the document is modified. False when nothing was written.
    bool autosaveNow();
    void removeAutosave();
    QString autosaveFile() const { return m_autosaveFile; }
    /// Autosaves left behind by windows that did not close normally (a crash, a kill), newest
    /// first; those of other running processes are not listed.
    static QStringList orphanedAutosaves();
    /// Whether the process `pid` (as an autosave's name carries it) is a running editor: this
    /// one, or a live process of the same program — not a zombie, not another program that was
    /// given the number since.
    static bool isRunningEditor(const QString &pid);
    /// Opens an orphaned autosave as unsaved work (one undo entry "Recover unsaved changes" over
    /// the file it belongs to, if any); the autosave is then removed.
    bool recoverAutosave(const QString &autosave);
    /// Asks (through the recovery prompt) about each orphaned autosave: recover it or drop it.
    void offerRecovery();

    /// Replaces the unsaved-changes question (default: a QMessageBox).
    void setUnsavedChangesPrompt(UnsavedChangesPrompt prompt);
    /// Replaces the recovery question (default: a QMessageBox): true to recover.
    void setRecoveryPrompt(std::function<bool(QWidget *parent, const QString &description)> prompt);

Q_SIGNALS:
    /// Another document is in the window (New, Open, Revert, Recover): the history's first
    /// entry is `historyLabel` (null: as it was); `fit`: show it whole.
    void replaced(const QString &historyLabel, bool fit);
    /// Something for the status bar.
    void status(const QString &message);
    /// The document's name or file changed.
    void titleChanged();

private:
    void rebuildRecentMenu();

    model::Document *m_document;
    Host m_host;
    UnsavedChangesPrompt m_prompt;
    std::function<bool(QWidget *, const QString &)> m_recoveryPrompt;
    QPointer<QMenu> m_recentMenu;
    QTimer *m_autosaveTimer = nullptr;
    QString m_autosaveFile;
    QString m_startedFrom;
};

} // namespace callipack::app
