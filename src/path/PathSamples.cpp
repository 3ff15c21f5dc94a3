#include "stp/path/PathSamples.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "stp/Error.hpp"

namespace stp {
namespace {

constexpr double kSameS = 1e-9;  // [m] two arc lengths closer than this are one sample

PathSample sampleAt(const FlightPath& path, double s) {
  const std::size_t i = path.segmentIndexAt(s);
  const DubinsSegment& segment = path.segments()[i];
  const DubinsState state = path.stateAt(s);
  return {s, state.x, state.y, state.z, state.heading, segment.curvature, segment.flightPathAngle, i};
}

void requireNonEmpty(const FlightPath& path, const char* what) {
  if (path.empty() || path.segmentCount() == 0)
    throw InvalidArgumentError(std::string(what) + ": the path has no segments");
}

double distanceToChord(const PathSample& a, const PathSample& b, const DubinsState& p) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double dz = b.z - a.z;
  const double lengthSquared = dx * dx + dy * dy + dz * dz;
  double t = 0.0;
  if (lengthSquared > 0.0)
    t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy + (p.z - a.z) * dz) / lengthSquared, 0.0, 1.0);
  return std::sqrt(std::pow(p.x - a.x - t * dx, 2) + std::pow(p.y - a.y - t * dy, 2) +
                   std::pow(p.z - a.z - t * dz, 2));
}

/// Largest distance of segment i to n equal chords, from a dense check (64 points per chord).
double deviationWithChords(const FlightPath& path, std::size_t i, std::size_t n) {
  const double s0 = path.segmentStart(i);
  const double length = path.segments()[i].length;
  double worst = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double a = s0 + length * static_cast<double>(j) / static_cast<double>(n);
    const double b =
        j + 1 == n ? s0 + length : s0 + length * static_cast<double>(j + 1) / static_cast<double>(n);
    const PathSample pa = sampleAt(path, a);
    const PathSample pb = sampleAt(path, std::min(b, path.length()));
    constexpr int kChecks = 64;
    for (int k = 1; k < kChecks; ++k) {
      const double s = a + (b - a) * k / kChecks;
      worst = std::max(worst, distanceToChord(pa, pb, path.stateAt(std::min(s, path.length()))));
    }
  }
  return worst;
}

}  // namespace

std::vector<PathSample> samplePath(const FlightPath& path, double step) {
  requireNonEmpty(path, "samplePath");
  if (!std::isfinite(step) || step <= 0.0)
    throw InvalidArgumentError("samplePath: the step must be finite and positive, got " +
                               std::to_string(step));
  const double length = path.length();
  if (length / step > 1e7) throw ResourceLimitError("samplePath: more than 10^7 samples; use a larger step");
  std::vector<double> at;
  const auto regular = static_cast<std::size_t>(std::floor(length / step));
  at.reserve(regular + path.segmentCount() + 2);
  for (std::size_t k = 0; k <= regular; ++k) at.push_back(static_cast<double>(k) * step);
  for (std::size_t i = 0; i < path.segmentCount(); ++i) at.push_back(path.segmentStart(i));
  at.push_back(length);
  std::sort(at.begin(), at.end());
  std::vector<PathSample> samples;
  samples.reserve(at.size());
  for (std::size_t k = 0; k < at.size(); ++k) {
    const double s = std::min(at[k], length);
    if (!samples.empty() && s - samples.back().s <= kSameS) {
      // Keep the exact boundary / end value rather than a regular sample a rounding error away.
      bool exact = s == length;
      for (std::size_t i = 0; i < path.segmentCount() && !exact; ++i) exact = s == path.segmentStart(i);
      if (exact && s != samples.back().s) samples.back() = sampleAt(path, s);
      continue;
    }
    samples.push_back(sampleAt(path, s));
  }
  return samples;
}

std::vector<PathSample> chordWaypoints(const FlightPath& path, double tolerance) {
  requireNonEmpty(path, "chordWaypoints");
  if (!std::isfinite(tolerance) || tolerance <= 0.0)
    throw InvalidArgumentError("chordWaypoints: the tolerance must be finite and positive, got " +
                               std::to_string(tolerance));
  std::vector<PathSample> waypoints;
  auto add = [&](double s) {
    if (!waypoints.empty() && s - waypoints.back().s <= kSameS) return;
    if (waypoints.size() >= 1000000) throw ResourceLimitError("chordWaypoints: more than 10^6 waypoints");
    waypoints.push_back(sampleAt(path, s));
  };
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    const DubinsSegment& segment = path.segments()[i];
    const double s0 = path.segmentStart(i);
    add(s0);
    if (segment.curvature == 0.0 || segment.length <= kSameS) continue;
    const double radius = 1.0 / std::abs(segment.curvature);
    const double turn = std::abs(segment.curvature) * segment.horizontalLength();  // [rad]
    // Sagitta bound R (1 - cos(theta / 2)) <= tolerance; never a chord over a quarter turn.
    const double maxSpan =
        tolerance >= radius ? kPi / 2.0 : std::min(kPi / 2.0, 2.0 * std::acos(1.0 - tolerance / radius));
    auto chords = static_cast<std::size_t>(std::max(1.0, std::ceil(turn / maxSpan - 1e-12)));
    while (deviationWithChords(path, i, chords) > tolerance) {
      if (chords > 1000000) throw ResourceLimitError("chordWaypoints: more than 10^6 waypoints");
      chords += std::max<std::size_t>(1, chords / 8);
    }
    for (std::size_t j = 1; j < chords; ++j)
      add(s0 + segment.length * static_cast<double>(j) / static_cast<double>(chords));
  }
  add(path.length());
  return waypoints;
}

double maxChordDeviation(const FlightPath& path, const std::vector<PathSample>& waypoints, std::size_t index,
                         double spacing) {
  requireNonEmpty(path, "maxChordDeviation");
  if (index >= path.segmentCount())
    throw InvalidArgumentError("maxChordDeviation: no segment " + std::to_string(index));
  if (!std::isfinite(spacing) || spacing <= 0.0)
    throw InvalidArgumentError("maxChordDeviation: the spacing must be finite and positive");
  const double s0 = path.segmentStart(index);
  const double s1 = s0 + path.segments()[index].length;
  double worst = 0.0;
  const auto steps = static_cast<std::size_t>(std::ceil((s1 - s0) / spacing));
  for (std::size_t k = 0; k <= steps; ++k) {
    const double s = std::min(s1, s0 + static_cast<double>(k) * spacing);
    // The chord whose arc-length interval contains s.
    const auto next = std::upper_bound(waypoints.begin(), waypoints.end(), s,
                                       [](double value, const PathSample& w) { return value < w.s; });
    if (next == waypoints.begin()) throw InvalidArgumentError("maxChordDeviation: no waypoint before s");
    const PathSample& a = *(next - 1);
    const PathSample& b = next == waypoints.end() ? a : *next;
    worst = std::max(worst, distanceToChord(a, b, path.stateAt(std::min(s, path.length()))));
  }
  return worst;
}

}  // namespace stp
