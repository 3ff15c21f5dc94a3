#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include "dubins/detail/DubinsWords.hpp"
#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/dubins/DubinsAirplanePlan.hpp"
#include "stp/dubins/DubinsPath.hpp"
#include "stp/dubins/DubinsSegment.hpp"
#include "support/DubinsChecks.hpp"
#include "support/Figures.hpp"

namespace stp {
namespace {

using test::checkPathContract;
using test::propertyPairCount;
using test::RandomStates;

constexpr double kDeg = kPi / 180.0;

// The paper's vehicle: R = 66.67 m; climb and descent limits differ on purpose.
DubinsAirplaneLimits testLimits() { return {66.67, 15.0 * kDeg, 20.0 * kDeg}; }

// OMPL 1.5's own planar Dubins length: a peer nobody here wrote.
class OmplPlanar {
 public:
  explicit OmplPlanar(double radius)
      : space_(std::make_shared<ompl::base::DubinsStateSpace>(radius, false)), a_(space_), b_(space_) {}
  double operator()(const DubinsState& from, const DubinsState& to) {
    a_->setXY(from.x, from.y);
    a_->setYaw(normalizeHeading(from.heading));
    b_->setXY(to.x, to.y);
    b_->setYaw(normalizeHeading(to.heading));
    return space_->distance(a_.get(), b_.get());
  }

 private:
  std::shared_ptr<ompl::base::DubinsStateSpace> space_;
  ompl::base::ScopedState<ompl::base::SE2StateSpace> a_, b_;
};

// OMPL 1.5.2 snaps an arc within 5e-7 rad below a whole turn to zero and then asserts that its
// word still closes, which aborts the process when the straight is long (seen once in 1e6 of
// our random pairs). Pairs where any word has such an arc are left out of the comparison
// (and counted): there OMPL's own answer is off by up to 5e-7 times the path length.
bool omplWouldSnap(const DubinsState& from, const DubinsState& to, double radius) {
  const detail::UnitPose a = detail::makeUnitPose(0.0, 0.0, from.heading);
  const detail::UnitPose b =
      detail::makeUnitPose((to.x - from.x) / radius, (to.y - from.y) / radius, to.heading);
  for (int w = 0; w < detail::kDubinsWordCount; ++w) {
    const detail::WordSolution s = detail::solveWord(static_cast<detail::DubinsWord>(w), a, b);
    const bool ccc = w >= static_cast<int>(detail::DubinsWord::kRlr);
    if (s.feasible && (s.t > kTwoPi - 1e-6 || s.q > kTwoPi - 1e-6 || (ccc && s.p > kTwoPi - 1e-6)))
      return true;
  }
  return false;
}

double gammaLimit(const DubinsAirplaneLimits& l, double dz) {
  return dz >= 0.0 ? l.maxClimbAngle : l.maxDescentAngle;
}

// max(sqrt(L^2 + dz^2), |dz| / sin(gamma)): no path of this model can be shorter.
double oracleBound(double planar, double dz, const DubinsAirplaneLimits& l) {
  return std::max(std::hypot(planar, dz), std::fabs(dz) / std::sin(gammaLimit(l, dz)));
}

TEST(DubinsAirplane, RandomPairsEndAtTheGoalWithinTheLimits) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane airplane(limits);
  RandomStates states(1, 600.0, 250.0);
  const int n = propertyPairCount();
  int failures = 0, cases[3] = {0, 0, 0};
  double worstGap = 0.0, worstMediumGap = 0.0;
  for (int i = 0; i < n; ++i) {
    const DubinsState from = states(), to = states();
    const DubinsAirplaneSolution sol = airplane.solve(from, to);
    ++cases[static_cast<int>(sol.altitudeCase)];
    const std::string problem = checkPathContract(sol.path, from, to, limits);
    if (!problem.empty() && ++failures <= 5) ADD_FAILURE() << "pair " << i << ": " << problem;
    // distance() takes the closed form where there is one: the path's length to rounding, or in
    // the optimal medium case the optimum L*, which the path reaches to the search tolerance
    // (1e-10 relative) and never undercuts.
    const double distance = airplane.distance(from, to), length = sol.path.length();
    // What a cache that solved the pair first answers: the same number, bit for bit.
    if (airplane.plan(from, to).distance != distance && ++failures <= 5) {
      ADD_FAILURE() << "pair " << i << ": the plan's distance differs from distance()";
    }
    const bool medium = sol.altitudeCase == AltitudeCase::kMedium && !sol.mediumFallback;
    const double gap = std::fabs(distance - length) / std::max(1.0, length);
    (medium ? worstMediumGap : worstGap) = std::max(medium ? worstMediumGap : worstGap, gap);
    if (!(gap <= (medium ? 1e-9 : 1e-12)) || (medium && distance > length * (1.0 + 1e-15))) {
      if (++failures <= 5)
        ADD_FAILURE() << "pair " << i << ": distance() " << distance << ", path " << length;
    }
  }
  EXPECT_EQ(failures, 0);
  test::recordFigure("worst_relative_difference", worstGap);
  test::recordFigure("worst_relative_difference_optimal_medium", worstMediumGap);
  RecordProperty("low", cases[0]);
  RecordProperty("medium", cases[1]);
  RecordProperty("high", cases[2]);
  EXPECT_GT(cases[0], n / 20);
  EXPECT_GT(cases[1], n / 20);
  EXPECT_GT(cases[2], n / 20);
}

TEST(DubinsAirplane, ShortRangePairsEndAtTheGoalWithinTheLimits) {
  // States closer than 2 R, where CCC words and the loop cases live.
  const DubinsAirplaneLimits limits = testLimits();
  for (MediumAltitudeMode mode : {MediumAltitudeMode::kOptimal, MediumAltitudeMode::kSubOptimal}) {
    const DubinsAirplane airplane(limits, mode);
    RandomStates states(2, 66.0, 60.0);
    int failures = 0;
    for (int i = 0; i < propertyPairCount() / 5; ++i) {
      const DubinsState from = states(), to = states();
      const std::string problem = checkPathContract(airplane.solve(from, to).path, from, to, limits);
      if (!problem.empty() && ++failures <= 5) ADD_FAILURE() << "pair " << i << ": " << problem;
    }
    EXPECT_EQ(failures, 0);
  }
}

TEST(DubinsAirplane, ZeroAltitudeDifferenceEqualsOmplDubinsStateSpace) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane airplane(limits);
  const DubinsAirplane exhaustive(limits, MediumAltitudeMode::kOptimal, PlanarWordSearch::kExhaustive);
  OmplPlanar ompl(limits.turnRadius);
  RandomStates states(3, 600.0, 0.0);
  int failures = 0, skipped = 0;
  double worst = 0.0;
  for (int i = 0; i < propertyPairCount(); ++i) {
    DubinsState from = states(), to = states();
    to.z = from.z;
    if (omplWouldSnap(from, to, limits.turnRadius)) {
      ++skipped;
      continue;
    }
    const double expected = ompl(from, to);
    const double ours = airplane.distance(from, to);
    const double rel = std::fabs(ours - expected) / std::max(expected, 1e-300);
    worst = std::max(worst, rel);
    if (rel > 1e-9 && ++failures <= 5)
      ADD_FAILURE() << "pair " << i << ": ours " << ours << " OMPL " << expected;
    if (!(std::fabs(exhaustive.distance(from, to) - ours) <= 1e-12 * std::max(1.0, ours)) && ++failures <= 5)
      ADD_FAILURE() << "pair " << i << ": exhaustive differs";
  }
  EXPECT_EQ(failures, 0);
  EXPECT_LT(skipped, propertyPairCount() / 10000 + 2);
  test::recordFigure("worst_relative_difference", worst);
  RecordProperty("skipped_ompl_would_snap", skipped);
}

TEST(DubinsAirplane, ClassifiedAndExhaustiveWordsGiveTheSameLength) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane classified(limits);
  const DubinsAirplane exhaustive(limits, MediumAltitudeMode::kOptimal, PlanarWordSearch::kExhaustive);
  RandomStates states(4, 1500.0, 300.0);
  int differing = 0;
  for (int i = 0; i < propertyPairCount(); ++i) {
    const DubinsState from = states(), to = states();
    const double c = classified.planarDistance(from, to), e = exhaustive.planarDistance(from, to);
    if (!(std::fabs(c - e) <= 1e-13 * std::max(1.0, e))) ++differing;
    // The paths take the same word with the same arcs (DubinsWords tests it bit for bit); their
    // altitude constructions start from the two lengths, equal to rounding.
    const double pc = classified.solve(from, to).path.length(), pe = exhaustive.solve(from, to).path.length();
    if (!(std::fabs(pc - pe) <= 1e-12 * std::max(1.0, pe))) ++differing;
  }
  EXPECT_EQ(differing, 0);
}

TEST(DubinsAirplane, LowAltitudeIsThePlanarLengthOverCosGamma) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane airplane(limits);
  OmplPlanar ompl(limits.turnRadius);
  RandomStates states(5, 600.0, 40.0);
  int low = 0;
  for (int i = 0; i < propertyPairCount() / 10; ++i) {
    const DubinsState from = states(), to = states();
    const DubinsAirplaneSolution sol = airplane.solve(from, to);
    if (sol.altitudeCase != AltitudeCase::kLow || omplWouldSnap(from, to, limits.turnRadius)) continue;
    ++low;
    const double planar = ompl(from, to);
    const double gamma = std::atan2(to.z - from.z, planar);
    EXPECT_NEAR(sol.path.length(), planar / std::cos(gamma), 1e-9 * planar);
    EXPECT_LE(std::fabs(gamma), gammaLimit(limits, to.z - from.z) * (1.0 + 1e-12));
  }
  EXPECT_GT(low, propertyPairCount() / 20);
}

TEST(DubinsAirplane, LengthMeetsTheClosedFormOracleAndOptimalMediumBeatsSubOptimal) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane optimal(limits, MediumAltitudeMode::kOptimal);
  const DubinsAirplane subOptimal(limits, MediumAltitudeMode::kSubOptimal);
  OmplPlanar ompl(limits.turnRadius);
  RandomStates states(6, 600.0, 250.0);
  const int n = propertyPairCount();
  int below = 0, notAtBound = 0, medium = 0, fallbacks = 0, longer = 0, nonFallbackOff = 0, farFallbacks = 0;
  std::vector<double> subExcess;
  for (int i = 0; i < n; ++i) {
    const DubinsState from = states(), to = states();
    if (omplWouldSnap(from, to, limits.turnRadius)) continue;
    const double dz = to.z - from.z;
    const double bound = oracleBound(ompl(from, to), dz, limits);
    const DubinsAirplaneSolution sol = optimal.solve(from, to);
    const double length = sol.path.length();
    if (length < bound * (1.0 - 1e-9)) ++below;
    const bool atBound = std::fabs(length - bound) <= 1e-9 * bound;
    if (!atBound) ++notAtBound;
    if (!atBound && !sol.mediumFallback) ++nonFallbackOff;
    if (sol.altitudeCase == AltitudeCase::kMedium) {
      ++medium;
      if (sol.mediumFallback) ++fallbacks;
      // The optimum can be unreachable only at short range, where the lengths of
      // curvature-bounded paths have gaps (e.g. a short climb straight ahead).
      if (sol.mediumFallback && std::hypot(to.x - from.x, to.y - from.y) >= 4.0 * limits.turnRadius)
        ++farFallbacks;
      const double sub = subOptimal.distance(from, to);
      if (length > sub * (1.0 + 1e-12)) ++longer;
      subExcess.push_back(sub / bound - 1.0);
    }
  }
  EXPECT_EQ(below, 0);
  EXPECT_EQ(nonFallbackOff, 0) << "every path off the bound must be a flagged fallback";
  EXPECT_EQ(longer, 0);
  // Beyond 4 R the optimum is reachable; the sampled bracketing misses it about once in 1e6
  // pairs (a word that dips below the target between two samples), then the flagged
  // sub-optimal path is returned.
  EXPECT_LE(farFallbacks, n / 200000);
  ASSERT_GT(medium, 0);
  std::sort(subExcess.begin(), subExcess.end());
  RecordProperty("off_the_bound", notAtBound);
  RecordProperty("medium", medium);
  RecordProperty("fallbacks", fallbacks);
  RecordProperty("fallbacks_beyond_4r", farFallbacks);
  test::recordFigure("suboptimal_excess_median", subExcess[subExcess.size() / 2]);
  test::recordFigure("suboptimal_excess_max", subExcess.back());
  EXPECT_LT(fallbacks, medium / 50);  // the search finds the optimum for > 98 % of medium pairs
}

TEST(DubinsAirplane, CoincidentStatesHaveLengthZero) {
  const DubinsAirplane airplane(testLimits());
  const DubinsState s{123.0, -45.0, 600.0, 1.0};
  EXPECT_EQ(airplane.distance(s, s), 0.0);
  const DubinsAirplaneSolution sol = airplane.solve(s, s);
  EXPECT_EQ(sol.path.length(), 0.0);
  EXPECT_EQ(sol.path.stateAt(0.0).x, s.x);
  EXPECT_EQ(sol.path.stateAt(0.0).z, s.z);
}

TEST(DubinsAirplane, HeadingsTwoPiApartAreTheSameHeading) {
  const DubinsAirplane airplane(testLimits());
  const DubinsState s{0.0, 0.0, 0.0, 0.7};
  DubinsState t = s;
  t.heading += kTwoPi;
  EXPECT_EQ(airplane.distance(s, t), 0.0);
  const DubinsState goal{300.0, 100.0, 20.0, -2.0};
  DubinsState wrapped = goal;
  wrapped.heading -= 2.0 * kTwoPi;
  EXPECT_NEAR(airplane.distance(s, goal), airplane.distance(t, wrapped), 1e-9);
  const std::string problem = checkPathContract(airplane.solve(t, wrapped).path, t, wrapped, testLimits());
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST(DubinsAirplane, SideBySideStatesHalfAMetreApartNeedALoop) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane airplane(limits);
  OmplPlanar ompl(limits.turnRadius);
  const DubinsState from{0.0, 0.0, 0.0, 0.0}, to{0.0, 0.5, 0.0, 0.0};
  const double expected = ompl(from, to);
  EXPECT_NEAR(expected, 419.0, 1.0);  // about a full turn, not the 0.5 m gap
  EXPECT_NEAR(airplane.distance(from, to), expected, 1e-9 * expected);
  const std::string problem = checkPathContract(airplane.solve(from, to).path, from, to, limits);
  EXPECT_TRUE(problem.empty()) << problem;
}

TEST(DubinsAirplane, HeadingAHairBelowZeroStillEndsAtTheGoalAfterSixKilometres) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane airplane(limits);
  for (double hair : {-1e-15, -1e-13, -1e-10, -1e-7}) {
    const DubinsState from{0.0, 0.0, 0.0, hair}, to{6000.0, 0.0, 0.0, 0.0};
    const DubinsAirplaneSolution sol = airplane.solve(from, to);
    EXPECT_NEAR(sol.path.length(), 6000.0, 1e-3) << hair;
    const std::string problem = checkPathContract(sol.path, from, to, limits);
    EXPECT_TRUE(problem.empty()) << hair << ": " << problem;
  }
}

TEST(DubinsAirplane, LowToMediumBoundaryHasNoJump) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane airplane(limits);
  RandomStates states(7, 600.0, 0.0);
  for (int i = 0; i < 200; ++i) {
    const DubinsState from = states();
    DubinsState to = states();
    const double planar = airplane.planarDistance(from, to);
    for (double sign : {1.0, -1.0}) {
      const double boundary = sign * planar * std::tan(gammaLimit(limits, sign));
      to.z = from.z + boundary * (1.0 - 1e-9);
      const DubinsAirplaneSolution lowSide = airplane.solve(from, to);
      to.z = from.z + boundary * (1.0 + 1e-9);
      const DubinsAirplaneSolution mediumSide = airplane.solve(from, to);
      EXPECT_EQ(lowSide.altitudeCase, AltitudeCase::kLow);
      EXPECT_EQ(mediumSide.altitudeCase, AltitudeCase::kMedium);
      EXPECT_NEAR(lowSide.path.length(), mediumSide.path.length(), 1e-3) << "pair " << i;
      EXPECT_FALSE(mediumSide.mediumFallback) << "pair " << i;
    }
  }
}

TEST(DubinsAirplane, MediumToHighBoundaryHasNoJump) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane airplane(limits);
  RandomStates states(8, 600.0, 0.0);
  for (int i = 0; i < 200; ++i) {
    const DubinsState from = states();
    DubinsState to = states();
    const double planar = airplane.planarDistance(from, to);
    const double boundary = (planar + kTwoPi * limits.turnRadius) * std::tan(limits.maxClimbAngle);
    to.z = from.z + boundary * (1.0 - 1e-9);
    const DubinsAirplaneSolution below = airplane.solve(from, to);
    to.z = from.z + boundary * (1.0 + 1e-9);
    const DubinsAirplaneSolution above = airplane.solve(from, to);
    EXPECT_EQ(above.altitudeCase, AltitudeCase::kHigh);
    EXPECT_NEAR(below.path.length(), above.path.length(), 1e-3) << "pair " << i;
  }
}

TEST(DubinsAirplane, PureClimbsUseSeveralHelixTurnsAtTheAngleLimit) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane airplane(limits);
  const double r = limits.turnRadius;
  for (double dz : {800.0, 1500.0, -1500.0, 3000.0}) {
    const DubinsState from{0.0, 0.0, 100.0, 0.4};
    const DubinsState to{300.0 * std::cos(0.4), 300.0 * std::sin(0.4), 100.0 + dz, 0.4};  // straight ahead
    const DubinsAirplaneSolution sol = airplane.solve(from, to);
    const double gamma = gammaLimit(limits, dz);
    const int expectedTurns =
        static_cast<int>(std::floor((std::fabs(dz) / std::tan(gamma) - 300.0) / (kTwoPi * r)));
    EXPECT_EQ(sol.altitudeCase, AltitudeCase::kHigh) << dz;
    EXPECT_EQ(sol.helixTurns, expectedTurns) << dz;
    EXPECT_GE(sol.helixTurns, 2) << dz;
    EXPECT_NEAR(sol.path.length(), std::fabs(dz) / std::sin(gamma), 1e-9 * std::fabs(dz)) << dz;
    EXPECT_NEAR(std::fabs(sol.path.segment(0).flightPathAngle), gamma, 1e-12);
    // Climbs turn first and descents last, so the aircraft stays high.
    EXPECT_EQ(sol.path.segment(dz > 0 ? 0 : sol.path.segmentCount() - 1).kind, DubinsSegmentKind::kHelix)
        << dz;
    const std::string problem = checkPathContract(sol.path, from, to, limits);
    EXPECT_TRUE(problem.empty()) << dz << ": " << problem;
  }
}

TEST(DubinsAirplane, StraightUpAndDownCostsALoopOrHelixTurns) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane airplane(limits);
  const double loop = kTwoPi * limits.turnRadius;
  for (double dz : {10.0, 100.0, 1000.0, -10.0, -100.0, -1000.0}) {
    const DubinsState from{50.0, 60.0, 1500.0, 2.0};
    const DubinsState to{50.0, 60.0, 1500.0 + dz, 2.0};
    const double gamma = gammaLimit(limits, dz);
    const bool needsTurns = std::fabs(dz) / std::tan(gamma) >= loop;
    // Below a loop's worth of climb a single loop at a shallower angle is the shortest;
    // above, whole turns at the angle limit.
    const double expected = needsTurns ? std::fabs(dz) / std::sin(gamma) : std::hypot(loop, dz);
    const DubinsAirplaneSolution sol = airplane.solve(from, to);
    EXPECT_NEAR(sol.path.length(), expected, 1e-9 * expected) << dz;
    EXPECT_EQ(sol.altitudeCase, needsTurns ? AltitudeCase::kHigh : AltitudeCase::kMedium) << dz;
    EXPECT_EQ(sol.mediumFallback, !needsTurns) << dz;
    const std::string problem = checkPathContract(sol.path, from, to, limits);
    EXPECT_TRUE(problem.empty()) << dz << ": " << problem;
  }
}

TEST(DubinsAirplane, KilometresOfAltitudeStayAtTheAngleLimit) {
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane airplane(limits);
  for (double dz : {5000.0, -5000.0, 20000.0}) {
    const DubinsState from{0.0, 0.0, 0.0, 0.0}, to{-200.0, 400.0, dz, 1.0};
    const DubinsAirplaneSolution sol = airplane.solve(from, to);
    const double gamma = gammaLimit(limits, dz);
    EXPECT_NEAR(sol.path.length(), std::fabs(dz) / std::sin(gamma), 1e-9 * std::fabs(dz));
    const std::string problem = checkPathContract(sol.path, from, to, limits, 2.0);
    EXPECT_TRUE(problem.empty()) << dz << ": " << problem;
  }
}

TEST(DubinsAirplane, MapCoordinatesKeepTheGoalExact) {
  // Swiss LV03 coordinates are ~7e5 m: the solver works relative to the start.
  const DubinsAirplaneLimits limits = testLimits();
  const DubinsAirplane airplane(limits);
  RandomStates states(9, 600.0, 250.0);
  for (int i = 0; i < 2000; ++i) {
    DubinsState from = states(), to = states();
    from.x += 780000.0;
    to.x += 780000.0;
    from.y += 190000.0;
    to.y += 190000.0;
    const std::string problem = checkPathContract(airplane.solve(from, to).path, from, to, limits, 5.0);
    ASSERT_TRUE(problem.empty()) << problem;
  }
}

// Segment by segment, exactly.
bool samePath(const DubinsPath& a, const DubinsPath& b) {
  if (a.segmentCount() != b.segmentCount() || a.length() != b.length()) return false;
  for (std::size_t i = 0; i < a.segmentCount(); ++i) {
    const DubinsSegment &s = a.segment(i), &t = b.segment(i);
    if (s.kind != t.kind || s.length != t.length || s.curvature != t.curvature ||
        s.flightPathAngle != t.flightPathAngle || s.start.x != t.start.x || s.start.y != t.start.y ||
        s.start.z != t.start.z || s.start.heading != t.start.heading) {
      return false;
    }
  }
  const DubinsState &e = a.endState(), &f = b.endState();
  return e.x == f.x && e.y == f.y && e.z == f.z && e.heading == f.heading;
}

TEST(DubinsAirplane, APlanKeptByDistanceFliesTheSolvedPath) {
  // Short and long range, all three altitude cases.
  const DubinsAirplane airplane(testLimits());
  RandomStates near(3, 120.0, 80.0), far(4, 600.0, 250.0);
  int kept = 0, failures = 0;
  for (int i = 0; i < propertyPairCount() / 5; ++i) {
    const DubinsState from = i % 2 == 0 ? near() : far(), to = i % 2 == 0 ? near() : far();
    const DubinsAirplaneSolution sol = airplane.solve(from, to);
    const DubinsAirplanePlan plan = airplane.plan(from, to);
    DubinsAirplanePlan built;
    built.pieceCount = -1;
    const double distance = airplane.distance(from, to, &built);
    bool ok = plan.pieceCount >= 3 && plan.pieceCount <= DubinsAirplanePlan::kMaxPieces &&
              plan.altitudeCase == sol.altitudeCase && plan.mediumFallback == sol.mediumFallback &&
              plan.helixTurns == sol.helixTurns && plan.length == sol.path.length() &&
              plan.distance == distance && built.pieceCount >= 0;
    // Only the optimal medium case outside the S-detour's closed form needs the plan.
    if (built.pieceCount > 0) {
      ++kept;
      ok = ok && sol.altitudeCase == AltitudeCase::kMedium && built.distance == distance &&
           samePath(airplane.pathOf(built, from, to).path, sol.path);
    }
    if (!ok && ++failures <= 5) ADD_FAILURE() << "pair " << i;
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(kept, 0);
}

TEST(DubinsAirplane, RejectsInvalidLimitsAndStates) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(DubinsAirplane({0.0, 0.2, 0.2}), InvalidArgumentError);
  EXPECT_THROW(DubinsAirplane({-1.0, 0.2, 0.2}), InvalidArgumentError);
  EXPECT_THROW(DubinsAirplane({nan, 0.2, 0.2}), InvalidArgumentError);
  EXPECT_THROW(DubinsAirplane({50.0, 0.0, 0.2}), InvalidArgumentError);
  EXPECT_THROW(DubinsAirplane({50.0, 0.2, -0.2}), InvalidArgumentError);
  EXPECT_THROW(DubinsAirplane({50.0, kPi / 2.0, 0.2}), InvalidArgumentError);
  EXPECT_THROW(DubinsAirplane({50.0, 0.2, inf}), InvalidArgumentError);
  const DubinsAirplane airplane(testLimits());
  const DubinsState ok{0.0, 0.0, 0.0, 0.0};
  EXPECT_THROW(airplane.distance(ok, {nan, 0.0, 0.0, 0.0}), InvalidArgumentError);
  EXPECT_THROW(airplane.distance({0.0, inf, 0.0, 0.0}, ok), InvalidArgumentError);
  EXPECT_THROW(airplane.solve(ok, {0.0, 0.0, -inf, 0.0}), InvalidArgumentError);
  EXPECT_THROW(airplane.distance(ok, {0.0, 0.0, 0.0, nan}), InvalidArgumentError);
  EXPECT_THROW(airplane.distance(ok, {0.0, 0.0, 1e300, 0.0}), InvalidArgumentError);
  EXPECT_THROW(airplane.distance(ok, {2e9, 0.0, 0.0, 0.0}), InvalidArgumentError);
  // A climb that would need more than 1e9 helix turns is refused, not looped forever.
  const DubinsAirplane tiny({1e-3, 0.2, 0.2});
  EXPECT_THROW(tiny.distance(ok, {0.0, 0.0, 1e9, 0.0}), InvalidArgumentError);
  // A plan flies only the pair it was made for, and has 0 to kMaxPieces pieces.
  const DubinsState goal{300.0, 100.0, 20.0, 1.0};
  DubinsAirplanePlan plan = airplane.plan(ok, goal);
  EXPECT_NO_THROW(airplane.pathOf(plan, ok, goal));
  EXPECT_THROW(airplane.pathOf(plan, ok, {300.0, 101.0, 20.0, 1.0}), InvalidArgumentError);
  plan.pieceCount = DubinsAirplanePlan::kMaxPieces + 1;
  EXPECT_THROW(airplane.pathOf(plan, ok, goal), InvalidArgumentError);
  plan.pieceCount = -1;
  EXPECT_THROW(airplane.pathOf(plan, ok, goal), InvalidArgumentError);
}

}  // namespace
}  // namespace stp
