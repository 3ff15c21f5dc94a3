#include <gtest/gtest.h>

#include <cmath>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "stp/dubins/DubinsPath.hpp"

namespace stp {
namespace {

using Spec = DubinsPath::SegmentSpec;

TEST(DubinsPath, StraightClimbMovesAlongHeadingAndUp) {
  const Spec specs[] = {{DubinsSegmentKind::kStraight, 100.0, 0.0, 0.2}};
  const DubinsPath path({10.0, 20.0, 30.0, kPi / 2.0}, specs, 1);
  const DubinsState s = path.stateAt(50.0);
  EXPECT_NEAR(s.x, 10.0, 1e-12);
  EXPECT_NEAR(s.y, 20.0 + 50.0 * std::cos(0.2), 1e-12);
  EXPECT_NEAR(s.z, 30.0 + 50.0 * std::sin(0.2), 1e-12);
  EXPECT_EQ(path.length(), 100.0);
  const auto t = path.tangentAt(10.0);
  EXPECT_NEAR(t[0] * t[0] + t[1] * t[1] + t[2] * t[2], 1.0, 1e-15);
  EXPECT_NEAR(t[2], std::sin(0.2), 1e-15);
}

TEST(DubinsPath, WholeHelixTurnReturnsAboveItsStart) {
  const double r = 50.0, gamma = 0.1;
  const double length = kTwoPi * r / std::cos(gamma) * 3.0;  // three turns
  const Spec specs[] = {{DubinsSegmentKind::kHelix, length, 1.0 / r, gamma}};
  const DubinsPath path({0.0, 0.0, 0.0, 0.5}, specs, 1);
  const DubinsState end = path.endState();
  EXPECT_NEAR(end.x, 0.0, 1e-9);
  EXPECT_NEAR(end.y, 0.0, 1e-9);
  EXPECT_NEAR(end.z, length * std::sin(gamma), 1e-9);
  EXPECT_NEAR(normalizeHeading(end.heading - 0.5), 0.0, 1e-12);
  // Half a turn in: on the far side of the circle, heading reversed.
  const DubinsState half = path.stateAt(length / 6.0);
  EXPECT_NEAR(std::hypot(half.x, half.y), 2.0 * r, 1e-9);
  EXPECT_NEAR(std::fabs(normalizeHeading(half.heading - 0.5)), kPi, 1e-12);
}

TEST(DubinsPath, CurvatureAtJunctionBelongsToTheStartingSegment) {
  const Spec specs[] = {{DubinsSegmentKind::kLeftArc, 10.0, 0.02, 0.0},
                        {DubinsSegmentKind::kStraight, 5.0, 0.0, 0.0},
                        {DubinsSegmentKind::kRightArc, 10.0, -0.02, 0.0}};
  const DubinsPath path({}, specs, 3);
  EXPECT_EQ(path.curvatureAt(0.0), 0.02);
  EXPECT_EQ(path.curvatureAt(10.0), 0.0);
  EXPECT_EQ(path.curvatureAt(15.0), -0.02);
  EXPECT_EQ(path.curvatureAt(25.0), -0.02);
  EXPECT_EQ(path.segmentCount(), 3u);
}

TEST(DubinsPath, SubPathIsThePieceBetweenTwoArcLengths) {
  const Spec specs[] = {{DubinsSegmentKind::kLeftArc, 40.0, 0.02, 0.05},
                        {DubinsSegmentKind::kStraight, 30.0, 0.0, 0.05},
                        {DubinsSegmentKind::kRightArc, 40.0, -0.02, 0.05}};
  const DubinsPath path({1.0, 2.0, 3.0, -1.0}, specs, 3);
  const DubinsPath sub = path.subPath(25.0, 90.0);
  EXPECT_NEAR(sub.length(), 65.0, 1e-12);
  EXPECT_EQ(sub.segmentCount(), 3u);
  for (double s = 0.0; s <= 65.0; s += 0.5) {
    const DubinsState a = sub.stateAt(s), b = path.stateAt(25.0 + s);
    EXPECT_NEAR(a.x, b.x, 1e-9);
    EXPECT_NEAR(a.y, b.y, 1e-9);
    EXPECT_NEAR(a.z, b.z, 1e-9);
    EXPECT_NEAR(normalizeHeading(a.heading - b.heading), 0.0, 1e-12);
  }
  const DubinsPath inside = path.subPath(45.0, 50.0);
  EXPECT_EQ(inside.segmentCount(), 1u);
  EXPECT_EQ(inside.segment(0).kind, DubinsSegmentKind::kStraight);
}

TEST(DubinsPath, ZeroLengthPathStaysAtItsState) {
  const DubinsPath path(DubinsState{5.0, 6.0, 7.0, kPi});
  EXPECT_EQ(path.length(), 0.0);
  EXPECT_EQ(path.stateAt(0.0).x, 5.0);
  EXPECT_EQ(path.stateAt(0.0).heading, -kPi);  // +pi is normalised
  EXPECT_EQ(path.segmentCount(), 0u);
}

TEST(DubinsPath, RejectsArcLengthsOutsideThePathAndNaN) {
  const Spec specs[] = {{DubinsSegmentKind::kStraight, 10.0, 0.0, 0.0}};
  const DubinsPath path({}, specs, 1);
  EXPECT_THROW(path.stateAt(-1.0), InvalidArgumentError);
  EXPECT_THROW(path.stateAt(10.1), InvalidArgumentError);
  EXPECT_THROW(path.stateAt(std::nan("")), InvalidArgumentError);
  EXPECT_THROW(path.subPath(5.0, 4.0), InvalidArgumentError);
  EXPECT_NO_THROW(path.stateAt(10.0 + 1e-12));
}

TEST(DubinsPath, RejectsSegmentsThatMissTheDeclaredEnd) {
  const Spec specs[] = {{DubinsSegmentKind::kStraight, 10.0, 0.0, 0.0}};
  const DubinsState wrongEnd{10.0, 0.001, 0.0, 0.0};
  EXPECT_THROW(DubinsPath({}, specs, 1, &wrongEnd), InvalidArgumentError);
  const DubinsState rightEnd{10.0, 0.0, 0.0, 0.0};
  EXPECT_NO_THROW(DubinsPath({}, specs, 1, &rightEnd));
  const Spec negative[] = {{DubinsSegmentKind::kStraight, -1.0, 0.0, 0.0}};
  EXPECT_THROW(DubinsPath({}, negative, 1), InvalidArgumentError);
  const Spec mismatch[] = {{DubinsSegmentKind::kLeftArc, 1.0, 0.0, 0.0}};
  EXPECT_THROW(DubinsPath({}, mismatch, 1), InvalidArgumentError);
  EXPECT_THROW(DubinsPath(DubinsState{std::nan(""), 0.0, 0.0, 0.0}), InvalidArgumentError);
}

}  // namespace
}  // namespace stp
