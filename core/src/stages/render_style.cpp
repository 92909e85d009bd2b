// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/stages/render_style.h>

#include <QPainter>

namespace callipack::stages {

void paintStyledPaths(QPainter &painter, const QVector<StyledPath> &paths)
{
    painter.save();
    for (const StyledPath &styled : paths) {
        painter.setBrush(styled.fill.isValid() ? QBrush(styled.fill) : QBrush(Qt::NoBrush));
        if (styled.stroke.isValid() && styled.strokeWidth > 0.0)
            painter.setPen(QPen(QBrush(styled.stroke), styled.strokeWidth, Qt::SolidLine,
                                styled.cap, styled.join));
        else
            painter.setPen(Qt::NoPen);
        // One drawPath fills (with the path's own fill rule) and then strokes.
        painter.drawPath(styled.path);
    }
    painter.restore();
}

} // namespace callipack::stages
