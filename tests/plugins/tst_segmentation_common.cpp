// SPDX-License-Identifier: GPL-3.0-or-later
// segment-common (plugins/common/segmentation), what both segmenters share, tested directly:
// the parts of a mask kept by its strokes (row runs and a union–find since issue 16) against
// OpenCV's connected components, the min cut (a compressed sparse row graph) against every
// labelling of small graphs, and the full-resolution images that must not be copied.
#include "segmentation_common.h"

#include <opencv2/imgproc.hpp>

#include <QtTest>

#include <random>

using namespace callipack;
using namespace callipack::segment;

namespace {

/// What keepStrokedComponents did before issue 16, with OpenCV's connected components: the
/// reference its run-based version must match pixel for pixel.
void referenceKeepStroked(cv::Mat &mask, const cv::Mat &foreground, const cv::Mat &background, double maxHoleArea)
{
    cv::Mat labels;
    const int n = cv::connectedComponents(mask, labels, 8, CV_32S);
    std::vector<bool> keep(size_t(n), false);
    for (int y = 0; y < mask.rows; ++y)
        for (int x = 0; x < mask.cols; ++x)
            if (foreground.at<uchar>(y, x) && labels.at<int>(y, x) > 0)
                keep[size_t(labels.at<int>(y, x))] = true;
    for (int y = 0; y < mask.rows; ++y)
        for (int x = 0; x < mask.cols; ++x) {
            const int l = labels.at<int>(y, x);
            mask.at<uchar>(y, x) = (l > 0 && keep[size_t(l)]) ? 255 : 0;
        }
    cv::Mat holes = mask == 0;
    cv::Mat stats, centroids;
    const int h = cv::connectedComponentsWithStats(holes, labels, stats, centroids, 4, CV_32S);
    std::vector<bool> fill(size_t(h), false);
    for (int i = 1; i < h; ++i) {
        const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
        const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), hh = stats.at<int>(i, cv::CC_STAT_HEIGHT);
        const bool border = x == 0 || y == 0 || x + w == mask.cols || y + hh == mask.rows;
        fill[size_t(i)] = !border && stats.at<int>(i, cv::CC_STAT_AREA) <= maxHoleArea;
    }
    for (int y = 0; y < mask.rows; ++y)
        for (int x = 0; x < mask.cols; ++x)
            if (labels.at<int>(y, x) > 0 && background.at<uchar>(y, x))
                fill[size_t(labels.at<int>(y, x))] = false;
    for (int y = 0; y < mask.rows; ++y)
        for (int x = 0; x < mask.cols; ++x)
            if (labels.at<int>(y, x) > 0 && fill[size_t(labels.at<int>(y, x))])
                mask.at<uchar>(y, x) = 255;
}

/// A random 0/255 mask: blobs (discs) and single-pixel noise at the given density.
cv::Mat randomMask(std::mt19937 &rng, cv::Size size, int discs, double noise)
{
    cv::Mat m(size, CV_8UC1, cv::Scalar(0));
    std::uniform_int_distribution<int> px(0, size.width - 1), py(0, size.height - 1), pr(1, 12);
    for (int i = 0; i < discs; ++i)
        cv::circle(m, {px(rng), py(rng)}, pr(rng), cv::Scalar(255), cv::FILLED);
    std::bernoulli_distribution flip(noise);
    for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x)
            if (flip(rng))
                m.at<uchar>(y, x) = uchar(255 - m.at<uchar>(y, x));
    return m;
}

cv::Mat sparseStrokes(std::mt19937 &rng, cv::Size size, int count)
{
    cv::Mat s(size, CV_8UC1, cv::Scalar(0));
    std::uniform_int_distribution<int> px(0, size.width - 1), py(0, size.height - 1);
    for (int i = 0; i < count; ++i)
        s.at<uchar>(py(rng), px(rng)) = 255;
    return s;
}

/// A photo of one colour but one pixel, with empty Grayscale8 stroke images, all `size`.
stages::SegmentationInput blankInput(QSize size)
{
    stages::SegmentationInput input;
    input.photo = QImage(size, QImage::Format_RGB32);
    input.photo.fill(qRgb(20, 30, 40));
    input.photo.setPixel(1, 1, qRgb(200, 0, 0));
    input.foreground = QImage(size, QImage::Format_Grayscale8);
    input.foreground.fill(0);
    input.background = input.foreground.copy();
    return input;
}

int differing(const cv::Mat &a, const cv::Mat &b)
{
    return cv::countNonZero(a != b);
}

} // namespace

class TestSegmentationCommon : public QObject
{
    Q_OBJECT
private slots:
    void keepStrokedMatchesConnectedComponents();
    void keepStrokedConnectivity();
    void minCutFindsTheLeastCut();
    void minCutHonoursHardTerminals();
    void strokesAreViewedNotCopied();
    void overlappingStrokesAreUnmarkedOnCopies();
    void upscaledMaskIsTheResult();
};

void TestSegmentationCommon::keepStrokedMatchesConnectedComponents()
{
    std::mt19937 rng(20261225);
    int checked = 0;
    for (int round = 0; round < 60; ++round) {
        const cv::Size size(17 + int(rng() % 150), 11 + int(rng() % 120));
        const double noise = (round % 4) * 0.08; // from clean blobs to salt and pepper
        const cv::Mat mask = randomMask(rng, size, 4 + round % 20, noise);
        const cv::Mat fg = sparseStrokes(rng, size, 1 + round % 7);
        const cv::Mat bg = sparseStrokes(rng, size, round % 5);
        const double maxHole = double(round % 6) * 6.0;
        cv::Mat ours = mask.clone(), reference = mask.clone();
        keepStrokedComponents(ours, fg, bg, maxHole);
        referenceKeepStroked(reference, fg, bg, maxHole);
        QVERIFY2(differing(ours, reference) == 0,
                 qPrintable(QStringLiteral("round %1 (%2×%3): %4 pixels differ")
                                .arg(round).arg(size.width).arg(size.height).arg(differing(ours, reference))));
        checked += cv::countNonZero(mask != ours) > 0 ? 1 : 0;
    }
    QVERIFY2(checked > 40, "most rounds must remove a part or fill a hole, or the comparison proves little");
}

void TestSegmentationCommon::keepStrokedConnectivity()
{
    // Two squares touching at a corner are one object (8-connected): stroking one keeps both.
    cv::Mat mask(20, 20, CV_8UC1, cv::Scalar(0));
    mask(cv::Rect(2, 2, 5, 5)).setTo(255);
    mask(cv::Rect(7, 7, 5, 5)).setTo(255);
    cv::Mat fg(mask.size(), CV_8UC1, cv::Scalar(0)), bg = fg.clone();
    fg.at<uchar>(3, 3) = 255;
    cv::Mat kept = mask.clone();
    keepStrokedComponents(kept, fg, bg, 0.0);
    QCOMPARE(cv::countNonZero(kept), 50);
    // A ring's hole touching its inside only diagonally (4-connected holes): a 1-pixel hole
    // is filled when small, kept when a background stroke marks it or it touches the border.
    cv::Mat ring(9, 9, CV_8UC1, cv::Scalar(0));
    ring(cv::Rect(2, 2, 5, 5)).setTo(255);
    ring.at<uchar>(4, 4) = 0;
    cv::Mat fg2(ring.size(), CV_8UC1, cv::Scalar(0)), bg2 = fg2.clone();
    fg2.at<uchar>(2, 2) = 255;
    cv::Mat filled = ring.clone();
    keepStrokedComponents(filled, fg2, bg2, 1.0);
    QCOMPARE(filled.at<uchar>(4, 4), uchar(255));
    bg2.at<uchar>(4, 4) = 255;
    cv::Mat open = ring.clone();
    keepStrokedComponents(open, fg2, bg2, 1.0);
    QCOMPARE(open.at<uchar>(4, 4), uchar(0));
    cv::Mat unstroked = ring.clone();
    keepStrokedComponents(unstroked, bg2, bg2, 1.0); // no foreground on the ring: it goes
    QCOMPARE(cv::countNonZero(unstroked), 0);
}

void TestSegmentationCommon::minCutFindsTheLeastCut()
{
    // Random graphs of up to 10 nodes: the cut the solver returns costs what the cheapest of
    // all 2^n labellings costs.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> weight(0.0, 1.0);
    for (int round = 0; round < 80; ++round) {
        const int n = 2 + round % 9;
        std::vector<double> toSource(static_cast<size_t>(n)), toSink(static_cast<size_t>(n));
        struct E {
            int a, b;
            double w;
        };
        std::vector<E> edges;
        MinCut cut(n);
        for (int i = 0; i < n; ++i) {
            toSource[size_t(i)] = weight(rng) < 0.3 ? 0.0 : weight(rng);
            toSink[size_t(i)] = weight(rng) < 0.3 ? 0.0 : weight(rng);
            cut.addTerminal(i, toSource[size_t(i)], toSink[size_t(i)]);
        }
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b)
                if (weight(rng) < 0.5) {
                    edges.push_back({a, b, weight(rng)});
                    cut.addEdge(a, b, edges.back().w);
                }
        // Labelled object (source side): its sink link is cut; background: its source link.
        auto cost = [&](const std::vector<bool> &object) {
            double c = 0.0;
            for (int i = 0; i < n; ++i)
                c += object[size_t(i)] ? toSink[size_t(i)] : toSource[size_t(i)];
            for (const E &e : edges)
                if (object[size_t(e.a)] != object[size_t(e.b)])
                    c += e.w;
            return c;
        };
        double best = 1e300;
        for (int bits = 0; bits < (1 << n); ++bits) {
            std::vector<bool> labelling(static_cast<size_t>(n));
            for (int i = 0; i < n; ++i)
                labelling[size_t(i)] = (bits >> i) & 1;
            best = std::min(best, cost(labelling));
        }
        const std::vector<bool> found = cut.solve();
        QCOMPARE(int(found.size()), n);
        QVERIFY2(std::abs(cost(found) - best) < 1e-9,
                 qPrintable(QStringLiteral("round %1: cut %2, least %3").arg(round).arg(cost(found)).arg(best)));
    }
}

void TestSegmentationCommon::minCutHonoursHardTerminals()
{
    // A chain 0 – 1 – 2 – 3, its ends fixed: the cut falls on the cheapest link.
    MinCut cut(4);
    cut.addTerminal(0, HardCapacity, 0.0);
    cut.addTerminal(3, 0.0, HardCapacity);
    cut.addEdge(0, 1, 5.0);
    cut.addEdge(1, 2, 0.5);
    cut.addEdge(2, 3, 5.0);
    cut.addEdge(2, 2, 9.0); // a loop is ignored
    const std::vector<bool> object = cut.solve();
    QCOMPARE(object, std::vector<bool>({true, true, false, false}));
}

void TestSegmentationCommon::strokesAreViewedNotCopied()
{
    // Grayscale8 0/255 strokes (what the command line and the editor pass) are used in place: a
    // 24-megapixel photo's two stroke images would otherwise be copied (48 MB, issue 16).
    stages::SegmentationInput input = blankInput(QSize(64, 48));
    input.foreground.scanLine(10)[10] = 255;
    input.background.scanLine(40)[60] = 255;
    const SegmentationImages images = checkedImages(input, QStringLiteral("test"));
    QCOMPARE(static_cast<const void *>(images.foreground.data), static_cast<const void *>(input.foreground.constBits()));
    QCOMPARE(static_cast<const void *>(images.background.data), static_cast<const void *>(input.background.constBits()));
    QCOMPARE(static_cast<const void *>(images.photo.data), static_cast<const void *>(input.photo.constBits()));
    QCOMPARE(cv::countNonZero(images.foreground), 1);
    // Other values (a grey stroke image holding 1s) are converted: any non-zero is marked, 255.
    input.foreground.scanLine(11)[10] = 1;
    const SegmentationImages converted = checkedImages(input, QStringLiteral("test"));
    QVERIFY(static_cast<const void *>(converted.foreground.data) != static_cast<const void *>(input.foreground.constBits()));
    QCOMPARE(int(converted.foreground.at<uchar>(11, 10)), 255);
    QCOMPARE(cv::countNonZero(converted.foreground), 2);
}

void TestSegmentationCommon::overlappingStrokesAreUnmarkedOnCopies()
{
    stages::SegmentationInput input = blankInput(QSize(32, 32));
    for (int x = 0; x < 8; ++x) {
        input.foreground.scanLine(4)[x] = 255;
        input.background.scanLine(4)[x + 4] = 255; // x 4..7 marked both ways
    }
    const QImage fgBefore = input.foreground.copy(), bgBefore = input.background.copy();
    const SegmentationImages images = checkedImages(input, QStringLiteral("test"));
    QCOMPARE(cv::countNonZero(images.foreground), 4);
    QCOMPARE(cv::countNonZero(images.background), 4);
    QCOMPARE(int(images.foreground.at<uchar>(4, 5)), 0);
    QCOMPARE(int(images.background.at<uchar>(4, 5)), 0);
    QCOMPARE(input.foreground, fgBefore); // the caller's strokes are untouched
    QCOMPARE(input.background, bgBefore);
}

void TestSegmentationCommon::upscaledMaskIsTheResult()
{
    cv::Mat small(10, 10, CV_8UC1, cv::Scalar(0));
    small(cv::Rect(3, 3, 4, 4)).setTo(255);
    QImage storage;
    const cv::Mat up = upscaledMask(small, cv::Size(40, 30), storage);
    QCOMPARE(storage.size(), QSize(40, 30));
    QCOMPARE(storage.format(), QImage::Format_Grayscale8);
    QCOMPARE(static_cast<const void *>(up.data), static_cast<const void *>(storage.constBits()));
    cv::Mat reference;
    cv::resize(small, reference, cv::Size(40, 30), 0, 0, cv::INTER_LINEAR);
    reference = reference >= 128;
    QCOMPARE(differing(up, reference), 0);
    const QImage out = toQImage(up, storage);
    QCOMPARE(out.constBits(), storage.constBits()); // no copy
    // A mask that is not a view of the storage is copied, non-zero as 255.
    const cv::Mat other = up.clone();
    const QImage copied = toQImage(other / 255, storage);
    QVERIFY(copied.constBits() != storage.constBits());
    QCOMPARE(copied, out);
}

QTEST_GUILESS_MAIN(TestSegmentationCommon)
#include "tst_segmentation_common.moc"
