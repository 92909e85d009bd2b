// SPDX-License-Identifier: GPL-3.0-or-later
// geometry::RowRunParts (issue 16): the connected parts of a raster found on its rows' runs,
// held to a plain flood fill on random rasters — the same parts, the same areas, named in the
// order a raster scan first meets them — for both connectivities, set and unset pixels, and
// rows wider than the raster.
#include <callipack/geometry/row_runs.h>

#include <QtTest>

#include <deque>
#include <random>
#include <vector>

using callipack::geometry::RowRunParts;

namespace {

/// Flood-fill labels of the pixels whose (value != 0) == set: 0 elsewhere, parts numbered from
/// 1 in the order a raster scan meets them.
std::vector<int> floodLabels(const std::vector<uchar> &raster, int w, int h, qsizetype stride, bool set, bool eight)
{
    std::vector<int> label(size_t(w) * size_t(h), 0);
    int next = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if ((raster[size_t(y * stride + x)] != 0) != set || label[size_t(y * w + x)])
                continue;
            label[size_t(y * w + x)] = ++next;
            std::deque<std::pair<int, int>> queue{{x, y}};
            while (!queue.empty()) {
                const auto [px, py] = queue.front();
                queue.pop_front();
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0))
                            continue;
                        const int qx = px + dx, qy = py + dy;
                        if (qx < 0 || qy < 0 || qx >= w || qy >= h || label[size_t(qy * w + qx)])
                            continue;
                        if ((raster[size_t(qy * stride + qx)] != 0) != set)
                            continue;
                        label[size_t(qy * w + qx)] = next;
                        queue.push_back({qx, qy});
                    }
            }
        }
    return label;
}

} // namespace

class TestRowRuns : public QObject
{
    Q_OBJECT
private slots:
    void partsAreTheFloodFillsParts();
    void diagonalsJoinOnlyWhenEightConnected();
    void emptyRasters();
};

void TestRowRuns::partsAreTheFloodFillsParts()
{
    std::mt19937 random(16);
    for (int trial = 0; trial < 120; ++trial) {
        const int w = 1 + int(random() % 70), h = 1 + int(random() % 50);
        const qsizetype stride = w + qsizetype(random() % 5); // padding beyond the row must be ignored
        std::vector<uchar> raster(size_t(stride * h));
        std::bernoulli_distribution on(0.1 + 0.8 * (trial % 9) / 8.0);
        for (uchar &v : raster)
            v = on(random) ? uchar(1 + random() % 255) : 0;
        const bool set = trial % 2 == 0, eight = trial % 3 != 0;
        const RowRunParts parts(raster.data(), w, h, stride, set,
                                eight ? RowRunParts::Connectivity::Eight : RowRunParts::Connectivity::Four);
        const std::vector<int> reference = floodLabels(raster, w, h, stride, set, eight);
        // Every pixel of a run is a pixel of the kind asked for, each such pixel in one run.
        std::vector<int> ours(size_t(w) * size_t(h), 0);
        const std::vector<std::size_t> firsts = parts.parts();
        std::vector<int> number(parts.runs().size(), 0);
        for (size_t k = 0; k < firsts.size(); ++k)
            number[firsts[k]] = int(k) + 1;
        for (size_t i = 0; i < parts.runs().size(); ++i) {
            const RowRunParts::Run &r = parts.runs()[i];
            QVERIFY(r.x0 < r.x1 && r.x0 >= 0 && r.x1 <= w);
            for (int x = r.x0; x < r.x1; ++x) {
                QCOMPARE(ours[size_t(r.y * w + x)], 0);
                ours[size_t(r.y * w + x)] = number[parts.part(i)];
            }
        }
        // The same parts, numbered alike: named by their first run, in raster order.
        QVERIFY2(ours == reference, qPrintable(QStringLiteral("trial %1 (%2×%3, %4, %5-connected)")
                                                   .arg(trial).arg(w).arg(h).arg(set ? QStringLiteral("set") : QStringLiteral("unset")).arg(eight ? 8 : 4)));
        const std::vector<long long> areas = parts.areas();
        for (size_t k = 0; k < firsts.size(); ++k)
            QCOMPARE(areas[firsts[k]], (long long)std::count(reference.begin(), reference.end(), int(k) + 1));
    }
}

void TestRowRuns::diagonalsJoinOnlyWhenEightConnected()
{
    // x.
    // .x   two pixels touching at a corner; the background around them likewise.
    const std::vector<uchar> raster{255, 0, 0, 255};
    QCOMPARE(RowRunParts(raster.data(), 2, 2, 2, true, RowRunParts::Connectivity::Eight).parts().size(), size_t(1));
    QCOMPARE(RowRunParts(raster.data(), 2, 2, 2, true, RowRunParts::Connectivity::Four).parts().size(), size_t(2));
    QCOMPARE(RowRunParts(raster.data(), 2, 2, 2, false, RowRunParts::Connectivity::Four).parts().size(), size_t(2));
}

void TestRowRuns::emptyRasters()
{
    QVERIFY(RowRunParts(nullptr, 10, 10, 10, true, RowRunParts::Connectivity::Eight).runs().empty());
    const std::vector<uchar> zeros(12, 0);
    QVERIFY(RowRunParts(zeros.data(), 4, 3, 4, true, RowRunParts::Connectivity::Eight).parts().empty());
    const RowRunParts background(zeros.data(), 4, 3, 4, false, RowRunParts::Connectivity::Four);
    QCOMPARE(background.parts().size(), size_t(1));
    QCOMPARE(background.areas()[background.parts().front()], 12LL);
}

QTEST_GUILESS_MAIN(TestRowRuns)
#include "tst_row_runs.moc"
