#include "stp/surfaces/OffsetSurface.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "BruteForceSurfaces.hpp"
#include "SurfaceTestSupport.hpp"
#include "stp/Heading.hpp"
#include "stp/grid/SyntheticTerrain.hpp"

namespace stp {
namespace {

using test::localGeometry;

// Heights are float32 (about 1e-4 m at 2000 m) and sums are rounded to float once more.
constexpr double kFloatTolerance = 2e-3;

/// Cells whose disk of radius `reach` [m] stays on the grid.
bool interior(const GridGeometry& g, long c, long r, double reach) {
  const long n = static_cast<long>(std::ceil(reach / g.cellSize())) + 1;
  return c >= n && r >= n && c < g.cols() - n && r < g.rows() - n;
}

/// Discretisation bound of the sampled offset surface of a plane of slope `a`: the continuous
/// maximum of s (v.u) + sqrt(d^2 - |v|^2) is at |v| = d sin a; the nearest lattice point is within
/// g / sqrt(2) of it, and the objective's curvature on that segment is at most
/// d^2 / (d^2 - r^2)^(3/2), r = d sin a + g / sqrt(2).
double planeBound(double d, double a, double g) {
  const double r = d * std::sin(a) + g / std::sqrt(2.0);
  return d * d * g * g / (4.0 * std::pow(d * d - r * r, 1.5));
}

TEST(OffsetSurface, FlatGroundIsHeightPlusClearance) {
  const ElevationGrid dem = makeTerrain(localGeometry(40, 30, 10.0), FlatTerrain{1234.0});
  for (const double d : {50.0, 120.0, 7.0}) {
    for (const auto bound : {ClearanceBound::kFloor, ClearanceBound::kCeiling}) {
      for (const auto edge : {MapEdge::kForbid, MapEdge::kIgnore}) {
        const FloatGrid s = computeOffsetSurface(dem, d, bound, edge, TerrainModel::kSamples);
        const bool mayBeUnknown = edge == MapEdge::kForbid && bound == ClearanceBound::kFloor;
        std::size_t known = 0;
        for (long r = 0; r < 30; ++r) {
          for (long c = 0; c < 40; ++c) {
            if (std::isnan(s(c, r))) {
              EXPECT_TRUE(mayBeUnknown) << c << "," << r;
              continue;
            }
            ++known;
            EXPECT_NEAR(s(c, r), 1234.0 + d, kFloatTolerance) << c << "," << r;
          }
        }
        EXPECT_GT(known, 0u);
      }
    }
  }
}

TEST(OffsetSurface, ForbidMakesTheFloorUnknownExactlyWhereItsDiskLeavesTheMap) {
  const ElevationGrid dem = makeTerrain(localGeometry(30, 25, 10.0), FlatTerrain{800.0});
  const FloatGrid s =
      computeOffsetSurface(dem, 50.0, ClearanceBound::kFloor, MapEdge::kForbid, TerrainModel::kSamples);
  // the disk of 50 m at 10 m cells reaches exactly 5 cells along the axes
  for (long r = 0; r < 25; ++r) {
    for (long c = 0; c < 30; ++c) {
      const bool inside = c >= 5 && r >= 5 && c < 25 && r < 20;
      EXPECT_EQ(!std::isnan(s(c, r)), inside) << c << "," << r;
    }
  }
}

TEST(OffsetSurface, BilinearFloorOnFlatGroundIsHeightPlusClearanceAndCeilingLosesTheCornerMargin) {
  const double g = 10.0;
  const ElevationGrid dem = makeTerrain(localGeometry(40, 40, g), FlatTerrain{1000.0});
  const FloatGrid floor = computeOffsetSurface(dem, 50.0, ClearanceBound::kFloor, MapEdge::kIgnore);
  const FloatGrid ceiling = computeOffsetSurface(dem, 120.0, ClearanceBound::kCeiling, MapEdge::kIgnore);
  for (long r = 0; r < 40; ++r) {
    for (long c = 0; c < 40; ++c) {
      EXPECT_NEAR(floor(c, r), 1050.0, kFloatTolerance);
      // the farthest point of the square of half-width g about a cell is sqrt(2) g away
      EXPECT_NEAR(ceiling(c, r), 1000.0 + std::sqrt(120.0 * 120.0 - 2.0 * g * g), kFloatTolerance);
    }
  }
}

TEST(OffsetSurface, InclinedPlaneInteriorIsHeightPlusClearanceOverCosineWithinTheDerivedBound) {
  for (const double g : {10.0, 2.0}) {
    for (const double slopeDeg : {10.0, 30.0, 45.0}) {
      for (const double heading : {0.0, 0.4, kPi / 4.0, 2.0}) {
        const double a = slopeDeg * kPi / 180.0;
        const long n = g == 10.0 ? 60 : 140;
        const ElevationGrid dem = makeTerrain(localGeometry(n, n, g), InclinedPlane{1500.0, a, heading});
        const double d = g == 10.0 ? 50.0 : 30.0;
        const FloatGrid s =
            computeOffsetSurface(dem, d, ClearanceBound::kFloor, MapEdge::kForbid, TerrainModel::kSamples);
        const double bound = planeBound(d, a, g);
        double worst = 0.0;
        for (long r = 0; r < n; ++r) {
          for (long c = 0; c < n; ++c) {
            if (!interior(dem.geometry(), c, r, d)) continue;
            const double h = dem.heights()(c, r);
            const double exact = h + d / std::cos(a);
            ASSERT_FALSE(std::isnan(s(c, r)));
            EXPECT_LE(s(c, r), exact + kFloatTolerance);
            EXPECT_GE(s(c, r), exact - bound - kFloatTolerance);
            worst = std::max(worst, exact - s(c, r));
          }
        }
        // the bound is not vacuous: it is within a factor of a few of the observed error
        EXPECT_LE(bound, std::max(8.0 * worst, 0.05 * d)) << "g " << g << " slope " << slopeDeg;
      }
    }
  }
}

TEST(OffsetSurface, BilinearFloorOnAPlaneAddsTheDocumentedMargin) {
  const double g = 10.0;
  const double d = 50.0;
  for (const double slopeDeg : {20.0, 45.0}) {
    for (const double heading : {0.0, 0.3, kPi / 4.0}) {
      const double a = slopeDeg * kPi / 180.0;
      const ElevationGrid dem = makeTerrain(localGeometry(60, 60, g), InclinedPlane{1500.0, a, heading});
      const FloatGrid s =
          computeOffsetSurface(dem, d, ClearanceBound::kFloor, MapEdge::kForbid, TerrainModel::kBilinear);
      const double margin =
          2.0 * g * std::tan(a) * (std::abs(std::cos(heading)) + std::abs(std::sin(heading)));
      const double bound = planeBound(d, a, g);
      for (long r = 0; r < 60; ++r) {
        for (long c = 0; c < 60; ++c) {
          if (!interior(dem.geometry(), c, r, d + 2.0 * g)) continue;
          const double exact = static_cast<double>(dem.heights()(c, r)) + d / std::cos(a) + margin;
          EXPECT_LE(s(c, r), exact + kFloatTolerance);
          EXPECT_GE(s(c, r), exact - bound - kFloatTolerance);
        }
      }
    }
  }
}

TEST(OffsetSurface, ConeApexRegionIsExactAndFlankFollowsTheTangentPlane) {
  const double g = 10.0;
  const double d = 50.0;
  const double a = 30.0 * kPi / 180.0;
  const Cone cone{1000.0, 1400.0, a};
  const GridGeometry geometry = localGeometry(161, 161, g);  // odd: the apex is a cell centre
  const ElevationGrid dem = makeTerrain(geometry, cone);
  const FloatGrid s =
      computeOffsetSurface(dem, d, ClearanceBound::kFloor, MapEdge::kForbid, TerrainModel::kSamples);
  const double slope = std::tan(a);
  const double foot = 400.0 / slope;
  std::size_t apexCells = 0;
  std::size_t flankCells = 0;
  for (long r = 0; r < 161; ++r) {
    for (long c = 0; c < 161; ++c) {
      const double rho = std::hypot(static_cast<double>(c - 80), static_cast<double>(r - 80)) * g;
      if (rho <= d * std::sin(a)) {
        // the apex is the optimum: 0 is in the superdifferential of the objective there
        EXPECT_NEAR(s(c, r), 1400.0 + std::sqrt(d * d - rho * rho), kFloatTolerance);
        ++apexCells;
      } else if (rho > d * std::sin(a) + 2.0 * g && rho + d + g < foot) {
        const double exact = 1400.0 - slope * rho + d / std::cos(a);
        const double curvature = slope * g * g / (4.0 * (rho - d * std::sin(a) - g));
        EXPECT_LE(s(c, r), exact + kFloatTolerance);
        EXPECT_GE(s(c, r), exact - planeBound(d, a, g) - curvature - kFloatTolerance);
        ++flankCells;
      }
    }
  }
  EXPECT_GT(apexCells, 5u);
  EXPECT_GT(flankCells, 1000u);
}

TEST(OffsetSurface, VValleyIsHeightPlusClearanceOverCosineEverywhereInside) {
  const double g = 10.0;
  const double d = 120.0;
  for (const double axis : {kPi / 2.0, 0.3}) {
    const double a = 35.0 * kPi / 180.0;
    const ElevationGrid dem = makeTerrain(localGeometry(70, 70, g), VValley{900.0, a, axis});
    const FloatGrid s =
        computeOffsetSurface(dem, d, ClearanceBound::kCeiling, MapEdge::kForbid, TerrainModel::kSamples);
    for (long r = 0; r < 70; ++r) {
      for (long c = 0; c < 70; ++c) {
        if (!interior(dem.geometry(), c, r, d)) continue;
        const double exact = static_cast<double>(dem.heights()(c, r)) + d / std::cos(a);
        EXPECT_LE(s(c, r), exact + kFloatTolerance);
        EXPECT_GE(s(c, r), exact - planeBound(d, a, g) - kFloatTolerance);
      }
    }
  }
}

TEST(OffsetSurface, VerticalStepIsTheHigherOfOwnClearanceAndTheCliffTopArc) {
  const double g = 10.0;
  const double d = 50.0;
  const GridGeometry geometry = localGeometry(40, 20, g);
  const ElevationGrid dem = makeTerrain(geometry, VerticalStep{1000.0, 1030.0, 0.0});
  long firstHigh = 0;
  while (dem.heights()(firstHigh, 0) < 1015.0f) ++firstHigh;
  const FloatGrid s =
      computeOffsetSurface(dem, d, ClearanceBound::kFloor, MapEdge::kIgnore, TerrainModel::kSamples);
  for (long r = 6; r < 14; ++r) {
    for (long c = 0; c < 40; ++c) {
      double expected = 1030.0 + d;
      if (c < firstHigh) {
        const double delta = static_cast<double>(firstHigh - c) * g;
        expected = 1000.0 + d;
        if (delta <= d) expected = std::max(expected, 1030.0 + std::sqrt(d * d - delta * delta));
      }
      EXPECT_NEAR(s(c, r), expected, kFloatTolerance) << c << "," << r;
    }
  }
}

TEST(OffsetSurface, NodataMakesTheFloorUnknownUnderForbidAndIsSkippedUnderIgnore) {
  FloatGrid heights = makeTerrain(localGeometry(30, 30, 10.0), FlatTerrain{500.0}).heights();
  heights(15, 15) = std::numeric_limits<float>::quiet_NaN();
  const ElevationGrid dem(std::move(heights));
  const FloatGrid forbid =
      computeOffsetSurface(dem, 30.0, ClearanceBound::kFloor, MapEdge::kForbid, TerrainModel::kSamples);
  const FloatGrid ignore =
      computeOffsetSurface(dem, 30.0, ClearanceBound::kFloor, MapEdge::kIgnore, TerrainModel::kSamples);
  const FloatGrid ceiling =
      computeOffsetSurface(dem, 30.0, ClearanceBound::kCeiling, MapEdge::kForbid, TerrainModel::kSamples);
  EXPECT_TRUE(std::isnan(forbid(15, 15)));
  EXPECT_TRUE(std::isnan(forbid(18, 15)));  // 30 m away: on the disk's rim
  EXPECT_FALSE(std::isnan(forbid(19, 15)));
  // from the four neighbours 10 m away
  EXPECT_NEAR(ignore(15, 15), 500.0 + std::sqrt(800.0), kFloatTolerance);
  EXPECT_NEAR(ceiling(15, 15), 500.0 + std::sqrt(800.0), kFloatTolerance);  // a lower bound of the truth
  EXPECT_NEAR(ceiling(14, 15), 530.0, kFloatTolerance);
}

TEST(OffsetSurface, EqualsTheBruteForceReferenceOnRandomTerrain) {
  struct Case {
    double g, d;
  };
  for (const Case k :
       {Case{10.0, 50.0}, Case{10.0, 120.0}, Case{2.0, 13.0}, Case{7.5, 40.0}, Case{10.0, 10.0}}) {
    for (std::uint32_t seed = 1; seed <= 2; ++seed) {
      const ElevationGrid dem = test::randomTerrain(37, 29, k.g, seed, 4.0 * k.g, seed == 2 ? 0.02 : 0.0);
      for (const auto bound : {ClearanceBound::kFloor, ClearanceBound::kCeiling}) {
        for (const auto edge : {MapEdge::kForbid, MapEdge::kIgnore}) {
          for (const auto terrain : {TerrainModel::kSamples, TerrainModel::kBilinear}) {
            const FloatGrid fast = computeOffsetSurface(dem, k.d, bound, edge, terrain);
            const FloatGrid slow = test::bruteOffsetSurface(dem, k.d, bound, edge, terrain);
            const auto diff = test::compareLayers(fast, slow);
            EXPECT_EQ(diff.nanMismatches, 0u) << "g " << k.g << " d " << k.d << " seed " << seed;
            EXPECT_LE(diff.maxAbs, 1e-3) << "g " << k.g << " d " << k.d << " seed " << seed;
          }
        }
      }
    }
  }
}

TEST(OffsetSurface, IsNonDecreasingInTheClearance) {
  const ElevationGrid dem = test::randomTerrain(50, 40, 10.0, 7, 30.0, 0.001);
  for (const auto terrain : {TerrainModel::kSamples, TerrainModel::kBilinear}) {
    for (const auto edge : {MapEdge::kForbid, MapEdge::kIgnore}) {
      FloatGrid previous = computeOffsetSurface(dem, 5.0, ClearanceBound::kFloor, edge, terrain);
      for (const double d : {10.0, 25.0, 50.0, 80.0, 120.0}) {
        const FloatGrid next = computeOffsetSurface(dem, d, ClearanceBound::kFloor, edge, terrain);
        std::size_t compared = 0;
        for (std::size_t i = 0; i < next.size(); ++i) {
          if (std::isnan(next.data()[i]) || std::isnan(previous.data()[i])) continue;
          EXPECT_GE(next.data()[i], previous.data()[i]);
          ++compared;
        }
        EXPECT_GT(compared, 0u);
        previous = next;
      }
    }
  }
}

TEST(OffsetSurface, ThreadCountDoesNotChangeTheResult) {
  const ElevationGrid dem = test::randomTerrain(90, 70, 10.0, 3, 20.0, 0.01);
  for (const auto terrain : {TerrainModel::kSamples, TerrainModel::kBilinear}) {
    const FloatGrid one =
        computeOffsetSurface(dem, 50.0, ClearanceBound::kFloor, MapEdge::kForbid, terrain, 1);
    const FloatGrid three =
        computeOffsetSurface(dem, 50.0, ClearanceBound::kFloor, MapEdge::kForbid, terrain, 3);
    const auto diff = test::compareLayers(one, three);
    EXPECT_EQ(diff.nanMismatches, 0u);
    EXPECT_EQ(diff.maxAbs, 0.0);
  }
}

TEST(OffsetSurface, RejectsBadClearanceAndThreadCount) {
  const ElevationGrid dem = makeTerrain(localGeometry(5, 5, 10.0), FlatTerrain{});
  for (const double d : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(computeOffsetSurface(dem, d, ClearanceBound::kFloor), InvalidArgumentError);
  }
  EXPECT_THROW(
      computeOffsetSurface(dem, 50.0, ClearanceBound::kFloor, MapEdge::kForbid, TerrainModel::kSamples, 0),
      InvalidArgumentError);
}

}  // namespace
}  // namespace stp
