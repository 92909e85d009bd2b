// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "skeleton.h"

#include <callipack/geometry/topology.h>
#include <callipack/stages/warper.h>

#include <QImage>
#include <QTransform>

#include <memory>
#include <vector>

namespace callipack::spine {

/// The spine warp's parameters (warp_spine.json), resolved.
struct SpineOptions {
    double weight = 1.35;  ///< strokes may grow to this many times the letter's own half-width
    double counters = 0.75; ///< the least share of its counters' area a thickened letter keeps
    double spur = 1.6;     ///< skeleton spurs shorter than this many half-widths are pruned
    int resolution = 128;  ///< raster pixels along the glyph's larger side for its skeleton
    double thinnest = 0.6; ///< near R_i's boundary a stroke may be drawn this thin, of its own width
};

/// The spine warp (issue 13, the paper's future work 2, §6: "pack zero-thickness drawings of
/// letters and expand outward from them to fill the container"). The glyph's centre line
/// (skeleton.h) is placed in R_i upright at its own proportions and drawn again as strokes
/// around it: each point with the letter's own half-width there (its stroke contrast kept) times
/// one weight for the whole glyph, as heavy as keeps the letter's pieces and holes and `counters`
/// of its counters' area, and never beyond R_i's boundary: a stroke near the boundary is drawn
/// thinner, down to `thinnest` of its own width. Because only the centre line must stay inside —
/// not the whole outline, as for the hull warp's inscribed copy — the letter can be drawn larger
/// in the same region. The drawing is traced with potrace into smooth curves.
///
/// Shift k places the centre line at the k-th of a few sizes, from the largest that fits down
/// (kSizes). The matcher (§3.4) scores the centre line: v_i are its points, w_i where they go,
/// and A_w the area of the strokes at the letter's own weight (the weight gained in the drawing
/// is not counted in Δa).
class SpineWarpPlan final : public stages::WarpPlan
{
public:
    /// Throws stages::StageError for a glyph without area or a degenerate region.
    SpineWarpPlan(const stages::WarpInput &input, const SpineOptions &options);
    ~SpineWarpPlan() override;

    int shiftCount() const override { return int(m_placements.size()); }
    stages::WarpOutput warp(int shift) const override;
    stages::WarpOutput warpForScoring(int shift) const override;

    const Skeleton &skeleton() const { return m_skeleton; }
    /// The weight warp(shift) draws with (1 = the letter's own).
    double weightOf(int shift) const;

private:
    struct Placement {
        double scale = 1.0; ///< glyph units to container pixels
        QPointF offset;     ///< where the glyph's origin goes
    };
    stages::WarpOutput placed(int shift) const;
    /// Room around a container point: its distance to R_i's boundary, container pixels.
    double room(const QPointF &p) const;
    /// Half-widths in container pixels of the placed centre line for a weight, clamped to R_i.
    QVector<double> radii(const stages::WarpOutput &points, double weight) const;
    /// The strokes drawn in the raster frame (Alpha8, 255 ink).
    QImage draw(const QPolygonF &points, const QVector<double> &radii) const;
    double strokeArea(const QPolygonF &points, const QVector<double> &radii) const;
    double chooseWeight(const stages::WarpOutput &points, QImage *drawing) const;

    SpineOptions m_options;
    Skeleton m_skeleton;
    QPolygonF m_centre;         ///< the skeleton's points (m_skeleton.points)
    QVector<double> m_radius;   ///< their half-widths, glyph units
    std::vector<Placement> m_placements;
    geometry::Topology m_expected; ///< the letter's own pieces and holes
    double m_regionArea = 0.0;
    // R_i rasterised over its box at m_scale pixels per container pixel, and its distance map.
    QTransform m_toRaster;
    double m_scale = 1.0;
    QSize m_rasterSize;
    std::vector<float> m_depth; ///< distance to outside R_i, container pixels
};

} // namespace callipack::spine
