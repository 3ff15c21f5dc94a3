#include "stp/sim/WindAwareLimits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace stp {
namespace {

constexpr double kDeg = kPi / 180.0;

WindEnvelope envelope(double wind, const AircraftParameters& aircraft = {}) { return {aircraft, wind, 0.0}; }

/// Horizontal ground speed along the unit track direction (tx, ty) of an aircraft whose horizontal
/// air speed is vh, in the horizontal wind (wx, wy): the positive root of |u t - w| = vh.
double groundSpeed(double tx, double ty, double vh, double wx, double wy) {
  const double along = wx * tx + wy * ty;
  return along + std::sqrt(along * along - (wx * wx + wy * wy) + vh * vh);
}

/// Air-relative heading [rad] that flies the ground track direction chi in that wind.
double airHeading(double chi, double vh, double wx, double wy) {
  const double tx = std::cos(chi);
  const double ty = std::sin(chi);
  const double u = groundSpeed(tx, ty, vh, wx, wy);
  return std::atan2(u * ty - wy, u * tx - wx);
}

/// Climb rate [m/s] that flies the ground gradient `gradient` (dz per horizontal metre) along the
/// track direction chi: the root of h = u(sqrt(V^2 - h^2)) * gradient, by bisection.
double requiredClimbRate(double chi, double airspeed, double gradient, double wx, double wy) {
  double lo = 0.0;
  double hi = airspeed * (1.0 - 1e-12);
  for (int i = 0; i < 200; ++i) {
    const double h = 0.5 * (lo + hi);
    const double vh = std::sqrt(airspeed * airspeed - h * h);
    const double need = groundSpeed(std::cos(chi), std::sin(chi), vh, wx, wy) * gradient;
    (need > h ? lo : hi) = h;
  }
  return 0.5 * (lo + hi);
}

/// Largest bank [rad] over the ground circle of radius R flown at horizontal air speed vh in the
/// wind (wx, wy), from the heading rate the air heading needs: psi' = (d psi / d chi) chi',
/// chi' = u / R, by central differences along the circle, and bank = atan(V psi' / g).
double largestBankOnCircle(double radius, double airspeed, double vh, double wx, double wy) {
  constexpr int kSteps = 3600;
  constexpr double kH = 1e-6;
  double worst = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const double chi = kTwoPi * i / kSteps;
    const double dPsi = normalizeHeading(airHeading(chi + kH, vh, wx, wy) - airHeading(chi - kH, vh, wx, wy));
    const double u = groundSpeed(std::cos(chi), std::sin(chi), vh, wx, wy);
    const double psiRate = dPsi / (2.0 * kH) * u / radius;
    worst = std::max(worst, std::atan(airspeed * psiRate / kGravity));
  }
  return worst;
}

TEST(WindAwareLimits, ClosedFormsForTheSurveyAircraftIn8MetresPerSecond) {
  const WindAwareLimits l = deriveWindAwareLimits(envelope(8.0));
  const double tanBank = std::tan(35.0 * kDeg);
  EXPECT_NEAR(l.limits.turnRadius, 23.0 * 23.0 / (kGravity * tanBank), 1e-12);
  // The still-air radius scaled by ((V + W) / V)^2.
  EXPECT_NEAR(l.limits.turnRadius / (15.0 * 15.0 / (kGravity * tanBank)), (23.0 / 15.0) * (23.0 / 15.0),
              1e-12);
  const double expected = std::atan(15.0 * std::sin(8.6 * kDeg) / (15.0 * std::cos(8.6 * kDeg) + 8.0));
  EXPECT_NEAR(l.limits.maxClimbAngle, expected, 1e-15);
  EXPECT_NEAR(l.limits.maxDescentAngle, expected, 1e-15);
  EXPECT_EQ(l.loiterRadius, l.limits.turnRadius);
  EXPECT_EQ(l.maxGroundSpeed(), 23.0);
  EXPECT_EQ(l.envelope.maxWindSpeed, 8.0);
  EXPECT_EQ(l.envelope.aircraft.airspeed, 15.0);
}

TEST(WindAwareLimits, WithoutWindTheyAreTheAircraftsStillAirLimits) {
  AircraftParameters a;
  a.airspeed = 22.0;
  a.maxBank = 40.0 * kDeg;
  a.maxClimbAngle = 10.0 * kDeg;
  a.maxDescentAngle = 6.0 * kDeg;
  const WindAwareLimits l = deriveWindAwareLimits(envelope(0.0, a));
  EXPECT_DOUBLE_EQ(l.limits.turnRadius, 22.0 * 22.0 / (kGravity * std::tan(40.0 * kDeg)));
  EXPECT_EQ(l.limits.maxClimbAngle, a.maxClimbAngle);
  EXPECT_EQ(l.limits.maxDescentAngle, a.maxDescentAngle);
  EXPECT_EQ(l.loiterRadius, l.limits.turnRadius);
  // Unequal angles each keep their own limit under wind too.
  const WindAwareLimits windy = deriveWindAwareLimits(envelope(5.0, a));
  EXPECT_GT(windy.limits.maxClimbAngle, windy.limits.maxDescentAngle);
}

TEST(WindAwareLimits, TighterInEveryLimitAsTheWindBoundGrows) {
  double radius = 0.0;
  double climb = kPi;
  double descent = kPi;
  for (double w = 0.0; w < 14.8; w += 0.25) {
    const WindAwareLimits l = deriveWindAwareLimits(envelope(w));
    EXPECT_GT(l.limits.turnRadius, radius) << "W = " << w;
    EXPECT_LT(l.limits.maxClimbAngle, climb) << "W = " << w;
    EXPECT_LT(l.limits.maxDescentAngle, descent) << "W = " << w;
    EXPECT_GE(l.loiterRadius, l.limits.turnRadius);
    radius = l.limits.turnRadius;
    climb = l.limits.maxClimbAngle;
    descent = l.limits.maxDescentAngle;
  }
}

// The bound against the kinematics themselves: for each wind direction, the bank the air heading
// needs along the whole derived circle (numerically, without the closed form) stays within the
// limit, and reaches it where the wind is a tailwind.
TEST(WindAwareLimits, TheTightestTurnNeedsAtMostTheBankLimitInEveryWindDirection) {
  const AircraftParameters a;
  for (const double w : {0.0, 4.0, 8.0, 13.0}) {
    const WindAwareLimits l = deriveWindAwareLimits(envelope(w, a));
    double worst = 0.0;
    for (int k = 0; k < 12; ++k) {
      const double from = kTwoPi * k / 12.0;
      const double bank = largestBankOnCircle(l.limits.turnRadius, a.airspeed, a.airspeed, w * std::cos(from),
                                              w * std::sin(from));
      EXPECT_LE(bank, a.maxBank + 1e-6) << "W = " << w << " from " << from;
      worst = std::max(worst, bank);
    }
    EXPECT_NEAR(worst, a.maxBank, 1e-4) << "the bound is tight in a tailwind, W = " << w;
  }
}

TEST(WindAwareLimits, TheSteepestClimbNeedsAtMostTheClimbRateAndItsTurnsAtMostTheBank) {
  const AircraftParameters a;
  for (const double w : {0.0, 4.0, 8.0, 13.0}) {
    const WindAwareLimits l = deriveWindAwareLimits(envelope(w, a));
    const double gradient = std::tan(l.limits.maxClimbAngle);
    double worstRate = 0.0;
    for (int k = 0; k < 72; ++k) {
      const double from = kTwoPi * k / 72.0;
      const double wx = w * std::cos(from);
      const double wy = w * std::sin(from);
      for (int j = 0; j < 36; ++j) {
        const double chi = kTwoPi * j / 36.0;
        const double rate = requiredClimbRate(chi, a.airspeed, gradient, wx, wy);
        EXPECT_LE(rate, a.maxClimbRate(a.airspeed) * (1.0 + 1e-9)) << "W = " << w;
        worstRate = std::max(worstRate, rate);
      }
      if (k % 6 == 0) {
        // A climbing turn at the steepest gradient: a slower horizontal air speed.
        const double vh = std::sqrt(a.airspeed * a.airspeed - std::pow(a.maxClimbRate(a.airspeed), 2.0));
        EXPECT_LE(largestBankOnCircle(l.limits.turnRadius, a.airspeed, vh, wx, wy), a.maxBank + 1e-6);
      }
    }
    EXPECT_NEAR(worstRate, a.maxClimbRate(a.airspeed), 1e-6) << "tight in a tailwind, W = " << w;
  }
}

TEST(WindAwareLimits, AControlReserveLeavesThatShareOfTheBankAndClimbRateUnused) {
  WindEnvelope e = envelope(8.0);
  e.controlReserve = 0.25;
  const WindAwareLimits reserved = deriveWindAwareLimits(e);
  const AircraftParameters a;
  // R = (V + W)^2 / (g 0.75 tan(35 deg)): 4/3 of the kinematic radius.
  EXPECT_NEAR(reserved.limits.turnRadius, 23.0 * 23.0 / (kGravity * 0.75 * std::tan(35.0 * kDeg)), 1e-9);
  EXPECT_NEAR(reserved.limits.turnRadius / deriveWindAwareLimits(envelope(8.0)).limits.turnRadius, 4.0 / 3.0,
              1e-12);
  EXPECT_EQ(reserved.loiterRadius, reserved.limits.turnRadius);
  // In the worst wind (a tailwind), the tightest circle needs tan(bank) = 0.75 tan(35 deg)
  // from the real aircraft: a quarter of it is left.
  const double bank = largestBankOnCircle(reserved.limits.turnRadius, a.airspeed, a.airspeed, 8.0, 0.0);
  EXPECT_NEAR(std::tan(bank), 0.75 * std::tan(a.maxBank), 1e-4);
  // The steepest ground gradient flown in a tailwind needs 0.75 of the climb rate.
  const double gradient = std::tan(reserved.limits.maxClimbAngle);
  EXPECT_NEAR(requiredClimbRate(0.0, a.airspeed, gradient, 8.0, 0.0), 0.75 * a.maxClimbRate(a.airspeed),
              1e-9);
  // The planned aircraft is the real one at r = 0, bit for bit.
  const AircraftParameters same = envelope(8.0).plannedAircraft();
  EXPECT_EQ(same.maxBank, a.maxBank);
  EXPECT_EQ(same.maxClimbAngle, a.maxClimbAngle);
  for (const double r : {-0.1, 1.0, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    e.controlReserve = r;
    EXPECT_THROW((void)deriveWindAwareLimits(e), InvalidArgumentError) << "r = " << r;
  }
}

TEST(WindAwareLimits, RefusesWindAtOrAboveTheAirspeedAndBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double w : {15.0, 20.0, -0.1, nan, inf}) {
    EXPECT_THROW((void)deriveWindAwareLimits(envelope(w)), InvalidArgumentError) << "W = " << w;
  }
  // Below V but not below V cos(8.6 deg) = 14.83 m/s: no ground speed into it in a steep climb.
  try {
    (void)deriveWindAwareLimits(envelope(14.9));
    ADD_FAILURE() << "14.9 m/s accepted";
  } catch (const InvalidArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("steepest climb or descent"), std::string::npos) << e.what();
  }
  try {
    (void)deriveWindAwareLimits(envelope(15.0));
    ADD_FAILURE() << "15 m/s accepted";
  } catch (const InvalidArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("below the airspeed"), std::string::npos) << e.what();
  }
  for (const double bank : {0.0, kPi / 2.0, -0.1, 2.0, nan}) {
    AircraftParameters a;
    a.maxBank = bank;
    EXPECT_THROW((void)deriveWindAwareLimits(envelope(4.0, a)), InvalidArgumentError) << "bank " << bank;
  }
  for (const double v : {0.0, -15.0, nan, inf}) {
    AircraftParameters a;
    a.airspeed = v;
    EXPECT_THROW((void)deriveWindAwareLimits(envelope(0.0, a)), InvalidArgumentError) << "V = " << v;
  }
}

}  // namespace
}  // namespace stp
