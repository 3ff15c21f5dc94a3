#include <chrono>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "Commands.hpp"
#include "OutputPaths.hpp"
#include "Planning.hpp"
#include "ProgressBar.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/SafetyLayerFiles.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp::cli {
namespace {

struct SurfacesArgs {
  std::string dem;
  std::optional<std::string> out;
  SurfaceParameters parameters;
  DemReadRequest read;
  bool progress = false;
};

std::string layerFileList() {
  std::string list;
  for (const char* file : kSafetyLayerFiles) list += (list.empty() ? "" : " ") + std::string(file);
  return list;
}

int runSurfaces(const SurfacesArgs& args) {
  if (!args.out) throw UsageError("--out DIR is required");
  const SurfaceParameters& parameters = args.parameters;
  parameters.validate();
  if (args.read.window && parameters.mapEdge == MapEdge::kIgnore) {
    // Under "ignore" the window's edge would count as the end of the terrain: the layers beside it
    // would leave out the ground just outside, which is there and known.
    throw UsageError(
        "--map-edge ignore cannot be combined with --window: the layers next to the window's "
        "edge would ignore the terrain beyond it");
  }
  checkOutputFolder(*args.out);

  const ElevationGrid dem = readElevationGrid(args.dem, args.read.options());
  const auto start = std::chrono::steady_clock::now();
  const SafetyMap map = [&] {
    ProgressBar bar("terrain surfaces", 0.0, ProgressBar::wanted(args.progress));
    return SafetyMap(dem, parameters);
  }();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  SafetyLayerWriteOptions writeOptions;
  writeOptions.threads = parameters.threads;
  const auto writeStart = std::chrono::steady_clock::now();
  (void)writeSafetyLayers(map, *args.out, writeOptions);
  const double writeSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - writeStart).count();

  std::cout << std::fixed << std::setprecision(2) << "surfaces of " << args.dem << " ("
            << dem.geometry().cols() << " x " << dem.geometry().rows() << " cells of "
            << dem.geometry().cellSize() << " m";
  if (args.read.window) {
    const Bounds b = dem.geometry().bounds();
    std::cout << std::setprecision(1) << ", the window " << b.minX << "," << b.minY << "," << b.maxX << ","
              << b.maxY << std::setprecision(2);
  }
  std::cout << "): clearance " << parameters.minClearance << " .. " << parameters.maxClearance
            << " m, loiter radius " << parameters.loiterRadius << " m, map edge "
            << toString(parameters.mapEdge) << ", terrain " << toString(parameters.terrain)
            << ", loiter test " << toString(parameters.loiterTest)
            << "\nvalid loiter positions: " << map.validLoiterCount() << " of " << dem.geometry().cellCount()
            << " cells (" << 100.0 * map.validLoiterShare() << " %)\ncomputed in " << std::setprecision(3)
            << seconds * 1000.0 << " ms on " << parameters.threads << " thread(s); layers written to "
            << *args.out << " in " << writeSeconds * 1000.0 << " ms on " << writeOptions.threads
            << " thread(s)\n";
  return kExitOk;
}

std::function<int()> declareSurfaces(CLI::App& app) {
  auto a = std::make_shared<SurfacesArgs>();
  SurfaceParameters& p = a->parameters;
  addPositional(app, "DEM", a->dem, "elevation raster");
  addText(app, "out", a->out, "DIR", "folder for " + layerFileList() + " (required)");
  declareDemReadOptions(app, a->read);
  addNumber(app, "min-clearance", p.minClearance, "M", "minimum distance to terrain in metres");
  addNumber(app, "max-clearance", p.maxClearance, "M", "maximum distance to terrain in metres");
  addNumber(app, "loiter-radius", p.loiterRadius, "M", "loiter circle radius in metres");
  addChoice(app, "map-edge", p.mapEdge, "POLICY",
            "forbid (off-map and nodata are unsafe) or ignore (the paper's)",
            {{"forbid", MapEdge::kForbid}, {"ignore", MapEdge::kIgnore}});
  addChoice(app, "terrain", p.terrain, "MODEL",
            "bilinear (clearance from the interpolated ground) or samples (the paper's)",
            {{"samples", TerrainModel::kSamples}, {"bilinear", TerrainModel::kBilinear}});
  addChoice(app, "loiter-test", p.loiterTest, "TEST",
            "ring (the cells the circle passes over) or disk (the paper's)",
            {{"disk", LoiterTest::kDisk}, {"ring", LoiterTest::kRing}});
  addInteger(app, "threads", p.threads, 1, 256, "worker threads for the layers and for writing the files");
  addFlag(app, "progress", a->progress, "show progress on stderr even when it is not a terminal");
  return [&app, a] {
    requirePositional(app, "DEM", "expected one DEM file");
    return runSurfaces(*a);
  };
}

}  // namespace

Command surfacesCommand() {
  return {"surfaces",
          "compute the terrain safety layers (offset surfaces, loiter floor/ceiling, valid loiter map)",
          "stp surfaces DEM --out DIR [options]", &declareSurfaces};
}

}  // namespace stp::cli
