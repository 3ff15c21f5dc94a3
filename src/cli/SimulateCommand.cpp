// stp simulate: flies a planned path (path.json of `stp plan --out`), or with --mission the
// waypoint mission stp plan exported from it, in closed loop, in wind, and reports whether the
// flown track stayed in the band.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "Commands.hpp"
#include "OutputPaths.hpp"
#include "Planning.hpp"
#include "io/Json.hpp"
#include "render/MissionPictures.hpp"
#include "render/PngWriter.hpp"
#include "stp/Heading.hpp"
#include "stp/io/FlightExport.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/MissionExport.hpp"
#include "stp/io/PathFile.hpp"
#include "stp/safety/MissionWaypoints.hpp"
#include "stp/sim/FlightBandAudit.hpp"
#include "stp/sim/FlightSimulation.hpp"
#include "stp/sim/MissionFlight.hpp"
#include "stp/sim/WindModel.hpp"

namespace stp::cli {
namespace {

constexpr const char* kPathFileName = "path.json";
constexpr const char* kMissionFileName = "mission.plan";
constexpr double kDefaultWaypointTolerance = 2.0;  // stp plan's --waypoint-tolerance default [m]
constexpr int kMavCmdNavWaypoint = 16;

struct SimulateArgs {
  std::string plan;                ///< a folder of `stp plan --out`, or a path.json file
  std::optional<std::string> dem;  ///< default: the DEM the path file names
  std::optional<std::string> out;  ///< default: the folder of the path file
  bool allowVrt = false;           ///< the DEM may be a VRT mosaic
  /// The aircraft: the one path.json's wind envelope names, else AircraftParameters' defaults;
  /// each given option replaces its part.
  std::optional<double> airspeed;
  std::optional<double> maxBank;
  std::optional<double> maxClimbAngle;
  std::optional<double> maxDescentAngle;
  double windSpeed = 0.0;  ///< [m/s]
  double windFrom = 0.0;   ///< compass bearing the wind comes from [rad]
  double gustSigma = 0.0;  ///< [m/s], horizontal
  std::uint64_t seed = 1;
  double loiterTurns = 3.0;
  double rate = 50.0;  ///< [Hz]
  bool json = false;
  bool mission = false;  ///< fly the exported waypoint mission instead of the path
  /// The mission's waypoint tolerance [m]; none: the one mission.plan beside path.json records,
  /// else stp plan's default.
  std::optional<double> waypointTolerance;
};

/// The path file of `plan`: the file itself, or path.json in the folder.
std::filesystem::path pathFileOf(const std::string& plan) {
  std::error_code error;
  if (std::filesystem::is_directory(plan, error)) {
    const std::filesystem::path file = std::filesystem::path(plan) / kPathFileName;
    if (!std::filesystem::exists(file, error))
      throw IoError("'" + plan + "' holds no " + kPathFileName + " (write one with stp plan --out " + plan +
                    ")");
    return file;
  }
  return plan;
}

/// What mission.plan beside a path file says about its waypoints.
struct ExportedMission {
  std::string file;
  double tolerance = 0.0;     ///< [m], its "stp" block's waypoint_tolerance_m
  std::size_t waypoints = 0;  ///< its NAV_WAYPOINT items
};

/// mission.plan in the folder of `pathFile`, if there is one. Throws UnsupportedFormatError when
/// it is not a plan stp wrote (no waypoint tolerance recorded).
std::optional<ExportedMission> exportedMission(const std::filesystem::path& pathFile) {
  const std::filesystem::path file = pathFile.parent_path() / kMissionFileName;
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  ExportedMission mission;
  mission.file = file.string();
  try {
    const util::Json plan = util::Json::parse(text.str());
    mission.tolerance = plan.at("stp").at("waypoint_tolerance_m").get<double>();
    for (const util::Json& item : plan.at("mission").at("items"))
      if (item.at("command").get<int>() == kMavCmdNavWaypoint) ++mission.waypoints;
  } catch (const util::Json::exception& e) {
    throw UnsupportedFormatError("'" + mission.file + "' is not a mission stp plan wrote (" + e.what() +
                                 "); give the waypoint tolerance with --waypoint-tolerance");
  }
  if (!(std::isfinite(mission.tolerance) && mission.tolerance > 0.0))
    throw UnsupportedFormatError("'" + mission.file + "' records the waypoint tolerance " +
                                 std::to_string(mission.tolerance) + " m; give it with --waypoint-tolerance");
  return mission;
}

/// The mission flown with --mission: the waypoints stp plan exported, and how they were made.
struct MissionRun {
  double tolerance = 0.0;  ///< [m]
  std::string toleranceSource;
  MissionWaypoints waypoints;
  std::vector<LegSwitch> switches;
  double maxDistanceToPath = 0.0;  ///< horizontal, flown track to the planned path, before the loiter [m]
  double errorBound = 0.0;         ///< tolerance + the largest waypointFollowerErrorBound [m]
};

/// Everything one simulation read, flew and measured.
struct SimulationRun {
  PlannedPathRecord record;
  AircraftParameters aircraft;
  std::string demFile;
  std::optional<ElevationGrid> dem;
  std::unique_ptr<SafetyMap> band;  ///< the unshrunk band the path was planned in
  WindParameters wind;
  FlightLog log;
  FlightBandReport report;
  std::optional<MissionRun> mission;
};

/// Flies the mission of `run.record` as `stp plan` exported it: bandSafeWaypoints(path, band,
/// tolerance), the waypoints mission.plan and mission.waypoints hold, then the goal loiter.
void flyMission(const SimulateArgs& args, const std::filesystem::path& pathFile, SimulationRun& run) {
  MissionRun m;
  std::optional<ExportedMission> exported;
  if (args.waypointTolerance) {
    m.tolerance = *args.waypointTolerance;
    m.toleranceSource = "--waypoint-tolerance";
  } else if ((exported = exportedMission(pathFile))) {
    m.tolerance = exported->tolerance;
    m.toleranceSource = exported->file;
  } else {
    m.tolerance = kDefaultWaypointTolerance;
    m.toleranceSource = "stp plan's default";
  }
  m.waypoints = bandSafeWaypoints(run.record.path, *run.band, m.tolerance);
  if (exported && exported->waypoints != m.waypoints.waypoints.size())
    throw InvalidArgumentError("'" + exported->file + "' holds " + std::to_string(exported->waypoints) +
                               " waypoints, but the band-safe waypoints of " + pathFile.string() + " at " +
                               std::to_string(m.tolerance) + " m are " +
                               std::to_string(m.waypoints.waypoints.size()) +
                               ": the folder's files are not of one plan");
  const WaypointMission mission = WaypointMission::fromSamples(m.waypoints.waypoints, run.record.goal);
  MissionFlightOptions options;
  options.step = 1.0 / args.rate;
  options.goalLoiterTurns = args.loiterTurns;
  MissionFlightLog flown = simulateMission(mission, run.aircraft, run.wind, options);
  const std::vector<double> distance =
      horizontalDistanceToPath(run.record.path, run.record.goal, flown.flight.samples);
  for (std::size_t k = 0; k < distance.size(); ++k)
    if (!flown.flight.samples[k].onGoalLoiter)
      m.maxDistanceToPath = std::max(m.maxDistanceToPath, distance[k]);
  double largest = 0.0;
  for (const LegSwitch& s : flown.switches)
    largest =
        std::max(largest, waypointFollowerErrorBound(s.courseChange, run.aircraft.airspeed, run.aircraft));
  m.errorBound = m.tolerance + largest;
  m.switches = std::move(flown.switches);
  run.log = std::move(flown.flight);
  run.mission = std::move(m);
}

SimulationRun simulate(const SimulateArgs& args, const std::filesystem::path& pathFile) {
  SimulationRun run;
  run.record = readPathFile(pathFile.string());
  run.aircraft = run.record.windEnvelope ? run.record.windEnvelope->aircraft : AircraftParameters{};
  run.aircraft.airspeed = args.airspeed.value_or(run.aircraft.airspeed);
  run.aircraft.maxBank = args.maxBank.value_or(run.aircraft.maxBank);
  run.aircraft.maxClimbAngle = args.maxClimbAngle.value_or(run.aircraft.maxClimbAngle);
  run.aircraft.maxDescentAngle = args.maxDescentAngle.value_or(run.aircraft.maxDescentAngle);
  run.aircraft.validate();
  if (args.windSpeed >= run.aircraft.airspeed)
    throw InvalidArgumentError("--wind-speed " + std::to_string(args.windSpeed) +
                               " m/s must be below the airspeed " + std::to_string(run.aircraft.airspeed) +
                               " m/s: the aircraft could not hold its track against it");
  run.demFile = args.dem.value_or(run.record.dem.file);
  const PlannedDem& planned = run.record.dem;
  const auto notTheGrid = [&] {
    return InvalidArgumentError("'" + run.demFile + "' is not the grid " + pathFile.string() +
                                " was planned on (" + std::to_string(planned.cols) + " x " +
                                std::to_string(planned.rows) + " cells of " +
                                std::to_string(planned.cellSize) + " m); give that DEM with --dem");
  };
  // A path planned on a reprojected DEM: the same reprojection (path.json records it) rebuilds the
  // same grid and both its terrains.
  DemReadRequest request;
  request.allowVrt = args.allowVrt;
  if (planned.reprojection) {
    request.crs = planned.reprojection->targetCrs;
    request.resolution = planned.reprojection->resolution;
  }
  RasterReadOptions read = request.options();
  if (!planned.sameGrid(request.describe(run.demFile, read).geometry)) {
    // A path planned on a window of the DEM: the box of the planned cells' centres is read, which
    // is exactly those cells when the grids are aligned (and is refused below otherwise).
    const double g = planned.cellSize;
    read.window =
        Bounds{planned.originX + 0.5 * g, planned.originY - (static_cast<double>(planned.rows) - 0.5) * g,
               planned.originX + (static_cast<double>(planned.cols) - 0.5) * g, planned.originY - 0.5 * g};
  }
  DemTerrain terrain;
  try {
    terrain = request.read(run.demFile, read);
  } catch (const OffMapError&) {
    throw notTheGrid();
  }
  run.dem = *terrain.upper;
  if (!planned.sameGrid(run.dem->geometry())) throw notTheGrid();
  run.band = std::make_unique<SafetyMap>(terrain.safetyMap(run.record.band));
  run.wind = steadyWindWithGusts(windComingFrom(args.windSpeed, headingFromYaw(args.windFrom)),
                                 args.gustSigma, args.seed);
  if (args.mission) {
    flyMission(args, pathFile, run);
  } else {
    FlightSimulationOptions options;
    options.step = 1.0 / args.rate;
    options.goalLoiterTurns = args.loiterTurns;
    run.log = simulateFlight(run.record.path, run.record.goal, run.aircraft, run.wind, options);
  }
  run.report = auditFlightInBand(*run.band, run.log.samples);
  return run;
}

std::string sideName(BandExit::Side side) {
  switch (side) {
    case BandExit::Side::kBelow:
      return "below D-";
    case BandExit::Side::kAbove:
      return "above D+";
    case BandExit::Side::kUnknownTerrain:
      return "over unknown terrain";
  }
  return "?";
}

util::Json summaryJson(const SimulateArgs& args, const SimulationRun& run, const std::string& outDir,
                       const std::vector<std::string>& files) {
  const FlightSummary& s = run.log.summary;
  const FlightBandReport& r = run.report;
  util::Json json;
  json["path_file"] = pathFileOf(args.plan).string();
  json["dem"] = run.demFile;
  json["path_length_m"] = run.record.path.length();
  json["flown"] = run.mission ? "mission" : "path";
  if (run.mission) {
    const MissionRun& m = *run.mission;
    json["waypoint_tolerance_m"] = m.tolerance;
    json["waypoint_tolerance_from"] = m.toleranceSource;
    json["mission_waypoints"] = m.waypoints.waypoints.size();
    json["leg_switches"] = m.switches.size();
    json["max_distance_to_planned_path_m"] = m.maxDistanceToPath;
    json["still_air_error_bound_m"] = m.errorBound;
  }
  json["airspeed_mps"] = run.aircraft.airspeed;
  json["max_bank_deg"] = run.aircraft.maxBank * 180.0 / kPi;
  json["tracking_margin_m"] = run.record.trackingMargin;
  json["wind_speed_mps"] = args.windSpeed;
  json["wind_from_deg"] = args.windFrom * 180.0 / kPi;
  json["gust_sigma_mps"] = args.gustSigma;
  json["seed"] = args.seed;
  json["rate_hz"] = args.rate;
  json["goal_loiter_turns"] = args.loiterTurns;
  json["completed"] = s.completed;
  json["duration_s"] = s.duration;
  json["path_end_time_s"] = s.pathEndTime;
  json["max_cross_track_on_path_m"] = s.maxCrossTrackOnPath;
  json["max_vertical_error_on_path_m"] = s.maxVerticalOnPath;
  json["max_cross_track_on_loiter_m"] = s.maxCrossTrackOnLoiter;
  json["max_vertical_error_on_loiter_m"] = s.maxVerticalOnLoiter;
  json["max_bank_flown_deg"] = s.maxAbsBank * 180.0 / kPi;
  json["bank_saturated_samples"] = s.bankSaturatedSamples;
  json["climb_saturated_samples"] = s.climbSaturatedSamples;
  auto finiteOrNull = [](double v) { return std::isfinite(v) ? util::Json(v) : util::Json(nullptr); };
  json["min_margin_to_min_surface_m"] = finiteOrNull(r.minLowerMargin());
  json["min_margin_to_max_surface_m"] = finiteOrNull(r.minUpperMargin());
  json["min_margin_to_min_surface_on_loiter_m"] = finiteOrNull(r.minLowerMarginOnLoiter);
  json["min_margin_to_max_surface_on_loiter_m"] = finiteOrNull(r.minUpperMarginOnLoiter);
  json["stayed_in_band"] = r.stayedInBand();
  json["samples"] = r.samples;
  json["samples_outside_band"] = r.samplesOutside;
  json["worst_excursion_m"] = r.worstExcursion;
  if (r.firstExit) {
    const BandExit& e = *r.firstExit;
    json["first_exit"] = {{"time_s", e.time},
                          {"x", e.position.x()},
                          {"y", e.position.y()},
                          {"z", e.position.z()},
                          {"on_goal_loiter", e.onGoalLoiter},
                          {"side", sideName(e.side)}};
  } else {
    json["first_exit"] = nullptr;
  }
  json["out"] = outDir;
  json["files"] = files;
  return json;
}

std::string reportText(const SimulateArgs& args, const SimulationRun& run, const std::string& outDir,
                       const std::vector<std::string>& files) {
  const FlightSummary& s = run.log.summary;
  const FlightBandReport& r = run.report;
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << "path:         " << run.record.path.length() << " m, then " << args.loiterTurns
      << " turns of the goal loiter\n";
  if (run.mission) {
    const MissionRun& m = *run.mission;
    out << std::setprecision(2) << "mission:      " << m.waypoints.waypoints.size()
        << " waypoints at a waypoint tolerance of " << m.tolerance << " m (from " << m.toleranceSource
        << "), then the goal loiter; flown by a chord follower with turn anticipation\n";
    out << std::setprecision(1);
  }
  out << "aircraft:     " << run.aircraft.airspeed << " m/s, bank <= " << run.aircraft.maxBank * 180.0 / kPi
      << " deg\n";
  if (run.record.trackingMargin > 0.0)
    out << "planned:      with a tracking margin of " << run.record.trackingMargin
        << " m (the band below is the whole band)\n";
  out << "wind:         " << args.windSpeed << " m/s from " << args.windFrom * 180.0 / kPi
      << " deg, gusts sigma " << args.gustSigma << " m/s, seed " << args.seed << "\n";
  out << "flight:       " << s.duration << " s at " << args.rate << " Hz"
      << (s.completed ? "" : " (NOT completed)") << "\n";
  out << std::setprecision(2) << "tracking:     cross-track <= " << s.maxCrossTrackOnPath
      << " m, vertical <= " << s.maxVerticalOnPath << " m on the path; " << s.maxCrossTrackOnLoiter << " m, "
      << s.maxVerticalOnLoiter << " m on the goal loiter"
      << (run.mission ? " (against the chords flown)" : "") << "\n";
  if (run.mission)
    out << "planned path: the flown track within " << run.mission->maxDistanceToPath
        << " m of it horizontally (the follower's still-air bound: tolerance + turn error = "
        << run.mission->errorBound << " m)\n";
  out << "band:         >= " << r.minLowerMargin() << " m above D-, >= " << r.minUpperMargin()
      << " m below D+ (" << r.samples << " samples)\n";
  if (r.firstExit) {
    const BandExit& e = *r.firstExit;
    out << "LEFT THE BAND: " << r.samplesOutside << " samples outside, worst " << r.worstExcursion
        << " m; first at t = " << e.time << " s, (" << e.position.x() << ", " << e.position.y() << ", "
        << e.position.z() << "), " << sideName(e.side)
        << (e.onGoalLoiter ? " on the goal loiter" : " on the path") << "\n";
  } else {
    out << "stayed in the band all the way\n";
  }
  std::string names;
  for (const std::string& name : files) names += (names.empty() ? "" : ", ") + name;
  out << "wrote:        " << outDir << "/{" << names << "}\n";
  return out.str();
}

std::vector<std::string> writeOutputs(const SimulationRun& run, const std::string& outDir) {
  const std::filesystem::path dir(outDir);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw IoError("cannot create the output folder '" + outDir + "': " + error.message());
  std::vector<render::FlownSample> flown;
  flown.reserve(run.log.samples.size());
  for (const FlightSample& s : run.log.samples)
    flown.push_back({s.time, s.position.x(), s.position.y(), s.position.z(), s.reference.z()});

  writeTextFile((dir / "flight.csv").string(), flightCsv(run.log.samples, *run.band));
  render::MapContent content;
  content.dem = &*run.dem;
  content.map = run.band.get();
  content.path = &run.record.path;
  content.start = run.record.start;
  content.goal = run.record.goal;
  content.flown = &flown;
  io::writePng(render::renderMissionMap(content), (dir / "flight.png").string());
  io::writePng(render::renderFlightProfile(*run.dem, *run.band, flown),
               (dir / "flight_profile.png").string());
  return {"flight.csv", "flight.png", "flight_profile.png"};
}

int runSimulate(const SimulateArgs& args) {
  if (!(args.windSpeed >= 0.0)) throw UsageError("--wind-speed must be >= 0");
  if (!(args.gustSigma >= 0.0)) throw UsageError("--gust-sigma must be >= 0");
  if (!(args.loiterTurns >= 0.0)) throw UsageError("--loiter-turns must be >= 0");
  if (!(args.rate >= 10.0 && args.rate <= 1000.0)) throw UsageError("--rate must lie in [10, 1000] Hz");
  if (args.waypointTolerance && !args.mission) throw UsageError("--waypoint-tolerance needs --mission");
  if (args.waypointTolerance && !(*args.waypointTolerance > 0.0))
    throw UsageError("--waypoint-tolerance must be positive");
  const std::filesystem::path pathFile = pathFileOf(args.plan);
  const std::string outDir =
      args.out.value_or(pathFile.parent_path().empty() ? std::string(".") : pathFile.parent_path().string());
  checkOutputFolder(outDir);
  const SimulationRun run = simulate(args, pathFile);
  const std::vector<std::string> files = writeOutputs(run, outDir);
  std::cout << (args.json ? util::jsonText(summaryJson(args, run, outDir, files))
                          : reportText(args, run, outDir, files));
  return run.report.stayedInBand() && run.log.summary.completed ? kExitOk : kExitNoSolution;
}

std::function<int()> declareSimulate(CLI::App& app) {
  auto a = std::make_shared<SimulateArgs>();
  addPositional(app, "PLAN", a->plan, "a folder written by stp plan --out, or its path.json");
  addText(app, "dem", a->dem, "DEM",
          "the DEM the path was planned on (default: the one path.json names); of a path planned on a "
          "window, the same window is read");
  addFlag(app, "allow-vrt", a->allowVrt, "the DEM may be a VRT mosaic (as for stp plan --allow-vrt)");
  addText(app, "out", a->out, "DIR",
          "write flight.csv flight.png flight_profile.png into DIR (default: the folder of path.json)");
  // The aircraft's defaults: the one the path was planned for (path.json), else the library's.
  const AircraftParameters aircraft;
  const std::string fallback = " (default: path.json's wind envelope, else ";
  addNumber(app, "airspeed", a->airspeed, "M/S",
            "the aircraft's cruise airspeed" + fallback + formatNumber(aircraft.airspeed) + ")");
  addDegrees(app, "max-bank-deg", a->maxBank,
             "the aircraft's bank limit" + fallback + formatNumber(aircraft.maxBank * 180.0 / kPi) + ")");
  addDegrees(app, "climb-deg", a->maxClimbAngle,
             "the aircraft's steepest climb, air-relative" + fallback +
                 formatNumber(aircraft.maxClimbAngle * 180.0 / kPi) + ")");
  addDegrees(app, "descent-deg", a->maxDescentAngle,
             "the aircraft's steepest descent, air-relative" + fallback +
                 formatNumber(aircraft.maxDescentAngle * 180.0 / kPi) + ")");
  addNumber(app, "wind-speed", a->windSpeed, "M/S", "steady wind speed");
  addDegrees(app, "wind-from-deg", a->windFrom, "compass direction the wind comes from (0 north, 90 east)");
  addNumber(app, "gust-sigma", a->gustSigma, "M/S",
            "standard deviation of the horizontal gusts (vertical: sigma / 1.6, Dryden at 50 m)");
  addInteger(app, "seed", a->seed, 0, 1LL << 62, "the gusts' random seed");
  addNumber(app, "loiter-turns", a->loiterTurns, "N", "turns flown on the goal loiter after the path");
  addNumber(app, "rate", a->rate, "HZ", "simulation rate");
  addFlag(app, "json", a->json, "print a machine-readable JSON summary");
  addFlag(app, "mission", a->mission,
          "fly the exported waypoint mission (mission.plan's chords, by a waypoint follower with turn "
          "anticipation, then the goal loiter) instead of the path");
  addNumber(app, "waypoint-tolerance", a->waypointTolerance, "M",
            "with --mission: the tolerance the mission's waypoints were made with (default: the one "
            "mission.plan beside path.json records, else stp plan's default 2)");
  return [&app, a] {
    requirePositional(app, "PLAN", "expected a plan folder or a path.json file");
    return runSimulate(*a);
  };
}

}  // namespace

Command simulateCommand() {
  return {
      "simulate",
      "fly a planned path, or its exported waypoint mission, in closed loop, in wind, and check the flown "
      "track against the band",
      "stp simulate PLAN [--mission] [--wind-speed M/S --wind-from-deg DEG --gust-sigma M/S] [--out DIR] "
      "[options]",
      &declareSimulate};
}

}  // namespace stp::cli
