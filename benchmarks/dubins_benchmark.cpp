// ns per Dubins (airplane) distance, against OMPL 1.5's planar DubinsStateSpace::distance in
// the same binary. Targets: classified >= 2x faster than exhaustive; the default 3D
// distance <= 0.5x OMPL's 2D distance over all pairs; the optimal medium case <= 5x OMPL's 2D
// distance on medium pairs. Pairs: fixed seed, x, y uniform in [-600, 600] m, z in
// [-250, 250] m, any heading, R = 66.67 m, climb 15 deg, descent 20 deg.
#include <benchmark/benchmark.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include <cstddef>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "dubins/detail/DubinsWords.hpp"
#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/ompl/DubinsAirplaneStateSpace.hpp"

namespace {

namespace ob = ompl::base;
using stp::AltitudeCase;
using stp::DubinsAirplane;
using stp::DubinsAirplaneLimits;
using stp::DubinsState;
using stp::MediumAltitudeMode;
using stp::PlanarWordSearch;

constexpr double kDeg = stp::kPi / 180.0;
const DubinsAirplaneLimits kLimits{66.67, 15.0 * kDeg, 20.0 * kDeg};

struct Pair {
  DubinsState from, to;
};

struct PairSets {
  std::vector<Pair> all, low, medium, high, longRange;
};

// Per set; small enough to stay in cache, so the numbers are compute, not memory latency.
constexpr std::size_t kSetSize = 8192;

const PairSets& pairSets() {
  static const PairSets sets = [] {
    PairSets s;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> xy(-600.0, 600.0), z(-250.0, 250.0), h(-stp::kPi, stp::kPi);
    const DubinsAirplane airplane(kLimits);
    auto add = [](std::vector<Pair>& v, const Pair& p) {
      if (v.size() < kSetSize) v.push_back(p);
    };
    while (s.all.size() < kSetSize || s.medium.size() < kSetSize || s.high.size() < kSetSize) {
      const Pair p{{xy(rng), xy(rng), z(rng), h(rng)}, {xy(rng), xy(rng), z(rng), h(rng)}};
      add(s.all, p);
      switch (airplane.solve(p.from, p.to).altitudeCase) {
        case AltitudeCase::kLow:
          add(s.low, p);
          break;
        case AltitudeCase::kMedium:
          add(s.medium, p);
          break;
        case AltitudeCase::kHigh:
          add(s.high, p);
          break;
      }
      if (std::hypot(p.to.x - p.from.x, p.to.y - p.from.y) > 4.0 * kLimits.turnRadius) add(s.longRange, p);
    }
    return s;
  }();
  return sets;
}

template <typename F>
void runOver(benchmark::State& state, const std::vector<Pair>& pairs, F&& f) {
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& p = pairs[i];
    benchmark::DoNotOptimize(f(p));
    if (++i == pairs.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

const std::vector<Pair>& setOf(int which) {
  const PairSets& s = pairSets();
  switch (which) {
    case 1:
      return s.low;
    case 2:
      return s.medium;
    case 3:
      return s.high;
    case 4:
      return s.longRange;
    default:
      return s.all;
  }
}

// Argument: 0 all pairs, 1 low, 2 medium, 3 high, 4 planar distance > 4 R.
void BM_OmplDubins2d(benchmark::State& state) {
  const auto& pairs = setOf(static_cast<int>(state.range(0)));
  auto space = std::make_shared<ob::DubinsStateSpace>(kLimits.turnRadius, false);
  std::vector<ob::State*> from, to;
  for (const Pair& p : pairs) {
    ob::State* a = space->allocState();
    ob::State* b = space->allocState();
    a->as<ob::SE2StateSpace::StateType>()->setXY(p.from.x, p.from.y);
    a->as<ob::SE2StateSpace::StateType>()->setYaw(p.from.heading);
    b->as<ob::SE2StateSpace::StateType>()->setXY(p.to.x, p.to.y);
    b->as<ob::SE2StateSpace::StateType>()->setYaw(p.to.heading);
    from.push_back(a);
    to.push_back(b);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(space->distance(from[i], to[i]));
    if (++i == pairs.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  for (std::size_t k = 0; k < from.size(); ++k) {
    space->freeState(from[k]);
    space->freeState(to[k]);
  }
}
BENCHMARK(BM_OmplDubins2d)->Arg(0)->Arg(2)->Arg(4);

void BM_Planar(benchmark::State& state) {
  const DubinsAirplane airplane(
      kLimits, MediumAltitudeMode::kOptimal,
      state.range(1) != 0 ? PlanarWordSearch::kClassified : PlanarWordSearch::kExhaustive);
  runOver(state, setOf(static_cast<int>(state.range(0))),
          [&](const Pair& p) { return airplane.planarDistance(p.from, p.to); });
}
// {set, classified}
BENCHMARK(BM_Planar)->Args({0, 1})->Args({0, 0})->Args({4, 1})->Args({4, 0});

// The word search alone, on poses prepared outside the timed loop: what the classification
// changes, without the argument checks and the two sincos that both searches share.
void BM_WordSearch(benchmark::State& state) {
  const auto& pairs = setOf(static_cast<int>(state.range(0)));
  const bool classified = state.range(1) != 0;
  const double inv = 1.0 / kLimits.turnRadius;
  std::vector<std::pair<stp::detail::UnitPose, stp::detail::UnitPose>> poses;
  for (const Pair& p : pairs) {
    poses.emplace_back(
        stp::detail::makeUnitPose(0.0, 0.0, p.from.heading),
        stp::detail::makeUnitPose((p.to.x - p.from.x) * inv, (p.to.y - p.from.y) * inv, p.to.heading));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = poses[i];
    benchmark::DoNotOptimize(classified ? stp::detail::shortestLengthClassified(a, b).length
                                        : stp::detail::shortestWordExhaustive(a, b).length());
    if (++i == poses.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_WordSearch)->Args({0, 1})->Args({0, 0})->Args({4, 1})->Args({4, 0});

void BM_Distance3d(benchmark::State& state) {
  const DubinsAirplane airplane(
      kLimits, MediumAltitudeMode::kOptimal,
      state.range(1) != 0 ? PlanarWordSearch::kClassified : PlanarWordSearch::kExhaustive);
  runOver(state, setOf(static_cast<int>(state.range(0))),
          [&](const Pair& p) { return airplane.distance(p.from, p.to); });
}
BENCHMARK(BM_Distance3d)
    ->Args({0, 1})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({3, 1})
    ->Args({4, 1})
    ->Args({4, 0});

void BM_MediumCase(benchmark::State& state) {
  const DubinsAirplane airplane(
      kLimits, state.range(0) != 0 ? MediumAltitudeMode::kOptimal : MediumAltitudeMode::kSubOptimal);
  runOver(state, setOf(2), [&](const Pair& p) { return airplane.distance(p.from, p.to); });
}
BENCHMARK(BM_MediumCase)->Arg(0)->Arg(1);  // 0 sub-optimal, 1 optimal

void BM_Distance3dSubOptimalAll(benchmark::State& state) {
  const DubinsAirplane airplane(kLimits, MediumAltitudeMode::kSubOptimal);
  runOver(state, setOf(0), [&](const Pair& p) { return airplane.distance(p.from, p.to); });
}
BENCHMARK(BM_Distance3dSubOptimalAll);

// What a motion validator does per edge: distance(), then interpolate() at `checks` points.
void BM_SpaceDistanceThenInterpolate(benchmark::State& state) {
  const bool caching = state.range(0) != 0;
  const int checks = static_cast<int>(state.range(1));
  auto space = std::make_shared<stp::DubinsAirplaneStateSpace>(
      kLimits, stp::PositionBox{-700.0, 700.0, -700.0, 700.0, -300.0, 300.0});
  space->setup();
  space->setPathCaching(caching);
  const auto& pairs = setOf(0);
  std::vector<ob::State*> from, to;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    ob::State* a = space->allocState();
    ob::State* b = space->allocState();
    a->as<stp::DubinsAirplaneStateSpace::StateType>()->set(pairs[k].from);
    b->as<stp::DubinsAirplaneStateSpace::StateType>()->set(pairs[k].to);
    from.push_back(a);
    to.push_back(b);
  }
  ob::State* out = space->allocState();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(space->distance(from[i], to[i]));
    for (int c = 1; c <= checks; ++c)
      space->interpolate(from[i], to[i], static_cast<double>(c) / checks, out);
    benchmark::ClobberMemory();
    if (++i == from.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  space->freeState(out);
  for (std::size_t k = 0; k < from.size(); ++k) {
    space->freeState(from[k]);
    space->freeState(to[k]);
  }
}
// {caching, interpolations per edge}
BENCHMARK(BM_SpaceDistanceThenInterpolate)->Args({1, 1})->Args({0, 1})->Args({1, 20})->Args({0, 20});

}  // namespace

BENCHMARK_MAIN();
