#pragma once

#include <cstdint>

namespace stp {

/// Altitude case of Owen, Beard & McLain (2014), decided by the horizontal length
/// L* = |dz| / tan(gamma_limit) that the climb or descent needs against the 2D Dubins length L.
enum class AltitudeCase : std::uint8_t {
  kLow,     ///< L* <= L: the climb is spread over the 2D path at a shallower angle
  kMedium,  ///< L < L* < L + 2 pi R: an extra manoeuvre lengthens the path by less than a turn
  kHigh,    ///< L* >= L + 2 pi R: k whole helix turns (radius >= R) absorb the altitude
};

/// The shortest Dubins airplane path between two states in compact form, as DubinsAirplane::plan()
/// returns it: the horizontal pieces in flight order, flown at one constant flight-path angle
/// atan2(dz, horizontalLength), and the lengths. A plain value: cheap to copy, no heap, so a
/// caller that needs both the length and, later, the path of a pair (the OMPL state space) keeps
/// the plan instead of the path. DubinsAirplane::pathOf(plan, from, to) builds the DubinsPath.
///
/// Piece lengths and radii are in units of the turn radius R of the DubinsAirplane that made the
/// plan; the totals are in metres. A plan describes only the pair and the airplane it was made
/// for (any translation of the pair flies the same plan): read it, do not compose one.
struct DubinsAirplanePlan {
  /// At most this many pieces: a Dubins word (3) with a helix, a loop or an intermediate turn
  /// before or after it (4), or with the S-detour's three arcs inside its straight (6).
  static constexpr int kMaxPieces = 6;

  /// One horizontal piece with constant curvature.
  struct Piece {
    std::int8_t turn;  ///< +1 left (counter-clockwise), -1 right, 0 straight
    bool helix;        ///< whole turns that only change the altitude (DubinsSegmentKind::kHelix)
    double length;     ///< horizontal length [R], >= 0
    double radius;     ///< turn radius [R]: 1 for an arc (and a straight), >= 1 for a helix
  };

  Piece pieces[kMaxPieces];  ///< the first pieceCount are the plan, the rest are unset
  /// 0: no plan (default-constructed, or DubinsAirplane::distance() did not need one); every plan
  /// the solver makes has at least the three pieces of a Dubins word, some of length 0.
  int pieceCount = 0;
  double horizontalLength = 0.0;  ///< sum of the pieces' horizontal lengths [m]
  double dz = 0.0;                ///< goal altitude minus start altitude [m]
  double length = 0.0;            ///< 3D length [m] of pathOf's path: the sum of its segment lengths
  /// DubinsAirplane::distance() of the pair [m], the same bits: `length`, or where distance() has a
  /// closed form, that number (equal to `length` to rounding; for the S-detour of the medium case
  /// the optimum, which `length` reaches to the search tolerance, 1e-10 relative, never below).
  double distance = 0.0;
  AltitudeCase altitudeCase = AltitudeCase::kLow;
  /// As DubinsAirplaneSolution::mediumFallback: the sub-optimal medium construction was used
  /// because the optimal search bracketed no root.
  bool mediumFallback = false;
  int helixTurns = 0;  ///< whole helix turns (high case), 1 for the sub-optimal medium loop
};

}  // namespace stp
