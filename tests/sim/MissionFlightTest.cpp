// The waypoint follower: the exported mission's chords flown by NPFG with turn anticipation.
#include "stp/sim/MissionFlight.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/safety/MissionWaypoints.hpp"
#include "stp/sim/FlightBandAudit.hpp"
#include "support/Figures.hpp"

namespace stp {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kAltitude = 100.0;

// R_turn of the default aircraft in still air at its cruise airspeed: 32.77 m.
double stillAirTurnRadius() {
  const AircraftParameters aircraft;
  return aircraft.airspeed * aircraft.airspeed / (kGravity * std::tan(aircraft.maxBank));
}

// The loiter a leg ending at `end` along `heading` joins tangentially, turning `direction`.
Loiter loiterAfter(const Eigen::Vector3d& end, double heading, double radius, LoiterDirection direction) {
  const double side = direction == LoiterDirection::kCounterClockwise ? 1.0 : -1.0;
  return {end.x() - side * radius * std::sin(heading), end.y() + side * radius * std::cos(heading), end.z(),
          radius, direction};
}

// Two legs of `legLength` m, level, turning by `courseChange` [rad, + left] at waypoint 1.
WaypointMission corner(double courseChange, double legLength = 600.0) {
  WaypointMission m;
  const Eigen::Vector3d w1(legLength, 0.0, kAltitude);
  const Eigen::Vector3d w2 =
      w1 + legLength * Eigen::Vector3d(std::cos(courseChange), std::sin(courseChange), 0.0);
  m.waypoints = {Eigen::Vector3d(0.0, 0.0, kAltitude), w1, w2};
  m.goal = loiterAfter(w2, courseChange, 80.0, LoiterDirection::kCounterClockwise);
  return m;
}

// How the track flew round waypoint 1 of corner(): the cut, where it crosses the bisector of the
// corner, measured inwards from the waypoint; the crossing, how far it passed outside the
// outgoing leg.
struct CornerFigures {
  double cut = std::numeric_limits<double>::quiet_NaN();
  double crossing = 0.0;
};

CornerFigures cornerFigures(const WaypointMission& m, const MissionFlightLog& log) {
  const Eigen::Vector2d w1 = m.waypoints[1].head<2>();
  const Eigen::Vector2d in = (w1 - m.waypoints[0].head<2>()).normalized();
  const Eigen::Vector2d out = (m.waypoints[2].head<2>() - w1).normalized();
  const Eigen::Vector2d along = (in + out).normalized();   // normal of the bisector
  const Eigen::Vector2d inward = (out - in).normalized();  // along the bisector, into the turn
  const double left = in.x() * out.y() - in.y() * out.x() > 0.0 ? 1.0 : -1.0;
  CornerFigures f;
  const std::vector<FlightSample>& s = log.flight.samples;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const Eigen::Vector2d p0 = s[k - 1].position.head<2>() - w1;
    const Eigen::Vector2d p1 = s[k].position.head<2>() - w1;
    const double f0 = p0.dot(along), f1 = p1.dot(along);
    if (std::isnan(f.cut) && f0 < 0.0 && f1 >= 0.0) f.cut = (p0 + (-f0 / (f1 - f0)) * (p1 - p0)).dot(inward);
    if (log.legs[k] == 1) f.crossing = std::max(f.crossing, -left * s[k].crossTrackError);
  }
  return f;
}

TEST(WaypointFollower, ClosedFormsOfTheTurnGeometry) {
  const double r = 40.0;
  EXPECT_DOUBLE_EQ(turnAnticipationDistance(0.0, r), 0.0);
  EXPECT_NEAR(turnAnticipationDistance(kPi / 2.0, r), r, 1e-12);
  EXPECT_NEAR(turnCornerCut(kPi / 2.0, r), r * (std::sqrt(2.0) - 1.0), 1e-12);
  EXPECT_NEAR(turnCornerCut(2.0 * kPi / 3.0, r), r, 1e-12);  // 1 / cos(60 deg) - 1 = 1
  // The bound: the cut plus v sin(dchi) (tau_phi + c(0.8) P / 2 pi), c(0.8) = exp(-0.8 atan(0.75) / 0.6).
  const AircraftParameters aircraft;
  const double c = std::exp(-0.8 * std::atan(0.75) / 0.6);
  EXPECT_NEAR(c, 0.424, 1e-3);
  const double expected =
      turnCornerCut(kPi / 3.0, stillAirTurnRadius()) + 15.0 * std::sin(kPi / 3.0) * (0.5 + c * 7.0 / kTwoPi);
  EXPECT_NEAR(waypointFollowerErrorBound(kPi / 3.0, 15.0, aircraft), expected, 1e-12);
  EXPECT_DOUBLE_EQ(waypointFollowerErrorBound(0.0, 15.0, aircraft), 0.0);
  EXPECT_THROW(turnAnticipationDistance(kPi, r), InvalidArgumentError);
  EXPECT_THROW(turnCornerCut(-0.1, r), InvalidArgumentError);
  EXPECT_THROW(turnCornerCut(0.5, std::nan("")), InvalidArgumentError);
  EXPECT_THROW(waypointFollowerErrorBound(0.5, 0.0, aircraft), InvalidArgumentError);
}

TEST(WaypointFollower, FliesAStraightClimbingChordOnItsLineAndThenTheGoalLoiter) {
  WaypointMission m;
  m.waypoints = {Eigen::Vector3d(100.0, 200.0, kAltitude), Eigen::Vector3d(700.0, 500.0, kAltitude + 40.0)};
  const double heading = std::atan2(300.0, 600.0);
  m.goal = loiterAfter(m.waypoints[1], heading, 66.67, LoiterDirection::kClockwise);
  MissionFlightOptions options;
  options.goalLoiterTurns = 1.0;
  const MissionFlightLog log = simulateMission(m, AircraftParameters{}, WindParameters{}, options);
  const FlightSummary& s = log.flight.summary;
  ASSERT_TRUE(s.completed);
  // Started in trim on the chord: it stays on the line to rounding, on the linear altitude
  // profile within the climb-rate loop's rounding.
  EXPECT_LT(s.maxCrossTrackOnPath, 1e-6);
  EXPECT_LT(s.maxVerticalOnPath, 1e-6);
  // The chord's 3D length at the airspeed (the climb is air-relative, so the horizontal speed
  // is the airspeed's horizontal part).
  const double chord = (m.waypoints[1] - m.waypoints[0]).norm();
  EXPECT_NEAR(s.pathEndTime, chord / 15.0, 0.021);
  // One switch, onto the loiter: the loiter is tangent to the chord, so no anticipation, and the
  // switch comes on passing the waypoint, within one step.
  ASSERT_EQ(log.switches.size(), 1u);
  EXPECT_EQ(log.switches[0].fromLeg, 0u);
  EXPECT_LT(log.switches[0].courseChange, 1e-9);
  EXPECT_LE(log.switches[0].distanceToGo, 0.0);
  EXPECT_GT(log.switches[0].distanceToGo, -15.0 * options.step);
  EXPECT_TRUE(log.flight.samples.back().onGoalLoiter);
  EXPECT_EQ(log.legs.back(), 1u);
  EXPECT_LT(s.maxCrossTrackOnLoiter, 1.5);
  // The level loiter after a climb: the climb rate's first-order lag, tau_h times the climb rate.
  EXPECT_LT(s.maxVerticalOnLoiter, 1.0 * AircraftParameters{}.maxClimbRate(15.0));
}

TEST(WaypointFollower, CutsASingleCornerByTheClosedFormWithinTheRollLag) {
  const AircraftParameters aircraft;
  const double radius = stillAirTurnRadius();
  const double v = aircraft.airspeed;
  double worstLagShare = 0.0, worstCrossingShare = 0.0;
  for (double degrees : {10.0, 20.0, 45.0, 60.0, 90.0, 120.0}) {
    for (double side : {1.0, -1.0}) {
      const double dchi = degrees * kDeg;
      const WaypointMission m = corner(side * dchi);
      MissionFlightOptions options;
      options.goalLoiterTurns = 0.0;
      const MissionFlightLog log = simulateMission(m, aircraft, WindParameters{}, options);
      ASSERT_TRUE(log.flight.summary.completed);
      const std::string what = std::to_string(degrees) + " deg, side " + std::to_string(side);
      // The switch: at the anticipation distance R_turn tan(dchi / 2), within a step.
      ASSERT_EQ(log.switches.size(), 2u) << what;
      const LegSwitch& turn = log.switches[0];
      EXPECT_NEAR(turn.courseChange, dchi, 1e-9) << what;
      EXPECT_NEAR(turn.anticipation, turnAnticipationDistance(dchi, radius), 1e-6) << what;
      EXPECT_LE(turn.distanceToGo, turn.anticipation) << what;
      EXPECT_GT(turn.distanceToGo, turn.anticipation - v * options.step) << what;
      // The cut: the closed form less at most the roll lag's v tau_phi sin(dchi / 2).
      const CornerFigures f = cornerFigures(m, log);
      const double bound = turnCornerCut(dchi, radius);
      const double lag = v * aircraft.rollTimeConstant * std::sin(0.5 * dchi);
      ASSERT_FALSE(std::isnan(f.cut)) << what;
      EXPECT_LE(f.cut, bound) << what;
      EXPECT_GE(f.cut, bound - lag) << what;
      // The crossing of the outgoing leg: within the bound's second term.
      const double crossingBound = waypointFollowerErrorBound(dchi, v, aircraft) - bound;
      EXPECT_LE(f.crossing, crossingBound) << what;
      worstLagShare = std::max(worstLagShare, (bound - f.cut) / lag);
      worstCrossingShare = std::max(worstCrossingShare, f.crossing / crossingBound);
    }
  }
  test::recordFigure("corner_cut_shortfall_over_roll_lag_max", worstLagShare);
  test::recordFigure("corner_crossing_over_bound_max", worstCrossingShare);
}

TEST(WaypointFollower, WithoutAnticipationPassesTheWaypointAndAnAcceptanceRadiusSwitchesOnIt) {
  const double dchi = 60.0 * kDeg;
  const WaypointMission m = corner(dchi);
  MissionFlightOptions options;
  options.goalLoiterTurns = 0.0;
  options.switching.turnAnticipation = false;
  const MissionFlightLog late = simulateMission(m, AircraftParameters{}, WindParameters{}, options);
  ASSERT_EQ(late.switches.size(), 2u);
  EXPECT_LE(late.switches[0].distanceToGo, 0.0);
  EXPECT_GT(late.switches[0].distanceToGo, -15.0 * options.step);
  EXPECT_DOUBLE_EQ(late.switches[0].anticipation, 0.0);
  // Turning only at the waypoint, the track flies through it (no cut) and swings further out
  // than with anticipation.
  const CornerFigures lateFigures = cornerFigures(m, late);
  EXPECT_LT(std::fabs(lateFigures.cut), 1e-6);
  options.switching.turnAnticipation = true;
  const CornerFigures anticipated =
      cornerFigures(m, simulateMission(m, AircraftParameters{}, WindParameters{}, options));
  EXPECT_GT(lateFigures.crossing, 2.0 * anticipated.crossing);

  options.switching.acceptanceRadius = 50.0;  // beyond the anticipation distance, 18.9 m
  const MissionFlightLog early = simulateMission(m, AircraftParameters{}, WindParameters{}, options);
  ASSERT_EQ(early.switches.size(), 2u);
  const Eigen::Vector3d& at = early.switches[0].position;
  EXPECT_LE((at - m.waypoints[1]).head<2>().norm(), 50.0);
  EXPECT_GT((at - m.waypoints[1]).head<2>().norm(), 50.0 - 15.0 * options.step);
  EXPECT_GT(cornerFigures(m, early).cut, turnCornerCut(dchi, stillAirTurnRadius()));
}

// Dubins airplane paths of the paper's vehicle (R 66.67 m, 8.6 deg) over flat ground at 500 m
// (band 550 .. 620 m with the default 50 / 120 m clearances), between 565 and 605 m.
struct FlatWorld {
  GridGeometry geometry{-1000.0, 2000.0, 10.0, 300, 300};
  ElevationGrid dem = makeTerrain(geometry, FlatTerrain{500.0});
  SafetyMap map{dem, SurfaceParameters{}};
};

std::vector<FlightPath> plannedPaths() {
  const DubinsAirplane airplane(DubinsAirplaneLimits{66.67, 8.6 * kDeg, 8.6 * kDeg});
  const double a = 575.0;
  std::vector<FlightPath> paths;
  const DubinsState start{0.0, 0.0, a, 0.0};
  for (const DubinsState& b :
       {DubinsState{600.0, 300.0, a + 20.0, kPi / 2.0}, DubinsState{300.0, -200.0, a + 30.0, kPi}}) {
    FlightPath path;
    path.append(airplane.solve(start, b).path);
    paths.push_back(path);
  }
  const std::vector<DubinsState> states{start,
                                        {500.0, 0.0, a + 20.0, 0.0},
                                        {700.0, 400.0, a + 20.0, kPi},
                                        {200.0, 450.0, a - 10.0, -kPi / 2.0},
                                        {250.0, 0.0, a + 30.0, 0.0}};
  FlightPath legs;
  for (std::size_t i = 0; i + 1 < states.size(); ++i)
    legs.append(airplane.solve(states[i], states[i + 1]).path);
  paths.push_back(legs);
  return paths;
}

TEST(WaypointFollower, FliesTheBandSafeWaypointsOfPathsWithinTheToleranceAndTheBoundInsideTheBand) {
  const FlatWorld world;
  const AircraftParameters aircraft;
  double worstShare = 0.0, worstDistance = 0.0, worstVertical = 0.0;
  for (double tolerance : {0.5, 2.0, 5.0}) {
    for (const FlightPath& path : plannedPaths()) {
      for (LoiterDirection direction : {LoiterDirection::kCounterClockwise, LoiterDirection::kClockwise}) {
        const DubinsState end = path.endState();
        const Loiter goal = loiterAfter(Eigen::Vector3d(end.x, end.y, end.z), end.heading, 66.67, direction);
        const MissionWaypoints waypoints = bandSafeWaypoints(path, world.map, tolerance);
        const WaypointMission mission = WaypointMission::fromSamples(waypoints.waypoints, goal);
        MissionFlightOptions options;
        options.goalLoiterTurns = 1.0;
        const MissionFlightLog log = simulateMission(mission, aircraft, WindParameters{}, options);
        const std::string what = "tolerance " + std::to_string(tolerance) + " length " +
                                 std::to_string(path.length()) + " " + toString(direction);
        ASSERT_TRUE(log.flight.summary.completed) << what;
        // Every leg in order, one switch each, the last onto the goal loiter, which ends the flight.
        ASSERT_EQ(log.switches.size(), mission.waypoints.size() - 1) << what;
        for (std::size_t i = 0; i < log.switches.size(); ++i) EXPECT_EQ(log.switches[i].fromLeg, i) << what;
        for (std::size_t k = 1; k < log.legs.size(); ++k)
          EXPECT_LE(log.legs[k] - log.legs[k - 1], 1u) << what;
        EXPECT_EQ(log.legs.back(), mission.waypoints.size() - 1) << what;
        EXPECT_TRUE(log.flight.samples.back().onGoalLoiter) << what;
        // The documented bound: the tolerance plus the largest E of the mission's waypoints.
        double largestE = 0.0;
        for (const LegSwitch& s : log.switches)
          largestE =
              std::max(largestE, waypointFollowerErrorBound(s.courseChange, aircraft.airspeed, aircraft));
        const double bound = tolerance + largestE;
        const std::vector<double> distance = horizontalDistanceToPath(path, goal, log.flight.samples);
        double largest = 0.0;
        for (std::size_t k = 0; k < distance.size(); ++k)
          if (!log.flight.samples[k].onGoalLoiter) largest = std::max(largest, distance[k]);
        EXPECT_LE(largest, bound) << what;
        worstShare = std::max(worstShare, largest / bound);
        worstDistance = std::max(worstDistance, largest);
        worstVertical = std::max(worstVertical, log.flight.summary.maxVerticalOnPath);
        // Inside the band all the way and on the loiter.
        const FlightBandReport band = auditFlightInBand(world.map, log.flight.samples);
        EXPECT_TRUE(band.stayedInBand()) << what;
      }
    }
  }
  test::recordFigure("planned_paths_max_distance_to_path_m", worstDistance);
  test::recordFigure("planned_paths_distance_over_bound_max", worstShare);
  test::recordFigure("planned_paths_max_vertical_error_to_chord_m", worstVertical);
}

TEST(WaypointFollower, IsDeterministicInGustsPerSeed) {
  const WaypointMission m = corner(40.0 * kDeg, 300.0);
  const WindParameters wind = steadyWindWithGusts(windBlowingTowards(5.0, 1.0), 1.0, 11);
  MissionFlightOptions options;
  options.goalLoiterTurns = 0.5;
  const MissionFlightLog a = simulateMission(m, AircraftParameters{}, wind, options);
  const MissionFlightLog b = simulateMission(m, AircraftParameters{}, wind, options);
  ASSERT_TRUE(a.flight.summary.completed);
  ASSERT_EQ(a.flight.samples.size(), b.flight.samples.size());
  for (std::size_t k = 0; k < a.flight.samples.size(); ++k) {
    ASSERT_EQ(a.flight.samples[k].position, b.flight.samples[k].position) << k;
    ASSERT_EQ(a.flight.samples[k].bank, b.flight.samples[k].bank) << k;
  }
  EXPECT_EQ(a.legs, b.legs);
  const MissionFlightLog c = simulateMission(
      m, AircraftParameters{}, steadyWindWithGusts(windBlowingTowards(5.0, 1.0), 1.0, 12), options);
  EXPECT_NE(a.flight.samples.back().position, c.flight.samples.back().position);
}

TEST(WaypointFollower, RefusesBadMissionsAndOptions) {
  const AircraftParameters aircraft;
  const WindParameters still;
  auto refuses = [&](const WaypointMission& m, const std::string& words, const MissionFlightOptions& o = {}) {
    try {
      (void)simulateMission(m, aircraft, still, o);
      ADD_FAILURE() << "accepted; expected: " << words;
    } catch (const InvalidArgumentError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  WaypointMission m = corner(0.5);
  WaypointMission empty = m;
  empty.waypoints.clear();
  refuses(empty, "at least two waypoints, got 0");
  WaypointMission one = m;
  one.waypoints.resize(1);
  refuses(one, "at least two waypoints, got 1");
  WaypointMission repeated = m;
  repeated.waypoints.insert(repeated.waypoints.begin() + 1, repeated.waypoints[1]);
  refuses(repeated, "waypoint 2 repeats waypoint 1");
  WaypointMission nan = m;
  nan.waypoints[2].y() = std::nan("");
  refuses(nan, "waypoint 2 has a coordinate that is not finite");
  WaypointMission badLoiter = m;
  badLoiter.goal.radius = 0.0;
  refuses(badLoiter, "radius");
  WaypointMission tightLoiter = m;
  tightLoiter.goal.radius = 20.0;  // the tracker's 110 m window holds more than pi * 20 m
  EXPECT_THROW((void)simulateMission(tightLoiter, aircraft, still), InvalidArgumentError);
  MissionFlightOptions o;
  o.switching.acceptanceRadius = -1.0;
  refuses(m, "acceptance radius", o);
  o = {};
  o.switching.maxAnticipationShare = 1.5;
  refuses(m, "maxAnticipationShare", o);
  o = {};
  o.step = 0.0;
  refuses(m, "step", o);
  o = {};
  o.goalLoiterTurns = std::nan("");
  refuses(m, "goalLoiterTurns", o);
  EXPECT_THROW((void)simulateMission(m, aircraft, steadyWindWithGusts(windBlowingTowards(15.0, 0.0), 0.0, 1)),
               InvalidArgumentError);
}

}  // namespace
}  // namespace stp
