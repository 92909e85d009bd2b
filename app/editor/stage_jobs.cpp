// SPDX-License-Identifier: GPL-3.0-or-later
#include "stage_jobs.h"

#include <callipack/stages/stage_error.h>
#include <callipack/stages/subdivider.h>
#include <callipack/stages/subdivision_run.h>

#include <QSet>

#include <algorithm>

namespace callipack::app {

StageRunner::Work StageJobs::placement(const stages::Subdivider *subdivider,
                                       QVector<QPainterPath> letterShapes, QVariantMap parameters)
{
    return [subdivider, shapes = std::move(letterShapes),
            parameters = std::move(parameters)](model::ProjectData &data, stages::Progress &progress) {
        stages::placeLettersInto(data, shapes, *subdivider, parameters, progress);
        const int placed = int(data.letters.size());
        return placed == 1 ? tr("Auto place 1 letter") : tr("Auto place %1 letters").arg(placed);
    };
}

StageRunner::Work StageJobs::subdivision(const stages::Subdivider *subdivider,
                                         QVector<QPainterPath> letterShapes, QVariantMap parameters,
                                         int iterations)
{
    return [subdivider, shapes = std::move(letterShapes), parameters = std::move(parameters),
            iterations](model::ProjectData &data, stages::Progress &progress) {
        stages::subdivideInto(data, shapes, *subdivider, parameters, iterations, progress);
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
