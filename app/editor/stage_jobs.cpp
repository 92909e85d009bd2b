// SPDX-License-Identifier: GPL-3.0-or-later
#include "stage_jobs.h"

#include <callipack/stages/stage_error.h>
#include <callipack/stages/subdivider.h>

#include <QSet>

#include <algorithm>

namespace callipack::app {

StageRunner::Work StageJobs::placement(const stages::Subdivider *subdivider,
                                       QVector<QPainterPath> letterShapes, QVariantMap parameters)
{
    return [subdivider, shapes = std::move(letterShapes),
            parameters = std::move(parameters)](model::ProjectData &data, stages::Progress &progress) {
        const QVector<model::Seed> seeds
            = subdivider->placeLetters({data.container, shapes, data.constraints}, parameters, progress);
        if (seeds.size() != data.letters.size())
            throw stages::StageError(tr("placement gave %1 seeds for %2 letters")
                                         .arg(seeds.size())
                                         .arg(data.letters.size()));
        for (int i = 0; i < seeds.size(); ++i)
            data.letters[i].seed = seeds[i];
        return seeds.size() == 1 ? tr("Auto place 1 letter") : tr("Auto place %1 letters").arg(seeds.size());
    };
}

StageRunner::Work StageJobs::subdivision(const stages::Subdivider *subdivider,
                                         QVector<QPainterPath> letterShapes, QVariantMap parameters,
                                         int iterations)
{
    return [subdivider, shapes = std::move(letterShapes), parameters = std::move(parameters),
            iterations](model::ProjectData &data, stages::Progress &progress) {
        stages::SubdivisionInput input;
        input.container = data.container;
        for (const model::Letter &l : data.letters)
            input.seeds.append(l.seed);
        input.letterShapes = shapes;
        input.constraints = data.constraints;
        input.iterations = iterations;
        const stages::SubdivisionResult result = subdivider->subdivide(input, parameters, progress);
        const int n = int(data.letters.size());
        if (result.seeds.size() != n || result.subregions.size() != n)
            throw stages::StageError(
                tr("the subdivider returned %1 subregions for %2 letters").arg(result.subregions.size()).arg(n));
        data.subregions.clear();
        for (int i = 0; i < n; ++i) {
            data.letters[i].seed = result.seeds[i];
            data.subregions.append(model::Subregion{i, result.subregions[i]});
        }
        data.glyphs.clear();
        if (iterations == 0)
            return tr("Subdivide (no relaxation)");
        return iterations == 1 ? tr("Subdivide (1 step)") : tr("Subdivide (%1 steps)").arg(iterations);
    };
}

StageRunner::Work StageJobs::matching(stages::MatchSettings settings,
                                      const geometry::GlyphProvider *glyphs, QVector<int> letters)
{
    return [settings = std::move(settings), glyphs,
            letters = std::move(letters)](model::ProjectData &data, stages::Progress &progress) {
        QString error;
        const std::optional<QVector<model::WarpedGlyph>> matched
            = stages::matchGlyphs(data, letters, *glyphs, settings, progress, &error);
        if (!matched)
            throw stages::StageError(error);
        // Keep the glyphs of the letters not matched; the list stays in letter order.
        QSet<int> redone;
        for (const model::WarpedGlyph &g : *matched)
            redone.insert(g.letter);
        QVector<model::WarpedGlyph> kept;
        for (const model::WarpedGlyph &g : data.glyphs)
            if (!redone.contains(g.letter))
                kept.append(g);
        kept += *matched;
        std::stable_sort(kept.begin(), kept.end(), [](const model::WarpedGlyph &a, const model::WarpedGlyph &b) {
            return a.letter < b.letter;
        });
        data.glyphs = kept;
        return matched->size() == 1 ? tr("Warp & match 1 letter") : tr("Warp & match %1 letters").arg(matched->size());
    };
}

} // namespace callipack::app
