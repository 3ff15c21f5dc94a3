#include "PlanningProblem.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <utility>

#include "QueryBoundMotionValidator.hpp"
#include "detail/SplitMix.hpp"
#include "stp/ompl/TerrainValidity.hpp"

namespace stp::detail {

namespace ob = ompl::base;

ob::ProblemDefinitionPtr PlanningProblem::makeDefinition(std::function<void()> onSolution) const {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  for (const DubinsState& s : startStates) {
    ob::ScopedState<DubinsAirplaneStateSpace> state(space);
    state->set(s);
    if (si->isValid(state.get())) pdef->addStartState(state);
  }
  pdef->setGoal(goal);
  pdef->setOptimizationObjective(objective);
  pdef->setIntermediateSolutionCallback(
      [onSolution = std::move(onSolution)](const ob::Planner*, const std::vector<const ob::State*>&,
                                           ob::Cost) { onSolution(); });
  return pdef;
}

PlanningProblem setUpProblem(const ProblemSetup& setup, std::vector<DubinsState> startStates,
                             const Loiter& goal, const QueryLimits& limits) {
  PlanningProblem p;
  p.space = std::make_shared<DubinsAirplaneStateSpace>(setup.limits, setup.box, setup.mediumAltitude);
  p.space->setLongestValidSegmentLength(setup.band->map().geometry().cellSize());
  // Each sampler gets its own seed from this sequence, in the order the planners allocate them.
  auto samplerSeed = std::make_shared<std::uint64_t>(splitMix64(setup.seed));
  p.guide = std::make_shared<std::shared_ptr<const SamplerGuide>>();
  p.space->setStateSamplerAllocator(
      [cells = setup.cells, samplerSeed, guide = p.guide](const ob::StateSpace* s) {
        *samplerSeed = splitMix64(*samplerSeed);
        return std::make_shared<BandStateSampler>(s, cells, *samplerSeed, *guide);
      });
  p.si = std::make_shared<ob::SpaceInformation>(p.space);
  p.si->setStateValidityChecker(std::make_shared<TerrainValidityChecker>(p.si, setup.band));
  p.si->setMotionValidator(std::make_shared<QueryBoundMotionValidator>(
      p.si, std::make_shared<TerrainMotionValidator>(p.si, setup.band), limits));
  p.si->setup();
  p.goal = std::make_shared<CircleGoalRegion>(p.si, goal, setup.circleStates, splitMix64(setup.seed + 7));
  p.objective = std::make_shared<ob::PathLengthOptimizationObjective>(p.si);
  p.startStates = std::move(startStates);
  p.goalLoiter = goal;
  return p;
}

}  // namespace stp::detail
