#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "Commands.hpp"
#include "OutputPaths.hpp"
#include "Planning.hpp"
#include "ProgressBar.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/SafetyLayerFiles.hpp"
#include "stp/io/SafetyTileFiles.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp::cli {
namespace {

struct SurfacesArgs {
  std::string dem;
  std::optional<std::string> out;
  SurfaceParameters parameters;
  DemReadRequest read;
  bool progress = false;
  std::optional<std::ptrdiff_t> tileSize;
  std::optional<TileIndex> tile;
};

/// "I,J" as a tile index (two whole numbers >= 0).
TileIndex parseTileIndex(const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos)
    throw UsageError("--tile expects I,J (tile column, row), got '" + text + "'");
  const auto most = static_cast<long long>(std::numeric_limits<int>::max());
  return TileIndex{static_cast<std::ptrdiff_t>(parseInteger(text.substr(0, comma), "--tile I", 0, most)),
                   static_cast<std::ptrdiff_t>(parseInteger(text.substr(comma + 1), "--tile J", 0, most))};
}

/// The grid `stp surfaces` computes the layers of: the DEM, or the window of it that was asked
/// for, known without reading a pixel.
GridGeometry layerGrid(const SurfacesArgs& args) {
  const RasterReadOptions options = args.read.options();
  const GridGeometry raster = args.read.describe(args.dem, options).geometry;
  return options.window ? rasterWindow(raster, *options.window) : raster;
}

/// The heights of one tile's window of `grid`, read from the file alone, so that a worker holds
/// no more than its tile and halo (with --reproject, both terrains of the window, reprojected from
/// the source window they need, which equal the same cells of the whole reprojection). A window
/// without a known height is a tile over a gap: its layers are unknown, not an error.
DemTerrain windowHeights(const SurfacesArgs& args, const GridGeometry& grid, const CellRect& window) {
  const GridGeometry wanted = subGeometry(grid, window);
  // The box of the window's cells a quarter cell inside its edges: it selects exactly these cells
  // however origin + column * cell size rounds, which can differ in the last bit between the
  // raster's cells and those of a window of it.
  const double inset = 0.25 * grid.cellSize();
  const Bounds edges = wanted.bounds();
  RasterReadOptions options = args.read.options();
  options.window = Bounds{edges.minX + inset, edges.minY + inset, edges.maxX - inset, edges.maxY - inset};
  options.acceptAllUnknown = true;
  const DemTerrain read = args.read.read(args.dem, options);
  const GridGeometry& got = read.upper->geometry();
  const double tolerance = 1e-6 * grid.cellSize();
  if (got.cols() != wanted.cols() || got.rows() != wanted.rows() ||
      std::abs(got.originX() - wanted.originX()) > tolerance ||
      std::abs(got.originY() - wanted.originY()) > tolerance) {
    throw IoError("'" + args.dem + "': the window read for cells (" + std::to_string(window.col) + ", " +
                  std::to_string(window.row) + ") is not the tile's window of the grid");
  }
  // The same cells under the tiling's own georeference of them.
  const auto onWanted = [&wanted](const ElevationGrid& heights) {
    const FloatGrid& values = heights.heights();
    return std::make_shared<const ElevationGrid>(
        FloatGrid(wanted, std::vector<float>(values.data(), values.data() + values.size())));
  };
  DemTerrain tile;
  tile.upper = onWanted(*read.upper);
  tile.lower = read.lower == read.upper ? tile.upper : onWanted(*read.lower);
  tile.reprojection = read.reprojection;
  return tile;
}

/// `--tile-size N`: every tile (or the one of --tile) computed alone from its window and written
/// to its own folder atomically; finished tiles are skipped, so a killed run resumes. Threads go
/// to tiles (one tile per thread, each in memory bounded by its window); a single tile uses them
/// inside its kernels instead. The VRT mosaics are written once every tile is there.
int runTiledSurfaces(const SurfacesArgs& args) {
  const std::string& out = *args.out;
  const GridGeometry grid = layerGrid(args);
  SurfaceParameters tileParameters = args.parameters;
  const int threads = args.parameters.threads;
  // One tile at a time: its kernels take the threads; several: each thread takes whole tiles.
  const auto tilesAlong = [&](std::ptrdiff_t cells) { return (cells + *args.tileSize - 1) / *args.tileSize; };
  const bool oneTile = args.tile || tilesAlong(grid.cols()) * tilesAlong(grid.rows()) == 1;
  tileParameters.threads = oneTile ? threads : 1;
  const SafetyTiling tiling(grid, tileParameters, *args.tileSize);
  if (args.tile && (args.tile->i >= tiling.tileColumns() || args.tile->j >= tiling.tileRows())) {
    throw UsageError("--tile " + std::to_string(args.tile->i) + "," + std::to_string(args.tile->j) +
                     " is outside the " + std::to_string(tiling.tileColumns()) + " x " +
                     std::to_string(tiling.tileRows()) + " tile grid (I < " +
                     std::to_string(tiling.tileColumns()) + ", J < " + std::to_string(tiling.tileRows()) +
                     ")");
  }
  const std::size_t stale = prepareSafetyTileFolder(out, tiling);
  if (stale > 0) {
    std::cout << "removed " << stale << " unfinished file(s) of killed runs on this machine\n";
  }

  std::vector<TileIndex> todo;
  std::size_t skipped = 0;
  for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
    for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) {
      if (args.tile && (args.tile->i != i || args.tile->j != j)) continue;
      if (safetyTileDone(out, {i, j})) {
        ++skipped;
      } else {
        todo.push_back({i, j});
      }
    }
  }
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> valid{0};
  std::vector<std::exception_ptr> failures(todo.size());
  const auto work = [&] {
    SafetyTiling::Scratch scratch;
    for (std::size_t k = next++; k < todo.size(); k = next++) {
      try {
        const DemTerrain heights = windowHeights(args, grid, tiling.window(todo[k]));
        const SafetyLayers layers = tiling.computeTile(todo[k], *heights.upper, *heights.lower, scratch);
        writeSafetyTile(layers, out, todo[k]);
        valid += layers.validLoiterCount;
      } catch (...) {
        failures[k] = std::current_exception();
      }
    }
  };
  const std::size_t workers =
      oneTile
          ? 1
          : std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(threads), todo.size()));
  {
    ProgressBar bar("terrain tiles", 0.0, ProgressBar::wanted(args.progress));
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
  }
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::size_t done = 0;
  for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
    for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) done += safetyTileDone(out, {i, j}) ? 1 : 0;
  }
  std::cout << std::fixed << std::setprecision(2) << "tiled surfaces of " << args.dem << " (" << grid.cols()
            << " x " << grid.rows() << " cells of " << grid.cellSize() << " m): " << tiling.tileColumns()
            << " x " << tiling.tileRows() << " tiles of " << tiling.tileSize() << " cells, halo "
            << tiling.halo() << " cells\n";
  if (const auto reprojection = args.read.reprojection())
    std::cout << "reprojected to " << reprojectionText(*reprojection, grid) << "\n";
  std::cout << "computed " << todo.size() << " tile(s) (" << valid.load() << " valid loiter positions) in "
            << std::setprecision(3) << seconds * 1000.0 << " ms on "
            << (oneTile ? static_cast<std::size_t>(threads) : workers) << " thread(s); skipped " << skipped
            << " finished tile(s)\n";
  if (done == tiling.tileCount()) {
    writeSafetyTileMosaics(out, tiling);
    std::cout << "all " << done << " tiles done; mosaics " << out << "/*.vrt written\n";
  } else {
    std::cout << done << " of " << tiling.tileCount()
              << " tiles done; the mosaics are written once all are\n";
  }
  return kExitOk;
}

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
  if (args.tile && !args.tileSize) throw UsageError("--tile I,J needs --tile-size N");
  if (args.tileSize) return runTiledSurfaces(args);

  const DemTerrain terrain = args.read.read(args.dem, args.read.options());
  const ElevationGrid& dem = *terrain.upper;
  const auto start = std::chrono::steady_clock::now();
  const SafetyMap map = [&] {
    ProgressBar bar("terrain surfaces", 0.0, ProgressBar::wanted(args.progress));
    return terrain.safetyMap(parameters);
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
  if (terrain.reprojection)
    std::cout << "; reprojected to " << reprojectionText(*terrain.reprojection, dem.geometry());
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
  addInteger(app, "tile-size", a->tileSize, 1, 1 << 20,
             "compute square tiles of N cells alone (each with the halo that makes it exact) into "
             "DIR/tiles/, resumable, with one VRT mosaic per layer");
  addValue(app, "tile", "I,J", "with --tile-size: compute only tile column I, row J (for a batch engine)",
           [a](const std::string& text) { a->tile = parseTileIndex(text); });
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
          "stp surfaces DEM --out DIR [--tile-size N [--tile I,J]] [options]", &declareSurfaces};
}

}  // namespace stp::cli
