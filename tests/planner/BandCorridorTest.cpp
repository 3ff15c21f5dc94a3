#include "planner/BandCorridor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"

namespace stp {
namespace {

using detail::CoarseBand;
using detail::findCorridor;

constexpr double kDeg = kPi / 180.0;
const double kGradient = std::tan(8.6 * kDeg);

SafetyMap mapOf(const GridGeometry& g, const TerrainShape& shape) {
  return SafetyMap(makeTerrain(g, shape), SurfaceParameters{});
}

/// A state in the middle of the band at (x, y).
DubinsState midBand(const SafetyMap& map, double x, double y) {
  return {x, y, 0.5 * (map.minSurface(x, y) + map.maxSurface(x, y)), 0.0};
}

/// The corridor's interior (its ends are the query's own positions) keeps the search's promises:
/// every altitude is inside its block's band and every step keeps the gradients.
void expectBandAndGradients(const CoarseBand& band, const std::vector<DubinsState>& corridor) {
  for (std::size_t i = 1; i + 1 < corridor.size(); ++i) {
    const DubinsState& p = corridor[i];
    const std::size_t b = band.blockAt(p.x, p.y);
    EXPECT_GE(p.z, band.floor(b) - 1e-9) << "point " << i;
    EXPECT_LE(p.z, band.ceiling(b) + 1e-9) << "point " << i;
    if (i + 2 < corridor.size()) {
      const DubinsState& q = corridor[i + 1];
      const double d = std::hypot(q.x - p.x, q.y - p.y);
      EXPECT_LE(std::abs(q.z - p.z), kGradient * d + 1e-9) << "step " << i;
    }
  }
}

TEST(BandCorridor, FlatGroundCorridorIsAnOctileShortestBlockPath) {
  const SafetyMap map = mapOf(GridGeometry(0.0, 3000.0, 10.0, 300, 300), FlatTerrain{1000.0});
  const CoarseBand band(map, 30.0);
  ASSERT_DOUBLE_EQ(band.blockSize(), 30.0);
  const DubinsState from = midBand(map, 505.0, 1005.0);
  const DubinsState to = midBand(map, 2505.0, 2205.0);
  const auto corridor = findCorridor(band, from, to, kGradient, kGradient);
  ASSERT_TRUE(corridor.has_value());
  const std::size_t a = band.blockAt(from.x, from.y), b = band.blockAt(to.x, to.y);
  const auto dc = std::abs(static_cast<std::ptrdiff_t>(b % 100) - static_cast<std::ptrdiff_t>(a % 100));
  const auto dr = std::abs(static_cast<std::ptrdiff_t>(b / 100) - static_cast<std::ptrdiff_t>(a / 100));
  // A shortest 8-connected path has max(dc, dr) moves, min(dc, dr) of them diagonal.
  ASSERT_EQ(corridor->size(), static_cast<std::size_t>(std::max(dc, dr) + 1));
  double length = 0.0;
  for (std::size_t i = 1; i + 2 < corridor->size(); ++i) {
    length += std::hypot((*corridor)[i + 1].x - (*corridor)[i].x, (*corridor)[i + 1].y - (*corridor)[i].y);
  }
  // Interior moves only: the two end moves join the query positions, not block centres.
  const double diagonals = static_cast<double>(std::min(dc, dr));
  const double straights = static_cast<double>(std::max(dc, dr) - std::min(dc, dr));
  const double octile = 30.0 * (straights + std::sqrt(2.0) * diagonals);
  EXPECT_LE(length, octile - 2.0 * 30.0 + 1e-6);
  EXPECT_GE(length, octile - 2.0 * 30.0 * std::sqrt(2.0) - 1e-6);
  EXPECT_DOUBLE_EQ(corridor->front().x, from.x);
  EXPECT_DOUBLE_EQ(corridor->back().y, to.y);
  expectBandAndGradients(band, *corridor);
  // Headings point along the corridor (north-east here, never backwards).
  for (const DubinsState& s : *corridor) {
    EXPECT_GE(s.heading, -1e-12);
    EXPECT_LE(s.heading, kPi / 2.0 + 1e-12);
  }
}

TEST(BandCorridor, WallHigherThanTheBandHasNoCorridor) {
  const SafetyMap map = mapOf(GridGeometry(0.0, 2000.0, 10.0, 300, 200), VerticalStep{1000.0, 2000.0, 0.0});
  const CoarseBand band(map, 30.0);
  const auto corridor =
      findCorridor(band, midBand(map, 500.0, 1000.0), midBand(map, 2500.0, 1000.0), kGradient, kGradient);
  EXPECT_FALSE(corridor.has_value());
}

TEST(BandCorridor, ClimbSteeperThanTheGradientTakesTheLongWay) {
  // Ground rising 0.3 m per m eastwards: straight east the climb limit (0.151) cannot follow the
  // band, so the corridor must wind across the slope.
  const SafetyMap map =
      mapOf(GridGeometry(0.0, 3000.0, 10.0, 300, 300), InclinedPlane{1000.0, std::atan(0.3), 0.0});
  const CoarseBand band(map, 30.0);
  const DubinsState from = midBand(map, 1000.0, 1500.0);
  const DubinsState to = midBand(map, 1600.0, 1500.0);
  const auto corridor = findCorridor(band, from, to, kGradient, kGradient);
  ASSERT_TRUE(corridor.has_value());
  expectBandAndGradients(band, *corridor);
  double length = 0.0;
  for (std::size_t i = 1; i + 2 < corridor->size(); ++i) {
    length += std::hypot((*corridor)[i + 1].x - (*corridor)[i].x, (*corridor)[i + 1].y - (*corridor)[i].y);
  }
  const double climbed = (*corridor)[corridor->size() - 2].z - (*corridor)[1].z;
  EXPECT_GT(climbed, 100.0);
  EXPECT_GE(length * kGradient, climbed - 1e-6);
  EXPECT_GT(length, 1.5 * std::hypot(to.x - from.x, to.y - from.y));
}

TEST(BandCorridor, ValleyCorridorStaysInTheValley) {
  // A valley 400 m wide running north-south at x in [800, 1200], 45 deg walls 600 m high, and
  // the goal at its far end: the corridor may not cross the plateau.
  const GridGeometry g(0.0, 3000.0, 10.0, 200, 300);
  FloatGrid heights(g);
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      const double x = g.cellCentreX(c);
      heights(c, r) = static_cast<float>(1000.0 + std::min(600.0, std::max({800.0 - x, x - 1200.0, 0.0})));
    }
  }
  const SafetyMap map(ElevationGrid(std::move(heights)), SurfaceParameters{});
  const CoarseBand band(map, 30.0);
  const auto corridor =
      findCorridor(band, midBand(map, 1000.0, 200.0), midBand(map, 1000.0, 2800.0), kGradient, kGradient);
  ASSERT_TRUE(corridor.has_value());
  expectBandAndGradients(band, *corridor);
  for (const DubinsState& p : *corridor) {
    EXPECT_GT(p.x, 700.0);
    EXPECT_LT(p.x, 1300.0);
  }
}

TEST(BandCorridor, UnknownTerrainClosesABlock) {
  // A nodata strip across the map: unknown ground is never part of a corridor.
  const GridGeometry g(0.0, 2000.0, 10.0, 300, 200);
  FloatGrid heights(g);
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) heights(c, r) = (c >= 140 && c < 160) ? NAN : 1000.0f;
  }
  const SafetyMap map(ElevationGrid(std::move(heights)), SurfaceParameters{});
  const CoarseBand band(map, 30.0);
  const DubinsState from{500.0, 1000.0, 1085.0, 0.0};
  const DubinsState to{2500.0, 1000.0, 1085.0, 0.0};
  EXPECT_FALSE(findCorridor(band, from, to, kGradient, kGradient).has_value());
}

}  // namespace
}  // namespace stp
