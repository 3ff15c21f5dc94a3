#pragma once

// Numeric kernels of the planar Dubins problem (Dubins 1957) in units of the turn radius.
// Private to the dubins module: the public types are DubinsAirplane and DubinsPath.
//
// Every word is solved in the plane from the turn-circle centres (no rotation into a
// canonical frame), so the same kernel serves the 2D problem and the 1D search of the
// optimal medium-altitude case, whose start pose moves along a circle.

#include <cmath>
#include <cstdint>

#include "stp/Heading.hpp"
#include "stp/dubins/detail/FastTrig.hpp"

namespace stp::detail {

/// The six Dubins words, L = left (counter-clockwise), R = right, S = straight.
enum class DubinsWord : std::uint8_t { kLsl = 0, kRsr = 1, kLsr = 2, kRsl = 3, kRlr = 4, kLrl = 5 };

inline constexpr int kDubinsWordCount = 6;

/// +1 for a left turn, -1 for a right turn, 0 for straight: letter i (0..2) of a word.
inline int dubinsLetter(DubinsWord word, int i) {
  static constexpr int kLetters[kDubinsWordCount][3] = {{1, 0, 1},  {-1, 0, -1}, {1, 0, -1},
                                                        {-1, 0, 1}, {-1, 1, -1}, {1, -1, 1}};
  return kLetters[static_cast<int>(word)][i];
}

inline const char* toString(DubinsWord word) {
  static constexpr const char* kNames[kDubinsWordCount] = {"LSL", "RSR", "LSR", "RSL", "RLR", "LRL"};
  return kNames[static_cast<int>(word)];
}

/// A planar pose in units of the turn radius with its heading's cosine and sine cached.
struct UnitPose {
  double x;
  double y;
  double heading;  // [rad], any finite value
  double cosHeading;
  double sinHeading;
};

inline UnitPose makeUnitPose(double x, double y, double heading) {
  double s, c;
  fastSinCos(heading, s, c);
  return {x, y, heading, c, s};
}

/// Arc angles t, q and middle length p of one word, in units of the turn radius.
/// For CSC words p is the straight length; for CCC words it is the middle arc angle.
struct WordSolution {
  DubinsWord word;
  double t;
  double p;
  double q;
  bool feasible;
  double length() const { return t + p + q; }
};

/// Angle in [0, 2 pi). An angle that lies within kArcSnap below 2 pi is a rounding artefact of a
/// zero arc (e.g. a heading a hair below 0 seen through atan2) and becomes 0: the position error
/// this causes is kArcSnap times the path length (1e-8 m over 10 km), far below what the path
/// contract promises, whereas keeping it would add a spurious full circle.
inline constexpr double kArcSnap = 1e-12;

inline double mod2pi(double angle) {
  // Fast path for the differences of two normalised angles this kernel produces.
  double m = angle < 0.0 ? angle + kTwoPi : angle;
  if (!(m >= 0.0 && m < kTwoPi)) m = angle - kTwoPi * std::floor(angle / kTwoPi);
  return m >= kTwoPi - kArcSnap || m < 0.0 ? 0.0 : m;
}

// Centre of the left (counter-clockwise) and right turn circle of a pose, unit radius.
inline void leftCentre(const UnitPose& pose, double& cx, double& cy) {
  cx = pose.x - pose.sinHeading;
  cy = pose.y + pose.cosHeading;
}
inline void rightCentre(const UnitPose& pose, double& cx, double& cy) {
  cx = pose.x + pose.sinHeading;
  cy = pose.y - pose.cosHeading;
}

// CSC words: the straight is a common tangent of the two circles. For equal turn
// directions it is the outer tangent, parallel to the centre line; for opposite directions
// the inner tangent, whose direction psi satisfies c2 - c1 = p u(psi) -/+ 2 n(psi).
// Turn signs s1, s2 (+1 left) of the first and last arc; t = s1 (psi - heading_a),
// q = s2 (heading_b - psi), both mod 2 pi.

/// The straight of a CSC word before its angles: squared length p2 (< 0: no such tangent), its
/// length p and its direction as a vector (dirX, dirY) of any positive length.
struct CscStraight {
  double p2;
  double p;
  double dirX;
  double dirY;
};

/// The straight of `word` from the difference (cx, cy) of its last and first circle centres,
/// c2 - c1 = (b - a) - s2 n(heading_b) + s1 n(heading_a) with n the left normal, which the
/// classification forms in this same order (so both get the same bits).
inline CscStraight cscStraight(DubinsWord word, double cx, double cy) {
  const double s1 = dubinsLetter(word, 0), s2 = dubinsLetter(word, 2);
  const bool opposite = s1 != s2;  // branch-free: the word changes from call to call
  const double p2 = cx * cx + cy * cy - (opposite ? 4.0 : 0.0);
  const double p = std::sqrt(p2 > 0.0 ? p2 : 0.0);
  // Opposite turns: psi = angle(c2 - c1) +/- atan2(2, p), the centre line rotated by that angle.
  const double k = 2.0 * s1;
  return {p2, p, opposite ? cx * p - k * cy : cx, opposite ? cy * p + k * cx : cy};
}

inline void cscCentreDifference(DubinsWord word, const UnitPose& a, const UnitPose& b, double& cx,
                                double& cy) {
  const double s1 = dubinsLetter(word, 0), s2 = dubinsLetter(word, 2);
  cx = (b.x - a.x) - s2 * b.sinHeading + s1 * a.sinHeading;
  cy = (b.y - a.y) + s2 * b.cosHeading - s1 * a.cosHeading;
}

/// The word along a straight from cscStraight.
inline WordSolution solveCscAlong(DubinsWord word, const UnitPose& a, const UnitPose& b,
                                  const CscStraight& straight) {
  if (!(straight.p2 >= 0.0)) return {word, 0.0, 0.0, 0.0, false};
  const double s1 = dubinsLetter(word, 0), s2 = dubinsLetter(word, 2);
  const double psi = fastAtan2(straight.dirY, straight.dirX);
  return {word, mod2pi(s1 * (psi - a.heading)), straight.p, mod2pi(s2 * (b.heading - psi)), true};
}

inline WordSolution solveCsc(DubinsWord word, const UnitPose& a, const UnitPose& b) {
  double cx, cy;
  cscCentreDifference(word, a, b, cx, cy);
  return solveCscAlong(word, a, b, cscStraight(word, cx, cy));
}

// CCC words: a middle circle of opposite direction touches both end circles (centre distance
// 2 from each). Both middle circles are tried; the shorter is kept. With phi the direction of
// the centre line and alpha = atan2(h, d / 2) its angle to the first and last centre-to-middle
// lines, the middle circle on side sigma is reached along theta1 = phi + sigma alpha and left
// along theta2 = phi - sigma alpha; the tangency headings are theta -/+ pi/2 (left circle +,
// right circle -), so two atan2 serve both candidates.
inline WordSolution solveCcc(const UnitPose& a, const UnitPose& b, int outer) {
  double ax, ay, bx, by;
  if (outer > 0) {
    leftCentre(a, ax, ay);
    leftCentre(b, bx, by);
  } else {
    rightCentre(a, ax, ay);
    rightCentre(b, bx, by);
  }
  const DubinsWord word = outer > 0 ? DubinsWord::kLrl : DubinsWord::kRlr;
  const double dx = bx - ax, dy = by - ay;
  const double d2 = dx * dx + dy * dy;
  if (d2 > 16.0) return {word, 0.0, 0.0, 0.0, false};
  const double h2 = 4.0 - 0.25 * d2;
  const double h = std::sqrt(h2 > 0.0 ? h2 : 0.0);
  // When the circles coincide any direction will do (atan2(0, 0) = 0).
  const double phi = fastAtan2(dy, dx);
  const double alpha = fastAtan2(h, 0.5 * std::sqrt(d2));
  constexpr double kHalfPi = 0.5 * kPi;
  WordSolution best{word, 0.0, 0.0, 0.0, false};
  for (int side = -1; side <= 1; side += 2) {
    const double theta1 = phi + side * alpha, theta2 = phi - side * alpha;
    WordSolution s{word, 0.0, 0.0, 0.0, true};
    if (outer > 0) {
      // Left, right (middle), left.
      const double psi1 = theta1 + kHalfPi, psi2 = theta2 - kHalfPi;
      s.t = mod2pi(psi1 - a.heading);
      s.p = mod2pi(psi1 - psi2);
      s.q = mod2pi(b.heading - psi2);
    } else {
      const double psi1 = theta1 - kHalfPi, psi2 = theta2 + kHalfPi;
      s.t = mod2pi(a.heading - psi1);
      s.p = mod2pi(psi2 - psi1);
      s.q = mod2pi(psi2 - b.heading);
    }
    if (!best.feasible || s.length() < best.length()) best = s;
  }
  return best;
}

inline WordSolution solveWord(DubinsWord word, const UnitPose& a, const UnitPose& b) {
  if (static_cast<int>(word) < 4) return solveCsc(word, a, b);
  return solveCcc(a, b, word == DubinsWord::kLrl ? 1 : -1);
}

/// Below this distance [turn radii] with equal headings two poses are the same pose: the
/// straight "word" of that length ends within 1e-10 turn radii of the goal.
inline constexpr double kCoincidentDistance = 1e-10;

inline bool coincident(const UnitPose& a, const UnitPose& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (dx * dx + dy * dy > kCoincidentDistance * kCoincidentDistance) return false;
  const double dh = mod2pi(b.heading - a.heading);
  return dh == 0.0;
}

inline WordSolution coincidentSolution(const UnitPose& a, const UnitPose& b) {
  return {DubinsWord::kLsl, 0.0, std::hypot(b.x - a.x, b.y - a.y), 0.0, true};
}

/// Shortest word by evaluating all six (the reference for the classification).
inline WordSolution shortestWordExhaustive(const UnitPose& a, const UnitPose& b) {
  if (coincident(a, b)) return coincidentSolution(a, b);
  WordSolution best = solveCsc(DubinsWord::kLsl, a, b);
  for (int w = 1; w < kDubinsWordCount; ++w) {
    const WordSolution s = solveWord(static_cast<DubinsWord>(w), a, b);
    if (s.feasible && s.length() < best.length()) best = s;
  }
  return best;
}

/// Shkel & Lumelsky (2001), "Classification of the Dubins set", Table 1: when the poses are
/// more than 4 turn radii apart the shortest path is CSC, and the quadrants of
/// alpha = heading_a - phi and beta = heading_b - phi (phi = direction from a to b) leave one
/// to three candidate words. The paper decides between them with switching functions; we
/// evaluate the few candidates instead, which gives the same word without the sign
/// conventions where implementations go wrong. Bit w set = word w is a candidate.
/// The table as usually transcribed omits LSR from a12/a21 and RSL from a34/a43; comparing it
/// with exhaustive evaluation on 6e7 random long-distance pairs found those words strictly
/// shorter in about 1e-4 of the pairs of those classes (by up to 0.15 turn radii), so they are
/// candidates here. 2.25 candidate CSC words per class on average instead of six words.
inline constexpr std::uint8_t wordBit(DubinsWord w) {
  return static_cast<std::uint8_t>(1u << static_cast<unsigned>(w));
}

inline std::uint8_t classCandidates(int quadrantAlpha, int quadrantBeta) {
  constexpr std::uint8_t kLsl = wordBit(DubinsWord::kLsl), kRsr = wordBit(DubinsWord::kRsr),
                         kLsr = wordBit(DubinsWord::kLsr), kRsl = wordBit(DubinsWord::kRsl);
  // Rows: quadrant of alpha (1..4), columns: quadrant of beta (1..4).
  static constexpr std::uint8_t kTable[4][4] = {
      {kRsl, kRsr | kRsl | kLsr, kRsr | kLsr, kLsr | kRsl | kRsr},
      {kLsl | kRsl | kLsr, kLsl | kRsl | kRsr, kRsr, kRsr | kRsl},
      {kLsl | kLsr, kLsl, kRsr | kLsr | kLsl, kRsr | kLsr | kRsl},
      {kRsl | kLsr | kLsl, kLsl | kRsl, kLsl | kLsr | kRsl, kLsr},
  };
  return kTable[quadrantAlpha][quadrantBeta];
}

/// Quadrant 0..3 of an angle given its cosine and sine, with [k pi/2, (k+1) pi/2) -> k.
inline int quadrant(double c, double s) {
  // Branch-free: the quadrant of a random direction is unpredictable.
  const int lower = s < 0.0;
  return 2 * lower + (lower ? c >= 0.0 : c <= 0.0);
}

// Total turn t + q of LSL without atan2 (RSR: call it on the mirror image, y -> -y): the arcs
// turn the heading by delta = heading_b - heading_a (mod 2 pi), or by 2 pi more when the
// straight's direction v lies outside the counter-clockwise sweep from heading_a to heading_b.
// Returns a negative value when v or heading_b is within 1e-9 rad of such a boundary (or v is
// too short to have a direction), where rounding decides the winding: the caller then solves
// the word.
inline double cscEqualTurn(double ca, double sa, double cb, double sb, double vx, double vy, double delta) {
  const double xa = ca * vy - sa * vx, ya = ca * vx + sa * vy;  // |v| (sin t, cos t)
  const double xb = ca * sb - sa * cb, yb = ca * cb + sa * sb;  // (sin delta, cos delta)
  const double nv = std::fabs(vx) + std::fabs(vy);
  constexpr double kBand = 1e-9;
  const double cross = ya * xb - xa * yb;  // |v| sin(delta - t)
  if (nv <= 1e-6 || (std::fabs(xa) <= kBand * nv && ya > 0.0) || (std::fabs(xb) <= kBand && yb > 0.0) ||
      (std::fabs(cross) <= kBand * nv && xa * xb + ya * yb > 0.0)) {
    return -1.0;
  }
  const bool lowerV = xa < 0.0, lowerB = xb < 0.0;
  const bool within = lowerV != lowerB ? lowerB : cross >= 0.0;
  return within ? delta : delta + kTwoPi;
}

// Lower bound [R] of the length of LSR (side = +1) or RSL (side = -1) along its straight: the
// straight plus the larger of two bounds of the turning t + q, the least turning `minTurn`
// between the headings (t - q is the heading change) and the starts of the quadrants of t and q,
// the angles from heading a to the straight and from the straight to heading b, turned the
// word's way (no atan2: the straight's direction is a vector). A quadrant is only trusted away
// from rounding: an arc a hair below 2 pi is a zero arc (mod2pi), and the bound is lowered by
// 1e-9 for the rest.
inline double oppositeTurnLowerBound(double ca, double sa, double cb, double sb, const CscStraight& straight,
                                     double side, double minTurn) {
  const double px = straight.dirX, py = straight.dirY;  // |v|^2 (cos psi, sin psi)
  const double n = straight.p2 + 4.0;
  auto quadrantStart = [n](double c, double s) {
    const int k = quadrant(c, s);
    return k == 3 && -s <= 1e-9 * n ? 0.0 : k * (0.5 * kPi);
  };
  // LSR: t = psi - heading_a, q = psi - heading_b; RSL: both negated (mod 2 pi).
  const double t = quadrantStart(ca * px + sa * py, side * (ca * py - sa * px));
  const double q = quadrantStart(cb * px + sb * py, side * (cb * py - sb * px));
  const double turn = t + q > minTurn ? t + q : minTurn;
  return straight.p + turn - 1e-9;
}

/// Result of the classified search: the shortest length and its word, solved (t, p, q known) or
/// not. `solution` is valid when `solved`; otherwise `word` is the only candidate within rounding
/// of the minimum and `length` is its exact length evaluated without its arcs (an LSL or RSR
/// straight plus its total turn), equal to solveWord(word).length() to rounding.
struct ShortestLength {
  double length;  // [R]
  DubinsWord word;
  bool solved;
  double middle;  // the word's p [R] (the straight of a CSC word), solved or not
  WordSolution solution;
};

/// The shortest word's length, always equal to shortestWordExhaustive's to rounding (tested on
/// random pairs and on the class boundaries): beyond 4 R only the class's CSC candidates are
/// considered; within 4 R all six words. The lengths of LSL and RSR come without atan2
/// (straight + cscEqualTurn); LSR and RSL are solved only when their straight plus a lower bound
/// of their turning (oppositeTurnLowerBound) can beat the best so far, and a CCC word only when
/// its middle arc plus the end turning it forces can. When a single word is within a margin of
/// the best it is the answer, unsolved if its length came without atan2
/// (what a caller that only needs the length, e.g. distance(), keeps); otherwise every word
/// within the margin is solved exactly and the shortest exact one wins (first in word order on a
/// tie, as in the exhaustive search). The estimates differ from the exact lengths by rounding
/// only, far below the margin, so pruning never changes the word.
inline ShortestLength shortestLengthClassified(const UnitPose& a, const UnitPose& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double d2 = dx * dx + dy * dy;
  const bool shortRange = d2 <= 16.0;
  if (shortRange && coincident(a, b)) {
    const WordSolution s = coincidentSolution(a, b);
    return {s.length(), s.word, true, s.p, s};
  }
  const double ca = a.cosHeading, sa = a.sinHeading, cb = b.cosHeading, sb = b.sinHeading;
  // Within 4 R every word is a candidate (CCC words included, solved below); the same bounds
  // still spare the atan2 of most CSC words. d (cos, sin) of alpha and beta:
  const double alphaC = ca * dx + sa * dy, alphaS = sa * dx - ca * dy;
  const double betaC = cb * dx + sb * dy, betaS = sb * dx - cb * dy;
  // Within rounding of a quadrant boundary (e.g. straight ahead, alpha = beta = 0) the words of
  // both classes degenerate to the same length and only rounding tells them apart: all four CSC
  // words are candidates then, as in the exhaustive search.
  constexpr double kQuadrantBand = 1e-9;
  const double band = kQuadrantBand * kQuadrantBand * d2;
  const bool onBoundary =
      alphaC * alphaC <= band || alphaS * alphaS <= band || betaC * betaC <= band || betaS * betaS <= band;
  const unsigned mask =
      shortRange || onBoundary ? 0xFu : classCandidates(quadrant(alphaC, alphaS), quadrant(betaC, betaS));
  constexpr double kMargin = 1e-12;
  constexpr double kNone = 1e300;
  // Centre differences of the four CSC words (unit radius), in cscCentreDifference's order.
  const double lslX = dx - sb + sa, lslY = dy + cb - ca;
  const double rsrX = dx + sb - sa, rsrY = dy - cb + ca;
  const double lsrX = dx + sb + sa, lsrY = dy - cb - ca;
  const double rslX = dx - sb - sa, rslY = dy + cb + ca;
  const double deltaL = mod2pi(b.heading - a.heading);
  const double deltaR = deltaL > 0.0 ? kTwoPi - deltaL : 0.0;
  // A class with a single candidate (a quarter of the long-range pairs) needs no comparison.
  if ((mask & (mask - 1u)) == 0u) {
    if (mask == 1u) {
      const double turn = cscEqualTurn(ca, sa, cb, sb, lslX, lslY, deltaL);
      const double p = std::sqrt(lslX * lslX + lslY * lslY);
      if (turn >= 0.0) return {p + turn, DubinsWord::kLsl, false, p, {}};
    } else if (mask == 2u) {
      const double turn = cscEqualTurn(ca, -sa, cb, -sb, rsrX, -rsrY, deltaR);
      const double p = std::sqrt(rsrX * rsrX + rsrY * rsrY);
      if (turn >= 0.0) return {p + turn, DubinsWord::kRsr, false, p, {}};
    }
    // LSR, RSL (their centres are more than 2 apart beyond 4 R), or a winding boundary.
    const WordSolution only = solveCsc(static_cast<DubinsWord>(mask == 1u   ? 0
                                                               : mask == 2u ? 1
                                                               : mask == 4u ? 2
                                                                            : 3),
                                       a, b);
    if (only.feasible) return {only.length(), only.word, true, only.p, only};
  }
  double approx[kDubinsWordCount] = {kNone, kNone, kNone, kNone, kNone, kNone};
  double equalStraight[2] = {0.0, 0.0};  // p of LSL and RSR where estimated
  WordSolution solved[kDubinsWordCount];
  bool exact[kDubinsWordCount] = {false, false, false, false, true, true};
  // LSL and RSR (RSR is LSL's mirror image, y -> -y): straight plus total turn. Within rounding of
  // a winding boundary (turn < 0) the word itself is solved (rare).
  const double equalCentres[2][2] = {{lslX, lslY}, {rsrX, rsrY}};
  for (int w = 0; w < 2; ++w) {
    if ((mask & (1u << w)) == 0u) continue;
    const double mirror = w == 0 ? 1.0 : -1.0;
    const double cx = equalCentres[w][0], cy = equalCentres[w][1];
    const double turn =
        cscEqualTurn(ca, mirror * sa, cb, mirror * sb, cx, mirror * cy, w == 0 ? deltaL : deltaR);
    if (turn >= 0.0) {
      equalStraight[w] = std::sqrt(cx * cx + cy * cy);
      approx[w] = equalStraight[w] + turn;
    } else {
      solved[w] = solveCsc(static_cast<DubinsWord>(w), a, b);
      exact[w] = true;
      approx[w] = solved[w].length();
    }
  }
  double best = approx[0] < approx[1] ? approx[0] : approx[1];
  // LSR and RSL need their tangent direction; solve them only when the straight plus a lower
  // bound of their turning can beat the best so far.
  const double minTurn = deltaL < deltaR ? deltaL : deltaR;
  const double centres[2][2] = {{lsrX, lsrY}, {rslX, rslY}};
  for (int w = 2; w < 4; ++w) {
    if ((mask & (1u << w)) == 0u) continue;
    const DubinsWord word = static_cast<DubinsWord>(w);
    const CscStraight straight = cscStraight(word, centres[w - 2][0], centres[w - 2][1]);
    if (!(straight.p2 >= 0.0)) continue;
    const double bound = oppositeTurnLowerBound(ca, sa, cb, sb, straight, w == 2 ? 1.0 : -1.0, minTurn);
    if (!(bound <= best + kMargin * (1.0 + best))) continue;
    solved[w] = solveCscAlong(word, a, b, straight);
    exact[w] = true;
    approx[w] = solved[w].length();
    best = approx[w] < best ? approx[w] : best;
  }
  // CCC words (within 4 R only). The middle arc of a shortest CCC path exceeds pi (Dubins 1957):
  // with D the distance of its end circles' centres (the middle circle touches both) it is
  // p = 2 pi - 2 asin(D / 4). Its end arcs turn t + q = delta + p (LRL) or p - delta (RLR) mod
  // 2 pi, delta = heading_b - heading_a, so the word is at least p + that remainder. A CCC word
  // whose bound cannot beat the best so far is not solved (neither is one beyond D = 4).
  if (shortRange) {
    const double centreDistance[2] = {std::sqrt(rsrX * rsrX + rsrY * rsrY),   // RLR: right circles
                                      std::sqrt(lslX * lslX + lslY * lslY)};  // LRL: left circles
    const double endTurn[2] = {deltaR, deltaL};
    for (int w = 4; w < kDubinsWordCount; ++w) {
      const double quarter = 0.25 * centreDistance[w - 4];  // D / 4: sin of half the apex angle
      if (!(quarter <= 1.0 + 1e-9)) continue;
      const double s = quarter < 1.0 ? quarter : 1.0;
      const double middle = kTwoPi - 2.0 * fastAtan2(s, std::sqrt(1.0 - s * s));
      const double bound = middle + mod2pi(middle + endTurn[w - 4]) - 1e-9;
      if (bound > best + kMargin * (1.0 + best)) continue;
      solved[w] = solveWord(static_cast<DubinsWord>(w), a, b);
      if (solved[w].feasible) approx[w] = solved[w].length();
      best = approx[w] < best ? approx[w] : best;
    }
  }
  const double threshold = best + kMargin * (1.0 + best);
  int within = 0, only = 0;
  for (int w = 0; w < kDubinsWordCount; ++w) {
    if (approx[w] <= threshold) {
      ++within;
      only = w;
    }
  }
  if (within == 1) {
    const DubinsWord word = static_cast<DubinsWord>(only);
    if (!exact[only]) return {approx[only], word, false, equalStraight[only], {}};
    if (solved[only].feasible) return {solved[only].length(), word, true, solved[only].p, solved[only]};
  }
  // Near ties: every word within the margin of the best estimate is solved; the shortest exact
  // one wins, the first in word order on a tie, as in shortestWordExhaustive.
  WordSolution result{DubinsWord::kLsl, 0.0, 0.0, 0.0, false};
  for (int w = 0; w < kDubinsWordCount; ++w) {
    if (!(approx[w] <= threshold)) continue;
    if (!exact[w]) solved[w] = solveCsc(static_cast<DubinsWord>(w), a, b);
    if (solved[w].feasible && (!result.feasible || solved[w].length() < result.length())) result = solved[w];
  }
  return {result.length(), result.word, true, result.p, result};
}

/// The word shortestLengthClassified found, solved: always equal to shortestWordExhaustive
/// (the same word and the same arcs; tested).
inline WordSolution solveShortest(const ShortestLength& s, const UnitPose& a, const UnitPose& b) {
  return s.solved ? s.solution : solveWord(s.word, a, b);
}

inline WordSolution shortestWordClassified(const UnitPose& a, const UnitPose& b) {
  return solveShortest(shortestLengthClassified(a, b), a, b);
}

/// What the 1D search of the optimal medium-altitude case needs of a CSC word: its length and
/// cos t (t the first arc, whose cosine gives the search's slope 2 (1 - cos t)).
struct CscLengthCos {
  double length;  // t + p + q [R]
  double cosT;
  bool feasible;
  bool exact;  // word holds the solved word (LSR, RSL, or LSL/RSR near a winding boundary)
  WordSolution word;
};

/// Length and cos t of a CSC word, equal to solveCsc's up to rounding. LSL and RSR come without
/// atan2: straight + the winding of cscEqualTurn, cos t from the straight's direction; within
/// cscEqualTurn's band of a winding boundary (or for LSR and RSL, whose tangent direction needs
/// the atan2 anyway) the word is solved along the same straight as solveCsc and returned in
/// `word`.
inline CscLengthCos cscLengthAndCos(DubinsWord word, const UnitPose& a, const UnitPose& b) {
  double cx, cy;
  cscCentreDifference(word, a, b, cx, cy);
  const CscStraight straight = cscStraight(word, cx, cy);
  if (!(straight.p2 >= 0.0)) return {0.0, 1.0, false, true, {word, 0.0, 0.0, 0.0, false}};
  const double s1 = dubinsLetter(word, 0), s2 = dubinsLetter(word, 2);
  // cos t = cos(psi - heading_a) for either turn, from the straight's direction vector, whose
  // length is |c2 - c1| (equal turns) or |c2 - c1|^2 (opposite turns).
  const double norm = s1 == s2 ? straight.p : straight.p2 + 4.0;
  const double cosT = (straight.dirX * a.cosHeading + straight.dirY * a.sinHeading) / norm;
  if (s1 == s2) {
    // Equal turns: RSR is LSL's mirror image (y -> -y).
    const double deltaL = mod2pi(b.heading - a.heading);
    const double delta = s1 > 0.0 ? deltaL : (deltaL > 0.0 ? kTwoPi - deltaL : 0.0);
    const double turn =
        cscEqualTurn(a.cosHeading, s1 * a.sinHeading, b.cosHeading, s1 * b.sinHeading, cx, s1 * cy, delta);
    if (turn >= 0.0) return {straight.p + turn, cosT, true, false, {word, 0.0, straight.p, 0.0, true}};
  }
  const WordSolution w = solveCscAlong(word, a, b, straight);
  if (norm > 0.0) return {w.length(), cosT, true, true, w};
  // Coincident circles: the straight has no direction, t decides.
  double sinT, cosFromT;
  fastSinCos(w.t, sinT, cosFromT);
  return {w.length(), cosFromT, true, true, w};
}

}  // namespace stp::detail
