#include "stp/surfaces/SafetyTiling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "SurfaceTestSupport.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/surfaces/SafetyMap.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

constexpr float kNanF = std::numeric_limits<float>::quiet_NaN();

std::string describe(const SurfaceParameters& p) {
  return std::string(toString(p.mapEdge)) + "/" + toString(p.terrain) + "/" + toString(p.loiterTest) + " d " +
         std::to_string(p.minClearance) + ".." + std::to_string(p.maxClearance) + " R " +
         std::to_string(p.loiterRadius);
}

/// Every combination of the three modes on the given lengths.
std::vector<SurfaceParameters> everyMode(double dMin, double dMax, double radius) {
  std::vector<SurfaceParameters> out;
  for (const auto edge : {MapEdge::kForbid, MapEdge::kIgnore}) {
    for (const auto terrain : {TerrainModel::kSamples, TerrainModel::kBilinear}) {
      for (const auto loiter : {LoiterTest::kDisk, LoiterTest::kRing}) {
        SurfaceParameters p;
        p.minClearance = dMin;
        p.maxClearance = dMax;
        p.loiterRadius = radius;
        p.mapEdge = edge;
        p.terrain = terrain;
        p.loiterTest = loiter;
        out.push_back(p);
      }
    }
  }
  return out;
}

/// Same georeference and the same bytes (NaN payloads and signed zeros included).
template <typename T>
::testing::AssertionResult sameBits(const Grid<T>& a, const Grid<T>& b) {
  if (a.geometry() != b.geometry()) return ::testing::AssertionFailure() << "georeferences differ";
  if (std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) != 0) {
    for (std::ptrdiff_t r = 0; r < a.rows(); ++r) {
      for (std::ptrdiff_t c = 0; c < a.cols(); ++c) {
        if (std::memcmp(&a.row(r)[c], &b.row(r)[c], sizeof(T)) != 0) {
          return ::testing::AssertionFailure()
                 << "first difference at cell (" << c << ", " << r << "): " << +a(c, r) << " vs " << +b(c, r);
        }
      }
    }
  }
  return ::testing::AssertionSuccess();
}

/// Computes every tile of `tiling` alone, from a copy of its window only, and checks each layer of
/// it against the same rectangle of the whole-map layers. The tiles share one scratch, as a
/// worker's do (windows of several sizes and places in turn).
void expectTilesEqualTheWholeMap(const ElevationGrid& dem, const SafetyMap& whole, const SafetyTiling& tiling,
                                 const std::string& what) {
  SafetyTiling::Scratch scratch;
  std::size_t validCount = 0;
  for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
    for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) {
      const CellRect w = tiling.window({i, j});
      const CellRect t = tiling.tile({i, j});
      const ElevationGrid heights = test::window(dem, w.col, w.row, w.cols, w.rows);
      const SafetyLayers layers = tiling.computeTile({i, j}, heights, scratch);
      const std::string where = what + " tile size " + std::to_string(tiling.tileSize()) + " tile (" +
                                std::to_string(i) + ", " + std::to_string(j) + ")";
      ASSERT_TRUE(sameBits(layers.minSurface, cropGrid(whole.minSurfaceLayer(), t))) << where << " D-";
      ASSERT_TRUE(sameBits(layers.maxSurface, cropGrid(whole.maxSurfaceLayer(), t))) << where << " D+";
      ASSERT_TRUE(sameBits(layers.loiterFloor, cropGrid(whole.loiterFloorLayer(), t))) << where << " H-";
      ASSERT_TRUE(sameBits(layers.loiterCeiling, cropGrid(whole.loiterCeilingLayer(), t))) << where << " H+";
      ASSERT_TRUE(sameBits(layers.loiterAltitude, cropGrid(whole.loiterAltitudeLayer(), t))) << where;
      ASSERT_TRUE(sameBits(layers.validLoiter, cropGrid(whole.validLoiterMask(), t))) << where;
      validCount += layers.validLoiterCount;
    }
  }
  EXPECT_EQ(validCount, whole.validLoiterCount()) << what;
}

/// An alpine landscape with nodata holes of a few cells, a hole on the map edge included.
ElevationGrid alpineWithHoles(long cols, long rows, double cellSize) {
  const ElevationGrid clean =
      makeTerrain(test::localGeometry(cols, rows, cellSize), AlpineTerrain{7, 1500.0, 600.0});
  FloatGrid heights = clean.heights();
  const long holes[][3] = {
      {cols / 3, rows / 2, 2}, {cols - 6, 4, 1}, {0, rows - 9, 3}, {cols / 2, rows / 5, 0}};
  for (const auto& h : holes) {
    for (long r = std::max(0L, h[1] - h[2]); r <= std::min(rows - 1, h[1] + h[2]); ++r) {
      for (long c = std::max(0L, h[0] - h[2]); c <= std::min(cols - 1, h[0] + h[2]); ++c)
        heights(c, r) = kNanF;
    }
  }
  return ElevationGrid(std::move(heights));
}

// --- The tile grid ---------------------------------------------------------------------------

TEST(SafetyTiling, TilesCoverTheMapOnceAndWindowsAreTheTilePlusTheHaloClippedToTheMap) {
  const GridGeometry map = test::localGeometry(103, 61, 10.0);
  for (const std::ptrdiff_t size : {1, 7, 20, 61, 103, 500}) {
    const SafetyTiling tiling(map, SurfaceParameters{}, size);
    EXPECT_EQ(tiling.tileColumns(), (103 + size - 1) / size);
    EXPECT_EQ(tiling.tileRows(), (61 + size - 1) / size);
    std::vector<int> covered(map.cellCount(), 0);
    for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
      for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) {
        const CellRect t = tiling.tile({i, j});
        const CellRect w = tiling.window({i, j});
        EXPECT_EQ(t.col, i * size);
        EXPECT_EQ(t.row, j * size);
        EXPECT_TRUE(t.cols == size || t.col + t.cols == 103);
        EXPECT_TRUE(t.rows == size || t.row + t.rows == 61);
        EXPECT_EQ(w.col, std::max<std::ptrdiff_t>(0, t.col - tiling.halo()));
        EXPECT_EQ(w.row, std::max<std::ptrdiff_t>(0, t.row - tiling.halo()));
        EXPECT_EQ(w.col + w.cols, std::min<std::ptrdiff_t>(103, t.col + t.cols + tiling.halo()));
        EXPECT_EQ(w.row + w.rows, std::min<std::ptrdiff_t>(61, t.row + t.rows + tiling.halo()));
        for (std::ptrdiff_t r = t.row; r < t.row + t.rows; ++r) {
          for (std::ptrdiff_t c = t.col; c < t.col + t.cols; ++c)
            ++covered[static_cast<std::size_t>(r * 103 + c)];
        }
        const GridGeometry g = subGeometry(map, t);
        EXPECT_EQ(g.originX(), map.originX() + static_cast<double>(t.col) * 10.0);
        EXPECT_EQ(g.originY(), map.originY() - static_cast<double>(t.row) * 10.0);
      }
    }
    EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int n) { return n == 1; })) << size;
  }
}

TEST(SafetyTiling, RefusesABadTileSizeAnIndexOffTheGridAndHeightsOfAnotherWindow) {
  const ElevationGrid dem = test::randomTerrain(60, 50, 10.0, 3, 8.0, 0.0);
  EXPECT_THROW(SafetyTiling(dem.geometry(), SurfaceParameters{}, 0), InvalidArgumentError);
  SurfaceParameters bad;
  bad.minClearance = 200.0;
  EXPECT_THROW(SafetyTiling(dem.geometry(), bad, 16), InvalidArgumentError);
  SurfaceParameters huge;
  huge.maxClearance = 20000.0;
  EXPECT_THROW(SafetyTiling(dem.geometry(), huge, 16), ResourceLimitError);
  const SafetyTiling tiling(dem.geometry(), SurfaceParameters{}, 16);
  EXPECT_THROW(tiling.tile({4, 0}), OffMapError);
  EXPECT_THROW(tiling.window({0, -1}), OffMapError);
  EXPECT_THROW(tiling.computeTile({0, 4}, dem), OffMapError);
  // the whole map is not the window of tile (1, 1), nor is a window shifted by a cell
  EXPECT_THROW(tiling.computeTile({1, 1}, dem), InvalidArgumentError);
  const CellRect w = tiling.window({1, 1});
  EXPECT_THROW(tiling.computeTile({1, 1}, test::window(dem, w.col + 1, w.row, w.cols, w.rows)),
               InvalidArgumentError);
  EXPECT_THROW(subGeometry(dem.geometry(), CellRect{50, 0, 11, 5}), InvalidArgumentError);
  EXPECT_THROW(subGeometry(dem.geometry(), CellRect{0, 0, 0, 5}), InvalidArgumentError);
}

// --- The halo --------------------------------------------------------------------------------

/// The largest Chebyshev distance from `centre` of a cell where `changed(c, r)` holds.
template <typename Changed>
std::ptrdiff_t observedReach(const GridGeometry& g, CellIndex centre, const Changed& changed) {
  std::ptrdiff_t reach = -1;
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      if (changed(c, r))
        reach = std::max(reach, std::max(std::abs(c - centre.col), std::abs(r - centre.row)));
    }
  }
  return reach;
}

TEST(SafetyTiling, HaloIsTheObservedReachOfTheLayersNeitherMoreNorLess) {
  // The halo is derived from the stencils (SafetyTiling.cpp); here each reach is observed on the
  // layers themselves, from a single cell, far from the map edges:
  //   e-  : cells whose D- a single nodata cell makes unknown (Forbid),
  //   e- + eL : cells whose H- it makes unknown (the floor chain),
  //   e+  : cells where a single known sample in unknown ground gives a known D+.
  // The halo must be eL + max(e-, e+) exactly: a smaller one misses a dependency, a larger one
  // costs work for nothing.
  std::vector<SurfaceParameters> cases = everyMode(50.0, 120.0, 66.67);
  for (const auto& p : everyMode(100.0, 110.0, 30.0)) cases.push_back(p);  // e- > e+ when bilinear
  for (const double cellSize : {10.0, 7.0}) {
    for (SurfaceParameters p : cases) {
      p.mapEdge = MapEdge::kForbid;  // the observation needs absorbing unknowns; the reach is the same
      const std::ptrdiff_t halo = safetyLayerHalo(p, cellSize);
      const long n = 6 * halo + 9;  // the map edges' own unknowns stay beyond 2 halo of the centre
      const CellIndex centre{n / 2, n / 2};
      FloatGrid flat(test::localGeometry(n, n, cellSize), 1000.0f);
      flat(centre.col, centre.row) = kNanF;
      const SafetyMap holed(ElevationGrid(flat), p);
      const auto nanAt = [](const FloatGrid& layer) {
        return [&layer](std::ptrdiff_t c, std::ptrdiff_t r) { return std::isnan(layer(c, r)); };
      };
      const auto near = [&](std::ptrdiff_t c, std::ptrdiff_t r) {
        return std::max(std::abs(c - centre.col), std::abs(r - centre.row)) <= 2 * halo;
      };
      const FloatGrid& dMin = holed.minSurfaceLayer();
      const FloatGrid& hMin = holed.loiterFloorLayer();
      const std::ptrdiff_t floorReach =
          observedReach(flat.geometry(), centre,
                        [&](std::ptrdiff_t c, std::ptrdiff_t r) { return near(c, r) && nanAt(dMin)(c, r); });
      const std::ptrdiff_t floorChain =
          observedReach(flat.geometry(), centre,
                        [&](std::ptrdiff_t c, std::ptrdiff_t r) { return near(c, r) && nanAt(hMin)(c, r); });
      FloatGrid lone(flat.geometry(), kNanF);
      lone(centre.col, centre.row) = 1000.0f;
      const SafetyMap alone(ElevationGrid(lone), p);
      const FloatGrid& dMax = alone.maxSurfaceLayer();
      const std::ptrdiff_t ceilingReach =
          observedReach(flat.geometry(), centre,
                        [&](std::ptrdiff_t c, std::ptrdiff_t r) { return !std::isnan(dMax(c, r)); });
      const std::ptrdiff_t loiterReach = floorChain - floorReach;
      EXPECT_GT(floorReach, 0) << describe(p);
      EXPECT_GT(loiterReach, 0) << describe(p);
      EXPECT_EQ(halo, loiterReach + std::max(floorReach, ceilingReach)) << describe(p) << " g " << cellSize;
      if (p.minClearance == 100.0 && p.terrain == TerrainModel::kBilinear) {
        EXPECT_GT(floorReach, ceilingReach) << describe(p);
      }
    }
  }
}

// --- Tiled = whole, bit for bit --------------------------------------------------------------

TEST(SafetyTiling, TiledLayersEqualTheWholeMapBitForBitInEveryModeAndTileSize) {
  // Random rough ground with scattered nodata cells, alpine ground with nodata holes (one on the
  // map edge), and known samples scattered in unknown ground, where a layer value often hangs on
  // a single sample at the very reach of its stencil (which a halo one cell short would miss);
  // tile sizes below the halo (16 to 17 cells here), not dividing the map, and bigger than it.
  const ElevationGrid rough = test::randomTerrain(83, 61, 10.0, 11, 12.0, 0.01);
  const ElevationGrid alpine = alpineWithHoles(90, 70, 10.0);
  const ElevationGrid sparse = test::randomTerrain(83, 61, 10.0, 13, 40.0, 0.99);
  std::vector<SurfaceParameters> cases = everyMode(50.0, 120.0, 66.67);
  for (const auto& p : everyMode(100.0, 110.0, 30.0)) cases.push_back(p);  // the floor's reach decides
  for (const ElevationGrid* dem : {&rough, &alpine, &sparse}) {
    for (const SurfaceParameters& p : cases) {
      const SafetyMap whole(*dem, p);
      for (const std::ptrdiff_t size : {6, 17, 32, 90}) {
        expectTilesEqualTheWholeMap(*dem, whole, SafetyTiling(dem->geometry(), p, size), describe(p));
      }
    }
  }
}

// Two terrains: the floor layers are those of the upper terrain, the ceiling layers those of the
// lower one, the loiters follow from them; tiled equals whole, and one grid given twice is the
// one-DEM map bit for bit.
TEST(SafetyTiling, TwoTerrainsTakeTheFloorFromTheUpperAndTheCeilingFromTheLower) {
  const ElevationGrid alpine = alpineWithHoles(90, 70, 10.0);
  const ElevationGrid rough = test::randomTerrain(90, 70, 10.0, 17, 12.0, 0.01);
  // upper >= lower where both are known: the alpine ground raised by the rough one's relief.
  FloatGrid raised = alpine.heights();
  for (std::size_t i = 0; i < raised.size(); ++i) {
    raised.data()[i] += std::abs(rough.heights().data()[i] - static_cast<float>(rough.stats().minHeight));
  }
  const ElevationGrid upper(std::move(raised));
  const ElevationGrid& lower = alpine;
  for (const SurfaceParameters& p : everyMode(50.0, 120.0, 66.67)) {
    const SafetyMap both(upper, lower, p);
    const SafetyMap fromUpper(upper, p);
    const SafetyMap fromLower(lower, p);
    ASSERT_TRUE(sameBits(both.minSurfaceLayer(), fromUpper.minSurfaceLayer())) << describe(p);
    ASSERT_TRUE(sameBits(both.loiterFloorLayer(), fromUpper.loiterFloorLayer())) << describe(p);
    ASSERT_TRUE(sameBits(both.maxSurfaceLayer(), fromLower.maxSurfaceLayer())) << describe(p);
    ASSERT_TRUE(sameBits(both.loiterCeilingLayer(), fromLower.loiterCeilingLayer())) << describe(p);
    std::size_t valid = 0;
    for (std::size_t i = 0; i < both.validLoiterMask().size(); ++i) {
      const bool inside = both.loiterCeilingLayer().data()[i] > both.loiterFloorLayer().data()[i];
      ASSERT_EQ(both.validLoiterMask().data()[i] != 0, inside) << describe(p) << " cell " << i;
      valid += inside ? 1 : 0;
    }
    EXPECT_EQ(valid, both.validLoiterCount());
    // A raised floor never widens the band: fewer loiters than on the lower ground alone.
    EXPECT_LT(both.validLoiterCount(), fromLower.validLoiterCount()) << describe(p);
    const SafetyTiling tiling(lower.geometry(), p, 17);
    SafetyTiling::Scratch scratch;
    for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
      for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) {
        const CellRect w = tiling.window({i, j});
        const CellRect t = tiling.tile({i, j});
        const SafetyLayers layers =
            tiling.computeTile({i, j}, test::window(upper, w.col, w.row, w.cols, w.rows),
                               test::window(lower, w.col, w.row, w.cols, w.rows), scratch);
        ASSERT_TRUE(sameBits(layers.minSurface, cropGrid(both.minSurfaceLayer(), t))) << describe(p);
        ASSERT_TRUE(sameBits(layers.maxSurface, cropGrid(both.maxSurfaceLayer(), t))) << describe(p);
        ASSERT_TRUE(sameBits(layers.loiterAltitude, cropGrid(both.loiterAltitudeLayer(), t))) << describe(p);
        ASSERT_TRUE(sameBits(layers.validLoiter, cropGrid(both.validLoiterMask(), t))) << describe(p);
      }
    }
  }
  const SurfaceParameters p;
  const SafetyMap twice(alpine, alpine, p);
  const SafetyMap once(alpine, p);
  EXPECT_TRUE(sameBits(twice.minSurfaceLayer(), once.minSurfaceLayer()));
  EXPECT_TRUE(sameBits(twice.maxSurfaceLayer(), once.maxSurfaceLayer()));
  EXPECT_TRUE(sameBits(twice.loiterAltitudeLayer(), once.loiterAltitudeLayer()));
  // Two grids of different georeference are refused.
  const ElevationGrid shifted = test::window(alpine, 1, 0, 89, 70);
  EXPECT_THROW(SafetyMap(shifted, test::window(alpine, 0, 0, 89, 70), p), InvalidArgumentError);
  EXPECT_THROW(TerrainEnvelope(shifted, alpine), InvalidArgumentError);
  const SafetyTiling tiling(alpine.geometry(), p, 30);
  SafetyTiling::Scratch scratch;
  const CellRect w = tiling.window({0, 0});
  EXPECT_THROW(tiling.computeTile({0, 0}, test::window(alpine, w.col, w.row, w.cols, w.rows),
                                  test::window(alpine, w.col + 1, w.row, w.cols, w.rows), scratch),
               InvalidArgumentError);
}

TEST(SafetyTiling, SingleCellTilesEqualTheWholeMap) {
  const ElevationGrid dem = test::randomTerrain(40, 31, 10.0, 5, 15.0, 0.02);
  const SurfaceParameters p;
  const SafetyMap whole(dem, p);
  expectTilesEqualTheWholeMap(dem, whole, SafetyTiling(dem.geometry(), p, 1), describe(p));
}

TEST(SafetyTiling, LargeLoiterStencilsAndThreadsGiveTheSameBits) {
  // A disk of 40 cells is reduced by running extrema (not the brute force), whose blocks align to
  // each window's first column: the tiles must still match. Threads split rows, not cells.
  const ElevationGrid dem = test::randomTerrain(190, 150, 1.0, 23, 1.5, 0.005);
  for (const auto test : {LoiterTest::kDisk, LoiterTest::kRing}) {
    SurfaceParameters p;
    p.minClearance = 10.0;
    p.maxClearance = 20.0;
    p.loiterRadius = 40.0;
    p.loiterTest = test;
    const SafetyMap whole(dem, p);
    p.threads = 2;
    expectTilesEqualTheWholeMap(dem, whole, SafetyTiling(dem.geometry(), p, 45), describe(p));
  }
}

TEST(SafetyTiling, OneTileComputedAloneEqualsTheSameTileOfTheWholeMap) {
  const ElevationGrid dem = alpineWithHoles(120, 100, 10.0);
  const SurfaceParameters p;
  const SafetyTiling tiling(dem.geometry(), p, 40);
  const TileIndex index{1, 1};
  const CellRect w = tiling.window(index);
  const CellRect t = tiling.tile(index);
  // As a windowed read may return it: the origin a rounding away from the map's, another CRS text.
  const GridGeometry& g = dem.geometry();
  FloatGrid heights(GridGeometry(std::nextafter(g.originX() + static_cast<double>(w.col) * 10.0, 1e9),
                                 g.originY() - static_cast<double>(w.row) * 10.0, 10.0, w.cols, w.rows,
                                 "LOCAL"));
  for (long r = 0; r < w.rows; ++r) {
    for (long c = 0; c < w.cols; ++c) heights(c, r) = dem.heights()(w.col + c, w.row + r);
  }
  const SafetyLayers alone = tiling.computeTile(index, ElevationGrid(std::move(heights)));
  const SafetyMap whole(dem, p);
  EXPECT_EQ(alone.minSurface.geometry(), subGeometry(g, t));
  EXPECT_TRUE(sameBits(alone.minSurface, cropGrid(whole.minSurfaceLayer(), t)));
  EXPECT_TRUE(sameBits(alone.maxSurface, cropGrid(whole.maxSurfaceLayer(), t)));
  EXPECT_TRUE(sameBits(alone.loiterFloor, cropGrid(whole.loiterFloorLayer(), t)));
  EXPECT_TRUE(sameBits(alone.loiterCeiling, cropGrid(whole.loiterCeilingLayer(), t)));
  EXPECT_TRUE(sameBits(alone.loiterAltitude, cropGrid(whole.loiterAltitudeLayer(), t)));
  EXPECT_TRUE(sameBits(alone.validLoiter, cropGrid(whole.validLoiterMask(), t)));
  EXPECT_GT(alone.validLoiterCount, 0u);
}

TEST(SafetyTilingRealDem, TiledLayersEqualTheWholeMapOnEverySharedDem) {
  STP_REQUIRE_SHARED_DEMS();
  SurfaceParameters paper;
  paper.mapEdge = MapEdge::kIgnore;
  paper.terrain = TerrainModel::kSamples;
  paper.loiterTest = LoiterTest::kDisk;
  for (const auto& path : test::sharedDems()) {
    const ElevationGrid full = readElevationGrid(path.string());
    // A corner region (two map edges) of at most 160 x 140 cells keeps the test fast.
    const long cols = std::min<long>(160, full.geometry().cols());
    const long rows = std::min<long>(140, full.geometry().rows());
    const ElevationGrid dem = test::window(full, full.geometry().cols() - cols, 0, cols, rows);
    for (const SurfaceParameters& p : {SurfaceParameters{}, paper}) {
      const SafetyMap whole(dem, p);
      for (const std::ptrdiff_t size : {9, 64}) {
        expectTilesEqualTheWholeMap(dem, whole, SafetyTiling(dem.geometry(), p, size),
                                    path.stem().string() + " " + describe(p));
      }
    }
  }
}

}  // namespace
}  // namespace stp
