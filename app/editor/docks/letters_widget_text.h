// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// How the Letters dock writes numbers and typefaces, in its table and its candidate browser
// (letters_widget.cpp, letters_widget_candidates.cpp).
#include <QString>
#include <QStringList>

namespace callipack::app::letters {

/// A glyph's thumbnail in the candidate list, px.
inline constexpr int kThumbnail = 72;

/// A cost as the dock shows it: three decimals.
inline QString costText(double value)
{
    return QString::number(value, 'f', 3);
}

/// "DejaVu Serif:bold" → "DejaVu Serif Bold" (fontconfig's style suffix, as a person writes it).
inline QString typefaceText(const QString &typeface)
{
    QStringList parts = typeface.split(QLatin1Char(':'), Qt::SkipEmptyParts);
    if (parts.isEmpty())
        return typeface;
    QString text = parts.takeFirst().trimmed();
    for (QString part : std::as_const(parts)) {
        part = part.trimmed();
        if (part.contains(QLatin1Char('=')))
            part = part.section(QLatin1Char('='), 1);
        if (!part.isEmpty())
            part[0] = part[0].toUpper();
        text += QLatin1Char(' ') + part;
    }
    return text;
}

} // namespace callipack::app::letters
