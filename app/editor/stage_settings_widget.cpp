// SPDX-License-Identifier: GPL-3.0-or-later
#include "stage_settings_widget.h"

#include <callipack/commands/project_commands.h>
#include <callipack/plugins/plugin_registry.h>

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace callipack::app {

namespace {

using stages::ParameterSpec;

QString stageTitle(plugins::Stage stage)
{
    switch (stage) {
    case plugins::Stage::Subdivider: return StageSettingsWidget::tr("Subdivide");
    case plugins::Stage::Warper: return StageSettingsWidget::tr("Warp");
    case plugins::Stage::Matcher: return StageSettingsWidget::tr("Match");
    case plugins::Stage::RenderStyle: return StageSettingsWidget::tr("Style");
    case plugins::Stage::Segmenter: return StageSettingsWidget::tr("Segment");
    }
    return {};
}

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

QString displayValue(const ParameterSpec &spec, const QVariant &value)
{
    switch (spec.type) {
    case ParameterSpec::Type::Bool:
        return value.toBool() ? StageSettingsWidget::tr("on") : StageSettingsWidget::tr("off");
    default:
        return value.toString();
    }
}

} // namespace

StageSettingsWidget::StageSettingsWidget(const plugins::PluginRegistry &registry, QWidget *parent)
    : QWidget(parent), m_registry(registry)
{
    setObjectName(QStringLiteral("stageSettings"));
    m_pluginCombo = new QComboBox(this);
    m_pluginCombo->setObjectName(QStringLiteral("stagePluginCombo"));
    m_pluginCombo->setToolTip(tr("The stage plugin whose settings the form shows"));
    for (plugins::Stage stage : {plugins::Stage::Subdivider, plugins::Stage::Warper,
                                 plugins::Stage::Matcher, plugins::Stage::RenderStyle}) {
        for (const QString &id : registry.loadedIds(stage)) {
            const plugins::PluginInfo *info = registry.info(id);
            m_pluginCombo->addItem(tr("%1: %2").arg(stageTitle(stage), info->name), id);
            m_pluginCombo->setItemData(m_pluginCombo->count() - 1, info->description, Qt::ToolTipRole);
        }
    }
    if (m_pluginCombo->count() == 0) {
        m_pluginCombo->addItem(tr("No stage plugin is loaded"));
        m_pluginCombo->setEnabled(false);
    }

    m_descriptionLabel = new QLabel(this);
    m_descriptionLabel->setObjectName(QStringLiteral("stageDescription"));
    m_descriptionLabel->setWordWrap(true);
    m_descriptionLabel->setForegroundRole(QPalette::PlaceholderText);

    m_form = new QWidget;
    m_formLayout = new QFormLayout(m_form);
    m_formLayout->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    auto *scroll = new QScrollArea(this);
    scroll->setWidget(m_form);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);

    m_resetButton = new QPushButton(tr("Reset to Defaults"), this);
    m_resetButton->setObjectName(QStringLiteral("resetStageParameters"));
    m_resetButton->setToolTip(tr("Drop this plugin's settings saved in the project"));
    connect(m_resetButton, &QPushButton::clicked, this, &StageSettingsWidget::resetToDefaults);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_pluginCombo);
    layout->addWidget(m_descriptionLabel);
    layout->addWidget(scroll, 1);
    auto *buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(m_resetButton);
    layout->addLayout(buttons);

    connect(m_pluginCombo, &QComboBox::currentIndexChanged, this, &StageSettingsWidget::rebuildForm);
    rebuildForm();
}

StageSettingsWidget::~StageSettingsWidget()
{
    disconnect(m_connection);
}

void StageSettingsWidget::setProject(model::Project *project, QUndoStack *stack)
{
    disconnect(m_connection);
    m_project = project;
    m_stack = stack;
    m_gestureOpen = false;
    if (m_project)
        m_connection = connect(m_project, &model::Project::changed, this,
                               &StageSettingsWidget::onProjectChanged);
    refreshValues();
}

QString StageSettingsWidget::currentPlugin() const
{
    return m_pluginCombo->currentData().toString();
}

bool StageSettingsWidget::setCurrentPlugin(const QString &pluginId)
{
    const int index = m_pluginCombo->findData(pluginId);
    if (index < 0)
        return false;
    m_pluginCombo->setCurrentIndex(index);
    return true;
}

void StageSettingsWidget::rebuildForm()
{
    m_gestureOpen = false;
    while (m_formLayout->rowCount() > 0)
        m_formLayout->removeRow(0);
    m_editors.clear();
    m_labels.clear();
    const plugins::PluginInfo *info = m_registry.info(currentPlugin());
    m_schema = info ? info->parameters : stages::ParameterSchema();
    m_descriptionLabel->setText(info ? info->description : QString());
    m_descriptionLabel->setVisible(info && !info->description.isEmpty());
    for (const ParameterSpec &spec : m_schema.specs()) {
        QWidget *editor = createEditor(spec);
        editor->setObjectName(spec.name);
        auto *label = new QLabel(spec.label.isEmpty() ? spec.name : spec.label);
        label->setBuddy(editor);
        const QString tip = spec.description.isEmpty()
            ? tr("Default: %1").arg(displayValue(spec, spec.defaultValue))
            : tr("%1\nDefault: %2").arg(spec.description, displayValue(spec, spec.defaultValue));
        label->setToolTip(tip);
        editor->setToolTip(tip);
        m_formLayout->addRow(label, editor);
        m_editors.insert(spec.name, editor);
        m_labels.insert(spec.name, label);
    }
    if (m_schema.specs().isEmpty() && info)
        m_formLayout->addRow(new QLabel(tr("This plugin has no settings.")));
    refreshValues();
}

QWidget *StageSettingsWidget::createEditor(const ParameterSpec &spec)
{
    const QString name = spec.name;
    switch (spec.type) {
    case ParameterSpec::Type::Int: {
        auto *spin = new QSpinBox;
        spin->setRange(spec.minimum.isValid() ? spec.minimum.toInt() : std::numeric_limits<int>::min(),
                       spec.maximum.isValid() ? spec.maximum.toInt() : std::numeric_limits<int>::max());
        connect(spin, &QSpinBox::valueChanged, this, [this, name](int v) { pushValue(name, v, false); });
        connect(spin, &QSpinBox::editingFinished, this,
                [this, name, spin] { pushValue(name, spin->value(), true); });
        return spin;
    }
    case ParameterSpec::Type::Double: {
        auto *spin = new QDoubleSpinBox;
        spin->setDecimals(decimalsFor(spec));
        spin->setRange(spec.minimum.isValid() ? spec.minimum.toDouble() : -1e9,
                       spec.maximum.isValid() ? spec.maximum.toDouble() : 1e9);
        const double span = spin->maximum() - spin->minimum();
        spin->setSingleStep(span <= 2.0 ? 0.05 : span <= 20.0 ? 0.1 : 1.0);
        connect(spin, &QDoubleSpinBox::valueChanged, this,
                [this, name](double v) { pushValue(name, v, false); });
        connect(spin, &QDoubleSpinBox::editingFinished, this,
                [this, name, spin] { pushValue(name, spin->value(), true); });
        return spin;
    }
    case ParameterSpec::Type::Bool: {
        auto *check = new QCheckBox;
        connect(check, &QCheckBox::toggled, this, [this, name](bool on) { pushValue(name, on, true); });
        return check;
    }
    case ParameterSpec::Type::Enum: {
        auto *combo = new QComboBox;
        combo->addItems(spec.choices);
        connect(combo, &QComboBox::currentTextChanged, this,
                [this, name](const QString &text) { pushValue(name, text, true); });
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
        connect(edit, &QLineEdit::editingFinished, this,
                [this, name, edit] { pushValue(name, edit->text(), true); });
        return edit;
    }
    }
    return new QWidget;
}

QVariant StageSettingsWidget::currentValue(const ParameterSpec &spec) const
{
    if (m_project) {
        const QVariantMap overrides = m_project->stageParameters(currentPlugin());
        const auto it = overrides.constFind(spec.name);
        if (it != overrides.constEnd()) {
            QString error;
            if (const std::optional<QVariant> v = spec.coerce(it.value(), &error))
                return *v;
        }
    }
    return spec.defaultValue;
}

void StageSettingsWidget::refreshValues()
{
    const QVariantMap overrides = m_project ? m_project->stageParameters(currentPlugin()) : QVariantMap();
    for (const ParameterSpec &spec : m_schema.specs()) {
        QWidget *editor = m_editors.value(spec.name);
        if (!editor)
            continue;
        const QSignalBlocker blocker(editor);
        const QVariant value = currentValue(spec);
        if (auto *spin = qobject_cast<QSpinBox *>(editor))
            spin->setValue(value.toInt());
        else if (auto *dspin = qobject_cast<QDoubleSpinBox *>(editor))
            dspin->setValue(value.toDouble());
        else if (auto *check = qobject_cast<QCheckBox *>(editor))
            check->setChecked(value.toBool());
        else if (auto *combo = qobject_cast<QComboBox *>(editor))
            combo->setCurrentIndex(combo->findText(value.toString()));
        else if (auto *button = qobject_cast<QToolButton *>(editor)) {
            button->setIcon(swatch(stages::parameterColor(value)));
            button->setText(value.toString());
        } else if (auto *edit = qobject_cast<QLineEdit *>(editor))
            edit->setText(value.toString());
        editor->setEnabled(m_project != nullptr);
        if (QLabel *label = m_labels.value(spec.name)) {
            QFont font = label->font();
            font.setBold(overrides.contains(spec.name));
            label->setFont(font);
        }
    }
    m_resetButton->setEnabled(m_project && !overrides.isEmpty());
}

void StageSettingsWidget::onProjectChanged(model::Project::Parts parts)
{
    if (m_pushing || !(parts & model::Project::Part::StageParameters))
        return;
    // Undo, redo or another document: an open gesture cannot continue into it.
    m_gestureOpen = false;
    refreshValues();
}

void StageSettingsWidget::pushValue(const QString &name, const QVariant &value, bool commit)
{
    const ParameterSpec *spec = m_schema.find(name);
    if (!m_project || !m_stack || !spec)
        return;
    QString error;
    const std::optional<QVariant> coerced = spec->coerce(value, &error);
    if (!coerced)
        return; // the editors keep values in range; nothing else reaches here
    const QString pluginId = currentPlugin();
    const QVariantMap before = m_project->stageParameters(pluginId);
    QVariantMap after = before;
    // A value back at its default is no override: the project file stays minimal.
    if (*coerced == spec->defaultValue)
        after.remove(name);
    else
        after.insert(name, *coerced);
    if (after == before && !(commit && m_gestureOpen))
        return;
    m_pushing = true;
    m_stack->push(new commands::SetStageParametersCommand(m_project, pluginId, after, commit));
    m_pushing = false;
    m_gestureOpen = !commit;
    // Bold labels follow the overrides; the editors already show the value.
    const QVariantMap now = m_project->stageParameters(pluginId);
    for (auto it = m_labels.constBegin(); it != m_labels.constEnd(); ++it) {
        QFont font = it.value()->font();
        font.setBold(now.contains(it.key()));
        it.value()->setFont(font);
    }
    m_resetButton->setEnabled(!now.isEmpty());
}

void StageSettingsWidget::resetToDefaults()
{
    if (!m_project || !m_stack || m_project->stageParameters(currentPlugin()).isEmpty())
        return;
    m_gestureOpen = false;
    m_stack->push(new commands::SetStageParametersCommand(m_project, currentPlugin(), {}, true));
}

void StageSettingsWidget::chooseColor(const QString &name)
{
    const ParameterSpec *spec = m_schema.find(name);
    if (!spec)
        return;
    const QColor color = QColorDialog::getColor(stages::parameterColor(currentValue(*spec)), this,
                                                tr("Choose %1").arg(spec->label.isEmpty() ? name : spec->label),
                                                QColorDialog::ShowAlphaChannel);
    if (!color.isValid())
        return;
    const QString value = color.alpha() == 255
        ? color.name(QColor::HexRgb)
        : color.name(QColor::HexRgb) + QStringLiteral("%1").arg(color.alpha(), 2, 16, QLatin1Char('0'));
    pushValue(name, value, true);
    refreshValues();
}

} // namespace callipack::app
