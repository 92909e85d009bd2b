// SPDX-License-Identifier: GPL-3.0-or-later
// subdivide-levelset's automatic letter placement in reading order (the paper's first item of
// future work, §6; docs/placement.md) as the application uses it: the built module, found and
// loaded by the registry. The acceptance figures are measured on real MPEG-7 silhouettes copied
// into tests/data/silhouettes, with the class name as the word, after the plugin's own level-set
// growth from the placed letters: consecutive letters' clusters within 4 % of the container's
// larger side, coefficient of variation of the cluster areas, one connected cluster per letter.
//
// Set CALLIPACK_PLACEMENT_RENDER_DIR to a folder to get a picture of every placement there
// (container grey, clusters coloured, letters drawn, the reading path in red, numbers in blue).
#include <support/container_test_support.h>
#include <support/plugin_test_support.h>

#include <callipack/geometry/glyph_provider.h>
#include <callipack/geometry/path_utils.h>
#include <callipack/io/container_image.h>
#include <callipack/model/project.h>
#include <callipack/plugins/plugin_registry.h>
#include <callipack/stages/subdivision_run.h>
#include <callipack/stages/subdivider.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QPainter>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <vector>

using callipack::model::ConstraintCurve;
using callipack::model::Seed;
using callipack::plugins::PluginInfo;
using callipack::plugins::PluginRegistry;
using callipack::stages::PlacementInput;
using callipack::stages::SubdivisionInput;

using callipack::testing::drawnContainer;
using callipack::testing::silhouetteContainer;

namespace {

const QString kPluginId = QStringLiteral("subdivide-levelset");
const QString kFamily = QStringLiteral("DejaVu Sans");



/// A 700 × 700 elephant: body, head, ear, a trunk hanging down, four legs and a thin tail.
QImage elephant()
{
    return drawnContainer(QSize(700, 700), [](QPainter &p) {
        p.setRenderHint(QPainter::Antialiasing);
        p.drawEllipse(QPointF(390, 330), 200, 130);
        p.drawEllipse(QPointF(180, 260), 95, 95);
        p.drawEllipse(QPointF(250, 250), 70, 90);
        for (const int x : {250, 330, 460, 540})
            p.drawRoundedRect(QRectF(x - 28, 380, 56, 250), 10, 10);
        QPainterPath trunk;
        trunk.moveTo(120, 300);
        trunk.cubicTo(70, 380, 60, 480, 100, 580);
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(Qt::black, 44, Qt::SolidLine, Qt::RoundCap));
        p.drawPath(trunk);
        p.setPen(QPen(Qt::black, 10, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(585, 300), QPointF(630, 430));
    });
}

bool isInside(const QImage &container, QPointF p)
{
    const QPoint q(int(std::floor(p.x())), int(std::floor(p.y())));
    return container.rect().contains(q) && qGray(container.pixel(q)) < 128;
}

/// Labels of a subdivision as a flat vector (0 none, i + 1 letter i).
std::vector<int> labelVector(const QImage &labels)
{
    std::vector<int> out(size_t(labels.width()) * size_t(labels.height()));
    for (int y = 0; y < labels.height(); ++y) {
        const auto *row = reinterpret_cast<const quint16 *>(labels.constScanLine(y));
        for (int x = 0; x < labels.width(); ++x)
            out[size_t(y) * size_t(labels.width()) + size_t(x)] = row[x];
    }
    return out;
}

/// The acceptance figures of a labelling.
struct Figures {
    int pairs = 0;          ///< consecutive letter pairs
    int adjacentPairs = 0;  ///< … whose clusters are within 4 % of the larger side
    double worstGap = 0.0;  ///< largest gap between consecutive clusters, fraction of the side
    double areaCv = 0.0;    ///< coefficient of variation of the cluster areas
    int connected = 0;      ///< letters with exactly one 8-connected cluster
};

/// Steps from one letter to the next that start a new line of the text setting (down and back
/// to the left): their clusters need not touch (issue 14).
int lineReturns(const QVector<Seed> &seeds)
{
    int returns = 0;
    for (int i = 1; i < seeds.size(); ++i)
        returns += seeds[i].position.x() < seeds[i - 1].position.x() && seeds[i].position.y() > seeds[i - 1].position.y() ? 1 : 0;
    return returns;
}

Figures measure(const std::vector<int> &label, int w, int h, int n)
{
    Figures f;
    std::vector<double> area(size_t(n), 0.0);
    for (const int v : label)
        if (v > 0)
            area[size_t(v - 1)] += 1;
    double mean = 0, var = 0;
    for (const double a : area)
        mean += a;
    mean /= n;
    for (const double a : area)
        var += (a - mean) * (a - mean);
    f.areaCv = mean > 0 ? std::sqrt(var / n) / mean : 0.0;

    std::vector<bool> seen(label.size(), false);
    std::vector<int> pieces(size_t(n), 0);
    for (size_t s = 0; s < label.size(); ++s) {
        if (label[s] <= 0 || seen[s])
            continue;
        const int l = label[s];
        ++pieces[size_t(l - 1)];
        std::vector<size_t> stack{s};
        seen[s] = true;
        while (!stack.empty()) {
            const size_t p = stack.back();
            stack.pop_back();
            const int x = int(p % size_t(w)), y = int(p / size_t(w));
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int qx = x + dx, qy = y + dy;
                    if (qx < 0 || qy < 0 || qx >= w || qy >= h)
                        continue;
                    const size_t q = size_t(qy) * size_t(w) + size_t(qx);
                    if (label[q] == l && !seen[q]) {
                        seen[q] = true;
                        stack.push_back(q);
                    }
                }
        }
    }
    for (const int c : pieces)
        f.connected += c == 1;

    // Gap between consecutive clusters: nearest boundary pixels (pixels strictly between).
    const double side = std::max(w, h);
    for (int i = 1; i < n; ++i) {
        std::vector<QPoint> a, b;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const int v = label[size_t(y) * size_t(w) + size_t(x)];
                if (v != i && v != i + 1)
                    continue;
                bool edge = false;
                for (const QPoint d : {QPoint(1, 0), QPoint(-1, 0), QPoint(0, 1), QPoint(0, -1)}) {
                    const int qx = x + d.x(), qy = y + d.y();
                    edge = edge || qx < 0 || qy < 0 || qx >= w || qy >= h
                        || label[size_t(qy) * size_t(w) + size_t(qx)] != v;
                }
                if (edge)
                    (v == i ? a : b).push_back(QPoint(x, y));
            }
        double best = std::numeric_limits<double>::infinity();
        for (const QPoint &p : a)
            for (const QPoint &q : b)
                best = std::min(best, double(QPoint::dotProduct(p - q, p - q)));
        const double gap = a.empty() || b.empty() ? side : std::max(0.0, std::sqrt(best) - 1.0);
        ++f.pairs;
        f.adjacentPairs += gap <= 0.04 * side;
        f.worstGap = std::max(f.worstGap, gap / side);
    }
    return f;
}

/// Saves a picture of a placement when CALLIPACK_PLACEMENT_RENDER_DIR is set.
void render(const QString &name, const QImage &container, const std::vector<int> &label,
            const QVector<Seed> &seeds, const QVector<QPainterPath> &shapes)
{
    const QString folder = qEnvironmentVariable("CALLIPACK_PLACEMENT_RENDER_DIR");
    if (folder.isEmpty())
        return;
    QDir().mkpath(folder);
    QImage image(container.size(), QImage::Format_RGB32);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const int v = label.empty() ? 0 : label[size_t(y) * size_t(image.width()) + size_t(x)];
            const bool in = qGray(container.pixel(x, y)) < 128;
            image.setPixel(x, y, v > 0 ? QColor::fromHsv((v * 67) % 360, 90, 235).rgb()
                                       : in ? qRgb(160, 160, 160) : qRgb(255, 255, 255));
        }
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 0, 0, 200));
    for (int i = 0; i < seeds.size(); ++i) {
        p.save();
        p.setTransform(callipack::geometry::seedTransform(seeds[i],
                                                          shapes[i].boundingRect().center()));
        p.drawPath(shapes[i]);
        p.restore();
    }
    p.setPen(QPen(QColor(200, 0, 0), 2));
    for (int i = 1; i < seeds.size(); ++i)
        p.drawLine(seeds[i - 1].position, seeds[i].position);
    QFont font;
    font.setPixelSize(std::max(10, image.height() / 30));
    font.setBold(true);
    p.setFont(font);
    p.setPen(Qt::blue);
    for (int i = 0; i < seeds.size(); ++i)
        p.drawText(seeds[i].position + QPointF(4, -4), QString::number(i + 1));
    p.end();
    image.save(folder + QLatin1Char('/') + name + QStringLiteral(".png"));
}

} // namespace

class TestReadingOrderPlacement : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void declaresPlacementParameters();
    void realSilhouettes_data();
    void realSilhouettes();
    void pooledFigures();
    void protrusionsReceiveLetters();
    void readsAlongBars_data();
    void readsAlongBars();
    void aWordAlongABodyReadsInOneLine();
    void readsRowsTopToBottom();
    void noLineEndsWhereTheLineAboveBegins();
    void wordsStayTogether();
    void lineBreaksReadRowsLikeText();
    void spreadsOverSeparateParts();
    void avoidsExclusions();
    void thinPartsAreDrawnFromTheContainer();
    void thinPartsOfARealSilhouette();
    void noThinPartsInARoundShape();
    void thinPartsOffPacksEveryPart();
    void allThinShapeKeepsItsParts();
    void earlierAutomaticExclusionsAreReplaced();
    void isDeterministic();
    void refusesImpossibleInput_data();
    void refusesImpossibleInput();
    void noLettersNoSeeds();
    void honoursCancel();
    void isFastEnough();

private:
    QVector<QPainterPath> shapes(const QString &word) const;
    QVector<Seed> place(const QImage &container, const QVector<QPainterPath> &letters,
                        const QVector<ConstraintCurve> &constraints = {},
                        const QVariantMap &parameters = {},
                        const callipack::stages::TextLayout &text = {}) const;
    /// The placement with the plugin's defaults (thin parts left out).
    callipack::stages::PlacementResult placeWhole(const QImage &container, const QVector<QPainterPath> &letters,
                                                  const QVariantMap &parameters = {}) const;
    std::vector<int> grow(const QImage &container, const QVector<Seed> &seeds,
                          const QVector<QPainterPath> &letters, int iterations,
                          QVector<Seed> *relaxed = nullptr) const;
    void checkSeeds(const QImage &container, const QVector<Seed> &seeds,
                    const QVector<QPainterPath> &letters) const;

    PluginRegistry m_registry;
    callipack::stages::Subdivider *m_subdivider = nullptr;
    callipack::geometry::GlyphProvider m_glyphs;
    // Pooled over the real silhouettes.
    int m_pairs = 0;
    int m_adjacentPairs = 0;
    double m_worstCv = 0.0;
    int m_letters = 0;
    int m_connected = 0;
    int m_rows = 0;
};

void TestReadingOrderPlacement::initTestCase()
{
    m_registry.discover({QStringLiteral(CALLIPACK_BUILT_PLUGIN_DIR)}, false);
    const PluginInfo *info = m_registry.info(kPluginId);
    QVERIFY2(info, CALLIPACK_BUILT_PLUGIN_DIR);
    QVERIFY2(info->status == PluginInfo::Status::Loaded, qPrintable(info->error));
    m_subdivider = m_registry.subdivider(kPluginId);
    QVERIFY(m_subdivider);
    QString error;
    QVERIFY2(m_glyphs.fontFile(kFamily, &error), qPrintable(error));
}

QVector<QPainterPath> TestReadingOrderPlacement::shapes(const QString &word) const
{
    QVector<QPainterPath> out;
    for (const QChar c : word) {
        QString error;
        const auto glyph = m_glyphs.outline(kFamily, c.unicode(), &error);
        if (!glyph)
            qFatal("%s", qPrintable(error));
        out.push_back(glyph->path);
    }
    return out;
}

QVector<Seed> TestReadingOrderPlacement::place(const QImage &container,
                                               const QVector<QPainterPath> &letters,
                                               const QVector<ConstraintCurve> &constraints,
                                               const QVariantMap &parameters,
                                               const callipack::stages::TextLayout &text) const
{
    // As the application does: the schema's defaults overridden by the given values.
    // The placement itself is tested on the whole shape: thin parts are left in unless a test
    // asks for them (thinPartsAreDrawnFromTheContainer and after).
    QVariantMap given = parameters;
    if (!given.contains(QStringLiteral("thinParts")))
        given.insert(QStringLiteral("thinParts"), 0.0);
    QString error;
    const auto resolved = m_registry.info(kPluginId)->parameters.resolve(given, &error);
    if (!resolved)
        qFatal("parameters refused: %s", qPrintable(error));
    PlacementInput input;
    input.container = container;
    input.letterShapes = letters;
    input.constraints = constraints;
    input.text = text;
    callipack::stages::SimpleProgress progress;
    return m_subdivider->placeLetters(input, *resolved, progress).seeds;
}

std::vector<int> TestReadingOrderPlacement::grow(const QImage &container,
                                                 const QVector<Seed> &seeds,
                                                 const QVector<QPainterPath> &letters,
                                                 int iterations, QVector<Seed> *relaxed) const
{
    SubdivisionInput input;
    input.container = container;
    input.seeds = seeds;
    input.letterShapes = letters;
    input.iterations = iterations;
    QString error;
    const auto resolved = m_registry.info(kPluginId)->parameters.resolve({}, &error);
    callipack::stages::SimpleProgress progress;
    const callipack::stages::SubdivisionResult result =
        m_subdivider->subdivide(input, *resolved, progress);
    if (relaxed)
        *relaxed = result.seeds;
    return labelVector(result.labels);
}

void TestReadingOrderPlacement::checkSeeds(const QImage &container, const QVector<Seed> &seeds,
                                           const QVector<QPainterPath> &letters) const
{
    QCOMPARE(seeds.size(), letters.size());
    QImage ink(container.size(), QImage::Format_Grayscale8);
    for (int i = 0; i < seeds.size(); ++i) {
        const Seed &s = seeds[i];
        QVERIFY2(isInside(container, s.position), qPrintable(QString::number(i)));
        QCOMPARE(s.angle, 0.0); // upright letters read best
        QVERIFY(s.scale > 0.0 && std::isfinite(s.scale));
        // The placed letter lies (almost) inside the container.
        ink.fill(0);
        QPainter p(&ink);
        p.setPen(Qt::NoPen);
        p.setBrush(Qt::white);
        p.setTransform(callipack::geometry::seedTransform(s, letters[i].boundingRect().center()));
        p.drawPath(letters[i]);
        p.end();
        int total = 0, outside = 0;
        for (int y = 0; y < ink.height(); ++y) {
            const uchar *row = ink.constScanLine(y);
            for (int x = 0; x < ink.width(); ++x)
                if (row[x] > 127) {
                    ++total;
                    outside += qGray(container.pixel(x, y)) >= 128;
                }
        }
        QVERIFY2(total == 0 || outside <= 0.05 * total,
                 qPrintable(QStringLiteral("letter %1: %2 of %3 pixels outside")
                                .arg(i)
                                .arg(outside)
                                .arg(total)));
    }
}

void TestReadingOrderPlacement::declaresPlacementParameters()
{
    const callipack::stages::ParameterSchema &schema = m_registry.info(kPluginId)->parameters;
    const auto *iterations = schema.find(QStringLiteral("placementIterations"));
    QVERIFY(iterations);
    QCOMPARE(iterations->type, callipack::stages::ParameterSpec::Type::Int);
    QCOMPARE(iterations->defaultValue, QVariant(30));
    const auto *resolution = schema.find(QStringLiteral("placementResolution"));
    QVERIFY(resolution);
    QCOMPARE(resolution->type, callipack::stages::ParameterSpec::Type::Int);
    QCOMPARE(resolution->defaultValue, QVariant(160));
    const auto *fill = schema.find(QStringLiteral("placementFill"));
    QVERIFY(fill);
    QCOMPARE(fill->type, callipack::stages::ParameterSpec::Type::Double);
    QCOMPARE(fill->defaultValue, QVariant(0.5));
    const auto *lineBreaks = schema.find(QStringLiteral("placementLineBreaks"));
    QVERIFY(lineBreaks);
    QCOMPARE(lineBreaks->type, callipack::stages::ParameterSpec::Type::Bool);
    QCOMPARE(lineBreaks->defaultValue, QVariant(false));

    // The schema the module carries is the one in the source tree.
    const QString mismatch = callipack::testing::schemaMatchesSource(
        m_registry, QStringLiteral("subdivide-levelset"), QStringLiteral(CALLIPACK_SUBDIVIDE_LEVELSET_JSON));
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
}

void TestReadingOrderPlacement::realSilhouettes_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("word");
    const QStringList files = QDir(QStringLiteral(CALLIPACK_TEST_DATA "/silhouettes"))
                                  .entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
    QVERIFY(!files.isEmpty());
    for (const QString &file : files) {
        // MPEG-7 names are <class>-<number>.png; the class name is the word.
        const QString word = file.section(QLatin1Char('-'), 0, 0).toLower();
        QTest::newRow(qPrintable(file)) << file << word;
    }
}

void TestReadingOrderPlacement::realSilhouettes()
{
    QFETCH(QString, file);
    QFETCH(QString, word);
    const QImage container = silhouetteContainer(file);
    const QVector<QPainterPath> letters = shapes(word);

    QElapsedTimer timer;
    timer.start();
    const QVector<Seed> seeds = place(container, letters);
    const double placeMs = timer.nsecsElapsed() / 1e6;
    checkSeeds(container, seeds, letters);
    if (QTest::currentTestFailed())
        return;

    // The acceptance figures after the level-set growth from the placed letters.
    const std::vector<int> grown = grow(container, seeds, letters, 0);
    const Figures f = measure(grown, container.width(), container.height(), int(seeds.size()));
    render(QFileInfo(file).completeBaseName(), container, grown, seeds, letters);
    // For information: after ten relaxation steps of the subdivision.
    QVector<Seed> relaxed;
    const std::vector<int> settled = grow(container, seeds, letters, 10, &relaxed);
    const Figures r = measure(settled, container.width(), container.height(), int(seeds.size()));
    render(QFileInfo(file).completeBaseName() + QStringLiteral("-relaxed"), container, settled,
           relaxed, letters);
    qDebug("%-13s %-7s %4dx%-4d adjacent %d/%d (worst gap %.3f) cv %.2f connected %d/%d "
           "%.0f ms | after 10 steps: adjacent %d/%d cv %.2f connected %d/%d",
           qPrintable(file), qPrintable(word), container.width(), container.height(),
           f.adjacentPairs, f.pairs, f.worstGap, f.areaCv, f.connected, int(seeds.size()),
           placeMs, r.adjacentPairs, r.pairs, r.areaCv, r.connected, int(seeds.size()));

    // Set as text (issue 14), consecutive letters touch along a line, not across a line break.
    const int returns = lineReturns(seeds);
    m_pairs += f.pairs - returns;
    m_adjacentPairs += std::min(f.adjacentPairs, f.pairs - returns);
    m_worstCv = std::max(m_worstCv, f.areaCv);
    m_letters += int(seeds.size());
    m_connected += f.connected;
    ++m_rows;

    // Per silhouette, a little slack against the pooled targets checked below.
    QVERIFY2(f.adjacentPairs >= f.pairs - returns - 1, qPrintable(QStringLiteral("%1 of %2 pairs adjacent, %3 line breaks")
                                                                      .arg(f.adjacentPairs)
                                                                      .arg(f.pairs)
                                                                      .arg(returns)));
    // Lines of one type size fill a shape less evenly than free sites did (0.5 before issue 14;
    // docs/placement.md "Texts" has the figures).
    QVERIFY2(f.areaCv <= 0.7, qPrintable(QString::number(f.areaCv)));
    QCOMPARE(f.connected, int(seeds.size()));
}

void TestReadingOrderPlacement::pooledFigures()
{
    if (m_rows == 0)
        QSKIP("realSilhouettes did not run");
    qDebug("pooled over %d silhouettes: %d/%d consecutive pairs adjacent (%.1f %%), worst cv "
           "%.2f, %d/%d letters with one connected cluster",
           m_rows, m_adjacentPairs, m_pairs, 100.0 * m_adjacentPairs / std::max(1, m_pairs),
           m_worstCv, m_connected, m_letters);
    QVERIFY(m_adjacentPairs >= 0.9 * m_pairs);
    QVERIFY(m_worstCv <= 0.7);
    QCOMPARE(m_connected, m_letters);
}

void TestReadingOrderPlacement::protrusionsReceiveLetters()
{
    const QImage container = elephant();
    const QVector<QPainterPath> letters = shapes(QStringLiteral("elephant"));
    const QVector<Seed> seeds = place(container, letters);
    checkSeeds(container, seeds, letters);
    if (QTest::currentTestFailed())
        return;
    // Set as text (issue 14), "elephant" reads in two lines across the body, "eleph / ant":
    // each step goes right along a line or back to the start of the next. The legs and the
    // trunk are grown into by the letters beside them (they hold no letter of their own: a known
    // gap, docs/placement.md "Texts"); every cluster stays one piece.
    for (int i = 1; i < seeds.size(); ++i) {
        const QPointF step = seeds[i].position - seeds[i - 1].position;
        QVERIFY2((step.x() > 0 && std::abs(step.y()) < 30) || (step.y() > 60 && step.x() < 0),
                 qPrintable(QStringLiteral("step %1: (%2, %3)").arg(i).arg(step.x()).arg(step.y())));
    }
    QCOMPARE(lineReturns(seeds), 1);
    const std::vector<int> grown = grow(container, seeds, letters, 0);
    render(QStringLiteral("elephant"), container, grown, seeds, letters);
    const Figures f = measure(grown, container.width(), container.height(), int(seeds.size()));
    qDebug("elephant: adjacent %d/%d, cv %.2f, connected %d/%d", f.adjacentPairs, f.pairs,
           f.areaCv, f.connected, int(seeds.size()));
    QVERIFY(f.adjacentPairs >= f.pairs - lineReturns(seeds));
    QVERIFY(f.areaCv <= 0.5);
    QCOMPARE(f.connected, int(seeds.size()));
}

void TestReadingOrderPlacement::readsAlongBars_data()
{
    QTest::addColumn<QSize>("size");
    QTest::addColumn<bool>("wide");
    QTest::newRow("wide bar reads left to right") << QSize(700, 140) << true;
    QTest::newRow("tall bar reads in short lines") << QSize(140, 700) << false;
}

void TestReadingOrderPlacement::readsAlongBars()
{
    QFETCH(QSize, size);
    QFETCH(bool, wide);
    const QImage container = drawnContainer(
        size, [&](QPainter &p) { p.drawRect(QRect(QPoint(10, 10), size - QSize(20, 20))); });
    const QVector<QPainterPath> letters = shapes(QStringLiteral("reading"));
    const QVector<Seed> seeds = place(container, letters);
    checkSeeds(container, seeds, letters);
    // Wide: one line, left to right. Tall: short lines from the top, each step right along a
    // line or back to the start of the line below (a text set in a narrow column).
    for (int i = 1; i < seeds.size(); ++i) {
        const QPointF step = seeds[i].position - seeds[i - 1].position;
        if (wide)
            QVERIFY2(step.x() > 0 && std::abs(step.y()) < 20, qPrintable(QString::number(i)));
        else
            QVERIFY2((step.x() > 0 && std::abs(step.y()) < 20) || (step.y() > 40 && step.x() < 0),
                     qPrintable(QString::number(i)));
    }
}

void TestReadingOrderPlacement::aWordAlongABodyReadsInOneLine()
{
    // A horse-like body with a neck and head rising high on the right (docs/placement.md, "One
    // line along the body"): measured against a band from the ears to the belly, one line lost to
    // two ("hor" over "se", read as "sheor"). The word is set in one line along the body: every
    // step goes right and stays level, and every letter is in the body.
    const QImage container = drawnContainer(QSize(640, 360), [](QPainter &p) {
        p.drawRect(QRect(60, 150, 420, 130));  // body
        p.drawRect(QRect(430, 70, 60, 100));   // neck
        p.drawRect(QRect(430, 30, 160, 60));   // head
    });
    const QVector<QPainterPath> letters = shapes(QStringLiteral("horse"));
    const QVector<Seed> seeds = place(container, letters);
    checkSeeds(container, seeds, letters);
    for (int i = 0; i < seeds.size(); ++i) {
        const QPointF at = seeds[i].position;
        QVERIFY2(at.y() > 150 && at.y() < 280,
                 qPrintable(QStringLiteral("letter %1 at (%2, %3), not in the body").arg(i).arg(at.x()).arg(at.y())));
        if (i == 0)
            continue;
        const QPointF step = at - seeds[i - 1].position;
        QVERIFY2(step.x() > 0 && std::abs(step.y()) < 25,
                 qPrintable(QStringLiteral("step %1: (%2, %3)").arg(i).arg(step.x()).arg(step.y())));
    }
}

void TestReadingOrderPlacement::noLineEndsWhereTheLineAboveBegins()
{
    // A giraffe-like staircase: the head high on the right, the neck below it to its left, the
    // body below both. "fre" in the head and "edom" along the neck read "edomfre" — the neck's
    // line ends where the head's begins and continues it for a reader (docs/placement.md,
    // "Staircases"). Every line of the setting (seeds stepping back against the reading
    // direction begin one) reaches under the line above it.
    const QImage container = drawnContainer(QSize(640, 380), [](QPainter &p) {
        p.drawRect(QRect(420, 20, 170, 70));  // head
        p.drawRect(QRect(230, 85, 200, 80));  // neck
        p.drawRect(QRect(40, 160, 420, 190)); // body
    });
    const QString text = QStringLiteral("freedom and slavery");
    const QVector<callipack::model::Letter> letters = callipack::model::lettersForText(text);
    const callipack::stages::TextLayout layout = callipack::stages::textLayoutOf(letters);
    QString word;
    for (const callipack::model::Letter &l : letters)
        word.append(QChar(char16_t(l.character)));
    const QVector<QPainterPath> shapesOf = shapes(word);
    const QVector<Seed> seeds = place(container, shapesOf, {}, {}, layout);
    checkSeeds(container, seeds, shapesOf);
    std::vector<std::pair<double, double>> lines; // each line's leftmost and rightmost seed
    QString read;
    for (int i = 0; i < seeds.size(); ++i) {
        const double x = seeds[i].position.x();
        if (i == 0 || x < seeds[i - 1].position.x()) {
            lines.push_back({x, x});
            read += QLatin1Char('/');
        }
        lines.back().first = std::min(lines.back().first, x);
        lines.back().second = std::max(lines.back().second, x);
        read += word[i];
    }
    for (size_t k = 1; k < lines.size(); ++k)
        QVERIFY2(lines[k].second > lines[k - 1].first,
                 qPrintable(QStringLiteral("line %1 ends at x %2, before line %3 begins at %4: %5")
                                .arg(k).arg(lines[k].second).arg(k - 1).arg(lines[k - 1].first).arg(read)));
}

void TestReadingOrderPlacement::readsRowsTopToBottom()
{
    // A square holds a word in lines: the first letter is in the top left quarter, the last in
    // the bottom half, and no step goes up by more than a letter's spacing.
    const QImage container =
        drawnContainer(QSize(400, 400), [](QPainter &p) { p.drawRect(QRect(20, 20, 360, 360)); });
    const QVector<QPainterPath> letters = shapes(QStringLiteral("sentence"));
    const QVector<Seed> seeds = place(container, letters);
    checkSeeds(container, seeds, letters);
    QVERIFY(seeds.first().position.x() < 200 && seeds.first().position.y() < 200);
    QVERIFY(seeds.last().position.y() > 200);
    const double spacing = 360.0 / std::sqrt(double(seeds.size()));
    for (int i = 1; i < seeds.size(); ++i)
        QVERIFY(seeds[i].position.y() > seeds[i - 1].position.y() - 0.5 * spacing);
    const std::vector<int> grown = grow(container, seeds, letters, 0);
    render(QStringLiteral("square"), container, grown, seeds, letters);
    const Figures f = measure(grown, container.width(), container.height(), int(seeds.size()));
    // Consecutive letters touch except where a line ends and the next begins.
    int returns = 0;
    for (int i = 1; i < seeds.size(); ++i)
        returns += seeds[i].position.x() < seeds[i - 1].position.x() ? 1 : 0;
    QVERIFY(returns >= 1);
    QVERIFY2(f.adjacentPairs >= f.pairs - returns, qPrintable(QStringLiteral("%1 of %2 pairs touch, %3 line returns").arg(f.adjacentPairs).arg(f.pairs).arg(returns)));
}

void TestReadingOrderPlacement::wordsStayTogether()
{
    // Issue 14: a reader must tell where a word ends. Two humps over a body: "ab cdef" on two
    // lines could start with "a" in one hump and "b" in the other, a word in pieces across the
    // gap ("w … i … ld" along a horse's back) — the split cost 1 + 1 per letter width of the
    // gap did that; at 1 + 3 per letter width (the default) the text takes one line along the
    // body, and no word's consecutive letters stand on either side of the gap.
    const QImage container = drawnContainer(QSize(600, 300), [](QPainter &p) {
        p.drawRect(QRect(20, 150, 560, 130));
        p.drawRect(QRect(40, 40, 220, 110));
        p.drawRect(QRect(340, 40, 220, 110));
    });
    for (const QString &text : {QStringLiteral("ab cdef"), QStringLiteral("we walk home")}) {
        QVector<QPainterPath> letters;
        callipack::stages::TextLayout layout;
        int word = 0;
        for (const QString &w : text.split(QLatin1Char(' '))) {
            for (const QChar c : w) {
                // In the first of the default typefaces, as a project places its letters.
                QString error;
                const auto glyph = m_glyphs.outline(QStringLiteral("URW Bookman:bold"), c.unicode(), &error);
                QVERIFY2(glyph, qPrintable(error));
                letters << glyph->path;
                layout.words << word;
            }
            ++word;
        }
        // With the defaults, as the editor and the command line place (thin parts left out).
        const QVector<Seed> seeds = place(container, letters, {}, {{QStringLiteral("thinParts"), 0.5}}, layout);
        QCOMPARE(seeds.size(), letters.size());
        for (int i = 1; i < seeds.size(); ++i) {
            if (layout.words[i] != layout.words[i - 1])
                continue;
            const QPointF a = seeds[i - 1].position, b = seeds[i].position;
            const bool across = a.y() < 150 && b.y() < 150 && std::min(a.x(), b.x()) < 260 && std::max(a.x(), b.x()) > 340;
            QVERIFY2(!across, qPrintable(QStringLiteral("%1: letters %2 and %3 of one word on either side of the gap").arg(text).arg(i - 1).arg(i)));
        }
    }
}

void TestReadingOrderPlacement::lineBreaksReadRowsLikeText()
{
    // With line breaks, a wide rectangle holds "sentence" in rows read left to right: every
    // step goes right along a row, or down and back to the start of the next row.
    const QImage container =
        drawnContainer(QSize(440, 240), [](QPainter &p) { p.drawRect(QRect(20, 20, 400, 200)); });
    const QVector<QPainterPath> letters = shapes(QStringLiteral("sentence"));
    const QVector<Seed> seeds =
        place(container, letters, {}, {{QStringLiteral("placementLineBreaks"), true}});
    checkSeeds(container, seeds, letters);
    const double spacing = std::sqrt(400.0 * 200.0 / double(seeds.size()));
    int newLines = 0;
    for (int i = 1; i < seeds.size(); ++i) {
        const QPointF step = seeds[i].position - seeds[i - 1].position;
        if (step.x() > 0 && std::abs(step.y()) < 0.5 * spacing)
            continue; // along the row
        QVERIFY2(step.x() < 0 && step.y() >= 0.5 * spacing, qPrintable(QString::number(i)));
        ++newLines;
    }
    QVERIFY(newLines >= 1);
    render(QStringLiteral("lines"), container, grow(container, seeds, letters, 0), seeds, letters);
}

void TestReadingOrderPlacement::spreadsOverSeparateParts()
{
    // Two discs, the left one with twice the area: six letters split four to two, read left
    // to right.
    const QImage container = drawnContainer(QSize(600, 300), [](QPainter &p) {
        p.drawEllipse(QPointF(170, 150), 130, 130);
        p.drawEllipse(QPointF(470, 150), 92, 92);
    });
    const QVector<QPainterPath> letters = shapes(QStringLiteral("planet"));
    const QVector<Seed> seeds = place(container, letters);
    checkSeeds(container, seeds, letters);
    const int left = int(std::count_if(seeds.begin(), seeds.end(),
                                       [](const Seed &s) { return s.position.x() < 330; }));
    QCOMPARE(left, 4);
    for (int i = 0; i < 4; ++i)
        QVERIFY(seeds[i].position.x() < 330);
}

void TestReadingOrderPlacement::avoidsExclusions()
{
    const QImage container =
        drawnContainer(QSize(500, 300), [](QPainter &p) { p.drawRect(QRect(10, 10, 480, 280)); });
    ConstraintCurve exclusion;
    exclusion.kind = ConstraintCurve::Kind::Exclusion;
    exclusion.polygon = QPolygonF(QRectF(150, 0, 200, 300));
    const QVector<QPainterPath> letters = shapes(QStringLiteral("gap"));
    const QVector<Seed> seeds = place(container, letters, {exclusion});
    checkSeeds(container, seeds, letters);
    for (const Seed &s : seeds)
        QVERIFY(!exclusion.polygon.boundingRect().adjusted(-5, 0, 5, 0).contains(s.position));
}

callipack::stages::PlacementResult TestReadingOrderPlacement::placeWhole(const QImage &container,
                                                                        const QVector<QPainterPath> &letters,
                                                                        const QVariantMap &parameters) const
{
    QString error;
    const auto resolved = m_registry.info(kPluginId)->parameters.resolve(parameters, &error);
    if (!resolved)
        qFatal("parameters refused: %s", qPrintable(error));
    PlacementInput input;
    input.container = container;
    input.letterShapes = letters;
    callipack::stages::SimpleProgress progress;
    return m_subdivider->placeLetters(input, *resolved, progress);
}

namespace {

/// A 640 × 480 animal: a body, a head on a short neck, four legs 16 px wide and a tail 8 px wide.
QImage leggedAnimal()
{
    return drawnContainer(QSize(640, 480), [](QPainter &p) {
        p.drawRect(QRect(120, 100, 380, 150));  // body
        p.drawRect(QRect(470, 40, 110, 100));   // head
        for (const int x : {140, 190, 420, 470})
            p.drawRect(QRect(x, 240, 16, 200)); // legs
        p.drawRect(QRect(40, 120, 90, 8));      // tail
    });
}

/// Pixels of `container`'s inside covered by the automatic exclusion curves.
int excludedInside(const QImage &container, const QVector<QPolygonF> &curves, const QRect &area)
{
    QImage covered(container.size(), QImage::Format_Grayscale8);
    covered.fill(0);
    QPainter p(&covered);
    p.setPen(Qt::NoPen);
    p.setBrush(Qt::white);
    for (const QPolygonF &c : curves)
        p.drawPolygon(c);
    p.end();
    int count = 0;
    for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x)
            count += qGray(container.pixel(x, y)) < 128 && qGray(covered.pixel(x, y)) > 127;
    return count;
}

} // namespace

void TestReadingOrderPlacement::thinPartsAreDrawnFromTheContainer()
{
    // Legs and a tail far narrower than a letter (issue 13, item 2 b): each becomes an exclusion
    // curve, no letter is placed in them, and the body and head — wide enough — are packed.
    const QImage container = leggedAnimal();
    const QVector<QPainterPath> letters = shapes(QStringLiteral("horse"));
    const callipack::stages::PlacementResult result = placeWhole(container, letters);
    QCOMPARE(result.seeds.size(), letters.size());
    QCOMPARE(result.exclusions.size(), 5);
    QVERIFY(!result.notes.isEmpty());
    for (const int x : {140, 190, 420, 470}) {
        const QRect leg(x, 260, 16, 180); // below the body, where the leg is only a leg
        QCOMPARE(excludedInside(container, result.exclusions, leg), leg.width() * leg.height());
    }
    const QRect tail(40, 120, 70, 8);
    QCOMPARE(excludedInside(container, result.exclusions, tail), tail.width() * tail.height());
    QCOMPARE(excludedInside(container, result.exclusions, QRect(130, 110, 360, 120)), 0); // body
    QCOMPARE(excludedInside(container, result.exclusions, QRect(480, 50, 90, 80)), 0);    // head
    for (const Seed &s : result.seeds)
        QVERIFY2(s.position.y() < 250 && s.position.x() > 120,
                 qPrintable(QStringLiteral("a letter at (%1, %2)").arg(s.position.x()).arg(s.position.y())));
    // The head holds a letter: no large part is left without one.
    QVERIFY(std::any_of(result.seeds.cbegin(), result.seeds.cend(), [](const Seed &s) {
        return QRectF(470, 40, 110, 100).contains(s.position);
    }));
}

void TestReadingOrderPlacement::thinPartsOfARealSilhouette()
{
    // cattle-2's legs are thin; whatever is left out, no letter stands in it.
    const QImage container = silhouetteContainer(QStringLiteral("cattle-2.png"));
    const QVector<QPainterPath> letters = shapes(QStringLiteral("cattle"));
    const callipack::stages::PlacementResult result = placeWhole(container, letters);
    QVERIFY(!result.exclusions.isEmpty());
    for (const Seed &s : result.seeds)
        for (const QPolygonF &c : result.exclusions)
            QVERIFY(!c.containsPoint(s.position, Qt::OddEvenFill));
    checkSeeds(container, result.seeds, letters);
    QCOMPARE(placeWhole(container, letters).exclusions, result.exclusions); // deterministic
}

void TestReadingOrderPlacement::noThinPartsInARoundShape()
{
    const QImage container = drawnContainer(QSize(400, 400), [](QPainter &p) {
        p.setRenderHint(QPainter::Antialiasing);
        p.drawEllipse(QPointF(200, 200), 180, 160);
    });
    QVERIFY(placeWhole(container, shapes(QStringLiteral("round"))).exclusions.isEmpty());
}

void TestReadingOrderPlacement::thinPartsOffPacksEveryPart()
{
    const callipack::stages::PlacementResult result
        = placeWhole(leggedAnimal(), shapes(QStringLiteral("horse")), {{QStringLiteral("thinParts"), 0.0}});
    QVERIFY(result.exclusions.isEmpty());
    QVERIFY(result.notes.isEmpty());
}

void TestReadingOrderPlacement::allThinShapeKeepsItsParts()
{
    // A shape that is nothing but thin bars: leaving them out would leave nothing to pack, so
    // they stay, and the letters go into them.
    const QImage container = drawnContainer(QSize(400, 300), [](QPainter &p) {
        for (const int y : {40, 120, 200})
            p.drawRect(QRect(20, y, 360, 12));
        p.drawRect(QRect(20, 40, 12, 172));
    });
    const callipack::stages::PlacementResult result = placeWhole(container, shapes(QStringLiteral("bars")));
    QVERIFY(result.exclusions.isEmpty());
    QCOMPARE(result.seeds.size(), 4);
}

void TestReadingOrderPlacement::earlierAutomaticExclusionsAreReplaced()
{
    // The host's side: placing again drops the automatic curves of the last placement (not the
    // designer's) and stores the new ones, marked automatic.
    callipack::model::ProjectData data;
    data.container = leggedAnimal();
    for (const QChar c : QStringLiteral("horse")) {
        callipack::model::Letter l;
        l.character = c.unicode();
        data.letters.append(l);
    }
    ConstraintCurve designers;
    designers.kind = ConstraintCurve::Kind::ForcedCluster;
    designers.polygon = QPolygonF(QRectF(200, 120, 40, 40));
    ConstraintCurve stale;
    stale.kind = ConstraintCurve::Kind::Exclusion;
    stale.polygon = QPolygonF(QRectF(300, 120, 40, 40));
    stale.automatic = true;
    data.constraints = {designers, stale};
    QString error;
    const auto resolved = m_registry.info(kPluginId)->parameters.resolve({}, &error);
    QVERIFY(resolved);
    callipack::stages::SimpleProgress progress;
    const auto result = callipack::stages::placeLettersInto(data, shapes(QStringLiteral("horse")), *m_subdivider,
                                                            *resolved, progress);
    QCOMPARE(data.constraints.size(), 1 + result.exclusions.size());
    QCOMPARE(data.constraints.first(), designers);
    for (int i = 1; i < data.constraints.size(); ++i) {
        QVERIFY(data.constraints[i].automatic);
        QCOMPARE(data.constraints[i].kind, ConstraintCurve::Kind::Exclusion);
        QCOMPARE(data.constraints[i].polygon, result.exclusions[i - 1]);
    }
}

void TestReadingOrderPlacement::isDeterministic()
{
    const QImage container = silhouetteContainer(QStringLiteral("cattle-2.png"));
    const QVector<QPainterPath> letters = shapes(QStringLiteral("cattle"));
    QCOMPARE(place(container, letters), place(container, letters));
}

void TestReadingOrderPlacement::refusesImpossibleInput_data()
{
    QTest::addColumn<QImage>("container");
    QTest::addColumn<QString>("word");
    QTest::addColumn<QVariantMap>("parameters");
    QTest::addColumn<QString>("message");
    QTest::newRow("empty container")
        << drawnContainer(QSize(100, 100), [](QPainter &) {}) << QStringLiteral("abc")
        << QVariantMap() << QStringLiteral("empty");
    // 10 × 10 = 100 inside pixels: room for five letters at 20 pixels each.
    QTest::newRow("more letters than room")
        << drawnContainer(QSize(40, 40), [](QPainter &p) { p.drawRect(QRect(10, 10, 10, 10)); })
        << QStringLiteral("sixsix") << QVariantMap() << QStringLiteral("at most 5 letters");
    QTest::newRow("bad parameter")
        << drawnContainer(QSize(100, 100), [](QPainter &p) { p.drawRect(QRect(10, 10, 80, 80)); })
        << QStringLiteral("abc") << QVariantMap{{QStringLiteral("placementFill"), 3.0}}
        << QStringLiteral("placementFill");
}

void TestReadingOrderPlacement::refusesImpossibleInput()
{
    QFETCH(QImage, container);
    QFETCH(QString, word);
    QFETCH(QVariantMap, parameters);
    QFETCH(QString, message);
    PlacementInput input;
    input.container = container;
    input.letterShapes = shapes(word);
    callipack::stages::SimpleProgress progress;
    try {
        m_subdivider->placeLetters(input, parameters, progress);
        QFAIL("no StageError");
    } catch (const callipack::stages::StageError &e) {
        QVERIFY2(e.message().contains(message), qPrintable(e.message()));
    }
}

void TestReadingOrderPlacement::noLettersNoSeeds()
{
    const QImage container =
        drawnContainer(QSize(100, 100), [](QPainter &p) { p.drawRect(QRect(10, 10, 80, 80)); });
    QVERIFY(place(container, {}).isEmpty());
}

void TestReadingOrderPlacement::honoursCancel()
{
    PlacementInput input;
    input.container = silhouetteContainer(QStringLiteral("cattle-2.png"));
    input.letterShapes = shapes(QStringLiteral("cattle"));
    callipack::stages::SimpleProgress progress;
    progress.cancel();
    QVERIFY_THROWS_EXCEPTION(callipack::stages::Canceled,
                             m_subdivider->placeLetters(input, {}, progress));

    // Issue 16: a long text's setting in lines (seconds for 600 letters in the heart, all line
    // counts' programmes) stops soon after a cancel, not when every programme is done.
    PlacementInput text;
    text.container = silhouetteContainer(QStringLiteral("Heart-1.png"));
    const QStringList words = QStringLiteral("love is patient love is kind").split(QLatin1Char(' '));
    for (int w = 0; text.letterShapes.size() < 600; ++w) {
        for (const QPainterPath &letter : shapes(words[w % words.size()])) {
            text.letterShapes << letter;
            text.text.words << w;
        }
    }
    QVariantMap given{{QStringLiteral("thinParts"), 0.0}};
    QString error;
    const auto resolved = m_registry.info(kPluginId)->parameters.resolve(given, &error);
    QVERIFY2(resolved, qPrintable(error));
    QElapsedTimer sinceCancel;
    callipack::stages::SimpleProgress *self = nullptr;
    callipack::stages::SimpleProgress late([&](double, const QString &) {
        if (!sinceCancel.isValid()) {
            sinceCancel.start();
            self->cancel();
        }
    });
    self = &late;
    QVERIFY_THROWS_EXCEPTION(callipack::stages::Canceled, m_subdivider->placeLetters(text, *resolved, late));
    QVERIFY(sinceCancel.isValid());
    QVERIFY2(sinceCancel.elapsed() <= 500, qPrintable(QStringLiteral("%1 ms after the cancel").arg(sinceCancel.elapsed())));
}

void TestReadingOrderPlacement::isFastEnough()
{
    // A 700 × 700 container and eight letters: 0.3 s in a Release build. Measured as processor
    // time, best of three, so a machine busy with other work does not fail it.
    const QImage container = elephant();
    const QVector<QPainterPath> letters = shapes(QStringLiteral("elephant"));
    double best = std::numeric_limits<double>::infinity(), wall = 0;
    for (int run = 0; run < 3; ++run) {
        QElapsedTimer timer;
        timer.start();
        const std::clock_t start = std::clock();
        place(container, letters);
        const double ms = 1000.0 * double(std::clock() - start) / CLOCKS_PER_SEC;
        if (ms < best) {
            best = ms;
            wall = timer.nsecsElapsed() / 1e6;
        }
    }
    qDebug("placement of 8 letters in 700 x 700: %.0f ms processor time (%.0f ms elapsed)", best,
           wall);
#ifdef QT_NO_DEBUG
    QVERIFY2(best <= 300.0, qPrintable(QString::number(best)));
#else
    QVERIFY2(best <= 3000.0, qPrintable(QString::number(best)));
#endif
}

QTEST_MAIN(TestReadingOrderPlacement)
#include "tst_reading_order_placement.moc"
