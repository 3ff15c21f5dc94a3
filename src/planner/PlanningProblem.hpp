#pragma once

// Private to src/planner: the OMPL objects of one planning query.

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "QueryLimits.hpp"
#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/ompl/BandStateSampler.hpp"
#include "stp/ompl/CircleGoalRegion.hpp"
#include "stp/ompl/DubinsAirplaneStateSpace.hpp"

namespace stp::detail {

/// What one query's OMPL objects are built from: the planner's map and options.
struct ProblemSetup {
  std::shared_ptr<const TerrainBand> band;
  std::shared_ptr<const BandCells> cells;
  DubinsAirplaneLimits limits;
  PositionBox box;  ///< the state space's bounds: the map and the band's heights [m]
  MediumAltitudeMode mediumAltitude = MediumAltitudeMode::kOptimal;
  std::uint64_t seed = 1;         ///< PlannerOptions::seed: the samplers' and goal's seeds derive from it
  std::size_t circleStates = 16;  ///< PlannerOptions::circleStates
};

/// One query's fresh OMPL objects: the Dubins airplane space over the planning box, whose
/// samplers draw from the band (about `guide` while one is set), the band's validity checker and
/// certified motion validator, the goal circle (both directions) and the path length objective.
struct PlanningProblem {
  std::shared_ptr<DubinsAirplaneStateSpace> space;
  ompl::base::SpaceInformationPtr si;
  std::shared_ptr<CircleGoalRegion> goal;
  ompl::base::OptimizationObjectivePtr objective;
  /// The guide each sampler takes when it is allocated (null: uniform over the band); the
  /// first-path phase sets it, RRT*'s refinement must see the whole band.
  std::shared_ptr<std::shared_ptr<const SamplerGuide>> guide;
  std::vector<DubinsState> startStates;  ///< the query's start states, valid or not
  Loiter goalLoiter;                     ///< the goal loiter as asked for

  /// A fresh problem definition: the start states that are inside the band, the goal region and
  /// the objective; `onSolution` runs each time a planner reports a solution to it.
  ompl::base::ProblemDefinitionPtr makeDefinition(std::function<void()> onSolution) const;
};

/// Builds and sets up the space information for a query from `startStates` to `goal`, whose
/// motions are validated while `limits` allow (QueryBoundMotionValidator); `limits` must outlive
/// the problem.
PlanningProblem setUpProblem(const ProblemSetup& setup, std::vector<DubinsState> startStates,
                             const Loiter& goal, const QueryLimits& limits);

}  // namespace stp::detail
