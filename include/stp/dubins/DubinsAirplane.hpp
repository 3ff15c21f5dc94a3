#pragma once

#include <cstdint>

#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplanePlan.hpp"
#include "stp/dubins/DubinsPath.hpp"
#include "stp/dubins/DubinsState.hpp"

namespace stp {

/// Vehicle limits of the Dubins airplane (paper Sec. III-A: kappa in [-kappa_max, kappa_max],
/// gamma in [gamma_min, gamma_max]). The defaults are the paper's benchmark vehicle: R = 66.67 m,
/// |gamma| <= 8.6 deg (0.150098 rad).
struct DubinsAirplaneLimits {
  double turnRadius = 66.67;                   ///< minimum horizontal turn radius R = 1 / kappa_max [m], > 0
  double maxClimbAngle = 8.6 * kPi / 180.0;    ///< gamma_max [rad], in (0, pi/2): steepest climb
  double maxDescentAngle = 8.6 * kPi / 180.0;  ///< |gamma_min| [rad], in (0, pi/2): steepest descent,
                                               ///< a positive magnitude (gamma_min = -maxDescentAngle)
};

/// How the medium-altitude case is built. Default kOptimal (see include/stp/dubins/README.md for
/// the measurements behind the choice).
enum class MediumAltitudeMode : std::uint8_t {
  /// The horizontal length is made exactly L*, so the path flies at the angle limit and has the
  /// model's minimum length |dz| / sin(gamma): by an S-shaped detour inside the straight of a
  /// CSC word when it fits (closed form up to a monotone 1D solve), else by an intermediate
  /// turn at the start found by a 1D search (Owen et al. 2014). When no root can be bracketed
  /// the sub-optimal construction is used and the solution says so (mediumFallback).
  kOptimal,
  /// Schneider (2016), as the paper: one extra whole turn of radius R and a shallower angle.
  /// Closed form, longer by a median 27 % on our random medium pairs.
  kSubOptimal,
};

/// How the planar Dubins word is chosen; both give the same length (tested), kExhaustive is
/// the reference for the benchmark.
enum class PlanarWordSearch : std::uint8_t {
  kClassified,  ///< Shkel-Lumelsky classification beyond 4 R, all six words below
  kExhaustive,  ///< all six words always
};

/// The shortest path the solver found between two states, with how it was found.
struct DubinsAirplaneSolution {
  DubinsPath path;
  AltitudeCase altitudeCase = AltitudeCase::kLow;
  /// True when the medium case asked for kOptimal but no root was bracketed, so the path is
  /// the sub-optimal construction (always the case where the optimum needs a whole extra loop,
  /// e.g. a short climb straight up).
  bool mediumFallback = false;
  int helixTurns = 0;  ///< whole helix turns in the high-altitude case
};

/// Shortest Dubins airplane paths after Owen, Beard & McLain, "Implementing Dubins Airplane
/// Paths on Fixed-Wing UAVs" (2014), as used by the paper (Sec. V-B), with the
/// Shkel-Lumelsky (2001) classification for the planar words. The flight-path angle is
/// constant along a path (that is what makes the length minimal for a given horizontal
/// length). Climbs fly the extra manoeuvre (helix, loop, intermediate turn, detour) near the
/// start and descents near the goal, so altitude is gained before leaving and lost after
/// arriving. Every returned path keeps |curvature| <= 1/R and the flight-path angle in
/// [-maxDescentAngle, maxClimbAngle] everywhere, ends at the goal (within 1e-6 m and 1e-9 rad
/// along its segments, exactly in endState()), and its length is the sum of its segment
/// lengths; distance() returns that number to rounding. Immutable and thread-safe.
class DubinsAirplane {
 public:
  /// Throws InvalidArgumentError unless turnRadius > 0 and both angles are in (0, pi/2) (finite).
  explicit DubinsAirplane(const DubinsAirplaneLimits& limits,
                          MediumAltitudeMode mediumMode = MediumAltitudeMode::kOptimal,
                          PlanarWordSearch wordSearch = PlanarWordSearch::kClassified);

  const DubinsAirplaneLimits& limits() const { return limits_; }
  MediumAltitudeMode mediumMode() const { return mediumMode_; }
  PlanarWordSearch wordSearch() const { return wordSearch_; }

  /// Length [m] of the shortest path from `from` to `to` (states in the map frame, any finite
  /// heading): solve()'s path length to rounding (1e-12 relative; in the optimal medium case
  /// the optimum, which the path reaches to the search tolerance, 1e-10 relative), computed
  /// without building the path where the length has a closed form. Throws InvalidArgumentError for a
  /// non-finite heading or a coordinate that is not finite or beyond +-1e9 m.
  double distance(const DubinsState& from, const DubinsState& to) const;

  /// distance() for a caller that may fly the pair next (the OMPL state space): where the length
  /// needed the plan (the optimal medium case outside the S-detour's closed form, the expensive
  /// one) the plan is stored in `*built` (then built->pieceCount > 0); elsewhere only
  /// built->pieceCount is set, to 0. Every plan carries this number as `distance`.
  double distance(const DubinsState& from, const DubinsState& to, DubinsAirplanePlan* built) const;

  /// The path itself, with its altitude case. Same preconditions as distance().
  DubinsAirplaneSolution solve(const DubinsState& from, const DubinsState& to) const;

  /// The compact plan behind distance() and solve(): what a caller that needs both (the OMPL
  /// state space) keeps. Same preconditions as distance().
  DubinsAirplanePlan plan(const DubinsState& from, const DubinsState& to) const;

  /// Builds the path of a plan this airplane returned for the pair (from plan(from, to) or
  /// distance(from, to, &plan)): solve(from, to) is pathOf(plan(from, to), from, to). Throws
  /// InvalidArgumentError when the plan's pieceCount is outside [0, kMaxPieces] or its pieces do
  /// not lead from `from` to `to` (see DubinsPath's constructor).
  DubinsAirplaneSolution pathOf(const DubinsAirplanePlan& plan, const DubinsState& from,
                                const DubinsState& to) const;

  /// Shortest planar Dubins length [m] between the horizontal projections, by this solver's
  /// word search. Same preconditions as distance().
  double planarDistance(const DubinsState& from, const DubinsState& to) const;

 private:
  DubinsAirplaneLimits limits_;
  MediumAltitudeMode mediumMode_;
  PlanarWordSearch wordSearch_;
  double tanClimb_;
  double tanDescent_;
  double invRadius_;  // 1 / R: distance() scales every pair by it
};

}  // namespace stp
