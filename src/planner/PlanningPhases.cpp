#include "PlanningPhases.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRT.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "CorridorWalk.hpp"
#include "SeededPlanner.hpp"
#include "SeededRRTstar.hpp"
#include "ShortestPairs.hpp"
#include "detail/SplitMix.hpp"

namespace stp::detail {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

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
// RRT* runs in slices of this many iterations, so that an iteration budget gives the same result
// on any machine; after each slice its best path is audited and handed out.
constexpr std::size_t kSliceIterations = 200;

/// The goal circle's discrete states that are inside the band.
std::vector<ob::ScopedState<DubinsAirplaneStateSpace>> validGoalStates(const ob::SpaceInformation& si,
                                                                       const CircleGoalRegion& goal) {
  std::vector<ob::ScopedState<DubinsAirplaneStateSpace>> goals;
  for (const DubinsState& g : goal.discreteStates()) {
    ob::ScopedState<DubinsAirplaneStateSpace> state(si.getStateSpace());
    state->set(g);
    if (si.isValid(state.get())) goals.push_back(state);
  }
  return goals;
}

std::vector<const ob::State*> startStatesOf(const ob::ProblemDefinition& pdef) {
  std::vector<const ob::State*> starts;
  for (unsigned i = 0; i < pdef.getStartStateCount(); ++i) starts.push_back(pdef.getStartState(i));
  return starts;
}

/// Tries the direct Dubins airplane paths from the start states to the goal circle's states,
/// shortest first, and adds the first safe one to `pdef` as its solution. Tree planners grow
/// hundreds of states even where a direct path is safe; a few certified motions answer open
/// terrain in about a millisecond.
bool connectDirectly(const ob::SpaceInformation& si, ob::ProblemDefinition& pdef,
                     const std::vector<const ob::State*>& goals) {
  constexpr std::size_t kAttempts = 8;
  const std::vector<const ob::State*> starts = startStatesOf(pdef);
  for (const PairLength& pair : shortestPairs(si, starts, goals, kAttempts)) {
    if (!si.checkMotion(starts[pair.from], goals[pair.to])) continue;
    auto path =
        std::make_shared<og::PathGeometric>(pdef.getSpaceInformation(), starts[pair.from], goals[pair.to]);
    pdef.addSolutionPath(path, false, 0.0, "direct");
    return true;
  }
  return false;
}

/// A corridor from `from` to the goal loiter through the band (BandCorridor.hpp) as a sampler
/// guide, or null when the coarse search finds none.
std::shared_ptr<const SamplerGuide> corridorGuide(const CoarseBand& coarse,
                                                  const DubinsAirplaneLimits& airplane,
                                                  const DubinsState& from, const Loiter& goal) {
  const DubinsState to{goal.centreX, goal.centreY, goal.altitude, 0.0};
  const auto corridor =
      findCorridor(coarse, from, to, kCorridorGradientShare * std::tan(airplane.maxClimbAngle),
                   kCorridorGradientShare * std::tan(airplane.maxDescentAngle));
  if (!corridor) return nullptr;
  auto guide = std::make_shared<SamplerGuide>();
  guide->states = *corridor;
  guide->share = kGuidedSampleShare;
  guide->spread = coarse.blockSize();
  return guide;
}

/// Runs a planner that stops at its first path until then or until the query's limits, and hands
/// that path to the keeper. Returns the evaluations of the termination condition.
std::size_t runToFirstPath(ob::Planner& planner, const ob::ProblemDefinitionPtr& definition,
                           const PhaseContext& c) {
  planner.setProblemDefinition(definition);
  planner.setup();
  std::size_t evaluations = 0;
  planner.solve(ob::PlannerTerminationCondition(
      [&] { return c.limits.outOfTime() || c.limits.iterationLimit(++evaluations); }));
  if (definition->hasExactSolution()) c.keeper.offer(*definition->getSolutionPath()->as<og::PathGeometric>());
  return evaluations;
}

}  // namespace

PhaseOutcome seededFirstPath(const PhaseContext& c, ob::ProblemDefinitionPtr definition,
                             const CoarseBand& coarse, const DubinsAirplaneLimits& airplane) {
  const ob::SpaceInformationPtr& si = c.problem.si;
  PhaseOutcome outcome;
  outcome.definition = std::move(definition);
  ob::ProblemDefinition& pdef = *outcome.definition;
  const auto goalStates = validGoalStates(*si, *c.problem.goal);
  std::vector<const ob::State*> goals;
  for (const auto& g : goalStates) goals.push_back(g.get());
  bool found = connectDirectly(*si, pdef, goals);
  if (!found) {
    // Then along a coarse corridor through the band: a few dozen certified hops where the
    // corridor is flyable; its states guide RRT-Connect's samples where it is not.
    *c.problem.guide = corridorGuide(coarse, airplane, c.problem.startStates.front(), c.problem.goalLoiter);
    if (const auto& guide = *c.problem.guide) {
      const double turnRadius = airplane.turnRadius;
      const auto minStride =
          static_cast<std::ptrdiff_t>(std::ceil(kCorridorMinHopTurnRadii * turnRadius / coarse.blockSize()));
      auto walked = std::make_shared<og::PathGeometric>(
          walkCorridor(si, startStatesOf(pdef), guide->states, goals, 2.0 * turnRadius, minStride,
                       kCorridorChecks, [&c] { return c.limits.outOfTime(); }));
      if (walked->getStateCount() >= 2) {
        pdef.addSolutionPath(walked, false, 0.0, "corridor");
        found = true;
      }
    }
  }
  if (found) {
    c.keeper.offer(*pdef.getSolutionPath()->as<og::PathGeometric>());
  } else {
    outcome.connect = std::make_shared<SeededRRTConnect>(si, c.trees.seed, c.trees.maxVerticalSlope);
    outcome.connect->setRange(c.trees.range);
    outcome.iterations = runToFirstPath(*outcome.connect, outcome.definition, c);
    outcome.treeStates = outcome.connect->treeSize();
  }
  c.problem.guide->reset();  // the corridor guides RRT-Connect only: RRT* must see the whole band

  if (c.keeper.healthy() && pdef.hasExactSolution() &&
      !(c.limits.stopAtFirstSolution() && c.keeper.hasPath()) && !c.limits.outOfTime()) {
    c.keeper.offerShortened(*pdef.getSolutionPath()->as<og::PathGeometric>());
  }
  return outcome;
}

PhaseOutcome plainFirstPath(const PhaseContext& c, ob::ProblemDefinitionPtr definition) {
  PhaseOutcome outcome;
  outcome.definition = std::move(definition);
  auto rrt = std::make_shared<SeededPlanner<og::RRT>>(c.problem.si, c.trees.seed, c.trees.maxVerticalSlope);
  rrt->setRange(c.trees.range);
  rrt->setGoalBias(c.trees.goalBias);
  outcome.iterations = runToFirstPath(*rrt, outcome.definition, c);
  outcome.treeStates = rrt->treeSize();
  return outcome;
}

PhaseOutcome refine(const PhaseContext& c, PhaseOutcome first, bool seeded) {
  if (!c.keeper.healthy() || (c.limits.stopAtFirstSolution() && c.keeper.hasPath()) || c.limits.outOfTime() ||
      c.limits.iterationLimit(first.iterations)) {
    return first;
  }
  PhaseOutcome outcome;
  outcome.definition =
      seeded ? c.problem.makeDefinition([&keeper = c.keeper] { keeper.noteSolution(); }) : first.definition;
  auto star =
      std::make_shared<SeededRRTstar>(c.problem.si, splitMix64(c.trees.seed + 1), c.trees.maxVerticalSlope);
  star->setRange(c.trees.range);
  star->setGoalBias(c.trees.goalBias);
  // Seeded, RRT* drops tree states that cannot lie on a path shorter than the best one (cost to
  // come + the goal region's distance): fewer states to search and rewire. Unseeded stays OMPL's
  // plain RRT*, as in the paper.
  if (seeded) star->setTreePruning(true);
  star->setProblemDefinition(outcome.definition);
  star->setup();
  if (seeded && first.definition->hasExactSolution()) {
    std::vector<const ob::State*> states;
    std::vector<std::ptrdiff_t> parents;
    if (first.connect) first.connect->startTree(states, parents);
    star->adopt(states, parents, *first.definition->getSolutionPath()->as<og::PathGeometric>());
  }
  first.connect.reset();  // RRT-Connect's trees are not needed any more

  const std::size_t before = first.iterations;
  double treeBest = std::numeric_limits<double>::infinity();  // RRT*'s best cost so far
  while (true) {
    const std::size_t sliceEnd = star->numIterations() + kSliceIterations;
    star->solve(ob::PlannerTerminationCondition([&] {
      return c.limits.outOfTime() || c.limits.iterationLimit(before + star->numIterations()) ||
             star->numIterations() >= sliceEnd;
    }));
    if (outcome.definition->hasExactSolution() && star->bestCost().value() < treeBest) {
      // RRT*'s best path improved: hand out a copy (the tree keeps its own).
      treeBest = star->bestCost().value();
      og::PathGeometric solution(*outcome.definition->getSolutionPath()->as<og::PathGeometric>());
      const bool healthy = seeded ? c.keeper.offerShortened(solution) : c.keeper.offer(solution);
      if (!healthy || c.limits.stopAtFirstSolution()) break;
    }
    if (c.limits.outOfTime() || c.limits.iterationLimit(before + star->numIterations())) break;
  }
  outcome.iterations = before + star->numIterations();
  outcome.treeStates = star->treeSize();
  return outcome;
}

}  // namespace stp::detail
