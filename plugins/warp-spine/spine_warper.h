// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <callipack/stages/warper.h>

#include <QObject>

namespace callipack::spine {

/// The spine warp as a Warper plugin (spine_warp_plan.h). Parameters (warp_spine.json):
/// "weight", "counters", "spur", "maxTurn".
class SpineWarper : public QObject, public stages::Warper
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID CALLIPACK_WARPER_IID FILE "warp_spine.json")
    Q_INTERFACES(callipack::stages::Warper)

public:
    std::unique_ptr<stages::WarpPlan> plan(const stages::WarpInput &input,
                                           const QVariantMap &parameters) const override;
};

} // namespace callipack::spine
