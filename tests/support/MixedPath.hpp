#pragma once

// A fixed path for the path and export tests: every segment kind (straights, both arcs, a climbing
// arc, a climbing helix), placed near the LV03 origin, with loiters the path starts and ends on.

#include <cmath>

#include "stp/dubins/DubinsPath.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/safety/Loiter.hpp"

namespace stp::test {

inline constexpr double kRadius = 66.67;

inline FlightPath mixedPath(double x0 = 600000.0, double y0 = 200000.0, double z0 = 900.0) {
  const double g = 0.1;  // [rad] climb
  const DubinsPath::SegmentSpec specs[] = {
      {DubinsSegmentKind::kStraight, 150.0, 0.0, 0.0},
      {DubinsSegmentKind::kLeftArc, 0.5 * kPi * kRadius, 1.0 / kRadius, 0.0},
      {DubinsSegmentKind::kStraight, 120.0, 0.0, g},
      {DubinsSegmentKind::kHelix, 2.0 * kTwoPi * kRadius / std::cos(g), -1.0 / kRadius, g},
      {DubinsSegmentKind::kRightArc, 0.75 * kPi * kRadius / std::cos(g), -1.0 / kRadius, -g},
      {DubinsSegmentKind::kStraight, 80.0, 0.0, 0.0},
  };
  FlightPath path;
  path.append(DubinsPath({x0, y0, z0, 0.3}, specs, sizeof specs / sizeof specs[0]));
  return path;
}

/// The loiter whose orbit passes through `state` tangentially in `direction`.
inline Loiter loiterThrough(const DubinsState& state, LoiterDirection direction) {
  const double side = direction == LoiterDirection::kCounterClockwise ? 1.0 : -1.0;
  Loiter loiter;
  loiter.centreX = state.x - side * kRadius * std::sin(state.heading);
  loiter.centreY = state.y + side * kRadius * std::cos(state.heading);
  loiter.altitude = state.z;
  loiter.radius = kRadius;
  loiter.direction = direction;
  return loiter;
}

}  // namespace stp::test
