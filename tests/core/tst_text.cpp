// SPDX-License-Identifier: GPL-3.0-or-later
// The text model of issue 14: letters as grapheme clusters of the NFC text, each knowing its
// word and line; what a text may not hold.
#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/letter_shapes.h>
#include <callipack/model/project.h>
#include <callipack/stages/subdivider.h>

#include <QTest>

using namespace callipack::model;

class tst_Text : public QObject
{
    Q_OBJECT

private slots:
    void wordsAndLines();
    void textReadsBack_data();
    void textReadsBack();
    void normalisedToNfc();
    void clustersWithoutPrecomposedForm();
    void problems_data();
    void problems();
    void renumberMakesIndicesValid();
    void retextKeepsTheLettersThatStay();
    void retextKeepsOnlyTheSameGlyph();
    void retextPlacesNewLettersByTheirNeighbours();
    void bidiVisualOrder_data();
    void bidiVisualOrder();
    void mixedLinesGiveTheirVisualOrderToPlacement();
    void linesBreakInsideWordsWhereUnicodeAllows();
    void bracketsInRightToLeftRunsAreMirrored();
};

namespace {

QString letters(const QVector<Letter> &ls)
{
    QString out;
    for (const Letter &l : ls)
        out += codePointToString(l.character) + QString::number(l.word) + QString::number(l.line);
    return out;
}

} // namespace

void tst_Text::wordsAndLines()
{
    const QVector<Letter> ls = lettersForText(QStringLiteral("  ab c\n\nd-1 \r\n e"));
    // a b in word 0 line 0, c word 1 line 0, "d-1" word 2 line 1 (empty line counted once),
    // e word 3 line 2; digits and punctuation are letters.
    QCOMPARE(letters(ls), QStringLiteral("a00b00c10d21-21121e32"));
    QCOMPARE(wordCount(ls), 4);
    QCOMPARE(lineCount(ls), 3);
    QCOMPARE(wordCount({}), 0);
    // Seeds start laid out as the text reads: a line to the right, the next line below.
    QVERIFY(ls[1].seed.position.x() > ls[0].seed.position.x());
    QVERIFY(ls[3].seed.position.y() > ls[2].seed.position.y());
    QVERIFY(ls[3].seed.position.x() < ls[2].seed.position.x());
}

void tst_Text::textReadsBack_data()
{
    QTest::addColumn<QString>("typed");
    QTest::addColumn<QString>("text");
    QTest::newRow("one word") << QStringLiteral("elephant") << QStringLiteral("elephant");
    QTest::newRow("runs of spaces") << QStringLiteral(" like  a\tbird ") << QStringLiteral("like a bird");
    QTest::newRow("lines") << QStringLiteral("laugh\r\ncry\u2028now") << QStringLiteral("laugh\ncry\nnow");
    QTest::newRow("cjk") << QStringLiteral("鳥鳥鳥") << QStringLiteral("鳥鳥鳥");
    QTest::newRow("astral") << QStringLiteral("a\U0001D49C b") << QStringLiteral("a\U0001D49C b");
    QTest::newRow("combining marks") << QStringLiteral("Spin\u0308al Tap") << QStringLiteral("Spin\u0308al Tap");
    QTest::newRow("devanagari") << QStringLiteral("नमस्ते") << QStringLiteral("नमस्ते");
}

void tst_Text::textReadsBack()
{
    QFETCH(QString, typed);
    QFETCH(QString, text);
    ProjectData d;
    d.letters = lettersForText(typed);
    QCOMPARE(d.text(), text);
    QVERIFY(textProblem(typed).isEmpty());
}

void tst_Text::normalisedToNfc()
{
    // "é" typed as e + U+0301 is one letter, U+00E9; "Å" as A + ring, U+00C5.
    const QVector<Letter> ls = lettersForText(QStringLiteral("e\u0301A\u030A"));
    QCOMPARE(ls.size(), 2);
    QCOMPARE(ls[0].character, U'\u00E9');
    QCOMPARE(ls[1].character, U'\u00C5');
    QVERIFY(ls[0].marks.isEmpty() && ls[1].marks.isEmpty());
}

void tst_Text::clustersWithoutPrecomposedForm()
{
    // n + diaeresis has no precomposed character: one letter, 'n' with the mark after it; marks
    // in canonical order (NFC reorders U+0323 below before U+0307 above).
    const QVector<Letter> ls = lettersForText(QStringLiteral("in\u0308 q\u0307\u0323"));
    QCOMPARE(ls.size(), 3);
    QCOMPARE(ls[1].character, U'n');
    QCOMPARE(ls[1].marks, QStringLiteral("\u0308"));
    QCOMPARE(ls[2].character, U'q');
    QCOMPARE(ls[2].marks, QStringLiteral("\u0323\u0307"));
    QCOMPARE(ls[2].word, 1);
    QCOMPARE(letterText(ls[1]), QStringLiteral("n\u0308"));
    QVERIFY2(describeLetter(ls[1]).contains(QStringLiteral("U+006E U+0308")), qPrintable(describeLetter(ls[1])));
    // An Arabic word is one letter per code point (its contextual forms are the glyphs').
    QCOMPARE(lettersForText(QStringLiteral("سلام")).size(), 4);
}

void tst_Text::problems_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("problem");
    QTest::newRow("empty") << QString() << QStringLiteral("the text has no letters");
    QTest::newRow("only spaces") << QStringLiteral(" \t \n ") << QStringLiteral("the text has no letters");
    QTest::newRow("control") << QStringLiteral("ab\u0007c") << QStringLiteral("the text holds the control character U+0007");
    QTest::newRow("escape") << QStringLiteral("a\u001Bb") << QStringLiteral("the text holds the control character U+001B");
    QTest::newRow("unpaired surrogate") << (QStringLiteral("ab") + QChar(0xD800)) << QStringLiteral("unpaired surrogate");
    QTest::newRow("a cluster of 17 code points") << (QStringLiteral("q") + QString(16, QChar(0x0301)))
                                                 << QStringLiteral("is made of 17 code points");
    QTest::newRow("no precomposed form") << QStringLiteral("q\u0303") << QString();
    QTest::newRow("too long") << QString(kMaxTextLetters + 1, QLatin1Char('a'))
                              << QStringLiteral("the text has more than %1 letters").arg(kMaxTextLetters);
    QTest::newRow("fine") << QString(kMaxTextLetters, QLatin1Char('a')) << QString();
}

void tst_Text::problems()
{
    QFETCH(QString, text);
    QFETCH(QString, problem);
    const QString found = textProblem(text);
    if (problem.isEmpty())
        QVERIFY2(found.isEmpty(), qPrintable(found));
    else
        QVERIFY2(found.contains(problem), qPrintable(found));
}

void tst_Text::renumberMakesIndicesValid()
{
    QVector<Letter> ls = lettersForText(QStringLiteral("abc"));
    ls[0].word = 5;
    ls[1].word = 5;
    ls[2].word = 9; // a new word
    ls[2].line = 3; // on a new line
    renumberText(ls);
    QCOMPARE(letters(ls), QStringLiteral("a00b00c11"));
    // A new line always starts a new word.
    ls = lettersForText(QStringLiteral("ab"));
    ls[1].line = 1;
    renumberText(ls);
    QCOMPARE(letters(ls), QStringLiteral("a00b11"));
}

void tst_Text::retextKeepsTheLettersThatStay()
{
    // A placed and matched "cat dog": each letter's seed x is 10·index, each has a subregion
    // and a glyph named after it.
    ProjectData d;
    d.letters = lettersForText(QStringLiteral("cat dog"));
    for (int i = 0; i < d.letters.size(); ++i) {
        d.letters[i].seed.position = QPointF(10.0 * i, 5.0);
        QPainterPath p;
        p.addRect(QRectF(i, 0, 1, 1));
        d.subregions.append(Subregion{i, p});
        WarpedGlyph g;
        g.letter = i;
        g.outline = p;
        g.handEdited = i == 4;
        d.glyphs.append(g);
    }
    auto oldIndexOf = [](const ProjectData &p, int letter) {
        for (const WarpedGlyph &g : p.glyphs)
            if (g.letter == letter)
                return int(g.outline.boundingRect().x());
        return -1;
    };
    // A word added in front and a letter added to a word on a new line: "cat" keeps its
    // letters, "dog" → "dogs" keeps d, o (hand-edited) and g. (Words that change places are
    // new letters: the match keeps the order.)
    const ProjectData after = retext(d, lettersForText(QStringLiteral("a cat\ndogs")));
    QCOMPARE(after.text(), QStringLiteral("a cat\ndogs"));
    const QVector<int> expected{-1, 0, 1, 2, 3, 4, 5, -1};
    for (int j = 0; j < expected.size(); ++j) {
        QCOMPARE(oldIndexOf(after, j), expected[j]);
        if (expected[j] >= 0)
            QCOMPARE(after.letters[j].seed.position.x(), 10.0 * expected[j]);
    }
    QCOMPARE(after.letters[4].line, 1); // the kept letters take their new word and line
    QCOMPARE(after.letters[4].word, 2);
    QCOMPARE(after.subregions.size(), 6);
    for (const WarpedGlyph &g : after.glyphs)
        QCOMPARE(g.handEdited, g.letter == 5);
    // Nothing in common: nothing kept but the rest of the project.
    const ProjectData other = retext(d, lettersForText(QStringLiteral("xyz")));
    QVERIFY(other.glyphs.isEmpty() && other.subregions.isEmpty());
    QCOMPARE(other.typefaces, d.typefaces);
}

void tst_Text::retextKeepsOnlyTheSameGlyph()
{
    // A letter stays only as the same glyph: its whole cluster, and in Arabic its contextual
    // form. "n̈ab" → "nab": the n is new (it lost its mark), a and b stay. "ببب" (initial, medial,
    // final beh) → "بب" (initial, final): the first and last stay, the medial one goes.
    auto matched = [](const QString &from, const QString &to) {
        ProjectData d;
        d.letters = lettersForText(from);
        for (int i = 0; i < d.letters.size(); ++i) {
            WarpedGlyph g;
            g.letter = i;
            g.outline.addRect(QRectF(i, 0, 1, 1));
            d.glyphs.append(g);
        }
        const ProjectData after = retext(d, lettersForText(to));
        QVector<int> kept(after.letters.size(), -1);
        for (const WarpedGlyph &g : after.glyphs)
            kept[g.letter] = int(g.outline.boundingRect().x());
        return kept;
    };
    QCOMPARE(matched(QStringLiteral("n\u0308ab"), QStringLiteral("nab")), (QVector<int>{-1, 1, 2}));
    QCOMPARE(matched(QStringLiteral("\u0628\u0628\u0628"), QStringLiteral("\u0628\u0628")), (QVector<int>{0, 2}));
    const QVector<Letter> beh = lettersForText(QStringLiteral("\u0628\u0628\u0628 \u0628"));
    QVERIFY(joiningOf(beh, 0) == (Joining{false, true}));
    QVERIFY(joiningOf(beh, 1) == (Joining{true, true}));
    QVERIFY(joiningOf(beh, 2) == (Joining{true, false})); // the next word does not join it
    QVERIFY(joiningOf(beh, 3) == (Joining{false, false}));
}

void tst_Text::retextPlacesNewLettersByTheirNeighbours()
{
    // Issue 14, item 8: new letters are placed by the kept letters around them (so they show
    // and can be moved and grown at once), the kept ones hold still: "cat dog" along y = 5,
    // ten pixels apart, in a container whose inside is x ≥ 0 (all of the 200 × 50 image).
    ProjectData d;
    d.letters = lettersForText(QStringLiteral("cat dog"));
    for (int i = 0; i < d.letters.size(); ++i) {
        d.letters[i].seed.position = QPointF(10.0 * i, 5.0);
        d.letters[i].seed.scale = 0.5;
    }
    d.container = QImage(200, 50, QImage::Format_Grayscale8);
    d.container.fill(0); // 0: inside
    auto x = [](const ProjectData &p, int j) { return p.letters[j].seed.position.x(); };
    // A word between two kept ones (letters 3–5): spread between the "t" (x 20) and the "d" (x 30).
    const ProjectData between = retext(d, lettersForText(QStringLiteral("cat big dog")));
    for (int j : {0, 1, 2})
        QCOMPARE(x(between, j), 10.0 * j);
    for (int j : {6, 7, 8})
        QCOMPARE(x(between, j), 10.0 * (j - 3));
    QCOMPARE(x(between, 3), 22.5);
    QCOMPARE(x(between, 4), 25.0);
    QCOMPARE(x(between, 5), 27.5);
    QCOMPARE(between.letters[4].seed.scale, 0.5);
    QCOMPARE(between.letters[4].seed.position.y(), 5.0);
    // A letter at the end: one step (the kept letters' spacing, 10) on from the "g".
    const ProjectData after = retext(d, lettersForText(QStringLiteral("cat dogs")));
    QCOMPARE(x(after, 6), 60.0);
    // A word in front: steps back from the "c" (x 0) would leave the container; each new
    // letter is on its nearest inside pixel instead, on the left edge.
    const ProjectData front = retext(d, lettersForText(QStringLiteral("an cat dog")));
    for (int j : {0, 1}) {
        QVERIFY(isInsideContainer(front.container, front.letters[j].seed.position));
        QVERIFY(x(front, j) < 1.0);
    }
    QCOMPARE(x(front, 2), 0.0);
    // Nothing kept: the places the new letters came with.
    const QVector<Letter> xyz = lettersForText(QStringLiteral("xyz"));
    const ProjectData none = retext(d, xyz);
    for (int j = 0; j < xyz.size(); ++j)
        QCOMPARE(none.letters[j].seed, xyz[j].seed);
}

void tst_Text::bidiVisualOrder_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<bool>("rightToLeft");
    QTest::addColumn<QString>("visual"); // each line's letters left to right, lines by '|'
    QTest::newRow("latin") << QStringLiteral("abc def") << false << QStringLiteral("abcdef");
    QTest::newRow("hebrew") << QStringLiteral("\u05e9\u05dc\u05d5\u05dd") << true << QStringLiteral("\u05dd\u05d5\u05dc\u05e9");
    // "the year 2007": the number reads left to right inside the right-to-left line.
    QTest::newRow("hebrew and a number") << QStringLiteral("\u05e9\u05e0\u05ea 2007") << true
                                         << QStringLiteral("2007\u05ea\u05e0\u05e9");
    QTest::newRow("an English word in Hebrew")
        << QStringLiteral("\u05e9\u05dc\u05d5\u05dd world \u05e2\u05d5\u05dc\u05dd") << true
        << QStringLiteral("\u05dd\u05dc\u05d5\u05e2world\u05dd\u05d5\u05dc\u05e9");
    QTest::newRow("a Hebrew word in English") << QStringLiteral("see \u05e9\u05dc\u05d5\u05dd now") << false
                                              << QStringLiteral("see\u05dd\u05d5\u05dc\u05e9now");
    // W2: a number after Arabic letters is an Arabic number, still drawn left to right.
    QTest::newRow("arabic and a number") << QStringLiteral("\u0633\u0646\u0629 2007") << true
                                         << QStringLiteral("2007\u0629\u0646\u0633");
    // W5 and W4: a percent sign and a thousands separator belong to their number.
    QTest::newRow("percent") << QStringLiteral("\u05de\u05d7\u05d9\u05e8 10% \u05d4\u05d9\u05d5\u05dd") << true
                             << QStringLiteral("\u05dd\u05d5\u05d9\u05d410%\u05e8\u05d9\u05d7\u05de");
    QTest::newRow("thousands") << QStringLiteral("\u05e2\u05d3 1,000") << true << QStringLiteral("1,000\u05d3\u05e2");
    QTest::newRow("latin number and percent") << QStringLiteral("abc 12% def") << false << QStringLiteral("abc12%def");
    // N1: brackets between two right-to-left letters are right to left.
    QTest::newRow("brackets") << QStringLiteral("(\u05d0\u05d1)") << true << QStringLiteral(")\u05d1\u05d0(");
    QTest::newRow("two lines") << QStringLiteral("\u05d0\u05d1 12\n\u05d2\u05d3") << true
                               << QStringLiteral("12\u05d1\u05d0|\u05d3\u05d2");
}

void tst_Text::bidiVisualOrder()
{
    QFETCH(QString, text);
    QFETCH(bool, rightToLeft);
    QFETCH(QString, visual);
    const QVector<Letter> ls = lettersForText(text);
    QCOMPARE(readsRightToLeft(ls), rightToLeft);
    const QVector<int> ranks = visualRanks(ls, rightToLeft);
    QStringList lines;
    for (int line = 0; line < lineCount(ls); ++line) {
        QVector<QString> at;
        for (int i = 0; i < ls.size(); ++i)
            if (ls[i].line == line) {
                if (at.size() <= ranks[i])
                    at.resize(ranks[i] + 1);
                QVERIFY2(at[ranks[i]].isEmpty(), "two letters at one place");
                at[ranks[i]] = codePointToString(ls[i].character);
            }
        lines << QStringList(at.begin(), at.end()).join(QString());
    }
    QCOMPARE(lines.join(QLatin1Char('|')), visual);
}

void tst_Text::mixedLinesGiveTheirVisualOrderToPlacement()
{
    using callipack::stages::textLayoutOf;
    // One direction: the placement needs no visual order.
    QVERIFY(textLayoutOf(lettersForText(QStringLiteral("abc def"))).visual.isEmpty());
    const auto hebrew = textLayoutOf(lettersForText(QStringLiteral("\u05e9\u05dc\u05d5\u05dd")));
    QVERIFY(hebrew.rightToLeft);
    QVERIFY(hebrew.visual.isEmpty());
    QVERIFY(hebrew.leftward(0));
    // "שנת 2007": leftwards through the word, leftwards to the number's first digit, then right.
    const auto mixed = textLayoutOf(lettersForText(QStringLiteral("\u05e9\u05e0\u05ea 2007")));
    QVERIFY(mixed.rightToLeft);
    QCOMPARE(mixed.visual.size(), 7);
    QVERIFY(mixed.leftward(0));
    QVERIFY(mixed.leftward(2));
    QVERIFY(!mixed.leftward(3));
    QVERIFY(!mixed.leftward(5));
}

void tst_Text::linesBreakInsideWordsWhereUnicodeAllows()
{
    using callipack::stages::textLayoutOf;
    // Per letter, '|' where a line may break before it inside its word (UAX #14): never inside
    // a Latin word, after a hyphen, between CJK characters but not before a stop or a closing
    // bracket nor after an opening one (kinsoku), not across a new word (that is a word gap).
    auto marks = [](const QString &text) {
        const QVector<callipack::model::Letter> letters = lettersForText(text);
        const callipack::stages::TextLayout layout = textLayoutOf(letters);
        QString out;
        for (int i = 0; i < letters.size(); ++i) {
            if (i > 0 && letters[i].word != letters[i - 1].word)
                out += QLatin1Char(' ');
            if (layout.mayBreakBefore(i))
                out += QLatin1Char('|');
            out += codePointToString(letters[i].character);
        }
        return out;
    };
    QCOMPARE(marks(QStringLiteral("elephant")), QStringLiteral("elephant"));
    QCOMPARE(marks(QStringLiteral("well-known fact")), QStringLiteral("well-|known fact"));
    QCOMPARE(marks(QStringLiteral("鳥鳥鳥")), QStringLiteral("鳥|鳥|鳥"));
    QCOMPARE(marks(QStringLiteral("「春の海」ひねもす、の")),
             QStringLiteral("「春|の|海」|ひ|ね|も|す、|の"));
    QCOMPARE(marks(QStringLiteral("鳥鳥 山")), QStringLiteral("鳥|鳥 山"));
    // A shape letter (the paper's musical note) at the end of a word is a letter of it, not a
    // place to break (it once made every other break of the word dearer).
    QVector<callipack::model::Letter> note = lettersForText(QStringLiteral("elephantx"));
    note.last().shape.addEllipse(QPointF(0.3, -0.3), 0.3, 0.3);
    const callipack::stages::TextLayout layout = textLayoutOf(note);
    for (int i = 0; i < note.size(); ++i)
        QVERIFY2(!layout.mayBreakBefore(i), qPrintable(QString::number(i)));
}

void tst_Text::bracketsInRightToLeftRunsAreMirrored()
{
    using callipack::geometry::glyphTextOf;
    const QVector<Letter> rtl = lettersForText(QStringLiteral("(\u05d0\u05d1)"));
    QCOMPARE(glyphTextOf(rtl, 0).character, char32_t(U')'));
    QCOMPARE(glyphTextOf(rtl, 3).character, char32_t(U'('));
    QCOMPARE(glyphTextOf(rtl, 1).character, char32_t(U'\u05d0'));
    const QVector<Letter> ltr = lettersForText(QStringLiteral("(ab)"));
    QCOMPARE(glyphTextOf(ltr, 0).character, char32_t(U'('));
}

QTEST_APPLESS_MAIN(tst_Text)
#include "tst_text.moc"
