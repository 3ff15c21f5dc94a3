// The closed loop: PathGuidance flying PathTracker's reference on the FixedWingModel in wind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/sim/FlightSimulation.hpp"
#include "stp/sim/WindAwareLimits.hpp"
#include "support/Figures.hpp"

namespace stp {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kAltitude = 100.0;

// The loiter a path ending at `end` joins: tangent there, turning `direction`.
Loiter loiterAfter(const DubinsState& end, double radius, LoiterDirection direction) {
  const double side = direction == LoiterDirection::kCounterClockwise ? 1.0 : -1.0;
  return {end.x - side * radius * std::sin(end.heading), end.y + side * radius * std::cos(end.heading), end.z,
          radius, direction};
}

// A level straight along +x from the origin at kAltitude.
FlightPath straightPath(double length) {
  const DubinsPath::SegmentSpec spec{DubinsSegmentKind::kStraight, length, 0.0, 0.0};
  FlightPath path;
  path.append(DubinsPath(DubinsState{0.0, 0.0, kAltitude, 0.0}, &spec, 1));
  return path;
}

AircraftState stateAt(double x, double y, double heading) {
  AircraftState s;
  s.position = Eigen::Vector3d(x, y, kAltitude);
  s.heading = heading;
  return s;
}

// Convergence figures of a flight started at signed offset e0 (+ left) from the path.
struct Convergence {
  double overshoot = 0.0;  // [m] largest excursion beyond the path, on the side opposite the start
  double settled = 0.0;    // [m] max |cross-track error| after `settleTime`
  double peak = 0.0;       // [m] max |cross-track error| over the flight
};

// Samples with the reference beyond `settleUntil` [m of arc length] are left out of `settled`
// (the end of a path, where the turn onto the goal loiter begins).
Convergence convergence(const FlightLog& log, double e0, double settleTime, double settleUntil = 1e300) {
  Convergence c;
  const double side = e0 > 0.0 ? 1.0 : -1.0;
  for (const FlightSample& s : log.samples) {
    c.overshoot = std::max(c.overshoot, -side * s.crossTrackError);
    c.peak = std::max(c.peak, std::fabs(s.crossTrackError));
    if (s.time >= settleTime && s.arcLength <= settleUntil)
      c.settled = std::max(c.settled, std::fabs(s.crossTrackError));
  }
  return c;
}

TEST(FlightSimulation, ConvergesOntoAStraightLineFromOffsetsAndHeadingErrors) {
  const FlightPath path = straightPath(3000.0);
  const Loiter goal = loiterAfter(path.endState(), 80.0, LoiterDirection::kCounterClockwise);
  FlightSimulationOptions options;
  options.goalLoiterTurns = 0.0;
  double worstOvershootRatio = 0.0;
  double worstSettled = 0.0;
  for (double e0 : {20.0, 50.0, -20.0, -50.0}) {
    const double away = e0 > 0.0 ? 1.0 : -1.0;  // heading error sign that points away from the path
    for (double headingError : {0.0, -away * 30.0 * kDeg, away * 30.0 * kDeg, away * 90.0 * kDeg}) {
      options.initialState = stateAt(0.0, e0, headingError);
      const FlightLog log = simulateFlight(path, goal, AircraftParameters{}, WindParameters{}, options);
      ASSERT_TRUE(log.summary.completed);
      const Convergence c = convergence(log, e0, 60.0, 2900.0);
      const std::string what = "e0 " + std::to_string(e0) + " heading error " + std::to_string(headingError);
      // Documented bound: 5 % of the initial offset (an ideal second-order response of damping
      // 0.8 overshoots by 1.5 %; the roll lag adds to it).
      EXPECT_LE(c.overshoot, 0.05 * std::fabs(e0)) << what;
      EXPECT_LT(c.settled, 0.1) << what;  // on the line after 60 s (900 m)
      worstOvershootRatio = std::max(worstOvershootRatio, c.overshoot / std::fabs(e0));
      worstSettled = std::max(worstSettled, c.settled);
    }
  }
  test::recordFigure("straight_max_overshoot_ratio", worstOvershootRatio);
  test::recordFigure("straight_max_error_after_60s_m", worstSettled);
}

TEST(FlightSimulation, ConvergesOntoACircleFromInsideAndOutside) {
  for (LoiterDirection direction : {LoiterDirection::kCounterClockwise, LoiterDirection::kClockwise}) {
    const Loiter loiter{0.0, 0.0, kAltitude, 80.0, direction};
    const FlightPath path(loiter.stateAt(0.0));  // already on the loiter: the reference circles it
    const double side = direction == LoiterDirection::kCounterClockwise ? 1.0 : -1.0;
    FlightSimulationOptions options;
    options.goalLoiterTurns = 4.0;
    double worstOvershoot = 0.0;
    double worstSettled = 0.0;
    for (double e0 : {20.0, 50.0, -20.0, -50.0}) {  // + left of the path: inside a ccw circle
      for (double headingError : {0.0, 30.0 * kDeg, -30.0 * kDeg}) {
        const double radius = loiter.radius - side * e0;
        options.initialState = stateAt(radius, 0.0, side * kPi / 2.0 + headingError);
        const FlightLog log = simulateFlight(path, loiter, AircraftParameters{}, WindParameters{}, options);
        ASSERT_TRUE(log.summary.completed);
        const Convergence c = convergence(log, e0, 60.0);
        const std::string what =
            "e0 " + std::to_string(e0) + " heading error " + std::to_string(headingError);
        // Documented bound on a circle: 10 % of the offset + 1.5 m (the look-ahead bearing is
        // relative to a turning tangent, and the feed-forward changes with the offset).
        EXPECT_LE(c.overshoot, 0.1 * std::fabs(e0) + 1.5) << what;
        EXPECT_LT(c.settled, 0.1) << what;
        worstOvershoot = std::max(worstOvershoot, c.overshoot);
        worstSettled = std::max(worstSettled, c.settled);
      }
    }
    const std::string name = direction == LoiterDirection::kClockwise ? "cw" : "ccw";
    test::recordFigure("circle_" + name + "_max_overshoot_m", worstOvershoot);
    test::recordFigure("circle_" + name + "_max_error_after_60s_m", worstSettled);
  }
}

// Dubins airplane paths of the paper's vehicle (R 66.67 m, 8.6 deg) between pairs that give the
// low, medium and high altitude cases, and one path of several legs.
std::vector<FlightPath> dubinsPaths() {
  const DubinsAirplane airplane(DubinsAirplaneLimits{66.67, 8.6 * kDeg, 8.6 * kDeg});
  std::vector<FlightPath> paths;
  const DubinsState a{0.0, 0.0, kAltitude, 0.0};
  for (const DubinsState& b : {DubinsState{600.0, 300.0, kAltitude + 20.0, kPi / 2.0},
                               DubinsState{300.0, -200.0, kAltitude + 40.0, kPi},
                               DubinsState{150.0, 60.0, kAltitude + 150.0, -kPi / 2.0},
                               DubinsState{200.0, 100.0, kAltitude - 120.0, 0.5}}) {
    FlightPath path;
    path.append(airplane.solve(a, b).path);
    paths.push_back(path);
  }
  FlightPath legs;
  const std::vector<DubinsState> waypoints{a,
                                           {500.0, 0.0, kAltitude + 30.0, 0.0},
                                           {700.0, 400.0, kAltitude + 30.0, kPi},
                                           {200.0, 450.0, kAltitude - 40.0, -kPi / 2.0},
                                           {250.0, 0.0, kAltitude + 60.0, 0.0}};
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i)
    legs.append(airplane.solve(waypoints[i], waypoints[i + 1]).path);
  paths.push_back(legs);
  return paths;
}

TEST(FlightSimulation, FliesDubinsPathsAndTheGoalLoiterInStillAir) {
  const AircraftParameters aircraft;
  // A step of the path's slope (between legs, and onto the level loiter) leaves the first-order
  // climb-rate response behind by up to tau_h times the step without preview, about a third of
  // that with the default preview of one tau_h (FlightSimulationOptions). Documented bound: half
  // of tau_h times the step, + 0.5 m; the largest step is a descent at the limit followed by a
  // climb at the limit, the one onto the loiter a climb at the limit.
  const double tau = aircraft.climbRateTimeConstant;
  const double slopeJumpBound = 0.5 * tau * (aircraft.maxClimbRate(15.0) + aircraft.maxSinkRate(15.0)) + 0.5;
  const double levelOffBound = 0.5 * tau * aircraft.maxClimbRate(15.0) + 0.5;
  const std::vector<FlightPath> paths = dubinsPaths();
  double maxCross = 0.0, maxVertical = 0.0, maxVerticalOneLeg = 0.0, maxLoiterCross = 0.0,
         maxLoiterVertical = 0.0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const FlightPath& path = paths[i];
    const bool oneLeg = i + 1 < paths.size();  // one Dubins airplane path: one constant slope
    for (LoiterDirection direction : {LoiterDirection::kCounterClockwise, LoiterDirection::kClockwise}) {
      const Loiter goal = loiterAfter(path.endState(), 66.67, direction);
      FlightSimulationOptions options;
      options.goalLoiterTurns = 3.0;
      const FlightLog log = simulateFlight(path, goal, aircraft, WindParameters{}, options);
      const FlightSummary& s = log.summary;
      ASSERT_TRUE(s.completed);
      // The whole flight: the path at about the cruise speed, then three turns.
      const double expected = (path.length() + 3.0 * kTwoPi * goal.radius) / 15.0;
      EXPECT_NEAR(s.duration, expected, 0.02 * expected);
      EXPECT_LT(s.maxCrossTrackOnPath, 1.5) << i;
      EXPECT_LT(s.maxVerticalOnPath, oneLeg ? levelOffBound : slopeJumpBound) << i;
      EXPECT_LT(s.maxCrossTrackOnLoiter, 1.5) << i;
      EXPECT_LT(s.maxVerticalOnLoiter, oneLeg ? levelOffBound : slopeJumpBound) << i;
      EXPECT_EQ(s.bankSaturatedSamples, 0u);  // 19 deg for R 66.67 m at 15 m/s, below 35 deg
      maxCross = std::max(maxCross, s.maxCrossTrackOnPath);
      (oneLeg ? maxVerticalOneLeg : maxVertical) =
          std::max(oneLeg ? maxVerticalOneLeg : maxVertical, s.maxVerticalOnPath);
      maxLoiterCross = std::max(maxLoiterCross, s.maxCrossTrackOnLoiter);
      maxLoiterVertical = std::max(maxLoiterVertical, s.maxVerticalOnLoiter);
    }
  }
  test::recordFigure("dubins_still_air_max_cross_track_m", maxCross);
  test::recordFigure("dubins_still_air_max_vertical_one_leg_m", maxVerticalOneLeg);
  test::recordFigure("dubins_still_air_max_vertical_legs_m", maxVertical);
  test::recordFigure("dubins_goal_loiter_max_cross_track_m", maxLoiterCross);
  test::recordFigure("dubins_goal_loiter_max_vertical_m", maxLoiterVertical);
}

TEST(FlightSimulation, HoldsTheWindAwareCircleInSteadyWindFromEveryDirection) {
  // R_w = (V + W)^2 / (g tan(maxBank)): the turn radius the wind-aware limits plan with. On it the
  // feed-forward alone needs exactly maxBank at the tailwind point, so the feedback that corrects
  // the roll lag there is clipped: the circle is held (within a metre) but the bank saturates
  // near the tailwind point. With 5 % more radius (1.2 deg of bank left) it never saturates.
  const AircraftParameters aircraft;
  const double w = 8.0;
  const double limitRadius =
      (aircraft.airspeed + w) * (aircraft.airspeed + w) / (kGravity * std::tan(aircraft.maxBank));
  for (double factor : {1.0, 1.05, 1.5}) {
    const double radius = factor * limitRadius;
    double maxCross = 0.0, maxBank = 0.0;
    std::size_t saturated = 0, samples = 0;
    for (int i = 0; i < 8; ++i) {
      WindParameters wind;
      wind.horizontal = windBlowingTowards(w, i * kPi / 4.0);
      for (LoiterDirection direction : {LoiterDirection::kCounterClockwise, LoiterDirection::kClockwise}) {
        const Loiter loiter{0.0, 0.0, kAltitude, radius, direction};
        const FlightPath path(loiter.stateAt(0.3));
        FlightSimulationOptions options;
        options.goalLoiterTurns = 3.0;
        const FlightLog log = simulateFlight(path, loiter, aircraft, wind, options);
        ASSERT_TRUE(log.summary.completed);
        EXPECT_LT(log.summary.maxCrossTrackOnLoiter, 1.0) << i;
        if (factor > 1.0) {
          EXPECT_EQ(log.summary.bankSaturatedSamples, 0u) << factor << " " << i;
        }
        maxCross = std::max(maxCross, log.summary.maxCrossTrackOnLoiter);
        maxBank = std::max(maxBank, log.summary.maxAbsBank);
        saturated += log.summary.bankSaturatedSamples;
        samples += log.samples.size();
      }
    }
    const double share = static_cast<double>(saturated) / static_cast<double>(samples);
    if (factor == 1.0) {
      EXPECT_LT(share, 0.1);
    }
    const std::string name = "wind_8ms_circle_" + std::to_string(static_cast<int>(factor * 100.0)) + "pct_";
    test::recordFigure(name + "radius_m", radius);
    test::recordFigure(name + "max_cross_track_m", maxCross);
    test::recordFigure(name + "max_bank_deg", maxBank / kDeg);
    test::recordFigure(name + "bank_saturated_share", share);
  }
}

TEST(FlightSimulation, FliesPathsPlannedWithWindAwareLimitsInSteadyWindFromEveryDirection) {
  // Multi-leg Dubins paths planned for a wind bound W: turn radius f (V + W)^2 / (g tan(maxBank))
  // and climb/descent gradient maxClimbRate / (V + W) (the climb rate at the largest ground
  // speed), flown in W from 8 directions, both goal-loiter directions. At f = 1 the feed-forward
  // needs all of maxBank in the tailwind parts of the turns, and the feedback that corrects the
  // roll lag on the turns' entries is clipped: the errors grow several-fold. With f = 1.2 (bank
  // 30.3 deg instead of 35 deg for the tailwind turn) they stay within two metres.
  const AircraftParameters aircraft;
  const double v = aircraft.airspeed;
  for (double w : {0.0, 4.0, 8.0}) {
    for (double factor : {1.0, 1.2}) {
      const double radius = factor * (v + w) * (v + w) / (kGravity * std::tan(aircraft.maxBank));
      const double gradient = std::atan(aircraft.maxClimbRate(v) / (v + w));
      const DubinsAirplane airplane(DubinsAirplaneLimits{radius, gradient, gradient});
      const std::vector<DubinsState> waypoints{{0.0, 0.0, kAltitude, 0.0},
                                               {500.0, 0.0, kAltitude + 30.0, 0.0},
                                               {700.0, 400.0, kAltitude + 30.0, kPi},
                                               {200.0, 450.0, kAltitude - 40.0, -kPi / 2.0},
                                               {250.0, 0.0, kAltitude + 60.0, 0.0}};
      FlightPath path;
      for (std::size_t i = 0; i + 1 < waypoints.size(); ++i)
        path.append(airplane.solve(waypoints[i], waypoints[i + 1]).path);
      FlightSimulationOptions options;
      options.goalLoiterTurns = 2.0;
      options.tracker.forwardWindow = 50.0;  // the still-air radius, 33 m, needs a shorter window
      double maxCross = 0.0, maxVertical = 0.0;
      std::size_t saturated = 0, samples = 0;
      for (int i = 0; i < 8; ++i) {
        WindParameters wind;
        wind.horizontal = windBlowingTowards(w, i * kPi / 4.0);
        for (LoiterDirection direction : {LoiterDirection::kCounterClockwise, LoiterDirection::kClockwise}) {
          const Loiter goal = loiterAfter(path.endState(), radius, direction);
          const FlightLog log = simulateFlight(path, goal, aircraft, wind, options);
          ASSERT_TRUE(log.summary.completed);
          const FlightSummary& s = log.summary;
          maxCross = std::max({maxCross, s.maxCrossTrackOnPath, s.maxCrossTrackOnLoiter});
          maxVertical = std::max({maxVertical, s.maxVerticalOnPath, s.maxVerticalOnLoiter});
          saturated += s.bankSaturatedSamples;
          samples += log.samples.size();
        }
      }
      const double share = static_cast<double>(saturated) / static_cast<double>(samples);
      const std::string what = "W " + std::to_string(w) + " factor " + std::to_string(factor);
      if (factor == 1.0) {
        EXPECT_LT(maxCross, 10.0) << what;
      } else {
        EXPECT_LT(maxCross, 2.0) << what;
        EXPECT_LT(share, 0.03) << what;
      }
      EXPECT_LT(maxVertical, 2.75) << what;
      const std::string name = "wind_aware_W" + std::to_string(static_cast<int>(w)) + "_radius" +
                               std::to_string(static_cast<int>(factor * 100.0)) + "pct_";
      test::recordFigure(name + "max_cross_track_m", maxCross);
      test::recordFigure(name + "max_vertical_m", maxVertical);
      test::recordFigure(name + "bank_saturated_share", share);
    }
  }
}

TEST(FlightSimulation, WithAControlReserveTheTightestTurnAndSteepestClimbNeverSaturate) {
  // The wind-aware limits for 8 m/s with a 20 % control reserve, flown by the aircraft they were
  // derived for, in 8 m/s from 8 directions: the loiter at their radius, and a climbing turn at
  // their radius and steepest climb angle. Neither the bank nor the climb rate ever saturates.
  WindEnvelope envelope;
  envelope.maxWindSpeed = 8.0;
  envelope.controlReserve = 0.2;
  const WindAwareLimits derived = deriveWindAwareLimits(envelope);
  const double radius = derived.limits.turnRadius;
  const double gamma = derived.limits.maxClimbAngle;
  const DubinsPath::SegmentSpec climb{DubinsSegmentKind::kHelix, kTwoPi * radius / std::cos(gamma),
                                      1.0 / radius, gamma};
  FlightPath helix;
  helix.append(DubinsPath(DubinsState{0.0, 0.0, kAltitude, 0.0}, &climb, 1));
  const Loiter goal = loiterAfter(helix.endState(), radius, LoiterDirection::kCounterClockwise);
  double worstCross = 0.0, worstVertical = 0.0, largestBank = 0.0;
  for (int i = 0; i < 8; ++i) {
    WindParameters wind;
    wind.horizontal = windBlowingTowards(envelope.maxWindSpeed, i * kPi / 4.0);
    FlightSimulationOptions options;
    options.goalLoiterTurns = 2.0;
    const FlightLog log = simulateFlight(helix, goal, envelope.aircraft, wind, options);
    ASSERT_TRUE(log.summary.completed) << i;
    EXPECT_EQ(log.summary.bankSaturatedSamples, 0u) << "wind towards " << 45 * i << " deg";
    EXPECT_EQ(log.summary.climbSaturatedSamples, 0u) << "wind towards " << 45 * i << " deg";
    worstCross = std::max({worstCross, log.summary.maxCrossTrackOnPath, log.summary.maxCrossTrackOnLoiter});
    worstVertical = std::max({worstVertical, log.summary.maxVerticalOnPath, log.summary.maxVerticalOnLoiter});
    largestBank = std::max(largestBank, log.summary.maxAbsBank);
  }
  EXPECT_LT(largestBank, envelope.aircraft.maxBank);
  EXPECT_LT(worstCross, 2.0);
  EXPECT_LT(worstVertical, 2.0);
  test::recordFigure("reserve_20pct_max_cross_track_m", worstCross);
  test::recordFigure("reserve_20pct_max_vertical_m", worstVertical);
  test::recordFigure("reserve_20pct_max_bank_deg", largestBank / kDeg);
}

TEST(FlightSimulation, TheFeedForwardPreviewCutsTheLagAtSlopeSteps) {
  // Without preview (the reference exactly at p) the climb rate lags each slope step by tau_h.
  const FlightPath path = dubinsPaths().back();
  const Loiter goal = loiterAfter(path.endState(), 66.67, LoiterDirection::kCounterClockwise);
  FlightSimulationOptions plain;
  plain.curvaturePreview = 0.0;
  plain.slopePreview = 0.0;
  const FlightLog without = simulateFlight(path, goal, AircraftParameters{}, WindParameters{}, plain);
  const FlightLog with = simulateFlight(path, goal, AircraftParameters{}, WindParameters{});
  ASSERT_TRUE(without.summary.completed);
  ASSERT_TRUE(with.summary.completed);
  EXPECT_LT(with.summary.maxVerticalOnPath, 0.5 * without.summary.maxVerticalOnPath);
  EXPECT_LT(with.summary.maxCrossTrackOnPath, without.summary.maxCrossTrackOnPath);
  test::recordFigure("no_preview_max_vertical_m", without.summary.maxVerticalOnPath);
  test::recordFigure("no_preview_max_cross_track_m", without.summary.maxCrossTrackOnPath);
  test::recordFigure("preview_max_vertical_m", with.summary.maxVerticalOnPath);
  test::recordFigure("preview_max_cross_track_m", with.summary.maxCrossTrackOnPath);
}

TEST(FlightSimulation, TheGuidanceAtTenHertzWithTheCommandHeldFliesThePathToo) {
  const FlightPath path = dubinsPaths().back();
  const Loiter goal = loiterAfter(path.endState(), 66.67, LoiterDirection::kClockwise);
  FlightSimulationOptions options;
  options.stepsPerGuidanceUpdate = 5;  // 10 Hz at 50 Hz
  const FlightLog log = simulateFlight(path, goal, AircraftParameters{}, WindParameters{}, options);
  ASSERT_TRUE(log.summary.completed);
  EXPECT_LT(log.summary.maxCrossTrackOnPath, 1.5);
  EXPECT_LT(log.summary.maxVerticalOnPath, 3.0);
  // The command changes only at the guidance instants.
  for (std::size_t k = 1; k < log.samples.size(); ++k) {
    if (k % 5 != 0) {
      EXPECT_EQ(log.samples[k].bankCommand, log.samples[k - 1].bankCommand) << k;
    }
  }
  test::recordFigure("dubins_10hz_max_cross_track_m", log.summary.maxCrossTrackOnPath);
}

TEST(FlightSimulation, LogsEveryStepAndIsDeterministicPerSeed) {
  const FlightPath path = dubinsPaths().front();
  const Loiter goal = loiterAfter(path.endState(), 66.67, LoiterDirection::kCounterClockwise);
  WindParameters wind;
  wind.horizontal = windBlowingTowards(4.0, 1.0);
  wind.horizontalGusts.sigma = 1.0;
  wind.verticalGusts.sigma = 0.5;
  wind.seed = 7;
  FlightSimulationOptions options;
  options.goalLoiterTurns = 1.0;
  const FlightLog a = simulateFlight(path, goal, AircraftParameters{}, wind, options);
  const FlightLog b = simulateFlight(path, goal, AircraftParameters{}, wind, options);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_EQ(a.samples[k].time, static_cast<double>(k) * options.step);
    EXPECT_EQ(a.samples[k].position, b.samples[k].position) << k;
    EXPECT_EQ(a.samples[k].wind, b.samples[k].wind) << k;
    EXPECT_EQ(a.samples[k].bank, b.samples[k].bank) << k;
  }
  wind.seed = 8;
  const FlightLog c = simulateFlight(path, goal, AircraftParameters{}, wind, options);
  const std::size_t n = std::min(a.samples.size(), c.samples.size());
  ASSERT_GT(n, 100u);
  EXPECT_NE(a.samples[100].wind, c.samples[100].wind);
  EXPECT_NE(a.samples[n - 1].position, c.samples[n - 1].position);
  // Gusts are unknown to guidance, but the measured ground velocity carries their drift: the path
  // (turns of 19 deg of bank, well inside the limit) is held to a couple of metres. Without the
  // measurement the drift shows only through the position, and the error is several times larger.
  EXPECT_LT(a.summary.maxCrossTrackOnPath, 2.0);
  EXPECT_LT(a.summary.maxVerticalOnPath, 3.0);
  options.measuredGroundVelocity = false;
  wind.seed = 7;
  const FlightLog estimated = simulateFlight(path, goal, AircraftParameters{}, wind, options);
  EXPECT_LT(2.0 * a.summary.maxCrossTrackOnPath, estimated.summary.maxCrossTrackOnPath);
  test::recordFigure("gusts_1ms_wind_4ms_max_cross_track_m", a.summary.maxCrossTrackOnPath);
  test::recordFigure("gusts_1ms_wind_4ms_max_vertical_m", a.summary.maxVerticalOnPath);
  test::recordFigure("gusts_1ms_wind_4ms_estimated_velocity_max_cross_track_m",
                     estimated.summary.maxCrossTrackOnPath);
}

TEST(FlightSimulation, StartsInTrimOnThePathStartInSteadyWind) {
  // Default initial state: crabbed so the ground track runs along the path: no transient.
  const FlightPath path = straightPath(1500.0);
  const Loiter goal = loiterAfter(path.endState(), 80.0, LoiterDirection::kClockwise);
  WindParameters wind;
  wind.horizontal = Eigen::Vector2d(-3.0, 7.0);
  FlightSimulationOptions options;
  options.goalLoiterTurns = 0.0;
  const FlightLog log = simulateFlight(path, goal, AircraftParameters{}, wind, options);
  ASSERT_TRUE(log.summary.completed);
  EXPECT_NEAR(log.samples.front().heading, -std::asin(7.0 / 15.0), 1e-12);
  // Until the curvature blend into the goal loiter begins (10 m before the end, and the preview
  // before that) nothing moves off the line.
  for (const FlightSample& sample : log.samples) {
    if (sample.arcLength < 1480.0) {
      ASSERT_LT(std::fabs(sample.crossTrackError), 1e-6) << sample.time;
    }
  }
  EXPECT_NEAR(log.summary.duration, 1500.0 / (15.0 * std::cos(std::asin(7.0 / 15.0)) - 3.0), 0.05);
}

TEST(FlightSimulation, StopsAtTheLongestFlightTimeAndSaysItDidNotComplete) {
  const FlightPath path = straightPath(1500.0);
  const Loiter goal = loiterAfter(path.endState(), 80.0, LoiterDirection::kClockwise);
  FlightSimulationOptions options;
  options.maxDuration = 10.0;
  const FlightLog log = simulateFlight(path, goal, AircraftParameters{}, WindParameters{}, options);
  EXPECT_FALSE(log.summary.completed);
  EXPECT_NEAR(log.summary.duration, 10.0, 1e-9);
  EXPECT_EQ(log.samples.size(), 501u);                       // 0, 0.02, ..., 10 s
  EXPECT_EQ(log.summary.pathEndTime, log.summary.duration);  // the path's end was never reached
  EXPECT_NEAR(log.samples.back().arcLength, 150.0, 1e-6);    // 10 s at 15 m/s
}

TEST(FlightSimulation, RefusesBadInput) {
  const FlightPath path = straightPath(500.0);
  const Loiter goal = loiterAfter(path.endState(), 80.0, LoiterDirection::kClockwise);
  WindParameters storm;
  storm.horizontal = Eigen::Vector2d(0.0, 15.0);
  EXPECT_THROW(simulateFlight(path, goal, AircraftParameters{}, storm), InvalidArgumentError);
  FlightSimulationOptions options;
  options.step = 0.0;
  EXPECT_THROW(simulateFlight(path, goal, AircraftParameters{}, WindParameters{}, options),
               InvalidArgumentError);
  options = FlightSimulationOptions{};
  options.stepsPerGuidanceUpdate = 0;
  EXPECT_THROW(simulateFlight(path, goal, AircraftParameters{}, WindParameters{}, options),
               InvalidArgumentError);
  options = FlightSimulationOptions{};
  options.slopePreview = -0.5;
  EXPECT_THROW(simulateFlight(path, goal, AircraftParameters{}, WindParameters{}, options),
               InvalidArgumentError);
  options = FlightSimulationOptions{};
  options.goalLoiterTurns = -1.0;
  EXPECT_THROW(simulateFlight(path, goal, AircraftParameters{}, WindParameters{}, options),
               InvalidArgumentError);
  const Loiter elsewhere{0.0, 0.0, kAltitude, 80.0, LoiterDirection::kClockwise};
  EXPECT_THROW(simulateFlight(path, elsewhere, AircraftParameters{}, WindParameters{}), InvalidArgumentError);
  options = FlightSimulationOptions{};
  AircraftState banked = stateAt(0.0, 0.0, 0.0);
  banked.bank = 1.2;  // beyond the 35 deg limit
  options.initialState = banked;
  EXPECT_THROW(simulateFlight(path, goal, AircraftParameters{}, WindParameters{}, options),
               InvalidArgumentError);
}

}  // namespace
}  // namespace stp
