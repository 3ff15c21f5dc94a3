#include "stp/sim/FixedWingModel.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "stp/Heading.hpp"
#include "stp/sim/WindModel.hpp"
#include "support/ErrorChecks.hpp"
#include "support/Figures.hpp"

namespace stp {
namespace {

using test::expectErrorNaming;

constexpr double kDeg = kPi / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

AircraftState levelState(double heading, double airspeed = 15.0) {
  AircraftState s;
  s.position = {2600500.0, 1198300.0, 1800.0};  // LV95-sized coordinates, as in flights over real DEMs
  s.heading = heading;
  s.airspeed = airspeed;
  return s;
}

/// Flies `steps` steps of `dt` under a constant command and wind; returns every state, the first
/// being `start`.
std::vector<AircraftState> fly(const FixedWingModel& model, AircraftState start,
                               const AircraftCommand& command, const Eigen::Vector3d& wind, double dt,
                               int steps) {
  std::vector<AircraftState> states{start};
  states.reserve(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k < steps; ++k) states.push_back(model.step(states.back(), command, wind, dt));
  return states;
}

/// The algebraic least-squares circle (Kasa) through the horizontal positions: centre, radius.
std::pair<Eigen::Vector2d, double> fitCircle(const std::vector<AircraftState>& states,
                                             const Eigen::Vector2d& near) {
  // Relative to a nearby point, so that the squares of LV95 coordinates do not swamp the fit.
  Eigen::MatrixXd a(static_cast<Eigen::Index>(states.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(states.size()));
  for (std::size_t i = 0; i < states.size(); ++i) {
    const Eigen::Vector2d p = states[i].position.head<2>() - near;
    const auto row = static_cast<Eigen::Index>(i);
    a.row(row) << 2.0 * p.x(), 2.0 * p.y(), 1.0;
    b[row] = p.squaredNorm();
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  return {near + c.head<2>(), std::sqrt(c[2] + c.head<2>().squaredNorm())};
}

TEST(FixedWingModel, StraightFlightInConstantWindIsAirVelocityPlusWindOverTenKilometres) {
  const FixedWingModel model{AircraftParameters{}};
  AircraftState start = levelState(0.7);
  start.climbRate = 1.2;  // a steady climb, inside the 2.24 m/s limit at 15 m/s
  const AircraftCommand command{0.0, 15.0, 1.2};
  const Eigen::Vector3d wind(4.0, -3.0, 0.5);
  const double dt = 0.02;
  const int steps = 33500;  // 670 s, about 10 km at 15 m/s
  const std::vector<AircraftState> states = fly(model, start, command, wind, dt, steps);
  const Eigen::Vector3d ground = start.airVelocity() + wind;
  // Exact to rounding: each step adds the same increment; the bound allows one rounding of the
  // largest coordinate per addition.
  const double tolerance = steps * 2.0 * kEps * start.position.cwiseAbs().maxCoeff();
  for (int k = 0; k <= steps; k += 100) {
    const Eigen::Vector3d expected = start.position + ground * (k * dt);
    const AircraftState& s = states[static_cast<std::size_t>(k)];
    ASSERT_LE((s.position - expected).cwiseAbs().maxCoeff(), tolerance) << "at step " << k;
    ASSERT_EQ(s.heading, start.heading);
    ASSERT_EQ(s.airspeed, start.airspeed);
    ASSERT_EQ(s.bank, 0.0);
    ASSERT_EQ(s.climbRate, start.climbRate);
  }
  EXPECT_NEAR((states.back().position - start.position).head<2>().norm(), 670.0 * ground.head<2>().norm(),
              1e-4);
}

TEST(FixedWingModel, SteadyCoordinatedTurnInStillAirHasTheClosedFormRadiusAndPeriod) {
  const FixedWingModel model{AircraftParameters{}};
  for (const double bank : {25.0 * kDeg, -35.0 * kDeg, 10.0 * kDeg}) {
    AircraftState start = levelState(-2.0);
    start.bank = bank;  // held: the command equals the state
    const double v = start.airspeed;
    const double radius = v * v / (kGravity * std::tan(std::abs(bank)));
    const double period = kTwoPi * v / (kGravity * std::tan(std::abs(bank)));
    const double dt = 0.02;
    const int steps = static_cast<int>(1.5 * period / dt);
    const std::vector<AircraftState> states =
        fly(model, start, {bank, v, 0.0}, Eigen::Vector3d::Zero(), dt, steps);

    // Not a structured binding: C++17 lambdas cannot capture one.
    const std::pair<Eigen::Vector2d, double> circle = fitCircle(states, start.position.head<2>());
    const Eigen::Vector2d centre = circle.first;
    const double fitted = circle.second;
    EXPECT_NEAR(fitted, radius, 1e-6) << "bank " << bank;
    // A left turn (+ bank) circles a centre to the left of the initial heading.
    const double side = bank > 0.0 ? 1.0 : -1.0;
    const Eigen::Vector2d expectedCentre =
        start.position.head<2>() +
        side * radius * Eigen::Vector2d(-std::sin(start.heading), std::cos(start.heading));
    EXPECT_NEAR((centre - expectedCentre).norm(), 0.0, 1e-6);
    double worstRadial = 0.0;
    for (const AircraftState& s : states) {
      worstRadial = std::max(worstRadial, std::abs((s.position.head<2>() - centre).norm() - radius));
      ASSERT_GE(s.heading, -kPi);
      ASSERT_LT(s.heading, kPi);
    }
    EXPECT_LT(worstRadial, 1e-6);

    // The period from the samples: the time at which the angle about the centre has swept 2 pi,
    // interpolated between the two samples around it.
    auto angleAt = [&](std::size_t i) {
      const Eigen::Vector2d d = states[i].position.head<2>() - centre;
      return std::atan2(d.y(), d.x());
    };
    double swept = 0.0;
    double measured = 0.0;
    for (std::size_t i = 1; i < states.size(); ++i) {
      const double delta = side * normalizeHeading(angleAt(i) - angleAt(i - 1));
      if (swept + delta >= kTwoPi) {
        measured = (static_cast<double>(i - 1) + (kTwoPi - swept) / delta) * dt;
        break;
      }
      swept += delta;
    }
    EXPECT_NEAR(measured, period, 1e-6) << "bank " << bank;
  }
}

TEST(FixedWingModel, ConstantBankTurnInWindIsTheClosedFormTrochoid) {
  const FixedWingModel model{AircraftParameters{}};
  AircraftState start = levelState(0.3);
  start.bank = 30.0 * kDeg;
  start.climbRate = -1.5;  // a descending turn: the horizontal radius uses the horizontal airspeed
  const Eigen::Vector3d wind(6.0, -2.0, 0.4);
  const double omega = kGravity * std::tan(start.bank) / start.airspeed;
  const double horizontal = std::sqrt(start.airspeed * start.airspeed - start.climbRate * start.climbRate);
  const double radius = horizontal / omega;
  const double period = kTwoPi / omega;
  const int steps = static_cast<int>(std::round(period / 0.02));
  const double dt = period / steps;  // one full air-relative turn in a whole number of steps
  const std::vector<AircraftState> states =
      fly(model, start, {start.bank, start.airspeed, start.climbRate}, wind, dt, 3 * steps);

  double worst = 0.0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    const double psi = start.heading + omega * t;
    const Eigen::Vector3d expected =
        start.position +
        Eigen::Vector3d(radius * (std::sin(psi) - std::sin(start.heading)),
                        -radius * (std::cos(psi) - std::cos(start.heading)), start.climbRate * t) +
        wind * t;
    worst = std::max(worst, (states[k].position - expected).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6);
  // After each full air-relative turn the aircraft is back at its heading and has drifted by wind * period.
  for (int turn = 1; turn <= 3; ++turn) {
    const AircraftState& s = states[static_cast<std::size_t>(turn * steps)];
    const Eigen::Vector3d drift =
        s.position - start.position - Eigen::Vector3d(0.0, 0.0, start.climbRate) * (turn * period);
    EXPECT_NEAR((drift - wind * (turn * period)).norm(), 0.0, 1e-6) << "turn " << turn;
    EXPECT_NEAR(normalizeHeading(s.heading - start.heading), 0.0, 1e-9);
  }
  EXPECT_GT(wind.head<2>().norm() * period, 100.0);  // the drift measured is far above the tolerance
}

TEST(FixedWingModel, HugeCommandsSettleOnTheLimitsAndNeverExceedThem) {
  const AircraftParameters p;
  const FixedWingModel model{p};
  const double v = 15.0;
  struct Case {
    AircraftCommand command;
    std::function<double(const AircraftState&)> value;
    double limit;
    const char* name;
  };
  const std::vector<Case> cases{
      {{0.0, v, 1e3}, [](const AircraftState& s) { return s.climbRate; }, p.maxClimbRate(v), "climb"},
      {{0.0, v, -1e3}, [](const AircraftState& s) { return -s.climbRate; }, p.maxSinkRate(v), "descent"},
      {{10.0, v, 0.0}, [](const AircraftState& s) { return s.bank; }, p.maxBank, "left bank"},
      {{-10.0, v, 0.0}, [](const AircraftState& s) { return -s.bank; }, p.maxBank, "right bank"},
  };
  for (const Case& c : cases) {
    const std::vector<AircraftState> states =
        fly(model, levelState(1.0, v), c.command, Eigen::Vector3d::Zero(), 0.02,
            3000);  // 60 s: 60 climb and 120 roll time constants
    double highest = -std::numeric_limits<double>::infinity();
    for (const AircraftState& s : states) highest = std::max(highest, c.value(s));
    EXPECT_LE(highest, c.limit) << c.name;
    // Settled on the limit to rounding: the lag's last increments, (limit - x) dt / tau, round away
    // about tau / (2 dt) ulps short of it.
    EXPECT_NEAR(c.value(states.back()), c.limit, 64.0 * kEps * c.limit) << c.name;
    EXPECT_GT(c.value(states[500]), (1.0 - 1e-4) * c.limit) << c.name;  // within e^-10 by 10 s
    EXPECT_EQ(states.back().airspeed, v);
  }
}

TEST(FixedWingModel, ClimbRateStaysWithinTheLimitWhileTheAirspeedDrops) {
  // Climbing at the limit at the top of the airspeed band, then slowing to the bottom: the limit
  // falls with the airspeed faster than the climb rate's first-order lag follows it, so the state
  // is held at the limit at every step.
  const AircraftParameters p;
  const FixedWingModel model{p};
  AircraftState start = levelState(0.0, model.maxAirspeed());
  start.climbRate = p.maxClimbRate(start.airspeed);
  const std::vector<AircraftState> states =
      fly(model, start, {0.0, model.minAirspeed(), 1e3}, Eigen::Vector3d::Zero(), 0.02, 1500);
  int heldAtTheLimit = 0;
  for (const AircraftState& s : states) {
    ASSERT_LE(s.climbRate, p.maxClimbRate(s.airspeed));
    if (s.climbRate == p.maxClimbRate(s.airspeed)) ++heldAtTheLimit;
  }
  EXPECT_EQ(heldAtTheLimit, static_cast<int>(states.size()));
  EXPECT_NEAR(states.back().airspeed, model.minAirspeed(), 1e-5);
  EXPECT_LT(states.back().climbRate, 0.65 * start.climbRate);  // 12 / 19.5 of the start
}

TEST(FixedWingModel, AirspeedCommandIsClampedToTheBand) {
  const FixedWingModel model{AircraftParameters{}};
  EXPECT_DOUBLE_EQ(model.minAirspeed(), 12.0);
  EXPECT_DOUBLE_EQ(model.maxAirspeed(), 19.5);
  for (const double command : {100.0, 0.5, -20.0}) {
    const double bound = command > 15.0 ? model.maxAirspeed() : model.minAirspeed();
    const std::vector<AircraftState> states =
        fly(model, levelState(0.0), {0.0, command, 0.0}, Eigen::Vector3d::Zero(), 0.02, 3000);
    for (const AircraftState& s : states) {
      ASSERT_GE(s.airspeed, model.minAirspeed());
      ASSERT_LE(s.airspeed, model.maxAirspeed());
    }
    EXPECT_NEAR(states.back().airspeed, bound, 1e-9) << "command " << command;
  }
  const FixedWingModel custom(AircraftParameters{}, 10.0, 25.0);
  EXPECT_EQ(custom.saturated({0.0, 30.0, 0.0}, 15.0).airspeed, 25.0);
  EXPECT_EQ(custom.saturated({0.0, 3.0, 0.0}, 15.0).airspeed, 10.0);
  EXPECT_EQ(custom.saturated({0.0, 17.0, 0.0}, 15.0).airspeed, 17.0);
}

TEST(FixedWingModel, SaturatedClimbLimitsFollowTheAirspeed) {
  const AircraftParameters p;
  const FixedWingModel model{p};
  EXPECT_EQ(model.saturated({0.0, 15.0, 50.0}, 18.0).climbRate, p.maxClimbRate(18.0));
  EXPECT_EQ(model.saturated({0.0, 15.0, -50.0}, 12.0).climbRate, -p.maxSinkRate(12.0));
  EXPECT_EQ(model.saturated({-1.0, 15.0, 0.5}, 12.0).bank, -p.maxBank);
  EXPECT_EQ(model.saturated({0.2, 15.0, 0.5}, 12.0).bank, 0.2);
  EXPECT_EQ(model.saturated({0.2, 15.0, 0.5}, 12.0).climbRate, 0.5);
}

/// |x_n - exact| for an RK4-integrated first-order lag with a step of z = dt / tau < 1: each step
/// multiplies the error by R(-z) = 1 - z + z^2/2 - z^3/6 + z^4/24 instead of exp(-z), which differ
/// by at most z^5 / 120 (an alternating series), so after n steps by at most n z^5 / 120 times the
/// initial offset from the target, plus rounding.
double rk4LagBound(double offset, int n, double z) {
  return std::abs(offset) * n * std::pow(z, 5) / 120.0 + 1e-14 * (1.0 + std::abs(offset));
}

TEST(FixedWingModel, FirstOrderResponsesMatchTheExponentialToRk4Accuracy) {
  const AircraftParameters p;
  const FixedWingModel model{p};
  const double dt = 0.02;
  const int steps = 500;  // 10 s
  struct Case {
    AircraftCommand command;
    double initial;
    double target;
    double tau;
    std::function<double(const AircraftState&)> value;
    const char* name;
  };
  const std::vector<Case> cases{
      {{0.3, 15.0, 0.0}, 0.0, 0.3, p.rollTimeConstant, [](const AircraftState& s) { return s.bank; }, "bank"},
      {{0.0, 18.0, 0.0},
       15.0,
       18.0,
       p.airspeedTimeConstant,
       [](const AircraftState& s) { return s.airspeed; },
       "airspeed"},
      {{0.0, 15.0, -1.7},
       0.0,
       -1.7,
       p.climbRateTimeConstant,
       [](const AircraftState& s) { return s.climbRate; },
       "climb rate"},
  };
  for (const Case& c : cases) {
    const std::vector<AircraftState> states =
        fly(model, levelState(0.0), c.command, Eigen::Vector3d(3.0, 1.0, 0.0), dt, steps);
    const double z = dt / c.tau;
    double worstRatio = 0.0;
    for (int k = 0; k <= steps; ++k) {
      const double t = k * dt;
      const double exact = c.target + (c.initial - c.target) * std::exp(-t / c.tau);
      const double error = std::abs(c.value(states[static_cast<std::size_t>(k)]) - exact);
      ASSERT_LE(error, rk4LagBound(c.target - c.initial, k, z)) << c.name << " at t = " << t;
      worstRatio = std::max(worstRatio, error / std::abs(c.target - c.initial));
    }
    // A first-order method (Euler) would be off by about z / 2 e^-1 of the step at t = tau.
    EXPECT_LT(worstRatio, 1e-3 * z) << c.name;
  }
}

TEST(FixedWingModel, SameSeedSameFlightBitForBitAndAnotherSeedAnother) {
  const FixedWingModel model{AircraftParameters{}};
  auto flight = [&](std::uint64_t seed) {
    WindParameters w;
    w.horizontal = windComingFrom(8.0, 1.0);
    w.horizontalGusts.sigma = 1.0;
    w.verticalGusts.sigma = 0.6;
    w.seed = seed;
    WindModel wind(w);
    std::vector<AircraftState> states{levelState(0.0)};
    for (int k = 0; k < 3000; ++k) {
      // A command that depends on the state, as guidance's does.
      const AircraftCommand command{0.4 * std::sin(0.05 * k), 15.0 + std::cos(states.back().heading), 1.0};
      states.push_back(model.step(states.back(), command, wind.velocity(), 0.02));
      wind.advance(0.02);
    }
    return states;
  };
  const auto a = flight(7);
  const auto b = flight(7);
  const auto c = flight(8);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].position.x(), b[i].position.x());
    ASSERT_EQ(a[i].position.y(), b[i].position.y());
    ASSERT_EQ(a[i].position.z(), b[i].position.z());
    ASSERT_EQ(a[i].heading, b[i].heading);
    ASSERT_EQ(a[i].airspeed, b[i].airspeed);
    ASSERT_EQ(a[i].bank, b[i].bank);
    ASSERT_EQ(a[i].climbRate, b[i].climbRate);
    differs = differs || a[i].position != c[i].position;
  }
  EXPECT_TRUE(differs);
  EXPECT_GT((a.back().position - c.back().position).norm(), 1.0);
}

TEST(FixedWingModel, GustsAreHeldOverEachStep) {
  // Straight and level: each step moves the aircraft by (air velocity + the wind sampled at the
  // step's start) * dt, to rounding, however much the gusts change from one sample to the next.
  const FixedWingModel model{AircraftParameters{}};
  WindParameters w;
  w.horizontal = {2.0, -1.0};
  w.horizontalGusts = {3.0, 0.2};
  w.verticalGusts = {1.0, 0.1};
  WindModel wind(w);
  AircraftState s = levelState(2.5);
  const double dt = 0.02;
  double largestChange = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d sample = wind.velocity();
    const AircraftState next = model.step(s, {0.0, 15.0, 0.0}, sample, dt);
    const Eigen::Vector3d expected = s.position + (s.airVelocity() + sample) * dt;
    ASSERT_LE((next.position - expected).cwiseAbs().maxCoeff(), 4.0 * kEps * s.position.cwiseAbs().maxCoeff())
        << "step " << k;
    wind.advance(dt);
    largestChange = std::max(largestChange, (wind.velocity() - sample).norm());
    s = next;
  }
  EXPECT_GT(largestChange, 0.5);  // the gusts moved a lot between samples
}

TEST(FixedWingModel, HardLimitsHoldOnEveryStepUnderRandomCommandsAndGusts) {
  // Commands far outside the limits, held for 5 s each, in gusty wind: the state stays
  // within the bank limit, the climb and sink limits at its airspeed, and the airspeed band.
  const AircraftParameters p;
  const FixedWingModel model{p};
  WindParameters w;
  w.horizontal = windComingFrom(8.0, 2.0);
  w.horizontalGusts.sigma = 1.0;
  w.verticalGusts.sigma = 1.0;
  WindModel wind(w);
  std::uint64_t bits = 12345;
  auto uniform = [&bits](double lo, double hi) {  // a fixed LCG: the test's own, portable draws
    bits = bits * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(bits >> 11) * 0x1.0p-53;
  };
  AircraftState s = levelState(0.0);
  AircraftCommand command;
  int atBankLimit = 0;
  int atClimbLimit = 0;
  for (int k = 0; k < 50000; ++k) {
    if (k % 250 == 0) command = {uniform(-2.0, 2.0), uniform(5.0, 30.0), uniform(-10.0, 10.0)};
    s = model.step(s, command, wind.velocity(), 0.02);
    wind.advance(0.02);
    ASSERT_LE(std::abs(s.bank), p.maxBank) << "step " << k;
    ASSERT_LE(s.climbRate, p.maxClimbRate(s.airspeed)) << "step " << k;
    ASSERT_GE(s.climbRate, -p.maxSinkRate(s.airspeed)) << "step " << k;
    ASSERT_GE(s.airspeed, model.minAirspeed()) << "step " << k;
    ASSERT_LE(s.airspeed, model.maxAirspeed()) << "step " << k;
    ASSERT_GE(s.heading, -kPi);
    ASSERT_LT(s.heading, kPi);
    atBankLimit += std::abs(s.bank) > 0.99 * p.maxBank ? 1 : 0;
    atClimbLimit += std::abs(s.climbRate) > 0.99 * p.maxClimbRate(s.airspeed) ? 1 : 0;
  }
  // The state spent much of the flight at its limits, so they were tested, not avoided.
  EXPECT_GT(atBankLimit, 5000);
  EXPECT_GT(atClimbLimit, 5000);
  test::recordFigure("steps_at_the_bank_limit", atBankLimit);
  test::recordFigure("steps_at_the_climb_limit", atClimbLimit);
}

TEST(AircraftState, AirVelocityHasTheAirspeedTheHeadingAndTheClimbRate) {
  AircraftState s;
  s.airspeed = 17.0;
  s.heading = -2.2;
  s.climbRate = -2.0;
  const Eigen::Vector3d v = s.airVelocity();
  EXPECT_NEAR(v.norm(), 17.0, 1e-12);
  EXPECT_EQ(v.z(), -2.0);
  EXPECT_NEAR(std::atan2(v.y(), v.x()), -2.2, 1e-12);
  EXPECT_NEAR(s.flightPathAngle(), std::asin(-2.0 / 17.0), 1e-15);
  EXPECT_NEAR(
      (FixedWingModel::groundVelocity(s, {1.0, 2.0, 3.0}) - v - Eigen::Vector3d(1.0, 2.0, 3.0)).norm(), 0.0,
      1e-14);
}

TEST(FixedWingModel, RefusesInvalidParametersStatesCommandsWindsAndSteps) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  AircraftParameters bad;
  bad.maxBank = 1.6;
  expectErrorNaming<InvalidArgumentError>([&] { FixedWingModel m(bad); },
                                          "bank limit [rad] must lie in (0, pi/2)");
  bad = AircraftParameters{};
  bad.rollTimeConstant = nan;
  expectErrorNaming<InvalidArgumentError>([&] { FixedWingModel m(bad); }, "roll time constant");
  // Each of the aircraft's parameters, through the model's constructor.
  const std::vector<std::pair<std::function<void(AircraftParameters&)>, std::string>> parameterCases{
      {[&](AircraftParameters& q) { q.airspeed = 0.0; }, "airspeed [m/s] must be finite and positive"},
      {[&](AircraftParameters& q) { q.airspeed = inf; }, "airspeed [m/s] must be finite and positive"},
      {[&](AircraftParameters& q) { q.maxBank = 0.0; }, "bank limit [rad] must lie in (0, pi/2)"},
      {[&](AircraftParameters& q) { q.maxClimbAngle = kPi / 2.0; },
       "climb angle [rad] must lie in (0, pi/2)"},
      {[&](AircraftParameters& q) { q.maxDescentAngle = -0.1; }, "descent angle [rad] must lie in (0, pi/2)"},
      {[&](AircraftParameters& q) { q.rollTimeConstant = 0.0; },
       "roll time constant [s] must be finite and positive"},
      {[&](AircraftParameters& q) { q.airspeedTimeConstant = -1.0; }, "airspeed time constant [s]"},
      {[&](AircraftParameters& q) { q.climbRateTimeConstant = nan; }, "climb-rate time constant [s]"},
  };
  for (const auto& [change, fragment] : parameterCases) {
    AircraftParameters q;
    change(q);
    expectErrorNaming<InvalidArgumentError>([&] { FixedWingModel m(q); }, fragment);
  }
  const AircraftParameters p;
  expectErrorNaming<InvalidArgumentError>([&] { FixedWingModel m(p, 0.0, 20.0); },
                                          "minimum airspeed [m/s] must be finite and positive, got 0");
  expectErrorNaming<InvalidArgumentError>([&] { FixedWingModel m(p, nan, 20.0); },
                                          "minimum airspeed [m/s] must be finite and positive");
  expectErrorNaming<InvalidArgumentError>([&] { FixedWingModel m(p, 10.0, inf); },
                                          "maximum airspeed [m/s] must be finite, got inf");
  expectErrorNaming<InvalidArgumentError>([&] { FixedWingModel m(p, 16.0, 20.0); },
                                          "must not exceed the cruise airspeed 15, got 16");
  expectErrorNaming<InvalidArgumentError>([&] { FixedWingModel m(p, 10.0, 14.0); },
                                          "must not be below the cruise airspeed 15, got 14");

  const FixedWingModel model{p};
  const AircraftCommand command;
  const Eigen::Vector3d still = Eigen::Vector3d::Zero();
  auto stepFrom = [&](const AircraftState& s) {
    return [&model, s, command, still] { model.step(s, command, still, 0.02); };
  };
  AircraftState s = levelState(0.0);
  s.position.y() = nan;
  expectErrorNaming<InvalidArgumentError>(stepFrom(s), "state position [m] must be finite");
  s = levelState(inf);
  expectErrorNaming<InvalidArgumentError>(stepFrom(s), "state heading [rad] must be finite");
  s = levelState(0.0, 0.0);
  expectErrorNaming<InvalidArgumentError>(stepFrom(s),
                                          "state airspeed [m/s] must be finite and positive, got 0");
  s = levelState(0.0, nan);
  expectErrorNaming<InvalidArgumentError>(stepFrom(s), "state airspeed");
  s = levelState(0.0);
  s.bank = -0.7;
  expectErrorNaming<InvalidArgumentError>(
      stepFrom(s), "state bank [rad] must be finite and within +-0.610865238, got -0.7");
  s.bank = nan;
  expectErrorNaming<InvalidArgumentError>(stepFrom(s), "state bank");
  s = levelState(0.0);
  s.climbRate = 2.5;
  expectErrorNaming<InvalidArgumentError>(
      stepFrom(s),
      "state climb rate [m/s] must be finite and within [-2.24303015, 2.24303015] at its airspeed "
      "15, got 2.5");
  s.climbRate = -2.5;
  expectErrorNaming<InvalidArgumentError>(stepFrom(s), "state climb rate");
  s.climbRate = nan;
  expectErrorNaming<InvalidArgumentError>(stepFrom(s), "state climb rate");

  const AircraftState ok = levelState(0.0);
  expectErrorNaming<InvalidArgumentError>(
      [&] {
        model.step(ok, {nan, 15.0, 0.0}, still, 0.02);
      },
      "bank command [rad] must be finite");
  expectErrorNaming<InvalidArgumentError>(
      [&] {
        model.step(ok, {0.0, inf, 0.0}, still, 0.02);
      },
      "airspeed command [m/s] must be finite");
  expectErrorNaming<InvalidArgumentError>(
      [&] {
        model.step(ok, {0.0, 15.0, nan}, still, 0.02);
      },
      "climb-rate command [m/s] must be finite");
  expectErrorNaming<InvalidArgumentError>(
      [&] { model.step(ok, command, Eigen::Vector3d(0.0, nan, 0.0), 0.02); }, "wind [m/s] must be finite");
  expectErrorNaming<InvalidArgumentError>(
      [&] { model.step(ok, command, still, 0.0); },
      "time step [s] must be positive and at most the smallest time constant 0.5, got 0");
  expectErrorNaming<InvalidArgumentError>([&] { model.step(ok, command, still, -0.01); }, "time step");
  expectErrorNaming<InvalidArgumentError>([&] { model.step(ok, command, still, nan); }, "time step");
  expectErrorNaming<InvalidArgumentError>(
      [&] { model.step(ok, command, still, 0.6); },
      "time step [s] must be positive and at most the smallest time constant 0.5, got 0.6");
  expectErrorNaming<InvalidArgumentError>([&] { model.saturated(command, 0.0); },
                                          "airspeed [m/s] must be finite and positive, got 0");
  // The limits themselves are valid states.
  AircraftState edge = levelState(0.0);
  edge.bank = p.maxBank;
  edge.climbRate = -p.maxSinkRate(edge.airspeed);
  EXPECT_NO_THROW(model.step(edge, command, still, 0.5));
}

}  // namespace
}  // namespace stp
