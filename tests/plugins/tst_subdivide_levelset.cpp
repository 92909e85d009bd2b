// SPDX-License-Identifier: GPL-3.0-or-later
// subdivide-levelset's subdivide() (Xu & Kaplan 2007, §3.2) as the application uses it: the built
// module, found and loaded by the registry, on a synthetic ellipse and on real MPEG-7
// silhouettes copied into tests/data/silhouettes.
#include "raster.h"
#include "region_paths.h"
#include "working_grid.h"

#include <support/container_test_support.h>
#include <support/plugin_test_support.h>

#include <callipack/geometry/glyph_provider.h>
#include <callipack/io/container_image.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/stage_error.h>
#include <callipack/stages/subdivider.h>

#include <QFile>
#include <QPainter>
#include <QRegularExpression>
#include <QtTest>

#include <opencv2/imgproc.hpp>

#include <random>

#include <cmath>
#include <numeric>

using callipack::model::ConstraintCurve;
using callipack::model::Seed;
using callipack::plugins::PluginInfo;
using callipack::plugins::PluginRegistry;
using callipack::stages::SubdivisionInput;
using callipack::stages::SubdivisionResult;
namespace sub = callipack::subdivide;

using callipack::testing::coefficientOfVariation;
using callipack::testing::ellipseContainer;
using callipack::testing::polygonContainer;
using callipack::testing::silhouetteContainer;

namespace {

const QString kPluginId = QStringLiteral("subdivide-levelset");
// Letters without dots or separate pieces, so each outline rasterises to one piece.
const char32_t kLetters[] = U"ABCDEFGHKLMNOPRSTUVWXYZ";




QImage namedContainer(const QString &name)
{
    if (name == QLatin1String("ellipse"))
        return ellipseContainer(QSize(420, 320), QRectF(10, 10, 400, 300));
    if (name == QLatin1String("heart"))
        return silhouetteContainer(QStringLiteral("Heart-1.png"), 1.25);
    if (name == QLatin1String("teddy"))
        return silhouetteContainer(QStringLiteral("teddy-1.png"), 1.6);
    if (name == QLatin1String("key"))
        return silhouetteContainer(QStringLiteral("key-1.png"), 1.25);
    if (name == QLatin1String("beetle"))
        return silhouetteContainer(QStringLiteral("beetle-1.png"), 1.0);
    qFatal("unknown container %s", qPrintable(name));
}

QPainterPath glyph(char32_t c)
{
    static callipack::geometry::GlyphProvider provider;
    QString error;
    const auto outline = provider.outline(QStringLiteral("DejaVu Serif"), c, &error);
    if (!outline)
        qFatal("%s", qPrintable(error));
    return outline->path;
}

QVector<QPainterPath> letters(int n)
{
    QVector<QPainterPath> shapes;
    for (int i = 0; i < n; ++i)
        shapes << glyph(kLetters[i % 23]);
    return shapes;
}

cv::Mat1b usableMask(const QImage &container, const QVector<ConstraintCurve> &constraints = {})
{
    const cv::Mat1b inside = sub::insideMask(container);
    const sub::ConstraintMasks masks = sub::constraintMasks(constraints, inside.size());
    return masks.excluded.empty() ? inside : cv::Mat1b(inside & ~masks.excluded);
}

/// n seeds spread over the inside on a regular grid (deterministic), letters of the given scale.
QVector<Seed> spreadSeeds(const QImage &container, int n, double scale)
{
    const cv::Mat1b inside = usableMask(container);
    const cv::Rect box = cv::boundingRect(inside);
    for (int grid = 2;; ++grid) {
        QVector<QPointF> points;
        for (int j = 0; j < grid; ++j)
            for (int i = 0; i < grid; ++i) {
                const int x = box.x + int((i + 0.5) * box.width / grid);
                const int y = box.y + int((j + 0.5) * box.height / grid);
                if (inside(y, x))
                    points << QPointF(x + 0.5, y + 0.5);
            }
        if (points.size() < n)
            continue;
        QVector<Seed> seeds;
        for (int k = 0; k < n; ++k) {
            Seed seed;
            seed.position = points[int(qint64(k) * points.size() / n)];
            seed.scale = scale;
            seeds << seed;
        }
        return seeds;
    }
}

cv::Mat1w labelsOf(const SubdivisionResult &result)
{
    cv::Mat1w labels(result.labels.height(), result.labels.width());
    for (int y = 0; y < labels.rows; ++y)
        std::memcpy(labels.ptr<ushort>(y), result.labels.constScanLine(y),
                    size_t(labels.cols) * sizeof(ushort));
    return labels;
}

std::vector<int> areasOf(const cv::Mat1w &labels, int n)
{
    std::vector<int> areas(static_cast<size_t>(n), 0);
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x)
            if (labels(y, x) > 0 && labels(y, x) <= n)
                ++areas[size_t(labels(y, x) - 1)];
    return areas;
}


cv::Mat1b letterRaster(const QPainterPath &shape, const Seed &seed, cv::Size size)
{
    return sub::rasterizePath(shape, sub::letterTransform(shape, seed), size);
}

/// With CALLIPACK_TEST_DUMP set to a folder, writes the labels (one colour per letter), the
/// seeds and the subregion paths there as <name>.png, for looking at a failure.
void dump(const QString &name, const SubdivisionInput &input, const SubdivisionResult &result)
{
    const QString folder = qEnvironmentVariable("CALLIPACK_TEST_DUMP");
    if (folder.isEmpty())
        return;
    QImage image(result.labels.size(), QImage::Format_RGB32);
    const cv::Mat1w labels = labelsOf(result);
    const cv::Mat1b inside = sub::insideMask(input.container);
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x) {
            const int l = labels(y, x);
            image.setPixel(x, y, l ? QColor::fromHsv((l * 67) % 360, 120, 230).rgb()
                                   : (inside(y, x) ? qRgb(60, 60, 60) : qRgb(255, 255, 255)));
        }
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(Qt::black, 1));
    painter.setBrush(Qt::NoBrush);
    for (const QPainterPath &path : result.subregions)
        painter.drawPath(path);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0, 0, 0, 160));
    for (int i = 0; i < result.seeds.size(); ++i)
        painter.drawPath(sub::letterTransform(input.letterShapes[i], result.seeds[i])
                             .map(input.letterShapes[i]));
    painter.end();
    QString file = name;
    file.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9]+")), QStringLiteral("-"));
    image.save(folder + QLatin1Char('/') + file + QStringLiteral(".png"));
}

/// Empty when the labels partition the reachable usable pixels into one 8-connected region per
/// letter, each holding its letter's outline; otherwise what is wrong.
QString partitionProblem(const SubdivisionInput &input, const SubdivisionResult &result)
{
    const int n = int(input.letterShapes.size());
    if (result.labels.format() != QImage::Format_Grayscale16)
        return QStringLiteral("labels are not Grayscale16");
    if (result.labels.size() != input.container.size())
        return QStringLiteral("labels are not the container's size");
    if (result.seeds.size() != n || result.subregions.size() != n)
        return QStringLiteral("not one seed and one subregion per letter");
    const cv::Mat1w labels = labelsOf(result);
    const cv::Mat1b usable = usableMask(input.container, input.constraints);
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x) {
            if (labels(y, x) > n)
                return QStringLiteral("label %1 at (%2, %3)").arg(labels(y, x)).arg(x).arg(y);
            if (labels(y, x) && !usable(y, x))
                return QStringLiteral("labelled pixel (%1, %2) outside the usable area").arg(x).arg(y);
        }
    // Regions: one 8-connected piece each, holding the letter's start: its outline, where outlines
    // overlap the pixel going to the nearer seed, cut to its largest piece.
    std::vector<cv::Mat1b> rasters;
    for (int i = 0; i < n; ++i)
        rasters.push_back(letterRaster(input.letterShapes[i], result.seeds[i], usable.size()) & usable);
    cv::Mat1i owner(usable.size(), -1);
    cv::Mat1d ownerDistance(usable.size(), 0.0);
    for (int i = 0; i < n; ++i)
        for (int y = 0; y < usable.rows; ++y)
            for (int x = 0; x < usable.cols; ++x) {
                if (!rasters[size_t(i)](y, x))
                    continue;
                const QPointF d = QPointF(x + 0.5, y + 0.5) - result.seeds[i].position;
                const double d2 = QPointF::dotProduct(d, d);
                if (owner(y, x) < 0 || d2 < ownerDistance(y, x)) {
                    owner(y, x) = i;
                    ownerDistance(y, x) = d2;
                }
            }
    for (int i = 0; i < n; ++i) {
        cv::Mat1b region;
        cv::compare(labels, cv::Scalar(i + 1), region, cv::CMP_EQ);
        if (cv::countNonZero(region) == 0)
            return QStringLiteral("letter %1 has no region").arg(i + 1);
        cv::Mat1i pieces;
        const int count = cv::connectedComponents(region, pieces, 8, CV_32S);
        if (count != 2)
            return QStringLiteral("letter %1's region has %2 pieces").arg(i + 1).arg(count - 1);
        cv::Mat1b own;
        cv::compare(owner, cv::Scalar(i), own, cv::CMP_EQ);
        cv::Mat1i ownPieces;
        cv::Mat stats, centroids;
        const int ownCount = cv::connectedComponentsWithStats(own, ownPieces, stats, centroids, 8, CV_32S);
        int largest = 0;
        for (int c = 1; c < ownCount; ++c)
            if (largest == 0 || stats.at<int>(c, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA))
                largest = c;
        if (largest == 0)
            continue;
        cv::Mat1b start;
        cv::compare(ownPieces, largest, start, cv::CMP_EQ);
        const int outside = cv::countNonZero(start & ~region);
        if (outside > 0)
            return QStringLiteral("%1 of letter %2's %3 start pixels are outside its region")
                .arg(outside)
                .arg(i + 1)
                .arg(cv::countNonZero(start));
    }
    // Cover: every usable pixel connected to a letter is labelled.
    cv::Mat1i parts;
    cv::connectedComponents(usable, parts, 8, CV_32S);
    QSet<int> reached;
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x)
            if (labels(y, x))
                reached.insert(parts(y, x));
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x)
            if (usable(y, x) && !labels(y, x) && reached.contains(parts(y, x)))
                return QStringLiteral("reachable pixel (%1, %2) is unlabelled").arg(x).arg(y);
    return {};
}

} // namespace

class TestSubdivideLevelSet : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void isLoadedFromTheBuildTree();
    void componentAreasAgreeWithOpenCv();
    void keepOnePieceAgreesWithOpenCv();
    void downscaledMaskAgreesWithOpenCv();
    void declaresItsParameters();
    void regionsPartitionTheContainer_data();
    void regionsPartitionTheContainer();
    void startsInsideRegionsWithoutRelaxation();
    void relaxationEvensTheAreas_data();
    void relaxationEvensTheAreas();
    void pathsCoverTheContainer_data();
    void pathsCoverTheContainer();
    void pathsAreInThePixelFrame();
    void forcedClusterIsOneLabel();
    void forcedClusterWithTwoStartsGoesToTheLarger();
    void exclusionPixelsAreLabelZero();
    void iterationsZeroGrowsOnce();
    void iterationsOneIsOneStep();
    void keepBestReturnsTheMostEvenStep();
    void stopsWhenSettled();
    void autoOrientFollowsTheCluster_data();
    void autoOrientFollowsTheCluster();
    void seedOutsideIsMoved();
    void unreachableIslandStaysUnassigned();
    void tinyAndCoincidentLettersGetRegions();
    void centroidOutsideTheClusterStaysInside();
    void regionTooSmallToSmoothIsTracedRaw();
    void badInputIsRefused_data();
    void badInputIsRefused();
    void cancelThrowsCanceled();
    void isDeterministic();
    void relaxationKeepsTheDesignersOrder();
    void aLargeContainerGrowsOnAWorkingGrid();
    void aContainerOfSpecksStaysAtFullResolution();
    void upsampledLabelsReachTheFullResolutionEdge();

private:
    SubdivisionResult run(const SubdivisionInput &input, const QVariantMap &values = {}) const;

    PluginRegistry m_registry;
    callipack::stages::Subdivider *m_subdivider = nullptr;
};

void TestSubdivideLevelSet::initTestCase()
{
    m_registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
    const PluginInfo *info = m_registry.info(kPluginId);
    QVERIFY2(info, CALLIPACK_BUILT_PLUGIN_DIR);
    QVERIFY2(info->status == PluginInfo::Status::Loaded, qPrintable(info->error));
    m_subdivider = m_registry.subdivider(kPluginId);
    QVERIFY(m_subdivider);
}

SubdivisionResult TestSubdivideLevelSet::run(const SubdivisionInput &input,
                                             const QVariantMap &values) const
{
    // As the application does: the schema's defaults overridden by the given values.
    QString error;
    const auto resolved = m_registry.info(kPluginId)->parameters.resolve(values, &error);
    if (!resolved)
        qFatal("parameters refused: %s", qPrintable(error));
    callipack::stages::SimpleProgress progress;
    return m_subdivider->subdivide(input, *resolved, progress);
}

void TestSubdivideLevelSet::isLoadedFromTheBuildTree()
{
    const PluginInfo *info = m_registry.info(kPluginId);
    QCOMPARE(info->path, QFileInfo(QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR "/subdivide-levelset.so"))
                             .canonicalFilePath());
    QCOMPARE(info->stage, std::optional(callipack::plugins::Stage::Subdivider));
    QCOMPARE(info->iid, QStringLiteral(CALLIPACK_SUBDIVIDER_IID));
}

void TestSubdivideLevelSet::declaresItsParameters()
{
    const callipack::stages::ParameterSchema &schema = m_registry.info(kPluginId)->parameters;
    for (const char *name : {"iterations", "tolerance", "snugness", "autoOrient", "smoothIterations",
                             "smoothKernel", "gapKernel", "curveTolerance", "cornerThreshold"})
        QVERIFY2(schema.find(QLatin1String(name)), name);
    const QString mismatch = callipack::testing::schemaMatchesSource(
        m_registry, QStringLiteral("subdivide-levelset"), QStringLiteral(CALLIPACK_SUBDIVIDE_LEVELSET_JSON));
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
}

void TestSubdivideLevelSet::regionsPartitionTheContainer_data()
{
    QTest::addColumn<QString>("container");
    QTest::addColumn<int>("letterCount");
    QTest::addColumn<double>("scale");
    QTest::addColumn<int>("iterations");
    QTest::newRow("ellipse, 4 letters, grown once") << "ellipse" << 4 << 0.6 << 0;
    QTest::newRow("ellipse, 8 big overlapping letters, grown once") << "ellipse" << 8 << 1.5 << 0;
    QTest::newRow("ellipse, 8 letters, relaxed") << "ellipse" << 8 << 0.5 << 10;
    QTest::newRow("ellipse, 16 letters, relaxed") << "ellipse" << 16 << 0.3 << 10;
    QTest::newRow("heart, 6 letters, relaxed") << "heart" << 6 << 0.5 << 10;
    QTest::newRow("teddy, 8 letters, relaxed") << "teddy" << 8 << 0.4 << 10;
    QTest::newRow("key, 5 letters, relaxed") << "key" << 5 << 0.4 << 10;
}

void TestSubdivideLevelSet::regionsPartitionTheContainer()
{
    QFETCH(QString, container);
    QFETCH(int, letterCount);
    QFETCH(double, scale);
    QFETCH(int, iterations);
    SubdivisionInput input;
    input.container = namedContainer(container);
    input.letterShapes = letters(letterCount);
    input.seeds = spreadSeeds(input.container, letterCount, scale);
    input.iterations = iterations;
    const SubdivisionResult result = run(input);
    dump(QString::fromLatin1(QTest::currentDataTag()), input, result);
    const QString problem = partitionProblem(input, result);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QVERIFY2(result.notes.isEmpty(), qPrintable(result.notes.join(QLatin1Char('\n'))));
}

void TestSubdivideLevelSet::startsInsideRegionsWithoutRelaxation()
{
    // Grown once from given seeds: each letter's whole outline (no overlaps here) is in its
    // region, and the seeds come back unchanged.
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("heart"));
    input.letterShapes = letters(5);
    input.seeds = spreadSeeds(input.container, 5, 0.45);
    const SubdivisionResult result = run(input);
    QCOMPARE(result.seeds, input.seeds);
    const cv::Mat1w labels = labelsOf(result);
    const cv::Mat1b usable = usableMask(input.container);
    for (int i = 0; i < 5; ++i) {
        const cv::Mat1b raster = letterRaster(input.letterShapes[i], input.seeds[i], usable.size()) & usable;
        cv::Mat1b region;
        cv::compare(labels, cv::Scalar(i + 1), region, cv::CMP_EQ);
        QVERIFY(cv::countNonZero(raster) > 100);
        QCOMPARE(cv::countNonZero(raster & ~region), 0);
    }
}

void TestSubdivideLevelSet::relaxationEvensTheAreas_data()
{
    QTest::addColumn<QString>("container");
    QTest::addColumn<int>("letterCount");
    QTest::addColumn<double>("factor"); // the spread after must be below factor × before
    QTest::newRow("ellipse, 6 letters crowded left") << "ellipse" << 6 << 0.5;
    QTest::newRow("heart, 5 letters crowded left") << "heart" << 5 << 0.7;
    // The teddy's small limbs each hold a letter in the end: its clusters stay uneven.
    QTest::newRow("teddy, 6 letters crowded left") << "teddy" << 6 << 0.95;
}

void TestSubdivideLevelSet::relaxationEvensTheAreas()
{
    QFETCH(QString, container);
    QFETCH(int, letterCount);
    QFETCH(double, factor);
    SubdivisionInput input;
    input.container = namedContainer(container);
    input.letterShapes = letters(letterCount);
    // A deliberately bad placement: all letters in a column near the left edge.
    const cv::Mat1b usable = usableMask(input.container);
    const cv::Rect box = cv::boundingRect(usable);
    for (int k = 0; k < letterCount; ++k) {
        const int y = box.y + (k + 1) * box.height / (letterCount + 1);
        int x = box.x;
        while (x < box.x + box.width && !usable(y, x))
            ++x;
        Seed seed;
        seed.position = QPointF(x + 12.5, y + 0.5);
        seed.scale = 0.2;
        input.seeds << seed;
    }
    // The paper's relaxation, free to reorder: a column drifting right reads to the measure as
    // letters in order, which keepOrder would keep (relaxationKeepsTheDesignersOrder).
    const QVariantMap free{{QStringLiteral("keepOrder"), false}};
    input.iterations = 0;
    const SubdivisionResult before = run(input, free);
    input.iterations = 10;
    const SubdivisionResult after = run(input, free);
    dump(QStringLiteral("relax-before-") + QString::fromLatin1(QTest::currentDataTag()), input, before);
    dump(QStringLiteral("relax-after-") + QString::fromLatin1(QTest::currentDataTag()), input, after);
    const double cvBefore = coefficientOfVariation(areasOf(labelsOf(before), letterCount));
    const double cvAfter = coefficientOfVariation(areasOf(labelsOf(after), letterCount));
    qInfo("coefficient of variation of areas: %.3f before, %.3f after %d steps", cvBefore, cvAfter,
          after.iterationsRun);
    QVERIFY2(cvAfter < factor * cvBefore, qPrintable(QStringLiteral("%1 → %2").arg(cvBefore).arg(cvAfter)));
    QVERIFY(after.iterationsRun >= 1);
    const QString problem = partitionProblem(input, after);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
}

void TestSubdivideLevelSet::pathsCoverTheContainer_data()
{
    QTest::addColumn<QString>("container");
    QTest::addColumn<int>("letterCount");
    QTest::newRow("ellipse, 4 letters") << "ellipse" << 4;
    QTest::newRow("ellipse, 8 letters") << "ellipse" << 8;
    QTest::newRow("heart, 6 letters") << "heart" << 6;
    QTest::newRow("teddy, 5 letters") << "teddy" << 5;
    QTest::newRow("key, 4 letters") << "key" << 4;
}

void TestSubdivideLevelSet::pathsCoverTheContainer()
{
    QFETCH(QString, container);
    QFETCH(int, letterCount);
    SubdivisionInput input;
    input.container = namedContainer(container);
    input.letterShapes = letters(letterCount);
    input.seeds = spreadSeeds(input.container, letterCount, 0.4);
    input.iterations = 10;
    const SubdivisionResult result = run(input);
    dump(QStringLiteral("paths-") + QString::fromLatin1(QTest::currentDataTag()), input, result);
    QCOMPARE(result.subregions.size(), letterCount);
    const cv::Mat1b inside = sub::insideMask(input.container);
    cv::Mat1b all = cv::Mat1b::zeros(inside.size());
    int sumOfAreas = 0;
    for (int i = 0; i < letterCount; ++i) {
        const QPainterPath &path = result.subregions[i];
        QVERIFY2(!path.isEmpty(), qPrintable(QString::number(i)));
        const cv::Mat1b raster = sub::rasterizePath(path, QTransform(), inside.size());
        const int area = cv::countNonZero(raster);
        QVERIFY2(area > 0, qPrintable(QString::number(i)));
        // Every subpath is closed (potrace outlines and their holes).
        for (const QPolygonF &polygon : path.toSubpathPolygons())
            QVERIFY(polygon.isClosed());
        sumOfAreas += area;
        all |= raster;
    }
    const int union_ = cv::countNonZero(all);
    const int insideCount = cv::countNonZero(inside);
    const int outside = cv::countNonZero(all & ~inside);
    qInfo("paths cover %.1f %% of the container; %.2f %% of path area outside", 100.0 * union_ / insideCount,
          100.0 * outside / union_);
    QVERIFY2(union_ >= 0.8 * insideCount, qPrintable(QString::number(double(union_) / insideCount)));
    QVERIFY2(outside <= 0.01 * union_, qPrintable(QString::number(outside)));
    // The shrink passes leave the paths apart.
    QVERIFY2(sumOfAreas - union_ <= 0.001 * union_, qPrintable(QString::number(sumOfAreas - union_)));
}

void TestSubdivideLevelSet::pathsAreInThePixelFrame()
{
    // A triangle with its right angle at the top left: a path mirrored in y (potrace's frame)
    // would fall mostly outside it.
    SubdivisionInput input;
    input.container = polygonContainer(
        QSize(300, 200), QPolygonF({QPointF(10, 10), QPointF(290, 10), QPointF(10, 190)}));
    input.letterShapes = letters(1);
    Seed seed;
    seed.position = QPointF(80, 60);
    seed.scale = 0.5;
    input.seeds << seed;
    const SubdivisionResult result = run(input);
    const cv::Mat1b inside = sub::insideMask(input.container);
    const cv::Mat1b raster = sub::rasterizePath(result.subregions.front(), QTransform(), inside.size());
    const int area = cv::countNonZero(raster);
    QVERIFY(area > 0.85 * cv::countNonZero(inside));
    QVERIFY2(cv::countNonZero(raster & ~inside) <= 0.01 * area,
             qPrintable(QString::number(cv::countNonZero(raster & ~inside))));
    const QRectF bounds = result.subregions.front().boundingRect();
    QVERIFY2(bounds.top() < 20 && bounds.bottom() > 180 && bounds.left() < 20 && bounds.right() > 280,
             qPrintable(QStringLiteral("%1 %2 %3 %4").arg(bounds.left()).arg(bounds.top())
                            .arg(bounds.right()).arg(bounds.bottom())));
}

void TestSubdivideLevelSet::forcedClusterIsOneLabel()
{
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("ellipse"));
    input.letterShapes = letters(2);
    Seed left, right;
    left.position = QPointF(110, 160);
    right.position = QPointF(310, 160);
    left.scale = right.scale = 0.4;
    input.seeds = {left, right};
    // A square across where the two clusters meet.
    const QPolygonF square({QPointF(160, 110), QPointF(260, 110), QPointF(260, 210), QPointF(160, 210)});
    auto labelsInSquare = [&](const SubdivisionResult &result) {
        const cv::Mat1w labels = labelsOf(result);
        QSet<int> seen;
        for (int y = 111; y < 209; ++y)
            for (int x = 161; x < 259; ++x)
                seen.insert(labels(y, x));
        return seen;
    };
    // Without the curve, the square is split (so this test can fail).
    QCOMPARE(labelsInSquare(run(input)).size(), 2);

    ConstraintCurve forced;
    forced.kind = ConstraintCurve::Kind::ForcedCluster;
    forced.polygon = square;
    input.constraints << forced;
    const SubdivisionResult result = run(input);
    const QSet<int> seen = labelsInSquare(result);
    QCOMPARE(seen.size(), 1);
    QVERIFY(!seen.contains(0));
    const QString problem = partitionProblem(input, result);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));

    // Also with relaxation, and every pixel the curve rasterises to agrees.
    input.iterations = 5;
    const SubdivisionResult relaxed = run(input);
    const cv::Mat1b mask = sub::rasterizePolygon(square, cv::Size(420, 320)) & usableMask(input.container);
    const cv::Mat1w labels = labelsOf(relaxed);
    QSet<int> inMask;
    for (int y = 0; y < mask.rows; ++y)
        for (int x = 0; x < mask.cols; ++x)
            if (mask(y, x))
                inMask.insert(labels(y, x));
    QCOMPARE(inMask.size(), 1);
    QVERIFY(partitionProblem(input, relaxed).isEmpty());

    // A curve reaching past the frame keeps only its box inside it (issue 19, item 5: each
    // curve is a mask of its box, no longer of the whole frame) and still joins its pixels.
    input.iterations = 0;
    input.constraints.first().polygon = QPolygonF({QPointF(160, -50), QPointF(260, -50), QPointF(260, 210), QPointF(160, 210)});
    const SubdivisionResult past = run(input);
    QCOMPARE(labelsInSquare(past).size(), 1);
    // More forced-cluster curves than a subdivision takes: a stage error, not gigabytes.
    QVector<ConstraintCurve> many(sub::kMaxForcedClusterCurves + 1, input.constraints.first());
    input.constraints = many;
    QVERIFY_THROWS_EXCEPTION(callipack::stages::StageError, run(input));
}

void TestSubdivideLevelSet::forcedClusterWithTwoStartsGoesToTheLarger()
{
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("ellipse"));
    input.letterShapes = letters(3);
    Seed a, b, c;
    a.position = QPointF(150, 160); // wholly inside the curve
    b.position = QPointF(215, 160); // partly inside
    c.position = QPointF(340, 160);
    a.scale = b.scale = c.scale = 0.4;
    input.seeds = {a, b, c};
    ConstraintCurve forced;
    forced.kind = ConstraintCurve::Kind::ForcedCluster;
    forced.polygon = QPolygonF({QPointF(110, 100), QPointF(210, 100), QPointF(210, 220), QPointF(110, 220)});
    input.constraints << forced;
    const SubdivisionResult result = run(input);
    QVERIFY2(result.notes.join(QLatin1Char(' ')).contains(QLatin1String("forced-cluster")),
             qPrintable(result.notes.join(QLatin1Char('\n'))));
    QVERIFY(result.notes.join(QLatin1Char(' ')).contains(QLatin1String("documented correction")));
    const cv::Mat1w labels = labelsOf(result);
    const cv::Mat1b mask = sub::rasterizePolygon(forced.polygon, cv::Size(420, 320)) & usableMask(input.container);
    for (int y = 0; y < mask.rows; ++y)
        for (int x = 0; x < mask.cols; ++x)
            if (mask(y, x))
                QCOMPARE(int(labels(y, x)), 1);
    const std::vector<int> areas = areasOf(labels, 3);
    for (int area : areas)
        QVERIFY(area > 0);
    cv::Mat1b regionB;
    cv::compare(labels, cv::Scalar(2), regionB, cv::CMP_EQ);
    cv::Mat1i pieces;
    QCOMPARE(cv::connectedComponents(regionB, pieces, 8, CV_32S), 2);
}

void TestSubdivideLevelSet::exclusionPixelsAreLabelZero()
{
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("ellipse"));
    input.letterShapes = letters(4);
    input.seeds = spreadSeeds(input.container, 4, 0.4);
    ConstraintCurve exclusion;
    exclusion.kind = ConstraintCurve::Kind::Exclusion;
    exclusion.polygon = QPolygonF({QPointF(180, 130), QPointF(240, 130), QPointF(240, 190), QPointF(180, 190)});
    input.constraints << exclusion;
    input.iterations = 5;
    const SubdivisionResult result = run(input);
    const cv::Mat1b excluded = sub::rasterizePolygon(exclusion.polygon, cv::Size(420, 320));
    QVERIFY(cv::countNonZero(excluded) > 3000);
    const cv::Mat1w labels = labelsOf(result);
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x)
            if (excluded(y, x))
                QCOMPARE(int(labels(y, x)), 0);
    const QString problem = partitionProblem(input, result);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    for (const QPainterPath &path : result.subregions) {
        const cv::Mat1b raster = sub::rasterizePath(path, QTransform(), excluded.size());
        QVERIFY(cv::countNonZero(raster & excluded) <= 0.01 * cv::countNonZero(raster));
    }
}

void TestSubdivideLevelSet::iterationsZeroGrowsOnce()
{
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("ellipse"));
    input.letterShapes = letters(5);
    input.seeds = spreadSeeds(input.container, 5, 0.4);
    input.iterations = 0;
    const SubdivisionResult result = run(input);
    QCOMPARE(result.iterationsRun, 0);
    QCOMPARE(result.lastMovement, 0.0);
    QCOMPARE(result.seeds, input.seeds);
}

void TestSubdivideLevelSet::iterationsOneIsOneStep()
{
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("heart"));
    input.letterShapes = letters(5);
    input.seeds = spreadSeeds(input.container, 5, 0.3);
    // keepBest off: a run must be its steps, not the most even of them.
    const QVariantMap noEarlyStop{{QStringLiteral("tolerance"), 0.0}, {QStringLiteral("keepBest"), false}};
    input.iterations = 1;
    const SubdivisionResult one = run(input, noEarlyStop);
    QCOMPARE(one.iterationsRun, 1);
    QVERIFY(one.seeds != input.seeds);
    QVERIFY(one.lastMovement > 0);
    // Two single steps are the same as one run of two.
    input.iterations = 2;
    const SubdivisionResult two = run(input, noEarlyStop);
    QCOMPARE(two.iterationsRun, 2);
    SubdivisionInput again = input;
    again.seeds = one.seeds;
    again.iterations = 1;
    const SubdivisionResult oneMore = run(again, noEarlyStop);
    QCOMPARE(oneMore.seeds, two.seeds);
    QCOMPARE(oneMore.labels, two.labels);
    QCOMPARE(oneMore.lastMovement, two.lastMovement);
}

void TestSubdivideLevelSet::keepBestReturnsTheMostEvenStep()
{
    // The paper's per-letter fit (oneTypeSize off) drifts on a beetle: big clusters breed big
    // letters. A run with keepBest returns a clearly more even subdivision than its last step.
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("beetle"));
    input.letterShapes = letters(6);
    input.seeds = spreadSeeds(input.container, 6, 0.3);
    input.iterations = 10;
    auto areaSpread = [](const QImage &labels, int n) {
        QVector<double> areas(n, 0.0);
        for (int y = 0; y < labels.height(); ++y) {
            const quint16 *row = reinterpret_cast<const quint16 *>(labels.constScanLine(y));
            for (int x = 0; x < labels.width(); ++x)
                if (row[x] > 0)
                    areas[row[x] - 1] += 1;
        }
        double mean = 0, var = 0;
        for (double a : areas)
            mean += a / n;
        for (double a : areas)
            var += (a - mean) * (a - mean) / n;
        return std::sqrt(var) / mean;
    };
    const QVariantMap last{{QStringLiteral("tolerance"), 0.0}, {QStringLiteral("keepBest"), false}, {QStringLiteral("oneTypeSize"), false}};
    const QVariantMap best{{QStringLiteral("tolerance"), 0.0}, {QStringLiteral("keepBest"), true}, {QStringLiteral("oneTypeSize"), false}};
    const double spreadLast = areaSpread(run(input, last).labels, 6);
    const double spreadBest = areaSpread(run(input, best).labels, 6);
    qDebug("area CV: last step %.3f, most even step %.3f", spreadLast, spreadBest);
    QVERIFY2(spreadBest < spreadLast - 0.05, qPrintable(QStringLiteral("%1 vs %2").arg(spreadBest).arg(spreadLast)));
}

void TestSubdivideLevelSet::stopsWhenSettled()
{
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("heart"));
    input.letterShapes = letters(3);
    input.seeds = spreadSeeds(input.container, 3, 0.4);
    input.iterations = 10;
    const SubdivisionResult loose = run(input, {{QStringLiteral("tolerance"), 100.0}});
    QCOMPARE(loose.iterationsRun, 1);
    QVERIFY(loose.lastMovement < 100.0);
    // With the default tolerance it runs more steps, and settles before 60.
    input.iterations = 60;
    const SubdivisionResult settled = run(input);
    dump(QStringLiteral("settled"), input, settled);
    QVERIFY(settled.iterationsRun > 1);
    QVERIFY2(settled.iterationsRun < 60, qPrintable(QString::number(settled.lastMovement)));
    QVERIFY(settled.lastMovement < 0.5);
}

void TestSubdivideLevelSet::autoOrientFollowsTheCluster_data()
{
    QTest::addColumn<bool>("autoOrient");
    QTest::addColumn<bool>("wide");
    QTest::addColumn<double>("minAbsAngle");
    QTest::addColumn<double>("maxAbsAngle");
    QTest::newRow("off keeps the angle") << false << true << 0.0 << 0.0;
    QTest::newRow("wide cluster turns a tall letter") << true << true << 80.0 << 90.0;
    QTest::newRow("tall cluster keeps a tall letter upright") << true << false << 0.0 << 10.0;
}

void TestSubdivideLevelSet::autoOrientFollowsTheCluster()
{
    QFETCH(bool, autoOrient);
    QFETCH(bool, wide);
    QFETCH(double, minAbsAngle);
    QFETCH(double, maxAbsAngle);
    SubdivisionInput input;
    input.container = wide ? ellipseContainer(QSize(520, 140), QRectF(10, 10, 500, 120))
                           : ellipseContainer(QSize(140, 520), QRectF(10, 10, 120, 500));
    input.letterShapes = {glyph(U'I')};
    Seed seed;
    seed.position = wide ? QPointF(260, 70) : QPointF(70, 260);
    seed.scale = 0.3;
    input.seeds << seed;
    input.iterations = 3;
    const SubdivisionResult result = run(input, {{QStringLiteral("autoOrient"), autoOrient}});
    const double angle = std::abs(result.seeds.front().angle);
    QVERIFY2(angle >= minAbsAngle && angle <= maxAbsAngle, qPrintable(QString::number(result.seeds.front().angle)));
    QVERIFY(result.seeds.front().angle >= -90.0 && result.seeds.front().angle < 90.0);
}

void TestSubdivideLevelSet::seedOutsideIsMoved()
{
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("ellipse"));
    input.letterShapes = letters(3);
    input.seeds = spreadSeeds(input.container, 3, 0.4);
    input.seeds[1].position = QPointF(-50, 400);
    const SubdivisionResult result = run(input);
    QVERIFY2(result.notes.join(QLatin1Char(' ')).contains(QLatin1String("moved")),
             qPrintable(result.notes.join(QLatin1Char('\n'))));
    const QPointF moved = result.seeds[1].position;
    const cv::Mat1b usable = usableMask(input.container);
    QVERIFY(usable(int(moved.y()), int(moved.x())));
    // The inside pixel nearest to where it was.
    double nearest = 1e9;
    for (int y = 0; y < usable.rows; ++y)
        for (int x = 0; x < usable.cols; ++x)
            if (usable(y, x))
                nearest = std::min(nearest, std::hypot(x + 0.5 + 50, y + 0.5 - 400));
    QCOMPARE(std::hypot(moved.x() + 50, moved.y() - 400), nearest);
    QVERIFY(partitionProblem(input, result).isEmpty());
}

void TestSubdivideLevelSet::unreachableIslandStaysUnassigned()
{
    QImage container(400, 200, QImage::Format_Grayscale8);
    container.fill(255);
    QPainter painter(&container);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0, 0, 0));
    painter.drawEllipse(QRectF(10, 10, 180, 180));
    painter.drawEllipse(QRectF(250, 50, 100, 100));
    painter.end();
    SubdivisionInput input;
    input.container = container;
    input.letterShapes = letters(3);
    for (int k = 0; k < 3; ++k) {
        Seed seed;
        seed.position = QPointF(60 + 40 * k, 100);
        seed.scale = 0.2;
        input.seeds << seed;
    }
    input.iterations = 3;
    const SubdivisionResult result = run(input);
    const cv::Mat1w labels = labelsOf(result);
    const cv::Mat1b inside = sub::insideMask(container);
    int island = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 220; x < 400; ++x)
            if (inside(y, x)) {
                ++island;
                QCOMPARE(int(labels(y, x)), 0);
            }
    QVERIFY(island > 7000);
    QVERIFY2(result.notes.join(QLatin1Char(' ')).contains(QString::number(island)),
             qPrintable(result.notes.join(QLatin1Char('\n'))));
    QVERIFY(partitionProblem(input, result).isEmpty());
}

void TestSubdivideLevelSet::tinyAndCoincidentLettersGetRegions()
{
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("ellipse"));
    input.letterShapes = letters(4);
    input.seeds = spreadSeeds(input.container, 4, 0.4);
    input.seeds[1].scale = 0.001;              // rasterises to nothing
    input.seeds[2].position = input.seeds[3].position; // same place as letter 4
    input.letterShapes[0] = QPainterPath();    // a space: no outline at all
    for (int iterations : {0, 3}) {
        input.iterations = iterations;
        const SubdivisionResult result = run(input);
        const std::vector<int> areas = areasOf(labelsOf(result), 4);
        for (int i = 0; i < 4; ++i)
            QVERIFY2(areas[size_t(i)] > 100, qPrintable(QStringLiteral("letter %1: %2").arg(i).arg(areas[size_t(i)])));
        for (const QPainterPath &path : result.subregions)
            QVERIFY(!path.isEmpty());
        const cv::Mat1w labels = labelsOf(result);
        const QPointF tiny = result.seeds[1].position;
        QCOMPARE(int(labels(int(tiny.y()), int(tiny.x()))), 2);
    }
}

void TestSubdivideLevelSet::centroidOutsideTheClusterStaysInside()
{
    // A ring: the one cluster's centroid is the ring's empty centre.
    QImage container(300, 300, QImage::Format_Grayscale8);
    container.fill(255);
    QPainter painter(&container);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0, 0, 0));
    painter.drawEllipse(QRectF(10, 10, 280, 280));
    painter.setBrush(QColor(255, 255, 255));
    painter.drawEllipse(QRectF(60, 60, 180, 180));
    painter.end();
    SubdivisionInput input;
    input.container = container;
    input.letterShapes = letters(1);
    Seed seed;
    seed.position = QPointF(150, 35);
    seed.scale = 0.2;
    input.seeds << seed;
    input.iterations = 1;
    const SubdivisionResult result = run(input);
    const QPointF p = result.seeds.front().position;
    const cv::Mat1w labels = labelsOf(result);
    QCOMPARE(int(labels(int(p.y()), int(p.x()))), 1);
    // Not on the ring's edge: about midway across the ring (25 px thick either side).
    const double r = std::hypot(p.x() - 150, p.y() - 150);
    QVERIFY2(r > 100 && r < 130, qPrintable(QString::number(r)));
    QVERIFY(result.seeds.front().scale > 0.05);
}

void TestSubdivideLevelSet::regionTooSmallToSmoothIsTracedRaw()
{
    // 24 letters in a disc of about 1250 pixels: regions of ~50 pixels vanish in the default
    // smoothing and shrinking, and are traced as they are instead.
    SubdivisionInput input;
    input.container = ellipseContainer(QSize(44, 44), QRectF(2, 2, 40, 40));
    input.letterShapes = letters(24);
    input.seeds = spreadSeeds(input.container, 24, 0.05);
    const SubdivisionResult result = run(input);
    QCOMPARE(result.subregions.size(), 24);
    for (const QPainterPath &path : result.subregions)
        QVERIFY(!path.isEmpty());
    // One note names them all (a text far too long for its shape had one line a letter).
    const QStringList unsmoothed = result.notes.filter(QLatin1String("unsmoothed"));
    QVERIFY2(unsmoothed.size() == 1, qPrintable(result.notes.join(QLatin1Char('\n'))));
    QVERIFY2(unsmoothed.first().contains(QLatin1String("letters' subregions")), qPrintable(unsmoothed.first()));
    QVERIFY(partitionProblem(input, result).isEmpty());
}

void TestSubdivideLevelSet::badInputIsRefused_data()
{
    QTest::addColumn<QImage>("container");
    QTest::addColumn<int>("letterCount");
    QTest::addColumn<int>("seedCount");
    QTest::addColumn<bool>("excludeAll");
    QTest::addColumn<QString>("message");
    QImage white(100, 100, QImage::Format_Grayscale8);
    white.fill(255);
    const QImage ellipse = ellipseContainer(QSize(100, 100), QRectF(10, 10, 80, 80));
    QTest::newRow("null container") << QImage() << 2 << 2 << false << "container is empty";
    QTest::newRow("empty container") << white << 2 << 2 << false << "container is empty";
    QTest::newRow("no letters") << ellipse << 0 << 0 << false << "no letters";
    QTest::newRow("fewer seeds than letters") << ellipse << 3 << 2 << false << "2 seeds were given for 3 letters";
    QTest::newRow("more seeds than letters") << ellipse << 1 << 2 << false << "2 seeds were given for 1 letters";
    QTest::newRow("too many letters") << ellipseContainer(QSize(20, 20), QRectF(5, 5, 10, 10)) << 8 << 8
                                      << false << "room for at most";
    QTest::newRow("everything excluded") << ellipse << 2 << 2 << true << "exclusion curves cover";
}

void TestSubdivideLevelSet::badInputIsRefused()
{
    QFETCH(QImage, container);
    QFETCH(int, letterCount);
    QFETCH(int, seedCount);
    QFETCH(bool, excludeAll);
    QFETCH(QString, message);
    SubdivisionInput input;
    input.container = container;
    input.letterShapes = letters(letterCount);
    for (int k = 0; k < seedCount; ++k) {
        Seed seed;
        seed.position = QPointF(container.width() / 2.0, container.height() / 2.0);
        input.seeds << seed;
    }
    if (excludeAll) {
        ConstraintCurve exclusion;
        exclusion.kind = ConstraintCurve::Kind::Exclusion;
        exclusion.polygon = QPolygonF({QPointF(-1, -1), QPointF(200, -1), QPointF(200, 200), QPointF(-1, 200)});
        input.constraints << exclusion;
    }
    try {
        run(input);
        QFAIL("no StageError");
    } catch (const callipack::stages::StageError &error) {
        QVERIFY2(error.message().contains(message, Qt::CaseInsensitive), qPrintable(error.message()));
    }
}

void TestSubdivideLevelSet::cancelThrowsCanceled()
{
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("ellipse"));
    input.letterShapes = letters(4);
    input.seeds = spreadSeeds(input.container, 4, 0.4);
    input.iterations = 10;
    const QVariantMap parameters = m_registry.info(kPluginId)->parameters.defaults();
    {
        callipack::stages::SimpleProgress progress;
        progress.cancel();
        QVERIFY_THROWS_EXCEPTION(callipack::stages::Canceled,
                                 m_subdivider->subdivide(input, parameters, progress));
    }
    {
        // Canceled in the middle, from the progress callback of a later step.
        int reports = 0;
        callipack::stages::SimpleProgress *self = nullptr;
        callipack::stages::SimpleProgress progress([&](double, const QString &) {
            if (++reports == 4)
                self->cancel();
        });
        self = &progress;
        QVERIFY_THROWS_EXCEPTION(callipack::stages::Canceled,
                                 m_subdivider->subdivide(input, parameters, progress));
        QCOMPARE(reports, 4);
    }
}

void TestSubdivideLevelSet::isDeterministic()
{
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("teddy"));
    input.letterShapes = letters(6);
    input.seeds = spreadSeeds(input.container, 6, 0.4);
    input.iterations = 4;
    const SubdivisionResult a = run(input);
    const SubdivisionResult b = run(input);
    QCOMPARE(a.labels, b.labels);
    QCOMPARE(a.seeds, b.seeds);
    QCOMPARE(a.subregions, b.subregions);
}

namespace {

/// How a reader steps from letter i to i + 1, as callipack-measure judges it from boxes: 0 right
/// along a line or back to the start of a line below, 0.5 down, 1 anything else. Boxes are the
/// letters' shapes at their seeds.
QVector<double> readingSteps(const QVector<Seed> &seeds, const QVector<QPainterPath> &shapes)
{
    QVector<double> steps;
    for (int i = 0; i + 1 < seeds.size(); ++i) {
        auto box = [&](int k) { return shapes[k].boundingRect().size() * (seeds[k].scale * 100.0); };
        const double w = 0.5 * (box(i).width() + box(i + 1).width()), h = 0.5 * (box(i).height() + box(i + 1).height());
        const QPointF d = seeds[i + 1].position - seeds[i].position;
        if ((d.x() > 0.2 * w && std::abs(d.y()) <= 0.5 * h) || (d.y() >= 0.35 * h && d.x() < -0.2 * w) || (d.x() > 0 && d.y() > 0.5 * h))
            steps << 0.0;
        else if (d.y() >= 0.35 * h && std::abs(d.x()) <= 0.2 * w)
            steps << 0.5;
        else
            steps << 1.0;
    }
    return steps;
}

} // namespace

void TestSubdivideLevelSet::relaxationKeepsTheDesignersOrder()
{
    // Issue 15: "DA / VANCE / CODE" seeded in three rows in a bottle whose neck rises above the
    // "A". Free relaxation pulls the "A" up into the neck, above the "D" (the text reads "A D …");
    // with keepOrder (the default) every step reads as it did, and each word's letters touch.
    QPolygonF bottle;
    bottle << QPointF(50, 120) << QPointF(140, 120) << QPointF(140, 20) << QPointF(180, 20) << QPointF(180, 120)
           << QPointF(210, 120) << QPointF(210, 300) << QPointF(50, 300);
    SubdivisionInput input;
    input.container = polygonContainer(QSize(260, 320), bottle);
    const QString text = QStringLiteral("DAVANCECODE");
    for (const QChar c : text)
        input.letterShapes << glyph(c.unicode());
    input.text.words = {0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2};
    const QVector<QPointF> at{{110, 150}, {150, 150}, {70, 210}, {100, 210}, {130, 210}, {160, 210}, {190, 210},
                              {85, 270}, {115, 270}, {145, 270}, {175, 270}};
    for (const QPointF &p : at) {
        Seed seed;
        seed.position = p;
        seed.scale = 0.3;
        input.seeds << seed;
    }
    input.iterations = 10;
    const QVector<double> start = readingSteps(input.seeds, input.letterShapes);
    QCOMPARE(std::accumulate(start.begin(), start.end(), 0.0), 0.0);

    const SubdivisionResult free = run(input, {{QStringLiteral("keepOrder"), false}, {QStringLiteral("keepBest"), false}});
    const QVector<double> freeSteps = readingSteps(free.seeds, input.letterShapes);
    QVERIFY2(std::accumulate(freeSteps.begin(), freeSteps.end(), 0.0) > 0.0, "free relaxation should reorder this layout");

    // Every step of the run, not only the one kept, reads as the seeds did: the last of ten.
    const SubdivisionResult last = run(input, {{QStringLiteral("keepBest"), false}});
    QCOMPARE(readingSteps(last.seeds, input.letterShapes), start);
    QVERIFY(last.seeds != input.seeds); // it relaxed, not stood still
    const SubdivisionResult kept = run(input);
    dump(QStringLiteral("designers-order"), input, kept);
    QCOMPARE(readingSteps(kept.seeds, input.letterShapes), start);
    const cv::Mat1w labels = labelsOf(kept);
    for (int i = 0; i + 1 < text.size(); ++i) {
        if (input.text.word(i) != input.text.word(i + 1))
            continue;
        bool touch = false;
        for (int y = 0; y + 1 < labels.rows && !touch; ++y)
            for (int x = 0; x + 1 < labels.cols && !touch; ++x) {
                const int a = labels(y, x), r = labels(y, x + 1), b = labels(y + 1, x);
                touch = (a == i + 1 && (r == i + 2 || b == i + 2)) || (a == i + 2 && (r == i + 1 || b == i + 1));
            }
        QVERIFY2(touch, qPrintable(QStringLiteral("letters %1 and %2 do not touch").arg(i).arg(i + 1)));
    }
}

// Issue 16, item 2: growth and relaxation on a grid sized by the letter count, the clusters put
// back at full resolution — the same regions as growing at full resolution (IoU ≥ 0.95 each).
void TestSubdivideLevelSet::aLargeContainerGrowsOnAWorkingGrid()
{
    SubdivisionInput input;
    input.container = namedContainer(QStringLiteral("teddy"));
    const int n = 6;
    input.letterShapes = letters(n);
    input.seeds = spreadSeeds(input.container, n, 0.4);
    input.iterations = 10;
    const cv::Rect box = cv::boundingRect(usableMask(input.container));
    const QPointF c(box.x + 0.5 * box.width, box.y + 0.5 * box.height);
    ConstraintCurve exclusion;
    exclusion.kind = ConstraintCurve::Kind::Exclusion;
    exclusion.polygon = QPolygonF({c + QPointF(-20, -20), c + QPointF(20, -20), c + QPointF(20, 20), c + QPointF(-20, 20)});
    ConstraintCurve forced;
    forced.kind = ConstraintCurve::Kind::ForcedCluster;
    forced.polygon = QPolygonF({c + QPointF(-60, 40), c + QPointF(0, 40), c + QPointF(0, 80), c + QPointF(-60, 80)});
    input.constraints = {exclusion, forced};
    const cv::Mat1b usable = usableMask(input.container, input.constraints);

    // 4,000 working pixels a letter (counting 10) is a grid of about 0.6 of the container's side.
    const QVariantMap small{{QStringLiteral("workingPixels"), 4000}};
    const sub::WorkingGrid grid = sub::workingGrid(input.container, input.constraints, usable, n, 4000);
    QVERIFY(grid.scaled());
    QVERIFY2(grid.sx < 0.75 && grid.sy < 0.75, qPrintable(QString::number(grid.sx)));
    // The default leaves a container this small as it is: the same result as full resolution.
    const SubdivisionResult full = run(input, {{QStringLiteral("workingPixels"), 0}});
    QCOMPARE(run(input).labels, full.labels);

    const SubdivisionResult working = run(input, small);
    dump(QStringLiteral("working grid"), input, working);
    QCOMPARE(working.labels.size(), full.labels.size());
    QCOMPARE(working.seeds.size(), n);
    const cv::Mat1w a = labelsOf(full), b = labelsOf(working);
    const cv::Mat1b forcedMask = sub::rasterizePolygon(forced.polygon, usable.size()) & usable;
    QSet<int> inForced;
    for (int y = 0; y < b.rows; ++y)
        for (int x = 0; x < b.cols; ++x) {
            if (!usable(y, x))
                QCOMPARE(int(b(y, x)), 0); // outside, and the exclusion, at full resolution
            else
                QVERIFY2(b(y, x) != 0, qPrintable(QStringLiteral("(%1, %2) unlabelled").arg(x).arg(y)));
            if (forcedMask(y, x))
                inForced.insert(b(y, x));
        }
    QCOMPARE(inForced.size(), 1);
    for (int i = 1; i <= n; ++i) {
        const int both = cv::countNonZero((a == i) & (b == i));
        const int either = cv::countNonZero((a == i) | (b == i));
        QVERIFY2(both >= 0.95 * either,
                 qPrintable(QStringLiteral("letter %1: IoU %2").arg(i).arg(double(both) / either)));
        // The seeds come back in the container's frame.
        QVERIFY(QLineF(full.seeds[i - 1].position, working.seeds[i - 1].position).length() < 10.0);
        QVERIFY(std::abs(working.seeds[i - 1].scale / full.seeds[i - 1].scale - 1.0) < 0.1);
    }
    QCOMPARE(working.subregions.size(), n);
    for (const QPainterPath &path : working.subregions) {
        const cv::Mat1b raster = sub::rasterizePath(path, QTransform(), usable.size());
        QVERIFY(cv::countNonZero(raster) > 0);
        QVERIFY(cv::countNonZero(raster & ~usable) <= 0.01 * cv::countNonZero(raster));
    }
}

void TestSubdivideLevelSet::aContainerOfSpecksStaysAtFullResolution()
{
    // One-pixel dots three pixels apart vanish on any coarser grid: the container is used as it is.
    QImage container(600, 600, QImage::Format_Grayscale8);
    container.fill(255);
    for (int y = 1; y < 600; y += 3)
        for (int x = 1; x < 600; x += 3)
            container.scanLine(y)[x] = 0;
    const cv::Mat1b usable = usableMask(container);
    QVERIFY(!sub::workingGrid(container, {}, usable, 4, 1000).scaled());
    // A filled disc of the same size does get one (so the check above can fail).
    const QImage disc = ellipseContainer(QSize(600, 600), QRectF(0, 0, 600, 600));
    QVERIFY(sub::workingGrid(disc, {}, usableMask(disc), 4, 1000).scaled());
}

void TestSubdivideLevelSet::upsampledLabelsReachTheFullResolutionEdge()
{
    // A 10 × 10 working grid, letter 1 on the left half and letter 2 on the right, its outer
    // ring unlabelled; the container at 3× is a disc reaching beyond the labelled square.
    cv::Mat1w working = cv::Mat1w::zeros(10, 10);
    working(cv::Rect(1, 1, 4, 8)).setTo(1);
    working(cv::Rect(5, 1, 4, 8)).setTo(2);
    sub::WorkingGrid grid;
    grid.sx = grid.sy = 1.0 / 3.0;
    const QImage disc = ellipseContainer(QSize(30, 30), QRectF(1, 1, 28, 28));
    const cv::Mat1b usable = usableMask(disc);
    const cv::Mat1w labels = sub::upsampleLabels(working, grid, usable, 6, {}, {}, {});
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 30; ++x) {
            if (!usable(y, x)) {
                QCOMPARE(int(labels(y, x)), 0);
                continue;
            }
            // Every usable pixel is labelled, the left half 1 and the right half 2.
            QCOMPARE(int(labels(y, x)), x < 15 ? 1 : 2);
        }
    // With word regions: pixels from x = 20 on are area 1, the only area of letter 1 (label 2);
    // the rest is area 0, letter 0's (label 1), which then reaches x = 20 by the band.
    std::vector<uint8_t> area(30 * 30, 0);
    for (int y = 0; y < 30; ++y)
        for (int x = 20; x < 30; ++x)
            area[size_t(y * 30 + x)] = 1;
    const cv::Mat1w regions = sub::upsampleLabels(working, grid, usable, 6, area, {0, 1}, {});
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 30; ++x)
            if (usable(y, x))
                QCOMPARE(int(regions(y, x)), x < 20 ? 1 : 2);
    // A forced-cluster mask across the two ends in the cluster holding most of it.
    sub::BoxedMask f{cv::Rect(8, 10, 12, 6), cv::Mat1b(6, 12, uchar(255))};
    const cv::Mat1w joined = sub::upsampleLabels(working, grid, usable, 6, {}, {}, {f});
    for (int y = 10; y < 16; ++y)
        for (int x = 8; x < 20; ++x)
            QCOMPARE(int(joined(y, x)), 1);
    QCOMPARE(int(joined(12, 20)), 2);
}

void TestSubdivideLevelSet::componentAreasAgreeWithOpenCv()
{
    // Issue 16: the placement's room check counts 8-connected parts from row runs (no label
    // image); the areas are OpenCV's, on specks, diagonal chains, nested rings and noise.
    std::mt19937 random(7);
    for (int trial = 0; trial < 40; ++trial) {
        cv::Mat1b mask(37 + trial, 53, uchar(0));
        const double density = 0.05 + 0.02 * trial;
        std::bernoulli_distribution set(std::min(0.9, density));
        for (int y = 0; y < mask.rows; ++y)
            for (int x = 0; x < mask.cols; ++x)
                mask(y, x) = set(random) ? 255 : 0;
        if (trial % 5 == 0) {
            mask.setTo(0);
            cv::circle(mask, {26, 18}, 12, 255, 2);
            cv::circle(mask, {26, 18}, 5, 255, -1);
            for (int k = 0; k < 10; ++k)
                mask(30 + k % 5, k) = 255; // a diagonal zig-zag: one part by 8-connectivity
        }
        cv::Mat labels, stats, centroids;
        const int parts = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
        std::vector<int> expected;
        for (int c = 1; c < parts; ++c)
            expected.push_back(stats.at<int>(c, cv::CC_STAT_AREA));
        std::vector<int> areas = callipack::subdivide::componentAreas(mask);
        std::sort(expected.begin(), expected.end());
        std::sort(areas.begin(), areas.end());
        QVERIFY2(areas == expected, qPrintable(QStringLiteral("trial %1: %2 parts, OpenCV %3").arg(trial).arg(areas.size()).arg(expected.size())));
    }
    QVERIFY(callipack::subdivide::componentAreas(cv::Mat1b(5, 5, uchar(0))).empty());
    QCOMPARE(callipack::subdivide::componentAreas(cv::Mat1b(5, 7, uchar(255))), std::vector<int>{35});
}

void TestSubdivideLevelSet::downscaledMaskAgreesWithOpenCv()
{
    // Issue 16: the working grids' copies of a mask are area averages found from row runs; they
    // are OpenCV's INTER_AREA thresholded at 127, except where a cell is covered by half to
    // within OpenCV's float rounding (its average 127 or 128), on shapes, noise, odd and integer
    // scales, runs reaching both edges, and a row set whole.
    std::mt19937 random(11);
    int checked = 0;
    for (int trial = 0; trial < 36; ++trial) {
        cv::Mat1b mask(97 + 13 * trial, 181 - 3 * trial, uchar(0));
        if (trial % 3 == 0) {
            std::bernoulli_distribution set(0.1 + 0.02 * trial);
            for (int y = 0; y < mask.rows; ++y)
                for (int x = 0; x < mask.cols; ++x)
                    mask(y, x) = set(random) ? 255 : 0;
        } else {
            cv::ellipse(mask, {mask.cols / 2, mask.rows / 2}, {mask.cols / 2 + trial % 4, mask.rows / 3}, 7.0 * trial, 0, 360, 255, -1);
            cv::circle(mask, {mask.cols / 3, mask.rows / 2}, 5 + trial % 7, 0, -1);
            mask.row(trial % mask.rows).setTo(255);
            mask.col(0).setTo(255);
        }
        const double scale = std::vector<double>{0.5, 0.25, 0.37, 0.113, 0.8, 0.061}[size_t(trial % 6)];
        const cv::Mat1b ours = callipack::subdivide::downscaledMask(mask, scale);
        cv::Mat1b average;
        cv::resize(mask, average, ours.size(), 0, 0, cv::INTER_AREA);
        QCOMPARE(ours.cols, std::max(1, int(std::lround(mask.cols * scale))));
        QCOMPARE(ours.rows, std::max(1, int(std::lround(mask.rows * scale))));
        for (int y = 0; y < ours.rows; ++y)
            for (int x = 0; x < ours.cols; ++x) {
                const int a = average(y, x);
                if (a == 127 || a == 128)
                    continue;
                ++checked;
                QVERIFY2(ours(y, x) == (a > 127 ? 255 : 0),
                         qPrintable(QStringLiteral("trial %1, scale %2: cell (%3, %4) averages %5, ours %6")
                                        .arg(trial).arg(scale).arg(x).arg(y).arg(a).arg(ours(y, x))));
            }
    }
    QVERIFY(checked > 50000);
    QCOMPARE(cv::countNonZero(callipack::subdivide::downscaledMask(cv::Mat1b(40, 60, uchar(255)), 0.3)), 18 * 12);
    QCOMPARE(cv::countNonZero(callipack::subdivide::downscaledMask(cv::Mat1b(40, 60, uchar(0)), 0.3)), 0);
}

void TestSubdivideLevelSet::keepOnePieceAgreesWithOpenCv()
{
    // Issue 16: a region's pieces are found on row runs; the piece kept is the one OpenCV's
    // labelling kept (the seed's piece unless one more than twice its size exists, else the
    // largest, ties to the first met), on blobs, slivers, equal twins and noise.
    std::mt19937 random(25);
    int seedPieces = 0;
    for (int trial = 0; trial < 80; ++trial) {
        cv::Mat1b mask(30 + trial % 40, 45 + trial % 23, uchar(0));
        std::uniform_int_distribution<int> px(0, mask.cols - 1), py(0, mask.rows - 1);
        if (trial % 4 == 3) { // twins: two equal squares, the tie
            mask(cv::Rect(2, 2, 8, 8)).setTo(255);
            mask(cv::Rect(20, 15, 8, 8)).setTo(255);
        } else {
            for (int k = 0; k < 2 + trial % 6; ++k)
                cv::circle(mask, {px(random), py(random)}, 1 + int(random() % 9), 255, -1);
            std::bernoulli_distribution speck(0.02 * (trial % 3));
            for (int y = 0; y < mask.rows; ++y)
                for (int x = 0; x < mask.cols; ++x)
                    if (speck(random))
                        mask(y, x) = 255;
        }
        std::vector<cv::Point> set;
        cv::findNonZero(mask, set);
        cv::Point seed(px(random), py(random)); // anywhere, often on no piece
        if (trial % 5 == 4)
            seed = cv::Point(-1, -1);
        else if (trial % 2 == 0 && !set.empty())
            seed = set[random() % set.size()]; // on a piece, often a small one

        seedPieces += seed.x >= 0 && mask(seed.y, seed.x) != 0;
        const cv::Mat1b ours = sub::keepOnePiece(mask, seed), theirs = sub::keepOnePieceByLabels(mask, seed);
        QVERIFY2(cv::countNonZero(ours != theirs) == 0, qPrintable(QStringLiteral("trial %1").arg(trial)));
    }
    QVERIFY(seedPieces > 10); // the seed's piece was asked for often enough to be tested
    // The seed's piece exactly half the largest is still the seed's; a pixel less, and not.
    cv::Mat1b halves(20, 40, uchar(0));
    halves(cv::Rect(1, 1, 8, 8)).setTo(255);   // 64 pixels
    halves(cv::Rect(20, 1, 4, 8)).setTo(255);  // 32, the seed's
    QCOMPARE(cv::countNonZero(sub::keepOnePiece(halves, {21, 2})), 32);
    halves(1, 20) = 0;
    QCOMPARE(cv::countNonZero(sub::keepOnePiece(halves, {21, 2})), 64);
}

QTEST_GUILESS_MAIN(TestSubdivideLevelSet)
#include "tst_subdivide_levelset.moc"
