// Elevation grid costs: GeoTIFF load against a plain read of the same file (the I/O floor), and
// bilinear height queries against nearest-cell lookups (the cheapest possible query).
//   build/benchmarks/grid_benchmark [--dem=PATH ...]

#include <benchmark/benchmark.h>

#include <fstream>
#include <iterator>
#include <random>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "support/BenchmarkDems.hpp"

namespace {

std::vector<std::pair<double, double>> randomPoints(const stp::GridGeometry& g, std::size_t count) {
  std::mt19937_64 rng(1);
  const stp::Bounds b = g.bounds();
  std::uniform_real_distribution<double> ux(b.minX, b.maxX);
  std::uniform_real_distribution<double> uy(b.minY, b.maxY);
  std::vector<std::pair<double, double>> points(count);
  for (auto& p : points) p = {ux(rng), uy(rng)};
  return points;
}

const stp::ElevationGrid& syntheticDem() {
  static const stp::ElevationGrid dem =
      stp::makeTerrain(stp::GridGeometry(2600000.0, 1200000.0, 10.0, 1000, 1000), stp::AlpineTerrain{7});
  return dem;
}

void BM_BilinearHeight(benchmark::State& state) {
  const stp::ElevationGrid& dem = syntheticDem();
  const auto points = randomPoints(dem.geometry(), 1 << 16);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& p = points[i++ & (points.size() - 1)];
    benchmark::DoNotOptimize(dem.tryHeight(p.first, p.second));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BilinearHeight);

/// Reference: the nearest cell's value, no interpolation.
void BM_NearestCellHeight(benchmark::State& state) {
  const stp::ElevationGrid& dem = syntheticDem();
  const auto points = randomPoints(dem.geometry(), 1 << 16);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& p = points[i++ & (points.size() - 1)];
    const auto cell = dem.geometry().cellAt(p.first, p.second);
    benchmark::DoNotOptimize(dem.heights()(cell->col, cell->row));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NearestCellHeight);

void BM_LoadGeoTiff(benchmark::State& state, const std::string& path) {
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(stp::readElevationGrid(path));
    } catch (const stp::Error& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
}

/// Reference: read the file's bytes into memory (the I/O floor of any loader).
void BM_ReadFileBytes(benchmark::State& state, const std::string& path) {
  for (auto _ : state) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      state.SkipWithError("cannot open DEM");
      return;
    }
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    benchmark::DoNotOptimize(bytes.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const auto dems = stp::bench::takeDemArguments(argc, argv);
  if (dems.empty()) {
    benchmark::RegisterBenchmark("BM_LoadGeoTiff/no_dem", [](benchmark::State& state) {
      state.SkipWithError("no DEMs: pass --dem=PATH or provide ../shared/dems");
      for (auto _ : state) {
      }
    });
  }
  for (const auto& path : dems) {
    benchmark::RegisterBenchmark(("BM_LoadGeoTiff/" + stp::bench::demName(path)).c_str(), BM_LoadGeoTiff,
                                 path)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_ReadFileBytes/" + stp::bench::demName(path)).c_str(), BM_ReadFileBytes,
                                 path)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
