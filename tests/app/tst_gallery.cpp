// SPDX-License-Identifier: GPL-3.0-or-later
// The gallery (examples/figures/, docs/gallery.md) cannot rot: its script rebuilds every figure
// with the real callipack-cli into a temporary folder, and each result is checked — every letter
// drawn and whole, no ink outside the container or on another glyph, what the figure
// demonstrates present in the project (brightness container with interior detail, shape letters,
// the patched typefaces and styles), the SVG read by rsvg-convert — and compared with the
// picture committed beside its inputs, so a gallery left behind by a change of the stages fails
// here until it is rebuilt.
#include <callipack/io/project_file.h>
#include <callipack/model/project.h>

#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace callipack;

namespace {

const QString kFigures = QStringLiteral(CALLIPACK_FIGURES);

QImage glyphMask(const QSize &size, const QPainterPath &path)
{
    QImage image(size, QImage::Format_Grayscale8);
    image.fill(0);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing, false);
    p.fillPath(path, Qt::white);
    return image;
}

/// Fraction of pixels where two RGB pictures of one size differ by more than 64 in a channel.
double differingFraction(const QImage &a, const QImage &b)
{
    const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
    qint64 differing = 0;
    for (int r = 0; r < x.height(); ++r) {
        const QRgb *p = reinterpret_cast<const QRgb *>(x.constScanLine(r));
        const QRgb *q = reinterpret_cast<const QRgb *>(y.constScanLine(r));
        for (int c = 0; c < x.width(); ++c)
            differing += std::abs(qRed(p[c]) - qRed(q[c])) > 64 || std::abs(qGreen(p[c]) - qGreen(q[c])) > 64
                      || std::abs(qBlue(p[c]) - qBlue(q[c])) > 64;
    }
    return double(differing) / double(qMax<qint64>(1, qint64(x.width()) * x.height()));
}

} // namespace

class TestGallery : public QObject
{
    Q_OBJECT
    QTemporaryDir m_out;

private slots:
    void initTestCase()
    {
        QVERIFY(m_out.isValid());
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("CALLIPACK_PLUGIN_PATH"), QString());
        env.insert(QStringLiteral("XDG_DATA_HOME"), QStringLiteral("/nonexistent-callipack-test"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral("sh"), {kFigures + QStringLiteral("/rebuild.sh"), QStringLiteral("--cli"),
                                       QStringLiteral(CALLIPACK_CLI), QStringLiteral("--out"), m_out.path()});
        QVERIFY(p.waitForFinished(240000));
        QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, p.readAllStandardError().constData());
    }

    void figure_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("letters");
        QTest::addColumn<bool>("brightness");
        QTest::addColumn<int>("shapes");
        QTest::newRow("1") << QStringLiteral("fig01-elephant") << 8 << false << 0;
        QTest::newRow("10") << QStringLiteral("fig10-typefaces") << 8 << false << 0;
        QTest::newRow("11") << QStringLiteral("fig11-mona-lisa") << 8 << true << 0;
        QTest::newRow("12") << QStringLiteral("fig12-freedom-slavery") << 14 << true << 0;
        QTest::newRow("13") << QStringLiteral("fig13-successful") << 10 << false << 0;
        QTest::newRow("14a") << QStringLiteral("fig14a-seal-bird") << 3 << false << 3;
        QTest::newRow("14b") << QStringLiteral("fig14b-muse") << 6 << false << 2;
        QTest::newRow("15") << QStringLiteral("fig15-da-vinci-code") << 11 << true << 0;
        QTest::newRow("16a") << QStringLiteral("fig16a-graceful") << 8 << false << 0;
        QTest::newRow("16b") << QStringLiteral("fig16b-like-a-bird") << 9 << false << 0;
        QTest::newRow("17a") << QStringLiteral("fig17a-gi-2007") << 6 << false << 0;
        QTest::newRow("17b") << QStringLiteral("fig17b-laugh-cry") << 8 << false << 0;
    }

    void figure()
    {
        QFETCH(QString, name);
        QFETCH(int, letters);
        QFETCH(bool, brightness);
        QFETCH(int, shapes);
        const QString dir = m_out.path() + QLatin1Char('/') + name;
        QString error;
        const std::optional<model::ProjectData> data = io::loadProject(dir + QStringLiteral("/figure.callipack"), &error);
        QVERIFY2(data, qPrintable(error));
        QCOMPARE(data->letters.size(), letters);
        QCOMPARE(data->glyphs.size(), letters); // every letter matched and drawn

        // No ink outside the container, none on another glyph (pixels, without antialiasing;
        // a pixel's worth of edge allowed per glyph).
        const QImage &container = data->container;
        QImage cover(container.size(), QImage::Format_Grayscale8);
        cover.fill(0);
        qint64 outside = 0, overlap = 0, ink = 0;
        for (const model::WarpedGlyph &g : data->glyphs) {
            const QImage m = glyphMask(container.size(), g.outline);
            for (int y = 0; y < m.height(); ++y) {
                const uchar *gm = m.constScanLine(y);
                const uchar *cm = container.constScanLine(y);
                uchar *cv = cover.scanLine(y);
                for (int x = 0; x < m.width(); ++x) {
                    if (!gm[x])
                        continue;
                    ++ink;
                    outside += cm[x] >= 128;
                    overlap += cv[x] != 0;
                    cv[x] = 255;
                }
            }
        }
        QVERIFY(ink > 0);
        QVERIFY2(double(outside) / double(ink) < 0.01, qPrintable(QStringLiteral("%1 of %2 ink pixels outside").arg(outside).arg(ink)));
        QVERIFY2(double(overlap) / double(ink) < 0.01, qPrintable(QStringLiteral("%1 of %2 ink pixels overlap").arg(overlap).arg(ink)));

        // The report: nothing unmatched, every glyph with its letter's pieces and holes.
        QFile reportFile(dir + QStringLiteral("/report.json"));
        QVERIFY(reportFile.open(QIODevice::ReadOnly));
        const QJsonObject report = QJsonDocument::fromJson(reportFile.readAll()).object();
        QVERIFY(report.value(QStringLiteral("unmatched")).toArray().isEmpty());
        const QJsonArray rows = report.value(QStringLiteral("glyphs")).toArray();
        QCOMPARE(rows.size(), letters);
        for (const QJsonValue &row : rows)
            QVERIFY2(row.toObject().value(QStringLiteral("whole")).toBool(),
                     qPrintable(QStringLiteral("glyph %1 is torn").arg(row.toObject().value(QStringLiteral("index")).toInt())));

        // What the figure shows.
        if (brightness) {
            QCOMPARE(data->containerSettings.mode, model::ContainerMode::Brightness);
            QVERIFY(!data->sourceImage.isNull());
            // Interior detail: part of the object is not container (eyes, a face, shading).
            qint64 object = 0, notInk = 0;
            for (int y = 0; y < container.height(); ++y)
                for (int x = 0; x < container.width(); ++x)
                    if (data->objectMask.constScanLine(y)[x] >= 128) {
                        ++object;
                        notInk += container.constScanLine(y)[x] >= 128;
                    }
            QVERIFY2(notInk > object / 20, qPrintable(QStringLiteral("%1 of %2").arg(notInk).arg(object)));
        }
        int shapeLetters = 0;
        for (const model::Letter &l : data->letters)
            shapeLetters += l.isShape();
        QCOMPARE(shapeLetters, shapes);
        if (name == QLatin1String("fig10-typefaces")) {
            const QStringList faces{QStringLiteral("URW Bookman:bold"), QStringLiteral("Bitstream Vera Sans:bold"),
                                    QStringLiteral("Nimbus Mono PS:bold"), QStringLiteral("DejaVu Serif:bold")};
            for (const model::WarpedGlyph &g : data->glyphs) {
                QCOMPARE(g.chosen.fontFamily, faces[g.letter % 4]);
                QCOMPARE(g.chosen.glyph, g.letter < 4 ? U'a' : U'A');
            }
            // Every candidate's fit is reported for the table of docs/gallery.md.
            QCOMPARE(rows.first().toObject().value(QStringLiteral("alternatives")).toArray().size(), 8);
        }
        if (name == QLatin1String("fig12-freedom-slavery")) // the patch: O and M rough
            for (int i = 0; i < data->letters.size(); ++i)
                QCOMPARE(data->letters[i].style.styleId,
                         i == 5 || i == 6 ? QStringLiteral("style-rough") : QStringLiteral("style-solid"));

        // The SVG as a real renderer reads it, and the picture the gallery shows.
        const QString rsvg = QStandardPaths::findExecutable(QStringLiteral("rsvg-convert"));
        if (rsvg.isEmpty())
            QSKIP("rsvg-convert is not installed (packaging/bootstrap.sh installs it)");
        QProcess p;
        p.start(rsvg, {dir + QStringLiteral("/figure.svg"), QStringLiteral("-o"), dir + QStringLiteral("/readback.png")});
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitCode(), 0);
        const QImage readBack(dir + QStringLiteral("/readback.png"));
        const QImage rebuilt(dir + QStringLiteral("/figure.png"));
        QCOMPARE(readBack.size(), container.size());
        QCOMPARE(rebuilt.size(), container.size());
        QVERIFY2(differingFraction(readBack, rebuilt) < 0.02, "the SVG and the PNG export disagree");
        const QImage committed(kFigures + QLatin1Char('/') + name + QStringLiteral("/figure.png"));
        QVERIFY2(!committed.isNull(), "no committed picture: run examples/figures/rebuild.sh");
        QCOMPARE(committed.size(), rebuilt.size());
        const double stale = differingFraction(committed, rebuilt);
        QVERIFY2(stale < 0.02, qPrintable(QStringLiteral("the committed picture differs from a rebuild in %1 % of its pixels: "
                                                         "run examples/figures/rebuild.sh and look at it")
                                              .arg(stale * 100.0, 0, 'f', 1)));
    }
};

QTEST_GUILESS_MAIN(TestGallery)
#include "tst_gallery.moc"
