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
#include "Planning.hpp"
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

/// The command line of `stp plan`: the request's fields the options fill one to one, and the
/// values the request is derived from.
struct PlanArgs {
  PlanRequest request;
  std::optional<CentreArg> start;
  std::optional<CentreArg> goal;
  PlanningArgs planning;
};

std::string outputFileNames();

void declarePlanArgs(CLI::App& app, PlanArgs& a) {
  PlanRequest& r = a.request;
  addPositional(app, "DEM", r.dem, "elevation raster");
  addValue(app, "start", "X,Y[,DIR]", "start loiter centre [m, DEM CRS] and direction (ccw default)",
           [&a](const std::string& text) { a.start = parseCentre(text, "--start"); });
  addValue(app, "goal", "X,Y", "goal loiter centre [m, DEM CRS]; either direction may be joined",
           [&a](const std::string& text) { a.goal = parseCentre(text, "--goal"); });
  addFlag(app, "relative", r.relative, "--start/--goal are offsets from the centre of the whole DEM [m]");
  addFlag(app, "snap", r.snap, "use the nearest valid loiter centre when a centre is not valid");
  declareDemReadOptions(app, r.read);
  addNumber(app, "window-margin", r.windowMargin, "M",
            "read only the window around the start and goal circles with M m for detours (and the "
            "layers' halo), as stp plan does on a DEM too large to read whole (default there: max(1000, "
            "half the distance between the centres))");
  declarePlanningOptions(app, r, a.planning);
  addText(app, "out", r.output.dir, "DIR", "write " + outputFileNames() + " into DIR (created)");
  declareExportOptions(app, r.output, a.planning);
  addFlag(app, "progress", r.progress, "show progress on stderr even when it is not a terminal");
  addFlag(app, "json", r.json, "print a machine-readable JSON summary");
}

/// The request from a parsed command line; UsageError when it is incomplete or out of range.
PlanRequest planRequest(const PlanArgs& a) {
  PlanRequest r = a.request;
  if (!a.start || !a.goal) throw UsageError("--start X,Y[,cw|ccw] and --goal X,Y are required");
  r.start = *a.start;
  r.goal = *a.goal;
  resolvePlanningOptions(a.planning, r);
  checkExportOptions(r.output);
  if (r.windowMargin && r.read.window) {
    throw UsageError(
        "--window-margin is for the window stp plan chooses; it cannot be combined with --window");
  }
  if (r.windowMargin && !(*r.windowMargin >= 0.0)) throw UsageError("--window-margin must be >= 0");
  return r;
}

// --- The planning run and its measurements --------------------------------------------------

Loiter loiterFor(const SafePlanner& planner, const CentreArg& c, bool snap) {
  try {
    return planner.makeLoiter(c.x, c.y, c.direction);
  } catch (const LoiterPlacementError& e) {
    if (snap && e.nearestValid()) return *e.nearestValid();
    throw;
  }
}

std::string cellCount(const GridGeometry& g) {
  return std::to_string(g.cols()) + " x " + std::to_string(g.rows()) + " cells";
}

/// Reads the DEM, whole or the window: the one --window asks for, or, on a raster with more cells
/// than the read cap (or with --window-margin), the one about the start and goal circles
/// (chooseWindow). `start` and `goal` come back as absolute coordinates.
void readDem(const PlanRequest& request, PlanRun& run, CentreArg& start, CentreArg& goal) {
  RasterReadOptions read = request.read.options();
  // With --reproject, the reprojected grid: centres, windows and the read cap are in its CRS.
  const RasterDescription description = request.read.describe(request.dem, read);
  const GridGeometry& raster = description.geometry;
  if (request.relative) {
    for (CentreArg* c : {&start, &goal}) {
      c->x += raster.centreX();
      c->y += raster.centreY();
    }
  }
  // Reprojected, the source raster read for the whole grid may be the larger one.
  const std::size_t cells = std::max(raster.cellCount(), description.sourceCellCount);
  const bool tooLarge = cells > read.maxCells;
  if (request.read.window) {
    run.window =
        DemWindow{raster, rasterWindow(raster, *request.read.window), false, "asked for with --window"};
  } else if (tooLarge || request.windowMargin) {
    const double distance = std::hypot(goal.x - start.x, goal.y - start.y);
    const double margin = request.windowMargin.value_or(std::max(1000.0, 0.5 * distance));
    std::string reason;
    read.window =
        chooseWindow(start.x, start.y, goal.x, goal.y, margin, request.surfaces, raster.cellSize(), reason);
    const std::string why = tooLarge ? "the raster's " + std::to_string(cells) +
                                           " cells exceed the read cap of " + std::to_string(read.maxCells)
                                     : "asked for with --window-margin";
    run.window = DemWindow{raster, rasterWindow(raster, *read.window), true, why + "; chosen " + reason};
  }
  DemTerrain terrain = request.read.read(request.dem, read);
  run.dem = std::move(terrain.upper);
  run.lowerDem = std::move(terrain.lower);
  run.reprojection = std::move(terrain.reprojection);
}

PlanRun planRun(const PlanRequest& request) {
  PlanRun run;
  CentreArg start = request.start;
  CentreArg goal = request.goal;
  readDem(request, run, start, goal);
  const bool wantsFiles = !request.output.dir.empty();
  // Refuse a height conversion PROJ cannot do before spending the planning budget.
  if (wantsFiles)
    run.transform.emplace(run.dem->geometry(), request.output.heights, request.output.demVerticalCrs);

  const bool progress = ProgressBar::wanted(request.progress);
  {
    ProgressBar bar("terrain surfaces", 0.0, progress);
    run.map = std::make_shared<const SafetyMap>(*run.dem, *run.lowerDem, request.surfaces);
  }
  const SafePlanner planner(run.map, request.limits, request.options);
  run.start = loiterFor(planner, start, request.snap);
  const Loiter goalLoiter = loiterFor(planner, goal, request.snap);
  {
    ProgressBar bar("planning", request.budget.seconds, progress);
    PlanCallbacks callbacks;
    callbacks.onImprovedSolution = [&bar](const FlightPath&, double length) {
      std::ostringstream detail;
      detail << std::fixed << std::setprecision(1) << "best path " << length << " m";
      bar.setDetail(detail.str());
    };
    run.result = planner.plan(run.start, goalLoiter, request.budget, callbacks);
  }
  if (!run.result.solved()) return run;

  describeSolvedRun(request, run);
  return run;
}

// --- The report -----------------------------------------------------------------------------

/// The run as text, for a person.
std::string reportText(const PlanRequest& request, const PlanRun& run,
                       const std::vector<std::string>& files) {
  const PlanResult& result = run.result;
  const Loiter& start = run.start;
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  if (run.reprojection)
    out << "dem:          reprojected to " << reprojectionText(*run.reprojection, run.dem->geometry())
        << "\n";
  if (run.window) {
    const Bounds b = run.window->read.bounds();
    out << "window:       " << b.minX << "," << b.minY << "," << b.maxX << "," << b.maxY << " read ("
        << cellCount(run.window->read) << " of the raster's " << cellCount(run.window->raster)
        << "): " << run.window->reason << "\n";
  }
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
  std::string name;
  std::function<void(const PlanRequest& request, const PlanRun& run, const std::string& path)> write;
};

constexpr const char* kSummaryFile = "summary.json";

/// The mission's files, in the order they are written and listed: written only when the run made
/// a mission (a safe path and --out). summary.json follows them (writeOutputs).
const std::vector<OutputFile>& missionFiles() {
  static const std::vector<OutputFile> files = [] {
    std::vector<OutputFile> list;
    for (const std::string& name : missionTextFileNames()) {
      list.push_back({name, [name](const PlanRequest& request, const PlanRun& run, const std::string& path) {
                        writeTextFile(path, missionFileText(name, request, run));
                      }});
    }
    list.push_back({"map.png", [](const PlanRequest&, const PlanRun& run, const std::string& path) {
                      render::MapContent content;
                      content.dem = run.dem.get();
                      content.map = run.map.get();
                      content.path = &run.result.path;
                      content.start = run.start;
                      content.goal = run.result.goal;
                      io::writePng(render::renderMissionMap(content), path);
                    }});
    list.push_back({"profile.png", [](const PlanRequest&, const PlanRun& run, const std::string& path) {
                      io::writePng(render::renderAltitudeProfile(*run.dem, *run.map, run.result.path), path);
                    }});
    return list;
  }();
  return files;
}
/// Every file `--out DIR` can hold, as the help lists them.
std::string outputFileNames() {
  std::string names;
  for (const OutputFile& file : missionFiles()) names += file.name + " ";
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
  writeTextFile((dir / kSummaryFile).string(), util::jsonText(summaryJson(request, run, true, names)));
  return names;
}

// --- The command ----------------------------------------------------------------------------

int runPlan(const PlanRequest& request) {
  // A folder we could not write would only be found after the whole planning budget.
  if (!request.output.dir.empty()) checkOutputFolder(request.output.dir);
  const PlanRun run = planRun(request);
  std::vector<std::string> files;
  if (!request.output.dir.empty()) files = writeOutputs(request, run);
  std::cout << (request.json ? util::jsonText(summaryJson(request, run, !request.output.dir.empty(), files))
                             : reportText(request, run, files));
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
