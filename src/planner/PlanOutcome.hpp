#pragma once

// Private to src/planner: what a planning query tells its caller about how it went.

#include <optional>

#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/planner/PlanResult.hpp"

namespace stp::detail {

/// The query's geometry in `d`: the horizontal distance and altitude change from the start
/// (x, y, z) [m] to the goal loiter, and whether the direct line between them is within the
/// climb or descent limit of `airplane`.
void describeQueryGeometry(PlanDiagnostics& d, double x, double y, double z, const Loiter& goal,
                           const DubinsAirplaneLimits& airplane);

/// Sets the status and message of a finished query from what it produced: kRejectedByAudit when
/// the audit refused a path (`auditRefused`, with result.audit the refused path's audit), kSolved
/// with result.length when result.path is not empty, else kCancelled or kNoSolutionWithinBudget
/// with why: the time, iterations (result.iterations, which must be set) and tree states spent,
/// how close the tree came to the goal (`closestApproach` [m], kept in the diagnostics) and
/// whether the goal is steeper than the limits.
void settleOutcome(PlanResult& result, bool auditRefused, bool cancelled,
                   std::optional<double> closestApproach);

}  // namespace stp::detail
