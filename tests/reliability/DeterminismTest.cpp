// Determinism: the same seed, map, query and an iteration budget give the identical path,
// bit for bit, across repeated runs, across planner instances and across processes (a child
// process has its own address-space layout, so nothing may depend on pointer values).
// The binary has its own main(): given --write-hashes FILE it is the child process of
// SameSeedGivesTheSamePathAcrossProcesses, plans and writes its hashes to FILE without running any
// test, so the child mode is no test that ctest lists or skips.

#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "detail/SplitMix.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "support/TestData.hpp"

extern char** environ;

namespace stp {
namespace {

constexpr double kDeg = kPi / 180.0;
const DubinsAirplaneLimits kLimits{66.67, 8.6 * kDeg, 8.6 * kDeg};
constexpr int kProblems = 8;

std::shared_ptr<const SafetyMap> alpineMap() {
  static const auto map = std::make_shared<const SafetyMap>(
      makeTerrain(GridGeometry(2600000.0, 1200000.0, 10.0, 200, 200), AlpineTerrain{7}), SurfaceParameters{});
  return map;
}

/// The bits of every number that describes a result: status, length and each segment.
std::uint64_t hashResult(const PlanResult& r, std::uint64_t h) {
  auto mix = [&](double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    h = detail::splitMix64(h ^ bits);
  };
  mix(static_cast<double>(r.status));
  mix(r.length);
  mix(r.iterations ? static_cast<double>(*r.iterations) : -1.0);
  mix(static_cast<double>(r.improvements));
  for (const DubinsSegment& s : r.path.segments()) {
    for (const double v :
         {s.start.x, s.start.y, s.start.z, s.start.heading, s.length, s.curvature, s.flightPathAngle})
      mix(v);
  }
  return h;
}

/// Plans kProblems fixed problems with a fresh planner per problem; returns one hash per problem.
std::vector<std::uint64_t> planAll(int* solved = nullptr) {
  const auto map = alpineMap();
  std::vector<std::pair<double, double>> centres;
  const GridGeometry& g = map->geometry();
  for (std::ptrdiff_t r = 0; r < g.rows(); r += 9) {
    for (std::ptrdiff_t c = 0; c < g.cols(); c += 9) {
      if (map->validLoiterMask()(c, r) != 0) centres.emplace_back(g.cellCentreX(c), g.cellCentreY(r));
    }
  }
  std::vector<std::uint64_t> hashes;
  if (centres.size() < 2) return hashes;
  for (int k = 0; k < kProblems; ++k) {
    const auto i = static_cast<std::size_t>(k) * 13 % centres.size();
    const auto j = (i + centres.size() / 2 + static_cast<std::size_t>(k)) % centres.size();
    const SafePlanner planner(map, kLimits,
                              PlannerOptions{PlannerKind::kRrtStar, 1000u + static_cast<std::uint64_t>(k)});
    const Loiter start = planner.makeLoiter(centres[i].first, centres[i].second, LoiterDirection::kClockwise);
    const Loiter goal =
        planner.makeLoiter(centres[j].first, centres[j].second, LoiterDirection::kCounterClockwise);
    PlanBudget budget;
    budget.seconds = 120.0;
    budget.maxIterations = 400;
    const PlanResult r = planner.plan(start, goal, budget);
    if (solved != nullptr && r.solved()) ++*solved;
    std::uint64_t h = hashResult(r, 0);
    // The same planner again, and a replan from the path's midpoint.
    h = hashResult(planner.plan(start, goal, budget), h);
    if (r.solved()) h = hashResult(planner.plan(r.path.stateAt(0.5 * r.length), goal, budget), h);
    hashes.push_back(h);
  }
  return hashes;
}

constexpr std::string_view kChildFlag = "--write-hashes";

/// The child process: the hashes of planAll(), one a line, to `path`; exit status 0 when written.
int writeHashes(const char* path) {
  std::ofstream file(path);
  for (const std::uint64_t h : planAll()) file << h << "\n";
  file.close();
  return file ? 0 : 1;
}

TEST(Determinism, SameSeedGivesTheSamePathAcrossRunsAndInstances) {
  int solved = 0;
  const auto first = planAll(&solved);
  ASSERT_EQ(first.size(), static_cast<std::size_t>(kProblems));
  EXPECT_GE(solved, kProblems / 2);
  EXPECT_EQ(planAll(), first);
}

TEST(Determinism, SameSeedGivesTheSamePathAcrossProcesses) {
  const auto here = planAll();
  ASSERT_EQ(here.size(), static_cast<std::size_t>(kProblems));
  std::string out = (test::scratchDir("determinism") / "child.txt").string();
  std::string exe = "/proc/self/exe";
  std::string flag(kChildFlag);
  std::vector<char*> argv{exe.data(), flag.data(), out.data(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child failed";
  std::ifstream in(out);
  std::vector<std::uint64_t> there;
  for (std::uint64_t h = 0; in >> h;) there.push_back(h);
  EXPECT_EQ(there, here);
}

}  // namespace
}  // namespace stp

int main(int argc, char** argv) {
  if (argc == 3 && argv[1] == stp::kChildFlag) return stp::writeHashes(argv[2]);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
