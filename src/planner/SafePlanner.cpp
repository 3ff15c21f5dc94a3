#include "stp/planner/SafePlanner.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <sstream>

#include "BandCorridor.hpp"
#include "CorridorWalk.hpp"
#include "PathShortcut.hpp"
#include "SeededPlanner.hpp"
#include "SeededRRTConnect.hpp"
#include "SeededRRTstar.hpp"
#include "ShortestPairs.hpp"
#include "stp/Heading.hpp"
#include "stp/detail/SplitMix.hpp"
#include "stp/ompl/BandStateSampler.hpp"
#include "stp/ompl/CircleGoalRegion.hpp"
#include "stp/ompl/DubinsAirplaneStateSpace.hpp"
#include "stp/ompl/TerrainValidity.hpp"
#include "stp/planner/TerrainBand.hpp"

namespace stp {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

constexpr double kCentreTolerance = 1e-6;  // [m] a loiter centre must be a cell centre
// The corridor that guides the first-path search is found on blocks of half a turn radius: fine
// enough for the valleys a loiter circle fits in, coarse enough to search in a millisecond.
constexpr double kCorridorBlockTurnRadii = 0.5;
// The corridor's altitude profile uses this share of the climb and descent gradients: the walk
// flies chords between block centres, shorter than the 8-connected corridor (by up to 8 %) and so
// steeper, and a chord steeper than the limit needs a detour that rarely fits in a valley.
constexpr double kCorridorGradientShare = 0.8;
// The walk's shortest hop [turn radii]: a hop to a state a few blocks ahead but off the current
// heading needs a loop, so short hops mostly fail and cost a motion check each.
constexpr double kCorridorMinHopTurnRadii = 4.0;
// Motion checks the corridor walk may spend before RRT-Connect takes over.
constexpr std::size_t kCorridorChecks = 400;
// Share of RRT-Connect's samples drawn about the corridor when the walk did not get through: a
// misleading corridor (one the aircraft cannot fly, e.g. a descent by switchbacks) must leave
// most of the sampling uniform.
constexpr double kGuidedSampleShare = 0.25;

std::string metres(double v, int precision = 1) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(precision);
  out << v;
  return out.str();
}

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
}

void validateBudget(const PlanBudget& b) {
  if (!std::isfinite(b.seconds) || b.seconds <= 0.0) {
    throw InvalidArgumentError("planning budget must be a positive number of seconds");
  }
}

}  // namespace

class SafePlanner::Impl {
  // Declared first: the band is built before everything that reads it.
  std::shared_ptr<const TerrainBand> band_;
  std::shared_ptr<const BandCells> cells_;
  PositionBox box_;
  detail::CoarseBand coarse_;

 public:
  Impl(std::shared_ptr<const SafetyMap> map, const DubinsAirplaneLimits& limits, PlannerOptions options)
      : band_(std::make_shared<TerrainBand>(std::move(map))),
        cells_(std::make_shared<BandCells>(band_)),
        coarse_(band_->map(), kCorridorBlockTurnRadii * limits.turnRadius),
        airplane_(limits),
        options_(std::move(options)) {
    validateOptions(options_);
    const double loiterRadius = band_->map().parameters().loiterRadius;
    if (limits.turnRadius > loiterRadius * (1.0 + 1e-12)) {
      throw InvalidArgumentError("turn radius " + metres(limits.turnRadius, 2) +
                                 " m is larger than the map's loiter radius " + metres(loiterRadius, 2) +
                                 " m: the loiter circles could not be flown");
    }
    box_ = planningBox();
    // The library never prints: OMPL's console output is off (ompl::msg::setLogLevel can undo it).
    static std::once_flag quiet;
    std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
  }

  const SafetyMap& map() const { return band_->map(); }

  Loiter makeLoiter(double x, double y, LoiterDirection direction) const {
    if (!std::isfinite(x) || !std::isfinite(y)) throw InvalidArgumentError("loiter centre must be finite");
    const SafetyMap& m = map();
    auto nearest = [&]() -> std::optional<Loiter> {
      const auto circle = m.nearestValidLoiterCentre(x, y);
      if (!circle) return std::nullopt;
      return Loiter{circle->centreX, circle->centreY, circle->altitude, circle->radius, direction};
    };
    auto describeNearest = [](const std::optional<Loiter>& l) {
      return l ? "; the nearest valid centre is (" + metres(l->centreX) + ", " + metres(l->centreY) + ")"
               : std::string("; the map has no valid loiter centre");
    };
    const std::string where = "(" + metres(x) + ", " + metres(y) + ")";
    const auto cell = m.geometry().cellAt(x, y);
    if (!cell) {
      const auto n = nearest();
      throw LoiterPlacementError("loiter centre " + where + " is off the map" + describeNearest(n),
                                 LoiterRefusal::kOffMap, n);
    }
    if (const auto circle = m.loiterCircleAt(x, y)) {
      return {circle->centreX, circle->centreY, circle->altitude, circle->radius, direction};
    }
    const double floor = m.loiterFloorLayer()(cell->col, cell->row);
    const double ceiling = m.loiterCeilingLayer()(cell->col, cell->row);
    const auto n = nearest();
    if (std::isnan(floor) || std::isnan(ceiling)) {
      throw LoiterPlacementError("the loiter circle about " + where +
                                     " reaches unknown terrain (the map edge or a nodata hole)" +
                                     describeNearest(n),
                                 LoiterRefusal::kUnknownTerrain, n);
    }
    throw LoiterPlacementError("the loiter circle about " + where +
                                   " does not fit in the band: its floor H- is " + metres(floor) +
                                   " m and its ceiling H+ " + metres(ceiling) + " m" + describeNearest(n),
                               LoiterRefusal::kBandTooNarrow, n);
  }

  /// Why a loiter cannot be a start or goal, or nullopt when it can.
  std::optional<std::string> loiterProblem(const Loiter& l) const {
    const SafetyMap& m = map();
    if (!std::isfinite(l.centreX) || !std::isfinite(l.centreY) || !std::isfinite(l.altitude)) {
      return std::string("its centre or altitude is not finite");
    }
    if (!(std::abs(l.radius - m.parameters().loiterRadius) <= 1e-9 * m.parameters().loiterRadius)) {
      return "its radius " + metres(l.radius, 2) + " m is not the map's loiter radius " +
             metres(m.parameters().loiterRadius, 2) + " m";
    }
    const auto cell = m.geometry().cellAt(l.centreX, l.centreY);
    if (!cell) return std::string("its centre is off the map");
    if (std::abs(m.geometry().cellCentreX(cell->col) - l.centreX) > kCentreTolerance ||
        std::abs(m.geometry().cellCentreY(cell->row) - l.centreY) > kCentreTolerance) {
      return std::string("its centre is not a cell centre (build it with SafePlanner::makeLoiter)");
    }
    if (m.validLoiterMask()(cell->col, cell->row) == 0)
      return std::string("its centre is not a valid loiter centre");
    const double floor = m.loiterFloorLayer()(cell->col, cell->row);
    const double ceiling = m.loiterCeilingLayer()(cell->col, cell->row);
    if (!(l.altitude > floor && l.altitude < ceiling)) {
      return "its altitude " + metres(l.altitude) + " m is outside the safe range (" + metres(floor) + ", " +
             metres(ceiling) + ") m";
    }
    // The circle itself, certified like any flown path: with the weaker loiter tests
    // (LoiterTest::kDisk, TerrainModel::kSamples) a valid centre's circle can still leave the band
    // of the interpolated layers, and the aircraft would circle there indefinitely.
    const DubinsPath orbit = l.orbitFrom(0.0);
    if (!band_->certifier().certify(orbit, orbit.maxVerticalSlope()).safe) {
      return std::string(
          "its circle leaves the band between D- and D+ (the map's loiter test is weaker than "
          "the band; use LoiterTest::kRing)");
    }
    return std::nullopt;
  }

  PlanResult planFromLoiter(const Loiter& start, const Loiter& goal, const PlanBudget& budget,
                            const PlanCallbacks& callbacks) const {
    validateBudget(budget);
    PlanResult result;
    result.start = start;
    result.goal = goal;
    result.planner = options_.planner;
    fillGeometry(result.diagnostics, start.centreX, start.centreY, start.altitude, goal);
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
    return solve(start.discretize(options_.circleStates), &start, nullptr, goal, budget, callbacks, result);
  }

  PlanResult planFromState(const DubinsState& start, const Loiter& goal, const PlanBudget& budget,
                           const PlanCallbacks& callbacks) const {
    validateBudget(budget);
    PlanResult result;
    result.start = Loiter{start.x, start.y, start.z, 0.0, LoiterDirection::kCounterClockwise};
    result.goal = goal;
    result.planner = options_.planner;
    fillGeometry(result.diagnostics, start.x, start.y, start.z, goal);
    if (!std::isfinite(start.heading) || !band_->contains(start.x, start.y, start.z)) {
      result.status = PlanStatus::kInvalidStart;
      result.diagnostics.message = "the start state is not strictly inside the band between D- and D+";
      return result;
    }
    if (const auto problem = loiterProblem(goal)) {
      result.status = PlanStatus::kInvalidGoal;
      result.diagnostics.message = "the goal loiter is not safe: " + *problem;
      return result;
    }
    return solve({start}, nullptr, &start, goal, budget, callbacks, result);
  }

  DubinsAirplane airplane_;
  PlannerOptions options_;

 private:
  void fillGeometry(PlanDiagnostics& d, double x, double y, double z, const Loiter& goal) const {
    d.horizontalDistance = std::hypot(goal.centreX - x, goal.centreY - y);
    d.altitudeChange = goal.altitude - z;
    const double limit =
        d.altitudeChange >= 0.0 ? airplane_.limits().maxClimbAngle : airplane_.limits().maxDescentAngle;
    d.directClimbWithinLimit = std::abs(d.altitudeChange) <= std::tan(limit) * d.horizontalDistance;
  }

  PositionBox planningBox() const {
    const Bounds b = map().geometry().bounds();
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    const FloatGrid& lower = map().minSurfaceLayer();
    const FloatGrid& upper = map().maxSurfaceLayer();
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

  /// The goal circle's discrete states that are inside the band.
  static std::vector<ob::ScopedState<DubinsAirplaneStateSpace>> validGoalStates(
      const ob::SpaceInformation& si, const CircleGoalRegion& goal) {
    std::vector<ob::ScopedState<DubinsAirplaneStateSpace>> goals;
    for (const DubinsState& g : goal.discreteStates()) {
      ob::ScopedState<DubinsAirplaneStateSpace> state(si.getStateSpace());
      state->set(g);
      if (si.isValid(state.get())) goals.push_back(state);
    }
    return goals;
  }

  /// Tries the direct Dubins airplane paths from the start states to the goal circle's states,
  /// shortest first, and adds the first safe one to `pdef` as its solution. Tree planners grow
  /// hundreds of states even where a direct path is safe; a few certified motions answer open
  /// terrain in about a millisecond.
  static bool connectDirectly(const ob::SpaceInformation& si, ob::ProblemDefinition& pdef,
                              const std::vector<const ob::State*>& goals) {
    constexpr std::size_t kAttempts = 8;
    std::vector<const ob::State*> starts;
    for (unsigned i = 0; i < pdef.getStartStateCount(); ++i) starts.push_back(pdef.getStartState(i));
    for (const detail::PairLength& pair : detail::shortestPairs(si, starts, goals, kAttempts)) {
      if (!si.checkMotion(starts[pair.from], goals[pair.to])) continue;
      auto path =
          std::make_shared<og::PathGeometric>(pdef.getSpaceInformation(), starts[pair.from], goals[pair.to]);
      pdef.addSolutionPath(path, false, 0.0, "direct");
      return true;
    }
    return false;
  }

  /// A corridor from the start to the goal loiter through the band (BandCorridor.hpp) as a
  /// sampler guide, or null when the coarse search finds none.
  std::shared_ptr<const SamplerGuide> corridorGuide(const DubinsState& from, const Loiter& goal) const {
    const DubinsState to{goal.centreX, goal.centreY, goal.altitude, 0.0};
    const auto corridor = detail::findCorridor(
        coarse_, from, to, kCorridorGradientShare * std::tan(airplane_.limits().maxClimbAngle),
        kCorridorGradientShare * std::tan(airplane_.limits().maxDescentAngle));
    if (!corridor) return nullptr;
    auto guide = std::make_shared<SamplerGuide>();
    guide->states = *corridor;
    guide->share = kGuidedSampleShare;
    guide->spread = coarse_.blockSize();
    return guide;
  }

  /// Joins the solution's waypoints with the space's Dubins airplane paths.
  static FlightPath flightPathOf(const og::PathGeometric& solution, const DubinsAirplaneStateSpace& space) {
    FlightPath path;
    if (solution.getStateCount() == 1)
      path.append(DubinsPath(DubinsAirplaneStateSpace::toDubinsState(solution.getState(0))));
    for (std::size_t i = 0; i + 1 < solution.getStateCount(); ++i) {
      path.append(space.path(solution.getState(static_cast<unsigned>(i)),
                             solution.getState(static_cast<unsigned>(i + 1))));
    }
    return path;
  }

  /// One query over a fresh space information. Planners (PlannerOptions::planner):
  /// - kRrt: OMPL's RRT until its first safe path;
  /// - kRrtConnect: the shortest safe direct path, or else the corridor walk's path
  ///   (CorridorWalk.hpp), or else OMPL's RRT-Connect's first path (samples partly about the
  ///   corridor); handed out as found, then again with its detours cut (shortcutVertices) and its
  ///   inner states shortened locally (smoothStates);
  /// - kRrtStarUnseeded: OMPL's RRT* from scratch, refining until the budget ends (the paper's);
  /// - kRrtStar (default): the first path of kRrtConnect, then RRT* takes over that path (and
  ///   RRT-Connect's start tree) and refines them until the budget ends (SeededRRTstar::adopt).
  ///   The first path comes as fast as those find it; the refinement is RRT*'s.
  PlanResult solve(const std::vector<DubinsState>& startStates, const Loiter* startLoiter,
                   const DubinsState* startState, const Loiter& goal, const PlanBudget& budget,
                   const PlanCallbacks& callbacks, PlanResult& result) const {
    const auto began = Clock::now();
    const auto deadline =
        began + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget.seconds));
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - began).count(); };

    auto space =
        std::make_shared<DubinsAirplaneStateSpace>(airplane_.limits(), box_, options_.mediumAltitude);
    space->setLongestValidSegmentLength(map().geometry().cellSize());
    // Samplers draw from the band, near the guide while one is set (the first-path phase).
    auto samplerSeed = std::make_shared<std::uint64_t>(detail::splitMix64(options_.seed));
    auto guide = std::make_shared<std::shared_ptr<const SamplerGuide>>();
    auto cells = cells_;
    space->setStateSamplerAllocator([cells, samplerSeed, guide](const ob::StateSpace* s) {
      *samplerSeed = detail::splitMix64(*samplerSeed);
      return std::make_shared<BandStateSampler>(s, cells, *samplerSeed, *guide);
    });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<TerrainValidityChecker>(si, band_));
    si->setMotionValidator(std::make_shared<TerrainMotionValidator>(si, band_));
    si->setup();

    auto goalRegion = std::make_shared<CircleGoalRegion>(si, goal, options_.circleStates,
                                                         detail::splitMix64(options_.seed + 7));
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    auto makeProblem = [&] {
      auto pdef = std::make_shared<ob::ProblemDefinition>(si);
      for (const DubinsState& s : startStates) {
        ob::ScopedState<DubinsAirplaneStateSpace> state(space);
        state->set(s);
        if (si->isValid(state.get())) pdef->addStartState(state);
      }
      pdef->setGoal(goalRegion);
      pdef->setOptimizationObjective(objective);
      pdef->setIntermediateSolutionCallback(
          [&](const ob::Planner*, const std::vector<const ob::State*>&, ob::Cost) {
            if (!result.timeToFirstSolution) result.timeToFirstSolution = elapsed();
          });
      return pdef;
    };
    ob::ProblemDefinitionPtr problem = makeProblem();
    if (problem->getStartStateCount() == 0) {
      result.status = PlanStatus::kInvalidStart;
      result.diagnostics.message = "no state of the start circle is inside the band";
      return result;
    }

    auto cancelled = [&] { return callbacks.cancellation && callbacks.cancellation->cancelled(); };
    auto outOfTime = [&] { return cancelled() || Clock::now() >= deadline; };
    auto iterationLimit = [&](std::size_t done) {
      return budget.maxIterations > 0 && done >= budget.maxIterations;
    };

    double bestLength = std::numeric_limits<double>::infinity();
    // Audits a solution and keeps it when it is shorter than the best so far; false when the
    // audit refused it (a bug: nothing is returned then).
    auto consider = [&](const og::PathGeometric& solution) {
      if (!result.timeToFirstSolution) result.timeToFirstSolution = elapsed();
      FlightPath path = flightPathOf(solution, *space);
      if (!(path.length() < bestLength - 1e-9)) return true;
      const Loiter joined = goalRegion->loiterFor(path.endState());
      AuditReport audit = startLoiter != nullptr
                              ? auditFlightPath(path, *startLoiter, joined, map(), airplane_.limits())
                              : auditFlightPath(path, *startState, joined, map(), airplane_.limits());
      if (!audit.passed) {
        result.status = PlanStatus::kRejectedByAudit;
        result.audit = std::move(audit);
        result.path = FlightPath();
        result.diagnostics.message =
            "internal error: the planner produced a path the audit refused (" +
            (result.audit.violations.empty() ? std::string("?") : result.audit.violations.front()) +
            "); nothing is returned";
        return false;
      }
      bestLength = path.length();
      ++result.improvements;
      result.path = std::move(path);
      result.goal = joined;
      result.audit = std::move(audit);
      if (callbacks.onImprovedSolution) callbacks.onImprovedSolution(result.path, bestLength);
      return true;
    };

    const PlannerKind kind = options_.planner;
    const std::uint64_t seed = detail::splitMix64(options_.seed ^ 0x5a5a5a5aULL);
    const double slope =
        std::sin(std::max(airplane_.limits().maxClimbAngle, airplane_.limits().maxDescentAngle));
    std::size_t iterations = 0;  // finished phases
    std::function<std::size_t()> treeSize = [] { return std::size_t{0}; };
    bool healthy = true;  // no audit refusal

    // Phase 1: a first path. The default and RRT-Connect try the shortest direct paths first;
    // then a non-optimising planner runs until its first path (RRT-Connect's detours are cut).
    // Its iterations are the evaluations of the termination condition (once per loop), so that
    // an iteration budget is exact and a seed reproduces the query.
    std::shared_ptr<detail::SeededRRTConnect> connect;
    bool found = false;
    if (kind == PlannerKind::kRrtStar || kind == PlannerKind::kRrtConnect) {
      const auto goalStates = validGoalStates(*si, *goalRegion);
      std::vector<const ob::State*> goals;
      for (const auto& g : goalStates) goals.push_back(g.get());
      found = connectDirectly(*si, *problem, goals);
      if (!found) {
        // Then along a coarse corridor through the band: a few dozen certified hops where the
        // corridor is flyable; its states guide RRT-Connect's samples where it is not.
        *guide = corridorGuide(startStates.front(), goal);
        if (*guide) {
          const double turnRadius = airplane_.limits().turnRadius;
          const auto minStride = static_cast<std::ptrdiff_t>(
              std::ceil(kCorridorMinHopTurnRadii * turnRadius / coarse_.blockSize()));
          std::vector<const ob::State*> starts;
          for (unsigned i = 0; i < problem->getStartStateCount(); ++i)
            starts.push_back(problem->getStartState(i));
          auto walked = std::make_shared<og::PathGeometric>(detail::walkCorridor(
              si, starts, (*guide)->states, goals, 2.0 * turnRadius, minStride, kCorridorChecks, outOfTime));
          if (walked->getStateCount() >= 2) {
            problem->addSolutionPath(walked, false, 0.0, "corridor");
            found = true;
          }
        }
      }
      if (found) healthy = consider(*problem->getSolutionPath()->as<og::PathGeometric>());
    }
    if (!found && kind != PlannerKind::kRrtStarUnseeded) {
      ob::PlannerPtr planner;
      if (kind == PlannerKind::kRrt) {
        auto rrt = std::make_shared<detail::SeededPlanner<og::RRT>>(si, seed, slope);
        rrt->setRange(options_.range);
        rrt->setGoalBias(options_.goalBias);
        treeSize = [rrt] { return rrt->treeSize(); };
        planner = rrt;
      } else {
        connect = std::make_shared<detail::SeededRRTConnect>(si, seed, slope);
        connect->setRange(options_.range);
        treeSize = [connect] { return connect->treeSize(); };
        planner = connect;
      }
      planner->setProblemDefinition(problem);
      planner->setup();
      std::size_t evaluations = 0;
      planner->solve(
          ob::PlannerTerminationCondition([&] { return outOfTime() || iterationLimit(++evaluations); }));
      iterations = evaluations;
      if (problem->hasExactSolution())
        healthy = consider(*problem->getSolutionPath()->as<og::PathGeometric>());
    }

    guide->reset();  // RRT* samples uniformly: its refinement must see the whole band

    // The first path goes out as soon as it exists; then its detours are cut (shortcutVertices)
    // and its inner states shortened locally (smoothStates), and the result goes out as an
    // improvement. A tree planner's first path zigzags through its random samples.
    if (healthy && (kind == PlannerKind::kRrtStar || kind == PlannerKind::kRrtConnect) &&
        problem->hasExactSolution() && !(budget.stopAtFirstSolution && !result.path.empty()) &&
        !outOfTime()) {
      auto& first = *problem->getSolutionPath()->as<og::PathGeometric>();
      detail::shortcutVertices(first, *si, outOfTime);
      detail::smoothStates(first, *si, outOfTime);
      healthy = consider(first);  // audited and kept only when shorter
    }

    // Phase 2: RRT* refines (from phase 1's tree and path, if any) until the budget ends.
    const bool refine = kind == PlannerKind::kRrtStar || kind == PlannerKind::kRrtStarUnseeded;
    if (refine && healthy && !(budget.stopAtFirstSolution && !result.path.empty()) && !outOfTime() &&
        !iterationLimit(iterations)) {
      const ob::ProblemDefinitionPtr first = problem;
      if (kind == PlannerKind::kRrtStar) problem = makeProblem();
      auto star = std::make_shared<detail::SeededRRTstar>(si, detail::splitMix64(seed + 1), slope);
      star->setRange(options_.range);
      star->setGoalBias(options_.goalBias);
      // The default drops tree states that cannot lie on a path shorter than the best one (cost
      // to come + the goal region's distance): fewer states to search and rewire. On davosdorf's
      // paper scenario the 5 s median length fell from 10.05 to 9.86 km. kRrtStarUnseeded stays
      // OMPL's plain RRT*, as in the paper.
      if (kind == PlannerKind::kRrtStar) star->setTreePruning(true);
      star->setProblemDefinition(problem);
      star->setup();
      if (first != problem && first->hasExactSolution()) {
        std::vector<const ob::State*> states;
        std::vector<std::ptrdiff_t> parents;
        if (connect) connect->startTree(states, parents);
        star->adopt(states, parents, *first->getSolutionPath()->as<og::PathGeometric>());
      }
      connect.reset();
      treeSize = [star] { return star->treeSize(); };
      const std::size_t before = iterations;
      // In slices of a fixed number of iterations, so that an iteration budget gives the same
      // result on any machine; after each slice the best path is audited and reported.
      constexpr std::size_t kSliceIterations = 200;
      double treeBest = std::numeric_limits<double>::infinity();  // RRT*'s best cost so far
      while (true) {
        const std::size_t sliceEnd = star->numIterations() + kSliceIterations;
        star->solve(ob::PlannerTerminationCondition([&] {
          return outOfTime() || iterationLimit(before + star->numIterations()) ||
                 star->numIterations() >= sliceEnd;
        }));
        if (problem->hasExactSolution() && star->bestCost().value() < treeBest) {
          // RRT*'s best path improved: hand out a copy with its detours cut (the tree keeps its own).
          treeBest = star->bestCost().value();
          og::PathGeometric solution(*problem->getSolutionPath()->as<og::PathGeometric>());
          if (kind == PlannerKind::kRrtStar) {
            detail::shortcutVertices(solution, *si, outOfTime);
            detail::smoothStates(solution, *si, outOfTime);
          }
          healthy = consider(solution);
          if (!healthy || budget.stopAtFirstSolution) break;
        }
        if (outOfTime() || iterationLimit(before + star->numIterations())) break;
      }
      iterations = before + star->numIterations();
    }

    result.iterations = iterations;
    result.diagnostics.treeStates = treeSize();
    result.planningTime = elapsed();
    if (!healthy) return result;
    if (!result.path.empty()) {
      result.status = PlanStatus::kSolved;
      result.length = result.path.length();
      result.diagnostics.message = "safe path of " + metres(result.length) + " m";
      return result;
    }
    result.status = cancelled() ? PlanStatus::kCancelled : PlanStatus::kNoSolutionWithinBudget;
    if (problem->hasApproximateSolution())
      result.diagnostics.closestApproach = problem->getSolutionDifference();
    std::ostringstream message;
    message << (cancelled() ? "cancelled" : "no safe path within the budget") << " after "
            << metres(result.planningTime, 2) << " s (" << result.iterations << " iterations, "
            << result.diagnostics.treeStates << " tree states)";
    if (result.diagnostics.closestApproach) {
      message << "; the closest tree state is " << metres(*result.diagnostics.closestApproach)
              << " m from the goal circle";
    }
    if (!result.diagnostics.directClimbWithinLimit) {
      message << "; the goal is " << metres(std::abs(result.diagnostics.altitudeChange)) << " m "
              << (result.diagnostics.altitudeChange > 0 ? "higher" : "lower") << " over "
              << metres(result.diagnostics.horizontalDistance) << " m, steeper than the "
              << (result.diagnostics.altitudeChange > 0 ? "climb" : "descent")
              << " limit: only spiralling or a detour can make up the height";
    }
    result.diagnostics.message = message.str();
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
