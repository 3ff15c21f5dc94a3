// Hostile and broken input: each gives its typed error or a defined planning status, never a
// crash, hang, huge allocation or an unsafe result. The inputs of the reliability list and the test
// that covers each (file: test name; GeoTiffTest is grid/GeoTiffTest, GeoTiff.*; "here" is
// HostileInput.*; the other files are under tests/<module>/):
//
// clang-format off
// | Input                                 | Covered by                                                      |
// |---------------------------------------|-----------------------------------------------------------------|
// | truncated GeoTIFF (10, 50, 99 %)      | GeoTiffTest: TruncatedFilesGiveErrorsNotGarbage                 |
// | header claiming 2^31 x 2^31 pixels    | here: HeaderClaimingHugeRastersIsRefusedBeforeAllocating        |
// | configurable cell budget              | GeoTiffTest: CellBudgetIsEnforcedBeforeReading                  |
// | file without any known height         | GeoTiffTest: BandWithoutAnyKnownHeightIsRefusedNamingTheFile,   |
// |   (all NaN, nodata or masked)         |   FullyMaskedBandIsRefusedAndAMaskedCellIsUnknown;              |
// |                                       |   cli.surfaces_refuses_a_dem_without_any_known_height,          |
// |                                       |   cli.plan_refuses_a_dem_without_any_known_height               |
// | all-unknown grid built in memory      | here: AllNodataMapHasNoLoiterAndPlansNothing                    |
// | nodata islands in a valley            | here: NodataIslandInAValleyIsFlownAroundNeverOver;              |
// |                                       |   OffsetSurfaceTest: NodataMakesTheFloorUnknown...              |
// | rotated (or sheared) geotransform     | GeoTiffTest: RotatedOrShearedGeotransformIsRefused              |
// | geographic CRS (feet, missing CRS)    | GeoTiffTest: GeographicCrsIsRefused, FootUnitsAreRefused,       |
// |                                       |   MissingCrsIsRefusedUnlessAllowed;                             |
// |                                       |   cli.geographic_crs_is_a_bad_input                             |
// | int16 raster                          | GeoTiffTest: Int16WithNodataAndScaleOffsetIsConverted           |
// | multi-band raster                     | GeoTiffTest: MultiBandRasterIsRefused                           |
// | 1 x 1 and 2 x 2 grid                  | here: TinyGridsGiveDefinedAnswersThroughMapAndPlanner           |
// | start or goal off the map             | SafePlannerTest: MakeLoiterSaysWhyAndWhereTheNearest...;        |
// |                                       |   here: HandBuiltLoitersOffTheMapAreStatuses                    |
// | start or goal on an invalid centre    | SafePlannerTest: UnsafeStartAndGoalAreStatusesNotExceptions,    |
// |                                       |   MakeLoiterSaysWhy...; cli.plan_refuses_an_unsafe_centre...    |
// | start or goal at the map edge         | here: StartOrGoalAtTheMapEdgeIsRefusedWithTheNearestValidCentre |
// | a radius larger than the map          | here: LoiterRadiusLargerThanTheMapLeavesNoValidLoiter           |
// | clearances leaving no valid loiter    | here: ClearancesLeavingNoValidLoiterAreRefusedClearly;          |
// |                                       |   SafetyMapTest: PlaneSteeperThanTheBandAllows...               |
// | south-up raster                       | GeoTiffTest: SouthUpRasterIsFlippedNorthUp                      |
// | scale/offset metadata                 | GeoTiffTest: Int16WithNodataAndScaleOffsetIsConverted           |
// | nodata -32768, -9999, FLT_MAX, tagged | GeoTiffTest: TaggedNodataValuesBecomeNan                        |
// | ... and untagged                      | GeoTiffTest: UntaggedNodataValuesAreRefusedAsImplausible        |
// | VRT renamed to .tif                   | GeoTiffTest: VrtRenamedToTifIsNotFollowed                       |
// | other drivers renamed to .tif         | GeoTiffTest: OtherDriversAreRefusedByTheAllowList               |
// | /vsicurl/ path (and /vsizip/)         | GeoTiffTest: NetworkAndArchivePathsAreNotOpened                 |
// | a directory, a FIFO, a missing file   | GeoTiffTest: MissingFileDirectoryAndFifoGiveIoErrors;           |
// |                                       |   cli.missing_file_is_a_bad_input                               |
// | empty file, garbage bytes             | GeoTiffTest: EmptyAndGarbageFilesGiveIoErrors;                  |
// |                                       |   fuzz/GeoTiffFuzzer (libFuzzer, .ci/fuzz)                      |
// | VRT not asked for (RasterReadOptions  | RasterWindowTest: HostileVrt.APlainMosaicOfTheTileIsRead;      |
// |   ::allowVrt, --allow-vrt)            |   cli.plan_refuses_a_vrt_unless_allowed                         |
// | VRT source on /vsicurl/, /vsi*, a URL,| RasterWindowTest: HostileVrt.NetworkAndVirtualFileSystem...,   |
// |   a connection string, inline XML     |   HostileVrt.NoRefusedSourceIsEverFetched                       |
// | VRT referencing itself (or a chain)   | RasterWindowTest: HostileVrt.ASelfReferenceDirectOrThrough...   |
// | VRT with a missing or special source  | RasterWindowTest: HostileVrt.MissingOrNonRegularSources...      |
// | VRT declaring a huge size             | RasterWindowTest: HostileVrt.AHugeDeclaredSizeIsRefused...      |
// | VRT warped, derived, filtered,        | RasterWindowTest: HostileVrt.VrtsThatAreNotPlainMosaics...      |
// |   resampled, other source drivers     |                                                                 |
// | NaN, reversed or off-map window       | RasterWindowTest: RasterWindow.BadAndOffMapWindowsAreRefused;   |
// |                                       |   cli.plan_window_*, cli.plan_reversed_window_*                 |
// | bad parameters at every entry point   | here: Every*Names*; SafetyMapTest: RejectsBadParameters;        |
// |                                       |   dubins: RejectsInvalidLimitsAndStates                         |
// | malformed command lines               | tests/CMakeLists.txt cli.*; fuzz/CommandLineFuzzer              |
// clang-format on

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "stp/safety/BandCertifier.hpp"
#include "support/ErrorChecks.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

using test::expectErrorNaming;

constexpr double kDeg = kPi / 180.0;
const DubinsAirplaneLimits kLimits{66.67, 8.6 * kDeg, 8.6 * kDeg};
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::shared_ptr<const SafetyMap> mapOf(FloatGrid heights, const SurfaceParameters& p = {}) {
  return std::make_shared<const SafetyMap>(ElevationGrid(std::move(heights)), p);
}

/// Shortest horizontal distance from (x, y) to the centre of any nodata cell of `dem`.
double distanceToNodata(const ElevationGrid& dem, double x, double y) {
  const GridGeometry& g = dem.geometry();
  double best = kInf;
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      if (std::isnan(dem.heights()(c, r)))
        best = std::min(best, std::hypot(g.cellCentreX(c) - x, g.cellCentreY(r) - y));
    }
  }
  return best;
}

/// A west-east valley 800 m wide (floor 1000 m, 45 deg walls rising 500 m) with a 160 m square
/// nodata island on its axis, half-way along: the straight line between the two ends crosses it.
ElevationGrid valleyWithIsland() {
  const GridGeometry g(0.0, 1600.0, 10.0, 400, 160);
  FloatGrid heights(g);
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      const double y = g.cellCentreY(r);
      const double outside = std::max({400.0 - y, y - 1200.0, 0.0});
      heights(c, r) = static_cast<float>(1000.0 + std::min(500.0, outside));
      if (std::abs(g.cellCentreX(c) - 2000.0) < 80.0 && std::abs(y - 800.0) < 80.0)
        heights(c, r) = std::numeric_limits<float>::quiet_NaN();
    }
  }
  return ElevationGrid(std::move(heights));
}

TEST(HostileInput, NodataIslandInAValleyIsFlownAroundNeverOver) {
  const ElevationGrid dem = valleyWithIsland();
  const auto map = std::make_shared<const SafetyMap>(dem, SurfaceParameters{});
  const SurfaceParameters& p = map->parameters();
  // The safety layers know nothing over the island and for d_min around it.
  EXPECT_FALSE(map->tryMinSurface(2000.0, 800.0));
  EXPECT_FALSE(map->isValidLoiterCentre(2000.0, 800.0));
  const SafePlanner planner(map, kLimits, PlannerOptions{PlannerKind::kRrtStar, 11});
  const Loiter start = planner.makeLoiter(405.0, 805.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(3595.0, 795.0, LoiterDirection::kClockwise);
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const SafePlanner seeded(map, kLimits, PlannerOptions{PlannerKind::kRrtStar, seed});
    PlanBudget budget;
    budget.seconds = 20.0;
    budget.maxIterations = 3000;
    const PlanResult result = seeded.plan(start, goal, budget);
    ASSERT_NE(result.status, PlanStatus::kRejectedByAudit) << result.diagnostics.message;
    if (!result.solved()) continue;
    ++solved;
    const AuditReport fine = auditFlightPath(result.path, start, result.goal, *map, kLimits, 0.25);
    EXPECT_TRUE(fine.passed) << (fine.violations.empty() ? std::string() : fine.violations.front());
    // Every point of the path is inside the band, whose floor is unknown within d_min of the
    // island; the bilinear support of a point reaches g / sqrt(2) beyond its nearest corner.
    const double keepOut = p.minClearance - map->geometry().cellSize() * std::sqrt(2.0);
    double closest = kInf;
    for (double s = 0.0; s <= result.length; s += 2.0) {
      const DubinsState q = result.path.stateAt(s);
      closest = std::min(closest, distanceToNodata(dem, q.x, q.y));
    }
    EXPECT_GT(closest, keepOut) << "seed " << seed;
  }
  EXPECT_GE(solved, 2) << "the valley leaves 240 m either side of the island";
}

struct Point3 {
  double x, y, z;
};

/// A level straight path [m], parameterised by arc length.
struct LevelLine {
  double x0, y0, z, heading, horizontalLength;
  double length() const { return horizontalLength; }
  Point3 stateAt(double s) const { return {x0 + s * std::cos(heading), y0 + s * std::sin(heading), z}; }
};

TEST(HostileInput, CertifierNeverPassesALineClippingAPatchWithAnUnknownCorner) {
  // Found by NodataIslandInAValleyIsFlownAroundNeverOver: the certifier's gradient bound lost a
  // NaN patch to the next finite one, so a motion whose samples all missed the unknown patch was
  // certified. Here a flat band 1000..1100 m has one unknown D- cell; a level line clips the far
  // corner of the four patches it spoils, for well under a metre, between the certifier's samples.
  const GridGeometry g(0.0, 200.0, 10.0, 20, 20);
  const FloatGrid lowerKnown(g, 1000.0f);
  FloatGrid lower(g, 1000.0f);
  const FloatGrid upper(g, 1100.0f);
  lower(8, 8) = std::numeric_limits<float>::quiet_NaN();  // spoils fc, fr in (7, 9)
  const BandCertifier clean(lowerKnown, upper);
  const BandCertifier spoiled(lower, upper);
  int clipping = 0;
  for (int k = 0; k < 40; ++k) {
    // Lines x + y = const whose chord through the spoiled square's corner (fc = fr = 9) is short.
    const double cornerX = g.cellCentreX(9);
    const double cornerY = g.cellCentreY(7);  // north-east corner: fc = 9, fr = 7
    const double inset = 0.05 + 0.02 * k;     // [m] how far the line cuts into the square
    const double heading = -kPi / 4.0;        // south-east
    const double x0 = cornerX - inset - 60.0 * std::cos(heading);
    const double y0 = cornerY - 60.0 * std::sin(heading);
    const LevelLine line{x0, y0, 1050.0, heading, 120.0 + 0.37 * k};
    bool touchesUnknown = false;
    for (double s = 0.0; s <= line.length(); s += 0.001) {
      const Point3 p = line.stateAt(s);
      touchesUnknown = touchesUnknown || !spoiled.isInside(p.x, p.y, p.z);
    }
    ASSERT_TRUE(clean.certify(line, 0.0).safe) << k;
    if (!touchesUnknown) continue;
    ++clipping;
    EXPECT_FALSE(spoiled.certify(line, 0.0).safe) << "line " << k << " crosses an unknown patch";
  }
  EXPECT_GT(clipping, 20);
}

// readElevationGrid refuses a file without any known height; a grid built in memory may be all
// unknown (a tile not filled yet), and everything on it must then be unsafe.
TEST(HostileInput, AllNodataMapHasNoLoiterAndPlansNothing) {
  const GridGeometry g(0.0, 1000.0, 10.0, 100, 100);
  const auto map = mapOf(FloatGrid(g, std::numeric_limits<float>::quiet_NaN()));
  EXPECT_EQ(map->validLoiterCount(), 0u);
  const SafePlanner planner(map, kLimits);
  try {
    (void)planner.makeLoiter(500.0, 500.0, LoiterDirection::kClockwise);
    FAIL() << "a loiter over unknown terrain";
  } catch (const LoiterPlacementError& e) {
    EXPECT_EQ(e.reason(), LoiterRefusal::kUnknownTerrain);
    EXPECT_FALSE(e.nearestValid().has_value());
    EXPECT_NE(std::string(e.what()).find("no valid loiter centre"), std::string::npos) << e.what();
  }
  const Loiter forged{505.0, 505.0, 1100.0, 66.67, LoiterDirection::kClockwise};
  EXPECT_EQ(planner.plan(forged, forged).status, PlanStatus::kInvalidStart);
}

TEST(HostileInput, StartOrGoalAtTheMapEdgeIsRefusedWithTheNearestValidCentre) {
  const auto map =
      mapOf(makeTerrain(GridGeometry(0.0, 2000.0, 10.0, 200, 200), FlatTerrain{1000.0}).heights());
  const SafePlanner planner(map, kLimits);
  const Bounds b = map->geometry().bounds();
  // The corner cells, a point on each outer edge, and a point a hair outside.
  const std::vector<std::pair<double, double>> edges = {
      {5.0, 5.0},       {1995.0, 1995.0}, {b.minX, 1000.0},       {b.maxX, 1000.0},
      {1000.0, b.minY}, {1000.0, b.maxY}, {b.maxX + 1e-9, 1000.0}};
  for (const auto& [x, y] : edges) {
    SCOPED_TRACE("(" + std::to_string(x) + ", " + std::to_string(y) + ")");
    try {
      (void)planner.makeLoiter(x, y, LoiterDirection::kCounterClockwise);
      FAIL() << "a loiter circle that leaves the map";
    } catch (const LoiterPlacementError& e) {
      EXPECT_TRUE(e.reason() == LoiterRefusal::kUnknownTerrain || e.reason() == LoiterRefusal::kOffMap);
      ASSERT_TRUE(e.nearestValid().has_value());
      const Loiter& n = *e.nearestValid();
      // Under MapEdge::kForbid the whole circle (and its bilinear ring) must be on the map.
      EXPECT_GE(std::min({n.centreX - b.minX, b.maxX - n.centreX, n.centreY - b.minY, b.maxY - n.centreY}),
                map->parameters().loiterRadius);
      EXPECT_EQ(n.direction, LoiterDirection::kCounterClockwise);
    }
  }
  // The nearest valid centre to the edge is itself a usable start and goal.
  Loiter edgeStart;
  try {
    (void)planner.makeLoiter(5.0, 1000.0, LoiterDirection::kCounterClockwise);
  } catch (const LoiterPlacementError& e) {
    edgeStart = *e.nearestValid();
  }
  const Loiter goal = planner.makeLoiter(1500.0, 1500.0, LoiterDirection::kClockwise);
  PlanBudget budget;
  budget.maxIterations = 2000;
  budget.seconds = 20.0;
  const PlanResult result = planner.plan(edgeStart, goal, budget);
  ASSERT_EQ(result.status, PlanStatus::kSolved) << result.diagnostics.message;
  EXPECT_TRUE(auditFlightPath(result.path, edgeStart, result.goal, *map, kLimits, 0.25).passed);
  // ... and a forged loiter on the edge cell is a status, not an exception.
  const Loiter forged{5.0, 1005.0, 1085.0, 66.67, LoiterDirection::kClockwise};
  EXPECT_EQ(planner.plan(forged, goal).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(planner.plan(goal, forged).status, PlanStatus::kInvalidGoal);
}

TEST(HostileInput, HandBuiltLoitersOffTheMapAreStatuses) {
  const auto map =
      mapOf(makeTerrain(GridGeometry(0.0, 2000.0, 10.0, 200, 200), FlatTerrain{1000.0}).heights());
  const SafePlanner planner(map, kLimits);
  const Loiter goal = planner.makeLoiter(1500.0, 1500.0, LoiterDirection::kClockwise);
  for (const Loiter& bad : {Loiter{-505.0, 1005.0, 1085.0, 66.67, LoiterDirection::kClockwise},
                            Loiter{1e300, 1005.0, 1085.0, 66.67, LoiterDirection::kClockwise},
                            Loiter{kNan, 1005.0, 1085.0, 66.67, LoiterDirection::kClockwise},
                            Loiter{1005.0, 1005.0, kInf, 66.67, LoiterDirection::kClockwise},
                            Loiter{1005.0, 1005.0, 1085.0, kNan, LoiterDirection::kClockwise}}) {
    const PlanResult asStart = planner.plan(bad, goal);
    EXPECT_EQ(asStart.status, PlanStatus::kInvalidStart) << asStart.diagnostics.message;
    EXPECT_FALSE(asStart.diagnostics.message.empty());
    EXPECT_TRUE(asStart.path.empty());
    EXPECT_EQ(planner.plan(goal, bad).status, PlanStatus::kInvalidGoal);
  }
  for (const DubinsState& bad :
       {DubinsState{-500.0, 1000.0, 1085.0, 0.0}, DubinsState{kNan, 1000.0, 1085.0, 0.0},
        DubinsState{1000.0, 1000.0, 1085.0, kNan}, DubinsState{1000.0, 1000.0, kInf, 0.0}}) {
    EXPECT_EQ(planner.plan(bad, goal).status, PlanStatus::kInvalidStart);
  }
}

TEST(HostileInput, LoiterRadiusLargerThanTheMapLeavesNoValidLoiter) {
  SurfaceParameters p;
  p.loiterRadius = 600.0;  // the map is 400 m across
  const auto map =
      mapOf(makeTerrain(GridGeometry(0.0, 400.0, 10.0, 40, 40), FlatTerrain{1000.0}).heights(), p);
  EXPECT_EQ(map->validLoiterCount(), 0u);
  EXPECT_FALSE(map->nearestValidLoiterCell(200.0, 200.0).has_value());
  const SafePlanner planner(map, kLimits);  // a 66.67 m turn flies a 600 m loiter
  try {
    (void)planner.makeLoiter(200.0, 200.0, LoiterDirection::kClockwise);
    FAIL();
  } catch (const LoiterPlacementError& e) {
    EXPECT_EQ(e.reason(), LoiterRefusal::kUnknownTerrain);
    EXPECT_FALSE(e.nearestValid().has_value());
  }
  // Under the paper's MapEdge::kIgnore the circle may hang over the edge; whatever is valid
  // then must still plan to a defined status.
  p.mapEdge = MapEdge::kIgnore;
  const auto ignoring =
      mapOf(makeTerrain(GridGeometry(0.0, 400.0, 10.0, 40, 40), FlatTerrain{1000.0}).heights(), p);
  const SafePlanner optimistic(ignoring, kLimits);
  if (const auto c = nearestValidLoiter(*ignoring, 200.0, 200.0, LoiterDirection::kClockwise)) {
    const Loiter l = optimistic.makeLoiter(c->centreX, c->centreY, c->direction);
    PlanBudget budget;
    budget.seconds = 0.5;
    const PlanResult r = optimistic.plan(l, l, budget);
    EXPECT_NE(r.status, PlanStatus::kRejectedByAudit) << r.diagnostics.message;
  }
}

TEST(HostileInput, ClearancesLeavingNoValidLoiterAreRefusedClearly) {
  SurfaceParameters p;
  p.minClearance = 50.0;
  p.maxClearance = 50.5;  // a half-metre band: no circle fits over rough ground
  const auto map =
      mapOf(makeTerrain(GridGeometry(0.0, 2500.0, 10.0, 250, 250), AlpineTerrain{3}).heights(), p);
  ASSERT_EQ(map->validLoiterCount(), 0u);
  const SafePlanner planner(map, kLimits);
  try {
    (void)planner.makeLoiter(1250.0, 1250.0, LoiterDirection::kClockwise);
    FAIL();
  } catch (const LoiterPlacementError& e) {
    EXPECT_EQ(e.reason(), LoiterRefusal::kBandTooNarrow);
    EXPECT_FALSE(e.nearestValid().has_value());
    EXPECT_NE(std::string(e.what()).find("no valid loiter centre"), std::string::npos) << e.what();
  }
}

TEST(HostileInput, TinyGridsGiveDefinedAnswersThroughMapAndPlanner) {
  for (const long n : {1L, 2L}) {
    for (const MapEdge edge : {MapEdge::kForbid, MapEdge::kIgnore}) {
      for (const double cell : {1.0, 10.0, 200.0}) {
        SCOPED_TRACE(std::to_string(n) + " x " + std::to_string(n) + " cells of " + std::to_string(cell) +
                     " m, " + toString(edge));
        SurfaceParameters p;
        p.mapEdge = edge;
        const auto map = mapOf(FloatGrid(GridGeometry(0.0, 1000.0, cell, n, n), 800.0f), p);
        if (edge == MapEdge::kForbid) {
          EXPECT_EQ(map->validLoiterCount(), 0u);
        }
        const SafePlanner planner(map, kLimits);
        const double x = map->geometry().cellCentreX(0);
        const double y = map->geometry().cellCentreY(0);
        Loiter l;
        try {
          l = planner.makeLoiter(x, y, LoiterDirection::kClockwise);
        } catch (const LoiterPlacementError&) {
          l = Loiter{x, y, 885.0, p.loiterRadius, LoiterDirection::kClockwise};  // forged
        }
        PlanBudget budget;
        budget.seconds = 0.2;
        budget.maxIterations = 500;
        const PlanResult r = planner.plan(l, l, budget);
        EXPECT_NE(r.status, PlanStatus::kRejectedByAudit) << r.diagnostics.message;
        if (r.solved()) {
          EXPECT_TRUE(auditFlightPath(r.path, l, r.goal, *map, kLimits, 0.25).passed);
        } else {
          EXPECT_TRUE(r.path.empty());
        }
        EXPECT_FALSE(map->tryMinSurface(x + 1e6, y));
        EXPECT_THROW((void)map->minSurface(kNan, y), OffMapError);
      }
    }
  }
}

/// A little-endian classic TIFF header (no pixel data) claiming cols x rows float32 pixels.
std::string tiffHeaderClaiming(std::uint32_t cols, std::uint32_t rows) {
  std::string out = std::string("II*\0", 4);
  auto u16 = [&](std::uint16_t v) {
    out.push_back(static_cast<char>(v & 0xff));
    out.push_back(static_cast<char>(v >> 8));
  };
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  u32(8);
  const std::vector<std::pair<std::uint16_t, std::pair<std::uint16_t, std::uint32_t>>> entries = {
      {256, {4, cols}}, {257, {4, rows}}, {258, {3, 32}},   {259, {3, 1}}, {262, {3, 1}},
      {273, {4, 200}},  {277, {3, 1}},    {278, {4, rows}}, {279, {4, 0}}, {339, {3, 3}}};
  u16(static_cast<std::uint16_t>(entries.size()));
  for (const auto& [tag, typed] : entries) {
    u16(tag);
    u16(typed.first);
    u32(1);
    if (typed.first == 3) {
      u16(static_cast<std::uint16_t>(typed.second));
      u16(0);
    } else {
      u32(typed.second);
    }
  }
  u32(0);
  out.resize(256, '\0');
  return out;
}

TEST(HostileInput, HeaderClaimingHugeRastersIsRefusedBeforeAllocating) {
  const auto dir = test::scratchDir("hugeheader");
  RasterReadOptions options;
  options.allowMissingCrs = true;
  // 2^31 x 2^31: more than GDAL's int sizes; 2^16 x 2^16 = 2^32 cells: above the default budget.
  for (const std::uint32_t side : {std::uint32_t{1} << 31, std::uint32_t{1} << 16}) {
    SCOPED_TRACE(side);
    const std::string path = (dir / ("huge" + std::to_string(side) + ".tif")).string();
    std::ofstream(path, std::ios::binary) << tiffHeaderClaiming(side, side);
    ErrorCode code = ErrorCode::kInvalidArgument;
    try {
      (void)readElevationGrid(path, options);
      ADD_FAILURE() << "a " << side << " x " << side << " raster was read";
    } catch (const Error& e) {
      code = e.code();
      if (side == (std::uint32_t{1} << 16)) {
        EXPECT_NE(std::string(e.what()).find("maxCells"), std::string::npos) << e.what();
      }
    }
    if (side == (std::uint32_t{1} << 16)) {
      EXPECT_EQ(code, ErrorCode::kResourceLimit);
    } else {
      EXPECT_TRUE(code == ErrorCode::kIo || code == ErrorCode::kUnsupportedFormat ||
                  code == ErrorCode::kResourceLimit)
          << toString(code);
    }
  }
}

// --- Every public entry point validates its parameters and names the problem.

TEST(HostileInput, EverySurfaceParameterOutOfItsDomainIsNamed) {
  const ElevationGrid dem = makeTerrain(GridGeometry(0.0, 100.0, 10.0, 10, 10), FlatTerrain{});
  struct Case {
    const char* what;
    void (*change)(SurfaceParameters&);
    const char* needle;
  };
  const Case cases[] = {
      {"d_min zero", [](SurfaceParameters& p) { p.minClearance = 0.0; }, "minimum clearance"},
      {"d_min negative", [](SurfaceParameters& p) { p.minClearance = -1.0; }, "minimum clearance"},
      {"d_min NaN", [](SurfaceParameters& p) { p.minClearance = kNan; }, "minimum clearance"},
      {"d_max infinite", [](SurfaceParameters& p) { p.maxClearance = kInf; }, "maximum clearance"},
      {"d_max NaN", [](SurfaceParameters& p) { p.maxClearance = kNan; }, "maximum clearance"},
      {"d_min = d_max", [](SurfaceParameters& p) { p.minClearance = p.maxClearance; }, "must be below"},
      {"d_min > d_max", [](SurfaceParameters& p) { p.minClearance = 200.0; }, "must be below"},
      {"R zero", [](SurfaceParameters& p) { p.loiterRadius = 0.0; }, "loiter radius"},
      {"R negative", [](SurfaceParameters& p) { p.loiterRadius = -66.0; }, "loiter radius"},
      {"R NaN", [](SurfaceParameters& p) { p.loiterRadius = kNan; }, "loiter radius"},
      {"threads 0", [](SurfaceParameters& p) { p.threads = 0; }, "thread count"},
      {"threads 1000", [](SurfaceParameters& p) { p.threads = 1000; }, "thread count"},
  };
  for (const Case& c : cases) {
    SurfaceParameters p;
    c.change(p);
    expectErrorNaming<InvalidArgumentError>([&] { SafetyMap(dem, p); }, c.needle, c.what);
  }
}

std::shared_ptr<const SafetyMap> flatMap() {
  static const auto map =
      mapOf(makeTerrain(GridGeometry(0.0, 2000.0, 10.0, 200, 200), FlatTerrain{1000.0}).heights());
  return map;
}

TEST(HostileInput, EveryBadAirplaneLimitIsNamed) {
  struct Case {
    const char* what;
    DubinsAirplaneLimits limits;
    const char* needle;
  };
  const Case cases[] = {
      {"R zero", {0.0, 0.15, 0.15}, "turn radius"},
      {"R negative", {-66.67, 0.15, 0.15}, "turn radius"},
      {"R NaN", {kNan, 0.15, 0.15}, "turn radius"},
      {"R infinite", {kInf, 0.15, 0.15}, "turn radius"},
      {"climb zero", {66.67, 0.0, 0.15}, "maxClimbAngle"},
      {"climb negative", {66.67, -0.1, 0.15}, "maxClimbAngle"},
      {"climb pi/2", {66.67, kPi / 2.0, 0.15}, "maxClimbAngle"},
      {"climb NaN", {66.67, kNan, 0.15}, "maxClimbAngle"},
      {"descent zero", {66.67, 0.15, 0.0}, "maxDescentAngle"},
      {"descent above pi/2", {66.67, 0.15, 2.0}, "maxDescentAngle"},
      {"descent NaN", {66.67, 0.15, kNan}, "maxDescentAngle"},
      {"R above the loiter radius", {100.0, 0.15, 0.15}, "larger than the map's loiter radius"},
  };
  for (const Case& c : cases) {
    expectErrorNaming<InvalidArgumentError>([&] { SafePlanner(flatMap(), c.limits); }, c.needle, c.what);
  }
  expectErrorNaming<InvalidArgumentError>([] { SafePlanner(nullptr, kLimits); }, "", "null map");
}

TEST(HostileInput, EveryBadPlannerOptionIsNamed) {
  struct Case {
    const char* what;
    void (*change)(PlannerOptions&);
    const char* needle;
  };
  const Case cases[] = {
      {"planner kind outside the enum", [](PlannerOptions& o) { o.planner = static_cast<PlannerKind>(17); },
       "unknown planner kind 17"},
      {"negative planner kind", [](PlannerOptions& o) { o.planner = static_cast<PlannerKind>(-1); },
       "unknown planner kind -1"},
      {"goal bias negative", [](PlannerOptions& o) { o.goalBias = -0.1; }, "goal bias"},
      {"goal bias above 1", [](PlannerOptions& o) { o.goalBias = 1.5; }, "goal bias"},
      {"goal bias NaN", [](PlannerOptions& o) { o.goalBias = kNan; }, "goal bias"},
      {"range zero", [](PlannerOptions& o) { o.range = 0.0; }, "range"},
      {"range negative", [](PlannerOptions& o) { o.range = -5.0; }, "range"},
      {"range infinite", [](PlannerOptions& o) { o.range = kInf; }, "range"},
      {"range NaN", [](PlannerOptions& o) { o.range = kNan; }, "range"},
      {"no circle states", [](PlannerOptions& o) { o.circleStates = 0; }, "circle states"},
      {"too many circle states", [](PlannerOptions& o) { o.circleStates = 100000; }, "circle states"},
  };
  for (const Case& c : cases) {
    PlannerOptions o;
    c.change(o);
    expectErrorNaming<InvalidArgumentError>([&] { SafePlanner(flatMap(), kLimits, o); }, c.needle, c.what);
  }
}

TEST(HostileInput, EveryBadBudgetIsNamedAndChecksNothingElseFirst) {
  const SafePlanner planner(flatMap(), kLimits);
  const Loiter start = planner.makeLoiter(500.0, 500.0, LoiterDirection::kClockwise);
  const Loiter goal = planner.makeLoiter(1500.0, 1500.0, LoiterDirection::kClockwise);
  const Loiter forged{kNan, 0.0, 0.0, 0.0, LoiterDirection::kClockwise};
  for (const double seconds : {0.0, -1.0, kNan, kInf, -kInf}) {
    PlanBudget budget;
    budget.seconds = seconds;
    const std::string what = "budget " + std::to_string(seconds) + " s";
    expectErrorNaming<InvalidArgumentError>([&] { (void)planner.plan(start, goal, budget); }, "budget", what);
    // A bad budget is a programming error: it is refused even when the query would be refused too.
    expectErrorNaming<InvalidArgumentError>([&] { (void)planner.plan(forged, goal, budget); }, "budget",
                                            what);
    expectErrorNaming<InvalidArgumentError>([&] { (void)planner.plan(start.discretize(1)[0], goal, budget); },
                                            "budget", what);
  }
}

TEST(HostileInput, EveryBadLoiterCoordinateIsNamed) {
  const SafePlanner planner(flatMap(), kLimits);
  for (const auto& p : std::vector<std::pair<double, double>>{
           {kNan, 500.0}, {500.0, kNan}, {kInf, 500.0}, {500.0, -kInf}, {kNan, kNan}}) {
    expectErrorNaming<InvalidArgumentError>(
        [&] { (void)planner.makeLoiter(p.first, p.second, LoiterDirection::kClockwise); }, "finite",
        "non-finite centre");
  }
  for (const auto& [x, y] :
       std::vector<std::pair<double, double>>{{-1.0, 500.0}, {2000.5, 500.0}, {500.0, 1e12}, {-1e308, 0.0}}) {
    try {
      (void)planner.makeLoiter(x, y, LoiterDirection::kClockwise);
      ADD_FAILURE() << "off-map centre accepted";
    } catch (const LoiterPlacementError& e) {
      EXPECT_EQ(e.reason(), LoiterRefusal::kOffMap);
      EXPECT_NE(std::string(e.what()).find("off the map"), std::string::npos) << e.what();
      EXPECT_TRUE(e.nearestValid().has_value());
    }
  }
}

}  // namespace
}  // namespace stp
