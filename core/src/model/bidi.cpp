// SPDX-License-Identifier: GPL-3.0-or-later
// Bidirectional text (issue 14): Unicode's bidi algorithm (UAX #9) for the letters of a text,
// which hold no explicit embeddings, so that a number or an English word in a Hebrew or Arabic
// line reads left to right inside its right-to-left line. Written here rather than taken from
// FriBidi or ICU: neither is among the project's libraries, Qt keeps its own resolver private
// (QTextEngine) and needs a GUI application for QTextLayout, and without explicit embeddings the
// rules are a few dozen lines (docs/placement.md, § Scripts).
#include <callipack/model/project.h>

#include <QChar>

#include <algorithm>
#include <vector>

namespace callipack::model {

namespace {

enum class Bidi { L, R, AL, EN, ES, ET, AN, CS, NSM, WS, ON };

Bidi classOf(const Letter &letter)
{
    if (letter.isShape())
        return Bidi::ON; // a symbol: it takes the direction around it
    switch (QChar::direction(letter.character)) {
    case QChar::DirL: return Bidi::L;
    case QChar::DirR: return Bidi::R;
    case QChar::DirAL: return Bidi::AL;
    case QChar::DirEN: return Bidi::EN;
    case QChar::DirES: return Bidi::ES;
    case QChar::DirET: return Bidi::ET;
    case QChar::DirAN: return Bidi::AN;
    case QChar::DirCS: return Bidi::CS;
    case QChar::DirNSM: return Bidi::NSM;
    case QChar::DirWS:
    case QChar::DirS:
    case QChar::DirB: return Bidi::WS;
    case QChar::DirLRE:
    case QChar::DirLRO:
    case QChar::DirRLE:
    case QChar::DirRLO:
    case QChar::DirPDF:
    case QChar::DirLRI:
    case QChar::DirRLI:
    case QChar::DirFSI:
    case QChar::DirPDI:
    case QChar::DirBN:
    case QChar::DirON: return Bidi::ON;
    }
    return Bidi::ON;
}

bool neutral(Bidi t) { return t == Bidi::WS || t == Bidi::ON; }

/// The levels of one paragraph of classes (rules W1–W7, N1–N2, I1–I2 at embedding level e).
std::vector<int> resolve(std::vector<Bidi> t, int e)
{
    const size_t n = t.size();
    const Bidi sos = e % 2 ? Bidi::R : Bidi::L; // and eos: no embeddings, so both are e's
    // W1: a non-spacing mark takes the class of what it follows.
    for (size_t i = 0; i < n; ++i)
        if (t[i] == Bidi::NSM)
            t[i] = i == 0 ? sos : t[i - 1];
    // W2, W3: European numbers after Arabic letters are Arabic numbers; AL is R.
    Bidi strong = sos;
    for (size_t i = 0; i < n; ++i) {
        if (t[i] == Bidi::L || t[i] == Bidi::R || t[i] == Bidi::AL)
            strong = t[i];
        else if (t[i] == Bidi::EN && strong == Bidi::AL)
            t[i] = Bidi::AN;
    }
    for (Bidi &c : t)
        if (c == Bidi::AL)
            c = Bidi::R;
    // W4: one separator between two numbers of a kind joins them.
    for (size_t i = 1; i + 1 < n; ++i) {
        if (t[i] == Bidi::ES && t[i - 1] == Bidi::EN && t[i + 1] == Bidi::EN)
            t[i] = Bidi::EN;
        else if (t[i] == Bidi::CS && t[i - 1] == t[i + 1] && (t[i - 1] == Bidi::EN || t[i - 1] == Bidi::AN))
            t[i] = t[i - 1];
    }
    // W5: terminators (%, $, °) next to a European number are part of it.
    for (size_t i = 0; i < n; ++i) {
        if (t[i] != Bidi::ET)
            continue;
        size_t j = i;
        while (j < n && t[j] == Bidi::ET)
            ++j;
        const bool number = (i > 0 && t[i - 1] == Bidi::EN) || (j < n && t[j] == Bidi::EN);
        for (size_t k = i; k < j; ++k)
            t[k] = number ? Bidi::EN : Bidi::ON;
        i = j - 1;
    }
    // W6: other separators and terminators are neutral.
    for (Bidi &c : t)
        if (c == Bidi::ES || c == Bidi::ET || c == Bidi::CS)
            c = Bidi::ON;
    // W7: a European number in left-to-right text is left to right.
    strong = sos;
    for (size_t i = 0; i < n; ++i) {
        if (t[i] == Bidi::L || t[i] == Bidi::R)
            strong = t[i];
        else if (t[i] == Bidi::EN && strong == Bidi::L)
            t[i] = Bidi::L;
    }
    // N1, N2: neutrals between two runs of one direction take it (numbers count as R), the
    // others the paragraph's.
    auto direction = [](Bidi c) { return c == Bidi::L ? Bidi::L : Bidi::R; };
    for (size_t i = 0; i < n; ++i) {
        if (!neutral(t[i]))
            continue;
        size_t j = i;
        while (j < n && neutral(t[j]))
            ++j;
        const Bidi before = i == 0 ? sos : direction(t[i - 1]);
        const Bidi after = j == n ? sos : direction(t[j]);
        const Bidi taken = before == after ? before : sos;
        for (size_t k = i; k < j; ++k)
            t[k] = taken;
        i = j - 1;
    }
    // I1, I2.
    std::vector<int> level(n, e);
    for (size_t i = 0; i < n; ++i) {
        if (e % 2 == 0)
            level[i] = t[i] == Bidi::R ? e + 1 : (t[i] == Bidi::AN || t[i] == Bidi::EN) ? e + 2 : e;
        else
            level[i] = t[i] == Bidi::R ? e : e + 1;
    }
    return level;
}

/// Each line's letters, with a space between words (what the rules see), and their levels.
struct Paragraph {
    std::vector<int> letter; ///< per position: the letter, or -1 for a space between words
    std::vector<int> level;
};

std::vector<Paragraph> paragraphsOf(const QVector<Letter> &letters, bool rightToLeft)
{
    std::vector<Paragraph> out;
    std::vector<Bidi> classes;
    auto close = [&] {
        if (!out.empty())
            out.back().level = resolve(classes, rightToLeft ? 1 : 0);
        classes.clear();
    };
    for (int i = 0; i < letters.size(); ++i) {
        if (i == 0 || letters[i].line != letters[i - 1].line) {
            close();
            out.emplace_back();
        } else if (letters[i].word != letters[i - 1].word) {
            out.back().letter.push_back(-1);
            classes.push_back(Bidi::WS);
        }
        out.back().letter.push_back(i);
        classes.push_back(classOf(letters[i]));
    }
    close();
    return out;
}

} // namespace

bool readsRightToLeft(const QVector<Letter> &letters)
{
    int rtl = 0, ltr = 0;
    for (const Letter &l : letters) {
        if (l.isShape())
            continue;
        switch (QChar::direction(l.character)) {
        case QChar::DirR:
        case QChar::DirAL: ++rtl; break;
        case QChar::DirL: ++ltr; break;
        default: break;
        }
    }
    return rtl > ltr;
}

QVector<int> bidiLevels(const QVector<Letter> &letters, bool rightToLeft)
{
    QVector<int> levels(letters.size(), rightToLeft ? 1 : 0);
    for (const Paragraph &p : paragraphsOf(letters, rightToLeft))
        for (size_t k = 0; k < p.letter.size(); ++k)
            if (p.letter[k] >= 0)
                levels[p.letter[k]] = p.level[k];
    return levels;
}

QVector<int> visualRanks(const QVector<Letter> &letters, bool rightToLeft)
{
    QVector<int> ranks(letters.size(), 0);
    for (const Paragraph &p : paragraphsOf(letters, rightToLeft)) {
        // L2: from the highest level down to the lowest odd one, reverse every run at that level
        // or higher.
        std::vector<int> order = p.letter;
        const int highest = p.level.empty() ? 0 : *std::max_element(p.level.begin(), p.level.end());
        int lowestOdd = highest + 1;
        for (const int l : p.level)
            if (l % 2)
                lowestOdd = std::min(lowestOdd, l);
        std::vector<int> level = p.level;
        for (int at = highest; at >= lowestOdd; --at)
            for (size_t i = 0; i < order.size(); ++i) {
                if (level[i] < at)
                    continue;
                size_t j = i;
                while (j < order.size() && level[j] >= at)
                    ++j;
                std::reverse(order.begin() + std::ptrdiff_t(i), order.begin() + std::ptrdiff_t(j));
                std::reverse(level.begin() + std::ptrdiff_t(i), level.begin() + std::ptrdiff_t(j));
                i = j - 1;
            }
        int rank = 0;
        for (const int letter : order)
            if (letter >= 0)
                ranks[letter] = rank++;
    }
    return ranks;
}

} // namespace callipack::model
