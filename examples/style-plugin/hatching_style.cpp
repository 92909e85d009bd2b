// SPDX-License-Identifier: GPL-3.0-or-later
// An example Callipack rendering style in one file: parallel hatch lines clipped to the glyph.
// Everything it uses comes from the installed SDK (find_package(Callipack), Callipack::Core).
#include <callipack/stages/parameters.h>
#include <callipack/stages/render_style.h>
#include <callipack/stages/style_helpers.h>

#include <QObject>

namespace hatching {

const QString kId = QStringLiteral("style-hatching");

/// Hatching: straight strokes every "spacing" px at "angle", clipped to the glyph ∩ subregion.
class HatchingStyle : public QObject, public callipack::stages::RenderStyle
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_RENDERSTYLE_IID FILE "style_hatching.json")
    Q_INTERFACES(callipack::stages::RenderStyle)

public:
    /// One stroked path of hatch lines (two when cross-hatching), drawn inside the glyph and its
    /// subregion shrunk by half the line width, so the ink stays inside them.
    QVector<callipack::stages::StyledPath> render(const callipack::stages::StyleInput &input,
                                                  const QVariantMap &parameters) const override
    {
        const QColor color = callipack::stages::colorParameter(parameters, QStringLiteral("color"),
                                                               QStringLiteral("#000000"), kId);
        const double spacing = callipack::stages::numberParameter(parameters, QStringLiteral("spacing"), 4.0, 0.5, 200.0, kId);
        const double angle = callipack::stages::numberParameter(parameters, QStringLiteral("angle"), 45.0, -180.0, 180.0, kId);
        const double width = callipack::stages::numberParameter(parameters, QStringLiteral("width"), 1.2, 0.05, 50.0, kId);
        const bool cross = parameters.value(QStringLiteral("cross"), false).toBool();

        // The SDK's style helpers (callipack/stages/style_helpers.h): where ink may go, that
        // area shrunk by half the line width (so a stroke's ink stays inside), its hatch lines.
        const QPainterPath area = callipack::stages::insetArea(callipack::stages::inkArea(input), width / 2);
        if (area.isEmpty())
            return {};
        QVector<callipack::stages::StyledPath> out;
        for (const double degrees : cross ? QVector<double>{angle, angle + 90.0}
                                          : QVector<double>{angle}) {
            callipack::stages::StyledPath lines;
            for (const QLineF &line : callipack::stages::hatchLines(area, spacing, degrees)) {
                lines.path.moveTo(line.p1());
                lines.path.lineTo(line.p2());
            }
            if (lines.path.isEmpty())
                continue;
            lines.stroke = color;
            lines.strokeWidth = width;
            lines.cap = Qt::FlatCap;
            out << lines;
        }
        return out;
    }
};

} // namespace hatching

#include "hatching_style.moc"
