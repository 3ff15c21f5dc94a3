// What `stp surfaces` spends its time on, per DEM: reading the DEM, computing the SafetyMap
// (library defaults, one thread) and writing its six layers with writeSafetyLayers, the function
// the command calls, for several codecs and thread counts.
//
//   build/benchmarks/io_benchmark [--dem=PATH ...] [google benchmark flags]
//
// Default DEMs: every .tif in ../shared/dems (or $STP_DEM_DIR).
//
// Counters of surfaces_write: compute_ms (surfaces_compute's best repetition, or best of 3 when it
// is filtered out) and read_ms (best of 3);
// x_compute = (compute + write) / compute, the command's target being at most 2 plus 0.1 s of
// process start-up; x_command = (read + compute + write) / (2 compute + 100 ms), which must stay
// below 1 with room for the process start-up (loading GDAL's libraries, measured apart);
// cpu_ms = CPU time of the whole process per write (helper threads included), steadier than
// wall-clock time on a shared machine; x_raw = write / writing the same bytes uncompressed with
// fwrite (the I/O floor); MB = size of the six files.
//
// surfaces_command runs the tool itself, `stp surfaces DEM --out DIR`, as a process (wall-clock
// time from spawning to exit), and gdal_startup runs `gdalinfo DEM`, GDAL's own tool describing the
// same file: the start-up every GDAL program pays before its first pixel (loading GDAL's ~120
// shared libraries, registering its drivers, PROJ's first CRS lookup). Counters of
// surfaces_command: x_target = command / (2 compute + 0.1 s), the target as written, and x_gdal =
// command / (2 compute + gdal_startup), the same with the start-up measured on this machine.
// tool_startup runs `stp --version`: the tool's own start-up (loading every library it links, GDAL's
// included) without opening a file, the floor under any `stp` command; surfaces_command's x_tool =
// command / (2 compute + tool_startup).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include "stp/io/GeoTiff.hpp"
#include "stp/io/SafetyLayerFiles.hpp"
#include "stp/surfaces/SafetyMap.hpp"
#include "support/BenchmarkDems.hpp"

namespace {

using namespace stp;
using Clock = std::chrono::steady_clock;

std::map<std::string, std::string> demPaths;  // name -> file

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::filesystem::path scratchFolder() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("stp_io_benchmark_" +
              std::to_string(static_cast<long long>(Clock::now().time_since_epoch().count())));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// The DEM, its map and the best-of-3 read and compute times, once per DEM (the compute time is
/// replaced by surfaces_compute's when that ran).
struct Dataset {
  std::unique_ptr<ElevationGrid> dem;
  std::unique_ptr<SafetyMap> map;
  double readSeconds = 0.0;
  double computeSeconds = 0.0;
  bool computeTimed = false;  ///< computeSeconds comes from surfaces_compute
  std::string error;
};

Dataset& dataset(const std::string& name) {
  static std::map<std::string, Dataset> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  Dataset d;
  try {
    d.readSeconds = std::numeric_limits<double>::infinity();
    d.computeSeconds = std::numeric_limits<double>::infinity();
    for (int rep = 0; rep < 3; ++rep) {
      auto start = Clock::now();
      d.dem = std::make_unique<ElevationGrid>(readElevationGrid(demPaths.at(name)));
      d.readSeconds = std::min(d.readSeconds, secondsSince(start));
      start = Clock::now();
      d.map = std::make_unique<SafetyMap>(*d.dem, SurfaceParameters{});
      d.computeSeconds = std::min(d.computeSeconds, secondsSince(start));
    }
  } catch (const std::exception& e) {
    d.error = e.what();
  }
  return cache.emplace(name, std::move(d)).first->second;
}

bool skipWithoutDem(benchmark::State& state, const Dataset& d, const std::string& name) {
  if (d.dem) return false;
  state.SkipWithError(("no DEM " + name + ": " + d.error).c_str());
  for (auto _ : state) {
  }
  return true;
}

void surfacesRead(benchmark::State& state, const std::string& name) {
  const Dataset& d = dataset(name);
  if (skipWithoutDem(state, d, name)) return;
  for (auto _ : state) benchmark::DoNotOptimize(readElevationGrid(demPaths.at(name)).stats().validCells);
}

void surfacesCompute(benchmark::State& state, const std::string& name) {
  Dataset& d = dataset(name);
  if (skipWithoutDem(state, d, name)) return;
  const auto start = Clock::now();
  for (auto _ : state) {
    const SafetyMap map(*d.dem, SurfaceParameters{});
    benchmark::DoNotOptimize(map.validLoiterCount());
  }
  // The write benchmarks' ratios use this figure (best repetition) rather than the setup's.
  const double perCall = secondsSince(start) / static_cast<double>(state.iterations());
  if (!d.computeTimed || perCall < d.computeSeconds) d.computeSeconds = perCall;
  d.computeTimed = true;
}

/// Smallest of the repetitions (--benchmark_repetitions=N): on a shared machine the least
/// disturbed run is the one to read.
double minimum(const std::vector<double>& values) { return *std::min_element(values.begin(), values.end()); }

/// Writes the same layers' bytes uncompressed with fwrite, best of 3: the floor of any writer.
double rawWriteSeconds(const std::string& name, const SafetyMap& map) {
  static std::map<std::string, double> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  const std::string path = (scratchFolder() / "raw.bin").string();
  const FloatGrid* floats[] = {&map.minSurfaceLayer(), &map.maxSurfaceLayer(), &map.loiterFloorLayer(),
                               &map.loiterCeilingLayer(), &map.loiterAltitudeLayer()};
  double best = std::numeric_limits<double>::infinity();
  for (int rep = 0; rep < 3; ++rep) {
    const auto start = Clock::now();
    for (const FloatGrid* layer : floats) {
      std::FILE* file = std::fopen(path.c_str(), "wb");
      if (file == nullptr) return cache[name] = 0.0;
      std::fwrite(layer->data(), sizeof(float), layer->size(), file);
      std::fclose(file);
    }
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (file == nullptr) return cache[name] = 0.0;
    std::fwrite(map.validLoiterMask().data(), 1, map.validLoiterMask().size(), file);
    std::fclose(file);
    best = std::min(best, secondsSince(start));
  }
  return cache[name] = best;
}

void surfacesWrite(benchmark::State& state, const std::string& name, const GeoTiffWriteOptions& codec) {
  const Dataset& d = dataset(name);
  if (skipWithoutDem(state, d, name)) return;
  SafetyLayerWriteOptions options;
  options.file = codec;
  options.threads = static_cast<int>(state.range(0));
  const std::string folder = (scratchFolder() / name).string();
  double seconds = 0.0;
  double cpuSeconds = 0.0;
  std::vector<std::string> files;
  for (auto _ : state) {
    const double cpuStart = processCpuSeconds();
    const auto start = Clock::now();
    files = writeSafetyLayers(*d.map, folder, options);
    seconds += secondsSince(start);
    cpuSeconds += processCpuSeconds() - cpuStart;
  }
  const auto n = static_cast<double>(state.iterations());
  const double write = seconds / n;
  double bytes = 0.0;
  for (const std::string& file : files) bytes += static_cast<double>(std::filesystem::file_size(file));
  state.counters["read_ms"] = d.readSeconds * 1e3;
  state.counters["compute_ms"] = d.computeSeconds * 1e3;
  state.counters["cpu_ms"] = cpuSeconds / n * 1e3;
  state.counters["x_compute"] = (d.computeSeconds + write) / d.computeSeconds;
  state.counters["x_command"] = (d.readSeconds + d.computeSeconds + write) / (2.0 * d.computeSeconds + 0.1);
  if (const double raw = rawWriteSeconds(name, *d.map); raw > 0.0) state.counters["x_raw"] = write / raw;
  state.counters["MB"] = bytes / 1e6;
}

#ifdef STP_BENCH_CLI
// The process benchmarks: with the tool only (STP_BUILD_CLI).

/// Runs `argv` as a process with its output discarded; its wall-clock time [s], or a negative
/// value when it cannot be started or does not exit with 0.
double processSeconds(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto start = Clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1.0;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1.0;
  return secondsSince(start);
}

/// The best of 3 wall-clock times of `argv` (negative when it did not run), once per process.
double bestOfThreeSeconds(const std::vector<std::string>& argv) {
  static std::map<std::vector<std::string>, double> cache;
  if (auto it = cache.find(argv); it != cache.end()) return it->second;
  double best = std::numeric_limits<double>::infinity();
  for (int rep = 0; rep < 3; ++rep) best = std::min(best, processSeconds(argv));
  return cache[argv] = best;
}

/// gdalinfo's best-of-3 wall-clock time on each DEM, shared by both process benchmarks.
double gdalStartupSeconds(const std::string& name) {
  return bestOfThreeSeconds({"gdalinfo", demPaths.at(name)});
}

double toolStartupSeconds() { return bestOfThreeSeconds({STP_BENCH_CLI, "--version"}); }

void toolStartup(benchmark::State& state) {
  if (toolStartupSeconds() < 0.0) {
    state.SkipWithError("stp --version failed");
    for (auto _ : state) {
    }
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(processSeconds({STP_BENCH_CLI, "--version"}));
}

void gdalStartup(benchmark::State& state, const std::string& name) {
  if (gdalStartupSeconds(name) < 0.0) {
    state.SkipWithError("gdalinfo (gdal-bin) did not run");
    for (auto _ : state) {
    }
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(processSeconds({"gdalinfo", demPaths.at(name)}));
}

void surfacesCommand(benchmark::State& state, const std::string& name) {
  const Dataset& d = dataset(name);
  if (skipWithoutDem(state, d, name)) return;
  const std::vector<std::string> command = {STP_BENCH_CLI, "surfaces", demPaths.at(name), "--out",
                                            (scratchFolder() / (name + "_command")).string()};
  double seconds = 0.0;
  for (auto _ : state) {
    const double run = processSeconds(command);
    if (run < 0.0) {
      state.SkipWithError("stp surfaces failed");
      break;
    }
    seconds += run;
  }
  const double perRun = seconds / static_cast<double>(state.iterations());
  state.counters["compute_ms"] = d.computeSeconds * 1e3;
  state.counters["x_target"] = perRun / (2.0 * d.computeSeconds + 0.1);
  if (const double startup = gdalStartupSeconds(name); startup > 0.0) {
    state.counters["gdal_startup_ms"] = startup * 1e3;
    state.counters["x_gdal"] = perRun / (2.0 * d.computeSeconds + startup);
  }
  if (const double startup = toolStartupSeconds(); startup > 0.0) {
    state.counters["tool_startup_ms"] = startup * 1e3;
    state.counters["x_tool"] = perRun / (2.0 * d.computeSeconds + startup);
  }
}
#endif  // STP_BENCH_CLI

void registerAll() {
#ifdef STP_BENCH_CLI
  benchmark::RegisterBenchmark("tool_startup", toolStartup)
      ->Unit(benchmark::kMillisecond)
      ->ComputeStatistics("min", minimum)
      ->UseRealTime();
#endif
  for (const auto& entry : demPaths) {
    const std::string name = entry.first;
    benchmark::RegisterBenchmark(("surfaces_read/" + name).c_str(),
                                 [name](benchmark::State& s) { surfacesRead(s, name); })
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", minimum)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("surfaces_compute/" + name).c_str(),
                                 [name](benchmark::State& s) { surfacesCompute(s, name); })
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", minimum)
        ->UseRealTime();
    // The codec `stp surfaces` uses, the same with the floating-point predictor, the portable
    // default (writeGeoTiff's) and DEFLATE at its fastest level.
    const std::pair<const char*, GeoTiffWriteOptions> codecs[] = {
        {"zstd1_p2", SafetyLayerWriteOptions{}.file},
        {"zstd1_p3", GeoTiffWriteOptions{GeoTiffCompression::kZstd, 1, FloatPredictor::kFloatingPoint}},
        {"deflate6_p3", GeoTiffWriteOptions{}},
        {"deflate1_p2", GeoTiffWriteOptions{GeoTiffCompression::kDeflate, 1, FloatPredictor::kHorizontal}}};
    for (const auto& [codecName, codec] : codecs) {
      benchmark::RegisterBenchmark(("surfaces_write/" + name + "/" + codecName).c_str(),
                                   [name, c = codec](benchmark::State& s) { surfacesWrite(s, name, c); })
          ->ArgName("threads")
          ->Arg(1)
          ->Arg(2)
          ->Unit(benchmark::kMillisecond)
          ->ComputeStatistics("min", minimum)
          ->UseRealTime();
    }
#ifdef STP_BENCH_CLI
    benchmark::RegisterBenchmark(("gdal_startup/" + name).c_str(),
                                 [name](benchmark::State& s) { gdalStartup(s, name); })
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", minimum)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("surfaces_command/" + name).c_str(),
                                 [name](benchmark::State& s) { surfacesCommand(s, name); })
        ->Unit(benchmark::kMillisecond)
        ->ComputeStatistics("min", minimum)
        ->UseRealTime();
#endif
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& path : stp::bench::takeDemArguments(argc, argv))
    demPaths[stp::bench::demName(path)] = path;
  registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code error;
  std::filesystem::remove_all(scratchFolder(), error);
  return 0;
}
