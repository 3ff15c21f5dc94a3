#include "Bindings.hpp"
#include "stp/version.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "safe_terrain_planner's compiled core: the C++ library's classes and functions. Import the package\n"
      "safe_terrain_planner rather than this module. Frame: x east, y north, z up [m] in the DEM's CRS and\n"
      "vertical datum; headings [rad] from +x (east) counter-clockwise.";
  stp::python::bindErrors(m);
  stp::python::bindGrid(m);
  stp::python::bindSurfaces(m);
  stp::python::bindDubins(m);
  // Tracking and Sim before Planner and Io: their options hold the simulator's types (WindEnvelope),
  // and a signature names a type correctly only once it is bound.
  stp::python::bindTracking(m);
  stp::python::bindSim(m);
  stp::python::bindPlanner(m);
  stp::python::bindIo(m);
  m.attr("__version__") = STP_VERSION_STRING;
}
