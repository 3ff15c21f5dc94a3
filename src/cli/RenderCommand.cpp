#include <iostream>

#include "../io/PngWriter.hpp"
#include "../render/MapView.hpp"
#include "Commands.hpp"
#include "stp/io/GeoTiff.hpp"

namespace stp::cli {
namespace {

int runRender(const ParsedArgs& args) {
  if (args.positional().size() != 1) throw UsageError("expected exactly one DEM file");
  const auto out = args.text("out");
  if (!out) throw UsageError("--out FILE.png is required");
  const ElevationGrid dem = readElevationGrid(args.positional().front());
  const auto maxPixels = static_cast<int>(args.integer("max-pixels", 1400, 64, 8000));
  render::MapView view(dem.geometry(), maxPixels);
  view.drawHillshade(dem.heights());
  io::writePng(view.image(), *out);
  std::cout << "wrote " << *out << " (" << view.image().width() << " x " << view.image().height() << " px, "
            << view.metresPerPixel() << " m per pixel)\n";
  return kExitOk;
}

}  // namespace

Command renderCommand() {
  return {"render",
          "draw a hillshade picture of an elevation raster as PNG",
          "stp render DEM --out FILE.png [--max-pixels N]",
          {{"out", "FILE", "PNG to write (required)"},
           {"max-pixels", "N", "longer side of the picture in pixels (default 1400)"}},
          &runRender};
}

}  // namespace stp::cli
