// SPDX-License-Identifier: GPL-3.0-or-later
// Image files in, with clear errors for bad ones; containers from any image, either polarity.
#include <callipack/io/container_image.h>
#include <callipack/io/image_io.h>

#include <QBuffer>
#include <QFile>
#include <QPainter>
#include <QTemporaryDir>
#include <QTest>

using namespace callipack;

namespace {

quint32 crc32Of(const QByteArray &bytes)
{
    // PNG's CRC-32 (ISO 3309), bit by bit: small data, no table needed.
    quint32 crc = 0xffffffffu;
    for (char c : bytes) {
        crc ^= quint8(c);
        for (int k = 0; k < 8; ++k)
            crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xffffffffu;
}

QByteArray pngBytes(const QImage &image)
{
    return io::encodePng(image);
}

// A PNG whose IHDR claims a size, with a correct CRC, and no real pixel data.
QByteArray pngClaiming(quint32 w, quint32 h)
{
    QByteArray ihdr("IHDR");
    auto be32 = [](QByteArray &b, quint32 v) {
        b.append(char(v >> 24)).append(char(v >> 16)).append(char(v >> 8)).append(char(v));
    };
    be32(ihdr, w);
    be32(ihdr, h);
    ihdr.append(char(8)).append(char(0)).append(char(0)).append(char(0)).append(char(0));
    QByteArray out("\x89PNG\r\n\x1a\n", 8);
    be32(out, 13);
    out += ihdr;
    be32(out, crc32Of(ihdr));
    // One tiny IDAT so a reader finds the image data start, then IEND: the header is all a
    // careful reader needs to refuse the file.
    const QByteArray idat = QByteArray("IDAT") + QByteArray("\x78\x9c\x03\x00\x00\x00\x00\x01", 8);
    be32(out, 8);
    out += idat;
    be32(out, crc32Of(idat));
    be32(out, 0);
    out += "IEND";
    be32(out, crc32Of("IEND"));
    return out;
}

QString writeFile(const QTemporaryDir &dir, const QString &name, const QByteArray &bytes)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(bytes);
    return path;
}

QImage shape(bool whiteOnBlack, bool touchBorder)
{
    QImage img(40, 30, QImage::Format_RGB32);
    img.fill(whiteOnBlack ? Qt::black : Qt::white);
    QPainter p(&img);
    p.setPen(Qt::NoPen);
    p.setBrush(whiteOnBlack ? Qt::white : Qt::black);
    p.drawRect(touchBorder ? QRect(0, 5, 25, 20) : QRect(10, 5, 15, 20));
    return img;
}

} // namespace

class tst_ImageIo : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void badFilesGiveClearErrors_data();
    void badFilesGiveClearErrors();
    void onePixelImageIsRead();
    void svgWithinItselfIsRead();
    void projectImagesArePngOnly();
    void pngEncodingIsDeterministic();
    void writeImageIsAtomic();
    void containerPolarity_data();
    void containerPolarity();
    void emptyContainerIsAnError();
    void wholeFrameContainerIsValid();
};

void tst_ImageIo::badFilesGiveClearErrors_data()
{
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("message");
    QImage img(20, 20, QImage::Format_RGB32);
    img.fill(Qt::red);
    const QByteArray png = pngBytes(img);
    QTest::newRow("zero bytes") << QByteArray() << QStringLiteral("the file is empty");
    QTest::newRow("text file") << QByteArray("hello, I am not an image\n") << QStringLiteral("not an image Callipack can read");
    QTest::newRow("truncated png") << png.left(png.size() / 2) << QStringLiteral("cannot decode the image");
    QTest::newRow("claims 40000x40000") << pngClaiming(40000, 40000) << QStringLiteral("40000×40000 pixels is too large");
    QTest::newRow("claims 20000x100") << pngClaiming(20000, 100) << QStringLiteral("20000×100 pixels is too large");
    // Issue 19, items 2 and 3: decompression bombs, compressed data, SVG that reaches outside.
    {
        // A 35-byte GIF declaring 16000 × 4000 pixels (took 40 s and 2.4 GB through pack).
        QByteArray gif("GIF89a");
        auto le16 = [](QByteArray &b, int v) { b.append(char(v & 0xff)).append(char(v >> 8)); };
        le16(gif, 16000);
        le16(gif, 4000);
        gif.append("\x80\x00\x00\x00\x00\x00\xff\xff\xff", 9);
        gif.append(',');
        le16(gif, 0);
        le16(gif, 0);
        le16(gif, 16000);
        le16(gif, 4000);
        gif.append("\x00\x02\x02\x44\x01\x00;", 7);
        QTest::newRow("GIF bomb") << gif << QStringLiteral("declares 16000×4000 pixels in 35 bytes");
    }
    QTest::newRow("gzip data") << QByteArray("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03", 10) << QStringLiteral("gzip-compressed data");
    const QByteArray head("<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"40\" height=\"30\">");
    QTest::newRow("SVG image of a local file") << head + "<image xlink:href=\"/etc/hostname\" width=\"40\" height=\"30\"/></svg>"
                                               << QStringLiteral("holds an <image> element");
    QTest::newRow("SVG use of another file") << head + "<use xlink:href=\"file:///tmp/other.svg#x\"/></svg>"
                                             << QStringLiteral("refers to \u201cfile:///tmp/other.svg#x\u201d outside itself (xlink:href)");
    QTest::newRow("SVG 2 href") << head + "<use href=\"other.svg#x\"/></svg>" << QStringLiteral("refers to \u201cother.svg#x\u201d outside itself");
    QTest::newRow("SVG CSS url") << head + "<rect width=\"9\" height=\"9\" style=\"fill:url(file:///etc/x)\"/></svg>"
                                 << QStringLiteral("(a CSS url())");
    QTest::newRow("SVG style sheet import") << head + "<style>@import 'http://example.invalid/a.css';</style></svg>"
                                            << QStringLiteral("imports another (@import)");
    QTest::newRow("SVG entities") << QByteArray("<?xml version=\"1.0\"?><!DOCTYPE svg [<!ENTITY a \"aaaaaaaaaa\">]>") + head + "<title>&a;</title></svg>"
                                  << QStringLiteral("declares entities");
    QTest::newRow("SVG not well-formed") << head + "<rect></svg>" << QStringLiteral("not well-formed XML");
}

void tst_ImageIo::badFilesGiveClearErrors()
{
    QFETCH(QByteArray, bytes);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("input.png"), bytes);
    QString error;
    QVERIFY(!io::readImage(path, &error));
    QVERIFY2(error.startsWith(path + QStringLiteral(": ")), qPrintable(error));
    QVERIFY2(error.contains(message), qPrintable(error));
    QVERIFY(!error.contains(QLatin1Char('\n')));

    QVERIFY(!io::decodeImage(bytes, QStringLiteral("field"), &error));
    QVERIFY2(error.startsWith(QStringLiteral("field: ")), qPrintable(error));
}

void tst_ImageIo::onePixelImageIsRead()
{
    QTemporaryDir dir;
    QImage img(1, 1, QImage::Format_RGB32);
    img.fill(Qt::blue);
    QString error;
    const std::optional<QImage> read = io::readImage(writeFile(dir, QStringLiteral("one.png"), pngBytes(img)), &error);
    QVERIFY2(read, qPrintable(error));
    QCOMPARE(read->size(), QSize(1, 1));
    QCOMPARE(QColor(read->pixel(0, 0)), QColor(Qt::blue));
    QVERIFY(!io::readImage(dir.filePath(QStringLiteral("missing.png")), &error));
    QVERIFY(error.endsWith(QStringLiteral("no such file")));
}

void tst_ImageIo::svgWithinItselfIsRead()
{
    // References to the document's own elements are fine, and a flat PNG of a real size is no bomb.
    const QByteArray svg("<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"40\" height=\"30\">"
                         "<defs><linearGradient id=\"g\"><stop offset=\"0\" stop-color=\"#000\"/></linearGradient>"
                         "<rect id=\"r\" width=\"20\" height=\"20\"/></defs>"
                         "<use xlink:href=\"#r\" fill=\"url(#g)\"/><use href=\" #r\" x=\"20\"/></svg>");
    QCOMPARE(io::svgProblem(svg), QString());
    QString error;
    const std::optional<QImage> image = io::decodeImage(svg, QStringLiteral("drawing"), &error);
    QVERIFY2(image, qPrintable(error));
    QCOMPARE(image->size(), QSize(40, 30));
    QImage white(4000, 3000, QImage::Format_Grayscale8);
    white.fill(255);
    QVERIFY2(io::decodeImage(io::encodePng(white), QStringLiteral("white"), &error), qPrintable(error));
}

void tst_ImageIo::projectImagesArePngOnly()
{
    // A project says its images are PNG; an SVG (or anything else) there is refused.
    QImage img(20, 20, QImage::Format_RGB32);
    img.fill(Qt::red);
    QString error;
    QVERIFY2(io::decodeImage(io::encodePng(img), QStringLiteral("photo"), &error, true), qPrintable(error));
    QByteArray jpeg;
    QBuffer buffer(&jpeg);
    buffer.open(QIODevice::WriteOnly);
    img.save(&buffer, "JPEG");
    QVERIFY(io::decodeImage(jpeg, QStringLiteral("photo"), &error)); // as a file, fine
    QVERIFY(!io::decodeImage(jpeg, QStringLiteral("photo"), &error, true));
    QCOMPARE(error, QStringLiteral("photo: not PNG data (a project holds its images as PNG)"));
    QVERIFY(!io::decodeImage("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"4\" height=\"4\"/>", QStringLiteral("photo"), &error, true));
}

void tst_ImageIo::pngEncodingIsDeterministic()
{
    QImage a(30, 20, QImage::Format_RGB32);
    a.fill(Qt::yellow);
    QImage b = a.copy();
    b.setText(QStringLiteral("Software"), QStringLiteral("something"));
    b.setDotsPerMeterX(9999);
    QCOMPARE(pngBytes(a), pngBytes(b));
}

void tst_ImageIo::writeImageIsAtomic()
{
    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("out.png"), QByteArray("previous"));
    QString error;
    QVERIFY(!io::writeImage(QImage(), path, &error));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), QByteArray("previous"));
}

void tst_ImageIo::containerPolarity_data()
{
    QTest::addColumn<QImage>("image");
    QTest::addColumn<QString>("mode");
    QTest::newRow("black on white, auto") << shape(false, false) << QStringLiteral("auto");
    QTest::newRow("white on black, auto") << shape(true, false) << QStringLiteral("auto");
    QTest::newRow("white on black touching border, auto") << shape(true, true) << QStringLiteral("auto");
    QTest::newRow("black on white, dark") << shape(false, false) << QStringLiteral("dark");
    QTest::newRow("white on black, light") << shape(true, true) << QStringLiteral("light");
    QImage alpha(40, 30, QImage::Format_ARGB32);
    alpha.fill(Qt::transparent);
    QPainter p(&alpha);
    p.fillRect(QRect(10, 5, 15, 20), QColor(255, 255, 255)); // white but opaque: alpha decides
    p.end();
    QTest::newRow("opaque on transparent, auto") << alpha << QStringLiteral("auto");
    QTest::newRow("opaque on transparent, alpha") << alpha << QStringLiteral("alpha");
}

void tst_ImageIo::containerPolarity()
{
    QFETCH(QImage, image);
    QFETCH(QString, mode);
    QString error;
    const std::optional<QImage> c = io::containerFromImage(image, *io::insideModeFromString(mode), &error);
    QVERIFY2(c, qPrintable(error));
    QCOMPARE(c->format(), QImage::Format_Grayscale8);
    QCOMPARE(c->size(), image.size());
    QCOMPARE(int(c->pixelColor(15, 15).red()), 0);  // inside the shape
    QCOMPARE(int(c->pixelColor(35, 2).red()), 255); // background
    const bool touches = QColor(image.pixel(0, 15)) == QColor(image.pixel(15, 15));
    const qint64 expected = touches ? 25 * 20 : 15 * 20;
    QCOMPARE(io::insidePixelCount(*c), expected);
}

void tst_ImageIo::emptyContainerIsAnError()
{
    QImage white(20, 20, QImage::Format_RGB32);
    white.fill(Qt::white);
    QString error;
    QVERIFY(!io::containerFromImage(white, io::InsideMode::Dark, &error));
    QVERIFY(error.contains(QStringLiteral("empty")));
    QImage clear(20, 20, QImage::Format_ARGB32);
    clear.fill(Qt::transparent);
    QVERIFY(!io::containerFromImage(clear, io::InsideMode::Automatic, &error));
}

void tst_ImageIo::wholeFrameContainerIsValid()
{
    QImage black(20, 20, QImage::Format_RGB32);
    black.fill(Qt::black);
    QString error;
    const std::optional<QImage> c = io::containerFromImage(black, io::InsideMode::Dark, &error);
    QVERIFY2(c, qPrintable(error));
    QCOMPARE(io::insidePixelCount(*c), qint64(400));
    // Automatic (the editor's New from Container Image, drops): dark everywhere is the whole
    // frame too, not a light shape that is not there.
    const std::optional<QImage> automatic = io::containerFromImage(black, io::InsideMode::Automatic, &error);
    QVERIFY2(automatic, qPrintable(error));
    QCOMPARE(io::insidePixelCount(*automatic), qint64(400));
}

QTEST_GUILESS_MAIN(tst_ImageIo)
#include "tst_image_io.moc"
