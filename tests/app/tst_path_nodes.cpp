// SPDX-License-Identifier: GPL-3.0-or-later
// The node edits of the Edit Nodes tool: inserting a node keeps the shape, deleting joins the
// two segments, smooth/corner toggles the handles; refused where they do not apply.
#include "tools/path_nodes.h"

#include <QImage>
#include <QPainter>
#include <QTest>

using namespace callipack::app;

namespace {

QPainterPath square()
{
    QPainterPath p;
    p.moveTo(10, 10);
    p.lineTo(90, 10);
    p.lineTo(90, 90);
    p.lineTo(10, 90);
    p.lineTo(10, 10);
    return p;
}

QPainterPath circle()
{
    QPainterPath p;
    p.addEllipse(QPointF(50, 50), 40, 30);
    return p;
}

QImage raster(const QPainterPath &path)
{
    QImage image(100, 100, QImage::Format_Grayscale8);
    image.fill(255);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillPath(path, Qt::black);
    return image;
}

// Pixels that differ by more than `level` grey levels.
int differing(const QImage &a, const QImage &b, int level = 8)
{
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            n += std::abs(qGray(a.pixel(x, y)) - qGray(b.pixel(x, y))) > level;
    return n;
}

int onCurveCount(const QPainterPath &path)
{
    int n = 0;
    for (int i = 0; i < path.elementCount(); ++i)
        n += isOnCurveNode(path, i);
    return n;
}

} // namespace

class TestPathNodes : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void insertKeepsTheShape_data();
    void insertKeepsTheShape();
    void insertOffTheOutlineIsRefused();
    void deleteJoinsSegments();
    void deleteRefusedOnATriangle();
    void deleteTheStartOfAClosedPath();
    void toggleSmoothAndBack();
};

void TestPathNodes::insertKeepsTheShape_data()
{
    QTest::addColumn<QPainterPath>("path");
    QTest::addColumn<QPointF>("at");
    QTest::newRow("line") << square() << QPointF(50, 10.5);
    QTest::newRow("cubic") << circle() << QPointF(90, 50.0 + 1.0);
    QTest::newRow("cubic, at 60°") << circle() << QPointF(70.0, 24.4);
}

void TestPathNodes::insertKeepsTheShape()
{
    QFETCH(QPainterPath, path);
    QFETCH(QPointF, at);
    const std::optional<NodeEdit> edit = insertNode(path, at, 2.0);
    QVERIFY(edit);
    QCOMPARE(onCurveCount(edit->path), onCurveCount(path) + 1);
    QVERIFY(isOnCurveNode(edit->path, edit->element));
    const QPointF node(edit->path.elementAt(edit->element).x, edit->path.elementAt(edit->element).y);
    QVERIFY2(QLineF(node, at).length() <= 2.0, "the node is not where the click was");
    // The same shape: the rasteriser flattens each cubic on its own, so edge pixels may differ by
    // a few grey levels; a changed shape changes whole pixels.
    QCOMPARE(differing(raster(edit->path), raster(path), 96), 0);
    QCOMPARE(edit->path.fillRule(), path.fillRule());
}

void TestPathNodes::insertOffTheOutlineIsRefused()
{
    QVERIFY(!insertNode(square(), QPointF(50, 50), 2.0));
    QVERIFY(!insertNode(circle(), QPointF(50, 50), 2.0));
    QVERIFY(!insertNode(QPainterPath(), QPointF(0, 0), 2.0));
}

void TestPathNodes::deleteJoinsSegments()
{
    // A fifth node on the top edge, then deleted: the square again.
    const std::optional<NodeEdit> inserted = insertNode(square(), QPointF(50, 10), 1.0);
    QVERIFY(inserted);
    const std::optional<NodeEdit> removed = deleteNode(inserted->path, inserted->element);
    QVERIFY(removed);
    QCOMPARE(onCurveCount(removed->path), onCurveCount(square()));
    QCOMPARE(differing(raster(removed->path), raster(square())), 0);
    // A corner of the square: a triangle remains.
    const std::optional<NodeEdit> corner = deleteNode(square(), 2); // (90, 90)
    QVERIFY(corner);
    QVERIFY(!corner->path.contains(QPointF(85, 80)));
    QVERIFY(corner->path.contains(QPointF(60, 20)));
    // Not a node: a control point of a cubic.
    const QPainterPath c = circle();
    int control = -1;
    for (int i = 0; i < c.elementCount() && control < 0; ++i)
        if (c.elementAt(i).type == QPainterPath::CurveToElement)
            control = i;
    QVERIFY(control > 0);
    QVERIFY(!deleteNode(c, control));
}

void TestPathNodes::deleteRefusedOnATriangle()
{
    QPainterPath t;
    t.moveTo(0, 0);
    t.lineTo(10, 0);
    t.lineTo(0, 10);
    t.lineTo(0, 0);
    QVERIFY(!deleteNode(t, 1));
    QVERIFY(!deleteNode(t, 0));
}

void TestPathNodes::deleteTheStartOfAClosedPath()
{
    const std::optional<NodeEdit> edit = deleteNode(square(), 0); // (10, 10), also the last point
    QVERIFY(edit);
    const QPainterPath &p = edit->path;
    QCOMPARE(p.elementAt(0).type, QPainterPath::MoveToElement);
    const QPointF first(p.elementAt(0).x, p.elementAt(0).y);
    const QPointF last(p.elementAt(p.elementCount() - 1).x, p.elementAt(p.elementCount() - 1).y);
    QCOMPARE(first, last); // still closed
    QCOMPARE(onCurveCount(p), onCurveCount(square()) - 1);
    QVERIFY(!p.contains(QPointF(15, 20))); // the corner at (10, 10) is cut off
    QVERIFY(p.contains(QPointF(80, 80)));
}

void TestPathNodes::toggleSmoothAndBack()
{
    const QPainterPath sq = square();
    QVERIFY(!isSmoothNode(sq, 1));
    const std::optional<NodeEdit> smooth = toggleSmooth(sq, 1); // (90, 10)
    QVERIFY(smooth);
    QVERIFY(isSmoothNode(smooth->path, smooth->element));
    const QPointF node(smooth->path.elementAt(smooth->element).x, smooth->path.elementAt(smooth->element).y);
    QCOMPARE(node, QPointF(90, 10)); // the node stays; its corner is rounded off
    QVERIFY(!smooth->path.contains(QPointF(89.5, 10.5)) || differing(raster(smooth->path), raster(sq)) > 0);
    const std::optional<NodeEdit> corner = toggleSmooth(smooth->path, smooth->element);
    QVERIFY(corner);
    QVERIFY(!isSmoothNode(corner->path, corner->element));
    // An ellipse's nodes are smooth already: the toggle makes a corner.
    const QPainterPath c = circle();
    int node0 = -1;
    for (int i = 1; i < c.elementCount() && node0 < 0; ++i)
        if (isOnCurveNode(c, i) && i + 1 < c.elementCount())
            node0 = i;
    QVERIFY(isSmoothNode(c, node0));
    const std::optional<NodeEdit> cusp = toggleSmooth(c, node0);
    QVERIFY(cusp);
    QVERIFY(!isSmoothNode(cusp->path, cusp->element));
    QVERIFY(!toggleSmooth(c, 1)); // a control point
}

QTEST_APPLESS_MAIN(TestPathNodes)
#include "tst_path_nodes.moc"
