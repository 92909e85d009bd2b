// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/warper.h>

#include <QObject>

namespace callipack::warp {

/// The paper's warp (Xu & Kaplan 2007, §3.3, Fig. 7): the glyph's convex hull and the region
/// sampled evenly, each cyclic shift a correspondence, Greene's convex partition of the region
/// carried back onto the hull, and Hormann–Floater mean value coordinates in every piece.
/// Parameters (warp_meanvalue.json): "matchPoints" (int, default 100) and "maxEdge" (double,
/// default 0.02 of the hull's diagonal). See MeanValueWarpPlan for the conventions.
class MeanValueWarper : public QObject, public stages::Warper
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_WARPER_IID FILE "warp_meanvalue.json")
    Q_INTERFACES(callipack::stages::Warper)

public:
    /// A MeanValueWarpPlan for the input. Missing parameters take their defaults; values outside
    /// the schema, and input that cannot be warped, throw StageError.
    std::unique_ptr<stages::WarpPlan> plan(const stages::WarpInput &input,
                                           const QVariantMap &parameters) const override;
};

} // namespace callipack::warp
