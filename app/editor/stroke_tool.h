// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "canvas_tool.h"

#include <callipack/model/types.h>

#include <QPolygonF>

class QGraphicsPathItem;
class QUndoStack;

namespace callipack::model { class Project; }

namespace callipack::app {

class CanvasScene;

/// Step 1 (§3.1): paints foreground or background strokes on the photo with a round brush of
/// the chosen width (container pixels). The stroke shows while it is drawn; the release pushes
/// one AddStrokeCommand ("Add foreground stroke"). Escape drops the stroke being drawn.
class StrokeTool : public CanvasTool
{
public:
    StrokeTool(model::Project *project, QUndoStack *stack, CanvasScene *scene);
    ~StrokeTool() override;

    void setKind(model::Stroke::Kind kind) { m_kind = kind; }
    model::Stroke::Kind kind() const { return m_kind; }
    /// Brush width in container pixels, clamped to [1, 500].
    void setWidth(double width);
    double width() const { return m_width; }

    bool mousePress(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool mouseMove(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    void cancel(CanvasView *view) override;
    Qt::CursorShape idleCursor() const override { return Qt::CrossCursor; }

private:
    void updatePreview();

    model::Project *m_project;
    QUndoStack *m_stack;
    CanvasScene *m_scene;
    model::Stroke::Kind m_kind = model::Stroke::Kind::Foreground;
    double m_width = 8.0;
    bool m_drawing = false;
    QPolygonF m_points;
    QGraphicsPathItem *m_preview = nullptr;
};

} // namespace callipack::app
