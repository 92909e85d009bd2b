// SPDX-License-Identifier: GPL-3.0-or-later
#include "style_test_support.h"

#include <callipack/stages/stage_error.h>

#include <QPainter>

namespace callipack::testing {

QVector<stages::StyledPath> renderWithSchema(const plugins::PluginRegistry &registry, const QString &id,
                                             const stages::StyleInput &input, const QVariantMap &parameters)
{
    const plugins::PluginInfo *info = registry.info(id);
    stages::RenderStyle *style = registry.renderStyle(id);
    if (!info || !style)
        throw stages::StageError(QStringLiteral("no style %1").arg(id));
    QString error;
    const auto resolved = info->parameters.resolve(parameters, &error);
    if (!resolved)
        throw stages::StageError(error);
    return style->render(input, *resolved);
}

QImage paintPaths(const QVector<stages::StyledPath> &paths, QSize size, bool antialias)
{
    QImage image(size, QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, antialias);
    stages::paintStyledPaths(painter, paths);
    painter.end();
    return image;
}

QImage paintFill(const QPainterPath &path, QSize size)
{
    stages::StyledPath styled;
    styled.path = path;
    styled.fill = Qt::black;
    return paintPaths({styled}, size);
}

InkOverlap inkOverlap(const QImage &a, const QImage &b)
{
    InkOverlap o;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const bool ia = isInk(a, x, y), ib = isInk(b, x, y);
            o.a += ia;
            o.b += ib;
            o.both += ia && ib;
        }
    return o;
}

} // namespace callipack::testing
