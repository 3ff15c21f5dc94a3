#pragma once

// Private to src/planner: deterministic shortening of a first path before RRT* refines it.

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "stp/dubins/DubinsState.hpp"
#include "stp/ompl/DubinsAirplaneStateSpace.hpp"

namespace stp::detail {

/// Greedy vertex reduction: from each kept state, jump to the farthest later state of the path
/// that one motion reaches in less length than the path takes, if the motion validator certifies
/// that motion (in the direction it is flown; the space may be a quasi-metric). The first and last
/// states stay. A first path from RRT-Connect zigzags through its random samples; this removes
/// most of the detours before RRT* starts, at a few hundred certified motions. Deterministic (no
/// random numbers); `stop()` ends it early with the path shortened so far. Returns the number of
/// states removed.
template <typename Stop>
std::size_t shortcutVertices(ompl::geometric::PathGeometric& path, const ompl::base::SpaceInformation& si,
                             Stop stop) {
  std::vector<ompl::base::State*>& states = path.getStates();
  const std::size_t n = states.size();
  if (n < 3) return 0;
  std::vector<double> along(n, 0.0);  // path length from the start to state i
  for (std::size_t i = 0; i + 1 < n; ++i) along[i + 1] = along[i] + si.distance(states[i], states[i + 1]);
  std::vector<bool> keep(n, false);
  keep[0] = true;
  std::size_t i = 0;
  while (i + 1 < n) {
    std::size_t next = i + 1;
    for (std::size_t j = n - 1; j > i + 1 && !stop(); --j) {
      if (si.distance(states[i], states[j]) < along[j] - along[i] - 1e-9 &&
          si.checkMotion(states[i], states[j])) {
        next = j;
        break;
      }
    }
    keep[next] = true;
    i = next;
  }
  std::vector<ompl::base::State*> kept;
  for (std::size_t k = 0; k < n; ++k) {
    if (keep[k]) {
      kept.push_back(states[k]);
    } else {
      si.freeState(states[k]);
    }
  }
  const std::size_t removed = n - kept.size();
  states = std::move(kept);
  return removed;
}

/// Local shortening of the path's inner states (the first and last stay): each inner state's
/// heading, then its horizontal position, is moved by a few fixed steps, halving the steps each
/// round, and a move is kept when the two motions through the moved state are shorter than before
/// and both are certified (in the direction they are flown) and the moved state is valid. A tree
/// planner's states carry the headings it happened to sample, which can cost whole turns; this
/// recovers most of that at a few hundred motion checks. Deterministic; `stop()` ends it early
/// with the path shortened so far. Returns the length removed [m].
template <typename Stop>
double smoothStates(ompl::geometric::PathGeometric& path, const ompl::base::SpaceInformation& si, Stop stop) {
  constexpr int kRounds = 4;
  constexpr double kFirstHeadingStep = 0.4;    // [rad]
  constexpr double kFirstPositionStep = 40.0;  // [m]
  std::vector<ompl::base::State*>& states = path.getStates();
  if (states.size() < 3) return 0.0;
  ompl::base::State* trial = si.allocState();
  double removed = 0.0;
  for (int round = 0; round < kRounds && !stop(); ++round) {
    const double scale = std::ldexp(1.0, -round);
    for (std::size_t i = 1; i + 1 < states.size() && !stop(); ++i) {
      const ompl::base::State* prev = states[i - 1];
      const ompl::base::State* next = states[i + 1];
      double current = si.distance(prev, states[i]) + si.distance(states[i], next);
      const DubinsState s = DubinsAirplaneStateSpace::toDubinsState(states[i]);
      const double h = kFirstHeadingStep * scale, d = kFirstPositionStep * scale;
      const DubinsState moves[6] = {{s.x, s.y, s.z, s.heading + h}, {s.x, s.y, s.z, s.heading - h},
                                    {s.x + d, s.y, s.z, s.heading}, {s.x - d, s.y, s.z, s.heading},
                                    {s.x, s.y + d, s.z, s.heading}, {s.x, s.y - d, s.z, s.heading}};
      for (const DubinsState& m : moves) {
        trial->as<DubinsAirplaneStateSpace::StateType>()->set(m);
        if (!si.satisfiesBounds(trial) || !si.isValid(trial)) continue;
        const double length = si.distance(prev, trial) + si.distance(trial, next);
        if (!(length < current - 1e-6) || !si.checkMotion(prev, trial) || !si.checkMotion(trial, next))
          continue;
        removed += current - length;
        current = length;
        si.copyState(states[i], trial);
      }
    }
  }
  si.freeState(trial);
  return removed;
}

}  // namespace stp::detail
