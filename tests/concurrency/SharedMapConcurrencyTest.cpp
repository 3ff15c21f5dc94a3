// Several planners planning at once over one shared SafetyMap, and one planner used from several
// threads at once. Built and run under ThreadSanitizer by .ci/tsan (and in the ordinary suites):
// TSan finds the data races, and the test itself checks that concurrency changes no answer —
// every concurrent query returns bit for bit the path the same query returns alone.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/planner/SafePlanner.hpp"

namespace stp {
namespace {

constexpr double kDeg = kPi / 180.0;
const DubinsAirplaneLimits kLimits{66.67, 8.6 * kDeg, 8.6 * kDeg};
constexpr int kThreads = 4;

std::shared_ptr<const SafetyMap> sharedMap() {
  static const auto map = std::make_shared<const SafetyMap>(
      makeTerrain(GridGeometry(2600000.0, 1200000.0, 10.0, 150, 150), AlpineTerrain{5}), SurfaceParameters{});
  return map;
}

/// A query: start and goal centres [m] and the planner seed.
struct Query {
  double sx, sy, gx, gy;
  std::uint64_t seed;
};

/// Queries between valid loiter centres of the shared map, spread over it.
std::vector<Query> queries(const SafetyMap& map, std::size_t count) {
  std::vector<std::pair<double, double>> centres;
  const GridGeometry& g = map.geometry();
  for (std::ptrdiff_t r = 0; r < g.rows(); r += 7) {
    for (std::ptrdiff_t c = 0; c < g.cols(); c += 7) {
      if (map.validLoiterMask()(c, r) != 0) centres.emplace_back(g.cellCentreX(c), g.cellCentreY(r));
    }
  }
  std::vector<Query> out;
  for (std::size_t i = 0; i < count && centres.size() >= 2; ++i) {
    const auto& a = centres[(i * 37) % centres.size()];
    const auto& b = centres[(i * 37 + centres.size() / 2) % centres.size()];
    out.push_back({a.first, a.second, b.first, b.second, 1 + i});
  }
  return out;
}

/// Every number of a path, so that two results compare bit for bit.
std::vector<double> fingerprint(const PlanResult& r) {
  std::vector<double> out{static_cast<double>(r.status), r.length};
  for (const DubinsSegment& s : r.path.segments()) {
    out.insert(out.end(),
               {s.start.x, s.start.y, s.start.z, s.start.heading, s.length, s.curvature, s.flightPathAngle});
  }
  return out;
}

bool bitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

PlanBudget iterationBudget() {
  PlanBudget budget;
  budget.seconds = 120.0;  // the iteration budget decides, never the clock
  budget.maxIterations = 400;
  return budget;
}

PlanResult run(const SafePlanner& planner, const Query& q) {
  const Loiter start = planner.makeLoiter(q.sx, q.sy, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(q.gx, q.gy, LoiterDirection::kClockwise);
  return planner.plan(start, goal, iterationBudget());
}

TEST(SharedMapConcurrency, SeveralPlannersOverOneMapGiveTheirSequentialAnswers) {
  const auto map = sharedMap();
  const auto qs = queries(*map, 2 * kThreads);
  ASSERT_EQ(qs.size(), 2u * kThreads);
  std::vector<std::vector<double>> alone;
  for (const Query& q : qs)
    alone.push_back(fingerprint(run(SafePlanner(map, kLimits, {PlannerKind::kRrtStar, q.seed}), q)));

  std::vector<std::vector<double>> together(qs.size());
  std::vector<PlanStatus> statuses(qs.size());
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      // Each thread builds its own planner over the shared map, then they all start at once.
      std::vector<SafePlanner> planners;
      for (std::size_t i = static_cast<std::size_t>(t); i < qs.size(); i += kThreads)
        planners.emplace_back(map, kLimits, PlannerOptions{PlannerKind::kRrtStar, qs[i].seed});
      ready.fetch_add(1);
      while (ready.load() < kThreads) std::this_thread::yield();
      std::size_t k = 0;
      for (std::size_t i = static_cast<std::size_t>(t); i < qs.size(); i += kThreads) {
        const PlanResult r = run(planners[k++], qs[i]);
        statuses[i] = r.status;
        together[i] = fingerprint(r);
      }
    });
  }
  for (auto& th : threads) th.join();
  int solved = 0;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    EXPECT_NE(statuses[i], PlanStatus::kRejectedByAudit);
    solved += statuses[i] == PlanStatus::kSolved ? 1 : 0;
    EXPECT_TRUE(bitIdentical(alone[i], together[i])) << "query " << i;
  }
  EXPECT_GT(solved, 0);
}

TEST(SharedMapConcurrency, OnePlannerUsedFromSeveralThreadsGivesItsSequentialAnswers) {
  const auto map = sharedMap();
  const SafePlanner planner(map, kLimits, PlannerOptions{PlannerKind::kRrtStar, 77});
  const auto qs = queries(*map, 2 * kThreads);
  std::vector<std::vector<double>> alone;
  for (const Query& q : qs) alone.push_back(fingerprint(run(planner, q)));

  std::vector<std::vector<double>> together(qs.size());
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      ready.fetch_add(1);
      while (ready.load() < kThreads) std::this_thread::yield();
      for (std::size_t i = static_cast<std::size_t>(t); i < qs.size(); i += kThreads)
        together[i] = fingerprint(run(planner, qs[i]));
    });
  }
  for (auto& th : threads) th.join();
  for (std::size_t i = 0; i < qs.size(); ++i)
    EXPECT_TRUE(bitIdentical(alone[i], together[i])) << "query " << i;
}

TEST(SharedMapConcurrency, PlannersConstructedAndCancelledConcurrentlyAreClean) {
  // Construction (OMPL's one-time console set-up), map queries, cancellation from another
  // thread and destruction, all at once.
  const auto map = sharedMap();
  const auto qs = queries(*map, kThreads);
  std::vector<PlanStatus> statuses(qs.size());
  std::vector<std::thread> threads;
  std::vector<CancellationToken> tokens(qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) {
    threads.emplace_back([&, i] {
      const SafePlanner planner(map, kLimits, PlannerOptions{PlannerKind::kRrtStar, qs[i].seed});
      const Loiter start = planner.makeLoiter(qs[i].sx, qs[i].sy, LoiterDirection::kClockwise);
      const Loiter goal = planner.makeLoiter(qs[i].gx, qs[i].gy, LoiterDirection::kClockwise);
      (void)map->nearestValidLoiterCell(qs[i].gx + 15.0, qs[i].gy - 15.0);
      PlanBudget budget;
      budget.seconds = 60.0;
      PlanCallbacks callbacks;
      callbacks.cancellation = tokens[i];
      statuses[i] = planner.plan(start, goal, budget, callbacks).status;
    });
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  for (const auto& token : tokens) token.cancel();
  for (auto& th : threads) th.join();
  for (const PlanStatus s : statuses) {
    EXPECT_TRUE(s == PlanStatus::kSolved || s == PlanStatus::kCancelled) << toString(s);
  }
}

}  // namespace
}  // namespace stp
