#include "stp/safety/MissionWaypoints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "stp/Error.hpp"
#include "stp/safety/BandCertifier.hpp"

namespace stp {
namespace {

/// A straight 3D chord parameterised by its 3D arc length (|dp/ds| <= 1, as BandCertifier needs).
struct Chord {
  PathSample a;
  PathSample b;
  double length() const {
    return std::sqrt(std::pow(b.x - a.x, 2) + std::pow(b.y - a.y, 2) + std::pow(b.z - a.z, 2));
  }
  DubinsState stateAt(double s) const {
    const double t = length() > 0.0 ? std::clamp(s / length(), 0.0, 1.0) : 0.0;
    return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z), a.heading};
  }
  double verticalSlope() const { return length() > 0.0 ? std::abs(b.z - a.z) / length() : 0.0; }
};

/// Waypoints of segment i alone (its start, intermediate points and its end) at `tolerance`.
std::vector<PathSample> segmentWaypoints(const std::vector<PathSample>& all, const FlightPath& path,
                                         std::size_t i) {
  const double s0 = path.segmentStart(i);
  const double s1 = s0 + path.segments()[i].length;
  std::vector<PathSample> out;
  for (const PathSample& w : all) {
    if (w.s >= s0 - 1e-9 && w.s <= s1 + 1e-9) out.push_back(w);
  }
  return out;
}

}  // namespace

MissionWaypoints bandSafeWaypoints(const FlightPath& path, const SafetyMap& map, double tolerance) {
  const BandCertifier certifier(map.minSurfaceLayer(), map.maxSurfaceLayer());
  MissionWaypoints result;
  result.minLowerMargin = std::numeric_limits<double>::infinity();
  result.minUpperMargin = std::numeric_limits<double>::infinity();
  const std::vector<PathSample> coarse = chordWaypoints(path, tolerance);
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    if (path.segments()[i].length <= 1e-9) continue;
    double segmentTolerance = tolerance;
    std::vector<PathSample> points = segmentWaypoints(coarse, path, i);
    for (;;) {
      bool safe = true;
      double lower = std::numeric_limits<double>::infinity();
      double upper = std::numeric_limits<double>::infinity();
      for (std::size_t k = 1; k < points.size() && safe; ++k) {
        const Chord chord{points[k - 1], points[k]};
        const BandCertifier::Result r = certifier.certify(chord, chord.verticalSlope());
        safe = r.safe;
        lower = std::min(lower, r.minLowerMargin);
        upper = std::min(upper, r.minUpperMargin);
      }
      if (safe) {
        result.minLowerMargin = std::min(result.minLowerMargin, lower);
        result.minUpperMargin = std::min(result.minUpperMargin, upper);
        result.maxDeviation = std::max(result.maxDeviation, maxChordDeviation(path, points, i, 0.5));
        break;
      }
      segmentTolerance *= 0.5;
      if (segmentTolerance < 1e-3)
        throw InvalidArgumentError("bandSafeWaypoints: no chords of segment " + std::to_string(i) +
                                   " stay inside the band, even within 1 mm of the path");
      points = segmentWaypoints(chordWaypoints(path, segmentTolerance), path, i);
    }
    // Each segment's points begin with its start; the next segment adds the shared boundary.
    for (const PathSample& w : points) {
      if (!result.waypoints.empty() && w.s - result.waypoints.back().s <= 1e-9) continue;
      result.waypoints.push_back(w);
    }
  }
  return result;
}

}  // namespace stp
