#include "stp/sim/MissionFlight.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "FlightRecording.hpp"
#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "stp/sim/FixedWingModel.hpp"

namespace stp {
namespace {

constexpr double kMaxStep = 0.1;              // [s] coarsest step accepted (10 Hz), as simulateFlight
constexpr double kDurationSlack = 60.0;       // [s] added to the automatic maxDuration
constexpr double kDurationSpeedFactor = 2.0;  // automatic maxDuration: twice the slowest time
constexpr double kMinLegLength = 1e-6;        // [m] horizontal: closer waypoints are a repeated item

std::string itemName(std::size_t i) { return "waypoint " + std::to_string(i); }

void validate(const MissionFlightOptions& options) {
  if (!std::isfinite(options.step) || options.step <= 0.0 || options.step > kMaxStep)
    throw InvalidArgumentError("simulateMission: step [s] must lie in (0, 0.1], got " +
                               std::to_string(options.step));
  if (options.stepsPerGuidanceUpdate == 0)
    throw InvalidArgumentError("simulateMission: stepsPerGuidanceUpdate must be at least 1");
  if (!std::isfinite(options.goalLoiterTurns) || options.goalLoiterTurns < 0.0)
    throw InvalidArgumentError("simulateMission: goalLoiterTurns must be finite and >= 0, got " +
                               std::to_string(options.goalLoiterTurns));
  if (!std::isfinite(options.maxDuration) || options.maxDuration < 0.0)
    throw InvalidArgumentError("simulateMission: maxDuration [s] must be finite and >= 0, got " +
                               std::to_string(options.maxDuration));
  const LegSwitchOptions& s = options.switching;
  if (!std::isfinite(s.acceptanceRadius) || s.acceptanceRadius < 0.0)
    throw InvalidArgumentError("simulateMission: the acceptance radius [m] must be finite and >= 0, got " +
                               std::to_string(s.acceptanceRadius));
  if (!std::isfinite(s.maxAnticipationShare) || s.maxAnticipationShare < 0.0 || s.maxAnticipationShare > 1.0)
    throw InvalidArgumentError("simulateMission: maxAnticipationShare must lie in [0, 1], got " +
                               std::to_string(s.maxAnticipationShare));
}

void requireCourseChange(double courseChange, double turnRadius, const char* what) {
  if (!std::isfinite(courseChange) || courseChange < 0.0 || courseChange >= kPi)
    throw InvalidArgumentError(std::string(what) + ": the course change [rad] must lie in [0, pi), got " +
                               std::to_string(courseChange));
  if (!std::isfinite(turnRadius) || turnRadius < 0.0)
    throw InvalidArgumentError(std::string(what) + ": the turn radius [m] must be finite and >= 0, got " +
                               std::to_string(turnRadius));
}

// A leg: the chord from one waypoint to the next, horizontally a line with a linear altitude.
struct Chord {
  Eigen::Vector3d from;
  Eigen::Vector3d to;
  Eigen::Vector2d direction;  // horizontal unit tangent
  double length = 0.0;        // horizontal [m]
  double length3d = 0.0;      // [m]
  double start = 0.0;         // mission arc length at `from` [m]

  double heading() const { return std::atan2(direction.y(), direction.x()); }
  double along(const Eigen::Vector3d& p) const { return direction.dot((p - from).head<2>()); }
};

std::vector<Chord> chordsOf(const WaypointMission& mission) {
  std::vector<Chord> chords;
  double start = 0.0;
  for (std::size_t i = 0; i + 1 < mission.waypoints.size(); ++i) {
    Chord c;
    c.from = mission.waypoints[i];
    c.to = mission.waypoints[i + 1];
    const Eigen::Vector2d d = (c.to - c.from).head<2>();
    c.length = d.norm();
    c.direction = d / c.length;
    c.length3d = (c.to - c.from).norm();
    c.start = start;
    start += c.length3d;
    chords.push_back(c);
  }
  return chords;
}

// The goal circle's tangent direction, in its direction of flight, at the position angle of `p`.
double loiterTangentHeading(const Loiter& goal, const Eigen::Vector3d& p) {
  return goal.stateAt(goal.angleOf(p.x(), p.y())).heading;
}

// What the follower feeds PathGuidance on a chord: the line's reference, curvature 0.
TrackingUpdate chordUpdate(const Chord& c, const Eigen::Vector3d& p, double airspeed) {
  TrackingUpdate u;
  const double along = c.along(p);
  const double t = std::clamp(along / c.length, 0.0, 1.0);
  const Eigen::Vector3d point = c.from + t * (c.to - c.from);
  // The altitude profile: linear along the chord, its line continued before the chord's start
  // (where an anticipated switch puts the aircraft), held at the end.
  const double profile = std::min(along / c.length, 1.0);
  const double altitude = c.from.z() + profile * (c.to.z() - c.from.z());
  const Eigen::Vector3d tangent = (c.to - c.from) / c.length3d;
  TrackingReference& r = u.reference;
  r.arcLength = c.start + t * c.length3d;
  r.position = {point.x(), point.y(), point.z()};
  r.tangent = {tangent.x(), tangent.y(), tangent.z()};
  r.velocity = {airspeed * tangent.x(), airspeed * tangent.y(), airspeed * tangent.z()};
  r.heading = normalizeHeading(c.heading());
  r.position[2] = altitude;
  r.flightPathAngle = profile < 1.0 ? std::atan2(c.to.z() - c.from.z(), c.length) : 0.0;
  r.curvature = 0.0;
  r.segmentCurvature = 0.0;
  const Eigen::Vector2d offset = (p - c.from).head<2>();
  u.crossTrackError = c.direction.x() * offset.y() - c.direction.y() * offset.x();
  u.alongTrackError = along - t * c.length;
  u.altitudeError = p.z() - altitude;
  return u;
}

AircraftState trimmedStart(const Chord& first, const PathGuidance& guidance, const Eigen::Vector3d& steady) {
  AircraftState state;
  state.position = first.from;
  state.airspeed = guidance.aircraft().airspeed;
  const Eigen::Vector2d normal(-first.direction.y(), first.direction.x());
  const double crossWind = steady.head<2>().dot(normal);
  auto crab = [&] {
    const double horizontal = std::sqrt(state.airspeed * state.airspeed - state.climbRate * state.climbRate);
    if (std::fabs(crossWind) >= horizontal)
      throw InvalidArgumentError("simulateMission: the steady wind is not below the airspeed");
    state.heading = normalizeHeading(first.heading() - std::asin(crossWind / horizontal));
  };
  for (int pass = 0; pass < 3; ++pass) {
    crab();
    const GuidanceOutput out =
        guidance.compute(state, chordUpdate(first, state.position, state.airspeed), steady);
    state.bank = out.command.bank;
    state.climbRate = out.command.climbRate;
  }
  crab();
  return state;
}

}  // namespace

WaypointMission WaypointMission::fromSamples(const std::vector<PathSample>& waypoints, const Loiter& goal) {
  WaypointMission mission;
  mission.waypoints.reserve(waypoints.size());
  for (const PathSample& w : waypoints) mission.waypoints.emplace_back(w.x, w.y, w.z);
  mission.goal = goal;
  return mission;
}

void WaypointMission::validate() const {
  if (waypoints.size() < 2)
    throw InvalidArgumentError("waypoint mission: needs at least two waypoints, got " +
                               std::to_string(waypoints.size()));
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (!waypoints[i].allFinite())
      throw InvalidArgumentError("waypoint mission: " + itemName(i) + " has a coordinate that is not finite");
    if (i > 0 && (waypoints[i] - waypoints[i - 1]).head<2>().norm() < kMinLegLength)
      throw InvalidArgumentError("waypoint mission: " + itemName(i) + " repeats " + itemName(i - 1) +
                                 " (within 1 um horizontally): there is no course to fly between them");
  }
  if (!std::isfinite(goal.centreX) || !std::isfinite(goal.centreY) || !std::isfinite(goal.altitude))
    throw InvalidArgumentError("waypoint mission: the goal loiter's centre or altitude is not finite");
  if (!std::isfinite(goal.radius) || goal.radius <= 0.0)
    throw InvalidArgumentError(
        "waypoint mission: the goal loiter's radius [m] must be finite and positive, got " +
        std::to_string(goal.radius));
}

double turnAnticipationDistance(double courseChange, double turnRadius) {
  requireCourseChange(courseChange, turnRadius, "turnAnticipationDistance");
  return turnRadius * std::tan(0.5 * courseChange);
}

double turnCornerCut(double courseChange, double turnRadius) {
  requireCourseChange(courseChange, turnRadius, "turnCornerCut");
  return turnRadius * (1.0 / std::cos(0.5 * courseChange) - 1.0);
}

double waypointFollowerErrorBound(double courseChange, double groundSpeed, const AircraftParameters& aircraft,
                                  const PathGuidanceOptions& guidance) {
  aircraft.validate();
  const PathGuidance law(aircraft, guidance);  // validates the options
  if (!std::isfinite(groundSpeed) || groundSpeed <= 0.0)
    throw InvalidArgumentError(
        "waypointFollowerErrorBound: the ground speed [m/s] must be finite and positive, got " +
        std::to_string(groundSpeed));
  const double turnRadius = groundSpeed * groundSpeed / (kGravity * std::tan(aircraft.maxBank));
  const double cut = turnCornerCut(courseChange, turnRadius);
  // The peak excursion of e'' + 2 zeta w e' + w^2 e = 0 from e'(0) = u is (u / w) c(zeta); it falls
  // as the damping grows, so above critical damping c(1) = 1/e (the limit of c) bounds it.
  const double zeta = std::min(guidance.damping, 1.0 - 1e-6);
  const double root = std::sqrt(1.0 - zeta * zeta);
  const double overshootShare = std::exp(-zeta * std::atan(root / zeta) / root);
  const double crossing = groundSpeed * std::sin(courseChange) *
                          (aircraft.rollTimeConstant + overshootShare * guidance.period / kTwoPi);
  return cut + crossing;
}

MissionFlightLog simulateMission(const WaypointMission& mission, const AircraftParameters& aircraft,
                                 const WindParameters& wind, const MissionFlightOptions& options) {
  mission.validate();
  validate(options);
  aircraft.validate();
  WindModel windModel(wind);
  const Eigen::Vector3d steady = windModel.steady();
  if (steady.head<2>().norm() >= aircraft.airspeed)
    throw InvalidArgumentError("simulateMission: steady wind " + std::to_string(steady.head<2>().norm()) +
                               " m/s is not below the airspeed " + std::to_string(aircraft.airspeed) +
                               " m/s");
  const PathGuidance guidance(aircraft, options.guidance);
  const FixedWingModel model(aircraft);
  const std::vector<Chord> chords = chordsOf(mission);
  const Loiter& goal = mission.goal;
  const std::size_t loiterLeg = chords.size();
  const double chordsLength = chords.back().start + chords.back().length3d;
  PathTrackerOptions loiterOptions = options.loiterTracker;
  loiterOptions.airspeed = aircraft.airspeed;
  // Refuse a loiter the tracker cannot fly before the flight rather than at its end.
  (void)PathTracker(FlightPath(goal.stateAt(0.0)), goal, loiterOptions);

  AircraftState state =
      options.initialState ? *options.initialState : trimmedStart(chords[0], guidance, steady);
  model.validateState(state);

  const double loiterLength = options.goalLoiterTurns * kTwoPi * goal.radius;
  const double maxDuration = options.maxDuration > 0.0
                                 ? options.maxDuration
                                 : kDurationSpeedFactor * (chordsLength + loiterLength) /
                                           (aircraft.airspeed - steady.head<2>().norm()) +
                                       kDurationSlack;
  const double dt = options.step;
  const auto maxSteps = static_cast<std::size_t>(std::ceil(maxDuration / dt));
  const double tanMaxBank = std::tan(aircraft.maxBank);
  const LegSwitchOptions& switching = options.switching;

  MissionFlightLog result;
  FlightLog& log = result.flight;
  FlightSummary& summary = log.summary;
  const std::size_t expectedSamples =
      static_cast<std::size_t>((chordsLength + loiterLength) / aircraft.airspeed / dt) + 2;
  log.samples.reserve(expectedSamples);
  result.legs.reserve(expectedSamples);
  std::size_t leg = 0;
  std::optional<PathTracker> loiter;
  GuidanceOutput held;
  for (std::size_t k = 0;; ++k) {
    const double time = static_cast<double>(k) * dt;
    const Eigen::Vector3d windHere = windModel.velocity();
    const Eigen::Vector3d ground = FixedWingModel::groundVelocity(state, windHere);
    // The ground speed the switch uses: what guidance uses (measured, or air + steady wind).
    const double groundSpeed =
        (options.measuredGroundVelocity ? ground : FixedWingModel::groundVelocity(state, steady))
            .head<2>()
            .norm();

    // Leg switching: as many as the position calls for (a leg shorter than a step is passed at once).
    while (leg < loiterLeg) {
      const Chord& c = chords[leg];
      const double distanceToGo = c.length - c.along(state.position);
      const bool last = leg + 1 == loiterLeg;
      const double nextHeading = last ? loiterTangentHeading(goal, c.to) : chords[leg + 1].heading();
      const double courseChange = std::fabs(normalizeHeading(nextHeading - c.heading()));
      double anticipation = 0.0;
      if (switching.turnAnticipation && courseChange < kPi) {
        const double turnRadius = groundSpeed * groundSpeed / (kGravity * tanMaxBank);
        const double shorter = last ? c.length : std::min(c.length, chords[leg + 1].length);
        anticipation = std::min(turnAnticipationDistance(courseChange, turnRadius),
                                switching.maxAnticipationShare * shorter);
      }
      const double toWaypoint = (state.position - c.to).head<2>().norm();
      const bool reached = distanceToGo <= 0.0 || distanceToGo <= anticipation ||
                           (switching.acceptanceRadius > 0.0 && toWaypoint <= switching.acceptanceRadius);
      if (!reached) break;
      result.switches.push_back({time, leg, state.position, distanceToGo, anticipation, courseChange});
      ++leg;
      if (leg == loiterLeg) {
        // NAV_LOITER_UNLIM: the circle from the point nearest the aircraft, at the loiter altitude.
        DubinsState entry = goal.stateAt(goal.angleOf(state.position.x(), state.position.y()));
        loiter.emplace(FlightPath(entry), goal, loiterOptions);
        summary.pathEndTime = time;
      }
    }

    TrackingUpdate update;
    if (loiter) {
      update = loiter->update(state.position.x(), state.position.y(), state.position.z());
      update.reference.arcLength += chordsLength;
      update.reference.onGoalLoiter = true;
    } else {
      update = chordUpdate(chords[leg], state.position, aircraft.airspeed);
    }
    if (k % options.stepsPerGuidanceUpdate == 0) {
      const std::optional<Eigen::Vector3d> measured =
          options.measuredGroundVelocity ? std::optional<Eigen::Vector3d>(ground) : std::nullopt;
      held = guidance.compute(state, update, steady, measured);
    }

    const FlightSample sample = detail::flightSample(time, state, update, held, windHere);
    log.samples.push_back(sample);
    result.legs.push_back(leg);

    detail::addToSummary(summary, sample);

    if (loiter && sample.arcLength >= chordsLength + loiterLength) {
      summary.completed = true;
      break;
    }
    if (k >= maxSteps) break;

    state = model.step(state, held.command, sample.wind, dt);
    windModel.advance(dt);
  }
  if (!loiter) summary.pathEndTime = summary.duration;
  return result;
}

std::vector<double> horizontalDistanceToPath(const FlightPath& path, const Loiter& goal,
                                             const std::vector<FlightSample>& samples,
                                             const PathTrackerOptions& tracker) {
  PathTracker reference(path, goal, tracker);
  std::vector<double> distances;
  distances.reserve(samples.size());
  for (const FlightSample& s : samples) {
    const TrackingUpdate u = reference.update(s.position.x(), s.position.y(), s.position.z());
    distances.push_back(std::hypot(u.crossTrackError, u.alongTrackError));
  }
  return distances;
}

}  // namespace stp
