// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/parameters.h>

#include <QHash>
#include <QSet>
#include <QVariantMap>
#include <QWidget>

class QFormLayout;
class QLabel;

namespace callipack::app {

/// A form generated from a plugin's ParameterSchema: one editor per parameter (spin boxes within
/// the schema's bounds, check boxes, choice combos, colour buttons, line edits), its label and
/// tooltip from the schema (with the default). Shows values it is given; overridden ones have
/// bold labels. Edits are reported, never applied: the owner pushes the undo command.
/// Used by the Stage settings dock (a plugin's project settings) and the Style dock (a letter's).
class ParameterForm : public QWidget
{
    Q_OBJECT
public:
    explicit ParameterForm(QWidget *parent = nullptr);

    /// Rebuilds the editors for a schema ("This plugin has no settings." for an empty one when
    /// `hasPlugin`).
    void setSchema(const stages::ParameterSchema &schema, bool hasPlugin = true);
    const stages::ParameterSchema &schema() const { return m_schema; }
    /// Shows `values` (a missing or unusable one shows its default); names in `overridden` get
    /// bold labels. Emits nothing.
    void setValues(const QVariantMap &values, const QSet<QString> &overridden, bool enabled);
    /// The value an editor shows for a parameter (after setValues), coerced to its type.
    QVariant shownValue(const QString &name) const;
    /// The editor of a parameter (objectName = the parameter's name), or nullptr.
    QWidget *editor(const QString &name) const { return m_editors.value(name); }

    /// How a value is shown in tooltips ("on"/"off" for booleans).
    static QString displayValue(const stages::ParameterSpec &spec, const QVariant &value);

Q_SIGNALS:
    /// The user changed a value; `commit` is false while a spin box is being typed in or
    /// dragged (then true once on editingFinished), so the owner can merge the gesture.
    void valueEdited(const QString &name, const QVariant &value, bool commit);

private:
    QWidget *createEditor(const stages::ParameterSpec &spec);
    void chooseColor(const QString &name);

    QFormLayout *m_layout = nullptr;
    stages::ParameterSchema m_schema;
    QHash<QString, QWidget *> m_editors;
    QHash<QString, QLabel *> m_labels;
    QVariantMap m_values;
    QString m_editing; ///< the parameter whose edit is being applied, during valueEdited()
};

} // namespace callipack::app
