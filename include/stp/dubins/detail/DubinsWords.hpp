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
  return {x, y, heading, std::cos(heading), std::sin(heading)};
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
  double m = angle;
  if (m < 0.0) m += kTwoPi;
  if (!(m >= 0.0 && m < kTwoPi)) m = angle - kTwoPi * std::floor(angle / kTwoPi);
  if (m >= kTwoPi - kArcSnap || m < 0.0) m = 0.0;
  return m;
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
inline WordSolution solveLsl(const UnitPose& a, const UnitPose& b) {
  double ax, ay, bx, by;
  leftCentre(a, ax, ay);
  leftCentre(b, bx, by);
  const double dx = bx - ax, dy = by - ay;
  const double psi = std::atan2(dy, dx);
  return {DubinsWord::kLsl, mod2pi(psi - a.heading), std::sqrt(dx * dx + dy * dy), mod2pi(b.heading - psi),
          true};
}

inline WordSolution solveRsr(const UnitPose& a, const UnitPose& b) {
  double ax, ay, bx, by;
  rightCentre(a, ax, ay);
  rightCentre(b, bx, by);
  const double dx = bx - ax, dy = by - ay;
  const double psi = std::atan2(dy, dx);
  return {DubinsWord::kRsr, mod2pi(a.heading - psi), std::sqrt(dx * dx + dy * dy), mod2pi(psi - b.heading),
          true};
}

inline WordSolution solveLsr(const UnitPose& a, const UnitPose& b) {
  double ax, ay, bx, by;
  leftCentre(a, ax, ay);
  rightCentre(b, bx, by);
  const double dx = bx - ax, dy = by - ay;
  const double p2 = dx * dx + dy * dy - 4.0;
  if (p2 < 0.0) return {DubinsWord::kLsr, 0.0, 0.0, 0.0, false};
  const double p = std::sqrt(p2);
  // psi = angle(c2 - c1) + atan2(2, p): rotate the centre line by that angle.
  const double psi = std::atan2(dy * p + dx * 2.0, dx * p - dy * 2.0);
  return {DubinsWord::kLsr, mod2pi(psi - a.heading), p, mod2pi(psi - b.heading), true};
}

inline WordSolution solveRsl(const UnitPose& a, const UnitPose& b) {
  double ax, ay, bx, by;
  rightCentre(a, ax, ay);
  leftCentre(b, bx, by);
  const double dx = bx - ax, dy = by - ay;
  const double p2 = dx * dx + dy * dy - 4.0;
  if (p2 < 0.0) return {DubinsWord::kRsl, 0.0, 0.0, 0.0, false};
  const double p = std::sqrt(p2);
  // psi = angle(c2 - c1) - atan2(2, p).
  const double psi = std::atan2(dy * p - dx * 2.0, dx * p + dy * 2.0);
  return {DubinsWord::kRsl, mod2pi(a.heading - psi), p, mod2pi(b.heading - psi), true};
}

// CCC words: a middle circle of opposite direction touches both end circles (centre distance
// 2 from each). Both middle circles are tried; the shorter is kept.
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
  const double d = std::sqrt(d2);
  const double h = std::sqrt(std::fmax(0.0, 4.0 - 0.25 * d2));
  // Unit normal to the centre line; when the circles coincide any direction will do.
  double nx = 0.0, ny = 1.0;
  if (d > 0.0) {
    nx = -dy / d;
    ny = dx / d;
  }
  WordSolution best{word, 0.0, 0.0, 0.0, false};
  for (int side = -1; side <= 1; side += 2) {
    const double mx = 0.5 * (ax + bx) + side * h * nx;
    const double my = 0.5 * (ay + by) + side * h * ny;
    // Heading at a point with unit radial vector (vx, vy) from a circle centre: on a left
    // circle the point is c + (sin psi, -cos psi), on a right circle c + (-sin psi, cos psi).
    const double v1x = 0.5 * (mx - ax), v1y = 0.5 * (my - ay);  // radial at tangency 1, first circle
    const double v2x = 0.5 * (bx - mx), v2y = 0.5 * (by - my);  // radial at tangency 2, middle circle
    double psi1, psi2;
    WordSolution s{word, 0.0, 0.0, 0.0, true};
    if (outer > 0) {
      psi1 = std::atan2(v1x, -v1y);
      psi2 = std::atan2(-v2x, v2y);  // middle circle is a right circle
      s.t = mod2pi(psi1 - a.heading);
      s.p = mod2pi(psi1 - psi2);
      s.q = mod2pi(b.heading - psi2);
    } else {
      psi1 = std::atan2(-v1x, v1y);
      psi2 = std::atan2(v2x, -v2y);  // middle circle is a left circle
      s.t = mod2pi(a.heading - psi1);
      s.p = mod2pi(psi2 - psi1);
      s.q = mod2pi(psi2 - b.heading);
    }
    if (!best.feasible || s.length() < best.length()) best = s;
  }
  return best;
}

inline WordSolution solveWord(DubinsWord word, const UnitPose& a, const UnitPose& b) {
  switch (word) {
    case DubinsWord::kLsl:
      return solveLsl(a, b);
    case DubinsWord::kRsr:
      return solveRsr(a, b);
    case DubinsWord::kLsr:
      return solveLsr(a, b);
    case DubinsWord::kRsl:
      return solveRsl(a, b);
    case DubinsWord::kRlr:
      return solveCcc(a, b, -1);
    case DubinsWord::kLrl:
      return solveCcc(a, b, 1);
  }
  return {word, 0.0, 0.0, 0.0, false};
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
  WordSolution best = solveLsl(a, b);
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
  if (s >= 0.0) return c > 0.0 ? 0 : 1;
  return c < 0.0 ? 2 : 3;
}

// Straight length of a CSC word (no trigonometry): the centre distance for LSL/RSR, the
// inner-tangent length for LSR/RSL; negative when the word does not exist.
inline double cscStraight(DubinsWord word, const UnitPose& a, const UnitPose& b) {
  double ax, ay, bx, by;
  const bool leftFirst = word == DubinsWord::kLsl || word == DubinsWord::kLsr;
  const bool leftLast = word == DubinsWord::kLsl || word == DubinsWord::kRsl;
  if (leftFirst) {
    leftCentre(a, ax, ay);
  } else {
    rightCentre(a, ax, ay);
  }
  if (leftLast) {
    leftCentre(b, bx, by);
  } else {
    rightCentre(b, bx, by);
  }
  const double d2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
  if (leftFirst == leftLast) return std::sqrt(d2);
  return d2 < 4.0 ? -1.0 : std::sqrt(d2 - 4.0);
}

/// Shortest word: classification in the long-distance case, exhaustive otherwise.
/// Always equal to shortestWordExhaustive (tested on random pairs).
///
/// Among the class's candidates a word is only solved (atan2) when a lower bound of its
/// length can beat the best so far: its straight plus the least its two arcs can sum to,
/// given that they must turn the heading by Delta = heading_b - heading_a (mod 2 pi): exactly
/// Delta (+ 2 pi) for LSL, 2 pi - Delta (+ 2 pi) for RSR, at least min(Delta, 2 pi - Delta) for
/// LSR and RSL. The bound is compared with a margin, so pruning never changes the result.
inline WordSolution shortestWordClassified(const UnitPose& a, const UnitPose& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double d2 = dx * dx + dy * dy;
  if (d2 <= 16.0) return shortestWordExhaustive(a, b);
  // cos/sin of alpha = heading_a - phi without atan2 (the factor 1/d does not change signs).
  const int qa = quadrant(a.cosHeading * dx + a.sinHeading * dy, a.sinHeading * dx - a.cosHeading * dy);
  const int qb = quadrant(b.cosHeading * dx + b.sinHeading * dy, b.sinHeading * dx - b.cosHeading * dy);
  const std::uint8_t mask = classCandidates(qa, qb);
  const double delta = mod2pi(b.heading - a.heading);
  const double turnBound[4] = {delta, delta > 0.0 ? kTwoPi - delta : 0.0, std::fmin(delta, kTwoPi - delta),
                               std::fmin(delta, kTwoPi - delta)};
  double bound[4];
  int order[4];
  int n = 0;
  for (int w = 0; w < 4; ++w) {
    if ((mask & wordBit(static_cast<DubinsWord>(w))) == 0) continue;
    const double p = cscStraight(static_cast<DubinsWord>(w), a, b);
    if (p < 0.0) continue;
    bound[w] = p + turnBound[w];
    // Insertion sort by bound: the likeliest winner is solved first.
    int i = n++;
    while (i > 0 && bound[order[i - 1]] > bound[w]) {
      order[i] = order[i - 1];
      --i;
    }
    order[i] = w;
  }
  WordSolution best{DubinsWord::kLsl, 0.0, 0.0, 0.0, false};
  for (int i = 0; i < n; ++i) {
    const int w = order[i];
    if (best.feasible && bound[w] > best.length() + 1e-12 * (1.0 + best.length())) break;
    const WordSolution s = solveWord(static_cast<DubinsWord>(w), a, b);
    if (s.feasible && (!best.feasible || s.length() < best.length())) best = s;
  }
  return best;
}

}  // namespace stp::detail
