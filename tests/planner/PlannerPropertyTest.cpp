#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

constexpr double kDeg = kPi / 180.0;

/// Problems per terrain: a CI-sized count by default; STP_FULL_PROPERTY_TESTS=1 runs five times
/// as many (1000+ problems in all).
int problemsPerTerrain(int base) {
  const char* full = std::getenv("STP_FULL_PROPERTY_TESTS");
  return full != nullptr && std::string(full) == "1" ? 5 * base : base;
}

struct Terrain {
  std::string name;
  std::shared_ptr<const SafetyMap> map;
};

std::vector<Terrain> syntheticTerrains() {
  std::vector<Terrain> terrains;
  auto add = [&](const std::string& name, const GridGeometry& g, const TerrainShape& shape) {
    terrains.push_back({name, std::make_shared<const SafetyMap>(makeTerrain(g, shape), SurfaceParameters{})});
  };
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    add("alpine" + std::to_string(seed), GridGeometry(2600000.0, 1200000.0, 10.0, 250, 250),
        AlpineTerrain{seed});
  }
  add("alpine-5m", GridGeometry(2600000.0, 1200000.0, 5.0, 400, 400), AlpineTerrain{9});
  add("alpine-20m", GridGeometry(2600000.0, 1200000.0, 20.0, 200, 200), AlpineTerrain{4});
  add("plane", GridGeometry(0.0, 3000.0, 10.0, 300, 300), InclinedPlane{1000.0, 0.1, 0.5});
  add("cone", GridGeometry(0.0, 3000.0, 10.0, 300, 300), Cone{1000.0, 1600.0, 0.4});
  add("valley", GridGeometry(0.0, 3000.0, 10.0, 300, 300), VValley{1000.0, 0.25, 1.0});
  add("step", GridGeometry(0.0, 3000.0, 10.0, 300, 300), VerticalStep{1000.0, 1400.0, 300.0});
  return terrains;
}

/// Random problems on one terrain: start and goal drawn among its valid loiter centres, random
/// directions, a short budget. Whatever comes back is a defined status, and a solved path passes
/// a finer audit than the planner's own.
void checkRandomProblems(const Terrain& terrain, int count, std::uint64_t seed, int& solved, int& total) {
  const DubinsAirplaneLimits limits{66.67, 8.6 * kDeg, 8.6 * kDeg};
  const SafePlanner planner(terrain.map, limits, PlannerOptions{PlannerKind::kRrtStar, seed});
  const MaskGrid& valid = terrain.map->validLoiterMask();
  std::vector<std::size_t> centres;
  for (std::size_t i = 0; i < valid.size(); ++i) {
    if (valid.data()[i] != 0) centres.push_back(i);
  }
  ASSERT_FALSE(centres.empty()) << terrain.name;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, centres.size() - 1);
  const GridGeometry& g = terrain.map->geometry();
  auto centre = [&](LoiterDirection direction) {
    const std::size_t i = centres[pick(rng)];
    const auto col = static_cast<std::ptrdiff_t>(i % static_cast<std::size_t>(g.cols()));
    const auto row = static_cast<std::ptrdiff_t>(i / static_cast<std::size_t>(g.cols()));
    return planner.makeLoiter(g.cellCentreX(col), g.cellCentreY(row), direction);
  };
  PlanBudget budget;
  budget.seconds = 0.3;
  budget.maxIterations = 4000;
  budget.stopAtFirstSolution = (total % 2) == 0;
  for (int k = 0; k < count; ++k) {
    const Loiter start =
        centre(k % 2 == 0 ? LoiterDirection::kClockwise : LoiterDirection::kCounterClockwise);
    const Loiter goal = centre(LoiterDirection::kCounterClockwise);
    PlanResult result;
    ASSERT_NO_THROW(result = planner.plan(start, goal, budget)) << terrain.name << " problem " << k;
    ++total;
    ASSERT_NE(result.status, PlanStatus::kRejectedByAudit)
        << terrain.name << ": " << result.diagnostics.message;
    if (!result.solved()) {
      EXPECT_TRUE(result.path.empty());
      EXPECT_FALSE(result.diagnostics.message.empty());
      continue;
    }
    ++solved;
    const AuditReport audit = auditFlightPath(result.path, start, result.goal, *terrain.map, limits, 0.25);
    ASSERT_TRUE(audit.passed) << terrain.name << " problem " << k << ": " << audit.violations.front();
  }
}

TEST(PlannerProperty, EveryReturnedPathOnSyntheticTerrainPassesAFinerAudit) {
  int solved = 0;
  int total = 0;
  std::uint64_t seed = 100;
  for (const Terrain& terrain : syntheticTerrains()) {
    checkRandomProblems(terrain, problemsPerTerrain(18), ++seed, solved, total);
  }
  RecordProperty("problems", total);
  RecordProperty("solved", solved);
  EXPECT_GE(total, 160);
  EXPECT_GT(solved, total / 3);
}

TEST(PlannerProperty, EveryReturnedPathOnRealTerrainPassesAFinerAudit) {
  STP_REQUIRE_SHARED_DEMS();
  int solved = 0;
  int total = 0;
  std::uint64_t seed = 200;
  for (const auto& file : test::sharedDems()) {
    const Terrain terrain{file.stem().string(), std::make_shared<const SafetyMap>(
                                                    readElevationGrid(file.string()), SurfaceParameters{})};
    checkRandomProblems(terrain, problemsPerTerrain(14), ++seed, solved, total);
  }
  RecordProperty("problems", total);
  RecordProperty("solved", solved);
  EXPECT_GE(total, 40);
  EXPECT_GT(solved, total / 3);
}

}  // namespace
}  // namespace stp
