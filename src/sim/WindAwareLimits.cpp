#include "stp/sim/WindAwareLimits.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "detail/Format.hpp"
#include "stp/Error.hpp"

namespace stp {

using detail::fixedDecimals;

AircraftParameters WindEnvelope::plannedAircraft() const {
  if (!(controlReserve >= 0.0 && controlReserve < 1.0)) {
    throw InvalidArgumentError("control reserve must lie in [0, 1), got " + fixedDecimals(controlReserve, 3));
  }
  aircraft.validate();
  if (controlReserve == 0.0) return aircraft;  // exactly the aircraft, not a rounded image
  const double keep = 1.0 - controlReserve;
  AircraftParameters planned = aircraft;
  planned.maxBank = std::atan(keep * std::tan(aircraft.maxBank));
  planned.maxClimbAngle = std::asin(keep * std::sin(aircraft.maxClimbAngle));
  planned.maxDescentAngle = std::asin(keep * std::sin(aircraft.maxDescentAngle));
  return planned;
}

WindAwareLimits deriveWindAwareLimits(const WindEnvelope& envelope) {
  const AircraftParameters a = envelope.plannedAircraft();
  const double v = a.airspeed;
  const double w = envelope.maxWindSpeed;
  if (!std::isfinite(w) || w < 0.0) {
    throw InvalidArgumentError("wind bound [m/s] must be finite and >= 0, got " + fixedDecimals(w, 2));
  }
  if (w >= v) {
    throw InvalidArgumentError("wind bound " + fixedDecimals(w, 2) + " m/s must be below the airspeed " +
                               fixedDecimals(v, 2) + " m/s: the aircraft could not hold a track against it");
  }
  const double steepest = std::max(a.maxClimbAngle, a.maxDescentAngle);
  const double c = std::cos(steepest);
  if (w >= v * c) {
    throw InvalidArgumentError(
        "wind bound " + fixedDecimals(w, 2) +
        " m/s must be below the horizontal airspeed in the steepest climb or descent, " +
        fixedDecimals(v * c, 2) + " m/s: the aircraft could not hold a track against it");
  }
  WindAwareLimits result;
  result.envelope = envelope;
  // The level tailwind turn is the worst case once W < V cos(gamma_a) (see WindAwareLimits).
  result.limits.turnRadius = (v + w) * (v + w) / (kGravity * std::tan(a.maxBank));
  // At W = 0 exactly the aircraft's angles, not their rounded image through atan2.
  auto groundAngle = [v, w](double airAngle) {
    return w == 0.0 ? airAngle : std::atan2(v * std::sin(airAngle), v * std::cos(airAngle) + w);
  };
  result.limits.maxClimbAngle = groundAngle(a.maxClimbAngle);
  result.limits.maxDescentAngle = groundAngle(a.maxDescentAngle);
  result.loiterRadius = result.limits.turnRadius;
  return result;
}

}  // namespace stp
