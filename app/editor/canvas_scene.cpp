// SPDX-License-Identifier: GPL-3.0-or-later
#include "canvas_scene.h"

#include "container_overlay.h"
#include "letter_item.h"

#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsRectItem>
#include <QPainter>
#include <QPen>

namespace callipack::app {

namespace {

// A layer: an empty parent item whose children are the layer's contents.
class LayerItem : public QGraphicsItem
{
public:
    explicit LayerItem(double z)
    {
        setZValue(z);
        setFlag(ItemHasNoContents);
    }
    QRectF boundingRect() const override { return {}; }
    void paint(QPainter *, const QStyleOptionGraphicsItem *, QWidget *) override {}
};

QPen cosmeticPen(const QColor &colour, double width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen pen(colour, width, style);
    pen.setCosmetic(true);
    return pen;
}

constexpr QSizeF kEmptyDrawingSize(800, 600);

} // namespace

QPainterPath strokeDrawingPath(const QPolygonF &points)
{
    QPainterPath path;
    if (points.isEmpty())
        return path;
    path.moveTo(points.first());
    for (int i = 1; i < points.size(); ++i)
        path.lineTo(points[i]);
    if (points.size() == 1)
        path.lineTo(points.first() + QPointF(0.01, 0)); // a dot
    return path;
}

QPen strokeDrawingPen(model::Stroke::Kind kind, double width)
{
    const QColor colour = kind == model::Stroke::Kind::Foreground ? QColor(220, 40, 40, 170) : QColor(40, 90, 220, 170);
    return QPen(colour, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
}

CanvasScene::CanvasScene(const geometry::GlyphProvider *glyphs, QObject *parent)
    : QGraphicsScene(parent), m_glyphProvider(glyphs)
{
    m_paper = addRect(QRectF(), Qt::NoPen, Qt::white);
    m_paper->setZValue(-1);
    // z by Layer: photo 0, container 1, strokes 1.5 (over the container's tint), subregions 2,
    // glyphs 3, letters 4.
    static const double z[6] = {0, 1, 2, 3, 4, 1.5};
    for (int i = 0; i < 6; ++i) {
        m_layers[i] = new LayerItem(z[i]);
        addItem(m_layers[i]);
    }
    m_photo = new QGraphicsPixmapItem(layerItem(Layer::Photo));
    m_photo->setTransformationMode(Qt::SmoothTransformation);
    m_container = new QGraphicsPixmapItem(layerItem(Layer::Container));
    // Pixel-exact: the container is bi-level, blurring it on zoom would lie about its edge.
    m_container->setTransformationMode(Qt::FastTransformation);
    for (QGraphicsItem *item : {static_cast<QGraphicsItem *>(m_photo),
                                static_cast<QGraphicsItem *>(m_container)})
        item->setAcceptedMouseButtons(Qt::NoButton);
    updateDrawingRect();
}

CanvasScene::~CanvasScene()
{
    for (const auto &c : std::as_const(m_connections))
        disconnect(c);
}

void CanvasScene::setProject(const model::Project *project)
{
    for (const auto &c : std::as_const(m_connections))
        disconnect(c);
    m_connections.clear();
    m_project = project;
    if (project) {
        m_connections << connect(project, &model::Project::changed, this, &CanvasScene::onChanged)
                      << connect(project, &model::Project::letterChanged, this,
                                 &CanvasScene::onLetterChanged)
                      << connect(project, &model::Project::subregionChanged, this,
                                 [this] { rebuildSubregions(); })
                      << connect(project, &model::Project::glyphChanged, this, [this] {
                             rebuildGlyphs();
                             syncLetters(); // a letter's look depends on having a warped glyph
                         });
    }
    onChanged(model::Project::Part::All);
}

void CanvasScene::onChanged(model::Project::Parts parts)
{
    using Part = model::Project::Part;
    if (parts & (Part::SourceImage | Part::Container))
        rebuildImages();
    if (parts & Part::Strokes)
        rebuildStrokes();
    if (parts & Part::Subregions)
        rebuildSubregions();
    if (parts & Part::Glyphs)
        rebuildGlyphs();
    if (parts & (Part::Letters | Part::Candidates | Part::Glyphs))
        syncLetters();
}

void CanvasScene::onLetterChanged(int letter)
{
    if (letter >= 0 && letter < m_letters.size())
        m_letters[letter]->refresh();
    else
        syncLetters();
}

void CanvasScene::rebuildImages()
{
    const QImage photo = m_project ? m_project->sourceImage() : QImage();
    const QImage container = m_project ? m_project->container() : QImage();
    m_photo->setPixmap(photo.isNull() ? QPixmap() : QPixmap::fromImage(photo));
    const QImage overlay = containerOverlay(
        container, photo.isNull() ? ContainerLook::BlackOnWhite : ContainerLook::Tint);
    m_container->setPixmap(overlay.isNull() ? QPixmap() : QPixmap::fromImage(overlay));
    updateDrawingRect();
}

void CanvasScene::syncLetters()
{
    const int count = m_project ? int(m_project->letters().size()) : 0;
    while (m_letters.size() > count)
        delete m_letters.takeLast();
    while (m_letters.size() < count)
        m_letters.append(new LetterItem(m_project, m_glyphProvider, int(m_letters.size()),
                                        layerItem(Layer::Letters)));
    for (LetterItem *item : std::as_const(m_letters))
        item->refresh();
}

void CanvasScene::rebuildSubregions()
{
    qDeleteAll(m_subregions);
    m_subregions.clear();
    if (!m_project)
        return;
    for (const model::Subregion &region : m_project->subregions()) {
        auto *item = new QGraphicsPathItem(region.path, layerItem(Layer::Subregions));
        item->setPen(cosmeticPen(QColor(30, 160, 90), 1.5, Qt::DashLine));
        item->setBrush(Qt::NoBrush);
        item->setAcceptedMouseButtons(Qt::NoButton);
        m_subregions.append(item);
    }
}

void CanvasScene::rebuildStrokes()
{
    qDeleteAll(m_strokes);
    m_strokes.clear();
    if (!m_project)
        return;
    for (const model::Stroke &stroke : m_project->strokes()) {
        // In the container's pixels, as the segmenter sees them.
        auto *item = new QGraphicsPathItem(strokeDrawingPath(stroke.points), layerItem(Layer::Strokes));
        item->setPen(strokeDrawingPen(stroke.kind, stroke.width));
        item->setBrush(Qt::NoBrush);
        item->setAcceptedMouseButtons(Qt::NoButton);
        m_strokes.append(item);
    }
}

void CanvasScene::rebuildGlyphs()
{
    qDeleteAll(m_glyphs);
    m_glyphs.clear();
    if (!m_project)
        return;
    for (const model::WarpedGlyph &glyph : m_project->glyphs()) {
        QPainterPath outline = glyph.outline;
        outline.setFillRule(Qt::OddEvenFill);
        auto *item = new QGraphicsPathItem(outline, layerItem(Layer::Glyphs));
        // Warped glyphs as ink, like the solid style draws them; a hairline keeps thin ones visible.
        item->setPen(cosmeticPen(QColor(20, 20, 20), 0.5));
        item->setBrush(QColor(20, 20, 20));
        item->setAcceptedMouseButtons(Qt::NoButton);
        m_glyphs.append(item);
    }
}

void CanvasScene::updateDrawingRect()
{
    QRectF rect;
    if (!m_container->pixmap().isNull())
        rect = QRectF(QPointF(0, 0), m_container->pixmap().size());
    else if (!m_photo->pixmap().isNull())
        rect = QRectF(QPointF(0, 0), m_photo->pixmap().size());
    else
        rect = QRectF(QPointF(0, 0), kEmptyDrawingSize);
    m_paper->setRect(rect);
    // Room around the drawing so letters dragged past its edge stay reachable.
    const double margin = 0.25 * qMax(rect.width(), rect.height());
    setSceneRect(rect.adjusted(-margin, -margin, margin, margin));
    if (rect != m_drawingRect) {
        m_drawingRect = rect;
        Q_EMIT drawingRectChanged(rect);
    }
}

QGraphicsItem *CanvasScene::layerItem(Layer layer) const
{
    return m_layers[int(layer)];
}

void CanvasScene::setLayerVisible(Layer layer, bool visible)
{
    layerItem(layer)->setVisible(visible);
}

bool CanvasScene::isLayerVisible(Layer layer) const
{
    return layerItem(layer)->isVisible();
}

int CanvasScene::letterAt(const QPointF &scenePos) const
{
    if (!isLayerVisible(Layer::Letters))
        return -1;
    // items() sorts topmost first; later letters are drawn above earlier ones.
    for (QGraphicsItem *item : items(scenePos, Qt::IntersectsItemShape, Qt::DescendingOrder)) {
        if (item->type() == LetterItem::Type)
            return static_cast<LetterItem *>(item)->index();
    }
    return -1;
}

} // namespace callipack::app
