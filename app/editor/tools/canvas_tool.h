// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QPointF>
#include <Qt>

class QKeyEvent;
class QMouseEvent;
class QWheelEvent;

namespace callipack::app {

class CanvasView;

/// What the canvas does with the left mouse button: one tool at a time (move letters now;
/// strokes, constraint curves and node editing later). A tool reads the model through the
/// scene and changes it only by pushing undo commands. Positions are in scene coordinates
/// (the container's pixel frame).
class CanvasTool
{
public:
    virtual ~CanvasTool() = default;
    /// A button went down on the canvas; true when the tool took the event.
    virtual bool mousePress(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) = 0;
    /// The mouse moved (with or without a button); true when the tool took the event.
    virtual bool mouseMove(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) = 0;
    /// A button went up; true when the tool took the event.
    virtual bool mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) = 0;
    /// The wheel turned over the canvas with Ctrl held (without it the view zooms); true when
    /// the tool took the event.
    virtual bool wheel(CanvasView *view, QWheelEvent *event, const QPointF &scenePos)
    {
        (void)view, (void)event, (void)scenePos;
        return false;
    }
    /// A double click on the canvas (after its press and release); true when taken.
    virtual bool mouseDoubleClick(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
    {
        (void)view, (void)event, (void)scenePos;
        return false;
    }
    /// A key pressed while the canvas has the focus (Escape always cancels); true when taken.
    virtual bool keyPress(CanvasView *view, QKeyEvent *event)
    {
        (void)view, (void)event;
        return false;
    }
    /// A key released while the canvas has the focus; true when taken.
    virtual bool keyRelease(CanvasView *view, QKeyEvent *event)
    {
        (void)view, (void)event;
        return false;
    }
    /// The tool became the canvas's tool (true) or stopped being it (false).
    virtual void setActive(bool active) { (void)active; }
    /// Abandons a gesture in progress (Escape, focus loss, the tool being switched off).
    virtual void cancel(CanvasView *view) = 0;
    /// The cursor the tool shows when idle.
    virtual Qt::CursorShape idleCursor() const { return Qt::ArrowCursor; }
};

} // namespace callipack::app
