#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "../io/PngWriter.hpp"
#include "../render/MissionPictures.hpp"
#include "../util/Json.hpp"
#include "Commands.hpp"
#include "ProgressBar.hpp"
#include "stp/Heading.hpp"
#include "stp/export/GeodeticTransform.hpp"
#include "stp/export/MissionExport.hpp"
#include "stp/export/MissionWaypoints.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/planner/SafePlanner.hpp"

namespace stp::cli {
namespace {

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

util::Json loiterJson(const Loiter& loiter) {
  return {{"x", loiter.centreX},
          {"y", loiter.centreY},
          {"altitude", loiter.altitude},
          {"radius", loiter.radius},
          {"direction", toString(loiter.direction)}};
}

/// Everything one run knows, for the JSON summary (stdout with --json, summary.json with --out).
struct RunFacts {
  const PlanResult* result = nullptr;
  const Loiter* start = nullptr;
  std::optional<Clearance> clearance;
  const GeodeticTransform* transform = nullptr;
  std::string dem;
  std::string outDir;
  double step = 10.0;
  double tolerance = 2.0;
  std::optional<MissionWaypoints> waypoints;
};

std::string jsonSummary(const RunFacts& f) {
  const PlanResult& result = *f.result;
  util::Json json{{"status", toString(result.status)}, {"message", result.diagnostics.message},
                  {"planner", result.planner},         {"dem", f.dem},
                  {"start", loiterJson(*f.start)},     {"goal", loiterJson(result.goal)},
                  {"length_m", result.length}};
  json["time_to_first_solution_s"] =
      result.timeToFirstSolution ? util::Json(*result.timeToFirstSolution) : util::Json(nullptr);
  json["planning_time_s"] = result.planningTime;
  json["iterations"] = result.iterations;
  if (result.solved()) {
    json["min_margin_to_min_surface_m"] = result.audit.minLowerMargin;
    json["min_margin_to_max_surface_m"] = result.audit.minUpperMargin;
  }
  if (f.clearance) {
    json["min_height_above_terrain_m"] = f.clearance->min;
    json["max_height_above_terrain_m"] = f.clearance->max;
  }
  if (f.transform != nullptr) {
    json["horizontal_crs"] = f.transform->demCrsName();
    json["dem_vertical_datum"] =
        f.transform->demVerticalDatum().empty() ? "not declared" : f.transform->demVerticalDatum();
    json["export_height_reference"] = toString(f.transform->target());
    json["export_height_datum"] = f.transform->heightLabel();
    const GeodeticPoint p = f.transform->toWgs84(f.start->centreX, f.start->centreY, f.start->altitude);
    if (const auto n = GeodeticTransform::egm96Undulation(p.longitude, p.latitude))
      json["egm96_undulation_at_start_m"] = *n;
  }
  if (!f.outDir.empty()) {
    json["out"] = f.outDir;
    json["csv_step_m"] = f.step;
    json["waypoint_tolerance_m"] = f.tolerance;
    if (f.waypoints) {
      json["mission_items"] = f.waypoints->waypoints.size() + 1;  // + the goal loiter
      json["mission_max_deviation_m"] = f.waypoints->maxDeviation;
      json["mission_min_margin_to_min_surface_m"] = f.waypoints->minLowerMargin;
      json["mission_min_margin_to_max_surface_m"] = f.waypoints->minUpperMargin;
    }
    util::Json files = util::Json::array();
    if (result.solved()) {
      for (const char* name : {"path.csv", "path.geojson", "path.kml", "mission.plan", "mission.waypoints",
                               "map.png", "profile.png"})
        files.push_back(name);
    }
    files.push_back("summary.json");
    json["files"] = std::move(files);
  }
  return util::jsonText(json);
}

/// The command line of `stp plan`, in the units the options are given in.
struct PlanArgs {
  std::string dem;
  std::optional<std::string> start;
  std::optional<std::string> goal;
  bool relative = false;
  bool snap = false;
  SurfaceParameters surfaces;
  std::optional<double> turnRadius;
  double climbDeg = 8.6;
  double descentDeg = 8.6;
  PlannerOptions options;
  PlanBudget budget;
  std::string outDir;
  double step = 10.0;
  double tolerance = 2.0;
  HeightReference heights = HeightReference::kDem;
  std::string demVerticalCrs;
  double cruiseSpeed = 15.0;
  bool progress = false;
  bool json = false;
};

int runPlan(const PlanArgs& args) {
  if (!args.start || !args.goal) throw UsageError("--start X,Y[,cw|ccw] and --goal X,Y are required");
  const CentreArg startArg = parseCentre(*args.start, "--start");
  const CentreArg goalArg = parseCentre(*args.goal, "--goal");

  const SurfaceParameters& surfaces = args.surfaces;
  DubinsAirplaneLimits limits;
  limits.turnRadius = args.turnRadius.value_or(surfaces.loiterRadius);
  limits.maxClimbAngle = args.climbDeg * kPi / 180.0;
  limits.maxDescentAngle = args.descentDeg * kPi / 180.0;
  const PlannerOptions& options = args.options;
  const PlanBudget& budget = args.budget;
  const std::string& outDir = args.outDir;
  const double step = args.step;
  const double tolerance = args.tolerance;
  const double cruiseSpeed = args.cruiseSpeed;
  if (!(step > 0.0)) throw UsageError("--step must be positive");
  if (!(tolerance > 0.0)) throw UsageError("--waypoint-tolerance must be positive");
  if (!(cruiseSpeed > 0.0)) throw UsageError("--cruise-speed must be positive");
  const HeightReference heights = args.heights;
  const bool progress = ProgressBar::wanted(args.progress);

  const std::string& demPath = args.dem;
  const ElevationGrid dem = readElevationGrid(demPath);
  // Refuse a height conversion PROJ cannot do before spending the planning budget.
  std::optional<GeodeticTransform> transform;
  if (!outDir.empty()) transform.emplace(dem.geometry(), heights, args.demVerticalCrs);

  std::shared_ptr<const SafetyMap> map;
  {
    ProgressBar bar("terrain surfaces", 0.0, progress);
    map = std::make_shared<const SafetyMap>(dem, surfaces);
  }
  const SafePlanner planner(map, limits, options);
  const bool relative = args.relative;
  const bool snap = args.snap;
  const Loiter start = loiterFor(planner, startArg, relative, snap);
  const Loiter goal = loiterFor(planner, goalArg, relative, snap);
  PlanResult result;
  {
    ProgressBar bar("planning", budget.seconds, progress);
    PlanCallbacks callbacks;
    callbacks.onImprovedSolution = [&bar](const FlightPath&, double length) {
      std::ostringstream detail;
      detail << std::fixed << std::setprecision(1) << "best path " << length << " m";
      bar.setDetail(detail.str());
    };
    result = planner.plan(start, goal, budget, callbacks);
  }

  RunFacts facts;
  facts.result = &result;
  facts.start = &start;
  facts.dem = demPath;
  facts.step = step;
  facts.tolerance = tolerance;
  if (result.solved()) facts.clearance = clearanceAlong(result.path, dem);
  if (transform) facts.transform = &*transform;

  if (!outDir.empty()) {
    std::filesystem::create_directories(outDir);
    const auto file = [&outDir](const char* name) { return (std::filesystem::path(outDir) / name).string(); };
    facts.outDir = outDir;
    if (result.solved()) {
      MissionDescription mission;
      mission.path = result.path;
      mission.start = start;
      mission.goal = result.goal;
      mission.limits = limits;
      mission.minClearance = surfaces.minClearance;
      mission.maxClearance = surfaces.maxClearance;
      mission.homeHeight = dem.height(start.centreX, start.centreY);
      mission.cruiseSpeed = cruiseSpeed;
      mission.source = std::filesystem::path(demPath).filename().string();
      const MissionWaypoints waypoints = bandSafeWaypoints(mission.path, *map, tolerance);
      mission.waypoints = waypoints.waypoints;
      mission.waypointTolerance = tolerance;
      facts.waypoints = waypoints;
      writeTextFile(file("path.csv"), pathCsv(mission.path, step));
      writeTextFile(file("path.geojson"), pathGeoJson(mission, *transform, step));
      writeTextFile(file("path.kml"), pathKml(mission, *transform, step));
      writeTextFile(file("mission.plan"), qgcPlan(mission, *transform));
      writeTextFile(file("mission.waypoints"), mavlinkWaypointList(mission, *transform));
      render::MapContent content;
      content.dem = &dem;
      content.map = map.get();
      content.path = &result.path;
      content.start = start;
      content.goal = result.goal;
      io::writePng(render::renderMissionMap(content), file("map.png"));
      io::writePng(render::renderAltitudeProfile(dem, *map, result.path), file("profile.png"));
    }
    writeTextFile(file("summary.json"), jsonSummary(facts));
  }

  if (args.json) {
    std::cout << jsonSummary(facts);
  } else {
    std::ostringstream out;
    out << std::fixed << std::setprecision(1);
    out << "start loiter: (" << start.centreX << ", " << start.centreY << ") at " << start.altitude << " m, "
        << toString(start.direction) << "\n";
    out << "goal loiter:  (" << result.goal.centreX << ", " << result.goal.centreY << ") at "
        << result.goal.altitude << " m, " << toString(result.goal.direction) << "\n";
    out << "status:       " << toString(result.status) << " (" << result.diagnostics.message << ")\n";
    if (result.solved()) {
      out << "length:       " << result.length << " m\n";
      out << std::setprecision(3) << "first path:   " << result.timeToFirstSolution.value_or(0.0)
          << " s; planned " << result.planningTime << " s, " << result.iterations << " iterations ("
          << result.planner << ")\n";
      out << std::setprecision(1) << "margin:       >= " << result.audit.minLowerMargin
          << " m above D-, >= " << result.audit.minUpperMargin << " m below D+ (audited every 1 m)\n";
      out << "clearance:    " << facts.clearance->min << " - " << facts.clearance->max
          << " m above the terrain along the path\n";
    }
    if (facts.waypoints) {
      out << std::setprecision(2) << "mission:      " << facts.waypoints->waypoints.size() + 1
          << " items, chords within " << facts.waypoints->maxDeviation
          << " m of the path, >= " << facts.waypoints->minLowerMargin
          << " m above D-, >= " << facts.waypoints->minUpperMargin << " m below D+ (certified)\n";
    }
    if (!outDir.empty()) {
      out << "heights:      " << transform->heightLabel() << "\n";
      out << "wrote:        " << outDir << "/"
          << (result.solved()
                  ? "{path.csv, path.geojson, path.kml, mission.plan, mission.waypoints, map.png, "
                    "profile.png, summary.json}"
                  : "summary.json")
          << "\n";
    }
    std::cout << out.str();
  }
  return result.solved() ? kExitOk : kExitNoSolution;
}

std::function<int()> declarePlan(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  addPositional(app, "DEM", a->dem, "elevation raster");
  addText(app, "start", a->start, "X,Y[,DIR]",
          "start loiter centre [m, DEM CRS] and direction (ccw default)");
  addText(app, "goal", a->goal, "X,Y", "goal loiter centre [m, DEM CRS]; either direction may be joined");
  addFlag(app, "relative", a->relative, "--start/--goal are offsets from the map centre [m]");
  addFlag(app, "snap", a->snap, "use the nearest valid loiter centre when a centre is not valid");
  addNumber(app, "budget", a->budget.seconds, "SECONDS", "planning time");
  addInteger(app, "seed", a->options.seed, 0, 1LL << 62, "random seed");
  addInteger(app, "iterations", a->budget.maxIterations, 0, 1LL << 40,
             "stop after N planner iterations (0: no limit); with --seed, repeatable");
  addText(app, "planner", a->options.planner, "NAME",
          "rrtstar (default), rrtstar-unseeded, rrtconnect or rrt");
  addNumber(app, "min-clearance", a->surfaces.minClearance, "M", "minimum distance to terrain");
  addNumber(app, "max-clearance", a->surfaces.maxClearance, "M", "maximum distance to terrain");
  addNumber(app, "loiter-radius", a->surfaces.loiterRadius, "M", "loiter circle radius");
  addNumber(app, "turn-radius", a->turnRadius, "M", "minimum turn radius (default: the loiter radius)");
  addNumber(app, "climb-deg", a->climbDeg, "DEG", "steepest climb");
  addNumber(app, "descent-deg", a->descentDeg, "DEG", "steepest descent");
  addText(app, "out", a->outDir, "DIR",
          "write path.csv path.geojson path.kml mission.plan mission.waypoints map.png profile.png "
          "summary.json into DIR (created)");
  addNumber(app, "step", a->step, "M", "CSV / GeoJSON / KML sample spacing along the path");
  addNumber(app, "waypoint-tolerance", a->tolerance, "M",
            "largest distance of the true path to the mission's chords");
  addChoice(app, "vertical-datum", a->heights, "REF",
            "heights in the files: dem (the DEM's own), egm96 or ellipsoid",
            {{"dem", HeightReference::kDem},
             {"egm96", HeightReference::kEgm96},
             {"ellipsoid", HeightReference::kEllipsoid}});
  addText(app, "dem-vertical-crs", a->demVerticalCrs, "DEF",
          "the DEM's vertical datum when the file does not say (e.g. EPSG:5728)");
  addNumber(app, "cruise-speed", a->cruiseSpeed, "M/S", "cruise speed written into mission.plan");
  addFlag(app, "progress", a->progress, "show progress on stderr even when it is not a terminal");
  addFlag(app, "json", a->json, "print a machine-readable JSON summary");
  return [&app, a] {
    requirePositional(app, "DEM", "expected exactly one DEM file");
    return runPlan(*a);
  };
}

}  // namespace

Command planCommand() {
  return {"plan", "plan a safe path between two loiter circles",
          "stp plan DEM --start X,Y[,cw|ccw] --goal X,Y [--out DIR] [options]", &declarePlan};
}

}  // namespace stp::cli
