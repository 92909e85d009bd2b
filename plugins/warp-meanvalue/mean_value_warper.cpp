// SPDX-License-Identifier: GPL-3.0-or-later
#include "mean_value_warper.h"

#include "mean_value_warp_plan.h"

#include <cmath>

namespace callipack::warp {

std::unique_ptr<stages::WarpPlan> MeanValueWarper::plan(const stages::WarpInput &input,
                                                        const QVariantMap &parameters) const
{
    // The defaults and ranges repeat warp_meanvalue.json; the host normally passes resolved values.
    PlanOptions options;
    bool ok = true;
    // An integer parameter in [least, most], when given.
    auto integer = [&](const QString &name, int least, int most, int &into) {
        if (!parameters.contains(name))
            return;
        const QVariant value = parameters.value(name);
        into = value.toInt(&ok);
        if (!ok || into < least || into > most)
            throw stages::StageError(QStringLiteral("warp-meanvalue: \"%1\" must be an integer in [%2, %3], not \"%4\"")
                                         .arg(name)
                                         .arg(least)
                                         .arg(most)
                                         .arg(value.toString()));
    };
    integer(QStringLiteral("matchPoints"), 8, 5000, options.matchPoints);
    if (parameters.contains(QStringLiteral("maxEdge"))) {
        const QVariant value = parameters.value(QStringLiteral("maxEdge"));
        options.maxEdgeFraction = value.toDouble(&ok);
        if (!ok || !std::isfinite(options.maxEdgeFraction) || options.maxEdgeFraction < 0.001
            || options.maxEdgeFraction > 1.0)
            throw stages::StageError(
                QStringLiteral("warp-meanvalue: \"maxEdge\" must be a number in [0.001, 1], "
                               "not \"%1\"").arg(value.toString()));
    }
    if (parameters.contains(QStringLiteral("smoothing"))) {
        const QVariant value = parameters.value(QStringLiteral("smoothing"));
        options.smoothingFraction = value.toDouble(&ok);
        if (!ok || !std::isfinite(options.smoothingFraction) || options.smoothingFraction < 0.0
            || options.smoothingFraction > 0.2)
            throw stages::StageError(
                QStringLiteral("warp-meanvalue: \"smoothing\" must be a number in [0, 0.2], "
                               "not \"%1\"").arg(value.toString()));
    }
    if (parameters.contains(QStringLiteral("correspondence"))) {
        const QString value = parameters.value(QStringLiteral("correspondence")).toString();
        if (value != QLatin1String("fitted") && value != QLatin1String("arclength"))
            throw stages::StageError(
                QStringLiteral("warp-meanvalue: \"correspondence\" must be \"fitted\" or "
                               "\"arclength\", not \"%1\"").arg(value));
        options.fitted = value == QLatin1String("fitted");
    }
    if (parameters.contains(QStringLiteral("maxStretch"))) {
        const QVariant value = parameters.value(QStringLiteral("maxStretch"));
        options.maxStretch = value.toDouble(&ok);
        if (!ok || !std::isfinite(options.maxStretch) || options.maxStretch < 1.0 || options.maxStretch > 4.0)
            throw stages::StageError(
                QStringLiteral("warp-meanvalue: \"maxStretch\" must be a number in [1, 4], "
                               "not \"%1\"").arg(value.toString()));
    }
    if (parameters.contains(QStringLiteral("maxTurn"))) {
        const QVariant value = parameters.value(QStringLiteral("maxTurn"));
        const double degrees = value.toDouble(&ok);
        if (!ok || !std::isfinite(degrees) || degrees < 0.0 || degrees > 180.0)
            throw stages::StageError(
                QStringLiteral("warp-meanvalue: \"maxTurn\" must be a number of degrees in [0, 180], "
                               "not \"%1\"").arg(value.toString()));
        options.maxTurn = degrees * 3.14159265358979323846 / 180.0;
    }
    if (parameters.contains(QStringLiteral("fill"))) {
        const QVariant value = parameters.value(QStringLiteral("fill"));
        options.fill = value.toDouble(&ok);
        if (!ok || !std::isfinite(options.fill) || options.fill < 0.0 || options.fill > 1.0)
            throw stages::StageError(
                QStringLiteral("warp-meanvalue: \"fill\" must be a number in [0, 1], "
                               "not \"%1\"").arg(value.toString()));
    }
    if (parameters.contains(QStringLiteral("inscribe"))) {
        const QVariant value = parameters.value(QStringLiteral("inscribe"));
        options.inscribe = value.toDouble(&ok);
        if (!ok || !std::isfinite(options.inscribe) || options.inscribe < 0.0 || options.inscribe > 1.0)
            throw stages::StageError(
                QStringLiteral("warp-meanvalue: \"inscribe\" must be a number in [0, 1], "
                               "not \"%1\"").arg(value.toString()));
    }
    integer(QStringLiteral("scoringStride"), 1, 16, options.scoringStride);
    integer(QStringLiteral("scoringMatchStride"), 1, 4, options.scoringMatchStride);
    if (parameters.contains(QStringLiteral("coarseTurns"))) {
        const QVariant value = parameters.value(QStringLiteral("coarseTurns"));
        const QString text = value.toString().trimmed().toLower();
        if (value.typeId() != QMetaType::Bool && text != QLatin1String("true") && text != QLatin1String("false"))
            throw stages::StageError(
                QStringLiteral("warp-meanvalue: \"coarseTurns\" must be true or false, not \"%1\"").arg(value.toString()));
        options.coarseTurns = value.typeId() == QMetaType::Bool ? value.toBool() : text == QLatin1String("true");
    }
    return std::make_unique<MeanValueWarpPlan>(input, options);
}

} // namespace callipack::warp
