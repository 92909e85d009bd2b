// SPDX-License-Identifier: GPL-3.0-or-later
// The CLI's small JSON inputs: seeds (one per letter) and constraint curves.
#include <callipack/io/seeds_file.h>

#include <QTest>

using namespace callipack;

class tst_SeedsFile : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void seedsRoundTrip();
    void badSeeds_data();
    void badSeeds();
    void constraints();
    void badConstraints_data();
    void badConstraints();
};

void tst_SeedsFile::seedsRoundTrip()
{
    QString error;
    const auto seeds = io::parseSeeds(R"([{"x": 1.5, "y": 2}, {"x": 3, "y": 4, "angle": -20, "scale": 0.25}])", 2, &error);
    QVERIFY2(seeds, qPrintable(error));
    QCOMPARE(seeds->at(0).position, QPointF(1.5, 2));
    QCOMPARE(seeds->at(0).angle, 0.0);
    QCOMPARE(seeds->at(0).scale, 1.0);
    QCOMPARE(seeds->at(1).angle, -20.0);
    QCOMPARE(seeds->at(1).scale, 0.25);
    const auto again = io::parseSeeds(io::serializeSeeds(*seeds), 2, &error);
    QVERIFY(again && *again == *seeds);
}

void tst_SeedsFile::badSeeds_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("message");
    QTest::newRow("wrong count") << QByteArray(R"([{"x": 1, "y": 2}])") << QStringLiteral("seeds: 1 seeds for 2 letters");
    QTest::newRow("not json") << QByteArray("[{") << QStringLiteral("not valid JSON");
    QTest::newRow("object") << QByteArray(R"({"x": 1})") << QStringLiteral("seeds: expected an array");
    QTest::newRow("missing y") << QByteArray(R"([{"x": 1}, {"x": 1, "y": 1}])") << QStringLiteral("seeds[0].y: missing field");
    QTest::newRow("zero scale") << QByteArray(R"([{"x": 1, "y": 1, "scale": 0}, {"x": 1, "y": 1}])") << QStringLiteral("seeds[0].scale: must be greater than 0");
    QTest::newRow("typo") << QByteArray(R"([{"x": 1, "y": 1, "angel": 3}, {"x": 1, "y": 1}])") << QStringLiteral("seeds[0].angel: unknown field");
}

void tst_SeedsFile::badSeeds()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, message);
    QString error;
    QVERIFY(!io::parseSeeds(json, 2, &error));
    QVERIFY2(error.startsWith(message), qPrintable(error));
}

void tst_SeedsFile::constraints()
{
    QString error;
    const auto curves = io::parseConstraints(
        R"([{"kind": "exclusion", "points": [0, 0, 10, 0, 5, 8]}, {"kind": "forced-cluster", "points": [1, 1, 2, 1, 2, 2, 1, 2]}])", &error);
    QVERIFY2(curves, qPrintable(error));
    QCOMPARE(curves->size(), 2);
    QCOMPARE(curves->at(0).kind, model::ConstraintCurve::Kind::Exclusion);
    QCOMPARE(curves->at(0).polygon, QPolygonF({{0, 0}, {10, 0}, {5, 8}}));
    QCOMPARE(curves->at(1).kind, model::ConstraintCurve::Kind::ForcedCluster);
    QCOMPARE(curves->at(1).polygon.size(), 4);
}

void tst_SeedsFile::badConstraints_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("message");
    QTest::newRow("kind") << QByteArray(R"([{"kind": "island", "points": [0, 0, 1, 0, 1, 1]}])") << QStringLiteral("constraints[0].kind: expected");
    QTest::newRow("two points") << QByteArray(R"([{"kind": "exclusion", "points": [0, 0, 1, 0]}])") << QStringLiteral("constraints[0].points: expected at least 3");
    QTest::newRow("odd count") << QByteArray(R"([{"kind": "exclusion", "points": [0, 0, 1, 0, 1, 1, 2]}])") << QStringLiteral("constraints[0].points: expected at least 3");
    QTest::newRow("string point") << QByteArray(R"([{"kind": "exclusion", "points": [0, 0, 1, "0", 1, 1]}])") << QStringLiteral("constraints[0].points[3]: expected a number");
}

void tst_SeedsFile::badConstraints()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, message);
    QString error;
    QVERIFY(!io::parseConstraints(json, &error));
    QVERIFY2(error.startsWith(message), qPrintable(error));
}

QTEST_GUILESS_MAIN(tst_SeedsFile)
#include "tst_seeds_file.moc"
