#include <gtest/gtest.h>

#include <random>

#include "stp/Heading.hpp"

namespace stp {
namespace {

TEST(Heading, NormalizeMapsPlusPiToMinusPi) {
  EXPECT_DOUBLE_EQ(normalizeHeading(kPi), -kPi);
  EXPECT_DOUBLE_EQ(normalizeHeading(-kPi), -kPi);
  EXPECT_DOUBLE_EQ(normalizeHeading(3.0 * kPi), -kPi);
}

TEST(Heading, NormalizeStaysInHalfOpenRangeAndPreservesTheDirection) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-100.0, 100.0);
  for (int i = 0; i < 100000; ++i) {
    const double a = angle(rng);
    const double n = normalizeHeading(a);
    ASSERT_GE(n, -kPi);
    ASSERT_LT(n, kPi);
    EXPECT_NEAR(std::cos(n), std::cos(a), 1e-12);
    EXPECT_NEAR(std::sin(n), std::sin(a), 1e-12);
  }
}

TEST(Heading, TinyNegativeHeadingIsKeptNotSnapped) {
  EXPECT_DOUBLE_EQ(normalizeHeading(-1e-12), -1e-12);
  EXPECT_DOUBLE_EQ(normalizeHeading(1e-12), 1e-12);
}

TEST(Heading, CompassYawOfTheCardinalDirections) {
  EXPECT_NEAR(yawFromHeading(0.0), kPi / 2.0, 1e-15);         // east
  EXPECT_NEAR(yawFromHeading(kPi / 2.0), 0.0, 1e-15);         // north
  EXPECT_NEAR(yawFromHeading(-kPi), 3.0 * kPi / 2.0, 1e-15);  // west
  EXPECT_NEAR(yawFromHeading(-kPi / 2.0), kPi, 1e-15);        // south
}

TEST(Heading, YawConversionRoundTrips) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < 10000; ++i) {
    const double h = angle(rng);
    const double yaw = yawFromHeading(h);
    ASSERT_GE(yaw, 0.0);
    ASSERT_LT(yaw, kTwoPi);
    EXPECT_NEAR(std::remainder(headingFromYaw(yaw) - h, kTwoPi), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace stp
