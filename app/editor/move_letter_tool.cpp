// SPDX-License-Identifier: GPL-3.0-or-later
#include "move_letter_tool.h"

#include "canvas_scene.h"
#include "canvas_view.h"
#include "letter_item.h"

#include <callipack/commands/project_commands.h>
#include <callipack/model/project.h>

#include <QApplication>
#include <QGraphicsEllipseItem>
#include <QKeyEvent>
#include <QGraphicsLineItem>
#include <QGraphicsRectItem>
#include <QMouseEvent>
#include <QTimer>
#include <QUndoStack>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace callipack::app {

namespace {
constexpr double kHandleSize = 9.0;  // px on screen
constexpr double kHandlePick = 9.0;  // px on screen
} // namespace

MoveLetterTool::MoveLetterTool(model::Project *project, QUndoStack *stack, CanvasScene *scene)
    : m_project(project), m_stack(stack), m_scene(scene)
{
    const QPen pen(QColor(20, 90, 200), 0);
    const QRectF box(-kHandleSize / 2, -kHandleSize / 2, kHandleSize, kHandleSize);
    m_scaleHandle = new QGraphicsRectItem(box);
    m_rotateHandle = new QGraphicsEllipseItem(box);
    m_rotateStem = new QGraphicsLineItem;
    m_rotateStem->setPen(QPen(QColor(20, 90, 200), 0, Qt::DashLine));
    for (QAbstractGraphicsShapeItem *h : {static_cast<QAbstractGraphicsShapeItem *>(m_scaleHandle),
                                          static_cast<QAbstractGraphicsShapeItem *>(m_rotateHandle)}) {
        h->setPen(pen);
        h->setBrush(Qt::white);
        h->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    }
    m_scaleHandle->setToolTip(QCoreApplication::translate("MoveLetterTool", "Drag to scale the letter"));
    m_rotateHandle->setToolTip(QCoreApplication::translate("MoveLetterTool", "Drag to turn the letter (Shift: 15° steps)"));
    for (QGraphicsItem *h : {static_cast<QGraphicsItem *>(m_scaleHandle), static_cast<QGraphicsItem *>(m_rotateHandle),
                             static_cast<QGraphicsItem *>(m_rotateStem)}) {
        h->setZValue(1000);
        h->setAcceptedMouseButtons(Qt::NoButton);
        h->setVisible(false);
        scene->addItem(h); // owned by the scene
    }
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
    // A handle of the selected letter.
    if (m_scaleHandle->isVisible()) {
        const QPoint at = event->position().toPoint();
        const auto near = [&](const QPointF &handle) {
            return QLineF(view->mapFromScene(handle), at).length() <= kHandlePick;
        };
        const bool scale = near(m_scaleHandle->pos()), rotate = near(m_rotateHandle->pos());
        if (scale || rotate) {
            m_letter = selectedLetter();
            m_handleDrag = scale ? HandleDrag::Scale : HandleDrag::Rotate;
            m_handleStart = m_project->letters().at(m_letter).seed;
            m_pressScenePos = scenePos;
            m_dragging = false;
            return true;
        }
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
    if (m_handleDrag != HandleDrag::None) {
        model::Seed seed = m_handleStart;
        const QPointF centre = m_handleStart.position;
        if (m_handleDrag == HandleDrag::Scale) {
            const double from = QLineF(centre, m_pressScenePos).length();
            if (from > 1e-6)
                seed.scale = std::clamp(m_handleStart.scale * QLineF(centre, scenePos).length() / from, 0.05, 20.0);
        } else {
            const double turn = QLineF(centre, m_pressScenePos).angleTo(QLineF(centre, scenePos));
            // angleTo is counter-clockwise in y-up terms, which is clockwise on screen negated.
            double angle = m_handleStart.angle - (turn > 180 ? turn - 360 : turn);
            if (event->modifiers() & Qt::ShiftModifier)
                angle = 15.0 * std::round(angle / 15.0);
            seed.angle = angle;
        }
        m_dragging = true;
        pushSeedChange(seed, false);
        return true;
    }
    if (!m_dragging) {
        const QPoint travel = event->position().toPoint() - m_pressViewPos;
        // A locked letters layer still lets a click select (Warp & match works on the selection).
        if (travel.manhattanLength() < QApplication::startDragDistance()
            || m_scene->isLayerLocked(CanvasScene::Layer::Letters))
            return true;
        m_dragging = true;
    }
    m_lastPosition = aligned(m_startSeed + (scenePos - m_pressScenePos), view, event->modifiers() & Qt::AltModifier);
    push(m_lastPosition, false);
    return true;
}

QPointF MoveLetterTool::aligned(const QPointF &position, const CanvasView *view, bool free)
{
    m_alignedWith = {-1, -1};
    if (free)
        return position;
    const double radius = 6.0 / std::max(1e-6, view ? view->transform().m11() : 1.0);
    QPointF p = position;
    double bestX = radius, bestY = radius;
    const auto &letters = m_project->letters();
    for (int i = 0; i < letters.size(); ++i) {
        if (i == m_letter)
            continue;
        const QPointF q = letters[i].seed.position;
        if (std::abs(q.x() - position.x()) <= bestX) {
            bestX = std::abs(q.x() - position.x());
            p.setX(q.x());
            m_alignedWith.first = i;
        }
        if (std::abs(q.y() - position.y()) <= bestY) {
            bestY = std::abs(q.y() - position.y());
            p.setY(q.y());
            m_alignedWith.second = i;
        }
    }
    return p;
}

bool MoveLetterTool::mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
{
    if (m_letter < 0 || event->button() != Qt::LeftButton)
        return false;
    if (m_handleDrag != HandleDrag::None) {
        if (m_dragging) // the same value with commit = true closes the merged command
            pushSeedChange(m_project->letters().at(m_letter).seed, true);
        m_handleDrag = HandleDrag::None;
        m_letter = -1;
        m_dragging = false;
        return true;
    }
    if (m_dragging) {
        push(aligned(m_startSeed + (scenePos - m_pressScenePos), view, event->modifiers() & Qt::AltModifier), true);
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

namespace {

QPointF arrowStep(const QKeyEvent *event)
{
    const double step = (event->modifiers() & Qt::ShiftModifier) ? 10.0 : 1.0;
    switch (event->key()) {
    case Qt::Key_Left: return {-step, 0.0};
    case Qt::Key_Right: return {step, 0.0};
    case Qt::Key_Up: return {0.0, -step};
    case Qt::Key_Down: return {0.0, step};
    default: return {};
    }
}

} // namespace

bool MoveLetterTool::keyPress(CanvasView *, QKeyEvent *event)
{
    const QPointF step = arrowStep(event);
    if (step.isNull() || m_letter >= 0)
        return false;
    QVector<int> selected;
    for (const LetterItem *item : m_scene->letterItems())
        if (item->isSelected())
            selected.append(item->index());
    if (selected.isEmpty() || m_scene->isLayerLocked(CanvasScene::Layer::Letters))
        return false; // nothing to nudge: the view scrolls
    m_stack->push(new commands::NudgeLettersCommand(m_project, selected, step, false));
    m_nudged = selected;
    return true;
}

bool MoveLetterTool::keyRelease(CanvasView *, QKeyEvent *event)
{
    if (arrowStep(event).isNull() || event->isAutoRepeat() || m_nudged.isEmpty())
        return false;
    // The same letters, no offset, commit = true: closes the merged step.
    m_stack->push(new commands::NudgeLettersCommand(m_project, m_nudged, QPointF(), true));
    m_nudged.clear();
    return true;
}

void MoveLetterTool::setActive(bool active)
{
    m_active = active;
    updateHandles();
}

int MoveLetterTool::selectedLetter() const
{
    int selected = -1;
    for (const LetterItem *item : m_scene->letterItems())
        if (item->isSelected()) {
            if (selected >= 0)
                return -1; // more than one
            selected = item->index();
        }
    return selected;
}

void MoveLetterTool::updateHandles()
{
    const int letter = selectedLetter();
    const bool show = m_active && letter >= 0 && letter < m_scene->letterItems().size()
        && m_scene->isLayerVisible(CanvasScene::Layer::Letters) && !m_scene->isLayerLocked(CanvasScene::Layer::Letters);
    m_scaleHandle->setVisible(show);
    m_rotateHandle->setVisible(show);
    m_rotateStem->setVisible(show);
    if (!show)
        return;
    const QPolygonF box = m_scene->letterItems().at(letter)->box();
    if (box.size() < 4)
        return;
    // The box's corners in order TL, TR, BR, BL of the glyph's own (rotated) frame.
    const QPointF topMid = (box[0] + box[1]) / 2, bottomMid = (box[2] + box[3]) / 2;
    const QPointF up = topMid - bottomMid;
    m_scaleHandle->setPos(box[2]);
    m_rotateHandle->setPos(topMid + 0.3 * up);
    m_rotateStem->setLine(QLineF(topMid, topMid + 0.3 * up));
}

QPointF MoveLetterTool::scaleHandlePos() const
{
    return m_scaleHandle->isVisible() ? m_scaleHandle->pos() : QPointF();
}

QPointF MoveLetterTool::rotateHandlePos() const
{
    return m_rotateHandle->isVisible() ? m_rotateHandle->pos() : QPointF();
}

void MoveLetterTool::pushSeedChange(const model::Seed &seed, bool commit)
{
    if (m_letter < 0 || m_letter >= m_project->letters().size())
        return;
    if (m_handleDrag == HandleDrag::Scale)
        m_stack->push(new commands::ScaleLetterCommand(m_project, m_letter, seed.scale, commit));
    else
        m_stack->push(new commands::RotateLetterCommand(m_project, m_letter, seed.angle, commit));
}

void MoveLetterTool::cancel(CanvasView *view)
{
    if (m_letter >= 0 && m_handleDrag != HandleDrag::None) {
        pushSeedChange(m_handleStart, true); // back where it began
        m_handleDrag = HandleDrag::None;
    }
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
