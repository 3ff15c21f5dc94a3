// Terrain safety layers: each layer and the full stack per DEM, in ns per cell, with the ratio
// to a straightforward brute-force evaluation of the definitions (timed in the same run on a
// band of rows when the whole grid would take too long) and to one plain streaming pass over
// the same bytes (read a float layer, write a float layer: the memory-bound floor).
//
//   build/benchmarks/surfaces_benchmark [--dem=PATH ...] [google benchmark flags]
//
// Default DEMs: every .tif in ../shared/dems (or $STP_DEM_DIR), plus a synthetic 2 m grid.
//
// Counters: ns_per_cell; x_brute = brute-force ns per cell / ours; x_stream = ours / streaming
// pass over warm memory (how many memory passes the layer costs); x_fresh_stream = ours / the same
// pass writing freshly allocated memory (page faults included, as for every layer a map keeps).
// tiled_stack: every tile of the map computed alone (SafetyTiling), x_whole = tiled / whole map;
// tiles_differing = tiles whose layers are not the whole map's bit for bit (must be 0), also on
// a synthetic DEM with nodata holes (synthetic_holes).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/surfaces/HorizontalOffset.hpp"
#include "stp/surfaces/OffsetSurface.hpp"
#include "stp/surfaces/SafetyMap.hpp"
#include "stp/surfaces/SafetyTiling.hpp"
#include "support/BenchmarkDems.hpp"

namespace {

using namespace stp;
using Clock = std::chrono::steady_clock;

std::map<std::string, std::string> demPaths;  // name -> file

struct Dataset {
  std::string name;
  std::unique_ptr<ElevationGrid> dem;
  std::string error;
};

Dataset& dataset(const std::string& name) {
  static std::map<std::string, Dataset> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Dataset d;
  d.name = name;
  try {
    if (name == "synthetic_2m") {
      // about 4 million cells of alpine terrain at 2 m
      const GridGeometry g(2600000.0, 1200000.0, 2.0, 2000, 2000);
      d.dem = std::make_unique<ElevationGrid>(makeTerrain(g, AlpineTerrain{5, 1500.0, 700.0}));
    } else if (name == "synthetic_holes") {
      // 10 m alpine terrain with nodata: a lake, a strip along the west edge and lone cells
      const GridGeometry g(2600000.0, 1200000.0, 10.0, 700, 500);
      FloatGrid heights = makeTerrain(g, AlpineTerrain{9, 1500.0, 1000.0}).heights();
      const float nodata = std::numeric_limits<float>::quiet_NaN();
      for (std::ptrdiff_t r = 200; r < 260; ++r)
        for (std::ptrdiff_t c = 300; c < 380; ++c) heights(c, r) = nodata;
      for (std::ptrdiff_t r = 0; r < 500; ++r)
        for (std::ptrdiff_t c = 0; c < 3; ++c) heights(c, r) = nodata;
      for (std::ptrdiff_t k = 0; k < 40; ++k) heights((k * 97) % 700, (k * 61) % 500) = nodata;
      d.dem = std::make_unique<ElevationGrid>(std::move(heights));
    } else {
      d.dem = std::make_unique<ElevationGrid>(readElevationGrid(demPaths.at(name)));
    }
  } catch (const std::exception& e) {
    d.error = e.what();
  }
  return cache.emplace(name, std::move(d)).first->second;
}

// --- Straightforward brute force, straight from the definitions ---------------------------------

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

double bruteOffsetAt(const FloatGrid& h, long c, long r, double d) {
  const GridGeometry& g = h.geometry();
  const double cs = g.cellSize();
  const long n = static_cast<long>(d / cs);
  double best = -std::numeric_limits<double>::infinity();
  for (long dy = -n; dy <= n; ++dy) {
    for (long dx = -n; dx <= n; ++dx) {
      const long x = c + dx;
      const long y = r + dy;
      if (x < 0 || y < 0 || x >= g.cols() || y >= g.rows()) continue;
      const double ex = static_cast<double>(dx) * cs;
      const double ey = static_cast<double>(dy) * cs;
      const double dist2 = ex * ex + ey * ey;
      if (dist2 > d * d) continue;
      const double v = h(x, y);
      if (std::isnan(v)) continue;
      best = std::max(best, v + std::sqrt(d * d - dist2));
    }
  }
  return std::isinf(best) ? kNan : best;
}

double bruteDiskAt(const FloatGrid& layer, long c, long r, double radius, bool takeMax) {
  const GridGeometry& g = layer.geometry();
  const double cs = g.cellSize();
  const long n = static_cast<long>(radius / cs);
  double best = takeMax ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  for (long dy = -n; dy <= n; ++dy) {
    for (long dx = -n; dx <= n; ++dx) {
      const long x = c + dx;
      const long y = r + dy;
      if (x < 0 || y < 0 || x >= g.cols() || y >= g.rows()) continue;
      const double ex = static_cast<double>(dx) * cs;
      const double ey = static_cast<double>(dy) * cs;
      if (ex * ex + ey * ey > radius * radius) continue;
      const double v = layer(x, y);
      if (std::isnan(v)) continue;
      best = takeMax ? std::max(best, v) : std::min(best, v);
    }
  }
  return std::isinf(best) ? kNan : best;
}

enum class Layer { kMinSurface, kMaxSurface, kLoiterFloor, kLoiterCeiling, kFullStack };

/// Brute-force ns per cell of a layer on a band of rows in the middle of the grid (at least
/// ~40 ms of work), cached per dataset and layer.
double bruteNsPerCell(const std::string& name, Layer layer) {
  static std::map<std::pair<std::string, int>, double> cache;
  const auto key = std::make_pair(name, static_cast<int>(layer));
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  const ElevationGrid& dem = *dataset(name).dem;
  const SurfaceParameters p;
  double ns = 0.0;
  if (layer == Layer::kFullStack) {
    ns = bruteNsPerCell(name, Layer::kMinSurface) + bruteNsPerCell(name, Layer::kMaxSurface) +
         bruteNsPerCell(name, Layer::kLoiterFloor) + bruteNsPerCell(name, Layer::kLoiterCeiling);
  } else {
    FloatGrid input = dem.heights();
    if (layer == Layer::kLoiterFloor) {
      input = computeOffsetSurface(dem, p.minClearance, ClearanceBound::kFloor, MapEdge::kIgnore,
                                   TerrainModel::kSamples);
    } else if (layer == Layer::kLoiterCeiling) {
      input = computeOffsetSurface(dem, p.maxClearance, ClearanceBound::kCeiling, MapEdge::kIgnore,
                                   TerrainModel::kSamples);
    }
    const long cols = dem.geometry().cols();
    const long rows = dem.geometry().rows();
    long r = rows / 2;
    std::size_t cells = 0;
    double sink = 0.0;
    const auto start = Clock::now();
    double elapsed = 0.0;
    while (elapsed < 0.04 && r < rows) {
      for (long c = 0; c < cols; ++c) {
        double v = 0.0;
        switch (layer) {
          case Layer::kMinSurface:
            v = bruteOffsetAt(input, c, r, p.minClearance);
            break;
          case Layer::kMaxSurface:
            v = bruteOffsetAt(input, c, r, p.maxClearance);
            break;
          case Layer::kLoiterFloor:
            v = bruteDiskAt(input, c, r, p.loiterRadius, true);
            break;
          default:
            v = bruteDiskAt(input, c, r, p.loiterRadius, false);
            break;
        }
        sink += std::isnan(v) ? 0.0 : v;
      }
      cells += static_cast<std::size_t>(cols);
      ++r;
      elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    }
    benchmark::DoNotOptimize(sink);
    ns = elapsed * 1e9 / static_cast<double>(cells);
  }
  cache[key] = ns;
  return ns;
}

/// One streaming pass: read every float of the layer, write one float per cell.
double streamNsPerCell(const std::string& name) {
  static std::map<std::string, double> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  const FloatGrid& h = dataset(name).dem->heights();
  std::vector<float> out(h.size());
  double best = std::numeric_limits<double>::infinity();
  for (int rep = 0; rep < 20; ++rep) {
    const auto start = Clock::now();
    const float* in = h.data();
    for (std::size_t i = 0; i < h.size(); ++i) out[i] = in[i] + 1.0f;
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - start).count());
  }
  cache[name] = best * 1e9 / static_cast<double>(h.size());
  return cache[name];
}

/// The same pass into freshly allocated memory: on this kind of virtual machine a first touch of a
/// page costs microseconds, and every layer a safety map keeps is fresh memory.
double freshStreamNsPerCell(const std::string& name) {
  static std::map<std::string, double> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  const FloatGrid& h = dataset(name).dem->heights();
  double best = std::numeric_limits<double>::infinity();
  for (int rep = 0; rep < 5; ++rep) {
    const auto start = Clock::now();
    std::unique_ptr<float[]> out(new float[h.size()]);
    const float* in = h.data();
    for (std::size_t i = 0; i < h.size(); ++i) out[i] = in[i] + 1.0f;
    benchmark::DoNotOptimize(out.get());
    benchmark::ClobberMemory();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - start).count());
    // keep the block mapped until timed, then let it go back to the system (it is above the mmap
    // threshold), so that the next repetition faults again
  }
  cache[name] = best * 1e9 / static_cast<double>(h.size());
  return cache[name];
}

SurfaceParameters parametersFor(int mode, int threads) {
  SurfaceParameters p;
  p.threads = threads;
  if (mode == 0) {  // the paper's definitions (what the reference implementation computes)
    p.mapEdge = MapEdge::kIgnore;
    p.terrain = TerrainModel::kSamples;
  }  // mode 1: the library defaults (forbid, bilinear, disk)
  return p;
}

void runLayer(benchmark::State& state, const std::string& name, Layer layer) {
  Dataset& d = dataset(name);
  if (!d.dem) {
    state.SkipWithError(("no DEM " + name + ": " + d.error).c_str());
    for (auto _ : state) {
    }
    return;
  }
  const int mode = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const SurfaceParameters p = parametersFor(mode, threads);
  const ElevationGrid& dem = *d.dem;
  FloatGrid dMin;
  FloatGrid dMax;
  if (layer == Layer::kLoiterFloor) {
    dMin = computeOffsetSurface(dem, p.minClearance, ClearanceBound::kFloor, p.mapEdge, p.terrain, threads);
  }
  if (layer == Layer::kLoiterCeiling) {
    dMax = computeOffsetSurface(dem, p.maxClearance, ClearanceBound::kCeiling, p.mapEdge, p.terrain, threads);
  }
  double seconds = 0.0;
  std::size_t iterations = 0;
  for (auto _ : state) {
    const auto start = Clock::now();
    switch (layer) {
      case Layer::kMinSurface:
        benchmark::DoNotOptimize(
            computeOffsetSurface(dem, p.minClearance, ClearanceBound::kFloor, p.mapEdge, p.terrain, threads)
                .data());
        break;
      case Layer::kMaxSurface:
        benchmark::DoNotOptimize(
            computeOffsetSurface(dem, p.maxClearance, ClearanceBound::kCeiling, p.mapEdge, p.terrain, threads)
                .data());
        break;
      case Layer::kLoiterFloor:
        benchmark::DoNotOptimize(
            computeLoiterFloor(dMin, p.loiterRadius, p.mapEdge, p.loiterTest, threads).data());
        break;
      case Layer::kLoiterCeiling:
        benchmark::DoNotOptimize(
            computeLoiterCeiling(dMax, p.loiterRadius, p.mapEdge, p.loiterTest, threads).data());
        break;
      case Layer::kFullStack: {
        const SafetyMap map(dem, p);
        benchmark::DoNotOptimize(map.validLoiterCount());
        break;
      }
    }
    seconds += std::chrono::duration<double>(Clock::now() - start).count();
    ++iterations;
  }
  const double cells = static_cast<double>(dem.geometry().cellCount());
  const double ns = seconds * 1e9 / (static_cast<double>(iterations) * cells);
  state.counters["cells"] = cells;
  state.counters["ms"] = seconds * 1e3 / static_cast<double>(iterations);
  state.counters["ns_per_cell"] = ns;
  state.counters["x_brute"] = bruteNsPerCell(name, layer) / ns;
  state.counters["x_stream"] = ns / streamNsPerCell(name);
  state.counters["x_fresh_stream"] = ns / freshStreamNsPerCell(name);
  if (layer == Layer::kFullStack) {
    // The reference implementation's full stack (the paper's code, timed on this kind of machine, Release):
    // 11.1 s on davosdorf, 23.5 s on sertig_valley, 67 s on a flat 2 m map of 85 k cells.
    const std::map<std::string, double> referenceNsPerCell = {{"davosdorf", 11.1e9 / 276705.0},
                                                              {"sertig_valley", 23.5e9 / 587797.0},
                                                              {"synthetic_2m", 67e9 / 85000.0}};
    if (auto it = referenceNsPerCell.find(name); it != referenceNsPerCell.end()) {
      state.counters["x_reference"] = it->second / ns;
    }
  }
}

/// The tiles of `tiling` whose layers differ in any bit from the same rectangle of `whole`'s.
std::size_t tilesDifferingFromTheWholeMap(const SafetyTiling& tiling, const ElevationGrid& dem,
                                          const SafetyMap& whole) {
  const auto same = [](const auto& tile, const auto& layer, const CellRect& rect) {
    const auto expected = cropGrid(layer, rect);
    return std::memcmp(tile.data(), expected.data(), tile.size() * sizeof(*tile.data())) == 0;
  };
  std::size_t differing = 0;
  for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
    for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) {
      const CellRect t = tiling.tile({i, j});
      const SafetyLayers l =
          tiling.computeTile({i, j}, ElevationGrid(cropGrid(dem.heights(), tiling.window({i, j}))));
      const bool equal = same(l.minSurface, whole.minSurfaceLayer(), t) &&
                         same(l.maxSurface, whole.maxSurfaceLayer(), t) &&
                         same(l.loiterFloor, whole.loiterFloorLayer(), t) &&
                         same(l.loiterCeiling, whole.loiterCeilingLayer(), t) &&
                         same(l.loiterAltitude, whole.loiterAltitudeLayer(), t) &&
                         same(l.validLoiter, whole.validLoiterMask(), t);
      differing += equal ? 0 : 1;
    }
  }
  return differing;
}

/// Every tile of the map computed alone from a copy of its window (as a windowed read would give
/// it), against the whole map built in the same run (best of 3 / of the iterations): x_whole =
/// tiled time / whole time, the price of the halo and of the copies (or the gain of working in
/// cache-sized windows). Then, untimed, every tile is compared with the whole map bit for bit
/// (tiles_differing, which must be 0; the run is marked as an error otherwise).
void runTiled(benchmark::State& state, const std::string& name) {
  Dataset& d = dataset(name);
  if (!d.dem) {
    state.SkipWithError(("no DEM " + name + ": " + d.error).c_str());
    for (auto _ : state) {
    }
    return;
  }
  const SurfaceParameters p = parametersFor(static_cast<int>(state.range(0)), 1);
  const ElevationGrid& dem = *d.dem;
  const SafetyTiling tiling(dem.geometry(), p, static_cast<std::ptrdiff_t>(state.range(1)));
  // Wall-clock and process CPU time (one thread throughout): on a shared machine the CPU time is
  // the steadier of the two.
  const auto cpuNow = [] { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; };
  double whole = std::numeric_limits<double>::infinity();
  double wholeCpu = std::numeric_limits<double>::infinity();
  for (int rep = 0; rep < 3; ++rep) {
    const auto start = Clock::now();
    const double cpuStart = cpuNow();
    const SafetyMap map(dem, p);
    benchmark::DoNotOptimize(map.validLoiterCount());
    whole = std::min(whole, std::chrono::duration<double>(Clock::now() - start).count());
    wholeCpu = std::min(wholeCpu, cpuNow() - cpuStart);
  }
  double tiled = std::numeric_limits<double>::infinity();
  double tiledCpu = std::numeric_limits<double>::infinity();
  std::size_t windowCells = 0;
  SafetyTiling::Scratch scratch;
  for (auto _ : state) {
    const auto start = Clock::now();
    const double cpuStart = cpuNow();
    std::size_t valid = 0;
    windowCells = 0;
    for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
      for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) {
        const CellRect w = tiling.window({i, j});
        windowCells += w.cellCount();
        const SafetyLayers layers =
            tiling.computeTile({i, j}, ElevationGrid(cropGrid(dem.heights(), w)), scratch);
        valid += layers.validLoiterCount;
      }
    }
    benchmark::DoNotOptimize(valid);
    tiled = std::min(tiled, std::chrono::duration<double>(Clock::now() - start).count());
    tiledCpu = std::min(tiledCpu, cpuNow() - cpuStart);
  }
  const double cells = static_cast<double>(dem.geometry().cellCount());
  state.counters["cells"] = cells;
  state.counters["halo"] = static_cast<double>(tiling.halo());
  state.counters["tiles"] = static_cast<double>(tiling.tileCount());
  state.counters["window_share"] = static_cast<double>(windowCells) / cells;
  state.counters["ns_per_cell"] = tiled * 1e9 / cells;
  state.counters["whole_ns_per_cell"] = whole * 1e9 / cells;
  state.counters["x_whole"] = tiled / whole;
  state.counters["cpu_ns_per_cell"] = tiledCpu * 1e9 / cells;
  state.counters["whole_cpu_ns_per_cell"] = wholeCpu * 1e9 / cells;
  state.counters["x_whole_cpu"] = tiledCpu / wholeCpu;
  const std::size_t differing = tilesDifferingFromTheWholeMap(tiling, dem, SafetyMap(dem, p));
  state.counters["tiles_differing"] = static_cast<double>(differing);
  if (differing > 0) {
    state.SkipWithError((std::to_string(differing) + " tiles differ from the whole map's layers").c_str());
  }
}

/// tiled_stack in both modes; tiles of 8 cells are smaller than the halo (17 cells for the
/// defaults at 10 m, 92 at 2 m, where 64 is too).
void registerTiled(const std::string& name) {
  auto* tiled = benchmark::RegisterBenchmark(("tiled_stack/" + name).c_str(),
                                             [name](benchmark::State& s) { runTiled(s, name); });
  tiled->ArgNames({"defaults", "tile"})->Unit(benchmark::kMillisecond)->UseRealTime();
  const bool large = name == "synthetic_2m";
  for (const int mode : {1, 0}) {
    for (const int tile : {8, 64, 256, 1024}) {
      if (!(large && tile == 8)) tiled->Args({mode, tile});
    }
  }
  if (large) tiled->Iterations(1);
}

void registerAll() {
  std::vector<std::string> names;
  for (const auto& [name, path] : demPaths) names.push_back(name);
  names.push_back("synthetic_2m");
  const std::pair<const char*, Layer> layers[] = {{"min_surface", Layer::kMinSurface},
                                                  {"max_surface", Layer::kMaxSurface},
                                                  {"loiter_floor", Layer::kLoiterFloor},
                                                  {"loiter_ceiling", Layer::kLoiterCeiling},
                                                  {"full_stack", Layer::kFullStack}};
  for (const std::string& name : names) {
    for (const auto& [layerName, layer] : layers) {
      auto* b = benchmark::RegisterBenchmark(
          (std::string(layerName) + "/" + name).c_str(),
          [n = std::string(name), l = layer](benchmark::State& s) { runLayer(s, n, l); });
      b->ArgNames({"defaults", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
      b->Args({0, 1})->Args({1, 1});
      if (layer == Layer::kFullStack) b->Args({0, 2})->Args({1, 2});
      if (std::string(name) == "synthetic_2m") b->Iterations(1);
    }
    registerTiled(name);
  }
  registerTiled("synthetic_holes");
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& path : stp::bench::takeDemArguments(argc, argv))
    demPaths[stp::bench::demName(path)] = path;
  registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
