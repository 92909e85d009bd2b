// SPDX-License-Identifier: GPL-3.0-or-later
// Every undo command: redo → undo → redo leaves the model as expected; drags merge into one.
#include "test_projects.h"

#include <callipack/commands/project_commands.h>

#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <functional>

using namespace callipack;
using namespace callipack::model;
using namespace callipack::commands;

using MakeCommand = std::function<QUndoCommand *(Project *)>;
using Expect = std::function<void(ProjectData &)>; // edits the before-state into the expected after-state
Q_DECLARE_METATYPE(MakeCommand)
Q_DECLARE_METATYPE(Expect)

class tst_Commands : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void redoUndoRedo_data();
    void redoUndoRedo();
    void dragsMergeIntoOneCommand();
    void committedGestureDoesNotMerge();
    void differentLettersDoNotMerge();
    void gestureBackToStartIsObsolete();
    void setTextDropsOldSubregionsAndGlyphs();
    void stageRunTouchesOnlyItsParts();
    void stageParametersOfDifferentPluginsDoNotMerge();
    void signalsNameWhatChanged();
};

void tst_Commands::redoUndoRedo_data()
{
    QTest::addColumn<MakeCommand>("make");
    QTest::addColumn<Expect>("expect");
    QTest::addColumn<QString>("text");

    QImage photo(64, 48, QImage::Format_RGB32);
    photo.fill(Qt::green);
    QTest::newRow("set photo") << MakeCommand([=](Project *p) { return new SetSourceImageCommand(p, photo); })
                               << Expect([=](ProjectData &d) { d.sourceImage = photo; }) << QStringLiteral("Open photo");

    QImage grey(64, 48, QImage::Format_Grayscale8);
    grey.fill(100); // normalised to 0 (inside) by the command
    QTest::newRow("set container") << MakeCommand([=](Project *p) { return new SetContainerCommand(p, grey); })
                                   << Expect([=](ProjectData &d) { d.container = normalizedContainer(grey); })
                                   << QStringLiteral("Set container");

    const Stroke stroke{Stroke::Kind::Background, 4, QPolygonF({{3, 3}, {9, 9}})};
    QTest::newRow("add stroke") << MakeCommand([=](Project *p) { return new AddStrokeCommand(p, stroke); })
                                << Expect([=](ProjectData &d) { d.strokes.append(stroke); })
                                << QStringLiteral("Add background stroke");
    QTest::newRow("remove stroke") << MakeCommand([](Project *p) { return new RemoveStrokeCommand(p, 0); })
                                   << Expect([](ProjectData &d) { d.strokes.removeAt(0); }) << QStringLiteral("Remove stroke");

    QImage blurred(64, 48, QImage::Format_Grayscale8);
    blurred.fill(0); // a container that is the whole frame
    QTest::newRow("container settings")
        << MakeCommand([=](Project *p) { return new SetContainerSettingsCommand(p, ContainerSettings{1.0, 90}, blurred); })
        << Expect([=](ProjectData &d) {
               d.containerSettings = ContainerSettings{1.0, 90};
               d.container = blurred;
           })
        << QStringLiteral("Change blur and threshold");

    const QVector<Letter> word = lettersForText(QStringLiteral("zebra"));
    QTest::newRow("set text") << MakeCommand([=](Project *p) { return new SetTextCommand(p, word); })
                              << Expect([=](ProjectData &d) {
                                     d.letters = word;
                                     d.subregions.clear();
                                     d.glyphs.clear();
                                 })
                              << QStringLiteral("Set text to \u201czebra\u201d");

    QTest::newRow("move letter") << MakeCommand([](Project *p) { return new MoveLetterCommand(p, 1, QPointF(7, 8)); })
                                 << Expect([](ProjectData &d) { d.letters[1].seed.position = QPointF(7, 8); })
                                 << QStringLiteral("Move letter \u2018ñ\u2019");
    QTest::newRow("rotate letter") << MakeCommand([](Project *p) { return new RotateLetterCommand(p, 0, 45); })
                                   << Expect([](ProjectData &d) { d.letters[0].seed.angle = 45; })
                                   << QStringLiteral("Rotate letter \u2018a\u2019");
    QTest::newRow("scale letter") << MakeCommand([](Project *p) { return new ScaleLetterCommand(p, 0, 2.5); })
                                  << Expect([](ProjectData &d) { d.letters[0].seed.scale = 2.5; })
                                  << QStringLiteral("Scale letter \u2018a\u2019");

    const ConstraintCurve curve{ConstraintCurve::Kind::Exclusion, QPolygonF({{1, 1}, {5, 1}, {3, 4}})};
    QTest::newRow("add constraint") << MakeCommand([=](Project *p) { return new AddConstraintCommand(p, curve); })
                                    << Expect([=](ProjectData &d) { d.constraints.append(curve); })
                                    << QStringLiteral("Add exclusion");
    QTest::newRow("remove constraint") << MakeCommand([](Project *p) { return new RemoveConstraintCommand(p, 0); })
                                       << Expect([](ProjectData &d) { d.constraints.removeAt(0); })
                                       << QStringLiteral("Remove forced cluster");

    QPainterPath square;
    square.addRect(1, 2, 3, 4);
    QTest::newRow("edit subregion") << MakeCommand([=](Project *p) { return new EditSubregionPathCommand(p, 1, square); })
                                    << Expect([=](ProjectData &d) { d.subregions[1].path = square; })
                                    << QStringLiteral("Edit subregion of \u2018\U0001D49C\u2019");
    QTest::newRow("edit glyph") << MakeCommand([=](Project *p) { return new EditGlyphOutlineCommand(p, 0, square); })
                                << Expect([=](ProjectData &d) {
                                       d.glyphs[0].outline = square;
                                       d.glyphs[0].handEdited = true;
                                   })
                                << QStringLiteral("Edit glyph of \u2018ñ\u2019");

    WarpedGlyph other = tests::richProject().glyphs[0];
    other.chosen = other.candidates[1];
    other.handEdited = false;
    QTest::newRow("choose candidate") << MakeCommand([=](Project *p) { return new ChooseCandidateCommand(p, 0, other); })
                                      << Expect([=](ProjectData &d) { d.glyphs[0] = other; })
                                      << QStringLiteral("Use URW Bookman \u2018ñ\u2019 for \u2018ñ\u2019");

    const QVariantMap rough{{QStringLiteral("amplitude"), 3.0}};
    QTest::newRow("set style") << MakeCommand([=](Project *p) { return new SetGlyphStyleCommand(p, 0, QStringLiteral("style-rough"), rough); })
                               << Expect([=](ProjectData &d) {
                                      d.letters[0].style.styleId = QStringLiteral("style-rough");
                                      d.letters[0].style.parameters = rough;
                                  })
                               << QStringLiteral("Style \u2018a\u2019 with style-rough");
    QTest::newRow("style parameter")
        << MakeCommand([](Project *p) { return new SetStyleParameterCommand(p, 2, QStringLiteral("amplitude"), 9.0); })
        << Expect([](ProjectData &d) { d.letters[2].style.parameters[QStringLiteral("amplitude")] = 9.0; })
        << QStringLiteral("Set amplitude of \u2018\U0001D49C\u2019");
    const QPolygonF guide({{0, 0}, {10, 10}});
    QTest::newRow("add guide curve") << MakeCommand([=](Project *p) { return new AddGuideCurveCommand(p, 0, guide); })
                                     << Expect([=](ProjectData &d) { d.letters[0].style.guideCurves.append(guide); })
                                     << QStringLiteral("Add guide curve to \u2018a\u2019");
    QTest::newRow("remove guide curve") << MakeCommand([](Project *p) { return new RemoveGuideCurveCommand(p, 2, 0); })
                                        << Expect([](ProjectData &d) { d.letters[2].style.guideCurves.removeAt(0); })
                                        << QStringLiteral("Remove guide curve from \u2018\U0001D49C\u2019");

    const QVariantMap levelset{{QStringLiteral("iterations"), 3}, {QStringLiteral("kernel"), 5}};
    QTest::newRow("stage parameters")
        << MakeCommand([=](Project *p) { return new SetStageParametersCommand(p, QStringLiteral("subdivide-levelset"), levelset); })
        << Expect([=](ProjectData &d) { d.stageParameters[QStringLiteral("subdivide-levelset")] = levelset; })
        << QStringLiteral("Change subdivide-levelset settings");
    QTest::newRow("clear stage parameters")
        << MakeCommand([](Project *p) { return new SetStageParametersCommand(p, QStringLiteral("match-shapecontext"), {}); })
        << Expect([](ProjectData &d) { d.stageParameters.remove(QStringLiteral("match-shapecontext")); })
        << QStringLiteral("Change match-shapecontext settings");

    const QStringList faces{QStringLiteral("Nimbus Mono PS")};
    QTest::newRow("candidate settings")
        << MakeCommand([=](Project *p) { return new SetCandidateSettingsCommand(p, faces, false, true); })
        << Expect([=](ProjectData &d) {
               d.typefaces = faces;
               d.tryLowerCase = false;
               d.tryUpperCase = true;
           })
        << QStringLiteral("Change candidate typefaces");

    ProjectData result = tests::richProject();
    result.subregions = {Subregion{0, square}};
    result.letters[0].seed.position = QPointF(50, 40);
    result.glyphs.clear(); // not among the parts: must stay
    QTest::newRow("stage run")
        << MakeCommand([=](Project *p) {
               return new StageRunCommand(p, QStringLiteral("Subdivide"), Project::Part::Letters | Project::Part::Subregions, result);
           })
        << Expect([=](ProjectData &d) {
               d.subregions = result.subregions;
               d.letters = result.letters;
           })
        << QStringLiteral("Subdivide");
}

void tst_Commands::redoUndoRedo()
{
    QFETCH(MakeCommand, make);
    QFETCH(Expect, expect);
    QFETCH(QString, text);

    const ProjectData before = tests::richProject();
    ProjectData expected = before;
    expect(expected);
    QVERIFY2(expected != before, "the row must change something");

    Project project(before);
    QUndoStack stack;
    QUndoCommand *command = make(&project);
    QCOMPARE(command->text(), text);
    stack.push(command); // redo
    QVERIFY(project.data() == expected);
    stack.undo();
    QVERIFY(project.data() == before);
    stack.redo();
    QVERIFY(project.data() == expected);
    QCOMPARE(stack.count(), 1);
}

void tst_Commands::dragsMergeIntoOneCommand()
{
    Project project(tests::richProject());
    const Seed start = project.letters()[0].seed;
    QUndoStack stack;
    for (int i = 1; i <= 10; ++i)
        stack.push(new MoveLetterCommand(&project, 0, QPointF(i, 2 * i), /*commit*/ false));
    stack.push(new MoveLetterCommand(&project, 0, QPointF(11, 22), /*commit*/ true));
    QCOMPARE(stack.count(), 1);
    QCOMPARE(project.letters()[0].seed.position, QPointF(11, 22));
    stack.undo();
    QCOMPARE(project.letters()[0].seed, start);
    stack.redo();
    QCOMPARE(project.letters()[0].seed.position, QPointF(11, 22));
}

void tst_Commands::committedGestureDoesNotMerge()
{
    Project project(tests::richProject());
    QUndoStack stack;
    stack.push(new ScaleLetterCommand(&project, 0, 2.0, false));
    stack.push(new ScaleLetterCommand(&project, 0, 3.0, true)); // release ends the gesture
    stack.push(new ScaleLetterCommand(&project, 0, 4.0, false)); // a new gesture
    QCOMPARE(stack.count(), 2);
    stack.undo();
    QCOMPARE(project.letters()[0].seed.scale, 3.0);
}

void tst_Commands::differentLettersDoNotMerge()
{
    Project project(tests::richProject());
    QUndoStack stack;
    stack.push(new MoveLetterCommand(&project, 0, QPointF(1, 1), false));
    stack.push(new MoveLetterCommand(&project, 1, QPointF(2, 2), false));
    stack.push(new RotateLetterCommand(&project, 1, 30, false));
    QCOMPARE(stack.count(), 3);
}

void tst_Commands::gestureBackToStartIsObsolete()
{
    Project project(tests::richProject());
    const QPointF start = project.letters()[0].seed.position;
    QUndoStack stack;
    stack.push(new MoveLetterCommand(&project, 0, start + QPointF(5, 5), false));
    stack.push(new MoveLetterCommand(&project, 0, start, true));
    QCOMPARE(stack.count(), 0);
    QCOMPARE(project.letters()[0].seed.position, start);

    // Released a hair's breadth from the start: QPointF's == is fuzzy, so the gesture is still
    // obsolete and leaves the stack, and the project must then hold the exact start, not the
    // nudged position (which no command could undo any more).
    const QPointF nudged(start.x() * (1 + 1e-13), start.y());
    QVERIFY(nudged == start && nudged.x() != start.x());
    stack.push(new MoveLetterCommand(&project, 0, start + QPointF(5, 5), false));
    stack.push(new MoveLetterCommand(&project, 0, nudged, true));
    QCOMPARE(stack.count(), 0);
    QVERIFY(project.letters()[0].seed.position.x() == start.x()); // exactly (QCOMPARE is fuzzy)
    QVERIFY(project.data() == tests::richProject());
}

void tst_Commands::setTextDropsOldSubregionsAndGlyphs()
{
    Project project(tests::richProject());
    QUndoStack stack;
    stack.push(new SetTextCommand(&project, lettersForText(QStringLiteral("ox"))));
    QCOMPARE(project.text(), QStringLiteral("ox"));
    QVERIFY(project.subregions().isEmpty());
    QVERIFY(project.glyphs().isEmpty());
    stack.undo();
    QCOMPARE(project.subregions().size(), 2);
    QCOMPARE(project.glyphs().size(), 1);
}

void tst_Commands::stageRunTouchesOnlyItsParts()
{
    Project project(tests::richProject());
    ProjectData result; // empty: would clear everything if all parts were taken
    QUndoStack stack;
    stack.push(new StageRunCommand(&project, QStringLiteral("Warp & match"), Project::Part::Glyphs, result));
    QVERIFY(project.glyphs().isEmpty());
    QCOMPARE(project.letters().size(), 3);
    QVERIFY(!project.container().isNull());
    stack.undo();
    QCOMPARE(project.glyphs().size(), 1);
}

void tst_Commands::stageParametersOfDifferentPluginsDoNotMerge()
{
    Project project(tests::richProject());
    QUndoStack stack;
    stack.push(new SetStageParametersCommand(&project, QStringLiteral("a"), {{QStringLiteral("x"), 1}}, false));
    stack.push(new SetStageParametersCommand(&project, QStringLiteral("a"), {{QStringLiteral("x"), 2}}, false));
    stack.push(new SetStageParametersCommand(&project, QStringLiteral("b"), {{QStringLiteral("x"), 3}}, false));
    QCOMPARE(stack.count(), 2);
    QCOMPARE(project.stageParameters(QStringLiteral("a")).value(QStringLiteral("x")).toInt(), 2);
}

void tst_Commands::signalsNameWhatChanged()
{
    Project project(tests::richProject());
    QSignalSpy changed(&project, &Project::changed);
    QSignalSpy letter(&project, &Project::letterChanged);
    QUndoStack stack;
    stack.push(new MoveLetterCommand(&project, 2, QPointF(3, 3)));
    QCOMPARE(letter.count(), 1);
    QCOMPARE(letter.at(0).at(0).toInt(), 2);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(changed.at(0).at(0).value<Project::Parts>(), Project::Parts(Project::Part::Letters));
    stack.undo();
    QCOMPARE(letter.count(), 2);
}

QTEST_GUILESS_MAIN(tst_Commands)
#include "tst_commands.moc"
