#pragma once

#include <cmath>

/// The one place the project's angle conventions are written down.
///
/// Frame: x = easting, y = northing, z = height, all in metres, in the DEM's projected CRS
/// (heights in the DEM's vertical datum). Every heading inside the library, in paths, states and
/// OMPL, is the *mathematical* heading: radians, measured from +x (east) counter-clockwise,
/// normalised to [-pi, pi). Autopilots (PX4, ArduPilot, MAVLink) use yaw from north, clockwise,
/// in [0, 2 pi); convert at the boundary with the functions below, never inline.
namespace stp {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

/// Wraps any finite angle [rad] into [-pi, pi). +pi maps to -pi, so a heading has one
/// representation (OMPL 1.5.2's SO2 aborts on +pi).
inline double normalizeHeading(double angle) {
  // In-range values are returned untouched: the shift-and-wrap below would round them.
  if (angle >= -kPi && angle < kPi) return angle;
  double wrapped = std::fmod(angle + kPi, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  wrapped -= kPi;
  // fmod can return exactly 2 pi - eps rounding to +pi after the shift; fold it back.
  return wrapped >= kPi ? wrapped - kTwoPi : wrapped;
}

/// Mathematical heading (from east, counter-clockwise) [rad] to compass yaw (from north,
/// clockwise) [rad] in [0, 2 pi).
inline double yawFromHeading(double heading) {
  double yaw = std::fmod(kPi / 2.0 - heading, kTwoPi);
  if (yaw < 0.0) yaw += kTwoPi;
  return yaw >= kTwoPi ? yaw - kTwoPi : yaw;
}

/// Compass yaw (from north, clockwise) [rad] to mathematical heading [rad] in [-pi, pi).
inline double headingFromYaw(double yaw) { return normalizeHeading(kPi / 2.0 - yaw); }

}  // namespace stp
