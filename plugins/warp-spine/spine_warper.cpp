// SPDX-License-Identifier: GPL-3.0-or-later
#include "spine_warper.h"

#include "spine_warp_plan.h"

#include <callipack/stages/parameters.h>

#include <cmath>

namespace callipack::spine {

namespace {

double number(const QVariantMap &parameters, const char *name, double fallback, double low, double high)
{
    const QString key = QString::fromLatin1(name);
    if (!parameters.contains(key))
        return fallback;
    bool ok = false;
    const double x = parameters.value(key).toDouble(&ok);
    if (!ok || !std::isfinite(x) || x < low || x > high)
        throw stages::StageError(QStringLiteral("warp-spine: \"%1\" must be a number in [%2, %3], not \"%4\"")
                                     .arg(key)
                                     .arg(low)
                                     .arg(high)
                                     .arg(parameters.value(key).toString()));
    return x;
}

} // namespace

std::unique_ptr<stages::WarpPlan> SpineWarper::plan(const stages::WarpInput &input, const QVariantMap &parameters) const
{
    // The defaults and ranges repeat warp_spine.json; the host normally passes resolved values.
    SpineOptions options;
    options.weight = number(parameters, "weight", options.weight, 1.0, 4.0);
    options.counters = number(parameters, "counters", options.counters, 0.0, 1.0);
    options.spur = number(parameters, "spur", options.spur, 0.0, 10.0);
    options.thinnest = number(parameters, "thinnest", options.thinnest, 0.2, 1.0);
    return std::make_unique<SpineWarpPlan>(input, options);
}

} // namespace callipack::spine
