// SPDX-License-Identifier: GPL-3.0-or-later
// The Letters dock's candidate browser (§3.4 made visible): a letter's candidates with their
// thumbnails and costs, its correspondences plotted, and the designer's choice of either, as one
// undo step each.
#include "docks/letters_widget.h"
#include "docks/letters_widget_text.h"

#include "docks/correspondence_plot.h"

#include <callipack/commands/project_commands.h>
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/model/project.h>

#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QTreeWidget>
#include <QUndoStack>

namespace callipack::app {

using namespace letters;

QIcon LettersWidget::thumbnail(const QPainterPath &outline) const
{
    QPixmap pixmap(kThumbnail * 2, kThumbnail * 2); // drawn at 2×, crisp on HiDPI
    pixmap.setDevicePixelRatio(2.0);
    pixmap.fill(palette().base().color());
    const QRectF box = outline.boundingRect();
    if (!box.isEmpty()) {
        QPainter painter(&pixmap);
        painter.setRenderHint(QPainter::Antialiasing);
        const double scale = (kThumbnail - 8) / std::max(box.width(), box.height());
        painter.translate(kThumbnail / 2.0, kThumbnail / 2.0);
        painter.scale(scale, scale);
        painter.translate(-box.center());
        painter.fillPath(outline, palette().text().color());
    }
    return QIcon(pixmap);
}

model::ProjectData LettersWidget::candidateInputs(const model::ProjectData &data)
{
    model::ProjectData inputs = data;
    for (model::Letter &letter : inputs.letters)
        letter.style = model::GlyphStyle();
    inputs.hiddenLayers.clear();
    inputs.lockedLayers.clear();
    return inputs;
}

void LettersWidget::rebuildCandidates()
{
    const int letter = currentLetter();
    std::optional<model::ProjectData> inputs;
    if (m_project)
        inputs = candidateInputs(m_project->data());
    if (letter == m_candidatesLetter && inputs && m_candidatesFrom && *inputs == *m_candidatesFrom)
        return; // the same candidates, thumbnails and correspondence would be drawn again
    m_candidatesLetter = letter;
    m_candidatesFrom = std::move(inputs);
    fillCandidates();
    updateCorrespondence();
}

void LettersWidget::fillCandidates()
{
    const QSignalBlocker blocker(m_candidates);
    m_candidates->clear();
    const int letter = currentLetter();
    const int g = m_project && letter >= 0 ? m_project->glyphIndexOf(letter) : -1;
    if (g < 0) {
        m_hint->setText(m_project && letter >= 0 ? tr("Warp and match (step 4) to see this letter's candidates.")
                                                 : QString());
        return;
    }
    const model::WarpedGlyph &glyph = m_project->glyphs()[g];
    const model::Letter &shown = m_project->letters()[letter];
    m_hint->setText(shown.isShape() ? tr("An imported shape has one candidate, itself:")
                                    : tr("Candidates for ‘%1’, cheapest first:").arg(model::letterText(shown)));
    QString error;
    const std::optional<stages::MatchSettings> settings = m_settings ? m_settings(&error) : std::nullopt;
    for (const model::GlyphCandidate &c : glyph.candidates) {
        auto *item = new QListWidgetItem(m_candidates);
        const QString face = shown.isShape() ? tr("Shape") : typefaceText(c.fontFamily);
        // The character drawn: a bracket of a right-to-left run is mirrored.
        const QString glyphName = shown.isShape()
            ? model::letterText(shown)
            : model::codePointToString(geometry::glyphTextOf(m_project->letters(), letter, c.glyph).character);
        QString label = QStringLiteral("%1 ‘%2’\nΔ %3").arg(face, glyphName, costText(c.costs.total));
        if (!c.warper.isEmpty())
            label += c.warper == QLatin1String("warp-spine") ? tr(" · spine") : QStringLiteral(" · ") + c.warper;
        if (c.torn)
            label += tr(" · torn");
        item->setText(label);
        item->setToolTip(tr("%1 ‘%2’, shift %3\nΔg %4  Δo %5  Δa %6  Δ %7")
                             .arg(face, glyphName)
                             .arg(c.shift)
                             .arg(costText(c.costs.shape), costText(c.costs.orientation), costText(c.costs.area),
                                  costText(c.costs.total)));
        if (c.sameGlyphAs(glyph.chosen)) {
            item->setIcon(thumbnail(glyph.outline));
            QFont font = item->font();
            font.setBold(true);
            item->setFont(font);
            m_candidates->setCurrentItem(item);
            continue;
        }
        if (!settings)
            continue;
        const std::optional<model::WarpedGlyph> warped =
            stages::warpCandidate(m_project->data(), letter, c, m_glyphs, *settings, &error);
        if (warped)
            item->setIcon(thumbnail(warped->outline));
    }
}

void LettersWidget::updateCorrespondence()
{
    const int letter = currentLetter();
    const int g = m_project && letter >= 0 ? m_project->glyphIndexOf(letter) : -1;
    const int row = m_candidates->currentRow();
    if (g < 0 || row < 0 || row >= m_project->glyphs()[g].candidates.size()) {
        m_plot->setCurve({}, {}, -1, -1);
        m_shiftPreview->clear();
        m_useShift->setEnabled(false);
        return;
    }
    const model::WarpedGlyph &glyph = m_project->glyphs()[g];
    const model::GlyphCandidate &c = glyph.candidates[row];
    const bool drawn = c.sameGlyphAs(glyph.chosen);
    const int shown = drawn ? glyph.chosen.shift : c.shift;
    // The search may have ranked the correspondences on thinned points (issue 16); the curve
    // shows each scored one's Δ on every point, as the glyph drawn at it would cost (about 8 ms
    // for a letter of the sample), else the search's.
    QString error;
    const std::optional<stages::MatchSettings> settings = m_settings ? m_settings(&error) : std::nullopt;
    QByteArray ranks = c.shiftRanks;
    std::optional<QVector<double>> costs;
    if (settings && !c.shiftCosts.isEmpty())
        costs = stages::exactShiftCosts(m_project->data(), letter, c, m_glyphs, *settings, &ranks, &error);
    if (!costs)
        ranks = c.shiftRanks;
    m_plot->setCurve(costs ? *costs : c.shiftCosts, ranks, drawn ? glyph.chosen.shift : -1, shown);
    showShift(shown);
}

void LettersWidget::showShift(int shift)
{
    const int letter = currentLetter();
    const int g = m_project && letter >= 0 ? m_project->glyphIndexOf(letter) : -1;
    const int row = m_candidates->currentRow();
    if (g < 0 || row < 0 || row >= m_project->glyphs()[g].candidates.size())
        return;
    const model::WarpedGlyph &glyph = m_project->glyphs()[g];
    model::GlyphCandidate c = glyph.candidates[row];
    c.shift = shift;
    const bool same = c.sameGlyphAs(glyph.chosen) && shift == glyph.chosen.shift;
    m_useShift->setEnabled(!same && !c.shiftCosts.isEmpty());
    // The warp at this shift, live (one warp: a few milliseconds).
    QString error;
    const std::optional<stages::MatchSettings> settings = m_settings ? m_settings(&error) : std::nullopt;
    std::optional<model::WarpedGlyph> warped;
    if (same)
        warped = glyph;
    else if (settings)
        warped = stages::warpCandidate(m_project->data(), letter, c, m_glyphs, *settings, &error);
    m_shiftPreview->setPixmap(warped ? thumbnail(warped->outline).pixmap(kThumbnail, kThumbnail) : QPixmap());
    m_shiftPreview->setToolTip(warped ? tr("Shift %1: Δg %2  Δo %3  Δa %4  Δ %5")
                                            .arg(shift)
                                            .arg(costText(warped->chosen.costs.shape), costText(warped->chosen.costs.orientation),
                                                 costText(warped->chosen.costs.area), costText(warped->chosen.costs.total))
                                      : error);
}

bool LettersWidget::chooseCorrespondence(int row, int shift, QString *error)
{
    auto fail = [&](const QString &message) {
        if (error)
            *error = message;
        return false;
    };
    const int letter = currentLetter();
    const int g = m_project && letter >= 0 ? m_project->glyphIndexOf(letter) : -1;
    if (g < 0 || !m_undoStack)
        return fail(QString());
    const model::WarpedGlyph &current = m_project->glyphs()[g];
    const int shifts = current.candidates.value(row).shiftCosts.isEmpty() ? current.sampleCount
                                                                          : int(current.candidates.value(row).shiftCosts.size());
    if (row < 0 || row >= current.candidates.size() || shift < 0 || shift >= shifts)
        return fail(QString());
    model::GlyphCandidate candidate = current.candidates[row];
    candidate.shift = shift;
    if (candidate.sameGlyphAs(current.chosen) && shift == current.chosen.shift && !current.handEdited)
        return fail(QString());
    QString message;
    const std::optional<stages::MatchSettings> settings = m_settings ? m_settings(&message) : std::nullopt;
    if (!settings)
        return fail(message);
    const std::optional<model::WarpedGlyph> warped =
        stages::warpCandidate(m_project->data(), letter, candidate, m_glyphs, *settings, &message);
    if (!warped)
        return fail(message);
    model::WarpedGlyph next = *warped;
    next.candidates = current.candidates; // the browser keeps every candidate
    next.locked = true;                   // the designer's pick: later runs keep it (issue 18)
    m_undoStack->push(new commands::ChooseCandidateCommand(m_project, g, next));
    return true;
}

bool LettersWidget::chooseCandidate(int row, QString *error)
{
    // The candidate at the correspondence matching found cheapest for it.
    const int letter = currentLetter();
    const int g = m_project && letter >= 0 ? m_project->glyphIndexOf(letter) : -1;
    if (g < 0 || row < 0 || row >= m_project->glyphs()[g].candidates.size()) {
        if (error)
            *error = QString();
        return false;
    }
    return chooseCorrespondence(row, m_project->glyphs()[g].candidates[row].shift, error);
}

} // namespace callipack::app
