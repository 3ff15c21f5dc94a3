#pragma once

#include <ompl/base/goals/GoalSampleableRegion.h>

#include <cstdint>
#include <vector>

#include "stp/ompl/DubinsAirplaneStateSpace.hpp"
#include "stp/safety/Loiter.hpp"

namespace stp {

/// The paper's circular goal (Sec. V-A, Eq. circular_goals): any state on a safe loiter circle
/// whose heading is tangent to it, in either direction, is a goal. Sampled as N evenly spaced
/// states per direction (2N in all); satisfied by any state on the circle, tangent in either
/// direction, within the threshold. distanceGoal() is the radial and vertical offset from the
/// circle [m] plus R times the heading error [rad] to the nearer tangent direction.
class CircleGoalRegion : public ompl::base::GoalSampleableRegion {
 public:
  /// `loiter` gives centre, radius and altitude (its direction is ignored: both are goals).
  /// Throws InvalidArgumentError for N = 0 or a non-positive radius.
  CircleGoalRegion(const ompl::base::SpaceInformationPtr& si, const Loiter& loiter,
                   std::size_t statesPerDirection, std::uint64_t seed);

  /// Draws one of the 2N discrete goal states at random (deterministic for the seed).
  void sampleGoal(ompl::base::State* state) const override;
  unsigned int maxSampleCount() const override { return static_cast<unsigned int>(states_.size()); }
  double distanceGoal(const ompl::base::State* state) const override;

  /// The loiter a goal state belongs to: the circle, in the direction its heading flies.
  Loiter loiterFor(const DubinsState& state) const;
  const std::vector<DubinsState>& discreteStates() const { return states_; }

 private:
  Loiter loiter_;
  std::vector<DubinsState> states_;
  mutable std::uint64_t counter_;
};

}  // namespace stp
