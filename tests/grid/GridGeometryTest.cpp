#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "stp/grid/GridGeometry.hpp"

namespace stp {
namespace {

GridGeometry sampleGeometry() { return GridGeometry(1000.0, 5000.0, 10.0, 30, 20); }

TEST(GridGeometry, CellCentresAreHalfACellFromTheCorner) {
  const GridGeometry g = sampleGeometry();
  EXPECT_DOUBLE_EQ(g.cellCentreX(0), 1005.0);
  EXPECT_DOUBLE_EQ(g.cellCentreY(0), 4995.0);
  EXPECT_DOUBLE_EQ(g.cellCentreX(29), 1295.0);
  EXPECT_DOUBLE_EQ(g.cellCentreY(19), 4805.0);
  EXPECT_DOUBLE_EQ(g.fractionalCol(1005.0), 0.0);
  EXPECT_DOUBLE_EQ(g.fractionalRow(4995.0), 0.0);
}

TEST(GridGeometry, BoundsAreTheOuterEdges) {
  const Bounds b = sampleGeometry().bounds();
  EXPECT_DOUBLE_EQ(b.minX, 1000.0);
  EXPECT_DOUBLE_EQ(b.maxX, 1300.0);
  EXPECT_DOUBLE_EQ(b.minY, 4800.0);
  EXPECT_DOUBLE_EQ(b.maxY, 5000.0);
  EXPECT_DOUBLE_EQ(sampleGeometry().centreX(), 1150.0);
  EXPECT_DOUBLE_EQ(sampleGeometry().centreY(), 4900.0);
}

TEST(GridGeometry, CellAtRoundTripsWithCellCentre) {
  const GridGeometry g = sampleGeometry();
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      const auto cell = g.cellAt(g.cellCentreX(c), g.cellCentreY(r));
      ASSERT_TRUE(cell.has_value());
      EXPECT_EQ(cell->col, c);
      EXPECT_EQ(cell->row, r);
    }
  }
}

TEST(GridGeometry, RandomPointsLieInsideTheirCell) {
  const GridGeometry g = sampleGeometry();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> ux(1000.0, 1300.0);
  std::uniform_real_distribution<double> uy(4800.0, 5000.0);
  for (int i = 0; i < 10000; ++i) {
    const double x = ux(rng);
    const double y = uy(rng);
    const auto cell = g.cellAt(x, y);
    ASSERT_TRUE(cell.has_value());
    EXPECT_LE(std::abs(x - g.cellCentreX(cell->col)), 5.0);
    EXPECT_LE(std::abs(y - g.cellCentreY(cell->row)), 5.0);
  }
}

TEST(GridGeometry, OuterEdgesBelongToTheLastCells) {
  const GridGeometry g = sampleGeometry();
  EXPECT_EQ(*g.cellAt(1300.0, 4800.0), (CellIndex{29, 19}));
  EXPECT_EQ(*g.cellAt(1000.0, 5000.0), (CellIndex{0, 0}));
}

TEST(GridGeometry, PointsOffTheGridOrNotFiniteHaveNoCell) {
  const GridGeometry g = sampleGeometry();
  EXPECT_FALSE(g.cellAt(999.999, 4900.0).has_value());
  EXPECT_FALSE(g.cellAt(1300.001, 4900.0).has_value());
  EXPECT_FALSE(g.cellAt(1100.0, 5000.001).has_value());
  EXPECT_FALSE(g.cellAt(1100.0, 4799.999).has_value());
  EXPECT_FALSE(g.cellAt(std::numeric_limits<double>::quiet_NaN(), 4900.0).has_value());
  EXPECT_FALSE(g.cellAt(1100.0, std::numeric_limits<double>::infinity()).has_value());
}

TEST(GridGeometry, LinearIndexIsRowMajorFromTheNorth) {
  const GridGeometry g = sampleGeometry();
  EXPECT_EQ(g.linearIndex({0, 0}), 0u);
  EXPECT_EQ(g.linearIndex({5, 0}), 5u);
  EXPECT_EQ(g.linearIndex({0, 1}), 30u);
  EXPECT_EQ(g.linearIndex({29, 19}), 599u);
  EXPECT_EQ(g.cellCount(), 600u);
}

TEST(GridGeometry, RejectsDegenerateParameters) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(GridGeometry(0.0, 0.0, 0.0, 10, 10), InvalidArgumentError);
  EXPECT_THROW(GridGeometry(0.0, 0.0, -1.0, 10, 10), InvalidArgumentError);
  EXPECT_THROW(GridGeometry(0.0, 0.0, nan, 10, 10), InvalidArgumentError);
  EXPECT_THROW(GridGeometry(nan, 0.0, 1.0, 10, 10), InvalidArgumentError);
  EXPECT_THROW(GridGeometry(0.0, 0.0, 1.0, 0, 10), InvalidArgumentError);
  EXPECT_THROW(GridGeometry(0.0, 0.0, 1.0, 10, -1), InvalidArgumentError);
  try {
    GridGeometry(0.0, 0.0, -2.0, 10, 10);
    FAIL() << "expected an exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(std::string(e.what()).find("cell size"), std::string::npos);
  }
}

}  // namespace
}  // namespace stp
