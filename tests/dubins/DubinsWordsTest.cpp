#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "dubins/detail/DubinsWords.hpp"
#include "stp/Heading.hpp"
#include "support/DubinsChecks.hpp"
#include "support/Figures.hpp"

namespace stp::detail {
namespace {

TEST(DubinsWords, ClassificationEqualsExhaustiveOnRandomLongAndShortPairs) {
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> pos(-12.0, 12.0), heading(-kPi, kPi);
  const int n = stp::test::propertyPairCount() * 4;
  int longPairs = 0, differing = 0, unsolved = 0;
  double worst = 0.0, worstUnsolved = 0.0;
  for (int i = 0; i < n; ++i) {
    const UnitPose a = makeUnitPose(pos(rng), pos(rng), heading(rng));
    const UnitPose b = makeUnitPose(pos(rng), pos(rng), heading(rng));
    if ((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) > 16.0) ++longPairs;
    const ShortestLength found = shortestLengthClassified(a, b);
    const WordSolution c = solveShortest(found, a, b);
    const WordSolution e = shortestWordExhaustive(a, b);
    if (c.length() != e.length() || c.word != e.word || found.middle != c.p) ++differing;
    worst = std::max(worst, std::fabs(c.length() - e.length()));
    // The length without the arcs: the same word's length to rounding.
    if (!found.solved) ++unsolved;
    worstUnsolved = std::max(worstUnsolved, std::fabs(found.length - e.length()) / (1.0 + e.length()));
  }
  EXPECT_EQ(differing, 0) << "worst difference " << worst << " R";
  EXPECT_GT(longPairs, n / 2);  // the classification really ran
  EXPECT_LE(worstUnsolved, 1e-13);
  EXPECT_GT(unsolved, n / 4);  // most lengths really came without the arcs
  RecordProperty("lengths_without_arcs", unsolved);
  test::recordFigure("worst_relative_difference", worstUnsolved);
}

TEST(DubinsWords, ClassificationEqualsExhaustiveWithinFourRadii) {
  // Where CCC words compete and are skipped when a CSC word is shorter than pi.
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> pos(-2.0, 2.0), heading(-kPi, kPi);
  const int n = stp::test::propertyPairCount() * 2;
  int differing = 0, ccc = 0, belowPi = 0;
  for (int i = 0; i < n; ++i) {
    const UnitPose a = makeUnitPose(pos(rng), pos(rng), heading(rng));
    const UnitPose b = makeUnitPose(pos(rng), pos(rng), heading(rng));
    const WordSolution c = shortestWordClassified(a, b);
    const WordSolution e = shortestWordExhaustive(a, b);
    if (c.length() != e.length() || c.word != e.word || c.t != e.t || c.p != e.p || c.q != e.q) ++differing;
    if (!(std::fabs(shortestLengthClassified(a, b).length - e.length()) <= 1e-13 * (1.0 + e.length())))
      ++differing;
    if (static_cast<int>(e.word) >= 4) ++ccc;
    if (e.length() < kPi) ++belowPi;
  }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(ccc, n / 50);      // CCC words really win some pairs
  EXPECT_GT(belowPi, n / 20);  // and the pi cut really applies to others
}

TEST(DubinsWords, ClassificationEqualsExhaustiveOnQuadrantBoundaries) {
  // Headings on multiples of pi/8 put alpha and beta exactly on the class boundaries.
  int cases = 0;
  for (int ia = 0; ia < 16; ++ia) {
    for (int ib = 0; ib < 16; ++ib) {
      for (int ip = 0; ip < 16; ++ip) {
        for (double d : {4.0 + 1e-9, 4.5, 7.0, 20.0}) {
          const double dir = ip * kPi / 8.0;
          const UnitPose a = makeUnitPose(0.0, 0.0, ia * kPi / 8.0);
          const UnitPose b = makeUnitPose(d * std::cos(dir), d * std::sin(dir), ib * kPi / 8.0);
          const double c = shortestWordClassified(a, b).length();
          const double e = shortestWordExhaustive(a, b).length();
          EXPECT_NEAR(c, e, 1e-12 * e) << ia << " " << ib << " " << ip << " " << d;
          EXPECT_NEAR(shortestLengthClassified(a, b).length, e, 1e-12 * e) << ia << " " << ib << " " << ip;
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 16 * 16 * 16 * 4);
}

TEST(DubinsWords, ClassificationEqualsExhaustiveStraightAhead) {
  // The second pose on the first's heading line (within +-1e-12 R across it, heading within
  // +-1e-12 rad): alpha and beta sit on a quadrant boundary, where every CSC word degenerates to
  // the same straight and only rounding tells them apart.
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> pos(-12.0, 12.0), heading(-kPi, kPi), dist(0.5, 30.0);
  std::uniform_int_distribution<int> offset(-1, 1);
  int differing = 0, cases = 0;
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double x = pos(rng), y = pos(rng), h = heading(rng), d = dist(rng);
    const double across = 1e-12 * offset(rng), turn = 1e-12 * offset(rng);
    const UnitPose a = makeUnitPose(x, y, h);
    const UnitPose b = makeUnitPose(x + d * std::cos(h) - across * std::sin(h),
                                    y + d * std::sin(h) + across * std::cos(h), h + turn);
    const ShortestLength found = shortestLengthClassified(a, b);
    const double c = solveShortest(found, a, b).length();
    const double e = shortestWordExhaustive(a, b).length();
    if (c != e || !(std::fabs(found.length - e) <= 1e-13 * (1.0 + e))) ++differing;
    worst = std::max(worst, std::fabs(c - e));
    ++cases;
  }
  EXPECT_EQ(differing, 0) << "worst difference " << worst << " R";
  EXPECT_EQ(cases, 20000);
}

TEST(DubinsWords, CscLengthAndCosEqualsTheSolvedWord) {
  // Random pairs, plus pairs straight ahead (within 1e-12 R / rad), where LSL and RSR sit on a
  // winding boundary and are solved instead.
  std::mt19937_64 rng(20261216);
  std::uniform_real_distribution<double> pos(-12.0, 12.0), heading(-kPi, kPi), dist(0.5, 30.0);
  std::uniform_int_distribution<int> offset(-1, 1);
  const int n = stp::test::propertyPairCount();
  int fast = 0, solved = 0, infeasible = 0;
  for (int i = 0; i < 2 * n; ++i) {
    UnitPose a = makeUnitPose(pos(rng), pos(rng), heading(rng));
    UnitPose b = makeUnitPose(pos(rng), pos(rng), heading(rng));
    if (i >= n) {
      const double d = dist(rng), across = 1e-12 * offset(rng), turn = 1e-12 * offset(rng);
      b = makeUnitPose(a.x + d * a.cosHeading - across * a.sinHeading,
                       a.y + d * a.sinHeading + across * a.cosHeading, a.heading + turn);
    }
    for (int w = 0; w < 4; ++w) {
      const DubinsWord word = static_cast<DubinsWord>(w);
      const WordSolution ref = solveCsc(word, a, b);
      const CscLengthCos c = cscLengthAndCos(word, a, b);
      ASSERT_EQ(c.feasible, ref.feasible) << toString(word) << " pair " << i;
      if (!ref.feasible) {
        ++infeasible;
        continue;
      }
      EXPECT_NEAR(c.length, ref.length(), 1e-12 * (1.0 + ref.length())) << toString(word) << " pair " << i;
      EXPECT_NEAR(c.cosT, std::cos(ref.t), 1e-12) << toString(word) << " pair " << i;
      if (c.exact) {
        EXPECT_EQ(c.word.t, ref.t);
        EXPECT_EQ(c.word.p, ref.p);
        EXPECT_EQ(c.word.q, ref.q);
        if (w < 2) ++solved;
      } else {
        EXPECT_LT(w, 2) << "only LSL and RSR skip the solve";
        ++fast;
      }
    }
  }
  EXPECT_GT(fast, n);        // the atan2-free path ran
  EXPECT_GT(solved, n / 2);  // and the boundary path (straight ahead)
  EXPECT_GT(infeasible, 0);
}

TEST(DubinsWords, EverySetOfCandidatesGivesItsShortestWord) {
  // The search compiled for each set of CSC words (and the one for all six words) against the
  // shortest of those words solved one by one, on long- and short-range pairs: a bound that
  // pruned a winner, or a candidate evaluated as the wrong word, shows here whatever the class
  // table says.
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> pos(-8.0, 8.0), heading(-kPi, kPi);
  const int n = stp::test::propertyPairCount() / 4;
  int differing = 0, sets = 0, noWord = 0;
  for (int i = 0; i < n; ++i) {
    const UnitPose a = makeUnitPose(0.0, 0.0, heading(rng));
    const UnitPose b = makeUnitPose(pos(rng), pos(rng), heading(rng));
    if (coincident(a, b)) continue;
    const classified::PairTerms terms = classified::pairTerms(a, b);
    for (unsigned words = 1; words <= 16; ++words) {
      const bool all = words == 16;
      const unsigned set = all ? 0x3Fu : words;
      const ShortestLength found =
          all ? classified::kAllWordsSearch(terms) : classified::kClassSearches[words](terms);
      WordSolution best{DubinsWord::kLsl, 0.0, 0.0, 0.0, false};
      for (int w = 0; w < kDubinsWordCount; ++w) {
        if (((set >> w) & 1u) == 0u) continue;
        const WordSolution s = solveWord(static_cast<DubinsWord>(w), a, b);
        if (s.feasible && (!best.feasible || s.length() < best.length())) best = s;
      }
      const WordSolution solved = solveShortest(found, a, b);
      if (!best.feasible) ++noWord;
      if (solved.feasible != best.feasible ||
          !(solved.word == best.word && solved.t == best.t && solved.p == best.p && solved.q == best.q) ||
          !(std::fabs(found.length - best.length()) <= 1e-13 * (1.0 + best.length())) ||
          found.middle != solved.p) {
        ++differing;
      }
      ++sets;
    }
  }
  EXPECT_EQ(differing, 0) << "of " << sets;
  EXPECT_GT(sets, 15 * n);
  EXPECT_GT(noWord, 0);  // sets of LSR and RSL only, within 4 R, can have no word at all
}

TEST(DubinsWords, QuadrantsSplitTheHalfPlanesBySineAndCosine) {
  EXPECT_EQ(quadrant(1.0, 0.5), 0);
  EXPECT_EQ(quadrant(-1.0, 0.5), 1);
  EXPECT_EQ(quadrant(-1.0, -0.5), 2);
  EXPECT_EQ(quadrant(1.0, -0.5), 3);
  // On the axes: c = 0 belongs to the odd quadrant of its half plane, and a sine of -0 to the
  // lower half plane.
  EXPECT_EQ(quadrant(0.0, 1.0), 1);
  EXPECT_EQ(quadrant(0.0, -1.0), 3);
  EXPECT_EQ(quadrant(1.0, 0.0), 0);
  EXPECT_EQ(quadrant(-1.0, 0.0), 1);
  EXPECT_EQ(quadrant(-1.0, -0.0), 2);
  EXPECT_EQ(quadrant(1.0, -0.0), 3);
}

TEST(DubinsWords, StraightAheadIsTheDistance) {
  const UnitPose a = makeUnitPose(0.0, 0.0, 0.3);
  const UnitPose b = makeUnitPose(10.0 * std::cos(0.3), 10.0 * std::sin(0.3), 0.3);
  EXPECT_NEAR(shortestWordExhaustive(a, b).length(), 10.0, 1e-12);
  EXPECT_NEAR(shortestWordClassified(a, b).length(), 10.0, 1e-12);
}

TEST(DubinsWords, TurningAroundOnTheSpotIsSevenThirdsPi) {
  // Same position, opposite heading: the three circle centres form an equilateral triangle of
  // side 2, so the CCC word is pi/3 + 5 pi/3 + pi/3.
  const UnitPose a = makeUnitPose(0.0, 0.0, 0.0);
  const UnitPose b = makeUnitPose(0.0, 0.0, kPi);
  const WordSolution w = shortestWordExhaustive(a, b);
  EXPECT_NEAR(w.length(), 7.0 * kPi / 3.0, 1e-12);
  EXPECT_TRUE(w.word == DubinsWord::kRlr || w.word == DubinsWord::kLrl);
  EXPECT_NEAR(shortestWordClassified(a, b).length(), 7.0 * kPi / 3.0, 1e-12);
}

TEST(DubinsWords, ModTwoPiSnapsOnlyRoundingBelowTwoPi) {
  EXPECT_EQ(mod2pi(-1e-14), 0.0);
  EXPECT_EQ(mod2pi(kTwoPi), 0.0);
  EXPECT_NEAR(mod2pi(-1e-9), kTwoPi - 1e-9, 1e-15);
  EXPECT_NEAR(mod2pi(7.0), 7.0 - kTwoPi, 1e-15);
}

}  // namespace
}  // namespace stp::detail
