#include "stp/surfaces/HorizontalOffset.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "BruteForceSurfaces.hpp"
#include "SurfaceTestSupport.hpp"
#include "stp/surfaces/OffsetSurface.hpp"

namespace stp {
namespace {

TEST(HorizontalOffset, EqualsTheBruteForceReferenceForBothTestsAndEdgePolicies) {
  struct Case {
    double g, radius;
  };
  for (const Case k : {Case{10.0, 66.67}, Case{10.0, 30.0}, Case{2.0, 17.3}, Case{7.5, 66.67},
                       Case{10.0, 5.0}, Case{10.0, 250.0}, Case{2.0, 60.0}}) {
    const ElevationGrid dem = test::randomTerrain(41, 33, k.g, 11, 3.0 * k.g, 0.002);
    const FloatGrid dMin = computeOffsetSurface(dem, 2.0 * k.g, ClearanceBound::kFloor, MapEdge::kForbid);
    const FloatGrid dMax = computeOffsetSurface(dem, 5.0 * k.g, ClearanceBound::kCeiling, MapEdge::kForbid);
    for (const auto edge : {MapEdge::kForbid, MapEdge::kIgnore}) {
      for (const auto test : {LoiterTest::kDisk, LoiterTest::kRing}) {
        const auto floorDiff =
            test::compareLayers(computeLoiterFloor(dMin, k.radius, edge, test),
                                test::bruteLoiterSurface(dMin, k.radius, true, edge, test));
        const auto ceilingDiff =
            test::compareLayers(computeLoiterCeiling(dMax, k.radius, edge, test),
                                test::bruteLoiterSurface(dMax, k.radius, false, edge, test));
        EXPECT_EQ(floorDiff.nanMismatches, 0u) << k.g << " " << k.radius;
        EXPECT_EQ(ceilingDiff.nanMismatches, 0u) << k.g << " " << k.radius;
        EXPECT_EQ(floorDiff.maxAbs, 0.0);  // a max / min of floats is exact
        EXPECT_EQ(ceilingDiff.maxAbs, 0.0);
        if (edge == MapEdge::kIgnore) {
          EXPECT_GT(floorDiff.compared, 0u);  // under Forbid the large disks leave this small map
        }
      }
    }
  }
}

TEST(HorizontalOffset, DiskFloorIsAtLeastTheSurfaceAndDiskCeilingAtMostIt) {
  const ElevationGrid dem = test::randomTerrain(60, 50, 10.0, 5, 25.0, 0.001);
  for (const auto edge : {MapEdge::kForbid, MapEdge::kIgnore}) {
    const FloatGrid dMin = computeOffsetSurface(dem, 50.0, ClearanceBound::kFloor, edge);
    const FloatGrid dMax = computeOffsetSurface(dem, 120.0, ClearanceBound::kCeiling, edge);
    const FloatGrid hMin = computeLoiterFloor(dMin, 66.67, edge, LoiterTest::kDisk);
    const FloatGrid hMax = computeLoiterCeiling(dMax, 66.67, edge, LoiterTest::kDisk);
    std::size_t compared = 0;
    for (std::size_t i = 0; i < dMin.size(); ++i) {
      if (!std::isnan(hMin.data()[i])) {
        EXPECT_GE(hMin.data()[i], dMin.data()[i]);
        ++compared;
      }
      if (!std::isnan(hMax.data()[i])) {
        EXPECT_LE(hMax.data()[i], dMax.data()[i]);
      }
    }
    EXPECT_GT(compared, 100u);
  }
}

TEST(HorizontalOffset, RingCoversEveryBilinearNeighbourOfTheCircle) {
  // Walk the circle densely and check that the four samples the bilinear interpolation weighs
  // at every point are ring cells: then the ring extremum bounds the interpolated layer there.
  const double g = 10.0;
  const double radius = 66.67;
  const auto ring = test::bruteLoiterCells(radius, g, LoiterTest::kRing);
  FloatGrid marks(test::localGeometry(41, 41, g), 0.0f);
  for (const auto& [dx, dy] : ring) marks(20 + dx, 20 + dy) = 1.0f;
  const GridGeometry& geo = marks.geometry();
  for (int i = 0; i < 20000; ++i) {
    const double t = 2.0 * 3.14159265358979323846 * i / 20000.0;
    const double fc = 20.0 + radius / g * std::cos(t);
    const double fr = 20.0 + radius / g * std::sin(t);
    const auto c0 = static_cast<long>(std::floor(fc));
    const auto r0 = static_cast<long>(std::floor(fr));
    for (long r = r0; r <= r0 + 1; ++r) {
      for (long c = c0; c <= c0 + 1; ++c) ASSERT_EQ(marks(c, r), 1.0f) << c << "," << r << " t " << t;
    }
  }
  EXPECT_EQ(geo.cols(), 41);
}

TEST(HorizontalOffset, ThreadCountDoesNotChangeTheResult) {
  const ElevationGrid dem = test::randomTerrain(90, 70, 10.0, 8, 20.0, 0.0);
  const FloatGrid dMin = computeOffsetSurface(dem, 50.0, ClearanceBound::kFloor, MapEdge::kIgnore);
  // 6.7 cells (register-blocked brute force) and 25 cells (running extrema)
  for (const double radius : {66.67, 250.0}) {
    for (const auto test : {LoiterTest::kDisk, LoiterTest::kRing}) {
      const auto diff = test::compareLayers(computeLoiterFloor(dMin, radius, MapEdge::kIgnore, test, 1),
                                            computeLoiterFloor(dMin, radius, MapEdge::kIgnore, test, 3));
      EXPECT_EQ(diff.nanMismatches, 0u);
      EXPECT_EQ(diff.maxAbs, 0.0);
      EXPECT_GT(diff.compared, 0u);
    }
  }
}

TEST(HorizontalOffset, RejectsBadRadius) {
  const FloatGrid layer(test::localGeometry(5, 5, 10.0), 1.0f);
  for (const double radius : {0.0, -3.0, std::nan("")}) {
    EXPECT_THROW(computeLoiterFloor(layer, radius), InvalidArgumentError);
    EXPECT_THROW(computeLoiterCeiling(layer, radius), InvalidArgumentError);
  }
  EXPECT_THROW(computeLoiterFloor(layer, 10.0, MapEdge::kForbid, LoiterTest::kDisk, 0), InvalidArgumentError);
}

}  // namespace
}  // namespace stp
