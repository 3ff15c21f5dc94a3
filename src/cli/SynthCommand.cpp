#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "Commands.hpp"
#include "OutputPaths.hpp"
#include "stp/Heading.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"

namespace stp::cli {
namespace {

/// The grid of the raster: the CLI's own defaults (a 4 x 4 km LV95 square near Bern).
struct SynthArgs {
  std::string kind;
  std::optional<std::string> out;
  std::ptrdiff_t cols = 400;
  std::ptrdiff_t rows = 400;
  double cellSize = 10.0;
  double originX = 2600000.0;
  double originY = 1200000.0;
  std::string crs = "EPSG:2056";
  /// --tile-size: write tiles of this many cells and a VRT mosaic over them instead of one file.
  std::optional<std::ptrdiff_t> tileSize;
  // The shape's parameters; not given, each kind takes its library default (SyntheticTerrain.hpp).
  std::optional<double> height;
  std::optional<double> slope;    // [rad]
  std::optional<double> heading;  // [rad]
  std::optional<double> peakHeight;
  std::optional<double> stepHeight;
  std::optional<double> stepOffset;
  std::optional<std::uint64_t> seed;
  std::optional<double> relief;
};

TerrainShape shapeFrom(const SynthArgs& a) {
  const std::string& kind = a.kind;
  if (kind == "flat") {
    FlatTerrain t;
    t.height = a.height.value_or(t.height);
    return t;
  }
  if (kind == "plane") {
    InclinedPlane t;
    t.heightAtCentre = a.height.value_or(t.heightAtCentre);
    t.slope = a.slope.value_or(t.slope);
    t.uphillHeading = a.heading.value_or(t.uphillHeading);
    return t;
  }
  if (kind == "cone") {
    Cone t;
    const double base = a.height.value_or(t.baseHeight);
    t.peakHeight = a.peakHeight.value_or(base + (t.peakHeight - t.baseHeight));
    t.baseHeight = base;
    t.slope = a.slope.value_or(t.slope);
    return t;
  }
  if (kind == "valley") {
    VValley t;
    t.floorHeight = a.height.value_or(t.floorHeight);
    t.sideSlope = a.slope.value_or(t.sideSlope);
    t.axisHeading = a.heading.value_or(t.axisHeading);
    return t;
  }
  if (kind == "step") {
    VerticalStep t;
    const double low = a.height.value_or(t.lowHeight);
    t.highHeight = low + a.stepHeight.value_or(t.highHeight - t.lowHeight);
    t.lowHeight = low;
    t.stepOffset = a.stepOffset.value_or(t.stepOffset);
    return t;
  }
  if (kind == "alpine") {
    AlpineTerrain t;
    t.seed = a.seed.value_or(t.seed);
    t.valleyFloorHeight = a.height.value_or(t.valleyFloorHeight);
    t.relief = a.relief.value_or(t.relief);
    return t;
  }
  throw UsageError("unknown terrain kind '" + kind + "' (flat, plane, cone, valley, step, alpine)");
}

/// Where the tiles of mosaic `vrt` go: "<name>_tiles" beside it ("alps.vrt": "alps_tiles/").
std::filesystem::path tileFolderOf(const std::string& vrt) {
  const std::filesystem::path path(vrt);
  return path.parent_path() / (path.stem().string() + "_tiles");
}

/// Writes the terrain tile by tile (one tile in memory at a time) and the mosaic over them last,
/// so that the mosaic exists only once every tile does. Returns the range of heights [m].
std::pair<double, double> writeTiledTerrain(const GridGeometry& map, const TerrainShape& shape,
                                            std::ptrdiff_t tileSize, const std::string& vrt) {
  const std::filesystem::path folder = tileFolderOf(vrt);
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw IoError("cannot create the tile folder '" + folder.string() + "': " + error.message());
  std::vector<MosaicTile> tiles;
  double low = HUGE_VAL;
  double high = -HUGE_VAL;
  for (std::ptrdiff_t row = 0; row < map.rows(); row += tileSize) {
    for (std::ptrdiff_t col = 0; col < map.cols(); col += tileSize) {
      const CellRect cells{col, row, std::min(tileSize, map.cols() - col),
                           std::min(tileSize, map.rows() - row)};
      const std::string name = std::to_string(col / tileSize) + "_" + std::to_string(row / tileSize) + ".tif";
      const ElevationGrid tile = makeTerrain(map, shape, cells);
      writeGeoTiff(tile.heights(), (folder / name).string());
      low = std::min(low, tile.stats().minHeight);
      high = std::max(high, tile.stats().maxHeight);
      tiles.push_back({(folder.filename() / name).string(), cells});
    }
  }
  writeMosaicVrt(vrt, map, tiles, MosaicBand::kFloat32);
  return {low, high};
}

int runSynth(const SynthArgs& args) {
  if (!args.out) throw UsageError("--out FILE is required");
  if (args.tileSize && std::filesystem::path(*args.out).extension() != ".vrt") {
    throw UsageError("--tile-size writes a VRT mosaic: --out must end in .vrt, got '" + *args.out + "'");
  }
  const TerrainShape shape = shapeFrom(args);
  checkOutputFile(*args.out);
  std::string crsWkt = crsWktFromDefinition(args.crs);
  if (!describeCrs(crsWkt).metric) {
    throw GeoreferenceError("--crs " + args.crs + " is geographic or not in metres; use a metric CRS");
  }
  const GridGeometry geometry(args.originX, args.originY, args.cellSize, args.cols, args.rows,
                              std::move(crsWkt));
  std::pair<double, double> heights;
  std::ostringstream layout;
  if (args.tileSize) {
    heights = writeTiledTerrain(geometry, shape, *args.tileSize, *args.out);
    const auto along = [&](std::ptrdiff_t cells) { return (cells + *args.tileSize - 1) / *args.tileSize; };
    layout << " in " << along(args.cols) << " x " << along(args.rows) << " tiles of " << *args.tileSize
           << " cells (" << tileFolderOf(*args.out).string() << "/)";
  } else {
    const ElevationGrid dem = makeTerrain(geometry, shape);
    writeGeoTiff(dem.heights(), *args.out);
    heights = {dem.stats().minHeight, dem.stats().maxHeight};
  }
  std::cout << "wrote " << *args.out << ": " << args.cols << " x " << args.rows << " cells of "
            << args.cellSize << " m" << layout.str() << ", heights " << heights.first << " .. "
            << heights.second << " m\n";
  return kExitOk;
}

std::string degreesText(double radians) { return formatNumber(radians * 180.0 / kPi); }

std::function<int()> declareSynth(CLI::App& app) {
  auto a = std::make_shared<SynthArgs>();
  const InclinedPlane plane;
  const Cone cone;
  const VValley valley;
  const VerticalStep step;
  const AlpineTerrain alpine;
  addPositional(app, "KIND", a->kind, "flat, plane, cone, valley, step or alpine");
  addText(app, "out", a->out, "FILE", "GeoTIFF to write, or VRT with --tile-size (required)");
  addInteger(app, "cols", a->cols, 1, 100000, "columns");
  addInteger(app, "rows", a->rows, 1, 100000, "rows");
  addNumber(app, "cell-size", a->cellSize, "M", "cell size in metres");
  addNumber(app, "origin-x", a->originX, "M", "easting of the west edge");
  addNumber(app, "origin-y", a->originY, "M", "northing of the north edge");
  addText(app, "crs", a->crs, "DEF", withDefault("metric CRS, e.g. EPSG:2056", a->crs));
  addInteger(app, "tile-size", a->tileSize, 16, 100000,
             "write GeoTIFF tiles of N x N cells into <out>_tiles/ and a VRT mosaic over them at --out "
             "(FILE.vrt), holding one tile in memory at a time: a map too large for one file");
  addNumber(app, "height", a->height, "M",
            "base / floor / centre height in metres (default " + formatNumber(FlatTerrain{}.height) +
                "; alpine " + formatNumber(alpine.valleyFloorHeight) + ")");
  addDegrees(app, "slope-deg", a->slope,
             "plane, cone flank or valley side slope in degrees (default plane " + degreesText(plane.slope) +
                 ", cone " + degreesText(cone.slope) + ", valley " + degreesText(valley.sideSlope) + ")");
  addDegrees(app, "heading-deg", a->heading,
             "plane uphill direction or valley axis, degrees from east counter-clockwise (default plane " +
                 degreesText(plane.uphillHeading) + ", valley " + degreesText(valley.axisHeading) + ")");
  addNumber(app, "peak-height", a->peakHeight, "M",
            "cone peak height (default height + " + formatNumber(cone.peakHeight - cone.baseHeight) + ")");
  addNumber(app, "step-height", a->stepHeight, "M",
            withDefault("step rise in metres", formatNumber(step.highHeight - step.lowHeight)));
  addNumber(app, "step-offset", a->stepOffset, "M",
            withDefault("step easting relative to the centre", formatNumber(step.stepOffset)));
  addInteger(app, "seed", a->seed, 0, 1LL << 62,
             withDefault("alpine: random seed", std::to_string(alpine.seed)));
  addNumber(app, "relief", a->relief, "M",
            withDefault("alpine: ridge height above the valley floors", formatNumber(alpine.relief)));
  return [&app, a] {
    requirePositional(app, "KIND", "expected one terrain kind");
    return runSynth(*a);
  };
}

}  // namespace

Command synthCommand() {
  return {"synth", "generate an analytic or procedural terrain as a GeoTIFF (or a VRT of tiles)",
          "stp synth flat|plane|cone|valley|step|alpine --out FILE [--tile-size N] [options]", &declareSynth};
}

}  // namespace stp::cli
