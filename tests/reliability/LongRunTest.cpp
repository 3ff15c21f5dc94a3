// Long run: thousands of plan/clear cycles on one planner and one map. No crash, no
// leak (under .ci/sanitize, LeakSanitizer checks explicitly after the cycles), and the resident
// memory grows by less than 10 MB between the end of a warm-up and the last cycle.
// Cycles: 400 by default (CI), 10 000 with STP_FULL_PROPERTY_TESTS=1.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "support/Figures.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define STP_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define STP_TEST_ASAN 1
#endif
#ifdef STP_TEST_ASAN
#include <sanitizer/allocator_interface.h>
#include <sanitizer/lsan_interface.h>
#endif

namespace stp {
namespace {

constexpr double kDeg = kPi / 180.0;
const DubinsAirplaneLimits kLimits{66.67, 8.6 * kDeg, 8.6 * kDeg};

/// Resident set size [bytes] from /proc/self/statm (second field, in pages).
double residentBytes() {
  std::ifstream statm("/proc/self/statm");
  long total = 0;
  long resident = 0;
  statm >> total >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

int cycleCount() {
  const char* full = std::getenv("STP_FULL_PROPERTY_TESTS");
  return full != nullptr && std::string(full) == "1" ? 10000 : 400;
}

TEST(LongRun, ThousandsOfPlanClearCyclesNeitherLeakNorGrow) {
  const auto map = std::make_shared<const SafetyMap>(
      makeTerrain(GridGeometry(2600000.0, 1200000.0, 10.0, 60, 60), AlpineTerrain{2, 1500.0, 150.0}),
      SurfaceParameters{});
  const SafePlanner planner(map, kLimits, PlannerOptions{PlannerKind::kRrtStar, 3});
  std::vector<Loiter> centres;
  const GridGeometry& g = map->geometry();
  for (std::ptrdiff_t r = 0; r < g.rows(); r += 3) {
    for (std::ptrdiff_t c = 0; c < g.cols(); c += 3) {
      if (map->validLoiterMask()(c, r) != 0)
        centres.push_back(planner.makeLoiter(
            g.cellCentreX(c), g.cellCentreY(r),
            (r + c) % 2 == 0 ? LoiterDirection::kClockwise : LoiterDirection::kCounterClockwise));
    }
  }
  ASSERT_GE(centres.size(), 4u);

  const int cycles = cycleCount();
  const int warmUp = cycles / 10;
  double rssAfterWarmUp = 0.0;
  double peakRss = 0.0;
  [[maybe_unused]] double heapAfterWarmUp = 0.0;
  int solved = 0;
  int replanned = 0;
  std::map<std::string, int> statuses;
  PlanCallbacks cancelled;
  cancelled.cancellation = CancellationToken();
  cancelled.cancellation->cancel();
  for (int k = 0; k < cycles; ++k) {
    const Loiter& start = centres[static_cast<std::size_t>(k) % centres.size()];
    const Loiter& goal = centres[static_cast<std::size_t>(k * 7 + 1) % centres.size()];
    PlanBudget budget;
    budget.seconds = 5.0;
    budget.maxIterations = 60 + static_cast<std::size_t>(k % 5) * 20;
    budget.stopAtFirstSolution = k % 2 == 0;
    // Mostly full queries; every 10th a pre-cancelled one, and each solved path is replanned
    // from its midpoint now and then: every exit path of plan() is exercised.
    const PlanResult r = planner.plan(start, goal, budget, k % 10 == 9 ? cancelled : PlanCallbacks{});
    ASSERT_NE(r.status, PlanStatus::kRejectedByAudit) << r.diagnostics.message;
    ++statuses[toString(r.status)];
    if (r.solved()) {
      ++solved;
      if (k % 4 == 0) {
        const PlanResult again = planner.plan(r.path.stateAt(0.5 * r.length), goal, budget);
        ASSERT_NE(again.status, PlanStatus::kRejectedByAudit);
        ++replanned;
      }
    }
    if (k + 1 == warmUp) {
      rssAfterWarmUp = residentBytes();
#ifdef STP_TEST_ASAN
      heapAfterWarmUp = static_cast<double>(__sanitizer_get_current_allocated_bytes());
#endif
    }
    peakRss = std::max(peakRss, residentBytes());
  }
  const double growth = residentBytes() - rssAfterWarmUp;
  RecordProperty("cycles", cycles);
  RecordProperty("solved", solved);
  RecordProperty("replanned", replanned);
  for (const auto& [name, count] : statuses) RecordProperty("status_" + name, count);
  test::recordFigure("rss_after_warm_up_mb", rssAfterWarmUp / 1e6);
  test::recordFigure("rss_growth_mb", growth / 1e6);
  test::recordFigure("rss_peak_mb", peakRss / 1e6);
  EXPECT_LT(growth, 10e6);
  EXPECT_GT(solved, cycles / 4);
#ifdef STP_TEST_ASAN
  const double heapGrowth = static_cast<double>(__sanitizer_get_current_allocated_bytes()) - heapAfterWarmUp;
  test::recordFigure("live_heap_growth_mb", heapGrowth / 1e6);
  EXPECT_LT(heapGrowth, 1e6);
  EXPECT_EQ(__lsan_do_recoverable_leak_check(), 0) << "LeakSanitizer found leaks (see above)";
#endif
}

}  // namespace
}  // namespace stp
