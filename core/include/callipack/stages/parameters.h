// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/core_export.h>

#include <QColor>
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>
#include <QVariant>
#include <QVector>

#include <optional>

namespace callipack::stages {

/// One parameter a plugin declares in its JSON metadata:
/// `{"name": "iterations", "type": "int", "default": 10, "min": 1, "max": 100, "label": "Iterations"}`.
/// Types: "int", "double", "bool", "string", "color" (#rrggbb or #rrggbbaa), "enum" (with "choices").
/// Values are held as int, double, bool or QString (colours and enums as strings; see
/// parameterColor()).
struct CALLIPACK_CORE_EXPORT ParameterSpec {
    enum class Type { Int, Double, Bool, String, Color, Enum };
    QString name;
    Type type = Type::Double;
    QVariant defaultValue;
    QVariant minimum;       ///< invalid when unbounded (numbers only)
    QVariant maximum;       ///< invalid when unbounded (numbers only)
    QString label;
    QString description;
    QStringList choices;    ///< Enum only

    /// The type's name as written in JSON.
    static QString typeName(Type type);
    /// Checks and converts a value for this parameter (strings are parsed, as given on a command
    /// line); nullopt with *error set when it does not fit the type or range.
    std::optional<QVariant> coerce(const QVariant &value, QString *error) const;
    friend bool operator==(const ParameterSpec &a, const ParameterSpec &b)
    {
        return a.name == b.name && a.type == b.type && a.defaultValue == b.defaultValue
            && a.minimum == b.minimum && a.maximum == b.maximum && a.label == b.label
            && a.description == b.description && a.choices == b.choices;
    }
    friend bool operator!=(const ParameterSpec &a, const ParameterSpec &b) { return !(a == b); }
};

/// The colour a "color" parameter value names: "#rrggbb" or "#rrggbbaa" (alpha last, as in CSS;
/// case-insensitive) or a QColor; an invalid QColor for anything else.
CALLIPACK_CORE_EXPORT QColor parameterColor(const QVariant &value);

/// The parameters of one plugin, in declaration order.
class CALLIPACK_CORE_EXPORT ParameterSchema
{
public:
    ParameterSchema() = default;
    explicit ParameterSchema(QVector<ParameterSpec> specs) : m_specs(std::move(specs)) {}

    /// Reads the "parameters" array of a plugin's metadata; nullopt with *error naming the bad
    /// entry (e.g. `parameters[2].default: 300 is above max 100`).
    static std::optional<ParameterSchema> fromJson(const QJsonValue &parameters, QString *error);
    /// The schema as the JSON array it was read from.
    QJsonArray toJson() const;

    const QVector<ParameterSpec> &specs() const { return m_specs; }
    /// The spec named name, or nullptr.
    const ParameterSpec *find(const QString &name) const;
    /// Every parameter at its default.
    QVariantMap defaults() const;
    /// Defaults overridden by values; nullopt with *error when a name is unknown or a value
    /// does not fit.
    std::optional<QVariantMap> resolve(const QVariantMap &values, QString *error) const;

private:
    QVector<ParameterSpec> m_specs;
};

/// A colour from a plugin's parameters (`#rrggbb` or `#rrggbbaa`), `fallback` when absent; throws
/// StageError `<plugin>: "<name>" must be #rrggbb or #rrggbbaa, not "…"` otherwise.
CALLIPACK_CORE_EXPORT QColor colorParameter(const QVariantMap &parameters, const QString &name,
                                            const QString &fallback, const QString &plugin);

/// A number from a plugin's parameters, for a plugin checking what it was given: `fallback`
/// when absent; throws StageError `<plugin>: "<name>" must be a number in [min, max], not "…"`
/// when it is not a finite number in range.
CALLIPACK_CORE_EXPORT double numberParameter(const QVariantMap &parameters, const QString &name, double fallback,
                                             double minimum, double maximum, const QString &plugin);

} // namespace callipack::stages
