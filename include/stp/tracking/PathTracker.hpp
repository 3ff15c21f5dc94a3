#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "stp/Error.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/safety/Loiter.hpp"
#include "stp/tracking/TrackingReference.hpp"

namespace stp {

/// Tuning of a PathTracker. Lengths in metres along the path (3D arc length).
struct PathTrackerOptions {
  double airspeed = 15.0;  ///< [m/s] > 0: v = airspeed * tangent in the reference
  /// l_bar [m] >= 0: the curvature reference ramps to the next segment's over the last l_bar of a
  /// segment (paper Eq. path_tracking_smoothing; 10 m in the paper's flights). 0 = no blending.
  double blendLength = 10.0;
  /// How far past the hint the closest-point search looks [m] > 0: the most the reference can
  /// advance in one query. It bounds how fast the reference catches up with a vehicle that is
  /// ahead of it (100 m = almost 7 s of flight at 15 m/s between two queries).
  double forwardWindow = 100.0;
  /// How far before the hint the search looks [m] >= 0 (a vehicle that turned away, a gust).
  double backwardWindow = 10.0;
};

/// A vehicle-relative reference: the reference point and the vehicle's offset from it.
struct TrackingUpdate {
  TrackingReference reference;
  /// Signed horizontal offset of the vehicle from p across the path [m], + left of the tangent.
  double crossTrackError = 0.0;
  /// Horizontal offset of the vehicle from p along the tangent [m], + ahead. Zero (to rounding)
  /// unless the closest point is clamped at the path's end or at the edge of the search window.
  double alongTrackError = 0.0;
  /// Vehicle altitude minus the reference altitude p_z [m], + above the path.
  double altitudeError = 0.0;
};

/// Tracking reference for following a planned FlightPath (paper Sec. VII-B, "smoothed Dubins path
/// tracking"): the closest point p on the path to the vehicle, the unit tangent t, the blended
/// curvature kappa, and r = [p, v = airspeed * t, kappa], which the mission computer sends to the
/// flight controller's path-following guidance at 10 Hz. Optionally the reference runs on from
/// the path's end around the goal loiter, periodically, for as long as the vehicle circles there.
///
/// Closest point. The search is horizontal: p is the point whose horizontal position (x, y) is
/// closest to the vehicle's, among the arc lengths in the window [hint - backwardWindow,
/// hint + forwardWindow] clipped to the path; its altitude is the path's altitude there, so
/// altitudeError is the vertical distance to the path at the vehicle's horizontal position.
/// Why horizontal and not 3D: fixed-wing guidance closes the lateral loop and the altitude loop
/// separately, the safety band (D-, D+) is a band of altitudes over each horizontal position, so
/// the vertical offset is the error that matters, and every segment's horizontal projection is a
/// line or a circle, so the search is exact in closed form for every segment kind: a straight by
/// projection, an arc by the vehicle's angle about the turn centre clamped to the arc, a helix
/// (whole turns, level or climbing) and the goal loiter by that angle on the turn nearest the hint
/// (the turns of a helix coincide horizontally: the hint decides which one, never the altitude).
/// Ties (a vehicle at a turn centre) go to the arc length nearest the hint.
///
/// Progress. The hint is the arc length of the previous query; the window keeps the reference on
/// the current pass. The constructor requires backwardWindow + forwardWindow < pi * r_min, r_min
/// the smallest turn radius of the path's arcs and helices and of the goal loiter: a
/// curvature-bounded path that crosses itself turns by more than pi in between, so it is longer
/// than pi * r_min from one pass of a point to the next, and a window shorter than that never
/// holds a later pass of a loiter or a later crossing.
///
/// Curvature blending (paper Eq. path_tracking_smoothing). On segment i, with l the remaining 3D
/// arc length to its end and kappa_i, kappa_{i+1} the curvatures of this and the next segment,
///     kappa = psi * kappa_i + (1 - psi) * kappa_{i+1},   psi = min(1, l / l_bar):
/// kappa_i until l_bar before the end, then linear to kappa_{i+1} at the end. The paper prints
/// psi = max(1, l / l_bar), which is never below 1 and so never blends; min is the blend it
/// describes. What is computed is the mean of the path's exact curvature over the next l_bar,
///     kappa(s) = (1 / l_bar) * integral of kappa_path over [s, s + l_bar],
/// which is that formula exactly wherever the next segment is at least l_bar long, and extends it
/// to shorter segments: each segment in the window counts by the share of the window it covers.
/// So kappa is continuous everywhere (piecewise linear in s, slope at most
/// (max kappa - min kappa) / l_bar, whatever the segment lengths), and a sliver segment barely
/// moves it (planned paths hold arcs of 1e-14 to 1e-11 m, rounding left in Dubins words), where a
/// ramp to the sliver's curvature would first roll the aircraft the wrong way. Past the path's end the
/// curvature is the goal loiter's when there is one (the last segment blends into the loiter), else the last
/// segment's (no blending at the end).
///
/// Example (a companion computer at 10 Hz):
/// ```
///   stp::PathTracker tracker(result.path, result.goal);    // a solved PlanResult
///   while (flying) {
///     const stp::TrackingUpdate u = tracker.update(x, y, z);  // vehicle position [m, map frame]
///     send(u.reference.position, u.reference.velocity, u.reference.curvature);
///   }
/// ```
/// The const queries are thread-safe; update() and setProgress() are not.
class PathTracker {
 public:
  /// Tracks `path` up to its end. Throws InvalidArgumentError for an empty or zero-length path or
  /// bad options (non-finite, airspeed <= 0, blendLength < 0, forwardWindow <= 0,
  /// backwardWindow < 0, windows too long for the path's turns, see above).
  explicit PathTracker(FlightPath path, const PathTrackerOptions& options = {});

  /// Tracks `path` and then circles `goal` for ever. The path may have zero length (a vehicle
  /// already on the loiter) but must end on the goal circle: within 1e-3 m of its radius and of
  /// its altitude, heading along it in its direction within 1e-6 rad; else InvalidArgumentError
  /// (also for a non-finite or non-positive loiter radius and the cases above).
  PathTracker(FlightPath path, const Loiter& goal, const PathTrackerOptions& options = {});

  const FlightPath& path() const { return path_; }
  const PathTrackerOptions& options() const { return options_; }
  bool hasGoalLoiter() const { return goal_.has_value(); }
  /// Throws InvalidArgumentError when constructed without a goal loiter.
  const Loiter& goalLoiter() const;
  /// Smallest turn radius [m] of the path's arcs and helices and of the goal loiter (none for a
  /// path of straights only); backwardWindow + forwardWindow must be shorter than pi times this.
  const std::optional<double>& minTurnRadius() const { return minTurnRadius_; }

  /// Arc length [m] of the reference point for a vehicle at (x, y, z) [m, map frame], searched
  /// in the window about `hint` [m] (see the class comment; z does not take part). The hint must
  /// lie in [0, path length], or in [0, inf) with a goal loiter. Throws InvalidArgumentError for
  /// non-finite coordinates or a hint out of range.
  double closestArcLength(double x, double y, double z, double hint) const;

  /// The reference at arc length s [m] (same range as the hint). Throws InvalidArgumentError.
  TrackingReference referenceAt(double s) const;

  /// The blended curvature kappa [1/m] at arc length s [m] (same range as the hint).
  double blendedCurvatureAt(double s) const;

  /// closestArcLength + referenceAt + the vehicle's offsets. Same preconditions.
  TrackingUpdate track(double x, double y, double z, double hint) const;

  /// track() with the stored progress as the hint; stores the new reference's arc length as the
  /// progress. The progress starts at 0 (the path's start).
  TrackingUpdate update(double x, double y, double z);
  double progress() const { return progress_; }
  /// Sets the stored progress [m] (same range as the hint), e.g. after a replan or a restart.
  void setProgress(double s);

 private:
  // One constant-curvature piece: a path segment, or the goal loiter (infinite length).
  struct Piece {
    DubinsSegment segment;  // start state, kind, curvature, flight-path angle
    double start = 0.0;     // arc length where it begins [m]
    double length = 0.0;    // 3D length [m]; +inf for the loiter
    bool loiter = false;
    // Turns only: horizontal turn centre [m], radius [m], position angle at the start [rad].
    double centreX = 0.0;
    double centreY = 0.0;
    double radius = 0.0;
    double startAngle = 0.0;
  };
  void build();
  double checkedArcLength(double s, const char* what) const;
  std::size_t pieceIndexAt(double s) const;
  DubinsState stateOn(const Piece& piece, double s) const;

  FlightPath path_;
  std::optional<Loiter> goal_;
  PathTrackerOptions options_;
  std::vector<Piece> pieces_;
  std::optional<double> minTurnRadius_;
  double progress_ = 0.0;
};

}  // namespace stp
