#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"

namespace stp {

/// Standard gravity [m/s^2], for the coordinated-turn relation (turn rate g tan(bank) / V).
inline constexpr double kGravity = 9.80665;

/// Performance and response of a small fixed-wing aircraft, as the closed-loop simulator models
/// it: a point mass that flies coordinated turns, with first-order responses to its commands.
/// The defaults are a small electric survey aircraft like the paper's (a 15 m/s cruise, 35 deg of
/// bank, the paper's 8.6 deg climb and descent angle); the time constants are those of a tuned
/// small-UAV autopilot's inner loops (roll about 0.5 s, speed a few seconds).
/// Units: m, s, rad. Angles of the air-relative motion (the aircraft flies them relative to the
/// air mass, which moves with the wind).
struct AircraftParameters {
  double airspeed = 15.0;                      ///< V: the cruise airspeed commanded by guidance [m/s], > 0
  double maxBank = 35.0 * kPi / 180.0;         ///< phi_max [rad], in (0, pi/2)
  double maxClimbAngle = 8.6 * kPi / 180.0;    ///< steepest air-relative climb [rad], in (0, pi/2)
  double maxDescentAngle = 8.6 * kPi / 180.0;  ///< steepest air-relative descent, a magnitude [rad]
  double rollTimeConstant = 0.5;               ///< tau_phi: bank follows its command [s], > 0
  double airspeedTimeConstant = 2.0;           ///< tau_V: airspeed follows its command [s], > 0
  double climbRateTimeConstant = 1.0;          ///< tau_h: climb rate follows its command [s], > 0

  /// Largest climb rate the aircraft can hold at airspeed `v` [m/s]: v sin(maxClimbAngle).
  double maxClimbRate(double v) const { return v * std::sin(maxClimbAngle); }
  /// Largest sink rate (a magnitude) at airspeed `v` [m/s]: v sin(maxDescentAngle).
  double maxSinkRate(double v) const { return v * std::sin(maxDescentAngle); }

  /// Throws InvalidArgumentError for a non-finite or out-of-domain parameter.
  void validate() const {
    auto require = [](bool ok, const char* what, double value) {
      if (!ok) throw InvalidArgumentError(std::string(what) + ", got " + std::to_string(value));
    };
    auto positive = [&](double value, const char* what) {
      require(std::isfinite(value) && value > 0.0, what, value);
    };
    auto angle = [&](double value, const char* what) {
      require(std::isfinite(value) && value > 0.0 && value < kPi / 2.0, what, value);
    };
    positive(airspeed, "aircraft airspeed [m/s] must be finite and positive");
    angle(maxBank, "aircraft bank limit [rad] must lie in (0, pi/2)");
    angle(maxClimbAngle, "aircraft climb angle [rad] must lie in (0, pi/2)");
    angle(maxDescentAngle, "aircraft descent angle [rad] must lie in (0, pi/2)");
    positive(rollTimeConstant, "aircraft roll time constant [s] must be finite and positive");
    positive(airspeedTimeConstant, "aircraft airspeed time constant [s] must be finite and positive");
    positive(climbRateTimeConstant, "aircraft climb-rate time constant [s] must be finite and positive");
  }
};

/// The simulated aircraft's state. Frame: the map frame of stp/Heading.hpp (x east, y north, z up,
/// metres); heading from +x counter-clockwise.
struct AircraftState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m], map frame
  /// Air-relative heading [rad] in [-pi, pi): the direction the aircraft flies through the air
  /// mass. Its ground track differs by the wind's drift.
  double heading = 0.0;
  double airspeed = 15.0;  ///< true airspeed [m/s], > 0
  /// Bank angle [rad], + banked to the left (a counter-clockwise turn, matching the + left
  /// curvature of paths); coordinated, so the heading turns at g tan(bank) / airspeed.
  double bank = 0.0;
  double climbRate = 0.0;  ///< air-relative climb rate [m/s], + up (airspeed * sin(flight-path angle))

  /// The air-relative flight-path angle [rad], + climbing.
  double flightPathAngle() const { return std::asin(climbRate / airspeed); }
  /// Velocity relative to the air mass [m/s], map frame.
  Eigen::Vector3d airVelocity() const {
    const double horizontal = std::sqrt(airspeed * airspeed - climbRate * climbRate);
    return {horizontal * std::cos(heading), horizontal * std::sin(heading), climbRate};
  }
};

/// What guidance asks of the aircraft's inner loops; each is saturated at the aircraft's limits
/// (AircraftParameters) before the first-order response acts on it.
struct AircraftCommand {
  double bank = 0.0;       ///< [rad], + left
  double airspeed = 15.0;  ///< [m/s]
  double climbRate = 0.0;  ///< [m/s], + up
};

}  // namespace stp
