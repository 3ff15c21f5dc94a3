#include <iomanip>
#include <iostream>
#include <sstream>

#include "../util/JsonWriter.hpp"
#include "Commands.hpp"
#include "stp/io/GeoTiff.hpp"

namespace stp::cli {
namespace {

int runInfo(const ParsedArgs& args) {
  if (args.positional().size() != 1) throw UsageError("expected exactly one DEM file");
  const std::string& path = args.positional().front();
  const ElevationGrid dem = readElevationGrid(path);
  const GridGeometry& g = dem.geometry();
  const Bounds b = g.bounds();
  const ElevationStats& s = dem.stats();
  const CrsDescription crs = describeCrs(g.crsWkt());

  if (args.has("json")) {
    util::JsonWriter json;
    json.beginObject();
    json.key("file").value(path);
    json.key("cols").value(static_cast<long long>(g.cols()));
    json.key("rows").value(static_cast<long long>(g.rows()));
    json.key("cell_size_m").value(g.cellSize());
    json.key("crs").value(crs.name);
    json.key("crs_authority").value(crs.authority);
    json.key("extent").beginObject();
    json.key("min_x").value(b.minX).key("min_y").value(b.minY).key("max_x").value(b.maxX).key("max_y").value(
        b.maxY);
    json.endObject();
    json.key("valid_cells").value(s.validCells);
    json.key("nodata_cells").value(s.nodataCells);
    json.key("nodata_share").value(s.nodataShare());
    if (s.validCells > 0) {
      json.key("min_height_m").value(s.minHeight);
      json.key("max_height_m").value(s.maxHeight);
    }
    json.endObject();
    std::cout << json.str() << "\n";
    return kExitOk;
  }

  std::ostringstream out;
  out << std::fixed;
  out << "file:        " << path << "\n";
  out << "size:        " << g.cols() << " x " << g.rows() << " cells (" << g.cellCount() << ")\n";
  out << "cell size:   " << std::setprecision(3) << g.cellSize() << " m\n";
  out << "CRS:         " << crs.name << (crs.authority.empty() ? "" : " (" + crs.authority + ")") << "\n";
  out << std::setprecision(2);
  out << "extent:      x " << b.minX << " .. " << b.maxX << ", y " << b.minY << " .. " << b.maxY << " m ("
      << b.width() / 1000.0 << " x " << b.height() / 1000.0 << " km)\n";
  if (s.validCells > 0) {
    out << "height:      " << s.minHeight << " .. " << s.maxHeight << " m\n";
  } else {
    out << "height:      no valid cells\n";
  }
  out << std::setprecision(3) << "nodata:      " << s.nodataCells << " cells (" << 100.0 * s.nodataShare()
      << " %)\n";
  std::cout << out.str();
  return kExitOk;
}

}  // namespace

Command infoCommand() {
  return {"info",
          "summarise an elevation raster: size, cell size, CRS, extent, heights, nodata",
          "stp info DEM [--json]",
          {{"json", "", "print a machine-readable JSON summary"}},
          &runInfo};
}

}  // namespace stp::cli
