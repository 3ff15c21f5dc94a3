#include "Planning.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <utility>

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
  return record;
}

}  // namespace

void declarePlanningOptions(CLI::App& app, PlanRequest& r, std::optional<double>& turnRadius) {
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
  addNumber(app, "loiter-radius", r.surfaces.loiterRadius, "M", "loiter circle radius");
  addNumber(app, "turn-radius", turnRadius, "M", "minimum turn radius (default: the loiter radius)");
  addDegrees(app, "climb-deg", r.limits.maxClimbAngle, "steepest climb");
  addDegrees(app, "descent-deg", r.limits.maxDescentAngle, "steepest descent");
}

void declareExportOptions(CLI::App& app, OutputRequest& o) {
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
  addNumber(app, "cruise-speed", o.cruiseSpeed, "M/S", "cruise speed written into mission.plan");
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
