// A simulated aircraft follows planned missions with the tracking reference (paper Sec. VII-B).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "stp/Heading.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "stp/tracking/PathTracker.hpp"
#include "support/Figures.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

constexpr double kDeg = kPi / 180.0;
const DubinsAirplaneLimits kPlanned{66.67, 8.6 * kDeg, 8.6 * kDeg};

/// The simulated vehicle: a point mass at constant airspeed whose horizontal curvature follows the
/// command with a first-order lag (the roll response) and whose flight-path angle follows its
/// command with another. Its limits are a little wider than the planner's: the planned path turns
/// at exactly 1/R and climbs at exactly the limit in places, so a vehicle held to exactly those
/// limits could follow it only with no error at all and could never correct. A real aircraft needs
/// this margin too: the planner's limits are the vehicle's conservative ones.
struct Vehicle {
  double airspeed = 15.0;                           // [m/s]
  double maxCurvature = 1.1 / kPlanned.turnRadius;  // bank limit: 10 % tighter turns than the plan
  double maxClimb = 1.2 * kPlanned.maxClimbAngle;   // [rad]
  double maxDescent = 1.2 * kPlanned.maxDescentAngle;
  double rollTimeConstant = 0.3;   // [s] curvature lag
  double pitchTimeConstant = 0.5;  // [s] flight-path angle lag
};

struct FollowerErrors {
  double maxCrossTrack = 0.0;  // [m] horizontal distance to the path
  double maxAltitude = 0.0;    // [m] |vehicle - path altitude|
  double rmsCrossTrack = 0.0;
  double rmsAltitude = 0.0;
  double maxCrossTrackOnLoiter = 0.0;
  double minMarginAboveMin = 1e300;  // [m] vehicle z - D- along the flight
  double minMarginBelowMax = 1e300;  // [m] D+ - vehicle z
  double flownLength = 0.0;          // [m] reference arc length reached
  double worstArcLength = 0.0;       // [m] where the cross-track error peaked
  double maxProgressStep = 0.0;      // [m] largest change of the 10 Hz reference's arc length
};

/// Flies the path plus `loiterTurns` turns of the goal loiter. The mission computer sends the
/// reference at 10 Hz; the flight controller runs at 100 Hz on the last reference it received,
/// carried forward along the reference's own curvature and slope by the vehicle's along-track
/// offset from it (first-order hold). Lateral guidance: a vector field towards the path
/// (Nelson et al. 2007) with the curvature feed-forward; altitude: climb-rate command from the
/// reference slope plus a proportional term, clamped to the climb limits (rate-limited PD).
FollowerErrors fly(const PlanResult& plan, const SafetyMap& map, const Vehicle& vehicle, double loiterTurns,
                   bool blend = true) {
  PathTrackerOptions options;
  options.airspeed = vehicle.airspeed;
  options.blendLength = blend ? 10.0 : 0.0;
  PathTracker mission(plan.path, plan.goal, options);  // 10 Hz reference
  PathTracker truth(plan.path, plan.goal, options);    // 100 Hz measurement
  const double dt = 0.01;
  const double V = vehicle.airspeed;
  const double kHeading = 1.2;             // [1/s]
  const double kCross = 0.03;              // [1/m]
  const double approachAngle = kPi / 3.0;  // [rad] far from the path
  const double kAltitude = 0.4;            // [1/s]

  const DubinsState start = plan.path.startState();
  double x = start.x, y = start.y, z = start.z, heading = start.heading;
  double gamma = plan.path.flightPathAngleAt(0.0);
  double curvature = plan.path.curvatureAt(0.0);
  TrackingReference ref = mission.update(x, y, z).reference;

  const double end = plan.path.length() + loiterTurns * kTwoPi * plan.goal.radius;
  FollowerErrors errors;
  double sumCross = 0.0, sumAltitude = 0.0;
  std::size_t samples = 0;
  const auto maxSteps = static_cast<std::size_t>(1.5 * end / V / dt) + 1000;
  for (std::size_t step = 1; step <= maxSteps; ++step) {
    if (step % 10 == 0) {
      const double before = ref.arcLength;
      ref = mission.update(x, y, z).reference;
      errors.maxProgressStep = std::max(errors.maxProgressStep, std::abs(ref.arcLength - before));
    }

    // Flight controller, 100 Hz, on the held reference.
    const double c0 = std::cos(ref.heading), s0 = std::sin(ref.heading);
    const double along = (x - ref.position[0]) * c0 + (y - ref.position[1]) * s0;
    const double k = ref.segmentCurvature;
    const double pathHeading = ref.heading + k * along;
    const double px = ref.position[0] + along * c0 - 0.5 * k * along * along * s0;
    const double py = ref.position[1] + along * s0 + 0.5 * k * along * along * c0;
    const double cross = -(x - px) * std::sin(pathHeading) + (y - py) * std::cos(pathHeading);
    const double headingError = normalizeHeading(heading - pathHeading);
    const double desiredError = -approachAngle * (2.0 / kPi) * std::atan(kCross * cross);
    const double horizontalSpeed = V * std::cos(gamma);
    const double curvatureCommand =
        std::clamp(ref.curvature + kHeading * (desiredError - headingError) / horizontalSpeed,
                   -vehicle.maxCurvature, vehicle.maxCurvature);
    const double zRef = ref.position[2] + along * std::tan(ref.flightPathAngle);
    const double climbRate = std::clamp(V * std::sin(ref.flightPathAngle) + kAltitude * (zRef - z),
                                        -V * std::sin(vehicle.maxDescent), V * std::sin(vehicle.maxClimb));
    const double gammaCommand = std::asin(climbRate / V);

    // Vehicle, 100 Hz.
    curvature += (curvatureCommand - curvature) * dt / vehicle.rollTimeConstant;
    curvature = std::clamp(curvature, -vehicle.maxCurvature, vehicle.maxCurvature);
    gamma += (gammaCommand - gamma) * dt / vehicle.pitchTimeConstant;
    gamma = std::clamp(gamma, -vehicle.maxDescent, vehicle.maxClimb);
    const double turn = V * std::cos(gamma) * curvature * dt;
    const double mid = heading + 0.5 * turn;
    x += V * std::cos(gamma) * std::cos(mid) * dt;
    y += V * std::cos(gamma) * std::sin(mid) * dt;
    z += V * std::sin(gamma) * dt;
    heading = normalizeHeading(heading + turn);

    // Measurement against the exact path.
    const TrackingUpdate m = truth.update(x, y, z);
    const double crossTrack = std::hypot(m.crossTrackError, m.alongTrackError);
    if (crossTrack > errors.maxCrossTrack) {
      errors.worstArcLength = m.reference.arcLength;
    }
    errors.maxCrossTrack = std::max(errors.maxCrossTrack, crossTrack);
    errors.maxAltitude = std::max(errors.maxAltitude, std::abs(m.altitudeError));
    if (m.reference.onGoalLoiter)
      errors.maxCrossTrackOnLoiter = std::max(errors.maxCrossTrackOnLoiter, crossTrack);
    sumCross += crossTrack * crossTrack;
    sumAltitude += m.altitudeError * m.altitudeError;
    ++samples;
    if (const auto low = map.tryMinSurface(x, y))
      errors.minMarginAboveMin = std::min(errors.minMarginAboveMin, z - *low);
    if (const auto high = map.tryMaxSurface(x, y))
      errors.minMarginBelowMax = std::min(errors.minMarginBelowMax, *high - z);
    errors.flownLength = m.reference.arcLength;
    if (errors.flownLength >= end) break;
  }
  errors.rmsCrossTrack = std::sqrt(sumCross / static_cast<double>(samples));
  errors.rmsAltitude = std::sqrt(sumAltitude / static_cast<double>(samples));
  return errors;
}

Loiter loiterNear(const SafePlanner& planner, double x, double y, LoiterDirection direction) {
  try {
    return planner.makeLoiter(x, y, direction);
  } catch (const LoiterPlacementError& e) {
    if (!e.nearestValid()) throw;
    return *e.nearestValid();
  }
}

PlanResult planMission(const SafePlanner& planner, const Loiter& start, const Loiter& goal,
                       std::size_t iterations) {
  PlanBudget budget;
  budget.seconds = 10.0;
  budget.maxIterations = iterations;
  return planner.plan(start, goal, budget);
}

/// A mission across the map: start and goal drawn (fixed seed) among the valid loiter centres,
/// at least `minDistance` apart and with a height change the climb limit covers without
/// spiralling; the first pair the planner solves within the budget.
PlanResult missionAcross(const SafePlanner& planner, double minDistance, std::uint64_t seed,
                         std::size_t iterations) {
  const SafetyMap& map = planner.map();
  const GridGeometry& g = map.geometry();
  std::vector<std::pair<double, double>> centres;
  for (std::ptrdiff_t r = 0; r < g.rows(); r += 5) {
    for (std::ptrdiff_t c = 0; c < g.cols(); c += 5) {
      if (map.isValidLoiterCentre(g.cellCentreX(c), g.cellCentreY(r)))
        centres.emplace_back(g.cellCentreX(c), g.cellCentreY(r));
    }
  }
  PlanResult result;
  result.diagnostics.message = "no pair of valid loiter centres far enough apart";
  if (centres.empty()) return result;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, centres.size() - 1);
  for (int attempt = 0, plans = 0; attempt < 100000 && plans < 6; ++attempt) {
    const auto [ax, ay] = centres[pick(rng)];
    const auto [bx, by] = centres[pick(rng)];
    const double distance = std::hypot(bx - ax, by - ay);
    const Loiter start = planner.makeLoiter(ax, ay, LoiterDirection::kCounterClockwise);
    const Loiter goal = planner.makeLoiter(bx, by, LoiterDirection::kClockwise);
    if (distance < minDistance ||
        std::abs(goal.altitude - start.altitude) > 0.7 * distance * std::tan(kPlanned.maxClimbAngle))
      continue;
    ++plans;
    result = planMission(planner, start, goal, iterations);
    if (result.solved()) break;
  }
  return result;
}

/// Missions per terrain: one by default; STP_FULL_PROPERTY_TESTS=1 flies eight (other planner
/// seeds and other start-goal pairs).
int missionsPerTerrain() {
  const char* full = std::getenv("STP_FULL_PROPERTY_TESTS");
  return full != nullptr && std::string(full) == "1" ? 8 : 1;
}

// The follower's bounds: "within a few metres". Measured maxima are printed and in the report.
constexpr double kMaxCrossTrack = 1.0;  // [m]
constexpr double kMaxAltitude = 2.5;    // [m]

void expectFollowed(const std::string& name, const PlanResult& plan, const SafetyMap& map) {
  ASSERT_EQ(plan.status, PlanStatus::kSolved) << name << ": " << plan.diagnostics.message;
  const FollowerErrors e = fly(plan, map, Vehicle{}, 1.0);
  const FollowerErrors unblended = fly(plan, map, Vehicle{}, 1.0, false);
  test::recordFigure(name + "_max_cross_track_m", e.maxCrossTrack);
  test::recordFigure(name + "_max_altitude_error_m", e.maxAltitude);
  test::recordFigure(name + "_max_cross_track_unblended_m", unblended.maxCrossTrack);
  EXPECT_GE(e.flownLength, plan.path.length() + kTwoPi * plan.goal.radius)
      << name << ": the follower fell behind";
  // 1.5 m flown per 0.1 s: the reference advances by about that, never by a pass or a loop.
  EXPECT_LE(e.maxProgressStep, 1.6) << name << ": the reference jumped";
  EXPECT_LE(e.maxCrossTrack, kMaxCrossTrack) << name;
  EXPECT_LE(e.maxAltitude, kMaxAltitude) << name;
  EXPECT_LE(e.maxCrossTrackOnLoiter, kMaxCrossTrack) << name;
  // The paper's point: the curvature steps of a Dubins path degrade tracking, blending fixes it.
  EXPECT_LT(e.maxCrossTrack, 0.5 * unblended.maxCrossTrack) << name;
  // Where the planned path keeps more clearance than the follower's error, the vehicle stays in the band.
  if (plan.audit.minLowerMargin > kMaxAltitude) {
    EXPECT_GT(e.minMarginAboveMin, 0.0) << name;
  }
  if (plan.audit.minUpperMargin > kMaxAltitude) {
    EXPECT_GT(e.minMarginBelowMax, 0.0) << name;
  }
}

/// Random missions the planner could not solve within its budget are skipped (a planning outcome,
/// not a tracking one), but the one default mission must be solved, and most of the full set.
int followIfSolved(const std::string& name, const PlanResult& plan, const SafetyMap& map) {
  if (!plan.solved()) {
    ::testing::Test::RecordProperty(name + "_skipped", plan.diagnostics.message);
    return 0;
  }
  expectFollowed(name, plan, map);
  return 1;
}

void expectEnoughMissions(const std::string& name, int flown) {
  const int missions = missionsPerTerrain();
  EXPECT_GE(flown, missions == 1 ? 1 : missions / 2) << name << ": too few missions were planned";
}

TEST(Follower, StaysWithinAFewMetresOfAPlannedMissionOnTheDemoDem) {
  const auto map = std::make_shared<const SafetyMap>(readElevationGrid(STP_TEST_DATA_DIR "/demo_alpine.tif"),
                                                     SurfaceParameters{});
  for (int k = 0; k < missionsPerTerrain(); ++k) {
    const SafePlanner planner(map, kPlanned,
                              PlannerOptions{PlannerKind::kRrtStar, static_cast<std::uint64_t>(1 + k)});
    const Loiter start = loiterNear(planner, 2600855.0, 1198315.0, LoiterDirection::kCounterClockwise);
    const Loiter goal = loiterNear(planner, 2603335.0, 1195145.0, LoiterDirection::kCounterClockwise);
    expectFollowed("demo_alpine seed " + std::to_string(1 + k), planMission(planner, start, goal, 1500),
                   *map);
  }
}

TEST(Follower, StaysWithinAFewMetresOfAPlannedMissionOnSyntheticAlpineTerrain) {
  const GridGeometry g(2600000.0, 1200000.0, 10.0, 300, 300);
  const auto map = std::make_shared<const SafetyMap>(makeTerrain(g, AlpineTerrain{5}), SurfaceParameters{});
  int flown = 0;
  for (int k = 0; k < missionsPerTerrain(); ++k) {
    const SafePlanner planner(map, kPlanned,
                              PlannerOptions{PlannerKind::kRrtStar, static_cast<std::uint64_t>(3 + k)});
    flown += followIfSolved("alpine5 mission " + std::to_string(k),
                            missionAcross(planner, 1800.0, static_cast<std::uint64_t>(17 + k), 3000), *map);
  }
  expectEnoughMissions("alpine5", flown);
}

TEST(Follower, StaysWithinAFewMetresOfPlannedMissionsOnTheSharedDems) {
  STP_REQUIRE_SHARED_DEMS();
  for (const auto& file : test::sharedDems()) {
    const auto map = std::make_shared<const SafetyMap>(readElevationGrid(file.string()), SurfaceParameters{});
    const Bounds b = map->geometry().bounds();
    const double minDistance = std::min(2500.0, 0.4 * std::hypot(b.width(), b.height()));
    int flown = 0;
    for (int k = 0; k < missionsPerTerrain(); ++k) {
      const SafePlanner planner(map, kPlanned,
                                PlannerOptions{PlannerKind::kRrtStar, static_cast<std::uint64_t>(1 + k)});
      flown +=
          followIfSolved(file.stem().string() + " mission " + std::to_string(k),
                         missionAcross(planner, minDistance, static_cast<std::uint64_t>(23 + k), 4000), *map);
    }
    expectEnoughMissions(file.stem().string(), flown);
  }
}

}  // namespace
}  // namespace stp
