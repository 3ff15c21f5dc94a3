#include <cmath>
#include <iostream>
#include <utility>

#include "Commands.hpp"
#include "stp/Heading.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"

namespace stp::cli {
namespace {

double degrees(const ParsedArgs& args, const std::string& name, double fallbackDeg) {
  return args.number(name, fallbackDeg) * kPi / 180.0;
}

TerrainShape shapeFromArgs(const std::string& kind, const ParsedArgs& args) {
  const double height = args.number("height", kind == "alpine" ? 1500.0 : 1000.0);
  if (kind == "flat") return FlatTerrain{height};
  if (kind == "plane")
    return InclinedPlane{height, degrees(args, "slope-deg", 20.0), degrees(args, "heading-deg", 0.0)};
  if (kind == "cone")
    return Cone{height, args.number("peak-height", height + 400.0), degrees(args, "slope-deg", 30.0)};
  if (kind == "valley")
    return VValley{height, degrees(args, "slope-deg", 30.0), degrees(args, "heading-deg", 90.0)};
  if (kind == "step")
    return VerticalStep{height, height + args.number("step-height", 200.0), args.number("step-offset", 0.0)};
  if (kind == "alpine") {
    return AlpineTerrain{static_cast<std::uint64_t>(args.integer("seed", 1, 0, 1LL << 62)), height,
                         args.number("relief", 1100.0)};
  }
  throw UsageError("unknown terrain kind '" + kind + "' (flat, plane, cone, valley, step, alpine)");
}

int runSynth(const ParsedArgs& args) {
  if (args.positional().size() != 1) throw UsageError("expected one terrain kind");
  const auto out = args.text("out");
  if (!out) throw UsageError("--out FILE is required");
  const TerrainShape shape = shapeFromArgs(args.positional().front(), args);
  const auto cols = static_cast<std::ptrdiff_t>(args.integer("cols", 400, 1, 100000));
  const auto rows = static_cast<std::ptrdiff_t>(args.integer("rows", 400, 1, 100000));
  const double cellSize = args.number("cell-size", 10.0);
  const std::string crsDefinition = args.text("crs", "EPSG:2056");
  std::string crsWkt = crsWktFromDefinition(crsDefinition);
  if (!describeCrs(crsWkt).metric) {
    throw GeoreferenceError("--crs " + crsDefinition + " is geographic or not in metres; use a metric CRS");
  }
  const GridGeometry geometry(args.number("origin-x", 2600000.0), args.number("origin-y", 1200000.0),
                              cellSize, cols, rows, std::move(crsWkt));
  const ElevationGrid dem = makeTerrain(geometry, shape);
  writeGeoTiff(dem.heights(), *out);
  std::cout << "wrote " << *out << ": " << cols << " x " << rows << " cells of " << cellSize << " m, heights "
            << dem.stats().minHeight << " .. " << dem.stats().maxHeight << " m\n";
  return kExitOk;
}

}  // namespace

Command synthCommand() {
  return {
      "synth",
      "generate an analytic or procedural terrain as a GeoTIFF",
      "stp synth flat|plane|cone|valley|step|alpine --out FILE [options]",
      {{"out", "FILE", "GeoTIFF to write (required)"},
       {"cols", "N", "columns (default 400)"},
       {"rows", "N", "rows (default 400)"},
       {"cell-size", "M", "cell size in metres (default 10)"},
       {"origin-x", "M", "easting of the west edge (default 2600000)"},
       {"origin-y", "M", "northing of the north edge (default 1200000)"},
       {"crs", "DEF", "metric CRS, e.g. EPSG:2056 (default)"},
       {"height", "M", "base / floor / centre height in metres (default 1000; alpine 1500)"},
       {"slope-deg", "DEG", "plane, cone flank or valley side slope in degrees"},
       {"heading-deg", "DEG", "plane uphill direction or valley axis, degrees from east counter-clockwise"},
       {"peak-height", "M", "cone peak height (default height + 400)"},
       {"step-height", "M", "step rise in metres (default 200)"},
       {"step-offset", "M", "step easting relative to the centre (default 0)"},
       {"seed", "N", "alpine: random seed (default 1)"},
       {"relief", "M", "alpine: ridge height above the valley floors (default 1100)"}},
      &runSynth};
}

}  // namespace stp::cli
