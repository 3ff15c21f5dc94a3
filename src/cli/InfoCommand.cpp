#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "Commands.hpp"
#include "Planning.hpp"
#include "io/Json.hpp"
#include "stp/io/GeoTiff.hpp"

namespace stp::cli {
namespace {

struct InfoArgs {
  std::string dem;
  DemReadRequest read;
  bool json = false;
};

int runInfo(const InfoArgs& args) {
  const std::string& path = args.dem;
  const DemTerrain terrain = args.read.read(path, args.read.options());
  const ElevationGrid& dem = *terrain.upper;
  const GridGeometry& g = dem.geometry();
  const Bounds b = g.bounds();
  const ElevationStats& s = dem.stats();
  const CrsDescription crs = describeCrs(g.crsWkt());

  if (args.json) {
    util::Json json{{"file", path},
                    {"cols", g.cols()},
                    {"rows", g.rows()},
                    {"cell_size_m", g.cellSize()},
                    {"crs", crs.name},
                    {"crs_authority", crs.authority},
                    {"extent", {{"min_x", b.minX}, {"min_y", b.minY}, {"max_x", b.maxX}, {"max_y", b.maxY}}},
                    {"valid_cells", s.validCells},
                    {"nodata_cells", s.nodataCells},
                    {"nodata_share", s.nodataShare()}};
    if (s.validCells > 0) {
      json["min_height_m"] = s.minHeight;
      json["max_height_m"] = s.maxHeight;
    }
    if (terrain.reprojection) {
      const ElevationStats& lower = terrain.lower->stats();
      json["reprojection"] = {{"target_crs", terrain.reprojection->targetCrs},
                              {"resolution_m", terrain.reprojection->resolution},
                              {"heights", "upper: the max of the source samples about each cell"}};
      if (lower.validCells > 0) {
        json["reprojection"]["lower_min_height_m"] = lower.minHeight;
        json["reprojection"]["lower_max_height_m"] = lower.maxHeight;
      }
    }
    std::cout << util::jsonText(json);
    return kExitOk;
  }

  std::ostringstream out;
  out << std::fixed;
  out << "file:        " << path << "\n";
  if (terrain.reprojection) {
    out << "reprojected: to " << reprojectionText(*terrain.reprojection, g)
        << "; the figures below are of the upper terrain (the max)\n";
  }
  out << "size:        " << g.cols() << " x " << g.rows() << " cells (" << g.cellCount() << ")\n";
  out << "cell size:   " << std::setprecision(3) << g.cellSize() << " m\n";
  out << "CRS:         " << crs.name << (crs.authority.empty() ? "" : " (" + crs.authority + ")") << "\n";
  out << std::setprecision(2);
  out << "extent:      x " << b.minX << " .. " << b.maxX << ", y " << b.minY << " .. " << b.maxY << " m ("
      << b.width() / 1000.0 << " x " << b.height() / 1000.0 << " km)\n";
  if (s.validCells > 0) {
    out << "height:      " << s.minHeight << " .. " << s.maxHeight << " m\n";
    const ElevationStats& lower = terrain.lower->stats();
    if (terrain.reprojection && lower.validCells > 0)
      out << "lower:       " << lower.minHeight << " .. " << lower.maxHeight << " m (the min)\n";
  } else {
    out << "height:      no valid cells\n";
  }
  out << std::setprecision(3) << "nodata:      " << s.nodataCells << " cells (" << 100.0 * s.nodataShare()
      << " %)\n";
  std::cout << out.str();
  return kExitOk;
}

std::function<int()> declareInfo(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  addPositional(app, "DEM", args->dem, "elevation raster (GeoTIFF or any GDAL raster)");
  declareDemReadOptions(app, args->read);
  addFlag(app, "json", args->json, "print a machine-readable JSON summary");
  return [&app, args] {
    requirePositional(app, "DEM", "expected exactly one DEM file");
    return runInfo(*args);
  };
}

}  // namespace

Command infoCommand() {
  return {"info", "summarise an elevation raster: size, cell size, CRS, extent, heights, nodata",
          "stp info DEM [--window XMIN,YMIN,XMAX,YMAX] [--allow-vrt] [--reproject auto|CRS --resolution M] "
          "[--json]",
          &declareInfo};
}

}  // namespace stp::cli
