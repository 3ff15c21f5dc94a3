// The guidance law on its own: closed forms of the commands for given states and references.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "stp/sim/PathGuidance.hpp"

namespace stp {
namespace {

constexpr double kDeg = kPi / 180.0;

// A reference at the origin heading `heading`, with curvature `kappa` (blended = segment's) and
// flight-path angle `gamma`; the vehicle offset `crossTrack` across it and `altitudeError` above.
TrackingUpdate reference(double heading, double kappa = 0.0, double gamma = 0.0, double crossTrack = 0.0,
                         double altitudeError = 0.0) {
  TrackingUpdate u;
  u.reference.heading = heading;
  u.reference.tangent = {std::cos(gamma) * std::cos(heading), std::cos(gamma) * std::sin(heading),
                         std::sin(gamma)};
  u.reference.velocity = {15.0 * u.reference.tangent[0], 15.0 * u.reference.tangent[1],
                          15.0 * u.reference.tangent[2]};
  u.reference.curvature = kappa;
  u.reference.segmentCurvature = kappa;
  u.reference.flightPathAngle = gamma;
  u.crossTrackError = crossTrack;
  u.altitudeError = altitudeError;
  return u;
}

AircraftState flying(double heading, double airspeed = 15.0, double climbRate = 0.0) {
  AircraftState s;
  s.heading = heading;
  s.airspeed = airspeed;
  s.climbRate = climbRate;
  return s;
}

const Eigen::Vector3d kStill = Eigen::Vector3d::Zero();

TEST(PathGuidance, OnAStraightInStillAirFliesLevelWingsAtCruise) {
  const PathGuidance guidance{AircraftParameters{}};
  const GuidanceOutput out = guidance.compute(flying(0.3), reference(0.3), kStill);
  EXPECT_NEAR(out.command.bank, 0.0, 1e-12);
  EXPECT_NEAR(out.command.climbRate, 0.0, 1e-12);
  EXPECT_EQ(out.command.airspeed, 15.0);
  EXPECT_NEAR(out.groundSpeed, 15.0, 1e-12);
  EXPECT_FALSE(out.bankSaturated);
}

TEST(PathGuidance, OnACircleTheFeedForwardIsTheCoordinatedTurnBank) {
  // tan(bank) = V^2 kappa / g in still air, both directions.
  const PathGuidance guidance{AircraftParameters{}};
  for (double kappa : {1.0 / 66.67, -1.0 / 66.67, 1.0 / 150.0}) {
    const GuidanceOutput out = guidance.compute(flying(1.0), reference(1.0, kappa), kStill);
    EXPECT_NEAR(out.command.bank, std::atan(15.0 * 15.0 * kappa / kGravity), 1e-12) << kappa;
  }
}

TEST(PathGuidance, InWindTheFeedForwardUsesTheGroundSpeedAndTheCrab) {
  // Tailwind on a circle: the course turns at kappa (V + W), the heading with it:
  // tan(bank) = (V + W)^2 kappa / g, the wind-aware limits' relation.
  const PathGuidance guidance{AircraftParameters{}};
  const double kappa = 1.0 / 120.0;
  const Eigen::Vector3d tail(8.0, 0.0, 0.0);
  const GuidanceOutput tailOut = guidance.compute(flying(0.0), reference(0.0, kappa), tail);
  EXPECT_NEAR(tailOut.groundSpeed, 23.0, 1e-12);
  EXPECT_NEAR(tailOut.command.bank, std::atan(23.0 * 23.0 * kappa / kGravity), 1e-12);
  // Crosswind from the right (towards +y) on a path heading +x: the heading that holds the track
  // crabs into it, sin(eta) = -W / V; tan(bank) = v_g^2 kappa / (g cos eta), v_g = V cos eta.
  const double w = 6.0;
  const double eta = -std::asin(w / 15.0);
  const GuidanceOutput crossOut =
      guidance.compute(flying(eta), reference(0.0, kappa), Eigen::Vector3d(0.0, w, 0.0));
  EXPECT_NEAR(crossOut.course, 0.0, 1e-12);
  const double vg = 15.0 * std::cos(eta);
  EXPECT_NEAR(crossOut.command.bank, std::atan(vg * vg * kappa / (kGravity * std::cos(eta))), 1e-12);
  // And on a straight the crabbed aircraft keeps its wings level: no correction is needed.
  const GuidanceOutput straight = guidance.compute(flying(eta), reference(0.0), Eigen::Vector3d(0.0, w, 0.0));
  EXPECT_NEAR(straight.command.bank, 0.0, 1e-12);
}

TEST(PathGuidance, AnOffsetTurnsTowardsThePathSymmetrically) {
  const PathGuidance guidance{AircraftParameters{}};
  for (double e : {2.0, 20.0, 50.0}) {
    const GuidanceOutput left = guidance.compute(flying(0.0), reference(0.0, 0.0, 0.0, e), kStill);
    const GuidanceOutput right = guidance.compute(flying(0.0), reference(0.0, 0.0, 0.0, -e), kStill);
    EXPECT_LT(left.command.bank, 0.0) << e;  // left of the path: turn right
    EXPECT_NEAR(right.command.bank, -left.command.bank, 1e-12) << e;
    EXPECT_LT(left.bearing, 0.0);
    EXPECT_GT(left.bearing, -kPi / 2.0);
  }
  // The bearing's look-ahead angle: theta = pi/2 (1 - (1 - e/e_b)^2), and perpendicular beyond e_b.
  const GuidanceOutput near = guidance.compute(flying(0.0), reference(0.0, 0.0, 0.0, 10.0), kStill);
  const double eb = 0.8 * 7.0 * 15.0;
  EXPECT_NEAR(near.trackErrorBound, eb, 1e-12);
  const double r = 1.0 - 10.0 / eb;
  EXPECT_NEAR(near.bearing, -0.5 * kPi * (1.0 - r * r), 1e-12);
  const GuidanceOutput far = guidance.compute(flying(0.0), reference(0.0, 0.0, 0.0, 2.0 * eb), kStill);
  EXPECT_NEAR(far.bearing, -kPi / 2.0, 1e-12);
}

TEST(PathGuidance, OffTheCircleTheFeedForwardFollowsTheReferencePointsSpeed) {
  // e metres inside a left turn of radius R the reference point moves at v R / (R - e): the
  // feed-forward course rate is kappa v / (1 - kappa e), added to the bearing term k sin(-theta).
  const PathGuidance guidance{AircraftParameters{}};
  const double kappa = 1.0 / 80.0;
  const double k = 4.0 * kPi * 0.8 / 7.0;
  const double eb = 0.8 * 7.0 * 15.0;
  for (double e : {5.0, -5.0, 30.0, -60.0}) {
    const GuidanceOutput out = guidance.compute(flying(0.0), reference(0.0, kappa, 0.0, e), kStill);
    const double r = 1.0 - std::fabs(e) / eb;
    const double theta = std::copysign(0.5 * kPi * (1.0 - r * r), e);
    const double courseRate = k * std::sin(-theta) + kappa * 15.0 / (1.0 - kappa * e);
    EXPECT_NEAR(out.unsaturatedBank, std::atan(15.0 * courseRate / kGravity), 1e-12) << e;
  }
  // More than half the radius inside, the factor is held at 2.
  const double e = 60.0;
  const GuidanceOutput deep = guidance.compute(flying(0.0), reference(0.0, kappa, 0.0, e), kStill);
  const double r = 1.0 - e / eb;
  const double courseRate = k * std::sin(-0.5 * kPi * (1.0 - r * r)) + 2.0 * kappa * 15.0;
  EXPECT_NEAR(deep.unsaturatedBank, std::atan(15.0 * courseRate / kGravity), 1e-12);
}

TEST(PathGuidance, CourseErrorSetsTheBankThroughTheGain) {
  // On the path with a course error c: chi_dot = k sin(-c), k = 4 pi zeta / P; bank = atan(V chi_dot / g).
  PathGuidanceOptions options;
  options.period = 12.0;
  options.damping = 0.8;
  AircraftParameters aircraft;
  aircraft.maxBank = 60.0 * kDeg;
  const PathGuidance guidance(aircraft, options);
  const double k = 4.0 * kPi * 0.8 / 12.0;
  for (double c : {0.05, -0.2, 0.6}) {
    const GuidanceOutput out = guidance.compute(flying(c), reference(0.0), kStill);
    EXPECT_NEAR(out.command.bank, std::atan(15.0 * k * std::sin(-c) / kGravity), 1e-12) << c;
  }
}

TEST(PathGuidance, AMeasuredGroundVelocityCarriesTheGustsDrift) {
  // Wings level on the path, the air still as far as guidance knows, but a 2 m/s gust to the left
  // shows in the measured ground velocity: the course error -atan(2 / 15) is corrected at once.
  const PathGuidance guidance{AircraftParameters{}};
  const Eigen::Vector3d measured(15.0, 2.0, 0.0);
  const GuidanceOutput out = guidance.compute(flying(0.0), reference(0.0), kStill, measured);
  const double k = 4.0 * kPi * 0.8 / 7.0;
  const double vg = measured.head<2>().norm();
  const double courseRate = k * std::sin(-std::atan2(2.0, 15.0));
  const double cosCrab = 15.0 / vg;
  EXPECT_NEAR(out.groundSpeed, vg, 1e-12);
  EXPECT_NEAR(out.unsaturatedBank, std::atan(15.0 * courseRate * vg / (kGravity * 15.0 * cosCrab)), 1e-12);
  // A measurement no wind below the airspeed explains (almost at rest, or across the air
  // velocity) is not used: the steady estimate stands in, here wings level.
  for (const Eigen::Vector3d& implausible :
       {Eigen::Vector3d(0.5, 0.0, 0.0), Eigen::Vector3d(0.1, 14.0, 0.0)}) {
    const GuidanceOutput fallback = guidance.compute(flying(0.0), reference(0.0), kStill, implausible);
    EXPECT_NEAR(fallback.command.bank, 0.0, 1e-12);
    EXPECT_NEAR(fallback.groundSpeed, 15.0, 1e-12);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(guidance.compute(flying(0.0), reference(0.0), kStill, Eigen::Vector3d(nan, 0.0, 0.0)),
               InvalidArgumentError);
}

TEST(PathGuidance, FlyingAwayTurnsTheShortWayAtTheFullRate) {
  const PathGuidance guidance{AircraftParameters{}};
  const double k = 4.0 * kPi * 0.8 / 7.0;
  const double fullRateBank = std::atan(15.0 * k / kGravity);
  // Heading 120 deg off a path along +x: turn right (back towards 0) at the full rate.
  const GuidanceOutput a = guidance.compute(flying(120.0 * kDeg), reference(0.0), kStill);
  EXPECT_NEAR(a.unsaturatedBank, -fullRateBank, 1e-12);
  const GuidanceOutput b = guidance.compute(flying(-120.0 * kDeg), reference(0.0), kStill);
  EXPECT_NEAR(b.unsaturatedBank, fullRateBank, 1e-12);
}

TEST(PathGuidance, BankIsSaturatedAtTheLimitAndSaysSo) {
  AircraftParameters aircraft;
  aircraft.maxBank = 20.0 * kDeg;
  const PathGuidance guidance(aircraft);
  const double kappa = 1.0 / 40.0;  // needs atan(225 / 40 / g) = 29.8 deg
  const GuidanceOutput out = guidance.compute(flying(0.0), reference(0.0, -kappa), kStill);
  EXPECT_TRUE(out.bankSaturated);
  EXPECT_DOUBLE_EQ(out.command.bank, -20.0 * kDeg);
  EXPECT_NEAR(out.unsaturatedBank, -std::atan(225.0 * kappa / kGravity), 1e-12);
}

TEST(PathGuidance, VerticalLoopIsFeedForwardPlusAltitudeGain) {
  const PathGuidance guidance{AircraftParameters{}};
  const double gamma = 4.0 * kDeg;
  // On a climbing straight: the path climbs tan(gamma) per metre at the ground speed.
  const GuidanceOutput on = guidance.compute(flying(0.0), reference(0.0, 0.0, gamma), kStill);
  EXPECT_NEAR(on.command.climbRate, std::tan(gamma) * 15.0, 1e-12);
  // 3 m above it: minus k_h * 3; in a 4 m/s headwind the ground speed is 11 m/s.
  const GuidanceOutput above =
      guidance.compute(flying(0.0), reference(0.0, 0.0, gamma, 0.0, 3.0), Eigen::Vector3d(-4.0, 0.0, 0.0));
  EXPECT_NEAR(above.command.climbRate, std::tan(gamma) * 11.0 - 0.5 * 3.0, 1e-12);
  // A steady updraft is flown out: the air-relative command is lower by it.
  const GuidanceOutput up = guidance.compute(flying(0.0), reference(0.0), Eigen::Vector3d(0.0, 0.0, 0.5));
  EXPECT_NEAR(up.command.climbRate, -0.5, 1e-12);
}

TEST(PathGuidance, ClimbRateIsSaturatedAtTheAircraftsRates) {
  const AircraftParameters aircraft;
  const PathGuidance guidance(aircraft);
  const GuidanceOutput low = guidance.compute(flying(0.0), reference(0.0, 0.0, 0.0, 0.0, -40.0), kStill);
  EXPECT_TRUE(low.climbSaturated);
  EXPECT_NEAR(low.unsaturatedClimb, 20.0, 1e-12);
  EXPECT_DOUBLE_EQ(low.command.climbRate, aircraft.maxClimbRate(15.0));
  const GuidanceOutput high =
      guidance.compute(flying(0.0, 13.0), reference(0.0, 0.0, 0.0, 0.0, 40.0), kStill);
  EXPECT_TRUE(high.climbSaturated);
  EXPECT_DOUBLE_EQ(high.command.climbRate, -aircraft.maxSinkRate(13.0));  // at the current airspeed
}

TEST(PathGuidance, RefusesWindAtOrAboveTheAirspeedAndBadInput) {
  const PathGuidance guidance{AircraftParameters{}};
  EXPECT_THROW(guidance.compute(flying(0.0), reference(0.0), Eigen::Vector3d(15.0, 0.0, 0.0)),
               InvalidArgumentError);
  EXPECT_THROW(guidance.compute(flying(0.0), reference(0.0), Eigen::Vector3d(0.0, -20.0, 0.0)),
               InvalidArgumentError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(guidance.compute(flying(0.0), reference(0.0), Eigen::Vector3d(nan, 0.0, 0.0)),
               InvalidArgumentError);
  EXPECT_THROW(guidance.compute(flying(nan), reference(0.0), kStill), InvalidArgumentError);
  EXPECT_THROW(guidance.compute(flying(0.0), reference(0.0, nan), kStill), InvalidArgumentError);
  EXPECT_THROW(guidance.compute(flying(0.0, 0.0), reference(0.0), kStill), InvalidArgumentError);
  EXPECT_THROW(guidance.compute(flying(0.0, 5.0, 5.0), reference(0.0), kStill), InvalidArgumentError);
  PathGuidanceOptions bad;
  bad.period = 0.0;
  EXPECT_THROW(PathGuidance(AircraftParameters{}, bad), InvalidArgumentError);
  bad = PathGuidanceOptions{};
  bad.damping = -1.0;
  EXPECT_THROW(PathGuidance(AircraftParameters{}, bad), InvalidArgumentError);
  bad = PathGuidanceOptions{};
  bad.altitudeGain = nan;
  EXPECT_THROW(PathGuidance(AircraftParameters{}, bad), InvalidArgumentError);
  AircraftParameters aircraft;
  aircraft.maxBank = 0.0;
  EXPECT_THROW(PathGuidance{aircraft}, InvalidArgumentError);
}

}  // namespace
}  // namespace stp
