// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared by tst_segment_grabcut and tst_segment_lazysnapping: the GrabCut database photos with
// real user scribbles in tests/data/segmentation (README there), and intersection over union.
#include <callipack/stages/segmenter.h>

#include <QDir>
#include <QImage>
#include <QStringList>

namespace segmenttest {

/// The photos' base names.
inline QStringList photoNames()
{
    return QDir(QStringLiteral(CALLIPACK_TEST_DATA "/segmentation/images"))
        .entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name)
        .replaceInStrings(QStringLiteral(".png"), QString());
}

/// Photo and the two stroke masks of a colour scribble file (#FFFFCF foreground, #DB0000
/// background), as callipack-measure converts them.
inline callipack::stages::SegmentationInput input(const QString &name, bool dense)
{
    const QString root = QStringLiteral(CALLIPACK_TEST_DATA "/segmentation/");
    callipack::stages::SegmentationInput in;
    in.photo = QImage(root + QStringLiteral("images/") + name + QStringLiteral(".png")).convertToFormat(QImage::Format_RGB32);
    const QImage scribbles = QImage(root + (dense ? QStringLiteral("scribbles-dense/") : QStringLiteral("scribbles/"))
                                    + name + QStringLiteral(".png")).convertToFormat(QImage::Format_RGB32);
    in.foreground = QImage(scribbles.size(), QImage::Format_Grayscale8);
    in.background = QImage(scribbles.size(), QImage::Format_Grayscale8);
    for (int y = 0; y < scribbles.height(); ++y) {
        const QRgb *s = reinterpret_cast<const QRgb *>(scribbles.constScanLine(y));
        uchar *f = in.foreground.scanLine(y);
        uchar *b = in.background.scanLine(y);
        for (int x = 0; x < scribbles.width(); ++x) {
            f[x] = (s[x] & 0xffffff) == 0xffffcf ? 255 : 0;
            b[x] = (s[x] & 0xffffff) == 0xdb0000 ? 255 : 0;
        }
    }
    return in;
}

/// Ground truth: 255 object, 0 background, 128 unknown (ignored).
inline QImage truth(const QString &name)
{
    return QImage(QStringLiteral(CALLIPACK_TEST_DATA "/segmentation/gt/") + name + QStringLiteral(".png"))
        .convertToFormat(QImage::Format_Grayscale8);
}

/// IoU of an object mask (non-zero object) with a ground truth, 128 pixels ignored.
inline double iou(const QImage &mask, const QImage &gt)
{
    qint64 both = 0, either = 0;
    for (int y = 0; y < gt.height(); ++y) {
        const uchar *m = mask.constScanLine(y);
        const uchar *g = gt.constScanLine(y);
        for (int x = 0; x < gt.width(); ++x) {
            if (g[x] == 128)
                continue;
            const bool a = m[x] != 0, b = g[x] > 128;
            both += a && b;
            either += a || b;
        }
    }
    return either ? double(both) / double(either) : 1.0;
}

} // namespace segmenttest
