#include <gtest/gtest.h>

#include <cmath>

#include "stp/safety/Loiter.hpp"

namespace stp {
namespace {

TEST(Loiter, DiscreteStatesLieOnTheCircleWithTangentHeadings) {
  for (const auto direction : {LoiterDirection::kCounterClockwise, LoiterDirection::kClockwise}) {
    const Loiter loiter{1000.0, 2000.0, 1500.0, 66.67, direction};
    for (const DubinsState& s : loiter.discretize(16)) {
      EXPECT_NEAR(std::hypot(s.x - 1000.0, s.y - 2000.0), 66.67, 1e-9);
      EXPECT_DOUBLE_EQ(s.z, 1500.0);
      // Moving a tiny step along the heading, turning with the loiter's curvature, stays on it.
      const double ds = 1e-3;
      const double mid = s.heading + 0.5 * ds * loiter.curvature();
      const double x = s.x + ds * std::cos(mid);
      const double y = s.y + ds * std::sin(mid);
      EXPECT_NEAR(std::hypot(x - 1000.0, y - 2000.0), 66.67, 1e-9);
    }
  }
}

TEST(Loiter, CounterClockwiseHeadsNorthOnTheEastSide) {
  const Loiter ccw{0.0, 0.0, 0.0, 50.0, LoiterDirection::kCounterClockwise};
  const Loiter cw{0.0, 0.0, 0.0, 50.0, LoiterDirection::kClockwise};
  EXPECT_NEAR(ccw.stateAt(0.0).heading, kPi / 2.0, 1e-15);
  EXPECT_NEAR(cw.stateAt(0.0).heading, -kPi / 2.0, 1e-15);
  EXPECT_GT(ccw.curvature(), 0.0);
  EXPECT_LT(cw.curvature(), 0.0);
}

TEST(Loiter, OrbitIsOneLevelTurnBackToItsStart) {
  const Loiter loiter{10.0, 20.0, 300.0, 80.0, LoiterDirection::kClockwise};
  const DubinsPath orbit = loiter.orbitFrom(0.7);
  EXPECT_NEAR(orbit.length(), kTwoPi * 80.0, 1e-9);
  const DubinsState start = loiter.stateAt(0.7);
  const DubinsState end = orbit.segment(0).stateAt(orbit.length());
  EXPECT_NEAR(end.x, start.x, 1e-9);
  EXPECT_NEAR(end.y, start.y, 1e-9);
  EXPECT_NEAR(std::remainder(end.heading - start.heading, kTwoPi), 0.0, 1e-9);
  const DubinsState half = orbit.stateAt(kPi * 80.0);
  EXPECT_NEAR(half.x, 2.0 * 10.0 - start.x, 1e-9);  // the opposite point
  EXPECT_NEAR(half.y, 2.0 * 20.0 - start.y, 1e-9);
  EXPECT_THROW((void)loiter.discretize(0), InvalidArgumentError);
}

}  // namespace
}  // namespace stp
