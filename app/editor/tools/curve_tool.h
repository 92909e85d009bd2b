// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "tools/canvas_tool.h"

#include <callipack/model/types.h>

#include <QPolygonF>
#include <QString>

#include <functional>

class QGraphicsPathItem;
class QUndoStack;

namespace callipack::model { class Project; }

namespace callipack::app {

class CanvasScene;

/// Draws a free-hand curve on the canvas and turns it into one undo command on release:
/// - the object and background brushes of step 1 (§3.1): a stroke of the chosen width
///   (container pixels), "Add foreground stroke";
/// - the forced-cluster and exclusion lassos of step 3 (§3.2, Figs. 5 and 6): a closed curve,
///   "Add forced-cluster curve" / "Add exclusion curve";
/// - the guide-curve tool of step 5 (§4): an open curve starting on a glyph (or its subregion)
///   that steers its strokes' direction, "Add guide curve to ‘a’".
/// The curve shows while it is drawn; Escape drops it. A curve too small to mean anything (a
/// click, a lasso enclosing no area, a guide not started on a letter) pushes nothing and says why
/// through the notifier.
class CurveTool : public CanvasTool
{
public:
    enum class Mode { ForegroundStroke, BackgroundStroke, ForcedClusterLasso, ExclusionLasso, WordRegionLasso, GuideCurve };

    CurveTool(model::Project *project, QUndoStack *stack, CanvasScene *scene);
    ~CurveTool() override;

    void setMode(Mode mode);
    Mode mode() const { return m_mode; }
    /// Brush width in container pixels, clamped to [1, 500] (strokes only).
    void setWidth(double width);
    double width() const { return m_width; }
    /// Where the tool explains a curve it did not keep (default: nowhere).
    void setNotifier(std::function<void(const QString &)> notifier) { m_notify = std::move(notifier); }

    bool mousePress(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool mouseMove(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    void cancel(CanvasView *view) override;
    Qt::CursorShape idleCursor() const override { return Qt::CrossCursor; }

private:
    void updatePreview();
    void finish();
    /// The letter whose subregion or glyph (else letter box) is under a point, or -1.
    int letterUnder(const QPointF &scenePos) const;
    void notify(const QString &message) const;

    model::Project *m_project;
    QUndoStack *m_stack;
    CanvasScene *m_scene;
    Mode m_mode = Mode::ForegroundStroke;
    double m_width = 8.0;
    bool m_drawing = false;
    int m_letter = -1; // the guide curve's letter
    QPolygonF m_points;
    QGraphicsPathItem *m_preview = nullptr;
    std::function<void(const QString &)> m_notify;
};

} // namespace callipack::app
