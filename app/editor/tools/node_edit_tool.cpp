// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/node_edit_tool.h"

#include "canvas/canvas_scene.h"
#include "canvas/canvas_view.h"
#include "tools/path_nodes.h"

#include <callipack/commands/project_commands.h>
#include <callipack/model/project.h>
#include <callipack/stages/progress.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainterPathStroker>
#include <QPen>
#include <QUndoStack>

#include <cmath>
#include <limits>

namespace callipack::app {

namespace {
/// Screen pixels the pointer moves before a pressed node follows it.
constexpr int kDragThreshold = 2;
} // namespace

namespace {

constexpr double kHandle = 7.0;    // px on screen
constexpr double kPickRadius = 8.0; // px on screen

QString tr(const char *text)
{
    // The context lupdate gives tr() calls in this namespace's file.
    return QCoreApplication::translate("callipack::app::NodeEditTool", text);
}

} // namespace

NodeEditTool::NodeEditTool(model::Project *project, QUndoStack *stack, CanvasScene *scene,
                           const geometry::GlyphProvider *glyphs, SettingsProvider settings, Reporter status)
    : m_project(project), m_stack(stack), m_scene(scene), m_glyphs(glyphs), m_settings(std::move(settings)),
      m_status(std::move(status)), m_liveContext(std::make_unique<QObject>())
{
    m_livePool.setMaxThreadCount(1);
}

NodeEditTool::~NodeEditTool()
{
    // A live re-match under way uses the glyph provider and the plugins, which outlive the tool:
    // wait for it; its queued result goes with m_liveContext.
    m_livePool.clear();
    m_livePool.waitForDone();
    clearSelection();
}

QGraphicsPathItem *NodeEditTool::targetItem() const
{
    if (m_target == Target::Subregion && m_index >= 0 && m_index < m_scene->subregionItems().size())
        return m_scene->subregionItems().at(m_index);
    if (m_target == Target::Glyph && m_index >= 0 && m_index < m_scene->glyphItems().size())
        return m_scene->glyphItems().at(m_index);
    if (m_target == Target::Constraint && m_index >= 0 && m_index < m_scene->constraintItems().size())
        return m_scene->constraintItems().at(m_index);
    return nullptr;
}

QPainterPath NodeEditTool::modelPath() const
{
    if (m_target == Target::Subregion && m_index >= 0 && m_index < m_project->subregions().size())
        return m_project->subregions().at(m_index).path;
    if (m_target == Target::Glyph && m_index >= 0 && m_index < m_project->glyphs().size())
        return m_project->glyphs().at(m_index).outline;
    if (m_target == Target::Constraint && m_index >= 0 && m_index < m_project->constraints().size())
        return constraintDrawingPath(m_project->constraints().at(m_index).polygon);
    return {};
}

void NodeEditTool::clearSelection()
{
    qDeleteAll(m_handles);
    m_handles.clear();
    m_target = Target::None;
    m_index = -1;
    m_dragElement = -1;
    m_selectedNode = -1;
}

void NodeEditTool::select(Target target, int index)
{
    const int node = (target == m_target && index == m_index) ? m_selectedNode : -1;
    clearSelection();
    m_target = target;
    m_index = index;
    if (modelPath().isEmpty()) {
        clearSelection();
        return;
    }
    m_selectedNode = node < modelPath().elementCount() ? node : -1;
    showNodes(modelPath());
}

void NodeEditTool::picked() const
{
    if (!m_picked || !m_project)
        return;
    int letter = -1;
    if (m_target == Target::Glyph && m_index >= 0 && m_index < m_project->glyphs().size())
        letter = m_project->glyphs()[m_index].letter;
    else if (m_target == Target::Subregion && m_index >= 0 && m_index < m_project->subregions().size())
        letter = m_project->subregions()[m_index].letter;
    if (letter >= 0)
        m_picked(letter);
}

void NodeEditTool::selectNode(int element)
{
    m_selectedNode = element >= 0 && element < modelPath().elementCount() ? element : -1;
    showNodes(m_dragElement >= 0 ? m_preview : modelPath());
}

bool NodeEditTool::locked() const
{
    return (m_target == Target::Glyph && m_scene->isLayerLocked(CanvasScene::Layer::Glyphs))
        || (m_target == Target::Subregion && m_scene->isLayerLocked(CanvasScene::Layer::Subregions))
        || (m_target == Target::Constraint && m_scene->isLayerLocked(CanvasScene::Layer::Constraints));
}

bool NodeEditTool::insertNodeAt(const QPointF &scenePos, double tolerance)
{
    if (m_target == Target::None || locked())
        return false;
    const std::optional<NodeEdit> edit = insertNode(modelPath(), scenePos, tolerance);
    if (!edit)
        return false;
    m_selectedNode = edit->element;
    commit(edit->path, Edit::Insert);
    return true;
}

bool NodeEditTool::deleteSelectedNode()
{
    if (m_target == Target::None || m_selectedNode < 0 || locked())
        return false;
    const std::optional<NodeEdit> edit = deleteNode(modelPath(), m_selectedNode);
    if (!edit) {
        if (m_status && isOnCurveNode(modelPath(), m_selectedNode))
            m_status(tr("A closed path keeps at least three nodes"));
        return false;
    }
    m_selectedNode = -1;
    commit(edit->path, Edit::Delete);
    return true;
}

bool NodeEditTool::toggleSelectedNodeSmooth()
{
    if (m_target == Target::None || m_target == Target::Constraint || m_selectedNode < 0 || locked())
        return false; // a constraint curve is a polygon: its nodes are corners
    const bool wasSmooth = isSmoothNode(modelPath(), m_selectedNode);
    const std::optional<NodeEdit> edit = toggleSmooth(modelPath(), m_selectedNode);
    if (!edit)
        return false;
    m_selectedNode = edit->element;
    commit(edit->path, wasSmooth ? Edit::Corner : Edit::Smooth);
    return true;
}

bool NodeEditTool::mouseDoubleClick(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
{
    if (event->button() != Qt::LeftButton || m_target == Target::None)
        return false;
    const double radius = kPickRadius / std::max(1e-9, view->transform().m11());
    insertNodeAt(scenePos, radius);
    return true;
}

bool NodeEditTool::keyPress(CanvasView *, QKeyEvent *event)
{
    if (m_target == Target::None || m_dragElement >= 0 || event->modifiers() & (Qt::ControlModifier | Qt::AltModifier))
        return false;
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace)
        return deleteSelectedNode() || m_selectedNode >= 0;
    if (event->key() == Qt::Key_S)
        return toggleSelectedNodeSmooth() || m_selectedNode >= 0;
    return false;
}

void NodeEditTool::showNodes(const QPainterPath &path)
{
    qDeleteAll(m_handles);
    m_handles.clear();
    const QPen pen(QColor(20, 90, 200), 0);
    for (int i = 0; i < path.elementCount(); ++i) {
        const QPainterPath::Element e = path.elementAt(i);
        const bool control = e.type == QPainterPath::CurveToElement || e.type == QPainterPath::CurveToDataElement;
        const bool onCurve = !control
            || (e.type == QPainterPath::CurveToDataElement && i + 1 < path.elementCount()
                && path.elementAt(i + 1).type != QPainterPath::CurveToDataElement);
        QAbstractGraphicsShapeItem *item = nullptr;
        const QRectF box(-kHandle / 2, -kHandle / 2, kHandle, kHandle);
        if (onCurve)
            item = new QGraphicsRectItem(box);
        else
            item = new QGraphicsEllipseItem(box.adjusted(1, 1, -1, -1));
        item->setPen(pen);
        item->setBrush(i == m_selectedNode ? QColor(255, 140, 0) : onCurve ? QColor(255, 255, 255) : QColor(20, 90, 200));
        item->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        item->setAcceptedMouseButtons(Qt::NoButton);
        item->setZValue(1000);
        item->setPos(e.x, e.y);
        m_scene->addItem(item);
        m_handles.append(item);
    }
}

QVector<QPointF> NodeEditTool::nodePositions() const
{
    QVector<QPointF> out;
    for (const QGraphicsItem *h : m_handles)
        out.append(h->pos());
    return out;
}

QPainterPath NodeEditTool::moved(const QPainterPath &path, int element, const QPointF &to) const
{
    QPainterPath out = path;
    const QPainterPath::Element e = path.elementAt(element);
    const QPointF delta = to - QPointF(e.x, e.y);
    auto shift = [&](int i) {
        if (i >= 0 && i < out.elementCount()) {
            const QPainterPath::Element f = path.elementAt(i);
            out.setElementPositionAt(i, f.x + delta.x(), f.y + delta.y());
        }
    };
    shift(element);
    const int count = path.elementCount();
    const bool endOfCurve = e.type == QPainterPath::CurveToDataElement && element >= 2
        && path.elementAt(element - 2).type == QPainterPath::CurveToElement;
    const bool onCurve = e.type == QPainterPath::MoveToElement || e.type == QPainterPath::LineToElement || endOfCurve;
    if (!onCurve)
        return out;
    // An on-curve point takes its handles along: the one before it (ending a curve) and the
    // one after it (starting the next curve).
    if (endOfCurve)
        shift(element - 1);
    if (element + 1 < count && path.elementAt(element + 1).type == QPainterPath::CurveToElement)
        shift(element + 1);
    // A closed subpath's first point (moveTo) and last point coincide: keep them together.
    int start = element;
    while (start > 0 && path.elementAt(start).type != QPainterPath::MoveToElement)
        --start;
    int end = start + 1;
    while (end < count && path.elementAt(end).type != QPainterPath::MoveToElement)
        ++end;
    const QPointF first(path.elementAt(start).x, path.elementAt(start).y);
    const QPointF last(path.elementAt(end - 1).x, path.elementAt(end - 1).y);
    if (end - 1 > start && QLineF(first, last).length() < 1e-9) {
        if (element == start) {
            shift(end - 1);
            if (path.elementAt(end - 1).type == QPainterPath::CurveToDataElement)
                shift(end - 2);
        } else if (element == end - 1) {
            shift(start);
            if (start + 1 < count && path.elementAt(start + 1).type == QPainterPath::CurveToElement)
                shift(start + 1);
        }
    }
    return out;
}

bool NodeEditTool::mousePress(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
{
    if (event->button() != Qt::LeftButton)
        return false;
    // A node of the selected path, within the pick radius on screen.
    const double radius = kPickRadius / std::max(1e-9, view->transform().m11());
    int best = -1;
    double bestDistance = radius;
    for (int i = 0; i < m_handles.size(); ++i) {
        const double d = QLineF(m_handles[i]->pos(), scenePos).length();
        if (d <= bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    const bool glyphsLocked = m_scene->isLayerLocked(CanvasScene::Layer::Glyphs);
    const bool subregionsLocked = m_scene->isLayerLocked(CanvasScene::Layer::Subregions);
    const bool curvesLocked = m_scene->isLayerLocked(CanvasScene::Layer::Constraints);
    if (best >= 0 && locked()) {
        if (m_status)
            m_status(m_target == Target::Glyph       ? tr("The Warped Glyphs layer is locked (Layers dock)")
                     : m_target == Target::Subregion ? tr("The Subregions layer is locked (Layers dock)")
                                                     : tr("The Constraint Curves layer is locked (Layers dock)"));
        return true;
    }
    if (best >= 0) {
        m_selectedNode = best;
        m_dragElement = best;
        ++m_drag;
        m_liveRematches = 0;
        m_liveHasWanted = false;
        m_liveGlyph.reset();
        m_dragStart = modelPath();
        m_preview = m_dragStart;
        m_pressPos = event->position().toPoint();
        m_dragMoved = false;
        showNodes(m_dragStart);
        return true;
    }
    // On the selected path's outline: keep it (a double click there inserts a node).
    if (m_target != Target::None) {
        QPainterPathStroker stroker;
        stroker.setWidth(2 * radius);
        if (stroker.createStroke(modelPath()).contains(scenePos))
            return true;
    }
    // Otherwise select what is under the cursor: a glyph first, then a constraint curve's
    // outline, a subregion, and the inside of a constraint curve (an exclusion has no
    // subregion under it).
    const auto &glyphs = m_scene->glyphItems();
    for (int i = int(glyphs.size()) - 1; !glyphsLocked && i >= 0; --i)
        if (glyphs[i]->isVisible() && glyphs[i]->path().contains(scenePos)) {
            select(Target::Glyph, i);
            picked();
            return true;
        }
    const auto &curves = m_scene->constraintItems();
    QPainterPathStroker outline;
    outline.setWidth(2 * radius);
    for (int i = int(curves.size()) - 1; !curvesLocked && i >= 0; --i)
        if (curves[i]->isVisible() && outline.createStroke(curves[i]->path()).contains(scenePos)) {
            select(Target::Constraint, i);
            return true;
        }
    const auto &regions = m_scene->subregionItems();
    for (int i = int(regions.size()) - 1; !subregionsLocked && i >= 0; --i)
        if (regions[i]->isVisible() && regions[i]->path().contains(scenePos)) {
            select(Target::Subregion, i);
            picked();
            return true;
        }
    for (int i = int(curves.size()) - 1; !curvesLocked && i >= 0; --i)
        if (curves[i]->isVisible() && curves[i]->path().contains(scenePos)) {
            select(Target::Constraint, i);
            return true;
        }
    clearSelection();
    return true;
}

QPointF NodeEditTool::constrainedSubregionPoint(const QPointF &to, double snapRadius, bool free, int *snappedTo) const
{
    *snappedTo = -1;
    QPointF p = to;
    if (!free) {
        double best = snapRadius;
        const auto &regions = m_project->subregions();
        for (int r = 0; r < regions.size(); ++r) {
            if (r == m_index)
                continue;
            const QPainterPath &path = regions[r].path;
            if (!path.boundingRect().adjusted(-snapRadius, -snapRadius, snapRadius, snapRadius).contains(to))
                continue;
            for (int i = 0; i < path.elementCount(); ++i) {
                const QPainterPath::Element e = path.elementAt(i);
                const bool onCurve = e.type == QPainterPath::MoveToElement || e.type == QPainterPath::LineToElement
                    || (e.type == QPainterPath::CurveToDataElement && i >= 2
                        && path.elementAt(i - 2).type == QPainterPath::CurveToElement);
                if (!onCurve)
                    continue;
                const double d = QLineF(to, QPointF(e.x, e.y)).length();
                if (d <= best) {
                    best = d;
                    p = QPointF(e.x, e.y);
                    *snappedTo = regions[r].letter;
                }
            }
        }
    }
    // Inside the container: a node outside goes to the nearest inside pixel (within 64 px;
    // farther, it stays where it was dragged from).
    const QImage &container = m_project->container();
    if (container.isNull() || container.format() != QImage::Format_Grayscale8 || model::isInsideContainer(container, p))
        return p;
    *snappedTo = -1;
    if (const std::optional<QPointF> inside = model::nearestInsidePoint(container, p, 64))
        return *inside;
    const QPainterPath::Element start = m_dragStart.elementAt(m_dragElement);
    return QPointF(start.x, start.y);
}

bool NodeEditTool::mouseMove(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
{
    if (m_dragElement < 0)
        return false;
    // A click on a node selects it: the pointer must move kDragThreshold screen pixels before
    // the node does (the click's rounding used to move it a fraction and push an entry).
    if (!m_dragMoved) {
        if (event && (event->position().toPoint() - m_pressPos).manhattanLength() < kDragThreshold)
            return true;
        m_dragMoved = true;
    }
    QPointF to = scenePos;
    if (m_target == Target::Subregion) {
        // Snapping within 6 screen pixels; Alt drags freely (still inside the container).
        const double zoom = view ? std::max(1e-6, view->transform().m11()) : 1.0;
        int snapped = -1;
        to = constrainedSubregionPoint(scenePos, 6.0 / zoom, event && (event->modifiers() & Qt::AltModifier), &snapped);
        if (snapped >= 0 && snapped != m_snappedTo && m_status && snapped < m_project->letters().size())
            m_status(tr("Snapped to a node of the subregion of ‘%1’ (hold Alt to drag freely)")
                         .arg(model::letterText(m_project->letters().at(snapped))));
        m_snappedTo = snapped;
    }
    m_preview = moved(m_dragStart, m_dragElement, to);
    if (QGraphicsPathItem *item = targetItem())
        item->setPath(m_preview);
    for (int i = 0; i < m_handles.size() && i < m_preview.elementCount(); ++i)
        m_handles[i]->setPos(m_preview.elementAt(i).x, m_preview.elementAt(i).y);
    if (m_target == Target::Subregion)
        livePreview();
    return true;
}

std::optional<NodeEditTool::RematchJob> NodeEditTool::rematchJob(int subregion, const QPainterPath &path,
                                                                 QString *error) const
{
    if (!m_glyphs || !m_settings)
        return std::nullopt;
    std::optional<stages::MatchSettings> settings = m_settings(error);
    if (!settings)
        return std::nullopt;
    RematchJob job{m_project->subregions().at(subregion).letter, m_project->data(), std::move(*settings)};
    // A locked glyph keeps the designer's candidate (issue 18): only it is warped anew.
    const int g = m_project->glyphIndexOf(job.letter);
    if (g >= 0 && m_project->glyphs().at(g).locked && !m_project->glyphs().at(g).handEdited)
        job.settings.keptCandidates.insert(job.letter, m_project->glyphs().at(g).chosen);
    job.data.subregions[subregion].path = path;
    return job;
}

std::optional<model::WarpedGlyph> NodeEditTool::runRematch(const RematchJob &job, const geometry::GlyphProvider &glyphs,
                                                           QString *error)
{
    stages::SimpleProgress progress;
    const std::optional<QVector<model::WarpedGlyph>> matched =
        stages::matchGlyphs(job.data, {job.letter}, glyphs, job.settings, progress, error);
    if (!matched || matched->size() != 1)
        return std::nullopt;
    return matched->first();
}

std::optional<model::WarpedGlyph> NodeEditTool::rematch(int subregion, const QPainterPath &path, QString *error)
{
    const std::optional<RematchJob> job = rematchJob(subregion, path, error);
    if (!job)
        return std::nullopt;
    QElapsedTimer timer;
    timer.start();
    std::optional<model::WarpedGlyph> glyph = runRematch(*job, *m_glyphs, error);
    m_lastRematchMs = double(timer.nsecsElapsed()) / 1e6;
    return glyph;
}

void NodeEditTool::livePreview()
{
    if (!m_liveOn || m_releasing || !m_glyphs || !m_settings)
        return;
    const int letter = m_project->subregions().at(m_index).letter;
    const int g = m_project->glyphIndexOf(letter);
    if (g < 0 || m_project->glyphs().at(g).handEdited || g >= m_scene->glyphItems().size())
        return;
    m_liveWanted = m_preview;
    m_liveHasWanted = true;
    if (!m_liveBusy)
        startLiveRematch();
}

void NodeEditTool::startLiveRematch()
{
    m_liveHasWanted = false;
    QString error;
    std::optional<RematchJob> job = rematchJob(m_index, m_liveWanted, &error);
    if (!job)
        return;
    m_liveBusy = true;
    const int drag = m_drag;
    const int index = m_index;
    const QPainterPath path = m_liveWanted;
    const geometry::GlyphProvider *glyphs = m_glyphs;
    QObject *context = m_liveContext.get();
    m_livePool.start([this, context, drag, index, path, glyphs, job = std::move(*job)] {
        QElapsedTimer timer;
        timer.start();
        std::optional<model::WarpedGlyph> glyph;
        try {
            QString failure;
            glyph = runRematch(job, *glyphs, &failure);
        } catch (...) {
            // A live preview that fails shows nothing; the release matches again and reports.
        }
        const double ms = double(timer.nsecsElapsed()) / 1e6;
        QMetaObject::invokeMethod(
            context, [this, drag, index, path, glyph, ms] { liveRematchDone(drag, index, path, glyph, ms); },
            Qt::QueuedConnection);
    });
}

void NodeEditTool::liveRematchDone(int drag, int index, const QPainterPath &path,
                                   const std::optional<model::WarpedGlyph> &glyph, double milliseconds)
{
    m_liveBusy = false;
    m_lastRematchMs = milliseconds;
    const bool current = drag == m_drag && m_dragElement >= 0 && m_target == Target::Subregion && index == m_index;
    // A result for a drag that ended, or for another path, is stale: dropped.
    if (current && glyph) {
        const int g = m_project->glyphIndexOf(m_project->subregions().at(index).letter);
        if (g >= 0 && g < m_scene->glyphItems().size()) {
            m_liveGlyph = glyph;
            m_livePath = path;
            ++m_liveRematches;
            QPainterPath outline = glyph->outline;
            outline.setFillRule(Qt::OddEvenFill);
            m_scene->glyphItems().at(g)->setPath(outline); // drawn as plain ink until the release
        }
    }
    if (m_liveHasWanted && m_dragElement >= 0 && m_target == Target::Subregion)
        startLiveRematch(); // the newest path moved to while this one was matched
}

bool NodeEditTool::mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos)
{
    if (m_dragElement < 0 || event->button() != Qt::LeftButton)
        return false;
    m_releasing = true; // the final path is matched below, not on the worker
    mouseMove(view, event, scenePos);
    m_releasing = false;
    const QPainterPath path = m_preview;
    m_dragElement = -1;
    m_liveHasWanted = false;
    if (m_dragMoved && path != m_dragStart)
        commit(path);
    return true;
}

void NodeEditTool::cancel(CanvasView *)
{
    if (m_dragElement < 0)
        return;
    m_dragElement = -1;
    m_liveHasWanted = false;
    if (QGraphicsPathItem *item = targetItem())
        item->setPath(m_dragStart);
    if (m_target == Target::Subregion && m_liveGlyph) {
        // The live preview goes: the letter's glyph as it is in the model.
        const int g = m_project->glyphIndexOf(m_project->subregions().at(m_index).letter);
        if (g >= 0 && g < m_scene->glyphItems().size()) {
            QPainterPath outline = m_project->glyphs().at(g).outline;
            outline.setFillRule(Qt::OddEvenFill);
            m_scene->glyphItems().at(g)->setPath(outline);
        }
    }
    m_liveGlyph.reset();
    showNodes(m_dragStart);
}

void NodeEditTool::commit(const QPainterPath &path, Edit kind)
{
    const Target target = m_target;
    const int index = m_index;
    if (target == Target::Constraint) {
        const QList<QPolygonF> polygons = path.toSubpathPolygons();
        QPolygonF polygon = polygons.isEmpty() ? QPolygonF() : polygons.first();
        if (polygon.size() >= 2 && polygon.first() == polygon.last())
            polygon.removeLast(); // the model keeps the polygon open; the drawing closes it
        if (polygon.size() < 3) {
            if (m_status)
                m_status(tr("A curve needs at least three nodes"));
            select(target, index);
            return;
        }
        const bool wasAutomatic = m_project->constraints().at(index).automatic;
        auto *edit = new commands::EditConstraintCurveCommand(m_project, index, polygon);
        const model::ConstraintCurve::Kind curveKind = m_project->constraints().at(index).kind;
        const QString what = curveKind == model::ConstraintCurve::Kind::ForcedCluster ? tr("forced cluster")
            : curveKind == model::ConstraintCurve::Kind::Exclusion                     ? tr("exclusion")
                                                                                      : tr("word region");
        if (kind == Edit::Insert)
            edit->setText(tr("Insert node in %1").arg(what));
        else if (kind == Edit::Delete)
            edit->setText(tr("Delete node of %1").arg(what));
        m_stack->push(edit);
        if (m_status)
            m_status(wasAutomatic ? tr("This thin part's exclusion is yours now: Auto Place keeps it; subdivide again to see the change")
                                  : tr("Subdivide again to see the change"));
        select(target, index);
        return;
    }
    if (target == Target::Glyph) {
        const QString name = model::letterText(m_project->letters().at(m_project->glyphs().at(index).letter));
        auto *edit = new commands::EditGlyphOutlineCommand(m_project, index, path, true);
        edit->setText(kind == Edit::Insert   ? tr("Insert node in glyph ‘%1’").arg(name)
                      : kind == Edit::Delete ? tr("Delete node of glyph ‘%1’").arg(name)
                      : kind == Edit::Smooth ? tr("Make node of glyph ‘%1’ smooth").arg(name)
                      : kind == Edit::Corner ? tr("Make node of glyph ‘%1’ a corner").arg(name)
                                             : tr("Edit glyph ‘%1’").arg(name));
        m_stack->push(edit);
        select(target, index);
        return;
    }
    const int letter = m_project->subregions().at(index).letter;
    const QString name = letter >= 0 && letter < m_project->letters().size()
        ? model::letterText(m_project->letters().at(letter)) : QStringLiteral("?");
    // One entry for the path and the letter's new glyph: undo restores both.
    m_stack->beginMacro(kind == Edit::Insert   ? tr("Insert node in subregion of ‘%1’").arg(name)
                        : kind == Edit::Delete ? tr("Delete node of subregion of ‘%1’").arg(name)
                        : kind == Edit::Smooth ? tr("Make node of subregion of ‘%1’ smooth").arg(name)
                        : kind == Edit::Corner ? tr("Make node of subregion of ‘%1’ a corner").arg(name)
                                               : tr("Edit subregion of ‘%1’").arg(name));
    m_stack->push(new commands::EditSubregionPathCommand(m_project, index, path, true));
    const int g = m_project->glyphIndexOf(letter);
    QString message;
    const bool keep = g >= 0 && m_project->glyphs().at(g).handEdited
        && !(m_askHandEdit && m_askHandEdit(QStringLiteral("\u2018%1\u2019").arg(name)));
    if (keep) {
        message = tr("‘%1’ keeps its hand-edited glyph; Warp & Match it to re-match").arg(name);
    } else if (g >= 0 && m_glyphs && m_settings) {
        QString error;
        // The live re-match of this very path, when there was one; else match now.
        std::optional<model::WarpedGlyph> matched =
            m_liveGlyph && m_livePath == path ? m_liveGlyph : rematch(index, m_project->subregions().at(index).path, &error);
        m_liveGlyph.reset();
        if (matched) {
            m_stack->push(new commands::ChooseCandidateCommand(m_project, g, *matched));
            message = tr("Re-matched ‘%1’").arg(name);
        } else {
            message = tr("‘%1’ was not re-matched: %2").arg(name, error);
        }
    }
    m_stack->endMacro();
    if (m_status && !message.isEmpty())
        m_status(message);
    select(target, index);
}

} // namespace callipack::app
