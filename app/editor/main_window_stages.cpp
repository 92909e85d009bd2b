// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's stage runs (issue 17): what each step of the workflow starts on the worker,
// the settings and inputs it takes, what a finished run leaves, and what a change makes stale.
#include "main_window.h"
#include "main_window_common.h"
#include "dialogs/message_bar.h"
#include "plugin_text.h"

#include "jobs/legibility_watcher.h"
#include "docks/letters_widget.h"

#include "canvas/canvas_scene.h"
#include "jobs/stage_jobs.h"

#include <callipack/commands/project_commands.h>
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/model/document.h>
#include <callipack/plugins/plugin_registry.h>

#include <QAction>
#include <QComboBox>
#include <QProgressBar>
#include <QSet>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>

#include <algorithm>
#include <cmath>

namespace callipack::app {

using namespace window;

void MainWindow::updateStageActions()
{
    updateActionStates();
    updateContainerControls();
}

void MainWindow::updateActionStates()
{
    for (const auto &[action, rule] : m_enabledWhen) {
        const ActionState state = rule();
        action->setEnabled(state.enabled);
        // The reason an action cannot be used (a missing plugin) is what its tooltip says.
        if (!state.reason.isEmpty())
            action->setToolTip(state.reason);
    }
}

std::optional<QVariantMap> MainWindow::resolvedParameters(const QString &pluginId, QString *error) const
{
    const plugins::PluginInfo *info = m_registry->info(pluginId);
    if (!info) {
        *error = tr("no plugin '%1' is loaded").arg(pluginId);
        return std::nullopt;
    }
    QString message;
    std::optional<QVariantMap> values
        = info->parameters.resolve(m_document->project().stageParameters(pluginId), &message);
    if (!values)
        *error = tr("The settings of %1 are not valid: %2").arg(pluginText(info->name), message);
    return values;
}

std::optional<MainWindow::SubdivisionInput> MainWindow::subdivisionInput(const QString &failureTitle)
{
    const model::Project &project = m_document->project();
    QString error;
    if (project.container().isNull())
        error = tr("The project has no container yet.");
    else if (project.letters().isEmpty())
        error = tr("Type a word first.");
    std::optional<QVector<QPainterPath>> shapes;
    if (error.isEmpty())
        shapes = geometry::letterShapes(project.data(), *m_glyphs, &error);
    const std::optional<QVariantMap> parameters = shapes ? resolvedParameters(kSubdividerId, &error) : std::nullopt;
    if (!parameters) {
        reportError(failureTitle, error);
        return std::nullopt;
    }
    return SubdivisionInput{*shapes, *parameters};
}

bool MainWindow::autoPlaceLetters()
{
    const QString title = tr("Cannot Place the Letters");
    if (m_runner->isRunning() || !m_autoPlaceAction->isEnabled())
        return false;
    const std::optional<SubdivisionInput> input = subdivisionInput(title);
    if (!input)
        return false;
    return startStage(title, model::Project::Part::Letters | model::Project::Part::Constraints,
                      StageJobs::placement(m_registry->subdivider(kSubdividerId), input->shapes, input->parameters));
}

bool MainWindow::subdivideStep()
{
    return runSubdivision(1);
}

bool MainWindow::subdivideRun()
{
    QString error;
    const std::optional<QVariantMap> parameters = resolvedParameters(kSubdividerId, &error);
    if (!parameters) {
        reportError(tr("Cannot Subdivide"), error);
        return false;
    }
    return runSubdivision(parameters->value(QStringLiteral("iterations")).toInt());
}

bool MainWindow::runSubdivision(int iterations)
{
    const QString title = tr("Cannot Subdivide");
    if (m_runner->isRunning() || !m_stepAction->isEnabled())
        return false;
    const std::optional<SubdivisionInput> input = subdivisionInput(title);
    if (!input)
        return false;
    // The designer's choices survive new subregions (issue 18): kept or re-fitted, asked once.
    std::optional<StageJobs::LockedGlyphs> locked;
    const int lockedCount = stages::lockedGlyphCount(m_document->project().glyphs());
    if (lockedCount > 0) {
        std::optional<stages::LockedGlyphPolicy> policy = stages::lockedGlyphPolicyFromName(
            QSettings().value(QStringLiteral("stages/lockedGlyphsOnSubdivide")).toString());
        if (!policy) {
            bool remember = false;
            policy = m_lockedGlyphsPrompt(this, lockedCount, &remember);
            if (!policy)
                return false;
            if (remember)
                QSettings().setValue(QStringLiteral("stages/lockedGlyphsOnSubdivide"), stages::lockedGlyphPolicyName(*policy));
        }
        locked = StageJobs::LockedGlyphs{*policy, std::nullopt, m_glyphs.get(),
                                         std::make_shared<stages::LockedGlyphsOutcome>()};
        if (*policy == stages::LockedGlyphPolicy::Refit) {
            QString error;
            locked->settings = matchSettings(&error); // without them the picks are kept as they are
        }
        m_lockedOutcome = locked->outcome;
    }
    using Part = model::Project::Part;
    m_pendingMadeWith = Part::Subregions;
    return startStage(title, Part::Letters | Part::Subregions | Part::Glyphs,
                      StageJobs::subdivision(m_registry->subdivider(kSubdividerId), input->shapes,
                                             input->parameters, iterations, std::move(locked)));
}

std::optional<stages::MatchSettings> MainWindow::readyToMatch()
{
    if (m_document->project().subregions().isEmpty()) {
        reportError(tr("Cannot Warp and Match"), tr("The container is not subdivided yet: run step 3 first."));
        return std::nullopt;
    }
    QString error;
    std::optional<stages::MatchSettings> settings = matchSettings(&error);
    if (!settings)
        reportError(tr("Cannot Warp and Match"), error);
    return settings;
}

bool MainWindow::startMatching(const stages::MatchSettings &settings, const QVector<int> &letters, bool wholeText)
{
    m_matchFailures = std::make_shared<QVector<stages::LetterFailure>>();
    if (wholeText) // what the glyphs are made from (stale results)
        m_pendingMadeWith = model::Project::Part::Glyphs;
    return startStage(tr("Cannot Warp and Match"), model::Project::Part::Glyphs,
                      StageJobs::matching(settings, m_glyphs.get(), letters, m_matchFailures));
}

bool MainWindow::warpAndMatch()
{
    if (m_runner->isRunning() || !m_matchAction->isEnabled())
        return false;
    const std::optional<stages::MatchSettings> settings = readyToMatch();
    if (!settings)
        return false;
    // Locked glyphs (picked, locked or edited by hand, issue 18) are kept by a run over the
    // whole text; letters selected on purpose are re-matched when the designer says so.
    const model::Project &project = m_document->project();
    QVector<int> letters = selectedLetters();
    const bool wholeText = letters.isEmpty();
    if (wholeText)
        for (int i = 0; i < project.letters().size(); ++i)
            letters.append(i);
    QVector<int> untouched;
    QStringList edited;
    for (int letter : std::as_const(letters)) {
        const int g = project.glyphIndexOf(letter);
        if (g >= 0 && (project.glyphs().at(g).isLocked()))
            edited.append(QStringLiteral("‘%1’").arg(model::letterText(project.letters().at(letter))));
        else
            untouched.append(letter);
    }
    if (wholeText && !edited.isEmpty()) {
        if (untouched.isEmpty()) {
            statusBar()->showMessage(tr("Nothing to match: every glyph is locked (Unlock and Re-match in the letters list)"),
                                     kStatusMessageTimeout);
            return false;
        }
        m_keptLockedMessage = edited.size() == 1
            ? tr("1 locked glyph kept (%1); Unlock and Re-match it in the letters list").arg(edited.first())
            : tr("%1 locked glyphs kept (%2); Unlock and Re-match them in the letters list").arg(edited.size()).arg(edited.join(QStringLiteral(", ")));
        letters = untouched;
    } else if (!edited.isEmpty()) {
        switch (m_handEditPrompt(this, edited)) {
        case QMessageBox::Yes:
            break; // re-match them too
        case QMessageBox::No:
            if (untouched.isEmpty()) {
                statusBar()->showMessage(tr("Nothing to match: every chosen glyph was edited by hand"),
                                         kStatusMessageTimeout);
                return false;
            }
            letters = untouched;
            break;
        default:
            return false;
        }
    }
    return startMatching(*settings, letters, wholeText);
}

bool MainWindow::unlockAndRematch(const QVector<int> &letters)
{
    if (m_runner->isRunning() || letters.isEmpty())
        return false;
    const std::optional<stages::MatchSettings> settings = readyToMatch();
    // The fresh glyphs are not locked: every candidate is tried again.
    return settings && startMatching(*settings, letters, false);
}

bool MainWindow::setGlyphsLocked(const QVector<int> &letters, bool locked)
{
    model::Project &project = m_document->project();
    QVector<int> changed;
    for (int letter : letters) {
        const int g = project.glyphIndexOf(letter);
        // A hand edit stays locked: Unlock and Re-match replaces it.
        if (g >= 0 && project.glyphs().at(g).locked != locked && !(project.glyphs().at(g).handEdited && !locked))
            changed.append(letter);
    }
    if (changed.isEmpty())
        return false;
    m_document->undoStack().push(new commands::SetGlyphsLockedCommand(&project, changed, locked));
    return true;
}

void MainWindow::onStageSettingsChanged(const QString &pluginId)
{
    if (!m_rerunAction->isChecked())
        return;
    const plugins::PluginInfo *info = m_registry->info(pluginId);
    if (!info)
        return;
    // What the setting invalidates: the subregions (and the glyphs warped into them), or the
    // glyphs; a style's settings only change the drawing, which redraws by itself.
    if (info->stage == plugins::Stage::Subdivider)
        m_pendingRerun |= RerunSubdivision;
    else if (info->stage == plugins::Stage::Warper || info->stage == plugins::Stage::Matcher)
        m_pendingRerun |= RerunMatching;
    else
        return;
    m_rerunTimer->start(); // after a pause, so a drag of a spin box runs the stage once
}

void MainWindow::rerunInvalidated()
{
    if (!m_pendingRerun)
        return;
    if (m_runner->isRunning()) {
        m_rerunTimer->start(); // try again once the current run is over
        return;
    }
    const model::Project &project = m_document->project();
    const int pending = m_pendingRerun;
    m_pendingRerun = 0;
    // Never re-run over the designer's choices (issue 18): with locked glyphs a subdivision
    // setting marks the results stale (updateStale()) and waits for Subdivide.
    if ((pending & RerunSubdivision) && !project.subregions().isEmpty() && stages::lockedGlyphCount(project.glyphs()) > 0) {
        m_messageBar->showMessage(MessageBar::Kind::Warning, tr("Stale subregions."),
                                  tr("The settings changed and some glyphs are locked, so nothing was run over them. "
                                     "Subdivide again (step 3) when you are ready."),
                                  tr("Subdivide Now"), [this] { subdivideRun(); });
        return;
    }
    if ((pending & RerunSubdivision) && !project.subregions().isEmpty()) {
        // Subdividing drops the glyphs: match again afterwards if there were any.
        m_matchAfterSubdivision = !project.glyphs().isEmpty();
        if (!subdivideRun())
            m_matchAfterSubdivision = false;
        return;
    }
    if ((pending & (RerunSubdivision | RerunMatching)) && !project.glyphs().isEmpty())
        rematchExistingGlyphs();
}

bool MainWindow::rematchExistingGlyphs()
{
    // The letters that have glyphs, but not those edited by hand (kept without asking: the
    // user did not ask for a match).
    const model::Project &project = m_document->project();
    QVector<int> letters;
    for (const model::WarpedGlyph &g : project.glyphs())
        if (!g.isLocked())
            letters.append(g.letter);
    if (m_matchAfterSubdivision) {
        letters.clear();
        for (int i = 0; i < project.letters().size(); ++i) {
            const int g = project.glyphIndexOf(i);
            if (g < 0 || !(project.glyphs().at(g).isLocked()))
                letters.append(i);
        }
    }
    m_matchAfterSubdivision = false;
    if (letters.isEmpty())
        return false;
    const std::optional<stages::MatchSettings> settings = readyToMatch();
    if (!settings)
        return false;
    std::sort(letters.begin(), letters.end());
    return startMatching(*settings, letters, true);
}

MainWindow::MadeWith MainWindow::currentMadeWith() const
{
    const model::ProjectData &d = m_document->project().data();
    MadeWith made;
    made.subdivision = d.stageParameters.value(kSubdividerId);
    made.container = d.container.cacheKey();
    // Every warper's and matcher's settings (the offered spine warp's too) and the candidates.
    for (auto it = d.stageParameters.cbegin(); it != d.stageParameters.cend(); ++it) {
        const plugins::PluginInfo *info = m_registry->info(it.key());
        if (info && (info->stage == plugins::Stage::Warper || info->stage == plugins::Stage::Matcher))
            made.matching.insert(it.key(), it.value());
    }
    made.matching.insert(QStringLiteral("typefaces"), d.typefaces);
    made.matching.insert(QStringLiteral("lower"), d.tryLowerCase);
    made.matching.insert(QStringLiteral("upper"), d.tryUpperCase);
    made.matching.insert(QStringLiteral("casePolicy"), int(d.casePolicy));
    return made;
}

void MainWindow::updateStale()
{
    const model::Project &project = m_document->project();
    const MadeWith now = currentMadeWith();
    QString reason;
    QSet<int> letters;
    if (!project.subregions().isEmpty()) {
        if (now.container != m_madeWith.container)
            reason = tr("the container changed after the letters were subdivided: subdivide again (step 3)");
        else if (now.subdivision != m_madeWith.subdivision)
            reason = tr("the Subdivision settings changed after the letters were subdivided: subdivide again (step 3)");
        if (!reason.isEmpty())
            for (const model::Subregion &r : project.subregions())
                letters.insert(r.letter);
    }
    if (reason.isEmpty() && !project.glyphs().isEmpty() && now.matching != m_madeWith.matching) {
        // Locked glyphs are the designer's: they are kept whatever the settings.
        for (const model::WarpedGlyph &g : project.glyphs())
            if (!g.isLocked())
                letters.insert(g.letter);
        if (!letters.isEmpty())
            reason = tr("the Warp & Match settings or the candidates changed after matching: Warp & Match again (F7)");
    }
    if (reason == m_staleReason && letters == m_scene->staleLetters())
        return;
    m_staleReason = reason;
    m_scene->setStale(letters, reason);
    m_letters->setStale(letters, reason);
}

bool MainWindow::segment()
{
    const QString title = tr("Cannot Segment");
    if (m_runner->isRunning())
        return false;
    if (m_scene->isLayerLocked(CanvasScene::Layer::Container)) {
        statusBar()->showMessage(tr("The Container layer is locked (Layers dock)"), kStatusMessageTimeout);
        return false;
    }
    const QString id = m_segmenterCombo->currentData().toString();
    const stages::Segmenter *segmenter = m_registry->segmenter(id);
    if (!segmenter) {
        reportError(title, tr("No segmentation plugin is loaded (see Help › About Plugins)."));
        return false;
    }
    QString error;
    const std::optional<QVariantMap> parameters = resolvedParameters(id, &error);
    if (!parameters) {
        reportError(title, error);
        return false;
    }
    return startStage(title, model::Project::Part::ObjectMask | model::Project::Part::Container,
                      StageJobs::segmentation(segmenter, *parameters));
}

void MainWindow::updateLegibilityJudge()
{
    stages::Judge *judge = m_registry->judge(kJudgeId);
    QString ignored;
    const std::optional<QVariantMap> values = judge ? resolvedParameters(kJudgeId, &ignored) : std::nullopt;
    // Only a change of the judge's own settings re-judges (not every stage setting).
    const QVariantMap shown = values.value_or(QVariantMap());
    if (m_legibilityJudged && m_legibilityParameters == shown && m_legibilityJudge == judge)
        return;
    m_legibilityJudged = true;
    m_legibilityJudge = judge;
    m_legibilityParameters = shown;
    m_legibility->setJudge(values ? judge : nullptr, shown);
}

std::optional<stages::MatchSettings> MainWindow::matchSettings(QString *error) const
{
    const std::optional<QVariantMap> warper = resolvedParameters(kWarperId, error);
    const std::optional<QVariantMap> matcher = warper ? resolvedParameters(kMatcherId, error) : std::nullopt;
    if (!matcher)
        return std::nullopt;
    stages::MatchSettings settings;
    settings.warper = m_registry->warper(kWarperId);
    settings.matcher = m_registry->matcher(kMatcherId);
    settings.warperParameters = *warper;
    settings.matcherParameters = *matcher;
    // Other loaded warpers whose "offer" setting is on (the spine warp): every candidate is
    // tried with them too.
    for (const QString &id : m_registry->loadedIds(plugins::Stage::Warper)) {
        if (id == kWarperId)
            continue;
        QString ignored;
        const std::optional<QVariantMap> values = resolvedParameters(id, &ignored);
        if (values && values->value(QStringLiteral("offer"), false).toBool())
            settings.alternativeWarpers.append({id, m_registry->warper(id), *values});
    }
    // The legibility judge is optional: without it (or with its data missing) Δ and topology
    // decide alone.
    if (stages::Judge *judge = m_registry->judge(kJudgeId)) {
        QString ignored;
        if (const std::optional<QVariantMap> values = resolvedParameters(kJudgeId, &ignored)) {
            settings.judge = judge;
            settings.judgeParameters = *values;
            settings.judgeRerank = values->value(QStringLiteral("rerank"), 0).toInt();
        }
    }
    return settings;
}

bool MainWindow::startStage(const QString &failureTitle, model::Project::Parts parts,
                            StageRunner::Work work)
{
    m_stageFailureTitle = failureTitle;
    m_changedDuringRun = false;
    m_pendingMadeWithValues = currentMadeWith();
    const bool started = m_runner->start(m_document->project().data(), parts, std::move(work));
    if (!started)
        m_pendingMadeWith = {};
    return started;
}

void MainWindow::cancelStage()
{
    m_runner->cancel();
    m_stageCancelButton->setEnabled(false);
    m_stageProgress->setFormat(tr("Canceling…"));
}

void MainWindow::onStageStarted()
{
    statusBar()->clearMessage();
    m_stageProgress->setValue(0);
    m_stageProgress->setFormat(tr("Working… %p%"));
    m_stageProgress->setVisible(true);
    m_stageCancelButton->setEnabled(true);
    m_stageCancelButton->setVisible(true);
    updateStageActions();
}

void MainWindow::onStageProgress(double fraction, const QString &message)
{
    if (!m_stageCancelButton->isEnabled())
        return; // canceling
    m_stageProgress->setValue(int(std::lround(fraction * 1000.0)));
    m_stageProgress->setFormat(message.isEmpty() ? tr("%p%") : message + QStringLiteral(" – %p%"));
    m_stageProgress->setToolTip(message);
}

void MainWindow::onStageFinished(const StageRunner::Outcome &outcome)
{
    m_stageProgress->setVisible(false);
    m_stageCancelButton->setVisible(false);
    updateStageActions();
    bool applied = false;
    switch (outcome.status) {
    case StageRunner::Status::Finished:
        if (m_changedDuringRun) {
            // Its input is gone: applying it would overwrite the newer edits.
            reportError(m_stageFailureTitle,
                        tr("The project changed while “%1” ran; its result was discarded.").arg(outcome.text));
            break;
        }
        // What the new results were made from (issue 18, stale results).
        if (m_pendingMadeWith & model::Project::Part::Subregions) {
            m_madeWith.subdivision = m_pendingMadeWithValues.subdivision;
            m_madeWith.container = m_pendingMadeWithValues.container;
        }
        if (m_pendingMadeWith & model::Project::Part::Glyphs)
            m_madeWith.matching = m_pendingMadeWithValues.matching;
        m_document->undoStack().push(new commands::StageRunCommand(
            &m_document->project(), outcome.text, outcome.parts, outcome.result));
        statusBar()->showMessage(tr("Done: %1").arg(outcome.text), kStatusMessageTimeout);
        m_messageBar->retire(m_stageFailureTitle);
        applied = true;
        if (!m_keptLockedMessage.isEmpty())
            statusBar()->showMessage(tr("Done: %1; %2").arg(outcome.text, m_keptLockedMessage), 2 * kStatusMessageTimeout);
        if (m_lockedOutcome) {
            const stages::LockedGlyphsOutcome &o = *m_lockedOutcome;
            QString said = o.dropped == 1 ? tr("1 glyph dropped") : tr("%1 glyphs dropped").arg(o.dropped);
            if (o.dropped > 0)
                said += tr(" (Warp & Match draws them in the new subregions)");
            if (!o.failed.isEmpty()) {
                const stages::LetterFailure &f = o.failed.first();
                said += tr("; ‘%1’ could not be re-fitted and is kept as it was: %2")
                            .arg(model::letterText(m_document->project().letters().value(f.letter)), f.reason);
            }
            statusBar()->showMessage(tr("Done: %1; %2").arg(outcome.text, said), 3 * kStatusMessageTimeout);
        }
        if (m_matchFailures && !m_matchFailures->isEmpty()) {
            // Issue 15: the others are matched; these are marked on the canvas with why and
            // what to do, and the status bar names the first.
            QHash<int, QString> reasons;
            for (const stages::LetterFailure &f : std::as_const(*m_matchFailures))
                reasons.insert(f.letter, f.remedy.isEmpty() ? f.reason : tr("%1; %2").arg(f.reason, f.remedy));
            m_scene->setUnmatched(reasons);
            const stages::LetterFailure &first = m_matchFailures->first();
            const QString which = tr("‘%1’ (letter %2)").arg(model::letterText(m_document->project().letters().value(first.letter)))
                                      .arg(first.letter + 1);
            statusBar()->showMessage(m_matchFailures->size() == 1
                                         ? tr("%1 could not be matched: %2 (marked on the canvas)").arg(which, reasons.value(first.letter))
                                         : tr("%1 letters could not be matched, %2 first: %3 (marked on the canvas)")
                                               .arg(m_matchFailures->size()).arg(which, reasons.value(first.letter)),
                                     3 * kStatusMessageTimeout);
        }
        break;
    case StageRunner::Status::Canceled:
        statusBar()->showMessage(tr("Canceled; the project is unchanged"), kStatusMessageTimeout);
        break;
    case StageRunner::Status::Failed:
        reportError(m_stageFailureTitle, outcome.error);
        break;
    }
    m_changedDuringRun = false;
    m_matchFailures.reset();
    m_lockedOutcome.reset();
    m_keptLockedMessage.clear();
    m_pendingMadeWith = {};
    updateStale();
    Q_EMIT stageFinished(applied);
    // A setting change re-ran the subdivision, which dropped the glyphs: match again.
    if (m_matchAfterSubdivision) {
        if (applied)
            QTimer::singleShot(0, this, [this] { rematchExistingGlyphs(); });
        else
            m_matchAfterSubdivision = false;
    }
}

} // namespace callipack::app
