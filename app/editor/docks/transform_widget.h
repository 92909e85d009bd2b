// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QPointer>
#include <QVector>
#include <QWidget>

#include <functional>

class QDoubleSpinBox;
class QLabel;
class QUndoCommand;
class QUndoStack;

namespace callipack::model { class Project; struct Seed; }

namespace callipack::app {

/// The "Transform" dock (issue 18, item 7): the selected letter's seed as numbers — X and Y in
/// container pixels, angle in degrees, scale — each editable, one undo step per value entered
/// (typing commits on Return or leaving the field; the arrows step), nothing when the value does
/// not change. It follows the model live, so it reads out a drag of the Move tool as it goes.
/// Positions are clamped to the drawing and then into the container (a single letter given a
/// point outside goes to the nearest inside one; several letters that one of them would leave
/// it are not moved), said in a notice under the fields; angles wrap to (−180°, 180°], scales
/// to [0.05, 20]. With several letters selected, X and Y move them together (their seeds'
/// centre) and angle and scale set every one.
class TransformWidget : public QWidget
{
    Q_OBJECT
public:
    explicit TransformWidget(QWidget *parent = nullptr);

    /// Edits `project`'s seeds through `stack` (nullptr for neither).
    void setProject(model::Project *project, QUndoStack *stack);
    /// The letters edited: the canvas selection.
    void setSelection(const QVector<int> &letters);
    /// The fields (objectNames "transformX", "transformY", "transformAngle", "transformScale").
    QDoubleSpinBox *xBox() const { return m_x; }
    QDoubleSpinBox *yBox() const { return m_y; }
    QDoubleSpinBox *angleBox() const { return m_angle; }
    QDoubleSpinBox *scaleBox() const { return m_scale; }
    /// The notice under the fields (objectName "transformNotice"), empty when none is shown.
    QString notice() const;

private:
    void refresh();
    void applyPosition(Qt::Orientation axis);
    void applyAngle();
    void applyScale();
    /// Pushes `command(i)` for each edited letter whose seed `differs` (a macro named `several`,
    /// "%1" the count, when more than one).
    void setEach(const std::function<bool(const model::Seed &)> &differs, const QString &several,
                 const std::function<QUndoCommand *(int)> &command);
    QPointF centre() const;
    void setNotice(const QString &text);

    QPointer<model::Project> m_project;
    QUndoStack *m_stack = nullptr;
    QVector<int> m_letters;
    QDoubleSpinBox *m_x = nullptr;
    QDoubleSpinBox *m_y = nullptr;
    QDoubleSpinBox *m_angle = nullptr;
    QDoubleSpinBox *m_scale = nullptr;
    QLabel *m_hint = nullptr;
    QLabel *m_notice = nullptr;
    bool m_refreshing = false;
};

} // namespace callipack::app
