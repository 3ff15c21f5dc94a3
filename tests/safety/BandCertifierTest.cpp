#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/safety/BandCertifier.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp {
namespace {

struct Point3 {
  double x;
  double y;
  double z;
};

/// A straight 3D segment parameterised by horizontal arc length (|dp/ds| = 1, dz/ds = slope).
struct StraightPath {
  Point3 start;
  double heading;
  double horizontalLength;
  double slope;
  double length() const { return horizontalLength; }
  Point3 stateAt(double s) const {
    return {start.x + s * std::cos(heading), start.y + s * std::sin(heading), start.z + slope * s};
  }
};

GridGeometry testGrid(double cell = 10.0, std::ptrdiff_t n = 40) {
  return GridGeometry(0.0, static_cast<double>(n) * cell, cell, n, n);
}

/// Dense reference: the smallest margin to either layer over samples every `step` metres, or
/// -inf when a sample is unknown.
double bruteForceMinMargin(const StraightPath& path, const FloatGrid& lower, const FloatGrid& upper,
                           double step) {
  double worst = std::numeric_limits<double>::infinity();
  const auto n = static_cast<int>(std::ceil(path.length() / step));
  for (int i = 0; i <= n; ++i) {
    const Point3 p = path.stateAt(std::min(path.length(), i * step));
    const auto lo = sampleBilinear(lower, p.x, p.y);
    const auto hi = sampleBilinear(upper, p.x, p.y);
    if (!lo || !hi) return -std::numeric_limits<double>::infinity();
    worst = std::min({worst, p.z - *lo, *hi - p.z});
  }
  return worst;
}

TEST(BandCertifier, OneCellSpikeBetweenSamplesIsCaught) {
  const GridGeometry g = testGrid();
  FloatGrid lower(g, 100.0f);
  const FloatGrid upper(g, 400.0f);
  lower(20, 20) = 350.0f;  // a mast one cell wide
  const BandCertifier certifier(lower, upper);
  // Level flight at 200 m straight over the spike's centre: samples 10 m apart at the cell edges
  // would see only the shoulders.
  const StraightPath over{{g.cellCentreX(10) + 5.0, g.cellCentreY(20), 200.0}, 0.0, 200.0, 0.0};
  EXPECT_FALSE(certifier.certify(over, 0.0).safe);
  // The same flight two cells north never enters a patch the spike touches.
  const StraightPath beside{{g.cellCentreX(10) + 5.0, g.cellCentreY(18), 200.0}, 0.0, 200.0, 0.0};
  const auto result = certifier.certify(beside, 0.0);
  EXPECT_TRUE(result.safe);
  EXPECT_NEAR(result.minLowerMargin, 100.0, 1e-9);
  EXPECT_NEAR(result.minUpperMargin, 200.0, 1e-9);
}

TEST(BandCertifier, NarrowRidgeCrossingIsCaught) {
  const GridGeometry g = testGrid();
  FloatGrid lower(g, 100.0f);
  const FloatGrid upper(g, 600.0f);
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) lower(std::min<std::ptrdiff_t>(r, g.cols() - 1), r) = 450.0f;
  const BandCertifier certifier(lower, upper);
  // Crosses the diagonal ridge at a shallow angle, 100 m below its crest.
  const StraightPath crossing{{g.cellCentreX(5), g.cellCentreY(30), 350.0}, 0.3, 300.0, 0.0};
  ASSERT_LT(bruteForceMinMargin(crossing, lower, upper, 0.01), 0.0);
  EXPECT_FALSE(certifier.certify(crossing, 0.0).safe);
  // Climbing over the ridge with margin is fine.
  const StraightPath over{{g.cellCentreX(5), g.cellCentreY(30), 500.0}, 0.3, 300.0, 0.0};
  EXPECT_TRUE(certifier.certify(over, 0.0).safe);
}

TEST(BandCertifier, UnknownValuesAreNeverCertified) {
  const GridGeometry g = testGrid();
  FloatGrid lower(g, 100.0f);
  const FloatGrid upper(g, 400.0f);
  lower(20, 20) = std::numeric_limits<float>::quiet_NaN();
  const BandCertifier certifier(lower, upper);
  EXPECT_FALSE(
      certifier.certify(StraightPath{{g.cellCentreX(10), g.cellCentreY(20), 200.0}, 0.0, 200.0, 0.0}, 0.0)
          .safe);
  EXPECT_TRUE(
      certifier.certify(StraightPath{{g.cellCentreX(10), g.cellCentreY(17), 200.0}, 0.0, 200.0, 0.0}, 0.0)
          .safe);
  EXPECT_FALSE(certifier.isInside(g.cellCentreX(20), g.cellCentreY(20), 200.0));
}

/// A path that clips, between its samples, only the corner of a bilinear patch whose far corner
/// (the patch's (c + 1, r + 1) value) is unknown. The patch's gradient bound must be "none":
/// std::max(finite, NaN) returns the finite value, and a bound built that way let such a path
/// through (found by a planned path that the 0.25 m audit refused and the 1 m audit missed).
TEST(BandCertifier, ClippingThePatchOfAnUnknownFarCornerIsNotCertified) {
  const GridGeometry g = testGrid(10.0, 12);
  FloatGrid lower(g, 0.0f);
  const FloatGrid upper(g, 100.0f);
  lower(5, 5) = std::numeric_limits<float>::quiet_NaN();  // centre (55, 65)
  const BandCertifier certifier(lower, upper);
  // Patch (4, 4) spans x in [45, 55], y in [65, 75]; its corner (45, 75) is known, its far corner
  // (55, 65) is not. The 45 deg line y = x + 29.7 is inside that patch only for x in [45, 45.3]
  // and nowhere else near the unknown value.
  const StraightPath clip{{25.3, 55.0, 50.0}, kPi / 4.0, 57.0, 0.0};  // no sample lands in the clip
  ASSERT_FALSE(sampleBilinear(lower, 45.15, 74.85).has_value());
  ASSERT_TRUE(sampleBilinear(lower, 44.9, 74.6).has_value());
  EXPECT_EQ(bruteForceMinMargin(clip, lower, upper, 0.01), -std::numeric_limits<double>::infinity());
  EXPECT_FALSE(certifier.certify(clip, 0.0).safe);
  // The same line 1 m further north-west stays clear of every patch that touches the unknown value.
  const StraightPath clear{{25.3 - 0.7071, 55.0 + 0.7071, 50.0}, kPi / 4.0, 57.0, 0.0};
  EXPECT_GT(bruteForceMinMargin(clear, lower, upper, 0.01), 0.0);
  EXPECT_TRUE(certifier.certify(clear, 0.0).safe);
}

TEST(BandCertifier, LeavingTheMapIsNotCertified) {
  const GridGeometry g = testGrid();
  const FloatGrid lower(g, 100.0f);
  const FloatGrid upper(g, 400.0f);
  const BandCertifier certifier(lower, upper);
  const StraightPath out{{g.cellCentreX(35), g.cellCentreY(20), 200.0}, 0.0, 100.0, 0.0};
  const auto result = certifier.certify(out, 0.0);
  EXPECT_FALSE(result.safe);
  EXPECT_GT(result.failureArcLength, 40.0);
  EXPECT_LT(result.failureArcLength, 60.0);
}

TEST(BandCertifier, ClimbThroughTheCeilingFailsWhereItCrosses) {
  const GridGeometry g = testGrid();
  const FloatGrid lower(g, 100.0f);
  const FloatGrid upper(g, 300.0f);
  const BandCertifier certifier(lower, upper);
  const StraightPath climb{
      {g.cellCentreX(5), g.cellCentreY(20), 200.0}, 0.0, 300.0, 0.5};  // crosses at s = 200
  const auto result = certifier.certify(climb, 0.5);
  EXPECT_FALSE(result.safe);
  EXPECT_NEAR(result.failureArcLength, 200.0, 1.0);
}

/// The property that makes it a guarantee: on random layers with spikes and holes, whatever is
/// certified is inside the band at every dense sample, and whatever is refused either leaves
/// the band or grazes its edge within the documented resolution.
TEST(BandCertifier, CertifiedPathsAreInsideTheBandAtEveryDenseSample) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int certified = 0;
  int refused = 0;
  int grazing = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const double cell = trial % 3 == 0 ? 2.0 : (trial % 3 == 1 ? 10.0 : 25.0);
    const GridGeometry g = testGrid(cell, 30);
    FloatGrid lower(g);
    FloatGrid upper(g);
    const double fx = 0.02 + 0.3 * unit(rng);
    const double fy = 0.02 + 0.3 * unit(rng);
    const double amplitude = 80.0 * unit(rng);
    for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
      for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
        const double base =
            100.0 + amplitude * std::sin(fx * static_cast<double>(c)) * std::cos(fy * static_cast<double>(r));
        lower(c, r) = static_cast<float>(base);
        upper(c, r) = static_cast<float>(base + 60.0 + 40.0 * unit(rng));
      }
    }
    for (int spike = 0; spike < 4; ++spike) {
      const auto c = static_cast<std::ptrdiff_t>(unit(rng) * 30.0) % 30;
      const auto r = static_cast<std::ptrdiff_t>(unit(rng) * 30.0) % 30;
      lower(c, r) += static_cast<float>(150.0 * unit(rng));
    }
    if (trial % 10 == 0) lower(15, 15) = std::numeric_limits<float>::quiet_NaN();
    const BandCertifier certifier(lower, upper);
    const double extent = 30.0 * cell;
    const StraightPath path{
        {extent * (0.1 + 0.8 * unit(rng)), extent * (0.1 + 0.8 * unit(rng)), 120.0 + 100.0 * unit(rng)},
        2.0 * kPi * unit(rng),
        0.7 * extent * unit(rng),
        0.3 * (unit(rng) - 0.5)};
    const double slope = std::abs(path.slope);
    const auto result = certifier.certify(path, slope);
    const double reference = bruteForceMinMargin(path, lower, upper, 0.005);
    if (result.safe) {
      ++certified;
      ASSERT_GT(reference, 0.0) << "trial " << trial << ": certified but leaves the band";
      ASSERT_LE(std::min(result.minLowerMargin, result.minUpperMargin), reference + 1e-9)
          << "trial " << trial;
    } else {
      ++refused;
      if (reference > 0.0) {
        ++grazing;
        // Only a near-touch may be refused: within the steepest layer slope times the resolution.
        ASSERT_LT(reference, 0.5) << "trial " << trial << ": refused with a clear margin";
      }
    }
  }
  EXPECT_GT(certified, 100);
  EXPECT_GT(refused, 100);
  RecordProperty("certified", certified);
  RecordProperty("refused", refused);
  RecordProperty("refused_while_inside", grazing);
}

TEST(BandCertifier, RejectsInconsistentInput) {
  const GridGeometry g = testGrid();
  const FloatGrid lower(g, 0.0f);
  const FloatGrid upper(g, 10.0f);
  const FloatGrid otherGrid(testGrid(5.0), 10.0f);
  EXPECT_THROW(BandCertifier(lower, otherGrid), InvalidArgumentError);
  EXPECT_THROW(BandCertifier(lower, upper, 0.0), InvalidArgumentError);
  const BandCertifier certifier(lower, upper);
  const StraightPath path{{50.0, 50.0, 5.0}, 0.0, 10.0, 0.0};
  EXPECT_THROW((void)certifier.certify(path, -0.1), InvalidArgumentError);
  EXPECT_THROW((void)certifier.certify(path, std::nan("")), InvalidArgumentError);
}

}  // namespace
}  // namespace stp

namespace stp {
namespace {

/// The certifier on what it will really check: Dubins airplane paths between random states in
/// the band of a procedural alpine map, against samples every 5 cm along each path.
TEST(BandCertifier, DubinsPathsOverAlpineTerrainAreCertifiedOnlyWhenInsideEverywhere) {
  const ElevationGrid dem = makeTerrain(GridGeometry(2600000.0, 1200000.0, 10.0, 200, 200), AlpineTerrain{3});
  const SafetyMap map(dem, SurfaceParameters{});
  const BandCertifier certifier(map.minSurfaceLayer(), map.maxSurfaceLayer());
  const DubinsAirplane airplane(DubinsAirplaneLimits{66.67, 0.15, 0.15});
  std::mt19937_64 rng(99);
  const Bounds b = map.geometry().bounds();
  std::uniform_real_distribution<double> ux(b.minX, b.maxX);
  std::uniform_real_distribution<double> uy(b.minY, b.maxY);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto randomBandState = [&]() {
    for (;;) {
      const double x = ux(rng);
      const double y = uy(rng);
      const auto lo = map.tryMinSurface(x, y);
      const auto hi = map.tryMaxSurface(x, y);
      if (lo && hi && *hi > *lo)
        return DubinsState{x, y, *lo + unit(rng) * (*hi - *lo), kTwoPi * unit(rng) - kPi};
    }
  };
  int certified = 0;
  int refusedInside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const DubinsState from = randomBandState();
    DubinsState to = randomBandState();
    // Short hops, as a planner's tree edges are; some long ones too.
    const double reach = trial % 4 == 0 ? 1500.0 : 300.0;
    const double dx = to.x - from.x;
    const double dy = to.y - from.y;
    const double d = std::hypot(dx, dy);
    if (d > reach) {
      to = {from.x + dx * reach / d, from.y + dy * reach / d, to.z, to.heading};
      const auto lo = map.tryMinSurface(to.x, to.y);
      const auto hi = map.tryMaxSurface(to.x, to.y);
      if (!lo || !hi || !(*hi > *lo)) continue;
      to.z = *lo + unit(rng) * (*hi - *lo);
    }
    FlightPath path;
    path.append(airplane.solve(from, to).path);
    const auto result = certifier.certify(path, path.maxVerticalSlope());
    double worst = std::numeric_limits<double>::infinity();
    for (double s = 0.0; s <= path.length(); s += 0.05) {
      const DubinsState p = path.stateAt(s);
      const auto lo = map.tryMinSurface(p.x, p.y);
      const auto hi = map.tryMaxSurface(p.x, p.y);
      worst = (!lo || !hi) ? -1.0 : std::min({worst, p.z - *lo, *hi - p.z});
      if (worst < 0.0) break;
    }
    if (result.safe) {
      ++certified;
      ASSERT_GT(worst, 0.0) << "trial " << trial << ": certified but leaves the band";
    } else if (worst > 0.5) {
      ++refusedInside;
    }
  }
  EXPECT_GT(certified, 40);
  EXPECT_EQ(refusedInside, 0);
}

}  // namespace
}  // namespace stp
