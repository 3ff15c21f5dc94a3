#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "planner/PathShortcut.hpp"
#include "stp/Heading.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/ompl/DubinsAirplaneStateSpace.hpp"
#include "stp/ompl/TerrainValidity.hpp"
#include "stp/safety/TerrainBand.hpp"

namespace stp {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kDeg = kPi / 180.0;

/// The planner's space information over a map: validity and certified motions.
ob::SpaceInformationPtr spaceInformationOver(const std::shared_ptr<const SafetyMap>& map) {
  const Bounds b = map->geometry().bounds();
  auto space =
      std::make_shared<DubinsAirplaneStateSpace>(DubinsAirplaneLimits{66.67, 8.6 * kDeg, 8.6 * kDeg},
                                                 PositionBox{b.minX, b.maxX, b.minY, b.maxY, 0.0, 3000.0});
  space->setLongestValidSegmentLength(map->geometry().cellSize());
  auto si = std::make_shared<ob::SpaceInformation>(space);
  auto band = std::make_shared<const TerrainBand>(map);
  si->setStateValidityChecker(std::make_shared<TerrainValidityChecker>(si, band));
  si->setMotionValidator(std::make_shared<TerrainMotionValidator>(si, band));
  si->setup();
  return si;
}

og::PathGeometric pathThrough(const ob::SpaceInformationPtr& si, const std::vector<DubinsState>& waypoints) {
  og::PathGeometric path(si);
  for (const DubinsState& w : waypoints) {
    ob::ScopedState<DubinsAirplaneStateSpace> s(si->getStateSpace());
    s->set(w);
    path.append(s.get());
  }
  return path;
}

double lengthOf(const og::PathGeometric& path, const ob::SpaceInformation& si) {
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    total +=
        si.distance(path.getState(static_cast<unsigned>(i)), path.getState(static_cast<unsigned>(i + 1)));
  }
  return total;
}

bool everyMotionValid(const og::PathGeometric& path, const ob::SpaceInformation& si) {
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    if (!si.checkMotion(path.getState(static_cast<unsigned>(i)), path.getState(static_cast<unsigned>(i + 1))))
      return false;
  }
  return true;
}

/// Over a wall with a gap at x in [1300, 1700] (600 m high, 200 m thick, across the middle).
std::shared_ptr<const SafetyMap> flatMap() {
  return std::make_shared<const SafetyMap>(
      makeTerrain(GridGeometry(0.0, 3000.0, 10.0, 300, 300), FlatTerrain{1000.0}), SurfaceParameters{});
}

std::shared_ptr<const SafetyMap> wallWithGapMap() {
  const GridGeometry g(0.0, 3000.0, 10.0, 300, 300);
  FloatGrid heights(g);
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      const double x = g.cellCentreX(c), y = g.cellCentreY(r);
      const bool wall = std::abs(y - 1500.0) < 100.0 && (x < 1300.0 || x > 1700.0);
      heights(c, r) = static_cast<float>(wall ? 1600.0 : 1000.0);
    }
  }
  return std::make_shared<const SafetyMap>(ElevationGrid(std::move(heights)), SurfaceParameters{});
}

TEST(PathShortcut, ZigzagOverFlatGroundBecomesTheDirectMotion) {
  const auto map = flatMap();
  const auto si = spaceInformationOver(map);
  const double z = 1085.0;
  og::PathGeometric path = pathThrough(si, {{500.0, 500.0, z, 0.0},
                                            {900.0, 1100.0, z, 1.2},
                                            {1300.0, 700.0, z, -0.8},
                                            {1800.0, 1500.0, z, 0.9},
                                            {2500.0, 2400.0, z, 0.7}});
  ASSERT_TRUE(everyMotionValid(path, *si));
  const double before = lengthOf(path, *si);
  EXPECT_EQ(detail::shortcutVertices(path, *si, [] { return false; }), 3u);
  ASSERT_EQ(path.getStateCount(), 2u);
  EXPECT_LT(lengthOf(path, *si), before);
  EXPECT_EQ(DubinsAirplaneStateSpace::toDubinsState(path.getState(1)).x, 2500.0);
  EXPECT_TRUE(everyMotionValid(path, *si));
}

TEST(PathShortcut, KeepsTheStatesThatTheTerrainRequires) {
  // The path through the gap cannot be cut to the straight line over the wall.
  const auto map = wallWithGapMap();
  const auto si = spaceInformationOver(map);
  const double z = 1085.0;
  og::PathGeometric path = pathThrough(si, {{600.0, 600.0, z, 0.8},
                                            {1000.0, 900.0, z, 0.6},
                                            {1500.0, 1100.0, z, kPi / 2.0},
                                            {1500.0, 1900.0, z, kPi / 2.0},
                                            {2000.0, 2100.0, z, 0.6},
                                            {2400.0, 2400.0, z, 0.8}});
  ASSERT_TRUE(everyMotionValid(path, *si));
  const double before = lengthOf(path, *si);
  detail::shortcutVertices(path, *si, [] { return false; });
  EXPECT_TRUE(everyMotionValid(path, *si));
  EXPECT_LE(lengthOf(path, *si), before);
  EXPECT_GE(path.getStateCount(), 3u);  // the straight line crosses the wall
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const DubinsState s = DubinsAirplaneStateSpace::toDubinsState(path.getState(static_cast<unsigned>(i)));
    EXPECT_TRUE(std::abs(s.y - 1500.0) >= 100.0 || (s.x > 1300.0 && s.x < 1700.0));
  }
}

TEST(PathShortcut, StopsWhenAskedAndKeepsAValidPath) {
  const auto map = flatMap();
  const auto si = spaceInformationOver(map);
  og::PathGeometric path = pathThrough(
      si, {{500.0, 500.0, 1085.0, 0.0}, {900.0, 1100.0, 1085.0, 1.2}, {1300.0, 700.0, 1085.0, -0.8}});
  EXPECT_EQ(detail::shortcutVertices(path, *si, [] { return true; }), 0u);
  EXPECT_EQ(path.getStateCount(), 3u);
}

TEST(PathShortcut, SmoothingStraightensAHeadingThatForcedALoop) {
  const auto map = flatMap();
  const auto si = spaceInformationOver(map);
  const double z = 1085.0;
  // The middle state points north across a west-east line: both motions through it need turns.
  og::PathGeometric path =
      pathThrough(si, {{500.0, 500.0, z, 0.0}, {1500.0, 520.0, z, kPi / 2.0}, {2500.0, 500.0, z, 0.0}});
  ASSERT_TRUE(everyMotionValid(path, *si));
  const double before = lengthOf(path, *si);
  const double removed = detail::smoothStates(path, *si, [] { return false; });
  const double after = lengthOf(path, *si);
  EXPECT_NEAR(before - after, removed, 1e-6);
  // From 81 m above the straight line between the fixed ends to within 1 % of it, never below.
  EXPECT_GT(before, 2060.0);
  EXPECT_LT(after, 2020.0);
  EXPECT_GE(after, 2000.0 - 1e-6);
  ASSERT_EQ(path.getStateCount(), 3u);
  EXPECT_EQ(DubinsAirplaneStateSpace::toDubinsState(path.getState(0)).x, 500.0);
  EXPECT_EQ(DubinsAirplaneStateSpace::toDubinsState(path.getState(2)).x, 2500.0);
  EXPECT_TRUE(everyMotionValid(path, *si));
}

TEST(PathShortcut, SmoothingNeverLengthensAndKeepsEveryMotionCertified) {
  const auto map = wallWithGapMap();
  const auto si = spaceInformationOver(map);
  const double z = 1085.0;
  og::PathGeometric path = pathThrough(si, {{600.0, 600.0, z, 0.8},
                                            {1000.0, 900.0, z, 0.2},
                                            {1500.0, 1100.0, z, 1.9},
                                            {1480.0, 1900.0, z, 1.2},
                                            {2000.0, 2100.0, z, 0.1},
                                            {2400.0, 2400.0, z, 0.8}});
  ASSERT_TRUE(everyMotionValid(path, *si));
  const double before = lengthOf(path, *si);
  detail::smoothStates(path, *si, [] { return false; });
  EXPECT_TRUE(everyMotionValid(path, *si));
  EXPECT_LT(lengthOf(path, *si), before);
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    EXPECT_TRUE(si->isValid(path.getState(static_cast<unsigned>(i))));
  }
}

TEST(PathShortcut, SmoothingStopsWhenAsked) {
  const auto map = wallWithGapMap();
  const auto si = spaceInformationOver(map);
  const double z = 1085.0;
  og::PathGeometric path =
      pathThrough(si, {{600.0, 600.0, z, 0.8}, {1500.0, 1100.0, z, 1.9}, {1480.0, 1900.0, z, 1.2}});
  const double before = lengthOf(path, *si);
  EXPECT_EQ(detail::smoothStates(path, *si, [] { return true; }), 0.0);
  EXPECT_EQ(lengthOf(path, *si), before);
}

}  // namespace
}  // namespace stp
