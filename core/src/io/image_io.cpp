// SPDX-License-Identifier: GPL-3.0-or-later
#include <callipack/io/image_io.h>

#include <QBuffer>
#include <QFile>
#include <QFileInfo>
#include <QImageReader>
#include <QImageWriter>
#include <QLocale>
#include <QSaveFile>
#include <QStorageInfo>
#include <QXmlStreamReader>

#include <algorithm>
#include <memory>
#include <vector>

namespace callipack::io {

namespace {

// Qt refuses to allocate more than this for one decode; our own limits are checked first.
constexpr int allocationLimitMiB = 1100;

bool isGzip(const QByteArray &head)
{
    return head.size() >= 2 && uchar(head[0]) == 0x1f && uchar(head[1]) == 0x8b;
}

/// Whether bytes begin like an XML document or an SVG element (after a BOM and white space).
bool looksLikeXml(const QByteArray &head)
{
    qsizetype i = head.startsWith("\xEF\xBB\xBF") ? 3 : 0;
    while (i < head.size() && (head[i] == ' ' || head[i] == '\t' || head[i] == '\n' || head[i] == '\r'))
        ++i;
    return head.mid(i).startsWith("<");
}

std::optional<QImage> readFrom(QImageReader &reader, const QString &what, QString *error, qint64 bytes)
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
        // Vector formats (SVG) have no pixels of their own: their size is chosen, not stored.
        if (bytes > 0 && reader.format() != "svg" && reader.format() != "svgz"
            && qint64(size.width()) * size.height() > bytes * ImageLimits::maxPixelsPerByte)
            return setError(QStringLiteral("declares %1×%2 pixels in %3 bytes, far more than any picture "
                                           "compresses to (at most %4 pixels a byte): refused as a "
                                           "decompression bomb")
                                .arg(size.width())
                                .arg(size.height())
                                .arg(bytes)
                                .arg(ImageLimits::maxPixelsPerByte));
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
    QFile file(fileName);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error)
            *error = fileName + QStringLiteral(": cannot open (%1)").arg(file.errorString());
        return std::nullopt;
    }
    const QByteArray head = file.peek(1024);
    if (isGzip(head) || looksLikeXml(head)) {
        // Compressed data and drawings are checked whole before any decoder sees them.
        if (info.size() > ImageLimits::maxSvgBytes && !isGzip(head)) {
            if (error)
                *error = fileName + QStringLiteral(": an SVG larger than %1 MB is not read").arg(ImageLimits::maxSvgBytes / (1024 * 1024));
            return std::nullopt;
        }
        return decodeImage(isGzip(head) ? head : file.readAll(), fileName, error);
    }
    QImageReader reader(&file);
    reader.setDecideFormatFromContent(true);
    return readFrom(reader, fileName, error, info.size());
}

std::optional<QImage> decodeImage(const QByteArray &data, const QString &what, QString *error, bool pngOnly)
{
    auto setError = [&](const QString &message) {
        if (error)
            *error = what + QStringLiteral(": ") + message;
        return std::nullopt;
    };
    if (data.isEmpty())
        return setError(QStringLiteral("the image data is empty"));
    if (pngOnly && !data.startsWith("\x89PNG\r\n\x1a\n"))
        return setError(QStringLiteral("not PNG data (a project holds its images as PNG)"));
    if (isGzip(data))
        return setError(QStringLiteral("gzip-compressed data (an .svgz?) is not read: its size is not known "
                                       "before it is inflated; decompress it first"));
    if (looksLikeXml(data.left(1024))) {
        const QString problem = svgProblem(data);
        if (!problem.isEmpty())
            return setError(problem);
    }
    QBuffer buffer;
    buffer.setData(data);
    buffer.open(QIODevice::ReadOnly);
    QImageReader reader(&buffer);
    reader.setDecideFormatFromContent(true);
    return readFrom(reader, what, error, data.size());
}

QString svgProblem(const QByteArray &svg)
{
    if (isGzip(svg))
        return QStringLiteral("gzip-compressed SVG (.svgz) is not read: its size is not known before it is "
                              "inflated; decompress it first");
    if (svg.size() > ImageLimits::maxSvgBytes)
        return QStringLiteral("an SVG larger than %1 MB is not read").arg(ImageLimits::maxSvgBytes / (1024 * 1024));
    auto external = [](QStringView value) {
        const QStringView v = value.trimmed();
        return !v.startsWith(u'#');
    };
    // A CSS url(…) that is not url(#id): in style attributes and <style> elements.
    auto externalUrl = [](QStringView css) -> QString {
        for (qsizetype at = css.indexOf(u"url(", 0, Qt::CaseInsensitive); at >= 0;
             at = css.indexOf(u"url(", at + 4, Qt::CaseInsensitive)) {
            QStringView rest = css.mid(at + 4).trimmed();
            if (rest.startsWith(u'"') || rest.startsWith(u'\''))
                rest = rest.mid(1);
            if (!rest.startsWith(u'#'))
                return rest.left(rest.indexOf(u')') < 0 ? 40 : std::min<qsizetype>(40, rest.indexOf(u')'))).toString();
        }
        return {};
    };
    QXmlStreamReader xml(svg);
    bool inStyle = false;
    while (!xml.atEnd()) {
        switch (xml.readNext()) {
        case QXmlStreamReader::DTD:
            if (xml.text().contains(QLatin1String("<!ENTITY")) || !xml.entityDeclarations().isEmpty())
                return QStringLiteral("the SVG declares entities (<!ENTITY>), which Callipack does not read");
            break;
        case QXmlStreamReader::StartElement: {
            const QStringView name = xml.name();
            if (name == QLatin1String("image") || name == QLatin1String("feImage"))
                return QStringLiteral("the SVG holds an <%1> element (a picture that may come from another "
                                      "file); Callipack reads drawings without pictures in them")
                    .arg(name.toString());
            for (const QXmlStreamAttribute &a : xml.attributes()) {
                if (a.name() == QLatin1String("href") && external(a.value()))
                    return QStringLiteral("the SVG refers to \u201c%1\u201d outside itself (%2); only references "
                                          "within the document (\u201c#id\u201d) are read")
                        .arg(a.value().left(80).toString(), a.qualifiedName().toString());
                if (a.name() == QLatin1String("style") || a.value().contains(QLatin1String("url("), Qt::CaseInsensitive)) {
                    const QString url = externalUrl(a.value());
                    if (!url.isEmpty())
                        return QStringLiteral("the SVG refers to \u201c%1\u201d outside itself (a CSS url()); only "
                                              "url(#id) is read")
                            .arg(url);
                }
            }
            inStyle = name == QLatin1String("style");
            break;
        }
        case QXmlStreamReader::Characters:
            if (inStyle) {
                const QString url = externalUrl(xml.text());
                if (!url.isEmpty())
                    return QStringLiteral("the SVG refers to \u201c%1\u201d outside itself (a CSS url() or "
                                          "@import); only url(#id) is read")
                        .arg(url);
                if (xml.text().contains(QLatin1String("@import"), Qt::CaseInsensitive))
                    return QStringLiteral("the SVG's style sheet imports another (@import), which Callipack does not read");
            }
            break;
        case QXmlStreamReader::EndElement:
            inStyle = false;
            break;
        default:
            break;
        }
    }
    if (xml.hasError())
        return QStringLiteral("not an SVG drawing Qt can read (not well-formed XML, line %1: %2)")
            .arg(xml.lineNumber())
            .arg(xml.errorString());
    return {};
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

QString writeFailure(const QString &fileName, qint64 bytes, const QString &errorString, qint64 freeBefore)
{
    const QFileInfo info(fileName);
    const QStorageInfo storage(info.absolutePath());
    auto size = [](qint64 n) { return QLocale::c().formattedDataSize(n, 1, QLocale::DataSizeTraditionalFormat); };
    const qint64 free = freeBefore >= 0 ? freeBefore : storage.isValid() ? storage.bytesAvailable() : -1;
    if (free >= 0 && free < bytes + 4096)
        return fileName + QStringLiteral(": cannot write: the disk is full (%1 free, %2 needed)")
            .arg(size(free), size(bytes));
    if (storage.isValid() && storage.isReadOnly())
        return fileName + QStringLiteral(": cannot write: %1 is on a read-only file system").arg(info.absolutePath());
    const QFileInfo dir(info.absolutePath());
    if (!dir.exists())
        return fileName + QStringLiteral(": cannot write: the folder %1 does not exist").arg(info.absolutePath());
    if (!dir.isDir())
        return fileName + QStringLiteral(": cannot write: %1 is not a folder").arg(info.absolutePath());
    if (!dir.isWritable())
        return fileName + QStringLiteral(": cannot write: no permission to write in %1").arg(info.absolutePath());
    if (info.exists() && info.isDir())
        return fileName + QStringLiteral(": cannot write: it is a folder");
    return fileName + QStringLiteral(": cannot write (%1)").arg(errorString);
}

bool writeFileAtomically(const QString &fileName, const QByteArray &bytes, QString *error)
{
    OutputBatch batch;
    batch.add(fileName, bytes);
    return batch.commit(error);
}

void OutputBatch::add(const QString &fileName, const QByteArray &bytes)
{
    m_files.append({fileName, bytes});
}

bool OutputBatch::commit(QString *error)
{
    auto setError = [&](const QString &message) {
        if (error)
            *error = message;
        return false;
    };
    for (qsizetype i = 0; i < m_files.size(); ++i)
        for (qsizetype j = 0; j < i; ++j)
            if (QFileInfo(m_files[i].first).absoluteFilePath() == QFileInfo(m_files[j].first).absoluteFilePath())
                return setError(m_files[i].first + QStringLiteral(": given for two outputs; give each its own file"));
    // Every temporary written and flushed first; any failure discards them all (QSaveFile's
    // destructor), so no path changes.
    std::vector<std::unique_ptr<QSaveFile>> files;
    // The space free is taken before anything is written: a failed write's own temporaries
    // would make it look smaller than it is.
    std::vector<qint64> free;
    for (const auto &[name, bytes] : std::as_const(m_files)) {
        const QStorageInfo storage(QFileInfo(name).absolutePath());
        free.push_back(storage.isValid() ? storage.bytesAvailable() : -1);
    }
    for (const auto &[name, bytes] : std::as_const(m_files)) {
        const qint64 freeBefore = free[files.size()];
        auto file = std::make_unique<QSaveFile>(name);
        if (!file->open(QIODevice::WriteOnly))
            return setError(writeFailure(name, bytes.size(), file->errorString(), freeBefore));
        if (file->write(bytes) != bytes.size() || !file->flush())
            return setError(writeFailure(name, bytes.size(), file->errorString(), freeBefore));
        files.push_back(std::move(file));
    }
    for (size_t i = 0; i < files.size(); ++i)
        if (!files[i]->commit())
            return setError(writeFailure(m_files[qsizetype(i)].first, m_files[qsizetype(i)].second.size(),
                                         files[i]->errorString(), free[i]));
    m_files.clear();
    return true;
}

std::optional<QByteArray> encodeImage(const QImage &image, const QString &fileName, QString *error)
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
            return std::nullopt;
        }
    }
    if (bytes.isEmpty()) {
        if (error)
            *error = fileName + QStringLiteral(": cannot encode an empty image");
        return std::nullopt;
    }
    return bytes;
}

bool writeImage(const QImage &image, const QString &fileName, QString *error)
{
    const std::optional<QByteArray> bytes = encodeImage(image, fileName, error);
    return bytes && writeFileAtomically(fileName, *bytes, error);
}

} // namespace callipack::io
