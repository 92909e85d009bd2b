// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/stages/parameters.h>

#include <QJsonDocument>
#include <QtTest>

using callipack::stages::ParameterSchema;
using callipack::stages::ParameterSpec;
using Type = ParameterSpec::Type;

namespace {

QJsonValue parseJson(const char *text)
{
    QJsonParseError error;
    const QJsonDocument document =
        QJsonDocument::fromJson(QByteArray(QByteArray("{\"p\": ") + text + "}"), &error);
    if (error.error != QJsonParseError::NoError)
        qFatal("bad JSON in the test itself: %s", text);
    return document.object().value(QStringLiteral("p"));
}

ParameterSchema schemaOf(const char *text)
{
    QString error;
    const std::optional<ParameterSchema> schema = ParameterSchema::fromJson(parseJson(text), &error);
    if (!schema)
        qFatal("schema expected to be valid: %s", qPrintable(error));
    return *schema;
}

ParameterSpec specOf(const char *objectText)
{
    const QByteArray array = QByteArray("[") + objectText + "]";
    return schemaOf(array.constData()).specs().constFirst();
}

} // namespace

class TestParameterSchema : public QObject
{
    Q_OBJECT

private slots:
    void typeNames();
    void readsEveryType();
    void labelDefaultsToName();
    void absentParametersAreEmpty();
    void refusesBadSchemas_data();
    void refusesBadSchemas();
    void coerces_data();
    void coerces();
    void resolvesOverDefaults();
    void resolveRefusesUnknownNames();
    void resolveRefusesBadValues();
    void roundTripsThroughJson();
    void parameterColor();
};

void TestParameterSchema::typeNames()
{
    QCOMPARE(ParameterSpec::typeName(Type::Int), QStringLiteral("int"));
    QCOMPARE(ParameterSpec::typeName(Type::Double), QStringLiteral("double"));
    QCOMPARE(ParameterSpec::typeName(Type::Bool), QStringLiteral("bool"));
    QCOMPARE(ParameterSpec::typeName(Type::String), QStringLiteral("string"));
    QCOMPARE(ParameterSpec::typeName(Type::Color), QStringLiteral("color"));
    QCOMPARE(ParameterSpec::typeName(Type::Enum), QStringLiteral("enum"));
}

void TestParameterSchema::readsEveryType()
{
    const ParameterSchema schema = schemaOf(R"([
        {"name": "iterations", "type": "int", "default": 10, "min": 1, "max": 100,
         "label": "Iterations", "description": "Relaxation steps"},
        {"name": "sigma", "type": "double", "default": 0.5, "min": 0},
        {"name": "smooth", "type": "bool", "default": true},
        {"name": "title", "type": "string", "default": "hello"},
        {"name": "color", "type": "color", "default": "#FF8000"},
        {"name": "mode", "type": "enum", "default": "b", "choices": ["a", "b", "c"]}
    ])");
    QCOMPARE(schema.specs().size(), 6);

    const ParameterSpec *iterations = schema.find(QStringLiteral("iterations"));
    QVERIFY(iterations);
    QCOMPARE(iterations->type, Type::Int);
    QCOMPARE(iterations->defaultValue.typeId(), int(QMetaType::Int));
    QCOMPARE(iterations->defaultValue.toInt(), 10);
    QCOMPARE(iterations->minimum, QVariant(1));
    QCOMPARE(iterations->maximum, QVariant(100));
    QCOMPARE(iterations->label, QStringLiteral("Iterations"));
    QCOMPARE(iterations->description, QStringLiteral("Relaxation steps"));

    const ParameterSpec *sigma = schema.find(QStringLiteral("sigma"));
    QVERIFY(sigma);
    QCOMPARE(sigma->type, Type::Double);
    QCOMPARE(sigma->defaultValue, QVariant(0.5));
    QCOMPARE(sigma->minimum, QVariant(0.0));
    QVERIFY(!sigma->maximum.isValid());

    QCOMPARE(schema.find(QStringLiteral("smooth"))->defaultValue, QVariant(true));
    QCOMPARE(schema.find(QStringLiteral("title"))->defaultValue, QVariant(QStringLiteral("hello")));
    // Colours are normalised to lower case.
    QCOMPARE(schema.find(QStringLiteral("color"))->defaultValue,
             QVariant(QStringLiteral("#ff8000")));
    const ParameterSpec *mode = schema.find(QStringLiteral("mode"));
    QCOMPARE(mode->type, Type::Enum);
    QCOMPARE(mode->choices, (QStringList{QStringLiteral("a"), QStringLiteral("b"),
                                         QStringLiteral("c")}));
    QCOMPARE(mode->defaultValue, QVariant(QStringLiteral("b")));
    QVERIFY(!schema.find(QStringLiteral("nope")));

    const QVariantMap defaults = schema.defaults();
    QCOMPARE(defaults.size(), 6);
    QCOMPARE(defaults.value(QStringLiteral("iterations")), QVariant(10));
    QCOMPARE(defaults.value(QStringLiteral("mode")), QVariant(QStringLiteral("b")));
    // Declaration order is kept.
    QCOMPARE(schema.specs().at(4).name, QStringLiteral("color"));
}

void TestParameterSchema::labelDefaultsToName()
{
    QCOMPARE(specOf(R"({"name": "radius", "type": "double", "default": 1})").label,
             QStringLiteral("radius"));
    QCOMPARE(specOf(R"({"name": "radius", "type": "double", "default": 1, "label": ""})").label,
             QStringLiteral("radius"));
}

void TestParameterSchema::absentParametersAreEmpty()
{
    QString error;
    auto schema = ParameterSchema::fromJson(QJsonValue(QJsonValue::Undefined), &error);
    QVERIFY(schema);
    QVERIFY(schema->specs().isEmpty());
    schema = ParameterSchema::fromJson(QJsonArray(), &error);
    QVERIFY(schema);
    QVERIFY(schema->specs().isEmpty());
    QVERIFY(schema->defaults().isEmpty());
}

void TestParameterSchema::refusesBadSchemas_data()
{
    QTest::addColumn<QString>("json");
    QTest::addColumn<QString>("error");
    const auto row = [](const char *name, const char *json, const char *error) {
        QTest::newRow(name) << QString::fromUtf8(json) << QString::fromUtf8(error);
    };
    row("not an array", R"({"name": "a"})", "parameters: must be an array of objects");
    row("entry not an object", R"([1])", "parameters[0]: must be an object");
    row("unknown key", R"([{"name": "a", "type": "int", "default": 1, "maximum": 3}])",
        "parameters[0]: unknown key \"maximum\"; known keys are name, type, default, min, max, "
        "label, description, choices");
    row("missing name", R"([{"type": "int", "default": 1}])", "parameters[0].name: missing");
    row("empty name", R"([{"name": "", "type": "int", "default": 1}])",
        "parameters[0].name: must be a non-empty string");
    row("name not a string", R"([{"name": 3, "type": "int", "default": 1}])",
        "parameters[0].name: must be a non-empty string");
    row("name with a space", R"([{"name": "a b", "type": "int", "default": 1}])",
        "parameters[0].name: \"a b\" must start with a letter and hold only ASCII letters, "
        "digits, '_', '-' and '.'");
    row("duplicate name",
        R"([{"name": "a", "type": "int", "default": 1}, {"name": "b", "type": "int", "default": 1},
            {"name": "a", "type": "double", "default": 1}])",
        "parameters[2].name: \"a\" is already declared by parameters[0]");
    row("missing type", R"([{"name": "a", "default": 1}])", "parameters[0].type: missing");
    row("unknown type", R"([{"name": "a", "type": "float", "default": 1}])",
        "parameters[0].type: unknown type \"float\"; expected one of int, double, bool, string, "
        "color, enum");
    row("missing default", R"([{"name": "a", "type": "int"}])", "parameters[0].default: missing");
    row("default above max",
        R"([{"name": "a", "type": "int", "default": 1}, {"name": "b", "type": "bool", "default": true},
            {"name": "size", "type": "int", "default": 300, "min": 1, "max": 100}])",
        "parameters[2].default: 300 is above max 100");
    row("default below min", R"([{"name": "a", "type": "double", "default": -0.5, "min": 0}])",
        "parameters[0].default: -0.5 is below min 0");
    row("int default not integral", R"([{"name": "a", "type": "int", "default": 2.5}])",
        "parameters[0].default: 2.5 is not an integer");
    row("int default as string", R"([{"name": "a", "type": "int", "default": "3"}])",
        "parameters[0].default: expected a number (type int), got \"3\"");
    row("bool default as string", R"([{"name": "a", "type": "bool", "default": "yes"}])",
        "parameters[0].default: expected true or false (type bool), got \"yes\"");
    row("string default as number", R"([{"name": "a", "type": "string", "default": 4}])",
        "parameters[0].default: expected a string (type string), got 4");
    row("colour by name", R"([{"name": "a", "type": "color", "default": "red"}])",
        "parameters[0].default: expected a colour #rrggbb or #rrggbbaa, got \"red\"");
    row("colour too short", R"([{"name": "a", "type": "color", "default": "#fff"}])",
        "parameters[0].default: expected a colour #rrggbb or #rrggbbaa, got \"#fff\"");
    row("colour not hex", R"([{"name": "a", "type": "color", "default": "#00gg00"}])",
        "parameters[0].default: expected a colour #rrggbb or #rrggbbaa, got \"#00gg00\"");
    row("enum without choices", R"([{"name": "a", "type": "enum", "default": "x"}])",
        "parameters[0].choices: missing (enum parameters list their choices)");
    row("enum empty choices", R"([{"name": "a", "type": "enum", "default": "x", "choices": []}])",
        "parameters[0].choices: must be a non-empty array of strings");
    row("enum choice not a string",
        R"([{"name": "a", "type": "enum", "default": "x", "choices": ["x", 2]}])",
        "parameters[0].choices[1]: must be a non-empty string");
    row("enum choice twice",
        R"([{"name": "a", "type": "enum", "default": "x", "choices": ["x", "y", "x"]}])",
        "parameters[0].choices[2]: \"x\" is listed twice");
    row("enum default not a choice",
        R"([{"name": "a", "type": "enum", "default": "big", "choices": ["small", "large"]}])",
        "parameters[0].default: \"big\" is not one of small, large");
    row("choices on an int", R"([{"name": "a", "type": "int", "default": 1, "choices": ["1"]}])",
        "parameters[0].choices: only enum parameters take choices");
    row("range on a string", R"([{"name": "a", "type": "string", "default": "x", "min": 0}])",
        "parameters[0].min: only int and double parameters take min and max");
    row("min not a number", R"([{"name": "a", "type": "double", "default": 1, "min": "0"}])",
        "parameters[0].min: must be a number");
    row("int max not integral", R"([{"name": "a", "type": "int", "default": 1, "max": 9.5}])",
        "parameters[0].max: 9.5 is not an integer");
    row("max below min", R"([{"name": "a", "type": "int", "default": 5, "min": 5, "max": 1}])",
        "parameters[0].max: 1 is below min 5");
    row("label not a string", R"([{"name": "a", "type": "int", "default": 1, "label": 2}])",
        "parameters[0].label: must be a string");
}

void TestParameterSchema::refusesBadSchemas()
{
    QFETCH(QString, json);
    QFETCH(QString, error);
    QString actual;
    const auto schema = ParameterSchema::fromJson(parseJson(json.toUtf8().constData()), &actual);
    QVERIFY(!schema);
    QCOMPARE(actual, error);
    // A null error pointer is allowed.
    QVERIFY(!ParameterSchema::fromJson(parseJson(json.toUtf8().constData()), nullptr));
}

void TestParameterSchema::coerces_data()
{
    QTest::addColumn<QString>("spec");
    QTest::addColumn<QVariant>("input");
    QTest::addColumn<QVariant>("expected"); // invalid: refused
    QTest::addColumn<QString>("error");

    const QString intSpec =
        QStringLiteral(R"({"name": "n", "type": "int", "default": 10, "min": 1, "max": 100})");
    const QString doubleSpec =
        QStringLiteral(R"({"name": "x", "type": "double", "default": 0.5, "min": 0, "max": 1})");
    const QString boolSpec = QStringLiteral(R"({"name": "b", "type": "bool", "default": false})");
    const QString stringSpec = QStringLiteral(R"({"name": "s", "type": "string", "default": ""})");
    const QString colorSpec =
        QStringLiteral(R"({"name": "c", "type": "color", "default": "#000000"})");
    const QString enumSpec = QStringLiteral(
        R"({"name": "e", "type": "enum", "default": "fill", "choices": ["fill", "outline"]})");
    const QVariant refused;
    const auto s = [](const char *text) { return QVariant(QString::fromUtf8(text)); };

    QTest::newRow("int from string") << intSpec << s("3") << QVariant(3) << QString();
    QTest::newRow("int from padded string") << intSpec << s(" 42 ") << QVariant(42) << QString();
    QTest::newRow("int from int") << intSpec << QVariant(7) << QVariant(7) << QString();
    QTest::newRow("int from longlong (JSON)")
        << intSpec << QVariant(qlonglong(8)) << QVariant(8) << QString();
    QTest::newRow("int from integral double") << intSpec << QVariant(9.0) << QVariant(9)
                                              << QString();
    QTest::newRow("int from fraction string")
        << intSpec << s("3.5") << refused << QStringLiteral("expected an integer, got \"3.5\"");
    QTest::newRow("int from fraction")
        << intSpec << QVariant(3.5) << refused << QStringLiteral("3.5 is not an integer");
    QTest::newRow("int from word")
        << intSpec << s("abc") << refused << QStringLiteral("expected an integer, got \"abc\"");
    QTest::newRow("int from bool")
        << intSpec << QVariant(true) << refused << QStringLiteral("expected an integer, got true");
    QTest::newRow("int above max")
        << intSpec << s("150") << refused << QStringLiteral("150 is above max 100");
    QTest::newRow("int below min")
        << intSpec << QVariant(0) << refused << QStringLiteral("0 is below min 1");
    QTest::newRow("int at bounds") << intSpec << s("100") << QVariant(100) << QString();

    QTest::newRow("double from string") << doubleSpec << s("0.25") << QVariant(0.25) << QString();
    QTest::newRow("double from exponent") << doubleSpec << s("1e-1") << QVariant(0.1)
                                          << QString();
    QTest::newRow("double from int") << doubleSpec << QVariant(1) << QVariant(1.0) << QString();
    QTest::newRow("double with comma")
        << doubleSpec << s("0,5") << refused << QStringLiteral("expected a number, got \"0,5\"");
    QTest::newRow("double nan")
        << doubleSpec << s("nan") << refused << QStringLiteral("\"nan\" is not a finite number");
    QTest::newRow("double above max")
        << doubleSpec << s("1.5") << refused << QStringLiteral("1.5 is above max 1");
    QTest::newRow("double below min")
        << doubleSpec << QVariant(-0.1) << refused << QStringLiteral("-0.1 is below min 0");

    QTest::newRow("bool true") << boolSpec << s("true") << QVariant(true) << QString();
    QTest::newRow("bool TRUE") << boolSpec << s("TRUE") << QVariant(true) << QString();
    QTest::newRow("bool false") << boolSpec << s("false") << QVariant(false) << QString();
    QTest::newRow("bool 1") << boolSpec << s("1") << QVariant(true) << QString();
    QTest::newRow("bool 0") << boolSpec << s("0") << QVariant(false) << QString();
    QTest::newRow("bool from bool") << boolSpec << QVariant(true) << QVariant(true) << QString();
    QTest::newRow("bool yes") << boolSpec << s("yes") << refused
                              << QStringLiteral("expected true, false, 1 or 0, got \"yes\"");
    QTest::newRow("bool 2") << boolSpec << QVariant(2) << refused
                            << QStringLiteral("expected true, false, 1 or 0, got 2");

    QTest::newRow("string") << stringSpec << s("hello") << s("hello") << QString();
    QTest::newRow("string from number")
        << stringSpec << QVariant(3) << refused << QStringLiteral("expected a string, got 3");

    QTest::newRow("colour rgb") << colorSpec << s("#FF0000") << s("#ff0000") << QString();
    QTest::newRow("colour rgba") << colorSpec << s("#ff000080") << s("#ff000080") << QString();
    QTest::newRow("colour from QColor")
        << colorSpec << QVariant(QColor(0, 128, 255)) << s("#0080ff") << QString();
    QTest::newRow("colour from translucent QColor")
        << colorSpec << QVariant(QColor(0, 128, 255, 16)) << s("#0080ff10") << QString();
    QTest::newRow("colour by name")
        << colorSpec << s("red") << refused
        << QStringLiteral("expected a colour #rrggbb or #rrggbbaa, got \"red\"");
    QTest::newRow("colour short")
        << colorSpec << s("#f00") << refused
        << QStringLiteral("expected a colour #rrggbb or #rrggbbaa, got \"#f00\"");
    QTest::newRow("colour bad digit")
        << colorSpec << s("#ff00zz") << refused
        << QStringLiteral("expected a colour #rrggbb or #rrggbbaa, got \"#ff00zz\"");

    QTest::newRow("enum choice") << enumSpec << s("outline") << s("outline") << QString();
    QTest::newRow("enum wrong case")
        << enumSpec << s("Fill") << refused << QStringLiteral("\"Fill\" is not one of fill, outline");
}

void TestParameterSchema::coerces()
{
    QFETCH(QString, spec);
    QFETCH(QVariant, input);
    QFETCH(QVariant, expected);
    QFETCH(QString, error);

    const ParameterSpec parameter = specOf(spec.toUtf8().constData());
    QString actualError;
    const std::optional<QVariant> value = parameter.coerce(input, &actualError);
    if (!expected.isValid()) {
        QVERIFY2(!value, qPrintable(value ? value->toString() : QString()));
        QCOMPARE(actualError, error);
        return;
    }
    QVERIFY2(value, qPrintable(actualError));
    QCOMPARE(value->typeId(), expected.typeId());
    QCOMPARE(*value, expected);
}

void TestParameterSchema::resolvesOverDefaults()
{
    const ParameterSchema schema = schemaOf(R"([
        {"name": "color", "type": "color", "default": "#000000"},
        {"name": "opacity", "type": "double", "default": 1, "min": 0, "max": 1}
    ])");
    QString error;
    const auto resolved = schema.resolve({{QStringLiteral("opacity"), QStringLiteral("0.5")}},
                                         &error);
    QVERIFY2(resolved, qPrintable(error));
    QCOMPARE(resolved->value(QStringLiteral("color")), QVariant(QStringLiteral("#000000")));
    QCOMPARE(resolved->value(QStringLiteral("opacity")), QVariant(0.5));
    QCOMPARE(resolved->size(), 2);

    const auto defaults = schema.resolve({}, &error);
    QVERIFY(defaults);
    QCOMPARE(*defaults, schema.defaults());
}

void TestParameterSchema::resolveRefusesUnknownNames()
{
    const ParameterSchema schema = schemaOf(R"([
        {"name": "color", "type": "color", "default": "#000000"},
        {"name": "opacity", "type": "double", "default": 1, "min": 0, "max": 1}
    ])");
    QString error;
    QVERIFY(!schema.resolve({{QStringLiteral("colour"), QStringLiteral("#ffffff")}}, &error));
    QCOMPARE(error,
             QStringLiteral("unknown parameter \"colour\"; valid parameters: color, opacity"));

    QVERIFY(!ParameterSchema().resolve({{QStringLiteral("x"), 1}}, &error));
    QCOMPARE(error, QStringLiteral("unknown parameter \"x\"; this plugin takes no parameters"));
}

void TestParameterSchema::resolveRefusesBadValues()
{
    const ParameterSchema schema = schemaOf(R"([
        {"name": "opacity", "type": "double", "default": 1, "min": 0, "max": 1}
    ])");
    QString error;
    QVERIFY(!schema.resolve({{QStringLiteral("opacity"), QStringLiteral("2")}}, &error));
    QCOMPARE(error, QStringLiteral("parameter \"opacity\": 2 is above max 1"));
}

void TestParameterSchema::roundTripsThroughJson()
{
    const ParameterSchema schema = schemaOf(R"([
        {"name": "iterations", "type": "int", "default": 10, "min": 1, "max": 100, "label": "It"},
        {"name": "sigma", "type": "double", "default": 0.5, "description": "blur"},
        {"name": "smooth", "type": "bool", "default": true},
        {"name": "title", "type": "string", "default": "hello"},
        {"name": "color", "type": "color", "default": "#ff8000"},
        {"name": "mode", "type": "enum", "default": "b", "choices": ["a", "b"]}
    ])");
    QString error;
    const auto again = ParameterSchema::fromJson(schema.toJson(), &error);
    QVERIFY2(again, qPrintable(error));
    QCOMPARE(again->specs(), schema.specs());
    const QJsonObject first = schema.toJson().at(0).toObject();
    QCOMPARE(first.value(QStringLiteral("max")).toInt(), 100);
    QCOMPARE(first.value(QStringLiteral("label")).toString(), QStringLiteral("It"));
    QVERIFY(!schema.toJson().at(1).toObject().contains(QStringLiteral("min")));
}

void TestParameterSchema::parameterColor()
{
    using callipack::stages::parameterColor;
    QCOMPARE(parameterColor(QStringLiteral("#ff000080")), QColor(255, 0, 0, 128));
    QCOMPARE(parameterColor(QStringLiteral("#00FF00")), QColor(0, 255, 0, 255));
    QCOMPARE(parameterColor(QVariant(QColor(Qt::blue))), QColor(Qt::blue));
    QVERIFY(!parameterColor(QStringLiteral("red")).isValid());
    QVERIFY(!parameterColor(QVariant(3)).isValid());
}

QTEST_GUILESS_MAIN(TestParameterSchema)
#include "tst_parameter_schema.moc"
