#include <memory>
#include <optional>

#include "Bindings.hpp"
#include "stp/surfaces/SafetyMap.hpp"
#include "stp/surfaces/SurfaceParameters.hpp"

namespace stp::python {
void bindSurfaces(py::module_& m) {
  py::enum_<MapEdge>(m, "MapEdge", "what off-map and nodata ground means for the layers")
      .value("FORBID", MapEdge::kForbid, "unknown is unsafe (default)")
      .value("IGNORE", MapEdge::kIgnore, "the paper's: only known in-map samples count");
  py::enum_<TerrainModel>(m, "TerrainModel", "which terrain the clearances are measured against")
      .value("SAMPLES", TerrainModel::kSamples, "the cell-centre samples (the paper's)")
      .value("BILINEAR", TerrainModel::kBilinear, "the interpolated ground between samples (default)");
  py::enum_<LoiterTest>(m, "LoiterTest", "which cells a loiter circle is checked against")
      .value("DISK", LoiterTest::kDisk, "every cell centre within R (the paper's)")
      .value("RING", LoiterTest::kRing, "the cells the circle passes over and their neighbours (default)");

  const SurfaceParameters defaults;
  py::class_<SurfaceParameters>(m, "SurfaceParameters",
                                "parameters of the terrain safety layers (lengths in m)")
      .def(py::init([](double minClearance, double maxClearance, double loiterRadius, MapEdge mapEdge,
                       TerrainModel terrain, LoiterTest loiterTest, int threads) {
             SurfaceParameters p;
             p.minClearance = minClearance;
             p.maxClearance = maxClearance;
             p.loiterRadius = loiterRadius;
             p.mapEdge = mapEdge;
             p.terrain = terrain;
             p.loiterTest = loiterTest;
             p.threads = threads;
             return p;
           }),
           py::kw_only(), py::arg("min_clearance") = defaults.minClearance,
           py::arg("max_clearance") = defaults.maxClearance, py::arg("loiter_radius") = defaults.loiterRadius,
           py::arg("map_edge") = defaults.mapEdge, py::arg("terrain") = defaults.terrain,
           py::arg("loiter_test") = defaults.loiterTest, py::arg("threads") = defaults.threads)
      .def_readwrite("min_clearance", &SurfaceParameters::minClearance, "d_min [m] > 0")
      .def_readwrite("max_clearance", &SurfaceParameters::maxClearance, "d_max [m] > d_min")
      .def_readwrite("loiter_radius", &SurfaceParameters::loiterRadius, "R [m] > 0")
      .def_readwrite("map_edge", &SurfaceParameters::mapEdge)
      .def_readwrite("terrain", &SurfaceParameters::terrain)
      .def_readwrite("loiter_test", &SurfaceParameters::loiterTest)
      .def_readwrite("threads", &SurfaceParameters::threads, "worker threads for the layers, in [1, 256]")
      .def("validate", &SurfaceParameters::validate, "raises InvalidArgumentError out of the domain");

  py::class_<SafetyMap, std::shared_ptr<SafetyMap>>(
      m, "SafetyMap",
      "The terrain safety layers of one DEM: D- / D+ (minimum / maximum clearance surfaces), the loiter\n"
      "floor H- and ceiling H+ for the loiter radius, the valid loiter mask (H+ > H-) and the loiter\n"
      "altitude (H+ + H-) / 2. Heights [m] in the DEM's datum, on the DEM's grid; NaN = unknown. Immutable;\n"
      "building it releases the GIL.")
      .def(py::init([](const ElevationGrid& dem, SurfaceParameters parameters) {
             py::gil_scoped_release release;
             return std::make_shared<SafetyMap>(dem, parameters);
           }),
           py::arg("dem"), py::arg("parameters") = SurfaceParameters{})
      .def(py::init([](const TerrainEnvelope& terrain, SurfaceParameters parameters) {
             py::gil_scoped_release release;
             return std::make_shared<SafetyMap>(terrain, parameters);
           }),
           py::arg("terrain"), py::arg("parameters") = SurfaceParameters{},
           "The layers of a terrain known between two bounds (read_reprojected_elevation): D- and H- from\n"
           "terrain.upper, D+ and H+ from terrain.lower, so that the band never reaches below the floor or\n"
           "above the ceiling of any ground between them.")
      .def_property_readonly("parameters", &SafetyMap::parameters)
      .def_property_readonly("geometry", &SafetyMap::geometry, py::return_value_policy::reference_internal)
      .def_property_readonly(
          "min_surface_layer",
          [](py::object self) { return readOnlyView(self.cast<const SafetyMap&>().minSurfaceLayer(), self); },
          "D- [m], read-only float32 (rows, cols), NaN where unknown")
      .def_property_readonly(
          "max_surface_layer",
          [](py::object self) { return readOnlyView(self.cast<const SafetyMap&>().maxSurfaceLayer(), self); },
          "D+ [m], read-only float32 (rows, cols)")
      .def_property_readonly(
          "loiter_floor_layer",
          [](py::object self) {
            return readOnlyView(self.cast<const SafetyMap&>().loiterFloorLayer(), self);
          },
          "H- [m]: the lowest altitude of a safe loiter circle about each cell centre")
      .def_property_readonly(
          "loiter_ceiling_layer",
          [](py::object self) {
            return readOnlyView(self.cast<const SafetyMap&>().loiterCeilingLayer(), self);
          },
          "H+ [m]: the highest altitude of a safe loiter circle about each cell centre")
      .def_property_readonly(
          "loiter_altitude_layer",
          [](py::object self) {
            return readOnlyView(self.cast<const SafetyMap&>().loiterAltitudeLayer(), self);
          },
          "(H+ + H-) / 2 [m] at valid loiter centres, NaN elsewhere")
      .def_property_readonly(
          "valid_loiter_mask",
          [](py::object self) { return readOnlyView(self.cast<const SafetyMap&>().validLoiterMask(), self); },
          "uint8 (rows, cols): 1 at valid loiter centres, else 0")
      .def_property_readonly("valid_loiter_count", &SafetyMap::validLoiterCount)
      .def_property_readonly("valid_loiter_share", &SafetyMap::validLoiterShare, "in [0, 1]")
      .def("is_valid_loiter_centre", &SafetyMap::isValidLoiterCentre, py::arg("x"), py::arg("y"),
           "whether a loiter circle about the centre of the cell containing (x, y) [m] is safe")
      .def(
          "valid_loiter_cell_at",
          [](const SafetyMap& map, double x, double y) { return colRow(map.validLoiterCellAt(x, y)); },
          py::arg("x"), py::arg("y"),
          "(col, row) of the cell containing (x, y) if it is a valid centre, else None")
      .def("loiter_altitude", &SafetyMap::loiterAltitude, py::arg("x"), py::arg("y"),
           "loiter altitude [m] about the cell containing (x, y); raises OffMapError or InvalidArgumentError")
      .def(
          "nearest_valid_loiter_cell",
          [](const SafetyMap& map, double x, double y) { return colRow(map.nearestValidLoiterCell(x, y)); },
          py::arg("x"), py::arg("y"), "(col, row) of the valid centre nearest to (x, y) [m], None if none")
      .def("min_surface", &SafetyMap::minSurface, py::arg("x"), py::arg("y"),
           "bilinear D- at (x, y) [m]; raises OffMapError or NodataError")
      .def("max_surface", &SafetyMap::maxSurface, py::arg("x"), py::arg("y"),
           "bilinear D+ at (x, y) [m]; raises OffMapError or NodataError")
      .def(
          "min_surface_at",
          [](const SafetyMap& map, const py::array_t<double, py::array::c_style | py::array::forcecast>& x,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& y) {
            return sampleAt(x, y, [&map](double qx, double qy) { return map.tryMinSurface(qx, qy); });
          },
          py::arg("x"), py::arg("y"),
          "D- [m] at every (x[i], y[i]) [m] of two arrays, NaN where unknown or off the map")
      .def(
          "max_surface_at",
          [](const SafetyMap& map, const py::array_t<double, py::array::c_style | py::array::forcecast>& x,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& y) {
            return sampleAt(x, y, [&map](double qx, double qy) { return map.tryMaxSurface(qx, qy); });
          },
          py::arg("x"), py::arg("y"),
          "D+ [m] at every (x[i], y[i]) [m] of two arrays, NaN where unknown or off the map")
      .def(
          "shrunk_by",
          [](const SafetyMap& map, double margin) {
            py::gil_scoped_release release;
            return std::make_shared<SafetyMap>(map.shrunkBy(margin));
          },
          py::arg("margin"),
          "the map with its band shrunk by margin [m] >= 0 (D- + M, D+ - M, H- + M, H+ - M, rounded towards\n"
          "the inside), the mask and loiter altitudes following; raises InvalidArgumentError for a bad "
          "margin")
      .def("try_min_surface", &SafetyMap::tryMinSurface, py::arg("x"), py::arg("y"), "D- [m] or None")
      .def("try_max_surface", &SafetyMap::tryMaxSurface, py::arg("x"), py::arg("y"), "D+ [m] or None");
}

}  // namespace stp::python
