// SPDX-License-Identifier: GPL-3.0-or-later
// SVG export: structure the measuring tools rely on, and a real renderer (rsvg-convert) reading it.
#include "test_projects.h"

#include <callipack/io/drawing.h>
#include <callipack/io/image_io.h>
#include <callipack/io/svg_writer.h>

#include <QFile>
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
    void axisLinesForTheContainer();
    void documentStructure();
    void layersAreOptional();
    void rendersInRsvgConvert();
    void excludedPartIsDrawnSolid();
    void excludedPartIsTheContainerClippedToTheCurves();
    void unwritableCharactersNeverBreakTheXml();
};

void tst_SvgWriter::pathData_data()
{
    QTest::addColumn<QPainterPath>("path");
    QTest::addColumn<QByteArray>("expected");
    QPainterPath square;
    square.addRect(0, 0, 2, 1.5);
    QTest::newRow("closed rectangle") << square << QByteArray("M0 0L2 0 2 1.5 0 1.5Z");
    QPainterPath open(QPointF(1, 2));
    open.lineTo(3.14159, 4);
    QTest::newRow("open polyline stays open, two decimals") << open << QByteArray("M1 2L3.14 4");
    QPainterPath curve(QPointF(0, 0));
    curve.cubicTo(1, 0, 2, 1, 2, 2);
    curve.closeSubpath();
    QTest::newRow("closed cubic") << curve << QByteArray("M0 0C1 0 2 1 2 2Z");
    QPainterPath two;
    two.addRect(0, 0, 1, 1);
    two.moveTo(5, 5);
    two.lineTo(6, -0.0001);
    QTest::newRow("closed then open, no negative zero") << two << QByteArray("M0 0L1 0 1 1 0 1ZM5 5L6 0");
    QPainterPath negative(QPointF(-1.5, 2));
    negative.cubicTo(-2, -3.004, 4.5, -0.25, 1, 1);
    negative.cubicTo(2, 2, 3, 3, -1.5, 2);
    negative.closeSubpath();
    QTest::newRow("minus signs separate, repeated command omitted, closing point dropped")
        << negative << QByteArray("M-1.5 2C-2-3 4.5-0.25 1 1 2 2 3 3-1.5 2Z");
    QTest::newRow("empty") << QPainterPath() << QByteArray();
}

void tst_SvgWriter::pathData()
{
    QFETCH(QPainterPath, path);
    QFETCH(QByteArray, expected);
    QCOMPARE(io::svgPathData(path), expected);
}

void tst_SvgWriter::axisLinesForTheContainer()
{
    // The container's pixel runs (a checkerboard's thousands of squares) as H and V.
    QPainterPath runs;
    runs.addRect(0, 0, 2, 1.5);
    runs.addRect(3, 4, 1, 1);
    runs.moveTo(5, 5);
    runs.lineTo(6, 7); // a slanted line stays a pair
    QCOMPARE(io::svgPathData(runs, true), QByteArray("M0 0H2V1.5H0ZM3 4H4V5H3ZM5 5L6 7"));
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

void tst_SvgWriter::excludedPartIsTheContainerClippedToTheCurves()
{
    // The excluded part refers to the container outline, clipped to the exclusion curves,
    // rather than tracing the container's boundary a second time (issue 18, smaller exports);
    // with the container layer off the outline moves to <defs>. rsvg-convert draws both alike.
    const QString rsvg = QStandardPaths::findExecutable(QStringLiteral("rsvg-convert"));
    QVERIFY2(!rsvg.isEmpty(), "rsvg-convert (librsvg2-bin) must be installed by packaging/debian-packages.txt");
    io::Drawing d = tests::sampleDrawing();
    d.glyphs.clear();
    // A curve crossing the ellipse's right end: inside the container it is ink, outside nothing.
    const QPolygonF curve({QPointF(52, 14), QPointF(70, 14), QPointF(70, 34), QPointF(52, 34)});
    d.exclusionAreas = {curve};
    d.excluded.addRect(52, 14, 8, 20); // what buildDrawing traces; only its emptiness matters here
    for (const bool containerLayer : {true, false}) {
        io::SvgOptions options;
        options.layers.container = containerLayer;
        const QByteArray svg = io::svgDocument(d, options);
        QCOMPARE(svg.count("id=\"container-outline\""), 1);
        QVERIFY(svg.contains("<clipPath id=\"exclusion-curves\""));
        QVERIFY(svg.contains("xlink:href=\"#container-outline\""));
        QCOMPARE(svg.contains("<g id=\"container\""), containerLayer);
        QTemporaryDir dir;
        const QString svgPath = dir.filePath(QStringLiteral("d.svg"));
        const QString pngPath = dir.filePath(QStringLiteral("d.png"));
        QFile f(svgPath);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(svg);
        f.close();
        QProcess p;
        p.start(rsvg, {svgPath, QStringLiteral("-o"), pngPath});
        QVERIFY(p.waitForFinished(30000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        QString error;
        const std::optional<QImage> image = io::readImage(pngPath, &error);
        QVERIFY2(image, qPrintable(error));
        auto grey = [&](int x, int y) { return qGray(image->pixel(x, y)); };
        QVERIFY2(grey(56, 24) < 30, "the container inside the curve is ink");
        QVERIFY2(grey(62, 24) > 250, "outside the container the curve draws nothing");
        QCOMPARE(grey(30, 24) < 250, containerLayer); // the rest of the container: light grey or absent
        QVERIFY(grey(30, 24) > 180);
    }
}

void tst_SvgWriter::unwritableCharactersNeverBreakTheXml()
{
    // Issue 19, item 9: whatever a font name or a plugin hands over, the export is well-formed
    // XML; what XML cannot hold becomes U+FFFD (the readers refuse such text with a message).
    io::Drawing d = tests::sampleDrawing();
    d.glyphs[0].fontFamily = QStringLiteral("x") + QChar(0xDC00) + QStringLiteral("y") + QChar(0x0001) + QChar(0xFFFE)
        + QChar(0x0000) + QStringLiteral("\U0001D49C"); // a lone surrogate, controls, a non-character, then a valid pair
    d.glyphs[1].marks = QString(QChar(0x0007));
    const QByteArray svg = io::svgDocument(d, io::SvgOptions());
    QXmlStreamReader xml(svg);
    QString font, letter;
    while (!xml.atEnd()) {
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.attributes().value(QStringLiteral("class")) == QLatin1String("glyph")) {
            if (xml.attributes().value(QStringLiteral("data-index")) == QLatin1String("0"))
                font = xml.attributes().value(QStringLiteral("data-font")).toString();
            if (xml.attributes().value(QStringLiteral("data-index")) == QLatin1String("1"))
                letter = xml.attributes().value(QStringLiteral("data-letter")).toString();
        }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    const QChar r(QChar::ReplacementCharacter);
    QCOMPARE(font, QStringLiteral("x") + r + QStringLiteral("y") + r + r + r + QStringLiteral("\U0001D49C"));
    QCOMPARE(letter, QStringLiteral("&") + r);
}

QTEST_GUILESS_MAIN(tst_SvgWriter)
#include "tst_svg_writer.moc"
