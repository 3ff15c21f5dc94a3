#include "stp/io/PathFile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "support/ExactPaths.hpp"
#include "support/MixedPath.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

using Json = nlohmann::ordered_json;

const DubinsAirplaneLimits kLimits{test::kRadius, 0.15, 0.15};

GridGeometry testGrid() { return GridGeometry(2600000.0, 1200000.0, 10.0, 200, 200); }

/// A record of `path` whose loiters pass through its ends.
PlannedPathRecord recordOf(const FlightPath& path) {
  PlannedPathRecord record;
  record.path = path;
  record.start = test::loiterThrough(path.startState(), LoiterDirection::kCounterClockwise);
  record.goal = test::loiterThrough(path.endState(), LoiterDirection::kClockwise);
  record.limits = kLimits;
  record.band.loiterRadius = test::kRadius;
  record.dem = PlannedDem::of("terrain/alpine.tif", testGrid(), "CH1903+ / LV95");
  return record;
}

void expectSameRecord(const PlannedPathRecord& a, const PlannedPathRecord& b) {
  test::expectSamePath(a.path, b.path);
  for (const auto& [x, y, what] :
       {std::tuple{&a.start, &b.start, "start"}, std::tuple{&a.goal, &b.goal, "goal"}}) {
    test::expectSameBits(x->centreX, y->centreX, std::string(what) + " centre x");
    test::expectSameBits(x->centreY, y->centreY, std::string(what) + " centre y");
    test::expectSameBits(x->altitude, y->altitude, std::string(what) + " altitude");
    test::expectSameBits(x->radius, y->radius, std::string(what) + " radius");
    EXPECT_EQ(x->direction, y->direction) << what;
  }
  test::expectSameBits(a.limits.turnRadius, b.limits.turnRadius, "turn radius");
  test::expectSameBits(a.limits.maxClimbAngle, b.limits.maxClimbAngle, "climb angle");
  test::expectSameBits(a.limits.maxDescentAngle, b.limits.maxDescentAngle, "descent angle");
  test::expectSameBits(a.band.minClearance, b.band.minClearance, "min clearance");
  test::expectSameBits(a.band.maxClearance, b.band.maxClearance, "max clearance");
  test::expectSameBits(a.band.loiterRadius, b.band.loiterRadius, "loiter radius");
  EXPECT_EQ(a.band.mapEdge, b.band.mapEdge);
  EXPECT_EQ(a.band.terrain, b.band.terrain);
  EXPECT_EQ(a.band.loiterTest, b.band.loiterTest);
  EXPECT_EQ(a.dem.file, b.dem.file);
  EXPECT_EQ(a.dem.crsName, b.dem.crsName);
  EXPECT_EQ(a.dem.cols, b.dem.cols);
  EXPECT_EQ(a.dem.rows, b.dem.rows);
  test::expectSameBits(a.dem.originX, b.dem.originX, "origin x");
  test::expectSameBits(a.dem.originY, b.dem.originY, "origin y");
  test::expectSameBits(a.dem.cellSize, b.dem.cellSize, "cell size");
  ASSERT_EQ(a.dem.reprojection.has_value(), b.dem.reprojection.has_value());
  if (a.dem.reprojection) {
    EXPECT_EQ(a.dem.reprojection->targetCrs, b.dem.reprojection->targetCrs);
    test::expectSameBits(a.dem.reprojection->resolution, b.dem.reprojection->resolution, "resolution");
  }
  test::expectSameBits(a.trackingMargin, b.trackingMargin, "tracking margin");
  ASSERT_EQ(a.windEnvelope.has_value(), b.windEnvelope.has_value());
  if (a.windEnvelope) {
    const AircraftParameters& x = a.windEnvelope->aircraft;
    const AircraftParameters& y = b.windEnvelope->aircraft;
    test::expectSameBits(x.airspeed, y.airspeed, "envelope airspeed");
    test::expectSameBits(x.maxBank, y.maxBank, "envelope bank");
    test::expectSameBits(x.maxClimbAngle, y.maxClimbAngle, "envelope climb angle");
    test::expectSameBits(x.maxDescentAngle, y.maxDescentAngle, "envelope descent angle");
    test::expectSameBits(a.windEnvelope->maxWindSpeed, b.windEnvelope->maxWindSpeed, "envelope wind");
    test::expectSameBits(a.windEnvelope->controlReserve, b.windEnvelope->controlReserve, "envelope reserve");
  }
}

/// Written, read back, and written again: the same record and the same bytes.
void expectRoundTrip(const PlannedPathRecord& record) {
  const std::string text = pathJson(record);
  const PlannedPathRecord back = parsePathJson(text);
  expectSameRecord(back, record);
  EXPECT_EQ(pathJson(back), text);
  EXPECT_EQ(pathJson(record), text);  // the same record, the same bytes
}

/// Paths of five DubinsAirplane legs between random states: arcs, straights, climbs, descents and
/// helices (the height differences reach the high-altitude case).
std::vector<FlightPath> randomAirplanePaths(int count) {
  const DubinsAirplane airplane(kLimits);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> xy(-900.0, 900.0);
  std::uniform_real_distribution<double> dz(-500.0, 500.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  std::vector<FlightPath> paths;
  for (int i = 0; i < count; ++i) {
    FlightPath path;
    DubinsState from{2601000.0 + xy(rng), 1199000.0 + xy(rng), 1500.0, heading(rng)};
    for (int leg = 0; leg < 5; ++leg) {
      const DubinsState to{2601000.0 + xy(rng), 1199000.0 + xy(rng), from.z + dz(rng), heading(rng)};
      path.append(airplane.solve(from, to).path);
      from = to;
    }
    paths.push_back(path);
  }
  return paths;
}

TEST(PathFile, DubinsAirplanePathsReadBackBitForBit) {
  int helices = 0;
  int arcs = 0;
  int straights = 0;
  for (const FlightPath& path : randomAirplanePaths(30)) {
    for (const DubinsSegment& s : path.segments()) {
      helices += s.kind == DubinsSegmentKind::kHelix;
      arcs += s.kind == DubinsSegmentKind::kLeftArc || s.kind == DubinsSegmentKind::kRightArc;
      straights += s.kind == DubinsSegmentKind::kStraight;
    }
    expectRoundTrip(recordOf(path));
  }
  EXPECT_GT(helices, 0);
  EXPECT_GT(arcs, 0);
  EXPECT_GT(straights, 0);
  expectRoundTrip(recordOf(test::mixedPath(2601000.0, 1199000.0, 1500.0)));
}

TEST(PathFile, ZeroLengthAndSliverPathsReadBackBitForBit) {
  const PlannedPathRecord still = recordOf(FlightPath(DubinsState{2601000.0, 1199000.0, 1500.0, -2.0}));
  ASSERT_EQ(still.path.segmentCount(), 0u);
  expectRoundTrip(still);
  EXPECT_EQ(parsePathJson(pathJson(still)).path.length(), 0.0);

  // Slivers just above what FlightPath keeps, a remnant below it (left out by append), and
  // lengths whose decimal digits run to the last bit.
  const double r = test::kRadius;
  const DubinsPath::SegmentSpec specs[6] = {
      {DubinsSegmentKind::kStraight, 1.0 / 3.0, 0.0, 0.1},
      {DubinsSegmentKind::kLeftArc, 1.5e-9, 1.0 / r, 0.1},
      {DubinsSegmentKind::kRightArc, 4e-11, -1.0 / r, 0.0},
      {DubinsSegmentKind::kRightArc, std::sqrt(2.0) * r, -1.0 / r, -0.15},
      {DubinsSegmentKind::kStraight, 1.0000000001e-9, 0.0, 0.0},
      {DubinsSegmentKind::kHelix, kTwoPi * 1.7 * r, 1.0 / (1.7 * r), 0.1}};
  FlightPath slivers;
  slivers.append(DubinsPath(DubinsState{2601000.0, 1199000.0, 1500.0, 3.0}, specs, 6));
  ASSERT_EQ(slivers.segmentCount(), 5u);
  expectRoundTrip(recordOf(slivers));
}

TEST(PathFile, PlannedPathsOnSyntheticTerrainReadBackBitForBit) {
  const auto map =
      std::make_shared<const SafetyMap>(makeTerrain(testGrid(), AlpineTerrain{7}), SurfaceParameters{});
  const GridGeometry& g = map->geometry();
  std::vector<std::pair<double, double>> centres;
  for (std::ptrdiff_t row = 0; row < g.rows(); row += 11)
    for (std::ptrdiff_t col = 0; col < g.cols(); col += 11)
      if (map->validLoiterMask()(col, row) != 0) centres.emplace_back(g.cellCentreX(col), g.cellCentreY(row));
  ASSERT_GE(centres.size(), 4u);
  const DubinsAirplaneLimits limits{66.67, 8.6 * kPi / 180.0, 8.6 * kPi / 180.0};
  int solved = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const SafePlanner planner(map, limits, PlannerOptions{PlannerKind::kRrtStar, 40u + k});
    const auto& a = centres[k * 7 % centres.size()];
    const auto& b = centres[(k * 7 + centres.size() / 2) % centres.size()];
    const Loiter start = planner.makeLoiter(a.first, a.second, LoiterDirection::kClockwise);
    const Loiter goal = planner.makeLoiter(b.first, b.second, LoiterDirection::kCounterClockwise);
    PlanBudget budget;
    budget.seconds = 60.0;
    budget.maxIterations = 300;
    const PlanResult result = planner.plan(start, goal, budget);
    if (!result.solved()) continue;
    ++solved;
    PlannedPathRecord record;
    record.path = result.path;
    record.start = start;
    record.goal = result.goal;
    record.limits = limits;
    record.band = SurfaceParameters{};
    record.dem = PlannedDem::of("alpine", g, "");
    expectRoundTrip(record);
    const PlannedPathRecord back = parsePathJson(pathJson(record));
    test::expectSameBits(back.path.length(), result.length, "the planner's length");
    EXPECT_TRUE(back.dem.sameGrid(g));
  }
  EXPECT_GE(solved, 2);
}

TEST(PathFile, PlansOnEverySharedDemReadBackBitForBit) {
  STP_REQUIRE_SHARED_DEMS();
  const DubinsAirplaneLimits limits{66.67, 8.6 * kPi / 180.0, 8.6 * kPi / 180.0};
  for (const auto& file : test::sharedDems()) {
    const ElevationGrid dem = readElevationGrid(file.string());
    const auto map = std::make_shared<const SafetyMap>(dem, SurfaceParameters{});
    const GridGeometry& g = map->geometry();
    std::vector<std::pair<double, double>> centres;
    for (std::ptrdiff_t row = 0; row < g.rows(); row += 13)
      for (std::ptrdiff_t col = 0; col < g.cols(); col += 13)
        if (map->validLoiterMask()(col, row) != 0)
          centres.emplace_back(g.cellCentreX(col), g.cellCentreY(row));
    ASSERT_GE(centres.size(), 2u) << file;
    int solved = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const SafePlanner planner(map, limits, PlannerOptions{PlannerKind::kRrtStar, 7u + k});
      const auto& a = centres[k * 5 % centres.size()];
      const auto& b = centres[(k * 5 + centres.size() / 2) % centres.size()];
      PlanBudget budget;
      budget.seconds = 60.0;
      budget.maxIterations = 200;
      const Loiter start = planner.makeLoiter(a.first, a.second, LoiterDirection::kCounterClockwise);
      const PlanResult result =
          planner.plan(start, planner.makeLoiter(b.first, b.second, LoiterDirection::kClockwise), budget);
      if (!result.solved()) continue;
      ++solved;
      PlannedPathRecord record;
      record.path = result.path;
      record.start = start;
      record.goal = result.goal;
      record.limits = limits;
      record.dem = PlannedDem::of(file.string(), g, "CH1903 / LV03");
      SCOPED_TRACE(file.string());
      expectRoundTrip(record);
    }
    EXPECT_GE(solved, 1) << file;
  }
}

TEST(PathFile, EveryFiniteDoubleReadsBackBitForBit) {
  std::mt19937_64 rng(17);
  auto anyFinite = [&rng] {
    for (;;) {
      const std::uint64_t bits = rng();
      double value = 0.0;
      std::memcpy(&value, &bits, sizeof value);
      if (std::isfinite(value)) return value;
    }
  };
  auto anyPositive = [&] {
    for (;;) {
      const double value = std::abs(anyFinite());
      if (value > 0.0) return value;
    }
  };
  PlannedPathRecord record = recordOf(test::mixedPath(2601000.0, 1199000.0, 1500.0));
  const std::vector<double> special{-0.0,
                                    0.1,
                                    1.0 / 3.0,
                                    std::numeric_limits<double>::denorm_min(),
                                    std::numeric_limits<double>::min(),
                                    std::numeric_limits<double>::max(),
                                    -std::numeric_limits<double>::max(),
                                    std::nextafter(1.0, 2.0),
                                    9007199254740993.0,
                                    2600000.0000000005};
  for (int i = 0; i < 3000; ++i) {
    const bool fixed = static_cast<std::size_t>(i) < special.size();
    record.start.centreX = fixed ? special[static_cast<std::size_t>(i)] : anyFinite();
    record.start.centreY = anyFinite();
    record.start.altitude = anyFinite();
    record.goal.centreX = anyFinite();
    record.goal.altitude = anyFinite();
    record.start.radius = anyPositive();
    record.dem.originX = anyFinite();
    record.dem.originY = anyFinite();
    record.dem.cellSize = anyPositive();
    const PlannedPathRecord back = parsePathJson(pathJson(record));
    ASSERT_NO_FATAL_FAILURE(expectSameRecord(back, record));
    if (::testing::Test::HasFailure()) break;
  }
}

TEST(PathFile, TheFileNamesItsFormatAndHoldsTheGridTheBandAndTheLimits) {
  PlannedPathRecord record = recordOf(test::mixedPath(2601000.0, 1199000.0, 1500.0));
  record.band.mapEdge = MapEdge::kIgnore;
  record.band.terrain = TerrainModel::kSamples;
  record.band.loiterTest = LoiterTest::kDisk;
  const Json json = Json::parse(pathJson(record));
  EXPECT_EQ(json.at("format"), "stp-path");
  EXPECT_EQ(json.at("version"), 1);
  EXPECT_EQ(json.at("dem").at("file"), "terrain/alpine.tif");
  EXPECT_EQ(json.at("dem").at("cols"), 200);
  EXPECT_EQ(json.at("band").at("map_edge"), "ignore");
  EXPECT_EQ(json.at("band").at("terrain"), "samples");
  EXPECT_EQ(json.at("band").at("loiter_test"), "disk");
  EXPECT_EQ(json.at("goal_loiter").at("direction"), "cw");
  EXPECT_EQ(json.at("path").at("segments").size(), record.path.segmentCount());
  EXPECT_EQ(json.at("path").at("segments")[3].at("kind"), "helix");
  EXPECT_EQ(json.at("path").at("segments")[1].at("kind"), "left_arc");
  expectRoundTrip(record);

  EXPECT_TRUE(record.dem.sameGrid(testGrid()));
  EXPECT_FALSE(record.dem.sameGrid(GridGeometry(2600000.0, 1200000.0, 10.0, 200, 201)));
  EXPECT_FALSE(record.dem.sameGrid(GridGeometry(2600000.0, 1200000.0 + 1e-9, 10.0, 200, 200)));
}

// A path planned on a reprojected DEM records the reprojection: version 2, read back; every other
// file stays version 1.
TEST(PathFile, AReprojectedDemIsRecordedAsVersion2AndReadsBack) {
  PlannedPathRecord record = recordOf(test::mixedPath(2601000.0, 1199000.0, 1500.0));
  record.dem.reprojection = ReprojectOptions{"EPSG:32632", record.dem.cellSize};
  const Json json = Json::parse(pathJson(record));
  EXPECT_EQ(json.at("version"), 2);
  EXPECT_EQ(json.at("dem").at("reprojection").at("target_crs"), "EPSG:32632");
  EXPECT_EQ(json.at("dem").at("reprojection").at("resolution"), record.dem.cellSize);
  expectRoundTrip(record);
  record.dem.reprojection->resolution = 2.0 * record.dem.cellSize;
  EXPECT_THROW((void)pathJson(record), InvalidArgumentError);
  record.dem.reprojection = ReprojectOptions{"", record.dem.cellSize};
  EXPECT_THROW((void)pathJson(record), InvalidArgumentError);
}

// --- Refusals ---------------------------------------------------------------------------------

/// The error code and message of parsing `text`, or kInvalidArgument and "" when it parses.
struct Refusal {
  ErrorCode code = ErrorCode::kInvalidArgument;
  std::string message;
};

Refusal refusalOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return {e.code(), e.what()};
  }
  return {};
}

Refusal parseRefusal(const std::string& text) {
  return refusalOf([&] { (void)parsePathJson(text, "plan/path.json"); });
}

/// The valid file of the mixed path, changed by `change`, parsed.
Refusal refusalAfter(const std::function<void(Json&)>& change) {
  Json json = Json::parse(pathJson(recordOf(test::mixedPath(2601000.0, 1199000.0, 1500.0))));
  change(json);
  return parseRefusal(json.dump(2));
}

#define EXPECT_REFUSED(refusal, expectedMessage)                                       \
  do {                                                                                 \
    const Refusal r_ = (refusal);                                                      \
    EXPECT_EQ(r_.code, ErrorCode::kUnsupportedFormat) << r_.message;                   \
    EXPECT_NE(r_.message.find("'plan/path.json': "), std::string::npos) << r_.message; \
    EXPECT_NE(r_.message.find(expectedMessage), std::string::npos) << r_.message;      \
  } while (false)

TEST(PathFile, TheTrackingMarginAndTheWindEnvelopeReadBackBitForBit) {
  PlannedPathRecord record = recordOf(test::mixedPath(2601000.0, 1199000.0, 1500.0));
  record.trackingMargin = 7.25;
  WindEnvelope envelope;
  envelope.aircraft.airspeed = 16.5;
  envelope.aircraft.maxBank = 0.61;
  envelope.aircraft.maxClimbAngle = 0.13;
  envelope.aircraft.maxDescentAngle = 0.17;
  envelope.maxWindSpeed = 8.0 / 3.0;
  envelope.controlReserve = 0.15;
  record.windEnvelope = envelope;
  expectRoundTrip(record);
  // Without an envelope the field is null, and reads back as none.
  record.windEnvelope.reset();
  const Json json = Json::parse(pathJson(record));
  EXPECT_TRUE(json.at("planning").at("wind_envelope").is_null());
  expectRoundTrip(record);
}

TEST(PathFile, AnImpossibleTrackingMarginOrWindEnvelopeIsRefused) {
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["planning"]["tracking_margin"] = -1.0; }),
                 "planning.tracking_margin: must be finite and >= 0");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["planning"].erase("tracking_margin"); }),
                 "planning.tracking_margin: missing");
  const Json envelope = {{"airspeed", 15.0},          {"max_bank", 0.61},       {"max_climb_angle", 0.15},
                         {"max_descent_angle", 0.15}, {"max_wind_speed", 15.0}, {"control_reserve", 0.0}};
  EXPECT_REFUSED(refusalAfter([&](Json& j) { j["planning"]["wind_envelope"] = envelope; }),
                 "planning.wind_envelope: wind bound");
  // The writer refuses what the reader would.
  PlannedPathRecord record = recordOf(test::mixedPath(2601000.0, 1199000.0, 1500.0));
  record.trackingMargin = -0.5;
  EXPECT_THROW((void)pathJson(record), InvalidArgumentError);
}

TEST(PathFile, UnchangedTextIsAccepted) {
  const Refusal r = refusalAfter([](Json&) {});
  EXPECT_EQ(r.message, "");
}

TEST(PathFile, TextThatIsNotJsonIsRefused) {
  const std::string text = pathJson(recordOf(test::mixedPath(2601000.0, 1199000.0, 1500.0)));
  EXPECT_REFUSED(parseRefusal(text.substr(0, text.size() / 2)), "not valid JSON");
  EXPECT_REFUSED(parseRefusal(""), "not valid JSON");
  EXPECT_REFUSED(parseRefusal("[1, 2]"), "expected a JSON object, got array");
  // JSON has no NaN and no infinity: neither spelling parses, and an overflowing number is refused.
  EXPECT_REFUSED(parseRefusal(R"({"format": "stp-path", "version": NaN})"), "not valid JSON");
  std::string overflow = text;
  const std::string key = "\"turn_radius\": ";
  const std::size_t at = overflow.find(key) + key.size();
  overflow.replace(at, overflow.find(',', at) - at, "1e999");
  EXPECT_REFUSED(parseRefusal(overflow), "not valid JSON");
}

TEST(PathFile, AnotherFormatOrVersionIsRefused) {
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["format"] = "qgc-plan"; }),
                 "format: \"qgc-plan\", not an stp-path file");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["format"] = 1; }), "format: 1, not an stp-path file");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j.erase("format"); }), "format: missing: not an stp-path file");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["version"] = 3; }),
                 "version: 3 is not supported (this reader reads versions 1 and 2)");
  // Version 2 is version 1 with the DEM's reprojection, which each requires and refuses.
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["version"] = 2; }), "dem.reprojection: missing");
  EXPECT_REFUSED(refusalAfter([](Json& j) {
                   j["dem"]["reprojection"] = {{"target_crs", "EPSG:32632"}, {"resolution", 30.0}};
                 }),
                 "dem.reprojection: not a field of stp-path version 1");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["version"] = 1.0; }),
                 "version: expected an integer, got number");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j.erase("version"); }), "version: missing");
}

TEST(PathFile, MissingUnknownAndMistypedFieldsAreRefusedByName) {
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["path"]["segments"][1].erase("curvature"); }),
                 "path.segments[1].curvature: missing");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j.erase("limits"); }), "limits: missing");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["goal_loiter"].erase("direction"); }),
                 "goal_loiter.direction: missing");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["band"]["tracking_margin"] = 5.0; }),
                 "band.tracking_margin: not a field of stp-path version 1");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["path"]["segments"][0]["length"] = "150"; }),
                 "path.segments[0].length: expected a number, got the string \"150\"");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["dem"]["cols"] = 200.5; }), "dem.cols: expected an integer");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["dem"]["file"] = 3; }),
                 "dem.file: expected a string, got number");
  EXPECT_REFUSED(refusalAfter([](Json& j) {
                   j["path"]["start"] = Json::array({1, 2, 3, 4});
                 }),
                 "path.start: expected an object, got array");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["path"]["segments"] = Json::object(); }),
                 "path.segments: expected an array, got object");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["path"]["segments"][2]["kind"] = "spiral"; }),
                 "path.segments[2].kind: 'spiral' is none of left_arc, right_arc, straight, helix");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["start_loiter"]["direction"] = "left"; }),
                 "start_loiter.direction: 'left' is none of ccw, cw");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["band"]["terrain"] = "cubic"; }), "band.terrain: 'cubic'");
  // A key given twice would silently take the last value.
  const std::string text = pathJson(recordOf(test::mixedPath(2601000.0, 1199000.0, 1500.0)));
  std::string twice = text;
  twice.insert(twice.find("\"turn_radius\""), "\"turn_radius\": 10.0, ");
  EXPECT_REFUSED(parseRefusal(twice), "the key 'turn_radius' appears twice");
}

TEST(PathFile, NanWrittenAsAStringOrNullIsRefused) {
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["path"]["segments"][3]["flight_path_angle"] = "NaN"; }),
                 "path.segments[3].flight_path_angle: expected a number, got the string \"NaN\"");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["path"]["segments"][0]["start"]["x"] = nullptr; }),
                 "path.segments[0].start.x: expected a number, got null");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["start_loiter"]["altitude"] = "inf"; }),
                 "start_loiter.altitude: expected a number, got the string \"inf\"");
}

TEST(PathFile, InconsistentValuesAreRefusedByName) {
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["path"]["segments"][2]["start"]["x"] = 2601000.0; }),
                 "path: FlightPath::fromSegments: segment 2 starts");
  EXPECT_REFUSED(refusalAfter([](Json& j) {
                   j["path"]["segments"][4]["start"]["y"] =
                       j["path"]["segments"][4]["start"]["y"].get<double>() + 1.0;
                 }),
                 "segment 4 starts 1");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["path"]["end"]["z"] = 0.0; }), "the end state lies");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["path"]["segments"].erase(2); }), "segment 2 starts");
  EXPECT_REFUSED(
      refusalAfter([](Json& j) { j["path"]["length"] = j["path"]["length"].get<double>() + 1e-9; }),
      "path.length: is not the sum of the segment lengths");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["start_loiter"]["radius"] = -66.67; }),
                 "start_loiter.radius: must be positive");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["goal_loiter"]["radius"] = 0.0; }),
                 "goal_loiter.radius: must be positive");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["limits"]["turn_radius"] = -1.0; }),
                 "limits.turn_radius: must be positive");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["limits"]["max_climb_angle"] = 2.0; }),
                 "limits.max_climb_angle: must lie in (0, pi/2)");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["band"]["min_clearance"] = 130.0; }),
                 "band: minimum clearance");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["dem"]["cell_size"] = -10.0; }),
                 "dem.cell_size: must be positive");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["dem"]["rows"] = 0; }),
                 "dem.rows: the grid needs at least one row");
  // The path must be flyable under the limits it says it was planned with.
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["limits"]["turn_radius"] = 70.0; }),
                 "path.segments[1].curvature: turns tighter than limits.turn_radius");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["limits"]["max_climb_angle"] = 0.09; }),
                 "path.segments[2].flight_path_angle: climbs more steeply than limits.max_climb_angle");
  EXPECT_REFUSED(refusalAfter([](Json& j) { j["limits"]["max_descent_angle"] = 0.05; }),
                 "path.segments[4].flight_path_angle: descends more steeply");
}

TEST(PathFile, TheWriterRefusesWhatJsonCannotCarryAndWhatWouldNotReadBack) {
  auto writeRefusal = [](const std::function<void(PlannedPathRecord&)>& change) {
    PlannedPathRecord record = recordOf(test::mixedPath(2601000.0, 1199000.0, 1500.0));
    change(record);
    return refusalOf([&] { (void)pathJson(record); });
  };
  const Refusal nan = writeRefusal([](PlannedPathRecord& r) { r.start.centreX = std::nan(""); });
  EXPECT_EQ(nan.code, ErrorCode::kInvalidArgument);
  EXPECT_NE(nan.message.find("start_loiter.centre_x is not finite"), std::string::npos) << nan.message;
  const Refusal inf = writeRefusal(
      [](PlannedPathRecord& r) { r.limits.maxClimbAngle = std::numeric_limits<double>::infinity(); });
  EXPECT_EQ(inf.code, ErrorCode::kInvalidArgument);
  EXPECT_NE(inf.message.find("limits.max_climb_angle is not finite"), std::string::npos) << inf.message;
  const Refusal empty = writeRefusal([](PlannedPathRecord& r) { r.path = FlightPath(); });
  EXPECT_EQ(empty.code, ErrorCode::kInvalidArgument);
  EXPECT_NE(empty.message.find("the path is empty"), std::string::npos) << empty.message;
  const Refusal radius = writeRefusal([](PlannedPathRecord& r) { r.goal.radius = -1.0; });
  EXPECT_EQ(radius.code, ErrorCode::kInvalidArgument);
  EXPECT_NE(radius.message.find("goal_loiter.radius: must be positive"), std::string::npos) << radius.message;
  const Refusal tight = writeRefusal([](PlannedPathRecord& r) { r.limits.turnRadius = 100.0; });
  EXPECT_EQ(tight.code, ErrorCode::kInvalidArgument);
  EXPECT_NE(tight.message.find("turns tighter"), std::string::npos) << tight.message;
  const Refusal grid = writeRefusal([](PlannedPathRecord& r) { r.dem = PlannedDem{}; });
  EXPECT_EQ(grid.code, ErrorCode::kInvalidArgument);
}

TEST(PathFile, FilesAreWrittenAndReadWithIoErrorsNamingTheFile) {
  const std::filesystem::path dir = test::scratchDir("path_file");
  const std::string file = (dir / "path.json").string();
  const PlannedPathRecord record = recordOf(test::mixedPath(2601000.0, 1199000.0, 1500.0));
  writePathFile(file, record);
  expectSameRecord(readPathFile(file), record);

  const Refusal missing = refusalOf([&] { (void)readPathFile((dir / "none.json").string()); });
  EXPECT_EQ(missing.code, ErrorCode::kIo);
  EXPECT_NE(missing.message.find("none.json': cannot open"), std::string::npos) << missing.message;
  const Refusal folder = refusalOf([&] { (void)readPathFile(dir.string()); });
  EXPECT_EQ(folder.code, ErrorCode::kIo);
  EXPECT_NE(folder.message.find("is a folder"), std::string::npos) << folder.message;
  const Refusal unwritable = refusalOf([&] { writePathFile((dir / "no" / "path.json").string(), record); });
  EXPECT_EQ(unwritable.code, ErrorCode::kIo);

  // A truncated file names itself in the parse error.
  const std::string text = pathJson(record);
  std::ofstream((dir / "cut.json").string(), std::ios::binary) << text.substr(0, text.size() - 40);
  const Refusal cut = refusalOf([&] { (void)readPathFile((dir / "cut.json").string()); });
  EXPECT_EQ(cut.code, ErrorCode::kUnsupportedFormat);
  EXPECT_NE(cut.message.find("cut.json': not valid JSON"), std::string::npos) << cut.message;

  // A file far larger than any path is refused before it is read (a sparse file: no disk used).
  const std::filesystem::path huge = dir / "huge.json";
  std::ofstream(huge.string()).put('{');
  std::filesystem::resize_file(huge, std::uintmax_t{65} << 20);
  const Refusal large = refusalOf([&] { (void)readPathFile(huge.string()); });
  EXPECT_EQ(large.code, ErrorCode::kResourceLimit) << large.message;
}

}  // namespace
}  // namespace stp
