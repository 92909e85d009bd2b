// SPDX-License-Identifier: GPL-3.0-or-later
#include "docks/transform_widget.h"

#include <callipack/commands/project_commands.h>
#include <callipack/model/project.h>

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPalette>
#include <QSignalBlocker>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>
#include <functional>
#include <optional>

namespace callipack::app {

namespace {

QDoubleSpinBox *field(const char *name, double min, double max, int decimals, const QString &suffix, QWidget *parent)
{
    auto *box = new QDoubleSpinBox(parent);
    box->setObjectName(QString::fromLatin1(name));
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false); // a typed value counts once it is entered
    box->setAccelerated(true);
    return box;
}

/// An angle in degrees in (−180, 180].
double wrapped(double degrees)
{
    double a = std::fmod(degrees, 360.0);
    if (a > 180.0)
        a -= 360.0;
    if (a <= -180.0)
        a += 360.0;
    return a;
}

} // namespace

TransformWidget::TransformWidget(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("transform"));
    m_x = field("transformX", 0, 1e6, 1, tr(" px"), this);
    m_y = field("transformY", 0, 1e6, 1, tr(" px"), this);
    m_angle = field("transformAngle", -360, 360, 1, tr("°"), this);
    m_angle->setWrapping(true);
    m_angle->setSingleStep(15.0);
    m_scale = field("transformScale", 0.05, 20.0, 3, QString(), this);
    m_scale->setSingleStep(0.05);
    m_x->setToolTip(tr("Where the letter's seed is, across the container, in pixels"));
    m_y->setToolTip(tr("Where the letter's seed is, down the container, in pixels"));
    m_angle->setToolTip(tr("The letter's turn, in degrees clockwise (the arrows step by 15°)"));
    m_scale->setToolTip(tr("The letter's size, 1 being the size Auto Place or Subdivide gave it"));
    m_hint = new QLabel(this);
    m_hint->setObjectName(QStringLiteral("transformHint"));
    m_hint->setWordWrap(true);
    // What a value entered led to when it was not taken as it was (outside the container).
    m_notice = new QLabel(this);
    m_notice->setObjectName(QStringLiteral("transformNotice"));
    m_notice->setWordWrap(true);
    m_notice->setForegroundRole(QPalette::Link);
    m_notice->setVisible(false);
    auto *form = new QFormLayout;
    form->addRow(tr("&X:"), m_x);
    form->addRow(tr("&Y:"), m_y);
    form->addRow(tr("A&ngle:"), m_angle);
    form->addRow(tr("Sc&ale:"), m_scale);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_hint);
    layout->addLayout(form);
    layout->addWidget(m_notice);
    layout->addStretch(1);
    connect(m_x, &QDoubleSpinBox::valueChanged, this, [this] { applyPosition(Qt::Horizontal); });
    connect(m_y, &QDoubleSpinBox::valueChanged, this, [this] { applyPosition(Qt::Vertical); });
    connect(m_angle, &QDoubleSpinBox::valueChanged, this, [this] { applyAngle(); });
    connect(m_scale, &QDoubleSpinBox::valueChanged, this, [this] { applyScale(); });
    refresh();
}

void TransformWidget::setProject(model::Project *project, QUndoStack *stack)
{
    if (m_project)
        disconnect(m_project, nullptr, this, nullptr);
    m_project = project;
    m_stack = stack;
    m_letters.clear();
    if (m_project) {
        connect(m_project, &model::Project::changed, this, [this](model::Project::Parts parts) {
            if (parts & (model::Project::Part::Letters | model::Project::Part::Container))
                refresh();
        });
        connect(m_project, &model::Project::letterChanged, this, [this](int letter) {
            if (m_letters.contains(letter))
                refresh();
        });
    }
    refresh();
}

void TransformWidget::setSelection(const QVector<int> &letters)
{
    if (letters != m_letters)
        setNotice(QString());
    m_letters = letters;
    refresh();
}

QPointF TransformWidget::centre() const
{
    QPointF sum;
    int n = 0;
    for (int i : m_letters)
        if (m_project && i >= 0 && i < m_project->letters().size()) {
            sum += m_project->letters().at(i).seed.position;
            ++n;
        }
    return n > 0 ? sum / n : QPointF();
}

void TransformWidget::refresh()
{
    m_refreshing = true;
    const QSignalBlocker bx(m_x), by(m_y), ba(m_angle), bs(m_scale);
    QVector<int> valid;
    if (m_project)
        for (int i : std::as_const(m_letters))
            if (i >= 0 && i < m_project->letters().size())
                valid.append(i);
    m_letters = valid;
    const bool any = !m_letters.isEmpty();
    for (QDoubleSpinBox *box : {m_x, m_y, m_angle, m_scale})
        box->setEnabled(any);
    if (!any) {
        m_hint->setText(tr("Select a letter on the canvas to place it by numbers."));
    } else {
        const model::Letter &first = m_project->letters().at(m_letters.first());
        // The drawing's extent bounds the position (a value beyond it is clamped).
        const QSize size = m_project->container().isNull() ? m_project->sourceImage().size() : m_project->container().size();
        m_x->setRange(0, size.isEmpty() ? 1e6 : size.width());
        m_y->setRange(0, size.isEmpty() ? 1e6 : size.height());
        const QPointF c = m_letters.size() == 1 ? first.seed.position : centre();
        m_x->setValue(c.x());
        m_y->setValue(c.y());
        m_angle->setValue(wrapped(first.seed.angle));
        m_scale->setValue(first.seed.scale);
        m_hint->setText(m_letters.size() == 1
                            ? tr("Letter ‘%1’").arg(model::letterText(first))
                            : tr("%1 letters: X and Y move them together; angle and scale set each").arg(m_letters.size()));
    }
    m_refreshing = false;
}

void TransformWidget::applyPosition(Qt::Orientation axis)
{
    if (m_refreshing || !m_project || !m_stack || m_letters.isEmpty())
        return;
    // Only the axis edited moves (the other field shows a rounded value).
    const QPointF from = m_letters.size() == 1 ? m_project->letters().at(m_letters.first()).seed.position : centre();
    QPointF target = from;
    if (axis == Qt::Horizontal)
        target.setX(m_x->value());
    else
        target.setY(m_y->value());
    // A seed belongs inside the container: a single letter goes to the nearest point inside,
    // several letters are not moved at all if one of them would leave it.
    const QImage &container = m_project->container();
    if (!container.isNull() && m_letters.size() == 1 && !model::isInsideContainer(container, target)) {
        if (const std::optional<QPointF> inside = model::nearestInsidePoint(container, target, -1)) {
            setNotice(tr("(%1, %2) is outside the container: the letter went to the nearest point inside, (%3, %4).")
                          .arg(target.x(), 0, 'f', 1).arg(target.y(), 0, 'f', 1)
                          .arg(inside->x(), 0, 'f', 1).arg(inside->y(), 0, 'f', 1));
            target = *inside;
        }
    } else if (!container.isNull() && m_letters.size() > 1) {
        for (int i : std::as_const(m_letters)) {
            const model::Letter &l = m_project->letters().at(i);
            const QPointF moved = l.seed.position + (target - from);
            if (model::isInsideContainer(container, l.seed.position) && !model::isInsideContainer(container, moved)) {
                setNotice(tr("That would move ‘%1’ outside the container: nothing moved.").arg(model::letterText(l)));
                refresh(); // the fields show where the letters still are
                return;
            }
        }
        setNotice(QString());
    } else {
        setNotice(QString());
    }
    const QPointF offset = target - from;
    if (std::abs(offset.x()) < 1e-9 && std::abs(offset.y()) < 1e-9) {
        refresh();
        return; // no step for a value that changes nothing
    }
    if (m_letters.size() == 1) {
        m_stack->push(new commands::MoveLetterCommand(m_project, m_letters.first(), target, true));
    } else {
        m_stack->push(new commands::NudgeLettersCommand(m_project, m_letters, offset, true));
    }
}

void TransformWidget::setNotice(const QString &text)
{
    m_notice->setText(text);
    m_notice->setVisible(!text.isEmpty());
}

QString TransformWidget::notice() const
{
    return m_notice->text();
}

void TransformWidget::setEach(const std::function<bool(const model::Seed &)> &differs, const QString &several,
                              const std::function<QUndoCommand *(int)> &command)
{
    // One step per letter whose value changes, one history entry for several; none for none.
    QVector<int> changed;
    for (int i : std::as_const(m_letters))
        if (differs(m_project->letters().at(i).seed))
            changed.append(i);
    if (changed.isEmpty())
        return;
    if (changed.size() > 1)
        m_stack->beginMacro(several.arg(changed.size()));
    for (int i : std::as_const(changed))
        m_stack->push(command(i));
    if (changed.size() > 1)
        m_stack->endMacro();
}

void TransformWidget::applyAngle()
{
    if (m_refreshing || !m_project || !m_stack || m_letters.isEmpty())
        return;
    const double angle = wrapped(m_angle->value());
    setEach([&](const model::Seed &seed) { return std::abs(wrapped(seed.angle) - angle) > 1e-9; },
            tr("Turn %1 letters"),
            [&](int i) { return new commands::RotateLetterCommand(m_project, i, angle, true); });
}

void TransformWidget::applyScale()
{
    if (m_refreshing || !m_project || !m_stack || m_letters.isEmpty())
        return;
    const double scale = m_scale->value();
    setEach([&](const model::Seed &seed) { return std::abs(seed.scale - scale) > 1e-9; },
            tr("Scale %1 letters"),
            [&](int i) { return new commands::ScaleLetterCommand(m_project, i, scale, true); });
}

} // namespace callipack::app
