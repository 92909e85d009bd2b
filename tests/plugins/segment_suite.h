// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The suite both segmenter plugins pass (tst_segment_grabcut, tst_segment_lazysnapping): the
// built module through the registry, scored on real photos with real user scribbles
// (tests/data/segmentation), bad input, parameters, determinism and a photo above the working
// size. The test target defines SEGMENTER_ID, the plugin id (a compile definition, so that the
// moc-generated code sees the same inline functions).
#include "segment_test_support.h"

#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/progress.h>
#include <callipack/stages/segmenter.h>

#include <QElapsedTimer>
#include <QtTest>

#ifndef SEGMENTER_ID
#error "define SEGMENTER_ID, the segmenter plugin id, for the test target"
#endif

using callipack::plugins::PluginInfo;
using callipack::plugins::PluginRegistry;
using callipack::stages::SegmentationInput;
using callipack::stages::StageError;

class TestSegmenter : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void meanIoUReachesTheFigures_data();
    void meanIoUReachesTheFigures();
    void refusesBadInput_data();
    void refusesBadInput();
    void refusesBadParameters();
    void isDeterministic();
    void largePhotoIsRefinedAtFullResolution();

private:
    QImage run(const SegmentationInput &input, const QVariantMap &given = {}) const;

    PluginRegistry m_registry;
    callipack::stages::Segmenter *m_segmenter = nullptr;
};

inline void TestSegmenter::initTestCase()
{
    m_registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
    const PluginInfo *info = m_registry.info(QStringLiteral(SEGMENTER_ID));
    QVERIFY2(info, CALLIPACK_BUILT_PLUGIN_DIR);
    QVERIFY2(info->status == PluginInfo::Status::Loaded, qPrintable(info->error));
    m_segmenter = m_registry.segmenter(QStringLiteral(SEGMENTER_ID));
    QVERIFY(m_segmenter);
    QCOMPARE(segmenttest::photoNames().size(), 8);
}

inline QImage TestSegmenter::run(const SegmentationInput &input, const QVariantMap &given) const
{
    QString error;
    const auto resolved = m_registry.info(QStringLiteral(SEGMENTER_ID))->parameters.resolve(given, &error);
    if (!resolved)
        qFatal("parameters refused: %s", qPrintable(error));
    callipack::stages::SimpleProgress progress;
    return m_segmenter->segment(input, *resolved, progress);
}

inline void TestSegmenter::meanIoUReachesTheFigures_data()
{
    QTest::addColumn<bool>("dense");
    QTest::addColumn<double>("floor");
    // The figures: mean IoU ≥ 0.80 with sparse scribbles, ≥ 0.90 with dense ones.
    QTest::newRow("sparse scribbles") << false << 0.80;
    QTest::newRow("dense scribbles") << true << 0.90;
}

inline void TestSegmenter::meanIoUReachesTheFigures()
{
    QFETCH(bool, dense);
    QFETCH(double, floor);
    double sum = 0.0;
    const QStringList names = segmenttest::photoNames();
    for (const QString &name : names) {
        const SegmentationInput input = segmenttest::input(name, dense);
        QElapsedTimer clock;
        clock.start();
        const QImage mask = run(input);
        const qint64 ms = clock.elapsed();
        QCOMPARE(mask.size(), input.photo.size());
        QCOMPARE(mask.format(), QImage::Format_Grayscale8);
        const double iou = segmenttest::iou(mask, segmenttest::truth(name));
        qInfo("%s %s: IoU %.4f, %lld ms", SEGMENTER_ID, qPrintable(name), iou, ms);
        QVERIFY2(iou > 0.5, qPrintable(name));
        sum += iou;
    }
    const double mean = sum / double(names.size());
    qInfo("%s mean IoU %.4f", SEGMENTER_ID, mean);
    QVERIFY2(mean >= floor, qPrintable(QString::number(mean)));
}

inline void TestSegmenter::refusesBadInput_data()
{
    QTest::addColumn<int>("fault");
    QTest::addColumn<QString>("message");
    QTest::newRow("no photo") << 0 << "no photo";
    QTest::newRow("strokes of another size") << 1 << "the foreground strokes are";
    QTest::newRow("no foreground strokes") << 2 << "no foreground strokes";
    QTest::newRow("no background strokes") << 3 << "no background strokes";
    QTest::newRow("one-colour photo") << 4 << "all one colour";
}

inline void TestSegmenter::refusesBadInput()
{
    QFETCH(int, fault);
    QFETCH(QString, message);
    SegmentationInput input = segmenttest::input(QStringLiteral("llama"), false);
    switch (fault) {
    case 0: input.photo = QImage(); break;
    case 1: input.foreground = input.foreground.scaled(10, 10); break;
    case 2: input.foreground.fill(0); break;
    case 3: input.background.fill(0); break;
    case 4: input.photo.fill(QColor(40, 80, 120)); break;
    }
    try {
        run(input);
        QFAIL("no StageError");
    } catch (const StageError &e) {
        QVERIFY2(e.message().contains(message), qPrintable(e.message()));
        QVERIFY2(e.message().startsWith(QStringLiteral(SEGMENTER_ID ": ")), qPrintable(e.message()));
    }
}

inline void TestSegmenter::refusesBadParameters()
{
    callipack::stages::SimpleProgress progress;
    const SegmentationInput input = segmenttest::input(QStringLiteral("llama"), false);
    QVERIFY_THROWS_EXCEPTION(StageError, m_segmenter->segment(input, {{QStringLiteral("workingPixels"), -3}}, progress));
}

inline void TestSegmenter::isDeterministic()
{
    const SegmentationInput input = segmenttest::input(QStringLiteral("sheep"), false);
    QCOMPARE(run(input), run(input));
}

inline void TestSegmenter::largePhotoIsRefinedAtFullResolution()
{
    // Three times the llama (about 1.7 MP), above the working size: the iterations run scaled
    // down, the boundary is refined at full size; the figures must hold.
    SegmentationInput input = segmenttest::input(QStringLiteral("llama"), true);
    const QSize big = input.photo.size() * 3;
    input.photo = input.photo.scaled(big, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    input.foreground = input.foreground.scaled(big);
    input.background = input.background.scaled(big);
    const QImage gt = segmenttest::truth(QStringLiteral("llama")).scaled(big);
    const QImage mask = run(input);
    QCOMPARE(mask.size(), big);
    const double iou = segmenttest::iou(mask, gt);
    qInfo("%s llama ×3: IoU %.4f", SEGMENTER_ID, iou);
    QVERIFY2(iou >= 0.85, qPrintable(QString::number(iou)));
}

