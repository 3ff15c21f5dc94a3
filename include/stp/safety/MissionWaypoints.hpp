#pragma once

#include <vector>

#include "stp/path/FlightPath.hpp"
#include "stp/path/PathSamples.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp {

/// Waypoints an autopilot can fly as straight chords, with the chords themselves proven inside
/// the band: what a mission file hands over.
struct MissionWaypoints {
  std::vector<PathSample> waypoints;  ///< path start, boundaries, intermediate points, path end
  /// Largest distance [m] (3D) of the true path to its chords, over all segments: <= the
  /// requested tolerance, smaller where a segment had to be refined.
  double maxDeviation = 0.0;
  /// Certified lower bounds [m] of z - D- and D+ - z along every chord (BandCertifier).
  double minLowerMargin = 0.0;
  double minUpperMargin = 0.0;
};

/// chordWaypoints(path, tolerance), then every chord is certified against the band of `map`
/// (BandCertifier: continuous, not sampled). A chord cuts inside an arc by up to the tolerance,
/// where the band can differ from the band under the arc, so the tolerance of a segment whose
/// chords are not certified is halved until they are. A planned path is strictly inside the band,
/// so this ends; it throws InvalidArgumentError when a segment still fails at 1 mm (the path
/// itself is then not inside the band), besides chordWaypoints' errors.
MissionWaypoints bandSafeWaypoints(const FlightPath& path, const SafetyMap& map, double tolerance);

}  // namespace stp
