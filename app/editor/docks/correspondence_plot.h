// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QtNumeric>
#include <QVector>
#include <QWidget>

namespace callipack::app {

/// Fig. 9 of the paper (issue 15): a candidate's cost Δ over every correspondence (shift k of the
/// hull's samples against the region's), drawn as a small plot — upright, unfolded shifts as a
/// line, shifts turned too far in grey, folded ones as red dots, unscored ones left out — with
/// the chosen shift and the one shown marked. Clicking or dragging picks a shift; the arrow keys
/// step through them.
class CorrespondencePlot : public QWidget
{
    Q_OBJECT
public:
    explicit CorrespondencePlot(QWidget *parent = nullptr);

    /// The curve (empty: nothing to show), the shift drawn now and the one shown.
    void setCurve(const QVector<double> &costs, const QByteArray &ranks, int chosen, int shown);
    void setShown(int shift);
    int shown() const { return m_shown; }
    int shiftCount() const { return int(m_costs.size()); }
    /// Δ plotted at `shift` (NaN where none is).
    double cost(int shift) const { return shift >= 0 && shift < m_costs.size() ? m_costs[shift] : qQNaN(); }
    /// The rank plotted at `shift` ('3' where none is).
    char rank(int shift) const { return shift >= 0 && shift < m_ranks.size() ? m_ranks[shift] : '3'; }
    /// The shift at widget x (clamped), for clicks and tests.
    int shiftAt(double x) const;

    QSize sizeHint() const override { return {220, 90}; }
    QSize minimumSizeHint() const override { return {120, 60}; }

Q_SIGNALS:
    void shiftPicked(int shift);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    QRectF plotRect() const;
    void pick(int shift);

    QVector<double> m_costs;
    QByteArray m_ranks;
    int m_chosen = -1;
    int m_shown = -1;
};

} // namespace callipack::app
