// SPDX-License-Identifier: GPL-3.0-or-later
// Setting a text in a shaped column (issue 14; the paper's future work 1, §6, taken to texts).
//
// For each count L of lines the shape's height is cut into L bands of one height (one type
// size). Each band crosses the shape in runs: columns where the band is mostly inside. The runs,
// band by band from the top and left to right within a band, are the text's line pieces; a
// dynamic programme gives each run a consecutive stretch of letters (possibly none) so that the
// letters' natural widths at the band's height, with a gap between words, fill the run's length
// (cost: squeeze or stretch per letter, a run left empty, a word broken across a gap or a line,
// a line that ends where the line above it begins and so reads as its start).
// Forced line breaks of the text start a new band. The cheapest line counts are returned, their
// sites along the middle of each run.
//
// One line need not span the shape's whole height: a word along a horse's body would otherwise be
// measured against the band from the ears to the belly, whose runs are only the body's columns,
// and lose to two ragged lines ("hor" over "se", read as "sheor"). So a single line also tries
// shorter bands (kBlockHeights of the height, every kBlockStep down the shape), each paying for
// the inside pixels it leaves out (kUncoveredCost per letter's area at the band's height); the
// cheapest is that line count's setting. Beyond the paper; measured in docs/placement.md
// ("One line along the body").
#include "text_lines.h"

#include "two_threads.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>

namespace callipack::subdivide {
namespace {

constexpr double kRunFill = 0.5;           // a column is in a run when the band is this full there
constexpr double kMinRun = 0.3;            // runs shorter than this many band heights are skipped
constexpr double kLetterSpacing = 0.08;    // em added to each letter's box width
constexpr double kEmptyCost = 3.0;         // per natural letter width of a run left empty
constexpr double kSplitWordSameLine = 1.0; // a word continued across a gap of its line
constexpr double kSplitGap = 3.0;          // … and per letter width of the gap it crosses
                                           // (1 until 2026-12-25: docs/placement.md, "Words kept together")
constexpr double kSplitWordNewLine = 8.0;  // a word of a text broken at the end of a line
constexpr double kSplitOnlyWord = 2.0;     // … of a one-word text (its only way onto lines)
constexpr double kUnevenLines = 0.3;       // per letter, × squared log of the line-fill spread
constexpr double kLevel = 1.0;             // sites on the band's middle (1) or the run's (0)
constexpr double kSqueezeFloor = 0.5;      // letters squeezed below this share of their width …
constexpr double kDeepSqueeze = 4.0;       // … cost this much more per squared log below it
                                           // (docs/placement.md, "Narrow shapes")
constexpr double kStaircase = 10.0;        // a line that ends where the line above begins …
constexpr double kStairOverlap = 0.5;      // … overlapping it by less than this × the band height
constexpr int kMaxSkip = 8;                // empty runs at most between two used ones
constexpr double kBlockHeights[] = {0.85, 0.7, 0.55}; // a single line's shorter bands, × the height
constexpr double kBlockStep = 0.15;        // … tried every this × the height from the top
constexpr double kUncoveredCost = 1.0;     // per letter's area of inside pixels a band leaves out
constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// From this many letters the line counts are set on two threads (a 200-letter text's ~30
/// programmes are 16 % of its subdivision; for a word a thread costs more than it saves).
constexpr int kTwoThreadLetters = 40;

struct Run {
    int band = 0;
    int x0 = 0, x1 = 0;           // columns [x0, x1)
    std::vector<double> middle;   // per column: the mean row of its inside pixels in the band
    double length() const { return double(x1 - x0); }
};

std::vector<Run> runsOf(const cv::Mat1b &mask, int top, double bandHeight, int lines, bool rightToLeft)
{
    std::vector<Run> runs;
    for (int b = 0; b < lines; ++b) {
        const int y0 = top + int(std::lround(b * bandHeight));
        const int y1 = std::min(mask.rows, top + int(std::lround((b + 1) * bandHeight)));
        if (y1 <= y0)
            continue;
        std::vector<int> count(size_t(mask.cols), 0);
        std::vector<double> sumY(size_t(mask.cols), 0.0);
        for (int y = y0; y < y1; ++y) {
            const uchar *row = mask.ptr<uchar>(y);
            for (int x = 0; x < mask.cols; ++x)
                if (row[x]) {
                    ++count[size_t(x)];
                    sumY[size_t(x)] += y;
                }
        }
        std::vector<Run> band;
        const double full = kRunFill * (y1 - y0);
        for (int x = 0; x < mask.cols;) {
            if (count[size_t(x)] < full || count[size_t(x)] == 0) {
                ++x;
                continue;
            }
            Run r;
            r.band = b;
            r.x0 = x;
            while (x < mask.cols && count[size_t(x)] >= full && count[size_t(x)] > 0) {
                r.middle.push_back(sumY[size_t(x)] / count[size_t(x)]);
                ++x;
            }
            r.x1 = x;
            if (r.length() >= kMinRun * (y1 - y0))
                band.push_back(std::move(r));
        }
        if (rightToLeft)
            std::reverse(band.begin(), band.end());
        for (Run &r : band)
            runs.push_back(std::move(r));
    }
    return runs;
}

/// The nearest usable pixel to (x, y), searching outwards; (x, y) itself when it is usable.
cv::Point nearestUsable(const cv::Mat1b &mask, cv::Point p)
{
    p.x = std::clamp(p.x, 0, mask.cols - 1);
    p.y = std::clamp(p.y, 0, mask.rows - 1);
    if (mask(p))
        return p;
    for (int r = 1; r < std::max(mask.rows, mask.cols); ++r) {
        cv::Point best(-1, -1);
        double bestD = kInfinity;
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                if (std::max(std::abs(dx), std::abs(dy)) != r)
                    continue;
                const cv::Point q(p.x + dx, p.y + dy);
                if (q.x < 0 || q.y < 0 || q.x >= mask.cols || q.y >= mask.rows || !mask(q))
                    continue;
                const double d = std::hypot(dx, dy);
                if (d < bestD) {
                    bestD = d;
                    best = q;
                }
            }
        if (best.x >= 0)
            return best;
    }
    return p;
}

} // namespace

std::vector<TextSetting> setText(const cv::Mat1b &mask, const std::vector<double> &widths,
                                 const stages::TextLayout &text, const TextSettingOptions &options)
{
    const int n = int(widths.size());
    std::vector<TextSetting> out;
    if (n == 0 || mask.empty())
        return out;
    int top = mask.rows, bottom = -1;
    for (int y = 0; y < mask.rows; ++y)
        if (cv::countNonZero(mask.row(y)) > 0) {
            top = std::min(top, y);
            bottom = y;
        }
    if (bottom < top)
        return out;
    const double height = bottom - top + 1;

    // Prefix sums: em widths, word boundaries inside a stretch, forced line breaks.
    std::vector<double> width(size_t(n + 1), 0.0);
    std::vector<int> wordBreaks(size_t(n + 1), 0), lineBreaks(size_t(n + 1), 0);
    for (int i = 0; i < n; ++i) {
        width[size_t(i + 1)] = width[size_t(i)] + (std::max(0.05, widths[size_t(i)]) + kLetterSpacing) / options.letterHeight;
        const bool wordBreak = i > 0 && text.word(i) != text.word(i - 1);
        const bool lineBreak = i > 0 && text.line(i) != text.line(i - 1);
        wordBreaks[size_t(i + 1)] = wordBreaks[size_t(i)] + (wordBreak ? 1 : 0);
        lineBreaks[size_t(i + 1)] = lineBreaks[size_t(i)] + (lineBreak ? 1 : 0);
    }
    const int textLines = lineBreaks[size_t(n)] + 1;
    const bool oneWord = wordBreaks[size_t(n)] == 0;
    bool anyBreakable = false;
    for (int i = 1; i < n; ++i)
        anyBreakable = anyBreakable || (text.word(i) == text.word(i - 1) && text.mayBreakBefore(i));
    const double meanWidth = width[size_t(n)] / n; // in band heights

    // Inside pixels of the rows above a row, for what a shorter band leaves out.
    std::vector<double> rowsAbove(size_t(mask.rows + 1), 0.0);
    for (int y = 0; y < mask.rows; ++y)
        rowsAbove[size_t(y + 1)] = rowsAbove[size_t(y)] + cv::countNonZero(mask.row(y));

    // The setting of the text in `lines` bands over the rows [blockTop, blockEnd), if any.
    auto settingIn = [&](int lines, int blockTop, int blockEnd) -> std::optional<TextSetting> {
        const double bh = double(blockEnd - blockTop) / lines;
        if (bh < 2.0)
            return std::nullopt;
        const std::vector<Run> runs = runsOf(mask, blockTop, bh, lines, text.rightToLeft);
        const int R = int(runs.size());
        if (R == 0)
            return std::nullopt;
        const double uncovered = kUncoveredCost
            * (rowsAbove[size_t(blockTop)] + rowsAbove[size_t(mask.rows)] - rowsAbove[size_t(blockEnd)])
            / (meanWidth * bh * bh);
        std::vector<double> emptyPrefix(size_t(R + 1), 0.0);
        for (int r = 0; r < R; ++r)
            emptyPrefix[size_t(r + 1)] = emptyPrefix[size_t(r)] + kEmptyCost * runs[size_t(r)].length() / (meanWidth * bh);
        auto empty = [&](int from, int to) { return to > from ? emptyPrefix[size_t(to)] - emptyPrefix[size_t(from)] : 0.0; };
        // Letters [j, k) along run r: need in pixels, and its cost.
        auto need = [&](int j, int k) {
            return bh * ((width[size_t(k)] - width[size_t(j)])
                         + options.wordGap * (wordBreaks[size_t(k)] - wordBreaks[size_t(j + 1)]));
        };
        // … given `needed` = need(j, k).
        auto segment = [&](int r, int j, int k, double needed) {
            if (lineBreaks[size_t(k)] - lineBreaks[size_t(j + 1)] > 0)
                return kInfinity; // a forced line break inside one run
            const double ratio = runs[size_t(r)].length() / needed;
            const double l = std::log(ratio);
            // A letter cannot be squeezed, only made smaller: squeezed to a share s of its width
            // it is drawn at s of the band's height, and the band is the wrong size for it.
            const double deep = ratio < kSqueezeFloor ? std::log(kSqueezeFloor / ratio) : 0.0;
            return (k - j) * (l * l + kDeepSqueeze * deep * deep);
        };
        // A line wholly before the line above it in the reading direction — the giraffe's
        // "edom" along its neck ending where "fre" in the head begins — continues that line for
        // a reader, who reads "edomfre": a step from run `from` to a run of a later band that
        // ends before the first run of `from`'s band begins (overlapping it by less than
        // kStairOverlap band heights). Texts of more than one word only: a single word's pieces
        // are read top down ("G" in the giraffe's head, "IRA" and "FFE" below it), and there
        // the cost scrambled more words than it mended (docs/placement.md, "Staircases").
        std::vector<int> bandFirst(size_t(lines), -1);
        for (int r = R - 1; r >= 0; --r)
            bandFirst[size_t(runs[size_t(r)].band)] = r;
        auto staircase = [&](int from, int to) {
            const Run &above = runs[size_t(bandFirst[size_t(runs[size_t(from)].band)])], &next = runs[size_t(to)];
            if (oneWord || next.band == above.band)
                return 0.0;
            const double overlap = kStairOverlap * bh;
            const bool before = text.rightToLeft ? next.x0 >= above.x1 - overlap : next.x1 <= above.x0 + overlap;
            return before ? kStaircase : 0.0;
        };
        auto breakCost = [&](int j, int from, int to) {
            // Letter j - 1 is in run `from`, letter j in run `to`.
            const bool sameBand = runs[size_t(from)].band == runs[size_t(to)].band;
            if (text.line(j) != text.line(j - 1))
                return sameBand ? kInfinity : 0.0;
            if (text.word(j) != text.word(j - 1))
                return 0.0;
            // Where Unicode lets a line break inside a word (between CJK characters), it costs
            // what a break between words does; elsewhere in a text that has such places (before
            // 。 or 」, kinsoku) as much as breaking a word of a Latin text.
            if (text.mayBreakBefore(j))
                return 0.0;
            if (sameBand) {
                // A word continued across a gap of its line reads as one across a narrow gap,
                // as two pieces across a wide one ("FREEDO" along a giraffe's neck, its "M" in
                // the head).
                const Run &a = runs[size_t(from)], &b = runs[size_t(to)];
                const double gap = std::max(0, text.rightToLeft ? a.x0 - b.x1 : b.x0 - a.x1) / (meanWidth * bh);
                return kSplitWordSameLine + (oneWord ? 0.0 : kSplitGap * gap);
            }
            return oneWord && !anyBreakable ? kSplitOnlyWord : kSplitWordNewLine;
        };

        // F[r][k]: letters [0, k) set, letter k - 1 the last of run r.
        std::vector<std::vector<double>> F(size_t(R), std::vector<double>(size_t(n + 1), kInfinity));
        std::vector<std::vector<std::pair<int, int>>> from(size_t(R), std::vector<std::pair<int, int>>(size_t(n + 1), {-2, -1}));
        for (int r = 0; r < R; ++r) {
            const int most = std::max(1, int(std::ceil(3.0 * runs[size_t(r)].length() / (0.3 * meanWidth * bh))));
            for (int k = 1; k <= n; ++k) {
                if ((k & 63) == 0 && options.progress)
                    options.progress->checkCanceled();
                double best = kInfinity;
                std::pair<int, int> arg{-2, -1};
                // The run's first letter j from k − 1 down: once the letters [j, k) are squeezed
                // (need ≥ length) a smaller j only squeezes them more, and every other term is
                // ≥ 0, so no smaller j beats a best its segment alone exceeds (issue 16: a long
                // text tried every j up to ten times a run's letters). Ties go to the smallest
                // (j, p), as an ascending search finds them.
                for (int j = k - 1; j >= std::max(0, k - most); --j) {
                    const double needed = need(j, k);
                    const double seg = segment(r, j, k, needed);
                    if (!std::isfinite(seg)) {
                        if (lineBreaks[size_t(k)] - lineBreaks[size_t(j + 1)] > 0)
                            break; // a forced line break inside the run: so for every smaller j
                        continue;
                    }
                    if (seg > best && runs[size_t(r)].length() <= needed)
                        break;
                    if (j == 0) {
                        const double c = empty(0, r) + seg;
                        if (c < best || (c == best && j < arg.second)) {
                            best = c;
                            arg = {-1, 0};
                        }
                        continue;
                    }
                    for (int p = std::max(0, r - 1 - kMaxSkip); p < r; ++p) {
                        if (!std::isfinite(F[size_t(p)][size_t(j)]))
                            continue;
                        const double c = F[size_t(p)][size_t(j)] + empty(p + 1, r) + seg + breakCost(j, p, r) + staircase(p, r);
                        if (c < best || (c == best && j < arg.second)) {
                            best = c;
                            arg = {p, j};
                        }
                    }
                }
                F[size_t(r)][size_t(k)] = best;
                from[size_t(r)][size_t(k)] = arg;
            }
        }
        double best = kInfinity;
        int last = -1;
        for (int r = 0; r < R; ++r) {
            const double c = F[size_t(r)][size_t(n)] + empty(r + 1, R);
            if (c < best) {
                best = c;
                last = r;
            }
        }
        if (last < 0)
            return std::nullopt;

        // Back along the choices: each used run and its letters.
        std::vector<std::pair<int, std::pair<int, int>>> used; // run, [j, k)
        for (int r = last, k = n; r >= 0 && k > 0;) {
            const auto [p, j] = from[size_t(r)][size_t(k)];
            used.push_back({r, {j, k}});
            r = p;
            k = j;
        }
        std::reverse(used.begin(), used.end());
        // Lines filled unevenly (one squeezed, the next loose) read worse than even ones.
        std::vector<double> fills;
        for (const auto &[r, range] : used)
            fills.push_back(std::log(runs[size_t(r)].length() / need(range.first, range.second)));
        double mean = 0.0;
        for (const double f : fills)
            mean += f / fills.size();
        double spread = 0.0;
        for (const double f : fills)
            spread += (f - mean) * (f - mean) / fills.size();

        TextSetting setting;
        setting.lines = lines;
        setting.cost = (best + uncovered + kUnevenLines * n * spread) / n;
        setting.sites.resize(size_t(n));
        for (const auto &[r, range] : used) {
            const Run &run = runs[size_t(r)];
            const auto [j, k] = range;
            const double f = run.length() / need(j, k);
            // Along the run in the text's direction, or where a line mixes directions, left to
            // right in its visual order ("2007" in a Hebrew line).
            std::vector<int> along(size_t(k - j));
            std::iota(along.begin(), along.end(), j);
            const bool visual = !text.visual.isEmpty();
            if (visual)
                std::stable_sort(along.begin(), along.end(), [&](int a, int b) { return text.visual[a] < text.visual[b]; });
            double cursor = 0.0;
            for (size_t a = 0; a < along.size(); ++a) {
                const int i = along[a];
                if (a > 0 && text.word(i) != text.word(along[a - 1]))
                    cursor += f * options.wordGap * bh;
                const double w = f * bh * (width[size_t(i + 1)] - width[size_t(i)]);
                const double centre = cursor + 0.5 * w;
                cursor += w;
                const double x = text.rightToLeft && !visual ? run.x1 - centre : run.x0 + centre;
                // On the band's middle row, so a line's letters share one height (a reader
                // follows a level line; one that climbs reads as going back).
                const int column = std::clamp(int(x), run.x0, run.x1 - 1);
                const double y = blockTop + (run.band + 0.5) * bh;
                const double along = run.middle[size_t(column - run.x0)];
                setting.sites[size_t(i)] = nearestUsable(mask, cv::Point(column, int(std::lround(kLevel * y + (1.0 - kLevel) * along))));
            }
        }
        return setting;
    };

    const int most = std::min(n, std::max(textLines + 2, int(2.0 * std::sqrt(double(n))) + 2));
    int last = textLines - 1; // the line counts tried: textLines … last
    for (int lines = textLines; lines <= most && height / lines >= 2.0; ++lines)
        last = lines;
    // Each line count's setting on its own; a long text's on two threads (each count's
    // programme is independent of the others', and the results are kept in line-count order).
    std::vector<std::optional<TextSetting>> byLines(size_t(std::max(0, last - textLines + 1)));
    auto setLines = [&](int lines) {
        // The bands' rows [from, to): the whole height, and for one line shorter bands too.
        std::vector<std::pair<int, int>> blocks{{top, bottom + 1}};
        if (lines == 1)
            for (const double share : kBlockHeights)
                for (double from = top; from + share * height <= top + height + 0.5; from += kBlockStep * height)
                    blocks.push_back({int(std::lround(from)), std::min(bottom + 1, int(std::lround(from + share * height)))});
        std::optional<TextSetting> cheapest;
        for (const auto &[blockTop, blockEnd] : blocks) {
            std::optional<TextSetting> setting = settingIn(lines, blockTop, blockEnd);
            if (setting && (!cheapest || setting->cost < cheapest->cost))
                cheapest = std::move(setting);
        }
        byLines[size_t(lines - textLines)] = std::move(cheapest);
    };
    const int counts = int(byLines.size());
    alternateOverTwoThreads(counts, twoThreads(n >= kTwoThreadLetters), [&](int i, bool second) {
        setLines(textLines + i);
        if (!second && options.report)
            options.report(double(i + 1) / counts);
    });
    for (std::optional<TextSetting> &setting : byLines)
        if (setting)
            out.push_back(std::move(*setting));
    std::stable_sort(out.begin(), out.end(), [](const TextSetting &a, const TextSetting &b) { return a.cost < b.cost; });
    if (int(out.size()) > options.best)
        out.resize(size_t(options.best));
    return out;
}

} // namespace callipack::subdivide
