// stp plan: the request from the command line, the planning run and what it measured, the files
// it writes, and the report.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "Commands.hpp"
#include "OutputPaths.hpp"
#include "ProgressBar.hpp"
#include "io/Json.hpp"
#include "render/MissionPictures.hpp"
#include "render/PngWriter.hpp"
#include "stp/Heading.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/GeodeticTransform.hpp"
#include "stp/io/MissionExport.hpp"
#include "stp/io/PathFile.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "stp/safety/MissionWaypoints.hpp"
#include "stp/sim/WindAwareLimits.hpp"

namespace stp::cli {
namespace {

// --- The request ----------------------------------------------------------------------------

/// A loiter centre as given [m] and its direction.
struct CentreArg {
  double x = 0.0;
  double y = 0.0;
  LoiterDirection direction = LoiterDirection::kCounterClockwise;
};

/// "X,Y" or "X,Y,cw|ccw" [m].
CentreArg parseCentre(const std::string& text, const std::string& what) {
  CentreArg centre;
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, ',')) parts.push_back(part);
  if (parts.size() < 2 || parts.size() > 3)
    throw UsageError(what + " expects X,Y or X,Y,cw|ccw, got '" + text + "'");
  centre.x = parseNumber(parts[0], what + " X");
  centre.y = parseNumber(parts[1], what + " Y");
  if (parts.size() == 3) {
    if (parts[2] == "cw") {
      centre.direction = LoiterDirection::kClockwise;
    } else if (parts[2] != "ccw") {
      throw UsageError(what + ": the direction must be cw or ccw, got '" + parts[2] + "'");
    }
  }
  return centre;
}

/// What the files of `--out DIR` are made with. The step and the tolerance are the CLI's own
/// defaults (the library takes them as arguments); the rest are the library's.
struct OutputRequest {
  std::string dir;                 ///< empty: no files
  double step = 10.0;              ///< CSV / GeoJSON / KML sample spacing [m]
  double waypointTolerance = 2.0;  ///< largest distance of the path to the mission's chords [m]
  HeightReference heights = HeightReference::kDem;
  std::string demVerticalCrs;  ///< the DEM's vertical datum when the file does not say
  double cruiseSpeed = MissionDescription{}.cruiseSpeed;  ///< [m/s], written into mission.plan
};

/// What one `stp plan` run is asked to do, in the library's types and units; the defaults are
/// the library's.
struct PlanRequest {
  std::string dem;
  CentreArg start;
  CentreArg goal;
  bool relative = false;  ///< the centres are offsets from the map centre
  bool snap = false;      ///< an invalid centre is replaced by the nearest valid one
  SurfaceParameters surfaces;
  DubinsAirplaneLimits limits;  ///< turnRadius: the loiter radius unless --turn-radius
  PlannerOptions options;
  /// With --airspeed, --max-bank-deg or --wind-max: the limits derived for them, which `limits`
  /// and `surfaces.loiterRadius` then follow (see planRequest).
  std::optional<WindAwareLimits> windAware;
  PlanBudget budget;
  OutputRequest output;
  bool progress = false;
  bool json = false;
};

/// The command line of `stp plan`: the request's fields the options fill one to one, and the
/// values the request is derived from.
struct PlanArgs {
  PlanRequest request;
  std::optional<CentreArg> start;
  std::optional<CentreArg> goal;
  std::optional<double> turnRadius;  ///< [m]; default: the loiter radius
  std::optional<double> airspeed;    ///< [m/s]
  std::optional<double> maxBank;     ///< [rad]
  std::optional<double> windMax;     ///< [m/s]
  std::optional<double> controlReserve;
  // Whether these were given: the wind-aware limits decide them otherwise.
  const CLI::Option* loiterRadiusOption = nullptr;
  const CLI::Option* cruiseSpeedOption = nullptr;
};

std::vector<std::pair<std::string, PlannerKind>> plannerChoices() {
  std::vector<std::pair<std::string, PlannerKind>> choices;
  for (const PlannerKind kind : kPlannerKinds) choices.emplace_back(toString(kind), kind);
  return choices;
}

std::string outputFileNames();

void declarePlanArgs(CLI::App& app, PlanArgs& a) {
  PlanRequest& r = a.request;
  addPositional(app, "DEM", r.dem, "elevation raster");
  addValue(app, "start", "X,Y[,DIR]", "start loiter centre [m, DEM CRS] and direction (ccw default)",
           [&a](const std::string& text) { a.start = parseCentre(text, "--start"); });
  addValue(app, "goal", "X,Y", "goal loiter centre [m, DEM CRS]; either direction may be joined",
           [&a](const std::string& text) { a.goal = parseCentre(text, "--goal"); });
  addFlag(app, "relative", r.relative, "--start/--goal are offsets from the map centre [m]");
  addFlag(app, "snap", r.snap, "use the nearest valid loiter centre when a centre is not valid");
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
                formatNumber(WindEnvelope{}.controlReserve) + ")");
  addNumber(app, "tracking-margin", r.options.trackingMargin, "M",
            "plan in the band shrunk by M above D- and below D+; audit against the whole band");
  addText(app, "out", r.output.dir, "DIR", "write " + outputFileNames() + " into DIR (created)");
  addNumber(app, "step", r.output.step, "M", "CSV / GeoJSON / KML sample spacing along the path");
  addNumber(app, "waypoint-tolerance", r.output.waypointTolerance, "M",
            "largest distance of the true path to the mission's chords");
  addChoice(app, "vertical-datum", r.output.heights, "REF",
            "heights in the files: dem (the DEM's own), egm96 or ellipsoid",
            {{"dem", HeightReference::kDem},
             {"egm96", HeightReference::kEgm96},
             {"ellipsoid", HeightReference::kEllipsoid}});
  addText(app, "dem-vertical-crs", r.output.demVerticalCrs, "DEF",
          "the DEM's vertical datum when the file does not say (e.g. EPSG:5728)");
  a.cruiseSpeedOption = addNumber(app, "cruise-speed", r.output.cruiseSpeed, "M/S",
                                  "cruise speed written into mission.plan (--airspeed when given)");
  addFlag(app, "progress", r.progress, "show progress on stderr even when it is not a terminal");
  addFlag(app, "json", r.json, "print a machine-readable JSON summary");
}

/// The wind-aware limits of --airspeed, --max-bank-deg and --wind-max (with the aircraft's
/// air-relative --climb-deg / --descent-deg) into the request: the derived turn radius, climb and
/// descent angles and loiter radius. An explicit --turn-radius or --loiter-radius below the derived
/// one is refused (InvalidArgumentError); a larger one is used as given. Without --loiter-radius the
/// loiter radius is the larger of the derived one and the turn radius; without --cruise-speed the
/// mission's cruise speed is the airspeed.
void applyWindAwareLimits(const PlanArgs& a, PlanRequest& r) {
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

/// The request from a parsed command line; UsageError when it is incomplete or out of range.
PlanRequest planRequest(const PlanArgs& a) {
  PlanRequest r = a.request;
  if (!a.start || !a.goal) throw UsageError("--start X,Y[,cw|ccw] and --goal X,Y are required");
  r.start = *a.start;
  r.goal = *a.goal;
  r.limits.turnRadius = a.turnRadius.value_or(r.surfaces.loiterRadius);
  if (!(r.options.trackingMargin >= 0.0)) {
    throw InvalidArgumentError("--tracking-margin must be >= 0 m, got " +
                               formatNumber(r.options.trackingMargin));
  }
  if (a.airspeed || a.maxBank || a.windMax || a.controlReserve) applyWindAwareLimits(a, r);
  if (!(r.output.step > 0.0)) throw UsageError("--step must be positive");
  if (!(r.output.waypointTolerance > 0.0)) throw UsageError("--waypoint-tolerance must be positive");
  if (!(r.output.cruiseSpeed > 0.0)) throw UsageError("--cruise-speed must be positive");
  return r;
}

// --- The planning run and its measurements --------------------------------------------------

/// Height above the terrain along the path, every metre and at the end [m].
struct Clearance {
  double min = 0.0;
  double max = 0.0;
};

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

Loiter loiterFor(const SafePlanner& planner, CentreArg c, bool relative, bool snap) {
  if (relative) {
    c.x += planner.map().geometry().centreX();
    c.y += planner.map().geometry().centreY();
  }
  try {
    return planner.makeLoiter(c.x, c.y, c.direction);
  } catch (const LoiterPlacementError& e) {
    if (snap && e.nearestValid()) return *e.nearestValid();
    throw;
  }
}

/// Everything one run made and measured.
struct PlanRun {
  explicit PlanRun(ElevationGrid grid) : dem(std::move(grid)) {}

  ElevationGrid dem;
  std::optional<GeodeticTransform> transform;  ///< with --out: to WGS 84 in the requested heights
  std::shared_ptr<const SafetyMap> map;
  Loiter start;
  PlanResult result;
  std::optional<Clearance> clearance;  ///< solved runs
  /// Solved runs with --out: the mission the files describe, and its certified waypoints.
  std::optional<MissionDescription> mission;
  std::optional<MissionWaypoints> waypoints;
};

PlanRun planRun(const PlanRequest& request) {
  PlanRun run(readElevationGrid(request.dem));
  const bool wantsFiles = !request.output.dir.empty();
  // Refuse a height conversion PROJ cannot do before spending the planning budget.
  if (wantsFiles)
    run.transform.emplace(run.dem.geometry(), request.output.heights, request.output.demVerticalCrs);

  const bool progress = ProgressBar::wanted(request.progress);
  {
    ProgressBar bar("terrain surfaces", 0.0, progress);
    run.map = std::make_shared<const SafetyMap>(run.dem, request.surfaces);
  }
  const SafePlanner planner(run.map, request.limits, request.options);
  run.start = loiterFor(planner, request.start, request.relative, request.snap);
  const Loiter goal = loiterFor(planner, request.goal, request.relative, request.snap);
  {
    ProgressBar bar("planning", request.budget.seconds, progress);
    PlanCallbacks callbacks;
    callbacks.onImprovedSolution = [&bar](const FlightPath&, double length) {
      std::ostringstream detail;
      detail << std::fixed << std::setprecision(1) << "best path " << length << " m";
      bar.setDetail(detail.str());
    };
    run.result = planner.plan(run.start, goal, request.budget, callbacks);
  }
  if (!run.result.solved()) return run;

  run.clearance = clearanceAlong(run.result.path, run.dem);
  if (wantsFiles) {
    MissionDescription mission;
    mission.path = run.result.path;
    mission.start = run.start;
    mission.goal = run.result.goal;
    mission.limits = request.limits;
    mission.minClearance = request.surfaces.minClearance;
    mission.maxClearance = request.surfaces.maxClearance;
    mission.homeHeight = run.dem.height(run.start.centreX, run.start.centreY);
    mission.cruiseSpeed = request.output.cruiseSpeed;
    mission.source = std::filesystem::path(request.dem).filename().string();
    run.waypoints = bandSafeWaypoints(mission.path, *run.map, request.output.waypointTolerance);
    mission.waypoints = run.waypoints->waypoints;
    mission.waypointTolerance = request.output.waypointTolerance;
    run.mission = std::move(mission);
  }
  return run;
}

// --- The report -----------------------------------------------------------------------------

util::Json loiterJson(const Loiter& loiter) {
  return {{"x", loiter.centreX},
          {"y", loiter.centreY},
          {"altitude", loiter.altitude},
          {"radius", loiter.radius},
          {"direction", toString(loiter.direction)}};
}

/// The run as JSON (stdout with --json, summary.json with --out); `files` are the files written.
std::string summaryJson(const PlanRequest& request, const PlanRun& run,
                        const std::vector<std::string>& files) {
  const PlanResult& result = run.result;
  util::Json json;
  json["status"] = toString(result.status);
  json["message"] = result.diagnostics.message;
  json["planner"] = toString(result.planner);
  json["dem"] = request.dem;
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
    const WindAwareLimits& w = *request.windAware;
    const AircraftParameters& aircraft = w.envelope.aircraft;
    json["wind_aware_limits"] = {{"airspeed_mps", aircraft.airspeed},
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
  if (!request.output.dir.empty()) {
    json["out"] = request.output.dir;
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
  return util::jsonText(json);
}

/// The run as text, for a person.
std::string reportText(const PlanRequest& request, const PlanRun& run,
                       const std::vector<std::string>& files) {
  const PlanResult& result = run.result;
  const Loiter& start = run.start;
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << "start loiter: (" << start.centreX << ", " << start.centreY << ") at " << start.altitude << " m, "
      << toString(start.direction) << "\n";
  out << "goal loiter:  (" << result.goal.centreX << ", " << result.goal.centreY << ") at "
      << result.goal.altitude << " m, " << toString(result.goal.direction) << "\n";
  out << "status:       " << toString(result.status) << " (" << result.diagnostics.message << ")\n";
  if (request.windAware) {
    const WindAwareLimits& w = *request.windAware;
    const AircraftParameters& aircraft = w.envelope.aircraft;
    out << std::setprecision(2) << "limits:       turn radius " << request.limits.turnRadius << " m, climb "
        << request.limits.maxClimbAngle * 180.0 / kPi << " deg, descent "
        << request.limits.maxDescentAngle * 180.0 / kPi << " deg, loiter radius "
        << request.surfaces.loiterRadius << " m\n";
    out << "wind-aware:   airspeed " << aircraft.airspeed
        << " m/s, bank <= " << aircraft.maxBank * 180.0 / kPi << " deg, air climb "
        << aircraft.maxClimbAngle * 180.0 / kPi << " deg, air descent "
        << aircraft.maxDescentAngle * 180.0 / kPi << " deg\n";
    out << "              wind <= " << w.envelope.maxWindSpeed
        << " m/s from any direction (ground speed <= " << w.maxGroundSpeed() << " m/s), "
        << 100.0 * w.envelope.controlReserve
        << " % of the bank and climb rate kept for guidance: minimum radius " << w.limits.turnRadius << " m\n"
        << std::setprecision(1);
  }
  if (request.options.trackingMargin > 0.0) {
    out << "tracking:     planned in the band shrunk by " << request.options.trackingMargin
        << " m; the margins below are to the unshrunk band\n";
  }
  if (result.solved()) {
    out << "length:       " << result.length << " m\n";
    out << std::setprecision(3) << "first path:   " << result.timeToFirstSolution.value_or(0.0)
        << " s; planned " << result.planningTime << " s, " << *result.iterations << " iterations ("
        << toString(result.planner) << ")\n";
    out << std::setprecision(1) << "margin:       >= " << result.audit.minLowerMargin
        << " m above D-, >= " << result.audit.minUpperMargin << " m below D+ (audited every 1 m)\n";
    out << "clearance:    " << run.clearance->min << " - " << run.clearance->max
        << " m above the terrain along the path\n";
  }
  if (run.waypoints) {
    out << std::setprecision(2) << "mission:      " << run.waypoints->waypoints.size() + 1
        << " items, chords within " << run.waypoints->maxDeviation
        << " m of the path, >= " << run.waypoints->minLowerMargin
        << " m above D-, >= " << run.waypoints->minUpperMargin << " m below D+ (certified)\n";
  }
  if (!request.output.dir.empty()) {
    out << "heights:      " << run.transform->heightLabel() << "\n";
    std::string names;
    for (const std::string& name : files) names += (names.empty() ? "" : ", ") + name;
    out << "wrote:        " << request.output.dir << "/" << (files.size() == 1 ? names : "{" + names + "}")
        << "\n";
  }
  return out.str();
}

// --- The files ------------------------------------------------------------------------------

/// One file of `--out DIR` and what writes it from the run to a path.
struct OutputFile {
  const char* name;
  void (*write)(const PlanRequest& request, const PlanRun& run, const std::string& path);
};

constexpr const char* kSummaryFile = "summary.json";

/// The lossless record of the run's path, its loiters, limits, band and DEM.
PlannedPathRecord pathRecord(const PlanRequest& request, const PlanRun& run) {
  PlannedPathRecord record;
  record.path = run.mission->path;
  record.start = run.mission->start;
  record.goal = run.mission->goal;
  record.limits = run.mission->limits;
  record.band = request.surfaces;
  record.dem = PlannedDem::of(request.dem, run.dem.geometry(), run.transform->demCrsName());
  record.trackingMargin = request.options.trackingMargin;
  record.windEnvelope = request.options.windEnvelope;
  return record;
}

/// The mission's files, in the order they are written and listed: written only when the run made
/// a mission (a safe path and --out). summary.json follows them (writeOutputs).
const std::vector<OutputFile>& missionFiles() {
  static const std::vector<OutputFile> files{
      {"path.json", [](const PlanRequest& request, const PlanRun& run,
                       const std::string& path) { writePathFile(path, pathRecord(request, run)); }},
      {"path.csv",
       [](const PlanRequest& request, const PlanRun& run, const std::string& path) {
         writeTextFile(path, pathCsv(run.result.path, request.output.step));
       }},
      {"path.geojson",
       [](const PlanRequest& request, const PlanRun& run, const std::string& path) {
         writeTextFile(path, pathGeoJson(*run.mission, *run.transform, request.output.step));
       }},
      {"path.kml",
       [](const PlanRequest& request, const PlanRun& run, const std::string& path) {
         writeTextFile(path, pathKml(*run.mission, *run.transform, request.output.step));
       }},
      {"mission.plan",
       [](const PlanRequest&, const PlanRun& run, const std::string& path) {
         writeTextFile(path, qgcPlan(*run.mission, *run.transform));
       }},
      {"mission.waypoints",
       [](const PlanRequest&, const PlanRun& run, const std::string& path) {
         writeTextFile(path, mavlinkWaypointList(*run.mission, *run.transform));
       }},
      {"map.png",
       [](const PlanRequest&, const PlanRun& run, const std::string& path) {
         render::MapContent content;
         content.dem = &run.dem;
         content.map = run.map.get();
         content.path = &run.result.path;
         content.start = run.start;
         content.goal = run.result.goal;
         io::writePng(render::renderMissionMap(content), path);
       }},
      {"profile.png",
       [](const PlanRequest&, const PlanRun& run, const std::string& path) {
         io::writePng(render::renderAltitudeProfile(run.dem, *run.map, run.result.path), path);
       }},
  };
  return files;
}

/// Every file `--out DIR` can hold, as the help lists them.
std::string outputFileNames() {
  std::string names;
  for (const OutputFile& file : missionFiles()) names += std::string(file.name) + " ";
  return names + kSummaryFile;
}

/// Writes every file of the run into the output folder and returns their names, summary.json last.
std::vector<std::string> writeOutputs(const PlanRequest& request, const PlanRun& run) {
  const std::vector<OutputFile> files = run.mission ? missionFiles() : std::vector<OutputFile>{};
  std::vector<std::string> names;
  for (const OutputFile& file : files) names.emplace_back(file.name);
  names.push_back(kSummaryFile);

  const std::filesystem::path dir(request.output.dir);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw IoError("cannot create the output folder '" + dir.string() + "': " + error.message());
  for (const OutputFile& file : files) file.write(request, run, (dir / file.name).string());
  writeTextFile((dir / kSummaryFile).string(), summaryJson(request, run, names));
  return names;
}

// --- The command ----------------------------------------------------------------------------

int runPlan(const PlanRequest& request) {
  // A folder we could not write would only be found after the whole planning budget.
  if (!request.output.dir.empty()) checkOutputFolder(request.output.dir);
  const PlanRun run = planRun(request);
  std::vector<std::string> files;
  if (!request.output.dir.empty()) files = writeOutputs(request, run);
  std::cout << (request.json ? summaryJson(request, run, files) : reportText(request, run, files));
  return run.result.solved() ? kExitOk : kExitNoSolution;
}

std::function<int()> declarePlan(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  declarePlanArgs(app, *args);
  return [&app, args] {
    requirePositional(app, "DEM", "expected exactly one DEM file");
    return runPlan(planRequest(*args));
  };
}

}  // namespace

Command planCommand() {
  return {"plan", "plan a safe path between two loiter circles",
          "stp plan DEM --start X,Y[,cw|ccw] --goal X,Y [--out DIR] [options]", &declarePlan};
}

}  // namespace stp::cli
