// SPDX-License-Identifier: GPL-3.0-or-later
// A text in columns (issue 14, vertical CJK writing): the subdivider works on the container
// turned a quarter turn, so that its rows are the columns, and what it answers is turned back
// exactly (stages/subdivision_run.cpp).
#include <callipack/stages/subdivision_run.h>

#include <QPainter>
#include <QTest>

using namespace callipack;

namespace {

/// Records what it is given; places letter i at the i-th inside pixel of the first row that has
/// one (left to right), and labels every inside pixel with the letter of its column band.
class RecordingSubdivider : public stages::Subdivider
{
public:
    mutable QImage placementContainer, subdivisionContainer;
    mutable QVector<model::Seed> seedsGiven;
    mutable QVector<QPainterPath> shapesGiven;
    mutable QVector<model::ConstraintCurve> curvesGiven;
    mutable bool rightToLeft = true;

    stages::PlacementResult placeLetters(const stages::PlacementInput &in, const QVariantMap &,
                                         stages::Progress &) const override
    {
        placementContainer = in.container;
        rightToLeft = in.text.rightToLeft;
        stages::PlacementResult r;
        for (int i = 0; i < in.letterShapes.size(); ++i)
            r.seeds.append(model::Seed{QPointF(10.5 + 20 * i, 5.5), 15.0, 1.0});
        r.exclusions.append(QPolygonF({QPointF(1, 1), QPointF(4, 1), QPointF(4, 2)}));
        return r;
    }
    stages::SubdivisionResult subdivide(const stages::SubdivisionInput &in, const QVariantMap &,
                                        stages::Progress &) const override
    {
        subdivisionContainer = in.container;
        seedsGiven = in.seeds;
        shapesGiven = in.letterShapes;
        curvesGiven = in.constraints;
        stages::SubdivisionResult r;
        r.seeds = in.seeds;
        r.labels = QImage(in.container.size(), QImage::Format_Grayscale16);
        r.labels.fill(0);
        const int n = int(in.seeds.size());
        for (int y = 0; y < in.container.height(); ++y)
            for (int x = 0; x < in.container.width(); ++x)
                if (in.container.pixelColor(x, y).value() == 0)
                    reinterpret_cast<quint16 *>(r.labels.scanLine(y))[x] = quint16(1 + x * n / in.container.width());
        for (int i = 0; i < n; ++i) {
            QPainterPath p;
            p.addRect(QRectF(i * in.container.width() / double(n), 0, in.container.width() / double(n), 3));
            r.subregions.append(p);
        }
        return r;
    }
};

/// A 40×24 container, inside everywhere but an L-shaped notch, so that no turn maps it onto itself.
QImage asymmetricContainer()
{
    QImage c(40, 24, QImage::Format_Grayscale8);
    c.fill(0);
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 3; ++x)
            c.setPixel(x, y, 255);
    for (int x = 0; x < 10; ++x)
        c.setPixel(x, 0, 255);
    return c;
}

} // namespace

class tst_TextFlow : public QObject
{
    Q_OBJECT
private slots:
    void rowsAreGivenAsTheyAre();
    void columnsWorkOnTheTurnedContainer();
};

void tst_TextFlow::rowsAreGivenAsTheyAre()
{
    model::ProjectData d;
    d.container = asymmetricContainer();
    d.letters = model::lettersForText(QStringLiteral("ab"));
    RecordingSubdivider s;
    stages::SimpleProgress progress;
    QPainterPath shape;
    shape.addRect(0, -0.7, 0.5, 0.7);
    stages::placeLettersInto(d, {shape, shape}, s, {}, progress);
    QCOMPARE(s.placementContainer, d.container);
    QCOMPARE(d.letters[1].seed.position, QPointF(30.5, 5.5));
}

void tst_TextFlow::columnsWorkOnTheTurnedContainer()
{
    model::ProjectData d;
    d.container = asymmetricContainer();
    d.letters = model::lettersForText(QStringLiteral("\u05D0\u05D1")); // right to left, ignored in columns
    d.textFlow = model::TextFlow::Columns;
    d.constraints.append(model::ConstraintCurve{model::ConstraintCurve::Kind::Exclusion,
                                                QPolygonF({QPointF(20, 10), QPointF(30, 10), QPointF(30, 12)})});
    const int W = d.container.width(), H = d.container.height();
    RecordingSubdivider s;
    stages::SimpleProgress progress;
    QPainterPath shape; // a letter twice as tall as it is wide, in em units
    shape.addRect(0, -1.0, 0.5, 1.0);
    stages::placeLettersInto(d, {shape, shape}, s, {}, progress);

    // The container turned: work(u, v) = container(W − 1 − v, u).
    const QImage &work = s.placementContainer;
    QCOMPARE(work.size(), QSize(H, W));
    for (int v = 0; v < work.height(); ++v)
        for (int u = 0; u < work.width(); ++u)
            QCOMPARE(work.pixelColor(u, v), d.container.pixelColor(W - 1 - v, u));
    QVERIFY(!s.rightToLeft);
    // Seeds come back turned: (u, v) → (W − v, u); the exclusion too, as an automatic curve.
    QCOMPARE(d.letters[0].seed.position, QPointF(W - 5.5, 10.5));
    QCOMPARE(d.letters[1].seed.position, QPointF(W - 5.5, 30.5));
    QCOMPARE(d.letters[0].seed.angle, 15.0);
    QCOMPARE(d.constraints.size(), 2);
    QVERIFY(d.constraints[1].automatic);
    QCOMPARE(d.constraints[1].polygon, QPolygonF({QPointF(W - 1, 1), QPointF(W - 1, 4), QPointF(W - 2, 4)}));

    // Subdivision: seeds, shapes and curves go in turned, regions and labels come back.
    const QVector<model::Seed> before{d.letters[0].seed, d.letters[1].seed};
    stages::subdivideInto(d, {shape, shape}, s, {}, 0, progress);
    QCOMPARE(s.subdivisionContainer, work);
    QCOMPARE(s.seedsGiven[0].position, QPointF(10.5, 5.5));
    // The tall letter lies on its side in the working frame: wide and short.
    const QRectF box = s.shapesGiven[0].boundingRect();
    QCOMPARE(box.width(), 1.0);
    QCOMPARE(box.height(), 0.5);
    QCOMPARE(s.curvesGiven[0].polygon.boundingRect(), QRectF(10, W - 30, 2, 10));
    QCOMPARE(d.letters[0].seed.position, before[0].position);
    // Work subregion 0 is the strip u ∈ [0, H/2), v ∈ [0, 3): the top right of the container.
    QCOMPARE(d.subregions[0].path.boundingRect(), QRectF(W - 3, 0, 3, H / 2.0));
    // Labels turned back: letter 1 + ⌊u·n/H⌋ at work (u, v) is container pixel (W − 1 − v, u):
    // the top half of the container is letter 0's, the bottom half letter 1's, outside is 0.
    const stages::SubdivisionResult again = stages::subdivideInto(d, {shape, shape}, s, {}, 0, progress);
    QCOMPARE(again.labels.size(), d.container.size());
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const int label = reinterpret_cast<const quint16 *>(again.labels.constScanLine(y))[x];
            const int expected = d.container.pixelColor(x, y).value() == 0 ? 1 + y * 2 / H : 0;
            QCOMPARE(label, expected);
        }
}

QTEST_MAIN(tst_TextFlow)
#include "tst_text_flow.moc"
