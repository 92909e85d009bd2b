// SPDX-License-Identifier: GPL-3.0-or-later
// What a word asks of its letters when they are matched (matching_internal.h): one case per word
// or for the whole text (issue 14, the case policies), punctuation at the size of the text, and
// glyphs moved onto their neighbours' baselines.
#include "matching_internal.h"

#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/geometry/topology.h>
#include <callipack/stages/baseline_alignment.h>

#include <QMap>
#include <QSet>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

namespace callipack::stages::matching {

using namespace callipack::model;

namespace {

/// 0 for a caseless glyph (a digit, a mark, a CJK character), 1 lower case, 2 upper case.
int letterCase(char32_t glyph)
{
    if (QChar::toLower(glyph) == QChar::toUpper(glyph))
        return 0;
    return glyph == QChar::toUpper(glyph) ? 2 : 1;
}

/// Where a drawn glyph's baseline is: the unwarped glyph's baseline at the same share of its
/// height (exact for an upright copy, an estimate for a warped one). nullopt for a shape letter
/// or a glyph the typefaces no longer have.
std::optional<double> drawnBaseline(const ProjectData &project, const WarpedGlyph &g,
                                    const geometry::GlyphProvider &glyphs)
{
    if (g.letter < 0 || g.letter >= project.letters.size() || project.letters[g.letter].isShape()
        || g.chosen.fontFamily.isEmpty())
        return std::nullopt;
    const std::optional<geometry::GlyphOutline> outline =
        glyphs.outline(g.chosen.fontFamily, geometry::glyphTextOf(project.letters, g.letter, g.chosen.glyph, project.textFlow));
    if (!outline)
        return std::nullopt;
    const QRectF em = outline->path.boundingRect(), drawn = g.outline.boundingRect();
    if (!(em.height() > 0.0) || !(drawn.height() > 0.0))
        return std::nullopt;
    // Em units run down from the baseline at y = 0 (a descender is below it).
    return drawn.top() + drawn.height() * (0.0 - em.top()) / em.height();
}


} // namespace

void keepOneCasePerWord(const ProjectData &project, const QVector<int> &wanted,
                        std::vector<std::vector<const Job *>> &ranked,
                        const QHash<int, GlyphCandidate> &keptCandidates, bool wholeText)
{
    struct Vote {
        int cased = 0;                    // letters being matched that have a cased candidate
        std::array<int, 3> able{};        // … that have one of that case
        std::array<double, 3> sum{};      // summed best cost of that case
        std::array<int, 3> kept{};        // glyphs of the word not matched now, by case
        int typedLower = 0, typedUpper = 0; // the word's letters as typed
        bool title = false;               // typed as a name: a capital, then lower case only
        int ableTyped = 0;                // letters being matched with a candidate of their typed case
        double sumTyped = 0.0;            // … their summed best cost
        int keptTyped = 0, keptCased = 0; // kept glyphs in their typed case, and kept cased glyphs
        /// Typed in capitals ("GI", "NASA"): an acronym, which stays in capitals.
        bool acronym() const { return typedUpper >= 2 && typedLower == 0; }
    };
    QMap<int, Vote> votes;
    for (int w = 0; w < wanted.size(); ++w) {
        Vote &v = votes[project.letters[wanted[w]].word];
        // A locked letter (issue 18) keeps its case: it counts as a glyph kept, not a vote.
        if (const auto kept = keptCandidates.constFind(wanted[w]); kept != keptCandidates.cend()) {
            ++v.kept[size_t(letterCase(kept->glyph))];
            continue;
        }
        std::array<double, 3> best{0.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
        for (const Job *job : ranked[size_t(w)]) {
            const int c = letterCase(job->candidate.glyph);
            if (c > 0)
                best[size_t(c)] = std::min(best[size_t(c)], job->candidate.costs.total + job->rank);
        }
        if (std::isfinite(best[1]) || std::isfinite(best[2]))
            ++v.cased;
        for (size_t c = 1; c <= 2; ++c)
            if (std::isfinite(best[c])) {
                ++v.able[c];
                v.sum[c] += best[c];
            }
        const int typed = letterCase(project.letters[wanted[w]].character);
        if (typed > 0 && std::isfinite(best[size_t(typed)])) {
            ++v.ableTyped;
            v.sumTyped += best[size_t(typed)];
        }
    }
    for (auto it = votes.begin(); it != votes.end(); ++it) {
        int cased = 0;
        bool capitalFirst = false, lowerAfter = true;
        for (const Letter &l : project.letters)
            if (l.word == it.key() && !l.isShape()) {
                const int typed = letterCase(l.character);
                it->typedLower += typed == 1 ? 1 : 0;
                it->typedUpper += typed == 2 ? 1 : 0;
                if (typed > 0) {
                    if (cased == 0)
                        capitalFirst = typed == 2;
                    else
                        lowerAfter = lowerAfter && typed == 1;
                    ++cased;
                }
            }
        it->title = cased >= 2 && capitalFirst && lowerAfter;
    }
    for (const WarpedGlyph &g : project.glyphs)
        if (g.letter >= 0 && g.letter < project.letters.size() && !wanted.contains(g.letter)) {
            auto it = votes.find(project.letters[g.letter].word);
            if (it == votes.end())
                continue;
            const int drawn = letterCase(g.chosen.glyph);
            ++it->kept[size_t(drawn)];
            if (drawn > 0) {
                ++it->keptCased;
                it->keptTyped += drawn == letterCase(project.letters[g.letter].character) ? 1 : 0;
            }
        }
    QMap<int, int> keep; // per word: the case kept, 0 for no restriction
    for (auto it = votes.cbegin(); it != votes.cend(); ++it) {
        const Vote &v = it.value();
        int c = 0;
        for (int k = 1; k <= 2; ++k) {
            if (v.cased == 0 || v.able[size_t(k)] < v.cased)
                continue; // a letter of the word has no glyph of this case
            if (c == 0)
                c = k;
            else if (v.kept[size_t(k)] != v.kept[size_t(c)] ? v.kept[size_t(k)] > v.kept[size_t(c)]
                                                             : v.sum[size_t(k)] < v.sum[size_t(c)])
                c = k;
        }
        // A word typed in capitals ("GI", "NASA") is an acronym: it stays in capitals.
        if (v.acronym() && v.cased > 0 && v.able[2] == v.cased)
            c = 2;
        // A word typed as a name ("Mona", "Vinci") keeps its capital: it is set as typed or in
        // capitals, whichever costs less (or whichever its glyphs kept from before are in), never
        // all in lower case ("da VINCI code" for "Da Vinci Code").
        if (v.title && v.cased > 0) {
            const bool typedOk = v.ableTyped == v.cased, upperOk = v.able[2] == v.cased;
            const bool keptTyped = v.keptCased > 0 && v.keptTyped == v.keptCased;
            const bool keptUpper = v.keptCased > 0 && v.kept[2] == v.keptCased;
            if (typedOk && (!upperOk || (keptTyped && !keptUpper)
                            || (keptTyped == keptUpper && v.sumTyped <= v.sum[2])))
                c = 3;
            else if (upperOk)
                c = 2;
        }
        keep.insert(it.key(), c);
    }
    // The per-text policy: the words' own forms together, or capitals throughout.
    int casedWords = 0;
    for (const Vote &v : votes)
        casedWords += v.cased > 0 || v.keptCased > 0 ? 1 : 0;
    if (wholeText && casedWords > 1) {
        bool ownOk = true, upperOk = true;
        double ownSum = 0.0, upperSum = 0.0;
        int ownKept = 0, upperKept = 0;
        QMap<int, int> own; // per word: its own form (1 lower, 2 capitals, 3 as typed)
        for (auto it = votes.cbegin(); it != votes.cend(); ++it) {
            const Vote &v = it.value();
            const int form = v.acronym() ? 2 : v.title ? 3 : 1;
            own.insert(it.key(), form);
            upperKept += v.kept[2];
            ownKept += form == 3 ? v.keptTyped : v.kept[size_t(form)];
            if (v.cased == 0)
                continue;
            upperOk = upperOk && v.able[2] == v.cased;
            upperSum += v.sum[2];
            const bool able = form == 3 ? v.ableTyped == v.cased : v.able[size_t(form)] == v.cased;
            ownOk = ownOk && able;
            ownSum += form == 3 ? v.sumTyped : v.sum[size_t(form)];
        }
        std::optional<bool> capitals;
        if (ownOk && upperOk)
            capitals = ownKept != upperKept ? upperKept > ownKept : upperSum < ownSum;
        else if (ownOk || upperOk)
            capitals = upperOk;
        if (capitals) // else no form suits every word: each word as per word
            for (auto it = keep.begin(); it != keep.end(); ++it)
                it.value() = *capitals ? 2 : own.value(it.key());
    }
    for (int w = 0; w < wanted.size(); ++w) {
        int c = keep.value(project.letters[wanted[w]].word);
        if (c == 0)
            continue;
        if (c == 3) // as typed
            c = letterCase(project.letters[wanted[w]].character);
        if (c == 0)
            continue;
        std::vector<const Job *> kept;
        for (const Job *job : ranked[size_t(w)])
            if (letterCase(job->candidate.glyph) == 0 || letterCase(job->candidate.glyph) == c)
                kept.push_back(job);
        if (!kept.empty())
            ranked[size_t(w)] = std::move(kept);
    }
}

void alignToBaselines(const ProjectData &project, const geometry::GlyphProvider &glyphs,
                      const QHash<int, QPainterPath> &subregions, QVector<WarpedGlyph> &matched, int threads)
{
    QMap<int, int> fresh; // letter → index in `matched`
    for (int m = 0; m < matched.size(); ++m)
        fresh.insert(matched[m].letter, m);
    QMap<int, const WarpedGlyph *> byLetter;
    for (const WarpedGlyph &g : project.glyphs)
        if (!fresh.contains(g.letter))
            byLetter.insert(g.letter, &g);
    for (const WarpedGlyph &g : matched)
        byLetter.insert(g.letter, &g);
    QVector<BaselineSlot> items;
    QVector<int> itemGlyph; // index in `matched`, or −1 for a glyph that holds still
    std::vector<std::pair<int, const WarpedGlyph *>> movable; // the slots that get a room, and their glyphs
    for (auto it = byLetter.cbegin(); it != byLetter.cend(); ++it) {
        const WarpedGlyph &g = **it;
        const std::optional<double> baseline = drawnBaseline(project, g, glyphs);
        if (!baseline)
            continue;
        BaselineSlot slot;
        slot.letter = g.letter;
        slot.line = project.letters[g.letter].line;
        slot.word = project.letters[g.letter].word;
        slot.box = g.outline.boundingRect();
        slot.baseline = *baseline;
        const int m = fresh.value(g.letter, -1);
        if (m >= 0 && !g.chosen.torn && !g.handEdited && subregions.contains(g.letter))
            movable.push_back({int(items.size()), &g});
        items.append(slot);
        itemGlyph.append(m);
    }
    // The rooms (a raster of the subregion and the outline's points each) on every thread: each
    // glyph's outline and subregion are its own.
    std::vector<std::unique_ptr<BaselineRoom>> rooms(movable.size());
    parallelFor(movable.size(), threads, [&](size_t k, int) {
        const WarpedGlyph &g = *movable[k].second;
        rooms[k] = std::make_unique<BaselineRoom>(g.outline, items[movable[k].first].baseline, subregions.value(g.letter));
    });
    for (size_t k = 0; k < movable.size(); ++k)
        items[movable[k].first].room = rooms[k].get();
    const QVector<BaselineMove> moves = alignBaselines(items, threads);
    for (int i = 0; i < items.size(); ++i) {
        if (itemGlyph[i] < 0 || moves[i].transform.isIdentity())
            continue;
        WarpedGlyph &g = matched[itemGlyph[i]];
        // The move keeps the drawing; cut at the subregion as every glyph is, it must lose
        // nothing visible (the raster's rounding at most) and keep its pieces and holes, or the
        // glyph stays where it was.
        const QPainterPath moved = moves[i].transform.map(g.outline);
        const QPainterPath cut = cutOutline(geometry::flattenPath(moved, 0.25), subregions.value(g.letter));
        const double before = geometry::filledArea(moved), after = geometry::filledArea(cut);
        if (before > 0.0 && after >= 0.995 * before && geometry::pathTopology(cut) == geometry::pathTopology(g.outline))
            g.outline = cut;
    }
}

bool isPunctuation(const model::Letter &letter)
{
    if (letter.isShape() || !letter.marks.isEmpty())
        return false;
    switch (QChar::category(letter.character)) {
    case QChar::Punctuation_Connector:
    case QChar::Punctuation_Dash:
    case QChar::Punctuation_Open:
    case QChar::Punctuation_Close:
    case QChar::Punctuation_InitialQuote:
    case QChar::Punctuation_FinalQuote:
    case QChar::Punctuation_Other:
        return true;
    default:
        return false;
    }
}

int punctuationAtTextSize(const ProjectData &project, const geometry::GlyphProvider &glyphs,
                          const QHash<int, QPainterPath> &subregions, QVector<WarpedGlyph> &matched)
{
    // Most matchings have no punctuation to set: nothing to measure then.
    if (std::none_of(matched.cbegin(), matched.cend(),
                     [&](const WarpedGlyph &g) { return isPunctuation(project.letters[g.letter]); }))
        return 0;
    // What the line's letters are drawn at: per glyph, its drawn height over its unwarped
    // height (pixels per em) and its baseline.
    QMap<int, const WarpedGlyph *> byLetter;
    QSet<int> fresh;
    for (const WarpedGlyph &g : matched)
        fresh.insert(g.letter);
    for (const WarpedGlyph &g : project.glyphs)
        if (!fresh.contains(g.letter))
            byLetter.insert(g.letter, &g);
    for (const WarpedGlyph &g : matched)
        byLetter.insert(g.letter, &g);
    struct Size {
        double perEm = 0.0, baseline = 0.0;
    };
    QMap<int, Size> sizes; // letters, not punctuation, with a glyph drawn whole
    for (auto it = byLetter.cbegin(); it != byLetter.cend(); ++it) {
        const WarpedGlyph &g = **it;
        if (g.chosen.torn || isPunctuation(project.letters[g.letter]))
            continue;
        const std::optional<double> baseline = drawnBaseline(project, g, glyphs);
        const std::optional<geometry::GlyphOutline> em =
            glyphs.outline(g.chosen.fontFamily, geometry::glyphTextOf(project.letters, g.letter, g.chosen.glyph, project.textFlow));
        if (!baseline || !em || !(em->path.boundingRect().height() > 0.0))
            continue;
        sizes.insert(g.letter, {g.outline.boundingRect().height() / em->path.boundingRect().height(), *baseline});
    }
    const bool rows = project.textFlow == TextFlow::Rows;
    int changed = 0;
    for (WarpedGlyph &g : matched) {
        const model::Letter &letter = project.letters[g.letter];
        if (!isPunctuation(letter) || g.handEdited || !subregions.contains(g.letter))
            continue;
        // The nearest letters of its line, two each side at most, in text order.
        std::vector<double> perEm;
        std::vector<double> baselines; // of the letters just before and after it
        for (int step : {-1, 1}) {
            int found = 0;
            for (int i = g.letter + step; i >= 0 && i < project.letters.size() && found < 2; i += step) {
                if (project.letters[i].line != letter.line)
                    break;
                const auto size = sizes.constFind(i);
                if (size == sizes.cend())
                    continue;
                perEm.push_back(size->perEm);
                if (found == 0)
                    baselines.push_back(size->baseline);
                ++found;
            }
        }
        if (perEm.empty())
            continue; // no letter beside it to take the size from
        std::sort(perEm.begin(), perEm.end());
        const double scale = perEm[perEm.size() / 2];
        const std::optional<geometry::GlyphOutline> em =
            glyphs.outline(g.chosen.fontFamily, geometry::glyphTextOf(project.letters, g.letter, g.chosen.glyph, project.textFlow));
        if (!em || em->path.isEmpty() || !(scale > 0.0) || !std::isfinite(scale))
            continue;
        const QPainterPath subregion = subregions.value(g.letter);
        const QRectF region = subregion.boundingRect();
        QPainterPath sized = em->path * QTransform::fromScale(scale, scale);
        const QRectF box = sized.boundingRect();
        const QRectF drawn = g.outline.boundingRect();
        // Only where the warp made it larger than the text is: a stop filling a letter's place.
        if (!(box.height() < 0.9 * drawn.height()) && !(box.width() < 0.9 * drawn.width()))
            continue;
        // In rows on the baseline of the letters beside it, else (columns, or no baseline)
        // centred in its subregion; across, centred.
        double baseline = region.center().y() - box.center().y();
        if (rows && !baselines.empty())
            baseline = std::accumulate(baselines.begin(), baselines.end(), 0.0) / double(baselines.size());
        sized.translate(region.center().x() - box.center().x(), baseline);
        const BaselineRoom room(sized, baseline, subregion);
        QTransform moved;
        double fit = room.fitAt(baseline, 0.5, &moved);
        // Where it does not fit on that baseline, the nearest one up or down where it does.
        for (int k = 1; !(fit > 0.0) && k <= 16; ++k)
            for (const double y : {baseline + k * room.reach() / 16.0, baseline - k * room.reach() / 16.0})
                if (!(fit > 0.0))
                    fit = room.fitAt(y, 0.5, &moved);
        if (!(fit > 0.0))
            continue;
        const QPainterPath placed = moved.map(sized);
        const QPainterPath cut = cutOutline(geometry::flattenPath(placed, 0.25), subregion);
        const double before = geometry::filledArea(placed), after = geometry::filledArea(cut);
        if (!(before > 0.0) || after < 0.995 * before || geometry::pathTopology(cut) != geometry::glyphTopology(em->path))
            continue;
        g.outline = cut;
        g.chosen.torn = false;
        ++changed;
    }
    return changed;
}

} // namespace callipack::stages::matching
