// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/stages/subdivision_run.h>

namespace callipack::stages {

void placeLettersInto(model::ProjectData &data, const QVector<QPainterPath> &letterShapes,
                      const Subdivider &subdivider, const QVariantMap &parameters, Progress &progress)
{
    const QVector<model::Seed> seeds = subdivider.placeLetters({data.container, letterShapes, data.constraints},
                                                               parameters, progress);
    if (seeds.size() != data.letters.size())
        throw StageError(QStringLiteral("the placement gave %1 seeds for %2 letters").arg(seeds.size()).arg(data.letters.size()));
    for (int i = 0; i < seeds.size(); ++i)
        data.letters[i].seed = seeds[i];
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
    SubdivisionResult result = subdivider.subdivide(input, parameters, progress);
    const int n = int(data.letters.size());
    if (result.seeds.size() != n || result.subregions.size() != n)
        throw StageError(QStringLiteral("the subdivider returned %1 subregions for %2 letters").arg(result.subregions.size()).arg(n));
    if (!result.labels.isNull() && result.labels.size() != data.container.size())
        throw StageError(QStringLiteral("the subdivider returned a label image of the wrong size"));
    data.subregions.clear();
    for (int i = 0; i < n; ++i) {
        data.letters[i].seed = result.seeds[i];
        data.subregions.append(model::Subregion{i, result.subregions[i]});
    }
    return result;
}

} // namespace callipack::stages
