// SPDX-License-Identifier: GPL-3.0-or-later
// What the main window asks and shows in dialogs (one class in several files, main_window.h):
// the default questions about hand edits and locked glyphs, errors in the message bar,
// Preferences, Typefaces, About, the user guide and About Plugins.
#include "main_window.h"
#include "main_window_common.h"
#include "document_lifecycle.h"
#include "dialogs/guide_browser.h"
#include "dialogs/message_bar.h"

#include "dialogs/plugins_dialog.h"
#include "dialogs/preferences_dialog.h"

#include <callipack/model/document.h>
#include <callipack/plugins/plugin_registry.h>

#include <QApplication>
#include <QCheckBox>
#include <QDialog>
#include <QDir>
#include <QFileInfo>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace callipack::app::window {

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

} // namespace callipack::app::window

namespace callipack::app {

using namespace window;

void MainWindow::showPreferences()
{
    PreferencesDialog dialog(Preferences::load(*m_registry), *m_registry,
                             [this](const QString &t) { return typefaceProblem(t); }, this);
    if (dialog.exec() == QDialog::Accepted)
        applyPreferences(dialog.preferences());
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

void MainWindow::reportError(const QString &title, const QString &message)
{
    m_errorReporter(this, title, message);
}

void MainWindow::setRecoveryPrompt(std::function<bool(QWidget *, const QString &)> prompt)
{
    m_lifecycle->setRecoveryPrompt(std::move(prompt));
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

void MainWindow::setHandEditPrompt(HandEditPrompt prompt)
{
    m_handEditPrompt = std::move(prompt);
}

void MainWindow::setLockedGlyphsPrompt(LockedGlyphsPrompt prompt)
{
    m_lockedGlyphsPrompt = std::move(prompt);
}

} // namespace callipack::app
