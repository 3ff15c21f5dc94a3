#pragma once

// Private to src/planner: the audited best path of one planning query.

#include <ompl/geometric/PathGeometric.h>

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>

#include "PlanningProblem.hpp"
#include "QueryLimits.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/planner/PlanResult.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp::detail {

/// Keeps the shortest path of a query that passed the independent audit and hands each one out
/// (PlanCallbacks::onImprovedSolution) as it is kept. A path the audit refuses is a bug in the
/// planner: from then on nothing is kept or handed out (healthy() is false) and the query must
/// stop.
class SolutionKeeper {
 public:
  /// Paths are audited from `start` to the goal circle they join, against `map` and `airplane`.
  /// The referenced objects must outlive the keeper.
  SolutionKeeper(const PlanningProblem& problem, PlanStart start, const SafetyMap& map,
                 const DubinsAirplaneLimits& airplane,
                 std::function<void(const FlightPath&, double)> onImprovedSolution,
                 const QueryLimits& limits);

  /// A planner reported a solution: the time to the first one starts counting here.
  void noteSolution();

  /// Audits `solution` if it is shorter than the kept path, and keeps and hands it out if it
  /// passes. False when the audit refused it.
  bool offer(const ompl::geometric::PathGeometric& solution);

  /// Cuts the detours of `solution` and shortens its inner states locally, in place, until the
  /// query runs out of time (a tree planner's path zigzags through its random samples), then
  /// offers it. False when the audit refused it.
  bool offerShortened(ompl::geometric::PathGeometric& solution);

  bool healthy() const { return !refused_; }
  bool hasPath() const { return !path_.empty(); }

  /// Moves into `result`: the kept path (none after a refusal), the goal loiter it joins (if any
  /// was kept), its audit (or the refused one), the number of improvements and the time to the
  /// first solution.
  void moveInto(PlanResult& result);

 private:
  const PlanningProblem& problem_;
  PlanStart start_;
  const SafetyMap& map_;
  const DubinsAirplaneLimits& airplane_;
  std::function<void(const FlightPath&, double)> onImprovedSolution_;
  const QueryLimits& limits_;

  double bestLength_ = std::numeric_limits<double>::infinity();
  FlightPath path_;
  std::optional<Loiter> goal_;
  AuditReport audit_;
  std::size_t improvements_ = 0;
  std::optional<double> timeToFirstSolution_;
  bool refused_ = false;
};

}  // namespace stp::detail
