#pragma once

// Private to src/planner: the few shortest motions among many candidate (from, to) pairs, with
// most exact Dubins airplane lengths never computed.

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "stp/ompl/DubinsAirplaneStateSpace.hpp"

namespace stp::detail {

struct PairLength {
  double length;     ///< flown length [m] (the space's distance)
  std::size_t from;  ///< index into the `from` states
  std::size_t to;    ///< index into the `to` states
  double straight;   ///< straight-line distance between the two positions [m]
};

/// The `count` pairs (from[i], to[j]) with the shortest flown length si.distance(from[i], to[j]),
/// shortest first, ties broken by the straight-line distance, then by (i, j): the same pairs as
/// sorting every exact length. Exact ties are common: a climb or descent steeper than the
/// straight allows is flown at the angle limit, |dz| / sin(gamma) from every state at the same
/// altitude, and the nearest of those states needs the least manoeuvring. The
/// straight-line distance between the positions is a lower bound of any path's length, so pairs
/// are evaluated in the order of that bound and the search stops once the bound cannot beat the
/// `count`-th exact length found; where the states are far apart compared with their spread (a
/// loiter circle's states seen from kilometres away) most exact lengths are never computed.
inline std::vector<PairLength> shortestPairs(const ompl::base::SpaceInformation& si,
                                             const std::vector<const ompl::base::State*>& from,
                                             const std::vector<const ompl::base::State*>& to,
                                             std::size_t count) {
  auto position = [](const ompl::base::State* s) {
    const auto* d = s->as<DubinsAirplaneStateSpace::StateType>();
    return std::array<double, 3>{d->getX(), d->getY(), d->getZ()};
  };
  std::vector<PairLength> bounds;
  bounds.reserve(from.size() * to.size());
  for (std::size_t i = 0; i < from.size(); ++i) {
    const auto a = position(from[i]);
    for (std::size_t j = 0; j < to.size(); ++j) {
      const auto b = position(to[j]);
      const double straight = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                                        (b[2] - a[2]) * (b[2] - a[2]));
      bounds.push_back({straight, i, j, straight});
    }
  }
  auto shorter = [](const PairLength& x, const PairLength& y) {
    if (x.length != y.length) return x.length < y.length;
    if (x.straight != y.straight) return x.straight < y.straight;
    return x.from < y.from || (x.from == y.from && x.to < y.to);
  };
  std::sort(bounds.begin(), bounds.end(), shorter);
  std::vector<PairLength> best;  // exact lengths, kept sorted, at most `count`
  for (const PairLength& bound : bounds) {
    if (best.size() == count && bound.length > best.back().length) break;
    const PairLength exact{si.distance(from[bound.from], to[bound.to]), bound.from, bound.to, bound.straight};
    if (best.size() == count && !shorter(exact, best.back())) continue;
    best.insert(std::upper_bound(best.begin(), best.end(), exact, shorter), exact);
    if (best.size() > count) best.pop_back();
  }
  return best;
}

}  // namespace stp::detail
