#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "Bindings.hpp"
#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/dubins/DubinsAirplanePlan.hpp"
#include "stp/dubins/DubinsPath.hpp"
#include "stp/dubins/DubinsSegment.hpp"
#include "stp/dubins/DubinsState.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/path/PathSamples.hpp"
#include "stp/safety/Loiter.hpp"

namespace stp::python {
namespace {

/// A path sampled to numpy arrays (one value per sample, the same length each).
struct SampledPath {
  py::array_t<double> s, x, y, z, heading, curvature, flightPathAngle;
  std::optional<py::array_t<std::int64_t>> segment;
};

SampledPath fromSamples(const std::vector<PathSample>& samples) {
  const auto n = static_cast<py::ssize_t>(samples.size());
  SampledPath out{
      py::array_t<double>(n), py::array_t<double>(n), py::array_t<double>(n), py::array_t<double>(n),
      py::array_t<double>(n), py::array_t<double>(n), py::array_t<double>(n), std::nullopt};
  py::array_t<std::int64_t> segment(n);
  auto s = out.s.mutable_unchecked<1>();
  auto x = out.x.mutable_unchecked<1>();
  auto y = out.y.mutable_unchecked<1>();
  auto z = out.z.mutable_unchecked<1>();
  auto h = out.heading.mutable_unchecked<1>();
  auto k = out.curvature.mutable_unchecked<1>();
  auto g = out.flightPathAngle.mutable_unchecked<1>();
  auto seg = segment.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const PathSample& p = samples[static_cast<std::size_t>(i)];
    s(i) = p.s;
    x(i) = p.x;
    y(i) = p.y;
    z(i) = p.z;
    h(i) = p.heading;
    k(i) = p.curvature;
    g(i) = p.flightPathAngle;
    seg(i) = static_cast<std::int64_t>(p.segment);
  }
  out.segment = std::move(segment);
  return out;
}

/// The exact states of a path (DubinsPath or FlightPath) at the arc lengths `s` [m].
template <typename Path>
SampledPath statesAt(const Path& path,
                     const py::array_t<double, py::array::c_style | py::array::forcecast>& s) {
  std::vector<PathSample> samples(static_cast<std::size_t>(s.size()));
  const double* arc = s.data();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const DubinsState state = path.stateAt(arc[i]);
    samples[i] = PathSample{arc[i],
                            state.x,
                            state.y,
                            state.z,
                            state.heading,
                            path.curvatureAt(arc[i]),
                            path.flightPathAngleAt(arc[i]),
                            0};
  }
  SampledPath out = fromSamples(samples);
  out.segment = std::nullopt;
  return out;
}

std::string stateText(const DubinsState& s) {
  std::ostringstream text;
  text.precision(17);
  text << "DubinsState(x=" << s.x << ", y=" << s.y << ", z=" << s.z << ", heading=" << s.heading << ")";
  return text.str();
}

const char* kindName(DubinsSegmentKind kind) {
  switch (kind) {
    case DubinsSegmentKind::kLeftArc:
      return "left_arc";
    case DubinsSegmentKind::kRightArc:
      return "right_arc";
    case DubinsSegmentKind::kStraight:
      return "straight";
    case DubinsSegmentKind::kHelix:
      return "helix";
  }
  return "unknown";
}

}  // namespace

void bindDubins(py::module_& m) {
  py::class_<DubinsState>(m, "DubinsState",
                          "A Dubins airplane state: x east, y north, z up [m] in the DEM's CRS and datum;\n"
                          "heading [rad] from +x (east) counter-clockwise.")
      .def(py::init([](double x, double y, double z, double heading) {
             return DubinsState{x, y, z, heading};
           }),
           py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("z") = 0.0, py::arg("heading") = 0.0)
      .def_readwrite("x", &DubinsState::x)
      .def_readwrite("y", &DubinsState::y)
      .def_readwrite("z", &DubinsState::z)
      .def_readwrite("heading", &DubinsState::heading)
      .def("__eq__",
           [](const DubinsState& a, const DubinsState& b) {
             return a.x == b.x && a.y == b.y && a.z == b.z && a.heading == b.heading;
           })
      .def("__iter__",
           [](const DubinsState& s) { return py::iter(py::make_tuple(s.x, s.y, s.z, s.heading)); })
      .def("__repr__", &stateText);

  py::enum_<DubinsSegmentKind>(m, "DubinsSegmentKind", "what a segment does in the horizontal plane")
      .value("LEFT_ARC", DubinsSegmentKind::kLeftArc)
      .value("RIGHT_ARC", DubinsSegmentKind::kRightArc)
      .value("STRAIGHT", DubinsSegmentKind::kStraight)
      .value("HELIX", DubinsSegmentKind::kHelix);

  py::class_<DubinsSegment>(m, "DubinsSegment",
                            "one piece of constant signed curvature [1/m, + left] and flight-path angle\n"
                            "[rad, + climbing]; length is the 3D arc length [m]")
      .def_readonly("kind", &DubinsSegment::kind)
      .def_readonly("start", &DubinsSegment::start)
      .def_readonly("length", &DubinsSegment::length)
      .def_readonly("curvature", &DubinsSegment::curvature)
      .def_readonly("flight_path_angle", &DubinsSegment::flightPathAngle)
      .def_property_readonly("horizontal_length", &DubinsSegment::horizontalLength, "[m]")
      .def("state_at", &DubinsSegment::stateAt, py::arg("s"),
           "exact state at arc length s [m] from its start")
      .def("__repr__", [](const DubinsSegment& segment) {
        std::ostringstream text;
        text.precision(17);
        text << "DubinsSegment(" << kindName(segment.kind) << ", length=" << segment.length
             << ", curvature=" << segment.curvature << ", flight_path_angle=" << segment.flightPathAngle
             << ")";
        return text.str();
      });

  py::class_<SampledPath>(
      m, "PathSamples",
      "A path sampled to numpy float64 arrays of equal length: s (3D arc length [m]), x, y,\n"
      "z [m, DEM CRS and datum], heading [rad from east, ccw, in [-pi, pi)], curvature\n"
      "[1/m, + left], flight_path_angle [rad, + climbing]; segment (int64 index of the\n"
      "FlightPath segment, or None for states_at of a DubinsPath).")
      .def_readonly("s", &SampledPath::s)
      .def_readonly("x", &SampledPath::x)
      .def_readonly("y", &SampledPath::y)
      .def_readonly("z", &SampledPath::z)
      .def_readonly("heading", &SampledPath::heading)
      .def_readonly("curvature", &SampledPath::curvature)
      .def_readonly("flight_path_angle", &SampledPath::flightPathAngle)
      .def_readonly("segment", &SampledPath::segment)
      .def("__len__", [](const SampledPath& p) { return p.s.size(); });

  py::class_<FlightPath> flightPath(
      m, "FlightPath",
      "A whole flyable path: exact constant-curvature, constant-angle segments end to end.\n"
      "Arc length s [m] is the 3D length from the start state.");

  py::class_<DubinsPath>(m, "DubinsPath", "an exact Dubins airplane path of at most 6 segments")
      .def_property_readonly("length", &DubinsPath::length, "3D length [m]: the sum of the segment lengths")
      .def_property_readonly(
          "segments", [](const DubinsPath& p) { return std::vector<DubinsSegment>(p.begin(), p.end()); })
      .def_property_readonly("start_state", &DubinsPath::startState)
      .def_property_readonly("end_state", &DubinsPath::endState)
      .def("state_at", &DubinsPath::stateAt, py::arg("s"), "exact state at arc length s [m] in [0, length]")
      .def("curvature_at", &DubinsPath::curvatureAt, py::arg("s"), "[1/m], + left")
      .def("flight_path_angle_at", &DubinsPath::flightPathAngleAt, py::arg("s"), "[rad], + climbing")
      .def("states_at", &statesAt<DubinsPath>, py::arg("s"),
           "exact states at every arc length of the array s [m], as PathSamples (segment None)")
      .def(
          "to_flight_path",
          [](const DubinsPath& p) {
            FlightPath path;
            path.append(p);
            return path;
          },
          "the path as a FlightPath (segments shorter than 1e-9 m left out)")
      .def(
          "sample",
          [](const DubinsPath& p, double step) {
            FlightPath path;
            path.append(p);
            return fromSamples(samplePath(path, step));
          },
          py::arg("step") = 10.0,
          "samples every `step` m plus every segment boundary and the end (of to_flight_path())");

  py::enum_<AltitudeCase>(m, "AltitudeCase", "how far the altitude change is from what the 2D path can climb")
      .value("LOW", AltitudeCase::kLow)
      .value("MEDIUM", AltitudeCase::kMedium)
      .value("HIGH", AltitudeCase::kHigh);
  py::enum_<MediumAltitudeMode>(m, "MediumAltitudeMode",
                                "the medium-altitude construction: optimal, or the paper's extra turn")
      .value("OPTIMAL", MediumAltitudeMode::kOptimal)
      .value("SUB_OPTIMAL", MediumAltitudeMode::kSubOptimal);
  py::enum_<PlanarWordSearch>(m, "PlanarWordSearch", "how the planar Dubins word is chosen (same lengths)")
      .value("CLASSIFIED", PlanarWordSearch::kClassified)
      .value("EXHAUSTIVE", PlanarWordSearch::kExhaustive);

  const DubinsAirplaneLimits limits;
  py::class_<DubinsAirplaneLimits>(
      m, "DubinsAirplaneLimits",
      "turn_radius R [m] > 0; max_climb_angle and max_descent_angle [rad] in (0, pi/2)\n"
      "(magnitudes). Defaults: the paper's vehicle, 66.67 m and 8.6 deg.")
      .def(py::init([](double r, double climb, double descent) {
             return DubinsAirplaneLimits{r, climb, descent};
           }),
           py::arg("turn_radius") = limits.turnRadius, py::arg("max_climb_angle") = limits.maxClimbAngle,
           py::arg("max_descent_angle") = limits.maxDescentAngle)
      .def_readwrite("turn_radius", &DubinsAirplaneLimits::turnRadius)
      .def_readwrite("max_climb_angle", &DubinsAirplaneLimits::maxClimbAngle)
      .def_readwrite("max_descent_angle", &DubinsAirplaneLimits::maxDescentAngle);

  py::class_<DubinsAirplaneSolution>(m, "DubinsAirplaneSolution", "the shortest path and how it was found")
      .def_readonly("path", &DubinsAirplaneSolution::path)
      .def_readonly("altitude_case", &DubinsAirplaneSolution::altitudeCase)
      .def_readonly("medium_fallback", &DubinsAirplaneSolution::mediumFallback)
      .def_readonly("helix_turns", &DubinsAirplaneSolution::helixTurns);

  using Piece = DubinsAirplanePlan::Piece;
  py::class_<Piece>(
      m, "DubinsAirplanePlanPiece",
      "one horizontal piece of a DubinsAirplanePlan, lengths and radii in units of the turn radius R")
      .def_property_readonly(
          "turn", [](const Piece& p) { return static_cast<int>(p.turn); },
          "+1 left (ccw), -1 right, 0 straight")
      .def_readonly("helix", &Piece::helix, "whole turns that only change the altitude")
      .def_readonly("length", &Piece::length, "horizontal length [R] >= 0")
      .def_readonly("radius", &Piece::radius,
                    "turn radius [R]: 1 for an arc or a straight, >= 1 for a helix");
  py::class_<DubinsAirplanePlan>(
      m, "DubinsAirplanePlan",
      "The shortest path of a pair in compact form (DubinsAirplane.plan): the horizontal pieces in flight\n"
      "order, flown at one flight-path angle, and the lengths; DubinsAirplane.path_of builds the path.")
      .def_property_readonly(
          "pieces",
          [](const DubinsAirplanePlan& p) {
            const int count = std::max(0, std::min(p.pieceCount, DubinsAirplanePlan::kMaxPieces));
            return std::vector<Piece>(p.pieces, p.pieces + count);
          },
          "the pieces (at most 6)")
      .def_readonly("horizontal_length", &DubinsAirplanePlan::horizontalLength, "sum of the pieces' [m]")
      .def_readonly("dz", &DubinsAirplanePlan::dz, "goal minus start altitude [m]")
      .def_readonly("length", &DubinsAirplanePlan::length, "3D length [m] of path_of's path")
      .def_readonly("distance", &DubinsAirplanePlan::distance,
                    "DubinsAirplane.distance of the pair [m], the same bits")
      .def_readonly("altitude_case", &DubinsAirplanePlan::altitudeCase)
      .def_readonly("medium_fallback", &DubinsAirplanePlan::mediumFallback)
      .def_readonly("helix_turns", &DubinsAirplanePlan::helixTurns);

  py::class_<DubinsAirplane>(
      m, "DubinsAirplane",
      "Shortest Dubins airplane paths (Owen, Beard & McLain 2014) between states in the map\n"
      "frame. Raises InvalidArgumentError for bad limits or states.")
      .def(py::init<const DubinsAirplaneLimits&, MediumAltitudeMode, PlanarWordSearch>(),
           py::arg("limits") = DubinsAirplaneLimits{}, py::arg("medium_mode") = MediumAltitudeMode::kOptimal,
           py::arg("word_search") = PlanarWordSearch::kClassified)
      .def_property_readonly("limits", &DubinsAirplane::limits)
      .def("distance",
           py::overload_cast<const DubinsState&, const DubinsState&>(&DubinsAirplane::distance, py::const_),
           py::arg("start"), py::arg("goal"), "length [m] of the shortest path")
      .def("solve", &DubinsAirplane::solve, py::arg("start"), py::arg("goal"), "the shortest path itself")
      .def("plan", &DubinsAirplane::plan, py::arg("start"), py::arg("goal"),
           "the compact plan behind distance() and solve() (what a caller that needs both keeps)")
      .def("path_of", &DubinsAirplane::pathOf, py::arg("plan"), py::arg("start"), py::arg("goal"),
           "the path of a plan this airplane made for the pair: solve(a, b) is path_of(plan(a, b), a, b)")
      .def_property_readonly("medium_mode", &DubinsAirplane::mediumMode)
      .def_property_readonly("word_search", &DubinsAirplane::wordSearch)
      .def("planar_distance", &DubinsAirplane::planarDistance, py::arg("start"), py::arg("goal"),
           "shortest planar Dubins length [m] between the horizontal projections");

  flightPath.def(py::init<>())
      .def_property_readonly("empty", &FlightPath::empty)
      .def_property_readonly("length", &FlightPath::length, "[m]")
      .def_property_readonly("segment_count", &FlightPath::segmentCount)
      .def_property_readonly("segments", &FlightPath::segments)
      .def("segment_start", &FlightPath::segmentStart, py::arg("i"), "arc length [m] where segment i begins")
      .def_property_readonly("start_state", &FlightPath::startState)
      .def_property_readonly("end_state", &FlightPath::endState)
      .def("append", &FlightPath::append, py::arg("leg"),
           "appends a DubinsPath leg starting where the path ends")
      .def("segment_index_at", &FlightPath::segmentIndexAt, py::arg("s"))
      .def("state_at", &FlightPath::stateAt, py::arg("s"), "exact state at arc length s [m]")
      .def("curvature_at", &FlightPath::curvatureAt, py::arg("s"), "[1/m], + left")
      .def("flight_path_angle_at", &FlightPath::flightPathAngleAt, py::arg("s"), "[rad], + climbing")
      .def("max_vertical_slope", &FlightPath::maxVerticalSlope)
      .def("states_at", &statesAt<FlightPath>, py::arg("s"),
           "exact states at every arc length of the array s [m], as PathSamples (segment None)")
      .def(
          "sample", [](const FlightPath& p, double step) { return fromSamples(samplePath(p, step)); },
          py::arg("step") = 10.0,
          "stp::samplePath: every `step` m from 0, plus every segment boundary and the end");

  py::enum_<LoiterDirection>(m, "LoiterDirection", "which way an aircraft circles, seen from above")
      .value("CCW", LoiterDirection::kCounterClockwise, "counter-clockwise: a left turn")
      .value("CW", LoiterDirection::kClockwise, "clockwise: a right turn");

  py::class_<Loiter>(
      m, "Loiter",
      "A level loiter circle: centre [m] in the DEM's CRS, altitude [m] in its datum, radius [m].")
      .def(py::init([](double cx, double cy, double altitude, double radius, LoiterDirection direction) {
             return Loiter{cx, cy, altitude, radius, direction};
           }),
           py::arg("centre_x"), py::arg("centre_y"), py::arg("altitude"), py::arg("radius"),
           py::arg("direction") = LoiterDirection::kCounterClockwise)
      .def_readwrite("centre_x", &Loiter::centreX)
      .def_readwrite("centre_y", &Loiter::centreY)
      .def_readwrite("altitude", &Loiter::altitude)
      .def_readwrite("radius", &Loiter::radius)
      .def_readwrite("direction", &Loiter::direction)
      .def_property_readonly("curvature", &Loiter::curvature, "signed curvature [1/m], + counter-clockwise")
      .def("state_at", &Loiter::stateAt, py::arg("phi"),
           "state at position angle phi [rad from +x, ccw, about the centre], heading along the circle")
      .def("discretize", &Loiter::discretize, py::arg("n"), "n states evenly spaced on the circle")
      .def("__repr__", [](const Loiter& l) {
        std::ostringstream text;
        text.precision(17);
        text << "Loiter(centre_x=" << l.centreX << ", centre_y=" << l.centreY << ", altitude=" << l.altitude
             << ", radius=" << l.radius << ", direction=" << toString(l.direction) << ")";
        return text.str();
      });
}

}  // namespace stp::python
