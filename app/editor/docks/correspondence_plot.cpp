// SPDX-License-Identifier: GPL-3.0-or-later
#include "docks/correspondence_plot.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace callipack::app {

CorrespondencePlot::CorrespondencePlot(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("correspondencePlot"));
    setFocusPolicy(Qt::StrongFocus);
    setToolTip(tr("Δ over every correspondence of this candidate (Xu & Kaplan, Fig. 9): click or use the arrow keys to see another"));
}

void CorrespondencePlot::setCurve(const QVector<double> &costs, const QByteArray &ranks, int chosen, int shown)
{
    m_costs = costs;
    m_ranks = ranks.size() == costs.size() ? ranks : QByteArray(costs.size(), '0');
    m_chosen = chosen;
    m_shown = costs.isEmpty() ? -1 : std::clamp(shown, 0, int(costs.size()) - 1);
    update();
}

void CorrespondencePlot::setShown(int shift)
{
    if (m_costs.isEmpty())
        return;
    m_shown = std::clamp(shift, 0, int(m_costs.size()) - 1);
    update();
}

QRectF CorrespondencePlot::plotRect() const
{
    return QRectF(rect()).adjusted(6, 6, -6, -16);
}

int CorrespondencePlot::shiftAt(double x) const
{
    if (m_costs.size() < 2)
        return 0;
    const QRectF r = plotRect();
    const double t = (x - r.left()) / std::max(1.0, r.width());
    return std::clamp(int(std::lround(t * (m_costs.size() - 1))), 0, int(m_costs.size()) - 1);
}

void CorrespondencePlot::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const QRectF r = plotRect();
    p.setPen(palette().mid().color());
    p.drawRect(r);
    if (m_costs.isEmpty()) {
        p.setPen(palette().placeholderText().color());
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Match again to see this candidate's correspondences"));
        return;
    }
    double lo = 1e300, hi = -1e300;
    for (double v : m_costs)
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    if (lo > hi)
        lo = 0, hi = 1;
    if (hi - lo < 1e-6)
        hi = lo + 1e-6;
    const int n = int(m_costs.size());
    auto at = [&](int k) {
        const double x = r.left() + (n > 1 ? double(k) / (n - 1) : 0.5) * r.width();
        const double y = r.bottom() - (m_costs[k] - lo) / (hi - lo) * r.height();
        return QPointF(x, y);
    };
    auto xOf = [&](int k) { return r.left() + (n > 1 ? double(k) / (n - 1) : 0.5) * r.width(); };
    // The chosen shift (solid) and the one shown (dashed), behind the curve.
    if (m_chosen >= 0 && m_chosen < n) {
        p.setPen(QPen(palette().highlight().color(), 2));
        p.drawLine(QPointF(xOf(m_chosen), r.top()), QPointF(xOf(m_chosen), r.bottom()));
    }
    if (m_shown >= 0 && m_shown != m_chosen) {
        p.setPen(QPen(palette().text().color(), 1, Qt::DashLine));
        p.drawLine(QPointF(xOf(m_shown), r.top()), QPointF(xOf(m_shown), r.bottom()));
    }
    // Runs of upright, unfolded shifts as lines; turned ones grey; folded ones red dots.
    for (const char rank : {'1', '0'}) {
        QPainterPath path;
        bool open = false;
        for (int k = 0; k < n; ++k) {
            if (!std::isfinite(m_costs[k]))
                continue; // not scored (the coarse-to-fine search skipped it): the run goes on
            if (m_ranks[k] != rank) {
                open = false;
                continue;
            }
            if (open)
                path.lineTo(at(k));
            else
                path.moveTo(at(k));
            open = true;
        }
        p.setPen(QPen(rank == '0' ? palette().text().color() : palette().mid().color(), rank == '0' ? 1.5 : 1.0));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
    }
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(200, 40, 30));
    for (int k = 0; k < n; ++k)
        if (m_ranks[k] == '2' && std::isfinite(m_costs[k]))
            p.drawEllipse(at(k), 1.8, 1.8);
    p.setPen(palette().text().color());
    const QString shown = m_shown >= 0 && std::isfinite(m_costs[m_shown]) ? QString::number(m_costs[m_shown], 'f', 4) : tr("not scored");
    p.drawText(QRectF(r.left(), r.bottom() + 1, r.width(), 14), Qt::AlignLeft | Qt::AlignVCenter,
               tr("shift %1 of %2 · Δ %3").arg(m_shown).arg(n).arg(shown));
}

void CorrespondencePlot::pick(int shift)
{
    if (m_costs.isEmpty())
        return;
    shift = std::clamp(shift, 0, int(m_costs.size()) - 1);
    if (shift == m_shown)
        return;
    setShown(shift);
    Q_EMIT shiftPicked(shift);
}

void CorrespondencePlot::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton)
        pick(shiftAt(event->position().x()));
}

void CorrespondencePlot::mouseMoveEvent(QMouseEvent *event)
{
    if (event->buttons() & Qt::LeftButton)
        pick(shiftAt(event->position().x()));
}

void CorrespondencePlot::keyPressEvent(QKeyEvent *event)
{
    const int n = int(m_costs.size());
    if (n == 0)
        return QWidget::keyPressEvent(event);
    switch (event->key()) {
    case Qt::Key_Left:
        pick((m_shown - 1 + n) % n); // the shifts are cyclic
        break;
    case Qt::Key_Right:
        pick((m_shown + 1) % n);
        break;
    case Qt::Key_Home:
        pick(m_chosen >= 0 ? m_chosen : 0);
        break;
    default:
        QWidget::keyPressEvent(event);
    }
}

} // namespace callipack::app
