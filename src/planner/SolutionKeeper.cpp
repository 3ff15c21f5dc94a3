#include "SolutionKeeper.hpp"

#include <string>
#include <utility>
#include <variant>

#include "PathShortcut.hpp"
#include "stp/safety/PathAudit.hpp"

namespace stp::detail {
namespace {

namespace og = ompl::geometric;

/// Joins the solution's waypoints with the space's Dubins airplane paths.
FlightPath flightPathOf(const og::PathGeometric& solution, const DubinsAirplaneStateSpace& space) {
  FlightPath path;
  if (solution.getStateCount() == 1)
    path.append(DubinsPath(DubinsAirplaneStateSpace::toDubinsState(solution.getState(0))));
  for (std::size_t i = 0; i + 1 < solution.getStateCount(); ++i) {
    path.append(space.path(solution.getState(static_cast<unsigned>(i)),
                           solution.getState(static_cast<unsigned>(i + 1))));
  }
  return path;
}

}  // namespace

SolutionKeeper::SolutionKeeper(const PlanningProblem& problem, PlanStart start, const SafetyMap& map,
                               const DubinsAirplaneLimits& airplane,
                               std::function<void(const FlightPath&, double)> onImprovedSolution,
                               const QueryLimits& limits)
    : problem_(problem),
      start_(std::move(start)),
      map_(map),
      airplane_(airplane),
      onImprovedSolution_(std::move(onImprovedSolution)),
      limits_(limits) {}

void SolutionKeeper::noteSolution() {
  if (!timeToFirstSolution_) timeToFirstSolution_ = limits_.elapsed();
}

bool SolutionKeeper::offer(const og::PathGeometric& solution) {
  if (refused_) return false;
  noteSolution();
  FlightPath path = flightPathOf(solution, *problem_.space);
  if (!(path.length() < bestLength_ - 1e-9)) return true;
  const Loiter joined = problem_.goal->loiterFor(path.endState());
  AuditReport audit = std::visit(
      [&](const auto& start) { return auditFlightPath(path, start, joined, map_, airplane_); }, start_);
  if (!audit.passed) {
    refused_ = true;
    audit_ = std::move(audit);
    path_ = FlightPath();
    return false;
  }
  bestLength_ = path.length();
  ++improvements_;
  path_ = std::move(path);
  goal_ = joined;
  audit_ = std::move(audit);
  if (onImprovedSolution_) onImprovedSolution_(path_, bestLength_);
  return true;
}

bool SolutionKeeper::offerShortened(og::PathGeometric& solution) {
  const auto stop = [this] { return limits_.outOfTime(); };
  shortcutVertices(solution, *problem_.si, stop);
  smoothStates(solution, *problem_.si, stop);
  return offer(solution);
}

void SolutionKeeper::moveInto(PlanResult& result) {
  result.path = std::move(path_);
  if (goal_) result.goal = *goal_;
  result.audit = std::move(audit_);
  result.improvements = improvements_;
  result.timeToFirstSolution = timeToFirstSolution_;
}

}  // namespace stp::detail
