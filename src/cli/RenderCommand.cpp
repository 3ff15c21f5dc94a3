#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "Commands.hpp"
#include "OutputPaths.hpp"
#include "ProgressBar.hpp"
#include "render/MissionPictures.hpp"
#include "render/PngWriter.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp::cli {
namespace {

struct RenderArgs {
  std::string dem;
  std::optional<std::string> out;
  int maxPixels = 1400;
  bool hillshadeOnly = false;
  SurfaceParameters surfaces;
  bool progress = false;
};

int runRender(const RenderArgs& args) {
  if (!args.out) throw UsageError("--out FILE.png is required");
  checkOutputFile(*args.out);
  const ElevationGrid dem = readElevationGrid(args.dem);
  render::MapContent content;
  content.dem = &dem;
  std::unique_ptr<SafetyMap> map;
  if (!args.hillshadeOnly) {
    ProgressBar bar("terrain surfaces", 0.0, ProgressBar::wanted(args.progress));
    map = std::make_unique<SafetyMap>(dem, args.surfaces);
    content.map = map.get();
  }
  const render::Image image = render::renderMissionMap(content, args.maxPixels);
  io::writePng(image, *args.out);
  std::cout << "wrote " << *args.out << " (" << image.width() << " x " << image.height() << " px)";
  if (map)
    std::cout << std::fixed << std::setprecision(1) << "; valid loiter centres "
              << 100.0 * map->validLoiterShare() << " %";
  std::cout << "\n";
  return kExitOk;
}

std::function<int()> declareRender(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  addPositional(app, "DEM", a->dem, "elevation raster");
  addText(app, "out", a->out, "FILE", "PNG to write (required)");
  addInteger(app, "max-pixels", a->maxPixels, 64, 8000,
             "longer side of the picture in pixels, at most (a small DEM is enlarged towards 600 on the "
             "shorter side)");
  addFlag(app, "hillshade-only", a->hillshadeOnly, "draw the hillshade only (no terrain surfaces computed)");
  addNumber(app, "min-clearance", a->surfaces.minClearance, "M", "minimum distance to terrain");
  addNumber(app, "max-clearance", a->surfaces.maxClearance, "M", "maximum distance to terrain");
  addNumber(app, "loiter-radius", a->surfaces.loiterRadius, "M", "loiter circle radius");
  addFlag(app, "progress", a->progress, "show progress on stderr even when it is not a terminal");
  return [&app, a] {
    requirePositional(app, "DEM", "expected exactly one DEM file");
    return runRender(*a);
  };
}

}  // namespace

Command renderCommand() {
  return {"render", "draw the terrain (hillshade) and its valid loiter centres (paper Fig. 7) as PNG",
          "stp render DEM --out FILE.png [--max-pixels N] [--hillshade-only]", &declareRender};
}

}  // namespace stp::cli
