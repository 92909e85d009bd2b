// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Stages for tests that drive matching with made-up warps: a warper whose plans a function makes
// (the plan class is the test's own, the Warper boilerplate is here).
#include <callipack/stages/matcher.h>
#include <callipack/stages/warper.h>

#include <functional>
#include <memory>
#include <utility>

namespace callipack::testsupport {

class FunctionWarper : public stages::Warper
{
public:
    using MakePlan = std::function<std::unique_ptr<stages::WarpPlan>(const stages::WarpInput &)>;
    explicit FunctionWarper(MakePlan make) : m_make(std::move(make)) {}
    std::unique_ptr<stages::WarpPlan> plan(const stages::WarpInput &in, const QVariantMap &) const override
    {
        return m_make(in);
    }

private:
    MakePlan m_make;
};

/// A warper making plans of type Plan from the input and the given extra arguments.
template <class Plan, class... Args>
FunctionWarper warperOf(Args... args)
{
    return FunctionWarper([=](const stages::WarpInput &in) { return std::make_unique<Plan>(in, args...); });
}

/// A matcher whose plans a function makes.
class FunctionMatcher : public stages::Matcher
{
public:
    using MakePlan = std::function<std::unique_ptr<stages::MatchPlan>(const QPolygonF &)>;
    explicit FunctionMatcher(MakePlan make) : m_make(std::move(make)) {}
    std::unique_ptr<stages::MatchPlan> plan(const QPolygonF &points, const QVariantMap &) const override
    {
        return m_make(points);
    }

private:
    MakePlan m_make;
};

/// A made-up warp's output: `outline` drawn, the region's own points as the match points, and
/// the warped area given (against a region of area 1), which a test's matcher may price.
inline stages::WarpOutput madeUpOutput(const stages::WarpInput &in, QVector<QPolygonF> outline, double warpedArea = 1.0)
{
    stages::WarpOutput out;
    out.outline = std::move(outline);
    out.sourcePoints = in.region;
    out.warpedPoints = in.region;
    out.warpedArea = warpedArea;
    out.regionArea = 1.0;
    return out;
}

} // namespace callipack::testsupport
