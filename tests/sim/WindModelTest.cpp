#include "stp/sim/WindModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "support/ErrorChecks.hpp"
#include "support/Figures.hpp"

namespace stp {
namespace {

using test::expectErrorNaming;

constexpr double kDeg = kPi / 180.0;

/// Sample mean, standard deviation and lag-one autocorrelation of a series.
struct SeriesStatistics {
  double mean = 0.0;
  double stddev = 0.0;
  double lagOne = 0.0;
};

SeriesStatistics statisticsOf(const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  SeriesStatistics out;
  for (const double v : x) out.mean += v;
  out.mean /= n;
  double sum2 = 0.0;
  double sumLag = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sum2 += (x[i] - out.mean) * (x[i] - out.mean);
    if (i > 0) sumLag += (x[i] - out.mean) * (x[i - 1] - out.mean);
  }
  out.stddev = std::sqrt(sum2 / n);
  out.lagOne = sumLag / sum2;
  return out;
}

/// One axis' gust series: `steps` + 1 samples, `dt` apart.
std::vector<double> gustSeries(const WindParameters& parameters, int axis, double dt, int steps) {
  WindModel wind(parameters);
  std::vector<double> series;
  series.reserve(static_cast<std::size_t>(steps) + 1);
  series.push_back(wind.gust()[axis]);
  for (int k = 0; k < steps; ++k) {
    wind.advance(dt);
    series.push_back(wind.gust()[axis]);
  }
  return series;
}

TEST(WindModel, SteadyWindWithoutGustsIsConstantAndTheTimeAccumulates) {
  WindParameters p;
  p.horizontal = {3.0, -4.5};
  p.vertical = 0.75;
  WindModel wind(p);
  for (int k = 0; k < 1000; ++k) {
    ASSERT_EQ(wind.velocity(), Eigen::Vector3d(3.0, -4.5, 0.75));
    ASSERT_EQ(wind.gust(), Eigen::Vector3d::Zero());
    wind.advance(0.02);
  }
  EXPECT_NEAR(wind.time(), 20.0, 1e-10);
  EXPECT_EQ(wind.steady(), Eigen::Vector3d(3.0, -4.5, 0.75));
}

TEST(WindModel, DirectionHelpersNameWhereTheWindBlowsAndWhereItComesFrom) {
  // Blowing towards east (heading 0): the air moves +x.
  EXPECT_NEAR((windBlowingTowards(8.0, 0.0) - Eigen::Vector2d(8.0, 0.0)).norm(), 0.0, 1e-12);
  // Coming from the east: it blows towards the west.
  EXPECT_NEAR((windComingFrom(8.0, 0.0) - Eigen::Vector2d(-8.0, 0.0)).norm(), 0.0, 1e-12);
  // A northerly (from heading pi/2) blows south.
  EXPECT_NEAR((windComingFrom(5.0, kPi / 2.0) - Eigen::Vector2d(0.0, -5.0)).norm(), 0.0, 1e-12);
  // A weather report's "270 at 10": from compass bearing 270 deg (west), so towards +x.
  EXPECT_NEAR((windComingFrom(10.0, headingFromYaw(270.0 * kDeg)) - Eigen::Vector2d(10.0, 0.0)).norm(), 0.0,
              1e-12);
  for (double h = -3.0; h < 3.2; h += 0.37) {
    EXPECT_EQ(windComingFrom(6.0, h), -windBlowingTowards(6.0, h));
    EXPECT_NEAR(windBlowingTowards(6.0, h).norm(), 6.0, 1e-12);
  }
  EXPECT_EQ(windComingFrom(0.0, 1.0).norm(), 0.0);
}

TEST(WindModel, GustsStartInTheirStationaryDistribution) {
  // One initial sample per seed: independent N(0, sigma^2) draws. Bounds at 5 standard errors:
  // mean sigma / sqrt(n), standard deviation sigma / sqrt(2 n), share within one sigma
  // sqrt(p (1 - p) / n) around p = 0.6827, the x-y correlation 1 / sqrt(n).
  const int n = 20000;
  const double sigma = 1.7;
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> z;
  WindParameters p;
  p.horizontalGusts.sigma = sigma;
  p.verticalGusts.sigma = 0.5 * sigma;
  for (int seed = 0; seed < n; ++seed) {
    p.seed = static_cast<std::uint64_t>(seed);
    const WindModel wind(p);
    x.push_back(wind.gust().x());
    y.push_back(wind.gust().y());
    z.push_back(wind.gust().z());
  }
  const double rn = std::sqrt(static_cast<double>(n));
  for (const auto& [series, s] : {std::pair{&x, sigma}, std::pair{&y, sigma}, std::pair{&z, 0.5 * sigma}}) {
    const SeriesStatistics st = statisticsOf(*series);
    EXPECT_LT(std::abs(st.mean), 5.0 * s / rn);
    EXPECT_LT(std::abs(st.stddev - s), 5.0 * s / std::sqrt(2.0 * n));
    int within = 0;
    for (const double v : *series) within += std::abs(v) < s ? 1 : 0;
    const double share = within / static_cast<double>(n);
    EXPECT_LT(std::abs(share - 0.682689), 5.0 * std::sqrt(0.682689 * 0.317311 / n));
  }
  double xy = 0.0;
  for (int i = 0; i < n; ++i) xy += x[static_cast<std::size_t>(i)] * y[static_cast<std::size_t>(i)];
  EXPECT_LT(std::abs(xy / (n * sigma * sigma)), 5.0 / rn);
}

/// Bounds at 5 standard errors for an AR(1) series of n samples with lag-one correlation a:
/// the sample standard deviation's relative error sqrt((1 + a^2) / (2 n (1 - a^2))) (the variance
/// of the sample variance of an AR(1) process, 2 sigma^4 (1 + a^2) / (n (1 - a^2))), and the
/// lag-one autocorrelation's error sqrt((1 - a^2) / n) (Bartlett).
void expectGaussMarkov(const std::vector<double>& series, double sigma, double a, const char* what) {
  const double n = static_cast<double>(series.size());
  const SeriesStatistics st = statisticsOf(series);
  const double stddevBound = 5.0 * std::sqrt((1.0 + a * a) / (2.0 * n * (1.0 - a * a)));
  const double lagBound = 5.0 * std::sqrt((1.0 - a * a) / n);
  EXPECT_LT(std::abs(st.stddev / sigma - 1.0), stddevBound) << what << ": " << st.stddev;
  EXPECT_LT(std::abs(st.lagOne - a), lagBound) << what << ": " << st.lagOne;
  EXPECT_LT(std::abs(st.mean), 5.0 * sigma * std::sqrt((1.0 + a) / ((1.0 - a) * n)))
      << what << ": " << st.mean;
  test::recordFigure(std::string(what) + "_stddev", st.stddev);
  test::recordFigure(std::string(what) + "_lag_one", st.lagOne);
}

TEST(WindModel, GustStatisticsMatchTheGaussMarkovProcessOverALongRun) {
  WindParameters p;
  p.horizontalGusts = {1.2, 3.0};
  p.verticalGusts = {0.5, 1.5};
  p.seed = 42;
  const double dt = 0.02;
  const int steps = 1000000;  // 5.6 hours at 50 Hz: thousands of correlation times
  expectGaussMarkov(gustSeries(p, 0, dt, steps), 1.2, std::exp(-dt / 3.0), "x");
  expectGaussMarkov(gustSeries(p, 1, dt, steps), 1.2, std::exp(-dt / 3.0), "y");
  expectGaussMarkov(gustSeries(p, 2, dt, steps), 0.5, std::exp(-dt / 1.5), "z");
}

TEST(WindModel, DiscretisationIsExactForStepsAsLongAsTheCorrelationTime) {
  // With dt = tau an Euler step would double the variance (sigma^2 / (1 - dt / (2 tau))) and give
  // a lag-one correlation of 0; the exact update keeps sigma and exp(-1).
  WindParameters p;
  p.horizontalGusts = {2.0, 0.8};
  p.seed = 3;
  const int steps = 200000;
  expectGaussMarkov(gustSeries(p, 0, 0.8, steps), 2.0, std::exp(-1.0), "coarse_x");
  expectGaussMarkov(gustSeries(p, 1, 2.4, steps), 2.0, std::exp(-3.0), "coarser_y");
}

TEST(WindModel, GustsAreDeterministicPerSeedAndIndependentPerAxis) {
  WindParameters p;
  p.horizontal = {2.0, 1.0};
  p.horizontalGusts.sigma = 1.0;
  p.verticalGusts.sigma = 0.4;
  p.seed = 11;
  WindModel a(p);
  WindModel b(p);
  p.seed = 12;
  WindModel c(p);
  p.seed = 11;
  p.verticalGusts.sigma = 0.0;
  WindModel noVertical(p);
  int differentSeedDiffers = 0;
  for (int k = 0; k < 5000; ++k) {
    ASSERT_EQ(a.velocity(), b.velocity()) << "step " << k;
    // The horizontal streams do not depend on whether the vertical axis draws.
    ASSERT_EQ(a.gust().head<2>(), noVertical.gust().head<2>()) << "step " << k;
    ASSERT_EQ(noVertical.gust().z(), 0.0);
    ASSERT_NE(a.gust().x(), a.gust().y());
    differentSeedDiffers += a.velocity() != c.velocity() ? 1 : 0;
    a.advance(0.02);
    b.advance(0.02);
    c.advance(0.02);
    noVertical.advance(0.02);
  }
  EXPECT_EQ(differentSeedDiffers, 5000);
}

TEST(WindModel, RefusesInvalidParametersAndSteps) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto withWind = [](auto change) {
    WindParameters p;
    change(p);
    return [p] { WindModel w(p); };
  };
  expectErrorNaming<InvalidArgumentError>(withWind([&](WindParameters& p) { p.horizontal.x() = nan; }),
                                          "steady x component [m/s] must be finite");
  expectErrorNaming<InvalidArgumentError>(withWind([&](WindParameters& p) { p.horizontal.y() = inf; }),
                                          "steady y component [m/s] must be finite, got inf");
  expectErrorNaming<InvalidArgumentError>(withWind([&](WindParameters& p) { p.vertical = nan; }),
                                          "steady vertical component [m/s] must be finite");
  expectErrorNaming<InvalidArgumentError>(
      withWind([&](WindParameters& p) { p.horizontalGusts.sigma = -1.0; }),
      "horizontal gust sigma [m/s] must be finite and >= 0, got -1");
  expectErrorNaming<InvalidArgumentError>(withWind([&](WindParameters& p) { p.horizontalGusts.sigma = nan; }),
                                          "horizontal gust sigma");
  expectErrorNaming<InvalidArgumentError>(withWind([&](WindParameters& p) { p.verticalGusts.sigma = inf; }),
                                          "vertical gust sigma");
  expectErrorNaming<InvalidArgumentError>(
      withWind([&](WindParameters& p) { p.horizontalGusts.correlationTime = 0.0; }),
      "horizontal gust correlation time [s] must be finite and positive, got 0");
  expectErrorNaming<InvalidArgumentError>(
      withWind([&](WindParameters& p) { p.verticalGusts.correlationTime = -2.0; }),
      "vertical gust correlation time [s] must be finite and positive, got -2");
  expectErrorNaming<InvalidArgumentError>(
      withWind([&](WindParameters& p) { p.verticalGusts.correlationTime = inf; }),
      "vertical gust correlation time");
  WindModel wind{WindParameters{}};
  expectErrorNaming<InvalidArgumentError>([&] { wind.advance(0.0); },
                                          "wind: time step [s] must be finite and positive, got 0");
  expectErrorNaming<InvalidArgumentError>([&] { wind.advance(-1.0); }, "time step");
  expectErrorNaming<InvalidArgumentError>([&] { wind.advance(nan); }, "time step");
  expectErrorNaming<InvalidArgumentError>([&] { wind.advance(inf); }, "time step");
  EXPECT_EQ(wind.time(), 0.0);
  expectErrorNaming<InvalidArgumentError>(
      [] { windBlowingTowards(-1.0, 0.0); },
      "windBlowingTowards: wind speed [m/s] must be finite and >= 0, got -1");
  expectErrorNaming<InvalidArgumentError>([&] { windComingFrom(nan, 0.0); }, "windComingFrom: wind speed");
  expectErrorNaming<InvalidArgumentError>([&] { windComingFrom(3.0, inf); },
                                          "windComingFrom: wind heading [rad] must be finite");
  expectErrorNaming<InvalidArgumentError>([&] { windBlowingTowards(3.0, nan); },
                                          "windBlowingTowards: wind heading");
}

}  // namespace
}  // namespace stp
