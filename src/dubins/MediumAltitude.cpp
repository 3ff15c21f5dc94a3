#include "MediumAltitude.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "detail/DubinsWords.hpp"
#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplanePlan.hpp"

namespace stp::detail {
namespace {

// Samples of the intermediate-turn angle on [0, 2 pi] that look for a sign change before the
// bracketed root is refined; 8 keeps the medium case within a few planar solves per family.
constexpr int kSearchSamples = 8;
constexpr int kSearchMaxIterations = 80;
// Bisections that locate where a word stops existing inside a sample interval, used only when
// rounding puts the closed-form edge (familyEdge) outside the word.
constexpr int kEdgeBisections = 12;
// A refined bracket narrower than kJumpWidth [rad] with both ends more than kJumpGap [R]
// from the target is a discontinuity: a slope above 1e3 would be needed otherwise.
constexpr double kJumpWidth = 1e-4;
constexpr double kJumpGap = 0.1;
// The same where g's slope is bounded (see refineBracket): two wraps of an arc within this
// width [rad] would be needed to hide a root.
constexpr double kSlopeJumpWidth = 0.2;
// The refined horizontal length may exceed L* by this much relative (never fall short: the
// angle limit then holds). Well above the rounding of a planar solve (~1e-13 R at 1e4 R) and
// far below the 1e-9 the length is tested to.
constexpr double kSearchTolerance = 1e-10;

// The word of the same curve flown backwards (turns mirrored).
DubinsWord reversedWord(DubinsWord w) {
  switch (w) {
    case DubinsWord::kLsl:
      return DubinsWord::kRsr;
    case DubinsWord::kRsr:
      return DubinsWord::kLsl;
    case DubinsWord::kRlr:
      return DubinsWord::kLrl;
    case DubinsWord::kLrl:
      return DubinsWord::kRlr;
    default:
      return w;  // LSR and RSL read the same backwards
  }
}

// Pose reached after turning `phi` [rad] on the turn circle of side `side` (+1 left) of `a`.
UnitPose poseAfterTurn(const UnitPose& a, int side, double phi) {
  const double heading = a.heading + side * phi;
  double s, c;
  fastSinCos(heading, s, c);
  // centre = a + side * (-sin, cos); point = centre + side * (sin h, -cos h)
  return {a.x + side * (s - a.sinHeading), a.y - side * (c - a.cosHeading), heading, c, s};
}

// The same at the sample phi = 2 pi k / kSearchSamples: the heading's cosine and sine come from
// rotating a's by constants (within an ulp of poseAfterTurn's), no sincos.
UnitPose poseAtSample(const UnitPose& a, int side, int k, double phi) {
  static_assert(kSearchSamples == 8, "the rotations below are eighths of a turn");
  constexpr double kR = 0.70710678118654752440;  // cos(pi / 4)
  static constexpr double kCos[9] = {1.0, kR, 0.0, -kR, -1.0, -kR, 0.0, kR, 1.0};
  static constexpr double kSin[9] = {0.0, kR, 1.0, kR, 0.0, -kR, -1.0, -kR, 0.0};
  const double cr = kCos[k], sr = side * kSin[k];
  const double c = a.cosHeading * cr - a.sinHeading * sr, s = a.sinHeading * cr + a.cosHeading * sr;
  return {a.x + side * (s - a.sinHeading), a.y - side * (c - a.cosHeading), a.heading + side * phi, c, s};
}

struct FamilyValue {
  double g;  // horizontal length [R] of turn + word
  bool feasible;
  WordSolution word;     // valid only where `exact` (see wordAt)
  bool exact = true;     // false: LSL/RSR valued without solving the word
  double centres = 0.0;  // CCC words: distance [R] of the first and last circle centres
  double slope = 0.0;    // dg/dphi, 0 where unknown (see familyValue and evaluateFamily)
};

// Below this offset [R] of the middle circle from the centre line a CCC word is at the edge of
// its existence, where g's slope grows without bound: no Newton step there.
constexpr double kCccSlopeMinOffset = 1e-3;

// The word's value from q; for CCC words the centre distance d and the slope too: the first
// centre moves at speed 2 along the heading h, the middle circle's half-angle alpha
// (cos alpha = d / 4) changes by cos(phi_c - h) / h_m (phi_c the centre line's direction,
// h_m = sqrt(4 - d^2 / 4)), and g' = 2 + 4 sign(p - pi) cos(phi_c - h) / h_m, the sign telling
// which of the two middle circles the word uses. CSC words: g' = 2 (1 - cos t), t the word's
// first arc (its first circle centre moves at speed 2 along the heading, so g never decreases
// between the wraps of an arc).
FamilyValue familyValue(double phi, const UnitPose& q, const UnitPose& b, const WordSolution& w) {
  FamilyValue v{phi + w.length(), w.feasible, w};
  if (static_cast<int>(w.word) >= 4) {
    const int s1 = dubinsLetter(w.word, 0);
    const double dx = (b.x - s1 * b.sinHeading) - (q.x - s1 * q.sinHeading);
    const double dy = (b.y + s1 * b.cosHeading) - (q.y + s1 * q.cosHeading);
    const double d2 = dx * dx + dy * dy;
    v.centres = std::sqrt(d2);
    const double offset2 = 4.0 - 0.25 * d2;
    if (w.feasible && v.centres > 0.0 && offset2 > kCccSlopeMinOffset * kCccSlopeMinOffset) {
      const double along = (dx * q.cosHeading + dy * q.sinHeading) / (v.centres * std::sqrt(offset2));
      v.slope = 2.0 + (w.p > kPi ? 4.0 : -4.0) * along;
    }
  } else if (w.feasible) {
    // cos t from the straight's direction (as in cscLengthAndCos), without a sincos of t.
    const double s1 = dubinsLetter(w.word, 0), s2 = dubinsLetter(w.word, 2);
    const double dx = (b.x - s2 * b.sinHeading) - (q.x - s1 * q.sinHeading);
    const double dy = (b.y + s2 * b.cosHeading) - (q.y + s1 * q.cosHeading);
    const double d2 = dx * dx + dy * dy;
    double ux = dx, uy = dy, norm = w.p;  // equal turns: the straight is c2 - c1
    if (s1 != s2) {
      ux = dx * w.p - 2.0 * s1 * dy;
      uy = dy * w.p + 2.0 * s1 * dx;
      norm = d2;
    }
    double c = 1.0;
    if (norm > 1e-6) {
      c = (ux * q.cosHeading + uy * q.sinHeading) / norm;
    } else {
      double s;
      fastSinCos(w.t, s, c);
    }
    v.slope = 2.0 * (1.0 - c);
  }
  return v;
}

// g(phi) of a family. CSC words need only the length and cos t (cscLengthAndCos: no atan2 for
// LSL and RSR, whose word is solved only where a root is taken, see wordAt).
FamilyValue evaluateFamilyAt(double phi, const UnitPose& q, const UnitPose& b, DubinsWord word) {
  if (static_cast<int>(word) >= 4) return familyValue(phi, q, b, solveWord(word, q, b));
  const CscLengthCos c = cscLengthAndCos(word, q, b);
  FamilyValue v{phi + c.length, c.feasible, c.word, c.exact};
  if (c.feasible) v.slope = 2.0 * (1.0 - c.cosT);
  return v;
}

FamilyValue evaluateFamily(const UnitPose& a, const UnitPose& b, int side, DubinsWord word, double phi) {
  return evaluateFamilyAt(phi, poseAfterTurn(a, side, phi), b, word);
}

// Whether the family's word exists at phi, exactly as evaluateFamily decides it (the same
// centres and test), without solving the word: LSR and RSL need their centres at least 2
// apart, CCC words at most 4.
bool familyExistsAt(const UnitPose& a, const UnitPose& b, int side, DubinsWord word, double phi) {
  if (word == DubinsWord::kLsl || word == DubinsWord::kRsr) return true;
  const UnitPose q = poseAfterTurn(a, side, phi);
  const double s1 = dubinsLetter(word, 0), s2 = dubinsLetter(word, 2);
  const double dx = (b.x - s2 * b.sinHeading) - (q.x - s1 * q.sinHeading);
  const double dy = (b.y + s2 * b.cosHeading) - (q.y + s1 * q.cosHeading);
  const double d2 = dx * dx + dy * dy;
  return static_cast<int>(word) >= 4 ? !(d2 > 16.0) : d2 - 4.0 >= 0.0;
}

// The solved word of a family value, and whether turn + word really lies in [target, target +
// tolerance] (a value from cscLengthAndCos differs from the solved word's by rounding).
bool wordAt(const UnitPose& a, const UnitPose& b, int side, DubinsWord word, double phi, const FamilyValue& v,
            double target, double tolerance, WordSolution& out) {
  out = v.exact ? v.word : solveWord(word, poseAfterTurn(a, side, phi), b);
  const double g = phi + out.length();
  return out.feasible && g >= target && g - target <= tolerance;
}

// dg/dphi of a family value, 0 where unknown.
double familySlope(const FamilyValue& v) { return v.slope; }

// True when a CSC family's g reaches [target, target + tolerance] nowhere in [lo, hi], so that
// refineBracket would fail there. Where the word exists throughout the bracket, g rises with
// 0 <= g' <= 4 between jumps of a multiple of 2 pi (an arc wrapping), so g(phi) = g(lo) + rise -
// 2 pi n with the rise in [0, R], R = g(hi) - g(lo) mod 2 pi <= 4 width < 2 pi (width <= pi / 4):
// g mod 2 pi stays on the arc [g(lo), g(lo) + R], whatever the jumps. A band off that arc (by a
// margin far above rounding) is reached nowhere. LSR and RSL exist while their centres are at
// least 2 apart; the centre distance sqrt(p^2 + 4) moves at speed at most 2, so the mean of the
// ends less the width bounds it inside the bracket.
bool cscBracketMissesTarget(DubinsWord word, double lo, const FamilyValue& vlo, double hi,
                            const FamilyValue& vhi, double target, double tolerance) {
  const double width = hi - lo;
  if (!(width > 0.0 && width <= kTwoPi / kSearchSamples * (1.0 + 1e-12))) return false;
  const double margin = 1e-9 * std::max(1.0, target);
  if (word == DubinsWord::kLsr || word == DubinsWord::kRsl) {
    const double dLo = std::sqrt(vlo.word.p * vlo.word.p + 4.0),
                 dHi = std::sqrt(vhi.word.p * vhi.word.p + 4.0);
    if (!(0.5 * (dLo + dHi) - width > 2.0 + margin)) return false;
  }
  const double diff = vhi.g - vlo.g;
  double rise = diff - kTwoPi * std::floor(diff / kTwoPi);
  if (rise > kTwoPi - margin) rise = 0.0;  // a rise of 0 seen through rounding
  if (!(rise <= 4.0 * width + margin)) return false;
  // Position of the target on the circle of g mod 2 pi, from the arc's start (less the margin).
  const double start = vlo.g - margin;
  const double offset = target - start;
  const double r = offset - kTwoPi * std::floor(offset / kTwoPi);
  return r > rise + 2.0 * margin && r + tolerance + margin < kTwoPi;
}

// Refines a bracket [lo, hi] of g(phi) = target with f = g - target of opposite signs at its ends:
// safeguarded Newton with the analytic slope (aimed half a tolerance above the
// target, so that it lands inside the accepted band), Illinois false position otherwise or when
// a Newton step would leave the bracket. Succeeds when the end with f >= 0 is within
// kSearchTolerance of the target; fails on a jump of g (an arc wrapping through a whole turn)
// or infeasibility.
bool refineBracket(const UnitPose& a, const UnitPose& b, int side, DubinsWord word, double target, double lo,
                   const FamilyValue& vlo, double hi, const FamilyValue& vhi, double& phiOut,
                   WordSolution& wordOut) {
  FamilyValue best{0.0, false, {}};
  double bestPhi = 0.0;
  const double tolerance = kSearchTolerance * std::max(1.0, target);
  double flo = vlo.g - target, fhi = vhi.g - target;
  double trueLo = flo;  // f at lo (flo is scaled by Anderson-Bjorck)
  double centresLo = vlo.centres, centresHi = vhi.centres;
  double slopeHi = familySlope(vhi);
  const bool csc = static_cast<int>(word) < 4;
  // (lo, flo) is the older end, (hi, fhi) the newest point; their f have opposite signs.
  for (int it = 0; it < kSearchMaxIterations; ++it) {
    const double left = std::min(lo, hi), right = std::max(lo, hi);
    double mid = slopeHi != 0.0 ? hi - (fhi - 0.5 * tolerance) / slopeHi : lo;
    const bool newton = mid > left && mid < right;
    if (!newton) {
      mid = (lo * fhi - hi * flo) / (fhi - flo);
      if (!(mid > left && mid < right)) mid = 0.5 * (lo + hi);
    }
    const FamilyValue v = evaluateFamily(a, b, side, word, mid);
    if (!v.feasible) return false;
    const double f = v.g - target;
    if (f >= 0.0 && (!best.feasible || f < best.g - target)) {
      best = v;
      bestPhi = mid;
    }
    if (best.feasible && best.g - target <= tolerance) {
      if (wordAt(a, b, side, word, bestPhi, best, target, tolerance, wordOut)) {
        phiOut = bestPhi;
        return true;
      }
      best.feasible = false;  // rounding put the solved word outside the band: go on
    }
    if ((f < 0.0) != (fhi < 0.0)) {
      lo = hi;
      flo = fhi;
      trueLo = fhi;
      centresLo = centresHi;
    } else if (!newton) {
      // Anderson-Bjorck: shrink the kept end's value so the next secant moves past the root.
      const double m = 1.0 - f / fhi;
      flo *= m > 0.0 ? m : 0.5;
    }
    hi = mid;
    fhi = f;
    centresHi = v.centres;
    slopeHi = familySlope(v);
    // A bracket this narrow whose ends are still far from the target holds a jump of g (an arc
    // wrapping through a whole turn), not a root: g's slope is bounded away from the edges
    // where a word stops existing, and those are bracketed separately. Where a bound on |g'|
    // is known, a bracket whose ends are both farther from the target than that slope can
    // cover needs two jumps inside to hide a root, which kSlopeJumpWidth makes implausible.
    // CSC words: 0 <= g' <= 4. CCC words: |g'| <= 2 + 4 / h with h = sqrt(4 - d^2 / 4) the
    // middle circle's offset from the centre line, d the centre distance, which moves at most
    // at speed 2 (so d <= mean of the ends + width inside the bracket).
    const double width = std::fabs(hi - lo);
    const double nearest = std::min(std::fabs(trueLo), std::fabs(fhi));
    double slopeBound = 4.0;
    if (!csc) {
      const double dMax = 0.5 * (centresLo + centresHi) + width;
      const double h2 = 4.0 - 0.25 * dMax * dMax;
      slopeBound = h2 > 1e-6 ? 2.0 + 4.0 / std::sqrt(h2) : 1e300;
    }
    if (width <= kSlopeJumpWidth && nearest > slopeBound * width * (1.0 + 1e-9) + tolerance) break;
    if (width <= kJumpWidth && nearest > kJumpGap * std::max(1.0, target)) break;
    if (width <= 1e-15 * kTwoPi) break;
  }
  return false;  // converged onto a discontinuity, not a root
}

// Where a family's word starts or stops existing inside (lo, hi), NaN if nowhere: LSR and RSL
// need their circle centres at least 2 apart, CCC words at most 4. The word's first centre
// c1 = C - 2 side n(h) runs on a circle of radius 2 about the start's turn centre C (n the
// left normal of the heading h), so |c1 - c2| = r where the two circles meet:
// sin(theta - h) = side (|E|^2 + 4 - r^2) / (4 |E|), E = C - c2 = |E| (cos theta, sin theta).
double familyEdge(const UnitPose& a, const UnitPose& b, int side, DubinsWord word, double lo, double hi) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (word == DubinsWord::kLsl || word == DubinsWord::kRsr) return nan;
  const double r2 = static_cast<int>(word) >= 4 ? 16.0 : 4.0;
  const int s2 = dubinsLetter(word, 2);
  const double ex = (a.x - side * a.sinHeading) - (b.x - s2 * b.sinHeading);
  const double ey = (a.y + side * a.cosHeading) - (b.y + s2 * b.cosHeading);
  const double e2 = ex * ex + ey * ey;
  if (!(e2 > 0.0)) return nan;
  const double sigma = side * (e2 + 4.0 - r2) / (4.0 * std::sqrt(e2));
  if (!(std::fabs(sigma) <= 1.0)) return nan;
  const double theta = std::atan2(ey, ex), shift = std::asin(sigma);
  for (double h : {theta - shift, theta - kPi + shift}) {
    const double phi = mod2pi(side * (h - a.heading));
    if (phi > lo && phi < hi) return phi;
  }
  return nan;
}

// Owen et al.'s optimal medium-altitude case: a turn of angle phi on a start circle, then a
// Dubins word, whose horizontal length g(phi) equals `target` [R]. Families (turn side, word)
// are tried primary first: the turn opposite to the shortest word's first arc followed by that
// word, for which g(0) = L and g(2 pi) = L + 2 pi. Each family is sampled on [0, 2 pi], every
// sign change of g - target is refined, and a refined root is accepted only if it really hits
// the target (g can jump by 2 pi where an arc wraps). False when no family brackets a root.
bool stretchAtStart(const UnitPose& a, const UnitPose& b, const WordSolution& shortest, double target,
                    DubinsAirplanePlan& plan) {
  const DubinsWord primary = shortest.word;
  const int firstTurn = dubinsLetter(primary, 0);
  struct Family {
    int side;
    DubinsWord word;
  };
  Family families[kDubinsWordCount];
  int n = 0;
  families[n++] = {-firstTurn, primary};
  // Then the other words that reverse the intermediate turn (first letter opposite to it), CSC
  // before CCC. A word whose first arc turns the same way as the intermediate turn is no
  // family: its first circle is the start's, so the turn only shortens that arc and g(phi) is
  // the word's length plus a multiple of 2 pi, never the target.
  static constexpr DubinsWord kLeftFirst[3] = {DubinsWord::kLsl, DubinsWord::kLsr, DubinsWord::kLrl};
  static constexpr DubinsWord kRightFirst[3] = {DubinsWord::kRsr, DubinsWord::kRsl, DubinsWord::kRlr};
  for (int side : {-firstTurn, firstTurn}) {
    const DubinsWord* group = side < 0 ? kLeftFirst : kRightFirst;
    for (int w = 0; w < 3; ++w) {
      if (side == -firstTurn && group[w] == primary) continue;
      families[n++] = {side, group[w]};
    }
  }
  auto take = [&](const Family& fam, double root, const WordSolution& word) {
    plan.pieceCount = 0;
    plan.pieces[plan.pieceCount++] = {static_cast<std::int8_t>(fam.side), false, root, 1.0};
    appendWord(plan, word);
  };
  const double tolerance = kSearchTolerance * std::max(1.0, target);
  auto accept = [&](const Family& fam, double lo, const FamilyValue& vlo, double hi, const FamilyValue& vhi) {
    if ((vlo.g < target) == (vhi.g < target)) return false;
    if (static_cast<int>(fam.word) < 4 &&
        cscBracketMissesTarget(fam.word, lo, vlo, hi, vhi, target, tolerance)) {
      return false;
    }
    double root = 0.0;
    WordSolution word{};
    if (!refineBracket(a, b, fam.side, fam.word, target, lo, vlo, hi, vhi, root, word)) {
      return false;
    }
    take(fam, root, word);
    return true;
  };
  for (int f = 0; f < n; ++f) {
    const Family& fam = families[f];
    const bool csc = static_cast<int>(fam.word) < 4;
    // The primary family starts at the shortest word itself (g(0) = L exactly). A CCC primary
    // first tries phi = L* - L, which brackets the root whenever g climbs at least as fast as
    // the turn.
    FamilyValue prev = f == 0 ? familyValue(0.0, a, b, shortest) : evaluateFamilyAt(0.0, a, b, fam.word);
    const FamilyValue first = prev;
    double prevPhi = 0.0;
    const double guess = f == 0 && !csc ? std::min(target - shortest.length(), kTwoPi / kSearchSamples) : 0.0;
    int newtonSteps = 0;
    for (int i = guess > 0.0 ? 0 : 1; i <= kSearchSamples;) {
      double phi = i == 0 ? guess : kTwoPi * i / kSearchSamples;
      if (phi <= prevPhi) {
        ++i;
        continue;
      }
      // CSC families: while below the target, step by Newton (aimed half a tolerance above it)
      // when that falls short of the next sample; g is increasing between jumps, so a short step
      // only samples the interval more finely near a root.
      bool grid = true;
      if (csc && prev.feasible && prev.g < target && newtonSteps < kSearchSamples) {
        const double slope = familySlope(prev);
        const double step = slope > 0.0 ? (target + 0.5 * tolerance - prev.g) / slope : 0.0;
        if (step > 0.0 && prevPhi + step < phi) {
          phi = prevPhi + step;
          grid = false;
          ++newtonSteps;
        }
      }
      // A whole turn brings the pose back to the start: g(2 pi) = g(0) + 2 pi, the same word.
      const bool wholeTurn = grid && i == kSearchSamples;
      const int sample = grid ? i : 0;  // phi = 2 pi sample / kSearchSamples where > 0
      if (grid) ++i;
      FamilyValue cur = wholeTurn ? first
                        : sample > 0
                            ? evaluateFamilyAt(phi, poseAtSample(a, fam.side, sample, phi), b, fam.word)
                            : evaluateFamily(a, b, fam.side, fam.word, phi);
      if (wholeTurn) cur.g += kTwoPi;
      if (cur.feasible && cur.g >= target && cur.g - target <= tolerance) {
        WordSolution word{};
        if (wordAt(a, b, fam.side, fam.word, phi, cur, target, tolerance, word)) {
          take(fam, phi, word);
          return true;
        }
      }
      if (prev.feasible && cur.feasible) {
        if (accept(fam, prevPhi, prev, phi, cur)) return true;
      } else if (prev.feasible != cur.feasible) {
        // The word stops (or starts) existing inside the interval, where g stays finite
        // (the straight or the middle arc shrinks to its limit): bracket against the edge.
        // The edge comes in closed form; a point a hair inside it on the feasible side stands
        // for it (bisection only if rounding puts that point outside).
        double in = prev.feasible ? prevPhi : phi, out = prev.feasible ? phi : prevPhi;
        FamilyValue edge{0.0, false, {}};
        const double edgePhi = familyEdge(a, b, fam.side, fam.word, prevPhi, phi);
        if (std::isfinite(edgePhi)) {
          for (double nudge : {1e-12, 1e-9, 1e-7}) {
            const double x = edgePhi + (in < out ? -nudge : nudge);
            if (!(x > std::min(in, out) && x < std::max(in, out))) break;
            if (!familyExistsAt(a, b, fam.side, fam.word, x)) continue;
            edge = evaluateFamily(a, b, fam.side, fam.word, x);
            in = x;
            break;
          }
        }
        if (!edge.feasible) {
          for (int it = 0; it < kEdgeBisections; ++it) {
            const double mid = 0.5 * (in + out);
            (familyExistsAt(a, b, fam.side, fam.word, mid) ? in : out) = mid;
          }
          edge = evaluateFamily(a, b, fam.side, fam.word, in);
        }
        if (edge.feasible &&
            (prev.feasible ? accept(fam, prevPhi, prev, in, edge) : accept(fam, in, edge, phi, cur))) {
          return true;
        }
      }
      prev = cur;
      prevPhi = phi;
    }
  }
  return false;
}

// Closed-form medium case for a CSC word whose straight is long enough: an S-shaped detour
// (left theta, right 2 theta, left theta) inside the straight spans a chord of 4 sin(theta)
// and adds 4 (theta - sin(theta)) [R], which covers every gain in (0, 2 pi) as theta goes
// from 0 to ~2.31 rad. Solving 4 (theta - sin theta) = extra is a monotone 1D problem
// (Newton from the right of the root never leaves [0, pi]). Climbs fly the detour at the
// start of the straight, descents at its end. False when the straight is too short.
bool bumpInStraight(const WordSolution& w, double extra, bool climb, DubinsAirplanePlan& plan) {
  if (w.word != DubinsWord::kLsl && w.word != DubinsWord::kRsr && w.word != DubinsWord::kLsr &&
      w.word != DubinsWord::kRsl) {
    return false;
  }
  if (!(extra > 0.0 && extra < kTwoPi) || w.p <= 0.0) return false;
  // Start from the inverted series of theta - sin(theta) = y (theta = c + c^3 / 60 + c^5 / 1400
  // + c^7 / 25200 + ..., c = (6 y)^(1/3), all terms positive, so the start lies left of the
  // root; h is convex, so Newton's first step lands right of it and the rest stay there). The
  // step aims half a tolerance above the target: aiming at the target itself ends 1 ulp below it
  // in ~8 % of the pairs, which would give the detour up for the slower 1D search.
  const double tolerance = kSearchTolerance * std::max(1.0, extra);
  const double c = std::cbrt(1.5 * extra), c2 = c * c;
  double theta = std::min(kPi, c * (1.0 + c2 * (1.0 / 60.0 + c2 * (1.0 / 1400.0 + c2 / 25200.0))));
  // The detour's chord is 4 sin(theta) = 4 theta - gain at the solution, and theta lies right of
  // the start (by the series; on a dense grid of extra in (0, 2 pi) the start exceeds the root
  // by rounding only, < 3e-15): a straight shorter than 4 theta_start - extra (less the
  // tolerance) cannot hold the detour, so the solve below would end with the chord test failing.
  if (4.0 * theta - extra - tolerance - 1e-9 > w.p) return false;
  double sinTheta = 0.0, cosTheta = 1.0;
  bool current = false;  // sinTheta and cosTheta are those of theta
  for (int it = 0; it < kSearchMaxIterations; ++it) {
    fastSinCos(theta, sinTheta, cosTheta);
    current = true;
    const double h = 4.0 * (theta - sinTheta) - extra;
    if (h >= 0.0 && h <= tolerance) break;
    const double slope = 4.0 * (1.0 - cosTheta);
    if (!(slope > 0.0)) return false;
    const double next = theta - (h - 0.5 * tolerance) / slope;
    if (!(next > 0.0 && next <= kPi) || next == theta) break;
    theta = next;
    current = false;
  }
  if (!current) fastSinCos(theta, sinTheta, cosTheta);
  const double gain = 4.0 * (theta - sinTheta);
  if (!(gain >= extra) || gain > extra + kSearchTolerance * std::max(1.0, extra) + 1e-12) return false;
  const double chord = 4.0 * sinTheta;
  if (chord > w.p) return false;
  constexpr int side = 1;  // the detour's first arc turns left
  plan.pieceCount = 0;
  plan.pieces[plan.pieceCount++] = {static_cast<std::int8_t>(dubinsLetter(w.word, 0)), false, w.t, 1.0};
  if (!climb) plan.pieces[plan.pieceCount++] = {0, false, w.p - chord, 1.0};
  plan.pieces[plan.pieceCount++] = {static_cast<std::int8_t>(side), false, theta, 1.0};
  plan.pieces[plan.pieceCount++] = {static_cast<std::int8_t>(-side), false, 2.0 * theta, 1.0};
  plan.pieces[plan.pieceCount++] = {static_cast<std::int8_t>(side), false, theta, 1.0};
  if (climb) plan.pieces[plan.pieceCount++] = {0, false, w.p - chord, 1.0};
  plan.pieces[plan.pieceCount++] = {static_cast<std::int8_t>(dubinsLetter(w.word, 2)), false, w.q, 1.0};
  return true;
}

// Reverses a horizontal plan: the same curve flown backwards (order reversed, turns mirrored).
void reversePieces(DubinsAirplanePlan& plan) {
  std::reverse(plan.pieces, plan.pieces + plan.pieceCount);
  for (int i = 0; i < plan.pieceCount; ++i) {
    plan.pieces[i].turn = static_cast<std::int8_t>(-plan.pieces[i].turn);
  }
}

}  // namespace

bool planOptimalMedium(const UnitPose& a, const UnitPose& b, const WordSolution& shortest, double needed,
                       double extra, bool climb, DubinsAirplanePlan& plan) {
  if (bumpInStraight(shortest, extra, climb, plan)) return true;
  if (climb) return stretchAtStart(a, b, shortest, needed, plan);
  // A descent stretches at the end: solve the reversed problem, then fly it backwards.
  const UnitPose ra = makeUnitPose(b.x, b.y, b.heading + kPi);
  const UnitPose rb = makeUnitPose(a.x, a.y, a.heading + kPi);
  const WordSolution reversed{reversedWord(shortest.word), shortest.q, shortest.p, shortest.t, true};
  if (!stretchAtStart(ra, rb, reversed, needed, plan)) return false;
  reversePieces(plan);
  return true;
}

}  // namespace stp::detail
