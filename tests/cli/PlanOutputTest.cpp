// `stp plan --out DIR` run as a user runs it, its files read back through the library: path.json
// is the path the planner returns for the same query, bit for bit, and agrees with the other files.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "RunStp.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/GeodeticTransform.hpp"
#include "stp/io/PathFile.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "stp/safety/MissionWaypoints.hpp"
#include "stp/sim/FlightBandAudit.hpp"
#include "stp/sim/MissionFlight.hpp"
#include "support/ExactPaths.hpp"
#include "support/Figures.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

const std::string kDemo = std::string(STP_TEST_DATA_DIR) + "/demo_alpine.tif";
// Valid centres on the demo terrain; with an iteration budget the plan is repeatable.
constexpr double kStartX = 2600855.0;
constexpr double kStartY = 1198315.0;
constexpr double kGoalX = 2603335.0;
constexpr double kGoalY = 1195145.0;
constexpr std::uint64_t kSeed = 3;
constexpr std::size_t kIterations = 300;

/// Runs `stp plan` on the demo with --out `dir` and returns its exit status; its output goes to
/// dir/../<name of dir>.log.
int runPlan(const std::filesystem::path& dir) {
  std::ostringstream command;
  command.precision(17);
  command << "plan '" << kDemo << "' --start " << kStartX << "," << kStartY << ",ccw --goal " << kGoalX << ","
          << kGoalY << " --seed " << kSeed << " --iterations " << kIterations << " --budget 60 --out '"
          << dir.string() << "'";
  return test::runStp(command.str(), dir.string() + ".log");
}

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(PlanOutput, PathJsonIsThePlannedPathBitForBitAndAgreesWithTheOtherFiles) {
  const std::filesystem::path dir = test::scratchDir("plan_output") / "out";
  ASSERT_EQ(runPlan(dir), 0) << readText(dir.string() + ".log");
  const PlannedPathRecord record = readPathFile((dir / "path.json").string());

  // The same query planned in this process.
  const ElevationGrid dem = readElevationGrid(kDemo);
  const auto map = std::make_shared<const SafetyMap>(dem, SurfaceParameters{});
  const SafePlanner planner(map, DubinsAirplaneLimits{}, PlannerOptions{PlannerKind::kRrtStar, kSeed});
  const Loiter start = planner.makeLoiter(kStartX, kStartY, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(kGoalX, kGoalY, LoiterDirection::kCounterClockwise);
  PlanBudget budget;
  budget.seconds = 60.0;
  budget.maxIterations = kIterations;
  const PlanResult result = planner.plan(start, goal, budget);
  ASSERT_TRUE(result.solved());
  test::expectSamePath(record.path, result.path);
  test::expectSameBits(record.start.altitude, start.altitude, "start altitude");
  test::expectSameBits(record.goal.centreX, result.goal.centreX, "goal centre x");
  test::expectSameBits(record.goal.altitude, result.goal.altitude, "goal altitude");
  EXPECT_EQ(record.goal.direction, result.goal.direction);
  test::expectSameBits(record.limits.turnRadius, DubinsAirplaneLimits{}.turnRadius, "turn radius");
  test::expectSameBits(record.limits.maxClimbAngle, DubinsAirplaneLimits{}.maxClimbAngle, "climb angle");
  test::expectSameBits(record.band.minClearance, SurfaceParameters{}.minClearance, "min clearance");
  EXPECT_EQ(record.band.loiterTest, SurfaceParameters{}.loiterTest);
  EXPECT_EQ(record.dem.file, kDemo);
  EXPECT_TRUE(record.dem.sameGrid(dem.geometry()));
  EXPECT_EQ(record.dem.crsName, "CH1903+ / LV95");

  // summary.json: the same length (bit for bit) and loiters.
  const auto summary = nlohmann::json::parse(readText(dir / "summary.json"));
  test::expectSameBits(summary.at("length_m").get<double>(), record.path.length(), "summary length");
  test::expectSameBits(summary.at("goal").at("x").get<double>(), record.goal.centreX, "summary goal x");
  test::expectSameBits(summary.at("start").at("altitude").get<double>(), record.start.altitude,
                       "summary start altitude");
  const auto files = summary.at("files").get<std::vector<std::string>>();
  EXPECT_EQ(files.front(), "path.json");

  // path.csv: every row is the state path.json gives at its arc length. Both s and the position are
  // rounded to 4 decimals, and the position moves at most 1 m per metre of s: 1e-4 m in all.
  constexpr double kCsvTolerance = 1.01e-4;
  std::istringstream csv(readText(dir / "path.csv"));
  std::string line;
  std::getline(csv, line);
  std::size_t rows = 0;
  double lastS = -1.0;
  while (std::getline(csv, line)) {
    double v[5];
    char comma = 0;
    std::istringstream row(line);
    for (double& x : v) row >> x >> comma;
    const DubinsState state = record.path.stateAt(std::min(v[0], record.path.length()));
    ASSERT_NEAR(v[1], state.x, kCsvTolerance) << line;
    ASSERT_NEAR(v[2], state.y, kCsvTolerance) << line;
    ASSERT_NEAR(v[3], state.z, kCsvTolerance) << line;
    lastS = v[0];
    ++rows;
  }
  EXPECT_GT(rows, 100u);
  EXPECT_NEAR(lastS, record.path.length(), kCsvTolerance);
}

TEST(PlanOutput, TheSamePlanWritesTheSamePathJsonBytes) {
  const std::filesystem::path dir = test::scratchDir("plan_output_twice");
  ASSERT_EQ(runPlan(dir / "a"), 0) << readText(dir / "a.log");
  ASSERT_EQ(runPlan(dir / "b"), 0) << readText(dir / "b.log");
  const std::string a = readText(dir / "a" / "path.json");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, readText(dir / "b" / "path.json"));
}

TEST(PlanOutput, TheExportedMissionFlownInStillAirStaysWithinItsToleranceAndTheFollowersBoundInTheBand) {
  const std::filesystem::path dir = test::scratchDir("plan_output_mission") / "out";
  ASSERT_EQ(runPlan(dir), 0) << readText(dir.string() + ".log");
  const PlannedPathRecord record = readPathFile((dir / "path.json").string());
  const ElevationGrid dem = readElevationGrid(kDemo);
  const SafetyMap band(dem, record.band);

  // The waypoints stp simulate --mission flies are the ones mission.plan holds: stp plan's default
  // tolerance (recorded in the file), the same count, the same positions (to QGC's 1e-9 deg and
  // millimetre rounding: 1e-9 deg is 0.1 mm).
  constexpr double kTolerance = 2.0;
  const MissionWaypoints waypoints = bandSafeWaypoints(record.path, band, kTolerance);
  const auto plan = nlohmann::json::parse(readText(dir / "mission.plan"));
  EXPECT_EQ(plan.at("stp").at("waypoint_tolerance_m").get<double>(), kTolerance);
  const auto& items = plan.at("mission").at("items");
  ASSERT_EQ(items.size(), waypoints.waypoints.size() + 1);  // + the goal loiter
  const GeodeticTransform transform(dem.geometry(), HeightReference::kDem);
  for (std::size_t i = 0; i < waypoints.waypoints.size(); ++i) {
    const PathSample& w = waypoints.waypoints[i];
    const GeodeticPoint p = transform.toWgs84(w.x, w.y, w.z);
    const auto& params = items[i].at("params");
    EXPECT_EQ(items[i].at("command").get<int>(), 16) << i;
    EXPECT_NEAR(params[4].get<double>(), p.latitude, 2e-9) << i;
    EXPECT_NEAR(params[5].get<double>(), p.longitude, 2e-9) << i;
    EXPECT_NEAR(params[6].get<double>(), w.z, 1e-3) << i;
  }
  EXPECT_EQ(items.back().at("command").get<int>(), 17);

  const WaypointMission mission = WaypointMission::fromSamples(waypoints.waypoints, record.goal);
  MissionFlightOptions options;
  options.goalLoiterTurns = 3.0;
  const AircraftParameters aircraft;
  const MissionFlightLog log = simulateMission(mission, aircraft, WindParameters{}, options);
  ASSERT_TRUE(log.flight.summary.completed);
  ASSERT_EQ(log.switches.size(), mission.waypoints.size() - 1);
  EXPECT_TRUE(log.flight.samples.back().onGoalLoiter);
  double largestE = 0.0;
  for (const LegSwitch& s : log.switches)
    largestE = std::max(largestE, waypointFollowerErrorBound(s.courseChange, aircraft.airspeed, aircraft));
  const std::vector<double> distance = horizontalDistanceToPath(record.path, record.goal, log.flight.samples);
  double largest = 0.0;
  for (std::size_t k = 0; k < distance.size(); ++k)
    if (!log.flight.samples[k].onGoalLoiter) largest = std::max(largest, distance[k]);
  EXPECT_LE(largest, kTolerance + largestE);
  const FlightBandReport report = auditFlightInBand(band, log.flight.samples);
  EXPECT_TRUE(report.stayedInBand());
  test::recordFigure("demo_mission_max_distance_to_path_m", largest);
  test::recordFigure("demo_mission_bound_m", kTolerance + largestE);
  test::recordFigure("demo_mission_min_margin_m", std::min(report.minLowerMargin(), report.minUpperMargin()));
}

}  // namespace
}  // namespace stp
