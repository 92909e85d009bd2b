// SPDX-License-Identifier: GPL-3.0-or-later
#include "docks/parameter_form.h"
#include "plugin_text.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>

#include <cmath>
#include <limits>

namespace callipack::app {

namespace {

using stages::ParameterSpec;

QIcon swatch(const QColor &color)
{
    QPixmap pixmap(28, 14);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    // A checkerboard under translucent colours.
    for (int y = 0; y < 14; y += 7)
        for (int x = 0; x < 28; x += 7)
            painter.fillRect(x, y, 7, 7, ((x + y) / 7) % 2 ? Qt::lightGray : Qt::white);
    painter.fillRect(pixmap.rect(), color);
    painter.setPen(Qt::darkGray);
    painter.drawRect(pixmap.rect().adjusted(0, 0, -1, -1));
    return QIcon(pixmap);
}

// Decimals enough to show the default and the bounds exactly (at most 6).
int decimalsFor(const ParameterSpec &spec)
{
    int decimals = 2;
    for (const QVariant &v : {spec.defaultValue, spec.minimum, spec.maximum}) {
        if (!v.isValid())
            continue;
        const double d = v.toDouble();
        for (int k = decimals; k <= 6; ++k) {
            const double scaled = d * std::pow(10.0, k);
            if (std::abs(scaled - std::round(scaled)) < 1e-6) {
                decimals = std::max(decimals, k);
                break;
            }
        }
    }
    return std::min(decimals, 6);
}

} // namespace

ParameterForm::ParameterForm(QWidget *parent) : QWidget(parent)
{
    m_layout = new QFormLayout(this);
    m_layout->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
}

QString ParameterForm::displayValue(const ParameterSpec &spec, const QVariant &value)
{
    if (spec.type == ParameterSpec::Type::Bool)
        return value.toBool() ? tr("on") : tr("off");
    return value.toString();
}

void ParameterForm::setSchema(const stages::ParameterSchema &schema, bool hasPlugin)
{
    while (m_layout->rowCount() > 0)
        m_layout->removeRow(0);
    m_editors.clear();
    m_labels.clear();
    m_values.clear();
    m_schema = schema;
    for (const ParameterSpec &spec : m_schema.specs()) {
        QWidget *editor = createEditor(spec);
        editor->setObjectName(spec.name);
        auto *label = new QLabel(spec.label.isEmpty() ? spec.name : pluginText(spec.label));
        label->setBuddy(editor);
        const QString tip = spec.description.isEmpty()
            ? tr("Default: %1").arg(displayValue(spec, spec.defaultValue))
            : tr("%1\nDefault: %2").arg(pluginText(spec.description), displayValue(spec, spec.defaultValue));
        label->setToolTip(tip);
        editor->setToolTip(tip);
        m_layout->addRow(label, editor);
        m_editors.insert(spec.name, editor);
        m_labels.insert(spec.name, label);
    }
    if (m_schema.specs().isEmpty() && hasPlugin)
        m_layout->addRow(new QLabel(tr("This plugin has no settings.")));
}

QVariant ParameterForm::shownValue(const QString &name) const
{
    const ParameterSpec *spec = m_schema.find(name);
    if (!spec)
        return {};
    const auto it = m_values.constFind(name);
    if (it != m_values.constEnd()) {
        QString error;
        if (const std::optional<QVariant> v = spec->coerce(it.value(), &error))
            return *v;
    }
    return spec->defaultValue;
}

void ParameterForm::setValues(const QVariantMap &values, const QSet<QString> &overridden, bool enabled)
{
    m_values = values;
    for (const ParameterSpec &spec : m_schema.specs()) {
        QWidget *editor = m_editors.value(spec.name);
        if (!editor)
            continue;
        const QSignalBlocker blocker(editor);
        const QVariant value = shownValue(spec.name);
        // The field being typed in keeps its text while the value it shows is the model's: the
        // refresh after "7" must not rewrite it to "7.00" before ".5" comes (issue 18).
        const bool typing = spec.name == m_editing;
        if (auto *spin = qobject_cast<QSpinBox *>(editor)) {
            if (!(typing && spin->value() == value.toInt()))
                spin->setValue(value.toInt());
        } else if (auto *dspin = qobject_cast<QDoubleSpinBox *>(editor)) {
            if (!(typing && dspin->value() == dspin->valueFromText(dspin->textFromValue(value.toDouble()))))
                dspin->setValue(value.toDouble());
        }
        else if (auto *check = qobject_cast<QCheckBox *>(editor))
            check->setChecked(value.toBool());
        else if (auto *combo = qobject_cast<QComboBox *>(editor))
            combo->setCurrentIndex(combo->findText(value.toString()));
        else if (auto *button = qobject_cast<QToolButton *>(editor)) {
            button->setIcon(swatch(stages::parameterColor(value)));
            button->setText(value.toString());
        } else if (auto *edit = qobject_cast<QLineEdit *>(editor))
            edit->setText(value.toString());
        editor->setEnabled(enabled);
        if (QLabel *label = m_labels.value(spec.name)) {
            QFont font = label->font();
            font.setBold(overridden.contains(spec.name));
            label->setFont(font);
        }
    }
}

QWidget *ParameterForm::createEditor(const ParameterSpec &spec)
{
    const QString name = spec.name;
    auto edited = [this, name](const QVariant &v, bool commit) {
        m_values.insert(name, v);
        // The refresh this edit causes leaves the field being edited as it is (below).
        const QString outer = m_editing;
        m_editing = name;
        Q_EMIT valueEdited(name, v, commit);
        m_editing = outer;
    };
    switch (spec.type) {
    case ParameterSpec::Type::Int: {
        auto *spin = new QSpinBox;
        spin->setRange(spec.minimum.isValid() ? spec.minimum.toInt() : std::numeric_limits<int>::min(),
                       spec.maximum.isValid() ? spec.maximum.toInt() : std::numeric_limits<int>::max());
        connect(spin, &QSpinBox::valueChanged, this, [edited](int v) { edited(v, false); });
        connect(spin, &QSpinBox::editingFinished, this, [edited, spin] { edited(spin->value(), true); });
        return spin;
    }
    case ParameterSpec::Type::Double: {
        auto *spin = new QDoubleSpinBox;
        spin->setDecimals(decimalsFor(spec));
        spin->setRange(spec.minimum.isValid() ? spec.minimum.toDouble() : -1e9,
                       spec.maximum.isValid() ? spec.maximum.toDouble() : 1e9);
        const double span = spin->maximum() - spin->minimum();
        spin->setSingleStep(span <= 2.0 ? 0.05 : span <= 20.0 ? 0.1 : 1.0);
        connect(spin, &QDoubleSpinBox::valueChanged, this, [edited](double v) { edited(v, false); });
        connect(spin, &QDoubleSpinBox::editingFinished, this, [edited, spin] { edited(spin->value(), true); });
        return spin;
    }
    case ParameterSpec::Type::Bool: {
        auto *check = new QCheckBox;
        connect(check, &QCheckBox::toggled, this, [edited](bool on) { edited(on, true); });
        return check;
    }
    case ParameterSpec::Type::Enum: {
        auto *combo = new QComboBox;
        combo->addItems(spec.choices);
        connect(combo, &QComboBox::currentTextChanged, this, [edited](const QString &text) { edited(text, true); });
        return combo;
    }
    case ParameterSpec::Type::Color: {
        auto *button = new QToolButton;
        button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
        button->setIconSize(QSize(28, 14));
        connect(button, &QToolButton::clicked, this, [this, name] { chooseColor(name); });
        return button;
    }
    case ParameterSpec::Type::String: {
        auto *edit = new QLineEdit;
        connect(edit, &QLineEdit::editingFinished, this, [edited, edit] { edited(edit->text(), true); });
        return edit;
    }
    }
    return new QWidget;
}

void ParameterForm::chooseColor(const QString &name)
{
    const ParameterSpec *spec = m_schema.find(name);
    if (!spec)
        return;
    const QColor color = QColorDialog::getColor(stages::parameterColor(shownValue(name)), this,
                                                tr("Choose %1").arg(spec->label.isEmpty() ? name : pluginText(spec->label)),
                                                QColorDialog::ShowAlphaChannel);
    if (!color.isValid())
        return;
    const QString value = color.alpha() == 255
        ? color.name(QColor::HexRgb)
        : color.name(QColor::HexRgb) + QStringLiteral("%1").arg(color.alpha(), 2, 16, QLatin1Char('0'));
    m_values.insert(name, value);
    if (auto *button = qobject_cast<QToolButton *>(m_editors.value(name))) {
        button->setIcon(swatch(color));
        button->setText(value);
    }
    Q_EMIT valueEdited(name, value, true);
}

} // namespace callipack::app
