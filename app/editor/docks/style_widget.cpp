// SPDX-License-Identifier: GPL-3.0-or-later
#include "docks/style_widget.h"
#include "plugin_text.h"

#include "docks/parameter_form.h"

#include <callipack/commands/project_commands.h>
#include <callipack/model/types.h>
#include <callipack/plugins/plugin_registry.h>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace callipack::app {

StyleWidget::StyleWidget(const plugins::PluginRegistry &registry, QWidget *parent)
    : QWidget(parent), m_registry(registry)
{
    setObjectName(QStringLiteral("style"));
    m_targetLabel = new QLabel(this);
    m_targetLabel->setObjectName(QStringLiteral("styleTargets"));
    m_targetLabel->setWordWrap(true);

    m_styleCombo = new QComboBox(this);
    m_styleCombo->setObjectName(QStringLiteral("styleCombo"));
    m_styleCombo->setToolTip(tr("How the glyphs are drawn: the loaded style plugins"));
    for (const QString &id : registry.loadedIds(plugins::Stage::RenderStyle)) {
        const plugins::PluginInfo *info = registry.info(id);
        m_styleCombo->addItem(pluginText(info->name), id);
        m_styleCombo->setItemData(m_styleCombo->count() - 1, pluginText(info->description), Qt::ToolTipRole);
    }
    connect(m_styleCombo, &QComboBox::activated, this,
            [this](int index) { setStyle(m_styleCombo->itemData(index).toString()); });

    m_descriptionLabel = new QLabel(this);
    m_descriptionLabel->setWordWrap(true);
    m_descriptionLabel->setForegroundRole(QPalette::PlaceholderText);

    m_form = new ParameterForm;
    m_form->setObjectName(QStringLiteral("styleParameters"));
    connect(m_form, &ParameterForm::valueEdited, this,
            [this](const QString &name, const QVariant &value, bool commit) { setParameter(name, value, commit); });
    auto *scroll = new QScrollArea(this);
    scroll->setWidget(m_form);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);

    m_resetButton = new QPushButton(tr("Reset Letter Settings"), this);
    m_resetButton->setObjectName(QStringLiteral("resetLetterStyle"));
    m_resetButton->setToolTip(tr("Drop these letters' own values: they follow Stage Settings › Style again"));
    connect(m_resetButton, &QPushButton::clicked, this, &StyleWidget::resetParameters);

    m_guidesLabel = new QLabel(this);
    m_guidesLabel->setObjectName(QStringLiteral("guidesLabel"));
    m_clearGuidesButton = new QPushButton(tr("Clear Guides"), this);
    m_clearGuidesButton->setObjectName(QStringLiteral("clearGuides"));
    m_clearGuidesButton->setToolTip(tr("Remove these letters' guide curves"));
    connect(m_clearGuidesButton, &QPushButton::clicked, this, &StyleWidget::clearGuides);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_targetLabel);
    layout->addWidget(m_styleCombo);
    layout->addWidget(m_descriptionLabel);
    layout->addWidget(scroll, 1);
    auto *reset = new QHBoxLayout;
    reset->addStretch(1);
    reset->addWidget(m_resetButton);
    layout->addLayout(reset);
    auto *guides = new QHBoxLayout;
    guides->addWidget(m_guidesLabel, 1);
    guides->addWidget(m_clearGuidesButton);
    layout->addLayout(guides);
    refresh();
}

StyleWidget::~StyleWidget()
{
    for (const auto &c : std::as_const(m_connections))
        disconnect(c);
}

void StyleWidget::setProject(model::Project *project, QUndoStack *stack)
{
    m_gestureOpen = false;
    for (const auto &c : std::as_const(m_connections))
        disconnect(c);
    m_connections.clear();
    m_project = project;
    m_stack = stack;
    m_selection.clear();
    if (project) {
        m_connections << connect(project, &model::Project::changed, this, &StyleWidget::onProjectChanged)
                      << connect(project, &model::Project::letterChanged, this, [this] {
                             if (!m_pushing)
                                 refresh();
                         });
    }
    refresh();
}

void StyleWidget::setSelection(const QVector<int> &letters)
{
    m_gestureOpen = false;
    // Element by element: QList's operator== hands memcmp a null pointer for two empty lists,
    // which UBSan (the asan preset) rightly rejects.
    if (std::equal(letters.begin(), letters.end(), m_selection.begin(), m_selection.end()))
        return;
    m_selection = letters;
    refresh();
}

QVector<int> StyleWidget::targets() const
{
    QVector<int> letters;
    if (!m_project)
        return letters;
    const int count = int(m_project->letters().size());
    for (int i : m_selection)
        if (i >= 0 && i < count)
            letters.append(i);
    if (letters.isEmpty())
        for (int i = 0; i < count; ++i)
            letters.append(i);
    return letters;
}

QString StyleWidget::describeTargets(const QVector<int> &letters) const
{
    if (letters.size() == 1)
        return QStringLiteral("\u2018%1\u2019").arg(model::letterText(m_project->letters()[letters.first()]));
    return tr("%1 letters").arg(letters.size());
}

QVariantMap StyleWidget::inherited(const QString &styleId) const
{
    return m_project ? m_project->stageParameters(styleId) : QVariantMap();
}

void StyleWidget::onProjectChanged(model::Project::Parts parts)
{
    if (m_pushing || !(parts & (model::Project::Part::Letters | model::Project::Part::StageParameters)))
        return;
    refresh();
}

void StyleWidget::refresh()
{
    const QVector<int> letters = targets();
    const bool enabled = m_project && !letters.isEmpty() && m_styleCombo->count() > 0;
    if (!m_project || letters.isEmpty())
        m_targetLabel->setText(tr("No letters: type a word first."));
    else if (m_selection.isEmpty())
        m_targetLabel->setText(tr("All letters (select letters on the canvas to style only those)"));
    else
        m_targetLabel->setText(tr("Selected: %1").arg(describeTargets(letters)));
    m_styleCombo->setEnabled(enabled);
    if (!enabled) {
        m_form->setValues({}, {}, false);
        m_resetButton->setEnabled(false);
        m_guidesLabel->setText(QString());
        m_clearGuidesButton->setEnabled(false);
        return;
    }
    const model::GlyphStyle &style = m_project->letters()[letters.first()].style;
    {
        const QSignalBlocker blocker(m_styleCombo);
        m_styleCombo->setCurrentIndex(m_styleCombo->findData(style.styleId));
    }
    const plugins::PluginInfo *info = m_registry.info(style.styleId);
    if (m_formStyle != style.styleId || !info) {
        m_formStyle = style.styleId;
        m_form->setSchema(info ? info->parameters : stages::ParameterSchema(), info != nullptr);
        m_descriptionLabel->setText(info ? pluginText(info->description)
                                         : tr("The style “%1” is not loaded; the letters draw as plain ink.")
                                               .arg(style.styleId));
    }
    QVariantMap values = inherited(style.styleId);
    for (auto it = style.parameters.constBegin(); it != style.parameters.constEnd(); ++it)
        values.insert(it.key(), it.value());
    const QStringList own = style.parameters.keys();
    m_form->setValues(values, QSet<QString>(own.begin(), own.end()), info != nullptr);
    bool anyOwn = false;
    int guides = 0;
    for (int i : letters) {
        anyOwn = anyOwn || !m_project->letters()[i].style.parameters.isEmpty();
        guides += int(m_project->letters()[i].style.guideCurves.size());
    }
    m_resetButton->setEnabled(anyOwn);
    m_guidesLabel->setText(guides == 0 ? tr("No guide curves (Guide tool, G)")
                           : guides == 1 ? tr("1 guide curve") : tr("%1 guide curves").arg(guides));
    m_clearGuidesButton->setEnabled(guides > 0);
}

bool StyleWidget::apply(const std::function<bool(model::GlyphStyle &)> &change,
                        const std::function<QString(const QString &letters)> &text, const QString &gestureKey,
                        bool commit)
{
    if (!m_project || !m_stack)
        return false;
    QMap<int, model::GlyphStyle> after;
    for (int i : targets()) {
        model::GlyphStyle style = m_project->letters()[i].style;
        if (change(style))
            after.insert(i, style);
    }
    if (after.isEmpty())
        return false;
    // No entry for an edit that changes nothing (leaving a field, Return after the last key),
    // unless it ends a gesture still open (issue 18, item 6).
    bool changed = false;
    for (auto it = after.cbegin(); it != after.cend() && !changed; ++it)
        changed = it.value() != m_project->letters()[it.key()].style;
    if (!changed && !(commit && m_gestureOpen))
        return false;
    m_pushing = true;
    m_stack->push(new commands::SetLetterStylesCommand(m_project, after, text(describeTargets(after.keys().toVector())),
                                                       gestureKey, commit));
    m_pushing = false;
    m_gestureOpen = !commit;
    refresh();
    return true;
}

bool StyleWidget::setStyle(const QString &styleId)
{
    const plugins::PluginInfo *info = m_registry.info(styleId);
    if (!info)
        return false;
    const QString name = pluginText(info->name);
    return apply(
        [&styleId](model::GlyphStyle &style) {
            if (style.styleId == styleId)
                return false;
            style.styleId = styleId;
            style.parameters.clear(); // they belong to the old style; guide curves stay
            return true;
        },
        [&name](const QString &letters) { return tr("Draw %1 with %2").arg(letters, name); });
}

bool StyleWidget::setParameter(const QString &name, const QVariant &value, bool commit)
{
    const stages::ParameterSpec *shown = m_form->schema().find(name);
    const QString label = shown && !shown->label.isEmpty() ? pluginText(shown->label) : name;
    return apply(
        [&](model::GlyphStyle &style) {
            const plugins::PluginInfo *info = m_registry.info(style.styleId);
            const stages::ParameterSpec *spec = info ? info->parameters.find(name) : nullptr;
            if (!spec)
                return false; // another style, without that parameter
            QString error;
            const std::optional<QVariant> coerced = spec->coerce(value, &error);
            if (!coerced)
                return false;
            // The value the letter would inherit: the project's setting, else the default.
            QVariant base = spec->defaultValue;
            const QVariantMap project = inherited(style.styleId);
            if (project.contains(name))
                if (const std::optional<QVariant> v = spec->coerce(project.value(name), &error))
                    base = *v;
            if (*coerced == base)
                style.parameters.remove(name);
            else
                style.parameters.insert(name, *coerced);
            return true;
        },
        [&label](const QString &letters) { return tr("Set %1 of %2").arg(label, letters); }, name, commit);
}

bool StyleWidget::resetParameters()
{
    return apply(
        [](model::GlyphStyle &style) {
            if (style.parameters.isEmpty())
                return false;
            style.parameters.clear();
            return true;
        },
        [](const QString &letters) { return tr("Reset style settings of %1").arg(letters); });
}

bool StyleWidget::clearGuides()
{
    return apply(
        [](model::GlyphStyle &style) {
            if (style.guideCurves.isEmpty())
                return false;
            style.guideCurves.clear();
            return true;
        },
        [](const QString &letters) { return tr("Clear guide curves of %1").arg(letters); });
}

} // namespace callipack::app
