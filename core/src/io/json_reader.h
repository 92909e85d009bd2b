// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Strict reading of JSON documents with error messages that name the field
// (e.g. "letters[2].seed.scale: must be a number greater than 0"). Internal to callipack-core.
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QSet>
#include <QString>

#include <limits>

namespace callipack::io::detail {

/// Thrown while reading; parse functions catch it and turn it into their error message.
struct JsonError {
    QString path;
    QString message;
    /// "path: message", or the message alone for the document root.
    QString text() const;
};

/// The JSON type of a value, for messages ("a string", "null", …).
QString describeJsonType(const QJsonValue &value);

/// Reads a finite number in [min, max]; throws JsonError naming path otherwise.
double readNumber(const QJsonValue &value, const QString &path,
                  double min = -std::numeric_limits<double>::max(),
                  double max = std::numeric_limits<double>::max());
/// Reads an integer in [min, max].
int readInt(const QJsonValue &value, const QString &path, int min, int max);
bool readBool(const QJsonValue &value, const QString &path);
/// Reads a string; refuses one stringProblem() finds fault with.
QString readString(const QJsonValue &value, const QString &path);
/// Why `text` cannot be stored or written (an unpaired surrogate, a control character other
/// than tab, LF and CR, U+FFFE or U+FFFF), or empty when it can.
QString stringProblem(const QString &text);
QJsonArray readArray(const QJsonValue &value, const QString &path);

/// A JSON object read strictly: every field is asked for by name, and finish() refuses fields
/// nobody asked for (typos, fields of a newer version).
class ObjectReader
{
public:
    ObjectReader(const QJsonValue &value, QString path);

    /// The path of a field of this object ("letters[2].scale").
    QString pathOf(const QString &key) const;
    /// The path of this object.
    const QString &path() const { return m_path; }
    bool has(const QString &key) const { return m_object.contains(key); }
    /// The field's value; throws "missing field" when absent.
    QJsonValue required(const QString &key);
    /// The field's value, or Undefined when absent.
    QJsonValue optional(const QString &key);

    double number(const QString &key, double min = -std::numeric_limits<double>::max(),
                  double max = std::numeric_limits<double>::max())
    {
        return readNumber(required(key), pathOf(key), min, max);
    }
    int integer(const QString &key, int min, int max) { return readInt(required(key), pathOf(key), min, max); }
    bool boolean(const QString &key) { return readBool(required(key), pathOf(key)); }
    QString string(const QString &key) { return readString(required(key), pathOf(key)); }
    QJsonArray array(const QString &key) { return readArray(required(key), pathOf(key)); }
    ObjectReader object(const QString &key) { return ObjectReader(required(key), pathOf(key)); }

    /// Throws when the object has a field that was not read.
    void finish() const;

private:
    QJsonObject m_object;
    QString m_path;
    QSet<QString> m_read;
};

/// "path[index]".
QString indexPath(const QString &path, qsizetype index);

} // namespace callipack::io::detail
