// SPDX-License-Identifier: GPL-3.0-or-later
#include "path_text.h"

namespace callipack::io::detail {

QByteArray formatNumber(double v, int decimals)
{
    QByteArray s = QByteArray::number(v, 'f', decimals);
    while (s.contains('.') && s.endsWith('0'))
        s.chop(1);
    if (s.endsWith('.'))
        s.chop(1);
    if (s == "-0")
        s = "0";
    return s;
}

void visitPath(const QPainterPath &path, const PathVisitor &visitor)
{
    QPointF start;
    QPointF current;
    bool open = false;
    auto endSubpath = [&] {
        if (open && current == start)
            visitor.close();
        open = false;
    };
    for (int i = 0; i < path.elementCount(); ++i) {
        const QPainterPath::Element e = path.elementAt(i);
        switch (e.type) {
        case QPainterPath::MoveToElement:
            endSubpath();
            visitor.moveTo(e);
            start = current = e;
            open = true;
            break;
        case QPainterPath::LineToElement:
            visitor.lineTo(e);
            current = e;
            break;
        case QPainterPath::CurveToElement: {
            const QPointF c2 = path.elementAt(i + 1);
            const QPointF end = path.elementAt(i + 2);
            visitor.cubicTo(e, c2, end);
            current = end;
            i += 2;
            break;
        }
        case QPainterPath::CurveToDataElement:
            break; // consumed with its CurveTo
        }
    }
    endSubpath();
}

} // namespace callipack::io::detail
