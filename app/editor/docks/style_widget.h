// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/model/project.h>

#include <QPointer>
#include <QVector>
#include <QWidget>

#include <functional>

class QComboBox;
class QLabel;
class QPushButton;
class QUndoStack;

namespace callipack::plugins { class PluginRegistry; }

namespace callipack::app {

class ParameterForm;

/// Step 5 (§4), the "Style" dock: the render style of the selected letters — or of every letter
/// when none is selected — chosen among the loaded style plugins, with a form of that style's
/// parameters for those letters. A letter's own values override the style's project settings
/// (Stage settings › Style, which apply to all letters), which override the plugin's defaults;
/// the letter's own ones have bold labels. Also the letters' guide curves (drawn with the
/// Guide Curve tool): their count and Clear Guides. Every change is one undo entry over all the
/// letters it touches; spin-box drags merge.
class StyleWidget : public QWidget
{
    Q_OBJECT
public:
    explicit StyleWidget(const plugins::PluginRegistry &registry, QWidget *parent = nullptr);
    ~StyleWidget() override;

    /// Edits `project`'s letters through `stack` (nullptr for neither).
    void setProject(model::Project *project, QUndoStack *stack);
    /// The letters the dock edits: `letters` (the canvas selection), or all when empty.
    void setSelection(const QVector<int> &letters);
    /// The letters edited now, in order.
    QVector<int> targets() const;

    /// Gives the targets another style (their own parameter values are dropped: they belong to
    /// the old style; guide curves stay). False when nothing changed or the style is not loaded.
    bool setStyle(const QString &styleId);
    /// Sets one parameter of the targets' style (a value equal to the inherited one removes the
    /// letter's own value).
    bool setParameter(const QString &name, const QVariant &value, bool commit = true);
    /// Drops the targets' own parameter values.
    bool resetParameters();
    /// Removes the targets' guide curves.
    bool clearGuides();

    /// The parameter form (objectName "styleParameters").
    ParameterForm *form() const { return m_form; }

private:
    void refresh();
    void onProjectChanged(model::Project::Parts parts);
    QString describeTargets(const QVector<int> &letters) const;
    /// The values a letter's style inherits: the project's settings for the style over nothing.
    QVariantMap inherited(const QString &styleId) const;
    /// Applies `change` to each target's style (it returns false to leave a letter as it is) and
    /// pushes the changed ones as one entry named by `text` (given the letters' description).
    bool apply(const std::function<bool(model::GlyphStyle &)> &change,
               const std::function<QString(const QString &letters)> &text, const QString &gestureKey = {},
               bool commit = true);

    const plugins::PluginRegistry &m_registry;
    QPointer<model::Project> m_project;
    QUndoStack *m_stack = nullptr;
    QVector<QMetaObject::Connection> m_connections;
    QVector<int> m_selection;

    QLabel *m_targetLabel = nullptr;
    QComboBox *m_styleCombo = nullptr;
    QLabel *m_descriptionLabel = nullptr;
    ParameterForm *m_form = nullptr;
    QString m_formStyle; // the style whose schema the form holds
    QPushButton *m_resetButton = nullptr;
    QLabel *m_guidesLabel = nullptr;
    QPushButton *m_clearGuidesButton = nullptr;
    bool m_pushing = false;
    bool m_gestureOpen = false; ///< a spin-box drag or typing not yet ended by a commit
};

} // namespace callipack::app
