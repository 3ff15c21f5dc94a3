// stp simulate: flies a planned path (path.json of `stp plan --out`) in closed loop, in wind, and
// reports whether the flown track stayed in the band.

#include <cmath>
#include <filesystem>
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
#include "io/Json.hpp"
#include "render/MissionPictures.hpp"
#include "render/PngWriter.hpp"
#include "stp/Heading.hpp"
#include "stp/io/FlightExport.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/MissionExport.hpp"
#include "stp/io/PathFile.hpp"
#include "stp/sim/FlightBandAudit.hpp"
#include "stp/sim/FlightSimulation.hpp"
#include "stp/sim/WindModel.hpp"

namespace stp::cli {
namespace {

constexpr const char* kPathFileName = "path.json";

struct SimulateArgs {
  std::string plan;                ///< a folder of `stp plan --out`, or a path.json file
  std::optional<std::string> dem;  ///< default: the DEM the path file names
  std::optional<std::string> out;  ///< default: the folder of the path file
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
};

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
  run.dem = readElevationGrid(run.demFile);
  if (!run.record.dem.sameGrid(run.dem->geometry()))
    throw InvalidArgumentError("'" + run.demFile + "' is not the grid " + pathFile.string() +
                               " was planned on (" + std::to_string(run.record.dem.cols) + " x " +
                               std::to_string(run.record.dem.rows) + " cells of " +
                               std::to_string(run.record.dem.cellSize) + " m); give that DEM with --dem");
  run.band = std::make_unique<SafetyMap>(*run.dem, run.record.band);
  run.wind = steadyWindWithGusts(windComingFrom(args.windSpeed, headingFromYaw(args.windFrom)),
                                 args.gustSigma, args.seed);
  FlightSimulationOptions options;
  options.step = 1.0 / args.rate;
  options.goalLoiterTurns = args.loiterTurns;
  run.log = simulateFlight(run.record.path, run.record.goal, run.aircraft, run.wind, options);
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
      << s.maxVerticalOnLoiter << " m on the goal loiter\n";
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
  addText(app, "dem", a->dem, "DEM", "the DEM the path was planned on (default: the one path.json names)");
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
  return [&app, a] {
    requirePositional(app, "PLAN", "expected a plan folder or a path.json file");
    return runSimulate(*a);
  };
}

}  // namespace

Command simulateCommand() {
  return {"simulate",
          "fly a planned path in closed loop, in wind, and check the flown track against the band",
          "stp simulate PLAN [--wind-speed M/S --wind-from-deg DEG --gust-sigma M/S] [--out DIR] [options]",
          &declareSimulate};
}

}  // namespace stp::cli
