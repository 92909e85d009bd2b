// SPDX-License-Identifier: GPL-3.0-or-later
// The canvas's layers (the Layers dock, issue 18): shown or hidden, locked or not, their keys as a
// project saves them and their names as the dock shows them.
#include "canvas/canvas_scene.h"

#include <QGraphicsItem>

namespace callipack::app {

QGraphicsItem *CanvasScene::layerItem(Layer layer) const
{
    return m_layers[int(layer)];
}

void CanvasScene::setLayerVisible(Layer layer, bool visible)
{
    if (layerItem(layer)->isVisible() == visible)
        return;
    layerItem(layer)->setVisible(visible);
    Q_EMIT layerStateChanged(layer);
}

void CanvasScene::setLayerLocked(Layer layer, bool locked)
{
    if (!isLockable(layer) || m_locked[int(layer)] == locked)
        return;
    m_locked[int(layer)] = locked;
    Q_EMIT layerStateChanged(layer);
}

bool CanvasScene::isLayerLocked(Layer layer) const
{
    return m_locked[int(layer)];
}

QVector<CanvasScene::Layer> CanvasScene::layersTopFirst()
{
    return {Layer::Letters, Layer::Guides, Layer::Glyphs, Layer::Subregions, Layer::Constraints,
            Layer::Strokes, Layer::Container, Layer::Photo};
}

QString CanvasScene::layerKey(Layer layer)
{
    switch (layer) {
    case Layer::Photo: return QStringLiteral("photo");
    case Layer::Container: return QStringLiteral("container");
    case Layer::Strokes: return QStringLiteral("strokes");
    case Layer::Constraints: return QStringLiteral("constraints");
    case Layer::Subregions: return QStringLiteral("subregions");
    case Layer::Glyphs: return QStringLiteral("glyphs");
    case Layer::Guides: return QStringLiteral("guides");
    case Layer::Letters: return QStringLiteral("letters");
    }
    return {};
}

QStringList CanvasScene::hiddenLayerKeys() const
{
    QStringList keys;
    for (Layer layer : layersTopFirst())
        if (!isLayerVisible(layer))
            keys << layerKey(layer);
    std::sort(keys.begin(), keys.end());
    return keys;
}

QStringList CanvasScene::lockedLayerKeys() const
{
    QStringList keys;
    for (Layer layer : layersTopFirst())
        if (isLayerLocked(layer))
            keys << layerKey(layer);
    std::sort(keys.begin(), keys.end());
    return keys;
}

void CanvasScene::applyView(const QStringList &hidden, const QStringList &locked)
{
    for (Layer layer : layersTopFirst()) {
        setLayerVisible(layer, !hidden.contains(layerKey(layer)));
        setLayerLocked(layer, locked.contains(layerKey(layer)));
    }
}

QString CanvasScene::layerName(Layer layer)
{
    switch (layer) {
    case Layer::Photo: return tr("&Photo");
    case Layer::Container: return tr("&Container");
    case Layer::Strokes: return tr("S&trokes");
    case Layer::Constraints: return tr("C&onstraint Curves");
    case Layer::Subregions: return tr("&Subregions");
    case Layer::Glyphs: return tr("&Warped Glyphs");
    case Layer::Guides: return tr("&Guide Curves");
    case Layer::Letters: return tr("&Letters");
    }
    return {};
}

bool CanvasScene::isLayerVisible(Layer layer) const
{
    return layerItem(layer)->isVisible();
}

} // namespace callipack::app
