#pragma once

// Private to the stp CLI: what `stp plan` and `stp serve` share: the request and its options
// (declared once on CLI11), one planning run and what it measured, the mission a solved run
// describes, its files as text, and the summary of `stp plan --json`.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "CommandLine.hpp"
#include "io/Json.hpp"
#include "stp/grid/ElevationGrid.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/GeodeticTransform.hpp"
#include "stp/io/MissionExport.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "stp/safety/MissionWaypoints.hpp"
#include "stp/sim/WindAwareLimits.hpp"
#include "stp/surfaces/SafetyMap.hpp"
#include "stp/surfaces/SurfaceParameters.hpp"

namespace stp::cli {

/// A loiter centre as given [m] and its direction.
struct CentreArg {
  double x = 0.0;
  double y = 0.0;
  LoiterDirection direction = LoiterDirection::kCounterClockwise;
};

/// What the mission's files are made with. The step and the tolerance are the CLI's own defaults
/// (the library takes them as arguments); the rest are the library's.
struct OutputRequest {
  std::string dir;                 ///< `stp plan --out`; empty: no files
  double step = 10.0;              ///< CSV / GeoJSON / KML sample spacing [m]
  double waypointTolerance = 2.0;  ///< largest distance of the path to the mission's chords [m]
  HeightReference heights = HeightReference::kDem;
  std::string demVerticalCrs;  ///< the DEM's vertical datum when the file does not say
  double cruiseSpeed = MissionDescription{}.cruiseSpeed;  ///< [m/s], written into mission.plan
};

/// A DEM as the commands read it: its grid, or the two terrains of a conservative reprojection
/// (readReprojectedElevation).
struct DemTerrain {
  /// The DEM; reprojected, the terrain at or above the ground: the one pictures, clearance reports
  /// and mission heights use (never below the ground, so heights above it are never overstated).
  std::shared_ptr<const ElevationGrid> upper;
  /// The same grid, or reprojected the terrain at or below the ground.
  std::shared_ptr<const ElevationGrid> lower;
  /// The reprojection applied (its target CRS resolved: auto becomes the zone's EPSG code).
  std::optional<ReprojectOptions> reprojection;
  /// SafetyMap(upper, lower, parameters): floor layers from upper, ceiling layers from lower.
  SafetyMap safetyMap(const SurfaceParameters& parameters) const;
};

/// How the DEM is read: `--window`, `--allow-vrt`, `--reproject` and `--resolution` (stp info,
/// plan, serve, surfaces).
struct DemReadRequest {
  /// --window: only these cells [m, in the DEM's CRS, or the target CRS with --reproject]
  std::optional<Bounds> window;
  bool allowVrt = false;             ///< --allow-vrt: a VRT mosaic may be opened (its sources checked)
  std::optional<std::string> crs;    ///< --reproject: auto or a metric CRS
  std::optional<double> resolution;  ///< --resolution [m]
  RasterReadOptions options() const;
  /// The reprojection asked for, if any. Throws UsageError when only one of --reproject and
  /// --resolution is given, or the resolution is not > 0.
  std::optional<ReprojectOptions> reprojection() const;
  /// The grid the DEM is read onto, whole: the raster's, or the reprojected one (without pixels).
  RasterDescription describe(const std::string& path, const RasterReadOptions& options) const;
  /// Reads the DEM under `options` (from options(), perhaps with another window).
  DemTerrain read(const std::string& path, const RasterReadOptions& options) const;
};

/// "NAME (AUTH) at G m cells, conservatively (...)": what a DEM was reprojected to, for reports.
std::string reprojectionText(const ReprojectOptions& reprojection, const GridGeometry& grid);

/// "XMIN,YMIN,XMAX,YMAX" [m]; UsageError unless four finite numbers with XMIN < XMAX, YMIN < YMAX.
Bounds parseWindow(const std::string& text);

/// Declares --window, --allow-vrt, --reproject and --resolution into `read`.
void declareDemReadOptions(CLI::App& app, DemReadRequest& read);

/// What one planning run is asked to do, in the library's types and units; the defaults are the
/// library's.
struct PlanRequest {
  std::string dem;
  DemReadRequest read;
  /// --window-margin: the room for detours around the start and goal circles when stp plan
  /// chooses the window itself; default max(1000 m, half the distance between the centres).
  std::optional<double> windowMargin;
  CentreArg start;
  CentreArg goal;
  bool relative = false;  ///< the centres are offsets from the map centre
  bool snap = false;      ///< an invalid centre is replaced by the nearest valid one
  SurfaceParameters surfaces;
  DubinsAirplaneLimits limits;  ///< turnRadius: the loiter radius unless --turn-radius
  PlannerOptions options;
  /// With --airspeed, --max-bank-deg or --wind-max: the limits derived for them, which `limits`
  /// and `surfaces.loiterRadius` then follow (see resolvePlanningOptions).
  std::optional<WindAwareLimits> windAware;
  PlanBudget budget;
  OutputRequest output;
  bool progress = false;
  bool json = false;
};

/// The planning options the request is derived from rather than filled by (resolvePlanningOptions).
struct PlanningArgs {
  std::optional<double> turnRadius;  ///< [m]; default: the loiter radius
  std::optional<double> airspeed;    ///< [m/s]
  std::optional<double> maxBank;     ///< [rad]
  std::optional<double> windMax;     ///< [m/s]
  std::optional<double> controlReserve;
  // Whether these were given: the wind-aware limits decide them otherwise.
  const CLI::Option* loiterRadiusOption = nullptr;
  const CLI::Option* cruiseSpeedOption = nullptr;
};

/// Declares the layer, planner, budget, aircraft, wind-aware and tracking-margin options of
/// `stp plan` on `app`, into `request` and `args`.
void declarePlanningOptions(CLI::App& app, PlanRequest& request, PlanningArgs& args);

/// Declares the options the mission's files are made with (sample step, waypoint tolerance,
/// heights, cruise speed) into `output` (and whether --cruise-speed was given into `args`).
void declareExportOptions(CLI::App& app, OutputRequest& output, PlanningArgs& args);

/// After parsing: the turn radius (default: the loiter radius) and, with any of --airspeed,
/// --max-bank-deg, --wind-max or --control-reserve, the wind-aware limits into `request`.
/// Throws InvalidArgumentError for a negative tracking margin and as the wind-aware limits do.
void resolvePlanningOptions(const PlanningArgs& args, PlanRequest& request);

/// Throws UsageError when a parsed export option is out of range.
void checkExportOptions(const OutputRequest& output);

/// Height above the terrain along the path, every metre and at the end [m].
struct Clearance {
  double min = 0.0;
  double max = 0.0;
};

Clearance clearanceAlong(const FlightPath& path, const ElevationGrid& dem);

/// The part of the DEM a run read, when it did not read it whole.
struct DemWindow {
  GridGeometry raster;  ///< the whole raster
  GridGeometry read;    ///< the cells read
  bool chosen = false;  ///< chosen by stp plan (the raster is too large to read whole), else --window
  std::string reason;   ///< how it was chosen, for the report
};

/// The window stp plan reads from a raster too large to read whole: the box around both loiter
/// circles (centres +- R), widened by `margin` for detours and by the halo the layers need to be
/// exact there, d_max + R + 5 cells (see the README's "Windowed reading and VRT mosaics").
/// `reason` says so in numbers.
Bounds chooseWindow(double startX, double startY, double goalX, double goalY, double margin,
                    const SurfaceParameters& surfaces, double cellSize, std::string& reason);

/// Everything one run made and measured.
struct PlanRun {
  /// The DEM, or the upper terrain of a reprojection (DemTerrain::upper).
  std::shared_ptr<const ElevationGrid> dem;
  /// The same grid, or the lower terrain of a reprojection.
  std::shared_ptr<const ElevationGrid> lowerDem;
  std::optional<ReprojectOptions> reprojection;
  std::optional<DemWindow> window;             ///< set when the DEM was not read whole
  std::optional<GeodeticTransform> transform;  ///< with files: to WGS 84 in the requested heights
  std::shared_ptr<const SafetyMap> map;
  Loiter start;
  PlanResult result;
  std::optional<Clearance> clearance;  ///< solved runs
  /// Solved runs with files: the mission the files describe, and its certified waypoints.
  std::optional<MissionDescription> mission;
  std::optional<MissionWaypoints> waypoints;
};

/// After a solved plan: the clearance along the path, and, when `run.transform` is set, the
/// mission and its band-safe waypoints.
void describeSolvedRun(const PlanRequest& request, PlanRun& run);

/// The summary of the run as JSON (`stp plan --json`, summary.json, `stp serve`'s plans).
/// `describeFiles`: the files' parameters and `files` (their names) are part of it.
util::Json summaryJson(const PlanRequest& request, const PlanRun& run, bool describeFiles,
                       const std::vector<std::string>& files);

/// The wind-aware limits as `stp plan --json` reports them (angles in degrees, speeds in m/s,
/// lengths in m).
util::Json windAwareLimitsJson(const WindAwareLimits& limits);

/// The mission's text files, in the order they are written and listed.
const std::vector<std::string>& missionTextFileNames();

/// The text of the mission file `name` (one of missionTextFileNames) of a run with a mission.
/// Throws InvalidArgumentError for another name.
std::string missionFileText(const std::string& name, const PlanRequest& request, const PlanRun& run);

}  // namespace stp::cli
