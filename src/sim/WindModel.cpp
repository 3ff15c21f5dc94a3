#include "stp/sim/WindModel.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "detail/SplitMix.hpp"
#include "stp/Error.hpp"

namespace stp {
namespace {

constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;  // SplitMix64's increment

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

[[noreturn]] void fail(const std::string& what, double value) {
  throw InvalidArgumentError(what + ", got " + number(value));
}

// A C string, so that a passing check (advance() runs one per step) builds no message.
void require(bool ok, const char* what, double value) {
  if (!ok) fail(what, value);
}

void validateGusts(const GustParameters& gusts, const char* axis) {
  if (!(std::isfinite(gusts.sigma) && gusts.sigma >= 0.0))
    fail(std::string("wind: ") + axis + " gust sigma [m/s] must be finite and >= 0", gusts.sigma);
  if (!(std::isfinite(gusts.correlationTime) && gusts.correlationTime > 0.0))
    fail(std::string("wind: ") + axis + " gust correlation time [s] must be finite and positive",
         gusts.correlationTime);
}

Eigen::Vector2d windOf(double speed, double heading, const char* name) {
  if (!(std::isfinite(speed) && speed >= 0.0))
    fail(std::string(name) + ": wind speed [m/s] must be finite and >= 0", speed);
  if (!std::isfinite(heading)) fail(std::string(name) + ": wind heading [rad] must be finite", heading);
  return {speed * std::cos(heading), speed * std::sin(heading)};
}

/// A uniform deviate in the open interval (-1, 1) from 53 random bits: never exactly +-1.
double uniformSymmetric(std::uint64_t bits) {
  const double unit = (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;  // (0, 1)
  return 2.0 * unit - 1.0;
}

}  // namespace

void WindParameters::validate() const {
  require(std::isfinite(horizontal.x()), "wind: steady x component [m/s] must be finite", horizontal.x());
  require(std::isfinite(horizontal.y()), "wind: steady y component [m/s] must be finite", horizontal.y());
  require(std::isfinite(vertical), "wind: steady vertical component [m/s] must be finite", vertical);
  validateGusts(horizontalGusts, "horizontal");
  validateGusts(verticalGusts, "vertical");
}

Eigen::Vector2d windBlowingTowards(double speed, double heading) {
  return windOf(speed, heading, "windBlowingTowards");
}

Eigen::Vector2d windComingFrom(double speed, double heading) {
  // cos(h + pi) = -cos(h) exactly, where adding pi to h would round.
  return -windOf(speed, heading, "windComingFrom");
}

WindModel::WindModel(const WindParameters& parameters) : parameters_(parameters) {
  parameters_.validate();
  for (std::size_t axis = 0; axis < 3; ++axis) {
    // Independent streams per axis: each seed is the mix of the seed and the axis, so no stream is a
    // shifted copy of another for any seed.
    streams_[axis].state = detail::splitMix64(parameters_.seed ^ detail::splitMix64(axis + 1));
    const double sigma = axis < 2 ? parameters_.horizontalGusts.sigma : parameters_.verticalGusts.sigma;
    gust_[axis] = sigma > 0.0 ? sigma * nextNormal(streams_[axis]) : 0.0;  // stationary start
  }
}

Eigen::Vector3d WindModel::steady() const {
  return {parameters_.horizontal.x(), parameters_.horizontal.y(), parameters_.vertical};
}

void WindModel::advance(double dt) {
  require(std::isfinite(dt) && dt > 0.0, "wind: time step [s] must be finite and positive", dt);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const GustParameters& gusts = axis < 2 ? parameters_.horizontalGusts : parameters_.verticalGusts;
    if (gusts.sigma == 0.0) continue;
    const double a = std::exp(-dt / gusts.correlationTime);
    // sqrt(1 - a^2) through -expm1(-2 dt / tau): exact also for steps much shorter than tau, where
    // 1 - a * a would cancel.
    const double innovation = gusts.sigma * std::sqrt(-std::expm1(-2.0 * dt / gusts.correlationTime));
    gust_[axis] = a * gust_[axis] + innovation * nextNormal(streams_[axis]);
  }
  time_ += dt;
}

double WindModel::nextNormal(NormalStream& stream) {
  if (stream.hasSpare) {
    stream.hasSpare = false;
    return stream.spare;
  }
  // Marsaglia's polar method: a point uniform in the unit disc gives two independent N(0, 1)
  // deviates with one log and one square root (no trigonometry).
  for (;;) {
    const double u = uniformSymmetric(detail::splitMix64(stream.state));
    stream.state += kGoldenGamma;
    const double v = uniformSymmetric(detail::splitMix64(stream.state));
    stream.state += kGoldenGamma;
    const double s = u * u + v * v;
    if (s >= 1.0 || s == 0.0) continue;
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    stream.spare = v * factor;
    stream.hasSpare = true;
    return u * factor;
  }
}

}  // namespace stp
