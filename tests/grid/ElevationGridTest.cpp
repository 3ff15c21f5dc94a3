#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "stp/grid/ElevationGrid.hpp"

namespace stp {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

/// h = a + b x + c y, sampled at cell centres: bilinear interpolation reproduces it exactly.
ElevationGrid planeGrid(double a, double b, double c, std::ptrdiff_t cols = 40, std::ptrdiff_t rows = 30) {
  const GridGeometry g(500.0, 900.0, 2.5, cols, rows);
  FloatGrid heights(g);
  for (std::ptrdiff_t r = 0; r < rows; ++r) {
    for (std::ptrdiff_t col = 0; col < cols; ++col) {
      heights(col, r) =
          static_cast<float>(a + b * (g.cellCentreX(col) - 500.0) + c * (g.cellCentreY(r) - 900.0));
    }
  }
  return ElevationGrid(std::move(heights));
}

TEST(ElevationGrid, BilinearIsExactOnPlanesBetweenCentres) {
  // Coefficients chosen so every sample is exactly representable in float.
  const ElevationGrid dem = planeGrid(1000.0, 0.5, -0.25);
  const GridGeometry& g = dem.geometry();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(g.cellCentreX(0), g.cellCentreX(g.cols() - 1));
  std::uniform_real_distribution<double> uy(g.cellCentreY(g.rows() - 1), g.cellCentreY(0));
  for (int i = 0; i < 20000; ++i) {
    const double x = ux(rng);
    const double y = uy(rng);
    EXPECT_NEAR(dem.height(x, y), 1000.0 + 0.5 * (x - 500.0) - 0.25 * (y - 900.0), 1e-9);
  }
}

TEST(ElevationGrid, BilinearMatchesSamplesAtCentres) {
  const ElevationGrid dem = planeGrid(1200.0, 1.0, 2.0);
  const GridGeometry& g = dem.geometry();
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      EXPECT_EQ(dem.height(g.cellCentreX(c), g.cellCentreY(r)), dem.heightAt({c, r}));
    }
  }
}

TEST(ElevationGrid, OuterHalfCellIsClampedToTheEdgeSample) {
  const ElevationGrid dem = planeGrid(1000.0, 0.5, 0.0);
  const GridGeometry& g = dem.geometry();
  const double y = g.cellCentreY(3);
  EXPECT_DOUBLE_EQ(dem.height(g.bounds().minX, y), dem.heightAt({0, 3}));
  EXPECT_DOUBLE_EQ(dem.height(g.bounds().maxX, y), dem.heightAt({g.cols() - 1, 3}));
}

TEST(ElevationGrid, StatsCountNodataAndSpanKnownHeights) {
  FloatGrid heights(GridGeometry(0.0, 100.0, 10.0, 10, 10), 500.0f);
  heights(2, 3) = kNan;
  heights(7, 7) = kNan;
  heights(0, 0) = 400.0f;
  heights(9, 9) = 900.0f;
  const ElevationGrid dem(std::move(heights));
  EXPECT_EQ(dem.stats().validCells, 98u);
  EXPECT_EQ(dem.stats().nodataCells, 2u);
  EXPECT_DOUBLE_EQ(dem.stats().minHeight, 400.0);
  EXPECT_DOUBLE_EQ(dem.stats().maxHeight, 900.0);
  EXPECT_DOUBLE_EQ(dem.stats().nodataShare(), 0.02);
  EXPECT_FALSE(dem.hasData({2, 3}));
  EXPECT_TRUE(dem.hasData({3, 3}));
}

TEST(ElevationGrid, QueryNextToNodataIsNodataEvenAtZeroWeight) {
  FloatGrid heights(GridGeometry(0.0, 100.0, 10.0, 10, 10), 500.0f);
  heights(5, 5) = kNan;
  const ElevationGrid dem(std::move(heights));
  const GridGeometry& g = dem.geometry();
  // Exactly on the centre of the neighbour (4, 5): the nodata cell carries weight 0 there.
  EXPECT_THROW(dem.height(g.cellCentreX(4) + 1e-9, g.cellCentreY(5)), NodataError);
  EXPECT_THROW(dem.heightAt({5, 5}), NodataError);
  EXPECT_FALSE(dem.tryHeight(g.cellCentreX(5), g.cellCentreY(5)).has_value());
  // Two cells away the value is known.
  EXPECT_DOUBLE_EQ(dem.height(g.cellCentreX(2), g.cellCentreY(2)), 500.0);
}

TEST(ElevationGrid, OffMapAndNonFiniteQueriesThrowOffMap) {
  const ElevationGrid dem = planeGrid(1000.0, 0.0, 0.0);
  const Bounds b = dem.geometry().bounds();
  EXPECT_THROW(dem.height(b.minX - 0.01, b.minY + 1.0), OffMapError);
  EXPECT_THROW(dem.height(b.maxX + 0.01, b.minY + 1.0), OffMapError);
  EXPECT_THROW(dem.height(std::numeric_limits<double>::quiet_NaN(), b.minY + 1.0), OffMapError);
  EXPECT_THROW(dem.heightAt({-1, 0}), OffMapError);
  EXPECT_THROW(dem.heightAt({0, dem.geometry().rows()}), OffMapError);
}

TEST(ElevationGrid, InfiniteHeightIsRefused) {
  FloatGrid heights(GridGeometry(0.0, 100.0, 10.0, 4, 4), 500.0f);
  heights(1, 2) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(ElevationGrid(std::move(heights)), InvalidArgumentError);
}

TEST(ElevationGrid, SingleCellGridIsConstant) {
  const ElevationGrid dem(FloatGrid(GridGeometry(0.0, 10.0, 10.0, 1, 1), 321.0f));
  EXPECT_DOUBLE_EQ(dem.height(0.0, 0.0), 321.0);
  EXPECT_DOUBLE_EQ(dem.height(7.0, 3.0), 321.0);
}

TEST(ElevationGrid, GridRefusesAValueCountThatDoesNotMatch) {
  EXPECT_THROW(FloatGrid(GridGeometry(0.0, 10.0, 1.0, 3, 3), std::vector<float>(8, 0.0f)),
               InvalidArgumentError);
}

TEST(ElevationGrid, ReshapedGridTakesTheNewGeometryInItsOwnStorage) {
  FloatGrid layer(GridGeometry(0.0, 10.0, 1.0, 4, 3), 5.0f);
  const float* storage = layer.data();
  layer.reshape(GridGeometry(100.0, 50.0, 1.0, 2, 3));  // smaller: the same storage, values kept
  EXPECT_EQ(layer.geometry(), GridGeometry(100.0, 50.0, 1.0, 2, 3));
  EXPECT_EQ(layer.size(), 6u);
  EXPECT_EQ(layer.data(), storage);
  EXPECT_EQ(layer(1, 2), 5.0f);
  layer.reshape(GridGeometry(0.0, 10.0, 1.0, 4, 3));  // back within the capacity: no reallocation
  EXPECT_EQ(layer.size(), 12u);
  EXPECT_EQ(layer.data(), storage);
  EXPECT_EQ(layer(3, 2), 0.0f);  // a new cell holds T{}
}

}  // namespace
}  // namespace stp
