// SPDX-License-Identifier: GPL-3.0-or-later
// Every export format draws the same picture: PDF through pdftoppm, PostScript and EPS through
// Ghostscript and PNG agree with the SVG through rsvg-convert.
#include "test_projects.h"

#include <callipack/io/export.h>
#include <callipack/io/image_io.h>

#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace callipack;

namespace {

bool run(const QString &program, const QStringList &args, QString *error)
{
    const QString exe = QStandardPaths::findExecutable(program);
    if (exe.isEmpty()) {
        *error = program + QStringLiteral(" is not installed (packaging/debian-packages.txt installs it)");
        return false;
    }
    QProcess p;
    p.start(exe, args);
    if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        *error = program + QStringLiteral(" failed: ") + QString::fromLocal8Bit(p.readAllStandardError());
        return false;
    }
    return true;
}

// The drawing as a real third-party renderer shows it, at the container's size, 8-bit grey.
std::optional<QImage> renderWithTool(const QString &format, const QString &file, const QSize &size, QString *error)
{
    const QString png = file + QStringLiteral(".png");
    const QString w = QString::number(size.width());
    const QString h = QString::number(size.height());
    bool ok = false;
    if (format == QLatin1String("svg"))
        ok = run(QStringLiteral("rsvg-convert"), {QStringLiteral("-w"), w, QStringLiteral("-h"), h, QStringLiteral("-b"), QStringLiteral("white"), QStringLiteral("-o"), png, file}, error);
    else if (format == QLatin1String("pdf"))
        ok = run(QStringLiteral("pdftoppm"), {QStringLiteral("-png"), QStringLiteral("-singlefile"), QStringLiteral("-scale-to-x"), w, QStringLiteral("-scale-to-y"), h, file, file}, error);
    else if (format == QLatin1String("ps") || format == QLatin1String("eps"))
        ok = run(QStringLiteral("gs"), {QStringLiteral("-q"), QStringLiteral("-dSAFER"), QStringLiteral("-dBATCH"), QStringLiteral("-dNOPAUSE"),
                                         QStringLiteral("-sDEVICE=pnggray"), QStringLiteral("-dGraphicsAlphaBits=4"),
                                         format == QLatin1String("eps") ? QStringLiteral("-dEPSCrop") : QStringLiteral("-dFIXEDMEDIA"),
                                         QStringLiteral("-g%1x%2").arg(w, h), QStringLiteral("-sOutputFile=") + png, file}, error);
    else {
        QFile::copy(file, png);
        ok = true;
    }
    if (!ok)
        return std::nullopt;
    std::optional<QImage> image = io::readImage(png, error);
    if (!image)
        return std::nullopt;
    QImage flat(image->size(), QImage::Format_RGB32);
    flat.fill(Qt::white);
    QPainter p(&flat);
    p.drawImage(0, 0, *image);
    p.end();
    return flat.convertToFormat(QImage::Format_Grayscale8);
}

// Fraction of pixels whose ink (darker than mid-grey) has no counterpart within one pixel in the
// other image: renderers antialias edges differently, a different drawing differs by more.
double inkDifference(const QImage &a, const QImage &b)
{
    if (a.size() != b.size())
        return 1.0;
    auto ink = [](const QImage &img, int x, int y) { return img.constScanLine(y)[x] < 128; };
    auto inkNear = [&](const QImage &img, int x, int y, bool value) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int xx = x + dx, yy = y + dy;
                if (xx >= 0 && yy >= 0 && xx < img.width() && yy < img.height() && ink(img, xx, yy) == value)
                    return true;
            }
        return false;
    };
    qint64 differ = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const bool ia = ink(a, x, y);
            if (ia != ink(b, x, y) && !(inkNear(b, x, y, ia) && inkNear(a, x, y, !ia)))
                ++differ;
        }
    return double(differ) / (qint64(a.width()) * a.height());
}

double inkFraction(const QImage &a)
{
    qint64 ink = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            ink += a.constScanLine(y)[x] < 128;
    return double(ink) / (qint64(a.width()) * a.height());
}

} // namespace

class tst_Export : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void formatsAgreeWithSvg_data();
    void formatsAgreeWithSvg();
    void pdfPageIsTheContainerFrame();
    void postScriptHeaders();
    void pngScaleAndTransparency();
    void unknownFormatAndUnwritablePath();
};

void tst_Export::formatsAgreeWithSvg_data()
{
    QTest::addColumn<QString>("format");
    QTest::newRow("pdf") << QStringLiteral("pdf");
    QTest::newRow("ps") << QStringLiteral("ps");
    QTest::newRow("eps") << QStringLiteral("eps");
    QTest::newRow("png") << QStringLiteral("png");
}

void tst_Export::formatsAgreeWithSvg()
{
    QFETCH(QString, format);
    QTemporaryDir dir;
    const io::Drawing drawing = tests::sampleDrawing();
    io::ExportOptions options;
    QString error;
    const QString svg = dir.filePath(QStringLiteral("d.svg"));
    const QString other = dir.filePath(QStringLiteral("d.") + format);
    QVERIFY2(io::exportDrawing(drawing, svg, options, &error), qPrintable(error));
    QVERIFY2(io::exportDrawing(drawing, other, options, &error), qPrintable(error));
    const std::optional<QImage> reference = renderWithTool(QStringLiteral("svg"), svg, drawing.size, &error);
    QVERIFY2(reference, qPrintable(error));
    const std::optional<QImage> image = renderWithTool(format, other, drawing.size, &error);
    QVERIFY2(image, qPrintable(error));
    QVERIFY2(inkFraction(*reference) > 0.1, "the reference drawing has ink");
    const double difference = inkDifference(*reference, *image);
    QVERIFY2(difference < 0.002, qPrintable(QStringLiteral("%1 differs from the SVG on %2 % of pixels").arg(format).arg(100 * difference)));
}

void tst_Export::pdfPageIsTheContainerFrame()
{
    const QByteArray pdf = io::pdfDocument(tests::sampleDrawing(), io::ExportOptions());
    QVERIFY(pdf.startsWith("%PDF-"));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.pdf"));
    QString error;
    QVERIFY(io::writeFileAtomically(path, pdf, &error));
    QProcess info;
    info.start(QStringLiteral("pdfinfo"), {path});
    QVERIFY(info.waitForFinished(30000));
    const QByteArray text = info.readAllStandardOutput();
    QVERIFY2(QRegularExpression(QStringLiteral("Page size: +64 x 48 pts")).match(QString::fromLatin1(text)).hasMatch(), text.constData());
    QVERIFY(QRegularExpression(QStringLiteral("Pages: +1\\n")).match(QString::fromLatin1(text)).hasMatch());
    // Vector output: the glyph is a path, not an embedded image.
    QVERIFY(!QRegularExpression(QStringLiteral("/Subtype\\s*/Image")).match(QString::fromLatin1(pdf)).hasMatch());
}

void tst_Export::postScriptHeaders()
{
    const QByteArray eps = io::postScriptDocument(tests::sampleDrawing(), io::ExportOptions(), true);
    QVERIFY(eps.startsWith("%!PS-Adobe-3.0 EPSF-3.0\n"));
    QVERIFY(eps.contains("%%BoundingBox: 0 0 64 48\n"));
    QVERIFY(!eps.contains("showpage"));
    QVERIFY(eps.contains("eofill")); // the ring's hole under the odd-even rule
    const QByteArray ps = io::postScriptDocument(tests::sampleDrawing(), io::ExportOptions(), false);
    QVERIFY(ps.contains("/PageSize [64 48]"));
    QVERIFY(ps.contains("showpage"));
}

void tst_Export::pngScaleAndTransparency()
{
    io::ExportOptions options;
    options.scale = 2.5;
    options.background = QColor();
    QString error;
    const std::optional<QImage> image = io::rasterImage(tests::sampleDrawing(), options, &error);
    QVERIFY2(image, qPrintable(error));
    QCOMPARE(image->size(), QSize(160, 120));
    QCOMPARE(qAlpha(image->pixel(0, 0)), 0);
    QVERIFY(qAlpha(image->pixel(int(11 * 2.5), int(20 * 2.5))) > 200);
    options.scale = 1000;
    QVERIFY(!io::rasterImage(tests::sampleDrawing(), options, &error));
    QVERIFY(error.contains(QStringLiteral("too large")));
}

void tst_Export::unknownFormatAndUnwritablePath()
{
    QString error;
    QVERIFY(!io::exportDrawing(tests::sampleDrawing(), QStringLiteral("/tmp/x.tiff"), io::ExportOptions(), &error));
    QVERIFY(error.contains(QStringLiteral("unknown export format")));
    QVERIFY(!io::exportDrawing(tests::sampleDrawing(), QStringLiteral("/nonexistent-dir/x.svg"), io::ExportOptions(), &error));
    QVERIFY(error.startsWith(QStringLiteral("/nonexistent-dir/x.svg: cannot write")));
}

QTEST_GUILESS_MAIN(tst_Export)
#include "tst_export.moc"
