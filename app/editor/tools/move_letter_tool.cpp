// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/move_letter_tool.h"

#include "canvas/canvas_scene.h"
#include "canvas/canvas_view.h"
#include "canvas/letter_item.h"

#include <callipack/commands/project_commands.h>
#include <callipack/model/project.h>

#include <QApplication>
#include <QGraphicsEllipseItem>
#include <QKeyEvent>
#include <QGraphicsLineItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QImage>
#include <QMouseEvent>
#include <QTimer>
#include <QUndoStack>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <optional>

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
    m_readout = new QGraphicsRectItem;
    m_readout->setPen(QPen(QColor(20, 90, 200), 0));
    m_readout->setBrush(QColor(255, 255, 255, 235));
    m_readout->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    m_readout->setZValue(1001);
    m_readout->setAcceptedMouseButtons(Qt::NoButton);
    m_readout->setVisible(false);
    m_readoutText = new QGraphicsSimpleTextItem(m_readout);
    m_readoutText->setBrush(QColor(20, 40, 90));
    scene->addItem(m_readout);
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
        showReadout(m_handleDrag == HandleDrag::Scale
                        ? QCoreApplication::translate("MoveLetterTool", "scale %1").arg(seed.scale, 0, 'f', 3)
                        : QCoreApplication::translate("MoveLetterTool", "turn %1°").arg(seed.angle, 0, 'f', 1));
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
    QString text = QCoreApplication::translate("MoveLetterTool", "x %1  y %2")
                       .arg(m_lastPosition.x(), 0, 'f', 1)
                       .arg(m_lastPosition.y(), 0, 'f', 1);
    const auto &letters = m_project->letters();
    if (m_alignedWith.first >= 0 || m_alignedWith.second >= 0) {
        const int with = m_alignedWith.first >= 0 ? m_alignedWith.first : m_alignedWith.second;
        text += QCoreApplication::translate("MoveLetterTool", "  · lined up with ‘%1’").arg(model::letterText(letters.at(with)));
    }
    if (m_onEdge.first || m_onEdge.second)
        text += QCoreApplication::translate("MoveLetterTool", "  · on the container's edge");
    showReadout(text);
    return true;
}

namespace {

enum class Side { Left, Right, Top, Bottom };

/// How far the box must move along its side's axis so that side lies on the container's edge,
/// the inside beyond it, on every one of nine lines across the box that meets such an edge
/// within `radius` of the side; nullopt when none does, or the move is longer than `radius`.
std::optional<double> edgeShift(const QImage &container, const QRectF &box, double radius, Side side)
{
    if (container.isNull() || container.format() != QImage::Format_Grayscale8 || box.isEmpty())
        return std::nullopt;
    const bool across = side == Side::Left || side == Side::Right; // moves in x, looks along rows
    const double at = side == Side::Left ? box.left() : side == Side::Right ? box.right()
                    : side == Side::Top  ? box.top()
                                         : box.bottom();
    const int limit = across ? container.width() : container.height();
    const int lines = across ? container.height() : container.width();
    auto inside = [&](int along, int line) {
        if (along < 0 || along >= limit)
            return false;
        return across ? container.constScanLine(line)[along] == 0 : container.constScanLine(along)[line] == 0;
    };
    // The inside beyond the side: to the right of a left side, below a top one.
    const bool insideAfter = side == Side::Left || side == Side::Top;
    std::optional<double> shift;
    for (int k = 0; k < 9; ++k) {
        const double t = (k + 0.5) / 9.0;
        const int line = int(std::floor(across ? box.top() + t * box.height() : box.left() + t * box.width()));
        if (line < 0 || line >= lines)
            continue;
        std::optional<double> nearest;
        for (int e = int(std::floor(at - radius)); e <= int(std::ceil(at + radius)); ++e) {
            // The pixel edge e lies between pixels e − 1 and e.
            const bool before = inside(e - 1, line), after = inside(e, line);
            if (before == after || after != insideAfter)
                continue;
            if (!nearest || std::abs(e - at) < std::abs(*nearest - at))
                nearest = e;
        }
        if (!nearest)
            continue;
        const double d = *nearest - at;
        // Every line's edge cleared: the side goes past the farthest one.
        if (!shift)
            shift = d;
        else
            shift = insideAfter ? std::max(*shift, d) : std::min(*shift, d);
    }
    if (!shift || std::abs(*shift) > radius)
        return std::nullopt;
    return shift;
}

} // namespace

void MoveLetterTool::showReadout(const QString &text)
{
    if (text.isEmpty() || m_letter < 0 || m_letter >= m_scene->letterItems().size()) {
        m_readout->setVisible(false);
        return;
    }
    m_readoutText->setText(text);
    const QRectF r = m_readoutText->boundingRect();
    m_readoutText->setPos(4, 2);
    m_readout->setRect(QRectF(0, 0, r.width() + 8, r.height() + 4));
    // Below the letter's box, at its left: out of the way of the pointer and the letter.
    const QRectF box = m_scene->letterItems().at(m_letter)->box().boundingRect();
    m_readout->setPos(box.left(), box.bottom());
    m_readout->setVisible(true);
}

QString MoveLetterTool::readout() const
{
    return m_readout->isVisible() ? m_readoutText->text() : QString();
}

QPointF MoveLetterTool::aligned(const QPointF &position, const CanvasView *view, bool free)
{
    m_alignedWith = {-1, -1};
    m_onEdge = {false, false};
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
    // The box's sides onto the container's edge, where that is nearer than another letter's line.
    if (m_letter >= 0 && m_letter < m_scene->letterItems().size() && m_letter < letters.size()) {
        const QPointF shift = position - letters[m_letter].seed.position;
        const QRectF box = m_scene->letterItems().at(m_letter)->box().boundingRect().translated(shift);
        const QImage &container = m_project->container();
        for (const Side side : {Side::Left, Side::Right, Side::Top, Side::Bottom}) {
            const std::optional<double> d = edgeShift(container, box, radius, side);
            if (!d)
                continue;
            const bool across = side == Side::Left || side == Side::Right;
            double &best = across ? bestX : bestY;
            if (std::abs(*d) >= best)
                continue;
            best = std::abs(*d);
            if (across) {
                p.setX(position.x() + *d);
                m_alignedWith.first = -1;
                m_onEdge.first = true;
            } else {
                p.setY(position.y() + *d);
                m_alignedWith.second = -1;
                m_onEdge.second = true;
            }
        }
    }
    return p;
}

bool MoveLetterTool::mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
{
    if (m_letter < 0 || event->button() != Qt::LeftButton)
        return false;
    m_readout->setVisible(false);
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
    m_readout->setVisible(false);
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
