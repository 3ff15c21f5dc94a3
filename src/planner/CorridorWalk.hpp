#pragma once

// Private to src/planner: a first path flown along a corridor (BandCorridor.hpp) with certified
// motions, before any tree is grown.

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include "ShortestPairs.hpp"
#include "stp/dubins/DubinsState.hpp"
#include "stp/ompl/DubinsAirplaneStateSpace.hpp"

namespace stp::detail {

/// Hops along the corridor's states (position, altitude, heading of travel) from one of `starts`
/// to one of `goals`. From each reached state (the first hop leaves from the start state closest
/// to its target) it hops to a far corridor state that one certified motion reaches: hops of
/// `minStride`, 2 `minStride`, 4 `minStride`, ... states until one is certified and a longer one
/// is not, then halving the gap between the two (validity is not monotone along a corridor, so
/// this finds a far hop, not always the farthest). Corridor states within `endClearance` of the
/// corridor's ends are skipped. The goal circle is tried (the 4 shortest motions to it) when
/// every hop tried reached the corridor's end, and from the corridor's last state. Every motion
/// of the result passed `si.checkMotion` in the direction it is flown. Returns the path's states
/// (start and goal included), or an empty path when no corridor state ahead is reachable, the
/// goal cannot be joined from the last one, after `maxChecks` motion checks, or once `stop()`.
template <typename Stop>
ompl::geometric::PathGeometric walkCorridor(const ompl::base::SpaceInformationPtr& si,
                                            const std::vector<const ompl::base::State*>& starts,
                                            const std::vector<DubinsState>& corridor,
                                            const std::vector<const ompl::base::State*>& goals,
                                            double endClearance, std::ptrdiff_t minStride,
                                            std::size_t maxChecks, Stop stop) {
  using StatePtr = ompl::base::ScopedState<DubinsAirplaneStateSpace>;
  ompl::geometric::PathGeometric path(si);
  if (starts.empty() || goals.empty() || corridor.size() < 2) return path;
  // The corridor's inner states, without those within `endClearance` of its ends: a state
  // inside or next to a loiter circle can only be joined to the circle by a loop.
  std::vector<StatePtr> waypoints;
  const DubinsState& first = corridor.front();
  const DubinsState& last = corridor.back();
  for (std::size_t i = 1; i + 1 < corridor.size(); ++i) {
    const DubinsState& c = corridor[i];
    if (std::hypot(c.x - first.x, c.y - first.y) < endClearance ||
        std::hypot(c.x - last.x, c.y - last.y) < endClearance) {
      continue;
    }
    StatePtr s(si->getStateSpace());
    s->set(corridor[i]);
    if (si->isValid(s.get())) waypoints.push_back(s);
  }
  std::size_t checks = 0;
  auto certified = [&](const ompl::base::State* a, const ompl::base::State* b) {
    ++checks;
    return si->checkMotion(a, b);
  };
  // The start circle state closest (by flown length) to a target.
  auto bestStart = [&](const ompl::base::State* target) {
    return starts[shortestPairs(*si, starts, {target}, 1).front().from];
  };
  std::vector<const ompl::base::State*> flown;
  const ompl::base::State* current = nullptr;  // null: still on the start circle
  std::ptrdiff_t at = -1;                      // index of `current` among the waypoints
  const auto count = static_cast<std::ptrdiff_t>(waypoints.size());
  // Certified hop from the current state (or the best start state) to waypoint j.
  auto hop = [&](std::ptrdiff_t j, const ompl::base::State*& from) {
    const ompl::base::State* target = waypoints[static_cast<std::size_t>(j)].get();
    from = current != nullptr ? current : bestStart(target);
    return certified(from, target);
  };
  // Joins the goal circle from the current state, shortest motions first; false when none of
  // the few tried is certified. From the start circle the direct paths were tried already.
  constexpr std::size_t kGoalTries = 4;
  auto joinGoal = [&]() {
    if (current == nullptr) return false;
    for (const PairLength& pair : shortestPairs(*si, {current}, goals, kGoalTries)) {
      if (certified(current, goals[pair.to])) {
        flown.push_back(goals[pair.to]);
        for (const ompl::base::State* s : flown) path.append(s);
        return true;
      }
    }
    return false;
  };
  while (checks < maxChecks && !stop()) {
    // A far corridor state one hop reaches: double the hop, starting at `minStride` states
    // (shorter hops off the current heading need a loop, and any hop is one certification),
    // until one is certified and a longer one is not, then halve the gap between the two.
    std::ptrdiff_t good = -1, bad = count;
    const ompl::base::State* goodFrom = nullptr;
    auto tryHop = [&](std::ptrdiff_t j) {
      const ompl::base::State* from = nullptr;
      if (!hop(j, from)) return false;
      good = j;
      goodFrom = from;
      return true;
    };
    for (std::ptrdiff_t stride = minStride; at + 1 < count && checks < maxChecks; stride *= 2) {
      const std::ptrdiff_t j = std::min(at + stride, count - 1);
      if (!tryHop(j) && good >= 0) {
        bad = j;
        break;
      }
      if (j == count - 1) break;
    }
    for (std::ptrdiff_t stride = std::min(minStride, count - 1 - at) - 1; good < 0 && stride >= 1; --stride) {
      tryHop(at + stride);
    }
    while (good >= 0 && bad - good > 1 && checks < maxChecks) {
      const std::ptrdiff_t mid = good + (bad - good) / 2;
      if (!tryHop(mid)) bad = mid;
    }
    if (good < 0) return path;  // stuck: no corridor state ahead is reachable
    // Every hop up to the corridor's end was certified: the goal circle may be in reach already.
    if (bad == count && joinGoal()) return path;
    if (current == nullptr) flown.push_back(goodFrom);
    current = waypoints[static_cast<std::size_t>(good)].get();
    flown.push_back(current);
    at = good;
    if (at == count - 1) {
      if (!joinGoal()) path.clear();
      return path;
    }
  }
  return path;
}

}  // namespace stp::detail
