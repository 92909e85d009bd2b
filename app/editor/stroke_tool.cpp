// SPDX-License-Identifier: GPL-3.0-or-later
#include "stroke_tool.h"

#include "canvas_scene.h"

#include <callipack/commands/project_commands.h>
#include <callipack/model/project.h>

#include <QGraphicsPathItem>
#include <QMouseEvent>
#include <QUndoStack>

#include <algorithm>

namespace callipack::app {

StrokeTool::StrokeTool(model::Project *project, QUndoStack *stack, CanvasScene *scene)
    : m_project(project), m_stack(stack), m_scene(scene)
{
}

StrokeTool::~StrokeTool()
{
    delete m_preview;
}

void StrokeTool::setWidth(double width)
{
    m_width = std::clamp(width, 1.0, 500.0);
}

bool StrokeTool::mousePress(CanvasView *, QMouseEvent *event, const QPointF &scenePos)
{
    if (event->button() != Qt::LeftButton)
        return false;
    if (m_project->sourceImage().isNull() && m_project->container().isNull())
        return false; // nothing to paint on
    m_drawing = true;
    m_points = QPolygonF({scenePos});
    if (!m_preview) {
        m_preview = new QGraphicsPathItem;
        m_preview->setZValue(1.6);
        m_preview->setAcceptedMouseButtons(Qt::NoButton);
        m_scene->addItem(m_preview);
    }
    updatePreview();
    return true;
}

bool StrokeTool::mouseMove(CanvasView *, QMouseEvent *, const QPointF &scenePos)
{
    if (!m_drawing)
        return false;
    if (QLineF(m_points.last(), scenePos).length() >= 0.5)
        m_points.append(scenePos);
    updatePreview();
    return true;
}

bool StrokeTool::mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
{
    if (!m_drawing || event->button() != Qt::LeftButton)
        return false;
    mouseMove(view, event, scenePos);
    m_drawing = false;
    model::Stroke stroke;
    stroke.kind = m_kind;
    stroke.width = m_width;
    stroke.points = m_points;
    m_points.clear();
    updatePreview();
    m_stack->push(new commands::AddStrokeCommand(m_project, stroke));
    return true;
}

void StrokeTool::cancel(CanvasView *)
{
    m_drawing = false;
    m_points.clear();
    updatePreview();
}

void StrokeTool::updatePreview()
{
    if (!m_preview)
        return;
    m_preview->setPen(strokeDrawingPen(m_kind, m_width));
    m_preview->setPath(strokeDrawingPath(m_points));
}

} // namespace callipack::app
