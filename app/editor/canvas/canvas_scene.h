// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/model/project.h>
#include <callipack/stages/render_style.h>

#include <QGraphicsScene>
#include <QPainterPath>
#include <QPen>
#include <QPolygonF>
#include <QPointer>
#include <QDeadlineTimer>
#include <QMutex>
#include <QThreadPool>
#include <QWaitCondition>
#include <QSet>
#include <QVector>

#include <optional>

class QGraphicsPathItem;
class QGraphicsPixmapItem;
class QGraphicsRectItem;

namespace callipack::geometry { class GlyphProvider; }
namespace callipack::plugins { class PluginRegistry; }

namespace callipack::app {

class LetterItem;
class LegibilityWatcher;

/// How the canvas draws a foreground/background stroke (a polyline of container pixels): its
/// path (a dot for a single point) and its round pen of the stroke's width — red for the object,
/// blue for the background. Shared by the scene and the stroke tool's preview.
QPainterPath strokeDrawingPath(const QPolygonF &points);
QPen strokeDrawingPen(model::Stroke::Kind kind, double width);
/// How the canvas draws a constraint curve (closed): forced clusters orange, exclusions hatched
/// red. Shared by the scene and the lasso's preview.
QPainterPath constraintDrawingPath(const QPolygonF &polygon);
void styleConstraintItem(QGraphicsPathItem *item, model::ConstraintCurve::Kind kind);
/// How the canvas draws a guide curve: a thin blue line with an arrowhead at its end.
QPainterPath guideDrawingPath(const QPolygonF &curve);
QPen guideDrawingPen();

/// The canvas's scene, built from a project and kept in step with its change signals. Layers,
/// bottom to top: paper, photo, container, strokes, subregions, warped glyphs, letters. The scene is a
/// view of the model, never the model: nothing here edits the project.
class CanvasScene : public QGraphicsScene
{
    Q_OBJECT
public:
    /// The layers, each a parent item that can be hidden as a whole.
    enum class Layer { Photo, Container, Subregions, Glyphs, Letters, Strokes, Constraints, Guides };
    static constexpr int kLayerCount = 8;

    /// A scene showing nothing until setProject(); `glyphs` outlines the letters (may be null:
    /// letters are then drawn with the application font).
    explicit CanvasScene(const geometry::GlyphProvider *glyphs, QObject *parent = nullptr);
    ~CanvasScene() override;

    /// Shows a project (or nothing, for nullptr) and follows its signals.
    void setProject(const model::Project *project);
    const model::Project *project() const { return m_project; }

    /// The layers from bottom to top, as the Layers dock lists them (top first).
    static QVector<Layer> layersTopFirst();

    /// The rectangle of the drawing: the container's (or photo's) pixel rectangle.
    QRectF drawingRect() const { return m_drawingRect; }

    /// Draws warped glyphs through their letters' style plugins from `registry` (which must
    /// outlive the scene); without one (the default) glyphs are plain ink.
    void setStyleRegistry(const plugins::PluginRegistry *registry);

    /// Shows or hides a layer.
    void setLayerVisible(Layer layer, bool visible);
    bool isLayerVisible(Layer layer) const;
    /// Locks a layer: the canvas tools leave what it shows alone (a view setting, not saved in
    /// the project). Every layer starts unlocked.
    void setLayerLocked(Layer layer, bool locked);
    bool isLayerLocked(Layer layer) const;
    /// A layer's name as the View menu and the Layers dock show it (with a mnemonic).
    static QString layerName(Layer layer);
    /// The name a project file stores a layer by ("photo", "subregions", …; issue 18).
    static QString layerKey(Layer layer);
    /// The layers hidden and locked now, by layerKey(), sorted.
    QStringList hiddenLayerKeys() const;
    QStringList lockedLayerKeys() const;
    /// Shows every layer but the `hidden` ones and unlocks every one but the `locked` ones (a
    /// document's own view, issue 18).
    void applyView(const QStringList &hidden, const QStringList &locked);
    /// True for the layers a canvas tool edits (all but the photo).
    static bool isLockable(Layer layer) { return layer != Layer::Photo; }

    /// The photo item (its pixmap is null when the project has no photo).
    QGraphicsPixmapItem *photoItem() const { return m_photo; }
    /// The container item (its pixmap is null when the project has no container).
    QGraphicsPixmapItem *containerItem() const { return m_container; }
    /// One item per letter, in letter order.
    const QVector<LetterItem *> &letterItems() const { return m_letters; }
    /// One outline item per subregion, in subregions() order.
    const QVector<QGraphicsPathItem *> &subregionItems() const { return m_subregions; }
    /// One item per foreground/background stroke, in strokes() order.
    const QVector<QGraphicsPathItem *> &strokeItems() const { return m_strokes; }
    /// One item per forced-cluster or exclusion curve, in constraints() order.
    const QVector<QGraphicsPathItem *> &constraintItems() const { return m_constraints; }
    /// One item per guide curve, letter by letter.
    const QVector<QGraphicsPathItem *> &guideItems() const { return m_guides; }
    /// One outline item per warped glyph, in glyphs() order.
    const QVector<QGraphicsPathItem *> &glyphItems() const { return m_glyphs; }

    /// The index of the topmost letter whose glyph box contains a scene point, or -1.
    int letterAt(const QPointF &scenePos) const;
    /// The index of the topmost constraint curve enclosing a scene point, or -1.
    int constraintAt(const QPointF &scenePos) const;
    /// Marks the glyphs that do not read (torn, or read as another letter) with a badge from
    /// `watcher`'s findings (issue 13); null: no badges. The watcher must outlive the scene.
    void setLegibility(const LegibilityWatcher *watcher);
    /// The badge shown for a letter's glyph, or null when it reads (or is not known yet).
    QGraphicsItem *legibilityBadge(int letter) const { return m_badges.value(letter); }
    /// Letters the last Warp & Match could not match, with why and what to do (issue 15): each
    /// is marked with a badge on its subregion while it has no glyph. Cleared when the letters
    /// or subregions change.
    void setUnmatched(const QHash<int, QString> &reasons);
    QString unmatchedReason(int letter) const { return m_unmatched.value(letter); }
    /// Letters whose subregion or glyph no longer follows from the container and the settings
    /// (issue 18), and why: each is marked with an amber badge where it has no other.
    void setStale(const QSet<int> &letters, const QString &reason);
    const QSet<int> &staleLetters() const { return m_stale; }

    /// Glyphs whose style is being drawn in the background: a rebuild hands every glyph whose
    /// style must be drawn to the worker threads and waits for them at most kStyleWaitMs (a slow
    /// style must not freeze the editor, not even for its first glyph; issue 19); the glyphs not
    /// drawn by then are shown as plain ink until their paths arrive.
    int stylesPending() const { return int(m_styleJobs.size()); }
    /// Stops waiting for the styles still being drawn: those glyphs stay plain ink, with a badge
    /// saying so, until their style, outline or subregion next changes.
    void cancelStyles();
    /// Waits for the style drawings under way (which use the registry) and drops those not
    /// begun; the owner calls it before the registry goes. With a time limit, false when a
    /// drawing is still under way then (a style that ignores its deadline).
    bool stopStyles(int milliseconds = -1);

Q_SIGNALS:
    /// The number of glyphs whose style is being drawn in the background changed.
    void stylesPendingChanged(int pending);
    /// The drawing's rectangle changed (a new photo or container): views may want to fit.
    void drawingRectChanged(const QRectF &rect);
    /// A layer was shown, hidden, locked or unlocked.
    void layerStateChanged(callipack::app::CanvasScene::Layer layer);

private:
    void onChanged(model::Project::Parts parts);
    void onLetterChanged(int letter);
    void rebuildImages();
    void syncLetters();
    void rebuildSubregions();
    void rebuildGlyphs();
    /// A glyph item drawn as its letter's style left it: styled, being drawn, or plain ink and why.
    void showStyled(QGraphicsPathItem *item, int letter) const;
    /// Takes the styles the workers finished (waiting for one until `until` when none has) and
    /// shows those still wanted; the others are dropped. Whether any was shown.
    bool takeDrawnStyles(const QDeadlineTimer &until);
    void rebuildStrokes();
    void rebuildConstraints();
    void rebuildGuides();
    void updateDrawingRect();
    void updateBadge(int letter);
    void updateProblemBadge(int letter);
    void updateBadges();
    QGraphicsItem *layerItem(Layer layer) const;
    QPointer<const LegibilityWatcher> m_legibility;
    QHash<int, QGraphicsItem *> m_badges;
    QHash<int, QString> m_unmatched;
    QSet<int> m_stale;
    QString m_staleReason;

    const geometry::GlyphProvider *m_glyphProvider;
    const plugins::PluginRegistry *m_registry = nullptr;
    /// What each letter's style last rendered, and from what: a rebuild re-renders only the
    /// glyphs whose style input changed (a letter drag must not re-run a streamline style).
    struct StyledGlyph {
        model::GlyphStyle style;
        QVariantMap projectValues;
        QPainterPath outline;
        QPainterPath subregion;
        std::optional<QVector<stages::StyledPath>> paths;
        QString error;
    };
    QHash<int, StyledGlyph> m_styled;
    /// Letters whose style is being drawn in the background, and the job that draws it (a
    /// result whose job is not the letter's current one is dropped: superseded or cancelled).
    QHash<int, quint64> m_styleJobs;
    quint64 m_lastStyleJob = 0;
    /// What the style workers finished, by job, until the GUI thread takes it.
    struct DrawnStyle {
        int letter = -1;
        std::optional<QVector<stages::StyledPath>> paths;
        QString error;
    };
    QSet<QString> m_slowStyles; ///< styles whose glyphs a rebuild's wait did not see finish
    QMutex m_drawnMutex;
    QWaitCondition m_drawnReady;
    QHash<quint64, DrawnStyle> m_drawn;
    QSet<quint64> m_drawing; ///< jobs a worker is drawing now (under m_drawnMutex)
    /// Each letter's wanted job, as m_styleJobs, for the workers (under m_drawnMutex): a queued
    /// job that is no longer wanted when its turn comes is skipped, so a node drag over a slow
    /// style does not pile up drawings nobody will see.
    QHash<int, quint64> m_wantedJobs;
    int m_styleThreads = 1;  ///< the workers for wanted drawings (all cores but one)
    /// Gives the pool one more thread for each drawing under way that nobody wants any more
    /// (superseded or cancelled: a style cannot be stopped before its deadline), so that it
    /// holds up no other glyph's style.
    void updateStyleThreads();
    QThreadPool m_stylePool;
    /// The letters' styles the glyph and guide layers show (rebuildGuides() records them).
    QHash<int, model::GlyphStyle> m_shownStyles;
    QPointer<const model::Project> m_project;
    QVector<QMetaObject::Connection> m_connections;

    QRectF m_drawingRect;
    QGraphicsRectItem *m_paper = nullptr;
    QGraphicsItem *m_layers[kLayerCount] = {};
    bool m_locked[kLayerCount] = {};
    QVector<QGraphicsPathItem *> m_strokes;
    QVector<QGraphicsPathItem *> m_constraints;
    QVector<QGraphicsPathItem *> m_guides;
    QGraphicsPixmapItem *m_photo = nullptr;
    QGraphicsPixmapItem *m_container = nullptr;
    QVector<QGraphicsPathItem *> m_subregions;
    QVector<QGraphicsPathItem *> m_glyphs;
    QVector<LetterItem *> m_letters;
};

} // namespace callipack::app
