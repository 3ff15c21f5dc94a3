#include "stp/safety/MissionWaypoints.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "stp/dubins/DubinsPath.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/safety/BandCertifier.hpp"

namespace stp {
namespace {

// A 2 x 2 km cone (peak 1400 m at the centre, flanks at 0.5 rad) and a level orbit of radius
// 300 m about the peak, 1 m above the highest D- under it: chords cut inwards, uphill, where D- is
// higher, so coarse chords leave the band although the orbit does not.
struct ConeOrbit {
  GridGeometry geometry{0.0, 2000.0, 10.0, 200, 200};
  SafetyMap map{makeTerrain(geometry, Cone{1000.0, 1400.0, 0.5}), SurfaceParameters{}};
  FlightPath path;
  ConeOrbit() {
    const double r = 300.0;
    double floor = -1e9;
    for (int i = 0; i < 3600; ++i) {
      const double a = kTwoPi * i / 3600.0;
      floor = std::max(floor, map.minSurface(1000.0 + r * std::cos(a), 1000.0 + r * std::sin(a)));
    }
    const DubinsPath::SegmentSpec orbit{DubinsSegmentKind::kHelix, kTwoPi * r, 1.0 / r, 0.0};
    path.append(DubinsPath({1000.0 + r, 1000.0, floor + 1.0, kPi / 2.0}, &orbit, 1));
  }
};

TEST(BandSafeWaypoints, RefineChordsThatWouldCutIntoTheMinimumSurface) {
  const ConeOrbit world;
  const BandCertifier certifier(world.map.minSurfaceLayer(), world.map.maxSurfaceLayer());
  ASSERT_TRUE(certifier.certify(world.path, world.path.maxVerticalSlope()).safe);  // the orbit itself is safe

  const double tolerance = 10.0;
  const std::vector<PathSample> coarse = chordWaypoints(world.path, tolerance);
  // The coarse chords leave the band somewhere.
  bool coarseLeaves = false;
  for (std::size_t k = 1; k < coarse.size(); ++k) {
    const PathSample& mid = coarse[k];
    const double x = 0.5 * (coarse[k - 1].x + mid.x);
    const double y = 0.5 * (coarse[k - 1].y + mid.y);
    coarseLeaves = coarseLeaves || 0.5 * (coarse[k - 1].z + mid.z) <= world.map.minSurface(x, y);
  }
  ASSERT_TRUE(coarseLeaves);

  const MissionWaypoints mission = bandSafeWaypoints(world.path, world.map, tolerance);
  EXPECT_GT(mission.waypoints.size(), coarse.size());
  EXPECT_GT(mission.minLowerMargin, 0.0);
  EXPECT_GT(mission.minUpperMargin, 0.0);
  EXPECT_LT(mission.maxDeviation, tolerance);
  EXPECT_EQ(mission.waypoints.front().s, 0.0);
  EXPECT_EQ(mission.waypoints.back().s, world.path.length());
  // Every chord, checked every 10 cm against the layers, is inside the band.
  for (std::size_t k = 1; k < mission.waypoints.size(); ++k) {
    const PathSample& a = mission.waypoints[k - 1];
    const PathSample& b = mission.waypoints[k];
    for (int i = 0; i <= 100; ++i) {
      const double t = i / 100.0;
      const double x = a.x + t * (b.x - a.x);
      const double y = a.y + t * (b.y - a.y);
      const double z = a.z + t * (b.z - a.z);
      EXPECT_GT(z, world.map.minSurface(x, y));
      EXPECT_LT(z, world.map.maxSurface(x, y));
    }
  }
}

TEST(BandSafeWaypoints, KeepTheRequestedToleranceWhereTheBandAllows) {
  // 1 km above a flat plain with a 20-1500 m band: nothing needs refining.
  const GridGeometry geometry(0.0, 4000.0, 10.0, 400, 400);
  SurfaceParameters wide;
  wide.minClearance = 20.0;
  wide.maxClearance = 1500.0;
  const SafetyMap map(makeTerrain(geometry, FlatTerrain{500.0}), wide);
  const DubinsPath::SegmentSpec specs[] = {
      {DubinsSegmentKind::kStraight, 300.0, 0.0, 0.0},
      {DubinsSegmentKind::kLeftArc, kPi * 66.67, 1.0 / 66.67, 0.0},
      {DubinsSegmentKind::kHelix, 2.0 * kTwoPi * 66.67 / std::cos(0.1), -1.0 / 66.67, 0.1},
  };
  FlightPath path;
  path.append(DubinsPath({1500.0, 2000.0, 1500.0, 0.0}, specs, 3));
  const MissionWaypoints mission = bandSafeWaypoints(path, map, 2.0);
  const std::vector<PathSample> plain = chordWaypoints(path, 2.0);
  ASSERT_EQ(mission.waypoints.size(), plain.size());
  for (std::size_t k = 0; k < plain.size(); ++k) EXPECT_EQ(mission.waypoints[k].s, plain[k].s);
  EXPECT_LE(mission.maxDeviation, 2.0);
  EXPECT_GT(mission.maxDeviation, 1.0);  // the arcs use most of the tolerance
}

TEST(BandSafeWaypoints, RefuseAPathOutsideTheBand) {
  const ConeOrbit world;
  FlightPath low;
  const DubinsPath::SegmentSpec orbit{DubinsSegmentKind::kHelix, kTwoPi * 300.0, 1.0 / 300.0, 0.0};
  low.append(DubinsPath({1300.0, 1000.0, 1100.0, kPi / 2.0}, &orbit, 1));  // below the flank
  EXPECT_THROW(bandSafeWaypoints(low, world.map, 2.0), InvalidArgumentError);
}

}  // namespace
}  // namespace stp
