#include "stp/sim/FixedWingModel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"

namespace stp {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

[[noreturn]] void fail(const std::string& what, double value) {
  throw InvalidArgumentError("FixedWingModel: " + what + ", got " + number(value));
}

// A C string, so that a passing check (step() runs several per call) builds no message.
void require(bool ok, const char* what, double value) {
  if (!ok) fail(what, value);
}

/// The integrated state: position (3), heading, airspeed, bank, climb rate.
using Vector7 = Eigen::Matrix<double, 7, 1>;
enum Index : Eigen::Index { kX = 0, kY, kZ, kHeading, kAirspeed, kBank, kClimbRate };

/// The right-hand side at `x` for the saturated command, held over the step.
struct Dynamics {
  const AircraftParameters& p;
  AircraftCommand target;
  Eigen::Vector3d wind;

  Vector7 operator()(const Vector7& x) const {
    const double v = x[kAirspeed];
    const double climb = x[kClimbRate];
    // |climb| < v holds in every stage of a valid step; max() only keeps sqrt's argument >= 0 when
    // rounding meets an extreme (near pi/2) climb angle.
    const double horizontal = std::sqrt(std::max(0.0, v * v - climb * climb));
    Vector7 rate;
    rate[kX] = horizontal * std::cos(x[kHeading]) + wind.x();
    rate[kY] = horizontal * std::sin(x[kHeading]) + wind.y();
    rate[kZ] = climb + wind.z();
    rate[kHeading] = kGravity * std::tan(x[kBank]) / v;
    rate[kAirspeed] = (target.airspeed - v) / p.airspeedTimeConstant;
    rate[kBank] = (target.bank - x[kBank]) / p.rollTimeConstant;
    rate[kClimbRate] = (target.climbRate - climb) / p.climbRateTimeConstant;
    return rate;
  }
};

}  // namespace

FixedWingModel::FixedWingModel(const AircraftParameters& parameters)
    : FixedWingModel(parameters, kMinAirspeedRatio * parameters.airspeed,
                     kMaxAirspeedRatio * parameters.airspeed) {}

FixedWingModel::FixedWingModel(const AircraftParameters& parameters, double minAirspeed, double maxAirspeed)
    : parameters_(parameters), minAirspeed_(minAirspeed), maxAirspeed_(maxAirspeed) {
  parameters_.validate();
  require(std::isfinite(minAirspeed) && minAirspeed > 0.0,
          "minimum airspeed [m/s] must be finite and positive", minAirspeed);
  require(std::isfinite(maxAirspeed), "maximum airspeed [m/s] must be finite", maxAirspeed);
  if (minAirspeed > parameters_.airspeed)
    fail("minimum airspeed [m/s] must not exceed the cruise airspeed " + number(parameters_.airspeed),
         minAirspeed);
  if (maxAirspeed < parameters_.airspeed)
    fail("maximum airspeed [m/s] must not be below the cruise airspeed " + number(parameters_.airspeed),
         maxAirspeed);
}

AircraftCommand FixedWingModel::saturated(const AircraftCommand& command, double airspeed) const {
  require(std::isfinite(command.bank), "bank command [rad] must be finite", command.bank);
  require(std::isfinite(command.airspeed), "airspeed command [m/s] must be finite", command.airspeed);
  require(std::isfinite(command.climbRate), "climb-rate command [m/s] must be finite", command.climbRate);
  require(std::isfinite(airspeed) && airspeed > 0.0, "airspeed [m/s] must be finite and positive", airspeed);
  AircraftCommand out;
  out.bank = std::clamp(command.bank, -parameters_.maxBank, parameters_.maxBank);
  out.airspeed = std::clamp(command.airspeed, minAirspeed_, maxAirspeed_);
  out.climbRate =
      std::clamp(command.climbRate, -parameters_.maxSinkRate(airspeed), parameters_.maxClimbRate(airspeed));
  return out;
}

void FixedWingModel::validateState(const AircraftState& state) const {
  require(state.position.allFinite(), "state position [m] must be finite",
          state.position.x() + state.position.y() + state.position.z());
  require(std::isfinite(state.heading), "state heading [rad] must be finite", state.heading);
  require(std::isfinite(state.airspeed) && state.airspeed > 0.0,
          "state airspeed [m/s] must be finite and positive", state.airspeed);
  // Messages with numbers are built only on failure.
  if (!(std::abs(state.bank) <= parameters_.maxBank))
    fail("state bank [rad] must be finite and within +-" + number(parameters_.maxBank), state.bank);
  const double climbLimit = parameters_.maxClimbRate(state.airspeed);
  const double sinkLimit = parameters_.maxSinkRate(state.airspeed);
  if (!(state.climbRate <= climbLimit && state.climbRate >= -sinkLimit))
    fail("state climb rate [m/s] must be finite and within [-" + number(sinkLimit) + ", " +
             number(climbLimit) + "] at its airspeed " + number(state.airspeed),
         state.climbRate);
}

AircraftState FixedWingModel::step(const AircraftState& state, const AircraftCommand& command,
                                   const Eigen::Vector3d& wind, double dt) const {
  validateState(state);
  require(wind.allFinite(), "wind [m/s] must be finite", wind.x() + wind.y() + wind.z());
  const double smallestTimeConstant = std::min(
      {parameters_.rollTimeConstant, parameters_.airspeedTimeConstant, parameters_.climbRateTimeConstant});
  if (!(dt > 0.0 && dt <= smallestTimeConstant))
    fail("time step [s] must be positive and at most the smallest time constant " +
             number(smallestTimeConstant),
         dt);
  const Dynamics f{parameters_, saturated(command, state.airspeed), wind};

  Vector7 x;
  x << state.position, state.heading, state.airspeed, state.bank, state.climbRate;
  const Vector7 k1 = f(x);
  const Vector7 k2 = f(x + (0.5 * dt) * k1);
  const Vector7 k3 = f(x + (0.5 * dt) * k2);
  const Vector7 k4 = f(x + dt * k3);
  const Vector7 next = x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);

  AircraftState out;
  out.position = next.head<3>();
  out.heading = normalizeHeading(next[kHeading]);
  out.airspeed = next[kAirspeed];
  out.bank = std::clamp(next[kBank], -parameters_.maxBank, parameters_.maxBank);
  out.climbRate = std::clamp(next[kClimbRate], -parameters_.maxSinkRate(out.airspeed),
                             parameters_.maxClimbRate(out.airspeed));
  return out;
}

}  // namespace stp
