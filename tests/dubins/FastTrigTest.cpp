#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <random>

#include "dubins/detail/FastTrig.hpp"
#include "stp/Heading.hpp"
#include "support/Figures.hpp"

namespace stp::detail {
namespace {

// Units in the last place of the double nearest to a long double reference (x86's 64-bit
// mantissa, 11 bits more than double).
double ulpsOff(double value, long double reference) {
  const double r = static_cast<double>(reference);
  const double ulp = std::fabs(r) < DBL_MIN ? std::numeric_limits<double>::denorm_min()
                                            : std::nextafter(std::fabs(r), INFINITY) - std::fabs(r);
  return static_cast<double>(std::fabs(static_cast<long double>(value) - reference)) / ulp;
}

constexpr double kMaxUlps = 4.0;  // measured 2.5 (sin/cos) and 2.1 (atan2) over 2e7 samples

void expectSinCosAccurate(double x, double& worst) {
  double s, c;
  fastSinCos(x, s, c);
  const double es = ulpsOff(s, std::sin(static_cast<long double>(x)));
  const double ec = ulpsOff(c, std::cos(static_cast<long double>(x)));
  worst = std::max(worst, std::max(es, ec));
  ASSERT_LE(es, kMaxUlps) << "sin " << x;
  ASSERT_LE(ec, kMaxUlps) << "cos " << x;
}

TEST(FastTrig, SinCosIsWithinAFewUlpOnDenseSamplesAndAtTheEdges) {
  double worst = 0.0;
  // Dense: every heading the kernels see, [-3 pi, 3 pi] (a heading plus an intermediate turn).
  constexpr int kDense = 2000000;
  for (int i = 0; i <= kDense; ++i) expectSinCosAccurate(-3.0 * kPi + 6.0 * kPi * i / kDense, worst);
  // Edges of the reduction: table points j pi/64 and quadrant boundaries, +-4 ulp around them.
  for (int j = -512; j <= 512; ++j) {
    double x = j * kPi / 64.0;
    for (int k = 0; k < 4; ++k) x = std::nextafter(x, -INFINITY);
    for (int k = 0; k < 9; ++k, x = std::nextafter(x, INFINITY)) expectSinCosAccurate(x, worst);
    expectSinCosAccurate(j * kPi / 128.0, worst);  // half-way: |r| largest
  }
  for (double x : {0.0, -0.0, 1e-300, -1e-300, 5e-324, 1e-8, kPi, -kPi, kTwoPi, 1e4, -1e4, 1e5, -1e5})
    expectSinCosAccurate(x, worst);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> wide(-1e4, 1e4);
  for (int i = 0; i < 1000000; ++i) expectSinCosAccurate(wide(rng), worst);
  test::recordFigure("sincos_worst_ulp", worst);
  // Exact at zero (the sign of sin(-0) is not kept: the kernels never need it).
  double s, c;
  fastSinCos(-0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

TEST(FastTrig, SinCosHandsLargeAndSpecialValuesToTheLibrary) {
  for (double x : {1e5 + 1.0, -3e7, 1e300, std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN()}) {
    double s, c;
    fastSinCos(x, s, c);
    if (std::isnan(std::sin(x))) {
      EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << x;
    } else {
      EXPECT_EQ(s, std::sin(x)) << x;
      EXPECT_EQ(c, std::cos(x)) << x;
    }
  }
}

TEST(FastTrig, Atan2IsWithinAFewUlpOnDenseSamplesAndAtTheEdges) {
  double worst = 0.0;
  auto check = [&](double y, double x) {
    const double e =
        ulpsOff(fastAtan2(y, x), std::atan2(static_cast<long double>(y), static_cast<long double>(x)));
    worst = std::max(worst, e);
    ASSERT_LE(e, kMaxUlps) << "atan2(" << y << ", " << x << ")";
  };
  // Dense around the unit circle, and on rays at the table points k/32 (+-4 ulp) in all octants.
  constexpr int kDense = 2000000;
  for (int i = 0; i < kDense; ++i) {
    const double angle = -kPi + kTwoPi * i / kDense;
    check(std::sin(angle), std::cos(angle));
  }
  for (int k = 0; k <= 64; ++k) {
    double r = k / 64.0;  // table points and the half-way points between them
    for (int j = 0; j < 4; ++j) r = std::nextafter(r, -INFINITY);
    for (int j = 0; j < 9; ++j, r = std::nextafter(r, INFINITY)) {
      if (r < 0.0) continue;
      for (double sy : {1.0, -1.0}) {
        for (double sx : {1.0, -1.0}) {
          check(sy * r, sx * 1.0);
          check(sy * 1.0, sx * r);
        }
      }
    }
  }
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 1000000; ++i)
    check(std::ldexp(unit(rng), exponent(rng)), std::ldexp(unit(rng), exponent(rng)));
  test::recordFigure("atan2_worst_ulp", worst);
}

TEST(FastTrig, Atan2KeepsTheLibrarysConventionsForZerosAndSpecialValues) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double values[] = {0.0, -0.0, 1.0, -1.0, 1e-310, -1e-310, 1e300, -1e300, inf, -inf};
  for (double y : values) {
    for (double x : values) {
      const double ours = fastAtan2(y, x), ref = std::atan2(y, x);
      EXPECT_NEAR(ours, ref, 4.5e-16) << "atan2(" << y << ", " << x << ")";
      EXPECT_EQ(std::signbit(ours), std::signbit(ref)) << "atan2(" << y << ", " << x << ")";
    }
  }
  EXPECT_EQ(fastAtan2(0.0, -1.0), kPi);
  EXPECT_EQ(fastAtan2(-0.0, -1.0), -kPi);
  EXPECT_EQ(fastAtan2(1.0, 0.0), kPi / 2.0);
  EXPECT_EQ(fastAtan2(-1.0, -0.0), -kPi / 2.0);
  EXPECT_TRUE(std::isnan(fastAtan2(nan, 1.0)));
  EXPECT_TRUE(std::isnan(fastAtan2(1.0, nan)));
}

}  // namespace
}  // namespace stp::detail
