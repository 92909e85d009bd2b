// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "canvas/canvas_scene.h"

#include <QWidget>

class QTreeWidget;
class QTreeWidgetItem;

namespace callipack::app {

/// The "Layers" dock: the canvas layers top first (letters, guide curves, glyphs, subregions,
/// constraint curves, strokes, container, photo), each with a visibility check box and — for the
/// layers a tool edits — a lock. A hidden or locked layer cannot be edited on the canvas; the
/// View menu's layer items follow the same state.
class LayersWidget : public QWidget
{
    Q_OBJECT
public:
    explicit LayersWidget(CanvasScene *scene, QWidget *parent = nullptr);

    /// The row of a layer (its column 0 is checked when visible, column 1 when locked).
    QTreeWidgetItem *item(CanvasScene::Layer layer) const;

private:
    void sync(CanvasScene::Layer layer);
    void onItemChanged(QTreeWidgetItem *item, int column);

    CanvasScene *m_scene;
    QTreeWidget *m_tree = nullptr;
    bool m_syncing = false;
};

} // namespace callipack::app
