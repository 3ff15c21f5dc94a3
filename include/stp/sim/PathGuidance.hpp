#pragma once

#include <Eigen/Core>
#include <optional>

#include "stp/sim/Aircraft.hpp"
#include "stp/tracking/PathTracker.hpp"

namespace stp {

/// Tuning of PathGuidance. Units: s, 1/s.
struct PathGuidanceOptions {
  /// P [s] > 0: period of the linearised cross-track response. 7 s for a 15 m/s aircraft with a
  /// 0.5 s roll time constant: its natural frequency 2 pi / P = 0.9 rad/s stays below half the
  /// roll loop's bandwidth (1 / 0.5 s = 2 rad/s), so the roll lag costs little damping, while a
  /// shorter period keeps the errors in turns smaller (they grow with P; NPFG's usual 10 s suits
  /// larger, slower-rolling aircraft). Shorter periods close in on the roll bandwidth and
  /// overshoot; FlightSimulationTest bounds the overshoot at these defaults.
  double period = 7.0;
  /// zeta > 0: damping of the linearised cross-track response. 0.8 rather than the ideal 0.7:
  /// the roll lag lowers the effective damping, and 0.8 brings the closed loop's overshoot from an
  /// offset back to that of an ideal 0.7 response (a few per cent) without slowing it.
  double damping = 0.8;
  /// k_h [1/s] > 0: climb-rate command per metre of altitude error. With the aircraft's
  /// first-order climb-rate response (tau_h = AircraftParameters::climbRateTimeConstant) the
  /// altitude loop is s^2 tau_h + s + k_h = 0, of damping 1 / (2 sqrt(k_h tau_h)); 1 / (2 tau_h)
  /// (0.5 1/s for the default 1 s) gives damping 0.71, the usual compromise: a 4 % overshoot,
  /// and half the error of the critically damped 1 / (4 tau_h) against a slow vertical gust
  /// (that error is w_z / k_h), which the guidance does not know.
  double altitudeGain = 0.5;
};

/// What PathGuidance computed, with the figures behind the command (for logs and tests).
struct GuidanceOutput {
  AircraftCommand command;        ///< bank [rad, + left] and climb rate saturated at the limits
  double unsaturatedBank = 0.0;   ///< [rad] the bank the law asked for before the bank limit
  double unsaturatedClimb = 0.0;  ///< [m/s] the climb rate asked for before the climb/sink limits
  double trackErrorBound = 0.0;   ///< e_b [m]: offset beyond which the bearing is perpendicular
  double bearing = 0.0;           ///< desired ground course [rad], map frame
  double course = 0.0;            ///< ground course the guidance assumed [rad] (air + steady wind)
  double groundSpeed = 0.0;       ///< [m/s] horizontal, air + steady wind
  bool bankSaturated = false;     ///< |unsaturatedBank| > maxBank
  bool climbSaturated = false;    ///< the climb-rate command was clipped
};

/// Guidance that flies PathTracker's reference r = [p, v, kappa] (paper Sec. VII-B): the lateral
/// law of NPFG (Stastny & Siegwart, "Nonlinear Path Following Guidance Method for Fixed-Wing
/// Unmanned Aerial Vehicles", 2019), the guidance the paper flew, and a vertical loop.
///
/// Why NPFG and not L1: NPFG's look-ahead is a track-error boundary proportional to the ground
/// speed, so its cross-track response has the same period and damping at every ground speed (in
/// an 8 m/s tailwind and headwind alike), its two parameters are that period and damping, and it
/// is the tracker the paper's flights used (so its errors are comparable with the paper's).
///
/// Lateral law (frame of stp/Heading.hpp, course and heading from +x counter-clockwise). With
/// e the cross-track error (+ left), chi_p the reference heading, v_g the horizontal ground
/// velocity (measured, or the air velocity + the steady wind; see compute) and chi its course:
///   e_b = zeta P |v_g|                                  track-error boundary
///   e^ = min(|e| / e_b, 1),  theta = pi/2 (1 - (1 - e^)^2)     look-ahead: 0 on the path, pi/2 beyond e_b
///   chi_b = chi_p - sign(e) theta                      the bearing: towards the path and along it
///   chi_dot = k s(chi_b - chi) + kappa v_par / (1 - kappa_seg e),  k = 4 pi zeta / P
/// with s(x) = sin x for |x| < pi/2, else sign(x) (turn the short way at the largest rate), v_par
/// = max(0, v_g . t) the ground speed along the reference tangent t, kappa the blended curvature
/// (the feed-forward that keeps the track in turns) and kappa_seg the segment's, which turns the
/// ground speed into the reference point's speed (the denominator is kept >= 0.5). Near the path
/// (theta ~ pi e / e_b) the cross-track error obeys e'' + k e' + (k pi |v_g| / e_b) e = 0, a
/// second-order response of period P and damping zeta. The course rate becomes a bank through the
/// steady wind's crab angle eta (heading minus course): a coordinated turn changes the course at
/// chi_dot = psi_dot V_h cos(eta) / |v_g|, so
///   tan(bank) = V psi_dot / g = V chi_dot |v_g| / (g V_h cos eta),
/// V the airspeed and V_h its horizontal part, saturated at +-AircraftParameters::maxBank. On a
/// circle of radius R flown on the path this is tan(bank) = |v_g|^2 / (g R cos eta), largest in
/// the tailwind, (V + W)^2 / (g R): the wind-aware limits' turn radius.
///
/// Wind: the guidance knows the steady wind (its estimate, as an autopilot's wind estimator that
/// filters over tens of seconds) and nothing of the gusts, which act as disturbances the feedback
/// corrects: through the position, and at once through the measured ground velocity when one is
/// given. NPFG's bearing feasibility for wind at or above the airspeed is not handled: such a
/// steady wind is refused.
///
/// Vertical loop: climb-rate command (air-relative, + up)
///   h_dot = tan(gamma_p) v_par / (1 - kappa_seg e) - k_h (z - z_p) - w_z,
/// the path's climb at the reference point's ground speed plus a proportional altitude correction,
/// less the steady vertical wind, clipped to [-maxSinkRate(V), maxClimbRate(V)] at the aircraft's
/// airspeed V. Airspeed command: AircraftParameters::airspeed.
///
/// Stateless: compute() is a pure function of its arguments (thread-safe).
class PathGuidance {
 public:
  /// Throws InvalidArgumentError for invalid parameters (AircraftParameters::validate) or options
  /// that are not finite and positive.
  PathGuidance(const AircraftParameters& aircraft, const PathGuidanceOptions& options = {});

  const AircraftParameters& aircraft() const { return aircraft_; }
  const PathGuidanceOptions& options() const { return options_; }

  /// The command for an aircraft in `state` given the tracker's `update` for its position, the
  /// steady wind `wind` [m/s, map frame, z up] and, when given, the measured `groundVelocity`
  /// [m/s, map frame] (GNSS): then v_g and chi are the measured ones, which carry the gusts, so
  /// the feedback sees the drift a gust causes at once rather than only through the position;
  /// without it (or when the measurement is implausible for a wind below the airspeed: slower
  /// than half the slowest steady ground speed, or more than 84 deg off the air velocity) v_g is
  /// the air velocity plus the steady wind. Throws InvalidArgumentError for a non-finite input, a
  /// non-positive airspeed, a climb rate of magnitude at or above the airspeed, or a steady
  /// horizontal wind at or above the horizontal airspeed.
  GuidanceOutput compute(const AircraftState& state, const TrackingUpdate& update,
                         const Eigen::Vector3d& wind,
                         const std::optional<Eigen::Vector3d>& groundVelocity = std::nullopt) const;

 private:
  AircraftParameters aircraft_;
  PathGuidanceOptions options_;
};

}  // namespace stp
