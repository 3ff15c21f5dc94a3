#include "Planning.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

#include "stp/Heading.hpp"
#include "stp/io/PathFile.hpp"

namespace stp::cli {
namespace {

std::vector<std::pair<std::string, PlannerKind>> plannerChoices() {
  std::vector<std::pair<std::string, PlannerKind>> choices;
  for (const PlannerKind kind : kPlannerKinds) choices.emplace_back(toString(kind), kind);
  return choices;
}

util::Json loiterJson(const Loiter& loiter) {
  return {{"x", loiter.centreX},
          {"y", loiter.centreY},
          {"altitude", loiter.altitude},
          {"radius", loiter.radius},
          {"direction", toString(loiter.direction)}};
}

/// The lossless record of the run's path, its loiters, limits, band and DEM.
PlannedPathRecord pathRecord(const PlanRequest& request, const PlanRun& run) {
  PlannedPathRecord record;
  record.path = run.mission->path;
  record.start = run.mission->start;
  record.goal = run.mission->goal;
  record.limits = run.mission->limits;
  record.band = request.surfaces;
  record.dem = PlannedDem::of(request.dem, run.dem->geometry(), run.transform->demCrsName());
  record.dem.reprojection = run.reprojection;
  record.trackingMargin = request.options.trackingMargin;
  record.windEnvelope = request.options.windEnvelope;
  return record;
}

/// The wind-aware limits of --airspeed, --max-bank-deg and --wind-max (with the aircraft's
/// air-relative --climb-deg / --descent-deg) into the request: the derived turn radius, climb and
/// descent angles and loiter radius. An explicit --turn-radius or --loiter-radius below the derived
/// one is refused (InvalidArgumentError); a larger one is used as given. Without --loiter-radius the
/// loiter radius is the larger of the derived one and the turn radius; without --cruise-speed the
/// mission's cruise speed is the airspeed.
void applyWindAwareLimits(const PlanningArgs& a, PlanRequest& r) {
  WindEnvelope envelope;
  envelope.aircraft.airspeed = a.airspeed.value_or(envelope.aircraft.airspeed);
  envelope.aircraft.maxBank = a.maxBank.value_or(envelope.aircraft.maxBank);
  envelope.aircraft.maxClimbAngle = r.limits.maxClimbAngle;
  envelope.aircraft.maxDescentAngle = r.limits.maxDescentAngle;
  envelope.maxWindSpeed = a.windMax.value_or(0.0);
  envelope.controlReserve = a.controlReserve.value_or(envelope.controlReserve);
  const WindAwareLimits derived = deriveWindAwareLimits(envelope);
  auto atLeast = [&derived](double value, double minimum, const char* flag) {
    if (!(value >= minimum)) {
      std::ostringstream message;
      message << std::fixed << std::setprecision(2) << flag << " " << value
              << " m is below the wind-aware minimum " << minimum << " m for an airspeed of "
              << derived.envelope.aircraft.airspeed << " m/s, a bank limit of "
              << derived.envelope.aircraft.maxBank * 180.0 / kPi << " deg and wind up to "
              << derived.envelope.maxWindSpeed << " m/s";
      throw InvalidArgumentError(message.str());
    }
  };
  r.limits.turnRadius = derived.limits.turnRadius;
  if (a.turnRadius) {
    atLeast(*a.turnRadius, derived.limits.turnRadius, "--turn-radius");
    r.limits.turnRadius = *a.turnRadius;
  }
  r.limits.maxClimbAngle = derived.limits.maxClimbAngle;
  r.limits.maxDescentAngle = derived.limits.maxDescentAngle;
  if (a.loiterRadiusOption->count() > 0) {
    atLeast(r.surfaces.loiterRadius, derived.loiterRadius, "--loiter-radius");
  } else {
    r.surfaces.loiterRadius = std::max(derived.loiterRadius, r.limits.turnRadius);
  }
  if (a.cruiseSpeedOption->count() == 0) r.output.cruiseSpeed = derived.envelope.aircraft.airspeed;
  r.options.windEnvelope = envelope;
  r.windAware = derived;
}

}  // namespace

RasterReadOptions DemReadRequest::options() const {
  RasterReadOptions options;
  options.window = window;
  options.allowVrt = allowVrt;
  return options;
}

std::optional<ReprojectOptions> DemReadRequest::reprojection() const {
  if (crs.has_value() != resolution.has_value()) {
    throw UsageError(crs ? "--reproject needs --resolution M (the target cell size in metres)"
                         : "--resolution is the cell size of --reproject; give both");
  }
  if (!crs) return std::nullopt;
  if (!(*resolution > 0.0)) throw UsageError("--resolution must be positive [m]");
  if (crs->empty()) throw UsageError("--reproject expects auto or a metric CRS such as EPSG:32632");
  return ReprojectOptions{*crs, *resolution};
}

RasterDescription DemReadRequest::describe(const std::string& path, const RasterReadOptions& options) const {
  if (const auto reproject = reprojection()) return describeReprojectedElevation(path, *reproject, options);
  return describeElevationRaster(path, options);
}

DemTerrain DemReadRequest::read(const std::string& path, const RasterReadOptions& options) const {
  DemTerrain terrain;
  const auto reproject = reprojection();
  if (!reproject) {
    terrain.upper = std::make_shared<const ElevationGrid>(readElevationGrid(path, options));
    terrain.lower = terrain.upper;
    return terrain;
  }
  TerrainEnvelope envelope = readReprojectedElevation(path, *reproject, options);
  terrain.reprojection = reproject;
  if (reproject->targetCrs == "auto") {
    const CrsDescription chosen = describeCrs(envelope.geometry().crsWkt());
    if (!chosen.authority.empty()) terrain.reprojection->targetCrs = chosen.authority;
  }
  terrain.upper = std::make_shared<const ElevationGrid>(std::move(envelope.upper));
  terrain.lower = std::make_shared<const ElevationGrid>(std::move(envelope.lower));
  return terrain;
}

SafetyMap DemTerrain::safetyMap(const SurfaceParameters& parameters) const {
  return SafetyMap(*upper, *lower, parameters);
}

std::string reprojectionText(const ReprojectOptions& reprojection, const GridGeometry& grid) {
  const CrsDescription crs = describeCrs(grid.crsWkt());
  std::ostringstream out;
  out << crs.name << (crs.authority.empty() ? "" : " (" + crs.authority + ")") << " at "
      << formatNumber(reprojection.resolution)
      << " m cells, conservatively (D- from the max, D+ from the min of the source samples about each cell)";
  return out.str();
}

Bounds parseWindow(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, ',')) parts.push_back(part);
  if (parts.size() != 4 || text.back() == ',') {
    throw UsageError("--window expects XMIN,YMIN,XMAX,YMAX [m], got '" + text + "'");
  }
  const Bounds box{parseNumber(parts[0], "--window XMIN"), parseNumber(parts[1], "--window YMIN"),
                   parseNumber(parts[2], "--window XMAX"), parseNumber(parts[3], "--window YMAX")};
  if (!(box.minX < box.maxX) || !(box.minY < box.maxY)) {
    throw UsageError("--window expects XMIN < XMAX and YMIN < YMAX, got '" + text + "'");
  }
  return box;
}

void declareDemReadOptions(CLI::App& app, DemReadRequest& read) {
  addValue(
      app, "window", "XMIN,YMIN,XMAX,YMAX",
      "read only this box of the DEM [m, DEM CRS; with --reproject, its CRS], widened to whole cells and "
      "clipped to the DEM",
      [&read](const std::string& text) { read.window = parseWindow(text); });
  addFlag(app, "allow-vrt", read.allowVrt,
          "the DEM may be a VRT mosaic (its sources must be local files of the allowed formats)");
  addText(app, "reproject", read.crs, "auto|CRS",
          "read a DEM in another CRS (e.g. geographic, EPSG:4326) onto a metric grid: auto (the UTM zone of "
          "its centre) or a projected CRS in metres such as EPSG:32632; conservative (D- from the max, D+ "
          "from the min of the source samples about each cell); needs --resolution; --window is then in "
          "this CRS");
  addNumber(app, "resolution", read.resolution, "M", "cell size of the --reproject grid [m]");
}

Bounds chooseWindow(double startX, double startY, double goalX, double goalY, double margin,
                    const SurfaceParameters& surfaces, double cellSize, std::string& reason) {
  // The layers at a point depend on the terrain within d_max (the offset surfaces), the loiter
  // test's ring within R + sqrt(2) g and, for the bilinear floor, two 3 x 3 maxima (2 sqrt(2) g):
  // d_max + R + 5 g covers all three with a cell to spare.
  const double halo = surfaces.maxClearance + surfaces.loiterRadius + 5.0 * cellSize;
  const double reach = surfaces.loiterRadius + margin + halo;
  std::ostringstream why;
  why << std::fixed << std::setprecision(1) << "around the start and goal circles (R "
      << surfaces.loiterRadius << " m) + " << margin << " m for detours + " << halo
      << " m of layer halo (d_max " << surfaces.maxClearance << " + R " << surfaces.loiterRadius
      << " + 5 cells)";
  reason = why.str();
  return {std::min(startX, goalX) - reach, std::min(startY, goalY) - reach, std::max(startX, goalX) + reach,
          std::max(startY, goalY) + reach};
}

void declarePlanningOptions(CLI::App& app, PlanRequest& r, PlanningArgs& a) {
  addNumber(app, "budget", r.budget.seconds, "SECONDS", "planning time");
  addInteger(app, "seed", r.options.seed, 0, 1LL << 62, "random seed");
  addInteger(app, "iterations", r.budget.maxIterations, 0, 1LL << 40,
             "stop after N planner iterations (0: no limit); with --seed, repeatable");
  std::string planners;
  for (const std::string& name : SafePlanner::availablePlanners())
    planners += (planners.empty() ? "" : ", ") + name;
  addChoice(app, "planner", r.options.planner, "NAME", "one of " + planners, plannerChoices());
  addNumber(app, "min-clearance", r.surfaces.minClearance, "M", "minimum distance to terrain");
  addNumber(app, "max-clearance", r.surfaces.maxClearance, "M", "maximum distance to terrain");
  a.loiterRadiusOption =
      addNumber(app, "loiter-radius", r.surfaces.loiterRadius, "M", "loiter circle radius");
  addNumber(app, "turn-radius", a.turnRadius, "M", "minimum turn radius (default: the loiter radius)");
  addDegrees(app, "climb-deg", r.limits.maxClimbAngle, "steepest climb");
  addDegrees(app, "descent-deg", r.limits.maxDescentAngle, "steepest descent");
  // Any of the three asks for wind-aware limits; the others then take the aircraft defaults.
  const AircraftParameters aircraft;
  addNumber(app, "airspeed", a.airspeed, "M/S",
            "wind-aware limits: airspeed (default " + formatNumber(aircraft.airspeed) +
                "); derives the turn radius, loiter radius and ground climb/descent angles (from "
                "--climb-deg/--descent-deg as air-relative angles) flyable in any wind up to --wind-max");
  addDegrees(app, "max-bank-deg", a.maxBank,
             "wind-aware limits: bank limit (default " + formatNumber(aircraft.maxBank * 180.0 / kPi) + ")");
  addNumber(app, "wind-max", a.windMax, "M/S",
            "wind-aware limits: steady wind bound from any direction (default 0)");
  addNumber(app, "control-reserve", a.controlReserve, "R",
            "wind-aware limits: share in [0, 1) of the bank (tan) and climb rate left to guidance (default " +
                formatNumber(WindEnvelope{}.controlReserve) +
                "; 0.2 measured enough for the default aircraft with 1 m/s gusts, README)");
  addNumber(app, "tracking-margin", r.options.trackingMargin, "M",
            "plan in the band shrunk by M above D- and below D+; audit against the whole band (8 measured "
            "enough for the default aircraft, --wind-max 8, --control-reserve 0.2 and 1 m/s gusts, README)");
}

void declareExportOptions(CLI::App& app, OutputRequest& o, PlanningArgs& a) {
  addNumber(app, "step", o.step, "M", "CSV / GeoJSON / KML sample spacing along the path");
  addNumber(app, "waypoint-tolerance", o.waypointTolerance, "M",
            "largest distance of the true path to the mission's chords");
  addChoice(app, "vertical-datum", o.heights, "REF",
            "heights in the files: dem (the DEM's own), egm96 or ellipsoid",
            {{"dem", HeightReference::kDem},
             {"egm96", HeightReference::kEgm96},
             {"ellipsoid", HeightReference::kEllipsoid}});
  addText(app, "dem-vertical-crs", o.demVerticalCrs, "DEF",
          "the DEM's vertical datum when the file does not say (e.g. EPSG:5728)");
  a.cruiseSpeedOption = addNumber(app, "cruise-speed", o.cruiseSpeed, "M/S",
                                  "cruise speed written into mission.plan (--airspeed when given)");
}

void resolvePlanningOptions(const PlanningArgs& a, PlanRequest& r) {
  r.limits.turnRadius = a.turnRadius.value_or(r.surfaces.loiterRadius);
  if (!(r.options.trackingMargin >= 0.0)) {
    throw InvalidArgumentError("--tracking-margin must be >= 0 m, got " +
                               formatNumber(r.options.trackingMargin));
  }
  if (a.airspeed || a.maxBank || a.windMax || a.controlReserve) applyWindAwareLimits(a, r);
}

void checkExportOptions(const OutputRequest& o) {
  if (!(o.step > 0.0)) throw UsageError("--step must be positive");
  if (!(o.waypointTolerance > 0.0)) throw UsageError("--waypoint-tolerance must be positive");
  if (!(o.cruiseSpeed > 0.0)) throw UsageError("--cruise-speed must be positive");
}

Clearance clearanceAlong(const FlightPath& path, const ElevationGrid& dem) {
  Clearance c{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const auto steps = static_cast<std::size_t>(std::ceil(path.length()));
  for (std::size_t i = 0; i <= steps; ++i) {
    const DubinsState p = path.stateAt(std::min(path.length(), static_cast<double>(i)));
    const double above = p.z - dem.height(p.x, p.y);
    c.min = std::min(c.min, above);
    c.max = std::max(c.max, above);
  }
  return c;
}

void describeSolvedRun(const PlanRequest& request, PlanRun& run) {
  run.clearance = clearanceAlong(run.result.path, *run.dem);
  if (!run.transform) return;
  MissionDescription mission;
  mission.path = run.result.path;
  mission.start = run.start;
  mission.goal = run.result.goal;
  mission.limits = request.limits;
  mission.minClearance = request.surfaces.minClearance;
  mission.maxClearance = request.surfaces.maxClearance;
  mission.homeHeight = run.dem->height(run.start.centreX, run.start.centreY);
  mission.cruiseSpeed = request.output.cruiseSpeed;
  mission.source = std::filesystem::path(request.dem).filename().string();
  run.waypoints = bandSafeWaypoints(mission.path, *run.map, request.output.waypointTolerance);
  mission.waypoints = run.waypoints->waypoints;
  mission.waypointTolerance = request.output.waypointTolerance;
  run.mission = std::move(mission);
}

util::Json summaryJson(const PlanRequest& request, const PlanRun& run, bool describeFiles,
                       const std::vector<std::string>& files) {
  const PlanResult& result = run.result;
  util::Json json;
  json["status"] = toString(result.status);
  json["message"] = result.diagnostics.message;
  json["planner"] = toString(result.planner);
  json["dem"] = request.dem;
  if (run.reprojection) {
    json["reprojection"] = {{"target_crs", run.reprojection->targetCrs},
                            {"resolution_m", run.reprojection->resolution}};
  }
  if (run.window) {
    const Bounds b = run.window->read.bounds();
    json["window"] = {{"xmin", b.minX},
                      {"ymin", b.minY},
                      {"xmax", b.maxX},
                      {"ymax", b.maxY},
                      {"cols", run.window->read.cols()},
                      {"rows", run.window->read.rows()},
                      {"raster_cols", run.window->raster.cols()},
                      {"raster_rows", run.window->raster.rows()},
                      {"chosen", run.window->chosen},
                      {"reason", run.window->reason}};
  }
  json["start"] = loiterJson(run.start);
  json["goal"] = loiterJson(result.goal);
  json["length_m"] = result.length;
  json["time_to_first_solution_s"] =
      result.timeToFirstSolution ? util::Json(*result.timeToFirstSolution) : util::Json(nullptr);
  json["planning_time_s"] = result.planningTime;
  // null: the query was refused before planning
  json["iterations"] = result.iterations ? util::Json(*result.iterations) : util::Json(nullptr);
  if (result.solved()) {
    json["min_margin_to_min_surface_m"] = result.audit.minLowerMargin;
    json["min_margin_to_max_surface_m"] = result.audit.minUpperMargin;
  }
  if (request.options.trackingMargin > 0.0) json["tracking_margin_m"] = request.options.trackingMargin;
  if (request.windAware) {
    json["wind_aware_limits"] = windAwareLimitsJson(*request.windAware);
    json["turn_radius_m"] = request.limits.turnRadius;
    json["loiter_radius_m"] = request.surfaces.loiterRadius;
  }
  if (run.clearance) {
    json["min_height_above_terrain_m"] = run.clearance->min;
    json["max_height_above_terrain_m"] = run.clearance->max;
  }
  if (run.transform) {
    const GeodeticTransform& t = *run.transform;
    json["horizontal_crs"] = t.demCrsName();
    json["dem_vertical_datum"] = t.demVerticalDatum().empty() ? "not declared" : t.demVerticalDatum();
    json["export_height_reference"] = toString(t.target());
    json["export_height_datum"] = t.heightLabel();
    const GeodeticPoint p = t.toWgs84(run.start.centreX, run.start.centreY, run.start.altitude);
    if (const auto n = GeodeticTransform::egm96Undulation(p.longitude, p.latitude))
      json["egm96_undulation_at_start_m"] = *n;
  }
  if (describeFiles) {
    if (!request.output.dir.empty()) json["out"] = request.output.dir;
    json["csv_step_m"] = request.output.step;
    json["waypoint_tolerance_m"] = request.output.waypointTolerance;
    if (run.waypoints) {
      json["mission_items"] = run.waypoints->waypoints.size() + 1;  // + the goal loiter
      json["mission_max_deviation_m"] = run.waypoints->maxDeviation;
      json["mission_min_margin_to_min_surface_m"] = run.waypoints->minLowerMargin;
      json["mission_min_margin_to_max_surface_m"] = run.waypoints->minUpperMargin;
    }
    json["files"] = files;
  }
  return json;
}

util::Json windAwareLimitsJson(const WindAwareLimits& w) {
  const AircraftParameters& aircraft = w.envelope.aircraft;
  return {{"airspeed_mps", aircraft.airspeed},
          {"max_bank_deg", aircraft.maxBank * 180.0 / kPi},
          {"air_climb_deg", aircraft.maxClimbAngle * 180.0 / kPi},
          {"air_descent_deg", aircraft.maxDescentAngle * 180.0 / kPi},
          {"max_wind_mps", w.envelope.maxWindSpeed},
          {"control_reserve", w.envelope.controlReserve},
          {"max_ground_speed_mps", w.maxGroundSpeed()},
          {"turn_radius_m", w.limits.turnRadius},
          {"max_climb_deg", w.limits.maxClimbAngle * 180.0 / kPi},
          {"max_descent_deg", w.limits.maxDescentAngle * 180.0 / kPi},
          {"loiter_radius_m", w.loiterRadius}};
}

const std::vector<std::string>& missionTextFileNames() {
  static const std::vector<std::string> names{"path.json", "path.csv",     "path.geojson",
                                              "path.kml",  "mission.plan", "mission.waypoints"};
  return names;
}

std::string missionFileText(const std::string& name, const PlanRequest& request, const PlanRun& run) {
  if (!run.mission || !run.transform) throw InvalidArgumentError("the run has no mission to write");
  if (name == "path.json") return pathJson(pathRecord(request, run));
  if (name == "path.csv") return pathCsv(run.result.path, request.output.step);
  if (name == "path.geojson") return pathGeoJson(*run.mission, *run.transform, request.output.step);
  if (name == "path.kml") return pathKml(*run.mission, *run.transform, request.output.step);
  if (name == "mission.plan") return qgcPlan(*run.mission, *run.transform);
  if (name == "mission.waypoints") return mavlinkWaypointList(*run.mission, *run.transform);
  throw InvalidArgumentError("no mission file is called '" + name + "'");
}

}  // namespace stp::cli
