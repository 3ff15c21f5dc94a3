#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <utility>

#include "Commands.hpp"
#include "OutputPaths.hpp"
#include "stp/Heading.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"

namespace stp::cli {
namespace {

struct SynthArgs {
  std::string kind;
  std::optional<std::string> out;
  std::ptrdiff_t cols = 400;
  std::ptrdiff_t rows = 400;
  double cellSize = 10.0;
  double originX = 2600000.0;
  double originY = 1200000.0;
  std::string crs = "EPSG:2056";
  // The shape's parameters; each kind has its own defaults.
  std::optional<double> height;
  std::optional<double> slope;    // [rad]
  std::optional<double> heading;  // [rad]
  std::optional<double> peakHeight;
  double stepHeight = 200.0;
  double stepOffset = 0.0;
  std::uint64_t seed = 1;
  double relief = 1100.0;
};

double radiansFromDegrees(double degrees) { return degrees * kPi / 180.0; }

TerrainShape shapeFrom(const SynthArgs& a) {
  const std::string& kind = a.kind;
  const double height = a.height.value_or(kind == "alpine" ? 1500.0 : 1000.0);
  if (kind == "flat") return FlatTerrain{height};
  if (kind == "plane")
    return InclinedPlane{height, a.slope.value_or(radiansFromDegrees(20.0)), a.heading.value_or(0.0)};
  if (kind == "cone")
    return Cone{height, a.peakHeight.value_or(height + 400.0), a.slope.value_or(radiansFromDegrees(30.0))};
  if (kind == "valley")
    return VValley{height, a.slope.value_or(radiansFromDegrees(30.0)),
                   a.heading.value_or(radiansFromDegrees(90.0))};
  if (kind == "step") return VerticalStep{height, height + a.stepHeight, a.stepOffset};
  if (kind == "alpine") return AlpineTerrain{a.seed, height, a.relief};
  throw UsageError("unknown terrain kind '" + kind + "' (flat, plane, cone, valley, step, alpine)");
}

int runSynth(const SynthArgs& args) {
  if (!args.out) throw UsageError("--out FILE is required");
  const TerrainShape shape = shapeFrom(args);
  checkOutputFile(*args.out);
  std::string crsWkt = crsWktFromDefinition(args.crs);
  if (!describeCrs(crsWkt).metric) {
    throw GeoreferenceError("--crs " + args.crs + " is geographic or not in metres; use a metric CRS");
  }
  const GridGeometry geometry(args.originX, args.originY, args.cellSize, args.cols, args.rows,
                              std::move(crsWkt));
  const ElevationGrid dem = makeTerrain(geometry, shape);
  writeGeoTiff(dem.heights(), *args.out);
  std::cout << "wrote " << *args.out << ": " << args.cols << " x " << args.rows << " cells of "
            << args.cellSize << " m, heights " << dem.stats().minHeight << " .. " << dem.stats().maxHeight
            << " m\n";
  return kExitOk;
}

std::function<int()> declareSynth(CLI::App& app) {
  auto a = std::make_shared<SynthArgs>();
  addPositional(app, "KIND", a->kind, "flat, plane, cone, valley, step or alpine");
  addText(app, "out", a->out, "FILE", "GeoTIFF to write (required)");
  addInteger(app, "cols", a->cols, 1, 100000, "columns");
  addInteger(app, "rows", a->rows, 1, 100000, "rows");
  addNumber(app, "cell-size", a->cellSize, "M", "cell size in metres");
  addNumber(app, "origin-x", a->originX, "M", "easting of the west edge");
  addNumber(app, "origin-y", a->originY, "M", "northing of the north edge");
  addText(app, "crs", a->crs, "DEF", "metric CRS, e.g. EPSG:2056 (default)");
  addNumber(app, "height", a->height, "M",
            "base / floor / centre height in metres (default 1000; alpine 1500)");
  addDegrees(app, "slope-deg", a->slope, "plane, cone flank or valley side slope in degrees");
  addDegrees(app, "heading-deg", a->heading,
             "plane uphill direction or valley axis, degrees from east counter-clockwise");
  addNumber(app, "peak-height", a->peakHeight, "M", "cone peak height (default height + 400)");
  addNumber(app, "step-height", a->stepHeight, "M", "step rise in metres");
  addNumber(app, "step-offset", a->stepOffset, "M", "step easting relative to the centre");
  addInteger(app, "seed", a->seed, 0, 1LL << 62, "alpine: random seed");
  addNumber(app, "relief", a->relief, "M", "alpine: ridge height above the valley floors");
  return [&app, a] {
    requirePositional(app, "KIND", "expected one terrain kind");
    return runSynth(*a);
  };
}

}  // namespace

Command synthCommand() {
  return {"synth", "generate an analytic or procedural terrain as a GeoTIFF",
          "stp synth flat|plane|cone|valley|step|alpine --out FILE [options]", &declareSynth};
}

}  // namespace stp::cli
