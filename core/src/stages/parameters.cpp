// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/stages/parameters.h>
#include <callipack/stages/stage_error.h>

#include <QLocale>

#include <cmath>
#include <limits>

namespace callipack::stages {

namespace {

using Type = ParameterSpec::Type;

constexpr Type kTypes[] = {Type::Int, Type::Double, Type::Bool, Type::String, Type::Color,
                           Type::Enum};

void setError(QString *error, const QString &message)
{
    if (error)
        *error = message;
}

QString formatNumber(double value)
{
    return QString::number(value, 'g', QLocale::FloatingPointShortest);
}

QString quoted(const QString &text)
{
    return QLatin1Char('"') + text + QLatin1Char('"');
}

/// The value as written in a message: strings quoted, numbers shortest.
QString describe(const QVariant &value)
{
    switch (value.typeId()) {
    case QMetaType::QString:
        return quoted(value.toString());
    case QMetaType::Bool:
        return value.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QMetaType::Double:
    case QMetaType::Float:
        return formatNumber(value.toDouble());
    default:
        break;
    }
    if (!value.isValid() || value.isNull())
        return QStringLiteral("null");
    const QString text = value.toString();
    return text.isEmpty() ? QString::fromLatin1(value.typeName()) : text;
}

/// The number a variant of a numeric type holds (bools and strings are not numbers here).
std::optional<double> numberOf(const QVariant &value)
{
    switch (value.typeId()) {
    case QMetaType::Int:
    case QMetaType::UInt:
    case QMetaType::Long:
    case QMetaType::ULong:
    case QMetaType::LongLong:
    case QMetaType::ULongLong:
    case QMetaType::Short:
    case QMetaType::UShort:
    case QMetaType::Char:
    case QMetaType::SChar:
    case QMetaType::UChar:
    case QMetaType::Float:
    case QMetaType::Double:
        return value.toDouble();
    default:
        return std::nullopt;
    }
}

bool isString(const QVariant &value)
{
    return value.typeId() == QMetaType::QString || value.typeId() == QMetaType::QByteArray;
}

bool isHexDigits(QStringView text)
{
    for (QChar c : text) {
        const bool hex = (c >= QLatin1Char('0') && c <= QLatin1Char('9'))
            || (c >= QLatin1Char('a') && c <= QLatin1Char('f'))
            || (c >= QLatin1Char('A') && c <= QLatin1Char('F'));
        if (!hex)
            return false;
    }
    return true;
}

/// "#rrggbb" or "#rrggbbaa", lower-cased; empty when text is neither.
QString normalizedColor(const QString &text)
{
    if ((text.size() != 7 && text.size() != 9) || !text.startsWith(QLatin1Char('#'))
        || !isHexDigits(QStringView(text).mid(1)))
        return QString();
    return text.toLower();
}

QString colorName(const QColor &color)
{
    QString name = color.name(QColor::HexRgb);
    if (color.alpha() != 255)
        name += QStringLiteral("%1").arg(color.alpha(), 2, 16, QLatin1Char('0'));
    return name;
}

std::optional<QVariant> checkRange(double value, const ParameterSpec &spec, QString *error)
{
    if (spec.minimum.isValid() && value < spec.minimum.toDouble()) {
        setError(error, QStringLiteral("%1 is below min %2")
                            .arg(formatNumber(value), formatNumber(spec.minimum.toDouble())));
        return std::nullopt;
    }
    if (spec.maximum.isValid() && value > spec.maximum.toDouble()) {
        setError(error, QStringLiteral("%1 is above max %2")
                            .arg(formatNumber(value), formatNumber(spec.maximum.toDouble())));
        return std::nullopt;
    }
    if (spec.type == Type::Int)
        return QVariant(int(value));
    return QVariant(value);
}

std::optional<Type> typeFromName(const QString &name)
{
    for (Type type : kTypes) {
        if (ParameterSpec::typeName(type) == name)
            return type;
    }
    return std::nullopt;
}

QString typeNames()
{
    QStringList names;
    for (Type type : kTypes)
        names << ParameterSpec::typeName(type);
    return names.join(QStringLiteral(", "));
}

bool isValidParameterName(const QString &name)
{
    // Names appear on command lines as --param name=value.
    if (name.isEmpty() || !name.front().isLetter() || name.front().unicode() > 127)
        return false;
    for (QChar c : name) {
        const bool ok = (c.unicode() < 128 && c.isLetterOrNumber()) || c == QLatin1Char('_')
            || c == QLatin1Char('-') || c == QLatin1Char('.');
        if (!ok)
            return false;
    }
    return true;
}

const QStringList &knownKeys()
{
    static const QStringList keys = {
        QStringLiteral("name"),    QStringLiteral("type"),  QStringLiteral("default"),
        QStringLiteral("min"),     QStringLiteral("max"),   QStringLiteral("label"),
        QStringLiteral("description"), QStringLiteral("choices")};
    return keys;
}

/// One entry of the "parameters" array; `where` is e.g. "parameters[2]".
std::optional<ParameterSpec> specFromJson(const QJsonValue &value, const QString &where,
                                          QString *error)
{
    const auto fail = [&](const QString &field, const QString &message) {
        setError(error, where + (field.isEmpty() ? QString() : QLatin1Char('.') + field)
                            + QStringLiteral(": ") + message);
        return std::nullopt;
    };
    if (!value.isObject())
        return fail(QString(), QStringLiteral("must be an object"));
    const QJsonObject object = value.toObject();
    for (auto it = object.begin(); it != object.end(); ++it) {
        if (!knownKeys().contains(it.key()))
            return fail(QString(), QStringLiteral("unknown key %1; known keys are %2")
                                       .arg(quoted(it.key()),
                                            knownKeys().join(QStringLiteral(", "))));
    }

    ParameterSpec spec;
    const QJsonValue name = object.value(QStringLiteral("name"));
    if (name.isUndefined())
        return fail(QStringLiteral("name"), QStringLiteral("missing"));
    if (!name.isString() || name.toString().isEmpty())
        return fail(QStringLiteral("name"), QStringLiteral("must be a non-empty string"));
    spec.name = name.toString();
    if (!isValidParameterName(spec.name))
        return fail(QStringLiteral("name"),
                    QStringLiteral("%1 must start with a letter and hold only ASCII letters, "
                                   "digits, '_', '-' and '.'")
                        .arg(quoted(spec.name)));

    const QJsonValue type = object.value(QStringLiteral("type"));
    if (type.isUndefined())
        return fail(QStringLiteral("type"), QStringLiteral("missing"));
    const std::optional<Type> parsedType = typeFromName(type.toString());
    if (!type.isString() || !parsedType)
        return fail(QStringLiteral("type"), QStringLiteral("unknown type %1; expected one of %2")
                                                .arg(describe(type.toVariant()), typeNames()));
    spec.type = *parsedType;

    const QJsonValue label = object.value(QStringLiteral("label"));
    if (!label.isUndefined() && !label.isString())
        return fail(QStringLiteral("label"), QStringLiteral("must be a string"));
    spec.label = label.toString();
    if (spec.label.isEmpty())
        spec.label = spec.name;

    const QJsonValue description = object.value(QStringLiteral("description"));
    if (!description.isUndefined() && !description.isString())
        return fail(QStringLiteral("description"), QStringLiteral("must be a string"));
    spec.description = description.toString();

    const QJsonValue choices = object.value(QStringLiteral("choices"));
    if (spec.type == Type::Enum) {
        if (choices.isUndefined())
            return fail(QStringLiteral("choices"), QStringLiteral("missing (enum parameters "
                                                                  "list their choices)"));
        if (!choices.isArray() || choices.toArray().isEmpty())
            return fail(QStringLiteral("choices"),
                        QStringLiteral("must be a non-empty array of strings"));
        const QJsonArray array = choices.toArray();
        for (qsizetype i = 0; i < array.size(); ++i) {
            const QString field = QStringLiteral("choices[%1]").arg(i);
            if (!array.at(i).isString() || array.at(i).toString().isEmpty())
                return fail(field, QStringLiteral("must be a non-empty string"));
            if (spec.choices.contains(array.at(i).toString()))
                return fail(field, QStringLiteral("%1 is listed twice")
                                       .arg(quoted(array.at(i).toString())));
            spec.choices << array.at(i).toString();
        }
    } else if (!choices.isUndefined()) {
        return fail(QStringLiteral("choices"), QStringLiteral("only enum parameters take choices"));
    }

    const bool numeric = spec.type == Type::Int || spec.type == Type::Double;
    for (const QString &key : {QStringLiteral("min"), QStringLiteral("max")}) {
        const QJsonValue bound = object.value(key);
        if (bound.isUndefined())
            continue;
        if (!numeric)
            return fail(key, QStringLiteral("only int and double parameters take min and max"));
        if (!bound.isDouble() || !std::isfinite(bound.toDouble()))
            return fail(key, QStringLiteral("must be a number"));
        const double number = bound.toDouble();
        QVariant stored(number);
        if (spec.type == Type::Int) {
            if (std::floor(number) != number || number < std::numeric_limits<int>::min()
                || number > std::numeric_limits<int>::max())
                return fail(key, QStringLiteral("%1 is not an integer").arg(formatNumber(number)));
            stored = QVariant(int(number));
        }
        (key == QLatin1String("min") ? spec.minimum : spec.maximum) = stored;
    }
    if (spec.minimum.isValid() && spec.maximum.isValid()
        && spec.maximum.toDouble() < spec.minimum.toDouble())
        return fail(QStringLiteral("max"), QStringLiteral("%1 is below min %2")
                                               .arg(formatNumber(spec.maximum.toDouble()),
                                                    formatNumber(spec.minimum.toDouble())));

    const QJsonValue defaultValue = object.value(QStringLiteral("default"));
    if (defaultValue.isUndefined())
        return fail(QStringLiteral("default"), QStringLiteral("missing"));
    // In JSON the default has the parameter's own JSON type; strings are not parsed here.
    const bool jsonTypeFits = numeric ? defaultValue.isDouble()
        : spec.type == Type::Bool     ? defaultValue.isBool()
                                      : defaultValue.isString();
    if (!jsonTypeFits) {
        const QString expected = numeric ? QStringLiteral("a number")
            : spec.type == Type::Bool    ? QStringLiteral("true or false")
                                         : QStringLiteral("a string");
        return fail(QStringLiteral("default"),
                    QStringLiteral("expected %1 (type %2), got %3")
                        .arg(expected, ParameterSpec::typeName(spec.type),
                             describe(defaultValue.toVariant())));
    }
    QString reason;
    const std::optional<QVariant> coerced = spec.coerce(defaultValue.toVariant(), &reason);
    if (!coerced)
        return fail(QStringLiteral("default"), reason);
    spec.defaultValue = *coerced;
    return spec;
}

} // namespace

QString ParameterSpec::typeName(Type type)
{
    switch (type) {
    case Type::Int:
        return QStringLiteral("int");
    case Type::Double:
        return QStringLiteral("double");
    case Type::Bool:
        return QStringLiteral("bool");
    case Type::String:
        return QStringLiteral("string");
    case Type::Color:
        return QStringLiteral("color");
    case Type::Enum:
        return QStringLiteral("enum");
    }
    return QString();
}

std::optional<QVariant> ParameterSpec::coerce(const QVariant &value, QString *error) const
{
    const auto fail = [&](const QString &message) {
        setError(error, message);
        return std::nullopt;
    };
    const QString text = isString(value) ? value.toString().trimmed() : QString();

    switch (type) {
    case Type::Int: {
        double number = 0.0;
        if (const std::optional<double> n = numberOf(value)) {
            number = *n;
            if (std::floor(number) != number)
                return fail(QStringLiteral("%1 is not an integer").arg(formatNumber(number)));
        } else if (isString(value)) {
            bool ok = false;
            const qlonglong parsed = text.toLongLong(&ok);
            if (!ok)
                return fail(QStringLiteral("expected an integer, got %1").arg(describe(value)));
            number = double(parsed);
        } else {
            return fail(QStringLiteral("expected an integer, got %1").arg(describe(value)));
        }
        if (number < std::numeric_limits<int>::min() || number > std::numeric_limits<int>::max())
            return fail(QStringLiteral("%1 does not fit an int").arg(formatNumber(number)));
        return checkRange(number, *this, error);
    }
    case Type::Double: {
        double number = 0.0;
        if (const std::optional<double> n = numberOf(value)) {
            number = *n;
        } else if (isString(value)) {
            bool ok = false;
            number = text.toDouble(&ok); // always the C locale: "0.5", never "0,5"
            if (!ok)
                return fail(QStringLiteral("expected a number, got %1").arg(describe(value)));
        } else {
            return fail(QStringLiteral("expected a number, got %1").arg(describe(value)));
        }
        if (!std::isfinite(number))
            return fail(QStringLiteral("%1 is not a finite number").arg(describe(value)));
        return checkRange(number, *this, error);
    }
    case Type::Bool: {
        if (value.typeId() == QMetaType::Bool)
            return QVariant(value.toBool());
        if (const std::optional<double> n = numberOf(value)) {
            if (*n == 0.0 || *n == 1.0)
                return QVariant(*n == 1.0);
        } else if (isString(value)) {
            const QString lower = text.toLower();
            if (lower == QLatin1String("true") || lower == QLatin1String("1"))
                return QVariant(true);
            if (lower == QLatin1String("false") || lower == QLatin1String("0"))
                return QVariant(false);
        }
        return fail(QStringLiteral("expected true, false, 1 or 0, got %1").arg(describe(value)));
    }
    case Type::String:
        if (!isString(value))
            return fail(QStringLiteral("expected a string, got %1").arg(describe(value)));
        return QVariant(value.toString());
    case Type::Color: {
        if (value.typeId() == QMetaType::QColor) {
            const QColor color = value.value<QColor>();
            if (!color.isValid())
                return fail(QStringLiteral("invalid colour"));
            return QVariant(colorName(color));
        }
        const QString name = isString(value) ? normalizedColor(text) : QString();
        if (name.isEmpty())
            return fail(QStringLiteral("expected a colour #rrggbb or #rrggbbaa, got %1")
                            .arg(describe(value)));
        return QVariant(name);
    }
    case Type::Enum:
        if (!isString(value) || !choices.contains(value.toString()))
            return fail(QStringLiteral("%1 is not one of %2")
                            .arg(describe(value), choices.join(QStringLiteral(", "))));
        return QVariant(value.toString());
    }
    return fail(QStringLiteral("unknown parameter type"));
}

QColor parameterColor(const QVariant &value)
{
    if (value.typeId() == QMetaType::QColor)
        return value.value<QColor>();
    if (!isString(value))
        return QColor();
    const QString name = normalizedColor(value.toString().trimmed());
    if (name.isEmpty())
        return QColor();
    const auto channel = [&](int index) { return name.mid(1 + 2 * index, 2).toInt(nullptr, 16); };
    return QColor(channel(0), channel(1), channel(2), name.size() == 9 ? channel(3) : 255);
}

std::optional<ParameterSchema> ParameterSchema::fromJson(const QJsonValue &parameters,
                                                         QString *error)
{
    if (parameters.isUndefined() || parameters.isNull())
        return ParameterSchema();
    if (!parameters.isArray()) {
        setError(error, QStringLiteral("parameters: must be an array of objects"));
        return std::nullopt;
    }
    const QJsonArray array = parameters.toArray();
    QVector<ParameterSpec> specs;
    specs.reserve(array.size());
    for (qsizetype i = 0; i < array.size(); ++i) {
        const QString where = QStringLiteral("parameters[%1]").arg(i);
        std::optional<ParameterSpec> spec = specFromJson(array.at(i), where, error);
        if (!spec)
            return std::nullopt;
        for (qsizetype j = 0; j < specs.size(); ++j) {
            if (specs.at(j).name == spec->name) {
                setError(error, QStringLiteral("%1.name: %2 is already declared by parameters[%3]")
                                    .arg(where, quoted(spec->name))
                                    .arg(j));
                return std::nullopt;
            }
        }
        specs.append(std::move(*spec));
    }
    return ParameterSchema(std::move(specs));
}

QJsonArray ParameterSchema::toJson() const
{
    QJsonArray array;
    for (const ParameterSpec &spec : m_specs) {
        QJsonObject object;
        object.insert(QStringLiteral("name"), spec.name);
        object.insert(QStringLiteral("type"), ParameterSpec::typeName(spec.type));
        object.insert(QStringLiteral("default"), QJsonValue::fromVariant(spec.defaultValue));
        if (spec.minimum.isValid())
            object.insert(QStringLiteral("min"), QJsonValue::fromVariant(spec.minimum));
        if (spec.maximum.isValid())
            object.insert(QStringLiteral("max"), QJsonValue::fromVariant(spec.maximum));
        object.insert(QStringLiteral("label"), spec.label);
        if (!spec.description.isEmpty())
            object.insert(QStringLiteral("description"), spec.description);
        if (spec.type == ParameterSpec::Type::Enum)
            object.insert(QStringLiteral("choices"), QJsonArray::fromStringList(spec.choices));
        array.append(object);
    }
    return array;
}

const ParameterSpec *ParameterSchema::find(const QString &name) const
{
    for (const ParameterSpec &spec : m_specs) {
        if (spec.name == name)
            return &spec;
    }
    return nullptr;
}

QVariantMap ParameterSchema::defaults() const
{
    QVariantMap values;
    for (const ParameterSpec &spec : m_specs)
        values.insert(spec.name, spec.defaultValue);
    return values;
}

std::optional<QVariantMap> ParameterSchema::resolve(const QVariantMap &values,
                                                    QString *error) const
{
    QVariantMap resolved = defaults();
    for (auto it = values.begin(); it != values.end(); ++it) {
        const ParameterSpec *spec = find(it.key());
        if (!spec) {
            QStringList names;
            for (const ParameterSpec &s : m_specs)
                names << s.name;
            setError(error, names.isEmpty()
                         ? QStringLiteral("unknown parameter %1; this plugin takes no parameters")
                               .arg(quoted(it.key()))
                         : QStringLiteral("unknown parameter %1; valid parameters: %2")
                               .arg(quoted(it.key()), names.join(QStringLiteral(", "))));
            return std::nullopt;
        }
        QString reason;
        const std::optional<QVariant> value = spec->coerce(it.value(), &reason);
        if (!value) {
            setError(error, QStringLiteral("parameter %1: %2").arg(quoted(spec->name), reason));
            return std::nullopt;
        }
        resolved.insert(spec->name, *value);
    }
    return resolved;
}

QColor colorParameter(const QVariantMap &parameters, const QString &name, const QString &fallback,
                      const QString &plugin)
{
    const QVariant value = parameters.value(name, fallback);
    const QColor color = parameterColor(value);
    if (!color.isValid())
        throw StageError(QStringLiteral("%1: \"%2\" must be #rrggbb or #rrggbbaa, not \"%3\"")
                             .arg(plugin, name, value.toString()));
    return color;
}

double numberParameter(const QVariantMap &parameters, const QString &name, double fallback, double minimum,
                       double maximum, const QString &plugin)
{
    if (!parameters.contains(name))
        return fallback;
    const QVariant value = parameters.value(name);
    bool ok = false;
    const double number = value.toDouble(&ok);
    if (!ok || !std::isfinite(number) || number < minimum || number > maximum)
        throw StageError(QStringLiteral("%1: \"%2\" must be a number in [%3, %4], not \"%5\"")
                             .arg(plugin, name).arg(minimum).arg(maximum).arg(value.toString()));
    return number;
}

} // namespace callipack::stages
