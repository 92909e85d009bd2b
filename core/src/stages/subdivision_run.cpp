// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/geometry/path_utils.h>
#include <callipack/stages/subdivision_run.h>

#include <cmath>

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

} // namespace

TextLayout textLayoutOf(const QVector<model::Letter> &letters)
{
    TextLayout t;
    int rtl = 0, ltr = 0;
    for (const model::Letter &l : letters) {
        t.words.append(l.word);
        t.lines.append(l.line);
        switch (QChar::direction(l.character)) {
        case QChar::DirR:
        case QChar::DirAL: ++rtl; break;
        case QChar::DirL: ++ltr; break;
        default: break;
        }
    }
    t.rightToLeft = rtl > ltr;
    return t;
}

PlacementResult placeLettersInto(model::ProjectData &data, const QVector<QPainterPath> &letterShapes,
                                 const Subdivider &subdivider, const QVariantMap &parameters, Progress &progress)
{
    // An earlier placement's automatic exclusions are its own decision, made again now.
    QVector<model::ConstraintCurve> designers;
    for (const model::ConstraintCurve &c : std::as_const(data.constraints))
        if (!c.automatic)
            designers.append(c);
    PlacementResult result = subdivider.placeLetters({data.container, letterShapes, designers, textLayoutOf(data.letters)},
                                                     parameters, progress);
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
    SubdivisionInput input;
    input.container = data.container;
    for (const model::Letter &l : data.letters)
        input.seeds.append(l.seed);
    input.letterShapes = letterShapes;
    input.constraints = data.constraints;
    input.iterations = iterations;
    input.text = textLayoutOf(data.letters);
    SubdivisionResult result = subdivider.subdivide(input, parameters, progress);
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
