#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/grid/GridGeometry.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/safety/Loiter.hpp"
#include "stp/sim/WindAwareLimits.hpp"
#include "stp/surfaces/SurfaceParameters.hpp"

/// The lossless record of a planned path (`path.json`): what a simulator or a later tool needs to
/// fly, check or draw the path exactly as it was planned, read back bit for bit. The exports of
/// MissionExport.hpp sample or round the path for other tools; this file keeps every double.
namespace stp {

/// The DEM a path was planned on: as given, and its grid, so a reader can tell whether a raster
/// it opens is the same one.
struct PlannedDem {
  /// The name the DEM was opened with (a path, relative to where the planner ran, or a GDAL
  /// name), as given. Like every text of the project's JSON files, bytes that are not UTF-8 are
  /// written as U+FFFD.
  std::string file;
  std::ptrdiff_t cols = 0;
  std::ptrdiff_t rows = 0;
  double originX = 0.0;   ///< north-west corner [m] (GridGeometry's convention)
  double originY = 0.0;   ///< [m]
  double cellSize = 0.0;  ///< [m]
  std::string crsName;    ///< the horizontal CRS's name, e.g. "CH1903+ / LV95" (a label)
  /// Set when the grid is the conservative reprojection of `file` (readReprojectedElevation): the
  /// target CRS (its code for auto) and the resolution [m], with which a reader rebuilds the
  /// same grid. Such a file is version kPathFileReprojectedVersion.
  std::optional<ReprojectOptions> reprojection;

  /// The file name with the size, corner and cell size of `geometry`.
  static PlannedDem of(const std::string& file, const GridGeometry& geometry, const std::string& crsName) {
    return {file,
            geometry.cols(),
            geometry.rows(),
            geometry.originX(),
            geometry.originY(),
            geometry.cellSize(),
            crsName,
            std::nullopt};
  }

  /// Whether `geometry` has exactly this size, corner and cell size (the CRS is not compared).
  bool sameGrid(const GridGeometry& geometry) const {
    return geometry.cols() == cols && geometry.rows() == rows && geometry.originX() == originX &&
           geometry.originY() == originY && geometry.cellSize() == cellSize;
  }
};

/// Everything `path.json` holds. Positions [m] in the DEM's CRS, heights in its vertical datum,
/// angles [rad].
struct PlannedPathRecord {
  FlightPath path;  ///< from where it leaves the start circle to where it joins the goal circle
  Loiter start;
  Loiter goal;                  ///< in the direction the path joins it
  DubinsAirplaneLimits limits;  ///< the Dubins airplane limits the path was planned with
  /// The band's parameters the path was planned in (clearances, loiter radius, map edge, terrain
  /// model, loiter test); `threads` is not recorded (the layers do not depend on it).
  SurfaceParameters band;
  PlannedDem dem;
  /// M [m] >= 0: the vertical tracking margin the path was planned with
  /// (PlannerOptions::trackingMargin); `band` is the unshrunk band.
  double trackingMargin = 0.0;
  /// The aircraft and wind bound the limits were derived from (PlannerOptions::windEnvelope), if
  /// any. Of the aircraft, the airspeed, bank limit and climb and descent angles are recorded (the
  /// time constants take their defaults when read back).
  std::optional<WindEnvelope> windEnvelope;
};

/// The format name and version `path.json` carries; readers refuse any other.
inline constexpr const char* kPathFileFormat = "stp-path";
inline constexpr int kPathFileVersion = 1;
/// The version of a file planned on a reprojected DEM: version 1 with `dem.reprojection`
/// ({"target_crs", "resolution"}). Written only then, so every other file stays version 1 (and
/// byte for byte what it was); both are read.
inline constexpr int kPathFileReprojectedVersion = 2;

/// The record as `path.json` text (JSON, keys in a fixed order, two-space indentation): the format
/// and version, the DEM, the band, the limits, both loiters, and the path (its length, start and
/// end states and every field of every segment). Every double is written with the digits that
/// read back as the identical double, so the same record always gives the same bytes. Throws
/// InvalidArgumentError, naming the field, for a value JSON cannot carry (NaN, infinity), an empty
/// path, and any record parsePathJson would refuse (so every file written reads back).
std::string pathJson(const PlannedPathRecord& record);

/// Reads `path.json` text back; `source` names it in messages (a file name). The path is rebuilt
/// with FlightPath::fromSegments: its start and end states, segments, segment starts and length
/// are bit-identical to those written. Throws UnsupportedFormatError naming `source` and the
/// field (e.g. `path.segments[3].length`) when the text is not JSON, the format or version is not
/// this reader's, a field is missing, has the wrong type or is not one this version defines, a
/// number is not finite, or the values are inconsistent: a non-positive radius, clearance or cell
/// size, d_min >= d_max, limits outside their domain, an unknown kind, direction or mode,
/// segments that do not join (FlightPath::fromSegments' conditions), a segment that turns tighter
/// or climbs or descends more steeply than the limits allow (beyond 1e-9 of rounding), or a
/// written length that is not the segments' sum.
PlannedPathRecord parsePathJson(const std::string& text, const std::string& source = "path.json");

/// Writes pathJson(record) to `file` (replacing it). Throws as pathJson, and IoError when the file
/// cannot be written.
void writePathFile(const std::string& file, const PlannedPathRecord& record);

/// Reads and parses `file`. Throws IoError when it cannot be opened or read (or is a folder),
/// ResourceLimitError when it is larger than 64 MiB (some 200 000 segments), otherwise as
/// parsePathJson (with `file` as the source).
PlannedPathRecord readPathFile(const std::string& file);

}  // namespace stp
