// SPDX-License-Identifier: GPL-3.0-or-later
// Property test of the undo model (issue 8, reliability item 5): 10,000 random edits, undos and
// redos on a QUndoStack over a Project, with every command class of project_commands.h pushed
// with random but valid arguments and drags pushed as merging gestures (commit=false … true).
// After every step the model invariants hold and the project serialises to exactly the bytes
// recorded for the stack's current index; undoing everything gives the start byte for byte.
#include "test_projects.h"

#include <callipack/commands/project_commands.h>
#include <callipack/io/project_file.h>

#include <QElapsedTimer>
#include <QSet>
#include <QTest>
#include <QUndoStack>

#include <algorithm>
#include <numeric>
#include <random>

using namespace callipack;
using namespace callipack::model;
using namespace callipack::commands;

namespace {

constexpr int kSteps = 10000;
constexpr unsigned kSeed = 20070528; // fixed: a failure names its step and replays exactly
constexpr int kW = 64;                // every image the test makes has the rich project's size,
constexpr int kH = 48;                // so each snapshot also parses back (sizes must agree)

class Generator
{
public:
    explicit Generator(unsigned seed) : m_rng(seed) {}

    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(m_rng); }
    double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(m_rng); }
    bool chance(double p) { return std::bernoulli_distribution(p)(m_rng); }
    template <typename T>
    const T &pick(const QVector<T> &v) { return v.at(integer(0, int(v.size()) - 1)); }
    std::mt19937 &engine() { return m_rng; }

    QPointF point() { return QPointF(real(0, kW), real(0, kH)); }
    QPolygonF polygon(int minPoints, int maxPoints)
    {
        QPolygonF p;
        const int n = integer(minPoints, maxPoints);
        for (int i = 0; i < n; ++i)
            p << point();
        return p;
    }
    QPainterPath path()
    {
        QPainterPath p;
        p.setFillRule(chance(0.5) ? Qt::OddEvenFill : Qt::WindingFill);
        const int subpaths = integer(1, 2);
        for (int s = 0; s < subpaths; ++s) {
            p.moveTo(point());
            const int n = integer(2, 5);
            for (int i = 0; i < n; ++i) {
                if (chance(0.3))
                    p.cubicTo(point(), point(), point());
                else
                    p.lineTo(point());
            }
            p.closeSubpath();
        }
        return p;
    }
    QVariant parameterValue()
    {
        switch (integer(0, 3)) {
        case 0: return QVariant(real(-10, 10));
        case 1: return QVariant(integer(0, 50));
        case 2: return QVariant(chance(0.5));
        default: return QVariant(pick(QVector<QString>{QStringLiteral("#ff0000"), QStringLiteral("round"),
                                                       QStringLiteral("ünïcødé")}));
        }
    }
    QVariantMap parameters()
    {
        static const QVector<QString> names{QStringLiteral("amplitude"), QStringLiteral("color"),
                                            QStringLiteral("closed"), QStringLiteral("spacing"),
                                            QStringLiteral("width")};
        QVariantMap m;
        const int n = integer(0, 3);
        for (int i = 0; i < n; ++i)
            m.insert(pick(names), parameterValue());
        return m;
    }
    GlyphCandidate candidate(int samples)
    {
        static const QVector<QString> fonts{QStringLiteral("DejaVu Serif"), QStringLiteral("URW Bookman"),
                                            QStringLiteral("Nimbus Mono PS")};
        GlyphCandidate c;
        c.fontFamily = pick(fonts);
        c.glyph = char32_t(integer('a', 'z'));
        c.shift = integer(0, samples - 1);
        c.costs = MatchCosts{real(0, 1), real(0, 1), real(0, 1), real(0, 3)};
        return c;
    }
    WarpedGlyph glyph(int letter)
    {
        WarpedGlyph g;
        g.letter = letter;
        g.sampleCount = integer(3, 200);
        const int n = integer(1, 4);
        for (int i = 0; i < n; ++i)
            g.candidates.append(candidate(g.sampleCount));
        g.chosen = g.candidates.first();
        g.outline = path();
        g.handEdited = chance(0.2);
        return g;
    }
    /// A random subset of [0, n) in random order.
    QVector<int> subset(int n)
    {
        QVector<int> all(n);
        std::iota(all.begin(), all.end(), 0);
        std::shuffle(all.begin(), all.end(), m_rng);
        all.resize(integer(0, n));
        return all;
    }

private:
    std::mt19937 m_rng;
};

// A few images of every role, made once (PNG encoding dominates a snapshot; making fresh images
// every step would not test anything more).
struct Images {
    QVector<QImage> photos;     // RGB32, ARGB32, and formats the commands must normalise
    QVector<QImage> containers; // grey ramps (not bi-level: the commands threshold them), null
    QVector<QImage> masks;
};

Images makeImages()
{
    Images im;
    for (int k = 0; k < 3; ++k) {
        QImage rgb(kW, kH, QImage::Format_RGB32);
        QImage argb(kW, kH, QImage::Format_ARGB32);
        QImage indexed(kW, kH, QImage::Format_RGB888);
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                rgb.setPixel(x, y, qRgb((x * (k + 3)) % 256, (y * 7 + k) % 256, (x ^ y) % 256));
                argb.setPixel(x, y, qRgba(x * 4, y * 5, k * 60, (x + y + k) % 256));
                indexed.setPixel(x, y, qRgb(y * 5, x * 4, 17 * k));
            }
        im.photos << rgb << argb << indexed;
        QImage ramp(kW, kH, QImage::Format_Grayscale8);
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x)
                ramp.scanLine(y)[x] = uchar((x * 4 + y * (k + 1) * 2) % 256);
        im.containers << ramp << tests::ellipseContainer(kW, kH);
        QImage mask(kW, kH, QImage::Format_Grayscale8);
        mask.fill(0);
        for (int y = 4 * k; y < kH - 4 * k; ++y)
            for (int x = 5 * k; x < kW - 3 * k; ++x)
                mask.scanLine(y)[x] = 255;
        im.masks << mask;
    }
    QImage whole(kW, kH, QImage::Format_Grayscale8);
    whole.fill(0); // a container that is the whole frame
    im.containers << whole << QImage();
    im.photos << QImage();
    return im;
}

// A value a few ulps-times-1000 away from v (relative 1e-13): equal for qFuzzyCompare, not for
// the project file. Types without a fuzzy comparison come back unchanged.
double nudged(double v)
{
    return v == 0 ? 1e-300 : v * (1 + 1e-13);
}
QPointF nudged(QPointF p)
{
    return QPointF(nudged(p.x()), nudged(p.y()));
}
QPainterPath nudged(const QPainterPath &path)
{
    QPainterPath p = path;
    for (int i = 0; i < p.elementCount(); ++i)
        p.setElementPositionAt(i, nudged(p.elementAt(i).x), nudged(p.elementAt(i).y));
    return p;
}
QVariant nudged(const QVariant &v)
{
    return v.typeId() == QMetaType::Double ? QVariant(nudged(v.toDouble())) : v;
}
QVariantMap nudged(const QVariantMap &m)
{
    QVariantMap out;
    for (auto it = m.begin(); it != m.end(); ++it)
        out.insert(it.key(), nudged(it.value()));
    return out;
}
template <typename T>
T nudged(const T &v)
{
    return v;
}

QString describe(const QUndoStack &stack)
{
    return QStringLiteral("index %1 of %2").arg(stack.index()).arg(stack.count());
}

} // namespace

class tst_UndoProperty : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void randomEditsUndosAndRedos();

private:
    // The commands of one user action: mostly one push, a drag several merging ones. Returns a
    // short name for failure messages.
    QString edit(Project &project, QUndoStack &stack, Generator &g, const Images &im);
    static void checkInvariants(const ProjectData &d, int step);
};

QString tst_UndoProperty::edit(Project &project, QUndoStack &stack, Generator &g, const Images &im)
{
    const ProjectData &d = project.data();
    const int letters = int(d.letters.size());
    // A drag: n−1 uncommitted pushes then the release; sometimes it ends where it began (the
    // command becomes obsolete and leaves the stack).
    // Or it ends a hair's breadth from where it began: values Qt compares fuzzily (QPointF,
    // QPainterPath) then count as equal although their bytes differ.
    auto drag = [&](auto makeValue, auto push, auto startValue) {
        const int moves = g.integer(1, 5);
        for (int i = 0; i < moves; ++i)
            push(makeValue(), false);
        const int end = g.integer(0, 99);
        push(end < 12 ? startValue : end < 18 ? nudged(startValue) : makeValue(), true);
    };

    switch (g.integer(0, 23)) {
    case 0:
        stack.push(new SetSourceImageCommand(&project, g.pick(im.photos)));
        return QStringLiteral("SetSourceImage");
    case 1:
        stack.push(new SetContainerCommand(&project, g.pick(im.containers)));
        return QStringLiteral("SetContainer");
    case 2:
    case 3:
        if (d.strokes.size() >= 6) // keep the project (and each snapshot) small
            return {};
        stack.push(new AddStrokeCommand(&project, Stroke{g.chance(0.5) ? Stroke::Kind::Foreground : Stroke::Kind::Background,
                                                         g.real(0.5, 40), g.polygon(1, 6)}));
        return QStringLiteral("AddStroke");
    case 4:
        if (d.strokes.isEmpty())
            return {};
        stack.push(new RemoveStrokeCommand(&project, g.integer(0, int(d.strokes.size()) - 1)));
        return QStringLiteral("RemoveStroke");
    case 5: {
        const ContainerSettings start = d.containerSettings;
        const QImage startImage = d.container;
        drag([&] { return std::make_pair(ContainerSettings{g.real(0, 20), g.integer(0, 255)}, g.pick(im.containers)); },
             [&](const std::pair<ContainerSettings, QImage> &v, bool commit) {
                 stack.push(new SetContainerSettingsCommand(&project, v.first, v.second, commit));
             },
             std::make_pair(start, startImage));
        return QStringLiteral("SetContainerSettings drag");
    }
    case 6: {
        static const QVector<QString> words{QStringLiteral("a"), QStringLiteral("añ\U0001D49C"),
                                            QStringLiteral("zebra"), QString(), QStringLiteral("Ωxy"),
                                            QStringLiteral("calligraphy")};
        stack.push(new SetTextCommand(&project, lettersForText(g.pick(words))));
        return QStringLiteral("SetText");
    }
    case 7:
    case 8:
    case 9: {
        if (letters == 0)
            return {};
        const int letter = g.integer(0, letters - 1);
        const Seed start = d.letters[letter].seed;
        switch (g.integer(0, 2)) {
        case 0:
            drag([&] { return g.point(); },
                 [&](QPointF p, bool commit) { stack.push(new MoveLetterCommand(&project, letter, p, commit)); },
                 start.position);
            return QStringLiteral("MoveLetter drag");
        case 1:
            drag([&] { return g.real(-180, 180); },
                 [&](double a, bool commit) { stack.push(new RotateLetterCommand(&project, letter, a, commit)); },
                 start.angle);
            return QStringLiteral("RotateLetter drag");
        default:
            drag([&] { return g.real(0.1, 4); },
                 [&](double s, bool commit) { stack.push(new ScaleLetterCommand(&project, letter, s, commit)); },
                 start.scale);
            return QStringLiteral("ScaleLetter drag");
        }
    }
    case 10:
        if (d.constraints.size() >= 6)
            return {};
        stack.push(new AddConstraintCommand(
            &project, ConstraintCurve{g.chance(0.5) ? ConstraintCurve::Kind::ForcedCluster : ConstraintCurve::Kind::Exclusion,
                                      g.polygon(3, 7)}));
        return QStringLiteral("AddConstraint");
    case 11:
        if (d.constraints.isEmpty())
            return {};
        stack.push(new RemoveConstraintCommand(&project, g.integer(0, int(d.constraints.size()) - 1)));
        return QStringLiteral("RemoveConstraint");
    case 12: {
        if (d.subregions.isEmpty())
            return {};
        const int index = g.integer(0, int(d.subregions.size()) - 1);
        const QPainterPath start = d.subregions[index].path;
        drag([&] { return g.path(); },
             [&](const QPainterPath &p, bool commit) {
                 stack.push(new EditSubregionPathCommand(&project, index, p, commit));
             },
             start);
        return QStringLiteral("EditSubregionPath drag");
    }
    case 13: {
        if (d.glyphs.isEmpty())
            return {};
        const int index = g.integer(0, int(d.glyphs.size()) - 1);
        const QPainterPath start = d.glyphs[index].outline;
        const bool wasHandEdited = d.glyphs[index].handEdited;
        // Back to the start outline is a no-op gesture only if the glyph already was hand-edited.
        drag([&] { return g.path(); },
             [&](const QPainterPath &p, bool commit) {
                 stack.push(new EditGlyphOutlineCommand(&project, index, p, commit));
             },
             wasHandEdited ? start : g.path());
        return QStringLiteral("EditGlyphOutline drag");
    }
    case 14: {
        if (d.glyphs.isEmpty())
            return {};
        const int index = g.integer(0, int(d.glyphs.size()) - 1);
        WarpedGlyph other = d.glyphs[index]; // the same letter, another of its candidates
        other.chosen = g.pick(other.candidates);
        other.outline = g.path();
        other.handEdited = false;
        stack.push(new ChooseCandidateCommand(&project, index, other));
        return QStringLiteral("ChooseCandidate");
    }
    case 15: {
        if (letters == 0)
            return {};
        static const QVector<QString> styles{QStringLiteral("style-solid"), QStringLiteral("style-rough"),
                                             QStringLiteral("style-streamlines"), QStringLiteral("style-hatching")};
        stack.push(new SetGlyphStyleCommand(&project, g.integer(0, letters - 1), g.pick(styles), g.parameters()));
        return QStringLiteral("SetGlyphStyle");
    }
    case 16: {
        if (letters == 0)
            return {};
        const int letter = g.integer(0, letters - 1);
        static const QVector<QString> names{QStringLiteral("amplitude"), QStringLiteral("spacing"),
                                            QStringLiteral("color")};
        const QString name = g.pick(names);
        const QVariantMap &params = d.letters[letter].style.parameters;
        // Only a parameter already set can be dragged back to where it was.
        const QVariant start = params.contains(name) ? params.value(name) : g.parameterValue();
        drag([&] { return g.parameterValue(); },
             [&](const QVariant &v, bool commit) {
                 stack.push(new SetStyleParameterCommand(&project, letter, name, v, commit));
             },
             start);
        return QStringLiteral("SetStyleParameter drag");
    }
    case 17: {
        if (letters == 0)
            return {};
        const int letter = g.integer(0, letters - 1);
        if (d.letters[letter].style.guideCurves.size() >= 3)
            return {};
        stack.push(new AddGuideCurveCommand(&project, letter, g.polygon(2, 6)));
        return QStringLiteral("AddGuideCurve");
    }
    case 18: {
        QVector<int> withCurves;
        for (int i = 0; i < letters; ++i)
            if (!d.letters[i].style.guideCurves.isEmpty())
                withCurves << i;
        if (withCurves.isEmpty())
            return {};
        const int letter = g.pick(withCurves);
        stack.push(new RemoveGuideCurveCommand(&project, letter,
                                               g.integer(0, int(d.letters[letter].style.guideCurves.size()) - 1)));
        return QStringLiteral("RemoveGuideCurve");
    }
    case 19: {
        static const QVector<QString> plugins{QStringLiteral("subdivide-levelset"), QStringLiteral("match-shapecontext"),
                                              QStringLiteral("segment-grabcut"), QStringLiteral("warp-meanvalue")};
        const QString plugin = g.pick(plugins);
        const QVariantMap start = d.stageParameters.value(plugin);
        drag([&] { return g.chance(0.1) ? QVariantMap() : g.parameters(); },
             [&](const QVariantMap &v, bool commit) {
                 stack.push(new SetStageParametersCommand(&project, plugin, v, commit));
             },
             start);
        return QStringLiteral("SetStageParameters drag");
    }
    case 20: {
        QStringList faces = defaultTypefaces();
        std::shuffle(faces.begin(), faces.end(), g.engine());
        faces = faces.mid(0, g.integer(0, int(faces.size())));
        stack.push(new SetCandidateSettingsCommand(&project, faces, g.chance(0.7), g.chance(0.7)));
        return QStringLiteral("SetCandidateSettings");
    }
    case 21: { // segmentation: the mask and the container it gives
        ProjectData result;
        result.objectMask = g.pick(im.masks);
        result.container = normalizedContainer(g.pick(im.containers));
        result.containerSettings = ContainerSettings{g.real(0, 10), g.integer(0, 255)};
        stack.push(new StageRunCommand(&project, QStringLiteral("Segment"),
                                       Project::Part::ObjectMask | Project::Part::Container, result));
        return QStringLiteral("StageRun segment");
    }
    case 22: { // subdivision: the same letters placed anew, a subregion for some of them
        ProjectData result;
        result.letters = d.letters;
        for (Letter &l : result.letters)
            l.seed.position = g.point();
        for (int letter : g.subset(letters))
            result.subregions.append(Subregion{letter, g.path()});
        stack.push(new StageRunCommand(&project, QStringLiteral("Subdivide"),
                                       Project::Part::Letters | Project::Part::Subregions, result));
        return QStringLiteral("StageRun subdivide");
    }
    default: { // warp & match: a glyph for some letters
        ProjectData result;
        for (int letter : g.subset(letters))
            result.glyphs.append(g.glyph(letter));
        stack.push(new StageRunCommand(&project, QStringLiteral("Warp & match"), Project::Part::Glyphs, result));
        return QStringLiteral("StageRun warp");
    }
    }
}

void tst_UndoProperty::checkInvariants(const ProjectData &d, int step)
{
    // Messages are built only on failure (QVERIFY2 would build them on every check).
    auto fail = [step](const QString &what) {
        QTest::qFail(qPrintable(QStringLiteral("step %1: %2").arg(step).arg(what)), __FILE__, __LINE__);
    };
    const int n = int(d.letters.size());
    QSet<int> seen;
    for (const Subregion &s : d.subregions) {
        if (s.letter < 0 || s.letter >= n)
            return fail(QStringLiteral("a subregion of missing letter %1").arg(s.letter));
        if (seen.contains(s.letter))
            return fail(QStringLiteral("two subregions of letter %1").arg(s.letter));
        seen.insert(s.letter);
    }
    seen.clear();
    for (const WarpedGlyph &gl : d.glyphs) {
        if (gl.letter < 0 || gl.letter >= n)
            return fail(QStringLiteral("a glyph of missing letter %1").arg(gl.letter));
        if (seen.contains(gl.letter))
            return fail(QStringLiteral("two glyphs of letter %1").arg(gl.letter));
        seen.insert(gl.letter);
        if (gl.chosen.shift < 0 || gl.chosen.shift >= gl.sampleCount)
            return fail(QStringLiteral("glyph of letter %1: shift %2 of %3 samples").arg(gl.letter).arg(gl.chosen.shift).arg(gl.sampleCount));
    }
    if (!d.sourceImage.isNull() && d.sourceImage.format() != QImage::Format_RGB32
        && d.sourceImage.format() != QImage::Format_ARGB32)
        return fail(QStringLiteral("the photo is not normalised (format %1)").arg(int(d.sourceImage.format())));
    if (!d.objectMask.isNull() && d.objectMask.format() != QImage::Format_Grayscale8)
        return fail(QStringLiteral("the mask is not 8-bit grey"));
    if (!d.container.isNull()) {
        if (d.container.format() != QImage::Format_Grayscale8)
            return fail(QStringLiteral("the container is not 8-bit grey"));
        for (int y = 0; y < d.container.height(); ++y) {
            const uchar *row = d.container.constScanLine(y);
            for (int x = 0; x < d.container.width(); ++x)
                if (row[x] != 0 && row[x] != 255)
                    return fail(QStringLiteral("container pixel (%1, %2) is %3").arg(x).arg(y).arg(row[x]));
        }
    }
    for (const QImage *image : {&d.sourceImage, &d.objectMask, &d.container})
        if (!image->isNull() && image->size() != QSize(kW, kH))
            return fail(QStringLiteral("an image of %1×%2").arg(image->width()).arg(image->height()));
    for (const Letter &l : d.letters)
        if (!(l.seed.scale > 0))
            return fail(QStringLiteral("letter scale %1").arg(l.seed.scale));
}

void tst_UndoProperty::randomEditsUndosAndRedos()
{
    QElapsedTimer timer;
    timer.start();
    const Images im = makeImages();
    Generator g(kSeed);

    Project project(tests::richProject());
    QUndoStack stack;
    const QByteArray start = io::serializeProject(project.data());
    // At stack index i the project is states[i] and serialises to snapshots[i], both recorded
    // when index i was first reached. Every single undo and redo is compared with states (cheap,
    // images shared); the end of every step with snapshots, byte for byte.
    QVector<QByteArray> snapshots{start};
    QVector<ProjectData> states{project.data()};
    auto differs = [&](int step, const QString &what) {
        QTest::qFail(qPrintable(QStringLiteral("step %1 (%2, %3): the project differs from the one recorded at this index")
                                    .arg(step).arg(what, describe(stack))),
                     __FILE__, __LINE__);
    };

    int edits = 0, undos = 0, redos = 0, gestures = 0, obsolete = 0, roundTrips = 0;
    int maxDepth = 0;
    for (int step = 0; step < kSteps; ++step) {
        const int before = stack.index();
        const int roll = g.integer(0, 99);
        QString what;
        QByteArray now; // the project's bytes after this step
        if (roll < 20 && stack.canUndo()) {
            const int k = roll < 3 ? g.integer(1, std::min(before, 20)) : 1; // sometimes several
            for (int i = 0; i < k; ++i) {
                stack.undo();
                if (project.data() != states[stack.index()])
                    return differs(step, QStringLiteral("undo %1 of %2").arg(i + 1).arg(k));
            }
            undos += k;
            what = QStringLiteral("undo ×%1").arg(k);
        } else if (roll < 32 && stack.canRedo()) {
            const int k = roll < 23 ? g.integer(1, std::min(stack.count() - before, 20)) : 1;
            for (int i = 0; i < k; ++i) {
                stack.redo();
                if (project.data() != states[stack.index()])
                    return differs(step, QStringLiteral("redo %1 of %2").arg(i + 1).arg(k));
            }
            redos += k;
            what = QStringLiteral("redo ×%1").arg(k);
        } else {
            what = edit(project, stack, g, im);
            if (what.isEmpty()) {
                --step; // nothing to act on (e.g. no letters): not a step
                continue;
            }
            ++edits;
            // A push drops the redo history; then either the stack grew by one command (a
            // gesture's pushes merged into its first one; a gesture starts after a committed
            // command, so it never merges into an older one), or the gesture ended where it
            // began and left no command: then the project must be exactly as before it.
            snapshots.resize(before + 1);
            states.resize(before + 1);
            const int after = stack.index();
            if (what.endsWith(QLatin1String("drag")))
                ++gestures;
            if (after == before + 1) {
                snapshots.append(io::serializeProject(project.data()));
                states.append(project.data());
                now = snapshots.last(); // recorded just now: nothing to compare it with
            } else if (after == before) {
                ++obsolete;
            } else {
                QFAIL(qPrintable(QStringLiteral("step %1 (%2): index went from %3 to %4").arg(step).arg(what).arg(before).arg(after)));
            }
        }
        checkInvariants(project.data(), step);
        if (QTest::currentTestFailed())
            return;
        if (stack.count() != snapshots.size() - 1)
            QFAIL(qPrintable(QStringLiteral("step %1 (%2): %3 commands for %4 recorded states")
                                 .arg(step).arg(what).arg(stack.count()).arg(snapshots.size())));
        if (now.isNull()) {
            now = io::serializeProject(project.data());
            if (now != snapshots[stack.index()])
                return differs(step, what);
        }
        maxDepth = std::max(maxDepth, stack.count());
        // Now and then: what the stack holds is also a valid project file, read back identically.
        if (step % 500 == 0) {
            QString error;
            const auto parsed = io::parseProject(now, &error);
            QVERIFY2(parsed, qPrintable(QStringLiteral("step %1: %2").arg(step).arg(error)));
            QVERIFY2(io::serializeProject(*parsed) == now, qPrintable(QStringLiteral("step %1: round trip differs").arg(step)));
            ++roundTrips;
        }
    }

    // Undo everything: the starting project, byte for byte; redo everything: the last one.
    const QByteArray last = snapshots[stack.index()];
    const int top = stack.index();
    while (stack.canUndo())
        stack.undo();
    QCOMPARE(stack.index(), 0);
    QVERIFY(io::serializeProject(project.data()) == start);
    QVERIFY(project.data() == tests::richProject());
    stack.setIndex(top);
    QVERIFY(io::serializeProject(project.data()) == last);
    stack.setIndex(0);
    QVERIFY(io::serializeProject(project.data()) == start);

    qInfo("%d edits (%d gestures, %d back to their start), %d undos, %d redos, deepest stack %d, "
          "%d round trips, %lld ms",
          edits, gestures, obsolete, undos, redos, maxDepth, roundTrips, qint64(timer.elapsed()));
}

QTEST_GUILESS_MAIN(tst_UndoProperty)
#include "tst_undo_property.moc"
