// SPDX-License-Identifier: GPL-3.0-or-later
// The canvas's scene: the project's images, regions, curves and glyphs as items in their layers,
// each glyph drawn through its style on a worker. Its badges are canvas_scene_badges.cpp, its
// layers' visibility and locks canvas_scene_layers.cpp.
#include "canvas/canvas_scene.h"


#include "canvas/container_overlay.h"
#include "canvas/letter_item.h"

#include <callipack/io/drawing.h>
#include <callipack/plugins/plugin_registry.h>

#include <algorithm>
#include <QGraphicsPathItem>
#include <QThread>
#include <QGraphicsPixmapItem>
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
/// How long one rebuild waits for the style workers before it shows the glyphs not drawn yet as
/// plain ink: the bundled styles draw the sample's eight glyphs well within it, so they appear
/// at once, and no style, however slow, holds the editor longer.
constexpr qint64 kStyleWaitMs = 40;

// A warped glyph: its outline is what node editing moves and what hit tests see; it is drawn
// as its style plugin renders it (the paths every exporter writes). While the outline differs
// from the one the style rendered (a node drag in progress) it is drawn as plain ink.
class GlyphItem : public QGraphicsPathItem
{
public:
    GlyphItem(const QPainterPath &outline, QGraphicsItem *parent) : QGraphicsPathItem(outline, parent)
    {
        // Warped glyphs as ink, like the solid style draws them; a hairline keeps thin ones visible.
        setPen(cosmeticPen(QColor(20, 20, 20), 0.5));
        setBrush(QColor(20, 20, 20));
        setAcceptedMouseButtons(Qt::NoButton);
    }
    void setStyled(const QVector<stages::StyledPath> &paths)
    {
        prepareGeometryChange();
        m_styled = paths;
        m_styledFor = path();
        m_styledBounds = QRectF();
        for (const stages::StyledPath &p : paths)
            m_styledBounds |= p.path.boundingRect().adjusted(-p.strokeWidth, -p.strokeWidth,
                                                               p.strokeWidth, p.strokeWidth);
    }
    QRectF boundingRect() const override
    {
        return QGraphicsPathItem::boundingRect() | m_styledBounds;
    }
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override
    {
        if (m_styled.isEmpty() || path() != m_styledFor) {
            QGraphicsPathItem::paint(painter, option, widget);
            return;
        }
        painter->setRenderHint(QPainter::Antialiasing);
        stages::paintStyledPaths(*painter, m_styled);
    }

private:
    QVector<stages::StyledPath> m_styled;
    QPainterPath m_styledFor;
    QRectF m_styledBounds;
};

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
    // Styles are drawn on all cores but one: a style that computes to its deadline on every core
    // would leave the editor itself a third of a core (2 cores: a restyle's rebuild took 0.46 s
    // instead of 40 ms).
    m_styleThreads = std::max(1, QThread::idealThreadCount() - 1);
    m_stylePool.setMaxThreadCount(m_styleThreads);
    // z by Layer: photo 0, container 1, strokes 1.5 (over the container's tint), constraint
    // curves 1.7, subregions 2, glyphs 3, guide curves 3.5 (over the ink they steer), letters 4.
    static const double z[kLayerCount] = {0, 1, 2, 3, 4, 1.5, 1.7, 3.5};
    for (int i = 0; i < kLayerCount; ++i) {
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
    stopStyles();
}

bool CanvasScene::stopStyles(int milliseconds)
{
    m_stylePool.clear();
    if (!m_stylePool.waitForDone(milliseconds))
        return false;
    {
        QMutexLocker lock(&m_drawnMutex);
        m_drawn.clear();
        m_wantedJobs.clear();
    }
    if (!m_styleJobs.isEmpty()) {
        m_styleJobs.clear();
        Q_EMIT stylesPendingChanged(0);
    }
    return true;
}

void CanvasScene::cancelStyles()
{
    if (m_styleJobs.isEmpty())
        return;
    m_stylePool.clear(); // those not begun; one under way ends at its deadline, its result dropped
    {
        QMutexLocker lock(&m_drawnMutex);
        m_wantedJobs.clear();
    }
    const QList<int> letters = m_styleJobs.keys();
    m_styleJobs.clear();
    for (const int letter : letters) {
        StyledGlyph &cached = m_styled[letter];
        cached.paths.reset();
        cached.error = tr("drawing its style was cancelled; it is drawn again when its style, glyph or "
                          "subregion changes");
    }
    updateStyleThreads();
    rebuildGlyphs();
    Q_EMIT stylesPendingChanged(0);
}

void CanvasScene::updateStyleThreads()
{
    QSet<quint64> wanted;
    for (const quint64 job : std::as_const(m_styleJobs))
        wanted.insert(job);
    int unwanted = 0;
    {
        QMutexLocker lock(&m_drawnMutex);
        for (const quint64 job : std::as_const(m_drawing))
            unwanted += wanted.contains(job) ? 0 : 1;
    }
    m_stylePool.setMaxThreadCount(m_styleThreads + unwanted);
}

void CanvasScene::showStyled(QGraphicsPathItem *glyphItem, int letter) const
{
    auto *item = static_cast<GlyphItem *>(glyphItem);
    const StyledGlyph &cached = m_styled[letter];
    if (cached.paths) {
        item->setStyled(*cached.paths);
        item->setToolTip(QString());
    } else if (m_styleJobs.contains(letter)) {
        item->setToolTip(tr("Its style is being drawn"));
    } else {
        item->setToolTip(tr("Drawn as plain ink: %1").arg(cached.error));
    }
}

bool CanvasScene::takeDrawnStyles(const QDeadlineTimer &until)
{
    QHash<quint64, DrawnStyle> drawn;
    {
        QMutexLocker lock(&m_drawnMutex);
        while (m_drawn.isEmpty() && !until.hasExpired())
            m_drawnReady.wait(&m_drawnMutex, until);
        drawn.swap(m_drawn);
    }
    if (!drawn.isEmpty())
        updateStyleThreads(); // a drawing nobody wanted may have ended
    bool shown = false;
    for (auto it = drawn.begin(); it != drawn.end(); ++it) {
        const int letter = it->letter;
        if (m_styleJobs.value(letter) != it.key())
            continue; // superseded by a newer drawing, or cancelled
        m_styleJobs.remove(letter);
        StyledGlyph &cached = m_styled[letter];
        cached.paths = std::move(it->paths);
        cached.error = it->error;
        shown = true;
        if (m_project) {
            const QVector<model::WarpedGlyph> &glyphs = m_project->glyphs();
            for (int g = 0; g < glyphs.size() && g < m_glyphs.size(); ++g)
                if (glyphs[g].letter == letter)
                    showStyled(static_cast<GlyphItem *>(m_glyphs[g]), letter);
            updateBadge(letter);
        }
    }
    return shown;
}

void CanvasScene::setProject(const model::Project *project)
{
    for (const auto &c : std::as_const(m_connections))
        disconnect(c);
    m_connections.clear();
    m_project = project;
    m_styled.clear();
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
    if (parts & (Part::Letters | Part::Subregions))
        m_unmatched.clear(); // what they said is about letters and regions that are gone
    if (parts & (Part::SourceImage | Part::Container))
        rebuildImages();
    if (parts & Part::Strokes)
        rebuildStrokes();
    if (parts & Part::Constraints)
        rebuildConstraints();
    if (parts & Part::Letters)
        rebuildGuides();
    if (parts & Part::Subregions)
        rebuildSubregions();
    // A glyph's look follows its letter's style, the style's project settings and its subregion.
    if (parts & (Part::Glyphs | Part::Letters | Part::StageParameters | Part::Subregions))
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
    // A style edit redraws the glyphs and guides; a seed moved by a drag changes neither.
    const model::GlyphStyle *style = m_project && letter >= 0 && letter < m_project->letters().size()
        ? &m_project->letters()[letter].style : nullptr;
    if (!style || !m_shownStyles.contains(letter) || m_shownStyles.value(letter) != *style) {
        rebuildGlyphs();
        rebuildGuides();
    }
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

QPainterPath constraintDrawingPath(const QPolygonF &polygon)
{
    QPainterPath path;
    path.addPolygon(polygon);
    path.closeSubpath();
    return path;
}

void styleConstraintItem(QGraphicsPathItem *item, model::ConstraintCurve::Kind kind)
{
    if (kind == model::ConstraintCurve::Kind::ForcedCluster) {
        item->setPen(cosmeticPen(QColor(230, 130, 0), 2.0));
        item->setBrush(QColor(230, 130, 0, 40));
    } else if (kind == model::ConstraintCurve::Kind::WordRegion) {
        item->setPen(cosmeticPen(QColor(30, 140, 70), 2.0, Qt::DashDotLine));
        item->setBrush(QColor(30, 140, 70, 30));
    } else {
        item->setPen(cosmeticPen(QColor(200, 30, 60), 2.0, Qt::DashLine));
        item->setBrush(QBrush(QColor(200, 30, 60, 110), Qt::BDiagPattern));
    }
}

QPainterPath guideDrawingPath(const QPolygonF &curve)
{
    QPainterPath path = strokeDrawingPath(curve);
    if (curve.size() >= 2) {
        // An arrowhead at the end: the direction the strokes follow.
        const QLineF last(curve[curve.size() - 2], curve.last());
        if (last.length() > 0) {
            QLineF wing = QLineF(curve.last(), last.p1()).unitVector();
            wing.setLength(6);
            for (double turn : {25.0, -25.0}) {
                QLineF w = wing;
                w.setAngle(wing.angle() + turn);
                path.moveTo(curve.last());
                path.lineTo(w.p2());
            }
        }
    }
    return path;
}

QPen guideDrawingPen()
{
    QPen pen = cosmeticPen(QColor(0, 150, 210), 1.5);
    pen.setCapStyle(Qt::RoundCap);
    pen.setJoinStyle(Qt::RoundJoin);
    return pen;
}

void CanvasScene::rebuildConstraints()
{
    qDeleteAll(m_constraints);
    m_constraints.clear();
    if (!m_project)
        return;
    for (const model::ConstraintCurve &curve : m_project->constraints()) {
        auto *item = new QGraphicsPathItem(constraintDrawingPath(curve.polygon), layerItem(Layer::Constraints));
        styleConstraintItem(item, curve.kind);
        item->setAcceptedMouseButtons(Qt::NoButton);
        if (curve.automatic) {
            // Auto Place's: a lighter hatch, the same red, so the designer's own stand out.
            item->setBrush(QBrush(QColor(200, 30, 60, 70), Qt::FDiagPattern));
            item->setToolTip(tr("Thin part, drawn from the container: Auto Place left it out of the packing (too narrow "
                                "for a letter). Right-click to pack it too; edit its outline with the Nodes tool (N)."));
        } else {
            QStringList words;
            for (const int w : curve.words)
                words << QString::number(w + 1);
            item->setToolTip(curve.kind == model::ConstraintCurve::Kind::ForcedCluster
                                 ? tr("Forced cluster: the first letter to reach it takes all of it")
                             : curve.kind == model::ConstraintCurve::Kind::Exclusion
                                 ? tr("Exclusion: no letter goes here")
                                 : tr("Word region: words %1 of the text are packed here, and only they").arg(words.join(QStringLiteral(", "))));
        }
        item->setData(0, int(m_constraints.size())); // its index in constraints()
        m_constraints.append(item);
    }
}

void CanvasScene::rebuildGuides()
{
    qDeleteAll(m_guides);
    m_guides.clear();
    m_shownStyles.clear();
    if (!m_project)
        return;
    for (int i = 0; i < m_project->letters().size(); ++i)
        m_shownStyles.insert(i, m_project->letters()[i].style);
    for (const model::Letter &letter : m_project->letters())
        for (const QPolygonF &curve : letter.style.guideCurves) {
            auto *item = new QGraphicsPathItem(guideDrawingPath(curve), layerItem(Layer::Guides));
            item->setPen(guideDrawingPen());
            item->setAcceptedMouseButtons(Qt::NoButton);
            m_guides.append(item);
        }
}

void CanvasScene::rebuildGlyphs()
{
    qDeleteAll(m_glyphs);
    m_glyphs.clear();
    if (!m_project) {
        updateBadges();
        return;
    }
    const int pendingBefore = int(m_styleJobs.size());
    QHash<int, QString> started; // letter → style, of the jobs this rebuild starts
    for (const model::WarpedGlyph &glyph : m_project->glyphs()) {
        QPainterPath outline = glyph.outline;
        outline.setFillRule(Qt::OddEvenFill);
        auto *item = new GlyphItem(outline, layerItem(Layer::Glyphs));
        m_glyphs.append(item);
        if (!m_registry || glyph.letter < 0 || glyph.letter >= m_project->letters().size())
            continue;
        const model::ProjectData &data = m_project->data();
        const model::GlyphStyle &style = data.letters[glyph.letter].style;
        QPainterPath subregion;
        for (const model::Subregion &s : data.subregions)
            if (s.letter == glyph.letter)
                subregion = s.path;
        const QVariantMap projectValues = data.stageParameters.value(style.styleId);
        StyledGlyph &cached = m_styled[glyph.letter];
        const bool changed = cached.style != style || cached.projectValues != projectValues
            || cached.outline != outline || cached.subregion != subregion;
        if (changed || (!cached.paths && cached.error.isEmpty() && !m_styleJobs.contains(glyph.letter))) {
            cached.style = style;
            cached.projectValues = projectValues;
            cached.outline = outline;
            cached.subregion = subregion;
            cached.error.clear();
            cached.paths.reset();
            // Every style is drawn on a worker (render() may run on one: docs/plugin-sdk.md),
            // with a copy of the project (implicitly shared); the result comes back through
            // m_drawn, taken below while this rebuild waits, or later on this thread. A drawing
            // under way for the old input is dropped when it arrives (its job is not the
            // letter's any more).
            const quint64 job = ++m_lastStyleJob;
            m_styleJobs.insert(glyph.letter, job);
            started.insert(glyph.letter, style.styleId);
            const int letter = glyph.letter;
            const plugins::PluginRegistry *registry = m_registry;
            const int priority = m_slowStyles.contains(style.styleId) ? 0 : 1; // slow ones last
            {
                QMutexLocker lock(&m_drawnMutex);
                m_wantedJobs.insert(letter, job);
            }
            m_stylePool.start([this, data, letter, outline, registry, job] {
                {
                    QMutexLocker lock(&m_drawnMutex);
                    if (m_wantedJobs.value(letter) != job)
                        return; // superseded or cancelled before its turn
                    m_drawing.insert(job);
                }
                DrawnStyle drawn;
                drawn.letter = letter;
                drawn.paths = io::renderLetter(data, letter, outline, *registry, &drawn.error);
                {
                    QMutexLocker lock(&m_drawnMutex);
                    m_drawing.remove(job);
                    m_drawn.insert(job, std::move(drawn));
                    m_drawnReady.wakeAll();
                }
                QMetaObject::invokeMethod(
                    this, [this] {
                        if (takeDrawnStyles(QDeadlineTimer(0)))
                            Q_EMIT stylesPendingChanged(int(m_styleJobs.size()));
                    },
                    Qt::QueuedConnection);
            }, priority);
        }
        showStyled(item, glyph.letter);
    }
    updateStyleThreads(); // drawings this rebuild superseded must not hold up its own
    // Wait a moment for what the workers draw quickly (the bundled styles: all of it), so that
    // a rebuild does not flash plain ink; a slow style's glyphs stay plain ink until they arrive.
    // Only this rebuild's own jobs are waited for, and not those of a style found slow before
    // (one that did not finish within a wait): a slow glyph must not make every rebuild — one
    // for each letter a command restyles, a node drag's — wait its whole time.
    auto waitFor = [&](int letter) {
        return started.contains(letter) && !m_slowStyles.contains(started.value(letter));
    };
    auto anyWaited = [&] {
        for (auto it = m_styleJobs.cbegin(); it != m_styleJobs.cend(); ++it)
            if (waitFor(it.key()))
                return true;
        return false;
    };
    const QDeadlineTimer until(kStyleWaitMs);
    while (anyWaited() && !until.hasExpired())
        takeDrawnStyles(until);
    for (auto it = m_styleJobs.cbegin(); it != m_styleJobs.cend(); ++it)
        if (waitFor(it.key()))
            m_slowStyles.insert(started.value(it.key()));
    updateBadges(); // where the glyphs are now, as far as they are known to read
    if (!started.isEmpty() || int(m_styleJobs.size()) != pendingBefore)
        Q_EMIT stylesPendingChanged(int(m_styleJobs.size()));
}

int CanvasScene::constraintAt(const QPointF &scenePos) const
{
    if (!m_project)
        return -1;
    const auto &curves = m_project->constraints();
    for (int i = int(curves.size()) - 1; i >= 0; --i)
        if (curves[i].polygon.containsPoint(scenePos, Qt::OddEvenFill))
            return i;
    return -1;
}

void CanvasScene::setStyleRegistry(const plugins::PluginRegistry *registry)
{
    stopStyles(); // drawings under way use the registry being replaced
    m_registry = registry;
    rebuildGlyphs();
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
