// The paper's planning experiment (Sec. VI-C) on real terrain:
//   start centre = map centre + (0.4 W, -0.35 H), goal centre = map centre + (-0.4 W, 0.4 H), each
//   snapped to the nearest valid loiter centre; R = 66.67 m, climb and descent 8.6 deg, band
//   50-120 m; `runs` seeds per experiment under a time budget.
// Experiments per DEM: circle goal with RRT* (the paper's method), circle goal with RRT, and the
// paper's baseline, a conventional pose goal (one start and one goal pose with random headings).
// Lengths are true geometric lengths (sums of Dubins segment lengths).
//
//   build/benchmarks/planner_benchmark [--dem=PATH ...] [--runs=20] [--budget=5]
//       [--range=600] [--goal-bias=0.05] [--circle-states=16] [--medium=suboptimal]
//       [--csv=planner_benchmark.csv] [--log-prefix=planner_benchmark] [google benchmark flags]
//
// Besides the CSV of every run, one log per DEM, <prefix>_<dem>.log, in OMPL's benchmark format:
// one experiment (the DEM's scenario) holding every planner, as OMPL's Benchmark writes it, because
// ompl_benchmark_statistics.py (Debian: ompl-demos) reads one experiment per file:
//   ompl_benchmark_statistics planner_benchmark_*.log -d planner_benchmark.db   (then Planner Arena)

#include <benchmark/benchmark.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "stp/io/GeoTiff.hpp"
#include "stp/ompl/BandStateSampler.hpp"
#include "stp/ompl/NearestNeighborsDubins.hpp"
#include "stp/ompl/TerrainValidity.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "stp/safety/BandCertifier.hpp"
#include "support/BenchmarkDems.hpp"
#include "support/PaperScenario.hpp"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kDeg = stp::kPi / 180.0;
const stp::DubinsAirplaneLimits kLimits{66.67, 8.6 * kDeg, 8.6 * kDeg};

struct Settings {
  int runs = 20;
  double budget = 5.0;
  stp::PlannerOptions options;  // planner and seed are set per experiment and run
  std::string csv = "planner_benchmark.csv";
  std::string logPrefix = "planner_benchmark";
};
Settings gSettings;

/// One planning run as recorded in the CSV and the OMPL log.
struct Run {
  std::string dem;
  std::string experiment;
  int seed = 0;
  bool solved = false;
  double time = 0.0;                                     // [s] spent
  double firstSolution = -1.0;                           // [s], -1 when none
  double length = 0.0;                                   // [m] at the end of the budget
  std::optional<std::size_t> iterations = std::nullopt;  // none when the query was refused before planning
  std::size_t treeStates = 0;
  bool audited = false;
};
std::vector<Run> gRuns;
std::map<std::string, std::time_t> gExperimentStart;  // DEM -> when its first run began

void noteExperimentStart(const std::string& dem) { gExperimentStart.emplace(dem, std::time(nullptr)); }

using Scenario = stp::bench::PaperScenario;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void report(benchmark::State& state, const std::vector<Run>& runs) {
  std::vector<double> first;
  std::vector<double> lengths;
  int solved = 0;
  for (const Run& r : runs) {
    if (r.solved) {
      ++solved;
      first.push_back(r.firstSolution);
      lengths.push_back(r.length);
    }
  }
  state.counters["success_pct"] = 100.0 * solved / static_cast<double>(std::max<std::size_t>(runs.size(), 1));
  state.counters["first_s_median"] = median(first);
  state.counters["first_s_min"] = first.empty() ? 0.0 : *std::min_element(first.begin(), first.end());
  state.counters["first_s_max"] = first.empty() ? 0.0 : *std::max_element(first.begin(), first.end());
  state.counters["length_m_median"] = median(lengths);
  state.counters["length_m_min"] = lengths.empty() ? 0.0 : *std::min_element(lengths.begin(), lengths.end());
}

/// A count as a CSV or OMPL log field: empty when there is none.
std::string field(const std::optional<std::size_t>& count) { return count ? std::to_string(*count) : ""; }

/// The paper's method through the facade: circle start and goal.
void BM_CircleGoal(benchmark::State& state, const Scenario* scenario, stp::PlannerKind planner) {
  noteExperimentStart(scenario->name);
  std::vector<Run> runs;
  int seed = 0;
  for (auto _ : state) {
    ++seed;
    stp::PlannerOptions options = gSettings.options;
    options.planner = planner;
    options.seed = static_cast<std::uint64_t>(seed);
    const stp::SafePlanner safe(scenario->map, kLimits, options);
    stp::PlanBudget budget;
    budget.seconds = gSettings.budget;
    const stp::PlanResult result = safe.plan(scenario->start, scenario->goal, budget);
    state.SetIterationTime(result.planningTime);
    Run run{scenario->name, std::string("circle_") + stp::toString(planner), seed};
    run.solved = result.solved();
    run.time = result.planningTime;
    run.firstSolution = result.timeToFirstSolution.value_or(-1.0);
    run.length = result.length;
    run.iterations = result.iterations;
    run.treeStates = result.diagnostics.treeStates;
    run.audited = result.solved() && result.audit.passed;
    if (result.status == stp::PlanStatus::kRejectedByAudit) state.SkipWithError("a path failed the audit");
    runs.push_back(run);
  }
  report(state, runs);
  gRuns.insert(gRuns.end(), runs.begin(), runs.end());
}

/// The paper's baseline: one start pose and one goal pose, random headings, no circles. Built
/// from the same OMPL pieces as the facade (same validity, motion checks and sampler).
void BM_PoseGoal(benchmark::State& state, const Scenario* scenario) {
  noteExperimentStart(scenario->name);
  std::vector<Run> runs;
  int seed = 0;
  auto band = std::make_shared<const stp::TerrainBand>(scenario->map);
  auto cells = std::make_shared<const stp::BandCells>(band);
  for (auto _ : state) {
    ++seed;
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    std::uniform_real_distribution<double> heading(-stp::kPi, stp::kPi);
    const stp::Bounds b = scenario->map->geometry().bounds();
    auto space = std::make_shared<stp::DubinsAirplaneStateSpace>(
        kLimits, stp::PositionBox{b.minX, b.maxX, b.minY, b.maxY, 0.0, 9000.0});
    space->setLongestValidSegmentLength(scenario->map->geometry().cellSize());
    std::uint64_t samplerSeed = static_cast<std::uint64_t>(seed) * 7919u;
    space->setStateSamplerAllocator([cells, samplerSeed](const ob::StateSpace* s) mutable {
      return std::make_shared<stp::BandStateSampler>(s, cells, ++samplerSeed);
    });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<stp::TerrainValidityChecker>(si, band));
    si->setMotionValidator(std::make_shared<stp::TerrainMotionValidator>(si, band));
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<stp::DubinsAirplaneStateSpace> start(space);
    ob::ScopedState<stp::DubinsAirplaneStateSpace> goal(space);
    start->set({scenario->start.centreX, scenario->start.centreY, scenario->start.altitude, heading(rng)});
    goal->set({scenario->goal.centreX, scenario->goal.centreY, scenario->goal.altitude, heading(rng)});
    pdef->setStartAndGoalStates(start, goal, 1e-6);
    pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    auto planner = std::make_shared<og::RRTstar>(si);
    planner->setRange(600.0);
    planner->setNearestNeighbors<stp::NearestNeighborsDubins>();
    planner->setProblemDefinition(pdef);
    planner->setup();
    Run run{scenario->name, "pose_rrtstar", seed};
    const auto began = std::chrono::steady_clock::now();
    auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    };
    pdef->setIntermediateSolutionCallback(
        [&](const ob::Planner*, const std::vector<const ob::State*>&, ob::Cost) {
          if (run.firstSolution < 0.0) run.firstSolution = elapsed();
        });
    planner->solve(ob::timedPlannerTerminationCondition(gSettings.budget));
    run.time = elapsed();
    state.SetIterationTime(run.time);
    run.solved = pdef->hasExactSolution();
    if (run.solved) {
      const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
      for (std::size_t i = 0; i + 1 < path->getStateCount(); ++i) {
        run.length +=
            space
                ->path(path->getState(static_cast<unsigned>(i)), path->getState(static_cast<unsigned>(i + 1)))
                .length();
      }
      if (run.firstSolution < 0.0) run.firstSolution = run.time;
    }
    run.iterations = planner->numIterations();
    runs.push_back(run);
  }
  report(state, runs);
  gRuns.insert(gRuns.end(), runs.begin(), runs.end());
}

/// Random tree-edge-like motions on a map: pairs of states inside the band about 300 m apart.
std::vector<stp::DubinsPath> sampleMotions(const Scenario& scenario, std::size_t count) {
  const stp::DubinsAirplane airplane(kLimits);
  const stp::SafetyMap& map = *scenario.map;
  std::mt19937_64 rng(5);
  const stp::Bounds b = map.geometry().bounds();
  std::uniform_real_distribution<double> ux(b.minX, b.maxX);
  std::uniform_real_distribution<double> uy(b.minY, b.maxY);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto bandState = [&](double x, double y) -> std::optional<stp::DubinsState> {
    const auto lo = map.tryMinSurface(x, y);
    const auto hi = map.tryMaxSurface(x, y);
    if (!lo || !hi || !(*hi > *lo)) return std::nullopt;
    return stp::DubinsState{x, y, *lo + unit(rng) * (*hi - *lo), 2.0 * stp::kPi * unit(rng) - stp::kPi};
  };
  std::vector<stp::DubinsPath> motions;
  while (motions.size() < count) {
    const auto a = bandState(ux(rng), uy(rng));
    if (!a) continue;
    const double angle = 2.0 * stp::kPi * unit(rng);
    const auto z = bandState(a->x + 300.0 * std::cos(angle), a->y + 300.0 * std::sin(angle));
    if (!z) continue;
    motions.push_back(airplane.solve(*a, *z).path);
  }
  return motions;
}

/// Motion checks per second with the certifier the planner uses (continuous guarantee).
void BM_CertifyMotion(benchmark::State& state, const Scenario* scenario) {
  const stp::BandCertifier certifier(scenario->map->minSurfaceLayer(), scenario->map->maxSurfaceLayer());
  const auto motions = sampleMotions(*scenario, 256);
  std::size_t i = 0;
  std::size_t safe = 0;
  for (auto _ : state) {
    const stp::DubinsPath& path = motions[i++ % motions.size()];
    const auto result = certifier.certify(path, path.maxVerticalSlope());
    safe += result.safe ? 1 : 0;
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["certified_pct"] =
      100.0 * static_cast<double>(safe) / static_cast<double>(state.iterations());
}

/// Reference: points every 1 m along the path against the bilinear layers (no guarantee between
/// them; what a dense DiscreteMotionValidator would do).
void BM_PointSampledMotion(benchmark::State& state, const Scenario* scenario) {
  const auto motions = sampleMotions(*scenario, 256);
  const stp::SafetyMap& map = *scenario->map;
  std::size_t i = 0;
  for (auto _ : state) {
    const stp::DubinsPath& path = motions[i++ % motions.size()];
    bool inside = true;
    for (double s = 0.0; s <= path.length() && inside; s += 1.0) {
      const stp::DubinsState p = path.stateAt(s);
      const auto lo = map.tryMinSurface(p.x, p.y);
      const auto hi = map.tryMaxSurface(p.x, p.y);
      inside = lo && hi && p.z > *lo && p.z < *hi;
    }
    benchmark::DoNotOptimize(inside);
  }
  state.SetItemsProcessed(state.iterations());
}

void writeCsv() {
  std::ofstream out(gSettings.csv);
  out << "dem,experiment,seed,solved,time_s,first_solution_s,length_m,iterations,tree_states,audit_passed\n";
  for (const Run& r : gRuns) {
    out << r.dem << ',' << r.experiment << ',' << r.seed << ',' << r.solved << ',' << r.time << ','
        << r.firstSolution << ',' << r.length << ',' << field(r.iterations) << ',' << r.treeStates << ','
        << r.audited << '\n';
  }
}

/// OMPL's benchmark log format: one file per DEM, <prefix>_<dem>.log, holding one experiment with
/// one "planner" per way of planning (circle_<planner>, pose_rrtstar).
void writeOmplLogs() {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  std::map<std::string, std::map<std::string, std::vector<Run>>> byDem;
  for (const Run& r : gRuns) byDem[r.dem][r.experiment].push_back(r);
  for (const auto& [dem, experiments] : byDem) {
    const std::string path = gSettings.logPrefix + "_" + dem + ".log";
    std::ofstream out(path);
    if (!out) {
      std::fprintf(stderr, "planner_benchmark: cannot write %s\n", path.c_str());
      continue;
    }
    const std::time_t started = gExperimentStart.count(dem) != 0 ? gExperimentStart[dem] : std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::localtime(&started));
    double total = 0.0;
    for (const auto& e : experiments) {
      for (const Run& r : e.second) total += r.time;
    }
    // Debian's ompl/config.h leaves OMPL_VERSION empty; the numeric parts are set.
    out << "OMPL version " << OMPL_MAJOR_VERSION << '.' << OMPL_MINOR_VERSION << '.' << OMPL_PATCH_VERSION
        << "\n";
    out << "Experiment " << dem << "\n";
    out << "Running on " << host << "\n";
    out << "Starting at " << date << "\n";
    out << "<<<|\nsafe_terrain_planner planner_benchmark: paper scenario on " << dem
        << ", R 66.67 m, climb/descent 8.6 deg, band 50-120 m\n|>>>\n";
    out << "0 is the random seed\n";
    out << gSettings.budget << " seconds per run\n";
    out << "8192 MB per run\n";
    out << gSettings.runs << " runs per planner\n";
    out << total << " seconds spent to collect the data\n";
    out << "0 enum types\n";
    out << experiments.size() << " planners\n";
    for (const auto& [name, runs] : experiments) {
      out << name << "\n0 common properties\n";
      out << "6 properties for each run\n";
      out << "time REAL\nsolved BOOLEAN\nsolution length REAL\ntime to first solution REAL\n"
          << "iterations INTEGER\ncorrect solution BOOLEAN\n";
      out << runs.size() << " runs\n";
      for (const Run& r : runs) {
        out << r.time << "; " << (r.solved ? 1 : 0) << "; ";
        if (r.solved) {
          out << r.length << "; " << r.firstSolution << "; ";
        } else {
          out << "; ; ";
        }
        out << field(r.iterations) << "; ";
        if (r.solved) out << (r.audited || r.experiment.rfind("pose", 0) == 0 ? 1 : 0);
        out << "; \n";
      }
      out << ".\n";
    }
    std::printf("wrote %s\n", path.c_str());
  }
}

std::vector<std::unique_ptr<Scenario>> gScenarios;

}  // namespace

int main(int argc, char** argv) {
  const auto dems = stp::bench::takeDemArguments(argc, argv);
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--runs=", 7) == 0) {
      gSettings.runs = std::max(1, std::atoi(argv[i] + 7));
    } else if (std::strncmp(argv[i], "--budget=", 9) == 0) {
      gSettings.budget = std::max(0.01, std::atof(argv[i] + 9));
    } else if (std::strncmp(argv[i], "--range=", 8) == 0) {
      gSettings.options.range = std::atof(argv[i] + 8);
    } else if (std::strncmp(argv[i], "--goal-bias=", 12) == 0) {
      gSettings.options.goalBias = std::atof(argv[i] + 12);
    } else if (std::strncmp(argv[i], "--circle-states=", 16) == 0) {
      gSettings.options.circleStates = static_cast<std::size_t>(std::max(1, std::atoi(argv[i] + 16)));
    } else if (std::strcmp(argv[i], "--medium=suboptimal") == 0) {
      gSettings.options.mediumAltitude = stp::MediumAltitudeMode::kSubOptimal;
    } else if (std::strncmp(argv[i], "--csv=", 6) == 0) {
      gSettings.csv = argv[i] + 6;
    } else if (std::strncmp(argv[i], "--log-prefix=", 13) == 0) {
      gSettings.logPrefix = argv[i] + 13;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  if (dems.empty()) {
    benchmark::RegisterBenchmark("BM_CircleGoal/no_dem", [](benchmark::State& state) {
      state.SkipWithError("no DEMs: pass --dem=PATH or provide ../shared/dems");
      for (auto _ : state) {
      }
    });
  }
  for (const auto& path : dems) {
    gScenarios.push_back(std::make_unique<Scenario>(stp::bench::makePaperScenario(path)));
    const Scenario* s = gScenarios.back().get();
    for (const stp::PlannerKind planner : stp::kPlannerKinds) {
      benchmark::RegisterBenchmark(("BM_CircleGoal/" + s->name + "/" + stp::toString(planner)).c_str(),
                                   BM_CircleGoal, s, planner)
          ->Iterations(gSettings.runs)
          ->UseManualTime()
          ->Unit(benchmark::kSecond);
    }
    benchmark::RegisterBenchmark(("BM_CertifyMotion/" + s->name).c_str(), BM_CertifyMotion, s);
    benchmark::RegisterBenchmark(("BM_PointSampledMotion/" + s->name).c_str(), BM_PointSampledMotion, s);
    benchmark::RegisterBenchmark(("BM_PoseGoal/" + s->name + "/rrtstar").c_str(), BM_PoseGoal, s)
        ->Iterations(gSettings.runs)
        ->UseManualTime()
        ->Unit(benchmark::kSecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (!gRuns.empty()) {
    writeCsv();
    writeOmplLogs();
  }
  return 0;
}
