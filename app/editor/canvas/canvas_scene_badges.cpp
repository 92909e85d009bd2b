// SPDX-License-Identifier: GPL-3.0-or-later
// The canvas's badges on glyphs (issue 13, 18): a letter that did not match, a stale glyph, a
// glyph that does not read or lost its letter's shape, a style that failed.
#include "canvas/canvas_scene.h"

#include "jobs/legibility_watcher.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsSimpleTextItem>
#include <QPen>

namespace callipack::app {

void CanvasScene::setLegibility(const LegibilityWatcher *watcher)
{
    if (m_legibility)
        disconnect(m_legibility, nullptr, this, nullptr);
    m_legibility = watcher;
    if (m_legibility)
        connect(m_legibility, &LegibilityWatcher::stateChanged, this, &CanvasScene::updateBadge);
    updateBadges();
}

void CanvasScene::updateBadges()
{
    qDeleteAll(m_badges);
    m_badges.clear();
    if (!m_project)
        return;
    for (int letter = 0; letter < m_project->letters().size(); ++letter)
        updateBadge(letter);
}

namespace {

/// A round badge with "!" that keeps its size on screen at any zoom: red for a problem, amber
/// for a stale result (issue 18). It hangs below and to the left of its position, the top-right
/// corner of what it marks, so it stands on that glyph or subregion and not on the neighbour
/// to the right or above (centred on the corner, it covered the next letter's ink as much as
/// its own and read as that letter's mark).
QGraphicsItem *makeBadge(QGraphicsItem *parent, const QString &tip, const QColor &colour = QColor(0xc6, 0x28, 0x28))
{
    constexpr double kRadius = 9.0;
    auto *badge = new QGraphicsEllipseItem(QRectF(-2 * kRadius, 0, 2 * kRadius, 2 * kRadius), parent);
    badge->setBrush(colour);
    badge->setPen(QPen(Qt::white, 1.5));
    badge->setFlag(QGraphicsItem::ItemIgnoresTransformations, true);
    badge->setToolTip(tip);
    badge->setZValue(10);
    auto *mark = new QGraphicsSimpleTextItem(QStringLiteral("!"), badge);
    QFont font = mark->font();
    font.setBold(true);
    font.setPixelSize(13);
    mark->setFont(font);
    mark->setBrush(Qt::white);
    const QRectF box = mark->boundingRect();
    mark->setPos(-kRadius - box.width() / 2.0, kRadius - box.height() / 2.0);
    mark->setAcceptedMouseButtons(Qt::NoButton);
    return badge;
}

} // namespace

void CanvasScene::setUnmatched(const QHash<int, QString> &reasons)
{
    m_unmatched = reasons;
    updateBadges();
}

void CanvasScene::setStale(const QSet<int> &letters, const QString &reason)
{
    m_stale = letters;
    m_staleReason = reason;
    updateBadges();
}

void CanvasScene::updateBadge(int letter)
{
    updateProblemBadge(letter);
    // A stale result (issue 18) is marked where no problem is: amber, with why.
    if (m_badges.contains(letter) || !m_stale.contains(letter) || !m_project)
        return;
    const int g = m_project->glyphIndexOf(letter);
    const int s = m_project->subregionIndexOf(letter);
    QRectF box;
    if (g >= 0)
        box = m_project->glyphs()[g].outline.boundingRect();
    else if (s >= 0)
        box = m_project->subregions()[s].path.boundingRect();
    else
        return;
    QGraphicsItem *badge = makeBadge(layerItem(Layer::Glyphs), tr("Stale: %1").arg(m_staleReason), QColor(0xe0, 0x8e, 0x0b));
    badge->setPos(box.topRight());
    badge->setData(0, letter);
    badge->setData(1, QStringLiteral("stale"));
    m_badges.insert(letter, badge);
}

void CanvasScene::updateProblemBadge(int letter)
{
    delete m_badges.take(letter);
    if (!m_project)
        return;
    const int g = m_project->glyphIndexOf(letter);
    if (g < 0) {
        // A letter the matching could not warp: marked on its subregion (or at its seed).
        const QString reason = m_unmatched.value(letter);
        if (reason.isEmpty())
            return;
        QPointF at = m_project->letters().value(letter).seed.position;
        const int s = m_project->subregionIndexOf(letter);
        if (s >= 0)
            at = m_project->subregions()[s].path.boundingRect().topRight();
        QGraphicsItem *badge = makeBadge(layerItem(Layer::Glyphs), tr("Could not be matched: %1").arg(reason));
        badge->setPos(at);
        badge->setData(0, letter);
        m_badges.insert(letter, badge);
        return;
    }
    // A style plugin that failed on this glyph (it threw, returned bad geometry or more than the
    // host takes): the glyph is drawn as plain ink, and the badge says why (issue 17).
    const auto styled = m_styled.constFind(letter);
    if (styled != m_styled.constEnd() && !styled->paths && !styled->error.isEmpty()) {
        QGraphicsItem *badge = makeBadge(layerItem(Layer::Glyphs), tr("Drawn as plain ink: %1").arg(styled->error));
        badge->setPos(m_project->glyphs()[g].outline.boundingRect().topRight());
        badge->setData(0, letter);
        m_badges.insert(letter, badge);
        return;
    }
    if (!m_legibility)
        return;
    const LegibilityWatcher::State state = m_legibility->state(letter);
    if (!state.readsBadly())
        return;
    QString tip;
    if (!state.whole())
        tip = tr("Torn: %1 pieces and %2 holes where the letter has %3 and %4")
                  .arg(state.drawn.pieces)
                  .arg(state.drawn.holes)
                  .arg(state.expected.pieces)
                  .arg(state.expected.holes);
    else if (state.verdict->read.isEmpty())
        tip = tr("Does not read: the judge reads no letter here");
    else
        tip = tr("Does not read: the judge reads it as ‘%1’").arg(state.verdict->read);
    QGraphicsItem *badge = makeBadge(layerItem(Layer::Glyphs), tip);
    const QRectF box = m_project->glyphs()[g].outline.boundingRect();
    badge->setPos(box.topRight());
    badge->setData(0, letter);
    m_badges.insert(letter, badge);
}

} // namespace callipack::app
