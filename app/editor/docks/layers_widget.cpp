// SPDX-License-Identifier: GPL-3.0-or-later
#include "docks/layers_widget.h"

#include <QHeaderView>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace callipack::app {

namespace {

constexpr int kLayerRole = Qt::UserRole + 1;

QString withoutMnemonic(QString text)
{
    // "&&" stays a literal ampersand; a single '&' marks the mnemonic.
    text.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
    text.remove(QLatin1Char('&'));
    text.replace(QStringLiteral("\x01"), QStringLiteral("&"));
    return text;
}

} // namespace

LayersWidget::LayersWidget(CanvasScene *scene, QWidget *parent) : QWidget(parent), m_scene(scene)
{
    setObjectName(QStringLiteral("layers"));
    m_tree = new QTreeWidget(this);
    m_tree->setObjectName(QStringLiteral("layersTree"));
    m_tree->setRootIsDecorated(false);
    m_tree->setColumnCount(2);
    m_tree->setHeaderLabels({tr("Layer"), tr("Lock")});
    m_tree->header()->setStretchLastSection(false);
    m_tree->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_tree->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_tree->setToolTip(tr("Tick to show a layer; lock it to keep the canvas tools off it"));
    for (const CanvasScene::Layer layer : CanvasScene::layersTopFirst()) {
        auto *item = new QTreeWidgetItem(m_tree);
        item->setText(0, withoutMnemonic(CanvasScene::layerName(layer)));
        item->setData(0, kLayerRole, int(layer));
        Qt::ItemFlags flags = Qt::ItemIsEnabled | Qt::ItemIsUserCheckable;
        item->setFlags(flags);
        if (!CanvasScene::isLockable(layer))
            item->setToolTip(1, tr("Nothing on the canvas edits this layer"));
        sync(layer);
    }
    connect(m_tree, &QTreeWidget::itemChanged, this, &LayersWidget::onItemChanged);
    connect(m_scene, &CanvasScene::layerStateChanged, this, &LayersWidget::sync);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_tree);
}

QTreeWidgetItem *LayersWidget::item(CanvasScene::Layer layer) const
{
    for (int i = 0; i < m_tree->topLevelItemCount(); ++i)
        if (m_tree->topLevelItem(i)->data(0, kLayerRole).toInt() == int(layer))
            return m_tree->topLevelItem(i);
    return nullptr;
}

void LayersWidget::sync(CanvasScene::Layer layer)
{
    QTreeWidgetItem *row = item(layer);
    if (!row)
        return;
    m_syncing = true;
    row->setCheckState(0, m_scene->isLayerVisible(layer) ? Qt::Checked : Qt::Unchecked);
    if (CanvasScene::isLockable(layer)) {
        const bool locked = m_scene->isLayerLocked(layer);
        row->setCheckState(1, locked ? Qt::Checked : Qt::Unchecked);
        row->setToolTip(1, locked ? tr("Locked: the canvas tools leave it alone") : tr("Unlocked"));
    }
    m_syncing = false;
}

void LayersWidget::onItemChanged(QTreeWidgetItem *row, int column)
{
    if (m_syncing)
        return;
    const auto layer = CanvasScene::Layer(row->data(0, kLayerRole).toInt());
    if (column == 0)
        m_scene->setLayerVisible(layer, row->checkState(0) == Qt::Checked);
    else if (column == 1)
        m_scene->setLayerLocked(layer, row->checkState(1) == Qt::Checked);
    sync(layer); // a refused change (an unlockable layer) shows the real state again
}

} // namespace callipack::app
