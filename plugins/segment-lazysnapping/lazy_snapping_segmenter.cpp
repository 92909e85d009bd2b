// SPDX-License-Identifier: GPL-3.0-or-later
#include "lazy_snapping_segmenter.h"

#include "segmentation_common.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace callipack::segment {

namespace {

const QString Plugin = QStringLiteral("segment-lazysnapping");

/// Lazy Snapping's pre-segmentation: watershed from markers on a regular grid (each moved to the
/// lowest gradient of its 3×3 neighbourhood); the watershed lines join a neighbouring region.
/// CV_32S labels 0..n-1; returns n.
int overSegment(const cv::Mat &bgr, const cv::Mat &lab, int step, cv::Mat &labels)
{
    cv::Mat grey, gx, gy, gradient;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::Sobel(grey, gx, CV_32F, 1, 0);
    cv::Sobel(grey, gy, CV_32F, 0, 1);
    cv::magnitude(gx, gy, gradient);
    labels = cv::Mat(bgr.size(), CV_32S, cv::Scalar(0));
    int n = 0;
    for (int y = step / 2; y < bgr.rows; y += step)
        for (int x = step / 2; x < bgr.cols; x += step) {
            cv::Point best(x, y);
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const cv::Point p(x + dx, y + dy);
                    if (p.x >= 0 && p.y >= 0 && p.x < bgr.cols && p.y < bgr.rows
                        && gradient.at<float>(p) < gradient.at<float>(best))
                        best = p;
                }
            labels.at<int>(best) = ++n;
        }
    cv::watershed(lab, labels);
    // Watershed lines (-1) and the image border (also -1 in OpenCV's output) join a neighbour.
    for (int pass = 0; pass < 2; ++pass)
        for (int y = 0; y < labels.rows; ++y)
            for (int x = 0; x < labels.cols; ++x) {
                int &l = labels.at<int>(y, x);
                if (l > 0)
                    continue;
                for (int k = 0; k < 8 && l <= 0; ++k) {
                    static const int nx[8] = {-1, 0, 1, 0, -1, 1, 1, -1}, ny[8] = {0, -1, 0, 1, -1, -1, 1, 1};
                    const int xx = x + nx[k], yy = y + ny[k];
                    if (xx >= 0 && yy >= 0 && xx < labels.cols && yy < labels.rows && labels.at<int>(yy, xx) > 0)
                        l = labels.at<int>(yy, xx);
                }
            }
    labels -= 1;
    labels.setTo(0, labels < 0);
    return n;
}

struct Region {
    double colour[3] = {0, 0, 0};
    double toObject = 0.0;     // geodesic distances, summed then averaged
    double toBackground = 0.0;
    int pixels = 0;
    int foreground = 0;
    int background = 0;
};

} // namespace

QImage LazySnappingSegmenter::segment(const stages::SegmentationInput &input, const QVariantMap &parameters,
                                      stages::Progress &progress) const
{
    const int step = int(numberParameter(parameters, QStringLiteral("regionSize"), 6, 2, 40, Plugin));
    const int clusters = int(numberParameter(parameters, QStringLiteral("clusters"), 64, 1, 256, Plugin));
    const double lambda = numberParameter(parameters, QStringLiteral("lambda"), 1.0, 0.0, 100.0, Plugin);
    const int bandRadius = int(numberParameter(parameters, QStringLiteral("bandRadius"), 4, 0, 30, Plugin));
    const double bandLambda = numberParameter(parameters, QStringLiteral("bandLambda"), 1.0, 0.0, 100.0, Plugin);
    const double geodesicPrior = numberParameter(parameters, QStringLiteral("geodesicPrior"), 0.4, 0.0, 1.0, Plugin);
    const double workingPixels = numberParameter(parameters, QStringLiteral("workingPixels"), 400000, 20000, 4000000, Plugin);
    const bool keepStroked = parameters.value(QStringLiteral("keepStroked"), true).toBool();
    const bool modelSpread = parameters.value(QStringLiteral("modelSpread"), false).toBool();
    const int iterations = int(numberParameter(parameters, QStringLiteral("iterations"), 2, 1, 10, Plugin));

    WorkingImages images = workingImages(input, workingPixels, Plugin, progress);
    QImage result; // the full-resolution mask's pixels, once there is one (upscaledMask)
    SegmentationImages &full = images.full;
    const double scale = images.scale;
    const SegmentationImages &work = images.work;
    cv::Mat lab;
    cv::cvtColor(work.photo, lab, cv::COLOR_BGR2Lab);
    progress.checkCanceled();

    progress.report(0.1, QStringLiteral("Over-segmenting"));
    cv::Mat labels;
    const int n = overSegment(work.photo, lab, step, labels);
    const cv::Mat toObject = geodesicDistance(lab, work.foreground);
    const cv::Mat toBackground = geodesicDistance(lab, work.background);
    progress.checkCanceled();

    // Colour models: K-means clusters (Lazy Snapping §2.1) of the stroke colours, or with
    // `modelSpread`, of the pixels colour-geodesically nearer to each side's strokes — a few
    // strokes rarely show all of the object's colours.
    progress.report(0.2, QStringLiteral("Clustering the colours"));
    cv::Mat fgSamples = work.foreground.clone();
    cv::Mat bgSamples = work.background.clone();
    if (modelSpread) {
        fgSamples = (toObject < toBackground) & (work.background == 0);
        bgSamples = (toObject >= toBackground) & (work.foreground == 0);
    }
    cv::Mat fgCentres = strokeClusters(lab, fgSamples, clusters);
    cv::Mat bgCentres = strokeClusters(lab, bgSamples, clusters);
    const cv::Mat strokeFgCentres = fgCentres.clone(), strokeBgCentres = bgCentres.clone();
    progress.checkCanceled();

    std::vector<Region> regions(static_cast<size_t>(n));
    std::unordered_map<quint64, double> boundary; // (min, max) region pair → shared edge length
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x) {
            const int l = labels.at<int>(y, x);
            Region &r = regions[size_t(l)];
            const cv::Vec3b c = lab.at<cv::Vec3b>(y, x);
            for (int k = 0; k < 3; ++k)
                r.colour[k] += c[k];
            ++r.pixels;
            r.foreground += work.foreground.at<uchar>(y, x) != 0;
            r.background += work.background.at<uchar>(y, x) != 0;
            r.toObject += toObject.at<float>(y, x);
            r.toBackground += toBackground.at<float>(y, x);
            auto neighbour = [&](int m) {
                if (m != l)
                    boundary[(quint64(std::min(l, m)) << 32) | quint64(std::max(l, m))] += 1.0;
            };
            if (x + 1 < labels.cols)
                neighbour(labels.at<int>(y, x + 1));
            if (y + 1 < labels.rows)
                neighbour(labels.at<int>(y + 1, x));
        }
    for (Region &r : regions)
        if (r.pixels > 0) {
            for (double &c : r.colour)
                c /= r.pixels;
            r.toObject /= r.pixels;
            r.toBackground /= r.pixels;
        }

    // The region graph (Lazy Snapping §2.1): E1 per region weighted by its area, E2 along each
    // shared boundary, normalised by the mean squared colour difference of adjacent regions.
    auto colourDistance = [&](const Region &a, const Region &b) {
        double d = 0.0;
        for (int k = 0; k < 3; ++k)
            d += (a.colour[k] - b.colour[k]) * (a.colour[k] - b.colour[k]);
        return d;
    };
    double meanDiff = 0.0;
    for (const auto &[key, length] : boundary)
        meanDiff += colourDistance(regions[size_t(key >> 32)], regions[size_t(key & 0xffffffffu)]);
    meanDiff = boundary.empty() ? 1.0 : std::max(1.0, meanDiff / double(boundary.size()));

    cv::Mat mask(labels.size(), CV_8UC1);
    for (int iteration = 0; iteration < iterations; ++iteration) {
        if (iteration > 0) { // re-estimate the colour models from the last cut, as GrabCut does
            // The stroke clusters stay: the cut's colours are added to them, not put in their place.
            cv::vconcat(strokeFgCentres, strokeClusters(lab, mask, clusters), fgCentres);
            cv::vconcat(strokeBgCentres, strokeClusters(lab, mask == 0, clusters), bgCentres);
        }
        MinCut cut(n);
        for (int i = 0; i < n; ++i) {
            const Region &r = regions[size_t(i)];
            if (r.pixels == 0)
                continue;
            if (r.foreground > 0 || r.background > 0) {
                if (r.foreground >= r.background)
                    cut.addTerminal(i, HardCapacity, 0.0);
                else
                    cut.addTerminal(i, 0.0, HardCapacity);
                continue;
            }
            const float colour[3] = {float(r.colour[0]), float(r.colour[1]), float(r.colour[2])};
            const double dF = std::sqrt(nearestDistance(colour, fgCentres));
            const double dB = std::sqrt(nearestDistance(colour, bgCentres));
            double objectCost = dF + dB > 1e-9 ? dF / (dF + dB) : 0.5;
            if (geodesicPrior > 0.0) {
                const double total = r.toObject + r.toBackground;
                const double g = total > 1e-9 ? r.toObject / total : 0.5;
                objectCost = (1.0 - geodesicPrior) * objectCost + geodesicPrior * g;
            }
            // Labelling the region object costs objectCost: paid when its sink link is cut.
            cut.addTerminal(i, (1.0 - objectCost) * r.pixels, objectCost * r.pixels);
        }
        for (const auto &[key, length] : boundary) {
            const int a = int(key >> 32), b = int(key & 0xffffffffu);
            cut.addEdge(a, b, lambda * length / (1.0 + colourDistance(regions[size_t(a)], regions[size_t(b)]) / meanDiff));
        }
        progress.report(0.5, QStringLiteral("Graph cut"));
        progress.checkCanceled();
        const std::vector<bool> object = cut.solve();

        for (int y = 0; y < labels.rows; ++y)
            for (int x = 0; x < labels.cols; ++x)
                mask.at<uchar>(y, x) = object[size_t(labels.at<int>(y, x))] ? 255 : 0;
    if (cv::countNonZero(mask) == 0 || cv::countNonZero(mask) == int(mask.total()))
        break; // nothing left to learn a model from
    }
    const double holeShare = 0.002;
    if (keepStroked)
        keepStrokedComponents(mask, work.foreground, work.background, holeShare * double(mask.total()));
    progress.checkCanceled();

    // The region boundary follows watershed lines; relabel pixels near it (Lazy Snapping §3
    // edits the boundary by hand; here a pixel graph cut does it).
    BandRefinement band;
    band.lambda = bandLambda;
    if (bandRadius > 0) {
        progress.report(0.7, QStringLiteral("Refining the boundary"));
        band.radius = bandRadius;
        refineBand(work.photo, mask, work.foreground, work.background, fgCentres, bgCentres, band);
    }
    if (scale < 1.0) {
        progress.report(0.85, QStringLiteral("Refining at full resolution"));
        mask = upscaledMask(mask, full.photo.size(), result);
        band.radius = int(std::ceil(1.5 / scale)) + 2;
        refineBand(full.photo, mask, full.foreground, full.background, fgCentres, bgCentres, band);
    }
    if (keepStroked)
        keepStrokedComponents(mask, full.foreground, full.background, holeShare * double(mask.total()));
    if (cv::countNonZero(mask) == 0)
        throw stages::StageError(Plugin + QStringLiteral(": the segmentation found no object"));
    progress.report(1.0, QStringLiteral("Done"));
    return toQImage(mask, result);
}

} // namespace callipack::segment
