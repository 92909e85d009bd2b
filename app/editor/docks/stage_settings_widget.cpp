// SPDX-License-Identifier: GPL-3.0-or-later
#include "docks/stage_settings_widget.h"
#include "plugin_text.h"

#include "docks/parameter_form.h"

#include <callipack/commands/project_commands.h>
#include <callipack/plugins/plugin_registry.h>

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QUndoStack>
#include <QVBoxLayout>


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
    case plugins::Stage::Judge: return StageSettingsWidget::tr("Judge");
    }
    return {};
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
                                 plugins::Stage::Matcher, plugins::Stage::Judge, plugins::Stage::RenderStyle}) {
        for (const QString &id : registry.loadedIds(stage)) {
            const plugins::PluginInfo *info = registry.info(id);
            m_pluginCombo->addItem(tr("%1: %2").arg(stageTitle(stage), pluginText(info->name)), id);
            m_pluginCombo->setItemData(m_pluginCombo->count() - 1, pluginText(info->description), Qt::ToolTipRole);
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

    m_form = new ParameterForm;
    connect(m_form, &ParameterForm::valueEdited, this, &StageSettingsWidget::pushValue);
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

QWidget *StageSettingsWidget::editor(const QString &name) const
{
    return m_form->editor(name);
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
    const plugins::PluginInfo *info = m_registry.info(currentPlugin());
    m_descriptionLabel->setText(info ? pluginText(info->description) : QString());
    m_descriptionLabel->setVisible(info && !info->description.isEmpty());
    m_form->setSchema(info ? info->parameters : stages::ParameterSchema(), info != nullptr);
    refreshValues();
}

void StageSettingsWidget::refreshValues()
{
    const QVariantMap overrides = m_project ? m_project->stageParameters(currentPlugin()) : QVariantMap();
    const QStringList names = overrides.keys();
    m_form->setValues(overrides, QSet<QString>(names.begin(), names.end()), m_project != nullptr);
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
    const ParameterSpec *spec = m_form->schema().find(name);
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
    Q_EMIT settingsChanged(pluginId);
    // Bold labels follow the overrides; the editors already show the value.
    refreshValues();
}

void StageSettingsWidget::resetToDefaults()
{
    if (!m_project || !m_stack || m_project->stageParameters(currentPlugin()).isEmpty())
        return;
    m_gestureOpen = false;
    m_stack->push(new commands::SetStageParametersCommand(m_project, currentPlugin(), {}, true));
    Q_EMIT settingsChanged(currentPlugin());
}

} // namespace callipack::app
