#include "stp/surfaces/SafetyMap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

#include "BruteForceSurfaces.hpp"
#include "SurfaceTestSupport.hpp"
#include "stp/Heading.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/surfaces/HorizontalOffset.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

SurfaceParameters paperParameters() {
  SurfaceParameters p;
  p.mapEdge = MapEdge::kIgnore;
  p.terrain = TerrainModel::kSamples;
  p.loiterTest = LoiterTest::kDisk;
  return p;
}

bool fullPropertyTests() {
  const char* v = std::getenv("STP_FULL_PROPERTY_TESTS");
  return v != nullptr && std::string(v) == "1";
}

TEST(SafetyMap, FlatGroundIsValidEverywhereUnderIgnore) {
  const ElevationGrid dem = makeTerrain(test::localGeometry(50, 40, 10.0), FlatTerrain{700.0});
  for (const auto terrain : {TerrainModel::kSamples, TerrainModel::kBilinear}) {
    for (const auto loiter : {LoiterTest::kDisk, LoiterTest::kRing}) {
      SurfaceParameters p = paperParameters();
      p.terrain = terrain;
      p.loiterTest = loiter;
      const SafetyMap map(dem, p);
      EXPECT_EQ(map.validLoiterCount(), dem.geometry().cellCount());
      EXPECT_NEAR(
          map.loiterAltitude(map.geometry().centreX(), map.geometry().centreY()),
          terrain == TerrainModel::kSamples ? 700.0 + 85.0 : 700.0 + (50.0 + std::sqrt(14200.0)) / 2.0, 2e-3);
    }
  }
}

TEST(SafetyMap, FlatGroundUnderForbidIsValidExactlyAwayFromTheEdge) {
  const ElevationGrid dem = makeTerrain(test::localGeometry(50, 40, 10.0), FlatTerrain{700.0});
  SurfaceParameters p;
  p.terrain = TerrainModel::kSamples;
  p.loiterTest = LoiterTest::kDisk;
  const SafetyMap map(dem, p);
  // valid iff every disk cell (6 cells for R = 66.67 m along the axes) has a floor whose 50 m
  // disk (5 cells) stays on the map
  const FloatGrid& floor = map.loiterFloorLayer();
  std::size_t valid = 0;
  for (long r = 0; r < 40; ++r) {
    for (long c = 0; c < 50; ++c) {
      const bool isValid = map.validLoiterMask()(c, r) != 0;
      EXPECT_EQ(isValid, !std::isnan(floor(c, r)));
      EXPECT_EQ(isValid, c >= 11 && r >= 11 && c < 39 && r < 29) << c << "," << r;
      valid += isValid ? 1 : 0;
    }
  }
  EXPECT_EQ(valid, 28u * 18u);
}

TEST(SafetyMap, PlaneSteeperThanTheBandAllowsHasNoValidLoiterCentre) {
  // valid needs 2 R sin(a) < d_max - d_min, i.e. a < 31.7 deg for the defaults
  for (const auto terrain : {TerrainModel::kSamples, TerrainModel::kBilinear}) {
    for (const auto loiter : {LoiterTest::kDisk, LoiterTest::kRing}) {
      SurfaceParameters p;  // Forbid: under Ignore the truncated disks at the map edge pass
      p.terrain = terrain;
      p.loiterTest = loiter;
      const ElevationGrid steep =
          makeTerrain(test::localGeometry(80, 80, 10.0), InclinedPlane{1500.0, 40.0 * kPi / 180.0, 0.3});
      const SafetyMap steepMap(steep, p);
      EXPECT_EQ(steepMap.validLoiterCount(), 0u);
      EXPECT_FALSE(steepMap.nearestValidLoiterCell(steep.geometry().centreX(), steep.geometry().centreY()));
      const ElevationGrid gentle =
          makeTerrain(test::localGeometry(80, 80, 10.0), InclinedPlane{1500.0, 10.0 * kPi / 180.0, 0.3});
      const SafetyMap gentleMap(gentle, p);
      EXPECT_TRUE(gentleMap.isValidLoiterCentre(gentle.geometry().centreX(), gentle.geometry().centreY()));
    }
  }
}

TEST(SafetyMap, LoiterAltitudeIsTheMidpointInsideTheBand) {
  const ElevationGrid dem = test::randomTerrain(60, 60, 10.0, 21, 8.0, 0.0);
  const SafetyMap map(dem, SurfaceParameters{});
  ASSERT_GT(map.validLoiterCount(), 0u);
  for (long r = 0; r < 60; ++r) {
    for (long c = 0; c < 60; ++c) {
      if (map.validLoiterMask()(c, r) == 0) {
        EXPECT_TRUE(std::isnan(map.loiterAltitudeLayer()(c, r)));
        continue;
      }
      const double floor = map.loiterFloorLayer()(c, r);
      const double ceiling = map.loiterCeilingLayer()(c, r);
      const double z = map.loiterAltitudeLayer()(c, r);
      EXPECT_GT(ceiling, floor);
      EXPECT_NEAR(z, 0.5 * (floor + ceiling), 1e-3);
      const double x = map.geometry().cellCentreX(c);
      const double y = map.geometry().cellCentreY(r);
      EXPECT_EQ(map.loiterAltitude(x, y), z);
      const auto cell = map.validLoiterCellAt(x + 3.0, y - 2.0);
      ASSERT_TRUE(cell);
      EXPECT_EQ(cell->col, c);
      EXPECT_EQ(cell->row, r);
    }
  }
}

/// Valid centres whose circle (sampled every half degree) leaves the open band (H-, H+) of the
/// interpolated layers somewhere: a point where minSurface > H- or maxSurface < H+.
std::size_t circlesLeavingTheBand(const SafetyMap& map) {
  const GridGeometry& g = map.geometry();
  const double radius = map.parameters().loiterRadius;
  std::size_t leaving = 0;
  for (long r = 0; r < g.rows(); ++r) {
    for (long c = 0; c < g.cols(); ++c) {
      if (map.validLoiterMask()(c, r) == 0) continue;
      const double floor = map.loiterFloorLayer()(c, r);
      const double ceiling = map.loiterCeilingLayer()(c, r);
      for (int i = 0; i < 720; ++i) {
        const double t = 2.0 * kPi * i / 720.0;
        const double x = g.cellCentreX(c) + radius * std::cos(t);
        const double y = g.cellCentreY(r) + radius * std::sin(t);
        const auto low = map.tryMinSurface(x, y);
        const auto high = map.tryMaxSurface(x, y);
        if (!low || !high || *low > floor + 1e-9 || *high < ceiling - 1e-9) {
          ++leaving;
          break;
        }
      }
    }
  }
  return leaving;
}

TEST(SafetyMap, ValidRingCircleStaysInsideTheInterpolatedBandAllRound) {
  const ElevationGrid dem = test::randomTerrain(70, 70, 10.0, 31, 7.0, 0.0);
  for (const auto terrain : {TerrainModel::kSamples, TerrainModel::kBilinear}) {
    SurfaceParameters p;
    p.terrain = terrain;
    p.loiterTest = LoiterTest::kRing;
    const SafetyMap ring(dem, p);
    ASSERT_GT(ring.validLoiterCount(), 100u);
    EXPECT_EQ(circlesLeavingTheBand(ring), 0u);
    // the paper's disk does not give this guarantee
    p.loiterTest = LoiterTest::kDisk;
    const SafetyMap disk(dem, p);
    EXPECT_GT(circlesLeavingTheBand(disk), 0u);
  }
}

TEST(SafetyMap, NearestValidLoiterCentreMatchesAnExhaustiveSearch) {
  const ElevationGrid dem = test::randomTerrain(70, 50, 10.0, 4, 6.0, 0.0);
  const SafetyMap map(dem, SurfaceParameters{});
  ASSERT_GT(map.validLoiterCount(), 0u);
  ASSERT_LT(map.validLoiterCount(), dem.geometry().cellCount());
  std::mt19937 rng(9);
  const Bounds b = dem.geometry().bounds();
  std::uniform_real_distribution<double> ux(b.minX - 300.0, b.maxX + 300.0);
  std::uniform_real_distribution<double> uy(b.minY - 300.0, b.maxY + 300.0);
  for (int i = 0; i < 300; ++i) {
    const double x = ux(rng);
    const double y = uy(rng);
    double best = std::numeric_limits<double>::infinity();
    for (long r = 0; r < 50; ++r) {
      for (long c = 0; c < 70; ++c) {
        if (map.validLoiterMask()(c, r) == 0) continue;
        best =
            std::min(best, std::hypot(map.geometry().cellCentreX(c) - x, map.geometry().cellCentreY(r) - y));
      }
    }
    const auto found = map.nearestValidLoiterCell(x, y);
    ASSERT_TRUE(found);
    const double foundX = map.geometry().cellCentreX(found->col);
    const double foundY = map.geometry().cellCentreY(found->row);
    EXPECT_NEAR(std::hypot(foundX - x, foundY - y), best, 1e-9);
    EXPECT_TRUE(map.isValidLoiterCentre(foundX, foundY));
  }
}

TEST(SafetyMap, QueriesRaiseTypedErrorsOffMapAtUnknownCellsAndAtInvalidCentres) {
  FloatGrid heights = makeTerrain(test::localGeometry(40, 40, 10.0), FlatTerrain{900.0}).heights();
  heights(20, 20) = std::numeric_limits<float>::quiet_NaN();
  const ElevationGrid dem(std::move(heights));
  const SafetyMap map(dem, SurfaceParameters{});
  const GridGeometry& g = map.geometry();
  const double x = g.cellCentreX(20);
  const double y = g.cellCentreY(20);
  EXPECT_THROW(map.minSurface(g.bounds().maxX + 1.0, y), OffMapError);
  EXPECT_THROW(map.maxSurface(std::nan(""), y), OffMapError);
  EXPECT_THROW(map.loiterAltitude(g.bounds().minX - 1.0, y), OffMapError);
  EXPECT_THROW(map.minSurface(x, y), NodataError);  // its floor disk holds the hole
  EXPECT_FALSE(map.tryMinSurface(x, y));
  EXPECT_TRUE(map.tryMaxSurface(x, y));  // a ceiling from the known neighbours
  EXPECT_THROW(map.loiterAltitude(x, y), InvalidArgumentError);
  EXPECT_FALSE(map.isValidLoiterCentre(x, y));
  EXPECT_FALSE(map.isValidLoiterCentre(g.bounds().maxX + 5.0, y));
  EXPECT_FALSE(map.validLoiterCellAt(x, y));
  EXPECT_THROW(map.nearestValidLoiterCell(std::nan(""), 0.0), InvalidArgumentError);
  const double inside = map.minSurface(g.cellCentreX(8), g.cellCentreY(30));
  EXPECT_NEAR(inside, 950.0, 2e-3);
}

TEST(SafetyMap, RejectsBadParameters) {
  const ElevationGrid dem = makeTerrain(test::localGeometry(10, 10, 10.0), FlatTerrain{});
  auto with = [](auto change) {
    SurfaceParameters p;
    change(p);
    return p;
  };
  const SurfaceParameters bad[] = {
      with([](SurfaceParameters& p) { p.minClearance = 130.0; }),
      with([](SurfaceParameters& p) { p.minClearance = 120.0; }),
      with([](SurfaceParameters& p) { p.minClearance = 0.0; }),
      with([](SurfaceParameters& p) { p.minClearance = -5.0; }),
      with([](SurfaceParameters& p) { p.maxClearance = std::nan(""); }),
      with([](SurfaceParameters& p) { p.loiterRadius = 0.0; }),
      with([](SurfaceParameters& p) { p.loiterRadius = std::numeric_limits<double>::infinity(); }),
      with([](SurfaceParameters& p) { p.threads = 0; }),
  };
  for (const auto& p : bad) EXPECT_THROW(SafetyMap(dem, p), InvalidArgumentError);
}

TEST(SafetyMap, ShrunkByAMarginShiftsEveryLayerInwardsAndRecomputesTheLoiterCentres) {
  const ElevationGrid dem = makeTerrain(test::localGeometry(120, 110, 10.0), AlpineTerrain{3});
  const SafetyMap map(dem, SurfaceParameters{});
  const double m = 20.3;
  const SafetyMap shrunk = map.shrunkBy(m);
  auto check = [](const FloatGrid& original, const FloatGrid& shifted, double offset, const char* what) {
    for (std::size_t i = 0; i < original.size(); ++i) {
      const double o = original.data()[i];
      const double v = shifted.data()[i];
      if (std::isnan(o)) {
        ASSERT_TRUE(std::isnan(v)) << what << " cell " << i;
        continue;
      }
      // Never less conservative than the exact shift, and within one float step of it.
      const double step = std::abs(std::nextafter(static_cast<float>(v), 0.0f) - static_cast<float>(v));
      if (offset > 0.0) {
        ASSERT_GE(v, o + offset) << what << " cell " << i;
        ASSERT_LE(v, o + offset + step) << what << " cell " << i;
      } else {
        ASSERT_LE(v, o + offset) << what << " cell " << i;
        ASSERT_GE(v, o + offset - step) << what << " cell " << i;
      }
    }
  };
  check(map.minSurfaceLayer(), shrunk.minSurfaceLayer(), m, "D-");
  check(map.maxSurfaceLayer(), shrunk.maxSurfaceLayer(), -m, "D+");
  check(map.loiterFloorLayer(), shrunk.loiterFloorLayer(), m, "H-");
  check(map.loiterCeilingLayer(), shrunk.loiterCeilingLayer(), -m, "H+");
  // The shifted H- / H+ are exactly the loiter surfaces of the shifted D- / D+.
  const SurfaceParameters& p = map.parameters();
  const FloatGrid floor =
      computeLoiterFloor(shrunk.minSurfaceLayer(), p.loiterRadius, p.mapEdge, p.loiterTest);
  const FloatGrid ceiling =
      computeLoiterCeiling(shrunk.maxSurfaceLayer(), p.loiterRadius, p.mapEdge, p.loiterTest);
  std::size_t valid = 0;
  for (std::size_t i = 0; i < floor.size(); ++i) {
    const float h = shrunk.loiterFloorLayer().data()[i];
    const float c = shrunk.loiterCeilingLayer().data()[i];
    ASSERT_TRUE(std::isnan(h) ? std::isnan(floor.data()[i]) : h == floor.data()[i]) << "cell " << i;
    ASSERT_TRUE(std::isnan(c) ? std::isnan(ceiling.data()[i]) : c == ceiling.data()[i]) << "cell " << i;
    const bool fits = c > h;
    ASSERT_EQ(shrunk.validLoiterMask().data()[i] != 0, fits) << "cell " << i;
    if (fits) {
      ++valid;
      const float a = shrunk.loiterAltitudeLayer().data()[i];
      ASSERT_GT(a, h);
      ASSERT_LT(a, c);
    } else {
      ASSERT_TRUE(std::isnan(shrunk.loiterAltitudeLayer().data()[i]));
    }
  }
  EXPECT_EQ(shrunk.validLoiterCount(), valid);
  EXPECT_LT(valid, map.validLoiterCount());  // steep terrain: some centres no longer fit
  EXPECT_GT(valid, 0u);

  // No margin: the same layers bit for bit.
  const SafetyMap same = map.shrunkBy(0.0);
  for (std::size_t i = 0; i < map.minSurfaceLayer().size(); ++i) {
    const float a = map.minSurfaceLayer().data()[i];
    const float b = same.minSurfaceLayer().data()[i];
    ASSERT_TRUE(std::isnan(a) ? std::isnan(b) : a == b);
  }
  EXPECT_EQ(same.validLoiterCount(), map.validLoiterCount());
}

TEST(SafetyMap, AMarginOfHalfTheLoiterBandLeavesNoLoiterCentre) {
  // Flat ground: every valid centre has the same loiter band H+ - H-.
  const SafetyMap map(makeTerrain(test::localGeometry(60, 60, 10.0), FlatTerrain{1000.0}),
                      SurfaceParameters{});
  const GridGeometry& g = map.geometry();
  const auto centre = map.validLoiterCellAt(g.centreX(), g.centreY());
  ASSERT_TRUE(centre);
  const double width = static_cast<double>(map.loiterCeilingLayer()(centre->col, centre->row)) -
                       static_cast<double>(map.loiterFloorLayer()(centre->col, centre->row));
  EXPECT_EQ(map.shrunkBy(0.5 * width - 0.01).validLoiterCount(), map.validLoiterCount());
  EXPECT_EQ(map.shrunkBy(0.5 * width).validLoiterCount(), 0u);
  for (const double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW((void)map.shrunkBy(bad), InvalidArgumentError) << bad;
  }
}

TEST(SafetyMap, RefusesStencilsBeyondTheBudget) {
  const ElevationGrid dem = makeTerrain(test::localGeometry(10, 10, 0.1), FlatTerrain{});
  SurfaceParameters p;  // 120 m at 0.1 m cells: 1200 cells
  EXPECT_THROW(SafetyMap(dem, p), ResourceLimitError);
  p.minClearance = 5.0;
  p.maxClearance = 10.0;
  p.loiterRadius = 200.0;
  EXPECT_THROW(SafetyMap(dem, p), ResourceLimitError);
  p.loiterRadius = 5.0;
  EXPECT_NO_THROW(SafetyMap(dem, p));
}

TEST(SafetyMap, LayersKeepTheDemGeoreferenceThroughGeoTiff) {
  const ElevationGrid dem =
      makeTerrain(GridGeometry(2600000.0, 1200000.0, 10.0, 30, 20, crsWktFromDefinition("EPSG:2056")),
                  AlpineTerrain{3, 1500.0, 300.0});
  const SafetyMap map(dem, SurfaceParameters{});
  const auto dir = test::scratchDir("safety_map_geotiff");
  writeGeoTiff(map.minSurfaceLayer(), (dir / "min_surface.tif").string());
  writeGeoTiff(map.validLoiterMask(), (dir / "valid_loiter.tif").string());
  RasterReadOptions options;
  const ElevationGrid back = readElevationGrid((dir / "min_surface.tif").string(), options);
  EXPECT_EQ(back.geometry(), map.geometry());
  const auto diff = test::compareLayers(back.heights(), map.minSurfaceLayer());
  EXPECT_EQ(diff.nanMismatches, 0u);
  EXPECT_EQ(diff.maxAbs, 0.0);
}

// --- Real DEMs -------------------------------------------------------------------------------

TEST(SafetyMapRealDem, ValidShareUnderThePaperSemanticsMatchesTheReadme) {
  STP_REQUIRE_SHARED_DEMS();
  const std::map<std::string, double> readme = {
      {"davosdorf", 87.8}, {"sertig_valley", 80.2}, {"fluela", 71.6}};
  for (const auto& path : test::sharedDems()) {
    const auto it = readme.find(path.stem().string());
    if (it == readme.end()) continue;
    const ElevationGrid dem = readElevationGrid(path.string());
    const SafetyMap map(dem, paperParameters());
    EXPECT_NEAR(100.0 * map.validLoiterShare(), it->second, 0.1) << path;
  }
}

TEST(SafetyMapRealDem, LayersEqualTheBruteForceReferenceOnWindows) {
  STP_REQUIRE_SHARED_DEMS();
  const bool full = fullPropertyTests();
  struct Case {
    double dMin, dMax, radius, cellSize;
  };
  const Case cases[] = {{50.0, 120.0, 66.67, 10.0}, {30.0, 60.0, 40.0, 10.0}, {12.0, 30.0, 13.0, 2.0}};
  for (const auto& path : test::sharedDems()) {
    const ElevationGrid whole = readElevationGrid(path.string());
    const long cols = whole.geometry().cols();
    const long rows = whole.geometry().rows();
    // A corner window (map edges) and a central one; the whole DEM with STP_FULL_PROPERTY_TESTS=1.
    const long w = std::min<long>(48, std::min(cols, rows));
    std::vector<ElevationGrid> windows;
    windows.push_back(test::window(whole, 0, 0, w, w));
    windows.push_back(test::window(whole, cols / 2 - w / 2, rows / 2 - w / 2, w, w));
    if (full) windows.push_back(whole);
    for (const auto& win : windows) {
      for (const Case& k : cases) {
        const ElevationGrid dem =
            k.cellSize == win.geometry().cellSize() ? win : test::withCellSize(win, k.cellSize);
        for (const auto edge : {MapEdge::kForbid, MapEdge::kIgnore}) {
          for (const auto terrain : {TerrainModel::kSamples, TerrainModel::kBilinear}) {
            for (const auto loiter : {LoiterTest::kDisk, LoiterTest::kRing}) {
              if (full && &win == &windows.back() && terrain == TerrainModel::kBilinear && k.cellSize < 5.0)
                continue;
              SurfaceParameters p;
              p.minClearance = k.dMin;
              p.maxClearance = k.dMax;
              p.loiterRadius = k.radius;
              p.mapEdge = edge;
              p.terrain = terrain;
              p.loiterTest = loiter;
              const SafetyMap map(dem, p);
              const FloatGrid dMin =
                  test::bruteOffsetSurface(dem, k.dMin, ClearanceBound::kFloor, edge, terrain);
              const FloatGrid dMax =
                  test::bruteOffsetSurface(dem, k.dMax, ClearanceBound::kCeiling, edge, terrain);
              const FloatGrid hMin = test::bruteLoiterSurface(dMin, k.radius, true, edge, loiter);
              const FloatGrid hMax = test::bruteLoiterSurface(dMax, k.radius, false, edge, loiter);
              for (const auto& [fast, slow] :
                   {std::pair{&map.minSurfaceLayer(), &dMin}, std::pair{&map.maxSurfaceLayer(), &dMax},
                    std::pair{&map.loiterFloorLayer(), &hMin}, std::pair{&map.loiterCeilingLayer(), &hMax}}) {
                const auto diff = test::compareLayers(*fast, *slow);
                EXPECT_EQ(diff.nanMismatches, 0u)
                    << path << " " << toString(edge) << " " << toString(terrain);
                EXPECT_LE(diff.maxAbs, 1e-3) << path << " " << toString(edge) << " " << toString(terrain);
              }
            }
          }
        }
      }
    }
  }
}

TEST(SafetyMapRealDem, DiskInvariantsHoldOnEveryCell) {
  STP_REQUIRE_SHARED_DEMS();
  for (const auto& path : test::sharedDems()) {
    const ElevationGrid dem = readElevationGrid(path.string());
    for (const auto edge : {MapEdge::kForbid, MapEdge::kIgnore}) {
      SurfaceParameters p;
      p.mapEdge = edge;
      p.terrain = TerrainModel::kSamples;
      p.loiterTest = LoiterTest::kDisk;
      const SafetyMap map(dem, p);
      p.terrain = TerrainModel::kBilinear;
      const SafetyMap conservative(dem, p);
      std::size_t bad = 0;
      for (std::size_t i = 0; i < dem.heights().size(); ++i) {
        const float dMin = map.minSurfaceLayer().data()[i];
        const float dMax = map.maxSurfaceLayer().data()[i];
        const float hMin = map.loiterFloorLayer().data()[i];
        const float hMax = map.loiterCeilingLayer().data()[i];
        if (!std::isnan(hMin) && !(hMin >= dMin)) ++bad;
        if (!std::isnan(hMax) && !(hMax <= dMax)) ++bad;
        if (!std::isnan(dMin) && !std::isnan(dMax) && !(dMax > dMin)) ++bad;
        // the conservative layers are never more permissive than the sampled ones
        const float cMin = conservative.minSurfaceLayer().data()[i];
        const float cMax = conservative.maxSurfaceLayer().data()[i];
        if (!std::isnan(cMin) && !(cMin >= dMin)) ++bad;
        if (!std::isnan(cMax) && !(cMax <= dMax)) ++bad;
        if (conservative.validLoiterMask().data()[i] > map.validLoiterMask().data()[i]) ++bad;
      }
      EXPECT_EQ(bad, 0u) << path << " " << toString(edge);
    }
  }
}

}  // namespace
}  // namespace stp
