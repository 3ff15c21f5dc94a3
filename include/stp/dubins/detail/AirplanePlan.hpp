#pragma once

#include <cstdint>

namespace stp::detail {

/// One horizontal piece of a plan, in units of the turn radius R.
struct PlanPiece {
  std::int8_t turn;  // +1 left, -1 right, 0 straight
  bool helix;        // whole turns that only change the altitude
  double length;     // horizontal length [R]
  double radius;     // turn radius [R], >= 1 (1 for ordinary arcs)
};

/// Compact result of the Dubins airplane solver: the horizontal pieces, the constant
/// flight-path angle and the 3D length. Cheap to copy, no heap; DubinsAirplane::pathOf turns it
/// into a DubinsPath.
struct AirplanePlan {
  static constexpr int kMaxPieces = 6;
  PlanPiece pieces[kMaxPieces];
  int count = 0;
  double horizontalLength = 0.0;  // [m]
  double dz = 0.0;                // altitude difference [m]
  double length = 0.0;            // 3D length [m], the sum of the segment lengths
  double distance = 0.0;          // DubinsAirplane::distance() of the pair [m]: `length`, or the
                                  // optimum it reaches to the search tolerance (closed form)
  std::uint8_t altitudeCase = 0;  // stp::AltitudeCase
  bool mediumFallback = false;
  int helixTurns = 0;
};

}  // namespace stp::detail
