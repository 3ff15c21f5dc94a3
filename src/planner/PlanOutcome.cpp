#include "PlanOutcome.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "detail/Check.hpp"
#include "detail/Format.hpp"

namespace stp::detail {
namespace {}  // namespace

void describeQueryGeometry(PlanDiagnostics& d, double x, double y, double z, const Loiter& goal,
                           const DubinsAirplaneLimits& airplane) {
  d.horizontalDistance = std::hypot(goal.centreX - x, goal.centreY - y);
  d.altitudeChange = goal.altitude - z;
  const double limit = d.altitudeChange >= 0.0 ? airplane.maxClimbAngle : airplane.maxDescentAngle;
  d.directClimbWithinLimit = std::abs(d.altitudeChange) <= std::tan(limit) * d.horizontalDistance;
}

void settleOutcome(PlanResult& result, bool auditRefused, bool cancelled,
                   std::optional<double> closestApproach) {
  PlanDiagnostics& d = result.diagnostics;
  if (auditRefused) {
    result.status = PlanStatus::kRejectedByAudit;
    d.message = "internal error: the planner produced a path the audit refused (" +
                (result.audit.violations.empty() ? std::string("?") : result.audit.violations.front()) +
                "); nothing is returned";
    return;
  }
  if (!result.path.empty()) {
    result.status = PlanStatus::kSolved;
    result.length = result.path.length();
    d.message = "safe path of " + fixedDecimals(result.length, 1) + " m";
    return;
  }
  STP_CHECK(result.iterations.has_value());
  result.status = cancelled ? PlanStatus::kCancelled : PlanStatus::kNoSolutionWithinBudget;
  d.closestApproach = closestApproach;
  std::ostringstream message;
  message << (cancelled ? "cancelled" : "no safe path within the budget") << " after "
          << fixedDecimals(result.planningTime, 2) << " s (" << *result.iterations << " iterations, "
          << d.treeStates << " tree states)";
  if (d.closestApproach) {
    message << "; the closest tree state is " << fixedDecimals(*d.closestApproach, 1)
            << " m from the goal circle";
  }
  if (!d.directClimbWithinLimit) {
    message << "; the goal is " << fixedDecimals(std::abs(d.altitudeChange), 1) << " m "
            << (d.altitudeChange > 0 ? "higher" : "lower") << " over "
            << fixedDecimals(d.horizontalDistance, 1) << " m, steeper than the "
            << (d.altitudeChange > 0 ? "climb" : "descent")
            << " limit: only spiralling or a detour can make up the height";
  }
  d.message = message.str();
}

}  // namespace stp::detail
