// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/path_utils.h>
#include <callipack/stages/subdivision_run.h>

#include <QTextBoundaryFinder>
#include <QTransform>

#include <cmath>
#include <cstring>

namespace callipack::stages {

namespace {

// A plugin's seed must be a usable one before it enters the model.
bool usableSeed(const model::Seed &s)
{
    return std::isfinite(s.position.x()) && std::isfinite(s.position.y()) && std::abs(s.position.x()) < 1e7
        && std::abs(s.position.y()) < 1e7 && std::isfinite(s.angle) && std::abs(s.angle) <= 36000
        && std::isfinite(s.scale) && s.scale > 0 && s.scale <= 1000;
}

/// More automatic exclusions than any shape needs: a plugin's garbage.
constexpr int kMaxAutomaticExclusions = 1000;

/// The working frame of a text in columns (model::TextFlow::Columns): the container turned a
/// quarter turn, (x, y) → (y, W − x), so that its columns — top to bottom, the first on the
/// right — are the rows a subdivider lays out, left to right from the top. The letters turn
/// with it, so each stands upright again when the results are turned back; a seed's angle is
/// unchanged (rotations commute). Pixels map onto pixels: nothing is resampled.
class ColumnFrame
{
public:
    explicit ColumnFrame(const QImage &container) : m_width(container.width()) {}

    QTransform toWork() const { return QTransform(0, -1, 1, 0, 0, m_width); }
    QTransform toImage() const { return QTransform(0, 1, -1, 0, m_width, 0); }

    /// A Grayscale8 or Grayscale16 image in the working frame: work(u, v) = image(W − 1 − v, u).
    QImage work(const QImage &image) const { return turned(image, true); }
    /// A working-frame image turned back.
    QImage back(const QImage &image) const { return turned(image, false); }

    model::Seed work(model::Seed s) const
    {
        s.position = toWork().map(s.position);
        return s;
    }
    model::Seed back(model::Seed s) const
    {
        s.position = toImage().map(s.position);
        return s;
    }
    static QPainterPath workShape(const QPainterPath &emShape)
    {
        QPainterPath p = QTransform(0, -1, 1, 0, 0, 0).map(emShape);
        p.setFillRule(emShape.fillRule());
        return p;
    }

private:
    static QImage turned(const QImage &image, bool toWork)
    {
        if (image.isNull())
            return image;
        // Turning to the working frame is a quarter turn anticlockwise (as seen on screen, y down);
        // turning back is a quarter turn clockwise.
        QImage out(image.height(), image.width(), image.format());
        const int bytes = image.depth() / 8;
        for (int y = 0, rows = image.height(); y < rows; ++y) {
            const uchar *row = image.constScanLine(y);
            for (int x = 0, columns = image.width(); x < columns; ++x) {
                // to work: (x, y) → (y, W − 1 − x); back: (u, v) → (H' − 1 − v, u) with H' the
                // working image's height, which is the original width.
                const int ox = toWork ? y : image.height() - 1 - y;
                const int oy = toWork ? image.width() - 1 - x : x;
                std::memcpy(out.scanLine(oy) + ox * bytes, row + x * bytes, size_t(bytes));
            }
        }
        return out;
    }
    int m_width = 0;
};

QVector<QPainterPath> workShapes(const QVector<QPainterPath> &shapes)
{
    QVector<QPainterPath> out;
    out.reserve(shapes.size());
    for (const QPainterPath &p : shapes)
        out.append(ColumnFrame::workShape(p));
    return out;
}

QVector<model::ConstraintCurve> workCurves(QVector<model::ConstraintCurve> curves, const ColumnFrame &frame)
{
    for (model::ConstraintCurve &c : curves)
        c.polygon = frame.toWork().map(c.polygon);
    return curves;
}

} // namespace

QString wordRegionProblem(const model::ProjectData &data)
{
    const int words = model::wordCount(data.letters);
    QVector<int> regionOfWord(words, -1);
    QVector<int> regions; // indices into data.constraints
    for (int c = 0; c < data.constraints.size(); ++c)
        if (data.constraints[c].kind == model::ConstraintCurve::Kind::WordRegion)
            regions.append(c);
    for (int r = 0; r < regions.size(); ++r) {
        const model::ConstraintCurve &curve = data.constraints[regions[r]];
        if (curve.words.isEmpty())
            return QStringLiteral("word region %1 names no word").arg(r + 1);
        for (const int w : curve.words) {
            if (w < 0 || w >= words)
                return QStringLiteral("word region %1 names word %2, but the text has %3 words (numbered from 0)")
                    .arg(r + 1).arg(w).arg(words);
            if (regionOfWord[w] >= 0)
                return QStringLiteral("word %1 is in word regions %2 and %3").arg(w).arg(regionOfWord[w] + 1).arg(r + 1);
            regionOfWord[w] = r;
        }
        QPainterPath path;
        path.addPolygon(curve.polygon);
        path.closeSubpath();
        for (int o = 0; o < r; ++o) {
            QPainterPath other;
            other.addPolygon(data.constraints[regions[o]].polygon);
            other.closeSubpath();
            const QRectF overlap = path.intersected(other).boundingRect();
            if (overlap.width() > 0.5 && overlap.height() > 0.5)
                return QStringLiteral("word regions %1 and %2 overlap").arg(o + 1).arg(r + 1);
        }
        if (data.container.isNull())
            continue;
        // Room: the container's inside pixels in the curve, 20 per letter as everywhere.
        const QRect box = path.boundingRect().toAlignedRect() & data.container.rect();
        int inside = 0;
        for (int y = box.top(); y <= box.bottom(); ++y) {
            const uchar *row = data.container.constScanLine(y);
            for (int x = box.left(); x <= box.right(); ++x)
                if (row[x] == 0 && curve.polygon.containsPoint(QPointF(x + 0.5, y + 0.5), Qt::OddEvenFill))
                    ++inside;
        }
        int letters = 0;
        for (const model::Letter &l : data.letters)
            letters += curve.words.contains(l.word) ? 1 : 0;
        if (inside == 0)
            return QStringLiteral("word region %1 lies outside the container").arg(r + 1);
        if (inside < 20 * letters)
            return QStringLiteral("word region %1 has room for at most %2 letters (%3 pixels of the container), but its words have %4")
                .arg(r + 1).arg(inside / 20).arg(inside).arg(letters);
    }
    return {};
}

TextLayout textLayoutOf(const QVector<model::Letter> &letters)
{
    TextLayout t;
    for (const model::Letter &l : letters) {
        t.words.append(l.word);
        t.lines.append(l.line);
    }
    t.rightToLeft = model::readsRightToLeft(letters);
    // Line-breaking opportunities inside each word (UAX #14): a CJK text has no spaces, and a
    // line of it may end between most of its characters but not before 」、。 (kinsoku).
    t.breakable = QVector<bool>(letters.size(), false);
    for (int first = 0; first < letters.size();) {
        int end = first;
        QString word;
        QVector<int> starts; // each letter's offset in `word`
        while (end < letters.size() && letters[end].word == letters[first].word && letters[end].line == letters[first].line) {
            starts.append(int(word.size()));
            // A shape letter (a musical note, a seal character) stands in the word as a letter
            // does: no break before or after it that the letters beside it would not have.
            if (!letters[end].isShape())
                word += QString::fromUcs4(&letters[end].character, 1) + letters[end].marks;
            else
                word += QLatin1Char('a');
            ++end;
        }
        QTextBoundaryFinder finder(QTextBoundaryFinder::Line, word);
        for (int k = 1; k < int(starts.size()); ++k) {
            finder.setPosition(starts[k]);
            t.breakable[first + k] = finder.isAtBoundary();
        }
        first = end;
    }
    // The visual order only where a line mixes directions; otherwise the direction says it all.
    const QVector<int> ranks = model::visualRanks(letters, t.rightToLeft);
    for (int i = 0; i + 1 < letters.size(); ++i)
        if (letters[i].line == letters[i + 1].line && (ranks[i + 1] < ranks[i]) != t.rightToLeft) {
            t.visual = ranks;
            break;
        }
    return t;
}

PlacementResult placeLettersInto(model::ProjectData &data, const QVector<QPainterPath> &letterShapes,
                                 const Subdivider &subdivider, const QVariantMap &parameters, Progress &progress)
{
    if (const QString problem = wordRegionProblem(data); !problem.isEmpty())
        throw StageError(problem);
    // An earlier placement's automatic exclusions are its own decision, made again now.
    QVector<model::ConstraintCurve> designers;
    for (const model::ConstraintCurve &c : std::as_const(data.constraints))
        if (!c.automatic)
            designers.append(c);
    PlacementResult result;
    if (data.textFlow == model::TextFlow::Columns) {
        const ColumnFrame frame(data.container);
        TextLayout text = textLayoutOf(data.letters);
        text.rightToLeft = false; // the columns' order, right to left, is the frame's
        result = subdivider.placeLetters({frame.work(data.container), workShapes(letterShapes),
                                          workCurves(designers, frame), text},
                                         parameters, progress);
        for (model::Seed &seed : result.seeds)
            seed = frame.back(seed);
        for (QPolygonF &p : result.exclusions)
            p = frame.toImage().map(p);
    } else {
        result = subdivider.placeLetters({data.container, letterShapes, designers, textLayoutOf(data.letters)},
                                         parameters, progress);
    }
    const QVector<model::Seed> &seeds = result.seeds;
    if (seeds.size() != data.letters.size())
        throw StageError(QStringLiteral("the placement gave %1 seeds for %2 letters").arg(seeds.size()).arg(data.letters.size()));
    for (int i = 0; i < seeds.size(); ++i)
        if (!usableSeed(seeds[i]))
            throw StageError(QStringLiteral("the placement gave letter %1 an unusable seed (not finite or out of range)").arg(i));
    if (result.exclusions.size() > kMaxAutomaticExclusions)
        throw StageError(QStringLiteral("the placement gave %1 exclusion curves (at most %2)")
                             .arg(result.exclusions.size()).arg(kMaxAutomaticExclusions));
    for (const QPolygonF &p : std::as_const(result.exclusions))
        if (p.size() < 3 || p.size() > 100000 || !geometry::isFinitePolygon(p))
            throw StageError(QStringLiteral("the placement gave an exclusion curve that is not a usable polygon"));
    for (int i = 0; i < seeds.size(); ++i)
        data.letters[i].seed = seeds[i];
    for (const QPolygonF &p : std::as_const(result.exclusions))
        designers.append(model::ConstraintCurve{model::ConstraintCurve::Kind::Exclusion, p, true});
    data.constraints = designers;
    return result;
}

SubdivisionResult subdivideInto(model::ProjectData &data, const QVector<QPainterPath> &letterShapes,
                                const Subdivider &subdivider, const QVariantMap &parameters, int iterations,
                                Progress &progress)
{
    if (const QString problem = wordRegionProblem(data); !problem.isEmpty())
        throw StageError(problem);
    SubdivisionInput input;
    input.container = data.container;
    for (const model::Letter &l : data.letters)
        input.seeds.append(l.seed);
    input.letterShapes = letterShapes;
    input.constraints = data.constraints;
    input.iterations = iterations;
    input.text = textLayoutOf(data.letters);
    SubdivisionResult result;
    if (data.textFlow == model::TextFlow::Columns) {
        const ColumnFrame frame(data.container);
        input.container = frame.work(input.container);
        for (model::Seed &seed : input.seeds)
            seed = frame.work(seed);
        input.letterShapes = workShapes(input.letterShapes);
        input.constraints = workCurves(input.constraints, frame);
        input.text.rightToLeft = false;
        result = subdivider.subdivide(input, parameters, progress);
        for (model::Seed &seed : result.seeds)
            seed = frame.back(seed);
        for (QPainterPath &p : result.subregions)
            p = frame.toImage().map(p);
        result.labels = frame.back(result.labels);
    } else {
        result = subdivider.subdivide(input, parameters, progress);
    }
    const int n = int(data.letters.size());
    if (result.seeds.size() != n || result.subregions.size() != n)
        throw StageError(QStringLiteral("the subdivider returned %1 subregions for %2 letters").arg(result.subregions.size()).arg(n));
    if (!result.labels.isNull() && result.labels.size() != data.container.size())
        throw StageError(QStringLiteral("the subdivider returned a label image of the wrong size"));
    for (int i = 0; i < n; ++i) {
        if (!usableSeed(result.seeds[i]))
            throw StageError(QStringLiteral("the subdivider gave letter %1 an unusable seed (not finite or out of range)").arg(i));
        if (result.subregions[i].isEmpty() || !geometry::isFinitePath(result.subregions[i]))
            throw StageError(QStringLiteral("the subdivider returned an empty or non-finite subregion for letter %1").arg(i));
    }
    data.subregions.clear();
    for (int i = 0; i < n; ++i) {
        data.letters[i].seed = result.seeds[i];
        data.subregions.append(model::Subregion{i, result.subregions[i]});
    }
    return result;
}

} // namespace callipack::stages
