// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Level-set growth of one cluster per letter (Xu & Kaplan 2007, §3.2): clusters start as the
// letters' rasterised outlines and grow at a constant rate into unclaimed pixels until the
// container is consumed. Implemented as a multi-source geodesic (Dijkstra) front over the usable
// pixels with the 5-7-11 chamfer metric of the 16-neighbourhood (axial 5, diagonal 7, knight
// 11 ≈ 5·√5), whose distances stay within about 2 % of Euclidean; with integer weights the
// priority queue is a ring of buckets (Dial's algorithm), O(1) per pixel.
#include "raster.h"

#include <callipack/model/types.h>
#include <callipack/stages/progress.h>

#include <QPainterPath>
#include <QStringList>
#include <QVector>

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace callipack::subdivide {

/// One growth's outcome.
struct GrowthResult {
    cv::Mat1w labels;              ///< container frame: 0 none, i + 1 letter i
    std::vector<int> areas;        ///< pixels per letter
    std::vector<cv::Point> starts; ///< one start pixel per letter (in its start raster)
    int unreachable = 0;           ///< usable pixels no front reached (label 0)
    QStringList notes;             ///< corrections made while seeding the clusters
};

/// The container's usable pixels (inside, outside exclusions) and forced-cluster groups,
/// prepared once; grow() then runs the growth for any seed placement, reusing its buffers.
class LevelSetGrowth
{
public:
    /// Prepares growth over a model container (Grayscale8, 0 inside) and its constraint curves.
    /// Overlapping forced-cluster curves join into one group; exclusions win over forced curves.
    LevelSetGrowth(const QImage &container, const QVector<model::ConstraintCurve> &constraints);

    /// Container width and height in pixels.
    cv::Size size() const { return {m_width, m_height}; }
    /// Number of inside pixels of the container (exclusions included).
    int insideCount() const { return m_insideCount; }
    /// Number of pixels that take part in the subdivision (inside, not excluded).
    int usableCount() const { return int(m_usableList.size()); }
    /// The usable pixels as a mask (255 usable), container frame.
    cv::Mat1b usableMask() const;
    /// Whether pixel (x, y) is usable; false outside the image.
    bool isUsable(int x, int y) const;
    /// The usable pixel whose centre is nearest to position; (-1, -1) when there is none.
    cv::Point nearestUsablePixel(const QPointF &position) const;

    /// Grows one cluster per letter from the letter shapes (em units) placed at their seeds
    /// (see SubdivisionInput). Preconditions: shapes.size() == seeds.size() ≥ 1,
    /// < 65535, usableCount() ≥ seeds.size(). With enforceConnectivity, stray pieces a front
    /// reached only by a knight move across another cluster are handed to a touching cluster,
    /// so each label is one 8-connected region (forced groups count as connected). Polls
    /// progress (may be null) and throws stages::Canceled; throws StageError when the
    /// forced-cluster curves leave a letter no pixel to start from.
    GrowthResult grow(const QVector<QPainterPath> &shapes, const QVector<model::Seed> &seeds,
                      const stages::Progress *progress, bool enforceConnectivity = true);

    /// Word regions (issue 14): letter i grows only in area letterArea[i] — k + 1 for the k-th
    /// word-region curve given to the constructor, 0 for the rest of the container. Empty: one
    /// area. Pixels of no letter's area stay unassigned.
    void setLetterAreas(std::vector<int> letterArea);
    /// Number of word-region curves the constructor was given.
    int wordRegionCount() const { return m_wordRegions; }

    /// Line zones for a text set in lines (issue 14): letter i belongs to line letterLine[i],
    /// and the image row y to zone rowZone[y] (size()·height entries; -1: any line). A cluster
    /// grows only into its own line's zone first, so a line's letters share its height; what
    /// no line's letters reach in their zones is then grown into by the nearest cluster, as
    /// without zones. Empty vectors turn the zones off.
    void setLineZones(std::vector<int> letterLine, std::vector<int> rowZone);

private:
    /// One pixel's growth state, packed so the front touches one cache line per neighbour.
    struct Cell {
        int32_t dist;   // chamfer distance from the nearest start (5 per pixel step)
        uint16_t label; // 0 none, i + 1 letter i
        uint8_t flags;  // kUsable | kDone | kOrphan
        uint8_t via;    // how the front got here: a move index, kViaStart or kViaGroup
    };

    void seedClusters(const QVector<QPainterPath> &shapes, const QVector<model::Seed> &seeds,
                      GrowthResult &result);
    void propagate(const stages::Progress *progress, bool zoned);
    bool hasBrokenKnightLinks() const;
    void makeRegionsConnected(int letterCount, const std::vector<int32_t> &startIndex);

    int m_width = 0;
    int m_height = 0;
    int m_stride = 0;              // padded row length: two unusable pixels either side
    int m_insideCount = 0;
    std::vector<Cell> m_cells;     // padded
    std::vector<int32_t> m_group;  // padded; forced group per pixel or -1
    std::vector<std::vector<int32_t>> m_groupPixels;
    std::vector<int32_t> m_usableList; // padded indices, row-major
    int m_offset[16] = {};         // index offset of each move
    int m_between[16][2] = {};     // the two pixels a knight move passes by, from its start

    // Work buffers reused between grow() calls (padded).
    std::vector<float> m_ownerDistance;
    std::vector<int32_t> m_mark;
    std::vector<uint8_t> m_groupAssigned;
    std::array<std::vector<int32_t>, 12> m_buckets;
    std::vector<int> m_letterLine;         // per letter, or empty
    std::vector<uint8_t> m_area;           // padded: 0 outside word regions, k + 1 in the k-th
    std::vector<int> m_letterArea;         // per letter, or empty
    int m_wordRegions = 0;
    std::vector<int> m_zoneOfPaddedRow;    // per padded row, -1 any line

};

} // namespace callipack::subdivide
