// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A text's order, lines and word gaps through the subdivision (issue 14, 15; docs/placement.md,
// "Texts" and "Seeds keep their order"): how a reader would step from letter to letter, relaxation
// steps damped where they would reorder the seeds, the lines the seeds are set in and the rows
// each line grows in, and the space opened between words.
#include "level_set_growth.h"

#include <callipack/model/project.h>
#include <callipack/stages/subdivider.h>

#include <QPainterPath>
#include <QSizeF>
#include <QVector>

#include <opencv2/core.hpp>

#include <vector>

namespace callipack::subdivide {

/// Letter k's box at its seed, in pixels (an empty glyph counts as a modest 0.5 × 0.7 em box).
QSizeF letterBox(const QVector<QPainterPath> &shapes, const QVector<model::Seed> &seeds, int k);

/// How far a reader goes astray on each step from letter i to i + 1 (issue 14): 0 for a step
/// right along a line or a return to the start of a line below, 0.5 down a column, 1 for any
/// other — judged from the seeds and their letters' boxes as callipack-measure judges glyphs.
std::vector<double> stepCosts(const QVector<model::Seed> &seeds, const QVector<QPainterPath> &shapes,
                              const stages::TextLayout &text);

/// The steps a reader cannot follow, as a share of the steps (stepCosts summed).
double misreadSteps(const QVector<model::Seed> &seeds, const QVector<QPainterPath> &shapes,
                    const stages::TextLayout &text);

/// The seeds moved to their clusters' centroids (a letter with an empty cluster stays): where
/// the glyphs will stand, to judge a growth's reading order by.
QVector<model::Seed> clusterCentres(const cv::Mat1w &labels, const QVector<model::Seed> &seeds);

/// Issue 15, item 4: relaxation may move the seeds a designer placed, not reorder them. Returns
/// the relaxed seeds with each letter's move (position, scale, angle) from `before` damped —
/// halved, then halved again, at last undone — wherever a step to or from it would read worse
/// than it does at `before` (stepCosts()). Step by step the text never reads worse than the
/// seeds it started from, and a run of k steps is still k runs of one.
QVector<model::Seed> keepReadingOrder(const QVector<model::Seed> &before, const QVector<model::Seed> &relaxed,
                                      const QVector<QPainterPath> &shapes, const stages::TextLayout &text);

/// The lines the seeds are set in, and the band of image rows each line grows in.
struct LineZones {
    std::vector<int> letterLine; // per letter; empty when the seeds are not set in lines
    std::vector<int> rowZone;    // per image row
};

/// Reads the seeds as lines of text (issue 14): a new line begins where a letter steps down by
/// a third of a letter height or more and back against the reading direction. With two lines
/// or more, running top to bottom, each line's zone reaches halfway to its neighbours' middle
/// rows; otherwise (one line, or seeds not set in lines) there are no zones.
LineZones lineZones(const QVector<model::Seed> &seeds, const QVector<QPainterPath> &shapes,
                    const stages::TextLayout &text, int height);

/// The zones of fixed lines (letterLine from lineZones() of the run's first seeds) around the
/// current seeds' line middles; none when the lines no longer run from the top down.
std::vector<int> zonesAround(const QVector<model::Seed> &seeds, const std::vector<int> &letterLine, int height);

/// Opens the space between words (issue 14): where the last letter of a word and the first of
/// the next on the same line have touching clusters, the pixels of each within half the gap of
/// the other leave both, so the warped glyphs keep a visible space between them. The gap is
/// `wordGap` × the two letters' mean height (see kGapContactShare). Returns the pairs opened.
int openWordGaps(cv::Mat1w &labels, const QVector<model::Seed> &seeds, const QVector<QPainterPath> &shapes,
                 const stages::TextLayout &text, double wordGap);

} // namespace callipack::subdivide
