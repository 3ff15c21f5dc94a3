#include <gtest/gtest.h>

#include <cmath>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/safety/LoiterPlacement.hpp"
#include "stp/safety/PathAudit.hpp"

namespace stp {
namespace {

const DubinsAirplaneLimits kLimits{66.67, 0.15, 0.15};

/// Flat ground at 1000 m: the band is 1050 .. 1120 m everywhere away from the edge.
const SafetyMap& flatMap() {
  static const ElevationGrid dem =
      makeTerrain(GridGeometry(0.0, 3000.0, 10.0, 300, 300), FlatTerrain{1000.0});
  static const SafetyMap map(dem, SurfaceParameters{});
  return map;
}

Loiter loiterAt(double x, double y, LoiterDirection direction) {
  return placeLoiter(flatMap(), x, y, direction);
}

FlightPath connect(const Loiter& start, double startAngle, const Loiter& goal, double goalAngle) {
  FlightPath path;
  path.append(DubinsAirplane(kLimits).solve(start.stateAt(startAngle), goal.stateAt(goalAngle)).path);
  return path;
}

TEST(PathAudit, LevelPathBetweenTwoLoitersOverFlatGroundPasses) {
  const Loiter start = loiterAt(800.0, 800.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = loiterAt(2100.0, 1900.0, LoiterDirection::kClockwise);
  const AuditReport report = auditFlightPath(connect(start, 0.3, goal, 2.0), start, goal, flatMap(), kLimits);
  EXPECT_TRUE(report.passed) << (report.violations.empty() ? "" : report.violations.front());
  // Level at the loiter altitude (1085 m) over D- = 1050 m and D+ = 1120 m, less the conservative
  // terrain margin of the default layers; the same margin is what the map itself reports.
  const double lower = flatMap().minSurface(1500.0, 1500.0);
  const double upper = flatMap().maxSurface(1500.0, 1500.0);
  EXPECT_NEAR(report.minLowerMargin, start.altitude - lower, 1e-3);
  EXPECT_NEAR(report.minUpperMargin, upper - start.altitude, 1e-3);
  EXPECT_GT(report.minLowerMargin, 34.0);
  EXPECT_GT(report.minUpperMargin, 34.0);
  EXPECT_GT(report.samples, 1000u);
}

TEST(PathAudit, PathThatEndsOffTheGoalCircleFails) {
  const Loiter start = loiterAt(800.0, 800.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = loiterAt(2100.0, 1900.0, LoiterDirection::kCounterClockwise);
  FlightPath path;
  path.append(DubinsAirplane(kLimits).solve(start.stateAt(0.0), {2000.0, 1900.0, goal.altitude, 0.0}).path);
  const AuditReport report = auditFlightPath(path, start, goal, flatMap(), kLimits);
  EXPECT_FALSE(report.passed);
}

TEST(PathAudit, WrongLoiterDirectionFails) {
  const Loiter start = loiterAt(800.0, 800.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = loiterAt(2100.0, 1900.0, LoiterDirection::kCounterClockwise);
  Loiter reversed = goal;
  reversed.direction = LoiterDirection::kClockwise;
  const AuditReport report =
      auditFlightPath(connect(start, 0.0, goal, 1.0), start, reversed, flatMap(), kLimits);
  EXPECT_FALSE(report.passed);
}

TEST(PathAudit, ClimbAboveTheCeilingFails) {
  const Loiter start = loiterAt(800.0, 800.0, LoiterDirection::kCounterClockwise);
  Loiter high = loiterAt(2100.0, 1900.0, LoiterDirection::kCounterClockwise);
  high.altitude += 60.0;  // 1145 m: above D+ = 1120 m
  const AuditReport report = auditFlightPath(connect(start, 0.0, high, 1.0), start, high, flatMap(), kLimits);
  EXPECT_FALSE(report.passed);
  ASSERT_FALSE(report.violations.empty());
  EXPECT_NE(report.violations.front().find("above D+"), std::string::npos) << report.violations.front();
}

TEST(PathAudit, TurnTighterThanTheLimitFails) {
  const Loiter start = loiterAt(800.0, 800.0, LoiterDirection::kCounterClockwise);
  const Loiter tight{start.centreX, start.centreY, start.altitude, 40.0, LoiterDirection::kCounterClockwise};
  FlightPath path;
  path.append(tight.orbitFrom(0.0));
  const AuditReport report = auditFlightPath(path, tight, tight, flatMap(), kLimits);
  EXPECT_FALSE(report.passed);
  EXPECT_NE(report.violations.front().find("curvature"), std::string::npos) << report.violations.front();
}

TEST(PathAudit, SteeperThanTheClimbLimitFails) {
  const Loiter start = loiterAt(800.0, 800.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = loiterAt(2100.0, 1900.0, LoiterDirection::kCounterClockwise);
  const FlightPath path = connect(start, 0.0, goal, 1.0);
  DubinsAirplaneLimits stricter = kLimits;
  stricter.maxClimbAngle = 1e-6;
  stricter.maxDescentAngle = 1e-6;
  Loiter lower = goal;
  lower.altitude -= 20.0;
  FlightPath descending;
  descending.append(DubinsAirplane(kLimits).solve(start.stateAt(0.0), lower.stateAt(1.0)).path);
  EXPECT_FALSE(auditFlightPath(descending, start, lower, flatMap(), stricter).passed);
  EXPECT_TRUE(auditFlightPath(path, start, goal, flatMap(), stricter).passed);  // level: fine
}

TEST(PathAudit, LoiterOverTheMapEdgeFails) {
  const Loiter start = loiterAt(800.0, 800.0, LoiterDirection::kCounterClockwise);
  const Loiter edge{30.0, 1500.0, 1085.0, 66.67, LoiterDirection::kCounterClockwise};
  const FlightPath path = connect(start, 0.0, edge, 0.0);
  EXPECT_FALSE(auditFlightPath(path, start, edge, flatMap(), kLimits).passed);
  EXPECT_THROW((void)auditFlightPath(path, start, edge, flatMap(), kLimits, 0.0), InvalidArgumentError);
}

}  // namespace
}  // namespace stp
