// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <QColor>
#include <QImage>

namespace callipack::app {

/// How the container layer shows the bi-level container.
enum class ContainerLook {
    Tint,        ///< over a photo: the inside tinted, the outside left clear
    BlackOnWhite ///< alone: the shape on white paper, drawn light grey like the exports so ink reads on it
};

/// The colour the inside of the container is tinted with over a photo.
QColor containerTintColor();

/// Turns a Grayscale8 container (0 inside, 255 outside; values below 128 count as inside) into
/// an ARGB32_Premultiplied image for the canvas. A null container gives a null image.
QImage containerOverlay(const QImage &container, ContainerLook look);

} // namespace callipack::app
