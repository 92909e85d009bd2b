// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A text set inside the shape as a typographer sets text in a shaped column (issue 14): lines
// of one height from the top down, each line's letters along the runs of the shape it crosses,
// left to right (right to left for RTL), broken at word boundaries where the shape allows.
// docs/placement.md ("Texts") has the method and its measurements.
#include <callipack/stages/progress.h>
#include <callipack/stages/subdivider.h>

#include <opencv2/core.hpp>

#include <functional>
#include <vector>

namespace callipack::subdivide {

/// One way of setting the text: a site per letter (working-grid pixel coordinates, each inside
/// the mask) and what it costs.
struct TextSetting {
    int lines = 0;               ///< bands the shape was cut into
    double cost = 0.0;           ///< squeeze, stretch, empty runs and broken words (lower is better)
    std::vector<cv::Point> sites;
};

/// What the setting weighs.
struct TextSettingOptions {
    double wordGap = 0.35;       ///< space between words on a line, in letter heights
    double letterHeight = 0.75;  ///< em height a letter's band holds (its advance is its box width)
    int best = 3;                ///< settings returned, cheapest first (different line counts)
    /// Checked for cancel while the settings are made (from both threads); may be null.
    const stages::Progress *progress = nullptr;
    /// Called on the calling thread with the share of the line counts set so far; may be empty.
    std::function<void(double)> report;
};

/// Settings of the letters (their em widths `widths`, their words and lines `text`) in the usable
/// pixels `mask` (255 usable), cheapest first. Forced line breaks of the text start a new band.
/// Empty when no line count can hold the text (then the caller places the letters otherwise).
std::vector<TextSetting> setText(const cv::Mat1b &mask, const std::vector<double> &widths,
                                 const stages::TextLayout &text, const TextSettingOptions &options);

} // namespace callipack::subdivide
