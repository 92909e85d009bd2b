// SPDX-License-Identifier: GPL-3.0-or-later
#include "grabcut_segmenter.h"

#include "segmentation_common.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace callipack::segment {

namespace {

const QString Plugin = QStringLiteral("segment-grabcut");

/// cv::grabCut with its asserts turned into StageError (the caller has made sure both sides
/// have pixels; this catches what remains, e.g. too few samples for the colour models).
void guardedGrabCut(const cv::Mat &photo, cv::Mat &labels, int iterations)
{
    cv::Mat bgdModel, fgdModel;
    cv::theRNG().state = 0x5eed5eedULL; // the GMMs start from k-means: keep them deterministic
    try {
        cv::grabCut(photo, labels, cv::Rect(), bgdModel, fgdModel, iterations, cv::GC_INIT_WITH_MASK);
    } catch (const cv::Exception &e) {
        throw stages::StageError(Plugin + QStringLiteral(": OpenCV grabCut failed (%1)")
                                              .arg(QString::fromStdString(e.err)));
    }
}

} // namespace

QImage GrabCutSegmenter::segment(const stages::SegmentationInput &input, const QVariantMap &parameters,
                                 stages::Progress &progress) const
{
    const int iterations = int(numberParameter(parameters, QStringLiteral("iterations"), 5, 1, 20, Plugin));
    const double workingPixels = numberParameter(parameters, QStringLiteral("workingPixels"), 120000, 20000, 4000000, Plugin);
    const bool geodesicInit = parameters.value(QStringLiteral("geodesicInit"), true).toBool();
    const bool keepStroked = parameters.value(QStringLiteral("keepStroked"), true).toBool();

    WorkingImages images = workingImages(input, workingPixels, Plugin, progress);
    QImage result; // the full-resolution mask's pixels, once there is one (upscaledMask)
    SegmentationImages &full = images.full;
    const double scale = images.scale;
    const SegmentationImages &work = images.work;
    progress.checkCanceled();

    // Strokes are definite; the rest starts on the side whose strokes are nearer.
    cv::Mat labels(work.photo.size(), CV_8UC1, cv::Scalar(cv::GC_PR_BGD));
    if (geodesicInit) {
        cv::Mat lab;
        cv::cvtColor(work.photo, lab, cv::COLOR_BGR2Lab);
        const cv::Mat toObject = geodesicDistance(lab, work.foreground);
        progress.checkCanceled();
        const cv::Mat toBackground = geodesicDistance(lab, work.background);
        labels.setTo(cv::GC_PR_FGD, toObject < toBackground);
    }
    labels.setTo(cv::GC_FGD, work.foreground);
    labels.setTo(cv::GC_BGD, work.background);
    progress.report(0.2, QStringLiteral("GrabCut"));
    progress.checkCanceled();
    guardedGrabCut(work.photo, labels, iterations);
    cv::Mat mask = (labels & 1) * 255; // GC_FGD and GC_PR_FGD are odd
    progress.checkCanceled();

    if (scale < 1.0) {
        progress.report(0.7, QStringLiteral("Refining at full resolution"));
        // Colour clusters of the working result's two sides, then a pixel graph cut in a band
        // along the upscaled boundary (a full-resolution GrabCut would not fit in memory).
        cv::Mat lab;
        cv::cvtColor(work.photo, lab, cv::COLOR_BGR2Lab);
        const cv::Mat fgCentres = strokeClusters(lab, mask, 32);
        const cv::Mat bgCentres = strokeClusters(lab, mask == 0, 32);
        mask = upscaledMask(mask, full.photo.size(), result);
        progress.checkCanceled();
        BandRefinement band;
        band.radius = int(std::ceil(1.5 / scale)) + 2;
        band.lambda = 1.0;
        refineBand(full.photo, mask, full.foreground, full.background, fgCentres, bgCentres, band);
    }
    if (keepStroked)
        keepStrokedComponents(mask, full.foreground, full.background, 0.002 * double(mask.total()));
    if (cv::countNonZero(mask) == 0)
        throw stages::StageError(Plugin + QStringLiteral(": the segmentation found no object"));
    progress.report(1.0, QStringLiteral("Done"));
    return toQImage(mask, result);
}

} // namespace callipack::segment
