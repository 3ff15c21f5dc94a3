#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "Bindings.hpp"
#include "stp/grid/ElevationGrid.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/GeodeticTransform.hpp"
#include "stp/io/MissionExport.hpp"
#include "stp/io/PathFile.hpp"
#include "stp/io/SafetyLayerFiles.hpp"
#include "stp/path/PathSamples.hpp"
#include "stp/safety/MissionWaypoints.hpp"

namespace stp::python {
namespace {

// GeodeticTransform is not thread-safe; the exports run without the GIL, so each use takes its lock.
struct LockedTransform {
  GeodeticTransform transform;
  std::mutex lock;
};

template <typename Export>
std::string exportWith(LockedTransform& t, Export&& write) {
  py::gil_scoped_release release;
  const std::lock_guard<std::mutex> hold(t.lock);
  return write(t.transform);
}

}  // namespace

void bindIo(py::module_& m) {
  py::class_<PathSample>(
      m, "PathSample",
      "one state of a path at arc length s [m]: x, y, z [m, DEM CRS and datum], heading\n"
      "[rad from east, ccw], curvature [1/m, + left], flight_path_angle [rad], segment index")
      .def_readonly("s", &PathSample::s)
      .def_readonly("x", &PathSample::x)
      .def_readonly("y", &PathSample::y)
      .def_readonly("z", &PathSample::z)
      .def_readonly("heading", &PathSample::heading)
      .def_readonly("curvature", &PathSample::curvature)
      .def_readonly("flight_path_angle", &PathSample::flightPathAngle)
      .def_readonly("segment", &PathSample::segment);

  py::class_<MissionWaypoints>(m, "MissionWaypoints",
                               "waypoints whose straight chords are certified in the band")
      .def_readonly("waypoints", &MissionWaypoints::waypoints)
      .def_readonly("max_deviation", &MissionWaypoints::maxDeviation, "largest path-to-chord distance [m]")
      .def_readonly("min_lower_margin", &MissionWaypoints::minLowerMargin, "certified bound of z - D- [m]")
      .def_readonly("min_upper_margin", &MissionWaypoints::minUpperMargin, "certified bound of D+ - z [m]");
  m.def("band_safe_waypoints", &bandSafeWaypoints, py::arg("path"), py::arg("map"),
        py::arg("tolerance") = 2.0, py::call_guard<py::gil_scoped_release>(),
        "waypoints within `tolerance` m (3D) of the path whose chords are certified inside the band");
  m.def("chord_waypoints", &chordWaypoints, py::arg("path"), py::arg("tolerance"),
        "waypoints within `tolerance` m (3D) of the path's own segments (no band check)");

  py::enum_<HeightReference>(m, "HeightReference", "which heights an export carries")
      .value("DEM", HeightReference::kDem, "the DEM's own heights, unchanged")
      .value("EGM96", HeightReference::kEgm96, "above the EGM96 geoid (EPSG:5773), the autopilots' AMSL")
      .value("ELLIPSOID", HeightReference::kEllipsoid, "above the WGS 84 ellipsoid (EPSG:4979)");
  py::class_<LockedTransform>(
      m, "GeodeticTransform",
      "From the DEM's CRS and vertical datum to WGS 84 longitude, latitude [deg] and a\n"
      "height [m] in the chosen reference; raises GeoreferenceError when PROJ cannot do it\n"
      "properly (ballpark operations are refused).")
      .def(py::init(
               [](const GridGeometry& geometry, HeightReference target, const std::string& demVerticalCrs) {
                 return std::unique_ptr<LockedTransform>(
                     new LockedTransform{GeodeticTransform(geometry, target, demVerticalCrs), {}});
               }),
           py::arg("geometry"), py::arg("target") = HeightReference::kDem,
           py::arg("dem_vertical_crs") = std::string())
      .def(
          "to_wgs84",
          [](LockedTransform& t, double x, double y, double z) {
            const std::lock_guard<std::mutex> hold(t.lock);
            const GeodeticPoint p = t.transform.toWgs84(x, y, z);
            return std::make_tuple(p.longitude, p.latitude, p.height);
          },
          py::arg("x"), py::arg("y"), py::arg("z"), "(longitude [deg], latitude [deg], height [m])")
      .def_property_readonly("target", [](LockedTransform& t) { return t.transform.target(); })
      .def_property_readonly("height_label", [](LockedTransform& t) { return t.transform.heightLabel(); })
      .def_property_readonly("dem_vertical_datum",
                             [](LockedTransform& t) { return t.transform.demVerticalDatum(); })
      .def_property_readonly("dem_crs_name", [](LockedTransform& t) { return t.transform.demCrsName(); });

  const MissionDescription mission;
  py::class_<MissionDescription>(m, "MissionDescription",
                                 "a planned mission as the exports describe it (m, rad; DEM CRS and datum)")
      .def(py::init<>())
      .def_readwrite("path", &MissionDescription::path)
      .def_readwrite("start", &MissionDescription::start)
      .def_readwrite("goal", &MissionDescription::goal, "in the direction the path joins it")
      .def_readwrite("limits", &MissionDescription::limits)
      .def_readwrite("min_clearance", &MissionDescription::minClearance, "[m]")
      .def_readwrite("max_clearance", &MissionDescription::maxClearance, "[m]")
      .def_readwrite("home_height", &MissionDescription::homeHeight,
                     "terrain height below the start centre [m]")
      .def_readwrite("cruise_speed", &MissionDescription::cruiseSpeed, "[m/s]")
      .def_readwrite("source", &MissionDescription::source, "the DEM's file name, for labels")
      .def_readwrite("waypoints", &MissionDescription::waypoints, "list of PathSample")
      .def_readwrite("waypoint_tolerance", &MissionDescription::waypointTolerance, "[m], a label");

  m.def("path_csv", &pathCsv, py::arg("path"), py::arg("step") = 10.0,
        py::call_guard<py::gil_scoped_release>(),
        "CSV s,x,y,z,heading,curvature,flight_path_angle,segment every `step` m (DEM CRS and heights)");
  m.def(
      "path_geojson",
      [](MissionDescription d, LockedTransform& t, double step) {
        return exportWith(t, [&](const GeodeticTransform& g) { return pathGeoJson(d, g, step); });
      },
      py::arg("mission"), py::arg("transform"), py::arg("step") = 10.0, "RFC 7946 GeoJSON (WGS 84)");
  m.def(
      "path_kml",
      [](MissionDescription d, LockedTransform& t, double step) {
        return exportWith(t, [&](const GeodeticTransform& g) { return pathKml(d, g, step); });
      },
      py::arg("mission"), py::arg("transform"), py::arg("step") = 10.0, "KML 2.2, altitudeMode absolute");
  m.def(
      "qgc_plan",
      [](MissionDescription d, LockedTransform& t) {
        return exportWith(t, [&](const GeodeticTransform& g) { return qgcPlan(d, g); });
      },
      py::arg("mission"), py::arg("transform"), "QGroundControl plan (JSON) of the mission's waypoints");
  m.def(
      "mavlink_waypoint_list",
      [](MissionDescription d, LockedTransform& t) {
        return exportWith(t, [&](const GeodeticTransform& g) { return mavlinkWaypointList(d, g); });
      },
      py::arg("mission"), py::arg("transform"), "the mission as a QGC WPL 110 list");
  m.def("write_text_file", &writeTextFile, py::arg("path"), py::arg("text"),
        py::call_guard<py::gil_scoped_release>(), "writes text to a file (replacing it); raises IoError");

  py::class_<PlannedDem>(m, "PlannedDem", "the DEM a path was planned on: its name and grid")
      .def(py::init<>())
      .def_static("of", &PlannedDem::of, py::arg("file"), py::arg("geometry"), py::arg("crs_name"))
      .def_readwrite("file", &PlannedDem::file)
      .def_readwrite("cols", &PlannedDem::cols)
      .def_readwrite("rows", &PlannedDem::rows)
      .def_readwrite("origin_x", &PlannedDem::originX)
      .def_readwrite("origin_y", &PlannedDem::originY)
      .def_readwrite("cell_size", &PlannedDem::cellSize)
      .def_readwrite("crs_name", &PlannedDem::crsName)
      .def("same_grid", &PlannedDem::sameGrid, py::arg("geometry"));
  py::class_<PlannedPathRecord>(m, "PlannedPathRecord", "everything path.json holds")
      .def(py::init<>())
      .def_readwrite("path", &PlannedPathRecord::path)
      .def_readwrite("start", &PlannedPathRecord::start)
      .def_readwrite("goal", &PlannedPathRecord::goal)
      .def_readwrite("limits", &PlannedPathRecord::limits)
      .def_readwrite("band", &PlannedPathRecord::band, "the SurfaceParameters the path was planned in")
      .def_readwrite("dem", &PlannedPathRecord::dem)
      .def_readwrite("tracking_margin", &PlannedPathRecord::trackingMargin,
                     "M [m] >= 0 the path was planned with; band is the unshrunk band")
      .def_readwrite("wind_envelope", &PlannedPathRecord::windEnvelope,
                     "the WindEnvelope the limits were derived from, or None (of the aircraft, the time\n"
                     "constants are not recorded)");
  m.def("path_json", &pathJson, py::arg("record"),
        "the record as path.json text (doubles read back exactly)");
  m.def("parse_path_json", &parsePathJson, py::arg("text"), py::arg("source") = std::string("path.json"),
        "reads path.json text; raises UnsupportedFormatError naming the field");
  m.def("write_path_file", &writePathFile, py::arg("file"), py::arg("record"),
        py::call_guard<py::gil_scoped_release>(), "writes path_json(record) to `file`; raises IoError");
  m.def("read_path_file", &readPathFile, py::arg("file"), py::call_guard<py::gil_scoped_release>(),
        "reads path.json; raises IoError, ResourceLimitError or UnsupportedFormatError");

  py::enum_<GeoTiffCompression>(m, "GeoTiffCompression", "the GeoTIFF codec")
      .value("DEFLATE", GeoTiffCompression::kDeflate, "read by every TIFF reader")
      .value("ZSTD", GeoTiffCompression::kZstd, "cheaper to write; needs a GDAL built with libzstd to read");
  py::enum_<FloatPredictor>(m, "FloatPredictor", "TIFF's predictor for float32 layers (both lossless)")
      .value("FLOATING_POINT", FloatPredictor::kFloatingPoint, "predictor 3: the smallest files")
      .value("HORIZONTAL", FloatPredictor::kHorizontal, "predictor 2: a few per cent larger, cheaper");
  const GeoTiffWriteOptions tiff;
  py::class_<GeoTiffWriteOptions>(m, "GeoTiffWriteOptions", "how a GeoTIFF is compressed (lossless)")
      .def(py::init([](GeoTiffCompression compression, int level, FloatPredictor predictor) {
             return GeoTiffWriteOptions{compression, level, predictor};
           }),
           py::kw_only(), py::arg("compression") = tiff.compression, py::arg("level") = tiff.level,
           py::arg("predictor") = tiff.predictor)
      .def_readwrite("compression", &GeoTiffWriteOptions::compression)
      .def_readwrite("level", &GeoTiffWriteOptions::level, "1 = fastest: DEFLATE 1-12, ZSTD 1-22")
      .def_readwrite("predictor", &GeoTiffWriteOptions::predictor);
  m.def(
      "write_geotiff",
      [](const ElevationGrid& dem, const std::string& path, const GeoTiffWriteOptions& options) {
        writeGeoTiff(dem.heights(), path, options);
      },
      py::arg("dem"), py::arg("path"), py::arg("options") = GeoTiffWriteOptions{},
      py::call_guard<py::gil_scoped_release>(),
      "writes the heights as a float32 GeoTIFF with the grid's georeference and CRS (NaN tagged nodata);\n"
      "read_elevation_grid reads it back bit for bit. Raises InvalidArgumentError or IoError");
  const SafetyLayerWriteOptions layerFiles;
  m.def(
      "write_safety_layers",
      [](const SafetyMap& map, const std::string& folder, int threads, const GeoTiffWriteOptions& file) {
        SafetyLayerWriteOptions options;
        options.threads = threads;
        options.file = file;
        return writeSafetyLayers(map, folder, options);
      },
      py::arg("map"), py::arg("folder"), py::arg("threads") = layerFiles.threads,
      py::arg("file") = layerFiles.file, py::call_guard<py::gil_scoped_release>(),
      "Writes the layers into `folder` as the GeoTIFFs of `stp surfaces` (min_surface.tif, max_surface.tif,\n"
      "loiter_floor.tif, loiter_ceiling.tif, loiter_altitude.tif, valid_loiter.tif; by default ZSTD level "
      "1,\n"
      "horizontal predictor: GeoTiffWriteOptions() for DEFLATE) with `threads` files at once, and returns\n"
      "their paths. The pixels read back bit for bit. Raises InvalidArgumentError or IoError");
  m.def("crs_wkt_from_definition", &crsWktFromDefinition, py::arg("definition"), "WKT of e.g. \"EPSG:2056\"");
}

}  // namespace stp::python
