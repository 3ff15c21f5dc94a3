#include <optional>

#include "Bindings.hpp"
#include "stp/Heading.hpp"
#include "stp/tracking/PathTracker.hpp"
#include "stp/tracking/TrackingReference.hpp"

namespace stp::python {

void bindTracking(py::module_& m) {
  m.def("normalize_heading", &normalizeHeading, py::arg("angle"), "any finite angle [rad] into [-pi, pi)");
  m.def("yaw_from_heading", &yawFromHeading, py::arg("heading"),
        "heading [rad from east, ccw] to compass yaw [rad from north, clockwise] in [0, 2 pi)");
  m.def("heading_from_yaw", &headingFromYaw, py::arg("yaw"), "compass yaw [rad] to heading [rad]");

  const PathTrackerOptions defaults;
  py::class_<PathTrackerOptions>(m, "PathTrackerOptions", "lengths [m] along the path (3D arc length)")
      .def(py::init([](double airspeed, double blend, double forward, double backward) {
             return PathTrackerOptions{airspeed, blend, forward, backward};
           }),
           py::kw_only(), py::arg("airspeed") = defaults.airspeed,
           py::arg("blend_length") = defaults.blendLength, py::arg("forward_window") = defaults.forwardWindow,
           py::arg("backward_window") = defaults.backwardWindow)
      .def_readwrite("airspeed", &PathTrackerOptions::airspeed, "[m/s]")
      .def_readwrite("blend_length", &PathTrackerOptions::blendLength, "l_bar [m]")
      .def_readwrite("forward_window", &PathTrackerOptions::forwardWindow, "[m]")
      .def_readwrite("backward_window", &PathTrackerOptions::backwardWindow, "[m]");

  py::class_<TrackingReference>(
      m, "TrackingReference",
      "r = [p, v, kappa] (paper Sec. VII-B) in the map frame: position p [m], unit tangent,\n"
      "velocity v = airspeed * tangent [m/s], blended curvature kappa [1/m, + left]")
      .def_readonly("arc_length", &TrackingReference::arcLength, "[m]")
      .def_readonly("segment", &TrackingReference::segment)
      .def_readonly("on_goal_loiter", &TrackingReference::onGoalLoiter)
      .def_readonly("at_path_end", &TrackingReference::atPathEnd)
      .def_readonly("position", &TrackingReference::position)
      .def_readonly("tangent", &TrackingReference::tangent)
      .def_readonly("velocity", &TrackingReference::velocity)
      .def_readonly("heading", &TrackingReference::heading, "[rad]")
      .def_readonly("flight_path_angle", &TrackingReference::flightPathAngle, "[rad]")
      .def_readonly("curvature", &TrackingReference::curvature, "blended, the feed-forward to send [1/m]")
      .def_readonly("segment_curvature", &TrackingReference::segmentCurvature, "unblended [1/m]");
  py::class_<TrackingUpdate>(m, "TrackingUpdate", "the reference and the vehicle's offsets from it [m]")
      .def_readonly("reference", &TrackingUpdate::reference)
      .def_readonly("cross_track_error", &TrackingUpdate::crossTrackError, "+ left of the tangent")
      .def_readonly("along_track_error", &TrackingUpdate::alongTrackError, "+ ahead")
      .def_readonly("altitude_error", &TrackingUpdate::altitudeError, "+ above the path");

  py::class_<PathTracker>(
      m, "PathTracker",
      "The tracking reference for following a FlightPath (and then circling the goal loiter).\n"
      "update() is stateful (the progress); the other queries are not.")
      .def(
          py::init([](FlightPath path, const std::optional<Loiter>& goal, const PathTrackerOptions& options) {
            return goal ? PathTracker(std::move(path), *goal, options)
                        : PathTracker(std::move(path), options);
          }),
          py::arg("path"), py::arg("goal") = py::none(), py::arg("options") = PathTrackerOptions{})
      .def_property_readonly("path", &PathTracker::path)
      .def_property_readonly("options", &PathTracker::options)
      .def_property_readonly("has_goal_loiter", &PathTracker::hasGoalLoiter)
      .def_property_readonly("goal_loiter", &PathTracker::goalLoiter)
      .def_property_readonly("min_turn_radius", &PathTracker::minTurnRadius, "[m] or None")
      .def("closest_arc_length", &PathTracker::closestArcLength, py::arg("x"), py::arg("y"), py::arg("z"),
           py::arg("hint"), "arc length [m] of the reference point for a vehicle at (x, y, z) [m]")
      .def("reference_at", &PathTracker::referenceAt, py::arg("s"))
      .def("blended_curvature_at", &PathTracker::blendedCurvatureAt, py::arg("s"))
      .def("track", &PathTracker::track, py::arg("x"), py::arg("y"), py::arg("z"), py::arg("hint"))
      .def("update", &PathTracker::update, py::arg("x"), py::arg("y"), py::arg("z"),
           "track() from the stored progress, which it then advances")
      .def_property_readonly("progress", &PathTracker::progress, "[m]")
      .def("set_progress", &PathTracker::setProgress, py::arg("s"));
}

}  // namespace stp::python
