// SPDX-License-Identifier: GPL-3.0-or-later
#include "json_reader.h"

#include <QStringList>

#include <algorithm>
#include <cmath>

namespace callipack::io::detail {

QString JsonError::text() const
{
    return path.isEmpty() ? message : path + QStringLiteral(": ") + message;
}

QString describeJsonType(const QJsonValue &value)
{
    switch (value.type()) {
    case QJsonValue::Null: return QStringLiteral("null");
    case QJsonValue::Bool: return QStringLiteral("a boolean");
    case QJsonValue::Double: return QStringLiteral("a number");
    case QJsonValue::String: return QStringLiteral("a string");
    case QJsonValue::Array: return QStringLiteral("an array");
    case QJsonValue::Object: return QStringLiteral("an object");
    case QJsonValue::Undefined: break;
    }
    return QStringLiteral("nothing");
}

namespace {
[[noreturn]] void fail(const QString &path, const QString &message)
{
    throw JsonError{path, message};
}

QString formatLimit(double v)
{
    return QString::number(v, 'g', 10);
}
} // namespace

double readNumber(const QJsonValue &value, const QString &path, double min, double max)
{
    if (!value.isDouble())
        fail(path, QStringLiteral("expected a number, found %1").arg(describeJsonType(value)));
    const double v = value.toDouble();
    if (!std::isfinite(v))
        fail(path, QStringLiteral("must be a finite number"));
    if (v < min || v > max)
        fail(path, QStringLiteral("%1 is outside the allowed range [%2, %3]")
                       .arg(formatLimit(v), formatLimit(min), formatLimit(max)));
    return v;
}

int readInt(const QJsonValue &value, const QString &path, int min, int max)
{
    const double v = readNumber(value, path, min, max);
    if (v != std::floor(v))
        fail(path, QStringLiteral("must be a whole number, found %1").arg(formatLimit(v)));
    return int(v);
}

bool readBool(const QJsonValue &value, const QString &path)
{
    if (!value.isBool())
        fail(path, QStringLiteral("expected true or false, found %1").arg(describeJsonType(value)));
    return value.toBool();
}

QString stringProblem(const QString &text)
{
    // What XML 1.0 (every SVG, the metadata of PDF and PostScript exports) cannot hold, and what
    // no encoding writes: an unpaired surrogate, a control character other than tab and line
    // breaks, the non-characters U+FFFE and U+FFFF (issue 19, item 9).
    for (qsizetype i = 0; i < text.size(); ++i) {
        const char16_t c = text.at(i).unicode();
        if (QChar::isHighSurrogate(c) && i + 1 < text.size() && QChar::isLowSurrogate(text.at(i + 1).unicode())) {
            ++i;
            continue;
        }
        if (QChar::isSurrogate(c))
            return QStringLiteral("holds an unpaired surrogate (U+%1 at character %2): not valid Unicode text")
                .arg(QString::number(c, 16).toUpper())
                .arg(i);
        if ((c < 0x20 && c != u'\t' && c != u'\n' && c != u'\r') || c == 0x7F)
            return QStringLiteral("holds the control character U+%1 at character %2, which no exported file can hold")
                .arg(QString::number(c, 16).toUpper().rightJustified(4, QLatin1Char('0')))
                .arg(i);
        if (c == 0xFFFE || c == 0xFFFF)
            return QStringLiteral("holds the non-character U+%1 at character %2")
                .arg(QString::number(c, 16).toUpper())
                .arg(i);
    }
    return {};
}

QString readString(const QJsonValue &value, const QString &path)
{
    if (!value.isString())
        fail(path, QStringLiteral("expected a string, found %1").arg(describeJsonType(value)));
    const QString text = value.toString();
    const QString problem = stringProblem(text);
    if (!problem.isEmpty())
        fail(path, QStringLiteral("the string ") + problem);
    return text;
}

QJsonArray readArray(const QJsonValue &value, const QString &path)
{
    if (!value.isArray())
        fail(path, QStringLiteral("expected an array, found %1").arg(describeJsonType(value)));
    return value.toArray();
}

ObjectReader::ObjectReader(const QJsonValue &value, QString path) : m_path(std::move(path))
{
    if (!value.isObject())
        fail(m_path, QStringLiteral("expected an object, found %1").arg(describeJsonType(value)));
    m_object = value.toObject();
}

QString ObjectReader::pathOf(const QString &key) const
{
    return m_path.isEmpty() ? key : m_path + QLatin1Char('.') + key;
}

QJsonValue ObjectReader::required(const QString &key)
{
    m_read.insert(key);
    const auto it = m_object.constFind(key);
    if (it == m_object.constEnd())
        fail(pathOf(key), QStringLiteral("missing field"));
    return *it;
}

QJsonValue ObjectReader::optional(const QString &key)
{
    m_read.insert(key);
    return m_object.value(key);
}

void ObjectReader::finish() const
{
    QStringList unknown;
    for (auto it = m_object.constBegin(); it != m_object.constEnd(); ++it)
        if (!m_read.contains(it.key()))
            unknown.append(it.key());
    if (!unknown.isEmpty()) {
        std::sort(unknown.begin(), unknown.end());
        fail(pathOf(unknown.first()), QStringLiteral("unknown field"));
    }
}

QString indexPath(const QString &path, qsizetype index)
{
    return QStringLiteral("%1[%2]").arg(path).arg(index);
}

} // namespace callipack::io::detail
