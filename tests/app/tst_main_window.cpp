// SPDX-License-Identifier: GPL-3.0-or-later
// The editor frame: opening, dragging a letter (one undo entry), undo, save and reopen, the
// unsaved-changes prompt on close and New, error reporting, zoom, the canvas layers.
#include "canvas/canvas_scene.h"
#include "canvas/canvas_view.h"
#include "canvas/container_overlay.h"
#include "canvas/letter_item.h"
#include "jobs/legibility_watcher.h"
#include "docks/correspondence_plot.h"
#include "docks/letters_widget.h"
#include "main_window.h"
#include "dialogs/message_bar.h"
#include "docks/stage_settings_widget.h"
#include "docks/layers_widget.h"
#include "tools/move_letter_tool.h"
#include "tools/node_edit_tool.h"
#include "docks/parameter_form.h"
#include "dialogs/plugins_dialog.h"
#include "dialogs/preferences_dialog.h"
#include "docks/style_widget.h"
#include "docks/transform_widget.h"

#include <callipack/commands/project_commands.h>
#include <callipack/io/container_image.h>
#include <callipack/io/project_file.h>
#include <callipack/model/document.h>
#include <callipack/plugins/plugin_registry.h>

#include <QAction>
#include <sys/wait.h>
#include <unistd.h>
#include <QComboBox>
#include <QPushButton>
#include <QProgressDialog>
#include <QXmlStreamReader>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextDocument>
#include <QTextOption>
#include <QProcess>
#include <QToolBar>
#include <QDoubleSpinBox>
#include <QPainter>
#include <QStyleOptionGraphicsItem>
#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QGraphicsPixmapItem>
#include <QLabel>
#include <callipack/io/drawing.h>
#include <QToolButton>
#include <QElapsedTimer>
#include <QScopeGuard>
#include <QTextBlock>
#include <QTextImageFormat>
#include <QListWidget>
#include <QTreeWidget>
#include <QScrollBar>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QSignalSpy>
#include <QSpinBox>
#include <QMimeData>
#include <QUrl>
#include <QMenu>
#include <QSettings>
#include <QCheckBox>
#include <QGraphicsItem>
#include <callipack/geometry/path_utils.h>
#include <QDragEnterEvent>
#include <QContextMenuEvent>
#include <QMenu>
#include <QStatusBar>
#include <QTest>
#include <QTimer>
#include <QTextBrowser>
#include <QUndoStack>
#include <QWheelEvent>
#include <QUndoView>

#include <functional>

using callipack::app::CanvasScene;
using callipack::app::CanvasView;
using callipack::app::LetterItem;
using callipack::app::MainWindow;

namespace {

const QString kSample = QStringLiteral(CALLIPACK_SOURCE_DIR "/resources/sample/sample.callipack");

// Records how often the window asked about unsaved changes and answers as told.
struct PromptRecorder {
    QMessageBox::StandardButton answer = QMessageBox::Cancel;
    int calls = 0;
    QString lastName;
    void install(MainWindow &window)
    {
        window.setUnsavedChangesPrompt([this](QWidget *, const QString &name) {
            ++calls;
            lastName = name;
            return answer;
        });
    }
};

// Records the errors the window reported instead of showing them.
struct ErrorRecorder {
    QStringList messages;
    void install(MainWindow &window)
    {
        window.setErrorReporter([this](QWidget *, const QString &, const QString &message) {
            messages << message;
        });
    }
};

// A window where any prompt or error box would make the test fail instead of blocking.
// Answers the "re-match hand-edited glyphs?" question as told and records who was named.
struct HandEditRecorder {
    QMessageBox::StandardButton answer = QMessageBox::No;
    QStringList asked;
    void install(MainWindow &window)
    {
        window.setHandEditPrompt([this](QWidget *, const QStringList &letters) {
            asked << letters;
            return answer;
        });
    }
};

// Answers "keep your locked glyphs?" (issue 18) as told and records how many were named.
struct LockedGlyphsRecorder {
    std::optional<callipack::stages::LockedGlyphPolicy> answer = callipack::stages::LockedGlyphPolicy::Refit;
    bool remember = false;
    QVector<int> asked;
    void install(MainWindow &window)
    {
        window.setLockedGlyphsPrompt([this](QWidget *, int locked, bool *rememberIt) {
            asked << locked;
            *rememberIt = remember;
            return answer;
        });
    }
};

struct TestWindow {
    MainWindow window;
    PromptRecorder prompt;
    ErrorRecorder errors;
    HandEditRecorder handEdits;
    LockedGlyphsRecorder lockedGlyphs;
    TestWindow()
    {
        prompt.install(window);
        errors.install(window);
        handEdits.install(window);
        lockedGlyphs.install(window);
    }
    QUndoStack &stack() { return window.document().undoStack(); }
    const callipack::model::Project &project() { return window.document().project(); }
};

// Waits for the stage run a call started: run(window.segment()) is true when it started,
// finished within a minute and its result was applied.
struct StageWaiter {
    explicit StageWaiter(MainWindow &window) : finished(&window, &MainWindow::stageFinished) {}
    bool operator()(bool started)
    {
        if (!started)
            return false;
        const int before = int(finished.count());
        return finished.wait(60000) && finished.count() == before + 1 && finished.last().first().toBool();
    }
    QSignalSpy finished;
};

bool showAndWait(MainWindow &window)
{
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        return false;
    window.canvas()->fitToWindow();
    return true;
}

// A letter whose seed the user can grab: the topmost letter at its own seed, with room on the
// screen to drag it by `travel`. Returns -1 when none.
int grabbableLetter(MainWindow &window, const QPoint &travel, QPoint *viewportPos)
{
    CanvasView *view = window.canvas();
    const auto &letters = window.document().project().letters();
    const QRect area = view->viewport()->rect().adjusted(4, 4, -4, -4);
    for (int i = 0; i < letters.size(); ++i) {
        const QPoint p = view->mapFromScene(letters.at(i).seed.position);
        if (!area.contains(p) || !area.contains(p + travel))
            continue;
        if (window.scene()->letterAt(view->mapToScene(p)) == i) {
            *viewportPos = p;
            return i;
        }
    }
    return -1;
}

// A mouse move with no button down, delivered straight to the widget (QTest::mouseMove would
// move the platform cursor instead, which is not deterministic).
void hover(QWidget *viewport, const QPoint &pos)
{
    QMouseEvent move(QEvent::MouseMove, QPointF(pos), viewport->mapToGlobal(QPointF(pos)),
                     Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QCoreApplication::sendEvent(viewport, &move);
}

// Zooms so the scene is at least twice the viewport each way (so it scrolls), centred.
void zoomUntilScrollable(CanvasView *view)
{
    const QRectF scene = view->sceneRect();
    const QSize port = view->viewport()->size();
    const double zoom = qMax(1.0, qMax(2.0 * port.width() / scene.width(),
                                       2.0 * port.height() / scene.height()));
    view->setZoom(zoom);
    view->centerOn(scene.center());
}

// Presses at `from`, moves in `steps` equal steps by `travel` and releases there, as the user
// would; returns the release point.
QPoint dragOnViewport(QWidget *viewport, const QPoint &from, const QPoint &travel, int steps)
{
    hover(viewport, from);
    QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, from);
    for (int s = 1; s <= steps; ++s)
        QTest::mouseMove(viewport, from + travel * s / steps);
    const QPoint to = from + travel;
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, to);
    return to;
}

bool near(const QPointF &a, const QPointF &b, double tolerance)
{
    return std::abs(a.x() - b.x()) <= tolerance && std::abs(a.y() - b.y()) <= tolerance;
}

QString describe(const QPointF &p)
{
    return QStringLiteral("(%1, %2)").arg(p.x()).arg(p.y());
}

} // namespace

// The user guide's pictures (CALLIPACK_SCREENSHOT_DIR) show the window once the background
// legibility check has answered, as a designer sees it a moment later.
static QPixmap guidePicture(callipack::app::MainWindow &window)
{
    if (window.legibility())
        window.legibility()->waitUntilIdle(60000);
    return window.grab();
}

class TestMainWindow : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void historyHomeStopsAtTheFirstEdit();
    void arrowKeysNudgeTheSelection();
    void saveAsSuggestsAName();
    void warpAndMatchNamesItsScope();
    void aFailingStyleShowsItsMessageOnTheCanvas();
    void aSlowStyleIsDrawnInTheBackgroundAndCanBeStopped();
    void exportsDrawOnAWorkerAndCanBeCancelled();
    void initTestCase();

    void newWindowIsUntitled();
    void openSampleBuildsScene();
    void dragLetterIsOneUndoEntry();
    void escapeCancelsDrag();
    void clickWithoutMovingPushesNothing();
    void saveAndReopenKeepsMovedSeed();
    void closeWithUnsavedChangesAsks();
    void closeUnmodifiedDoesNotAsk();
    void closeAnsweringSaveSaves();
    void newClearsDocument();
    void openFailureIsReported();
    void saveFailureIsReported();
    void letterItemsFollowTheModel();
    void zoomAndFit();
    void statusBarShowsCursorPosition();
    void containerOverlay();
    void pluginsDialogListsRegistry();
    void candidateBrowserChoosesAndUndoes();
    void correspondencePlotStepsAndChooses();
    void ctrlWheelScalesAndTurnsALetter();
    void dragSubregionNodeRematchesOnlyThatLetter();
    void dragGlyphNodeMarksItHandEdited();
    void aLongTextIsSetWithoutFreezing();
    void pickingAPathShowsItsLetterAndANewProjectItsHistory();
    void photoToContainerWithStrokesAndSegmentation();
    void photoToExportedSvgAndPdf();
    void newFromBadImageIsReportedAndKeepsTheDocument();
    void recentFilesRevertAndDrops();
    void autosaveIsOfferedAfterACrash();
    void autosavesOfZombiesAndOtherProgramsAreOrphans();
    void lassosAndGuideCurvesAreOneEntryEach();
    void styleDockStylesTheSelectionOrAll();
    void layersDockHidesAndLocks();
    void preferencesStartNewProjectsCandidatesEditThisOne();
    void insertDeleteAndSmoothNodesAreOneEntryEach();
    void constraintCurvesAreNodeEdited();
    void rematchingAHandEditedGlyphAsksFirst();
    void locksSurviveWarpAndMatchAndSubdivision();
    void settingChangesMarkResultsStale();
    void layersBelongToTheDocument();
    void subregionNodesStayInsideAndSnap();
    void transformPanelPlacesByNumbers();
    void helpShowsTheUserGuide();
    void mistakesGoToTheMessageBar();
    void lettersListAndCanvasSelectTogether();
    void styleFieldsMakeOneStepPerValue();
    void movedLettersLineUp();
    void movedLetterSnapsToTheContainerEdge();
    void rotateAndScaleHandles();
    void importedShapeIsPackedAsALetter();
    void hostileFilesThroughTheEditor_data();
    void hostileFilesThroughTheEditor();
    void hostileWordsAndExportsThroughTheEditor();
    void oneLetterThatCannotBeMatchedIsMarkedAndTheOthersMatch();
    void windowLayoutIsRestored();
    void glyphsThatDoNotReadAreMarked();
    void textDockKeepsTheWorkOfUnchangedWords();
    void rightToLeftTextRunsFromTheRightInTheTextFields();
    void automaticExclusionCanBePackedAfterAll();
};

void TestMainWindow::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("CallipackTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_main_window"));
    QVERIFY2(QFile::exists(kSample), qPrintable(kSample));
}

void TestMainWindow::newWindowIsUntitled()
{
    TestWindow t;
    QCOMPARE(t.window.documentName(), MainWindow::tr("Untitled"));
    QVERIFY(t.window.windowTitle().contains(MainWindow::tr("Untitled")));
    QVERIFY(t.window.windowTitle().contains(QStringLiteral("[*]")));
    QVERIFY(!t.window.isWindowModified());
    QCOMPARE(t.stack().count(), 0);
    QVERIFY(t.window.findChild<CanvasView *>(QStringLiteral("canvas")));
    auto *dock = t.window.findChild<QDockWidget *>(QStringLiteral("historyDock"));
    QVERIFY(dock);
    auto *view = t.window.findChild<QUndoView *>(QStringLiteral("historyView"));
    QVERIFY(view);
    QCOMPARE(view->stack(), &t.stack());
    QCOMPARE(dock->widget(), view);
    QVERIFY(t.window.scene()->letterItems().isEmpty());
    QVERIFY(t.window.scene()->containerItem()->pixmap().isNull());
}

void TestMainWindow::openSampleBuildsScene()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY2(t.errors.messages.isEmpty(), qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
    QCOMPARE(t.prompt.calls, 0);
    QCOMPARE(t.window.document().fileName(), kSample);
    QCOMPARE(t.window.documentName(), QStringLiteral("sample"));
    QVERIFY(t.window.windowTitle().startsWith(QStringLiteral("sample")));
    QVERIFY(!t.window.isWindowModified());
    QCOMPARE(t.stack().count(), 0);

    CanvasScene *scene = t.window.scene();
    const auto &project = t.project();
    QVERIFY(!project.container().isNull());
    const QPixmap container = scene->containerItem()->pixmap();
    QVERIFY(!container.isNull());
    QCOMPARE(container.size(), project.container().size());
    QCOMPARE(scene->drawingRect(), QRectF(QPointF(0, 0), QSizeF(project.container().size())));
    if (!project.sourceImage().isNull())
        QCOMPARE(scene->photoItem()->pixmap().size(), project.sourceImage().size());

    QVERIFY(!project.letters().isEmpty());
    QCOMPARE(scene->letterItems().size(), project.letters().size());
    for (int i = 0; i < project.letters().size(); ++i) {
        LetterItem *item = scene->letterItems().at(i);
        QCOMPARE(item->index(), i);
        QVERIFY(!item->glyphPath().isEmpty());
        // The glyph's box is centred on the seed.
        const QPointF centre = item->shape().boundingRect().center();
        QVERIFY2(near(centre, project.letters().at(i).seed.position, 0.5), qPrintable(describe(centre)));
    }
    QCOMPARE(scene->subregionItems().size(), project.subregions().size());
    QCOMPARE(scene->glyphItems().size(), project.glyphs().size());
}

void TestMainWindow::dragLetterIsOneUndoEntry()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    CanvasView *view = t.window.canvas();

    const QPoint travel(48, 30);
    QPoint from;
    const int letter = grabbableLetter(t.window, travel, &from);
    QVERIFY2(letter >= 0, "no letter of the sample can be grabbed on screen");
    const QPointF before = t.project().letters().at(letter).seed.position;
    const int countBefore = t.stack().count();

    const QPoint to = dragOnViewport(view->viewport(), from, travel, 6);

    QCOMPARE(t.stack().count(), countBefore + 1);
    QCOMPARE(t.stack().index(), countBefore + 1);
    const QString text = t.stack().text(countBefore);
    QVERIFY(!text.isEmpty());
    const QString character =
        callipack::model::codePointToString(t.project().letters().at(letter).character);
    QVERIFY2(text.contains(character), qPrintable(text));

    const QPointF expected = before + (view->mapToScene(to) - view->mapToScene(from));
    const QPointF after = t.project().letters().at(letter).seed.position;
    QVERIFY2(near(after, expected, 1.0),
             qPrintable(describe(after) + QStringLiteral(" != ") + describe(expected)));
    QVERIFY(!near(after, before, 5.0));

    QVERIFY(t.window.isWindowModified());
    QVERIFY(t.window.document().isModified());

    // The history dock lists the edit under the initial state.
    QAbstractItemModel *model = t.window.historyView()->model();
    QCOMPARE(model->rowCount(), countBefore + 2);
    QCOMPARE(model->index(countBefore + 1, 0).data().toString(), text);

    // The letter item followed the model.
    const QPointF centre = t.window.scene()->letterItems().at(letter)->shape().boundingRect().center();
    QVERIFY2(near(centre, after, 0.5), qPrintable(describe(centre)));

    t.stack().undo();
    QCOMPARE(t.project().letters().at(letter).seed.position, before);
    QVERIFY(!t.window.isWindowModified());
    t.stack().redo();
    QCOMPARE(t.project().letters().at(letter).seed.position, after);
    QVERIFY(t.window.isWindowModified());

    // A second drag of the same letter is a second entry, not merged into the first.
    dragOnViewport(view->viewport(), view->mapFromScene(after), QPoint(-20, 0), 3);
    QCOMPARE(t.stack().count(), countBefore + 2);
    QCOMPARE(t.prompt.calls, 0);
    t.prompt.answer = QMessageBox::Discard; // let the window close at the end
}

void TestMainWindow::escapeCancelsDrag()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    CanvasView *view = t.window.canvas();
    QPoint from;
    const int letter = grabbableLetter(t.window, QPoint(40, 0), &from);
    QVERIFY(letter >= 0);
    const QPointF before = t.project().letters().at(letter).seed.position;

    QTest::mousePress(view->viewport(), Qt::LeftButton, Qt::NoModifier, from);
    for (int s = 1; s <= 4; ++s)
        QTest::mouseMove(view->viewport(), from + QPoint(10 * s, 0));
    QVERIFY(t.project().letters().at(letter).seed.position != before);
    QTest::keyClick(view, Qt::Key_Escape);
    QCOMPARE(t.project().letters().at(letter).seed.position, before);
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, Qt::NoModifier, from + QPoint(40, 0));
    QCOMPARE(t.project().letters().at(letter).seed.position, before);
    // The gesture that ended where it began left nothing to undo.
    QCOMPARE(t.stack().count(), 0);
    QVERIFY(!t.window.isWindowModified());
}

void TestMainWindow::clickWithoutMovingPushesNothing()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    QPoint at;
    const int letter = grabbableLetter(t.window, QPoint(), &at);
    QVERIFY(letter >= 0);
    QTest::mouseClick(t.window.canvas()->viewport(), Qt::LeftButton, Qt::NoModifier, at);
    QCOMPARE(t.stack().count(), 0);
    QVERIFY(!t.window.isWindowModified());
}

void TestMainWindow::saveAndReopenKeepsMovedSeed()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString fileName = dir.filePath(QStringLiteral("moved.callipack"));

    QPointF moved;
    int letter = -1;
    {
        TestWindow t;
        QVERIFY(t.window.openFile(kSample));
        QVERIFY(showAndWait(t.window));
        QPoint from;
        letter = grabbableLetter(t.window, QPoint(-36, 24), &from);
        QVERIFY(letter >= 0);
        dragOnViewport(t.window.canvas()->viewport(), from, QPoint(-36, 24), 5);
        QCOMPARE(t.stack().count(), 1);
        moved = t.project().letters().at(letter).seed.position;
        QVERIFY(t.window.isWindowModified());

        QVERIFY(t.window.saveTo(fileName));
        QVERIFY(t.errors.messages.isEmpty());
        QVERIFY(!t.window.isWindowModified());
        QCOMPARE(t.window.document().fileName(), fileName);
        QCOMPARE(t.window.documentName(), QStringLiteral("moved"));
        QVERIFY(t.window.windowTitle().startsWith(QStringLiteral("moved")));
        // Saving keeps the history: undo makes it modified again.
        QCOMPARE(t.stack().count(), 1);
        t.stack().undo();
        QVERIFY(t.window.isWindowModified());
        t.stack().redo();
        QVERIFY(!t.window.isWindowModified());
        QVERIFY(t.window.close());
        QCOMPARE(t.prompt.calls, 0);
    }

    TestWindow reopened;
    QVERIFY(reopened.window.openFile(fileName));
    QVERIFY(!reopened.window.isWindowModified());
    QCOMPARE(reopened.stack().count(), 0);
    QCOMPARE(reopened.window.documentName(), QStringLiteral("moved"));
    QVERIFY(letter < reopened.project().letters().size());
    const QPointF loaded = reopened.project().letters().at(letter).seed.position;
    QVERIFY2(near(loaded, moved, 1e-6), qPrintable(describe(loaded)));
    const QPointF centre =
        reopened.window.scene()->letterItems().at(letter)->shape().boundingRect().center();
    QVERIFY(near(centre, moved, 0.5));
}

void TestMainWindow::closeWithUnsavedChangesAsks()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    auto &project = t.window.document().project();
    const QPointF p = project.letters().at(0).seed.position;
    t.stack().push(new callipack::commands::MoveLetterCommand(&project, 0, p + QPointF(5, 5)));
    QVERIFY(t.window.isWindowModified());

    t.prompt.answer = QMessageBox::Cancel;
    QVERIFY(!t.window.close());
    QCOMPARE(t.prompt.calls, 1);
    QCOMPARE(t.prompt.lastName, QStringLiteral("sample"));
    QVERIFY(t.window.isVisible());
    QVERIFY(t.window.isWindowModified());
    QCOMPARE(t.stack().count(), 1);

    t.prompt.answer = QMessageBox::Discard;
    QVERIFY(t.window.close());
    QCOMPARE(t.prompt.calls, 2);
    QVERIFY(!t.window.isVisible());
    // Discarding never writes the file.
    TestWindow fresh;
    QVERIFY(fresh.window.openFile(kSample));
    QCOMPARE(fresh.project().letters().at(0).seed.position, p);
}

void TestMainWindow::closeUnmodifiedDoesNotAsk()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    QVERIFY(t.window.close());
    QCOMPARE(t.prompt.calls, 0);
    QVERIFY(!t.window.isVisible());
}

void TestMainWindow::closeAnsweringSaveSaves()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString fileName = dir.filePath(QStringLiteral("copy.callipack"));
    QVERIFY(QFile::copy(kSample, fileName));
    QFile::setPermissions(fileName, QFile::ReadOwner | QFile::WriteOwner);

    QPointF target;
    {
        TestWindow t;
        QVERIFY(t.window.openFile(fileName));
        QVERIFY(showAndWait(t.window));
        auto &project = t.window.document().project();
        target = project.letters().at(0).seed.position + QPointF(-7, 3);
        t.stack().push(new callipack::commands::MoveLetterCommand(&project, 0, target));
        t.prompt.answer = QMessageBox::Save;
        QVERIFY(t.window.close());
        QCOMPARE(t.prompt.calls, 1);
        QVERIFY(t.errors.messages.isEmpty());
        QVERIFY(!t.window.isWindowModified());
    }
    TestWindow reopened;
    QVERIFY(reopened.window.openFile(fileName));
    QCOMPARE(reopened.project().letters().at(0).seed.position, target);
}

void TestMainWindow::newClearsDocument()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    auto &project = t.window.document().project();
    const int letterCount = int(project.letters().size());
    t.stack().push(new callipack::commands::MoveLetterCommand(
        &project, 0, project.letters().at(0).seed.position + QPointF(3, 0)));

    t.prompt.answer = QMessageBox::Cancel;
    QVERIFY(!t.window.newFile());
    QCOMPARE(t.prompt.calls, 1);
    QCOMPARE(t.window.document().fileName(), kSample);
    QCOMPARE(t.window.scene()->letterItems().size(), letterCount);
    QCOMPARE(t.stack().count(), 1);

    t.prompt.answer = QMessageBox::Discard;
    QVERIFY(t.window.newFile());
    QCOMPARE(t.prompt.calls, 2);
    QVERIFY(t.window.document().fileName().isEmpty());
    QCOMPARE(t.stack().count(), 0);
    QVERIFY(project.letters().isEmpty());
    QVERIFY(project.container().isNull());
    QVERIFY(t.window.scene()->letterItems().isEmpty());
    QVERIFY(t.window.scene()->containerItem()->pixmap().isNull());
    QVERIFY(t.window.windowTitle().startsWith(MainWindow::tr("Untitled")));
    QVERIFY(!t.window.isWindowModified());
    QCOMPARE(t.window.historyView()->model()->rowCount(), 1);

    // New on an unmodified document does not ask; Open over modified changes does.
    QVERIFY(t.window.newFile());
    QCOMPARE(t.prompt.calls, 2);
    QVERIFY(t.window.openFile(kSample));
    t.stack().push(new callipack::commands::MoveLetterCommand(
        &project, 0, project.letters().at(0).seed.position + QPointF(3, 0)));
    t.prompt.answer = QMessageBox::Cancel;
    QVERIFY(!t.window.openFile(kSample));
    QCOMPARE(t.prompt.calls, 3);
    QCOMPARE(t.stack().count(), 1);
    t.prompt.answer = QMessageBox::Discard;
}

void TestMainWindow::openFailureIsReported()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    const int letters = int(t.project().letters().size());

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString missing = dir.filePath(QStringLiteral("missing.callipack"));
    QVERIFY(!t.window.openFile(missing));
    QCOMPARE(t.errors.messages.size(), 1);
    QVERIFY(!t.errors.messages.constFirst().isEmpty());

    const QString broken = dir.filePath(QStringLiteral("broken.callipack"));
    {
        QFile file(broken);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("{ \"format\": \"callipack-project\", \"version\": ");
    }
    QVERIFY(!t.window.openFile(broken));
    QCOMPARE(t.errors.messages.size(), 2);

    // The document is left as it was.
    QCOMPARE(t.window.document().fileName(), kSample);
    QCOMPARE(int(t.project().letters().size()), letters);
    QCOMPARE(t.window.scene()->letterItems().size(), letters);
    QVERIFY(t.window.windowTitle().startsWith(QStringLiteral("sample")));
}

void TestMainWindow::saveFailureIsReported()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    auto &project = t.window.document().project();
    t.stack().push(new callipack::commands::MoveLetterCommand(
        &project, 0, project.letters().at(0).seed.position + QPointF(1, 1)));

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString impossible = dir.filePath(QStringLiteral("no/such/folder/x.callipack"));
    QVERIFY(!t.window.saveTo(impossible));
    QCOMPARE(t.errors.messages.size(), 1);
    QVERIFY(!t.errors.messages.constFirst().isEmpty());
    QVERIFY(t.window.isWindowModified());
    QCOMPARE(t.window.document().fileName(), kSample);
    QVERIFY(!QFile::exists(impossible));
    t.prompt.answer = QMessageBox::Discard;
}

void TestMainWindow::letterItemsFollowTheModel()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    auto &project = t.window.document().project();
    CanvasScene *scene = t.window.scene();

    // A command pushed by anyone (a dock, a script) moves the item: the scene is a view.
    const QPointF target(12.5, 20.25);
    t.stack().push(new callipack::commands::MoveLetterCommand(&project, 0, target));
    QVERIFY(near(scene->letterItems().at(0)->shape().boundingRect().center(), target, 0.5));
    t.stack().undo();

    // Retyping the word rebuilds the letter items.
    const QString word = QStringLiteral("ab");
    t.stack().push(new callipack::commands::SetTextCommand(
        &project, callipack::model::lettersForText(word)));
    QCOMPARE(scene->letterItems().size(), 2);
    t.stack().undo();
    QCOMPARE(scene->letterItems().size(), project.letters().size());

    // Hiding the letters layer makes them ungrabbable.
    const QPointF seed = project.letters().at(0).seed.position;
    QCOMPARE(scene->letterAt(seed) >= 0, true);
    scene->setLayerVisible(CanvasScene::Layer::Letters, false);
    QCOMPARE(scene->letterAt(seed), -1);
    scene->setLayerVisible(CanvasScene::Layer::Letters, true);
    t.prompt.answer = QMessageBox::Discard;
}

void TestMainWindow::zoomAndFit()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    CanvasView *view = t.window.canvas();
    auto *zoomLabel = t.window.findChild<QLabel *>(QStringLiteral("zoomLabel"));
    QVERIFY(zoomLabel);

    // Fit shows the whole drawing.
    const QRectF drawing = t.window.scene()->drawingRect();
    const QRectF visible = view->mapToScene(view->viewport()->rect()).boundingRect();
    QVERIFY(visible.adjusted(-1, -1, 1, 1).contains(drawing));

    view->actualSize();
    QCOMPARE(view->zoom(), 1.0);
    QCOMPARE(zoomLabel->text(), QStringLiteral("100%"));
    view->zoomIn();
    QVERIFY(view->zoom() > 1.0);
    view->actualSize();
    view->zoomOut();
    QVERIFY(view->zoom() < 1.0);

    // The wheel zooms about the cursor: the scene point under it stays put.
    zoomUntilScrollable(view);
    const double zoomBefore = view->zoom();
    const QPoint cursor = view->viewport()->rect().center() + QPoint(60, -40);
    const QPointF under = view->mapToScene(cursor);
    QWheelEvent wheel(cursor, view->viewport()->mapToGlobal(cursor), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(view->viewport(), &wheel);
    QCOMPARE(view->zoom(), zoomBefore * 1.25);
    QVERIFY2(near(view->mapToScene(cursor), under, 2.0 / view->zoom() + 0.01),
             qPrintable(describe(view->mapToScene(cursor)) + QStringLiteral(" vs ") + describe(under)));

    // Zoom stays in range.
    for (int i = 0; i < 60; ++i)
        view->zoomIn();
    QCOMPARE(view->zoom(), CanvasView::maxZoom());

    // The middle button pans.
    zoomUntilScrollable(view);
    const int h = view->horizontalScrollBar()->value();
    const QPoint start = view->viewport()->rect().center();
    QTest::mousePress(view->viewport(), Qt::MiddleButton, Qt::NoModifier, start);
    QTest::mouseMove(view->viewport(), start + QPoint(-30, 0));
    QTest::mouseRelease(view->viewport(), Qt::MiddleButton, Qt::NoModifier, start + QPoint(-30, 0));
    QCOMPARE(view->horizontalScrollBar()->value(), h + 30);
    QCOMPARE(t.stack().count(), 0);
}

void TestMainWindow::statusBarShowsCursorPosition()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    CanvasView *view = t.window.canvas();
    view->actualSize();
    auto *label = t.window.findChild<QLabel *>(QStringLiteral("positionLabel"));
    QVERIFY(label);
    const QPoint at = view->mapFromScene(QPointF(10.5, 20.5));
    hover(view->viewport(), at);
    const QPointF scenePos = view->mapToScene(at);
    QCOMPARE(label->text(), MainWindow::tr("x %1, y %2")
                                .arg(int(std::floor(scenePos.x())))
                                .arg(int(std::floor(scenePos.y()))));
}

void TestMainWindow::containerOverlay()
{
    using callipack::app::ContainerLook;
    QImage container(3, 1, QImage::Format_Grayscale8);
    container.scanLine(0)[0] = 0;
    container.scanLine(0)[1] = 255;
    container.scanLine(0)[2] = 0;

    const QImage alone = callipack::app::containerOverlay(container, ContainerLook::BlackOnWhite);
    QCOMPARE(alone.size(), container.size());
    QCOMPARE(alone.pixel(0, 0), qRgba(0xe0, 0xe0, 0xe0, 255)); // inside: the exports' light grey
    QCOMPARE(alone.pixel(1, 0), qRgba(255, 255, 255, 255));

    const QImage tint = callipack::app::containerOverlay(container, ContainerLook::Tint);
    QVERIFY(qAlpha(tint.pixel(0, 0)) > 0);
    QVERIFY(qAlpha(tint.pixel(0, 0)) < 255); // translucent: the photo shows through
    QCOMPARE(qAlpha(tint.pixel(1, 0)), 0);
    QCOMPARE(tint.pixel(2, 0), tint.pixel(0, 0));

    QVERIFY(callipack::app::containerOverlay(QImage(), ContainerLook::Tint).isNull());
}

void TestMainWindow::pluginsDialogListsRegistry()
{
    TestWindow t;
    const auto &infos = t.window.pluginRegistry().plugins();
    callipack::app::PluginsDialog dialog(t.window.pluginRegistry());
    QTableWidget *table = dialog.table();
    QCOMPARE(table->rowCount(), int(infos.size()));
    QCOMPARE(table->columnCount(), int(callipack::app::PluginsDialog::ColumnCount));
    for (int row = 0; row < infos.size(); ++row) {
        QCOMPARE(table->item(row, callipack::app::PluginsDialog::IdColumn)->text(), infos.at(row).id);
        QCOMPARE(table->item(row, callipack::app::PluginsDialog::PathColumn)->text(),
                 infos.at(row).path);
        QCOMPARE(table->item(row, callipack::app::PluginsDialog::ErrorColumn)->text(),
                 infos.at(row).error);
    }
    // Every row shows without scrolling (issue 17: third-party rows came below the fold).
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    const int last = table->rowCount() - 1;
    QVERIFY(last >= 0);
    QVERIFY2(table->visualItemRect(table->item(last, 0)).bottom() <= table->viewport()->height(),
             qPrintable(QStringLiteral("row %1 ends at %2, the table shows %3").arg(last)
                            .arg(table->visualItemRect(table->item(last, 0)).bottom()).arg(table->viewport()->height())));
}

void TestMainWindow::candidateBrowserChoosesAndUndoes()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    callipack::app::LettersWidget *letters = t.window.letters();
    QVERIFY(letters);
    QCOMPARE(letters->objectName(), QStringLiteral("letters"));
    const auto &project = t.project();
    QCOMPARE(letters->letterTable()->topLevelItemCount(), project.letters().size());
    for (int i = 0; i < project.letters().size(); ++i) {
        const int g = project.glyphIndexOf(i);
        QVERIFY(g >= 0);
        // The typeface as a person writes it ("DejaVu Serif Bold"), the fontconfig name in the tip.
        QCOMPARE(letters->letterTable()->topLevelItem(i)->toolTip(2), project.glyphs()[g].chosen.fontFamily);
        QVERIFY(!letters->letterTable()->topLevelItem(i)->text(2).contains(QLatin1Char(':'))); // the typeface
    }

    // Letter 0's candidates, each with a thumbnail of its own warp, the chosen one current.
    letters->setCurrentLetter(0);
    QCOMPARE(letters->currentLetter(), 0);
    const int g = project.glyphIndexOf(0);
    const callipack::model::WarpedGlyph before = project.glyphs()[g];
    QListWidget *list = letters->candidateList();
    QCOMPARE(list->count(), before.candidates.size());
    QVERIFY(list->count() >= 2);
    for (int row = 0; row < list->count(); ++row)
        QVERIFY2(!list->item(row)->icon().isNull(), qPrintable(QStringLiteral("row %1 has no thumbnail").arg(row)));
    int other = -1;
    for (int row = 0; row < before.candidates.size() && other < 0; ++row)
        if (before.candidates[row] != before.chosen)
            other = row;
    QVERIFY(other >= 0);

    // Double-clicking it in the real view draws that candidate: one undo entry.
    t.window.activateWindow();
    list->scrollToItem(list->item(other));
    const QPoint centre = list->visualItemRect(list->item(other)).center();
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, centre);
    QTest::mouseDClick(list->viewport(), Qt::LeftButton, {}, centre);
    QVERIFY2(t.errors.messages.isEmpty(), qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
    QCOMPARE(t.stack().count(), 1);
    const callipack::model::WarpedGlyph after = project.glyphs()[g];
    QCOMPARE(after.chosen, before.candidates[other]);
    QCOMPARE(after.candidates, before.candidates);
    QVERIFY(after.outline != before.outline);
    QVERIFY(t.stack().text(0).startsWith(QStringLiteral("Use ")));
    QCOMPARE(letters->letterTable()->topLevelItem(0)->toolTip(2), after.chosen.fontFamily);

    t.stack().undo();
    QCOMPARE(project.glyphs()[g], before);
    QCOMPARE(letters->letterTable()->topLevelItem(0)->toolTip(2), before.chosen.fontFamily);
    t.stack().redo();
    QCOMPARE(project.glyphs()[g], after);
}

void TestMainWindow::correspondencePlotStepsAndChooses()
{
    // Fig. 9 (issue 15, item 5): after matching, the browser plots Δ over all 100 shifts of the
    // selected candidate; the arrow keys step through them, each shown live; Use This
    // Correspondence draws that shift with its own costs: one undo step.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    QSignalSpy finished(&t.window, &MainWindow::stageFinished);
    QVERIFY(t.window.warpAndMatch());
    QVERIFY(finished.wait(60000));
    QVERIFY2(finished.first().first().toBool(), qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
    const int entries = t.stack().count();
    const auto &project = t.project();
    callipack::app::LettersWidget *letters = t.window.letters();
    letters->setCurrentLetter(0);
    const int g = project.glyphIndexOf(0);
    const callipack::model::WarpedGlyph before = project.glyphs()[g];
    const callipack::model::GlyphCandidate &drawn = before.candidates.first();
    QVERIFY(drawn.sameGlyphAs(before.chosen));
    // As many as the warper offers (the fitted correspondence: the turns and the inscribed copy).
    QVERIFY(drawn.shiftCosts.size() > 2 && drawn.shiftCosts.size() <= before.sampleCount);
    QCOMPARE(drawn.shiftRanks.size(), drawn.shiftCosts.size());
    // The chosen shift is of the best rank present, and no shift of that rank is cheaper than
    // the cheapest it could have been (it may pass over a cheaper torn one).
    const char best = *std::min_element(drawn.shiftRanks.begin(), drawn.shiftRanks.end());
    QCOMPARE(drawn.shiftRanks[before.chosen.shift], best);
    QVERIFY(std::abs(drawn.shiftCosts[before.chosen.shift] - before.chosen.costs.total) < 1e-4);

    callipack::app::CorrespondencePlot *plot = letters->correspondencePlot();
    QCOMPARE(plot->shiftCount(), drawn.shiftCosts.size());
    QCOMPARE(plot->shown(), before.chosen.shift);
    QVERIFY(!letters->useCorrespondenceButton()->isEnabled()); // the drawn one is shown
    // Step right to the next shift of the best rank.
    plot->setFocus();
    do
        QTest::keyClick(plot, Qt::Key_Right);
    while (drawn.shiftRanks[plot->shown()] != best);
    const int k = plot->shown();
    QVERIFY(k != before.chosen.shift);
    QLabel *preview = letters->findChild<QLabel *>(QStringLiteral("correspondencePreview"));
    QVERIFY(preview && !preview->pixmap().isNull());
    QVERIFY(letters->useCorrespondenceButton()->isEnabled());
    QCOMPARE(t.stack().count(), entries); // looking is not an edit
    QTest::mouseClick(letters->useCorrespondenceButton(), Qt::LeftButton);
    QVERIFY2(t.errors.messages.isEmpty(), qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
    QCOMPARE(t.stack().count(), entries + 1);
    QCOMPARE(t.stack().text(entries), QStringLiteral("Use correspondence %1 for ‘%2’").arg(k).arg(callipack::model::letterText(project.letters()[0])));
    const callipack::model::WarpedGlyph after = project.glyphs()[g];
    QCOMPARE(after.chosen.shift, k);
    QVERIFY(after.chosen.sameGlyphAs(before.chosen));
    // The search ranked the turns on thinned points (docs/warping-and-matching.md, "Ranking the
    // turns on a thinned outline"): what it stored for a turn not among the cheapest it rescored
    // is off by several percent, but the plot shows every scored turn's Δ on every point, as the
    // glyph drawn there costs (to the search's rounding).
    QVERIFY2(std::abs(after.chosen.costs.total - plot->cost(k)) <= 1e-4,
             qPrintable(QStringLiteral("%1 against %2 plotted (%3 stored by the search)")
                            .arg(after.chosen.costs.total).arg(plot->cost(k)).arg(drawn.shiftCosts[k])));
    for (int shift = 0; shift < plot->shiftCount(); ++shift)
        QCOMPARE(std::isnan(plot->cost(shift)), std::isnan(drawn.shiftCosts[shift])); // the same turns scored
    QVERIFY(after.outline != before.outline);
    QCOMPARE(after.candidates, before.candidates);
    QCOMPARE(letters->correspondencePlot()->shown(), k); // the plot follows the drawn shift
    t.stack().undo();
    QCOMPARE(project.glyphs()[g], before);
    QCOMPARE(letters->correspondencePlot()->shown(), before.chosen.shift);
}

namespace {
void wheel(QWidget *viewport, const QPoint &pos, int notches, Qt::KeyboardModifiers modifiers)
{
    for (int i = 0; i < std::abs(notches); ++i) {
        QWheelEvent event(QPointF(pos), QPointF(viewport->mapToGlobal(pos)), QPoint(),
                          QPoint(0, notches > 0 ? 120 : -120), Qt::NoButton, modifiers, Qt::NoScrollPhase,
                          false);
        QApplication::sendEvent(viewport, &event);
    }
}
} // namespace

void TestMainWindow::ctrlWheelScalesAndTurnsALetter()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    QPoint pos;
    const int letter = grabbableLetter(t.window, QPoint(0, 0), &pos);
    QVERIFY2(letter >= 0, "no letter of the sample is under the cursor anywhere");
    const callipack::model::Seed before = t.project().letters().at(letter).seed;
    const double zoom = t.window.canvas()->transform().m11();

    // Three notches with Ctrl: ×1.1³, one history entry once the run pauses; the view keeps its zoom.
    wheel(t.window.canvas()->viewport(), pos, 3, Qt::ControlModifier);
    QVERIFY(std::abs(t.project().letters().at(letter).seed.scale - before.scale * std::pow(1.1, 3)) < 1e-9);
    QCOMPARE(t.window.canvas()->transform().m11(), zoom);
    QTRY_COMPARE_WITH_TIMEOUT(t.stack().count(), 1, 2000);
    QTest::qWait(600);
    // Two notches with Ctrl+Shift: turned by 10°, a second entry.
    wheel(t.window.canvas()->viewport(), pos, 2, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_COMPARE_WITH_TIMEOUT(t.stack().count(), 2, 2000);
    QCOMPARE(t.project().letters().at(letter).seed.angle, before.angle + 10.0);

    t.stack().undo();
    QCOMPARE(t.project().letters().at(letter).seed.angle, before.angle);
    t.stack().undo();
    QCOMPARE(t.project().letters().at(letter).seed, before);
    // Without Ctrl the wheel zooms the view and leaves the letter alone.
    wheel(t.window.canvas()->viewport(), pos, 1, Qt::NoModifier);
    QVERIFY(t.window.canvas()->transform().m11() > zoom);
    QCOMPARE(t.project().letters().at(letter).seed, before);
}

namespace {
// Drags with the real view's mouse events from one scene point to another.
void dragScene(CanvasView *view, const QPointF &from, const QPointF &to, const std::function<void()> &afterEachMove = {})
{
    const QPoint a = view->mapFromScene(from), b = view->mapFromScene(to);
    QTest::mousePress(view->viewport(), Qt::LeftButton, {}, a);
    for (int step = 1; step <= 4; ++step) {
        const QPoint p = a + (b - a) * step / 4;
        QMouseEvent move(QEvent::MouseMove, QPointF(p), QPointF(view->viewport()->mapToGlobal(p)), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view->viewport(), &move);
        if (afterEachMove)
            afterEachMove();
    }
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, b);
}

// An on-curve node of a path that can be dragged `inward` px towards the path's centre and stays
// on screen: its element index, or -1.
int onCurveNode(const QPainterPath &path, CanvasView *view, double inward, QPointF *from, QPointF *to)
{
    const QPointF centre = path.boundingRect().center();
    const QRect area = view->viewport()->rect().adjusted(10, 10, -10, -10);
    for (int i = 0; i < path.elementCount(); ++i) {
        const QPainterPath::Element e = path.elementAt(i);
        if (e.type != QPainterPath::LineToElement && e.type != QPainterPath::MoveToElement)
            continue;
        const QPointF p(e.x, e.y);
        const QLineF towards(p, centre);
        if (towards.length() < 3 * inward)
            continue;
        const QPointF q = towards.pointAt(inward / towards.length());
        if (area.contains(view->mapFromScene(p)) && area.contains(view->mapFromScene(q))) {
            *from = p;
            *to = q;
            return i;
        }
    }
    return -1;
}
} // namespace

void TestMainWindow::dragSubregionNodeRematchesOnlyThatLetter()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    QAction *action = t.window.findChild<QAction *>(QStringLiteral("editNodesAction"));
    QVERIFY(action);
    action->trigger();
    QVERIFY(action->isChecked());
    const auto &project = t.project();
    const QVector<callipack::model::Subregion> regionsBefore = project.subregions();
    const QVector<callipack::model::WarpedGlyph> glyphsBefore = project.glyphs();

    // Subregion paths are potrace's: pick a subregion with an on-curve node to drag inwards.
    int region = -1, element = -1;
    QPointF from, to;
    for (int r = 0; r < regionsBefore.size() && element < 0; ++r) {
        const QPainterPath flat = regionsBefore[r].path;
        element = onCurveNode(flat, t.window.canvas(), 15.0, &from, &to);
        region = r;
        if (element < 0) { // curves only: use a curve's end point
            for (int i = 2; i < flat.elementCount() && element < 0; ++i)
                if (flat.elementAt(i).type == QPainterPath::CurveToDataElement
                    && flat.elementAt(i - 2).type == QPainterPath::CurveToElement) {
                    const QPointF p(flat.elementAt(i).x, flat.elementAt(i).y);
                    const QLineF towards(p, flat.boundingRect().center());
                    const QRect area = t.window.canvas()->viewport()->rect().adjusted(10, 10, -10, -10);
                    const QPointF q = towards.pointAt(15.0 / towards.length());
                    if (towards.length() > 45 && area.contains(t.window.canvas()->mapFromScene(p))
                        && area.contains(t.window.canvas()->mapFromScene(q))) {
                        element = i;
                        from = p;
                        to = q;
                    }
                }
        }
    }
    QVERIFY2(element >= 0, "no subregion node to drag on screen");
    // A click inside a subregion where no glyph is selects it.
    {
        const QRectF box = regionsBefore[region].path.boundingRect();
        QPointF inside;
        bool found = false;
        for (int y = 0; y < 40 && !found; ++y)
            for (int x = 0; x < 40 && !found; ++x) {
                const QPointF p(box.left() + box.width() * (x + 0.5) / 40, box.top() + box.height() * (y + 0.5) / 40);
                bool inGlyph = false;
                for (const auto &glyph : project.glyphs())
                    inGlyph = inGlyph || glyph.outline.contains(p);
                if (regionsBefore[region].path.contains(p) && !inGlyph
                    && t.window.canvas()->viewport()->rect().contains(t.window.canvas()->mapFromScene(p))) {
                    inside = p;
                    found = true;
                }
            }
        QVERIFY(found);
        QTest::mouseClick(t.window.canvas()->viewport(), Qt::LeftButton, {}, t.window.canvas()->mapFromScene(inside));
        QCOMPARE(t.window.nodeTool()->selectedTarget(), callipack::app::NodeEditTool::Target::Subregion);
        QCOMPARE(t.window.nodeTool()->selectedIndex(), region);
    }
    QCOMPARE(t.window.nodeTool()->nodePositions().size(), regionsBefore[region].path.elementCount());
    QCOMPARE(t.stack().count(), 0); // selecting is no edit

    // Live re-matching (issue 16, item 3): the glyph follows during the drag, matched on the
    // worker, and the release keeps the last live match of the final path.
    QVERIFY(t.window.nodeTool()->isLiveRematching());
    // Each move waits until the node tool's live re-match of it has arrived.
    callipack::app::NodeEditTool *tool = t.window.nodeTool();
    dragScene(t.window.canvas(), from, to, [tool] { QTRY_VERIFY_WITH_TIMEOUT(!tool->liveRematchPending(), 20000); });
    QCOMPARE(t.window.nodeTool()->liveRematches(), 4);
    QVERIFY(t.window.nodeTool()->lastRematchMilliseconds() > 0);
    qInfo("re-match of one letter during the drag: %.1f ms", t.window.nodeTool()->lastRematchMilliseconds());
    QVERIFY2(t.errors.messages.isEmpty(), qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
    QCOMPARE(t.stack().count(), 1);
    QVERIFY(t.stack().text(0).startsWith(QStringLiteral("Edit subregion of")));
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) // the user guide's picture
        guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-5-nodes.png"));
    const int letter = regionsBefore[region].letter;
    const QPainterPath::Element moved = project.subregions()[region].path.elementAt(element);
    QVERIFY2(QLineF(QPointF(moved.x, moved.y), to).length() < 2.0, "the node did not follow the mouse");
    for (int r = 0; r < regionsBefore.size(); ++r)
        if (r != region)
            QCOMPARE(project.subregions()[r], regionsBefore[r]);
    // Only that letter is re-matched: its glyph fits the new region, the others are untouched.
    const int g = project.glyphIndexOf(letter);
    QVERIFY(project.glyphs()[g].outline != glyphsBefore[g].outline);
    for (int i = 0; i < glyphsBefore.size(); ++i)
        if (i != g)
            QCOMPARE(project.glyphs()[i], glyphsBefore[i]);
    const auto regionsAfter = project.subregions();
    const auto glyphsAfter = project.glyphs();

    t.stack().undo();
    QCOMPARE(project.subregions(), regionsBefore);
    QCOMPARE(project.glyphs(), glyphsBefore);
    t.stack().redo();
    QCOMPARE(project.subregions(), regionsAfter);
    QCOMPARE(project.glyphs(), glyphsAfter);

    // A quick drag, released before the worker's results come: they are dropped, and the
    // glyph on the canvas is the one matched on release.
    t.stack().undo();
    t.window.nodeTool()->select(callipack::app::NodeEditTool::Target::Subregion, region);
    dragScene(t.window.canvas(), from, to);
    QTRY_VERIFY_WITH_TIMEOUT(!t.window.nodeTool()->liveRematchPending(), 20000);
    QTest::qWait(50); // any queued result delivered
    QCOMPARE(project.subregions(), regionsAfter);
    QCOMPARE(project.glyphs(), glyphsAfter);
    {
        QPainterPath shown = t.window.scene()->glyphItems().at(g)->path();
        QPainterPath model = project.glyphs()[g].outline;
        shown.setFillRule(Qt::OddEvenFill);
        model.setFillRule(Qt::OddEvenFill);
        QCOMPARE(shown, model);
    }

    // The same drag with live re-matching off gives the same result, matched on release.
    t.stack().undo();
    t.window.nodeTool()->setLiveRematching(false);
    t.window.nodeTool()->select(callipack::app::NodeEditTool::Target::Subregion, region);
    dragScene(t.window.canvas(), from, to);
    QCOMPARE(t.window.nodeTool()->liveRematches(), 0);
    QVERIFY(!t.window.nodeTool()->liveRematchPending());
    QCOMPARE(project.subregions(), regionsAfter);
    QCOMPARE(project.glyphs(), glyphsAfter);
    t.window.nodeTool()->setLiveRematching(true);
}

void TestMainWindow::dragGlyphNodeMarksItHandEdited()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    t.window.findChild<QAction *>(QStringLiteral("editNodesAction"))->trigger();
    const auto &project = t.project();
    const QVector<callipack::model::WarpedGlyph> before = project.glyphs();
    int g = -1, element = -1;
    QPointF from, to;
    for (int i = 0; i < before.size() && element < 0; ++i) {
        element = onCurveNode(before[i].outline, t.window.canvas(), 6.0, &from, &to);
        g = i;
    }
    QVERIFY2(element >= 0, "no glyph node to drag on screen");
    t.window.nodeTool()->select(callipack::app::NodeEditTool::Target::Glyph, g);
    dragScene(t.window.canvas(), from, to);
    QCOMPARE(t.stack().count(), 1);
    QVERIFY(t.stack().text(0).startsWith(QStringLiteral("Edit glyph")));
    QVERIFY(project.glyphs()[g].handEdited);
    QVERIFY(project.glyphs()[g].outline != before[g].outline);
    QCOMPARE(project.glyphs()[g].chosen, before[g].chosen);
    t.stack().undo();
    QCOMPARE(project.glyphs(), before);
    // Escape during a drag puts the node back and pushes nothing.
    t.window.nodeTool()->select(callipack::app::NodeEditTool::Target::Glyph, g);
    const QPoint a = t.window.canvas()->mapFromScene(from);
    QTest::mousePress(t.window.canvas()->viewport(), Qt::LeftButton, {}, a);
    QMouseEvent move(QEvent::MouseMove, QPointF(a + QPoint(8, 8)), QPointF(t.window.canvas()->viewport()->mapToGlobal(a + QPoint(8, 8))),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(t.window.canvas()->viewport(), &move);
    QTest::keyClick(t.window.canvas(), Qt::Key_Escape);
    QTest::mouseRelease(t.window.canvas()->viewport(), Qt::LeftButton, {}, a + QPoint(8, 8));
    QCOMPARE(t.stack().count(), 1); // only the undone edit, nothing new
    QCOMPARE(t.stack().index(), 0);
    QCOMPARE(project.glyphs(), before);
}

void TestMainWindow::pickingAPathShowsItsLetterAndANewProjectItsHistory()
{
    // A designer editing a glyph or a subregion with the Nodes tool sees that letter's
    // candidates in the Letters dock, not those of the letter picked before.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    t.window.findChild<QAction *>(QStringLiteral("editNodesAction"))->trigger();
    const auto &project = t.project();
    callipack::app::LettersWidget *letters = t.window.letters();
    CanvasView *view = t.window.canvas();
    auto click = [&](const QPointF &scene) {
        const QPoint at = view->mapFromScene(scene);
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, at);
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, at);
    };
    // A point well inside a path (inside it and a few pixels from its outline), if any.
    auto inside = [](const QPainterPath &path, const std::function<bool(const QPointF &)> &also) -> std::optional<QPointF> {
        const QRectF box = path.boundingRect();
        for (double y = box.top() + 2; y < box.bottom(); y += 2)
            for (double x = box.left() + 2; x < box.right(); x += 2) {
                const QPointF p(x, y);
                bool deep = path.contains(p);
                for (const QPointF d : {QPointF(4, 0), QPointF(-4, 0), QPointF(0, 4), QPointF(0, -4)})
                    deep = deep && path.contains(p + d);
                if (deep && also(p))
                    return p;
            }
        return std::nullopt;
    };
    const int g = project.glyphIndexOf(5);
    QVERIFY(g >= 0);
    letters->setCurrentLetter(0);
    const std::optional<QPointF> onGlyph = inside(project.glyphs()[g].outline, [](const QPointF &) { return true; });
    QVERIFY(onGlyph);
    click(*onGlyph);
    QCOMPARE(t.window.nodeTool()->selectedTarget(), callipack::app::NodeEditTool::Target::Glyph);
    QCOMPARE(letters->currentLetter(), 5);
    // A subregion where no glyph is: its letter.
    const int s = project.subregionIndexOf(2);
    QVERIFY(s >= 0);
    const std::optional<QPointF> onRegion = inside(project.subregions()[s].path, [&](const QPointF &p) {
        for (const callipack::model::WarpedGlyph &glyph : project.glyphs())
            if (glyph.outline.boundingRect().adjusted(-4, -4, 4, 4).contains(p))
                return false;
        return true;
    });
    QVERIFY2(onRegion, "no point of letter 2's subregion away from every glyph");
    click(*onRegion);
    QCOMPARE(t.window.nodeTool()->selectedTarget(), callipack::app::NodeEditTool::Target::Subregion);
    QCOMPARE(letters->currentLetter(), 2);
    QCOMPARE(t.stack().count(), 0); // picking is not an edit

    // File › New from Container Image starts a history of its own, named after the image (it
    // kept "<Opened sample>").
    t.stack().setClean();
    QVERIFY(t.window.startFromImage(QStringLiteral(CALLIPACK_SOURCE_DIR "/tests/data/silhouettes/Heart-1.png"), true));
    QCOMPARE(t.window.historyView()->emptyLabel(), QStringLiteral("<New from Heart-1.png>"));
}

void TestMainWindow::aLongTextIsSetWithoutFreezing()
{
    // A designer pasted a 1,840-letter text: Set Text froze the window for 25 s, the letters
    // table sizing every column over every row at each cell it filled. Now one Set Text of as
    // many letters takes well under a second (3 s allowed for a busy machine), and the table
    // holds a row per letter.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    QString text;
    while (text.size() < 2300)
        text += QStringLiteral("love is patient love is kind ");
    callipack::app::LettersWidget *dock = t.window.letters();
    dock->textEdit()->setPlainText(text.trimmed());
    QElapsedTimer timer;
    timer.start();
    QTest::mouseClick(dock->findChild<QPushButton *>(QStringLiteral("setText")), Qt::LeftButton);
    QCoreApplication::processEvents();
    const qint64 ms = timer.elapsed();
    const int letters = int(t.project().letters().size());
    QVERIFY2(letters > 1800 && letters <= 2000, qPrintable(QString::number(letters)));
    QCOMPARE(dock->letterTable()->topLevelItemCount(), letters);
    QVERIFY2(ms < 3000, qPrintable(QStringLiteral("Set Text of %1 letters took %2 ms").arg(letters).arg(ms)));
    QVERIFY(dock->letterTable()->columnWidth(0) > 0);
}

void TestMainWindow::photoToContainerWithStrokesAndSegmentation()
{
    // A photo from the shared segmentation data (tests/data/README.md) and its true mask, used
    // here only to know where to paint.
    const QString photo = QStringLiteral(CALLIPACK_SOURCE_DIR "/tests/data/segmentation/images/flower.png");
    const QImage truth = QImage(QStringLiteral(CALLIPACK_SOURCE_DIR "/tests/data/segmentation/gt/flower.png"))
                             .convertToFormat(QImage::Format_Grayscale8);
    QVERIFY(!truth.isNull());
    TestWindow t;
    QVERIFY(t.window.newFromImage(photo, false));
    QVERIFY(showAndWait(t.window));
    const auto &project = t.project();
    QCOMPARE(project.sourceImage().size(), truth.size());
    QVERIFY(project.container().isNull());
    QCOMPARE(t.stack().count(), 0);

    // The object's centre row inside the true mask, and a frame just inside the photo's border.
    double sx = 0, sy = 0, n = 0;
    for (int y = 0; y < truth.height(); ++y)
        for (int x = 0; x < truth.width(); ++x)
            if (qGray(truth.pixel(x, y)) > 127) {
                sx += x;
                sy += y;
                ++n;
            }
    QVERIFY(n > 0);
    const QPointF centre(sx / n, sy / n);
    CanvasView *view = t.window.canvas();
    QAction *object = t.window.findChild<QAction *>(QStringLiteral("objectBrushAction"));
    QAction *background = t.window.findChild<QAction *>(QStringLiteral("backgroundBrushAction"));
    QVERIFY(object && background);
    object->trigger();
    dragScene(view, centre - QPointF(20, 0), centre + QPointF(20, 0));
    background->trigger();
    const QRectF frame = QRectF(QPointF(0, 0), QSizeF(truth.size())).adjusted(6, 6, -6, -6);
    dragScene(view, frame.topLeft(), frame.topRight());
    dragScene(view, frame.bottomLeft(), frame.bottomRight());
    QCOMPARE(t.stack().count(), 3);
    QCOMPARE(project.strokes().size(), 3);
    QCOMPARE(project.strokes()[0].kind, callipack::model::Stroke::Kind::Foreground);
    QCOMPARE(project.strokes()[1].kind, callipack::model::Stroke::Kind::Background);
    QCOMPARE(t.window.scene()->strokeItems().size(), 3);

    // Segment on the worker thread: one history entry, a container where the object is.
    QSignalSpy finished(&t.window, &MainWindow::stageFinished);
    QVERIFY(t.window.segment());
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().first().toBool(), true);
    QVERIFY2(t.errors.messages.isEmpty(), qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
    QCOMPARE(t.stack().count(), 4);
    QVERIFY(!project.objectMask().isNull());
    QVERIFY(!project.container().isNull());
    qint64 agree = 0, total = 0;
    for (int y = 0; y < truth.height(); y += 3)
        for (int x = 0; x < truth.width(); x += 3) {
            const bool inside = qGray(project.container().pixel(x, y)) < 128;
            agree += inside == (qGray(truth.pixel(x, y)) > 127);
            ++total;
        }
    QVERIFY2(agree > 0.85 * total, qPrintable(QStringLiteral("%1 of %2 pixels agree with the truth").arg(agree).arg(total)));
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) // for looking at it, and the docs
        guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/segmented.png"));

    // The threshold control re-derives the container from the kept mask: a lower one grows it.
    QSpinBox *threshold = t.window.findChild<QSpinBox *>(QStringLiteral("threshold"));
    QVERIFY(threshold && threshold->isEnabled());
    const QImage before = project.container();
    auto inside = [](const QImage &c) {
        qint64 k = 0;
        for (int y = 0; y < c.height(); ++y)
            for (int x = 0; x < c.width(); ++x)
                k += qGray(c.pixel(x, y)) < 128;
        return k;
    };
    // The container is derived off the GUI thread (issue 15): setting the value returns at once
    // with the project unchanged, the answer arrives as one undo step.
    threshold->setValue(40);
    QCOMPARE(t.stack().count(), 4);
    QCOMPARE(project.containerSettings().threshold, 128);
    QCOMPARE(threshold->value(), 40); // the control keeps the value asked for meanwhile
    QTRY_COMPARE(t.stack().count(), 5);
    QCOMPARE(project.containerSettings().threshold, 40);
    QVERIFY(inside(project.container()) > inside(before));
    t.stack().undo();
    QCOMPARE(project.container(), before);
    QCOMPARE(threshold->value(), 128);
    // Values in quick succession (an arrow key held): only the last becomes the container, in
    // one step; typed digits are one value, applied on Return (issue 18: "135" was three steps).
    for (int v = 100; v >= 60; v -= 10)
        threshold->setValue(v);
    QVERIFY(t.window.containerJob()->waitForIdle(10000));
    QTRY_COMPARE(project.containerSettings().threshold, 60);
    QCOMPARE(t.stack().count(), 5);
    t.stack().undo();
    threshold->setFocus();
    threshold->selectAll();
    QTest::keyClicks(threshold, QStringLiteral("135"));
    QCOMPARE(threshold->value(), 128); // nothing applied while typing…
    QTest::keyClick(threshold, Qt::Key_Return);
    QTRY_COMPARE(project.containerSettings().threshold, 135); // …one change on Return
    QCOMPARE(t.stack().count(), 5);
    QCOMPARE(project.container(), callipack::io::containerFromObjectMask(project.objectMask(), project.containerSettings().blurSigma, 135));
    t.stack().undo();
    QCOMPARE(project.container(), before);
    // An undo while a container is on its way drops it: the controls show the project again.
    threshold->setValue(90);
    t.stack().undo(); // the segmentation
    QVERIFY(t.window.containerJob()->waitForIdle(10000));
    QTest::qWait(50);
    QCOMPARE(t.stack().index(), 3); // nothing pushed: the threshold step undone before stays to redo
    QCOMPARE(t.stack().count(), 5);
    t.stack().redo();
    QCOMPARE(project.container(), before);
    QCOMPARE(threshold->value(), 128);

    // Brightness (§3.1 as written, issue 15): one undo step sets the mode and its own threshold,
    // and the container is the object thresholded by how dark it is — within the silhouette's
    // reach, lighter parts of the elephant left out.
    QComboBox *mode = t.window.findChild<QComboBox *>(QStringLiteral("containerMode"));
    QVERIFY(mode && mode->isEnabled());
    mode->setCurrentIndex(mode->findData(int(callipack::model::ContainerMode::Brightness)));
    QCOMPARE(threshold->value(), 32); // at once
    QTRY_COMPARE(t.stack().index(), 5);
    QCOMPARE(t.stack().count(), 5);
    QCOMPARE(project.containerSettings().mode, callipack::model::ContainerMode::Brightness);
    QCOMPARE(threshold->value(), 32);
    QCOMPARE(project.container(), callipack::io::containerFromBrightness(project.sourceImage(), project.objectMask(),
                                                              project.containerSettings().blurSigma, 32));
    QVERIFY(project.container() != before);
    t.stack().undo();
    QCOMPARE(project.container(), before);
    QCOMPARE(mode->currentData().toInt(), int(callipack::model::ContainerMode::Silhouette));
    QCOMPARE(threshold->value(), 128);
}

void TestMainWindow::photoToExportedSvgAndPdf()
{
    // End to end through the window (slowest GUI case, ~2 s): photo → strokes → segment → word →
    // auto place → subdivide → warp & match → SVG and PDF, each stage one history entry. The
    // photo is the project's own (resources/sample/elephant-photo.png); with
    // CALLIPACK_SCREENSHOT_DIR set this case takes the user guide's screenshots.
    const QString photo = QStringLiteral(CALLIPACK_SOURCE_DIR "/resources/sample/elephant-photo.png");
    TestWindow t;
    QVERIFY(t.window.newFromImage(photo, false));
    QVERIFY(showAndWait(t.window));
    const QString shots = qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR");
    auto shoot = [&](const char *name) {
        if (!shots.isEmpty())
            guidePicture(t.window).save(shots + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png"));
    };
    CanvasView *view = t.window.canvas();
    t.window.findChild<QAction *>(QStringLiteral("objectBrushAction"))->trigger();
    dragScene(view, QPointF(180, 170), QPointF(420, 190));
    dragScene(view, QPointF(330, 260), QPointF(340, 330));
    t.window.findChild<QAction *>(QStringLiteral("backgroundBrushAction"))->trigger();
    dragScene(view, QPointF(10, 20), QPointF(590, 20));
    dragScene(view, QPointF(10, 400), QPointF(590, 400));
    dragScene(view, QPointF(220, 380), QPointF(280, 300));
    shoot("guide-1-strokes");
    StageWaiter run(t.window);
    QVERIFY(run(t.window.segment()));
    shoot("guide-2-segmented");
    t.window.findChild<QAction *>(QStringLiteral("moveToolAction"))->trigger();
    QVERIFY(t.window.setWord(QStringLiteral("elephant")));
    QVERIFY(run(t.window.autoPlaceLetters()));
    QVERIFY(run(t.window.subdivideRun()));
    shoot("guide-3-subdivided");
    QVERIFY(run(t.window.warpAndMatch()));
    shoot("guide-4-packed");
    QVERIFY2(t.errors.messages.isEmpty(), qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
    QCOMPARE(t.project().glyphs().size(), 8);
    // 5 strokes, segment, word, place, subdivide, match.
    QCOMPARE(t.stack().count(), 10);

    QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("elephant.svg")), pdf = dir.filePath(QStringLiteral("elephant.pdf"));
    QVERIFY(t.window.exportTo(svg, {}));
    QVERIFY(t.window.exportTo(pdf, {}));
    QFile file(svg);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    QCOMPARE(bytes.count("class=\"glyph\""), 8);
    QVERIFY(bytes.contains("viewBox=\"0 0 600 420\""));
    QFile pdfFile(pdf);
    QVERIFY(pdfFile.open(QIODevice::ReadOnly));
    QVERIFY(pdfFile.read(5) == "%PDF-");
    // Everything undoes back to the photo alone.
    while (t.stack().canUndo())
        t.stack().undo();
    QVERIFY(t.project().strokes().isEmpty());
    QVERIFY(t.project().container().isNull());
    QVERIFY(t.project().letters().isEmpty());
}

void TestMainWindow::newFromBadImageIsReportedAndKeepsTheDocument()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    const callipack::model::ProjectData before = t.project().data();
    QTemporaryDir dir;
    const QString text = dir.filePath(QStringLiteral("not-an-image.png"));
    QFile file(text);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("this is not a PNG");
    file.close();
    const QString blank = dir.filePath(QStringLiteral("blank.png"));
    QImage white(40, 30, QImage::Format_RGB32);
    white.fill(Qt::white);
    QVERIFY(white.save(blank));
    const QString rows[] = {text, dir.filePath(QStringLiteral("missing.png")), blank};
    for (const QString &name : rows) {
        t.errors.messages.clear();
        // The blank image is a fine photo but an empty container.
        const bool container = name == blank;
        QVERIFY(!t.window.newFromImage(name, container));
        QCOMPARE(t.errors.messages.size(), 1);
        QVERIFY2(!t.errors.messages.first().isEmpty(), qPrintable(name));
        QVERIFY(t.project().data() == before);
        QCOMPARE(t.window.document().fileName(), kSample);
    }
}

void TestMainWindow::recentFilesRevertAndDrops()
{
    QSettings().remove(QStringLiteral("recentFiles"));
    QTemporaryDir dir;
    const QString copy = dir.filePath(QStringLiteral("copy.callipack"));
    QVERIFY(QFile::copy(kSample, copy));
    TestWindow t;
    QVERIFY(t.window.openFile(copy));
    QCOMPARE(t.window.recentFiles(), QStringList{QFileInfo(copy).absoluteFilePath()});
    auto *recent = t.window.findChild<QMenu *>(QStringLiteral("recentMenu"));
    QVERIFY(recent);
    QVERIFY(recent->actions().first()->text().contains(QStringLiteral("copy.callipack")));

    // Revert drops an unsaved edit and reloads the file.
    QAction *revert = t.window.findChild<QAction *>(QStringLiteral("revertAction"));
    QVERIFY(revert && !revert->isEnabled());
    const callipack::model::ProjectData saved = t.project().data();
    t.window.setWord(QStringLiteral("cow"));
    QVERIFY(t.window.isWindowModified());
    QVERIFY(revert->isEnabled());
    QVERIFY(t.window.revertToSaved());
    QVERIFY(t.project().data() == saved);
    QVERIFY(!t.window.isWindowModified());

    // Dropping a silhouette starts a new document with it as the container; a photo as the photo.
    auto drop = [&](const QString &file) {
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(file)});
        QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&t.window, &enter);
        if (!enter.isAccepted())
            return false;
        QDropEvent event(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&t.window, &event);
        return true;
    };
    QVERIFY(drop(QStringLiteral(CALLIPACK_SOURCE_DIR "/tests/data/silhouettes/Heart-1.png")));
    QVERIFY(!t.project().container().isNull());
    QVERIFY(t.project().sourceImage().isNull());
    QVERIFY(drop(QStringLiteral(CALLIPACK_SOURCE_DIR "/resources/sample/elephant-photo.png")));
    QVERIFY(!t.project().sourceImage().isNull());
    QVERIFY(t.project().container().isNull());
    QVERIFY(drop(copy));
    QCOMPARE(t.window.document().fileName(), copy);
    QVERIFY(!drop(dir.filePath(QStringLiteral("notes.txt")))); // refused at the door
    QVERIFY2(t.errors.messages.isEmpty(), qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
}

void TestMainWindow::autosavesOfZombiesAndOtherProgramsAreOrphans()
{
    // An autosave's name carries its editor's pid. A designer who kills a hung editor and starts
    // it again at once may find the dead one a zombie (its /proc entry stays until its parent
    // reaps it), and a pid may be given to another program since: neither owns the file, and
    // the work must be offered for recovery. This process's own file and a live editor's are not.
    TestWindow t;
    const QString folder = QFileInfo(t.window.autosaveFile()).absolutePath();
    QVERIFY(QDir().mkpath(folder));
    QProcess other; // a live program that is not the editor
    other.start(QStringLiteral("sleep"), {QStringLiteral("30")});
    QVERIFY(other.waitForStarted(5000));
    const pid_t zombie = ::fork();
    if (zombie == 0)
        ::_exit(0);
    QVERIFY(zombie > 0);
    auto state = [](pid_t pid) {
        QFile stat(QStringLiteral("/proc/%1/stat").arg(pid));
        if (!stat.open(QIODevice::ReadOnly))
            return '?';
        const QByteArray line = stat.readAll();
        const qsizetype close = line.lastIndexOf(')');
        return close >= 0 && close + 2 < line.size() ? line[close + 2] : '?';
    };
    QTRY_COMPARE_WITH_TIMEOUT(state(zombie), 'Z', 5000);
    auto file = [&](qint64 pid) {
        const QString path = folder + QStringLiteral("/autosave-%1-7.callipack").arg(pid);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly))
            return QString();
        f.write("{}");
        return path;
    };
    const QString ofZombie = file(zombie), ofOther = file(other.processId()),
                  ofSelf = file(QCoreApplication::applicationPid());
    QVERIFY(!ofZombie.isEmpty() && !ofOther.isEmpty() && !ofSelf.isEmpty());
    const QStringList orphans = callipack::app::MainWindow::orphanedAutosaves();
    QVERIFY2(orphans.contains(ofZombie), "a zombie's autosave is left for recovery");
    QVERIFY2(orphans.contains(ofOther), "an autosave whose pid another program has now is left for recovery");
    QVERIFY2(!orphans.contains(ofSelf), "a running editor's own autosave is its own");
    ::waitpid(zombie, nullptr, 0);
    other.kill();
    other.waitForFinished(5000);
    for (const QString &path : {ofZombie, ofOther, ofSelf})
        QFile::remove(path);
}

void TestMainWindow::autosaveIsOfferedAfterACrash()
{
    QTemporaryDir dir;
    const QString copy = dir.filePath(QStringLiteral("work.callipack"));
    QVERIFY(QFile::copy(kSample, copy));
    QString autosave;
    callipack::model::ProjectData edited, saved;
    {
        TestWindow t;
        t.window.setAutosaveInterval(1);
        QCOMPARE(t.window.autosaveInterval(), 1);
        QVERIFY(t.window.openFile(copy));
        saved = t.project().data();
        QVERIFY(!t.window.autosaveNow()); // unmodified: nothing to keep
        QVERIFY(t.window.setWord(QStringLiteral("cow")));
        edited = t.project().data();
        autosave = t.window.autosaveFile();
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(autosave), 3000); // the timer wrote it
        // Undoing back to the saved state removes it again; redo, and it is written again.
        t.stack().undo();
        QVERIFY(!QFile::exists(autosave));
        t.stack().redo();
        QVERIFY(t.window.autosaveNow());
        // A crash: the window goes away without closing, so the autosave stays. Pretend it
        // belonged to a process that is gone (the name carries the pid).
        const QString orphan = QFileInfo(autosave).absolutePath() + QStringLiteral("/autosave-999999999-1.callipack");
        QFile::remove(orphan);
        QFile::remove(orphan + QStringLiteral(".origin"));
        QVERIFY(QFile::rename(autosave, orphan));
        QVERIFY(QFile::rename(autosave + QStringLiteral(".origin"), orphan + QStringLiteral(".origin")));
        autosave = orphan;
        t.stack().setClean(); // so that the window closes without asking
    }
    QVERIFY(QFile::exists(autosave));
    QVERIFY(callipack::app::MainWindow::orphanedAutosaves().contains(autosave));

    // The next start offers it; recovering shows the saved file with the work on top.
    TestWindow t;
    QStringList asked;
    t.window.setRecoveryPrompt([&asked](QWidget *, const QString &description) {
        asked << description;
        return true;
    });
    t.window.offerRecovery();
    QCOMPARE(asked.size(), 1);
    QVERIFY(asked.first().contains(QStringLiteral("work.callipack")));
    QVERIFY2(!asked.first().contains(QStringLiteral("in place of")), qPrintable(asked.first()));
    QVERIFY(!QFile::exists(autosave));
    QCOMPARE(t.window.document().fileName(), copy);
    QVERIFY(t.window.isWindowModified());
    QVERIFY(t.project().data() == edited);
    QCOMPARE(t.stack().count(), 1);
    QCOMPARE(t.stack().text(0), QStringLiteral("Recover unsaved changes"));
    t.stack().undo();
    QVERIFY(t.project().data() == saved);
    t.stack().redo();
    QVERIFY(t.window.saveTo(copy));
    QVERIFY(!QFile::exists(t.window.autosaveFile()));

    // Declining drops it. With another project open (the editor started with a file), the
    // question says that recovering would open the changes' project in its place.
    callipack::io::saveProject(edited, autosave, nullptr);
    TestWindow u;
    QVERIFY(u.window.openFile(kSample));
    QString question;
    u.window.setRecoveryPrompt([&question](QWidget *, const QString &description) {
        question = description;
        return false;
    });
    u.window.offerRecovery();
    QVERIFY(!QFile::exists(autosave));
    QVERIFY2(question.contains(QStringLiteral("in place of")) && question.contains(QFileInfo(kSample).fileName()), qPrintable(question));
    QCOMPARE(QFileInfo(u.window.document().fileName()), QFileInfo(kSample));
}

namespace {
// Draws a free-hand curve through scene points with the real view's mouse events.
void drawScene(CanvasView *view, const QVector<QPointF> &points)
{
    const QPoint first = view->mapFromScene(points.first());
    QTest::mousePress(view->viewport(), Qt::LeftButton, {}, first);
    for (int i = 1; i < points.size(); ++i) {
        const QPoint p = view->mapFromScene(points[i]);
        QMouseEvent move(QEvent::MouseMove, QPointF(p), QPointF(view->viewport()->mapToGlobal(p)), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view->viewport(), &move);
    }
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(points.last()));
}

// A closed loop of `n` points round a centre.
QVector<QPointF> loop(const QPointF &centre, double radius, int n = 24)
{
    QVector<QPointF> points;
    for (int i = 0; i <= n; ++i) {
        const double a = 2 * M_PI * i / n;
        points.append(centre + radius * QPointF(std::cos(a), std::sin(a)));
    }
    return points;
}

// The glyph layer as the canvas paints it over a scene rectangle (the letters layer, which
// shows the selection, left out).
QImage renderScene(CanvasScene *scene, const QRectF &rect)
{
    QImage image(200, 200, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setWindow(rect.toAlignedRect());
    QStyleOptionGraphicsItem option;
    for (QGraphicsPathItem *item : scene->glyphItems())
        item->paint(&painter, &option, nullptr);
    return image;
}
} // namespace

void TestMainWindow::lassosAndGuideCurvesAreOneEntryEach()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    const callipack::model::ProjectData start = t.project().data();
    CanvasView *view = t.window.canvas();
    const QPointF centre = t.window.scene()->drawingRect().center();
    // The sample's automatic placement left the trunk out: one automatic exclusion curve.
    const qsizetype before = t.project().constraints().size();
    QCOMPARE(before, 1);
    QVERIFY(t.project().constraints()[0].automatic);
    QCOMPARE(t.window.scene()->constraintItems().size(), before);

    // A forced cluster and an exclusion: one history entry each, drawn on the canvas.
    t.window.findChild<QAction *>(QStringLiteral("clusterLassoAction"))->trigger();
    drawScene(view, loop(centre, 40));
    QCOMPARE(t.stack().count(), 1);
    QCOMPARE(t.stack().text(0), QStringLiteral("Add forced cluster"));
    QCOMPARE(t.project().constraints().size(), before + 1);
    QCOMPARE(t.project().constraints()[before].kind, callipack::model::ConstraintCurve::Kind::ForcedCluster);
    QVERIFY(!t.project().constraints()[before].automatic);
    QVERIFY(t.project().constraints()[before].polygon.boundingRect().width() > 70);
    t.window.findChild<QAction *>(QStringLiteral("exclusionLassoAction"))->trigger();
    drawScene(view, loop(centre + QPointF(0, 120), 25));
    QCOMPARE(t.stack().count(), 2);
    QCOMPARE(t.project().constraints()[before + 1].kind, callipack::model::ConstraintCurve::Kind::Exclusion);
    QCOMPARE(t.window.scene()->constraintItems().size(), before + 2);
    // A click encloses nothing: no entry.
    drawScene(view, {centre, centre});
    QCOMPARE(t.stack().count(), 2);

    // A guide curve starts on a glyph's subregion and belongs to its letter.
    const callipack::model::Subregion region = t.project().subregions().first();
    const QRectF box = region.path.boundingRect();
    QPointF a, b;
    // Well inside the subregion (not at its edge, where the view's pixel grid may miss it): the
    // middle of its inside points along the box's middle line.
    QVector<QPointF> inside;
    for (int i = 0; i < 50; ++i) {
        const QPointF p = box.topLeft() + QPointF(box.width() * (i + 0.5) / 50, box.height() / 2);
        if (region.path.contains(p))
            inside.append(p);
    }
    QVERIFY(!inside.isEmpty());
    a = inside[inside.size() / 2];
    b = a + QPointF(box.width() / 3, box.height() / 6);
    t.window.findChild<QAction *>(QStringLiteral("guideCurveAction"))->trigger();
    drawScene(view, {a, (a + b) / 2, b});
    QVERIFY2(t.stack().count() == 3, qPrintable(t.window.statusBar()->currentMessage() + QStringLiteral(" at %1,%2").arg(a.x()).arg(a.y())));
    QVERIFY(t.stack().text(2).startsWith(QStringLiteral("Add guide curve to")));
    QCOMPARE(t.project().letters()[region.letter].style.guideCurves.size(), 1);
    QCOMPARE(t.window.scene()->guideItems().size(), 1);
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) // the user guide's picture
        guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-3-constraints.png"));
    // Off every letter: nothing, and the status bar says why.
    drawScene(view, {QPointF(-50, -50), QPointF(-20, -40)});
    QCOMPARE(t.stack().count(), 3);
    // The Style dock's Clear Guides removes it (one entry), undo brings it back.
    QVERIFY(t.window.styleWidget()->clearGuides());
    QCOMPARE(t.stack().count(), 4);
    QVERIFY(t.project().letters()[region.letter].style.guideCurves.isEmpty());
    QVERIFY(!t.window.styleWidget()->clearGuides()); // nothing left to clear
    t.stack().undo();
    QCOMPARE(t.project().letters()[region.letter].style.guideCurves.size(), 1);

    // Subdivision takes the constraints: the exclusion's pixels are in no subregion.
    QVERIFY(t.window.subdivideStep());
    QSignalSpy finished(&t.window, &MainWindow::stageFinished);
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().first().toBool(), true);
    const QPointF excluded = centre + QPointF(0, 120);
    if (t.project().container().pixelColor(excluded.toPoint()).black() > 128) // inside the container
        for (const auto &r : t.project().subregions())
            QVERIFY2(!r.path.contains(excluded), "an excluded pixel is in a subregion");

    // Stages › Clear Constraint Curves is one entry; undoing everything gives the sample back.
    t.window.findChild<QAction *>(QStringLiteral("clearConstraintsAction"))->trigger();
    QVERIFY(t.project().constraints().isEmpty());
    while (t.stack().canUndo())
        t.stack().undo();
    QVERIFY(t.project().data() == start);
    QCOMPARE(t.window.scene()->constraintItems().size(), before);
    QVERIFY(t.window.scene()->guideItems().isEmpty());
}

void TestMainWindow::styleDockStylesTheSelectionOrAll()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    const callipack::model::ProjectData start = t.project().data();
    callipack::app::StyleWidget *style = t.window.styleWidget();
    QVERIFY(style);
    QCOMPARE(style->targets().size(), t.project().letters().size()); // nothing selected: all

    // Select one letter on the canvas: the dock edits only it.
    const int letter = t.project().glyphs().first().letter;
    t.window.scene()->letterItems()[letter]->setSelected(true);
    QCOMPARE(style->targets(), QVector<int>{letter});
    QVERIFY(style->findChild<QLabel *>(QStringLiteral("styleTargets"))->text().startsWith(QStringLiteral("Selected")));

    const QRectF where = t.project().glyphs().first().outline.boundingRect().adjusted(-4, -4, 4, 4);
    const QRectF elsewhere = t.project().glyphs().last().outline.boundingRect().adjusted(-4, -4, 4, 4);
    const QImage solid = renderScene(t.window.scene(), where);
    const QImage otherBefore = renderScene(t.window.scene(), elsewhere);

    // Choose "Rough outline" with the keyboard in the dock's combo.
    auto *combo = style->findChild<QComboBox *>(QStringLiteral("styleCombo"));
    QVERIFY(combo);
    const int rough = combo->findData(QStringLiteral("style-rough"));
    QVERIFY(rough >= 0);
    combo->setFocus();
    while (combo->currentIndex() != rough)
        QTest::keyClick(combo, combo->currentIndex() < rough ? Qt::Key_Down : Qt::Key_Up);
    QCOMPARE(t.project().letters()[letter].style.styleId, QStringLiteral("style-rough"));
    for (int i = 0; i < t.project().letters().size(); ++i)
        if (i != letter)
            QCOMPARE(t.project().letters()[i].style, start.letters[i].style);
    QVERIFY(t.stack().text(t.stack().count() - 1).contains(QStringLiteral("Rough outline")));
    // The canvas draws it through the plugin: that glyph looks different, the others do not.
    QVERIFY(renderScene(t.window.scene(), where) != solid);
    QCOMPARE(renderScene(t.window.scene(), elsewhere), otherBefore);

    // A parameter of the letter: arrow steps merge into one entry, closed by editingFinished.
    const int entries = t.stack().count();
    auto *amplitude = qobject_cast<QDoubleSpinBox *>(style->form()->editor(QStringLiteral("amplitude")));
    QVERIFY(amplitude);
    const double before = amplitude->value();
    amplitude->setFocus();
    QTest::keyClick(amplitude, Qt::Key_Up);
    QTest::keyClick(amplitude, Qt::Key_Up);
    QMetaObject::invokeMethod(amplitude, "editingFinished");
    QCOMPARE(t.stack().count(), entries + 1);
    QVERIFY(t.project().letters()[letter].style.parameters.value(QStringLiteral("amplitude")).toDouble() > before);

    // No selection: the style goes to every letter at once, one entry.
    t.window.scene()->clearSelection();
    QCOMPARE(style->targets().size(), t.project().letters().size());
    QVERIFY(style->setStyle(QStringLiteral("style-streamlines")));
    QCOMPARE(t.stack().count(), entries + 2);
    for (const auto &l : t.project().letters())
        QCOMPARE(l.style.styleId, QStringLiteral("style-streamlines"));
    QVERIFY(renderScene(t.window.scene(), elsewhere) != otherBefore);
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) { // the user guide's picture
        t.window.findChild<QDockWidget *>(QStringLiteral("styleDock"))->raise();
        QTest::qWait(50); // the form's new editors show from the event loop
        guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-6-style.png"));
    }

    // A style's enum parameter is a combo box of its choices: style-engraving's pattern, whose
    // change is one entry and redraws the glyphs (issue 17: a bundled style on the SDK's helpers).
    const QImage streamlined = renderScene(t.window.scene(), elsewhere);
    QVERIFY(style->setStyle(QStringLiteral("style-engraving")));
    QCOMPARE(t.stack().count(), entries + 3);
    QTest::qWait(50); // the form's new editors show from the event loop
    auto *pattern = qobject_cast<QComboBox *>(style->form()->editor(QStringLiteral("pattern")));
    QVERIFY(pattern);
    QCOMPARE(pattern->count(), 3);
    const QImage hatched = renderScene(t.window.scene(), elsewhere);
    QVERIFY(hatched != streamlined);
    pattern->setCurrentIndex(pattern->findText(QStringLiteral("stipple")));
    QCOMPARE(t.stack().count(), entries + 4);
    for (const auto &l : t.project().letters())
        QCOMPARE(l.style.parameters.value(QStringLiteral("pattern")).toString(), QStringLiteral("stipple"));
    QVERIFY(renderScene(t.window.scene(), elsewhere) != hatched);

    while (t.stack().canUndo())
        t.stack().undo();
    QVERIFY(t.project().data() == start);
    QCOMPARE(renderScene(t.window.scene(), where), solid);
}

void TestMainWindow::layersDockHidesAndLocks()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    using Layer = CanvasScene::Layer;
    CanvasScene *scene = t.window.scene();
    callipack::app::LayersWidget *layers = t.window.layers();
    QVERIFY(layers);

    // Visibility: the dock's check box, the scene and View › Layers agree.
    QTreeWidgetItem *subregions = layers->item(Layer::Subregions);
    QVERIFY(subregions);
    QCOMPARE(subregions->checkState(0), Qt::Checked);
    subregions->setCheckState(0, Qt::Unchecked);
    QVERIFY(!scene->isLayerVisible(Layer::Subregions));
    QAction *menuItem = nullptr;
    for (QAction *a : t.window.findChildren<QAction *>())
        if (a->text() == CanvasScene::layerName(Layer::Subregions) && a->isCheckable())
            menuItem = a;
    QVERIFY(menuItem);
    QVERIFY(!menuItem->isChecked());
    menuItem->trigger();
    QVERIFY(scene->isLayerVisible(Layer::Subregions));
    QCOMPARE(subregions->checkState(0), Qt::Checked);
    QVERIFY(layers->item(Layer::Photo)->data(1, Qt::CheckStateRole).isNull()); // not lockable

    // A locked letters layer: a drag moves nothing (a click still selects).
    layers->item(Layer::Letters)->setCheckState(1, Qt::Checked);
    QVERIFY(scene->isLayerLocked(Layer::Letters));
    QPoint grab;
    const int letter = grabbableLetter(t.window, QPoint(40, 25), &grab);
    QVERIFY(letter >= 0);
    const QPointF seed = t.project().letters()[letter].seed.position;
    dragOnViewport(t.window.canvas()->viewport(), grab, QPoint(40, 25), 5);
    QCOMPARE(t.project().letters()[letter].seed.position, seed);
    QCOMPARE(t.stack().count(), 0);

    // A locked subregions layer: the node tool does not pick a subregion.
    layers->item(Layer::Subregions)->setCheckState(1, Qt::Checked);
    layers->item(Layer::Glyphs)->setCheckState(1, Qt::Checked);
    t.window.findChild<QAction *>(QStringLiteral("editNodesAction"))->trigger();
    const QPainterPath region = t.project().subregions().first().path;
    QPointF inside = region.boundingRect().center();
    for (int i = 0; i < 400 && !region.contains(inside); ++i)
        inside = region.boundingRect().topLeft()
            + QPointF(region.boundingRect().width() * ((i % 20) + 0.5) / 20, region.boundingRect().height() * ((i / 20) + 0.5) / 20);
    QTest::mouseClick(t.window.canvas()->viewport(), Qt::LeftButton, {}, t.window.canvas()->mapFromScene(inside));
    QCOMPARE(t.window.nodeTool()->selectedTarget(), callipack::app::NodeEditTool::Target::None);
    // Unlocked again, the same click selects.
    layers->item(Layer::Subregions)->setCheckState(1, Qt::Unchecked);
    layers->item(Layer::Glyphs)->setCheckState(1, Qt::Unchecked);
    QTest::mouseClick(t.window.canvas()->viewport(), Qt::LeftButton, {}, t.window.canvas()->mapFromScene(inside));
    QVERIFY(t.window.nodeTool()->selectedTarget() != callipack::app::NodeEditTool::Target::None);

    // A locked container layer refuses re-segmentation.
    layers->item(Layer::Container)->setCheckState(1, Qt::Checked);
    QVERIFY(!t.window.findChild<QAction *>(QStringLiteral("segmentAction"))->isEnabled());
}

void TestMainWindow::preferencesStartNewProjectsCandidatesEditThisOne()
{
    TestWindow t;
    using callipack::app::Preferences;
    using callipack::app::PreferencesDialog;
    const auto check = [&t](const QString &face) { return t.window.typefaceProblem(face); };
    QVERIFY(t.window.typefaceProblem(QStringLiteral("DejaVu Sans:style=Bold")).isEmpty());
    QVERIFY(!t.window.typefaceProblem(QStringLiteral("No Such Family Anywhere")).isEmpty());

    // The dialog: stored values shown; an unusable entry refused; an empty list is not accepted.
    PreferencesDialog dialog(Preferences::load(t.window.pluginRegistry()), t.window.pluginRegistry(), check);
    callipack::app::TypefaceListEditor *faces = dialog.typefaceEditor();
    QCOMPARE(faces->typefaces(), callipack::model::defaultTypefaces());
    QVERIFY(!faces->addTypeface(QStringLiteral("No Such Family Anywhere")));
    QVERIFY(faces->addTypeface(QStringLiteral("DejaVu Sans:style=Bold")));
    QCOMPARE(faces->typefaces().last(), QStringLiteral("DejaVu Sans:style=Bold"));
    auto *remove = faces->findChild<QPushButton *>(QStringLiteral("removeTypeface"));
    auto *list = faces->findChild<QListWidget *>(QStringLiteral("typefaceList"));
    while (list->count() > 0) {
        list->setCurrentRow(0);
        remove->click();
    }
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Rejected)); // still open, saying why
    QVERIFY(dialog.findChild<QLabel *>(QStringLiteral("problem"))->isVisibleTo(&dialog));
    QVERIFY(faces->addTypeface(QStringLiteral("DejaVu Sans:style=Bold")));
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) { // the user guide's picture
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        dialog.grab().save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-preferences.png"));
    }
    dialog.findChild<QDoubleSpinBox *>(QStringLiteral("alpha"))->setValue(1.5);
    dialog.findChild<QSpinBox *>(QStringLiteral("autosaveSeconds"))->setValue(30);
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Accepted));

    // Applied: the autosave interval at once, the rest to every new project.
    t.window.applyPreferences(dialog.preferences());
    QCOMPARE(t.window.autosaveInterval(), 30);
    QVERIFY(t.window.newFile());
    QCOMPARE(t.project().typefaces(), QStringList{QStringLiteral("DejaVu Sans:style=Bold")});
    QCOMPARE(t.project().stageParameters(QStringLiteral("match-shapecontext")).value(QStringLiteral("alpha")).toDouble(), 1.5);
    QVERIFY(!t.project().stageParameters(QStringLiteral("match-shapecontext")).contains(QStringLiteral("beta")));
    QCOMPARE(t.stack().count(), 0); // a starting point, not an edit
    {
        MainWindow second; // a new window reads them too
        QCOMPARE(second.document().project().typefaces(), QStringList{QStringLiteral("DejaVu Sans:style=Bold")});
    }

    // Stages › Typefaces & Cases edits the open project: one entry, undoable; bad input refused.
    QVERIFY(t.window.openFile(kSample));
    const QStringList sampleFaces = t.project().typefaces();
    QVERIFY(!t.window.setCandidates({QStringLiteral("No Such Family Anywhere")}, true, true));
    QCOMPARE(t.errors.messages.size(), 1);
    QVERIFY(!t.window.setCandidates(sampleFaces, false, false));
    QVERIFY(t.window.setCandidates({QStringLiteral("DejaVu Serif:bold")}, true, false));
    QCOMPARE(t.stack().count(), 1);
    QCOMPARE(t.project().typefaces(), QStringList{QStringLiteral("DejaVu Serif:bold")});
    QVERIFY(!t.project().data().tryUpperCase);
    t.stack().undo();
    QCOMPARE(t.project().typefaces(), sampleFaces);
    QVERIFY(t.project().data().tryUpperCase);

    QSettings().remove(QStringLiteral("newProject"));
    QSettings().remove(QStringLiteral("autosave"));
}

void TestMainWindow::constraintCurvesAreNodeEdited()
{
    // Issue 13, item 2 (b): the exclusions Auto Place draws round thin parts are "editable
    // exclusion curves" — they could only be deleted. The Nodes tool edits any constraint curve
    // now: a click inside the sample's automatic exclusion (the trunk, where no subregion is)
    // selects it, a node drag is one undo entry, and the curve becomes the designer's.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    QCOMPARE(t.project().constraints().size(), 1);
    const callipack::model::ConstraintCurve before = t.project().constraints()[0];
    QVERIFY(before.automatic);
    t.window.findChild<QAction *>(QStringLiteral("editNodesAction"))->trigger();
    callipack::app::NodeEditTool *tool = t.window.nodeTool();
    CanvasView *view = t.window.canvas();
    const double zoom = view->transform().m11();

    // A point inside the curve, off its outline, in no subregion and no glyph.
    QPainterPath taken;
    for (const auto &r : t.project().subregions())
        taken.addPath(r.path);
    for (const auto &g : t.project().glyphs())
        taken.addPath(g.outline);
    const QPainterPath curvePath = callipack::app::constraintDrawingPath(before.polygon);
    QPainterPathStroker near;
    near.setWidth(24 / zoom);
    const QPainterPath nearOutline = near.createStroke(curvePath);
    QPointF inside;
    bool found = false;
    const QRectF box = curvePath.boundingRect();
    for (double y = box.top(); y < box.bottom() && !found; y += 1.0)
        for (double x = box.left(); x < box.right() && !found; x += 1.0) {
            const QPointF p(x, y);
            if (curvePath.contains(p) && !taken.contains(p) && !nearOutline.contains(p)) {
                inside = p;
                found = true;
            }
        }
    QVERIFY(found);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(inside));
    QCOMPARE(tool->selectedTarget(), callipack::app::NodeEditTool::Target::Constraint);
    QCOMPARE(tool->selectedIndex(), 0);
    QCOMPARE(tool->nodePositions().size(), curvePath.elementCount());

    // Drag its first node 12 screen pixels right: one entry, that node moved, the others not.
    const QPointF node = before.polygon.first();
    const QPoint from = view->mapFromScene(node);
    QTest::mousePress(view->viewport(), Qt::LeftButton, {}, from);
    QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(12, 0)), view->viewport()->mapToGlobal(QPointF(from + QPoint(12, 0))),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view->viewport(), &move);
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, from + QPoint(12, 0));
    QCOMPARE(t.stack().count(), 1);
    QCOMPARE(t.stack().text(0), QStringLiteral("Edit exclusion"));
    const callipack::model::ConstraintCurve edited = t.project().constraints()[0];
    QVERIFY(!edited.automatic); // the designer's now: Auto Place keeps it
    QCOMPARE(edited.kind, before.kind);
    QCOMPARE(edited.polygon.size(), before.polygon.size());
    QVERIFY2(std::abs(edited.polygon.first().x() - node.x() - 12 / zoom) < 1.5 / zoom,
             qPrintable(QStringLiteral("%1 → %2").arg(node.x()).arg(edited.polygon.first().x())));
    for (int i = 1; i < before.polygon.size(); ++i)
        QCOMPARE(edited.polygon[i], before.polygon[i]);

    // Delete a node (selected by a click on it): one entry, one node fewer.
    const QPoint second = view->mapFromScene(edited.polygon[before.polygon.size() / 2]);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, second);
    QVERIFY(tool->selectedNode() >= 0);
    view->setFocus();
    QTest::keyClick(view, Qt::Key_Delete);
    QCOMPARE(t.stack().count(), 2);
    QCOMPARE(t.stack().text(1), QStringLiteral("Delete node of exclusion"));
    QCOMPARE(t.project().constraints()[0].polygon.size(), before.polygon.size() - 1);
    // S does nothing on a polygon.
    QTest::keyClick(view, Qt::Key_S);
    QCOMPARE(t.stack().count(), 2);

    // Undo puts the automatic curve back exactly.
    t.stack().undo();
    t.stack().undo();
    QCOMPARE(t.project().constraints()[0], before);

    // A locked Constraint Curves layer: no edit.
    t.window.scene()->setLayerLocked(callipack::app::CanvasScene::Layer::Constraints, true);
    tool->select(callipack::app::NodeEditTool::Target::Constraint, 0);
    QTest::mousePress(view->viewport(), Qt::LeftButton, {}, from);
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, from + QPoint(12, 0));
    QCOMPARE(t.stack().index(), 0);
    QCOMPARE(t.project().constraints()[0], before);
}

void TestMainWindow::insertDeleteAndSmoothNodesAreOneEntryEach()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    t.window.findChild<QAction *>(QStringLiteral("editNodesAction"))->trigger();
    const auto regionsBefore = t.project().subregions();
    const auto glyphsBefore = t.project().glyphs();
    callipack::app::NodeEditTool *tool = t.window.nodeTool();
    CanvasView *view = t.window.canvas();
    const QRect area = view->viewport()->rect().adjusted(20, 20, -20, -20);

    // A point on a subregion's outline, on screen and away from its nodes.
    int region = -1;
    QPointF onOutline;
    for (int r = 0; r < regionsBefore.size() && region < 0; ++r) {
        const QPainterPath &path = regionsBefore[r].path;
        for (int k = 1; k < 40 && region < 0; ++k) {
            const QPointF p = path.pointAtPercent(k / 40.0);
            bool nearNode = false;
            for (int i = 0; i < path.elementCount(); ++i)
                nearNode = nearNode || QLineF(p, QPointF(path.elementAt(i).x, path.elementAt(i).y)).length() * view->transform().m11() < 14;
            if (!nearNode && area.contains(view->mapFromScene(p))) {
                region = r;
                onOutline = p;
            }
        }
    }
    QVERIFY(region >= 0);
    tool->select(callipack::app::NodeEditTool::Target::Subregion, region);
    const int elements = regionsBefore[region].path.elementCount();

    // Double-click on the outline: a node there, one entry, the letter re-matched alike.
    QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, view->mapFromScene(onOutline));
    QVERIFY2(t.errors.messages.isEmpty(), qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
    QCOMPARE(t.stack().count(), 1);
    QVERIFY(t.stack().text(0).startsWith(QStringLiteral("Insert node in subregion of")));
    QCOMPARE(tool->selectedTarget(), callipack::app::NodeEditTool::Target::Subregion);
    QVERIFY(t.project().subregions()[region].path.elementCount() > elements);
    const int node = tool->selectedNode();
    QVERIFY(node >= 0);
    const QPainterPath::Element inserted = t.project().subregions()[region].path.elementAt(node);
    QVERIFY(QLineF(QPointF(inserted.x, inserted.y), onOutline).length() * view->transform().m11() < 9);

    // S toggles it (a node inserted in a smooth curve is smooth: it becomes a corner).
    view->setFocus();
    QTest::keyClick(view, Qt::Key_S);
    QCOMPARE(t.stack().count(), 2);
    QVERIFY(t.stack().text(1).startsWith(QStringLiteral("Make node of subregion of")));
    // Delete removes it.
    QTest::keyClick(view, Qt::Key_Delete);
    QCOMPARE(t.stack().count(), 3);
    QVERIFY(t.stack().text(2).startsWith(QStringLiteral("Delete node of subregion of")));
    QCOMPARE(t.project().subregions()[region].path.elementCount(), elements);
    for (int r = 0; r < regionsBefore.size(); ++r)
        if (r != region)
            QCOMPARE(t.project().subregions()[r], regionsBefore[r]);

    while (t.stack().canUndo())
        t.stack().undo();
    QCOMPARE(t.project().subregions(), regionsBefore);
    QCOMPARE(t.project().glyphs(), glyphsBefore);
}

void TestMainWindow::rematchingAHandEditedGlyphAsksFirst()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    // Hand-edit one glyph (moved a little), then warp & match everything.
    const int g = 0;
    const int letter = t.project().glyphs()[g].letter;
    const QPainterPath edited = QTransform::fromTranslate(3, 2).map(t.project().glyphs()[g].outline);
    t.stack().push(new callipack::commands::EditGlyphOutlineCommand(&t.window.document().project(), g, edited, true));
    QVERIFY(t.project().glyphs()[g].handEdited);
    const auto editedGlyph = t.project().glyphs()[g];
    QSignalSpy finished(&t.window, &MainWindow::stageFinished);

    // A run over the whole text keeps it without asking (issue 18: a hand edit is a lock).
    QVERIFY(t.window.warpAndMatch());
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.takeFirst().first().toBool(), true);
    QCOMPARE(t.handEdits.asked.size(), 0);
    QCOMPARE(t.project().glyphs()[t.project().glyphIndexOf(letter)], editedGlyph);
    QCOMPARE(t.stack().text(t.stack().count() - 1), QStringLiteral("Warp & match %1 letters").arg(t.project().letters().size() - 1));
    QVERIFY(t.window.statusBar()->currentMessage().contains(QStringLiteral("1 locked glyph kept")));

    // Letters selected on purpose, the locked one among them: asked. Cancel: nothing runs.
    t.window.findChild<QAction *>(QStringLiteral("selectAllAction"))->trigger();
    QCOMPARE(t.window.selectedLetters().size(), t.project().letters().size());
    t.handEdits.answer = QMessageBox::Cancel;
    QVERIFY(!t.window.warpAndMatch());
    QCOMPARE(t.handEdits.asked.size(), 1);
    QVERIFY(t.handEdits.asked.first().contains(callipack::model::codePointToString(t.project().letters()[letter].character)));

    // Keep my edits: the others are matched, the edited glyph stays as it is.
    t.handEdits.answer = QMessageBox::No;
    QVERIFY(t.window.warpAndMatch());
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.takeFirst().first().toBool(), true);
    QCOMPARE(t.project().glyphs()[t.project().glyphIndexOf(letter)], editedGlyph);
    QCOMPARE(t.stack().text(t.stack().count() - 1), QStringLiteral("Warp & match %1 letters").arg(t.project().letters().size() - 1));

    // Re-match all: it is replaced by a fresh, unedited warp.
    t.handEdits.answer = QMessageBox::Yes;
    QVERIFY(t.window.warpAndMatch());
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.takeFirst().first().toBool(), true);
    QVERIFY(!t.project().glyphs()[t.project().glyphIndexOf(letter)].handEdited);
    QCOMPARE(t.handEdits.asked.size(), 3);

    // A subregion edit of a hand-edited letter asks too (answered No: the glyph is kept).
    t.stack().undo(); // back to the hand-edited glyph
    QVERIFY(t.project().glyphs()[t.project().glyphIndexOf(letter)].handEdited);
    t.window.findChild<QAction *>(QStringLiteral("editNodesAction"))->trigger();
    int region = -1;
    for (int r = 0; r < t.project().subregions().size(); ++r)
        if (t.project().subregions()[r].letter == letter)
            region = r;
    QVERIFY(region >= 0);
    t.window.nodeTool()->select(callipack::app::NodeEditTool::Target::Subregion, region);
    t.handEdits.answer = QMessageBox::No;
    const QPainterPath path = t.project().subregions()[region].path;
    QVERIFY(t.window.nodeTool()->insertNodeAt(path.pointAtPercent(0.37), 3.0));
    QCOMPARE(t.handEdits.asked.size(), 4);
    QCOMPARE(t.project().glyphs()[t.project().glyphIndexOf(letter)], editedGlyph);
}

void TestMainWindow::locksSurviveWarpAndMatchAndSubdivision()
{
    // Issue 18: a candidate picked in the browser and a glyph edited by hand are locks that
    // Warp & Match and a new subdivision keep (re-fitted or as they are, asked once).
    QSettings().remove(QStringLiteral("stages/lockedGlyphsOnSubdivide"));
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    StageWaiter run(t.window);
    const auto &project = t.project();
    QVERIFY(project.glyphs().size() >= 3);

    // Pick another candidate for one letter: locked, with a lock in the letters list.
    const int picked = 1;
    callipack::app::LettersWidget *letters = t.window.letters();
    letters->setCurrentLetter(picked);
    const auto before = project.glyphs()[project.glyphIndexOf(picked)];
    int row = -1;
    for (int r = 1; r < before.candidates.size() && row < 0; ++r)
        if (!before.candidates[r].torn && before.candidates[r].fontFamily != before.chosen.fontFamily)
            row = r;
    QVERIFY(row > 0);
    QString error;
    QVERIFY2(letters->chooseCandidate(row, &error), qPrintable(error));
    const auto pickedGlyph = project.glyphs()[project.glyphIndexOf(picked)];
    QVERIFY(pickedGlyph.locked);
    QCOMPARE(pickedGlyph.chosen.fontFamily, before.candidates[row].fontFamily);
    QVERIFY(letters->letterTable()->topLevelItem(picked)->data(0, Qt::UserRole + 1).toBool());
    QVERIFY(!letters->letterTable()->topLevelItem(0)->data(0, Qt::UserRole + 1).toBool());

    // A new word after it keeps the pick (the text edit keeps what was made of unchanged words).
    const QString text = project.text();
    QVERIFY(t.window.setWord(text + QStringLiteral(" rose")));
    QCOMPARE(project.glyphs()[project.glyphIndexOf(picked)], pickedGlyph);
    t.stack().undo();
    QCOMPARE(project.text(), text);

    // Edit another by hand.
    const int edited = 2;
    const int ge = project.glyphIndexOf(edited);
    const QPainterPath editedOutline = QTransform::fromTranslate(2, 1).map(project.glyphs()[ge].outline);
    t.stack().push(new callipack::commands::EditGlyphOutlineCommand(&t.window.document().project(), ge, editedOutline, true));

    // Warp & Match over the whole text: both kept as they are, no question.
    QVERIFY(run(t.window.warpAndMatch()));
    QCOMPARE(t.handEdits.asked.size(), 0);
    QCOMPARE(project.glyphs()[project.glyphIndexOf(picked)], pickedGlyph);
    QCOMPARE(project.glyphs()[project.glyphIndexOf(edited)].outline, editedOutline);
    QVERIFY(t.window.statusBar()->currentMessage().contains(QStringLiteral("2 locked glyphs kept")));

    // Subdivide: asked once about the two; Re-fit warps the pick into its new subregion in the
    // same typeface and case and carries the hand edit with its subregion. The others go.
    // (Moving their seeds first, so their new subregions differ.)
    t.stack().push(new callipack::commands::NudgeLettersCommand(&t.window.document().project(), {picked, edited}, QPointF(9, 4)));
    const QVector<callipack::model::Subregion> oldRegions = project.subregions();
    const int beforeSubdivide = t.stack().count();
    QVERIFY(run(t.window.subdivideRun()));
    QCOMPARE(t.lockedGlyphs.asked, QVector<int>{2});
    QCOMPARE(t.stack().count(), beforeSubdivide + 1); // one undo step for all of it
    QVERIFY2(t.stack().text(t.stack().count() - 1).contains(QStringLiteral("locked glyphs re-fitted")),
             qPrintable(t.stack().text(t.stack().count() - 1)));
    QCOMPARE(project.glyphs().size(), 2);
    const auto refitPick = project.glyphs()[project.glyphIndexOf(picked)];
    QVERIFY(refitPick.locked);
    QVERIFY(refitPick.chosen.sameGlyphAs(pickedGlyph.chosen));
    const QPainterPath newRegion = project.subregions()[project.subregionIndexOf(picked)].path;
    QVERIFY(newRegion != oldRegions[project.subregionIndexOf(picked)].path);
    const double ink = callipack::geometry::filledArea(refitPick.outline);
    QVERIFY(callipack::geometry::filledArea(refitPick.outline.subtracted(newRegion)) < 0.02 * ink);
    const auto refitEdit = project.glyphs()[project.glyphIndexOf(edited)];
    QVERIFY(refitEdit.handEdited);
    QCOMPARE(refitEdit.outline.elementCount(), editedOutline.elementCount()); // the designer's nodes, moved
    const QPainterPath editedRegion = project.subregions()[project.subregionIndexOf(edited)].path;
    QVERIFY(callipack::geometry::filledArea(refitEdit.outline.subtracted(editedRegion))
            <= 0.011 * callipack::geometry::filledArea(refitEdit.outline) + 1.0);
    QVERIFY(t.window.statusBar()->currentMessage().contains(QStringLiteral("glyphs dropped")));

    // Undo gives back everything; Keep As They Are with "do not ask again" keeps them exactly.
    t.stack().undo();
    QCOMPARE(project.glyphs()[project.glyphIndexOf(picked)], pickedGlyph);
    t.lockedGlyphs.answer = callipack::stages::LockedGlyphPolicy::Keep;
    t.lockedGlyphs.remember = true;
    QVERIFY(run(t.window.subdivideRun()));
    QCOMPARE(t.lockedGlyphs.asked.size(), 2);
    QCOMPARE(project.glyphs().size(), 2);
    QCOMPARE(project.glyphs()[project.glyphIndexOf(picked)].outline, pickedGlyph.outline);
    QCOMPARE(project.glyphs()[project.glyphIndexOf(edited)].outline, editedOutline);
    QCOMPARE(QSettings().value(QStringLiteral("stages/lockedGlyphsOnSubdivide")).toString(), QStringLiteral("keep"));
    // Remembered: the next run does not ask.
    QVERIFY(run(t.window.subdivideRun()));
    QCOMPARE(t.lockedGlyphs.asked.size(), 2);
    QCOMPARE(project.glyphs()[project.glyphIndexOf(edited)].outline, editedOutline);
    QSettings().remove(QStringLiteral("stages/lockedGlyphsOnSubdivide"));

    // Cancel leaves the project as it was.
    t.lockedGlyphs.answer = std::nullopt;
    const int count = t.stack().count();
    QVERIFY(!t.window.subdivideRun());
    QCOMPARE(t.stack().count(), count);

    // Unlock Glyph (one undo step) lets Warp & Match change the pick; Unlock and Re-match
    // replaces even the hand edit with a fresh, unlocked glyph.
    QVERIFY(t.window.setGlyphsLocked({picked}, false));
    QVERIFY(!project.glyphs()[project.glyphIndexOf(picked)].locked);
    QCOMPARE(t.stack().text(t.stack().count() - 1), QStringLiteral("Unlock glyph of ‘%1’").arg(callipack::model::letterText(project.letters()[picked])));
    QVERIFY(!t.window.setGlyphsLocked({edited}, false)); // a hand edit stays locked
    QVERIFY(run(t.window.unlockAndRematch({edited})));
    QVERIFY(!project.glyphs()[project.glyphIndexOf(edited)].isLocked());
    t.stack().undo();
    QVERIFY(project.glyphs()[project.glyphIndexOf(edited)].handEdited);

    // The letters list's context menu offers the same.
    letters->setCurrentLetter(edited);
    std::unique_ptr<QMenu> menu(letters->contextMenu(nullptr, letters->chosenLetters()));
    QAction *lock = menu->findChild<QAction *>(QStringLiteral("lockGlyphAction"));
    QAction *unlock = menu->findChild<QAction *>(QStringLiteral("unlockGlyphAction"));
    QAction *rematch = menu->findChild<QAction *>(QStringLiteral("unlockAndRematchAction"));
    QVERIFY(lock && unlock && rematch);
    QVERIFY(!lock->isEnabled() && unlock->isEnabled() && rematch->isEnabled());
}

void TestMainWindow::settingChangesMarkResultsStale()
{
    // Issue 18: a Stage Settings change never re-runs over locked glyphs; the results are
    // marked stale (canvas badge, letters list) until the stage runs again.
    QSettings().remove(QStringLiteral("stages/lockedGlyphsOnSubdivide"));
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    StageWaiter run(t.window);
    const auto &project = t.project();
    QVERIFY(t.window.staleReason().isEmpty());
    const int edited = 0;
    const int ge = project.glyphIndexOf(edited);
    const QPainterPath editedOutline = QTransform::fromTranslate(1, 1).map(project.glyphs()[ge].outline);
    t.stack().push(new callipack::commands::EditGlyphOutlineCommand(&t.window.document().project(), ge, editedOutline, true));
    QVERIFY(t.window.findChild<QAction *>(QStringLiteral("rerunAction"))->isChecked());

    callipack::app::StageSettingsWidget *form = t.window.stageSettings();
    QVERIFY(form->setCurrentPlugin(QStringLiteral("subdivide-levelset")));
    auto *autoOrient = qobject_cast<QCheckBox *>(form->editor(QStringLiteral("autoOrient")));
    QVERIFY(autoOrient);
    const QVector<callipack::model::Subregion> regions = project.subregions();
    QSignalSpy started(t.window.stageRunner(), &callipack::app::StageRunner::started);
    autoOrient->click();
    QTest::qWait(1000); // past the re-run pause
    QCOMPARE(started.count(), 0); // nothing re-ran over the hand edit
    QCOMPARE(project.subregions(), regions);
    QCOMPARE(project.glyphs()[ge].outline, editedOutline);
    QVERIFY2(t.window.staleReason().contains(QStringLiteral("Subdivision settings")), qPrintable(t.window.staleReason()));
    QCOMPARE(t.window.scene()->staleLetters().size(), project.letters().size());
    QVERIFY(t.window.letters()->letterTable()->topLevelItem(1)->text(3).contains(QStringLiteral("stale")));
    int amber = 0;
    for (QGraphicsItem *item : t.window.scene()->items())
        amber += item->data(1).toString() == QLatin1String("stale") ? 1 : 0;
    QVERIFY(amber > 0);
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) { // the user guide's picture
        t.window.letters()->setCurrentLetter(edited);
        guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-8-locks-stale.png"));
    }

    // Undoing the setting makes them current again; redoing it, stale.
    t.stack().undo();
    QVERIFY(t.window.staleReason().isEmpty());
    QVERIFY(t.window.scene()->staleLetters().isEmpty());
    t.stack().redo();
    QVERIFY(!t.window.staleReason().isEmpty());
    QTest::qWait(800);

    // Subdividing (Keep) makes the subregions current; the hand edit is still there.
    t.lockedGlyphs.answer = callipack::stages::LockedGlyphPolicy::Keep;
    QVERIFY(run(t.window.subdivideRun()));
    QVERIFY2(t.window.staleReason().isEmpty(), qPrintable(t.window.staleReason()));
    QCOMPARE(project.glyphs()[project.glyphIndexOf(edited)].outline, editedOutline);

    // A matching setting with Re-run on re-matches the unlocked glyphs only, and nothing is
    // stale after; with Re-run off it marks them stale.
    QVERIFY(run(t.window.warpAndMatch()));
    QVERIFY(t.window.staleReason().isEmpty());
    t.window.findChild<QAction *>(QStringLiteral("rerunAction"))->setChecked(false);
    QVERIFY(t.window.setCandidates(QStringList{project.typefaces().first()}, true, true));
    QVERIFY2(t.window.staleReason().contains(QStringLiteral("Warp & Match")), qPrintable(t.window.staleReason()));
    QVERIFY(!t.window.scene()->staleLetters().contains(edited)); // a lock is never stale
    QVERIFY(run(t.window.warpAndMatch()));
    QVERIFY(t.window.staleReason().isEmpty());
    t.window.findChild<QAction *>(QStringLiteral("rerunAction"))->setChecked(true);
}

void TestMainWindow::layersBelongToTheDocument()
{
    // Issue 18, item 5: the layers hidden and locked are saved with the document, a new one
    // starts with every layer shown, and a tool on a hidden layer shows it and says so.
    using Layer = CanvasScene::Layer;
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    CanvasScene *scene = t.window.scene();
    scene->setLayerVisible(Layer::Photo, false);
    scene->setLayerVisible(Layer::Strokes, false);
    scene->setLayerLocked(Layer::Container, true);
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("view.callipack"));
    QVERIFY(t.window.saveTo(file));
    QFile saved(file);
    QVERIFY(saved.open(QIODevice::ReadOnly));
    const QByteArray bytes = saved.readAll();
    QVERIFY(bytes.contains("\"view\""));
    QVERIFY(bytes.contains("\"photo\"") && bytes.contains("\"strokes\""));

    // New: everything visible and unlocked again (the hidden photo does not carry over).
    QVERIFY(t.window.newFile());
    for (Layer layer : CanvasScene::layersTopFirst()) {
        QVERIFY2(scene->isLayerVisible(layer), qPrintable(CanvasScene::layerKey(layer)));
        QVERIFY(!scene->isLayerLocked(layer));
    }
    QVERIFY(t.window.layers()->item(Layer::Photo)->checkState(0) == Qt::Checked);

    // Open: the document's own view.
    QVERIFY(t.window.openFile(file));
    QVERIFY(!scene->isLayerVisible(Layer::Photo));
    QVERIFY(!scene->isLayerVisible(Layer::Strokes));
    QVERIFY(scene->isLayerVisible(Layer::Glyphs));
    QVERIFY(scene->isLayerLocked(Layer::Container));
    QVERIFY(t.window.layers()->item(Layer::Strokes)->checkState(0) == Qt::Unchecked);

    // The object brush on the hidden Strokes layer: shown, and the status bar says so.
    t.window.findChild<QAction *>(QStringLiteral("objectBrushAction"))->trigger();
    QVERIFY(scene->isLayerVisible(Layer::Strokes));
    QVERIFY2(t.window.statusBar()->currentMessage().contains(QStringLiteral("was hidden: shown")),
             qPrintable(t.window.statusBar()->currentMessage()));
    // An older file (no view) opens with every layer shown.
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(scene->isLayerVisible(Layer::Photo));
    QVERIFY(!scene->isLayerLocked(Layer::Container));
}

void TestMainWindow::subregionNodesStayInsideAndSnap()
{
    // Issue 18, item 4: a subregion node dragged out of the container stops at its edge, and one
    // dragged near a neighbouring subregion's node lands on it, so edits keep the tiling.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    t.window.findChild<QAction *>(QStringLiteral("editNodesAction"))->trigger();
    const auto &project = t.project();
    const QImage &container = project.container();
    auto inside = [&](const QPointF &p) {
        const int x = int(std::floor(p.x())), y = int(std::floor(p.y()));
        return x >= 0 && y >= 0 && x < container.width() && y < container.height() && container.constScanLine(y)[x] == 0;
    };
    CanvasView *view = t.window.canvas();
    const QRect area = view->viewport()->rect().adjusted(10, 10, -10, -10);
    // A region's start node, and a point 6 px outside the container beyond it (from its centre).
    int region = -1;
    QPointF from, out;
    for (int r = 0; r < project.subregions().size() && region < 0; ++r) {
        const QPainterPath &path = project.subregions()[r].path;
        const QPointF p(path.elementAt(0).x, path.elementAt(0).y);
        const QLineF ray(path.boundingRect().center(), p);
        for (double d = ray.length(); d < ray.length() + 60; d += 1.0) {
            const QPointF q = ray.pointAt(d / ray.length());
            if (!inside(q)) {
                const QPointF beyond = ray.pointAt((d + 6) / ray.length());
                if (area.contains(view->mapFromScene(p)) && area.contains(view->mapFromScene(beyond)) && !inside(beyond)) {
                    region = r;
                    from = p;
                    out = beyond;
                }
                break;
            }
        }
    }
    QVERIFY2(region >= 0, "no subregion node near the container's edge on screen");
    t.window.nodeTool()->select(callipack::app::NodeEditTool::Target::Subregion, region);
    dragScene(view, from, out);
    const QPainterPath moved = project.subregions()[region].path;
    const QPointF landed(moved.elementAt(0).x, moved.elementAt(0).y);
    QVERIFY2(landed != from, "the node did not move");
    QVERIFY2(inside(landed), qPrintable(describe(landed)));
    QVERIFY2(QLineF(landed, out).length() < 10.0, qPrintable(describe(landed) + describe(out)));
    t.stack().undo();

    // Near a neighbour's node: onto it exactly.
    int neighbour = -1;
    QPointF target;
    double best = 40.0;
    for (int r = 0; r < project.subregions().size(); ++r) {
        if (r == region)
            continue;
        const QPainterPath &path = project.subregions()[r].path;
        for (int i = 0; i < path.elementCount(); ++i) {
            const QPainterPath::Element e = path.elementAt(i);
            if (e.type == QPainterPath::CurveToElement || (e.type == QPainterPath::CurveToDataElement && !(i >= 2 && path.elementAt(i - 2).type == QPainterPath::CurveToElement)))
                continue;
            const double d = QLineF(from, QPointF(e.x, e.y)).length();
            if (d < best && d > 4.0 && area.contains(view->mapFromScene(QPointF(e.x, e.y)))) {
                best = d;
                neighbour = r;
                target = QPointF(e.x, e.y);
            }
        }
    }
    QVERIFY2(neighbour >= 0, "no neighbouring node within 40 px");
    t.window.nodeTool()->select(callipack::app::NodeEditTool::Target::Subregion, region);
    const QPointF near = target + QPointF(1.2, -1.0) / std::max(1.0, view->transform().m11());
    dragScene(view, from, near);
    const QPointF snapped(project.subregions()[region].path.elementAt(0).x, project.subregions()[region].path.elementAt(0).y);
    QVERIFY2(QLineF(snapped, target).length() < 1e-9, qPrintable(describe(snapped) + describe(target)));
    QCOMPARE(t.window.nodeTool()->snappedTo(), project.subregions()[neighbour].letter);
}

void TestMainWindow::transformPanelPlacesByNumbers()
{
    // Issue 18, item 7: X, Y, angle and scale of the selected letter as numbers, one undo step
    // per value entered, none for a value that changes nothing; a drag reads out live.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    callipack::app::TransformWidget *panel = t.window.transformWidget();
    QVERIFY(panel);
    QVERIFY(!panel->xBox()->isEnabled()); // nothing selected
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) // the user guide's first picture: the sample as it opens
        guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-0-sample.png"));
    const int letter = 2;
    t.window.scene()->letterItems().at(letter)->setSelected(true);
    QVERIFY(panel->xBox()->isEnabled());
    const auto seed = [&] { return t.project().letters().at(letter).seed; };
    QCOMPARE(panel->xBox()->value(), std::round(seed().position.x() * 10) / 10);
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) { // the user guide's picture
        t.window.findChild<QDockWidget *>(QStringLiteral("transformDock"))->raise();
        guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-9-transform.png"));
    }

    // Typing "135" and Return: one step, the letter at x = 135.
    const int before = t.stack().count();
    panel->xBox()->setFocus();
    panel->xBox()->selectAll();
    QTest::keyClicks(panel->xBox(), QStringLiteral("135"));
    QCOMPARE(t.stack().count(), before); // not while typing
    QTest::keyClick(panel->xBox(), Qt::Key_Return);
    QCOMPARE(t.stack().count(), before + 1);
    QCOMPARE(seed().position.x(), 135.0);
    // The same value again: no step.
    panel->xBox()->setValue(135.0);
    QCOMPARE(t.stack().count(), before + 1);
    // Past the drawing, and so outside the container: to the nearest point inside it, said
    // under the fields; one step.
    QVERIFY(panel->notice().isEmpty());
    panel->yBox()->setValue(1e9);
    QCOMPARE(t.stack().count(), before + 2);
    QVERIFY2(callipack::model::isInsideContainer(t.project().container(), seed().position), qPrintable(describe(seed().position)));
    QVERIFY(seed().position.y() > 0.5 * t.project().container().height()); // it went down, as far as the container goes
    QVERIFY2(panel->notice().contains(QStringLiteral("outside the container")), qPrintable(panel->notice()));
    QVERIFY(panel->findChild<QLabel *>(QStringLiteral("transformNotice"))->isVisible());
    panel->yBox()->setValue(panel->yBox()->value() - 1.0); // an ordinary value clears the notice
    QVERIFY(panel->notice().isEmpty());
    t.stack().undo();
    // Angles wrap to (−180, 180]; scale within [0.05, 20].
    panel->angleBox()->setValue(200.0);
    QCOMPARE(seed().angle, -160.0);
    panel->scaleBox()->setValue(0.0);
    QCOMPARE(seed().scale, 0.05);
    QCOMPARE(t.stack().count(), before + 4);
    t.stack().undo();
    QVERIFY(std::abs(panel->scaleBox()->value() - seed().scale) < 1e-3); // the panel follows undo

    // A drag (the Move tool's uncommitted steps): read out as it goes.
    t.stack().push(new callipack::commands::MoveLetterCommand(&t.window.document().project(), letter, QPointF(150.5, 120.25), false));
    QCOMPARE(panel->xBox()->value(), 150.5);
    QCOMPARE(panel->yBox()->value(), 120.3); // one decimal shown
    t.stack().push(new callipack::commands::MoveLetterCommand(&t.window.document().project(), letter, QPointF(151, 121), true));

    // Two letters: X moves both by the same offset.
    t.window.scene()->letterItems().at(letter + 1)->setSelected(true);
    const QPointF a = t.project().letters().at(letter).seed.position, b = t.project().letters().at(letter + 1).seed.position;
    panel->xBox()->setValue(panel->xBox()->value() + 10.0);
    QVERIFY(std::abs(t.project().letters().at(letter).seed.position.x() - a.x() - 10.0) < 0.06);
    QVERIFY(std::abs(t.project().letters().at(letter + 1).seed.position.x() - b.x() - 10.0) < 0.06);
    QCOMPARE(t.project().letters().at(letter).seed.position.y(), a.y()); // the other axis untouched
    QCOMPARE(t.project().letters().at(letter + 1).seed.position.y(), b.y());
    // Both past the container's edge: refused, nothing moved, no step, the fields put back.
    const int steps = t.stack().count();
    const QPointF a2 = t.project().letters().at(letter).seed.position, b2 = t.project().letters().at(letter + 1).seed.position;
    panel->xBox()->setValue(0.0);
    QCOMPARE(t.stack().count(), steps);
    QCOMPARE(t.project().letters().at(letter).seed.position, a2);
    QCOMPARE(t.project().letters().at(letter + 1).seed.position, b2);
    QVERIFY2(panel->notice().contains(QStringLiteral("nothing moved")), qPrintable(panel->notice()));
    QVERIFY(std::abs(panel->xBox()->value() - (a2.x() + b2.x()) / 2) < 0.06);
    // Another selection: the notice goes.
    t.window.scene()->clearSelection();
    QVERIFY(panel->notice().isEmpty());
}

void TestMainWindow::helpShowsTheUserGuide()
{
    // Issue 18, item 7: Help › User Guide (F1) opens the guide the build installs beside bin/,
    // pictures and all, in a window of its own.
    TestWindow t;
    QVERIFY2(!MainWindow::userGuideFile().isEmpty(), "share/doc/callipack/user-guide.md is not beside the build's bin/");
    QAction *action = t.window.findChild<QAction *>(QStringLiteral("userGuideAction"));
    QVERIFY(action);
    QCOMPARE(action->shortcut(), QKeySequence(QKeySequence::HelpContents));
    action->trigger();
    QVERIFY(t.errors.messages.isEmpty());
    auto *browser = t.window.findChild<QTextBrowser *>(QStringLiteral("userGuideBrowser"));
    QVERIFY(browser);
    QVERIFY(browser->window()->isVisible());
    QVERIFY(browser->toPlainText().contains(QStringLiteral("Your choices are locks")));
    const QVariant picture = browser->loadResource(QTextDocument::ImageResource, QUrl(QStringLiteral("images/guide-9-transform.png")));
    QVERIFY(picture.isValid());
    QImage image;
    QVERIFY(picture.canConvert<QImage>() ? !(image = picture.value<QImage>()).isNull() : image.loadFromData(picture.toByteArray()));
    QVERIFY(image.width() > 100);
    // Every picture drawn within the page (the screenshots are 960 px, the window narrower),
    // in proportion, and at its own size again in a window wide enough.
    auto pictureWidths = [&] {
        QVector<QSizeF> sizes;
        for (QTextBlock block = browser->document()->begin(); block.isValid(); block = block.next())
            for (auto it = block.begin(); !it.atEnd(); ++it)
                if (it.fragment().charFormat().isImageFormat()) {
                    const QTextImageFormat f = it.fragment().charFormat().toImageFormat();
                    sizes.append(QSizeF(f.width(), f.height()));
                }
        return sizes;
    };
    browser->window()->resize(700, 600);
    QCoreApplication::processEvents();
    QVector<QSizeF> sizes = pictureWidths();
    QVERIFY(sizes.size() >= 10);
    for (const QSizeF &size : std::as_const(sizes)) {
        QVERIFY2(size.width() > 100 && size.width() <= browser->viewport()->width(), qPrintable(QString::number(size.width())));
        QVERIFY(size.height() > 0);
    }
    QVERIFY(std::abs(sizes.first().height() / sizes.first().width() - image.height() / double(image.width())) < 0.01);
    browser->window()->resize(1300, 800);
    QCoreApplication::processEvents();
    QCOMPARE(pictureWidths().first().width(), double(image.width()));
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) { // for looking at it
        browser->window()->resize(900, 700);
        QCoreApplication::processEvents();
        browser->window()->grab().save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/user-guide-window.png"));
    }
    // Again: the same window, raised, not a second one.
    action->trigger();
    QCOMPARE(t.window.findChildren<QTextBrowser *>(QStringLiteral("userGuideBrowser")).size(), 1);
}

void TestMainWindow::mistakesGoToTheMessageBar()
{
    // Issue 18, item 8: with the window's own error display (no recorder), a mistake is said in
    // the bar above the canvas, not in a modal box; the bar closes, and an action runs.
    MainWindow window;
    PromptRecorder prompt;
    prompt.install(window);
    QVERIFY(showAndWait(window));
    bool modal = false;
    QTimer guard; // a modal box would block: note it and close it
    connect(&guard, &QTimer::timeout, [&] {
        if (QWidget *m = QApplication::activeModalWidget()) {
            modal = true;
            m->close();
        }
    });
    guard.start(50);
    callipack::app::MessageBar *bar = window.messageBar();
    QVERIFY(bar && !bar->isVisible());
    QVERIFY(!window.openFile(QStringLiteral("/no/such/file.callipack")));
    QVERIFY(!modal);
    QVERIFY(bar->isVisible());
    QCOMPARE(bar->kind(), callipack::app::MessageBar::Kind::Error);
    QVERIFY2(bar->text().contains(QStringLiteral("file.callipack")), qPrintable(bar->text()));
    QVERIFY(bar->geometry().bottom() <= window.canvas()->geometry().top()); // above the canvas
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) // for looking at it
        window.grab().save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/message-bar.png"));
    bar->closeButton()->click();
    QVERIFY(!bar->isVisible());
    // An action button runs what helps and closes the bar.
    int ran = 0;
    bar->showMessage(callipack::app::MessageBar::Kind::Warning, QStringLiteral("Stale."), QStringLiteral("Run it?"),
                     QStringLiteral("Run"), [&] { ++ran; });
    QVERIFY(bar->actionButton()->isVisible());
    bar->actionButton()->click();
    QCOMPARE(ran, 1);
    QVERIFY(!bar->isVisible());
    // A mistake put right is no longer said: a text of spaces is refused in the bar, a text set
    // then closes it; an error about something else stays.
    QVERIFY(!window.setWord(QStringLiteral("   ")));
    QVERIFY2(bar->isVisible() && bar->text().contains(QStringLiteral("Type a text")), qPrintable(bar->text()));
    QVERIFY(window.setWord(QStringLiteral("cow")));
    QVERIFY(!bar->isVisible());
    bar->showMessage(callipack::app::MessageBar::Kind::Error, QStringLiteral("Cannot Export"), QStringLiteral("The disk is full."));
    QVERIFY(window.setWord(QStringLiteral("horse")));
    QVERIFY2(bar->isVisible() && bar->text().contains(QStringLiteral("disk is full")), qPrintable(bar->text()));
}

void TestMainWindow::lettersListAndCanvasSelectTogether()
{
    // Issue 18, item 3: the selection is shown in the letters list and follows the canvas, both
    // ways; Warp & Match names it.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    QTreeWidget *table = t.window.letters()->letterTable();
    const auto selectedRows = [&] {
        QVector<int> rows;
        for (QTreeWidgetItem *item : table->selectedItems())
            rows.append(item->data(0, Qt::UserRole).toInt());
        std::sort(rows.begin(), rows.end());
        return rows;
    };
    // Canvas → list.
    t.window.scene()->letterItems().at(1)->setSelected(true);
    t.window.scene()->letterItems().at(4)->setSelected(true);
    QCOMPARE(selectedRows(), (QVector<int>{1, 4}));
    // List → canvas: a click on a row selects that letter alone, Ctrl+click adds one.
    const QRect row3 = table->visualItemRect(table->topLevelItem(3));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, row3.center());
    QCOMPARE(t.window.selectedLetters(), QVector<int>{3});
    const QRect row0 = table->visualItemRect(table->topLevelItem(0));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::ControlModifier, row0.center());
    QCOMPARE(t.window.selectedLetters(), (QVector<int>{0, 3}));
    QVERIFY(t.window.findChild<QAction *>(QStringLiteral("warpMatchAction"))->text().contains(QStringLiteral("2 Selected Letters")));
    QCOMPARE(t.window.transformWidget()->xBox()->isEnabled(), true);
    // Deselect All on the canvas clears the list too.
    t.window.findChild<QAction *>(QStringLiteral("selectNoneAction"))->trigger();
    QVERIFY(selectedRows().isEmpty());
}

void TestMainWindow::styleFieldsMakeOneStepPerValue()
{
    // Issue 18, item 6: typing a value in a Style field and pressing Return is one undo entry;
    // leaving the field after it, or tabbing through a field without changing it, is none.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    callipack::app::StyleWidget *style = t.window.styleWidget();
    t.window.findChild<QDockWidget *>(QStringLiteral("styleDock"))->raise();
    QVERIFY(style->setStyle(QStringLiteral("style-rough")));
    const int start = t.stack().count();
    auto *amplitude = qobject_cast<QDoubleSpinBox *>(style->form()->editor(QStringLiteral("amplitude")));
    QVERIFY(amplitude);
    auto *wavelength = style->form()->editor(QStringLiteral("wavelength"));
    QVERIFY(wavelength);
    amplitude->setFocus();
    amplitude->selectAll();
    // "7", "7." and "7.5" (not the default, 2.5) one after the other: the field keeps what is typed
    QTest::keyClicks(amplitude, amplitude->locale().toString(7.5));
    QTest::keyClick(amplitude, Qt::Key_Return);
    QCOMPARE(t.stack().count(), start + 1);
    wavelength->setFocus(); // leaves the amplitude field: editingFinished again, same value
    QCOMPARE(t.stack().count(), start + 1);
    amplitude->setFocus(); // in and out of a field, nothing typed
    wavelength->setFocus();
    QCOMPARE(t.stack().count(), start + 1);
    QCOMPARE(t.project().letters().first().style.parameters.value(QStringLiteral("amplitude")).toDouble(), 7.5);
    // The next value is a step of its own.
    amplitude->setFocus();
    amplitude->selectAll();
    QTest::keyClicks(amplitude, QStringLiteral("9"));
    QTest::keyClick(amplitude, Qt::Key_Return);
    QCOMPARE(t.stack().count(), start + 2);
    QCOMPARE(t.project().letters().first().style.parameters.value(QStringLiteral("amplitude")).toDouble(), 9.0);
    t.stack().undo();
    QCOMPARE(t.project().letters().first().style.parameters.value(QStringLiteral("amplitude")).toDouble(), 7.5);
}

void TestMainWindow::movedLettersLineUp()
{
    // Issue 18, item 7: a letter dragged to within 6 screen pixels of another's line or column
    // takes it exactly; Alt drags freely.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    CanvasView *view = t.window.canvas();
    QPoint grab;
    const int letter = grabbableLetter(t.window, QPoint(0, 0), &grab);
    QVERIFY(letter >= 0);
    const auto &letters = t.project().letters();
    // Another letter on a different line: its seed's y, 3 screen px off, is where ours goes.
    int other = -1;
    for (int i = 0; i < letters.size(); ++i)
        if (i != letter && std::abs(letters[i].seed.position.y() - letters[letter].seed.position.y()) > 30
            && std::abs(letters[i].seed.position.x() - letters[letter].seed.position.x()) > 30)
            other = i;
    QVERIFY(other >= 0);
    const QPoint otherOnScreen = view->mapFromScene(letters[other].seed.position);
    const QPoint travel(0, otherOnScreen.y() + 3 - grab.y());
    if (!view->viewport()->rect().contains(grab + travel))
        QSKIP("the other letter's line is off screen");
    // No column of anyone else within reach of ours, so only y lines up.
    dragOnViewport(view->viewport(), grab, travel, 6);
    QCOMPARE(letters[letter].seed.position.y(), letters[other].seed.position.y());
    QCOMPARE(t.window.moveTool()->alignedWith().second, other);
    t.stack().undo();
    // With Alt: where the pointer put it.
    const double before = letters[letter].seed.position.y();
    hover(view->viewport(), grab);
    QTest::mousePress(view->viewport(), Qt::LeftButton, Qt::AltModifier, grab);
    for (int s = 1; s <= 6; ++s) {
        const QPoint p = grab + travel * s / 6;
        QMouseEvent move(QEvent::MouseMove, QPointF(p), QPointF(view->viewport()->mapToGlobal(p)), Qt::NoButton,
                         Qt::LeftButton, Qt::AltModifier);
        QApplication::sendEvent(view->viewport(), &move);
    }
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, Qt::AltModifier, grab + travel);
    QVERIFY(letters[letter].seed.position.y() != letters[other].seed.position.y());
    QVERIFY(std::abs(letters[letter].seed.position.y() - before) > 1.0);
}

void TestMainWindow::movedLetterSnapsToTheContainerEdge()
{
    // Issue 18, item 7: a letter dragged with its box's side to within 6 screen pixels of the
    // container's edge puts that side on the edge (a pixel boundary); a readout beside it says
    // where it is as it goes and goes away on release; Alt drags freely.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    CanvasView *view = t.window.canvas();
    const double scale = view->transform().m11();
    const QImage &container = t.project().container();
    const auto &letters = t.project().letters();
    auto inside = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < container.width() && y < container.height() && container.constScanLine(y)[x] == 0;
    };
    // A letter well inside, with the container's left edge some way to the left of its box.
    int letter = -1;
    QPoint grab;
    QPoint travel;
    for (int i = 0; i < letters.size() && letter < 0; ++i) {
        const QRectF box = t.window.scene()->letterItems().at(i)->box().boundingRect();
        const int row = int(box.center().y());
        int x = int(std::floor(box.left()));
        while (x > 0 && inside(x - 1, row))
            --x;
        if (box.left() - x < 20.0)
            continue;
        // Drop the box's left side 3 screen px inside the edge, its seed in nobody's column.
        const double dx = x + 3.0 / scale - box.left();
        const double seedX = letters[i].seed.position.x() + dx;
        bool free = true;
        for (int j = 0; j < letters.size(); ++j)
            free = free && (j == i || std::abs(letters[j].seed.position.x() - seedX) * scale > 9.0);
        const QPoint at = view->mapFromScene(letters[i].seed.position);
        const QPoint move(int(std::lround(dx * scale)), 0);
        if (!free || t.window.scene()->letterAt(view->mapToScene(at)) != i || !view->viewport()->rect().contains(at + move))
            continue;
        letter = i;
        grab = at;
        travel = move;
    }
    if (letter < 0)
        QSKIP("no letter of the sample has room to its left on screen");
    callipack::app::MoveLetterTool *tool = t.window.moveTool();
    auto drag = [&](Qt::KeyboardModifiers modifiers, QString *readout) {
        hover(view->viewport(), grab);
        QTest::mousePress(view->viewport(), Qt::LeftButton, modifiers, grab);
        for (int s = 1; s <= 6; ++s) {
            const QPoint p = grab + travel * s / 6;
            QMouseEvent move(QEvent::MouseMove, QPointF(p), QPointF(view->viewport()->mapToGlobal(p)), Qt::NoButton,
                             Qt::LeftButton, modifiers);
            QApplication::sendEvent(view->viewport(), &move);
        }
        *readout = tool->readout();
        if (modifiers == Qt::NoModifier && qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) // the guide's picture
            guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-10-snap-readout.png"));
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, modifiers, grab + travel);
    };
    QString readout;
    drag(Qt::NoModifier, &readout);
    const QRectF snapped = t.window.scene()->letterItems().at(letter)->box().boundingRect();
    QVERIFY(tool->onContainerEdge().first);
    QVERIFY2(std::abs(snapped.left() - std::round(snapped.left())) < 1e-6, qPrintable(QString::number(snapped.left(), 'f', 4)));
    // … an edge of the container on one of the lines across the box: outside left of it, inside right.
    const int edge = int(std::round(snapped.left()));
    bool onSomeLine = false;
    for (int k = 0; k < 9; ++k) {
        const int row = int(std::floor(snapped.top() + (k + 0.5) / 9.0 * snapped.height()));
        onSomeLine = onSomeLine || (!inside(edge - 1, row) && inside(edge, row));
    }
    QVERIFY(onSomeLine);
    QVERIFY2(readout.contains(QStringLiteral("on the container's edge")), qPrintable(readout));
    QVERIFY2(readout.startsWith(QStringLiteral("x ")), qPrintable(readout));
    QVERIFY(tool->readout().isEmpty()); // gone on release
    t.stack().undo();
    // With Alt: not on the edge.
    drag(Qt::AltModifier, &readout);
    QVERIFY(!tool->onContainerEdge().first);
    QVERIFY(!readout.contains(QStringLiteral("edge")));
    const QRectF unsnapped = t.window.scene()->letterItems().at(letter)->box().boundingRect();
    QVERIFY(std::abs(unsnapped.left() - snapped.left()) > 0.5 / scale);
}

void TestMainWindow::rotateAndScaleHandles()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    t.window.canvas()->setZoom(1.5);
    callipack::app::MoveLetterTool *tool = nullptr;
    // Nothing selected: no handles. One letter selected: both.
    const int letter = 1;
    CanvasView *view = t.window.canvas();
    view->centerOn(t.project().letters()[letter].seed.position);
    QVERIFY(t.window.moveTool());
    tool = t.window.moveTool();
    QVERIFY(tool->scaleHandlePos().isNull());
    t.window.scene()->letterItems()[letter]->setSelected(true);
    QCOMPARE(t.window.letters()->currentLetter(), letter); // the dock shows its candidates
    QVERIFY(!tool->scaleHandlePos().isNull());
    QVERIFY(!tool->rotateHandlePos().isNull());
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) // the user guide's picture
        guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-2-handles.png"));
    const callipack::model::Seed start = t.project().letters()[letter].seed;

    // The corner handle dragged to 1.5 × its distance from the seed scales by 1.5.
    const QPointF corner = tool->scaleHandlePos();
    dragScene(view, corner, start.position + 1.5 * (corner - start.position));
    QCOMPARE(t.stack().count(), 1);
    QVERIFY(t.stack().text(0).startsWith(QStringLiteral("Scale letter")));
    QVERIFY2(std::abs(t.project().letters()[letter].seed.scale / start.scale - 1.5) < 0.03,
             qPrintable(QString::number(t.project().letters()[letter].seed.scale / start.scale)));
    QCOMPARE(t.project().letters()[letter].seed.position, start.position);
    // The handles follow the letter.
    QVERIFY(QLineF(tool->scaleHandlePos(), start.position).length() > 1.4 * QLineF(corner, start.position).length());

    // The round handle carried a quarter turn clockwise round the seed turns it by 90°.
    const QPointF knob = tool->rotateHandlePos();
    const QLineF arm(start.position, knob);
    QLineF quarter = arm;
    quarter.setAngle(arm.angle() - 90); // QLineF angles run counter-clockwise on screen
    dragScene(view, knob, quarter.p2());
    QCOMPARE(t.stack().count(), 2);
    QVERIFY(t.stack().text(1).startsWith(QStringLiteral("Rotate letter")));
    const double turned = t.project().letters()[letter].seed.angle - start.angle;
    QVERIFY2(std::abs(turned - 90.0) < 3.0, qPrintable(QString::number(turned)));

    // A locked letters layer hides them.
    t.window.scene()->setLayerLocked(CanvasScene::Layer::Letters, true);
    QVERIFY(tool->scaleHandlePos().isNull());
    t.window.scene()->setLayerLocked(CanvasScene::Layer::Letters, false);

    t.stack().undo();
    t.stack().undo();
    QCOMPARE(t.project().letters()[letter].seed, start);
}

void TestMainWindow::importedShapeIsPackedAsALetter()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    const QString note = QStringLiteral(CALLIPACK_SOURCE_DIR "/tests/data/shapes/note.svg");
    const int letters = int(t.project().letters().size());

    // A file that is no SVG is refused and changes nothing.
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.svg"));
    {
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not svg at all");
    }
    QVERIFY(!t.window.importShape(bad));
    QCOMPARE(t.errors.messages.size(), 1);
    QCOMPARE(t.stack().count(), 0);

    // File › Import Shape as Letter: one entry; the word ends with the note.
    QVERIFY(t.window.importShape(note));
    QCOMPARE(t.stack().count(), 1);
    QCOMPARE(t.stack().text(0), QStringLiteral("Import shape ‘note’"));
    QCOMPARE(t.project().letters().size(), letters + 1);
    const callipack::model::Letter &shape = t.project().letters().last();
    QVERIFY(shape.isShape());
    QCOMPARE(shape.character, callipack::model::kShapeCharacter);
    QCOMPARE(t.window.scene()->letterItems().size(), letters + 1);
    {
        // Imported after a text of two lines, it joins the last word: the project still saves
        // and opens (a letter's word and line never go back).
        QVERIFY(t.window.setWord(QStringLiteral("ab\ncd")));
        QVERIFY(t.window.importShape(note));
        const callipack::model::Letter &last = t.project().letters().last();
        QCOMPARE(last.word, 1);
        QCOMPARE(last.line, 1);
        QString error;
        QVERIFY2(callipack::io::parseProject(callipack::io::serializeProject(t.project().data()), &error), qPrintable(error));
        t.stack().undo();
        t.stack().undo();
    }
    QVERIFY(t.window.scene()->letterItems().last()->fontFamily().isEmpty());

    // Placed, subdivided, warped and matched with the letters; it has one candidate, itself.
    StageWaiter run(t.window);
    QVERIFY(run(t.window.autoPlaceLetters()));
    QVERIFY(run(t.window.subdivideRun()));
    QVERIFY(run(t.window.warpAndMatch()));
    QVERIFY2(t.errors.messages.size() == 1, qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
    QCOMPARE(t.project().glyphs().size(), letters + 1);
    const int g = t.project().glyphIndexOf(letters);
    QVERIFY(g >= 0);
    const callipack::model::WarpedGlyph &glyph = t.project().glyphs()[g];
    QCOMPARE(glyph.candidates.size(), 1);
    QVERIFY(glyph.chosen.fontFamily.isEmpty());
    QVERIFY(!glyph.outline.isEmpty());
    const QPainterPath region = t.project().subregions()[t.project().subregions().size() - 1].path;
    QVERIFY(region.boundingRect().adjusted(-2, -2, 2, 2).contains(glyph.outline.boundingRect()));
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) // the user guide's picture
        guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-7-shape.png"));

    // Exported and read back by a real renderer.
    const QString svg = dir.filePath(QStringLiteral("with-note.svg"));
    QVERIFY(t.window.exportTo(svg, {}));
    QProcess rsvg;
    rsvg.start(QStringLiteral("rsvg-convert"), {QStringLiteral("-o"), dir.filePath(QStringLiteral("with-note.png")), svg});
    QVERIFY(rsvg.waitForFinished(30000));
    QCOMPARE(rsvg.exitCode(), 0);
    QVERIFY(!QImage(dir.filePath(QStringLiteral("with-note.png"))).isNull());

    // Saved and reopened alike.
    const QString saved = dir.filePath(QStringLiteral("with-note.callipack"));
    QVERIFY(t.window.saveTo(saved));
    const callipack::model::ProjectData packed = t.project().data();
    MainWindow other;
    ErrorRecorder otherErrors;
    otherErrors.install(other);
    QVERIFY2(other.openFile(saved), qPrintable(otherErrors.messages.join(QLatin1Char('\n'))));
    QVERIFY(other.document().project().data() == packed);

    // Retyping the word keeps the shape where U+FFFC stands; a second U+FFFC has no shape.
    QString text = t.project().text();
    text.remove(0, 1);
    QVERIFY(t.window.setWord(text));
    QVERIFY(t.project().letters().last().isShape());
    QCOMPARE(t.project().letters().last().shapeName, QStringLiteral("note"));
    QVERIFY(!t.window.setWord(text + QChar(0xFFFC)));
    QVERIFY(t.errors.messages.last().contains(QStringLiteral("U+FFFC")));

    while (t.stack().canUndo())
        t.stack().undo();
    QCOMPARE(t.project().letters().size(), letters);
}

// Issue 8's hostile input, through the editor's own entry points (File › New from Photo / from
// Container Image, Open, Import Shape): each refused with one message naming the file, the
// document as it was, nothing on the undo stack.
void TestMainWindow::hostileFilesThroughTheEditor_data()
{
    QTest::addColumn<QString>("entry"); // photo, container, project, shape
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("corpusFile"); // or a file of the fuzz corpus
    const QByteArray none;
    for (const char *entry : {"photo", "container"}) {
        QTest::addRow("%s: zero bytes", entry) << entry << none << QString();
        QTest::addRow("%s: not an image", entry) << entry << QByteArray("GIF89a but not really") << QString();
        QTest::addRow("%s: truncated PNG", entry) << entry << none << QStringLiteral("truncated.png");
        QTest::addRow("%s: header claims 40000 x 40000", entry) << entry << none << QStringLiteral("huge-header.png");
    }
    QTest::addRow("project: zero bytes") << "project" << none << QString();
    QTest::addRow("project: not JSON") << "project" << QByteArray("\x89PNG not json") << QString();
    QTest::addRow("project: wrong shape") << "project" << QByteArray("[1, 2, 3]") << QString();
    QTest::addRow("project: future version") << "project" << none << QStringLiteral("../project/malformed-future-version.callipack");
    QTest::addRow("project: wrong types") << "project" << none << QStringLiteral("../project/malformed-wrong-types.callipack");
    QTest::addRow("project: truncated image") << "project" << none << QStringLiteral("../project/malformed-truncated-image.callipack");
    QTest::addRow("shape: zero bytes") << "shape" << none << QString();
    QTest::addRow("shape: a PNG") << "shape" << none << QStringLiteral("tiny.png");
}

void TestMainWindow::hostileFilesThroughTheEditor()
{
    QFETCH(QString, entry);
    QFETCH(QByteArray, bytes);
    QFETCH(QString, corpusFile);
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    const callipack::model::ProjectData before = t.project().data();
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("hostile.input"));
    if (!corpusFile.isEmpty()) {
        QVERIFY(QFile::copy(QStringLiteral(CALLIPACK_SOURCE_DIR "/tests/fuzz/corpus/image/") + corpusFile, file));
    } else {
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(bytes);
    }
    bool accepted = true;
    if (entry == QLatin1String("photo"))
        accepted = t.window.newFromImage(file, false);
    else if (entry == QLatin1String("container"))
        accepted = t.window.newFromImage(file, true);
    else if (entry == QLatin1String("project"))
        accepted = t.window.openFile(file);
    else
        accepted = t.window.importShape(file);
    QVERIFY(!accepted);
    QCOMPARE(t.errors.messages.size(), 1);
    QVERIFY2(t.errors.messages.first().contains(QStringLiteral("hostile.input")), qPrintable(t.errors.messages.first()));
    QVERIFY(t.project().data() == before);
    QCOMPARE(t.stack().count(), 0);
    QCOMPARE(t.window.document().fileName(), kSample);
}

void TestMainWindow::oneLetterThatCannotBeMatchedIsMarkedAndTheOthersMatch()
{
    // Issue 15: the sample's "p" (letter 3) gets a subregion of one square pixel. Warp & Match
    // matches the seven other letters, keeps what the "p" had (here: no glyph), marks it on the
    // canvas with why and what to do, and says so in the history and the status bar — no
    // dialog. Re-subdividing (a new set of subregions) clears the mark.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    callipack::model::ProjectData data = t.project().data();
    data.glyphs.clear();
    for (callipack::model::Subregion &s : data.subregions)
        if (s.letter == 3) {
            QPainterPath sliver;
            sliver.addRect(QRectF(s.path.boundingRect().center(), QSizeF(1, 1)));
            s.path = sliver;
        }
    t.window.document().project().setData(data);
    StageWaiter run(t.window);
    QVERIFY(run(t.window.warpAndMatch()));
    QCOMPARE(t.errors.messages.size(), 0);
    for (int i = 0; i < t.project().letters().size(); ++i)
        QCOMPARE(t.project().glyphIndexOf(i) >= 0, i != 3);
    QVERIFY2(t.stack().undoText().contains(QStringLiteral("(1 could not be matched)")), qPrintable(t.stack().undoText()));
    const QString reason = t.window.scene()->unmatchedReason(3);
    QVERIFY2(reason.contains(QStringLiteral("too small")) && reason.contains(QStringLiteral("enlarge")), qPrintable(reason));
    QGraphicsItem *badge = t.window.scene()->legibilityBadge(3);
    QVERIFY(badge);
    QVERIFY(badge->toolTip().contains(reason));
    QVERIFY(t.window.statusBar()->currentMessage().contains(QStringLiteral("‘p’ (letter 4) could not be matched")));
    // New subregions: the mark is about regions that are gone.
    t.window.document().project().setSubregions(t.project().subregions());
    QVERIFY(t.window.scene()->unmatchedReason(3).isEmpty());
    QVERIFY(!t.window.scene()->legibilityBadge(3));
}

void TestMainWindow::hostileWordsAndExportsThroughTheEditor()
{
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    const callipack::model::ProjectData before = t.project().data();
    // Empty text, only spaces, a control character, a character no installed font has: refused,
    // the text kept. (A letter only another installed family has — a mark no candidate typeface
    // has, a CJK letter — is drawn in that family: font fallback.)
    for (const QString &word : {QString(), QStringLiteral("   \n "), QStringLiteral("two\u001Bwords"),
                                QString::fromUcs4(U"a\U0010FFFD")}) {
        const int errors = int(t.errors.messages.size());
        QVERIFY(!t.window.setWord(word));
        QCOMPARE(t.errors.messages.size(), errors + 1);
        QVERIFY(t.project().data() == before);
    }
    QVERIFY2(t.errors.messages.last().contains(QStringLiteral("U+10FFFD")), qPrintable(t.errors.messages.last()));
    QCOMPARE(t.stack().count(), 0);

    QTemporaryDir dir;
    // An export whose folder is a file: refused, nothing written.
    const QString notAFolder = dir.filePath(QStringLiteral("plain-file"));
    {
        QFile f(notAFolder);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("x");
    }
    const int errors = int(t.errors.messages.size());
    QVERIFY(!t.window.exportTo(notAFolder + QStringLiteral("/out.svg"), {}));
    QCOMPARE(t.errors.messages.size(), errors + 1);
    // An export that fails while drawing (a letter's style plugin is missing) leaves the file
    // already at the output path as it was.
    const QString existing = dir.filePath(QStringLiteral("existing.svg"));
    {
        QFile f(existing);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("<svg>keep me</svg>");
    }
    t.stack().push(new callipack::commands::SetGlyphStyleCommand(&t.window.document().project(), 0,
                                                                 QStringLiteral("style-not-installed"), {}));
    QVERIFY(!t.window.exportTo(existing, {}));
    QCOMPARE(t.errors.messages.size(), errors + 2);
    QVERIFY2(t.errors.messages.last().contains(QStringLiteral("style-not-installed")), qPrintable(t.errors.messages.last()));
    QFile kept(existing);
    QVERIFY(kept.open(QIODevice::ReadOnly));
    QCOMPARE(kept.readAll(), QByteArray("<svg>keep me</svg>"));
    t.stack().undo();

    // More letters than room: 60 letters in a 10 × 10 container is refused by placement with a
    // message, and the model stays as it was.
    const QString tiny = dir.filePath(QStringLiteral("tiny.png"));
    QImage small(10, 10, QImage::Format_Grayscale8);
    small.fill(255);
    for (int y = 2; y < 8; ++y)
        for (int x = 2; x < 8; ++x)
            small.setPixel(x, y, 0);
    QVERIFY(small.save(tiny));
    t.prompt.answer = QMessageBox::Discard;
    QVERIFY(t.window.newFromImage(tiny, true));
    QVERIFY(t.window.setWord(QString(60, QLatin1Char('m'))));
    const callipack::model::ProjectData placed = t.project().data();
    QSignalSpy finished(&t.window, &MainWindow::stageFinished);
    const int errorsBefore = int(t.errors.messages.size());
    if (t.window.autoPlaceLetters()) {
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.first().first().toBool(), false);
    }
    QCOMPARE(t.errors.messages.size(), errorsBefore + 1);
    QVERIFY2(!t.errors.messages.last().isEmpty(), "no message");
    QVERIFY(t.project().data() == placed);
    // A container that is the whole frame is valid input.
    const QString full = dir.filePath(QStringLiteral("full.png"));
    QImage black(40, 30, QImage::Format_Grayscale8);
    black.fill(0);
    QVERIFY(black.save(full));
    QVERIFY2(t.window.newFromImage(full, true), qPrintable(t.errors.messages.last()));
    QCOMPARE(t.project().container().size(), QSize(40, 30));
}

void TestMainWindow::windowLayoutIsRestored()
{
    QSettings().remove(QStringLiteral("window"));
    {
        MainWindow first;
        QVERIFY(showAndWait(first));
        auto *layersDock = first.findChild<QDockWidget *>(QStringLiteral("layersDock"));
        auto *historyDock = first.findChild<QDockWidget *>(QStringLiteral("historyDock"));
        QVERIFY(layersDock && historyDock);
        first.addDockWidget(Qt::LeftDockWidgetArea, layersDock);
        historyDock->hide();
        first.findChild<QToolBar *>(QStringLiteral("containerToolBar"))->hide();
        first.writeSettings();
    }
    MainWindow second;
    second.readSettings();
    QVERIFY(showAndWait(second));
    QCOMPARE(second.dockWidgetArea(second.findChild<QDockWidget *>(QStringLiteral("layersDock"))), Qt::LeftDockWidgetArea);
    QVERIFY(second.findChild<QDockWidget *>(QStringLiteral("historyDock"))->isHidden());
    QVERIFY(second.findChild<QToolBar *>(QStringLiteral("containerToolBar"))->isHidden());
    QVERIFY(!second.findChild<QToolBar *>(QStringLiteral("workflowToolBar"))->isHidden());

    // A layout of another version (an older editor's) is not restored: the default one shows.
    {
        QSettings settings;
        settings.setValue(QStringLiteral("window/state"), second.saveState(1));
    }
    MainWindow third;
    third.readSettings();
    QVERIFY(showAndWait(third));
    QCOMPARE(third.dockWidgetArea(third.findChild<QDockWidget *>(QStringLiteral("layersDock"))), Qt::RightDockWidgetArea);
    QVERIFY(!third.findChild<QDockWidget *>(QStringLiteral("historyDock"))->isHidden());
    QSettings().remove(QStringLiteral("window"));
}

namespace {

/// Triggers a stage action and waits for its run to finish; whether it applied its result.
bool runStage(MainWindow &window, const char *name)
{
    QSignalSpy finished(&window, &MainWindow::stageFinished);
    QAction *a = window.findChild<QAction *>(QString::fromLatin1(name));
    if (!a || !a->isEnabled())
        return false;
    a->trigger();
    if (!window.isStageRunning() || !finished.wait(60000))
        return false;
    return finished.constFirst().constFirst().toBool();
}

} // namespace

void TestMainWindow::rightToLeftTextRunsFromTheRightInTheTextFields()
{
    // A Hebrew text in the Text dock runs from the right, and in the toolbar's text field the
    // clear button moves to the left, where it does not cover the text's first letters (it hid
    // the "ש" of "שלום" before); a Latin text puts both back.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    QPlainTextEdit *text = t.window.letters()->textEdit();
    auto *word = t.window.findChild<QLineEdit *>(QStringLiteral("wordEdit"));
    QVERIFY(word);
    QCOMPARE(word->layoutDirection(), Qt::LeftToRight);
    text->setPlainText(QStringLiteral("\u05e9\u05dc\u05d5\u05dd world"));
    QCOMPARE(text->document()->defaultTextOption().textDirection(), Qt::RightToLeft);
    QVERIFY(text->document()->defaultTextOption().alignment() & Qt::AlignRight);
    word->setText(QStringLiteral("\u05e9\u05dc\u05d5\u05dd world"));
    QCOMPARE(word->layoutDirection(), Qt::RightToLeft);
    text->setPlainText(QStringLiteral("elephant"));
    QCOMPARE(text->document()->defaultTextOption().textDirection(), Qt::LeftToRight);
    word->setText(QStringLiteral("elephant"));
    QCOMPARE(word->layoutDirection(), Qt::LeftToRight);
}

void TestMainWindow::textDockKeepsTheWorkOfUnchangedWords()
{
    // Issue 14: the Text dock takes a text of several words and lines; the letters of the words
    // kept keep their seeds, styles and glyphs (a hand-edited one too); it is one undo step.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    const callipack::model::ProjectData before = t.project().data();
    QCOMPARE(before.glyphs.size(), 8);
    QPainterPath edited = before.glyphs[2].outline;
    edited.translate(1.0, 0.0);
    t.stack().push(new callipack::commands::EditGlyphOutlineCommand(&t.window.document().project(), 2, edited));
    const callipack::model::ProjectData editedData = t.project().data();
    const int entries = t.stack().count();

    callipack::app::LettersWidget *dock = t.window.letters();
    QPlainTextEdit *text = dock->textEdit();
    QCOMPARE(text->toPlainText(), QStringLiteral("elephant"));
    auto *setText = dock->findChild<QPushButton *>(QStringLiteral("setText"));
    QVERIFY(setText);
    QVERIFY(!setText->isEnabled());
    text->setPlainText(QStringLiteral("the elephant\nnever forgets"));
    QVERIFY(setText->isEnabled());
    QTest::mouseClick(setText, Qt::LeftButton);
    QCOMPARE(t.stack().count(), entries + 1);
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) { // the user guide's picture
        t.window.letters()->setCurrentLetter(12);
        guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-2-text.png"));
    }
    QCOMPARE(t.project().text(), QStringLiteral("the elephant\nnever forgets"));
    {
        // The toolbar's field shows the text from its start (it showed its last words).
        auto *word = t.window.findChild<QLineEdit *>(QStringLiteral("wordEdit"));
        QVERIFY(word);
        QCOMPARE(word->text(), QStringLiteral("the elephant \u21B5 never forgets"));
        QCOMPARE(word->cursorPosition(), 0);
    }
    const auto &letters = t.project().letters();
    QCOMPARE(letters.size(), 3 + 8 + 5 + 7);
    QCOMPARE(letters[3].word, 1);
    QCOMPARE(letters[11].line, 1);
    // "elephant" is letters 3–10 now: its seeds, glyphs and the hand edit are kept.
    for (int i = 0; i < 8; ++i) {
        QCOMPARE(letters[3 + i].seed, editedData.letters[i].seed);
        const int g = t.project().glyphIndexOf(3 + i);
        QVERIFY(g >= 0);
        for (const callipack::model::WarpedGlyph &old : editedData.glyphs)
            if (old.letter == i)
                QCOMPARE(t.project().glyphs()[g].outline, old.outline);
    }
    QVERIFY(t.project().glyphs()[t.project().glyphIndexOf(5)].handEdited);
    QCOMPARE(t.project().glyphIndexOf(0), -1); // "the" is new: no glyph yet
    QCOMPARE(t.project().subregionIndexOf(12), -1);
    // … but a place by the kept letters, inside the shape, where it shows and can be moved.
    for (int j : {0, 1, 2, 11, 12, 18, 22})
        QVERIFY2(callipack::model::isInsideContainer(t.project().container(), letters[j].seed.position),
                 qPrintable(QStringLiteral("letter %1 at (%2, %3)").arg(j).arg(letters[j].seed.position.x()).arg(letters[j].seed.position.y())));
    // The table names each letter's word and line.
    QVERIFY(dock->letterTable()->topLevelItem(12)->text(9).contains(QStringLiteral("never")));
    t.stack().undo();
    QVERIFY(t.project().data() == editedData);
    QCOMPARE(text->toPlainText(), QStringLiteral("elephant"));

    // The case policy is one undoable choice, saved with the project.
    QComboBox *cases = dock->casePolicyBox();
    QCOMPARE(cases->currentData().toInt(), int(before.casePolicy));
    const int asTyped = cases->findData(int(callipack::model::CasePolicy::AsTyped));
    cases->setCurrentIndex(asTyped);
    Q_EMIT cases->activated(asTyped);
    QCOMPARE(t.project().casePolicy(), callipack::model::CasePolicy::AsTyped);
    t.stack().undo();
    QCOMPARE(t.project().casePolicy(), before.casePolicy);
    QCOMPARE(cases->currentData().toInt(), int(before.casePolicy));

    // So is the text flow: columns, then Auto Place runs the letters down the shape.
    QComboBox *flow = dock->textFlowBox();
    QCOMPARE(flow->currentData().toInt(), int(callipack::model::TextFlow::Rows));
    const int columns = flow->findData(int(callipack::model::TextFlow::Columns));
    flow->setCurrentIndex(columns);
    Q_EMIT flow->activated(columns);
    QCOMPARE(t.project().textFlow(), callipack::model::TextFlow::Columns);
    QCOMPARE(t.stack().undoText(), QStringLiteral("Set the text in columns"));
    QVERIFY(runStage(t.window, "autoPlaceAction"));
    {
        const auto &placed = t.project().letters();
        QVERIFY2(placed[1].seed.position.y() > placed[0].seed.position.y(), "the second letter is below the first");
    }
    t.stack().undo(); // the placement
    t.stack().undo(); // the flow
    QCOMPARE(t.project().textFlow(), callipack::model::TextFlow::Rows);
    QCOMPARE(flow->currentData().toInt(), int(callipack::model::TextFlow::Rows));

    // A word region (issue 14, item 3): drawn round the letters of a word, it names that word;
    // one undo entry, shown on the canvas, and Auto Place then keeps the word inside it.
    QVERIFY(t.window.setWord(QStringLiteral("the elephant\nnever forgets")));
    QVERIFY(runStage(t.window, "autoPlaceAction"));
    const int regionsBefore = int(t.project().constraints().size());
    QRectF around; // the seeds of "never" (word 2)
    for (const callipack::model::Letter &l : t.project().letters())
        if (l.word == 2)
            around = around.isNull() ? QRectF(l.seed.position, QSizeF(1, 1)) : around.united(QRectF(l.seed.position, QSizeF(1, 1)));
    t.window.findChild<QAction *>(QStringLiteral("wordRegionLassoAction"))->trigger();
    const QPointF c = around.center();
    const double radius = 0.5 * std::hypot(around.width(), around.height()) + 20;
    drawScene(t.window.canvas(), loop(c, radius));
    QCOMPARE(int(t.project().constraints().size()), regionsBefore + 1);
    const callipack::model::ConstraintCurve region = t.project().constraints().last();
    QCOMPARE(region.kind, callipack::model::ConstraintCurve::Kind::WordRegion);
    QVERIFY(region.words.contains(2));
    QCOMPARE(t.stack().text(t.stack().index() - 1), QStringLiteral("Add word region"));
    QVERIFY(t.window.scene()->constraintItems().last()->toolTip().startsWith(QStringLiteral("Word region")));
    QVERIFY(runStage(t.window, "autoPlaceAction"));
    for (const callipack::model::Letter &l : t.project().letters())
        QCOMPARE(region.polygon.containsPoint(l.seed.position, Qt::OddEvenFill), region.words.contains(l.word));
    QVERIFY2(t.errors.messages.isEmpty(), qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
}

void TestMainWindow::glyphsThatDoNotReadAreMarked()
{
    // Issue 13: after every edit the editor works out in the background whether each glyph
    // still reads — its pieces and holes, and the judge's reading — and marks the ones that do
    // not, on the canvas and in the Word & Letters dock.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    callipack::app::LegibilityWatcher *watcher = t.window.legibility();
    QVERIFY(watcher);
    QVERIFY(watcher->waitUntilIdle(60000));
    QTreeWidget *table = t.window.letters()->letterTable();
    constexpr int kReads = 1;
    QCOMPARE(table->headerItem()->text(kReads), QStringLiteral("Reads"));
    for (const callipack::model::WarpedGlyph &g : t.project().glyphs()) {
        const auto state = watcher->state(g.letter);
        QVERIFY(state.known);
        QVERIFY2(state.whole(), "the sample's glyphs keep their letters' pieces and holes");
        QVERIFY(state.verdict); // the bundled judge read it
        QCOMPARE(t.window.scene()->legibilityBadge(g.letter) != nullptr, state.readsBadly());
        QVERIFY(!table->topLevelItem(g.letter)->text(kReads).isEmpty());
    }

    // The designer fills in a counter by hand: the glyph is torn, the badge appears.
    int index = -1;
    for (int i = 0; i < t.project().glyphs().size() && index < 0; ++i)
        if (watcher->state(t.project().glyphs()[i].letter).expected.holes > 0)
            index = i;
    QVERIFY2(index >= 0, "the sample has a glyph with a counter");
    const int letter = t.project().glyphs()[index].letter;
    QPainterPath blob;
    blob.addEllipse(t.project().glyphs()[index].outline.boundingRect());
    t.stack().push(new callipack::commands::EditGlyphOutlineCommand(&t.window.document().project(), index, blob));
    QVERIFY(watcher->waitUntilIdle(30000));
    const auto torn = watcher->state(letter);
    QVERIFY(torn.known && !torn.whole() && torn.readsBadly());
    QGraphicsItem *badge = t.window.scene()->legibilityBadge(letter);
    QVERIFY(badge);
    QVERIFY(badge->isVisible());
    QVERIFY2(badge->toolTip().startsWith(QStringLiteral("Torn:")), qPrintable(badge->toolTip()));
    // The badge stands on its own glyph: on screen it lies inside the glyph's box at its
    // top-right corner, not over the neighbour to the right or above (it was centred on it).
    {
        CanvasView *view = t.window.canvas();
        const QRectF glyphBox = view->mapFromScene(blob.boundingRect()).boundingRect();
        const QRectF onScreen = badge->deviceTransform(view->viewportTransform()).mapRect(badge->boundingRect());
        QVERIFY2(onScreen.right() <= glyphBox.right() + 1.5 && onScreen.top() >= glyphBox.top() - 1.5,
                 qPrintable(QStringLiteral("badge %1,%2 %3x%4 against the glyph's %5,%6 %7x%8")
                                .arg(onScreen.x()).arg(onScreen.y()).arg(onScreen.width()).arg(onScreen.height())
                                .arg(glyphBox.x()).arg(glyphBox.y()).arg(glyphBox.width()).arg(glyphBox.height())));
        QVERIFY(onScreen.width() >= 10.0); // still a badge's size on screen
    }
    QCOMPARE(table->topLevelItem(letter)->text(kReads), QStringLiteral("torn"));
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR")) // the user guide's picture
        guidePicture(t.window).save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/guide-7-legibility.png"));

    // Undo: the glyph as it was, known at once (kept by outline), and no badge.
    t.stack().undo();
    QVERIFY(watcher->state(letter).known);
    QCOMPARE(t.window.scene()->legibilityBadge(letter) != nullptr, watcher->state(letter).readsBadly());
    QVERIFY(table->topLevelItem(letter)->text(kReads) != QStringLiteral("torn"));
}

void TestMainWindow::automaticExclusionCanBePackedAfterAll()
{
    // The sample's trunk was left out by Auto Place (an automatic exclusion, drawn hatched):
    // right-clicking it offers to pack it after all, one history entry, undoable.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    QCOMPARE(t.project().constraints().size(), 1);
    const callipack::model::ConstraintCurve trunk = t.project().constraints().first();
    QVERIFY(trunk.automatic);
    QVERIFY(t.window.scene()->constraintItems().first()->toolTip().startsWith(QStringLiteral("Thin part")));
    // A point inside the curve and inside the container, from the trunk's tip up (its root
    // meets the body, where a glyph may be drawn).
    QPointF inside;
    const QRectF box = trunk.polygon.boundingRect();
    for (int i = 399; i >= 0 && inside.isNull(); --i) {
        const QPointF p(box.left() + box.width() * ((i % 20) + 0.5) / 20, box.top() + box.height() * ((i / 20) + 0.5) / 20);
        if (trunk.polygon.containsPoint(p, Qt::OddEvenFill) && t.project().container().pixelColor(p.toPoint()).black() > 128)
            inside = p;
    }
    QVERIFY(!inside.isNull());
    QStringList offered;
    t.window.setCanvasMenuHook([&](QMenu *menu) {
        for (QAction *a : menu->actions())
            offered << a->text();
        if (QAction *remove = menu->findChild<QAction *>(QStringLiteral("removeConstraintAction")))
            remove->trigger();
    });
    CanvasView *view = t.window.canvas();
    const QPoint at = view->mapFromScene(inside);
    QContextMenuEvent event(QContextMenuEvent::Mouse, at, view->viewport()->mapToGlobal(at));
    QCoreApplication::sendEvent(view->viewport(), &event);
    QCOMPARE(offered, QStringList{QStringLiteral("Pack This Thin Part Too")});
    QVERIFY(t.project().constraints().isEmpty());
    QCOMPARE(t.stack().count(), 1);
    QCOMPARE(t.stack().text(0), QStringLiteral("Remove exclusion"));
    t.stack().undo();
    QCOMPARE(t.project().constraints().size(), 1);
    QVERIFY(t.project().constraints().first() == trunk);
    // Outside every curve there is no menu.
    offered.clear();
    const QPoint elsewhere = view->mapFromScene(QPointF(2, 2));
    QContextMenuEvent outside(QContextMenuEvent::Mouse, elsewhere, view->viewport()->mapToGlobal(elsewhere));
    QCoreApplication::sendEvent(view->viewport(), &outside);
    QVERIFY(offered.isEmpty());
}

namespace {
/// The built plugins and tests/fixtures/c (fixture-hostile-style, whose "mode" misbehaves).
void discoverWithHostileStyle(callipack::plugins::PluginRegistry &registry)
{
    registry.discover({QStringLiteral(CALLIPACK_BINARY_DIR "/lib/callipack/plugins"),
                       QStringLiteral(CALLIPACK_BINARY_DIR "/tests/fixture-plugins/c")},
                      false);
}
} // namespace

void TestMainWindow::aFailingStyleShowsItsMessageOnTheCanvas()
{
    // Issue 17: a style plugin that throws on a glyph leaves it drawn as plain ink, with a badge
    // on the canvas that says why — a real plugin (tests/fixtures/c), not a blank glyph.
    callipack::plugins::PluginRegistry registry; // outlives the window that points at it
    discoverWithHostileStyle(registry);
    QVERIFY(registry.renderStyle(QStringLiteral("fixture-hostile-style")));
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    t.window.scene()->setStyleRegistry(&registry);
    QVERIFY(!t.window.scene()->legibilityBadge(2) || !t.window.scene()->legibilityBadge(2)->toolTip().startsWith(QStringLiteral("Drawn as plain ink")));
    callipack::model::GlyphStyle hostile = t.project().letters()[2].style;
    hostile.styleId = QStringLiteral("fixture-hostile-style");
    hostile.parameters = {{QStringLiteral("mode"), QStringLiteral("throw")}};
    t.stack().push(new callipack::commands::SetLetterStylesCommand(&t.window.document().project(), {{2, hostile}},
                                                                   QStringLiteral("hostile style")));
    QGraphicsItem *badge = t.window.scene()->legibilityBadge(2);
    QVERIFY(badge);
    QVERIFY2(badge->toolTip().startsWith(QStringLiteral("Drawn as plain ink: style fixture-hostile-style failed on letter")),
             qPrintable(badge->toolTip()));
    QVERIFY2(badge->toolTip().contains(QStringLiteral("told to fail")), qPrintable(badge->toolTip()));
    t.stack().undo(); // the style back: no such badge
    QVERIFY(!t.window.scene()->legibilityBadge(2) || !t.window.scene()->legibilityBadge(2)->toolTip().startsWith(QStringLiteral("Drawn as plain ink")));
}

void TestMainWindow::aSlowStyleIsDrawnInTheBackgroundAndCanBeStopped()
{
    // Issue 19: a style that takes its whole time on every glyph (the fixture's "spin", here with
    // a 400 ms budget) used to freeze the editor for 8 × its time, then for the first glyph's;
    // now every glyph is drawn on a worker, the edit returns before even one of them is done,
    // and Stop Drawing Styles in the status bar stops waiting for them.
    callipack::plugins::PluginRegistry registry; // outlives the window that points at it
    discoverWithHostileStyle(registry);
    QVERIFY(registry.renderStyle(QStringLiteral("fixture-hostile-style")));
    const int budget = callipack::io::styleTimeBudgetMs();
    callipack::io::setStyleTimeBudgetMs(400);
    const auto restore = qScopeGuard([budget] { callipack::io::setStyleTimeBudgetMs(budget); });
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    callipack::app::CanvasScene *scene = t.window.scene();
    scene->setStyleRegistry(&registry);
    auto *label = t.window.findChild<QLabel *>(QStringLiteral("stylesPendingLabel"));
    auto *stop = t.window.findChild<QToolButton *>(QStringLiteral("stylesCancelButton"));
    QVERIFY(label && stop);
    QVERIFY(stop->isHidden());

    auto everywhere = [&](const QString &mode) {
        QMap<int, callipack::model::GlyphStyle> styles;
        for (int i = 0; i < t.project().letters().size(); ++i) {
            callipack::model::GlyphStyle spin = t.project().letters()[i].style;
            spin.styleId = QStringLiteral("fixture-hostile-style");
            spin.parameters = {{QStringLiteral("mode"), mode}};
            styles.insert(i, spin);
        }
        return styles;
    };
    auto spinEverywhere = [&] { return everywhere(QStringLiteral("spin")); };
    QElapsedTimer clock;
    // What the restyle itself costs the editor (8 letters changed, the canvas and the docks
    // rebuilt: a few ms, a few hundred under the sanitizers), with the fixture's fast fill.
    clock.start();
    t.stack().push(new callipack::commands::SetLetterStylesCommand(&t.window.document().project(),
                                                                   everywhere(QStringLiteral("fill")), QStringLiteral("fast style")));
    const qint64 fast = clock.elapsed();
    QTRY_COMPARE(scene->stylesPending(), 0);
    t.stack().undo();
    QTRY_COMPARE(scene->stylesPending(), 0);
    clock.restart();
    t.stack().push(new callipack::commands::SetLetterStylesCommand(&t.window.document().project(), spinEverywhere(),
                                                                   QStringLiteral("slow style")));
    const qint64 took = clock.elapsed();
    const int glyphs = int(t.project().glyphs().size());
    // Drawn on the spot, every glyph would have taken its 400 ms (3.2 s); the rebuild waits for
    // the workers 40 ms at most: the slow restyle costs the editor less than one glyph's time
    // more than the fast one.
    QVERIFY2(took < fast + 300, qPrintable(QStringLiteral("the edit took %1 ms, %2 ms with a fast style").arg(took).arg(fast)));
    QCOMPARE(scene->stylesPending(), glyphs);
    QVERIFY(stop->isVisible() && label->isVisible());
    QCOMPARE(label->text(), QStringLiteral("Drawing the style of %1 glyphs…").arg(glyphs));
    if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR"))
        t.window.grab().save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/styles-pending.png"));

    // Stop waiting: the glyphs still pending are plain ink, their badges say why; nothing else moved.
    const callipack::model::ProjectData before = t.project().data();
    QTest::mouseClick(stop, Qt::LeftButton);
    QCOMPARE(scene->stylesPending(), 0);
    QVERIFY(stop->isHidden() && label->isHidden());
    int cancelled = 0;
    for (const auto &g : t.project().glyphs())
        if (QGraphicsItem *badge = scene->legibilityBadge(g.letter))
            cancelled += badge->toolTip().contains(QStringLiteral("drawing its style was cancelled")) ? 1 : 0;
    QCOMPARE(cancelled, glyphs);
    QVERIFY(t.project().data() == before);

    // Undo brings the solid style back at once; redo draws the slow one in the background to the end.
    t.stack().undo();
    QCOMPARE(scene->stylesPending(), 0);
    t.stack().redo();
    QCOMPARE(scene->stylesPending(), glyphs);
    QTRY_COMPARE_WITH_TIMEOUT(scene->stylesPending(), 0, 20000);
    QVERIFY(stop->isHidden());
    for (const auto &g : t.project().glyphs()) {
        QGraphicsItem *badge = scene->legibilityBadge(g.letter);
        QVERIFY(badge);
        QVERIFY2(badge->toolTip().contains(QStringLiteral("stopped at the deadline")), qPrintable(badge->toolTip()));
    }
}

void TestMainWindow::exportsDrawOnAWorkerAndCanBeCancelled()
{
    // Issue 19: an export drew every glyph's style on the GUI thread, so a slow style froze the
    // editor for the whole export. Now it draws on a worker: the window keeps running its event
    // loop (timers fire, it repaints), a progress dialog can cancel, and a cancelled export writes
    // nothing. The window's own registry must know the fixture style: its folder goes on the
    // plugin path before the window discovers its plugins.
    const QByteArray oldPath = qgetenv("CALLIPACK_PLUGIN_PATH");
    qputenv("CALLIPACK_PLUGIN_PATH", QByteArray(CALLIPACK_BINARY_DIR "/tests/fixture-plugins/c"));
    const auto restorePath = qScopeGuard([oldPath] {
        if (oldPath.isEmpty())
            qunsetenv("CALLIPACK_PLUGIN_PATH");
        else
            qputenv("CALLIPACK_PLUGIN_PATH", oldPath);
    });
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    QMap<int, callipack::model::GlyphStyle> styles;
    for (int i = 0; i < t.project().letters().size(); ++i) {
        callipack::model::GlyphStyle patient = t.project().letters()[i].style;
        patient.styleId = QStringLiteral("fixture-hostile-style");
        patient.parameters = {{QStringLiteral("mode"), QStringLiteral("patient")}}; // 150 ms a glyph
        styles.insert(i, patient);
    }
    t.stack().push(new callipack::commands::SetLetterStylesCommand(&t.window.document().project(), styles,
                                                                   QStringLiteral("patient style")));
    const int letters = int(t.project().letters().size());
    QTemporaryDir dir;
    const QString svg = dir.filePath(QStringLiteral("patient.svg"));

    // The whole export: 8 × 150 ms on the worker while the window's timers keep firing.
    int ticks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, &tick, [&ticks] { ++ticks; });
    tick.start(20);
    QElapsedTimer clock;
    clock.start();
    QVERIFY2(t.window.exportTo(svg, {}), qPrintable(t.errors.messages.join(QLatin1Char('\n'))));
    const qint64 took = clock.elapsed();
    tick.stop();
    QVERIFY2(took >= 150 * letters, qPrintable(QString::number(took)));
    QVERIFY2(ticks >= int(took / 20) / 2, qPrintable(QStringLiteral("%1 ticks in %2 ms").arg(ticks).arg(took)));
    QFile written(svg);
    QVERIFY(written.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&written);
    int glyphs = 0;
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.attributes().hasAttribute(QStringLiteral("data-letter")))
            ++glyphs;
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(glyphs, letters);

    // Cancel from the progress dialog a moment in: nothing written, no error, the project as it was.
    const QString cancelled = dir.filePath(QStringLiteral("cancelled.svg"));
    const callipack::model::ProjectData before = t.project().data();
    bool clicked = false;
    QTimer::singleShot(450, &t.window, [&] {
        auto *progress = t.window.findChild<QProgressDialog *>(QStringLiteral("exportProgress"));
        QVERIFY(progress);
        QVERIFY(progress->isVisible()); // shown after 0.3 s
        if (qEnvironmentVariableIsSet("CALLIPACK_SCREENSHOT_DIR"))
            progress->grab().save(qEnvironmentVariable("CALLIPACK_SCREENSHOT_DIR") + QStringLiteral("/export-progress.png"));
        auto *cancel = progress->findChild<QPushButton *>();
        QVERIFY(cancel);
        QTest::mouseClick(cancel, Qt::LeftButton);
        clicked = true;
    });
    clock.restart();
    QVERIFY(!t.window.exportTo(cancelled, {}));
    QVERIFY(clicked);
    QVERIFY2(clock.elapsed() < 150 * letters, qPrintable(QString::number(clock.elapsed())));
    QVERIFY(!QFile::exists(cancelled));
    QVERIFY(QDir(dir.path()).entryList(QDir::Files) == QStringList{QStringLiteral("patient.svg")}); // no temporary left
    QVERIFY(t.errors.messages.isEmpty());
    QVERIFY(t.window.statusBar()->currentMessage().startsWith(QStringLiteral("Export cancelled")));
    QVERIFY(t.project().data() == before);
    QVERIFY(!t.window.findChild<QProgressDialog *>(QStringLiteral("exportProgress")));
}

void TestMainWindow::warpAndMatchNamesItsScope()
{
    // Issue 18: F7 used to work on a leftover selection without saying so. Its menu text and
    // tooltip say what it will do; the toolbar keeps the short name.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QAction *match = t.window.findChild<QAction *>(QStringLiteral("warpMatchAction"));
    QVERIFY(match);
    QCOMPARE(match->text(), QStringLiteral("&Warp && Match All 8 Letters"));
    QVERIFY(match->toolTip().startsWith(QStringLiteral("Warp and match all 8 letters")));
    QCOMPARE(match->iconText(), QStringLiteral("Warp && Match"));
    t.window.scene()->letterItems()[1]->setSelected(true);
    t.window.scene()->letterItems()[4]->setSelected(true);
    QCOMPARE(match->text(), QStringLiteral("&Warp && Match 2 Selected Letters"));
    QVERIFY(match->toolTip().startsWith(QStringLiteral("Warp and match the 2 selected letters")));
    t.window.scene()->letterItems()[4]->setSelected(false);
    QCOMPARE(match->text(), QStringLiteral("&Warp && Match the Selected Letter"));
    t.window.scene()->clearSelection();
    QCOMPARE(match->text(), QStringLiteral("&Warp && Match All 8 Letters"));
    QCOMPARE(match->iconText(), QStringLiteral("Warp && Match"));
    // Edit › Select All Letters and Select None.
    t.window.findChild<QAction *>(QStringLiteral("selectAllAction"))->trigger();
    QCOMPARE(t.window.selectedLetters().size(), 8);
    QCOMPARE(match->text(), QStringLiteral("&Warp && Match 8 Selected Letters"));
    t.window.findChild<QAction *>(QStringLiteral("selectNoneAction"))->trigger();
    QVERIFY(t.window.selectedLetters().isEmpty());
    QCOMPARE(match->text(), QStringLiteral("&Warp && Match All 8 Letters"));
}

void TestMainWindow::saveAsSuggestsAName()
{
    // Issue 18: Save As and Export suggested "Untitled" for a document started from a photo.
    TestWindow t;
    QCOMPARE(t.window.suggestedBaseName(), QStringLiteral("Untitled"));
    QVERIFY(t.window.newFromImage(QStringLiteral(CALLIPACK_SOURCE_DIR "/resources/sample/elephant-photo.png"), false));
    QCOMPARE(t.window.suggestedBaseName(), QStringLiteral("elephant-photo"));
    QVERIFY(t.window.newFile());
    QCOMPARE(t.window.suggestedBaseName(), QStringLiteral("Untitled"));
    QVERIFY(t.window.setWord(QStringLiteral("Café/au lait")));
    QCOMPARE(t.window.suggestedBaseName(), QStringLiteral("Caféau")); // no '/' in a file name
    t.prompt.answer = QMessageBox::Discard;
    QVERIFY(t.window.openFile(kSample));
    QCOMPARE(t.prompt.calls, 1); // asked once about the unsaved text
    QCOMPARE(t.window.suggestedBaseName(), QStringLiteral("sample"));
}

void TestMainWindow::arrowKeysNudgeTheSelection()
{
    // Issue 18: arrow keys scrolled the view instead of moving the selected letters. Now each
    // press moves them a container pixel (Shift: ten), and holding a key is one undo step.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    CanvasView *view = t.window.canvas();
    QVERIFY(view);
    view->setFocus();
    const QPointF a = t.project().letters()[1].seed.position, b = t.project().letters()[3].seed.position;
    const QPointF c = t.project().letters()[2].seed.position;
    t.window.scene()->letterItems()[1]->setSelected(true);
    t.window.scene()->letterItems()[3]->setSelected(true);
    const int steps = t.stack().count();
    QTest::keyPress(view, Qt::Key_Right);
    QTest::keyPress(view, Qt::Key_Right); // a held key repeats its press before one release
    QTest::keyRelease(view, Qt::Key_Right);
    QCOMPARE(t.project().letters()[1].seed.position, a + QPointF(2, 0));
    QCOMPARE(t.project().letters()[3].seed.position, b + QPointF(2, 0));
    QCOMPARE(t.project().letters()[2].seed.position, c); // not selected: not moved
    QCOMPARE(t.stack().count(), steps + 1);
    QCOMPARE(t.stack().undoText(), QStringLiteral("Nudge 2 letters"));
    QTest::keyClick(view, Qt::Key_Up, Qt::ShiftModifier);
    QCOMPARE(t.project().letters()[1].seed.position, a + QPointF(2, -10));
    QCOMPARE(t.stack().count(), steps + 2);
    t.stack().undo();
    t.stack().undo();
    QCOMPARE(t.project().letters()[1].seed.position, a);
    QCOMPARE(t.project().letters()[3].seed.position, b);
    // Nothing selected: the keys are the view's again, and nothing is recorded.
    t.window.scene()->clearSelection();
    QTest::keyClick(view, Qt::Key_Left);
    QCOMPARE(t.project().letters()[1].seed.position, a);
    QCOMPARE(t.stack().index(), steps);
}

void TestMainWindow::historyHomeStopsAtTheFirstEdit()
{
    // Issue 18: Home in the History list jumped to the empty document, undoing everything.
    TestWindow t;
    QVERIFY(t.window.openFile(kSample));
    QVERIFY(showAndWait(t.window));
    CanvasView *view = t.window.canvas();
    view->setFocus();
    t.window.scene()->letterItems()[1]->setSelected(true);
    for (Qt::Key key : {Qt::Key_Right, Qt::Key_Down, Qt::Key_Left})
        QTest::keyClick(view, key); // three steps
    QCOMPARE(t.stack().index(), 3);
    QUndoView *history = t.window.historyView();
    history->setFocus();
    QTest::keyClick(history, Qt::Key_Home);
    QCOMPARE(t.stack().index(), 1); // the first edit, not the empty document
    QTest::keyClick(history, Qt::Key_Up);
    QCOMPARE(t.stack().index(), 0); // on purpose: one more step up
    QTest::keyClick(history, Qt::Key_End);
    QCOMPARE(t.stack().index(), 3);
}

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
