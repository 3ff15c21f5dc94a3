#include "stp/ompl/CircleGoalRegion.hpp"

#include <algorithm>
#include <cmath>

#include "detail/SplitMix.hpp"
#include "stp/Heading.hpp"

namespace stp {
namespace {}  // namespace

CircleGoalRegion::CircleGoalRegion(const ompl::base::SpaceInformationPtr& si, const Loiter& loiter,
                                   std::size_t statesPerDirection, std::uint64_t seed)
    : ompl::base::GoalSampleableRegion(si), loiter_(loiter), counter_(detail::splitMix64(seed)) {
  if (statesPerDirection == 0)
    throw InvalidArgumentError("CircleGoalRegion: needs at least one state per direction");
  if (!std::isfinite(loiter.radius) || loiter.radius <= 0.0) {
    throw InvalidArgumentError("CircleGoalRegion: the loiter radius must be positive");
  }
  for (const auto direction : {LoiterDirection::kCounterClockwise, LoiterDirection::kClockwise}) {
    Loiter l = loiter_;
    l.direction = direction;
    const auto ring = l.discretize(statesPerDirection);
    states_.insert(states_.end(), ring.begin(), ring.end());
  }
  // Exact goal states are copies of the discrete ones; the threshold only absorbs rounding.
  setThreshold(1e-6);
}

void CircleGoalRegion::sampleGoal(ompl::base::State* state) const {
  counter_ = detail::splitMix64(counter_);
  const DubinsState& s = states_[counter_ % states_.size()];
  state->as<DubinsAirplaneStateSpace::StateType>()->set(s);
}

double CircleGoalRegion::distanceGoal(const ompl::base::State* state) const {
  const DubinsState s = DubinsAirplaneStateSpace::toDubinsState(state);
  const double radial = std::hypot(s.x - loiter_.centreX, s.y - loiter_.centreY) - loiter_.radius;
  const double vertical = s.z - loiter_.altitude;
  const double phi = loiter_.angleOf(s.x, s.y);
  const double ccw = std::abs(normalizeHeading(s.heading - (phi + kPi / 2.0)));
  const double cw = std::abs(normalizeHeading(s.heading - (phi - kPi / 2.0)));
  return std::hypot(radial, vertical) + loiter_.radius * std::min(ccw, cw);
}

Loiter CircleGoalRegion::loiterFor(const DubinsState& state) const {
  Loiter l = loiter_;
  const double phi = l.angleOf(state.x, state.y);
  const double ccw = std::abs(normalizeHeading(state.heading - (phi + kPi / 2.0)));
  const double cw = std::abs(normalizeHeading(state.heading - (phi - kPi / 2.0)));
  l.direction = ccw <= cw ? LoiterDirection::kCounterClockwise : LoiterDirection::kClockwise;
  return l;
}

}  // namespace stp
