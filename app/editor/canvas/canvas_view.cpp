// SPDX-License-Identifier: GPL-3.0-or-later
#include "canvas/canvas_view.h"

#include <QContextMenuEvent>

#include "canvas/canvas_scene.h"
#include "tools/canvas_tool.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QScrollBar>
#include <QWheelEvent>

#include <cmath>

namespace callipack::app {

namespace {
constexpr double kZoomStep = 1.25;
}

CanvasView::CanvasView(CanvasScene *scene, QWidget *parent)
    : QGraphicsView(scene, parent), m_scene(scene)
{
    setObjectName(QStringLiteral("canvas"));
    setRenderHints(QPainter::Antialiasing | QPainter::SmoothPixmapTransform);
    setBackgroundBrush(QColor(0x4a, 0x4d, 0x52));
    setTransformationAnchor(NoAnchor); // zooming anchors by hand, see scaleAbout()
    setResizeAnchor(AnchorViewCenter);
    setDragMode(NoDrag);
    setViewportUpdateMode(SmartViewportUpdate);
    setMouseTracking(true);
    viewport()->setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
}

void CanvasView::setTool(CanvasTool *tool)
{
    if (m_tool == tool)
        return;
    if (m_tool) {
        m_tool->cancel(this);
        m_tool->setActive(false);
    }
    m_tool = tool;
    if (m_tool)
        m_tool->setActive(true);
    viewport()->setCursor(m_tool ? m_tool->idleCursor() : Qt::ArrowCursor);
}

double CanvasView::zoom() const
{
    // The view never rotates or shears: the horizontal scale is the zoom.
    return transform().m11();
}

void CanvasView::setZoom(double factor)
{
    if (!(factor > 0))
        return;
    scaleAbout(factor / zoom(), viewport()->rect().center());
}

void CanvasView::scaleAbout(double factor, const QPoint &anchor)
{
    const double current = zoom();
    const double target = qBound(minZoom(), current * factor, maxZoom());
    if (qFuzzyCompare(target, current))
        return;
    // QGraphicsView's own AnchorUnderMouse reads QCursor::pos() and the last move it saw;
    // anchoring by hand follows the event's position exactly.
    const QPointF fixed = mapToScene(anchor);
    scale(target / current, target / current);
    const QPoint drift = mapFromScene(fixed) - anchor;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() + drift.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() + drift.y());
    Q_EMIT zoomChanged(zoom());
}

void CanvasView::zoomIn()
{
    scaleAbout(kZoomStep, viewport()->rect().center());
}

void CanvasView::zoomOut()
{
    scaleAbout(1.0 / kZoomStep, viewport()->rect().center());
}

void CanvasView::fitToWindow()
{
    const QRectF rect = m_scene->drawingRect();
    if (rect.isEmpty())
        return;
    const double before = zoom();
    fitInView(rect.adjusted(-8, -8, 8, 8), Qt::KeepAspectRatio);
    // fitInView may go past the zoom range for tiny or huge drawings.
    const double clamped = qBound(minZoom(), zoom(), maxZoom());
    if (!qFuzzyCompare(clamped, zoom()))
        scale(clamped / zoom(), clamped / zoom());
    centerOn(rect.center());
    if (!qFuzzyCompare(before, zoom()))
        Q_EMIT zoomChanged(zoom());
}

void CanvasView::actualSize()
{
    const double before = zoom();
    const QPointF centre = mapToScene(viewport()->rect().center());
    resetTransform();
    centerOn(centre);
    if (!qFuzzyCompare(before, zoom()))
        Q_EMIT zoomChanged(zoom());
}

void CanvasView::wheelEvent(QWheelEvent *event)
{
    if ((event->modifiers() & Qt::ControlModifier) && m_tool
        && m_tool->wheel(this, event, mapToScene(event->position().toPoint()))) {
        event->accept();
        return;
    }
    const int delta = event->angleDelta().y();
    if (delta == 0 || (event->modifiers() & Qt::ShiftModifier)) {
        QGraphicsView::wheelEvent(event); // horizontal wheels and Shift scroll
        return;
    }
    // 120 units per notch; touchpads send smaller deltas and zoom smoothly.
    scaleAbout(std::pow(kZoomStep, delta / 120.0), event->position().toPoint());
    event->accept();
}

void CanvasView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && m_spaceHeld)) {
        m_panning = true;
        m_panLast = event->position().toPoint();
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    if (m_tool && m_tool->mousePress(this, event, mapToScene(event->position().toPoint()))) {
        event->accept();
        return;
    }
    QGraphicsView::mousePressEvent(event);
}

void CanvasView::mouseMoveEvent(QMouseEvent *event)
{
    const QPoint pos = event->position().toPoint();
    if (m_panning) {
        const QPoint delta = pos - m_panLast;
        m_panLast = pos;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
        event->accept();
        return;
    }
    const QPointF scenePos = mapToScene(pos);
    Q_EMIT cursorMoved(scenePos);
    if (m_tool && m_tool->mouseMove(this, event, scenePos)) {
        event->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void CanvasView::mouseReleaseEvent(QMouseEvent *event)
{
    if ((event->button() == Qt::MiddleButton || event->button() == Qt::LeftButton) && m_panning) {
        m_panning = false;
        viewport()->setCursor(m_spaceHeld ? Qt::OpenHandCursor : m_tool ? m_tool->idleCursor() : Qt::ArrowCursor);
        event->accept();
        return;
    }
    if (m_tool && m_tool->mouseRelease(this, event, mapToScene(event->position().toPoint()))) {
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}

void CanvasView::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (!m_spaceHeld && m_tool && m_tool->mouseDoubleClick(this, event, mapToScene(event->position().toPoint()))) {
        event->accept();
        return;
    }
    QGraphicsView::mouseDoubleClickEvent(event);
}

void CanvasView::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Escape && m_tool) {
        m_tool->cancel(this);
        event->accept();
        return;
    }
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        if (m_tool)
            m_tool->cancel(this);
        m_spaceHeld = true;
        viewport()->setCursor(Qt::OpenHandCursor);
        event->accept();
        return;
    }
    if (event->key() == Qt::Key_Space) { // auto-repeat while held
        event->accept();
        return;
    }
    if (m_tool && m_tool->keyPress(this, event)) {
        event->accept();
        return;
    }
    QGraphicsView::keyPressEvent(event);
}

void CanvasView::keyReleaseEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = false;
        if (!m_panning)
            viewport()->setCursor(m_tool ? m_tool->idleCursor() : Qt::ArrowCursor);
        event->accept();
        return;
    }
    if (m_tool && m_tool->keyRelease(this, event)) {
        event->accept();
        return;
    }
    QGraphicsView::keyReleaseEvent(event);
}

void CanvasView::focusOutEvent(QFocusEvent *event)
{
    // A space released in another window never arrives here.
    m_spaceHeld = false;
    QGraphicsView::focusOutEvent(event);
}

void CanvasView::leaveEvent(QEvent *event)
{
    Q_EMIT cursorLeft();
    QGraphicsView::leaveEvent(event);
}

void CanvasView::contextMenuEvent(QContextMenuEvent *event)
{
    Q_EMIT contextMenuRequested(mapToScene(event->pos()), event->globalPos());
    event->accept();
}

} // namespace callipack::app
