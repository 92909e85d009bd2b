// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QGraphicsView>

namespace callipack::app {

class CanvasScene;
class CanvasTool;

/// The canvas: shows a CanvasScene with wheel zoom about the cursor, middle-button panning and
/// antialiasing, and hands the left button to the current tool.
class CanvasView : public QGraphicsView
{
    Q_OBJECT
public:
    /// A view of `scene` (not owned), named "canvas".
    explicit CanvasView(CanvasScene *scene, QWidget *parent = nullptr);

    CanvasScene *canvasScene() const { return m_scene; }

    /// Sets the tool the left button drives (not owned; nullptr for none). A gesture of the
    /// previous tool is cancelled.
    void setTool(CanvasTool *tool);
    CanvasTool *tool() const { return m_tool; }

    /// The current zoom factor (1 = one container pixel per screen pixel).
    double zoom() const;
    /// Sets the zoom factor, clamped to [minZoom(), maxZoom()], keeping the view's centre.
    void setZoom(double factor);
    static double minZoom() { return 0.02; }
    static double maxZoom() { return 32.0; }

public Q_SLOTS:
    /// Zooms in one step about the view's centre.
    void zoomIn();
    /// Zooms out one step about the view's centre.
    void zoomOut();
    /// Shows the whole drawing.
    void fitToWindow();
    /// One container pixel per screen pixel.
    void actualSize();

Q_SIGNALS:
    /// The zoom factor changed.
    void zoomChanged(double factor);
    /// The cursor moved over the canvas; `scenePos` is in container pixels.
    void cursorMoved(const QPointF &scenePos);
    /// The cursor left the canvas.
    void cursorLeft();
    /// A context menu was asked for at `scenePos` (right button or the Menu key); `globalPos`
    /// is where to open it.
    void contextMenuRequested(const QPointF &scenePos, const QPoint &globalPos);

protected:
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void keyReleaseEvent(QKeyEvent *event) override;
    void focusOutEvent(QFocusEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;

private:
    // Scales by `factor` (clamped to the zoom range) keeping the scene point under the viewport
    // point `anchor` where it is.
    void scaleAbout(double factor, const QPoint &anchor);

    CanvasScene *m_scene;
    CanvasTool *m_tool = nullptr;
    bool m_panning = false;
    bool m_spaceHeld = false; // space-drag pans, as in drawing programs
    QPoint m_panLast;
};

} // namespace callipack::app
