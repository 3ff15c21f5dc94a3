#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/dubins/DubinsPath.hpp"

namespace stp::test {

/// Number of random pairs for the property tests: 100 000 by default (about 15 s in Release),
/// 1 000 000 with STP_FULL_PROPERTY_TESTS=1, or exactly STP_PROPERTY_PAIRS when set.
inline int propertyPairCount(int defaultCount = 100000) {
  if (const char* env = std::getenv("STP_PROPERTY_PAIRS"); env != nullptr && *env != '\0') {
    return std::max(1, std::atoi(env));
  }
  if (const char* env = std::getenv("STP_FULL_PROPERTY_TESTS"); env != nullptr && std::string(env) == "1") {
    return 10 * defaultCount;
  }
  return defaultCount;
}

/// Random states in a box: x, y in [-half, half] m, z in [-halfZ, halfZ] m, any heading.
class RandomStates {
 public:
  RandomStates(std::uint64_t seed, double half, double halfZ)
      : rng_(seed), xy_(-half, half), z_(-halfZ, halfZ), heading_(-kPi, kPi) {}
  DubinsState operator()() { return {xy_(rng_), xy_(rng_), z_(rng_), heading_(rng_)}; }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> xy_;
  std::uniform_real_distribution<double> z_;
  std::uniform_real_distribution<double> heading_;
};

/// Position error [m] and heading error [rad] between two states.
inline double positionError(const DubinsState& a, const DubinsState& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}
inline double headingError(const DubinsState& a, const DubinsState& b) {
  return std::fabs(normalizeHeading(a.heading - b.heading));
}

/// Checks the path contract on one path; returns an empty string or the first violation.
/// - it starts at `from` and ends at `to` (1e-6 m, 1e-9 rad), measured by chaining the segments
///   (the last segment's own end), not by the stored end state;
/// - length() is the sum of the segment lengths;
/// - on samples every `step` m: the reported curvature <= 1/R and flight-path angle within the
///   limits (1e-12 relative: rounding only), and the sampled positions agree with them: the 3D
///   chord between neighbours is never longer than the arc length between them and never
///   shorter than a curve of curvature 1/R allows, and the climb between neighbours is
///   within the angle limits.
inline std::string checkPathContract(const DubinsPath& path, const DubinsState& from, const DubinsState& to,
                                     const DubinsAirplaneLimits& limits, double step = 0.5) {
  const double eps = 1e-12;
  const DubinsState chainedEnd =
      path.segmentCount() == 0
          ? path.startState()
          : path.segment(path.segmentCount() - 1).stateAt(path.segment(path.segmentCount() - 1).length);
  if (positionError(path.startState(), from) > 1e-9 || headingError(path.startState(), from) > 1e-12) {
    return "start state differs";
  }
  if (positionError(chainedEnd, to) > 1e-6)
    return "ends " + std::to_string(positionError(chainedEnd, to)) + " m off";
  if (headingError(chainedEnd, to) > 1e-9)
    return "ends " + std::to_string(headingError(chainedEnd, to)) + " rad off";
  if (positionError(path.stateAt(path.length()), to) > 1e-6) return "stateAt(length) is not the goal";
  double sum = 0.0;
  for (const DubinsSegment& seg : path) {
    sum += seg.length;
    if (std::fabs(seg.curvature) > (1.0 + eps) / limits.turnRadius) return "segment curvature above 1/R";
    if (seg.flightPathAngle > limits.maxClimbAngle * (1.0 + eps) ||
        seg.flightPathAngle < -limits.maxDescentAngle * (1.0 + eps)) {
      return "segment flight-path angle " + std::to_string(seg.flightPathAngle) + " beyond the limits";
    }
  }
  if (std::fabs(sum - path.length()) > 1e-12 * std::max(1.0, path.length()))
    return "length != sum of segments";
  const double sinClimb = std::sin(limits.maxClimbAngle), sinDescent = std::sin(limits.maxDescentAngle);
  const int n = static_cast<int>(std::ceil(path.length() / step));
  DubinsState prev = path.stateAt(0.0);
  double prevS = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double s = std::min(path.length(), i * step);
    const DubinsState cur = path.stateAt(s);
    if (std::fabs(path.curvatureAt(s)) > (1.0 + eps) / limits.turnRadius) return "curvature above 1/R";
    const double gamma = path.flightPathAngleAt(s);
    if (gamma > limits.maxClimbAngle * (1.0 + eps) || gamma < -limits.maxDescentAngle * (1.0 + eps)) {
      return "flight-path angle beyond the limits at s = " + std::to_string(s);
    }
    const double ds = s - prevS;
    const double chord = positionError(prev, cur);
    // A curve of curvature <= 1/R: chord >= 2 R sin(ds / 2R) (equality on the circle).
    const double minChord = 2.0 * limits.turnRadius * std::sin(ds / (2.0 * limits.turnRadius));
    if (chord > ds * (1.0 + 1e-9) + 1e-9) return "chord longer than the arc at s = " + std::to_string(s);
    if (chord < minChord * (1.0 - 1e-9) - 1e-9)
      return "sampled positions curve more than 1/R at s = " + std::to_string(s);
    const double dz = cur.z - prev.z;
    if (dz > ds * sinClimb * (1.0 + 1e-9) + 1e-9 || dz < -ds * sinDescent * (1.0 + 1e-9) - 1e-9) {
      return "sampled climb beyond the angle limits at s = " + std::to_string(s);
    }
    prev = cur;
    prevS = s;
  }
  return {};
}

}  // namespace stp::test
