#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <variant>

#include "stp/dubins/DubinsState.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/planner/PlannerKind.hpp"
#include "stp/safety/Loiter.hpp"
#include "stp/safety/PathAudit.hpp"

namespace stp {

/// How a planning query ended. "No safe path" is a status, never an exception.
enum class PlanStatus {
  kSolved,                  ///< a safe path from the start to a goal loiter; it passed the audit
  kNoSolutionWithinBudget,  ///< the budget ran out (time or iterations) before any safe path
  kInvalidStart,            ///< the start loiter or state is not safe (see diagnostics.message)
  kInvalidGoal,             ///< the goal loiter is not safe
  kCancelled,               ///< the cancellation token fired before a safe path was found
  kRejectedByAudit,         ///< the planner produced a path the independent audit refused: a bug
};

inline const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kNoSolutionWithinBudget:
      return "no-solution-within-budget";
    case PlanStatus::kInvalidStart:
      return "invalid-start";
    case PlanStatus::kInvalidGoal:
      return "invalid-goal";
    case PlanStatus::kCancelled:
      return "cancelled";
    case PlanStatus::kRejectedByAudit:
      return "rejected-by-audit";
  }
  return "unknown";
}

/// Why a query went the way it did, as far as the planner can tell.
struct PlanDiagnostics {
  std::string message;                    ///< one human-readable sentence or two
  std::size_t treeStates = 0;             ///< states in the planner's tree at the end
  std::optional<double> closestApproach;  ///< smallest distanceGoal of any tree state [m] (unsolved runs)
  double horizontalDistance = 0.0;        ///< between the start and goal centres [m]
  double altitudeChange = 0.0;            ///< goal loiter altitude - start altitude [m]
  /// |altitudeChange| / horizontalDistance against tan(limit): false means the direct line is
  /// too steep, so only spiralling or a detour can make up the height.
  bool directClimbWithinLimit = true;
};

/// Where a query starts: the start loiter of SafePlanner::plan(Loiter, ...), or the state of
/// plan(DubinsState, ...).
using PlanStart = std::variant<Loiter, DubinsState>;

/// The outcome of SafePlanner::plan.
struct PlanResult {
  PlanStatus status = PlanStatus::kNoSolutionWithinBudget;
  /// From the point where the aircraft leaves the start circle to where it joins the goal circle;
  /// empty unless solved. The aircraft then keeps circling `goal`.
  FlightPath path;
  PlanStart start;                            ///< the query's start loiter or state
  Loiter goal;                                ///< the goal loiter, in the direction the path joins it
  double length = 0.0;                        ///< path.length() [m]
  std::optional<double> timeToFirstSolution;  ///< [s] from the start of plan()
  double planningTime = 0.0;                  ///< [s] spent in plan()
  /// Planner iterations spent: the loops of the tree planner that found the first path, then
  /// RRT*'s; 0 when the first path needed no tree (a direct or corridor path). nullopt when the
  /// query was refused before planning (kInvalidStart, kInvalidGoal).
  std::optional<std::size_t> iterations;
  std::size_t improvements = 0;                 ///< times a shorter safe path was found
  PlannerKind planner = PlannerKind::kRrtStar;  ///< the planner that ran
  AuditReport audit;                            ///< the independent audit of `path` (solved runs)
  PlanDiagnostics diagnostics;

  bool solved() const { return status == PlanStatus::kSolved; }
};

}  // namespace stp
