// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/curve_tool.h"

#include "canvas/canvas_scene.h"
#include "canvas/letter_item.h"

#include <callipack/commands/project_commands.h>
#include <callipack/model/project.h>

#include <QCoreApplication>
#include <QGraphicsPathItem>
#include <QMouseEvent>
#include <QUndoStack>

#include <algorithm>
#include <cmath>

namespace callipack::app {

namespace {

// One context for lupdate and at run time.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(callipack::app::CurveTool)
};

double polygonArea(const QPolygonF &polygon)
{
    double twice = 0;
    for (int i = 0; i < polygon.size(); ++i) {
        const QPointF &a = polygon[i];
        const QPointF &b = polygon[(i + 1) % polygon.size()];
        twice += a.x() * b.y() - b.x() * a.y();
    }
    return std::abs(twice) / 2;
}

double polylineLength(const QPolygonF &points)
{
    double length = 0;
    for (int i = 1; i < points.size(); ++i)
        length += QLineF(points[i - 1], points[i]).length();
    return length;
}

} // namespace

CurveTool::CurveTool(model::Project *project, QUndoStack *stack, CanvasScene *scene)
    : m_project(project), m_stack(stack), m_scene(scene)
{
}

CurveTool::~CurveTool()
{
    delete m_preview;
}

void CurveTool::setMode(Mode mode)
{
    if (m_drawing)
        cancel(nullptr);
    m_mode = mode;
}

void CurveTool::setWidth(double width)
{
    m_width = std::clamp(width, 1.0, 500.0);
}

void CurveTool::notify(const QString &message) const
{
    if (m_notify)
        m_notify(message);
}

int CurveTool::letterUnder(const QPointF &scenePos) const
{
    for (const model::Subregion &region : m_project->subregions())
        if (region.path.contains(scenePos))
            return region.letter;
    for (const model::WarpedGlyph &glyph : m_project->glyphs())
        if (glyph.outline.boundingRect().contains(scenePos))
            return glyph.letter;
    return m_scene->letterAt(scenePos);
}

bool CurveTool::mousePress(CanvasView *, QMouseEvent *event, const QPointF &scenePos)
{
    if (event->button() != Qt::LeftButton)
        return false;
    const CanvasScene::Layer layer = m_mode == Mode::GuideCurve ? CanvasScene::Layer::Guides
        : (m_mode == Mode::ForcedClusterLasso || m_mode == Mode::ExclusionLasso || m_mode == Mode::WordRegionLasso) ? CanvasScene::Layer::Constraints
                                                                                 : CanvasScene::Layer::Strokes;
    if (m_scene->isLayerLocked(layer) || !m_scene->isLayerVisible(layer)) {
        notify(Text::tr("The %1 layer is hidden or locked (Layers dock)")
                   .arg(CanvasScene::layerName(layer).remove(QLatin1Char('&'))));
        return true;
    }
    switch (m_mode) {
    case Mode::ForegroundStroke:
    case Mode::BackgroundStroke:
        if (m_project->sourceImage().isNull() && m_project->container().isNull())
            return false; // nothing to paint on
        break;
    case Mode::ForcedClusterLasso:
    case Mode::ExclusionLasso:
    case Mode::WordRegionLasso:
        if (m_project->container().isNull()) {
            notify(Text::tr("Constraint curves need a container: segment the photo or open a container image first."));
            return true;
        }
        break;
    case Mode::GuideCurve:
        m_letter = letterUnder(scenePos);
        if (m_letter < 0) {
            notify(Text::tr("Start a guide curve on a glyph: it steers that glyph's strokes."));
            return true;
        }
        break;
    }
    m_drawing = true;
    m_points = QPolygonF({scenePos});
    if (!m_preview) {
        m_preview = new QGraphicsPathItem;
        m_preview->setZValue(3.6); // over everything but the letters
        m_preview->setAcceptedMouseButtons(Qt::NoButton);
        m_scene->addItem(m_preview);
    }
    updatePreview();
    return true;
}

bool CurveTool::mouseMove(CanvasView *, QMouseEvent *, const QPointF &scenePos)
{
    if (!m_drawing)
        return false;
    if (QLineF(m_points.last(), scenePos).length() >= 0.5)
        m_points.append(scenePos);
    updatePreview();
    return true;
}

bool CurveTool::mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
{
    if (!m_drawing || event->button() != Qt::LeftButton)
        return false;
    mouseMove(view, event, scenePos);
    m_drawing = false;
    finish();
    m_points.clear();
    updatePreview();
    return true;
}

void CurveTool::finish()
{
    switch (m_mode) {
    case Mode::ForegroundStroke:
    case Mode::BackgroundStroke: {
        model::Stroke stroke;
        stroke.kind = m_mode == Mode::ForegroundStroke ? model::Stroke::Kind::Foreground
                                                       : model::Stroke::Kind::Background;
        stroke.width = m_width;
        stroke.points = m_points;
        m_stack->push(new commands::AddStrokeCommand(m_project, stroke));
        return;
    }
    case Mode::ForcedClusterLasso:
    case Mode::ExclusionLasso: {
        // At least a few pixels enclosed: a click or a line encloses nothing.
        if (m_points.size() < 3 || polygonArea(m_points) < 4.0) {
            notify(Text::tr("Draw round the area: the lasso closes itself where you let go."));
            return;
        }
        model::ConstraintCurve curve;
        curve.kind = m_mode == Mode::ForcedClusterLasso ? model::ConstraintCurve::Kind::ForcedCluster
                                                        : model::ConstraintCurve::Kind::Exclusion;
        curve.polygon = m_points;
        m_stack->push(new commands::AddConstraintCommand(m_project, curve));
        return;
    }
    case Mode::WordRegionLasso: {
        if (m_points.size() < 3 || polygonArea(m_points) < 4.0) {
            notify(Text::tr("Draw round the words: the lasso closes itself where you let go."));
            return;
        }
        // The words: those of the letters drawn round, else those of the selected letters.
        model::ConstraintCurve curve;
        curve.kind = model::ConstraintCurve::Kind::WordRegion;
        curve.polygon = m_points;
        const auto &letters = m_project->letters();
        for (int i = 0; i < letters.size(); ++i)
            if (m_points.containsPoint(letters[i].seed.position, Qt::OddEvenFill) && !curve.words.contains(letters[i].word))
                curve.words.append(letters[i].word);
        if (curve.words.isEmpty())
            for (const LetterItem *item : m_scene->letterItems())
                if (item->isSelected() && item->index() < letters.size() && !curve.words.contains(letters[item->index()].word))
                    curve.words.append(letters[item->index()].word);
        if (curve.words.isEmpty()) {
            notify(Text::tr("Draw the word region round the letters of its words, or select them first."));
            return;
        }
        std::sort(curve.words.begin(), curve.words.end());
        // A word belongs to one region: the new one takes it from an older one.
        for (int c = int(m_project->constraints().size()) - 1; c >= 0; --c) {
            const model::ConstraintCurve &old = m_project->constraints()[c];
            if (old.kind != model::ConstraintCurve::Kind::WordRegion)
                continue;
            for (const int w : curve.words)
                if (old.words.contains(w)) {
                    notify(Text::tr("Word %1 already has a word region: delete that one first (right-click it).").arg(w + 1));
                    return;
                }
        }
        m_stack->push(new commands::AddConstraintCommand(m_project, curve));
        return;
    }
    case Mode::GuideCurve:
        if (m_points.size() < 2 || polylineLength(m_points) < 2.0) {
            notify(Text::tr("Drag along the direction the strokes should follow."));
            return;
        }
        if (m_letter >= 0 && m_letter < m_project->letters().size())
            m_stack->push(new commands::AddGuideCurveCommand(m_project, m_letter, m_points));
        return;
    }
}

void CurveTool::cancel(CanvasView *)
{
    m_drawing = false;
    m_points.clear();
    updatePreview();
}

void CurveTool::updatePreview()
{
    if (!m_preview)
        return;
    switch (m_mode) {
    case Mode::ForegroundStroke:
    case Mode::BackgroundStroke:
        m_preview->setPen(strokeDrawingPen(m_mode == Mode::ForegroundStroke ? model::Stroke::Kind::Foreground
                                                                            : model::Stroke::Kind::Background,
                                           m_width));
        m_preview->setBrush(Qt::NoBrush);
        m_preview->setPath(strokeDrawingPath(m_points));
        break;
    case Mode::ForcedClusterLasso:
    case Mode::ExclusionLasso:
    case Mode::WordRegionLasso:
        styleConstraintItem(m_preview, m_mode == Mode::ForcedClusterLasso ? model::ConstraintCurve::Kind::ForcedCluster
                                       : m_mode == Mode::ExclusionLasso   ? model::ConstraintCurve::Kind::Exclusion
                                                                          : model::ConstraintCurve::Kind::WordRegion);
        m_preview->setPath(m_points.size() >= 2 ? constraintDrawingPath(m_points) : QPainterPath());
        break;
    case Mode::GuideCurve:
        m_preview->setPen(guideDrawingPen());
        m_preview->setBrush(Qt::NoBrush);
        m_preview->setPath(guideDrawingPath(m_points));
        break;
    }
}

} // namespace callipack::app
