// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/io/image_io.h>

#include <QBuffer>
#include <QFileInfo>
#include <QImageReader>
#include <QImageWriter>
#include <QSaveFile>

namespace callipack::io {

namespace {

// Qt refuses to allocate more than this for one decode; our own limits are checked first.
constexpr int allocationLimitMiB = 1100;

std::optional<QImage> readFrom(QImageReader &reader, const QString &what, QString *error)
{
    auto setError = [&](const QString &message) {
        if (error)
            *error = what + QStringLiteral(": ") + message;
        return std::nullopt;
    };
    reader.setAllocationLimit(allocationLimitMiB);
    reader.setAutoTransform(true);
    if (!reader.canRead())
        return setError(QStringLiteral("not an image Callipack can read (%1)").arg(reader.errorString()));
    const QSize size = reader.size();
    if (size.isValid()) {
        if (size.width() > ImageLimits::maxSide || size.height() > ImageLimits::maxSide
            || qint64(size.width()) * size.height() > ImageLimits::maxPixels)
            return setError(QStringLiteral("%1×%2 pixels is too large (at most %3 pixels a side and %4 "
                                           "megapixels)")
                                .arg(size.width())
                                .arg(size.height())
                                .arg(ImageLimits::maxSide)
                                .arg(ImageLimits::maxPixels / (1024 * 1024)));
        if (size.isEmpty())
            return setError(QStringLiteral("the image has no pixels"));
    }
    QImage image;
    if (!reader.read(&image) || image.isNull())
        return setError(QStringLiteral("cannot decode the image (%1)").arg(reader.errorString()));
    if (image.width() > ImageLimits::maxSide || image.height() > ImageLimits::maxSide
        || qint64(image.width()) * image.height() > ImageLimits::maxPixels)
        return setError(QStringLiteral("%1×%2 pixels is too large").arg(image.width()).arg(image.height()));
    return image;
}

} // namespace

std::optional<QImage> readImage(const QString &fileName, QString *error)
{
    const QFileInfo info(fileName);
    if (!info.exists()) {
        if (error)
            *error = fileName + QStringLiteral(": no such file");
        return std::nullopt;
    }
    if (!info.isFile() || !info.isReadable()) {
        if (error)
            *error = fileName + QStringLiteral(": not a readable file");
        return std::nullopt;
    }
    if (info.size() == 0) {
        if (error)
            *error = fileName + QStringLiteral(": the file is empty");
        return std::nullopt;
    }
    QImageReader reader(fileName);
    reader.setDecideFormatFromContent(true);
    return readFrom(reader, fileName, error);
}

std::optional<QImage> decodeImage(const QByteArray &data, const QString &what, QString *error)
{
    if (data.isEmpty()) {
        if (error)
            *error = what + QStringLiteral(": the image data is empty");
        return std::nullopt;
    }
    QBuffer buffer;
    buffer.setData(data);
    buffer.open(QIODevice::ReadOnly);
    QImageReader reader(&buffer);
    reader.setDecideFormatFromContent(true);
    return readFrom(reader, what, error);
}

QByteArray encodePng(const QImage &image)
{
    if (image.isNull())
        return {};
    // A fresh image with the same pixels: no text chunks, colour space or resolution from the
    // original file, so equal pixels always give equal bytes.
    QImage clean(image.width(), image.height(), image.format());
    if (image.format() == QImage::Format_Indexed8 || image.format() == QImage::Format_Mono
        || image.format() == QImage::Format_MonoLSB)
        clean.setColorTable(image.colorTable());
    for (int y = 0; y < image.height(); ++y)
        memcpy(clean.scanLine(y), image.constScanLine(y), size_t(qMin(image.bytesPerLine(), clean.bytesPerLine())));
    // A fixed 96 dpi: a new QImage's default depends on whether a screen is around.
    clean.setDotsPerMeterX(3780);
    clean.setDotsPerMeterY(3780);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QImageWriter writer(&buffer, "png");
    writer.write(clean);
    return bytes;
}

bool writeFileAtomically(const QString &fileName, const QByteArray &bytes, QString *error)
{
    QSaveFile file(fileName);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = fileName + QStringLiteral(": cannot write (%1)").arg(file.errorString());
        return false;
    }
    if (file.write(bytes) != bytes.size()) {
        if (error)
            *error = fileName + QStringLiteral(": cannot write (%1)").arg(file.errorString());
        file.cancelWriting();
        return false;
    }
    if (!file.commit()) {
        if (error)
            *error = fileName + QStringLiteral(": cannot write (%1)").arg(file.errorString());
        return false;
    }
    return true;
}

bool writeImage(const QImage &image, const QString &fileName, QString *error)
{
    const QByteArray suffix = QFileInfo(fileName).suffix().toLower().toLatin1();
    QByteArray bytes;
    if (suffix == "png" || suffix.isEmpty()) {
        bytes = encodePng(image);
    } else {
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        QImageWriter writer(&buffer, suffix);
        if (!writer.write(image)) {
            if (error)
                *error = fileName + QStringLiteral(": cannot encode the image (%1)").arg(writer.errorString());
            return false;
        }
    }
    if (bytes.isEmpty()) {
        if (error)
            *error = fileName + QStringLiteral(": cannot encode an empty image");
        return false;
    }
    return writeFileAtomically(fileName, bytes, error);
}

} // namespace callipack::io
