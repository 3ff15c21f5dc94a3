#include "stp/planner/SafePlanner.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

#include "BandCorridor.hpp"
#include "PlanOutcome.hpp"
#include "PlanningPhases.hpp"
#include "PlanningProblem.hpp"
#include "QueryLimits.hpp"
#include "SolutionKeeper.hpp"
#include "detail/Format.hpp"
#include "detail/SplitMix.hpp"
#include "stp/ompl/BandStateSampler.hpp"
#include "stp/ompl/DubinsAirplaneStateSpace.hpp"
#include "stp/safety/LoiterPlacement.hpp"
#include "stp/safety/TerrainBand.hpp"

namespace stp {
namespace {

using detail::fixedDecimals;

// The corridor that guides the first-path search is found on blocks of half a turn radius: fine
// enough for the valleys a loiter circle fits in, coarse enough to search in a millisecond.
constexpr double kCorridorBlockTurnRadii = 0.5;

void validateOptions(const PlannerOptions& o) {
  // Only a cast integer can be outside the enum; it must not fall through to some planner.
  if (std::find(kPlannerKinds.begin(), kPlannerKinds.end(), o.planner) == kPlannerKinds.end()) {
    throw InvalidArgumentError("unknown planner kind " + std::to_string(static_cast<int>(o.planner)));
  }
  if (!(o.goalBias >= 0.0 && o.goalBias <= 1.0)) throw InvalidArgumentError("goal bias must be in [0, 1]");
  if (!std::isfinite(o.range) || o.range <= 0.0)
    throw InvalidArgumentError("planner range must be positive [m]");
  if (o.circleStates == 0 || o.circleStates > 4096) {
    throw InvalidArgumentError("circle states per direction must be in [1, 4096]");
  }
  if (!std::isfinite(o.trackingMargin) || o.trackingMargin < 0.0) {
    throw InvalidArgumentError("tracking margin must be finite and >= 0 [m], got " +
                               fixedDecimals(o.trackingMargin, 2));
  }
}

/// The band the planner plans in: `map` shrunk by the options' tracking margin (the map itself,
/// shared, without one). Validates the options first.
std::shared_ptr<const SafetyMap> planningMapOf(const std::shared_ptr<const SafetyMap>& map,
                                               const PlannerOptions& options) {
  if (!map) throw InvalidArgumentError("SafePlanner: no safety map given");
  validateOptions(options);
  if (options.trackingMargin == 0.0) return map;
  return std::make_shared<const SafetyMap>(map->shrunkBy(options.trackingMargin));
}

/// The wind-aware limits of the options' envelope, after checking that `limits` and the map's
/// loiter radius are at least as conservative.
std::optional<WindAwareLimits> windAwareLimitsOf(const PlannerOptions& options,
                                                 const DubinsAirplaneLimits& limits, const SafetyMap& map) {
  if (!options.windEnvelope) return std::nullopt;
  const WindAwareLimits derived = deriveWindAwareLimits(*options.windEnvelope);
  const std::string wind =
      " for a wind bound of " + fixedDecimals(options.windEnvelope->maxWindSpeed, 2) + " m/s";
  if (!(limits.turnRadius >= derived.limits.turnRadius)) {
    throw InvalidArgumentError("turn radius " + fixedDecimals(limits.turnRadius, 2) +
                               " m is below the wind-aware minimum " +
                               fixedDecimals(derived.limits.turnRadius, 2) + " m" + wind);
  }
  if (!(limits.maxClimbAngle <= derived.limits.maxClimbAngle)) {
    throw InvalidArgumentError("climb angle " + fixedDecimals(limits.maxClimbAngle * 180.0 / kPi, 3) +
                               " deg is above the wind-aware limit " +
                               fixedDecimals(derived.limits.maxClimbAngle * 180.0 / kPi, 3) + " deg" + wind);
  }
  if (!(limits.maxDescentAngle <= derived.limits.maxDescentAngle)) {
    throw InvalidArgumentError("descent angle " + fixedDecimals(limits.maxDescentAngle * 180.0 / kPi, 3) +
                               " deg is above the wind-aware limit " +
                               fixedDecimals(derived.limits.maxDescentAngle * 180.0 / kPi, 3) + " deg" +
                               wind);
  }
  const double loiterRadius = map.parameters().loiterRadius;
  if (!(loiterRadius >= derived.loiterRadius)) {
    throw InvalidArgumentError("the map's loiter radius " + fixedDecimals(loiterRadius, 2) +
                               " m is below the wind-aware minimum " +
                               fixedDecimals(derived.loiterRadius, 2) + " m" + wind +
                               " (build the map with the derived loiter radius)");
  }
  return derived;
}

void validateBudget(const PlanBudget& b) {
  if (!std::isfinite(b.seconds) || b.seconds <= 0.0) {
    throw InvalidArgumentError("planning budget must be a positive number of seconds");
  }
}

}  // namespace

class SafePlanner::Impl {
  // Declared first: the maps and the band are built before everything that reads them.
  std::shared_ptr<const SafetyMap> map_;     // as given: the audit's band
  std::shared_ptr<const TerrainBand> band_;  // the planning band, shrunk by the tracking margin
  std::shared_ptr<const BandCells> cells_;
  PositionBox box_;
  detail::CoarseBand coarse_;

 public:
  Impl(std::shared_ptr<const SafetyMap> map, const DubinsAirplaneLimits& limits, PlannerOptions options)
      : map_(std::move(map)),
        band_(std::make_shared<TerrainBand>(planningMapOf(map_, options))),
        cells_(std::make_shared<BandCells>(band_)),
        coarse_(band_->map(), kCorridorBlockTurnRadii * limits.turnRadius),
        airplane_(limits),
        options_(std::move(options)),
        windAware_(windAwareLimitsOf(options_, limits, *map_)) {
    const double loiterRadius = band_->map().parameters().loiterRadius;
    if (limits.turnRadius > loiterRadius * (1.0 + 1e-12)) {
      throw InvalidArgumentError("turn radius " + fixedDecimals(limits.turnRadius, 2) +
                                 " m is larger than the map's loiter radius " +
                                 fixedDecimals(loiterRadius, 2) +
                                 " m: the loiter circles could not be flown");
    }
    box_ = planningBox();
    // The library never prints: OMPL's console output is off (ompl::msg::setLogLevel can undo it).
    static std::once_flag quiet;
    std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
  }

  const SafetyMap& map() const { return *map_; }
  const SafetyMap& planningMap() const { return band_->map(); }

  Loiter makeLoiter(double x, double y, LoiterDirection direction) const {
    if (options_.trackingMargin == 0.0) return placeLoiter(planningMap(), x, y, direction);
    try {
      return placeLoiter(planningMap(), x, y, direction);
    } catch (const LoiterPlacementError& e) {
      // what() begins with the code, which the new error adds again.
      std::string message = e.what();
      const std::string code = std::string(toString(e.code())) + ": ";
      if (message.rfind(code, 0) == 0) message.erase(0, code.size());
      throw LoiterPlacementError(message + marginNote(), e.reason(), e.nearestValid());
    }
  }

  /// Why a loiter cannot be a start or goal, or nullopt when it can.
  std::optional<std::string> loiterProblem(const Loiter& l) const {
    auto problem = stp::loiterProblem(*band_, l);
    if (problem) *problem += marginNote();
    return problem;
  }

  /// What a refusal says about the band it was made in: empty without a tracking margin.
  std::string marginNote() const {
    if (options_.trackingMargin == 0.0) return {};
    return " (in the band shrunk by the tracking margin of " + fixedDecimals(options_.trackingMargin, 2) +
           " m)";
  }

  PlanResult planFromLoiter(const Loiter& start, const Loiter& goal, const PlanBudget& budget,
                            const PlanCallbacks& callbacks) const {
    validateBudget(budget);
    PlanResult result;
    result.start = start;
    result.goal = goal;
    result.planner = options_.planner;
    detail::describeQueryGeometry(result.diagnostics, start.centreX, start.centreY, start.altitude, goal,
                                  airplane_.limits());
    if (const auto problem = loiterProblem(start)) {
      result.status = PlanStatus::kInvalidStart;
      result.diagnostics.message = "the start loiter is not safe: " + *problem;
      return result;
    }
    if (const auto problem = loiterProblem(goal)) {
      result.status = PlanStatus::kInvalidGoal;
      result.diagnostics.message = "the goal loiter is not safe: " + *problem;
      return result;
    }
    return solve(start.discretize(options_.circleStates), goal, budget, callbacks, result);
  }

  PlanResult planFromState(const DubinsState& start, const Loiter& goal, const PlanBudget& budget,
                           const PlanCallbacks& callbacks) const {
    validateBudget(budget);
    PlanResult result;
    result.start = start;
    result.goal = goal;
    result.planner = options_.planner;
    detail::describeQueryGeometry(result.diagnostics, start.x, start.y, start.z, goal, airplane_.limits());
    if (!std::isfinite(start.heading) || !band_->contains(start.x, start.y, start.z)) {
      result.status = PlanStatus::kInvalidStart;
      result.diagnostics.message =
          "the start state is not strictly inside the band between D- and D+" + marginNote();
      return result;
    }
    if (const auto problem = loiterProblem(goal)) {
      result.status = PlanStatus::kInvalidGoal;
      result.diagnostics.message = "the goal loiter is not safe: " + *problem;
      return result;
    }
    return solve({start}, goal, budget, callbacks, result);
  }

  DubinsAirplane airplane_;
  PlannerOptions options_;
  std::optional<WindAwareLimits> windAware_;

 private:
  PositionBox planningBox() const {
    const Bounds b = planningMap().geometry().bounds();
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    const FloatGrid& lower = planningMap().minSurfaceLayer();
    const FloatGrid& upper = planningMap().maxSurfaceLayer();
    for (std::size_t i = 0; i < lower.size(); ++i) {
      if (!std::isnan(lower.data()[i])) lo = std::min(lo, static_cast<double>(lower.data()[i]));
      if (!std::isnan(upper.data()[i])) hi = std::max(hi, static_cast<double>(upper.data()[i]));
    }
    if (!(lo < hi)) {
      lo = 0.0;
      hi = 1.0;  // no band anywhere: every query is refused before the box matters
    }
    return {b.minX, b.maxX, b.minY, b.maxY, lo - 1.0, hi + 1.0};
  }

  detail::ProblemSetup problemSetup() const {
    detail::ProblemSetup setup;
    setup.band = band_;
    setup.cells = cells_;
    setup.limits = airplane_.limits();
    setup.box = box_;
    setup.mediumAltitude = options_.mediumAltitude;
    setup.seed = options_.seed;
    setup.circleStates = options_.circleStates;
    return setup;
  }

  /// One query over fresh OMPL objects (PlanningProblem.hpp), in phases (PlanningPhases.hpp):
  /// - kRrt: OMPL's RRT until its first safe path (plainFirstPath);
  /// - kRrtConnect: the shortest safe direct path, else the corridor walk's path, else
  ///   RRT-Connect's first path, handed out as found and again shortened (seededFirstPath);
  /// - kRrtStarUnseeded: OMPL's RRT* from scratch, refining until the budget ends (the paper's);
  /// - kRrtStar (default): the first path of kRrtConnect, then RRT* takes over that path (and
  ///   RRT-Connect's start tree) and refines them until the budget ends (refine).
  /// Every path goes out through the keeper, audited; a refused one ends the query.
  /// `result` holds the query's start and geometry; `startStates` are the states it may leave from.
  PlanResult solve(std::vector<DubinsState> startStates, const Loiter& goal, const PlanBudget& budget,
                   const PlanCallbacks& callbacks, PlanResult& result) const {
    const detail::QueryLimits limits(budget, callbacks.cancellation);
    const detail::PlanningProblem problem =
        detail::setUpProblem(problemSetup(), std::move(startStates), goal);
    detail::SolutionKeeper keeper(problem, result.start, map(), airplane_.limits(),
                                  callbacks.onImprovedSolution, limits);
    detail::PhaseOutcome outcome;
    outcome.definition = problem.makeDefinition([&keeper] { keeper.noteSolution(); });
    if (outcome.definition->getStartStateCount() == 0) {  // refused before planning: no iterations
      result.status = PlanStatus::kInvalidStart;
      result.diagnostics.message = "no state of the start circle is inside the band";
      return result;
    }

    const DubinsAirplaneLimits& airplane = airplane_.limits();
    detail::TreeSettings trees;
    trees.seed = detail::splitMix64(options_.seed ^ 0x5a5a5a5aULL);
    trees.maxVerticalSlope = std::sin(std::max(airplane.maxClimbAngle, airplane.maxDescentAngle));
    trees.range = options_.range;
    trees.goalBias = options_.goalBias;
    const detail::PhaseContext context{problem, limits, keeper, trees};
    switch (options_.planner) {
      case PlannerKind::kRrtStar:
      case PlannerKind::kRrtConnect:
        outcome = detail::seededFirstPath(context, std::move(outcome.definition), coarse_, airplane);
        break;
      case PlannerKind::kRrt:
        outcome = detail::plainFirstPath(context, std::move(outcome.definition));
        break;
      case PlannerKind::kRrtStarUnseeded:
        break;
    }
    if (options_.planner == PlannerKind::kRrtStar || options_.planner == PlannerKind::kRrtStarUnseeded)
      outcome = detail::refine(context, std::move(outcome), options_.planner == PlannerKind::kRrtStar);

    result.iterations = outcome.iterations;
    result.diagnostics.treeStates = outcome.treeStates;
    result.planningTime = limits.elapsed();
    const bool refused = !keeper.healthy();
    keeper.moveInto(result);
    std::optional<double> closestApproach;
    if (outcome.definition->hasApproximateSolution())
      closestApproach = outcome.definition->getSolutionDifference();
    detail::settleOutcome(result, refused, limits.cancelled(), closestApproach);
    return result;
  }
};

SafePlanner::SafePlanner(std::shared_ptr<const SafetyMap> map, const DubinsAirplaneLimits& limits,
                         PlannerOptions options)
    : impl_(std::make_unique<Impl>(std::move(map), limits, std::move(options))) {}
SafePlanner::~SafePlanner() = default;
SafePlanner::SafePlanner(SafePlanner&&) noexcept = default;
SafePlanner& SafePlanner::operator=(SafePlanner&&) noexcept = default;

const SafetyMap& SafePlanner::map() const { return impl_->map(); }
const SafetyMap& SafePlanner::planningMap() const { return impl_->planningMap(); }
const std::optional<WindAwareLimits>& SafePlanner::windAwareLimits() const { return impl_->windAware_; }
const DubinsAirplaneLimits& SafePlanner::limits() const { return impl_->airplane_.limits(); }
const PlannerOptions& SafePlanner::options() const { return impl_->options_; }

Loiter SafePlanner::makeLoiter(double x, double y, LoiterDirection direction) const {
  return impl_->makeLoiter(x, y, direction);
}

PlanResult SafePlanner::plan(const Loiter& start, const Loiter& goal, const PlanBudget& budget,
                             const PlanCallbacks& callbacks) const {
  return impl_->planFromLoiter(start, goal, budget, callbacks);
}

PlanResult SafePlanner::plan(const DubinsState& start, const Loiter& goal, const PlanBudget& budget,
                             const PlanCallbacks& callbacks) const {
  return impl_->planFromState(start, goal, budget, callbacks);
}

std::vector<std::string> SafePlanner::availablePlanners() {
  std::vector<std::string> names;
  for (const PlannerKind kind : kPlannerKinds) names.emplace_back(toString(kind));
  return names;
}

}  // namespace stp
