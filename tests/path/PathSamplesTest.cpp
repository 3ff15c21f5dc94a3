#include "stp/path/PathSamples.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/MixedPath.hpp"

namespace stp {
namespace {

using test::kRadius;
using test::mixedPath;

TEST(PathSamples, IncludeBothEndsAndEveryBoundaryInIncreasingOrder) {
  const FlightPath path = mixedPath();
  for (const double step : {7.0, 10.0, 33.3, 5000.0}) {
    const std::vector<PathSample> samples = samplePath(path, step);
    ASSERT_GE(samples.size(), 2u);
    EXPECT_EQ(samples.front().s, 0.0);
    EXPECT_EQ(samples.back().s, path.length());
    EXPECT_EQ(samples.back().segment, path.segmentCount() - 1);
    for (std::size_t i = 1; i < samples.size(); ++i) {
      EXPECT_GT(samples[i].s, samples[i - 1].s);
      EXPECT_LE(samples[i].s - samples[i - 1].s, step + 1e-9);
    }
    for (std::size_t k = 0; k < path.segmentCount(); ++k) {
      const double boundary = path.segmentStart(k);
      const bool found = std::any_of(samples.begin(), samples.end(),
                                     [&](const PathSample& p) { return p.s == boundary && p.segment == k; });
      EXPECT_TRUE(found) << "segment " << k << " starts at " << boundary << " (step " << step << ")";
    }
  }
}

TEST(PathSamples, AreTheExactStatesOfThePath) {
  const FlightPath path = mixedPath();
  for (const PathSample& p : samplePath(path, 9.0)) {
    const DubinsState state = path.stateAt(p.s);
    EXPECT_EQ(p.x, state.x);
    EXPECT_EQ(p.y, state.y);
    EXPECT_EQ(p.z, state.z);
    EXPECT_EQ(p.heading, state.heading);
    EXPECT_GE(p.heading, -kPi);
    EXPECT_LT(p.heading, kPi);
    EXPECT_EQ(p.segment, path.segmentIndexAt(p.s));
    EXPECT_EQ(p.curvature, path.curvatureAt(p.s));
    EXPECT_EQ(p.flightPathAngle, path.flightPathAngleAt(p.s));
  }
}

TEST(PathSamples, RefuseABadStepAndAnEmptyPath) {
  const FlightPath path = mixedPath();
  EXPECT_THROW(samplePath(path, 0.0), InvalidArgumentError);
  EXPECT_THROW(samplePath(path, -1.0), InvalidArgumentError);
  EXPECT_THROW(samplePath(path, std::nan("")), InvalidArgumentError);
  EXPECT_THROW(samplePath(path, 1e-6), ResourceLimitError);
  EXPECT_THROW(samplePath(FlightPath(), 1.0), InvalidArgumentError);
  EXPECT_THROW(chordWaypoints(path, 0.0), InvalidArgumentError);
  EXPECT_THROW(chordWaypoints(FlightPath(), 1.0), InvalidArgumentError);
}

TEST(ChordWaypoints, KeepEveryPointOfThePathWithinTheTolerance) {
  const FlightPath path = mixedPath();
  for (const double tolerance : {0.2, 1.0, 3.0, 10.0}) {
    const std::vector<PathSample> waypoints = chordWaypoints(path, tolerance);
    EXPECT_EQ(waypoints.front().s, 0.0);
    EXPECT_EQ(waypoints.back().s, path.length());
    for (std::size_t k = 0; k < path.segmentCount(); ++k) {
      EXPECT_LE(maxChordDeviation(path, waypoints, k, 0.1), tolerance) << "segment " << k;
    }
  }
}

TEST(ChordWaypoints, LevelArcsUseExactlyTheSagittaCount) {
  // Segment 1 is a level quarter turn: its 3D deviation is the sagitta, so no chord is added
  // beyond ceil(theta / (2 acos(1 - tol / R))).
  const FlightPath path = mixedPath();
  for (const double tolerance : {0.2, 1.0, 3.0}) {
    const std::vector<PathSample> waypoints = chordWaypoints(path, tolerance);
    const auto onArc =
        std::count_if(waypoints.begin(), waypoints.end(), [](const PathSample& w) { return w.segment == 1; });
    const double span = 2.0 * std::acos(1.0 - tolerance / kRadius);
    EXPECT_EQ(onArc, static_cast<long>(std::ceil(0.5 * kPi / span))) << "tolerance " << tolerance;
    // One chord fewer would not do.
    EXPECT_GT(kRadius * (1.0 - std::cos(0.5 * (0.5 * kPi) / static_cast<double>(onArc - 1))), tolerance);
  }
}

TEST(ChordWaypoints, StraightSegmentsGetNoIntermediatePoint) {
  const FlightPath path = mixedPath();
  const std::vector<PathSample> waypoints = chordWaypoints(path, 0.5);
  auto on = [&](std::size_t segment) {
    return std::count_if(waypoints.begin(), waypoints.end(),
                         [&](const PathSample& w) { return w.segment == segment; });
  };
  EXPECT_EQ(on(0), 1);
  EXPECT_EQ(on(2), 1);
  EXPECT_EQ(on(5), 2);  // its start and the path end
}

}  // namespace
}  // namespace stp
