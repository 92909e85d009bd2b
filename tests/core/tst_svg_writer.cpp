// SPDX-License-Identifier: GPL-3.0-or-later
// SVG export: structure the measuring tools rely on, and a real renderer (rsvg-convert) reading it.
#include "test_projects.h"

#include <callipack/io/drawing.h>
#include <callipack/io/image_io.h>
#include <callipack/io/svg_writer.h>

#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

using namespace callipack;


class tst_SvgWriter : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void pathData_data();
    void pathData();
    void documentStructure();
    void layersAreOptional();
    void rendersInRsvgConvert();
    void excludedPartIsDrawnSolid();
};

void tst_SvgWriter::pathData_data()
{
    QTest::addColumn<QPainterPath>("path");
    QTest::addColumn<QByteArray>("expected");
    QPainterPath square;
    square.addRect(0, 0, 2, 1.5);
    QTest::newRow("closed rectangle") << square << QByteArray("M 0 0 L 2 0 L 2 1.5 L 0 1.5 L 0 0 Z");
    QPainterPath open(QPointF(1, 2));
    open.lineTo(3.14159, 4);
    QTest::newRow("open polyline stays open") << open << QByteArray("M 1 2 L 3.142 4");
    QPainterPath curve(QPointF(0, 0));
    curve.cubicTo(1, 0, 2, 1, 2, 2);
    curve.closeSubpath();
    QTest::newRow("closed cubic") << curve << QByteArray("M 0 0 C 1 0 2 1 2 2 L 0 0 Z");
    QPainterPath two;
    two.addRect(0, 0, 1, 1);
    two.moveTo(5, 5);
    two.lineTo(6, -0.0001);
    QTest::newRow("closed then open, no negative zero") << two << QByteArray("M 0 0 L 1 0 L 1 1 L 0 1 L 0 0 Z M 5 5 L 6 0");
    QTest::newRow("empty") << QPainterPath() << QByteArray();
}

void tst_SvgWriter::pathData()
{
    QFETCH(QPainterPath, path);
    QFETCH(QByteArray, expected);
    QCOMPARE(io::svgPathData(path), expected);
}

void tst_SvgWriter::documentStructure()
{
    io::SvgOptions options;
    options.layers.subregions = true;
    const QByteArray svg = io::svgDocument(tests::sampleDrawing(), options);
    QXmlStreamReader xml(svg);
    QStringList glyphIds;
    int subregions = 0;
    bool container = false;
    QString viewBox;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement)
            continue;
        const auto a = xml.attributes();
        if (xml.name() == QLatin1String("svg"))
            viewBox = a.value(QLatin1String("viewBox")).toString();
        if (a.value(QLatin1String("class")) == QLatin1String("glyph")) {
            glyphIds << QStringLiteral("%1:%2:%3:%4:%5")
                            .arg(xml.name().toString(), a.value(QLatin1String("data-index")).toString(),
                                 a.value(QLatin1String("data-letter")).toString(),
                                 a.value(QLatin1String("data-glyph")).toString(),
                                 a.value(QLatin1String("data-font")).toString());
            if (xml.name() == QLatin1String("path"))
                QCOMPARE(a.value(QLatin1String("fill-rule")).toString(), QStringLiteral("evenodd"));
        }
        if (a.value(QLatin1String("class")) == QLatin1String("subregion"))
            ++subregions;
        if (a.value(QLatin1String("id")) == QLatin1String("container"))
            container = true;
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(viewBox, QStringLiteral("0 0 64 48"));
    QCOMPARE(glyphIds, QStringList({QStringLiteral("path:0:o:O:DejaVu Serif"),
                                    QStringLiteral("g:1:&:&:A \"quoted\" <font>")}));
    QCOMPARE(subregions, 1);
    QVERIFY(container);
}

void tst_SvgWriter::layersAreOptional()
{
    io::SvgOptions options;
    options.layers = {false, false, true};
    options.background = QColor();
    const QByteArray svg = io::svgDocument(tests::sampleDrawing(), options);
    QVERIFY(!svg.contains("id=\"container\""));
    QVERIFY(!svg.contains("class=\"subregion\""));
    QVERIFY(!svg.contains("id=\"background\""));
    QVERIFY(svg.contains("class=\"glyph\""));
}

void tst_SvgWriter::rendersInRsvgConvert()
{
    const QString rsvg = QStandardPaths::findExecutable(QStringLiteral("rsvg-convert"));
    QVERIFY2(!rsvg.isEmpty(), "rsvg-convert (librsvg2-bin) must be installed by packaging/debian-packages.txt");
    QTemporaryDir dir;
    const QString svgPath = dir.filePath(QStringLiteral("d.svg"));
    const QString pngPath = dir.filePath(QStringLiteral("d.png"));
    QString error;
    QVERIFY2(io::writeSvg(tests::sampleDrawing(), io::SvgOptions(), svgPath, &error), qPrintable(error));
    QProcess p;
    p.start(rsvg, {svgPath, QStringLiteral("-o"), pngPath});
    QVERIFY(p.waitForFinished(30000));
    QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    const std::optional<QImage> image = io::readImage(pngPath, &error);
    QVERIFY2(image, qPrintable(error));
    QCOMPARE(image->size(), QSize(64, 48));
    auto grey = [&](int x, int y) { return qGray(image->pixel(x, y)); };
    QVERIFY(grey(11, 20) < 60);                 // ring ink
    QVERIFY(grey(20, 20) > 180);                // the ring's hole shows the container (light grey)
    QVERIFY(grey(20, 20) < 250);                // … which is not the white background
    QVERIFY(grey(1, 1) > 250);                  // background outside the container
    QVERIFY(grey(40, 24) < 60);                 // the stroked glyph
    QVERIFY(grey(44, 24) > 180);                // between its strokes
}

void tst_SvgWriter::excludedPartIsDrawnSolid()
{
    // Fig. 6: the container inside an exclusion curve takes no letter and is drawn as ink.
    io::Drawing d = tests::sampleDrawing();
    d.excluded.addRect(50, 30, 8, 8);
    QByteArray svg = io::svgDocument(d, io::SvgOptions());
    QVERIFY(svg.contains("class=\"excluded\""));
    QVERIFY(svg.indexOf("id=\"excluded\"") < svg.indexOf("id=\"glyphs\""));
    io::SvgOptions noGlyphs;
    noGlyphs.layers.glyphs = false;
    QVERIFY(!io::svgDocument(d, noGlyphs).contains("class=\"excluded\""));
}

QTEST_GUILESS_MAIN(tst_SvgWriter)
#include "tst_svg_writer.moc"
