#pragma once

// Private to src/planner: the phases of one planning query (SafePlanner::plan).

#include <ompl/base/ProblemDefinition.h>

#include <cstddef>
#include <cstdint>
#include <memory>

#include "BandCorridor.hpp"
#include "PlanningProblem.hpp"
#include "QueryLimits.hpp"
#include "SeededRRTConnect.hpp"
#include "SolutionKeeper.hpp"

namespace stp::detail {

/// The tree planners' settings for one query.
struct TreeSettings {
  std::uint64_t seed = 0;         ///< RRT's and RRT-Connect's; RRT* draws from splitMix64(seed + 1)
  double maxVerticalSlope = 0.0;  ///< sin of the steeper of the climb and descent limits
  double range = 0.0;             ///< PlannerOptions::range [m]
  double goalBias = 0.0;          ///< PlannerOptions::goalBias
};

/// What every phase of one query works with.
struct PhaseContext {
  const PlanningProblem& problem;
  const QueryLimits& limits;
  SolutionKeeper& keeper;
  TreeSettings trees;
};

/// What the phases so far leave behind.
struct PhaseOutcome {
  /// The problem definition the last phase solved: its approximate solution says how close an
  /// unsolved query came to the goal.
  ompl::base::ProblemDefinitionPtr definition;
  /// Iterations of the phases so far: a first-path tree planner's evaluations of its termination
  /// condition (once per loop, so that an iteration budget is exact and a seed reproduces the
  /// query), then RRT*'s iterations.
  std::size_t iterations = 0;
  std::size_t treeStates = 0;                 ///< states in the last tree grown
  std::shared_ptr<SeededRRTConnect> connect;  ///< the RRT-Connect whose start tree RRT* may adopt
};

/// The first path of PlannerKind::kRrtStar and kRrtConnect, from the problem definition
/// `definition`: the shortest safe direct Dubins airplane path between the start and goal
/// states; else a walk of certified hops along a coarse corridor through the band (`coarse`,
/// CorridorWalk.hpp); else RRT-Connect's first path, a share of its samples drawn about that
/// corridor. The path goes to the keeper as found; then, unless the query stops at its first
/// solution or is out of time, again with its detours cut and its inner states shortened locally
/// (in place in `definition`, where RRT* takes it over).
PhaseOutcome seededFirstPath(const PhaseContext& context, ompl::base::ProblemDefinitionPtr definition,
                             const CoarseBand& coarse, const DubinsAirplaneLimits& airplane);

/// The first path of PlannerKind::kRrt: OMPL's RRT until its first safe path, to the keeper.
PhaseOutcome plainFirstPath(const PhaseContext& context, ompl::base::ProblemDefinitionPtr definition);

/// RRT* refining until the budget ends, its best path to the keeper after each slice of
/// iterations whenever it improved. `seeded` (PlannerKind::kRrtStar): RRT* starts from the first
/// phase's path and RRT-Connect's start tree (SeededRRTstar::adopt) on a fresh problem
/// definition, prunes its tree, and each path goes out with its detours cut and its inner states
/// shortened locally; otherwise (kRrtStarUnseeded) OMPL's plain RRT* on `first`'s definition, as
/// in the paper. Returns `first` unchanged when there is nothing to refine for: the audit refused
/// a path, the query stops at its first solution and has one, or the budget is spent.
PhaseOutcome refine(const PhaseContext& context, PhaseOutcome first, bool seeded);

}  // namespace stp::detail
