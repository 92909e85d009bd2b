// SPDX-License-Identifier: GPL-3.0-or-later
// The files a designer brings in and takes out (one class in several files, main_window.h): New,
// Open, Save, Revert and recovery through the DocumentLifecycle, files dropped on the window,
// starting from an image, importing a drawing as a letter, and exports.
#include "main_window.h"
#include "main_window_common.h"
#include "document_lifecycle.h"

#include "canvas/canvas_scene.h"
#include "canvas/canvas_view.h"
#include "dialogs/export_dialog.h"

#include <callipack/commands/project_commands.h>
#include <callipack/io/container_image.h>
#include <callipack/io/image_io.h>
#include <callipack/io/shape_import.h>
#include <callipack/geometry/glyph_provider.h>
#include <callipack/io/drawing.h>
#include <callipack/model/document.h>
#include <callipack/plugins/plugin_registry.h>

#include <QUndoView>
#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMimeData>
#include <QSet>
#include <QStatusBar>
#include <QEventLoop>
#include <QPointer>
#include <QProgressDialog>
#include <QScopeGuard>
#include <QTimer>
#include <QUrl>
#include <QWindow>

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>
#include <cmath>

namespace callipack::app {

using namespace window;

namespace {

QString exportFilter()
{
    return MainWindow::tr("SVG (*.svg)") + QStringLiteral(";;") + MainWindow::tr("PDF (*.pdf)")
        + QStringLiteral(";;") + MainWindow::tr("PostScript (*.ps)") + QStringLiteral(";;")
        + MainWindow::tr("Encapsulated PostScript (*.eps)") + QStringLiteral(";;")
        + MainWindow::tr("PNG image (*.png)");
}

} // namespace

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
    m_historyView->setEmptyLabel(tr("<New from %1>").arg(QFileInfo(fileName).fileName()));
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

namespace {

/// While an export runs on its worker, the window takes no input (its progress dialog does):
/// the export draws a copy of the project, but the plugins and fonts it uses belong to the
/// window, which must not be closed or reconfigured under it. Paint, timers and the worker's
/// messages still run, so the editor never looks frozen.
class InputBlocker : public QObject
{
public:
    explicit InputBlocker(QWidget *allowed) : m_allowed(allowed) { qApp->installEventFilter(this); }
    ~InputBlocker() override { qApp->removeEventFilter(this); }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        switch (event->type()) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonRelease:
        case QEvent::MouseButtonDblClick:
        case QEvent::MouseMove:
        case QEvent::Wheel:
        case QEvent::KeyPress:
        case QEvent::KeyRelease:
        case QEvent::Shortcut:
        case QEvent::ShortcutOverride:
        case QEvent::DragEnter:
        case QEvent::Drop:
        case QEvent::TouchBegin:
        case QEvent::ContextMenu:
            break;
        default:
            return false;
        }
        auto *widget = qobject_cast<QWidget *>(watched);
        auto *window = qobject_cast<QWindow *>(watched);
        if (!widget && !window)
            return false;
        if (widget && m_allowed && (widget == m_allowed.data() || m_allowed->isAncestorOf(widget)))
            return false;
        if (window && m_allowed && m_allowed->windowHandle() == window)
            return false;
        return true;
    }

private:
    QPointer<QWidget> m_allowed;
};

} // namespace

bool MainWindow::exportTo(const QString &fileName, const io::ExportOptions &options)
{
    const QString title = tr("Cannot Export");
    const model::Project &project = m_document->project();
    if (project.container().isNull() && project.letters().isEmpty()) {
        reportError(title, tr("There is nothing to export yet."));
        return false;
    }
    if (m_exporting)
        return false;
    // Issue 19: the styles are drawn and the file written on a worker thread, from a copy of
    // the project, while a progress dialog (after 0.3 s) counts the letters and can cancel
    // between two of them; the window stays painted meanwhile instead of freezing for as long
    // as the styles take (up to 5 s a glyph).
    struct Shared {
        std::atomic<bool> cancel{false};
        std::atomic<int> done{0};
        std::atomic<int> total{0};
    };
    const auto shared = std::make_shared<Shared>();
    const model::ProjectData data = project.data();
    const plugins::PluginRegistry *registry = m_registry.get();
    const geometry::GlyphProvider *glyphs = m_glyphs.get();
    QString error;
    bool ok = false;
    QEventLoop loop;
    m_exporting = true;
    const auto exporting = qScopeGuard([this] { m_exporting = false; });
    std::thread worker([&, shared] {
        try {
            const std::optional<io::Drawing> drawing = io::buildDrawing(
                data, *registry, *glyphs, &error, {}, [shared](int done, int total) {
                    shared->done = done;
                    shared->total = total;
                    return !shared->cancel.load();
                });
            ok = drawing && !shared->cancel && io::exportDrawing(*drawing, fileName, options, &error);
        } catch (const std::bad_alloc &) {
            error = tr("There is not enough memory to export this drawing.");
        } catch (const std::exception &e) {
            error = QString::fromLocal8Bit(e.what());
        } catch (...) {
            error = tr("The export failed with an unknown error.");
        }
        QMetaObject::invokeMethod(&loop, &QEventLoop::quit, Qt::QueuedConnection);
    });
    QProgressDialog progress(tr("Drawing the styles…"), tr("Cancel"), 0, 0, this);
    progress.setObjectName(QStringLiteral("exportProgress"));
    progress.setWindowTitle(tr("Exporting “%1”").arg(QFileInfo(fileName).fileName()));
    progress.setMinimumWidth(420);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    progress.setAutoReset(false);
    progress.setAutoClose(false);
    connect(&progress, &QProgressDialog::canceled, &progress, [shared, &progress] {
        shared->cancel = true;
        progress.setLabelText(tr("Stopping after the glyph being drawn…"));
    });
    QTimer poll;
    connect(&poll, &QTimer::timeout, &progress, [shared, &progress] {
        const int total = shared->total, done = shared->done;
        if (total > 0 && !shared->cancel) {
            progress.setMaximum(total);
            progress.setLabelText(done < total ? tr("Drawing the style of letter %1 of %2…").arg(done + 1).arg(total)
                                               : tr("Writing the file…"));
        }
        progress.setValue(std::min(done, std::max(total, 0)));
    });
    poll.start(50);
    {
        const InputBlocker blocker(&progress);
        QApplication::setOverrideCursor(Qt::BusyCursor);
        loop.exec();
        QApplication::restoreOverrideCursor();
    }
    worker.join();
    poll.stop();
    const bool cancelled = shared->cancel;
    progress.disconnect(); // closing a QProgressDialog says "canceled"
    progress.close();
    if (cancelled) {
        statusBar()->showMessage(tr("Export cancelled: “%1” was not written").arg(QDir::toNativeSeparators(fileName)),
                                 kStatusMessageTimeout);
        return false;
    }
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
