// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "tools/canvas_tool.h"

#include <callipack/stages/glyph_matching.h>

#include <QObject>
#include <QPainterPath>
#include <QPointF>
#include <QString>
#include <QThreadPool>
#include <QVector>

#include <functional>
#include <memory>
#include <optional>

class QGraphicsItem;
class QGraphicsPathItem;
class QUndoStack;

namespace callipack::model { class Project; }
namespace callipack::geometry { class GlyphProvider; }

namespace callipack::app {

class CanvasScene;

/// Hand editing of paths (§3.2's subregions and §3.3's warped glyphs): a click on a glyph or,
/// where there is none, on a subregion selects its path and shows its nodes — on-curve points as
/// squares, Bézier handles as circles. Dragging a node moves it (an on-curve point takes its two
/// handles along); the path on the canvas follows live, and the release pushes one undo entry:
/// for a subregion "Edit subregion of ‘e’", which also re-matches that one letter (§3.3–3.4 on
/// its new region; a glyph edited by hand is kept, and the status says so); for a glyph "Edit
/// glyph ‘e’", which marks it hand-edited. Escape puts the node back.
/// A click on a node selects it (drawn filled); Delete or Backspace removes it, S toggles it
/// between smooth and corner; a double click on the path's outline inserts a node there (the
/// shape unchanged). Each is one undo entry like a drag, with the same re-match.
/// Constraint curves (exclusions, forced clusters, word regions, and the exclusions Auto Place
/// draws round thin parts) are edited alike: a click on one's outline, or inside one where no
/// glyph or subregion is, selects it; a node drag, insert or delete is one entry ("Edit
/// exclusion"), after which the curve is the designer's (Auto Place keeps it). Their nodes are
/// corners: S does nothing.
class NodeEditTool : public CanvasTool
{
public:
    enum class Target { None, Subregion, Glyph, Constraint };
    using SettingsProvider = std::function<std::optional<stages::MatchSettings>(QString *error)>;
    using Reporter = std::function<void(const QString &message)>;

    NodeEditTool(model::Project *project, QUndoStack *stack, CanvasScene *scene,
                 const geometry::GlyphProvider *glyphs, SettingsProvider settings, Reporter status);
    ~NodeEditTool() override;

    bool mousePress(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool mouseMove(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool mouseRelease(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool mouseDoubleClick(CanvasView *view, QMouseEvent *event, const QPointF &scenePos) override;
    bool keyPress(CanvasView *view, QKeyEvent *event) override;
    void cancel(CanvasView *view) override;
    Qt::CursorShape idleCursor() const override { return Qt::CrossCursor; }

    /// Asked when a subregion edit would re-match a glyph edited by hand (the letter's name):
    /// true replaces the glyph, false keeps it. Without one the glyph is kept.
    void setHandEditQuestion(std::function<bool(const QString &letter)> question) { m_askHandEdit = std::move(question); }
    /// Told the letter whose glyph or subregion a click picked (the Letters dock then shows its
    /// candidates); not called when the model's change re-selects the same path.
    void setPickedLetter(std::function<void(int letter)> picked) { m_picked = std::move(picked); }

    /// Live re-matching while a subregion node is dragged (§3.3–3.4 on the region as it is; issue
    /// 16, item 3): on each move the letter is matched to the path as it is on a worker thread,
    /// the glyph on the canvas following as results arrive; moves made while one is under way
    /// are folded into the newest path, and a result for a drag that ended is dropped. The
    /// release matches the final path (or keeps the live match of exactly that path). Off, the
    /// letter is re-matched on release only.
    void setLiveRematching(bool on) { m_liveOn = on; }
    bool isLiveRematching() const { return m_liveOn; }
    /// Whether a live re-match is under way on the worker.
    bool liveRematchPending() const { return m_liveBusy; }
    /// How long the last re-match of one letter took (ms), or -1 before the first.
    double lastRematchMilliseconds() const { return m_lastRematchMs; }
    /// Live re-matches shown during the current or last drag.
    int liveRematches() const { return m_liveRematches; }
    /// The letter whose subregion node the last drag step snapped to, or −1.
    int snappedTo() const { return m_snappedTo; }

    /// The selected node (element index of the selected path), or -1.
    int selectedNode() const { return m_selectedNode; }
    /// Selects a node of the selected path (an element index; -1 for none).
    void selectNode(int element);
    /// Inserts a node on the selected path's outline nearest `scenePos` (within `tolerance`
    /// scene units). False when no path is selected or the point is off its outline.
    bool insertNodeAt(const QPointF &scenePos, double tolerance);
    /// Deletes the selected on-curve node. False when there is none or its subpath is too small.
    bool deleteSelectedNode();
    /// Toggles the selected on-curve node between smooth and corner.
    bool toggleSelectedNodeSmooth();

    /// Selects a path (index into subregions(), glyphs() or constraints()) and shows its nodes.
    void select(Target target, int index);
    Target selectedTarget() const { return m_target; }
    int selectedIndex() const { return m_index; }
    /// The shown node positions (scene coordinates), in path element order.
    QVector<QPointF> nodePositions() const;
    /// Hides the nodes (the tool being switched off, the model replaced).
    void clearSelection();

private:
    QGraphicsPathItem *targetItem() const;
    /// Tells m_picked the letter of the path just picked by a click.
    void picked() const;
    QPainterPath modelPath() const;
    void showNodes(const QPainterPath &path);
    QPainterPath moved(const QPainterPath &path, int element, const QPointF &to) const;
    /// Where a dragged subregion node goes (issue 18, "edits keep the tiling"): onto another
    /// subregion's node within `snapRadius` scene units (unless `free`), and never outside the
    /// container (the nearest inside pixel's centre instead). `snappedTo` gets the letter whose
    /// node it snapped to, or −1.
    QPointF constrainedSubregionPoint(const QPointF &to, double snapRadius, bool free, int *snappedTo) const;
    /// The letter's glyph matched to a subregion path (timed into m_lastRematchMs), or nullopt
    /// with *error.
    std::optional<model::WarpedGlyph> rematch(int subregion, const QPainterPath &path, QString *error);
    /// What re-matching a subregion's letter to a path takes: the project with that path, the
    /// settings (a locked glyph's candidate kept), the letter. nullopt with *error.
    struct RematchJob {
        int letter = -1;
        model::ProjectData data;
        stages::MatchSettings settings;
    };
    std::optional<RematchJob> rematchJob(int subregion, const QPainterPath &path, QString *error) const;
    /// Runs a job (on any thread: it reads only the job and the provider).
    static std::optional<model::WarpedGlyph> runRematch(const RematchJob &job, const geometry::GlyphProvider &glyphs,
                                                        QString *error);
    void livePreview();
    /// Starts the worker on the newest path wanted (m_liveWanted).
    void startLiveRematch();
    /// A worker's result, on the GUI thread: shown when its drag is still under way.
    void liveRematchDone(int drag, int index, const QPainterPath &path,
                         const std::optional<model::WarpedGlyph> &glyph, double milliseconds);
    enum class Edit { Move, Insert, Delete, Smooth, Corner };
    void commit(const QPainterPath &path, Edit edit = Edit::Move);
    bool locked() const;

    model::Project *m_project;
    QUndoStack *m_stack;
    CanvasScene *m_scene;
    const geometry::GlyphProvider *m_glyphs;
    SettingsProvider m_settings;
    Reporter m_status;
    std::function<bool(const QString &)> m_askHandEdit;
    std::function<void(int)> m_picked;

    Target m_target = Target::None;
    int m_index = -1;
    QVector<QGraphicsItem *> m_handles;
    int m_dragElement = -1;
    int m_selectedNode = -1;
    bool m_liveOn = true;
    double m_lastRematchMs = -1.0;
    int m_liveRematches = 0;
    int m_drag = 0;              // counts drags, so a result knows whether its drag is over
    bool m_releasing = false;    // the release's last move: matched on the GUI thread
    bool m_liveBusy = false;     // a live re-match is on the worker
    bool m_liveHasWanted = false;
    QPainterPath m_liveWanted;   // the newest path a live re-match is wanted for
    QThreadPool m_livePool;      // one thread
    std::unique_ptr<QObject> m_liveContext; // receives the worker's results (the destructor waits for the worker first)
    int m_snappedTo = -1;
    QPoint m_pressPos;        // where a node was pressed (view pixels)
    bool m_dragMoved = false; // the pointer has moved past the threshold since
    /// The glyph matched live for m_livePath (reused on release when the path is final).
    std::optional<model::WarpedGlyph> m_liveGlyph;
    QPainterPath m_livePath;
    QPainterPath m_dragStart;
    QPainterPath m_preview;
};

} // namespace callipack::app
