#include "stp/sim/FlightSimulation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "FlightRecording.hpp"
#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "stp/sim/FixedWingModel.hpp"

namespace stp {
namespace {

constexpr double kMaxStep = 0.1;              // [s] coarsest step accepted (10 Hz)
constexpr double kDurationSlack = 60.0;       // [s] added to the automatic maxDuration
constexpr double kDurationSpeedFactor = 2.0;  // automatic maxDuration: twice the slowest time

void validate(const FlightSimulationOptions& options) {
  if (!std::isfinite(options.step) || options.step <= 0.0 || options.step > kMaxStep)
    throw InvalidArgumentError("simulateFlight: step [s] must lie in (0, 0.1], got " +
                               std::to_string(options.step));
  if (options.stepsPerGuidanceUpdate == 0)
    throw InvalidArgumentError("simulateFlight: stepsPerGuidanceUpdate must be at least 1");
  if (!std::isfinite(options.goalLoiterTurns) || options.goalLoiterTurns < 0.0)
    throw InvalidArgumentError("simulateFlight: goalLoiterTurns must be finite and >= 0, got " +
                               std::to_string(options.goalLoiterTurns));
  if (!std::isfinite(options.curvaturePreview) || options.curvaturePreview < 0.0 ||
      !std::isfinite(options.slopePreview) || options.slopePreview < 0.0)
    throw InvalidArgumentError("simulateFlight: curvaturePreview and slopePreview must be finite and >= 0");
  if (!std::isfinite(options.maxDuration) || options.maxDuration < 0.0)
    throw InvalidArgumentError("simulateFlight: maxDuration [s] must be finite and >= 0, got " +
                               std::to_string(options.maxDuration));
}

// How far ahead of the reference point guidance takes its feed-forward [s of flight].
struct Preview {
  double curvatureLead = 0.0;
  double slopeLead = 0.0;
};

// The reference guidance gets: the one at p with the feed-forward values from ahead (options).
TrackingUpdate previewed(const PathTracker& tracker, TrackingUpdate update, const AircraftState& state,
                         const Eigen::Vector3d& steady, const Preview& preview) {
  const double groundSpeed = FixedWingModel::groundVelocity(state, steady).head<2>().norm();
  const double s = update.reference.arcLength;
  if (preview.curvatureLead > 0.0)
    update.reference.curvature = tracker.blendedCurvatureAt(s + preview.curvatureLead * groundSpeed);
  if (preview.slopeLead > 0.0)
    update.reference.flightPathAngle =
        tracker.referenceAt(s + preview.slopeLead * groundSpeed).flightPathAngle;
  return update;
}

// The default initial state (header): at the path's start, crabbed so the ground track runs
// along the tangent, bank and climb rate at guidance's command. The crab depends on the
// horizontal airspeed, which depends on the climb rate: a few fixed-point passes settle both.
AircraftState trimmedStart(const PathTracker& tracker, const PathGuidance& guidance,
                           const Eigen::Vector3d& steady, const Preview& preview) {
  const DubinsState start = tracker.path().startState();
  AircraftState state;
  state.position = Eigen::Vector3d(start.x, start.y, start.z);
  state.airspeed = guidance.aircraft().airspeed;
  const Eigen::Vector2d normal(-std::sin(start.heading), std::cos(start.heading));  // left of the tangent
  const double crossWind = steady.head<2>().dot(normal);
  auto crab = [&] {
    const double horizontal = std::sqrt(state.airspeed * state.airspeed - state.climbRate * state.climbRate);
    if (std::fabs(crossWind) >= horizontal)
      throw InvalidArgumentError("simulateFlight: the steady wind is not below the airspeed");
    state.heading = normalizeHeading(start.heading - std::asin(crossWind / horizontal));
  };
  const TrackingUpdate update = tracker.track(start.x, start.y, start.z, 0.0);
  for (int pass = 0; pass < 3; ++pass) {
    crab();
    const GuidanceOutput out =
        guidance.compute(state, previewed(tracker, update, state, steady, preview), steady);
    state.bank = out.command.bank;
    state.climbRate = out.command.climbRate;
  }
  crab();
  return state;
}

}  // namespace

FlightLog simulateFlight(const FlightPath& path, const Loiter& goal, const AircraftParameters& aircraft,
                         const WindParameters& wind, const FlightSimulationOptions& options) {
  validate(options);
  aircraft.validate();
  WindModel windModel(wind);
  const Eigen::Vector3d steady = windModel.steady();
  if (steady.head<2>().norm() >= aircraft.airspeed)
    throw InvalidArgumentError("simulateFlight: steady wind " + std::to_string(steady.head<2>().norm()) +
                               " m/s is not below the airspeed " + std::to_string(aircraft.airspeed) +
                               " m/s");
  PathTrackerOptions trackerOptions = options.tracker;
  trackerOptions.airspeed = aircraft.airspeed;
  PathTracker tracker(path, goal, trackerOptions);
  const PathGuidance guidance(aircraft, options.guidance);
  const FixedWingModel model(aircraft);

  const Preview preview{options.curvaturePreview * aircraft.rollTimeConstant,
                        options.slopePreview * aircraft.climbRateTimeConstant};
  AircraftState state =
      options.initialState ? *options.initialState : trimmedStart(tracker, guidance, steady, preview);
  model.validateState(state);

  const double endArcLength = path.length() + options.goalLoiterTurns * kTwoPi * goal.radius;
  const double maxDuration =
      options.maxDuration > 0.0
          ? options.maxDuration
          : kDurationSpeedFactor * endArcLength / (aircraft.airspeed - steady.head<2>().norm()) +
                kDurationSlack;
  const double dt = options.step;
  const auto maxSteps = static_cast<std::size_t>(std::ceil(maxDuration / dt));

  FlightLog log;
  FlightSummary& summary = log.summary;
  // One sample per step: about the reference's arc length over the airspeed, plus the start.
  log.samples.reserve(static_cast<std::size_t>(endArcLength / aircraft.airspeed / dt) + 2);
  GuidanceOutput held;
  bool pathEnded = false;
  for (std::size_t k = 0;; ++k) {
    const double time = static_cast<double>(k) * dt;
    const TrackingUpdate update = tracker.update(state.position.x(), state.position.y(), state.position.z());
    const Eigen::Vector3d windHere = windModel.velocity();
    if (k % options.stepsPerGuidanceUpdate == 0) {
      const std::optional<Eigen::Vector3d> measured =
          options.measuredGroundVelocity
              ? std::optional<Eigen::Vector3d>(FixedWingModel::groundVelocity(state, windHere))
              : std::nullopt;
      held = guidance.compute(state, previewed(tracker, update, state, steady, preview), steady, measured);
    }

    const FlightSample sample = detail::flightSample(time, state, update, held, windHere);
    log.samples.push_back(sample);

    if (sample.onGoalLoiter && !pathEnded) {
      summary.pathEndTime = time;
      pathEnded = true;
    }
    detail::addToSummary(summary, sample);

    if (sample.arcLength >= endArcLength) {
      summary.completed = true;
      break;
    }
    if (k >= maxSteps) break;

    state = model.step(state, held.command, sample.wind, dt);
    windModel.advance(dt);
  }
  if (!pathEnded) summary.pathEndTime = summary.duration;
  return log;
}

}  // namespace stp
