// Flyability in wind: planned paths flown in closed loop (stp::simulateFlight: NPFG guidance on a
// bank-limited point-mass aircraft with roll, airspeed and climb-rate lags, in steady wind with
// Dryden-like gusts) and checked against the unshrunk band (stp::auditFlightInBand).
//
// On each DEM: the paper scenario (benchmarks/support/PaperScenario.hpp) and `pairs` random pairs
// of valid loiter centres at least 1 km apart, each planned twice with RRT* under `budget`:
//   still_air   today's limits: R = 66.67 m, 8.6 deg, no margin;
//   wind_aware  the wind-aware limits (deriveWindAwareLimits) of the default aircraft (15 m/s,
//               35 deg of bank, 8.6 deg) for winds up to --wind-max with --control-reserve, the
//               loiter radius they give, and --margin of tracking margin (the same centres,
//               snapped to the nearest loiter valid under these layers).
// Every solved path is flown in 8 wind directions (from 0, 45, ..., 315 deg) at each wind speed
// W in {0, 4, 8} m/s with gusts of --gust-sigma (seed per flight), then 3 turns of the goal
// loiter. One benchmark row per DEM, mode and W:
//   pairs_solved   queries solved (of pairs + 1)
//   flights        flights flown (8 per solved query)
//   in_band_pct    flights that stayed strictly inside the band all the way (path and loiter)
//   path_pct       ... on the path;   loiter_pct ... on the 3 goal-loiter turns
//   worst_exc_m    the deepest excursion outside the band over the flights [m]
//   min_margin_m   the smallest margin to D- or D+ over the flights [m] (negative: outside)
//   max_xtrack_m   the largest cross-track error over the flights [m]
//   len_cost_pct   (wind_aware) mean extra length over the queries both modes solved [%]
//   solved_of_still_air_pct  (wind_aware) share of the still-air-solved queries it solves [%]
//   steep, steep_solved      queries whose height difference between the (snapped) loiters is
//                            more than a climb (or descent) at the mode's limit gains over the
//                            distance between their centres (climb stretch > 1: only a detour or
//                            spiralling can make up the height), and how many of them were solved
//   gentle, gentle_solved    ... the others (climb stretch <= 1)
// --query-csv (default flight_benchmark_queries.csv) gets one row per DEM, mode and query: the
// query's centres (before snapping) and start direction, the loiters' height difference and centre
// distance, the climb stretch, solved or not, length, time.
//
// mission/<dem>/<mode>/<wind> flies the waypoint mission `stp plan` exports from each solved plan
// (bandSafeWaypoints at a 2 m tolerance, MissionExport's chords) with the autopilot's chord
// follower (simulateMission: turn anticipation), in the same 8 directions and gusts, plus `calm`
// (no wind, no gusts): the case whose error bound MissionFlight.hpp documents:
//   in_band_pct, worst_exc_m, min_margin_m   as above
//   within_bound_pct  flights whose largest horizontal distance to the planned path stays within
//                     the waypoint tolerance plus the follower's bound (waypointFollowerErrorBound)
//   max_dist_m        the largest horizontal distance of a flown track to its planned path [m]
//
// --calibrate flies the wind_aware plans of a second, disjoint set of pairs and gust seeds with the
// margin set to 0 and prints, per DEM, the deepest excursion: the tracking margin those flights
// would have needed. The recommended margin is the largest of them rounded up (README).
//
// simulate_10km times simulateFlight on a 10 km path at 50 Hz with gusts, against model_10km, the
// same number of bare FixedWingModel steps (x_model: the closed loop's cost over the plant's).
//
//   build/benchmarks/flight_benchmark [--dem=PATH ...] [--pairs=20] [--budget=3] [--wind-max=8]
//       [--control-reserve=0.2] [--margin=M] [--gust-sigma=1] [--calibrate]
//       [--csv=flight_benchmark.csv] [--query-csv=flight_benchmark_queries.csv]
//       [google benchmark flags]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "stp/dubins/DubinsPath.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "stp/safety/LoiterPlacement.hpp"
#include "stp/safety/MissionWaypoints.hpp"
#include "stp/sim/FixedWingModel.hpp"
#include "stp/sim/FlightBandAudit.hpp"
#include "stp/sim/FlightSimulation.hpp"
#include "stp/sim/MissionFlight.hpp"
#include "stp/sim/WindAwareLimits.hpp"
#include "stp/sim/WindModel.hpp"
#include "support/BenchmarkDems.hpp"
#include "support/PaperScenario.hpp"

namespace {

using namespace stp;

struct Settings {
  int pairs = 20;
  double budget = 3.0;
  double windMax = 8.0;
  double controlReserve = 0.2;
  double margin = 0.0;
  double gustSigma = 1.0;
  bool calibrate = false;
  std::string csv = "flight_benchmark.csv";
  std::string queryCsv = "flight_benchmark_queries.csv";
};
Settings settings;
std::vector<std::string> demPaths;

constexpr double kWindSpeeds[] = {0.0, 4.0, 8.0};
constexpr int kDirections = 8;
constexpr double kLoiterTurns = 3.0;
constexpr double kMinPairDistance = 1000.0;
constexpr double kWaypointTolerance = 2.0;  // stp plan's default

/// The winds a mission is flown in: every flyability wind speed with gusts, and calm air.
struct MissionWind {
  std::string name;
  double speed;
  double gustSigma;
};
std::vector<MissionWind> missionWinds() {
  std::vector<MissionWind> winds{{"calm", 0.0, 0.0}};
  for (const double w : kWindSpeeds) winds.push_back({"W" + std::to_string(static_cast<int>(w)), w, -1.0});
  return winds;
}

enum class Mode { kStillAir, kWindAware };
const char* modeName(Mode m) { return m == Mode::kStillAir ? "still_air" : "wind_aware"; }

/// One planning query: centres and directions, from the still-air map's valid set.
struct Query {
  double startX, startY, goalX, goalY;
  LoiterDirection startDirection;
};

/// One planned query of one mode.
struct Planned {
  bool loitersFound = false;    ///< both centres had a valid loiter under this mode's layers
  double heightGain = 0.0;      ///< goal loiter altitude - start loiter altitude [m]
  double centreDistance = 0.0;  ///< horizontal distance between the loiter centres [m]
  /// |heightGain| over what the climb (descent) limit gains over centreDistance: above 1, no
  /// path that heads straight for the goal can make up the height.
  double climbStretch = 0.0;
  double seconds = 0.0;  ///< wall-clock time of the query
  bool solved = false;
  double length = 0.0;
  FlightPath path;
  Loiter goal;
};

/// One flight's outcome.
struct Flight {
  bool inBand = false;
  bool onPath = false;
  bool onLoiter = false;
  double worstExcursion = 0.0;
  double minMargin = 0.0;
  double maxCrossTrack = 0.0;
};

/// One flight of an exported mission.
struct MissionOutcome {
  bool inBand = false;
  bool withinBound = false;
  double worstExcursion = 0.0;
  double minMargin = 0.0;
  double maxDistance = 0.0;  ///< largest horizontal distance to the planned path [m]
};

/// Runs `work(i)` for i in [0, n) on every core.
template <typename Work>
void parallelFor(std::size_t n, Work work) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) work(i);
  };
  std::vector<std::thread> threads;
  const unsigned count = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned t = 1; t < count; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
}

/// `count` random pairs of valid centres of `map` at least kMinPairDistance apart (fewer when
/// the map holds no such pairs after many tries), seeded.
std::vector<Query> randomQueries(const SafetyMap& map, int count, std::uint64_t seed) {
  const MaskGrid& valid = map.validLoiterMask();
  const GridGeometry& g = map.geometry();
  std::vector<std::size_t> cells;
  for (std::size_t i = 0; i < valid.size(); ++i)
    if (valid.data()[i] != 0) cells.push_back(i);
  std::vector<Query> queries;
  if (cells.empty()) return queries;
  std::mt19937_64 random(seed);
  const auto centre = [&](std::size_t cell) {
    const auto col = static_cast<std::ptrdiff_t>(cell % static_cast<std::size_t>(g.cols()));
    const auto row = static_cast<std::ptrdiff_t>(cell / static_cast<std::size_t>(g.cols()));
    return std::pair{g.cellCentreX(col), g.cellCentreY(row)};
  };
  for (int tries = 0; static_cast<int>(queries.size()) < count && tries < 100000; ++tries) {
    const auto [sx, sy] = centre(cells[random() % cells.size()]);
    const auto [gx, gy] = centre(cells[random() % cells.size()]);
    if (std::hypot(gx - sx, gy - sy) < kMinPairDistance) continue;
    const LoiterDirection d =
        random() % 2 == 0 ? LoiterDirection::kCounterClockwise : LoiterDirection::kClockwise;
    queries.push_back({sx, sy, gx, gy, d});
  }
  return queries;
}

/// The loiter for a centre under `planner`'s layers: the centre itself when valid there, else the
/// nearest valid centre; none when there is none.
std::optional<Loiter> loiterNear(const SafePlanner& planner, double x, double y, LoiterDirection d) {
  try {
    return planner.makeLoiter(x, y, d);
  } catch (const LoiterPlacementError& e) {
    return e.nearestValid();
  }
}

/// One DEM's experiment: its queries planned in both modes, and the flights of each wind speed.
struct DemExperiment {
  std::string error;
  std::vector<Query> queries;  ///< the paper scenario first
  std::map<Mode, std::vector<Planned>> planned;
  std::map<std::pair<Mode, double>, std::vector<Flight>> flights;
  std::map<std::pair<Mode, std::string>, std::vector<MissionOutcome>> missions;
  WindAwareLimits windAware;
};

WindEnvelope benchmarkEnvelope() {
  WindEnvelope envelope;
  envelope.maxWindSpeed = settings.windMax;
  envelope.controlReserve = settings.controlReserve;
  return envelope;
}

std::vector<Planned> planAll(const std::shared_ptr<const SafetyMap>& map, const DubinsAirplaneLimits& limits,
                             const PlannerOptions& options, const std::vector<Query>& queries) {
  const SafePlanner planner(map, limits, options);
  std::vector<Planned> planned(queries.size());
  PlanBudget budget;
  budget.seconds = settings.budget;
  parallelFor(queries.size(), [&](std::size_t i) {
    const Query& q = queries[i];
    const auto start = loiterNear(planner, q.startX, q.startY, q.startDirection);
    const auto goal = loiterNear(planner, q.goalX, q.goalY, LoiterDirection::kCounterClockwise);
    if (!start || !goal) return;
    Planned& p = planned[i];
    p.loitersFound = true;
    p.heightGain = goal->altitude - start->altitude;
    p.centreDistance = std::hypot(goal->centreX - start->centreX, goal->centreY - start->centreY);
    const double angle = p.heightGain > 0.0 ? limits.maxClimbAngle : limits.maxDescentAngle;
    p.climbStretch =
        p.heightGain == 0.0 ? 0.0 : std::abs(p.heightGain) / (std::tan(angle) * p.centreDistance);
    const auto began = std::chrono::steady_clock::now();
    const PlanResult result = planner.plan(*start, *goal, budget);
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    if (!result.solved()) return;
    p.solved = true;
    p.length = result.length;
    p.path = result.path;
    p.goal = result.goal;
  });
  return planned;
}

/// Flies every solved query in every direction at `windSpeed`, gust seeds from `seedBase`.
std::vector<Flight> flyAll(const SafetyMap& band, const std::vector<Planned>& planned, double windSpeed,
                           std::uint64_t seedBase) {
  struct Job {
    std::size_t query;
    int direction;
  };
  std::vector<Job> jobs;
  for (std::size_t q = 0; q < planned.size(); ++q)
    if (planned[q].solved)
      for (int d = 0; d < kDirections; ++d) jobs.push_back({q, d});
  std::vector<Flight> flights(jobs.size());
  FlightSimulationOptions options;
  options.goalLoiterTurns = kLoiterTurns;
  parallelFor(jobs.size(), [&](std::size_t j) {
    const Planned& p = planned[jobs[j].query];
    const double from = kTwoPi * jobs[j].direction / kDirections;  // compass bearing
    const std::uint64_t seed =
        seedBase + 1000 * jobs[j].query + static_cast<std::uint64_t>(jobs[j].direction);
    const WindParameters wind =
        steadyWindWithGusts(windComingFrom(windSpeed, headingFromYaw(from)), settings.gustSigma, seed);
    const FlightLog log = simulateFlight(p.path, p.goal, AircraftParameters{}, wind, options);
    const FlightBandReport r = auditFlightInBand(band, log.samples);
    Flight& f = flights[j];
    f.inBand = r.stayedInBand() && log.summary.completed;
    f.onPath = r.stayedInBandOnPath();
    f.onLoiter = r.stayedInBandOnLoiter() && log.summary.completed;
    f.worstExcursion = r.worstExcursion;
    f.minMargin = std::min(r.minLowerMargin(), r.minUpperMargin());
    f.maxCrossTrack = std::max(log.summary.maxCrossTrackOnPath, log.summary.maxCrossTrackOnLoiter);
  });
  return flights;
}

/// Flies the exported mission of every solved query in every direction in `wind` (gusts of
/// `wind.gustSigma`, or of --gust-sigma when it is negative), seeds as flyAll's.
std::vector<MissionOutcome> flyMissions(const SafetyMap& band, const std::vector<Planned>& planned,
                                        const MissionWind& wind, std::uint64_t seedBase) {
  std::vector<std::pair<std::size_t, int>> jobs;  // (query, direction)
  for (std::size_t q = 0; q < planned.size(); ++q)
    if (planned[q].solved)
      for (int d = 0; d < kDirections; ++d) jobs.push_back({q, d});
  // The exported mission of each solved query, as stp plan writes it: once per query.
  std::vector<WaypointMission> missions(planned.size());
  parallelFor(planned.size(), [&](std::size_t q) {
    if (!planned[q].solved) return;
    const MissionWaypoints waypoints = bandSafeWaypoints(planned[q].path, band, kWaypointTolerance);
    missions[q] = WaypointMission::fromSamples(waypoints.waypoints, planned[q].goal);
  });
  std::vector<MissionOutcome> outcomes(jobs.size());
  const double gustSigma = wind.gustSigma < 0.0 ? settings.gustSigma : wind.gustSigma;
  MissionFlightOptions options;
  options.goalLoiterTurns = kLoiterTurns;
  const AircraftParameters aircraft;
  parallelFor(jobs.size(), [&](std::size_t j) {
    const auto [query, direction] = jobs[j];
    const Planned& p = planned[query];
    const double from = kTwoPi * direction / kDirections;
    const std::uint64_t seed = seedBase + 1000 * query + static_cast<std::uint64_t>(direction);
    const WindParameters air =
        steadyWindWithGusts(windComingFrom(wind.speed, headingFromYaw(from)), gustSigma, seed);
    const MissionFlightLog log = simulateMission(missions[query], aircraft, air, options);
    const FlightBandReport r = auditFlightInBand(band, log.flight.samples);
    const std::vector<double> distance = horizontalDistanceToPath(p.path, p.goal, log.flight.samples);
    MissionOutcome& o = outcomes[j];
    for (std::size_t k = 0; k < distance.size(); ++k)
      if (!log.flight.samples[k].onGoalLoiter) o.maxDistance = std::max(o.maxDistance, distance[k]);
    double bound = 0.0;
    for (const LegSwitch& s : log.switches)
      bound = std::max(bound, waypointFollowerErrorBound(s.courseChange, aircraft.airspeed, aircraft));
    o.inBand = r.stayedInBand() && log.flight.summary.completed;
    o.withinBound = o.maxDistance <= kWaypointTolerance + bound;
    o.worstExcursion = r.worstExcursion;
    o.minMargin = std::min(r.minLowerMargin(), r.minUpperMargin());
  });
  return outcomes;
}

DemExperiment runExperiment(const std::string& demPath) {
  DemExperiment e;
  try {
    const bench::PaperScenario paper = bench::makePaperScenario(demPath);
    e.queries.push_back({paper.start.centreX, paper.start.centreY, paper.goal.centreX, paper.goal.centreY,
                         paper.start.direction});
    const std::uint64_t seed = settings.calibrate ? 7919 : 1;  // disjoint pairs for calibration
    for (const Query& q : randomQueries(*paper.map, settings.pairs, seed)) e.queries.push_back(q);

    const ElevationGrid dem = readElevationGrid(demPath);
    e.windAware = deriveWindAwareLimits(benchmarkEnvelope());
    SurfaceParameters windLayers;
    windLayers.loiterRadius = e.windAware.loiterRadius;
    const auto windMap = std::make_shared<const SafetyMap>(dem, windLayers);
    PlannerOptions windOptions;
    windOptions.windEnvelope = benchmarkEnvelope();
    windOptions.trackingMargin = settings.calibrate ? 0.0 : settings.margin;

    if (!settings.calibrate)
      e.planned[Mode::kStillAir] = planAll(paper.map, DubinsAirplaneLimits{}, {}, e.queries);
    e.planned[Mode::kWindAware] = planAll(windMap, e.windAware.limits, windOptions, e.queries);
    const std::uint64_t seedBase = settings.calibrate ? 5'000'000 : 0;
    for (const auto& [mode, planned] : e.planned) {
      const SafetyMap& band = mode == Mode::kStillAir ? *paper.map : *windMap;
      for (const double w : kWindSpeeds) e.flights[{mode, w}] = flyAll(band, planned, w, seedBase);
      if (!settings.calibrate)
        for (const MissionWind& wind : missionWinds())
          e.missions[{mode, wind.name}] = flyMissions(band, planned, wind, seedBase);
    }
  } catch (const std::exception& ex) {
    e.error = ex.what();
  }
  return e;
}

void writeQueryCsv(const std::string& dem, const DemExperiment& e) {
  static std::mutex mutex;
  static bool header = false;
  const std::lock_guard<std::mutex> lock(mutex);
  std::ofstream out(settings.queryCsv, header ? std::ios::app : std::ios::trunc);
  out << std::setprecision(10);  // LV95 coordinates have seven digits before the point
  if (!header) {
    out << "dem,mode,query,start_x,start_y,start_direction,goal_x,goal_y,loiters_found,height_gain_m,"
           "centre_distance_m,climb_stretch,solved,length_m,seconds\n";
    header = true;
  }
  for (const auto& [mode, planned] : e.planned)
    for (std::size_t i = 0; i < planned.size(); ++i) {
      const Planned& p = planned[i];
      const Query& q = e.queries[i];
      out << dem << ',' << modeName(mode) << ',' << i << ',' << q.startX << ',' << q.startY << ','
          << (q.startDirection == LoiterDirection::kClockwise ? "cw" : "ccw") << ',' << q.goalX << ','
          << q.goalY << ',' << p.loitersFound << ',' << p.heightGain << ',' << p.centreDistance << ','
          << p.climbStretch << ',' << p.solved << ',' << p.length << ',' << p.seconds << '\n';
    }
}

DemExperiment& experiment(const std::string& demPath) {
  static std::map<std::string, DemExperiment> cache;
  auto it = cache.find(demPath);
  if (it == cache.end()) {
    it = cache.emplace(demPath, runExperiment(demPath)).first;
    if (it->second.error.empty()) writeQueryCsv(bench::demName(demPath), it->second);
  }
  return it->second;
}

void writeCsvRow(const std::string& dem, Mode mode, double w, const std::vector<Flight>& flights) {
  static std::mutex mutex;
  static bool header = false;
  const std::lock_guard<std::mutex> lock(mutex);
  std::ofstream out(settings.csv, header ? std::ios::app : std::ios::trunc);
  if (!header) {
    out << "dem,mode,wind_mps,flight,in_band,in_band_on_path,in_band_on_loiter,worst_excursion_m,min_margin_"
           "m,"
           "max_cross_track_m\n";
    header = true;
  }
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const Flight& f = flights[i];
    out << dem << ',' << modeName(mode) << ',' << w << ',' << i << ',' << f.inBand << ',' << f.onPath << ','
        << f.onLoiter << ',' << f.worstExcursion << ',' << f.minMargin << ',' << f.maxCrossTrack << '\n';
  }
}

void flyability(benchmark::State& state, const std::string& demPath, Mode mode, double w) {
  DemExperiment* e = nullptr;
  for (auto _ : state) e = &experiment(demPath);
  if (!e->error.empty()) {
    state.SkipWithError(e->error.c_str());
    return;
  }
  const std::vector<Planned>& planned = e->planned.at(mode);
  const std::vector<Flight>& flights = e->flights.at({mode, w});
  writeCsvRow(bench::demName(demPath), mode, w, flights);
  const auto share = [&](auto member) {
    std::size_t n = 0;
    for (const Flight& f : flights) n += f.*member;
    return flights.empty() ? 0.0 : 100.0 * static_cast<double>(n) / static_cast<double>(flights.size());
  };
  double worst = 0.0;
  double minMargin = std::numeric_limits<double>::infinity();
  double xtrack = 0.0;
  for (const Flight& f : flights) {
    worst = std::max(worst, f.worstExcursion);
    minMargin = std::min(minMargin, f.minMargin);
    xtrack = std::max(xtrack, f.maxCrossTrack);
  }
  std::size_t solved = 0;
  std::size_t steep = 0, steepSolved = 0, gentle = 0, gentleSolved = 0;
  double longestPlan = 0.0;
  for (const Planned& p : planned) {
    solved += p.solved;
    longestPlan = std::max(longestPlan, p.seconds);
    if (!p.loitersFound) continue;
    const bool isSteep = p.climbStretch > 1.0;
    (isSteep ? steep : gentle) += 1;
    (isSteep ? steepSolved : gentleSolved) += p.solved;
  }
  state.counters["steep"] = static_cast<double>(steep);
  state.counters["steep_solved"] = static_cast<double>(steepSolved);
  state.counters["gentle"] = static_cast<double>(gentle);
  state.counters["gentle_solved"] = static_cast<double>(gentleSolved);
  state.counters["longest_plan_s"] = longestPlan;
  state.counters["queries"] = static_cast<double>(planned.size());
  state.counters["solved"] = static_cast<double>(solved);
  state.counters["paper_solved"] = planned.front().solved ? 1.0 : 0.0;
  state.counters["flights"] = static_cast<double>(flights.size());
  state.counters["in_band_pct"] = share(&Flight::inBand);
  state.counters["path_pct"] = share(&Flight::onPath);
  state.counters["loiter_pct"] = share(&Flight::onLoiter);
  state.counters["worst_exc_m"] = worst;
  state.counters["min_margin_m"] = minMargin;
  state.counters["max_xtrack_m"] = xtrack;
  if (mode == Mode::kWindAware && e->planned.count(Mode::kStillAir) > 0) {
    const std::vector<Planned>& still = e->planned.at(Mode::kStillAir);
    double cost = 0.0;
    std::size_t both = 0;
    std::size_t stillSolved = 0;
    for (std::size_t i = 0; i < planned.size(); ++i) {
      if (!still[i].solved) continue;
      ++stillSolved;
      if (!planned[i].solved) continue;
      ++both;
      cost += planned[i].length / still[i].length - 1.0;
    }
    if (both > 0) state.counters["len_cost_pct"] = 100.0 * cost / static_cast<double>(both);
    if (stillSolved > 0)
      state.counters["solved_of_still_air_pct"] =
          100.0 * static_cast<double>(both) / static_cast<double>(stillSolved);
  }
  if (mode == Mode::kWindAware) {
    state.counters["turn_radius_m"] = e->windAware.limits.turnRadius;
    state.counters["climb_deg"] = e->windAware.limits.maxClimbAngle * 180.0 / kPi;
    state.counters["margin_m"] = settings.calibrate ? 0.0 : settings.margin;
  }
}

void missionFlyability(benchmark::State& state, const std::string& demPath, Mode mode,
                       const std::string& wind) {
  DemExperiment* e = nullptr;
  for (auto _ : state) e = &experiment(demPath);
  if (!e->error.empty()) {
    state.SkipWithError(e->error.c_str());
    return;
  }
  const std::vector<MissionOutcome>& outcomes = e->missions.at({mode, wind});
  std::size_t inBand = 0, withinBound = 0;
  double worst = 0.0, maxDistance = 0.0;
  double minMargin = std::numeric_limits<double>::infinity();
  for (const MissionOutcome& o : outcomes) {
    inBand += o.inBand;
    withinBound += o.withinBound;
    worst = std::max(worst, o.worstExcursion);
    minMargin = std::min(minMargin, o.minMargin);
    maxDistance = std::max(maxDistance, o.maxDistance);
  }
  const auto percent = [&](std::size_t n) {
    return outcomes.empty() ? 0.0 : 100.0 * static_cast<double>(n) / static_cast<double>(outcomes.size());
  };
  state.counters["flights"] = static_cast<double>(outcomes.size());
  state.counters["in_band_pct"] = percent(inBand);
  state.counters["within_bound_pct"] = percent(withinBound);
  state.counters["worst_exc_m"] = worst;
  state.counters["min_margin_m"] = minMargin;
  state.counters["max_dist_m"] = maxDistance;
}

/// A 10 km path of straights, turns and a climbing helix at 66.67 m radius.
FlightPath tenKilometres() {
  FlightPath path;
  DubinsState state{0.0, 0.0, 1000.0, 0.0};
  const double r = 66.67;
  const double gamma = 0.1;
  while (path.length() < 10000.0) {
    const DubinsPath::SegmentSpec legs[] = {{DubinsSegmentKind::kStraight, 900.0, 0.0, 0.0},
                                            {DubinsSegmentKind::kLeftArc, 0.5 * kPi * r, 1.0 / r, 0.0},
                                            {DubinsSegmentKind::kStraight, 400.0, 0.0, gamma},
                                            {DubinsSegmentKind::kRightArc, 0.5 * kPi * r, -1.0 / r, -gamma}};
    const DubinsPath leg(state, legs, 4);
    path.append(leg);
    state = path.endState();
  }
  return path;
}

void simulate10km(benchmark::State& state) {
  const FlightPath path = tenKilometres();
  Loiter goal;
  goal.radius = 66.67;
  goal.altitude = path.endState().z;
  goal.direction = LoiterDirection::kCounterClockwise;
  const DubinsState end = path.endState();
  // The circle the path's end state is tangent to, on its left.
  goal.centreX = end.x - goal.radius * std::sin(end.heading);
  goal.centreY = end.y + goal.radius * std::cos(end.heading);
  FlightSimulationOptions options;
  options.goalLoiterTurns = 0.0;
  const WindParameters wind = steadyWindWithGusts(windComingFrom(8.0, 0.3), 1.0, 1);
  std::size_t steps = 0;
  for (auto _ : state) {
    const FlightLog log = simulateFlight(path, goal, AircraftParameters{}, wind, options);
    steps = log.samples.size();
    benchmark::DoNotOptimize(log.samples.back().position.x());
  }
  state.counters["path_km"] = path.length() / 1000.0;
  state.counters["steps"] = static_cast<double>(steps);
}

void model10km(benchmark::State& state) {
  const FixedWingModel model{AircraftParameters{}};
  const std::size_t steps = static_cast<std::size_t>(10000.0 / 15.0 / 0.02);
  for (auto _ : state) {
    AircraftState s;
    const AircraftCommand command{0.1, 15.0, 0.5};
    const Eigen::Vector3d wind(3.0, -2.0, 0.0);
    for (std::size_t i = 0; i < steps; ++i) s = model.step(s, command, wind, 0.02);
    benchmark::DoNotOptimize(s.position.x());
  }
  state.counters["steps"] = static_cast<double>(steps);
}

bool takeFlag(const char* arg, const char* name, std::string& value) {
  const std::size_t n = std::strlen(name);
  if (std::strncmp(arg, name, n) != 0 || arg[n] != '=') return false;
  value = arg + n + 1;
  return true;
}

void takeSettings(int& argc, char** argv) {
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    std::string v;
    if (takeFlag(argv[i], "--pairs", v)) {
      settings.pairs = std::stoi(v);
    } else if (takeFlag(argv[i], "--budget", v)) {
      settings.budget = std::stod(v);
    } else if (takeFlag(argv[i], "--wind-max", v)) {
      settings.windMax = std::stod(v);
    } else if (takeFlag(argv[i], "--control-reserve", v)) {
      settings.controlReserve = std::stod(v);
    } else if (takeFlag(argv[i], "--margin", v)) {
      settings.margin = std::stod(v);
    } else if (takeFlag(argv[i], "--gust-sigma", v)) {
      settings.gustSigma = std::stod(v);
    } else if (takeFlag(argv[i], "--csv", v)) {
      settings.csv = v;
    } else if (takeFlag(argv[i], "--query-csv", v)) {
      settings.queryCsv = v;
    } else if (std::strcmp(argv[i], "--calibrate") == 0) {
      settings.calibrate = true;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
}

void registerAll() {
  benchmark::RegisterBenchmark("simulate_10km", simulate10km)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("model_10km", model10km)->Unit(benchmark::kMillisecond);
  for (const std::string& path : demPaths) {
    for (const Mode mode : {Mode::kStillAir, Mode::kWindAware}) {
      if (settings.calibrate && mode == Mode::kStillAir) continue;
      for (const double w : kWindSpeeds) {
        const std::string name = std::string("flyability/") + bench::demName(path) + "/" + modeName(mode) +
                                 "/W" + std::to_string(static_cast<int>(w));
        benchmark::RegisterBenchmark(name.c_str(),
                                     [path, mode, w](benchmark::State& s) { flyability(s, path, mode, w); })
            ->Iterations(1)
            ->Unit(benchmark::kSecond);
      }
      if (settings.calibrate) continue;
      for (const MissionWind& wind : missionWinds()) {
        const std::string name =
            std::string("mission/") + bench::demName(path) + "/" + modeName(mode) + "/" + wind.name;
        const std::string windName = wind.name;
        benchmark::RegisterBenchmark(
            name.c_str(),
            [path, mode, windName](benchmark::State& s) { missionFlyability(s, path, mode, windName); })
            ->Iterations(1)
            ->Unit(benchmark::kSecond);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  demPaths = stp::bench::takeDemArguments(argc, argv);
  takeSettings(argc, argv);
  registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
