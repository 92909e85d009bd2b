// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "canvas_tool.h"

#include <QPoint>

class QTimer;
class QUndoStack;

namespace callipack::model { class Project; }

namespace callipack::app {

class CanvasScene;

/// Drags letters by their seeds; a click without a drag selects the letter (Ctrl toggles). Every
/// mouse move pushes a MoveLetterCommand with commit = false and the release pushes commit =
/// true, so the stack merges the whole drag into one history entry; Escape puts the letter back
/// (the merged command becomes obsolete). Ctrl+wheel over a letter scales it (×1.1 a notch) and
/// Ctrl+Shift+wheel turns it (5° a notch); a run of notches is one history entry, ended by a
/// pause of half a second, a mouse press or another letter.
class MoveLetterTool : public CanvasTool
{
public:
    /// A tool editing `project` through `stack`, finding letters in `scene`.
    MoveLetterTool(model::Project *project, QUndoStack *stack, CanvasScene *scene);

    bool mousePress(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool mouseMove(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    void cancel(CanvasView *view) override;
    bool wheel(CanvasView *view, QWheelEvent *event, const QPointF &scenePos) override;
    /// Ends a run of wheel notches: the next notch starts a new history entry.
    void endWheel();

    /// The letter being dragged, or -1.
    int activeLetter() const { return m_letter; }

private:
    void push(const QPointF &position, bool commit);
    void setHovered(int letter);

    model::Project *m_project;
    QUndoStack *m_stack;
    CanvasScene *m_scene;

    int m_letter = -1;       // the letter under the press, while the button is down
    int m_hovered = -1;
    bool m_dragging = false; // moved past the drag distance: commands are being pushed
    QPoint m_pressViewPos;
    QPointF m_pressScenePos;
    QPointF m_startSeed;
    QPointF m_lastPosition;

    enum class WheelKind { None, Scale, Rotate };
    WheelKind m_wheelKind = WheelKind::None; // the run of wheel notches in progress
    int m_wheelLetter = -1;
    QTimer *m_wheelTimer = nullptr;
};

} // namespace callipack::app
