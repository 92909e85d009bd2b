// SPDX-License-Identifier: GPL-3.0-or-later
// A project's text (issue 14; project.h): its letters as grapheme clusters with their words and
// lines, the problems a text can have, Arabic joining, and a new text matched word by word onto
// the letters of the old one so what the designer made of unchanged words is kept.
#include <callipack/model/project.h>

#include <QTextBoundaryFinder>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace callipack::model {

namespace {

bool isLineBreak(char32_t c)
{
    return c == U'\n' || c == U'\r' || c == U'\u2028' || c == U'\u2029' || c == U'\v' || c == U'\f';
}

/// The grapheme clusters of an NFC text, as strings; white space clusters included.
QStringList clustersOf(const QString &nfc)
{
    QStringList out;
    QTextBoundaryFinder finder(QTextBoundaryFinder::Grapheme, nfc);
    qsizetype start = 0;
    for (qsizetype end = finder.toNextBoundary(); end != -1; end = finder.toNextBoundary()) {
        if (end > start)
            out.append(nfc.mid(start, end - start));
        start = end;
    }
    return out;
}

} // namespace

QString textProblem(const QString &text)
{
    if (!QStringView(text).isValidUtf16())
        return QStringLiteral("the text holds an unpaired surrogate (it is not valid UTF-16)");
    const QString nfc = text.normalized(QString::NormalizationForm_C);
    int letters = 0;
    for (const QString &cluster : clustersOf(nfc)) {
        const QVector<char32_t> cps = codePointsOf(cluster);
        if (cps.size() == 1 && (isLineBreak(cps[0]) || QChar::isSpace(cps[0])))
            continue;
        if (cluster == QLatin1String("\r\n"))
            continue;
        for (const char32_t c : cps)
            if (QChar::category(c) == QChar::Other_Control && c != U'\t' && !isLineBreak(c))
                return QStringLiteral("the text holds the control character U+%1")
                    .arg(QString::number(uint(c), 16).toUpper().rightJustified(4, QLatin1Char('0')));
        if (cps.size() > 16)
            return QStringLiteral("the letter '%1' is made of %2 code points (at most 16 make one letter)")
                .arg(cluster)
                .arg(cps.size());
        if (++letters > kMaxTextLetters)
            return QStringLiteral("the text has more than %1 letters").arg(kMaxTextLetters);
    }
    if (letters == 0)
        return QStringLiteral("the text has no letters (only spaces or line breaks)");
    return {};
}

QVector<Letter> lettersForText(const QString &text)
{
    QVector<Letter> letters;
    const QString nfc = text.normalized(QString::NormalizationForm_C);
    int word = 0, line = 0;
    bool wordBreak = false, lineBreak = false;
    double x = 60.0, y = 100.0;
    for (const QString &cluster : clustersOf(nfc)) {
        const QVector<char32_t> cps = codePointsOf(cluster);
        if (cps.isEmpty())
            continue;
        if (cluster == QLatin1String("\r\n") || (cps.size() == 1 && isLineBreak(cps[0]))) {
            lineBreak = true;
            continue;
        }
        if (cps.size() == 1 && QChar::isSpace(cps[0])) {
            wordBreak = true;
            continue;
        }
        if (QChar::category(cps[0]) == QChar::Other_Control)
            continue;
        if (!letters.isEmpty() && (wordBreak || lineBreak)) {
            ++word;
            if (lineBreak) {
                ++line;
                x = 60.0;
                y += 120.0;
            } else {
                x += 60.0;
            }
        }
        wordBreak = lineBreak = false;
        // A first layout before automatic placement: the text as it reads, one em apart.
        Letter l;
        l.character = cps[0];
        l.marks = cluster.mid(QString::fromUcs4(&cps[0], 1).size());
        l.word = word;
        l.line = line;
        l.seed.position = QPointF(x, y);
        x += 80.0;
        letters.append(l);
    }
    return letters;
}

void renumberText(QVector<Letter> &letters)
{
    // Letter i + 1 still holds its indices as given when letter i is renumbered: a change
    // between them, of any size or sign, is one step.
    int word = 0, line = 0;
    for (int i = 0; i < letters.size(); ++i) {
        const bool newLine = i + 1 < letters.size() && letters[i + 1].line != letters[i].line;
        const bool newWord = newLine || (i + 1 < letters.size() && letters[i + 1].word != letters[i].word);
        letters[i].word = word;
        letters[i].line = line;
        word += newWord ? 1 : 0;
        line += newLine ? 1 : 0;
    }
}

namespace {

/// Longest common subsequence of two sequences: the pairs (i, j) matched, in order.
template<typename Same>
std::vector<std::pair<int, int>> commonSubsequence(int n, int m, Same same)
{
    std::vector<std::vector<int>> lcs(size_t(n + 1), std::vector<int>(size_t(m + 1), 0));
    for (int i = n - 1; i >= 0; --i)
        for (int j = m - 1; j >= 0; --j)
            lcs[size_t(i)][size_t(j)] = same(i, j) ? lcs[size_t(i + 1)][size_t(j + 1)] + 1
                                                   : std::max(lcs[size_t(i + 1)][size_t(j)], lcs[size_t(i)][size_t(j + 1)]);
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0, j = 0; i < n && j < m;) {
        if (same(i, j) && lcs[size_t(i)][size_t(j)] == lcs[size_t(i + 1)][size_t(j + 1)] + 1)
            pairs.push_back({i++, j++});
        else if (lcs[size_t(i + 1)][size_t(j)] >= lcs[size_t(i)][size_t(j + 1)])
            ++i;
        else
            ++j;
    }
    return pairs;
}

} // namespace

namespace {

bool joinsOnItsEnd(QChar::JoiningType t) // the side towards the next letter
{
    return t == QChar::Joining_Dual || t == QChar::Joining_Left || t == QChar::Joining_Causing;
}

bool joinsOnItsStart(QChar::JoiningType t) // the side towards the previous letter
{
    return t == QChar::Joining_Dual || t == QChar::Joining_Right || t == QChar::Joining_Causing;
}

} // namespace

Joining joiningOf(char32_t character, char32_t before, char32_t after)
{
    const QChar::JoiningType self = QChar::joiningType(character);
    Joining j;
    j.before = before != 0 && joinsOnItsEnd(QChar::joiningType(before)) && joinsOnItsStart(self);
    j.after = after != 0 && joinsOnItsStart(QChar::joiningType(after)) && joinsOnItsEnd(self);
    return j;
}

Joining joiningOf(const QVector<Letter> &letters, int i)
{
    const auto neighbour = [&](int k) -> char32_t {
        if (k < 0 || k >= letters.size() || letters[k].word != letters[i].word || letters[k].isShape())
            return 0;
        return letters[k].character;
    };
    if (letters[i].isShape())
        return {};
    return joiningOf(letters[i].character, neighbour(i - 1), neighbour(i + 1));
}

namespace {

/// The new letters of a retext (those no old letter went to) placed near the kept letters
/// around them in text order, so that they show on the canvas at once, can be moved by hand
/// and grow in a subdivision, while the kept letters hold still (issue 14, item 8; Auto Place
/// still sets the whole text anew): between the nearest kept letters before and after one on
/// its line, by its share of the letters between them; else a step on from the nearer kept
/// letter (of its line first), a step being the kept letters' mean spacing along their lines;
/// each on the nearest inside pixel of the container (within 512 px), with its neighbour's
/// angle and scale. A text that keeps no letter keeps the places its letters came with.
void placeNewLetters(ProjectData &after, const QVector<int> &newIndex)
{
    const int m = int(after.letters.size());
    std::vector<char> kept(size_t(m), 0);
    for (const int j : newIndex)
        if (j >= 0 && j < m)
            kept[size_t(j)] = 1;
    if (std::none_of(kept.begin(), kept.end(), [](char k) { return k != 0; }))
        return;
    QPointF along(0.0, 0.0);
    double length = 0.0;
    int steps = 0;
    for (int j = 1; j < m; ++j)
        if (kept[size_t(j)] && kept[size_t(j - 1)] && after.letters[j].line == after.letters[j - 1].line) {
            const QPointF d = after.letters[j].seed.position - after.letters[j - 1].seed.position;
            along += d;
            length += std::hypot(d.x(), d.y());
            ++steps;
        }
    const double alongLength = std::hypot(along.x(), along.y());
    // No two kept neighbours on a line: a step of a twentieth of the drawing, rightwards.
    const QSize size = after.container.isNull() ? after.sourceImage.size() : after.container.size();
    const double step = steps > 0 ? length / steps : 0.05 * std::max(1, std::max(size.width(), size.height()));
    const QPointF direction = steps > 0 && alongLength > 1e-9 ? along / alongLength : QPointF(1.0, 0.0);
    for (int j = 0; j < m; ++j) {
        if (kept[size_t(j)])
            continue;
        int before = j - 1, next = j + 1;
        while (before >= 0 && !kept[size_t(before)])
            --before;
        while (next < m && !kept[size_t(next)])
            ++next;
        const int line = after.letters[j].line;
        const bool beforeOnLine = before >= 0 && after.letters[before].line == line;
        const bool nextOnLine = next < m && after.letters[next].line == line;
        const Seed *from = nullptr;
        QPointF at;
        if (beforeOnLine && nextOnLine) {
            const double t = double(j - before) / double(next - before);
            const QPointF a = after.letters[before].seed.position, b = after.letters[next].seed.position;
            at = a + t * (b - a);
            from = &after.letters[t <= 0.5 ? before : next].seed;
        } else if (beforeOnLine || (!nextOnLine && before >= 0)) {
            from = &after.letters[before].seed;
            at = from->position + double(j - before) * step * direction;
        } else if (next < m) {
            from = &after.letters[next].seed;
            at = from->position - double(next - j) * step * direction;
        }
        if (!from)
            continue;
        Seed &seed = after.letters[j].seed;
        seed.angle = from->angle;
        seed.scale = from->scale;
        // Within the drawing, then on the nearest inside pixel a few hundred pixels round (a
        // seed left outside is moved by the subdivision, with a note).
        if (!size.isEmpty())
            at = QPointF(std::clamp(at.x(), 0.0, size.width() - 1.0), std::clamp(at.y(), 0.0, size.height() - 1.0));
        seed.position = at;
        if (!after.container.isNull())
            if (const std::optional<QPointF> inside = nearestInsidePoint(after.container, at, 512))
                seed.position = *inside;
    }
}

} // namespace

ProjectData retext(const ProjectData &before, const QVector<Letter> &letters)
{
    const QVector<Letter> &old = before.letters;
    const int n = int(old.size()), m = int(letters.size());
    auto same = [&](int i, int j) {
        const Letter &a = old[i], &b = letters[j];
        return a.character == b.character && a.marks == b.marks && joiningOf(old, i) == joiningOf(letters, j)
            && (!b.isShape() || (a.shape == b.shape && a.shapeName == b.shapeName));
    };
    // Words first: the unchanged words keep their letters; between two kept words, the letters
    // of the words that changed are matched letter by letter ("elephant" → "elephants").
    struct Span { int first, size; };
    auto spans = [](const QVector<Letter> &ls) {
        std::vector<Span> out;
        for (int i = 0; i < ls.size(); ++i)
            if (i == 0 || ls[i].word != ls[i - 1].word)
                out.push_back({i, 1});
            else
                ++out.back().size;
        return out;
    };
    const std::vector<Span> oldWords = spans(old), newWords = spans(letters);
    auto sameWord = [&](int a, int b) {
        if (oldWords[size_t(a)].size != newWords[size_t(b)].size)
            return false;
        for (int k = 0; k < oldWords[size_t(a)].size; ++k)
            if (!same(oldWords[size_t(a)].first + k, newWords[size_t(b)].first + k))
                return false;
        return true;
    };
    QVector<int> newIndex(n, -1);
    int oldFrom = 0, newFrom = 0;
    // A changed stretch keeps its common letters only when they are most of it (an edited
    // word, not another word that shares an "e").
    auto matchGap = [&](int oldTo, int newTo) {
        const auto pairs = commonSubsequence(oldTo - oldFrom, newTo - newFrom,
                                             [&](int i, int j) { return same(oldFrom + i, newFrom + j); });
        if (2 * int(pairs.size()) < std::max(oldTo - oldFrom, newTo - newFrom))
            return;
        for (const auto &[i, j] : pairs)
            newIndex[oldFrom + i] = newFrom + j;
    };
    for (const auto &[a, b] : commonSubsequence(int(oldWords.size()), int(newWords.size()), sameWord)) {
        matchGap(oldWords[size_t(a)].first, newWords[size_t(b)].first);
        for (int k = 0; k < oldWords[size_t(a)].size; ++k)
            newIndex[oldWords[size_t(a)].first + k] = newWords[size_t(b)].first + k;
        oldFrom = oldWords[size_t(a)].first + oldWords[size_t(a)].size;
        newFrom = newWords[size_t(b)].first + newWords[size_t(b)].size;
    }
    matchGap(n, m);

    ProjectData after = before;
    after.letters = letters;
    after.subregions.clear();
    after.glyphs.clear();
    for (int i = 0; i < n; ++i) {
        const int j = newIndex[i];
        if (j < 0)
            continue;
        Letter &l = after.letters[j];
        l.seed = old[i].seed;
        l.style = old[i].style;
        l.shape = old[i].shape;
        l.shapeName = old[i].shapeName;
    }
    placeNewLetters(after, newIndex);
    for (const Subregion &s : before.subregions)
        if (s.letter >= 0 && s.letter < n && newIndex[s.letter] >= 0)
            after.subregions.append(Subregion{newIndex[s.letter], s.path});
    for (const WarpedGlyph &g : before.glyphs)
        if (g.letter >= 0 && g.letter < n && newIndex[g.letter] >= 0) {
            WarpedGlyph kept = g;
            kept.letter = newIndex[g.letter];
            after.glyphs.append(kept);
        }
    return after;
}

int wordCount(const QVector<Letter> &letters)
{
    return letters.isEmpty() ? 0 : letters.last().word + 1;
}

int lineCount(const QVector<Letter> &letters)
{
    return letters.isEmpty() ? 0 : letters.last().line + 1;
}

} // namespace callipack::model
