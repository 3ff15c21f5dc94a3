#pragma once

#include <Eigen/Core>

#include "stp/sim/Aircraft.hpp"

namespace stp {

/// The closed-loop simulator's aircraft: a point mass in coordinated flight through an air mass
/// that moves with the wind, its inner loops (roll, airspeed, climb rate) modelled as first-order
/// responses to saturated commands. State and command: AircraftState, AircraftCommand (map frame
/// of stp/Heading.hpp; m, s, rad; bank + left). With w the wind (the air's velocity, WindModel):
///     position'  = airVelocity() + w
///     heading'   = g tan(bank) / airspeed                (coordinated turn, + left)
///     bank'      = (sat(bank_cmd) - bank) / tau_phi      sat: clamp to +-maxBank
///     airspeed'  = (sat(V_cmd) - airspeed) / tau_V       sat: clamp to [minAirspeed(), maxAirspeed()]
///     climbRate' = (sat(climb_cmd) - climbRate) / tau_h  sat: clamp to [-maxSinkRate(V), maxClimbRate(V)]
/// with V the airspeed: the climb limits follow it (the aircraft's angles at its airspeed).
///
/// Airspeed band: guidance flies the cruise airspeed V_c (AircraftParameters::airspeed); commands are
/// clamped to [0.8 V_c, 1.3 V_c] by default (12 .. 19.5 m/s for 15 m/s): 0.8 V_c keeps the usual 1.2
/// stall-speed margin of a small survey aircraft cruising at 1.5 times its stall speed, and 1.3 V_c
/// is about the top speed of such an aircraft. A model built with an explicit band uses that one.
///
/// Integration: one classic fixed-step RK4 step per call, the step dt chosen by the caller (the
/// simulator runs at 50 Hz or faster). The command and the wind are held over the step (a
/// zero-order hold, as a sampled autopilot loop and a gust sample, WindModel, are): the command is
/// saturated once, at the step's initial airspeed. After each step the heading is normalised to
/// [-pi, pi) and the hard limits are enforced on the state exactly: |bank| <= maxBank and
/// -maxSinkRate(V) <= climbRate <= maxClimbRate(V) at the step's final airspeed V. A first-order
/// approach from inside a limit stays inside it (for dt <= tau, RK4's amplification
/// R = 1 - z + z^2/2 - z^3/6 + z^4/24, z = dt / tau, lies in (0, 1)); it settles to rounding on
/// the limit (its last increments, offset * z, round away about 1 / (2 z) ulps short of it: 1e-14
/// at 50 Hz). The clamp removes rounding and the lag of the climb rate behind a limit that falls
/// with the airspeed.
///
/// A simulator's loop, at dt = 0.02 s:
///     const FixedWingModel aircraft(AircraftParameters{});
///     WindModel wind(windParameters);
///     state = aircraft.step(state, guidanceCommand, wind.velocity(), dt);  // the wind held over dt
///     wind.advance(dt);
class FixedWingModel {
 public:
  /// Default airspeed band, as ratios of the cruise airspeed (see the class comment).
  static constexpr double kMinAirspeedRatio = 0.8;
  static constexpr double kMaxAirspeedRatio = 1.3;

  /// The default airspeed band. Throws InvalidArgumentError for invalid parameters
  /// (AircraftParameters::validate).
  explicit FixedWingModel(const AircraftParameters& parameters);
  /// An explicit airspeed band [m/s]: 0 < minAirspeed <= parameters.airspeed <= maxAirspeed, finite.
  /// Throws InvalidArgumentError otherwise or for invalid parameters.
  FixedWingModel(const AircraftParameters& parameters, double minAirspeed, double maxAirspeed);

  const AircraftParameters& parameters() const { return parameters_; }
  double minAirspeed() const { return minAirspeed_; }  ///< [m/s]
  double maxAirspeed() const { return maxAirspeed_; }  ///< [m/s]

  /// The command the inner loops follow at airspeed `airspeed` [m/s]: bank and airspeed clamped to
  /// their limits, the climb rate to [-maxSinkRate(airspeed), maxClimbRate(airspeed)]. Throws
  /// InvalidArgumentError for a non-finite command or airspeed.
  AircraftCommand saturated(const AircraftCommand& command, double airspeed) const;

  /// Throws InvalidArgumentError unless `state` is one this model can fly: every member finite,
  /// airspeed > 0, |bank| <= maxBank, climb rate within the limits at its airspeed.
  void validateState(const AircraftState& state) const;

  /// The state after `dt` [s] of flight under `command` in the wind `wind` [m/s] (the air's
  /// velocity, map frame), by one RK4 step. Preconditions (InvalidArgumentError otherwise): `state`
  /// passes validateState, the command and the wind are finite, 0 < dt <= the smallest time
  /// constant (0.5 s by default; far above the simulator's 0.02 s).
  AircraftState step(const AircraftState& state, const AircraftCommand& command, const Eigen::Vector3d& wind,
                     double dt) const;

  /// The velocity over the ground [m/s]: airVelocity() + wind.
  static Eigen::Vector3d groundVelocity(const AircraftState& state, const Eigen::Vector3d& wind) {
    return state.airVelocity() + wind;
  }

 private:
  AircraftParameters parameters_;
  double minAirspeed_;
  double maxAirspeed_;
};

}  // namespace stp
