#include <algorithm>
#include <cstddef>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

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

/// Why the heights of a raster are not read: it has more cells than a read may take.
struct UnreadHeights {
  std::size_t cells = 0;    ///< what a whole read would read
  std::size_t readCap = 0;  ///< RasterReadOptions::maxCells
  std::string text() const {
    return "not read: the raster's " + std::to_string(cells) + " cells exceed the read cap of " +
           std::to_string(readCap) + " cells (--window XMIN,YMIN,XMAX,YMAX reads a part)";
  }
};

/// The summary of a raster: its grid, and the heights unless they were not read.
int printSummary(const InfoArgs& args, const GridGeometry& g, const RasterDescription& description,
                 const DemTerrain* terrain, const std::optional<UnreadHeights>& unread) {
  const std::string& path = args.dem;
  const Bounds b = g.bounds();
  const CrsDescription crs = describeCrs(g.crsWkt());
  const std::optional<ReprojectOptions> reprojection =
      terrain ? terrain->reprojection : args.read.reprojection();
  const ElevationStats* s = terrain ? &terrain->upper->stats() : nullptr;
  const ElevationStats* lower = terrain && terrain->reprojection ? &terrain->lower->stats() : nullptr;

  if (args.json) {
    util::Json json{{"file", path},
                    {"driver", description.driver},
                    {"files", description.files.size()},
                    {"cols", g.cols()},
                    {"rows", g.rows()},
                    {"cell_size_m", g.cellSize()},
                    {"crs", crs.name},
                    {"crs_authority", crs.authority},
                    {"extent", {{"min_x", b.minX}, {"min_y", b.minY}, {"max_x", b.maxX}, {"max_y", b.maxY}}}};
    if (s) {
      json["valid_cells"] = s->validCells;
      json["nodata_cells"] = s->nodataCells;
      json["nodata_share"] = s->nodataShare();
      if (s->validCells > 0) {
        json["min_height_m"] = s->minHeight;
        json["max_height_m"] = s->maxHeight;
      }
    }
    if (unread) json["heights_not_read"] = unread->text();
    if (reprojection) {
      json["reprojection"] = {{"target_crs", reprojection->targetCrs},
                              {"resolution_m", reprojection->resolution},
                              {"heights", "upper: the max of the source samples about each cell"}};
      if (lower && lower->validCells > 0) {
        json["reprojection"]["lower_min_height_m"] = lower->minHeight;
        json["reprojection"]["lower_max_height_m"] = lower->maxHeight;
      }
    }
    std::cout << util::jsonText(json);
    return kExitOk;
  }

  std::ostringstream out;
  out << std::fixed;
  out << "file:        " << path << "\n";
  if (description.driver == "VRT") {
    out << "mosaic:      a VRT reading " << description.files.size() - 1 << " more file(s)\n";
  }
  if (reprojection) {
    out << "reprojected: to " << reprojectionText(*reprojection, g)
        << "; the figures below are of the upper terrain (the max)\n";
  }
  out << "size:        " << g.cols() << " x " << g.rows() << " cells (" << g.cellCount() << ")\n";
  out << "cell size:   " << std::setprecision(3) << g.cellSize() << " m\n";
  out << "CRS:         " << crs.name << (crs.authority.empty() ? "" : " (" + crs.authority + ")") << "\n";
  out << std::setprecision(2);
  out << "extent:      x " << b.minX << " .. " << b.maxX << ", y " << b.minY << " .. " << b.maxY << " m ("
      << b.width() / 1000.0 << " x " << b.height() / 1000.0 << " km)\n";
  if (unread) {
    out << "height:      " << unread->text() << "\n";
  } else if (s->validCells > 0) {
    out << "height:      " << s->minHeight << " .. " << s->maxHeight << " m\n";
    if (lower && lower->validCells > 0)
      out << "lower:       " << lower->minHeight << " .. " << lower->maxHeight << " m (the min)\n";
  } else {
    out << "height:      no valid cells\n";
  }
  if (s) {
    out << std::setprecision(3) << "nodata:      " << s->nodataCells << " cells (" << 100.0 * s->nodataShare()
        << " %)\n";
  }
  std::cout << out.str();
  return kExitOk;
}

int runInfo(const InfoArgs& args) {
  const RasterReadOptions options = args.read.options();
  const RasterDescription description = args.read.describe(args.dem, options);
  // A raster too large to read whole is still described: its grid, without its heights.
  const std::size_t cells = std::max(description.geometry.cellCount(), description.sourceCellCount);
  if (!options.window && cells > options.maxCells) {
    return printSummary(args, description.geometry, description, nullptr,
                        UnreadHeights{cells, options.maxCells});
  }
  const DemTerrain terrain = args.read.read(args.dem, options);
  return printSummary(args, terrain.upper->geometry(), description, &terrain, std::nullopt);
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
