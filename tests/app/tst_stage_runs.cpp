// SPDX-License-Identifier: GPL-3.0-or-later
// The editor's workflow: stage runs on the worker thread (one undo entry each, undo restores
// the bytes, cancel changes nothing, one run at a time, errors reported), the Stage settings
// form generated from a plugin's schema, and export.
#include "canvas/canvas_scene.h"
#include "canvas/canvas_view.h"
#include "dialogs/export_dialog.h"
#include "canvas/letter_item.h"
#include "main_window.h"
#include "docks/stage_settings_widget.h"

#include <callipack/commands/project_commands.h>
#include <callipack/io/project_file.h>
#include <callipack/model/document.h>
#include <callipack/plugins/plugin_registry.h>

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QSettings>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QStyle>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

using callipack::app::MainWindow;
using callipack::app::StageSettingsWidget;
namespace io = callipack::io;
namespace model = callipack::model;

namespace {

const QString kSample = QStringLiteral(CALLIPACK_SOURCE_DIR "/resources/sample/sample.callipack");
constexpr int kStageTimeout = 240000; // ms; a Release build takes seconds

// A window on the sample whose error reports are recorded instead of shown.
struct SampleWindow {
    MainWindow window;
    QStringList errors;
    SampleWindow()
    {
        window.setErrorReporter([this](QWidget *, const QString &, const QString &message) { errors << message; });
        window.setUnsavedChangesPrompt([](QWidget *, const QString &) { return QMessageBox::Discard; });
    }
    bool open() { return window.openFile(kSample); }
    QUndoStack &stack() { return window.document().undoStack(); }
    const model::Project &project() { return window.document().project(); }
    QByteArray bytes() { return io::serializeProject(project().data()); }
    QAction *action(const char *name) { return window.findChild<QAction *>(QLatin1String(name)); }
    // Triggers an action and waits for its run; the stageFinished argument, or nullopt on timeout.
    std::optional<bool> runAction(const char *name)
    {
        QSignalSpy finished(&window, &MainWindow::stageFinished);
        QAction *a = action(name);
        if (!a || !a->isEnabled())
            return std::nullopt;
        a->trigger();
        if (!window.isStageRunning() || !finished.wait(kStageTimeout))
            return std::nullopt;
        return finished.constFirst().constFirst().toBool();
    }
};

bool sameSubregions(const QVector<model::Subregion> &a, const QVector<model::Subregion> &b)
{
    if (a.size() != b.size())
        return false;
    for (int i = 0; i < a.size(); ++i)
        if (a[i].letter != b[i].letter || a[i].path != b[i].path)
            return false;
    return true;
}

} // namespace

class TestStageRuns : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();

    void subdivideStepIsOneUndoEntry();
    void newWordToGlyphs();
    void theTextFieldShowsTheWholeWord();
    void subdivideRunTakesTheIterationsSetting();
    void warpAndMatchAllLetters();
    void warpAndMatchSelectedLetter();
    void cancelLeavesTheModelUntouched();
    void secondRunIsRefused();
    void failuresAreReported();
    void editDuringRunDiscardsTheResult();
    void settingsFormFollowsTheSchema();
    void settingsEditsMergeAndUndo();
    void settingChangesRerunWhatTheyInvalidate();
    void exportWritesFiles();
    void exportDialogOptions();
};

void TestStageRuns::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("CallipackTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_stage_runs"));
    QVERIFY2(QFile::exists(kSample), qPrintable(kSample));
    // The default discovery: <build>/tests/../lib/callipack/plugins.
    MainWindow window;
    const auto &registry = window.pluginRegistry();
    for (const auto &[stage, id] : {std::pair{callipack::plugins::Stage::Subdivider, "subdivide-levelset"},
                                    std::pair{callipack::plugins::Stage::Warper, "warp-meanvalue"},
                                    std::pair{callipack::plugins::Stage::Matcher, "match-shapecontext"},
                                    std::pair{callipack::plugins::Stage::RenderStyle, "style-solid"}}) {
        const QString message = registry.unavailableMessage(stage, QLatin1String(id));
        QVERIFY2(message.isEmpty(), qPrintable(message));
    }
}

void TestStageRuns::subdivideStepIsOneUndoEntry()
{
    SampleWindow w;
    QVERIFY(w.open());
    const QByteArray before = w.bytes();
    const QVector<model::Subregion> regionsBefore = w.project().subregions();
    QVERIFY(!w.project().glyphs().isEmpty());
    const int count = w.stack().count();

    const std::optional<bool> applied = w.runAction("subdivideStepAction");
    QVERIFY(applied);
    QVERIFY2(*applied, qPrintable(w.errors.join(QLatin1Char('\n'))));
    QCOMPARE(w.stack().count(), count + 1);
    QCOMPARE(w.stack().text(count), QStringLiteral("Subdivide (1 step)"));
    QCOMPARE(w.project().subregions().size(), w.project().letters().size());
    QVERIFY(!sameSubregions(w.project().subregions(), regionsBefore));
    QVERIFY(w.project().glyphs().isEmpty()); // fitted to the old subregions
    QVERIFY(w.action("subdivideStepAction")->isEnabled());
    const QByteArray after = w.bytes();

    w.stack().undo();
    QCOMPARE(w.bytes(), before);
    w.stack().redo();
    QCOMPARE(w.bytes(), after);
    QVERIFY(w.errors.isEmpty());
}

void TestStageRuns::newWordToGlyphs()
{
    SampleWindow w;
    QVERIFY(w.open());
    // Step 2 from the toolbar's line edit: one command, the old subregions and glyphs gone.
    auto *word = w.window.findChild<QLineEdit *>(QStringLiteral("wordEdit"));
    QVERIFY(word);
    QCOMPARE(word->text(), QStringLiteral("elephant"));
    word->setText(QStringLiteral("mouse"));
    Q_EMIT word->editingFinished();
    QCOMPARE(w.project().text(), QStringLiteral("mouse"));
    QCOMPARE(w.stack().count(), 1);
    QVERIFY(w.project().subregions().isEmpty() && w.project().glyphs().isEmpty());
    Q_EMIT word->editingFinished(); // unchanged: nothing pushed
    QCOMPARE(w.stack().count(), 1);

    QVERIFY(w.runAction("autoPlaceAction").value_or(false));
    // The elephant's tail is too thin for a letter: Auto Place leaves it out as an automatic
    // exclusion curve, and the history entry says so; undo takes the curve away again.
    // The sample already has the automatic curve of its own placement ("elephant"); placing
    // "mouse" replaces it with the new placement's, and undo brings the old one back.
    QCOMPARE(w.stack().text(1), QStringLiteral("Auto place 5 letters, 1 thin part drawn from the container"));
    QCOMPARE(w.project().constraints().size(), 1);
    QVERIFY(w.project().constraints().first().automatic);
    QCOMPARE(w.project().constraints().first().kind, callipack::model::ConstraintCurve::Kind::Exclusion);
    const auto placed = w.project().constraints();
    w.stack().undo();
    QCOMPARE(w.project().constraints().size(), 1);
    w.stack().redo();
    QCOMPARE(w.project().constraints(), placed);
    QVERIFY(w.runAction("subdivideRunAction").value_or(false));
    QCOMPARE(w.project().subregions().size(), 5);
    QVERIFY(w.runAction("warpMatchAction").value_or(false));
    QCOMPARE(w.project().glyphs().size(), 5);
    QCOMPARE(w.stack().count(), 4);
    QVERIFY2(w.errors.isEmpty(), qPrintable(w.errors.join(QLatin1Char('\n'))));

    // Undo all the way: the sample as opened; a refused word changes nothing.
    while (w.stack().canUndo())
        w.stack().undo();
    QCOMPARE(w.bytes(), io::serializeProject(io::loadProject(kSample, nullptr).value()));
    QVERIFY(!w.window.setWord(QStringLiteral("bell\u0007")));
    QCOMPARE(w.errors.size(), 1);
    QCOMPARE(word->text(), QStringLiteral("elephant"));
}

void TestStageRuns::subdivideRunTakesTheIterationsSetting()
{
    SampleWindow w;
    QVERIFY(w.open());
    auto *project = &w.window.document().project();
    w.stack().push(new callipack::commands::SetStageParametersCommand(
        project, QStringLiteral("subdivide-levelset"), {{QStringLiteral("iterations"), 3}}));
    const int count = w.stack().count();
    const QByteArray before = w.bytes();
    const std::optional<bool> applied = w.runAction("subdivideRunAction");
    QVERIFY(applied && *applied);
    QCOMPARE(w.stack().count(), count + 1);
    QCOMPARE(w.stack().text(count), QStringLiteral("Subdivide (3 steps)"));
    w.stack().undo();
    QCOMPARE(w.bytes(), before);
}

void TestStageRuns::warpAndMatchAllLetters()
{
    SampleWindow w;
    QVERIFY(w.open());
    QVERIFY(w.runAction("subdivideStepAction").value_or(false));
    QVERIFY(w.project().glyphs().isEmpty());
    const QByteArray before = w.bytes();
    const int count = w.stack().count();

    const std::optional<bool> applied = w.runAction("warpMatchAction");
    QVERIFY(applied);
    QVERIFY2(*applied, qPrintable(w.errors.join(QLatin1Char('\n'))));
    QCOMPARE(w.stack().count(), count + 1);
    const int letters = int(w.project().letters().size());
    QCOMPARE(w.stack().text(count), QStringLiteral("Warp & match %1 letters").arg(letters));
    QCOMPARE(w.project().glyphs().size(), letters);
    for (int i = 0; i < letters; ++i) {
        QCOMPARE(w.project().glyphs()[i].letter, i);
        QVERIFY(!w.project().glyphs()[i].outline.isEmpty());
    }
    QCOMPARE(w.window.scene()->glyphItems().size(), letters);

    w.stack().undo();
    QCOMPARE(w.bytes(), before);
    QVERIFY(w.window.scene()->glyphItems().isEmpty());
}

void TestStageRuns::theTextFieldShowsTheWholeWord()
{
    // The toolbar's text field keeps room for a word however crowded the toolbar is: in a
    // 1200 px window it showed "phant" of "elephant".
    SampleWindow w;
    w.window.resize(1200, 800);
    w.window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w.window));
    QVERIFY(w.open());
    auto *word = w.window.findChild<QLineEdit *>(QStringLiteral("wordEdit"));
    QVERIFY(word);
    QCOMPARE(word->text(), QStringLiteral("elephant"));
    const int textRoom = word->width() - word->style()->pixelMetric(QStyle::PM_SmallIconSize); // the clear button
    QVERIFY2(textRoom >= word->fontMetrics().horizontalAdvance(word->text()),
             qPrintable(QStringLiteral("%1 px for a word %2 px wide").arg(textRoom).arg(word->fontMetrics().horizontalAdvance(word->text()))));
}

void TestStageRuns::warpAndMatchSelectedLetter()
{
    SampleWindow w;
    w.window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w.window));
    QVERIFY(w.open());
    const QVector<model::WarpedGlyph> glyphsBefore = w.project().glyphs();
    // Click a letter on the canvas: it becomes the selection (no command).
    callipack::app::CanvasView *view = w.window.canvas();
    int letter = -1;
    QPoint at;
    for (int i = 0; i < w.project().letters().size() && letter < 0; ++i) {
        const QPoint p = view->mapFromScene(w.project().letters()[i].seed.position);
        if (view->viewport()->rect().contains(p) && w.window.scene()->letterAt(view->mapToScene(p)) == i) {
            letter = i;
            at = p;
        }
    }
    QVERIFY(letter >= 0);
    const int count = w.stack().count();
    QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, at);
    QCOMPARE(w.stack().count(), count);
    QCOMPARE(w.window.selectedLetters(), QVector<int>{letter});

    const std::optional<bool> applied = w.runAction("warpMatchAction");
    QVERIFY(applied && *applied);
    QCOMPARE(w.stack().count(), count + 1);
    QCOMPARE(w.stack().text(count), QStringLiteral("Warp & match 1 letter"));
    // The other letters keep their glyphs exactly.
    const QVector<model::WarpedGlyph> &glyphs = w.project().glyphs();
    QCOMPARE(glyphs.size(), glyphsBefore.size());
    for (int i = 0; i < glyphs.size(); ++i) {
        QCOMPARE(glyphs[i].letter, glyphsBefore[i].letter);
        if (glyphs[i].letter != letter)
            QVERIFY(glyphs[i] == glyphsBefore[i]);
    }
    // A click on empty paper clears the selection.
    QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(2, 2));
    QVERIFY(w.window.selectedLetters().isEmpty());
}

void TestStageRuns::cancelLeavesTheModelUntouched()
{
    SampleWindow w;
    w.window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w.window));
    QVERIFY(w.open());
    const QByteArray before = w.bytes();
    const int count = w.stack().count();
    QSignalSpy finished(&w.window, &MainWindow::stageFinished);
    w.action("subdivideRunAction")->trigger();
    QVERIFY(w.window.isStageRunning());
    auto *cancel = w.window.findChild<QToolButton *>(QStringLiteral("stageCancelButton"));
    QVERIFY(cancel && cancel->isVisible() && cancel->isEnabled());
    cancel->click(); // synchronous: the run cannot end between the check above and this
    QVERIFY(finished.wait(kStageTimeout));
    QCOMPARE(finished.constFirst().constFirst().toBool(), false);
    QCOMPARE(w.stack().count(), count);
    QCOMPARE(w.bytes(), before);
    QVERIFY(w.errors.isEmpty());
    QVERIFY(!cancel->isVisible());
    QVERIFY(w.action("subdivideRunAction")->isEnabled());
}

void TestStageRuns::secondRunIsRefused()
{
    SampleWindow w;
    QVERIFY(w.open());
    QSignalSpy finished(&w.window, &MainWindow::stageFinished);
    QVERIFY(w.window.subdivideStep());
    // The action table's enabled-when rules (issue 17): no stage and no export while one runs.
    const char *const stageActions[] = {"autoPlaceAction", "subdivideStepAction", "subdivideRunAction",
                                        "warpMatchAction", "exportAction"};
    for (const char *name : stageActions)
        QVERIFY2(!w.action(name)->isEnabled(), name);
    QVERIFY(!w.window.subdivideRun());
    QVERIFY(!w.window.warpAndMatch());
    QVERIFY(finished.wait(kStageTimeout));
    QCOMPARE(finished.size(), 1);
    QCOMPARE(w.stack().count(), 1);
    for (const char *name : stageActions)
        QVERIFY2(w.action(name)->isEnabled(), name);
}

void TestStageRuns::failuresAreReported()
{
    SampleWindow w;
    // Nothing to subdivide: refused before any run, with the reason.
    QVERIFY(!w.window.subdivideStep());
    QCOMPARE(w.errors.size(), 1);
    QVERIFY(!w.window.isStageRunning());

    // A StageError on the worker: no candidate typeface to match with.
    QVERIFY(w.open());
    w.stack().push(new callipack::commands::SetCandidateSettingsCommand(
        &w.window.document().project(), {}, true, true));
    const int count = w.stack().count();
    const QByteArray before = w.bytes();
    const std::optional<bool> applied = w.runAction("warpMatchAction");
    QVERIFY(applied);
    QVERIFY(!*applied);
    QCOMPARE(w.errors.size(), 2);
    QVERIFY2(w.errors.last().contains(QStringLiteral("typeface")), qPrintable(w.errors.last()));
    QCOMPARE(w.stack().count(), count);
    QCOMPARE(w.bytes(), before);
}

void TestStageRuns::editDuringRunDiscardsTheResult()
{
    SampleWindow w;
    QVERIFY(w.open());
    QSignalSpy finished(&w.window, &MainWindow::stageFinished);
    QVERIFY(w.window.subdivideStep());
    // The word changes under the running stage: its result no longer fits.
    QVERIFY(w.window.setWord(QStringLiteral("elk")));
    QVERIFY(finished.wait(kStageTimeout));
    QCOMPARE(finished.constFirst().constFirst().toBool(), false);
    QCOMPARE(w.stack().count(), 1);
    QCOMPARE(w.stack().text(0), QStringLiteral("Set text to \u201celk\u201d"));
    QCOMPARE(w.project().text(), QStringLiteral("elk"));
    QCOMPARE(w.errors.size(), 1);
}

void TestStageRuns::settingsFormFollowsTheSchema()
{
    SampleWindow w;
    QVERIFY(w.open());
    StageSettingsWidget *form = w.window.stageSettings();
    QVERIFY(form);
    QVERIFY(form->setCurrentPlugin(QStringLiteral("subdivide-levelset")));
    const auto *info = w.window.pluginRegistry().info(QStringLiteral("subdivide-levelset"));
    QVERIFY(info && !info->parameters.specs().isEmpty());
    for (const auto &spec : info->parameters.specs()) {
        QWidget *editor = form->editor(spec.name);
        QVERIFY2(editor, qPrintable(spec.name));
        QCOMPARE(editor->objectName(), spec.name);
        using Type = callipack::stages::ParameterSpec::Type;
        switch (spec.type) {
        case Type::Int: {
            auto *spin = qobject_cast<QSpinBox *>(editor);
            QVERIFY2(spin, qPrintable(spec.name));
            QCOMPARE(spin->value(), spec.defaultValue.toInt());
            QCOMPARE(spin->minimum(), spec.minimum.toInt());
            QCOMPARE(spin->maximum(), spec.maximum.toInt());
            break;
        }
        case Type::Double: {
            auto *spin = qobject_cast<QDoubleSpinBox *>(editor);
            QVERIFY2(spin, qPrintable(spec.name));
            QCOMPARE(spin->value(), spec.defaultValue.toDouble());
            QCOMPARE(spin->maximum(), spec.maximum.toDouble());
            break;
        }
        case Type::Bool:
            QVERIFY2(qobject_cast<QCheckBox *>(editor), qPrintable(spec.name));
            QCOMPARE(qobject_cast<QCheckBox *>(editor)->isChecked(), spec.defaultValue.toBool());
            break;
        default:
            break;
        }
    }
    // The JSON's range for "iterations": 0 to 500, default 10.
    auto *iterations = qobject_cast<QSpinBox *>(form->editor(QStringLiteral("iterations")));
    QVERIFY(iterations);
    QCOMPARE(iterations->minimum(), 0);
    QCOMPARE(iterations->maximum(), 500);
    QCOMPARE(iterations->value(), 10);

    // Another plugin: its own form.
    QVERIFY(form->setCurrentPlugin(QStringLiteral("match-shapecontext")));
    QVERIFY(!form->editor(QStringLiteral("iterations")));
    QVERIFY(!form->setCurrentPlugin(QStringLiteral("no-such-plugin")));
}

void TestStageRuns::settingChangesRerunWhatTheyInvalidate()
{
    QSettings().remove(QStringLiteral("stages/rerunOnChange"));
    SampleWindow w;
    QVERIFY(w.open());
    QAction *rerun = w.action("rerunAction");
    QVERIFY(rerun && rerun->isChecked()); // on by default
    StageSettingsWidget *form = w.window.stageSettings();
    const QVector<model::WarpedGlyph> glyphs = w.project().glyphs();
    const QVector<model::Subregion> regions = w.project().subregions();
    QSignalSpy finished(&w.window, &MainWindow::stageFinished);

    // A matching weight: the glyphs are matched again, the subregions stay.
    QVERIFY(form->setCurrentPlugin(QStringLiteral("match-shapecontext")));
    auto *beta = qobject_cast<QDoubleSpinBox *>(form->editor(QStringLiteral("beta")));
    QVERIFY(beta);
    beta->setValue(1.5);
    Q_EMIT beta->editingFinished();
    QVERIFY(finished.wait(kStageTimeout));
    QCOMPARE(finished.takeFirst().first().toBool(), true);
    QCOMPARE(w.stack().count(), 2);
    QVERIFY(w.stack().text(1).startsWith(QStringLiteral("Warp & match")));
    QCOMPARE(w.project().subregions(), regions);
    QCOMPARE(w.project().glyphs().size(), glyphs.size());
    bool costsChanged = false;
    for (int i = 0; i < glyphs.size(); ++i)
        costsChanged = costsChanged || w.project().glyphs()[i].chosen.costs.total != glyphs[i].chosen.costs.total;
    QVERIFY(costsChanged);

    // A subdivision setting: subdivided again (which drops the glyphs), then matched again.
    QVERIFY(form->setCurrentPlugin(QStringLiteral("subdivide-levelset")));
    auto *gap = qobject_cast<QSpinBox *>(form->editor(QStringLiteral("gapKernel")));
    QVERIFY(gap);
    gap->setValue(gap->value() + 4); // wider gaps between the subregions
    Q_EMIT gap->editingFinished();
    QVERIFY(finished.wait(kStageTimeout));
    if (finished.size() < 2)
        QVERIFY(finished.wait(kStageTimeout));
    QCOMPARE(finished.size(), 2);
    QVERIFY(finished[0].first().toBool() && finished[1].first().toBool());
    finished.clear();
    QCOMPARE(w.stack().count(), 5);
    QVERIFY(w.stack().text(3).startsWith(QStringLiteral("Subdivide")));
    QVERIFY(w.stack().text(4).startsWith(QStringLiteral("Warp & match")));
    QVERIFY(w.project().subregions() != regions);
    QCOMPARE(w.project().glyphs().size(), glyphs.size());
    QVERIFY(w.errors.isEmpty());

    // Off: a change is only a change.
    rerun->setChecked(false);
    QVERIFY(form->setCurrentPlugin(QStringLiteral("match-shapecontext")));
    auto *gamma = qobject_cast<QDoubleSpinBox *>(form->editor(QStringLiteral("gamma")));
    QVERIFY(gamma);
    gamma->setValue(0.9);
    Q_EMIT gamma->editingFinished();
    QTest::qWait(1200);
    QVERIFY(finished.isEmpty());
    QCOMPARE(w.stack().count(), 6);
    QSettings().remove(QStringLiteral("stages/rerunOnChange"));
}

void TestStageRuns::settingsEditsMergeAndUndo()
{
    SampleWindow w;
    QVERIFY(w.open());
    StageSettingsWidget *form = w.window.stageSettings();
    QVERIFY(form->setCurrentPlugin(QStringLiteral("subdivide-levelset")));
    auto *iterations = qobject_cast<QSpinBox *>(form->editor(QStringLiteral("iterations")));
    QVERIFY(iterations);
    const QString id = QStringLiteral("subdivide-levelset");

    // Typing "25" in the box: 2, then 25, then Enter — one command.
    iterations->setFocus();
    iterations->selectAll();
    QTest::keyClicks(iterations, QStringLiteral("25"));
    QCOMPARE(w.stack().count(), 1);
    QCOMPARE(w.project().stageParameters(id).value(QStringLiteral("iterations")).toInt(), 25);
    QTest::keyClick(iterations, Qt::Key_Return);
    QCOMPARE(w.stack().count(), 1);
    QCOMPARE(w.stack().text(0), QStringLiteral("Change subdivide-levelset settings"));

    // The gesture is closed: the next edit is its own command.
    iterations->setValue(40);
    Q_EMIT iterations->editingFinished();
    QCOMPARE(w.stack().count(), 2);
    auto *autoOrient = qobject_cast<QCheckBox *>(form->editor(QStringLiteral("autoOrient")));
    QVERIFY(autoOrient && !autoOrient->isChecked());
    autoOrient->click();
    QCOMPARE(w.stack().count(), 3);
    QCOMPARE(w.project().stageParameters(id).value(QStringLiteral("autoOrient")).toBool(), true);

    // Undo and redo drive the form.
    w.stack().undo();
    QVERIFY(!autoOrient->isChecked());
    w.stack().undo();
    QCOMPARE(iterations->value(), 25);
    w.stack().undo();
    QCOMPARE(iterations->value(), 10);
    QVERIFY(w.project().stageParameters(id).isEmpty());
    w.stack().redo();
    QCOMPARE(iterations->value(), 25);

    // The runs read the overrides: Run now takes 25 steps.
    QCOMPARE(w.stack().count(), 3);
}

void TestStageRuns::exportWritesFiles()
{
    SampleWindow w;
    QVERIFY(w.open());
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    io::ExportOptions options;
    options.layers = {true, true, true};

    const QString svg = dir.filePath(QStringLiteral("sample.svg"));
    QVERIFY2(w.window.exportTo(svg, options), qPrintable(w.errors.join(QLatin1Char('\n'))));
    QFile svgFile(svg);
    QVERIFY(svgFile.open(QIODevice::ReadOnly));
    const QByteArray svgBytes = svgFile.readAll();
    QVERIFY(svgBytes.contains("class=\"glyph\""));

    const QString pdf = dir.filePath(QStringLiteral("sample.pdf"));
    QVERIFY(w.window.exportTo(pdf, options));
    QFile pdfFile(pdf);
    QVERIFY(pdfFile.open(QIODevice::ReadOnly));
    QVERIFY(pdfFile.readAll().startsWith("%PDF"));

    options.scale = 0.5;
    options.background = QColor();
    const QString png = dir.filePath(QStringLiteral("sample.png"));
    QVERIFY(w.window.exportTo(png, options));
    const QImage image(png);
    QVERIFY(!image.isNull());
    const QSize container = w.project().container().size();
    QVERIFY2(std::abs(image.width() - container.width() / 2) <= 1, qPrintable(QString::number(image.width())));
    QVERIFY(image.hasAlphaChannel());
    QCOMPARE(qAlpha(image.pixel(0, 0)), 0); // transparent outside the container

    // A file that cannot be written is reported, not thrown away silently.
    QVERIFY(!w.window.exportTo(dir.filePath(QStringLiteral("no/such/dir/x.svg")), options));
    QCOMPARE(w.errors.size(), 1);
    QVERIFY(w.stack().count() == 0); // export is no edit
}

void TestStageRuns::exportDialogOptions()
{
    callipack::app::ExportDialog png(QStringLiteral("/tmp/out.png"));
    auto *scale = png.findChild<QDoubleSpinBox *>(QStringLiteral("exportScale"));
    QVERIFY(scale && scale->isEnabled());
    scale->setValue(3.0);
    png.findChild<QCheckBox *>(QStringLiteral("exportSubregions"))->setChecked(true);
    png.findChild<QCheckBox *>(QStringLiteral("exportTransparent"))->setChecked(true);
    const io::ExportOptions o = png.options();
    QCOMPARE(o.scale, 3.0);
    QVERIFY(o.layers.container && o.layers.subregions && o.layers.glyphs);
    QVERIFY(!o.background.isValid());

    callipack::app::ExportDialog pdf(QStringLiteral("/tmp/out.PDF"));
    QVERIFY(!pdf.findChild<QDoubleSpinBox *>(QStringLiteral("exportScale"))->isEnabled());
    QCOMPARE(pdf.options().scale, 1.0);
    QCOMPARE(pdf.options().background, QColor(Qt::white));
}

QTEST_MAIN(TestStageRuns)
#include "tst_stage_runs.moc"
