#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"

namespace stp {
namespace {

GridGeometry grid(std::ptrdiff_t cols = 61, std::ptrdiff_t rows = 41, double cell = 10.0) {
  return GridGeometry(2600000.0, 1200000.0, cell, cols, rows);
}

/// Offset of a cell centre from the grid centre.
double dxOf(const GridGeometry& g, std::ptrdiff_t c) { return g.cellCentreX(c) - g.centreX(); }
double dyOf(const GridGeometry& g, std::ptrdiff_t r) { return g.cellCentreY(r) - g.centreY(); }

TEST(SyntheticTerrain, FlatIsConstant) {
  const ElevationGrid dem = makeTerrain(grid(), FlatTerrain{1234.5});
  EXPECT_DOUBLE_EQ(dem.stats().minHeight, 1234.5);
  EXPECT_DOUBLE_EQ(dem.stats().maxHeight, 1234.5);
}

TEST(SyntheticTerrain, InclinedPlaneRisesAlongItsHeading) {
  const double slope = 0.3;
  const double heading = 0.7;
  const GridGeometry g = grid();
  const ElevationGrid dem = makeTerrain(g, InclinedPlane{1000.0, slope, heading});
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      const double along = dxOf(g, c) * std::cos(heading) + dyOf(g, r) * std::sin(heading);
      EXPECT_NEAR(dem.heights()(c, r), 1000.0 + std::tan(slope) * along, 1e-3);
    }
  }
}

TEST(SyntheticTerrain, ConePeakAndFlankFollowTheSlope) {
  const GridGeometry g = grid(61, 61);
  const Cone cone{1000.0, 1200.0, 0.6};  // foot at 292 m, corners at 424 m
  const ElevationGrid dem = makeTerrain(g, cone);
  EXPECT_FLOAT_EQ(dem.heights()(30, 30), 1200.0f);  // the centre cell holds the apex
  EXPECT_NEAR(dem.heights()(35, 30), 1200.0 - std::tan(0.6) * 50.0, 1e-3);
  EXPECT_FLOAT_EQ(dem.heights()(0, 0), 1000.0f);  // plain beyond the foot
}

TEST(SyntheticTerrain, VValleyIsSymmetricAboutItsAxis) {
  const GridGeometry g = grid(61, 41);
  const ElevationGrid dem = makeTerrain(g, VValley{900.0, 0.5, kPi / 2.0});
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      EXPECT_NEAR(dem.heights()(c, r), 900.0 + std::tan(0.5) * std::abs(dxOf(g, c)), 1e-3);
    }
  }
}

TEST(SyntheticTerrain, VerticalStepJumpsAtItsOffset) {
  const GridGeometry g = grid(60, 10);
  const ElevationGrid dem = makeTerrain(g, VerticalStep{1000.0, 1250.0, 0.0});
  EXPECT_FLOAT_EQ(dem.heights()(29, 5), 1000.0f);
  EXPECT_FLOAT_EQ(dem.heights()(30, 5), 1250.0f);
}

TEST(SyntheticTerrain, AlpineIsDeterministicPerSeed) {
  const GridGeometry g = grid(120, 100, 20.0);
  const ElevationGrid a = makeTerrain(g, AlpineTerrain{7});
  const ElevationGrid b = makeTerrain(g, AlpineTerrain{7});
  const ElevationGrid c = makeTerrain(g, AlpineTerrain{8});
  EXPECT_EQ(a.heights().values(), b.heights().values());
  EXPECT_NE(a.heights().values(), c.heights().values());
}

TEST(SyntheticTerrain, AlpineHasFlatFloorsAndFlanksSteeperThanTheClimbLimit) {
  const GridGeometry g = grid(300, 300, 10.0);
  const ElevationGrid dem = makeTerrain(g, AlpineTerrain{7});
  const double climbLimit = std::tan(8.6 * kPi / 180.0);
  std::size_t steep = 0;
  std::size_t gentle = 0;
  std::size_t total = 0;
  for (std::ptrdiff_t r = 1; r + 1 < g.rows(); ++r) {
    for (std::ptrdiff_t c = 1; c + 1 < g.cols(); ++c) {
      const double sx = (dem.heights()(c + 1, r) - dem.heights()(c - 1, r)) / 20.0;
      const double sy = (dem.heights()(c, r + 1) - dem.heights()(c, r - 1)) / 20.0;
      const double s = std::hypot(sx, sy);
      steep += s > climbLimit ? 1 : 0;
      gentle += s < 0.05 ? 1 : 0;
      ++total;
    }
  }
  EXPECT_GT(static_cast<double>(steep) / static_cast<double>(total), 0.3);
  EXPECT_GT(static_cast<double>(gentle) / static_cast<double>(total), 0.1);
  EXPECT_GT(dem.stats().maxHeight - dem.stats().minHeight, 500.0);
}

TEST(SyntheticTerrain, ParametersOutsideTheirRangeAreRefused) {
  const GridGeometry g = grid(4, 4);
  EXPECT_THROW(makeTerrain(g, InclinedPlane{1000.0, kPi / 2.0, 0.0}), InvalidArgumentError);
  EXPECT_THROW(makeTerrain(g, InclinedPlane{1000.0, -0.1, 0.0}), InvalidArgumentError);
  EXPECT_THROW(makeTerrain(g, Cone{1000.0, 1200.0, 0.0}), InvalidArgumentError);
  EXPECT_THROW(makeTerrain(g, FlatTerrain{std::nan("")}), InvalidArgumentError);
  EXPECT_THROW(makeTerrain(g, AlpineTerrain{1, 1500.0, -5.0}), InvalidArgumentError);
}

TEST(SyntheticTerrain, ATileIsTheSameCellsOfTheWholeTerrainBitForBit) {
  // An origin and cell size whose sums round: a tile's positions must still be the map's.
  const GridGeometry map(2600000.7, 1200000.1, 0.3, 97, 61);
  const std::vector<TerrainShape> shapes{FlatTerrain{}, InclinedPlane{}, Cone{},
                                         VValley{},     VerticalStep{},  AlpineTerrain{}};
  const CellRect rect{33, 17, 41, 29};
  for (const TerrainShape& shape : shapes) {
    const FloatGrid whole = makeTerrain(map, shape).heights();
    const FloatGrid tile = makeTerrain(map, shape, rect).heights();
    ASSERT_EQ(tile.geometry(), subGeometry(map, rect));
    for (std::ptrdiff_t r = 0; r < rect.rows; ++r) {
      for (std::ptrdiff_t c = 0; c < rect.cols; ++c) {
        ASSERT_EQ(tile(c, r), whole(rect.col + c, rect.row + r)) << shape.index() << " " << c << " " << r;
      }
    }
  }
  EXPECT_THROW(makeTerrain(map, FlatTerrain{}, CellRect{90, 0, 8, 1}), InvalidArgumentError);
  EXPECT_THROW(makeTerrain(map, FlatTerrain{}, CellRect{0, 0, 0, 1}), InvalidArgumentError);
}

}  // namespace
}  // namespace stp
