#pragma once

#include <cmath>
#include <cstdint>

#include "stp/dubins/detail/AirplanePlan.hpp"

#include "stp/Heading.hpp"
#include "stp/dubins/DubinsPath.hpp"
#include "stp/dubins/DubinsState.hpp"

namespace stp {
namespace detail {
struct PlanarProblem;
}  // namespace detail

/// Vehicle limits of the Dubins airplane (paper Sec. III-A: kappa in [-kappa_max, kappa_max],
/// gamma in [gamma_min, gamma_max]). The defaults are the paper's benchmark vehicle: R = 66.67 m,
/// |gamma| <= 8.6 deg (0.150098 rad).
struct DubinsAirplaneLimits {
  double turnRadius = 66.67;                   ///< minimum horizontal turn radius R = 1 / kappa_max [m], > 0
  double maxClimbAngle = 8.6 * kPi / 180.0;    ///< gamma_max [rad], in (0, pi/2): steepest climb
  double maxDescentAngle = 8.6 * kPi / 180.0;  ///< |gamma_min| [rad], in (0, pi/2): steepest descent,
                                               ///< a positive magnitude (gamma_min = -maxDescentAngle)
};

/// Altitude case of Owen, Beard & McLain (2014), decided by the horizontal length
/// L* = |dz| / tan(gamma_limit) that the climb or descent needs against the 2D Dubins length L.
enum class AltitudeCase : std::uint8_t {
  kLow,     ///< L* <= L: the climb is spread over the 2D path at a shallower angle
  kMedium,  ///< L < L* < L + 2 pi R: an extra manoeuvre lengthens the path by less than a turn
  kHigh,    ///< L* >= L + 2 pi R: k whole helix turns (radius >= R) absorb the altitude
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
  /// one) the plan is stored in `*built` (then built->count > 0); elsewhere built->count is 0.
  /// Every plan carries this number as `distance`.
  double distance(const DubinsState& from, const DubinsState& to, detail::AirplanePlan* built) const;

  /// The path itself, with its altitude case. Same preconditions as distance().
  DubinsAirplaneSolution solve(const DubinsState& from, const DubinsState& to) const;

  /// The compact plan behind distance() and solve(): what a caller that needs both (the OMPL
  /// state space) keeps. Same preconditions as distance().
  detail::AirplanePlan plan(const DubinsState& from, const DubinsState& to) const;

  /// Builds the path of a plan returned by plan(from, to).
  DubinsAirplaneSolution pathOf(const detail::AirplanePlan& plan, const DubinsState& from,
                                const DubinsState& to) const;

  /// Shortest planar Dubins length [m] between the horizontal projections, by this solver's
  /// word search. Same preconditions as distance().
  double planarDistance(const DubinsState& from, const DubinsState& to) const;

 private:
  detail::PlanarProblem planarProblem(const DubinsState& from, const DubinsState& to) const;
  /// `closedForm`: closedFormHorizontal(problem, dz).
  detail::AirplanePlan planFrom(const detail::PlanarProblem& problem, double dz, double closedForm) const;
  /// The horizontal length [R] distance() flies in closed form, NaN where it needs the plan.
  double closedFormHorizontal(const detail::PlanarProblem& problem, double dz) const;
  /// 3D length [m] of a constant flight-path angle over `horizontal` [R] climbing dz [m].
  double lengthOver(double horizontal, double dz) const;
  /// L* = |dz| / tan(limit) [R], the horizontal length a climb or descent of dz [m] needs.
  double horizontalNeeded(double dz) const {
    return std::fabs(dz) / (limits_.turnRadius * (dz >= 0.0 ? tanClimb_ : tanDescent_));
  }
  /// Whole helix turns for `extra` [R] beyond the planar length; throws above 1e9 turns.
  static int helixTurnsFor(double extra, double dz);

  DubinsAirplaneLimits limits_;
  MediumAltitudeMode mediumMode_;
  PlanarWordSearch wordSearch_;
  double tanClimb_;
  double tanDescent_;
  double invRadius_;  // 1 / R: distance() scales every pair by it
};

}  // namespace stp
