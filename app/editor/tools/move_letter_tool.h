// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/model/types.h>
#include "tools/canvas_tool.h"

#include <QPoint>

class QGraphicsEllipseItem;
class QGraphicsLineItem;
class QGraphicsRectItem;
class QGraphicsSimpleTextItem;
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
/// A single selected letter shows two handles: a square at its box's corner scales it about its
/// seed and a round one above it turns it (Shift snaps to 15°); each drag is one entry.
class MoveLetterTool : public CanvasTool
{
public:
    /// A tool editing `project` through `stack`, finding letters in `scene`.
    MoveLetterTool(model::Project *project, QUndoStack *stack, CanvasScene *scene);

    bool mousePress(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool mouseMove(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    /// Arrow keys nudge the selected letters by a container pixel (Shift: ten), one undo step
    /// per press-and-hold (issue 18).
    bool keyPress(CanvasView *view, QKeyEvent *event) override;
    bool keyRelease(CanvasView *view, QKeyEvent *event) override;
    void cancel(CanvasView *view) override;
    bool wheel(CanvasView *view, QWheelEvent *event, const QPointF &scenePos) override;
    /// Ends a run of wheel notches: the next notch starts a new history entry.
    void endWheel();

    /// The letter being dragged, or -1.
    int activeLetter() const { return m_letter; }

    void setActive(bool active) override;
    /// Places the handles on the single selected letter, or hides them (call after selection
    /// or model changes).
    void updateHandles();
    /// Where the handles are (scene coordinates); null when hidden.
    QPointF scaleHandlePos() const;
    QPointF rotateHandlePos() const;

    /// The letters the last drag step lined the moved seed up with (issue 18, snapping): the
    /// one whose x it took, the one whose y, −1 for none.
    QPair<int, int> alignedWith() const { return m_alignedWith; }
    /// Whether the last drag step put the letter's box on the container's edge across (first)
    /// and down (second).
    QPair<bool, bool> onContainerEdge() const { return m_onEdge; }
    /// The readout drawn beside the letter while a drag, a scale or a turn goes on ("x 120.5
    /// y 88.0", "scale 1.25", "turn −30°"); empty when none is shown.
    QString readout() const;

private:
    void push(const QPointF &position, bool commit);
    /// A dragged seed lined up with other letters' seeds: its x onto one within 6 screen pixels,
    /// its y likewise (so letters share a column or a line), or its box's side onto the
    /// container's edge within the same distance, whichever is nearer; Alt drags freely.
    QPointF aligned(const QPointF &position, const CanvasView *view, bool free);
    /// Shows `text` beside the dragged letter (nothing for an empty text).
    void showReadout(const QString &text);
    void pushSeedChange(const model::Seed &seed, bool commit);
    int selectedLetter() const;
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
    QPair<int, int> m_alignedWith{-1, -1};
    QPair<bool, bool> m_onEdge{false, false};
    QGraphicsRectItem *m_readout = nullptr; ///< the readout's box, holding its text
    QGraphicsSimpleTextItem *m_readoutText = nullptr;

    enum class HandleDrag { None, Scale, Rotate };
    HandleDrag m_handleDrag = HandleDrag::None;
    model::Seed m_handleStart;
    bool m_active = false;
    QGraphicsRectItem *m_scaleHandle = nullptr;
    QGraphicsEllipseItem *m_rotateHandle = nullptr;
    QGraphicsLineItem *m_rotateStem = nullptr;

    enum class WheelKind { None, Scale, Rotate };
    WheelKind m_wheelKind = WheelKind::None; // the run of wheel notches in progress
    int m_wheelLetter = -1;
    QTimer *m_wheelTimer = nullptr;
    QVector<int> m_nudged; ///< the letters the arrow key being held moves
};

} // namespace callipack::app
