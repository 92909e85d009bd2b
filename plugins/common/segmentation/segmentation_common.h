// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What both segmenters share: input checks, conversions between QImage and cv::Mat, the working
// scale, colour clusters of the strokes, a Boykov–Kolmogorov min cut (Boost.Graph) and the
// pixel-level refinement of a mask in a narrow band along its boundary.
#include <callipack/stages/parameters.h>
#include <callipack/stages/segmenter.h>

#include <opencv2/core.hpp>

#include <QImage>
#include <QString>

#include <limits>
#include <vector>

namespace callipack::segment {

/// The photo and strokes as OpenCV images: BGR 8UC3 and two 8UC1 masks (255 = marked). A pixel
/// marked both foreground and background is left unmarked.
struct SegmentationImages {
    /// CV_8UC3 (BGR), or for the full-size photo from checkedImages CV_8UC4 (BGRx) over the
    /// photo's own pixels, `pixels` (no copy: 72 MB of a 24-megapixel photo; issue 16).
    cv::Mat photo;
    cv::Mat foreground; ///< read-only: may be a view of the caller's stroke image
    cv::Mat background; ///< read-only, likewise
    QImage pixels; ///< what a CV_8UC4 `photo` points into
    QImage foregroundPixels; ///< what `foreground` points into, when it is a view
    QImage backgroundPixels; ///< what `background` points into, when it is a view
};

/// Checks the input (photo present, stroke masks of the photo's size, some foreground and some
/// background marked, a photo of more than one colour) and converts it; StageError naming the
/// problem, prefixed with `plugin`, otherwise.
SegmentationImages checkedImages(const stages::SegmentationInput &input, const QString &plugin);

/// The scale (≤ 1) that brings `size` to at most `maxPixels` pixels.
double workingScale(const cv::Size &size, double maxPixels);
/// The images scaled by `scale` (area averaging; a stroke stays marked wherever it covers any
/// part of a working pixel).
SegmentationImages scaledImages(const SegmentationImages &images, double scale);

/// What both segmenters start from: the input checked (checkedImages), and its copy scaled to
/// about `workingPixels`.
struct WorkingImages {
    SegmentationImages full;
    double scale = 1.0; ///< work = full × scale
    SegmentationImages work;
};
/// Reports "Reading the strokes", checks the input and scales it; StageError, prefixed with
/// `plugin`, when it is refused or when the strokes vanish at the working size.
WorkingImages workingImages(const stages::SegmentationInput &input, double workingPixels, const QString &plugin,
                            stages::Progress &progress);

/// A working mask (8UC1, 255 object) scaled up to `size`, bilinear, then 255 where it is ≥ 128
/// and 0 elsewhere, written into the pixels of a new Grayscale8 image `storage` (so that the
/// full-resolution result is never copied; toQImage). std::bad_alloc when that cannot be had.
cv::Mat upscaledMask(const cv::Mat &mask, const cv::Size &size, QImage &storage);

/// A mask (8UC1, 255 object; any non-zero counts) as a Grayscale8 QImage: `storage` itself when
/// `mask` is a view of all of it (upscaledMask; its values are 0/255 then), a copy otherwise.
QImage toQImage(const cv::Mat &mask, const QImage &storage = QImage());

/// Keeps only the connected parts (8-connected) of the object mask that touch a foreground
/// stroke, and fills holes that hold no background stroke and are smaller than `maxHoleArea`.
void keepStrokedComponents(cv::Mat &mask, const cv::Mat &foreground, const cv::Mat &background,
                           double maxHoleArea);

/// K-means cluster centres (CV_32F rows, Lab) of the colours under a stroke mask; at most
/// `maxSamples` pixels, taken on a regular stride; fixed seed.
cv::Mat strokeClusters(const cv::Mat &lab, const cv::Mat &strokes, int k, int maxSamples = 20000);
/// Squared distance from a colour to the nearest centre.
float nearestDistance(const float *colour, const cv::Mat &centres);

/// A min-cut problem on an undirected graph with terminal weights, solved with Boost.Graph's
/// boykov_kolmogorov_max_flow.
class MinCut
{
public:
    explicit MinCut(int nodes);
    /// Adds capacities from the source (object side) and to the sink (background side).
    void addTerminal(int node, double toSource, double toSink);
    /// Makes room for this many undirected edges.
    void reserveEdges(size_t edges);
    /// Adds an undirected edge of the given capacity.
    void addEdge(int a, int b, double capacity);
    /// Solves; true for nodes on the source (object) side. Once: the edges are handed to the
    /// graph and freed as it is built (a large tile's edge list would otherwise be held twice).
    std::vector<bool> solve();

private:
    struct Edge {
        int a, b;
        double capacity;
    };
    int m_nodes;
    std::vector<double> m_source;
    std::vector<double> m_sink;
    std::vector<Edge> m_edges;
};

/// A large finite capacity for hard constraints.
constexpr double HardCapacity = 1e9;

/// Parameters of refineBand.
struct BandRefinement {
    int radius = 4;        ///< half width of the band, pixels
    double lambda = 50.0;  ///< smoothness weight against the colour term (in [0,1] per pixel)
};

/// §3.1 refinement: a pixel-level graph cut inside the band of pixels within `radius` of the
/// mask's boundary; pixels outside the band keep their label and act as hard constraints,
/// strokes too. Data term d_F/(d_F + d_B) from the nearest cluster centres; smoothness between
/// 8-neighbours 1/(1 + ‖ΔC‖²/mean‖ΔC‖²) / distance, colours in Lab (centres too). `bgr` is the
/// photo (8UC3) of the mask's size; `mask` (8UC1, 255 object) is updated. Works in tiles, so
/// memory stays bounded on large photos.
void refineBand(const cv::Mat &bgr, cv::Mat &mask, const cv::Mat &foreground, const cv::Mat &background,
                const cv::Mat &fgCentres, const cv::Mat &bgCentres, const BandRefinement &settings);

/// Colour-geodesic distance (Lab, 8-connected, raster-scan passes) from the marked pixels of
/// `seeds`: the least sum of ‖ΔC‖ + `stepCost` along a path. CV_32F of the image's size.
cv::Mat geodesicDistance(const cv::Mat &lab, const cv::Mat &seeds, float stepCost = 1.0f, int passes = 3);


/// Checked number parameters (core): `numberParameter(parameters, name, fallback, min, max, plugin)`.
using stages::numberParameter;

} // namespace callipack::segment
