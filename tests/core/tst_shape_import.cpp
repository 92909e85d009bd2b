// SPDX-License-Identifier: GPL-3.0-or-later
// SVG drawings as shape letters (§5's musical symbols): traced from what they ink, scaled to a
// glyph's em square; bad files refused with a message. Shape letters in project files.
#include <callipack/io/project_file.h>
#include <callipack/io/shape_import.h>
#include <callipack/model/project.h>

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace callipack;

namespace {
const QString kShapes = QStringLiteral(CALLIPACK_SOURCE_DIR "/tests/data/shapes/");
}

class TestShapeImport : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void noteIsTracedToTheEmSquare();
    void drawingOnAWhitePageUsesItsDarkInk();
    void badFilesAreRefused_data();
    void badFilesAreRefused();
    void tooLargeAFileIsRefused();
    void shapeLettersRoundTripThroughProjectFiles();
    void malformedShapeLettersNameTheField_data();
    void malformedShapeLettersNameTheField();
};

void TestShapeImport::noteIsTracedToTheEmSquare()
{
    QString error;
    const std::optional<QPainterPath> shape = io::shapeFromSvg(kShapes + QStringLiteral("note.svg"), &error);
    QVERIFY2(shape, qPrintable(error));
    const QRectF box = shape->boundingRect();
    QCOMPARE(qRound(box.height() * 1000), 700); // 0.7 em high
    QVERIFY(std::abs(box.bottom()) < 1e-6);     // base on y = 0, y down
    QVERIFY(std::abs(box.left()) < 1e-6);
    // The drawing is 100 × 160: the shape keeps its proportions (the ink spans ~80 × 150).
    QVERIFY2(box.width() / box.height() > 0.45 && box.width() / box.height() < 0.65,
             qPrintable(QString::number(box.width() / box.height())));
    QCOMPARE(shape->fillRule(), Qt::OddEvenFill);
    // The note head (lower left) and the stem are inside; the empty upper left is not.
    const auto at = [&box](double fx, double fy) { return QPointF(box.left() + fx * box.width(), box.top() + fy * box.height()); };
    QVERIFY(shape->contains(at(0.25, 0.88)));
    QVERIFY(shape->contains(at(0.58, 0.4)));
    QVERIFY(!shape->contains(at(0.15, 0.2)));
}

void TestShapeImport::drawingOnAWhitePageUsesItsDarkInk()
{
    QString error;
    const std::optional<QPainterPath> shape = io::shapeFromSvg(kShapes + QStringLiteral("star-on-white.svg"), &error);
    QVERIFY2(shape, qPrintable(error));
    const QRectF box = shape->boundingRect();
    // The star, not the page: its centre is inked, the page's corners are not.
    QVERIFY(shape->contains(box.center()));
    QVERIFY(!shape->contains(box.topLeft() + QPointF(0.02, 0.02)));
    QVERIFY(box.width() / box.height() > 0.95 && box.width() / box.height() < 1.15);
}

void TestShapeImport::badFilesAreRefused_data()
{
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("message");
    QTest::newRow("zero bytes") << QByteArray() << QStringLiteral("not an SVG");
    QTest::newRow("not XML") << QByteArray("\x89PNG\r\n\x1a\n garbage") << QStringLiteral("not an SVG");
    QTest::newRow("truncated") << QByteArray("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\"><rect")
                               << QStringLiteral("not an SVG");
    QTest::newRow("inks nothing")
        << QByteArray("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\"></svg>")
        << QStringLiteral("inks nothing");
    QTest::newRow("a speck") << QByteArray("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1000 1000\"><rect x=\"500\" y=\"500\" width=\"0.1\" height=\"0.1\"/></svg>")
                             << QStringLiteral("nothing");
    // Issue 19, items 2 and 3: a picture of a local file, a reference to another file, gzip.
    QTest::newRow("image of a local file")
        << QByteArray("<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" viewBox=\"0 0 10 10\">"
                      "<image xlink:href=\"/usr/share/pixmaps/debian-logo.png\" width=\"10\" height=\"10\"/></svg>")
        << QStringLiteral("holds an <image> element");
    QTest::newRow("use of another file")
        << QByteArray("<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" viewBox=\"0 0 10 10\">"
                      "<use xlink:href=\"shapes.svg#star\"/></svg>")
        << QStringLiteral("outside itself");
    QTest::newRow("gzip (svgz)") << qCompress(QByteArray("<svg/>")).prepend("\x1f\x8b\x08\x00", 4) << QStringLiteral("gzip-compressed SVG");
}

void TestShapeImport::badFilesAreRefused()
{
    QFETCH(QByteArray, bytes);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("bad.svg"));
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(bytes);
    out.close();
    QString error;
    QVERIFY(!io::shapeFromSvg(file, &error));
    QVERIFY2(error.contains(message), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("bad.svg")), qPrintable(error));
    QVERIFY(!io::shapeFromSvg(dir.filePath(QStringLiteral("missing.svg")), &error));
    QVERIFY2(error.contains(QStringLiteral("no such file")), qPrintable(error));
}

void TestShapeImport::tooLargeAFileIsRefused()
{
    QString error;
    QByteArray big = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\"><!-- ";
    big.append(QByteArray(int(io::kMaxShapeFileSize), 'x'));
    big.append(" --><rect width=\"5\" height=\"5\"/></svg>");
    QVERIFY(!io::shapeFromSvgData(big, QStringLiteral("big.svg"), &error));
    QVERIFY2(error.contains(QStringLiteral("larger than")), qPrintable(error));
}

void TestShapeImport::shapeLettersRoundTripThroughProjectFiles()
{
    QString error;
    const std::optional<QPainterPath> shape = io::shapeFromSvg(kShapes + QStringLiteral("note.svg"), &error);
    QVERIFY(shape);
    model::ProjectData data;
    data.letters = model::lettersForText(QStringLiteral("ab"));
    model::Letter note;
    note.character = model::kShapeCharacter;
    note.shape = *shape;
    note.shapeName = QStringLiteral("note");
    note.seed.position = QPointF(300, 120);
    data.letters.insert(1, note);
    const QByteArray bytes = io::serializeProject(data);
    const std::optional<model::ProjectData> back = io::parseProject(bytes, &error);
    QVERIFY2(back, qPrintable(error));
    QCOMPARE(back->letters.size(), 3);
    QVERIFY(back->letters[1].isShape());
    QCOMPARE(back->letters[1].shapeName, QStringLiteral("note"));
    QCOMPARE(back->letters[1].shape.elementCount(), shape->elementCount());
    QCOMPARE(io::serializeProject(*back), bytes); // byte for byte
    QCOMPARE(back->text(), QStringLiteral("a\uFFFCb"));
    QCOMPARE(model::letterText(back->letters[1]), QStringLiteral("note"));
}

void TestShapeImport::malformedShapeLettersNameTheField_data()
{
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("field");
    QTest::newRow("shape on a character") << QStringLiteral("\"character\": \"\uFFFC\"") << QStringLiteral("\"character\": \"x\"")
                                          << QStringLiteral("letters[0].character");
    QTest::newRow("U+FFFC without a shape") << QStringLiteral("\"shape\":") << QStringLiteral("\"shapeX\":")
                                            << QStringLiteral("letters[0].shape");
    QTest::newRow("shape of the wrong type") << QStringLiteral("\"shape\": {") << QStringLiteral("\"shape\": 3, \"unused\": {")
                                             << QStringLiteral("letters[0].shape");
}

void TestShapeImport::malformedShapeLettersNameTheField()
{
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, field);
    model::ProjectData data;
    model::Letter note;
    note.character = model::kShapeCharacter;
    note.shape.addEllipse(QPointF(0.3, -0.35), 0.3, 0.35);
    note.shape.setFillRule(Qt::OddEvenFill);
    note.shapeName = QStringLiteral("dot");
    data.letters.append(note);
    QString json = QString::fromUtf8(io::serializeProject(data));
    QVERIFY2(json.contains(from), qPrintable(json.left(600)));
    json.replace(from, to);
    QString error;
    QVERIFY(!io::parseProject(json.toUtf8(), &error));
    QVERIFY2(error.contains(field), qPrintable(error));
}

QTEST_MAIN(TestShapeImport)
#include "tst_shape_import.moc"
