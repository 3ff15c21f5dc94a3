#include <chrono>
#include <iomanip>
#include <iostream>
#include <string>

#include "Commands.hpp"
#include "ProgressBar.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/SafetyLayerFiles.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp::cli {
namespace {

MapEdge mapEdgeFrom(const std::string& text) {
  if (text == "forbid") return MapEdge::kForbid;
  if (text == "ignore") return MapEdge::kIgnore;
  throw UsageError("--map-edge expects forbid or ignore, got '" + text + "'");
}

TerrainModel terrainFrom(const std::string& text) {
  if (text == "samples") return TerrainModel::kSamples;
  if (text == "bilinear") return TerrainModel::kBilinear;
  throw UsageError("--terrain expects samples or bilinear, got '" + text + "'");
}

LoiterTest loiterTestFrom(const std::string& text) {
  if (text == "disk") return LoiterTest::kDisk;
  if (text == "ring") return LoiterTest::kRing;
  throw UsageError("--loiter-test expects disk or ring, got '" + text + "'");
}

std::string layerFileList() {
  std::string list;
  for (const char* file : kSafetyLayerFiles) list += (list.empty() ? "" : " ") + std::string(file);
  return list;
}

int runSurfaces(const ParsedArgs& args) {
  if (args.positional().size() != 1) throw UsageError("expected one DEM file");
  const auto out = args.text("out");
  if (!out) throw UsageError("--out DIR is required");
  SurfaceParameters parameters;
  parameters.minClearance = args.number("min-clearance", parameters.minClearance);
  parameters.maxClearance = args.number("max-clearance", parameters.maxClearance);
  parameters.loiterRadius = args.number("loiter-radius", parameters.loiterRadius);
  parameters.mapEdge = mapEdgeFrom(args.text("map-edge", toString(parameters.mapEdge)));
  parameters.terrain = terrainFrom(args.text("terrain", toString(parameters.terrain)));
  parameters.loiterTest = loiterTestFrom(args.text("loiter-test", toString(parameters.loiterTest)));
  parameters.threads = static_cast<int>(args.integer("threads", 1, 1, 256));
  parameters.validate();

  const ElevationGrid dem = readElevationGrid(args.positional().front());
  const auto start = std::chrono::steady_clock::now();
  const SafetyMap map = [&] {
    ProgressBar bar("terrain surfaces", 0.0, ProgressBar::wanted(args.has("progress")));
    return SafetyMap(dem, parameters);
  }();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  SafetyLayerWriteOptions writeOptions;
  writeOptions.threads = parameters.threads;
  const auto writeStart = std::chrono::steady_clock::now();
  (void)writeSafetyLayers(map, *out, writeOptions);
  const double writeSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - writeStart).count();

  std::cout << std::fixed << std::setprecision(2) << "surfaces of " << args.positional().front() << " ("
            << dem.geometry().cols() << " x " << dem.geometry().rows() << " cells of "
            << dem.geometry().cellSize() << " m): clearance " << parameters.minClearance << " .. "
            << parameters.maxClearance << " m, loiter radius " << parameters.loiterRadius << " m, map edge "
            << toString(parameters.mapEdge) << ", terrain " << toString(parameters.terrain)
            << ", loiter test " << toString(parameters.loiterTest)
            << "\nvalid loiter positions: " << map.validLoiterCount() << " of " << dem.geometry().cellCount()
            << " cells (" << 100.0 * map.validLoiterShare() << " %)\ncomputed in " << std::setprecision(3)
            << seconds * 1000.0 << " ms on " << parameters.threads << " thread(s); layers written to " << *out
            << " in " << writeSeconds * 1000.0 << " ms on " << writeOptions.threads << " thread(s)\n";
  return kExitOk;
}

}  // namespace

Command surfacesCommand() {
  return {"surfaces",
          "compute the terrain safety layers (offset surfaces, loiter floor/ceiling, valid loiter map)",
          "stp surfaces DEM --out DIR [options]",
          {{"out", "DIR", "folder for " + layerFileList() + " (required)"},
           {"min-clearance", "M", "minimum distance to terrain in metres (default 50)"},
           {"max-clearance", "M", "maximum distance to terrain in metres (default 120)"},
           {"loiter-radius", "M", "loiter circle radius in metres (default 66.67)"},
           {"map-edge", "POLICY", "forbid (default: off-map and nodata are unsafe) or ignore (the paper's)"},
           {"terrain", "MODEL",
            "bilinear (default: clearance from the interpolated ground) or samples (the paper's)"},
           {"loiter-test", "TEST", "ring (default: the cells the circle passes over) or disk (the paper's)"},
           {"threads", "N", "worker threads for the layers and for writing the files (default 1)"},
           {"progress", "", "show progress on stderr even when it is not a terminal"}},
          &runSurfaces};
}

}  // namespace stp::cli
