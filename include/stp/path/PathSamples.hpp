#pragma once

#include <cstddef>
#include <vector>

#include "stp/path/FlightPath.hpp"

/// Discretisations of a FlightPath for files that cannot carry arcs (CSV, GeoJSON, KML, missions).
/// No GDAL here: coordinates stay in the DEM's CRS (x east, y north, z in its vertical datum).
namespace stp {

/// One state of a path at arc length s.
struct PathSample {
  double s = 0.0;                ///< 3D arc length from the path start [m]
  double x = 0.0;                ///< easting [m, DEM CRS]
  double y = 0.0;                ///< northing [m, DEM CRS]
  double z = 0.0;                ///< height [m, DEM vertical datum]
  double heading = 0.0;          ///< [rad] from +x (east) counter-clockwise, in [-pi, pi) (Heading.hpp)
  double curvature = 0.0;        ///< signed horizontal curvature [1/m], + left
  double flightPathAngle = 0.0;  ///< [rad], > 0 climbing
  std::size_t segment = 0;       ///< index of the FlightPath segment the sample lies on
};

/// Samples every `step` metres of arc length from s = 0, plus every segment boundary and the end
/// (s = length()), in increasing s without duplicates: the first sample is the path start (where
/// a planned path leaves the start circle) and the last is the path end (on the goal circle).
/// A boundary sample belongs to the segment that begins there (the last segment at the end).
/// Throws InvalidArgumentError for an empty path or a step that is not finite and positive, and
/// ResourceLimitError when more than 10^7 samples would be made.
std::vector<PathSample> samplePath(const FlightPath& path, double step);

/// Waypoints for an autopilot that flies straight chords between them: the path start, every
/// segment boundary, the path end, and on each arc or helix as many evenly spaced intermediate
/// points as needed so that every point of the true path lies within `tolerance` metres (3D) of
/// the chord of its own segment. The horizontal bound is the sagitta R (1 - cos(theta / 2)) of a
/// chord spanning theta [rad] on radius R; the count is then raised until a dense check of the
/// 3D distance (including the climb of a helix) holds too. Straight segments need no intermediate
/// point. Throws InvalidArgumentError for an empty path or a tolerance that is not finite and
/// positive, and ResourceLimitError beyond 10^6 waypoints.
std::vector<PathSample> chordWaypoints(const FlightPath& path, double tolerance);

/// Largest 3D distance [m] from the points of segment `index` (checked every `spacing` metres
/// and at both ends) to the straight chords joining consecutive `waypoints` on that segment.
/// For tests and audits of a waypoint list. Throws InvalidArgumentError for a bad index or spacing.
double maxChordDeviation(const FlightPath& path, const std::vector<PathSample>& waypoints, std::size_t index,
                         double spacing);

}  // namespace stp
