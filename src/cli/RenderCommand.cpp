#include <iomanip>
#include <iostream>
#include <memory>

#include "../io/PngWriter.hpp"
#include "../render/MissionPictures.hpp"
#include "Commands.hpp"
#include "ProgressBar.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp::cli {
namespace {

int runRender(const ParsedArgs& args) {
  if (args.positional().size() != 1) throw UsageError("expected exactly one DEM file");
  const auto out = args.text("out");
  if (!out) throw UsageError("--out FILE.png is required");
  const ElevationGrid dem = readElevationGrid(args.positional().front());
  const auto maxPixels = static_cast<int>(args.integer("max-pixels", 1400, 64, 8000));
  render::MapContent content;
  content.dem = &dem;
  std::unique_ptr<SafetyMap> map;
  if (!args.has("hillshade-only")) {
    SurfaceParameters surfaces;
    surfaces.minClearance = args.number("min-clearance", surfaces.minClearance);
    surfaces.maxClearance = args.number("max-clearance", surfaces.maxClearance);
    surfaces.loiterRadius = args.number("loiter-radius", surfaces.loiterRadius);
    ProgressBar bar("terrain surfaces", 0.0, ProgressBar::wanted(args.has("progress")));
    map = std::make_unique<SafetyMap>(dem, surfaces);
    content.map = map.get();
  }
  const render::Image image = render::renderMissionMap(content, maxPixels);
  io::writePng(image, *out);
  std::cout << "wrote " << *out << " (" << image.width() << " x " << image.height() << " px)";
  if (map)
    std::cout << std::fixed << std::setprecision(1) << "; valid loiter centres "
              << 100.0 * map->validLoiterShare() << " %";
  std::cout << "\n";
  return kExitOk;
}

}  // namespace

Command renderCommand() {
  return {
      "render",
      "draw the terrain (hillshade) and its valid loiter centres (paper Fig. 7) as PNG",
      "stp render DEM --out FILE.png [--max-pixels N] [--hillshade-only]",
      {{"out", "FILE", "PNG to write (required)"},
       {"max-pixels", "N",
        "longer side of the picture in pixels, at most (default 1400; a small DEM is enlarged towards 600 "
        "on the shorter side)"},
       {"hillshade-only", "", "draw the hillshade only (no terrain surfaces computed)"},
       {"min-clearance", "M", "minimum distance to terrain (default 50)"},
       {"max-clearance", "M", "maximum distance to terrain (default 120)"},
       {"loiter-radius", "M", "loiter circle radius (default 66.67)"},
       {"progress", "", "show progress on stderr even when it is not a terminal"}},
      &runRender};
}

}  // namespace stp::cli
