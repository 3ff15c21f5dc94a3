#pragma once

// Numeric kernels of the planar Dubins problem (Dubins 1957) in units of the turn radius.
// Private to the dubins module: the public types are DubinsAirplane and DubinsPath.
//
// Every word is solved in the plane from the turn-circle centres (no rotation into a
// canonical frame), so the same kernel serves the 2D problem and the 1D search of the
// optimal medium-altitude case, whose start pose moves along a circle.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "FastTrig.hpp"
#include "stp/Heading.hpp"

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

[[gnu::always_inline]] inline double mod2pi(double angle) {
  // Fast path for the differences of two normalised angles this kernel produces. Written as a
  // masked addition, which compiles without a branch (the sign of a random difference is
  // unpredictable).
  double m = angle + (angle < 0.0 ? kTwoPi : 0.0);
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
[[gnu::always_inline]] inline WordSolution solveCscAlong(DubinsWord word, const UnitPose& a,
                                                         const UnitPose& b, const CscStraight& straight) {
  if (!(straight.p2 >= 0.0)) return {word, 0.0, 0.0, 0.0, false};
  const double s1 = dubinsLetter(word, 0), s2 = dubinsLetter(word, 2);
  const double psi = fastAtan2(straight.dirY, straight.dirX);
  return {word, mod2pi(s1 * (psi - a.heading)), straight.p, mod2pi(s2 * (b.heading - psi)), true};
}

[[gnu::always_inline]] inline WordSolution solveCsc(DubinsWord word, const UnitPose& a, const UnitPose& b) {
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
[[gnu::always_inline]] inline WordSolution solveCcc(const UnitPose& a, const UnitPose& b, int outer) {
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

[[gnu::always_inline]] inline WordSolution solveWord(DubinsWord word, const UnitPose& a, const UnitPose& b) {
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
[[gnu::always_inline]] inline WordSolution shortestWordExhaustive(const UnitPose& a, const UnitPose& b) {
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

/// Quadrant 0..3 of the direction (c, s), [k pi/2, (k+1) pi/2) -> k away from the axes. On them:
/// the upper half plane (s >= +0) is 0 for c > 0 and 1 for c <= 0, the lower one (s < 0 or -0) 2
/// for c < 0 and 3 for c >= 0. The classification keeps away from the axes (its band) and the
/// bounds use only a quadrant's start, a lower bound on either side of an axis.
inline int quadrant(double c, double s) {
  // Branch-free (the quadrant of a random direction is unpredictable): the lower half plane is
  // folded onto the upper one by the sign of s, and there the odd quadrant is c <= 0.
  const int lower = std::signbit(s);
  return 2 * lower + (std::copysign(1.0, s) * c <= 0.0);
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
  // Branch-free (the winding of a random pair is unpredictable): v lies in the sweep when it is
  // below the axis and heading_b above it, or both on one side with v before heading_b.
  const int lowerV = xa < 0.0, lowerB = xb < 0.0, before = cross >= 0.0;
  const int within = before ^ ((lowerV ^ lowerB) & (lowerB ^ before));  // lowerV != lowerB ? lowerB : before
  static constexpr double kExtraTurn[2] = {kTwoPi, 0.0};
  return delta + kExtraTurn[within];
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
    static constexpr double kStart[4] = {0.0, 0.5 * kPi, kPi, 1.5 * kPi};
    const int k = quadrant(c, s);
    const int nearZero = (k == 3) & (-s <= 1e-9 * n);
    return kStart[k & (nearZero - 1)];  // nearZero ? 0 : k, as a mask (no branch)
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

namespace classified {

/// Length of a word that is not a candidate, or whose lower bound cannot beat the best so far.
inline constexpr double kNotCandidate = 1e300;

/// Words within this relative margin of the best are near ties, which only their exact lengths
/// tell apart (the estimates differ from them by rounding, far below the margin).
inline constexpr double kTieMargin = 1e-12;
inline double tieThreshold(double best) { return best + kTieMargin * (1.0 + best); }

/// What every candidate word is computed from: the headings' cosines and sines, the centre
/// differences of the four CSC words (cscCentreDifference's, so a solved word has the bits
/// solveCsc gives it) and the heading change turned left and right.
struct PairTerms {
  const UnitPose* a;
  const UnitPose* b;
  double ca, sa, cb, sb;
  double cx[4], cy[4];
  double deltaL, deltaR;
};

inline PairTerms pairTerms(const UnitPose& a, const UnitPose& b) {
  PairTerms in{&a, &b, a.cosHeading, a.sinHeading, b.cosHeading, b.sinHeading, {}, {}, 0.0, 0.0};
  for (int w = 0; w < 4; ++w) cscCentreDifference(static_cast<DubinsWord>(w), a, b, in.cx[w], in.cy[w]);
  in.deltaL = mod2pi(b.heading - a.heading);
  in.deltaR = in.deltaL > 0.0 ? kTwoPi - in.deltaL : 0.0;
  return in;
}

/// The candidates by word: length [R] (kNotCandidate: not a candidate, pruned or infeasible) and,
/// for the words that were solved, their arcs. An unsolved word (LSL or RSR) has its exact length
/// from its straight p and its total turn.
struct Candidates {
  double length[kDubinsWordCount];
  double t[kDubinsWordCount];
  double p[kDubinsWordCount];
  double q[kDubinsWordCount];
  bool solved[kDubinsWordCount];

  void setSolved(const WordSolution& s) {
    const int w = static_cast<int>(s.word);
    length[w] = s.feasible ? s.length() : kNotCandidate;
    t[w] = s.t;
    p[w] = s.p;
    q[w] = s.q;
    solved[w] = true;
  }
  WordSolution solution(int w) const { return {static_cast<DubinsWord>(w), t[w], p[w], q[w], solved[w]}; }
};

// LSL or RSR (RSR is LSL's mirror image, y -> -y): straight plus total turn, no atan2; within
// rounding of a winding boundary (rare) the word itself is solved.
template <DubinsWord kWord>
[[gnu::always_inline]] inline void offerEqualTurns(const PairTerms& in, Candidates& c, double& best) {
  constexpr int w = static_cast<int>(kWord);
  constexpr double mirror = kWord == DubinsWord::kLsl ? 1.0 : -1.0;
  const double cx = in.cx[w], cy = in.cy[w];
  const double turn = cscEqualTurn(in.ca, mirror * in.sa, in.cb, mirror * in.sb, cx, mirror * cy,
                                   kWord == DubinsWord::kLsl ? in.deltaL : in.deltaR);
  if (turn >= 0.0) {
    const double p = std::sqrt(cx * cx + cy * cy);
    c.length[w] = p + turn;
    c.t[w] = 0.0;
    c.p[w] = p;
    c.q[w] = 0.0;
    c.solved[w] = false;
  } else {
    c.setSolved(solveCsc(kWord, *in.a, *in.b));
  }
  best = c.length[w] < best ? c.length[w] : best;
}

// LSR or RSL: they need their tangent direction (an atan2), so they are solved only when their
// straight plus a lower bound of their turning can beat the best so far.
template <DubinsWord kWord>
[[gnu::always_inline]] inline void offerOppositeTurns(const PairTerms& in, Candidates& c, double& best) {
  constexpr int w = static_cast<int>(kWord);
  c.length[w] = kNotCandidate;
  const CscStraight straight = cscStraight(kWord, in.cx[w], in.cy[w]);
  if (!(straight.p2 >= 0.0)) return;
  const double minTurn = in.deltaL < in.deltaR ? in.deltaL : in.deltaR;
  const double side = kWord == DubinsWord::kLsr ? 1.0 : -1.0;
  const double bound = oppositeTurnLowerBound(in.ca, in.sa, in.cb, in.sb, straight, side, minTurn);
  if (!(bound <= tieThreshold(best))) return;
  c.setSolved(solveCscAlong(kWord, *in.a, *in.b, straight));
  best = c.length[w] < best ? c.length[w] : best;
}

// RLR or LRL (within 4 R only). The middle arc of a shortest CCC path exceeds pi (Dubins 1957):
// with D the distance of its end circles' centres (the middle circle touches both) it is
// p = 2 pi - 2 asin(D / 4). Its end arcs turn t + q = delta + p (LRL) or p - delta (RLR) mod
// 2 pi, delta = heading_b - heading_a, so the word is at least p + that remainder. A word whose
// bound cannot beat the best so far is not solved (neither is one beyond D = 4).
template <DubinsWord kWord>
[[gnu::always_inline]] inline void offerCcc(const PairTerms& in, Candidates& c, double& best) {
  constexpr int w = static_cast<int>(kWord);
  constexpr int ends = kWord == DubinsWord::kRlr ? 1 : 0;  // RLR: RSR's circles, LRL: LSL's
  c.length[w] = kNotCandidate;
  const double quarter = 0.25 * std::sqrt(in.cx[ends] * in.cx[ends] + in.cy[ends] * in.cy[ends]);
  if (!(quarter <= 1.0 + 1e-9)) return;
  const double s = quarter < 1.0 ? quarter : 1.0;  // sin of half the apex angle
  const double middle = kTwoPi - 2.0 * fastAtan2(s, std::sqrt(1.0 - s * s));
  const double bound = middle + mod2pi(middle + (kWord == DubinsWord::kRlr ? in.deltaR : in.deltaL)) - 1e-9;
  if (bound > tieThreshold(best)) return;
  c.setSolved(solveCcc(*in.a, *in.b, kWord == DubinsWord::kLrl ? 1 : -1));
  best = c.length[w] < best ? c.length[w] : best;
}

// Near ties: every word within the margin of the best is solved; the shortest exact one wins, the
// first in word order on a tie, as in shortestWordExhaustive. When no word of the set exists
// (possible only for LSR and RSL within 4 R) the solution is infeasible.
inline ShortestLength shortestAmongNearTies(const Candidates& c, unsigned words, double threshold,
                                            const UnitPose& a, const UnitPose& b) {
  WordSolution result{DubinsWord::kLsl, 0.0, 0.0, 0.0, false};
  for (int w = 0; w < kDubinsWordCount; ++w) {
    if (((words >> w) & 1u) == 0u || !(c.length[w] <= threshold && c.length[w] < kNotCandidate)) continue;
    const WordSolution s = c.solved[w] ? c.solution(w) : solveCsc(static_cast<DubinsWord>(w), a, b);
    if (s.feasible && (!result.feasible || s.length() < result.length())) result = s;
  }
  return {result.length(), result.word, true, result.p, result};
}

/// The shortest of the words in kWords (bit w = word w), each evaluated only as far as needed.
/// A template per candidate set: the set is known at compile time, so no test on it remains.
template <unsigned kWords>
[[gnu::noinline]] ShortestLength shortestOf(const PairTerms& in) {
  Candidates c;
  double best = kNotCandidate;
  if constexpr ((kWords & wordBit(DubinsWord::kLsl)) != 0u) offerEqualTurns<DubinsWord::kLsl>(in, c, best);
  if constexpr ((kWords & wordBit(DubinsWord::kRsr)) != 0u) offerEqualTurns<DubinsWord::kRsr>(in, c, best);
  if constexpr ((kWords & wordBit(DubinsWord::kLsr)) != 0u) offerOppositeTurns<DubinsWord::kLsr>(in, c, best);
  if constexpr ((kWords & wordBit(DubinsWord::kRsl)) != 0u) offerOppositeTurns<DubinsWord::kRsl>(in, c, best);
  if constexpr ((kWords & wordBit(DubinsWord::kRlr)) != 0u) offerCcc<DubinsWord::kRlr>(in, c, best);
  if constexpr ((kWords & wordBit(DubinsWord::kLrl)) != 0u) offerCcc<DubinsWord::kLrl>(in, c, best);
  // When a single word is within the margin of the best it is the answer, unsolved if its length
  // came without atan2 (what a caller that only needs the length, e.g. distance(), keeps).
  const double threshold = tieThreshold(best);
  int within = 0, only = 0;
  for (int w = 0; w < kDubinsWordCount; ++w) {
    if (((kWords >> w) & 1u) == 0u) continue;
    const bool isWithin = c.length[w] <= threshold;
    within += isWithin;
    only = isWithin ? w : only;
  }
  if (within != 1 || !(best < kNotCandidate))
    return shortestAmongNearTies(c, kWords, threshold, *in.a, *in.b);
  return {c.length[only], static_cast<DubinsWord>(only), c.solved[only], c.p[only], c.solution(only)};
}

using ClassSearch = ShortestLength (*)(const PairTerms&);

template <std::size_t... kMask>
constexpr std::array<ClassSearch, sizeof...(kMask)> classSearches(std::index_sequence<kMask...>) {
  return {&shortestOf<static_cast<unsigned>(kMask)>...};
}

/// shortestOf for every set of CSC words, indexed by the set's bits, and for all six words: a pair
/// pays one indirect call to its class's search. The searches are never inlined (noinline), so
/// that GCC's inlining budget goes to the kernels inside them.
inline constexpr std::array<ClassSearch, 16> kClassSearches = classSearches(std::make_index_sequence<16>{});
inline constexpr ClassSearch kAllWordsSearch = &shortestOf<0x3Fu>;

}  // namespace classified

/// The shortest word's length, always equal to shortestWordExhaustive's to rounding (tested on
/// random pairs and on the class boundaries): beyond 4 R only the CSC candidates of the pair's
/// class are evaluated (classified::shortestOf for that set of words); within 4 R all six words.
/// The lengths of LSL and RSR come without atan2 (straight + cscEqualTurn); LSR and RSL are solved
/// only when their straight plus a lower bound of their turning (oppositeTurnLowerBound) can beat
/// the best so far, and a CCC word only when its middle arc plus the end turning it forces can.
/// Pruning never changes the word: bounds and estimates are exact to rounding, far below the
/// margin within which near ties are solved exactly.
inline ShortestLength shortestLengthClassified(const UnitPose& a, const UnitPose& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double d2 = dx * dx + dy * dy;
  if (d2 <= 16.0) {
    if (coincident(a, b)) {
      const WordSolution s = coincidentSolution(a, b);
      return {s.length(), s.word, true, s.p, s};
    }
    return classified::kAllWordsSearch(classified::pairTerms(a, b));
  }
  const double ca = a.cosHeading, sa = a.sinHeading, cb = b.cosHeading, sb = b.sinHeading;
  // d (cos, sin) of alpha and beta.
  const double alphaC = ca * dx + sa * dy, alphaS = sa * dx - ca * dy;
  const double betaC = cb * dx + sb * dy, betaS = sb * dx - cb * dy;
  // Within rounding of a quadrant boundary (e.g. straight ahead, alpha = beta = 0) the words of
  // both classes degenerate to the same length and only rounding tells them apart: all four CSC
  // words are candidates then, as in the exhaustive search.
  constexpr double kQuadrantBand = 1e-9;
  const double band = kQuadrantBand * kQuadrantBand * d2;
  const bool onBoundary =
      alphaC * alphaC <= band || alphaS * alphaS <= band || betaC * betaC <= band || betaS * betaS <= band;
  const unsigned words =
      onBoundary ? 0xFu : classCandidates(quadrant(alphaC, alphaS), quadrant(betaC, betaS));
  return classified::kClassSearches[words](classified::pairTerms(a, b));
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
