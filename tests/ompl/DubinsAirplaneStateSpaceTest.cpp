#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "stp/ompl/DubinsAirplaneStateSpace.hpp"
#include "support/DubinsChecks.hpp"
#include "support/Figures.hpp"

namespace stp {
namespace {

namespace ob = ompl::base;
using test::checkPathContract;
using test::RandomStates;

constexpr double kDeg = kPi / 180.0;
const DubinsAirplaneLimits kLimits{66.67, 15.0 * kDeg, 20.0 * kDeg};
const PositionBox kBox{-1000.0, 1000.0, -1000.0, 1000.0, -400.0, 400.0};

std::shared_ptr<DubinsAirplaneStateSpace> makeSpace() {
  auto space = std::make_shared<DubinsAirplaneStateSpace>(kLimits, kBox);
  space->setup();
  return space;
}

using State = ob::ScopedState<DubinsAirplaneStateSpace>;

State makeState(const std::shared_ptr<DubinsAirplaneStateSpace>& space, const DubinsState& s) {
  State state(space);
  state->set(s);
  return state;
}

TEST(DubinsAirplaneStateSpace, DistanceIsTheDubinsAirplaneLength) {
  auto space = makeSpace();
  RandomStates states(11, 900.0, 350.0);
  for (int i = 0; i < 20000; ++i) {
    const DubinsState a = states(), b = states();
    const State sa = makeState(space, a), sb = makeState(space, b);
    ASSERT_EQ(space->distance(sa.get(), sb.get()), space->airplane().distance(a, b));
  }
}

TEST(DubinsAirplaneStateSpace, InterpolateFliesTheSamePath) {
  auto space = makeSpace();
  RandomStates states(12, 900.0, 350.0);
  State out(space);
  for (int i = 0; i < 2000; ++i) {
    const DubinsState a = states(), b = states();
    const State sa = makeState(space, a), sb = makeState(space, b);
    const double length = space->distance(sa.get(), sb.get());
    const DubinsPath path = space->airplane().solve(a, b).path;
    // distance() takes the closed form: the optimum, which an optimal medium path reaches to
    // the search tolerance, else the path's length to rounding.
    ASSERT_NEAR(path.length(), length, 1e-9 * length);
    for (double t : {0.0, 0.1, 0.37, 0.5, 0.99, 1.0}) {
      space->interpolate(sa.get(), sb.get(), t, out.get());
      const DubinsState expected = path.stateAt(t * path.length());
      const DubinsState got = DubinsAirplaneStateSpace::toDubinsState(out.get());
      ASSERT_LT(test::positionError(got, expected), 1e-9) << i << " t=" << t;
      ASSERT_LT(test::headingError(got, expected), 1e-12);
      ASSERT_GE(out->getHeading(), -kPi);
      ASSERT_LT(out->getHeading(), kPi);
    }
    space->interpolate(sa.get(), sb.get(), 1.0, out.get());
    ASSERT_LT(test::positionError(DubinsAirplaneStateSpace::toDubinsState(out.get()), b), 1e-9);
    space->interpolate(sa.get(), sb.get(), 0.0, out.get());
    ASSERT_LT(test::positionError(DubinsAirplaneStateSpace::toDubinsState(out.get()), a), 1e-9);
  }
}

TEST(DubinsAirplaneStateSpace, CachedAndUncachedAnswersAreIdentical) {
  auto cached = makeSpace();
  auto uncached = makeSpace();
  uncached->setPathCaching(false);
  RandomStates states(13, 900.0, 350.0);
  State out1(cached), out2(uncached);
  for (int i = 0; i < 2000; ++i) {
    const DubinsState a = states(), b = states();
    const State sa = makeState(cached, a), sb = makeState(cached, b);
    // Interleave two spaces and both argument orders so a stale cache entry would show.
    ASSERT_EQ(cached->distance(sa.get(), sb.get()), uncached->distance(sa.get(), sb.get()));
    ASSERT_EQ(cached->distance(sb.get(), sa.get()), uncached->distance(sb.get(), sa.get()));
    for (double t : {0.25, 0.75}) {
      cached->interpolate(sa.get(), sb.get(), t, out1.get());
      uncached->interpolate(sa.get(), sb.get(), t, out2.get());
      ASSERT_EQ(out1->getX(), out2->getX());
      ASSERT_EQ(out1->getZ(), out2->getZ());
      ASSERT_EQ(out1->getHeading(), out2->getHeading());
    }
    // A motion check's order: the path first, then its cost from the same cache entry.
    cached->interpolate(sb.get(), sa.get(), 0.5, out1.get());
    ASSERT_EQ(cached->distance(sb.get(), sa.get()), uncached->distance(sb.get(), sa.get()));
  }
}

/// RRT*'s access pattern: a pool of states asked about in random order and both directions, so
/// pairs come back after others have taken (and collided in) the cache's slots.
TEST(DubinsAirplaneStateSpace, RevisitedPairsInRandomOrderGetTheUncachedAnswers) {
  auto cached = makeSpace();
  auto uncached = makeSpace();
  uncached->setPathCaching(false);
  RandomStates states(29, 900.0, 350.0);
  std::vector<State> pool;
  for (int i = 0; i < 40; ++i) pool.push_back(makeState(cached, states()));
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
  State out1(cached), out2(uncached);
  for (int i = 0; i < 20000; ++i) {
    const State& a = pool[pick(rng)];
    const State& b = pool[pick(rng)];
    ASSERT_EQ(cached->distance(a.get(), b.get()), uncached->distance(a.get(), b.get()));
    if (i % 3 == 0) {
      cached->interpolate(a.get(), b.get(), 0.5, out1.get());
      uncached->interpolate(a.get(), b.get(), 0.5, out2.get());
      ASSERT_EQ(out1->getX(), out2->getX());
      ASSERT_EQ(out1->getY(), out2->getY());
      ASSERT_EQ(out1->getHeading(), out2->getHeading());
    }
  }
}

TEST(DubinsAirplaneStateSpace, CoincidentStatesInterpolateToThatState) {
  auto space = makeSpace();
  const State a = makeState(space, {321.0, -54.0, 120.0, 2.5});
  State out(space);
  EXPECT_EQ(space->distance(a.get(), a.get()), 0.0);
  space->interpolate(a.get(), a.get(), 0.5, out.get());
  EXPECT_EQ(out->getX(), 321.0);
  EXPECT_EQ(out->getY(), -54.0);
  EXPECT_EQ(out->getZ(), 120.0);
  EXPECT_EQ(out->getHeading(), 2.5);
}

TEST(DubinsAirplaneStateSpace, HeadingsAtAndBeyondPiAreNormalised) {
  auto space = makeSpace();
  State plusPi(space), minusPi(space), wide(space);
  plusPi->setX(0.0);
  plusPi->setY(0.0);
  plusPi->setZ(0.0);
  // Bypass setHeading's normalisation, as a deserialised or hand-built state could.
  plusPi->as<ob::SO2StateSpace::StateType>(1)->value = kPi;
  minusPi = plusPi;
  minusPi->as<ob::SO2StateSpace::StateType>(1)->value = -kPi;
  wide = plusPi;
  wide->as<ob::SO2StateSpace::StateType>(1)->value = kPi + 4.0 * kTwoPi;
  EXPECT_EQ(space->distance(plusPi.get(), minusPi.get()), 0.0);
  EXPECT_NEAR(space->distance(plusPi.get(), wide.get()), 0.0, 1e-9);
  const State goal = makeState(space, {300.0, 200.0, 30.0, 1.0});
  EXPECT_EQ(space->distance(plusPi.get(), goal.get()), space->distance(minusPi.get(), goal.get()));
  space->enforceBounds(plusPi.get());
  EXPECT_EQ(plusPi->getHeading(), -kPi);
  space->enforceBounds(wide.get());
  EXPECT_GE(wide->getHeading(), -kPi);
  EXPECT_LT(wide->getHeading(), kPi);
  State out(space);
  space->interpolate(goal.get(), minusPi.get(), 1.0, out.get());
  EXPECT_EQ(out->getHeading(), -kPi);
}

TEST(DubinsAirplaneStateSpace, NonFiniteStatesAreRejectedNotInfinitelyFar) {
  auto space = makeSpace();
  const State ok = makeState(space, {0.0, 0.0, 0.0, 0.0});
  State out(space);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    for (int field = 0; field < 4; ++field) {
      State s = makeState(space, {1.0, 2.0, 3.0, 0.5});
      if (field == 0) s->setX(bad);
      if (field == 1) s->setY(bad);
      if (field == 2) s->setZ(bad);
      if (field == 3) s->as<ob::SO2StateSpace::StateType>(1)->value = bad;
      EXPECT_THROW(space->distance(ok.get(), s.get()), InvalidArgumentError);
      EXPECT_THROW(space->distance(s.get(), ok.get()), InvalidArgumentError);
      EXPECT_THROW(space->validSegmentCount(ok.get(), s.get()), InvalidArgumentError);
      EXPECT_THROW(space->interpolate(ok.get(), s.get(), 0.5, out.get()), InvalidArgumentError);
      EXPECT_FALSE(space->satisfiesBounds(s.get()));
    }
  }
  EXPECT_THROW(space->interpolate(ok.get(), ok.get(), std::nan(""), out.get()), InvalidArgumentError);
}

TEST(DubinsAirplaneStateSpace, ValidSegmentCountFollowsThePathLength) {
  auto space = makeSpace();
  space->setLongestValidSegmentLength(5.0);
  // 10 m apart side by side: the path is a loop of about 2 pi R.
  const State a = makeState(space, {0.0, 0.0, 0.0, 0.0});
  const State side = makeState(space, {0.0, 10.0, 0.0, 0.0});
  const double loop = space->distance(a.get(), side.get());
  EXPECT_GT(loop, 400.0);
  EXPECT_EQ(space->validSegmentCount(a.get(), side.get()), static_cast<unsigned>(std::ceil(loop / 5.0)));
  // OMPL 1.5.2's own Dubins space asks for one check on the same loop (its compound count
  // follows the straight-line distance); ours asks for one per 5 m of flight.
  auto dubins2d = std::make_shared<ob::DubinsStateSpace>(kLimits.turnRadius);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(-1000.0);
  bounds.setHigh(1000.0);
  dubins2d->setBounds(bounds);
  dubins2d->setLongestValidSegmentFraction(5.0 / dubins2d->getMaximumExtent());
  dubins2d->setup();
  ob::ScopedState<ob::SE2StateSpace> p(dubins2d), q(dubins2d);
  p->setXY(0.0, 0.0);
  p->setYaw(0.0);
  q->setXY(0.0, 10.0);
  q->setYaw(0.0);
  EXPECT_GT(dubins2d->distance(p.get(), q.get()), 400.0);
  EXPECT_LT(dubins2d->validSegmentCount(p.get(), q.get()),
            space->validSegmentCount(a.get(), side.get()) / 10);
  RecordProperty("ompl_dubins_checks", static_cast<int>(dubins2d->validSegmentCount(p.get(), q.get())));
  RecordProperty("our_checks", static_cast<int>(space->validSegmentCount(a.get(), side.get())));
  // More flight, more checks: the count is ceil(length / spacing) for random pairs.
  RandomStates states(14, 900.0, 350.0);
  for (int i = 0; i < 5000; ++i) {
    const State s1 = makeState(space, states()), s2 = makeState(space, states());
    const double d = space->distance(s1.get(), s2.get());
    ASSERT_EQ(space->validSegmentCount(s1.get(), s2.get()), static_cast<unsigned>(std::ceil(d / 5.0)));
  }
}

TEST(DubinsAirplaneStateSpace, IsAQuasiMetricThatPassesOmplsOtherSanityChecks) {
  auto space = makeSpace();
  EXPECT_FALSE(space->isMetricSpace());
  EXPECT_FALSE(space->hasSymmetricDistance());
  EXPECT_FALSE(space->hasSymmetricInterpolate());
  EXPECT_NO_THROW(space->sanityChecks());
  // Asymmetric indeed.
  const State a = makeState(space, {0.0, 0.0, 0.0, 0.0}), b = makeState(space, {100.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(space->distance(a.get(), b.get()), 100.0, 1e-9);
  EXPECT_GT(space->distance(b.get(), a.get()), 300.0);
  // The extent bounds every distance between states of the box.
  RandomStates states(15, 1000.0, 400.0);
  for (int i = 0; i < 20000; ++i) {
    const State s1 = makeState(space, states()), s2 = makeState(space, states());
    ASSERT_LE(space->distance(s1.get(), s2.get()), space->getMaximumExtent());
  }
}

TEST(DubinsAirplaneStateSpace, BoundsComeFromTheBoxAndAreValidated) {
  auto space = makeSpace();
  State s = makeState(space, {1500.0, -2000.0, 0.0, 0.0});
  EXPECT_FALSE(space->satisfiesBounds(s.get()));
  space->enforceBounds(s.get());
  EXPECT_EQ(s->getX(), 1000.0);
  EXPECT_EQ(s->getY(), -1000.0);
  EXPECT_TRUE(space->satisfiesBounds(s.get()));
  EXPECT_THROW(DubinsAirplaneStateSpace(kLimits, {0.0, 0.0, 0.0, 1.0, 0.0, 1.0}), InvalidArgumentError);
  EXPECT_THROW(DubinsAirplaneStateSpace(kLimits, {0.0, 1.0, 0.0, 1.0, 0.0, std::nan("")}),
               InvalidArgumentError);
  EXPECT_THROW(DubinsAirplaneStateSpace({-1.0, 0.2, 0.2}, kBox), InvalidArgumentError);
  EXPECT_THROW(space->setLongestValidSegmentLength(0.0), InvalidArgumentError);
}

}  // namespace
}  // namespace stp
