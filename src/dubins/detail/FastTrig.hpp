#pragma once

// Double-precision sine/cosine and atan2 for the Dubins kernels, about twice as fast as libm's
// (table-driven, short polynomials, no FMA needed) and accurate to a few ulp: measured against
// long double references in tests/dubins/FastTrigTest.cpp (max 2.3 ulp for sin/cos on
// |x| <= 1e4, 1.9 ulp for atan2). Special values (zeros, inf,
// NaN, |x| > 1e5 for sin/cos) are handed to std::, so the IEEE conventions of atan2 (signed zeros,
// +-pi) are those of the C library.
//
// The tables are sin(j pi / 64), j = 0..32, and atan(k / 32) as a double plus the rounding error,
// k = 0..32, both computed in 200-bit arithmetic (mpmath) and rounded to nearest; the polynomials
// are the Taylor series (coefficients 1/n! and 1/(2n+1)), truncated where the remainder falls
// below 1e-18 on the reduced interval.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace stp::detail {

inline constexpr double kSinTable[33] = {
    0.0,
    0.049067674327418015,
    0.0980171403295606,
    0.14673047445536175,
    0.19509032201612828,
    0.2429801799032639,
    0.2902846772544624,
    0.33688985339222005,
    0.3826834323650898,
    0.4275550934302821,
    0.47139673682599764,
    0.5141027441932218,
    0.5555702330196022,
    0.5956993044924334,
    0.6343932841636455,
    0.6715589548470184,
    0.7071067811865476,
    0.7409511253549591,
    0.773010453362737,
    0.8032075314806449,
    0.8314696123025452,
    0.8577286100002721,
    0.881921264348355,
    0.9039892931234433,
    0.9238795325112867,
    0.9415440651830208,
    0.9569403357322088,
    0.970031253194544,
    0.9807852804032304,
    0.989176509964781,
    0.9951847266721969,
    0.9987954562051724,
    1.0,
};

struct FastTrigHiLo {
  double hi, lo;
};

inline constexpr FastTrigHiLo kAtanTable[33] = {
    {0.0, 0.0},
    {0.031239833430268277, -1.188442711587748e-18},
    {0.06241880999595735, -1.5490756308295046e-18},
    {0.09347678115858947, -6.2844725995420954e-18},
    {0.12435499454676144, -3.1253241424539383e-18},
    {0.15499674192394097, 9.585415594114324e-18},
    {0.18534794999569476, 4.180692268843079e-18},
    {0.21535769969773805, 4.738160130078733e-19},
    {0.24497866312686414, 1.0698755618734451e-17},
    {0.2741674511196588, 8.261353575163773e-18},
    {0.3028848683749714, -1.1010827903001369e-17},
    {0.3310960767041321, -7.952610375793799e-18},
    {0.35877067027057225, -2.4623815582638635e-17},
    {0.38588266939807375, 2.378822732491941e-17},
    {0.4124104415973873, -1.587652227770689e-17},
    {0.43833655985795783, -2.494277030626541e-17},
    {0.4636476090008061, 2.2698777452961687e-17},
    {0.48833395105640554, -1.1373236189329585e-17},
    {0.5123894603107377, -2.5462781472855804e-17},
    {0.5358112379604637, -4.0637956834825575e-18},
    {0.5585993153435624, -5.4556305485916264e-18},
    {0.5807563535676704, -1.441464378193067e-17},
    {0.6022873461349642, 2.950430737228402e-17},
    {0.6231993299340659, 2.672403885140095e-17},
    {0.6435011087932844, 1.5834785051444286e-17},
    {0.6632029927060933, -3.076054864429649e-17},
    {0.6823165548747481, 6.943223671560008e-18},
    {0.7008544078844502, -1.987626234335816e-17},
    {0.7188299996216245, -2.1478388444456983e-17},
    {0.7362574289814281, 3.473937648299457e-17},
    {0.7531512809621944, -2.4256934659182068e-17},
    {0.7695264804056583, -3.704991905602721e-17},
    {0.7853981633974483, 3.061616997868383e-17},
};

/// sin(k pi / 64) for k = 0..127, the whole circle, from the quarter table by the symmetries
/// sin(pi - x) = sin(x) and sin(pi + x) = -sin(x), which hold exactly for the rounded values:
/// the sine and cosine of any k are table[k] and table[k + 32], with no quadrant logic (whose
/// selects compile to branches that a random angle mispredicts half the time).
inline constexpr std::array<double, 128> kSinCircle = [] {
  std::array<double, 128> t{};
  for (int k = 0; k < 128; ++k) {
    const int inHalf = k % 64;
    const double v = kSinTable[inHalf <= 32 ? inHalf : 64 - inHalf];
    t[static_cast<std::size_t>(k)] = k < 64 ? v : -v;
  }
  return t;
}();

/// sin(x) and cos(x) [x in rad]. Reduction by pi/64 (Cody-Waite, pi/64 split in three parts so
/// that k * part is exact for |k| < 2^20), a table value at k pi/64 and Taylor polynomials on
/// |r| <= pi/128: sin r to r^7, 1 - cos r to r^6 (remainders below 1e-18). Branch-free apart
/// from the range check.
[[gnu::always_inline]] inline void fastSinCos(double x, double& sinOut, double& cosOut) {
  constexpr double kLimit = 1.0e5;
  if (!(std::fabs(x) <= kLimit)) {
    sinOut = std::sin(x);
    cosOut = std::cos(x);
    return;
  }
  // pi/2 = kP1 + kP2 + kP3 to 2^-122 (the first two with 33 significant bits), divided by 32.
  constexpr double kP1 = 0x1.921fb544p+0 / 32.0, kP2 = 0x1.0b4611a6p-34 / 32.0,
                   kP3 = 0x1.3198a2e037073p-69 / 32.0;
  constexpr double kSixtyFourOverPi = 0x1.45f306dc9c883p+4;
  constexpr double kRoundShift = 0x1.8p52;  // adding and subtracting it rounds to an integer
  const double kf = (x * kSixtyFourOverPi + kRoundShift) - kRoundShift;
  const double r = ((x - kf * kP1) - kf * kP2) - kf * kP3;
  const double r2 = r * r;
  const double sinR = r + r * r2 * (-1.0 / 6.0 + r2 * (1.0 / 120.0 + r2 * (-1.0 / 5040.0)));
  const double oneMinusCosR = r2 * (0.5 + r2 * (-1.0 / 24.0 + r2 * (1.0 / 720.0)));
  // Angle = k pi/64 + r; k mod 128 in two's complement also for negative k.
  const std::int64_t k = static_cast<std::int64_t>(kf);
  const double sk = kSinCircle[static_cast<std::size_t>(k & 127)];
  const double ck = kSinCircle[static_cast<std::size_t>((k + 32) & 127)];
  sinOut = sk + (ck * sinR - sk * oneMinusCosR);
  cosOut = ck - (sk * sinR + ck * oneMinusCosR);
}

/// atan2(y, x) [rad] in [-pi, pi]. Octant folding to r = min / max in [0, 1], then
/// atan(r) = atan(c) + atan((r - c) / (1 + r c)) with c = k / 32 the nearest table point, and the
/// Taylor series of atan to u^9 on |u| <= 1/64 (remainder below 1e-19).
[[gnu::always_inline]] inline double fastAtan2(double y, double x) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  // Branch-free (which argument is larger, and the signs, are unpredictable): min and max compile
  // to minsd/maxsd, and the unfolding constants come from a table.
  const double num = ay < ax ? ay : ax, den = ax < ay ? ay : ax;
  // Zeros, infinities and NaN (a NaN x makes den NaN) go to the library.
  if (!(den > 0.0 && den <= 1.7976931348623157e308 && ay == ay)) return std::atan2(y, x);
  const double r = num / den;
  const int k = static_cast<int>(r * 32.0 + 0.5);
  const double c = k * (1.0 / 32.0);
  const double u = (r - c) / (1.0 + r * c);
  const double u2 = u * u;
  const double tail = u2 * (-1.0 / 3.0 + u2 * (1.0 / 5.0 + u2 * (-1.0 / 7.0 + u2 * (1.0 / 9.0))));
  const FastTrigHiLo t = kAtanTable[k];
  const double small = t.lo + (u + u * tail);
  // Unfold: base + sign * atan(r), base in {0, pi/2, pi} carried as a double plus its error;
  // indexed by how r was folded: bit 1 |y| > |x| (swapped), bit 0 x negative.
  constexpr double kPio2 = 1.5707963267948966, kPio2Lo = 6.123233995736766e-17;
  constexpr double kPiHi = 3.141592653589793, kPiLo = 1.2246467991473532e-16;
  static constexpr FastTrigHiLo kBase[4] = {{0.0, 0.0}, {kPiHi, kPiLo}, {kPio2, kPio2Lo}, {kPio2, kPio2Lo}};
  static constexpr double kSign[4] = {1.0, -1.0, -1.0, 1.0};
  const int fold = 2 * (ay > ax) + static_cast<int>(std::signbit(x));
  const FastTrigHiLo base = kBase[fold];
  const double sign = kSign[fold];
  return std::copysign((base.hi + sign * t.hi) + (base.lo + sign * small), y);
}

}  // namespace stp::detail
