#include "stp/ompl/BandStateSampler.hpp"

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>

#include <cmath>
#include <memory>
#include <vector>

#include "stp/Heading.hpp"
#include "stp/grid/SyntheticTerrain.hpp"

namespace stp {
namespace {

namespace ob = ompl::base;

struct Fixture {
  std::shared_ptr<const TerrainBand> band;
  std::shared_ptr<const BandCells> cells;
  std::shared_ptr<DubinsAirplaneStateSpace> space;
};

Fixture fixtureOver(const TerrainShape& shape) {
  const GridGeometry g(0.0, 4000.0, 10.0, 400, 400);
  auto map = std::make_shared<const SafetyMap>(makeTerrain(g, shape), SurfaceParameters{});
  Fixture f;
  f.band = std::make_shared<const TerrainBand>(map);
  f.cells = std::make_shared<const BandCells>(f.band);
  f.space = std::make_shared<DubinsAirplaneStateSpace>(DubinsAirplaneLimits{},
                                                       PositionBox{0.0, 4000.0, 0.0, 4000.0, 0.0, 5000.0});
  return f;
}

TEST(BandStateSampler, EveryUniformSampleIsInsideTheBand) {
  const Fixture f = fixtureOver(AlpineTerrain{});
  BandStateSampler sampler(f.space.get(), f.cells, 7);
  ob::ScopedState<DubinsAirplaneStateSpace> s(f.space);
  for (int i = 0; i < 20000; ++i) {
    sampler.sampleUniform(s.get());
    const DubinsState d = DubinsAirplaneStateSpace::toDubinsState(s.get());
    ASSERT_TRUE(f.band->contains(d.x, d.y, d.z))
        << "sample " << i << " at (" << d.x << ", " << d.y << ", " << d.z << ")";
    ASSERT_GE(d.heading, -kPi);
    ASSERT_LT(d.heading, kPi);
  }
}

TEST(BandStateSampler, GuidedSamplesGatherAboutTheGuideInsideTheBand) {
  const Fixture f = fixtureOver(FlatTerrain{1000.0});
  auto guide = std::make_shared<SamplerGuide>();
  guide->states = {{1000.0, 1000.0, 1080.0, 0.5}, {2500.0, 3000.0, 1090.0, -2.0}};
  guide->share = 1.0;
  guide->spread = 30.0;
  guide->headingSpread = 0.2;
  BandStateSampler sampler(f.space.get(), f.cells, 11, guide);
  ob::ScopedState<DubinsAirplaneStateSpace> s(f.space);
  int near = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    sampler.sampleUniform(s.get());
    const DubinsState d = DubinsAirplaneStateSpace::toDubinsState(s.get());
    ASSERT_TRUE(f.band->contains(d.x, d.y, d.z));
    for (const DubinsState& g : guide->states) {
      // Within 3 standard deviations in position and 4 in heading.
      if (std::hypot(d.x - g.x, d.y - g.y) < 3.0 * guide->spread &&
          std::abs(normalizeHeading(d.heading - g.heading)) < 4.0 * guide->headingSpread) {
        ++near;
        break;
      }
    }
  }
  // A 2D Gaussian puts 1 - exp(-4.5) = 98.9 % within 3 sigma; the heading bound keeps 99.99 %.
  EXPECT_GT(near, static_cast<int>(0.985 * n));
}

TEST(BandStateSampler, HalfTheSharePutsAboutHalfTheSamplesNearTheGuide) {
  const Fixture f = fixtureOver(FlatTerrain{1000.0});
  auto guide = std::make_shared<SamplerGuide>();
  guide->states = {{2000.0, 2000.0, 1080.0, 0.0}};
  guide->share = 0.5;
  BandStateSampler sampler(f.space.get(), f.cells, 3, guide);
  ob::ScopedState<DubinsAirplaneStateSpace> s(f.space);
  int near = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    sampler.sampleUniform(s.get());
    const DubinsState d = DubinsAirplaneStateSpace::toDubinsState(s.get());
    if (std::hypot(d.x - 2000.0, d.y - 2000.0) < 4.0 * guide->spread) ++near;
  }
  // Guided: 0.5 * (1 - exp(-8)); uniform ones land there with probability pi (120 m)^2 / (4 km)^2.
  const double expected = 0.5 * (1.0 - std::exp(-8.0)) + 0.5 * kPi * 120.0 * 120.0 / (4000.0 * 4000.0);
  EXPECT_NEAR(static_cast<double>(near) / n, expected, 0.02);
}

TEST(BandStateSampler, SameSeedSameSamples) {
  const Fixture f = fixtureOver(AlpineTerrain{});
  auto guide = std::make_shared<SamplerGuide>();
  guide->states = {{2000.0, 2000.0, 1800.0, 0.0}};
  BandStateSampler a(f.space.get(), f.cells, 5, guide), b(f.space.get(), f.cells, 5, guide);
  ob::ScopedState<DubinsAirplaneStateSpace> sa(f.space), sb(f.space);
  for (int i = 0; i < 1000; ++i) {
    a.sampleUniform(sa.get());
    b.sampleUniform(sb.get());
    ASSERT_EQ(DubinsAirplaneStateSpace::toDubinsState(sa.get()).x,
              DubinsAirplaneStateSpace::toDubinsState(sb.get()).x);
    ASSERT_EQ(DubinsAirplaneStateSpace::toDubinsState(sa.get()).z,
              DubinsAirplaneStateSpace::toDubinsState(sb.get()).z);
  }
}

TEST(BandStateSampler, RejectsABadGuide) {
  const Fixture f = fixtureOver(FlatTerrain{1000.0});
  auto guide = std::make_shared<SamplerGuide>();
  guide->states = {{2000.0, 2000.0, 1080.0, 0.0}};
  guide->share = 1.5;
  EXPECT_THROW(BandStateSampler(f.space.get(), f.cells, 1, guide), InvalidArgumentError);
  guide->share = 0.5;
  guide->spread = 0.0;
  EXPECT_THROW(BandStateSampler(f.space.get(), f.cells, 1, guide), InvalidArgumentError);
}

}  // namespace
}  // namespace stp
