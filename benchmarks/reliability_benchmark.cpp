// How promptly SafePlanner::plan returns once its wall-clock budget has run out, or once another
// thread has called CancellationToken::cancel() (target: within 50 ms). On each DEM (the
// shared real DEMs and the demo DEM) the paper's query of planner_benchmark (start at map centre +
// (0.4 W, -0.35 H), goal at centre + (-0.4 W, 0.4 H), snapped to valid loiter centres) is planned
// with RRT* refining until the budget ends, `runs` seeds each.
//
//   build/benchmarks/reliability_benchmark [--dem=PATH ...] [--runs=50] [--budget=0.5]
//       [--cancel-after=0.3] [google benchmark flags]
//
// Counters: overshoot_max_ms / overshoot_mean_ms = time plan() took beyond its budget (deadline)
// or beyond the cancel() call (cancellation); tree_states_mean = the tree size at the end;
// unchecked = solved results without a passed audit (must be 0).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "stp/io/GeoTiff.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "support/BenchmarkDems.hpp"
#include "support/PaperScenario.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = stp::kPi / 180.0;
const stp::DubinsAirplaneLimits kLimits{66.67, 8.6 * kDeg, 8.6 * kDeg};

struct Settings {
  int runs = 50;
  double budget = 0.5;       // [s]
  double cancelAfter = 0.3;  // [s]
};
Settings gSettings;

using Scenario = stp::bench::PaperScenario;

struct Tally {
  double maxOvershoot = 0.0;
  double sumOvershoot = 0.0;
  double sumTree = 0.0;
  int runs = 0;
  int solved = 0;
  int unchecked = 0;

  void add(const stp::PlanResult& r, double overshoot) {
    maxOvershoot = std::max(maxOvershoot, overshoot);
    sumOvershoot += overshoot;
    sumTree += static_cast<double>(r.diagnostics.treeStates);
    ++runs;
    if (r.solved()) {
      ++solved;
      if (!r.audit.passed || r.path.empty()) ++unchecked;
    } else if (!r.path.empty()) {
      ++unchecked;
    }
  }
  void report(benchmark::State& state) const {
    state.counters["overshoot_max_ms"] = 1e3 * maxOvershoot;
    state.counters["overshoot_mean_ms"] = 1e3 * sumOvershoot / std::max(1, runs);
    state.counters["tree_states_mean"] = sumTree / std::max(1, runs);
    state.counters["solved"] = solved;
    state.counters["unchecked"] = unchecked;
  }
};

/// plan() with a wall-clock budget: the overshoot is the time beyond the budget.
void BM_DeadlineOvershoot(benchmark::State& state, const std::shared_ptr<Scenario>& s) {
  Tally tally;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const stp::SafePlanner planner(s->map, kLimits, stp::PlannerOptions{stp::PlannerKind::kRrtStar, seed++});
    stp::PlanBudget budget;
    budget.seconds = gSettings.budget;
    const auto began = Clock::now();
    const stp::PlanResult r = planner.plan(s->start, s->goal, budget);
    const double spent = std::chrono::duration<double>(Clock::now() - began).count();
    tally.add(r, spent - gSettings.budget);
    benchmark::DoNotOptimize(r.length);
  }
  tally.report(state);
}

/// plan() cancelled from another thread: the overshoot is the time from cancel() to the return.
void BM_CancellationLatency(benchmark::State& state, const std::shared_ptr<Scenario>& s) {
  Tally tally;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const stp::SafePlanner planner(s->map, kLimits, stp::PlannerOptions{stp::PlannerKind::kRrtStar, seed++});
    stp::PlanBudget budget;
    budget.seconds = 600.0;
    stp::PlanCallbacks callbacks;
    callbacks.cancellation = stp::CancellationToken();
    Clock::time_point cancelledAt;
    std::thread canceller([&, token = *callbacks.cancellation] {
      std::this_thread::sleep_for(std::chrono::duration<double>(gSettings.cancelAfter));
      cancelledAt = Clock::now();
      token.cancel();
    });
    const stp::PlanResult r = planner.plan(s->start, s->goal, budget, callbacks);
    const auto returned = Clock::now();
    canceller.join();
    tally.add(r, std::chrono::duration<double>(returned - cancelledAt).count());
    benchmark::DoNotOptimize(r.length);
  }
  tally.report(state);
}

double numberArgument(const char* arg, const char* prefix, double fallback) {
  const std::size_t n = std::strlen(prefix);
  return std::strncmp(arg, prefix, n) == 0 ? std::atof(arg + n) : fallback;
}

}  // namespace

int main(int argc, char** argv) {
  auto dems = stp::bench::takeDemArguments(argc, argv);
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const double runs = numberArgument(argv[i], "--runs=", -1.0);
    const double budget = numberArgument(argv[i], "--budget=", -1.0);
    const double cancelAfter = numberArgument(argv[i], "--cancel-after=", -1.0);
    if (runs > 0) {
      gSettings.runs = static_cast<int>(runs);
    } else if (budget > 0) {
      gSettings.budget = budget;
    } else if (cancelAfter > 0) {
      gSettings.cancelAfter = cancelAfter;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  dems.push_back(STP_BENCH_DEMO_DEM);
  for (const std::string& path : dems) {
    const auto s = std::make_shared<Scenario>(stp::bench::makePaperScenario(path));
    const auto runs = static_cast<benchmark::IterationCount>(gSettings.runs);
    benchmark::RegisterBenchmark(("BM_DeadlineOvershoot/" + s->name).c_str(), BM_DeadlineOvershoot, s)
        ->Iterations(runs)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_CancellationLatency/" + s->name).c_str(), BM_CancellationLatency, s)
        ->Iterations(runs)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
