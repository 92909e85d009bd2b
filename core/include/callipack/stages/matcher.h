// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/model/types.h>
#include <callipack/stages/stage_error.h>

#include <QPolygonF>
#include <QVariantMap>
#include <QtPlugin>

#include <memory>

namespace callipack::stages {

/// The cost of warps of one original glyph, with what is shared across warps precomputed.
class MatchPlan
{
public:
    virtual ~MatchPlan() = default;
    /// Δ and its terms for one warp (§3.4): warped[i] corresponds to the original point i.
    /// Safe to call from several threads at once.
    virtual model::MatchCosts cost(const QPolygonF &warped, double warpedArea,
                                   double regionArea) const = 0;
};

/// Scores warps (shape contexts + orientation + area, …).
class Matcher
{
public:
    virtual ~Matcher() = default;
    /// Prepares scoring against the original points v_i of a glyph. Throws StageError when
    /// there are too few points.
    virtual std::unique_ptr<MatchPlan> plan(const QPolygonF &original,
                                            const QVariantMap &parameters) const = 0;
};

} // namespace callipack::stages

#define CALLIPACK_MATCHER_IID "org.callipack.Matcher/1.0"
Q_DECLARE_INTERFACE(callipack::stages::Matcher, CALLIPACK_MATCHER_IID)
