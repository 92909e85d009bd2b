// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "shape_context.h"

#include <callipack/stages/matcher.h>

#include <QObject>

namespace callipack::match {

/// The energy of §3.4 (Xu & Kaplan 2007): Δ = αΔg + βΔo + γΔa, where Δg is the mean χ² distance
/// between the shape contexts of corresponding points v_i and w_i, Δo = |θ|/π for the rotation
/// θ of the least-squares rigid fit from v to w, and Δa = 1 − A_w/A_r. Parameters
/// (match_shapecontext.json): "alpha", "beta", "gamma" (0.6, 0.2, 0.2), "radialBins" (5),
/// "angularBins" (12), "innerRadius" (0.125), "outerRadius" (2) and "rotationInvariant" (false).
class ShapeContextMatcher : public QObject, public stages::Matcher
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_MATCHER_IID FILE "match_shapecontext.json")
    Q_INTERFACES(callipack::stages::Matcher)

public:
    /// Precomputes the original's shape contexts. Missing parameters take their defaults.
    /// Throws StageError for fewer than kMinimumPoints points, a non-finite or all-coincident
    /// original, or parameters outside the schema (or innerRadius ≥ outerRadius).
    std::unique_ptr<stages::MatchPlan> plan(const QPolygonF &original,
                                            const QVariantMap &parameters) const override;
};

} // namespace callipack::match
