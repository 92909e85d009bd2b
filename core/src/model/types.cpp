// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/model/types.h>

namespace callipack::model {

QString codePointToString(char32_t c)
{
    return QString::fromUcs4(&c, 1);
}

QString describeCodePoint(char32_t c)
{
    const QString code = QStringLiteral("U+%1").arg(uint(c), c > 0xFFFF ? 6 : 4, 16, QLatin1Char('0')).toUpper();
    const QChar::Category cat = QChar::category(c);
    const bool printable = c <= 0x10FFFF && cat != QChar::Other_Control && cat != QChar::Other_Format
        && cat != QChar::Other_Surrogate && cat != QChar::Other_NotAssigned
        && cat != QChar::Separator_Line && cat != QChar::Separator_Paragraph;
    if (!printable)
        return code;
    return QStringLiteral("'%1' (%2)").arg(codePointToString(c), code);
}

QString letterText(const Letter &letter)
{
    if (letter.isShape())
        return letter.shapeName.isEmpty() ? QStringLiteral("shape") : letter.shapeName;
    return codePointToString(letter.character) + letter.marks;
}

QString describeLetter(const Letter &letter)
{
    if (letter.isShape())
        return QStringLiteral("shape \u2018%1\u2019").arg(letter.shapeName.isEmpty() ? QStringLiteral("?") : letter.shapeName);
    if (!letter.marks.isEmpty()) {
        QStringList codes;
        for (const char32_t c : codePointsOf(codePointToString(letter.character) + letter.marks))
            codes << QStringLiteral("U+%1").arg(uint(c), c > 0xFFFF ? 6 : 4, 16, QLatin1Char('0')).toUpper();
        return QStringLiteral("'%1' (%2)").arg(letterText(letter), codes.join(QLatin1Char(' ')));
    }
    return describeCodePoint(letter.character);
}

QVector<char32_t> codePointsOf(const QString &text)
{
    QVector<char32_t> out;
    const QList<uint> ucs4 = text.toUcs4();
    out.reserve(ucs4.size());
    for (uint u : ucs4)
        out.append(char32_t(u));
    return out;
}

QString casePolicyName(CasePolicy policy)
{
    switch (policy) {
    case CasePolicy::PerLetter: return QStringLiteral("per-letter");
    case CasePolicy::PerWord: return QStringLiteral("per-word");
    case CasePolicy::AsTyped: return QStringLiteral("as-typed");
    case CasePolicy::PerText: return QStringLiteral("per-text");
    }
    return {};
}

std::optional<CasePolicy> casePolicyFromName(const QString &name)
{
    for (const CasePolicy p : {CasePolicy::PerLetter, CasePolicy::PerWord, CasePolicy::AsTyped, CasePolicy::PerText})
        if (casePolicyName(p) == name)
            return p;
    return std::nullopt;
}

} // namespace callipack::model
