#pragma once

// The optimal medium-altitude case of the Dubins airplane (Owen, Beard & McLain 2014), where the
// horizontal length must grow from the planar length L to L* = |dz| / tan(limit) with
// L < L* < L + 2 pi R: an S-detour inside a CSC straight, or an intermediate turn found by a 1D
// search. DubinsAirplane.cpp decides the case and builds the path; lengths here are in units of R.

#include <cmath>
#include <cstdint>

#include "detail/DubinsWords.hpp"
#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplanePlan.hpp"

namespace stp::detail {

// Appends the word's three pieces to `plan` (every case's plan ends in, or is, a word).
inline void appendWord(DubinsAirplanePlan& plan, const WordSolution& w) {
  const double lengths[3] = {w.t, w.p, w.q};
  for (int i = 0; i < 3; ++i) {
    const int turn = dubinsLetter(w.word, i);
    if (i == 1 && turn == 0) {
      plan.pieces[plan.pieceCount++] = {0, false, lengths[i], 1.0};
    } else {
      plan.pieces[plan.pieceCount++] = {static_cast<std::int8_t>(turn), false, lengths[i], 1.0};
    }
  }
}

// True when bumpInStraight's detour certainly fits a CSC straight of p [R] for a gain `extra` in
// (0, 2 pi), without solving for theta: the chord 4 sin(theta) <= p with 4 (theta - sin theta) =
// extra. A straight of at least 4 takes any chord; a shorter one takes theta up to
// theta_c = asin(p / 4) or from pi - theta_c, i.e. a gain up to 4 theta_c - p or from
// 4 (pi - theta_c) - p. The 1e-9 margin covers the search tolerance of theta (6.3e-10 in the
// gain); near p = 4, where the chord no longer moves with theta, it answers false (unsure).
// Inline: distance() asks it of every medium pair with a CSC word.
inline bool detourCertainlyFits(double p, double extra) {
  constexpr double kMargin = 1e-9;
  if (p >= 4.0 + kMargin) return true;
  if (!(p > 0.0) || p > 4.0 - 1e-6) return false;
  const double s = 0.25 * p;
  const double thetaC = fastAtan2(s, std::sqrt(1.0 - s * s));
  return extra <= 4.0 * thetaC - p - kMargin || extra >= 4.0 * (kPi - thetaC) - p + kMargin;
}

// The optimal plan of a medium pair: the S-detour when it fits the shortest word's straight,
// else an intermediate turn and a word (the first root of the 1D search). `needed` is L*,
// `extra` = L* - L in (0, 2 pi) with L the planar length the case was decided on. Climbs fly the
// extra manoeuvre near the start, descents near the goal. False, with `plan` untouched, when no
// root was bracketed: the caller then flies the sub-optimal construction.
bool planOptimalMedium(const UnitPose& a, const UnitPose& b, const WordSolution& shortest, double needed,
                       double extra, bool climb, DubinsAirplanePlan& plan);

}  // namespace stp::detail
