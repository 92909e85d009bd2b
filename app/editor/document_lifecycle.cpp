// SPDX-License-Identifier: GPL-3.0-or-later
#include "document_lifecycle.h"

#include <callipack/commands/project_commands.h>
#include <callipack/io/image_io.h>
#include <callipack/io/project_file.h>
#include <callipack/model/document.h>

#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoStack>

namespace callipack::app {

namespace {

constexpr const char *kProjectSuffix = "callipack";

QString autosaveDirectory()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave");
}

// autosave-<pid>-<n>.callipack, with <same>.origin holding the file it belongs to (may be empty).
QString originOf(const QString &autosave)
{
    QFile file(autosave + QStringLiteral(".origin"));
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

QString projectFilter()
{
    return DocumentLifecycle::tr("Callipack projects (*.callipack)") + QStringLiteral(";;")
        + DocumentLifecycle::tr("All files (*)");
}

// A plain type name in the signature: lupdate files the tr() calls below under this class's
// context only then (a qualified QMessageBox::StandardButton misleads it).
using StandardButton = QMessageBox::StandardButton;

StandardButton askAboutUnsavedChanges(QWidget *parent, const QString &documentName)
{
    QMessageBox box(QMessageBox::Warning, DocumentLifecycle::tr("Unsaved Changes"),
                    DocumentLifecycle::tr("The document “%1” has unsaved changes.").arg(documentName),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, parent);
    box.setInformativeText(DocumentLifecycle::tr("Do you want to save your changes?"));
    box.setDefaultButton(QMessageBox::Save);
    box.setObjectName(QStringLiteral("unsavedChangesBox"));
    return static_cast<StandardButton>(box.exec());
}

} // namespace

DocumentLifecycle::DocumentLifecycle(model::Document *document, Host host, QObject *parent)
    : QObject(parent), m_document(document), m_host(std::move(host)), m_prompt(askAboutUnsavedChanges)
{
    static int windows = 0;
    m_autosaveFile = autosaveDirectory()
        + QStringLiteral("/autosave-%1-%2.callipack").arg(QCoreApplication::applicationPid()).arg(++windows);
    m_autosaveTimer = new QTimer(this);
    connect(m_autosaveTimer, &QTimer::timeout, this, &DocumentLifecycle::autosaveNow);
    setAutosaveInterval(QSettings().value(QStringLiteral("autosave/intervalSeconds"), 120).toInt());
    // A document back at its saved state needs no autosave.
    connect(&m_document->undoStack(), &QUndoStack::cleanChanged, this, [this](bool clean) {
        if (clean)
            removeAutosave();
    });
}

DocumentLifecycle::~DocumentLifecycle() = default;

bool DocumentLifecycle::close()
{
    if (!maybeSave())
        return false;
    removeAutosave(); // a normal close: saved or discarded on purpose
    return true;
}

void DocumentLifecycle::setRecentMenu(QMenu *menu)
{
    m_recentMenu = menu;
    rebuildRecentMenu();
}

QString DocumentLifecycle::documentName() const
{
    const QString fileName = m_document->fileName();
    return fileName.isEmpty() ? tr("Untitled") : QFileInfo(fileName).completeBaseName();
}

bool DocumentLifecycle::maybeSave()
{
    if (!m_document->isModified())
        return true;
    switch (m_prompt(m_host.window, documentName())) {
    case QMessageBox::Save:
        return save();
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

bool DocumentLifecycle::newFile()
{
    if (!maybeSave())
        return false;
    m_document->clear(m_host.newTemplate ? m_host.newTemplate() : model::ProjectData());
    removeAutosave();
    m_startedFrom.clear();
    Q_EMIT replaced(tr("<New document>"), true);
    Q_EMIT titleChanged();
    Q_EMIT status(tr("New project"));
    return true;
}

void DocumentLifecycle::open()
{
    if (!maybeSave()) // asked once, before the dialog
        return;
    const QString fileName = QFileDialog::getOpenFileName(m_host.window, tr("Open Project"),
                                                          dialogDirectory(), projectFilter());
    if (fileName.isEmpty())
        return;
    loadFile(fileName);
}

bool DocumentLifecycle::openFile(const QString &fileName)
{
    return maybeSave() && loadFile(fileName);
}

bool DocumentLifecycle::loadFile(const QString &fileName)
{
    QString error;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const bool ok = m_document->load(fileName, &error);
    QApplication::restoreOverrideCursor();
    if (!ok) {
        m_host.report(tr("Cannot Open Project"),
                    error.isEmpty() ? tr("Cannot open “%1”.").arg(QDir::toNativeSeparators(fileName))
                                    : error);
        return false;
    }
    rememberDirectory(fileName);
    addRecentFile(fileName);
    removeAutosave();
    m_startedFrom.clear();
    Q_EMIT replaced(tr("<Opened %1>").arg(documentName()), true);
    Q_EMIT titleChanged();
    Q_EMIT status(tr("Opened %1").arg(QDir::toNativeSeparators(fileName)));
    return true;
}

bool DocumentLifecycle::save()
{
    if (m_document->fileName().isEmpty())
        return saveAs();
    return saveTo(m_document->fileName());
}

bool DocumentLifecycle::saveAs()
{
    QString suggestion = m_document->fileName();
    if (suggestion.isEmpty())
        suggestion = QDir(dialogDirectory()).filePath(suggestedBaseName() + QLatin1Char('.')
                                                      + QLatin1String(kProjectSuffix));
    QFileDialog dialog(m_host.window, tr("Save Project As"), suggestion, projectFilter());
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setDefaultSuffix(QLatin1String(kProjectSuffix));
    dialog.selectFile(suggestion);
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
        return false;
    return saveTo(dialog.selectedFiles().constFirst());
}

bool DocumentLifecycle::saveTo(const QString &fileName)
{
    QString error;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    // The layers as the designer left them are saved with the document (issue 18).
    if (m_host.storeView)
        m_host.storeView();
    const bool ok = m_document->save(fileName, &error);
    QApplication::restoreOverrideCursor();
    if (!ok) {
        m_host.report(tr("Cannot Save Project"),
                    error.isEmpty() ? tr("Cannot save “%1”.").arg(QDir::toNativeSeparators(fileName))
                                    : error);
        return false;
    }
    rememberDirectory(fileName);
    addRecentFile(fileName);
    Q_EMIT titleChanged();
    Q_EMIT status(tr("Saved %1").arg(QDir::toNativeSeparators(fileName)));
    return true;
}

bool DocumentLifecycle::revertToSaved()
{
    const QString fileName = m_document->fileName();
    if (fileName.isEmpty())
        return false;
    QString error;
    if (!m_document->load(fileName, &error)) {
        m_host.report(tr("Cannot Revert"), error.isEmpty() ? tr("Cannot open “%1”.").arg(QDir::toNativeSeparators(fileName)) : error);
        return false;
    }
    Q_EMIT replaced(tr("<Opened %1>").arg(documentName()), false);
    Q_EMIT titleChanged();
    Q_EMIT status(tr("Reverted to %1").arg(QDir::toNativeSeparators(fileName)));
    return true;
}

QString DocumentLifecycle::suggestedBaseName() const
{
    if (!m_document->fileName().isEmpty())
        return QFileInfo(m_document->fileName()).completeBaseName();
    if (!m_startedFrom.isEmpty())
        return m_startedFrom;
    // The text's first word, as far as it makes a file name anywhere.
    QString word;
    for (const QChar c : m_document->project().text()) {
        if (c.isSpace())
            break;
        if (c.isLetterOrNumber() || c == QLatin1Char('-') || c == QLatin1Char('_'))
            word += c;
    }
    return word.isEmpty() ? tr("Untitled") : word.left(64);
}

QString DocumentLifecycle::dialogDirectory() const
{
    const QString fileName = m_document->fileName();
    if (!fileName.isEmpty())
        return QFileInfo(fileName).absolutePath();
    const QString last = QSettings().value(QStringLiteral("files/lastDirectory")).toString();
    if (!last.isEmpty() && QFileInfo(last).isDir())
        return last;
    return QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
}

void DocumentLifecycle::rememberDirectory(const QString &fileName)
{
    QSettings().setValue(QStringLiteral("files/lastDirectory"), QFileInfo(fileName).absolutePath());
}

QStringList DocumentLifecycle::recentFiles() const
{
    return QSettings().value(QStringLiteral("recentFiles")).toStringList();
}

void DocumentLifecycle::addRecentFile(const QString &fileName)
{
    QStringList files = recentFiles();
    const QString path = QFileInfo(fileName).absoluteFilePath();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > 8)
        files.removeLast();
    QSettings().setValue(QStringLiteral("recentFiles"), files);
    rebuildRecentMenu();
}

void DocumentLifecycle::rebuildRecentMenu()
{
    if (!m_recentMenu)
        return;
    m_recentMenu->clear();
    const QStringList files = recentFiles();
    int shown = 0;
    for (const QString &file : files) {
        if (!QFileInfo::exists(file))
            continue;
        ++shown;
        QAction *action = m_recentMenu->addAction(
            shown < 10 ? QStringLiteral("&%1 %2").arg(shown).arg(QFileInfo(file).fileName()) : QFileInfo(file).fileName());
        action->setToolTip(QDir::toNativeSeparators(file));
        action->setStatusTip(QDir::toNativeSeparators(file));
        connect(action, &QAction::triggered, this, [this, file] { openFile(file); });
    }
    m_recentMenu->addSeparator();
    QAction *clear = m_recentMenu->addAction(tr("&Clear Menu"));
    clear->setEnabled(shown > 0);
    connect(clear, &QAction::triggered, this, [this] {
        QSettings().remove(QStringLiteral("recentFiles"));
        rebuildRecentMenu();
    });
    m_recentMenu->setEnabled(true);
}

void DocumentLifecycle::setAutosaveInterval(int seconds)
{
    if (seconds <= 0) {
        m_autosaveTimer->stop();
        m_autosaveTimer->setInterval(0);
        return;
    }
    m_autosaveTimer->start(seconds * 1000);
}

int DocumentLifecycle::autosaveInterval() const
{
    return m_autosaveTimer->isActive() ? m_autosaveTimer->interval() / 1000 : 0;
}

bool DocumentLifecycle::autosaveNow()
{
    if (!m_document->isModified())
        return false;
    QDir().mkpath(autosaveDirectory());
    QString error;
    if (m_host.storeView)
        m_host.storeView();
    if (!io::saveProject(m_document->project().data(), m_autosaveFile, &error)) {
        Q_EMIT status(tr("Autosave failed: %1").arg(error));
        return false;
    }
    io::writeFileAtomically(m_autosaveFile + QStringLiteral(".origin"), m_document->fileName().toUtf8(), &error);
    return true;
}

void DocumentLifecycle::removeAutosave()
{
    QFile::remove(m_autosaveFile);
    QFile::remove(m_autosaveFile + QStringLiteral(".origin"));
}

bool DocumentLifecycle::isRunningEditor(const QString &pid)
{
    if (pid == QString::number(QCoreApplication::applicationPid()))
        return true;
    bool ok = false;
    if (pid.toLongLong(&ok) <= 0 || !ok)
        return false;
    const QString proc = QStringLiteral("/proc/") + pid;
    // A killed editor whose parent has not yet reaped it is a zombie: its /proc entry stays, but
    // it owns nothing (the state follows the command's closing parenthesis in /proc/<pid>/stat).
    QFile stat(proc + QStringLiteral("/stat"));
    if (!stat.open(QIODevice::ReadOnly))
        return false;
    const QByteArray line = stat.readAll();
    const qsizetype close = line.lastIndexOf(')');
    if (close < 0 || close + 2 >= line.size())
        return false;
    const char state = line[close + 2];
    if (state == 'Z' || state == 'X' || state == 'x')
        return false;
    // … and a process that took the dead editor's number is some other program.
    QString exe = QFileInfo(proc + QStringLiteral("/exe")).symLinkTarget();
    if (exe.endsWith(QStringLiteral(" (deleted)"))) // the editor rebuilt or upgraded while it runs
        exe.chop(10);
    return !exe.isEmpty() && QFileInfo(exe).fileName() == QFileInfo(QCoreApplication::applicationFilePath()).fileName();
}

QStringList DocumentLifecycle::orphanedAutosaves()
{
    QDir dir(autosaveDirectory());
    QFileInfoList files = dir.entryInfoList({QStringLiteral("autosave-*.callipack")}, QDir::Files, QDir::Time);
    QStringList out;
    for (const QFileInfo &info : files) {
        // A running editor (another window of this one included) owns its file; a dead one's,
        // a zombie's or one whose number another program now has, is left for recovery.
        if (isRunningEditor(info.fileName().section(QLatin1Char('-'), 1, 1)))
            continue;
        out << info.absoluteFilePath();
    }
    return out;
}

bool DocumentLifecycle::recoverAutosave(const QString &autosave)
{
    QString error;
    const std::optional<model::ProjectData> recovered = io::loadProject(autosave, &error);
    if (!recovered) {
        m_host.report(tr("Cannot Recover"), error);
        return false;
    }
    const QString origin = originOf(autosave);
    if (!origin.isEmpty() && QFileInfo::exists(origin) && m_document->load(origin, &error)) {
        Q_EMIT replaced(tr("<Opened %1>").arg(documentName()), false);
        addRecentFile(origin);
    } else {
        m_document->clear();
        Q_EMIT replaced(tr("<New document>"), false);
    }
    m_document->undoStack().push(new commands::StageRunCommand(&m_document->project(), tr("Recover unsaved changes"),
                                                               model::Project::Part::All, *recovered));
    QFile::remove(autosave);
    QFile::remove(autosave + QStringLiteral(".origin"));
    Q_EMIT titleChanged();
    Q_EMIT replaced(QString(), true); // the recovered state, shown whole
    Q_EMIT status(tr("Recovered unsaved changes"));
    autosaveNow(); // under this window's name now
    return true;
}

void DocumentLifecycle::offerRecovery()
{
    for (const QString &autosave : orphanedAutosaves()) {
        const QString origin = originOf(autosave);
        const QString description = tr("Callipack did not close normally. Unsaved changes to %1 from %2 were kept.")
                                        .arg(origin.isEmpty() ? tr("an untitled project") : QDir::toNativeSeparators(origin),
                                             QLocale().toString(QFileInfo(autosave).lastModified(), QLocale::ShortFormat));
        // Recovering opens the project the changes belong to: said when another is open (the
        // editor started with a file), so that it does not come as a surprise.
        const QString open = m_document->fileName();
        const QString said = !open.isEmpty() && QFileInfo(open) != QFileInfo(origin)
            ? description + QLatin1Char(' ') + tr("Recovering them opens that project in place of %1.").arg(QDir::toNativeSeparators(open))
            : description;
        bool recover = false;
        if (m_recoveryPrompt) {
            recover = m_recoveryPrompt(m_host.window, said);
        } else {
            QMessageBox box(QMessageBox::Question, tr("Recover Unsaved Changes"), said, QMessageBox::NoButton, m_host.window);
            QPushButton *recoverButton = box.addButton(tr("Recover"), QMessageBox::AcceptRole);
            box.addButton(tr("Discard Them"), QMessageBox::DestructiveRole);
            box.setDefaultButton(recoverButton);
            box.exec();
            recover = box.clickedButton() == recoverButton;
        }
        if (recover) {
            recoverAutosave(autosave);
            return; // one document per window
        }
        QFile::remove(autosave);
        QFile::remove(autosave + QStringLiteral(".origin"));
    }
}

void DocumentLifecycle::setUnsavedChangesPrompt(UnsavedChangesPrompt prompt)
{
    m_prompt = prompt ? std::move(prompt) : UnsavedChangesPrompt(askAboutUnsavedChanges);
}

void DocumentLifecycle::setRecoveryPrompt(std::function<bool(QWidget *, const QString &)> prompt)
{
    m_recoveryPrompt = std::move(prompt);
}

} // namespace callipack::app
