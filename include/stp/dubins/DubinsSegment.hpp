#pragma once

#include <cmath>

#include "stp/Heading.hpp"
#include "stp/dubins/DubinsState.hpp"

namespace stp {

/// What a segment does in the horizontal plane.
enum class DubinsSegmentKind {
  kLeftArc,   ///< counter-clockwise arc of the turn radius, less than one turn
  kRightArc,  ///< clockwise arc of the turn radius, less than one turn
  kStraight,  ///< straight line
  kHelix,     ///< whole turns (radius >= the turn radius) that only change the altitude
};

/// One piece of a Dubins airplane path with constant curvature and flight-path angle, in the
/// kinematics of paper Eq. (2): d(x, y, z, heading)/ds = (cos g cos h, cos g sin h, sin g, k cos g)
/// with s the 3D arc length [m], g the flight-path angle [rad] and k the signed curvature
/// [1/m] of the horizontal projection (+ = left / counter-clockwise).
struct DubinsSegment {
  DubinsSegmentKind kind = DubinsSegmentKind::kStraight;
  DubinsState start;             ///< state at the segment's start, heading in [-pi, pi)
  double length = 0.0;           ///< 3D arc length [m], >= 0
  double curvature = 0.0;        ///< signed horizontal curvature k [1/m]; 0 for a straight
  double flightPathAngle = 0.0;  ///< g [rad], > 0 climbing

  /// -1 right, 0 straight, +1 left.
  int curvatureSign() const { return curvature > 0.0 ? 1 : (curvature < 0.0 ? -1 : 0); }

  /// Horizontal length of the segment [m].
  double horizontalLength() const { return length * std::cos(flightPathAngle); }

  /// Exact state at arc length s in [0, length] [m] from the segment start (not checked here:
  /// DubinsPath validates its arguments).
  DubinsState stateAt(double s) const {
    const double h = s * std::cos(flightPathAngle);
    DubinsState state;
    state.z = start.z + s * std::sin(flightPathAngle);
    if (curvature == 0.0) {
      state.x = start.x + h * std::cos(start.heading);
      state.y = start.y + h * std::sin(start.heading);
      state.heading = start.heading;
      return state;
    }
    // Position relative to the turn centre keeps the formula exact for whole turns.
    const double r = 1.0 / curvature;
    const double heading = start.heading + curvature * h;
    state.x = start.x + r * (std::sin(heading) - std::sin(start.heading));
    state.y = start.y - r * (std::cos(heading) - std::cos(start.heading));
    state.heading = normalizeHeading(heading);
    return state;
  }
};

}  // namespace stp
