#include "stp/sim/PathGuidance.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"

namespace stp {
namespace {

// The reference point's speed is v_par / (1 - kappa_seg e); inside a turn by more than half its
// radius that factor is held at 2 (the bearing is then mostly across the path anyway).
constexpr double kMinOffsetFactor = 0.5;
// A measured ground velocity is used when it is plausible for a wind below the airspeed: at least
// half the slowest steady ground speed, and less than 84 deg (cos 0.1) off the air velocity.
constexpr double kMinMeasuredSpeedShare = 0.5;
constexpr double kMinCosCrab = 0.1;

void requireFinite(double value, const char* what) {
  if (!std::isfinite(value))
    throw InvalidArgumentError(std::string("PathGuidance: ") + what + " is not finite");
}

void requirePositive(double value, const char* what) {
  if (!std::isfinite(value) || value <= 0.0)
    throw InvalidArgumentError(std::string("PathGuidance: ") + what + " must be finite and positive, got " +
                               std::to_string(value));
}

// Signed look-ahead angle towards the path: theta(e^) of the header, with the sign that turns
// the bearing towards the path (e > 0, left of it: a right turn, so minus).
double lookAheadAngle(double crossTrack, double bound) {
  const double normalized = std::min(std::fabs(crossTrack) / bound, 1.0);
  const double remaining = 1.0 - normalized;
  const double theta = 0.5 * kPi * (1.0 - remaining * remaining);
  return crossTrack > 0.0 ? -theta : (crossTrack < 0.0 ? theta : 0.0);
}

}  // namespace

PathGuidance::PathGuidance(const AircraftParameters& aircraft, const PathGuidanceOptions& options)
    : aircraft_(aircraft), options_(options) {
  aircraft_.validate();
  requirePositive(options_.period, "period [s]");
  requirePositive(options_.damping, "damping");
  requirePositive(options_.altitudeGain, "altitude gain [1/s]");
}

GuidanceOutput PathGuidance::compute(const AircraftState& state, const TrackingUpdate& update,
                                     const Eigen::Vector3d& wind,
                                     const std::optional<Eigen::Vector3d>& groundVelocity) const {
  for (int i = 0; i < 3; ++i) {
    requireFinite(state.position[i], "aircraft position");
    requireFinite(wind[i], "wind");
    requireFinite(update.reference.tangent[static_cast<std::size_t>(i)], "reference tangent");
  }
  requireFinite(state.heading, "aircraft heading");
  requireFinite(state.bank, "aircraft bank");
  requireFinite(state.climbRate, "aircraft climb rate");
  requireFinite(update.reference.heading, "reference heading");
  requireFinite(update.reference.curvature, "reference curvature");
  requireFinite(update.reference.segmentCurvature, "reference segment curvature");
  requireFinite(update.reference.flightPathAngle, "reference flight-path angle");
  requireFinite(update.crossTrackError, "cross-track error");
  requireFinite(update.altitudeError, "altitude error");
  requirePositive(state.airspeed, "aircraft airspeed [m/s]");
  if (std::fabs(state.climbRate) >= state.airspeed)
    throw InvalidArgumentError("PathGuidance: climb rate " + std::to_string(state.climbRate) +
                               " m/s is not below the airspeed " + std::to_string(state.airspeed) + " m/s");

  const Eigen::Vector3d air = state.airVelocity();
  const Eigen::Vector2d airHorizontal = air.head<2>();
  const double horizontalAirspeed = airHorizontal.norm();
  const Eigen::Vector2d windHorizontal = wind.head<2>();
  if (windHorizontal.norm() >= horizontalAirspeed)
    throw InvalidArgumentError("PathGuidance: horizontal wind " + std::to_string(windHorizontal.norm()) +
                               " m/s is not below the horizontal airspeed " +
                               std::to_string(horizontalAirspeed) +
                               " m/s (path following needs wind < airspeed)");

  GuidanceOutput out;
  Eigen::Vector2d ground = airHorizontal + windHorizontal;  // the estimate: > 0 as |w| < V_h
  if (groundVelocity) {
    for (int i = 0; i < 3; ++i) requireFinite((*groundVelocity)[i], "ground velocity");
    const Eigen::Vector2d measured = groundVelocity->head<2>();
    const double measuredSpeed = measured.norm();
    if (measuredSpeed >= kMinMeasuredSpeedShare * (horizontalAirspeed - windHorizontal.norm()) &&
        airHorizontal.dot(measured) >= kMinCosCrab * horizontalAirspeed * measuredSpeed)
      ground = measured;
  }
  const double groundSpeed = ground.norm();
  out.groundSpeed = groundSpeed;
  out.course = std::atan2(ground.y(), ground.x());

  const TrackingReference& ref = update.reference;
  const Eigen::Vector2d tangent(std::cos(ref.heading), std::sin(ref.heading));
  const double e = update.crossTrackError;
  const double alongSpeed = std::max(0.0, ground.dot(tangent));
  const double offsetFactor = std::max(kMinOffsetFactor, 1.0 - ref.segmentCurvature * e);
  const double referenceSpeed = alongSpeed / offsetFactor;  // horizontal speed of the reference point

  // Lateral: NPFG bearing and course-rate law (header), then the bank through the crab angle.
  const double gain = 4.0 * kPi * options_.damping / options_.period;
  out.trackErrorBound = options_.damping * options_.period * groundSpeed;
  out.bearing = normalizeHeading(ref.heading + lookAheadAngle(e, out.trackErrorBound));
  const double courseError = normalizeHeading(out.bearing - out.course);
  const double shaped =
      std::fabs(courseError) < 0.5 * kPi ? std::sin(courseError) : std::copysign(1.0, courseError);
  const double courseRate = gain * shaped + ref.curvature * referenceSpeed;
  // cos(eta) > 0: the estimate as the wind is below the airspeed, a measurement by the check above.
  const double cosCrab = airHorizontal.dot(ground) / (horizontalAirspeed * groundSpeed);
  const double tanBank =
      state.airspeed * courseRate * groundSpeed / (kGravity * horizontalAirspeed * cosCrab);
  out.unsaturatedBank = std::atan(tanBank);
  out.bankSaturated = std::fabs(out.unsaturatedBank) > aircraft_.maxBank;
  out.command.bank = std::clamp(out.unsaturatedBank, -aircraft_.maxBank, aircraft_.maxBank);

  // Vertical: the path's climb at the reference point's speed, the altitude correction, the
  // steady vertical wind.
  const double slope = std::tan(ref.flightPathAngle);
  out.unsaturatedClimb = slope * referenceSpeed - options_.altitudeGain * update.altitudeError - wind.z();
  const double maxClimb = aircraft_.maxClimbRate(state.airspeed);
  const double maxSink = aircraft_.maxSinkRate(state.airspeed);
  out.command.climbRate = std::clamp(out.unsaturatedClimb, -maxSink, maxClimb);
  out.climbSaturated = out.command.climbRate != out.unsaturatedClimb;

  out.command.airspeed = aircraft_.airspeed;
  return out;
}

}  // namespace stp
