// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/model/project.h>
#include <callipack/stages/parameters.h>

#include <QHash>
#include <QPointer>
#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;
class QUndoStack;

namespace callipack::plugins { class PluginRegistry; }

namespace callipack::app {

class ParameterForm;

/// The "Stage settings" dock's contents: a combo of the loaded stage plugins (subdivide, warp,
/// match, style) and a form generated from the chosen plugin's ParameterSchema, showing the
/// project's overrides over the defaults (overridden labels in bold). Every change pushes a
/// SetStageParametersCommand; spin-box edits merge while typing or dragging (commit = false)
/// and close on editingFinished (commit = true). The form follows undo and redo.
class StageSettingsWidget : public QWidget
{
    Q_OBJECT
public:
    /// A form over the plugins of `registry` (which must outlive it), editing nothing until
    /// setProject().
    explicit StageSettingsWidget(const plugins::PluginRegistry &registry, QWidget *parent = nullptr);
    ~StageSettingsWidget() override;

    /// Edits `project`'s stage parameters through `stack` (nullptr for neither).
    void setProject(model::Project *project, QUndoStack *stack);

    /// The plugin whose parameters the form shows ("" when no stage plugin is loaded).
    QString currentPlugin() const;
    /// Shows a plugin's parameters; false when it is not in the combo.
    bool setCurrentPlugin(const QString &pluginId);
    /// The editor of a parameter of the current plugin (objectName = the parameter's name), or
    /// nullptr.
    QWidget *editor(const QString &name) const;

Q_SIGNALS:
    /// The user changed a plugin's settings (an edit, a step of a spin-box drag, Reset to
    /// Defaults): what the stage made from the old ones is out of date.
    void settingsChanged(const QString &pluginId);

private:
    void rebuildForm();
    void refreshValues();
    void onProjectChanged(model::Project::Parts parts);
    void pushValue(const QString &name, const QVariant &value, bool commit);
    void resetToDefaults();

    const plugins::PluginRegistry &m_registry;
    QPointer<model::Project> m_project;
    QUndoStack *m_stack = nullptr;
    QMetaObject::Connection m_connection;

    QComboBox *m_pluginCombo = nullptr;
    QLabel *m_descriptionLabel = nullptr;
    ParameterForm *m_form = nullptr;
    QPushButton *m_resetButton = nullptr;
    bool m_pushing = false;     // our own command is being applied: the form already shows it
    bool m_gestureOpen = false; // the last push was commit = false
};

} // namespace callipack::app
