// SPDX-License-Identifier: GPL-3.0-or-later
#include "move_letter_tool.h"

#include "canvas_scene.h"
#include "canvas_view.h"
#include "letter_item.h"

#include <callipack/commands/project_commands.h>
#include <callipack/model/project.h>

#include <QApplication>
#include <QMouseEvent>
#include <QTimer>
#include <QUndoStack>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace callipack::app {

MoveLetterTool::MoveLetterTool(model::Project *project, QUndoStack *stack, CanvasScene *scene)
    : m_project(project), m_stack(stack), m_scene(scene)
{
    m_wheelTimer = new QTimer(scene);
    m_wheelTimer->setSingleShot(true);
    m_wheelTimer->setInterval(500);
    QObject::connect(m_wheelTimer, &QTimer::timeout, scene, [this] { endWheel(); });
}

bool MoveLetterTool::wheel(CanvasView *, QWheelEvent *event, const QPointF &scenePos)
{
    const QPoint angle = event->angleDelta();
    const int delta = angle.y() != 0 ? angle.y() : angle.x(); // Shift may turn it horizontal
    const int letter = m_scene->letterAt(scenePos);
    if (delta == 0 || m_letter >= 0 || letter < 0 || letter >= m_project->letters().size()
        || m_scene->isLayerLocked(CanvasScene::Layer::Letters))
        return false;
    const WheelKind kind = (event->modifiers() & Qt::ShiftModifier) ? WheelKind::Rotate : WheelKind::Scale;
    if (kind != m_wheelKind || letter != m_wheelLetter)
        endWheel();
    m_wheelKind = kind;
    m_wheelLetter = letter;
    const model::Seed &seed = m_project->letters().at(letter).seed;
    const double notches = delta / 120.0;
    if (kind == WheelKind::Scale) {
        const double scale = std::clamp(seed.scale * std::pow(1.1, notches), 0.05, 20.0);
        m_stack->push(new commands::ScaleLetterCommand(m_project, letter, scale, false));
    } else {
        m_stack->push(new commands::RotateLetterCommand(m_project, letter, seed.angle + 5.0 * notches, false));
    }
    m_wheelTimer->start();
    return true;
}

void MoveLetterTool::endWheel()
{
    m_wheelTimer->stop();
    if (m_wheelKind == WheelKind::None || m_wheelLetter < 0 || m_wheelLetter >= m_project->letters().size()) {
        m_wheelKind = WheelKind::None;
        return;
    }
    // The same value with commit = true closes the merged command.
    const model::Seed &seed = m_project->letters().at(m_wheelLetter).seed;
    if (m_wheelKind == WheelKind::Scale)
        m_stack->push(new commands::ScaleLetterCommand(m_project, m_wheelLetter, seed.scale, true));
    else
        m_stack->push(new commands::RotateLetterCommand(m_project, m_wheelLetter, seed.angle, true));
    m_wheelKind = WheelKind::None;
    m_wheelLetter = -1;
}

bool MoveLetterTool::mousePress(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
{
    endWheel();
    if (event->button() != Qt::LeftButton)
        return false;
    if (m_letter >= 0) {
        // The release of the last drag never arrived (a popup took the mouse): end it there.
        if (m_dragging)
            push(m_lastPosition, false);
        m_letter = -1;
        m_dragging = false;
    }
    const int letter = m_scene->letterAt(scenePos);
    if (letter < 0 || letter >= m_project->letters().size()) {
        if (!(event->modifiers() & Qt::ControlModifier))
            m_scene->clearSelection();
        return false;
    }
    m_letter = letter;
    m_dragging = false;
    m_pressViewPos = event->position().toPoint();
    m_pressScenePos = scenePos;
    m_startSeed = m_project->letters().at(letter).seed.position;
    m_lastPosition = m_startSeed;
    view->viewport()->setCursor(Qt::ClosedHandCursor);
    return true;
}

bool MoveLetterTool::mouseMove(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
{
    if (m_letter < 0) {
        const int letter = m_scene->letterAt(scenePos);
        setHovered(letter);
        view->viewport()->setCursor(letter >= 0 ? Qt::OpenHandCursor : idleCursor());
        return false;
    }
    if (!m_dragging) {
        const QPoint travel = event->position().toPoint() - m_pressViewPos;
        // A locked letters layer still lets a click select (Warp & match works on the selection).
        if (travel.manhattanLength() < QApplication::startDragDistance()
            || m_scene->isLayerLocked(CanvasScene::Layer::Letters))
            return true;
        m_dragging = true;
    }
    m_lastPosition = m_startSeed + (scenePos - m_pressScenePos);
    push(m_lastPosition, false);
    return true;
}

bool MoveLetterTool::mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
{
    if (m_letter < 0 || event->button() != Qt::LeftButton)
        return false;
    if (m_dragging) {
        push(m_startSeed + (scenePos - m_pressScenePos), true);
    } else if (m_letter < m_scene->letterItems().size()) {
        // A click selects the letter (Ctrl toggles it): Warp & match then works on the selection.
        LetterItem *item = m_scene->letterItems().at(m_letter);
        if (event->modifiers() & Qt::ControlModifier) {
            item->setSelected(!item->isSelected());
        } else {
            m_scene->clearSelection();
            item->setSelected(true);
        }
    }
    m_letter = -1;
    m_dragging = false;
    view->viewport()->setCursor(m_scene->letterAt(scenePos) >= 0 ? Qt::OpenHandCursor
                                                                  : idleCursor());
    return true;
}

void MoveLetterTool::cancel(CanvasView *view)
{
    if (m_letter >= 0 && m_dragging)
        push(m_startSeed, true); // back where it began: the merged command turns obsolete
    m_letter = -1;
    m_dragging = false;
    setHovered(-1);
    if (view)
        view->viewport()->setCursor(idleCursor());
}

void MoveLetterTool::push(const QPointF &position, bool commit)
{
    if (m_letter < 0 || m_letter >= m_project->letters().size())
        return;
    m_stack->push(new commands::MoveLetterCommand(m_project, m_letter, position, commit));
}

void MoveLetterTool::setHovered(int letter)
{
    if (letter == m_hovered)
        return;
    const auto &items = m_scene->letterItems();
    if (m_hovered >= 0 && m_hovered < items.size())
        items[m_hovered]->setHighlighted(false);
    m_hovered = letter;
    if (m_hovered >= 0 && m_hovered < items.size())
        items[m_hovered]->setHighlighted(true);
}

} // namespace callipack::app
