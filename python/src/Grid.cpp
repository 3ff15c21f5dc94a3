#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "Bindings.hpp"
#include "stp/grid/ElevationGrid.hpp"
#include "stp/grid/GridGeometry.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/grid/TerrainEnvelope.hpp"
#include "stp/io/GeoTiff.hpp"

namespace stp::python {
namespace {

// Copies a 2-D array of heights (rows x cols, row 0 north) into a float32 layer of `geometry`.
FloatGrid layerFrom(const py::array_t<float, py::array::c_style | py::array::forcecast>& heights,
                    const GridGeometry& geometry) {
  if (heights.ndim() != 2 || heights.shape(0) != geometry.rows() || heights.shape(1) != geometry.cols()) {
    std::ostringstream message;
    message << "heights of shape (";
    for (py::ssize_t i = 0; i < heights.ndim(); ++i) message << (i > 0 ? ", " : "") << heights.shape(i);
    message << ") do not match the grid's (rows, cols) = (" << geometry.rows() << ", " << geometry.cols()
            << ")";
    throw InvalidArgumentError(message.str());
  }
  std::vector<float> values(heights.data(), heights.data() + heights.size());
  return FloatGrid(geometry, std::move(values));
}

Bounds boundsOf(const std::tuple<double, double, double, double>& box) {
  return {std::get<0>(box), std::get<1>(box), std::get<2>(box), std::get<3>(box)};
}

/// The read options both readers take from Python: caps, VRT, window and all-unknown reads.
RasterReadOptions readOptions(std::size_t maxCells, std::size_t maxRasterCells, bool allowVrt,
                              const std::optional<std::tuple<double, double, double, double>>& window,
                              bool acceptAllUnknown) {
  RasterReadOptions options;
  options.maxCells = maxCells;
  options.maxRasterCells = maxRasterCells;
  options.allowVrt = allowVrt;
  if (window) options.window = boundsOf(*window);
  options.acceptAllUnknown = acceptAllUnknown;
  return options;
}

}  // namespace

void bindGrid(py::module_& m) {
  py::class_<GridGeometry>(
      m, "GridGeometry",
      "Georeference of a north-up grid of square cells. (origin_x, origin_y) [m] is the\n"
      "north-west corner; column c grows east, row r south; a cell's value is a sample\n"
      "at its centre; storage is row-major, row 0 north. crs_wkt is the CRS as WKT.")
      .def(py::init<double, double, double, std::ptrdiff_t, std::ptrdiff_t, std::string>(),
           py::arg("origin_x"), py::arg("origin_y"), py::arg("cell_size"), py::arg("cols"), py::arg("rows"),
           py::arg("crs_wkt") = std::string())
      .def_property_readonly("origin_x", &GridGeometry::originX, "west edge of column 0 [m]")
      .def_property_readonly("origin_y", &GridGeometry::originY, "north edge of row 0 [m]")
      .def_property_readonly("cell_size", &GridGeometry::cellSize, "edge length of a cell [m]")
      .def_property_readonly("cols", &GridGeometry::cols)
      .def_property_readonly("rows", &GridGeometry::rows)
      .def_property_readonly(
          "shape", [](const GridGeometry& g) { return std::make_tuple(g.rows(), g.cols()); },
          "(rows, cols): the shape of every layer's array")
      .def_property_readonly("crs_wkt", &GridGeometry::crsWkt)
      .def_property_readonly(
          "bounds",
          [](const GridGeometry& g) {
            const Bounds b = g.bounds();
            return std::make_tuple(b.minX, b.minY, b.maxX, b.maxY);
          },
          "outer edges (min_x, min_y, max_x, max_y) [m]")
      .def_property_readonly("centre_x", &GridGeometry::centreX, "[m]")
      .def_property_readonly("centre_y", &GridGeometry::centreY, "[m]")
      .def(
          "cell_centre",
          [](const GridGeometry& g, std::ptrdiff_t col, std::ptrdiff_t row) {
            return std::make_tuple(g.cellCentreX(col), g.cellCentreY(row));
          },
          py::arg("col"), py::arg("row"), "(x, y) [m] of the centre of cell (col, row), on the grid or not")
      .def(
          "cell_at", [](const GridGeometry& g, double x, double y) { return colRow(g.cellAt(x, y)); },
          py::arg("x"), py::arg("y"), "(col, row) of the cell containing (x, y) [m], or None off the grid")
      .def(
          "contains", [](const GridGeometry& g, double x, double y) { return g.contains(x, y); },
          py::arg("x"), py::arg("y"), "whether (x, y) [m] lies within the outer edges")
      .def(py::self == py::self)
      .def("__repr__", [](const GridGeometry& g) {
        std::ostringstream text;
        text.precision(17);
        text << "GridGeometry(origin_x=" << g.originX() << ", origin_y=" << g.originY()
             << ", cell_size=" << g.cellSize() << ", cols=" << g.cols() << ", rows=" << g.rows() << ")";
        return text.str();
      });

  py::class_<ElevationStats>(m, "ElevationStats", "Height range [m] and data coverage of an elevation layer.")
      .def_readonly("min_height", &ElevationStats::minHeight)
      .def_readonly("max_height", &ElevationStats::maxHeight)
      .def_readonly("valid_cells", &ElevationStats::validCells)
      .def_readonly("nodata_cells", &ElevationStats::nodataCells)
      .def_property_readonly("nodata_share", &ElevationStats::nodataShare);

  py::class_<ElevationGrid, std::shared_ptr<ElevationGrid>>(
      m, "ElevationGrid",
      "Terrain heights [m, the DEM's vertical datum] on a north-up grid; unknown cells are NaN. Immutable.")
      .def(py::init([](const py::array_t<float, py::array::c_style | py::array::forcecast>& heights,
                       const GridGeometry& geometry) {
             return std::make_shared<ElevationGrid>(layerFrom(heights, geometry));
           }),
           py::arg("heights"), py::arg("geometry"),
           "A grid from an array of heights [m] of shape (rows, cols), row 0 north (copied as float32).")
      .def_property_readonly("geometry", &ElevationGrid::geometry,
                             py::return_value_policy::reference_internal)
      .def_property_readonly(
          "heights",
          [](py::object self) { return readOnlyView(self.cast<const ElevationGrid&>().heights(), self); },
          "the heights [m] as a read-only float32 array (rows, cols) without a copy; NaN = unknown")
      .def_property_readonly("stats", &ElevationGrid::stats)
      .def(
          "has_data",
          [](const ElevationGrid& g, std::ptrdiff_t col, std::ptrdiff_t row) {
            return g.hasData(CellIndex{col, row});
          },
          py::arg("col"), py::arg("row"), "raises OffMapError off the grid")
      .def(
          "height_at",
          [](const ElevationGrid& g, std::ptrdiff_t col, std::ptrdiff_t row) {
            return g.heightAt(CellIndex{col, row});
          },
          py::arg("col"), py::arg("row"), "height of a cell [m]; raises OffMapError or NodataError")
      .def(
          "height", &ElevationGrid::height, py::arg("x"), py::arg("y"),
          "bilinear height at (x, y) [m]; raises OffMapError off the grid, NodataError next to unknown cells")
      .def(
          "height_at_points",
          [](const ElevationGrid& g, const py::array_t<double, py::array::c_style | py::array::forcecast>& x,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& y) {
            return sampleAt(x, y, [&g](double qx, double qy) { return g.tryHeight(qx, qy); });
          },
          py::arg("x"), py::arg("y"),
          "bilinear heights [m] at every (x[i], y[i]) [m] of two arrays, NaN off the grid or next to unknown "
          "cells")
      .def("try_height", &ElevationGrid::tryHeight, py::arg("x"), py::arg("y"),
           "bilinear height at (x, y) [m], or None off the grid or next to unknown cells");

  py::class_<RasterDescription>(m, "RasterDescription",
                                "a raster as read_elevation_grid would read it, without its pixels")
      .def_readonly("geometry", &RasterDescription::geometry, "the whole raster, north-up")
      .def_readonly("driver", &RasterDescription::driver, "'GTiff' or 'VRT'")
      .def_readonly("files", &RasterDescription::files,
                    "the files it reads: the file itself and, for a VRT, every VRT and raster it references")
      .def_readonly("source_cell_count", &RasterDescription::sourceCellCount,
                    "cells of the file itself, which a whole read reads (for a reprojection, the source's)");

  m.def(
      "read_elevation_grid",
      [](const std::string& path, bool allowMissingCrs, std::size_t maxCells, std::size_t maxRasterCells,
         double minPlausibleHeight, double maxPlausibleHeight, std::vector<std::string> allowedDrivers,
         bool allowVrt, std::optional<std::tuple<double, double, double, double>> window,
         bool acceptAllUnknown) {
        RasterReadOptions options = readOptions(maxCells, maxRasterCells, allowVrt, window, acceptAllUnknown);
        options.allowMissingCrs = allowMissingCrs;
        options.minPlausibleHeight = minPlausibleHeight;
        options.maxPlausibleHeight = maxPlausibleHeight;
        options.allowedDrivers = std::move(allowedDrivers);
        return std::make_shared<ElevationGrid>(readElevationGrid(path, options));
      },
      py::arg("path"), py::kw_only(), py::arg("allow_missing_crs") = RasterReadOptions{}.allowMissingCrs,
      py::arg("max_cells") = RasterReadOptions{}.maxCells,
      py::arg("max_raster_cells") = RasterReadOptions{}.maxRasterCells,
      py::arg("min_plausible_height") = RasterReadOptions{}.minPlausibleHeight,
      py::arg("max_plausible_height") = RasterReadOptions{}.maxPlausibleHeight,
      py::arg("allowed_drivers") = RasterReadOptions{}.allowedDrivers,
      py::arg("allow_vrt") = RasterReadOptions{}.allowVrt, py::arg("window") = py::none(),
      py::arg("accept_all_unknown") = RasterReadOptions{}.acceptAllUnknown,
      py::call_guard<py::gil_scoped_release>(),
      "Reads a one-band elevation GeoTIFF [m] in a projected or local metric CRS (stp::readElevationGrid).\n"
      "window=(min_x, min_y, max_x, max_y) [m, the raster's CRS] reads only the cells it touches (the\n"
      "same cells and values as a whole read); allow_vrt=True also opens a VRT mosaic of local tiles\n"
      "(its sources are checked first); accept_all_unknown=True returns a read without any known\n"
      "height as unknown cells instead of raising NodataError. max_cells caps the cells read (the\n"
      "window's), max_raster_cells the raster's declared size.\n"
      "Raises IoError, UnsupportedFormatError, GeoreferenceError, ResourceLimitError, NodataError,\n"
      "InvalidArgumentError (a degenerate window) or OffMapError (a window off the raster).");

  py::class_<TerrainEnvelope>(
      m, "TerrainEnvelope",
      "Two terrains on one grid that enclose the ground: the bilinear terrain through\n"
      "`upper` lies at or above it everywhere, the one through `lower` at or below it\n"
      "(what a conservative reprojection gives; SafetyMap(terrain) uses both).")
      .def(py::init([](const ElevationGrid& upper, const ElevationGrid& lower) {
             return TerrainEnvelope(upper, lower);
           }),
           py::arg("upper"), py::arg("lower"),
           "Raises InvalidArgumentError when the two grids differ in origin, cell size, size or CRS")
      .def_readonly("upper", &TerrainEnvelope::upper,
                    "heights [m] at or above the ground about each cell centre")
      .def_readonly("lower", &TerrainEnvelope::lower, "heights [m] at or below it, on the same grid")
      .def_property_readonly("geometry", &TerrainEnvelope::geometry,
                             py::return_value_policy::reference_internal);

  m.def(
      "read_reprojected_elevation",
      [](const std::string& path, const std::string& targetCrs, double resolution, std::size_t maxCells,
         std::size_t maxRasterCells, bool allowVrt,
         std::optional<std::tuple<double, double, double, double>> window, bool acceptAllUnknown) {
        return readReprojectedElevation(
            path, ReprojectOptions{targetCrs, resolution},
            readOptions(maxCells, maxRasterCells, allowVrt, window, acceptAllUnknown));
      },
      py::arg("path"), py::kw_only(), py::arg("target_crs") = ReprojectOptions{}.targetCrs,
      py::arg("resolution"), py::arg("max_cells") = RasterReadOptions{}.maxCells,
      py::arg("max_raster_cells") = RasterReadOptions{}.maxRasterCells,
      py::arg("allow_vrt") = RasterReadOptions{}.allowVrt, py::arg("window") = py::none(),
      py::arg("accept_all_unknown") = RasterReadOptions{}.acceptAllUnknown,
      py::call_guard<py::gil_scoped_release>(),
      "Reads a DEM in any CRS (a geographic one such as SRTM or Copernicus GLO-30 included) onto a grid of\n"
      "square cells of `resolution` m in target_crs ('auto': the UTM zone of the raster's centre, or any\n"
      "metric CRS), conservatively (stp::readReprojectedElevation): `upper` holds the max, `lower` the min\n"
      "of the source samples of every source patch the square of two cells about a centre meets. A window\n"
      "is in the target CRS. Raises as read_elevation_grid does, InvalidArgumentError for a resolution\n"
      "that is not > 0 and GeoreferenceError for a target CRS that is unknown or not metric.");

  m.def("utm_zone_crs", &utmZoneCrs, py::arg("longitude"), py::arg("latitude"),
        "The UTM zone CRS ('EPSG:326zz' north, 'EPSG:327zz' south) of a WGS 84 point [deg]: what\n"
        "target_crs='auto' picks for a raster's centre. Raises InvalidArgumentError off the globe.");

  m.def(
      "describe_elevation_raster",
      [](const std::string& path, bool allowMissingCrs, std::size_t maxRasterCells,
         std::vector<std::string> allowedDrivers, bool allowVrt) {
        RasterReadOptions options;
        options.allowMissingCrs = allowMissingCrs;
        options.maxRasterCells = maxRasterCells;
        options.allowedDrivers = std::move(allowedDrivers);
        options.allowVrt = allowVrt;
        return describeElevationRaster(path, options);
      },
      py::arg("path"), py::kw_only(), py::arg("allow_missing_crs") = RasterReadOptions{}.allowMissingCrs,
      py::arg("max_raster_cells") = RasterReadOptions{}.maxRasterCells,
      py::arg("allowed_drivers") = RasterReadOptions{}.allowedDrivers,
      py::arg("allow_vrt") = RasterReadOptions{}.allowVrt, py::call_guard<py::gil_scoped_release>(),
      "Opens `path` under read_elevation_grid's rules and describes it without reading a pixel\n"
      "(stp::describeElevationRaster): the size and georeference of a mosaic too large to read whole.\n"
      "Raises as read_elevation_grid does.");

  m.def(
      "raster_window",
      [](const GridGeometry& raster, const std::tuple<double, double, double, double>& box) {
        return rasterWindow(raster, boundsOf(box));
      },
      py::arg("raster"), py::arg("box"),
      "The cells of `raster` that box=(min_x, min_y, max_x, max_y) [m] touches, snapped outward to whole\n"
      "cells and clipped (stp::rasterWindow): the grid read_elevation_grid(window=box) returns.\n"
      "Raises InvalidArgumentError for a degenerate box, OffMapError when it misses the raster.");

  // Synthetic terrains: h(dx, dy) [m] of the offset (dx east, dy north) [m] from the grid centre.
  py::class_<FlatTerrain>(m, "FlatTerrain", "h = height [m]")
      .def(py::init([](double height) { return FlatTerrain{height}; }),
           py::arg("height") = FlatTerrain{}.height)
      .def_readwrite("height", &FlatTerrain::height);
  py::class_<InclinedPlane>(
      m, "InclinedPlane",
      "h = height_at_centre + tan(slope) * offset along uphill_heading [m; rad from east, ccw]")
      .def(py::init([](double h, double slope, double heading) {
             return InclinedPlane{h, slope, heading};
           }),
           py::arg("height_at_centre") = InclinedPlane{}.heightAtCentre,
           py::arg("slope") = InclinedPlane{}.slope,
           py::arg("uphill_heading") = InclinedPlane{}.uphillHeading)
      .def_readwrite("height_at_centre", &InclinedPlane::heightAtCentre)
      .def_readwrite("slope", &InclinedPlane::slope)
      .def_readwrite("uphill_heading", &InclinedPlane::uphillHeading);
  py::class_<Cone>(m, "Cone", "h = max(base_height, peak_height - tan(slope) r) [m; rad]")
      .def(py::init([](double base, double peak, double slope) {
             return Cone{base, peak, slope};
           }),
           py::arg("base_height") = Cone{}.baseHeight, py::arg("peak_height") = Cone{}.peakHeight,
           py::arg("slope") = Cone{}.slope)
      .def_readwrite("base_height", &Cone::baseHeight)
      .def_readwrite("peak_height", &Cone::peakHeight)
      .def_readwrite("slope", &Cone::slope);
  py::class_<VValley>(m, "VValley", "h = floor_height + tan(side_slope) * distance to the axis [m; rad]")
      .def(py::init([](double floor, double slope, double heading) {
             return VValley{floor, slope, heading};
           }),
           py::arg("floor_height") = VValley{}.floorHeight, py::arg("side_slope") = VValley{}.sideSlope,
           py::arg("axis_heading") = VValley{}.axisHeading)
      .def_readwrite("floor_height", &VValley::floorHeight)
      .def_readwrite("side_slope", &VValley::sideSlope)
      .def_readwrite("axis_heading", &VValley::axisHeading);
  py::class_<VerticalStep>(m, "VerticalStep",
                           "low_height west of dx = step_offset, high_height from it east [m]")
      .def(py::init([](double low, double high, double offset) {
             return VerticalStep{low, high, offset};
           }),
           py::arg("low_height") = VerticalStep{}.lowHeight,
           py::arg("high_height") = VerticalStep{}.highHeight,
           py::arg("step_offset") = VerticalStep{}.stepOffset)
      .def_readwrite("low_height", &VerticalStep::lowHeight)
      .def_readwrite("high_height", &VerticalStep::highHeight)
      .def_readwrite("step_offset", &VerticalStep::stepOffset);
  py::class_<AlpineTerrain>(m, "AlpineTerrain",
                            "a seeded procedural alpine landscape (valley floor, relief [m])")
      .def(py::init([](std::uint64_t seed, double floor, double relief) {
             return AlpineTerrain{seed, floor, relief};
           }),
           py::arg("seed") = AlpineTerrain{}.seed,
           py::arg("valley_floor_height") = AlpineTerrain{}.valleyFloorHeight,
           py::arg("relief") = AlpineTerrain{}.relief)
      .def_readwrite("seed", &AlpineTerrain::seed)
      .def_readwrite("valley_floor_height", &AlpineTerrain::valleyFloorHeight)
      .def_readwrite("relief", &AlpineTerrain::relief);

  m.def("terrain_height", &terrainHeight, py::arg("shape"), py::arg("dx"), py::arg("dy"),
        "height [m] of a shape at offset (dx east, dy north) [m] from the grid centre");
  m.def(
      "make_terrain",
      [](const GridGeometry& geometry, const TerrainShape& shape) {
        return std::make_shared<ElevationGrid>(makeTerrain(geometry, shape));
      },
      py::arg("geometry"), py::arg("shape"), py::call_guard<py::gil_scoped_release>(),
      "samples a shape at every cell centre of `geometry` (float32)");
}

}  // namespace stp::python
