// SPDX-License-Identifier: GPL-3.0-or-later
#include "jobs/stage_jobs.h"

#include <callipack/io/container_image.h>
#include <callipack/stages/segmenter.h>
#include <callipack/stages/stage_error.h>
#include <callipack/stages/subdivider.h>
#include <callipack/stages/subdivision_run.h>

#include <QSet>


namespace callipack::app {

StageRunner::Work StageJobs::placement(const stages::Subdivider *subdivider,
                                       QVector<QPainterPath> letterShapes, QVariantMap parameters)
{
    return [subdivider, shapes = std::move(letterShapes),
            parameters = std::move(parameters)](model::ProjectData &data, stages::Progress &progress) {
        const stages::PlacementResult placed = stages::placeLettersInto(data, shapes, *subdivider, parameters, progress);
        const int letters = int(data.letters.size());
        const QString text = letters == 1 ? tr("Auto place 1 letter") : tr("Auto place %1 letters").arg(letters);
        if (placed.exclusions.isEmpty())
            return text;
        // The thin parts it left out are in the project as exclusion curves the designer sees
        // and may edit or delete; the history entry says so.
        return placed.exclusions.size() == 1 ? tr("%1, 1 thin part drawn from the container").arg(text)
                                             : tr("%1, %2 thin parts drawn from the container").arg(text).arg(placed.exclusions.size());
    };
}

StageRunner::Work StageJobs::subdivision(const stages::Subdivider *subdivider,
                                         QVector<QPainterPath> letterShapes, QVariantMap parameters,
                                         int iterations, std::optional<LockedGlyphs> locked)
{
    return [subdivider, shapes = std::move(letterShapes), parameters = std::move(parameters),
            iterations, locked = std::move(locked)](model::ProjectData &data, stages::Progress &progress) {
        const QVector<model::Subregion> oldSubregions = data.subregions;
        const QVector<model::WarpedGlyph> oldGlyphs = data.glyphs;
        stages::subdivideInto(data, shapes, *subdivider, parameters, iterations, progress);
        data.glyphs.clear();
        const QString text = iterations == 0 ? tr("Subdivide (no relaxation)")
            : iterations == 1                ? tr("Subdivide (1 step)")
                                             : tr("Subdivide (%1 steps)").arg(iterations);
        if (!locked || stages::lockedGlyphCount(oldGlyphs) == 0)
            return text;
        // The designer's choices survive (issue 18): kept as they were or re-fitted.
        const stages::LockedGlyphsOutcome outcome = stages::restoreLockedGlyphs(
            data, oldSubregions, oldGlyphs, locked->policy, locked->glyphs,
            locked->settings ? &*locked->settings : nullptr, progress);
        if (locked->outcome)
            *locked->outcome = outcome;
        const int kept = outcome.kept + outcome.refitted;
        if (outcome.refitted > 0)
            return kept == 1 ? tr("%1, 1 locked glyph re-fitted").arg(text)
                             : tr("%1, %2 locked glyphs re-fitted or kept").arg(text).arg(kept);
        return kept == 1 ? tr("%1, 1 locked glyph kept").arg(text) : tr("%1, %2 locked glyphs kept").arg(text).arg(kept);
    };
}

StageRunner::Work StageJobs::segmentation(const stages::Segmenter *segmenter, QVariantMap parameters)
{
    return [segmenter, parameters = std::move(parameters)](model::ProjectData &data, stages::Progress &progress) {
        if (data.sourceImage.isNull())
            throw stages::StageError(tr("there is no photo to segment: use File › New from Photo first"));
        bool foreground = false, background = false;
        for (const model::Stroke &s : std::as_const(data.strokes))
            (s.kind == model::Stroke::Kind::Foreground ? foreground : background) = true;
        if (!foreground || !background)
            throw stages::StageError(tr("draw at least one foreground and one background stroke first"));
        const auto [fg, bg] = io::strokeMasks(data.strokes, data.sourceImage.size());
        const QImage mask = segmenter->segment({data.sourceImage, fg, bg}, parameters, progress);
        if (mask.isNull() || mask.size() != data.sourceImage.size())
            throw stages::StageError(tr("the segmenter returned no mask of the photo's size"));
        const QImage container = io::containerFromObject(data.sourceImage, mask, data.containerSettings);
        if (io::insidePixelCount(container) == 0)
            throw stages::StageError(tr("the segmentation found no object: add foreground strokes on it"));
        data.objectMask = mask;
        data.container = container;
        return tr("Segment the photo");
    };
}

StageRunner::Work StageJobs::matching(stages::MatchSettings settings,
                                      const geometry::GlyphProvider *glyphs, QVector<int> letters,
                                      std::shared_ptr<QVector<stages::LetterFailure>> failures)
{
    return [settings = std::move(settings), glyphs, letters = std::move(letters),
            failures = std::move(failures)](model::ProjectData &data, stages::Progress &progress) {
        QString error;
        QVector<stages::LetterFailure> failed;
        const std::optional<QVector<model::WarpedGlyph>> matched
            = stages::matchGlyphs(data, letters, *glyphs, settings, progress, &error, nullptr, &failed);
        if (failures)
            *failures = failed;
        if (!matched)
            throw stages::StageError(error);
        // Keep the glyphs of the letters not matched; the list stays in letter order.
        data.glyphs = stages::mergeGlyphs(data.glyphs, *matched);
        const QString text = matched->size() == 1 ? tr("Warp & match 1 letter") : tr("Warp & match %1 letters").arg(matched->size());
        if (failed.isEmpty())
            return text;
        return failed.size() == 1 ? tr("%1 (1 could not be matched)").arg(text)
                                  : tr("%1 (%2 could not be matched)").arg(text).arg(failed.size());
    };
}

} // namespace callipack::app
