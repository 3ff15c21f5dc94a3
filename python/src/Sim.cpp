#include <pybind11/eigen.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "Bindings.hpp"
#include "stp/io/FlightExport.hpp"
#include "stp/sim/Aircraft.hpp"
#include "stp/sim/FlightBandAudit.hpp"
#include "stp/sim/FlightSimulation.hpp"
#include "stp/sim/PathGuidance.hpp"
#include "stp/sim/WindModel.hpp"

namespace stp::python {
namespace {

// One column of the flight log as a new numpy array.
template <typename T>
py::array_t<T> column(const FlightLog& log, const std::function<T(const FlightSample&)>& value) {
  py::array_t<T> out(static_cast<py::ssize_t>(log.samples.size()));
  auto view = out.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < log.samples.size(); ++i)
    view(static_cast<py::ssize_t>(i)) = value(log.samples[i]);
  return out;
}

template <typename T>
void addColumn(py::class_<FlightLog>& cls, const char* name, std::function<T(const FlightSample&)> value,
               const char* doc) {
  cls.def_property_readonly(
      name, [value](const FlightLog& log) { return column<T>(log, value); }, doc);
}

}  // namespace

void bindSim(py::module_& m) {
  const AircraftParameters aircraft;
  py::class_<AircraftParameters>(m, "AircraftParameters",
                                 "a small fixed-wing aircraft as the simulator models it (m, s, rad)")
      .def(py::init([](double airspeed, double maxBank, double climb, double descent, double roll,
                       double speed, double climbRate) {
             return AircraftParameters{airspeed, maxBank, climb, descent, roll, speed, climbRate};
           }),
           py::kw_only(), py::arg("airspeed") = aircraft.airspeed, py::arg("max_bank") = aircraft.maxBank,
           py::arg("max_climb_angle") = aircraft.maxClimbAngle,
           py::arg("max_descent_angle") = aircraft.maxDescentAngle,
           py::arg("roll_time_constant") = aircraft.rollTimeConstant,
           py::arg("airspeed_time_constant") = aircraft.airspeedTimeConstant,
           py::arg("climb_rate_time_constant") = aircraft.climbRateTimeConstant)
      .def_readwrite("airspeed", &AircraftParameters::airspeed, "cruise airspeed [m/s]")
      .def_readwrite("max_bank", &AircraftParameters::maxBank, "[rad]")
      .def_readwrite("max_climb_angle", &AircraftParameters::maxClimbAngle, "[rad]")
      .def_readwrite("max_descent_angle", &AircraftParameters::maxDescentAngle, "[rad], a magnitude")
      .def_readwrite("roll_time_constant", &AircraftParameters::rollTimeConstant, "[s]")
      .def_readwrite("airspeed_time_constant", &AircraftParameters::airspeedTimeConstant, "[s]")
      .def_readwrite("climb_rate_time_constant", &AircraftParameters::climbRateTimeConstant, "[s]")
      .def("validate", &AircraftParameters::validate);

  py::class_<GustParameters>(m, "GustParameters",
                             "one axis' Gauss-Markov gusts: sigma [m/s], correlation time [s]")
      .def(py::init([](double sigma, double tau) {
             return GustParameters{sigma, tau};
           }),
           py::arg("sigma") = 0.0, py::arg("correlation_time") = 13.5)
      .def_readwrite("sigma", &GustParameters::sigma)
      .def_readwrite("correlation_time", &GustParameters::correlationTime);
  py::class_<WindParameters>(
      m, "WindParameters",
      "the air's velocity over the ground [m/s], map frame, pointing where it blows TOWARDS:\n"
      "a steady horizontal wind (2 values), a steady vertical one, seeded gusts")
      .def(py::init<>())
      .def_readwrite("horizontal", &WindParameters::horizontal, "(east, north) [m/s]")
      .def_readwrite("vertical", &WindParameters::vertical, "[m/s], + up")
      .def_readwrite("horizontal_gusts", &WindParameters::horizontalGusts)
      .def_readwrite("vertical_gusts", &WindParameters::verticalGusts)
      .def_readwrite("seed", &WindParameters::seed)
      .def("validate", &WindParameters::validate);
  m.def("steady_wind_with_gusts", &steadyWindWithGusts, py::arg("steady"), py::arg("gust_sigma"),
        py::arg("seed"),
        "a steady wind (east, north) [m/s] with Dryden-like gusts of horizontal sigma [m/s] (what stp "
        "simulate flies)");
  m.def("wind_blowing_towards", &windBlowingTowards, py::arg("speed"), py::arg("heading"),
        "(east, north) [m/s] of a wind blowing towards `heading` [rad from east, ccw]");
  m.def("wind_coming_from", &windComingFrom, py::arg("speed"), py::arg("heading"),
        "(east, north) [m/s] of a wind coming from `heading` [rad from east, ccw]; for a compass bearing\n"
        "use heading_from_yaw(bearing)");

  const FlightSimulationOptions options;
  py::class_<FlightSimulationOptions>(m, "FlightSimulationOptions", "how simulate_flight flies (s)")
      .def(py::init([](double step, std::size_t stepsPerGuidance, double turns, double maxDuration,
                       double curvaturePreview, double slopePreview, bool measuredGroundVelocity,
                       const PathTrackerOptions& tracker) {
             FlightSimulationOptions o;
             o.step = step;
             o.stepsPerGuidanceUpdate = stepsPerGuidance;
             o.goalLoiterTurns = turns;
             o.maxDuration = maxDuration;
             o.curvaturePreview = curvaturePreview;
             o.slopePreview = slopePreview;
             o.measuredGroundVelocity = measuredGroundVelocity;
             o.tracker = tracker;
             return o;
           }),
           py::kw_only(), py::arg("step") = options.step,
           py::arg("steps_per_guidance_update") = options.stepsPerGuidanceUpdate,
           py::arg("goal_loiter_turns") = options.goalLoiterTurns,
           py::arg("max_duration") = options.maxDuration,
           py::arg("curvature_preview") = options.curvaturePreview,
           py::arg("slope_preview") = options.slopePreview,
           py::arg("measured_ground_velocity") = options.measuredGroundVelocity,
           py::arg("tracker") = options.tracker)
      .def_readwrite("step", &FlightSimulationOptions::step, "integration step [s] in (0, 0.1]")
      .def_readwrite("steps_per_guidance_update", &FlightSimulationOptions::stepsPerGuidanceUpdate)
      .def_readwrite("goal_loiter_turns", &FlightSimulationOptions::goalLoiterTurns)
      .def_readwrite("max_duration", &FlightSimulationOptions::maxDuration, "[s], 0 = automatic")
      .def_readwrite("curvature_preview", &FlightSimulationOptions::curvaturePreview)
      .def_readwrite("slope_preview", &FlightSimulationOptions::slopePreview)
      .def_readwrite("measured_ground_velocity", &FlightSimulationOptions::measuredGroundVelocity)
      .def_readwrite("tracker", &FlightSimulationOptions::tracker);

  py::class_<FlightSummary>(m, "FlightSummary", "worst figures of a flight [m, s, rad]")
      .def_readonly("completed", &FlightSummary::completed)
      .def_readonly("duration", &FlightSummary::duration)
      .def_readonly("path_end_time", &FlightSummary::pathEndTime)
      .def_readonly("max_cross_track_on_path", &FlightSummary::maxCrossTrackOnPath)
      .def_readonly("max_vertical_on_path", &FlightSummary::maxVerticalOnPath)
      .def_readonly("max_cross_track_on_loiter", &FlightSummary::maxCrossTrackOnLoiter)
      .def_readonly("max_vertical_on_loiter", &FlightSummary::maxVerticalOnLoiter)
      .def_readonly("max_abs_bank", &FlightSummary::maxAbsBank)
      .def_readonly("bank_saturated_samples", &FlightSummary::bankSaturatedSamples)
      .def_readonly("climb_saturated_samples", &FlightSummary::climbSaturatedSamples);

  py::class_<FlightLog> log(
      m, "FlightLog",
      "A simulated flight: one sample per step. Each column is a new numpy array (m, s, rad,\n"
      "m/s; map frame; errors signed: cross-track + left, vertical + above the path).");
  log.def_readonly("summary", &FlightLog::summary).def("__len__", [](const FlightLog& l) {
    return l.samples.size();
  });
  using S = const FlightSample&;
  addColumn<double>(
      log, "time", [](S s) { return s.time; }, "[s]");
  addColumn<double>(
      log, "x", [](S s) { return s.position.x(); }, "[m]");
  addColumn<double>(
      log, "y", [](S s) { return s.position.y(); }, "[m]");
  addColumn<double>(
      log, "z", [](S s) { return s.position.z(); }, "[m]");
  addColumn<double>(
      log, "reference_x", [](S s) { return s.reference.x(); }, "[m]");
  addColumn<double>(
      log, "reference_y", [](S s) { return s.reference.y(); }, "[m]");
  addColumn<double>(
      log, "reference_z", [](S s) { return s.reference.z(); }, "[m]");
  addColumn<double>(
      log, "arc_length", [](S s) { return s.arcLength; }, "[m]");
  addColumn<bool>(
      log, "on_goal_loiter", [](S s) { return s.onGoalLoiter; }, "");
  addColumn<double>(
      log, "cross_track_error", [](S s) { return s.crossTrackError; }, "[m]");
  addColumn<double>(
      log, "along_track_error", [](S s) { return s.alongTrackError; }, "[m]");
  addColumn<double>(
      log, "vertical_error", [](S s) { return s.verticalError; }, "[m]");
  addColumn<double>(
      log, "heading", [](S s) { return s.heading; }, "air-relative [rad]");
  addColumn<double>(
      log, "bank", [](S s) { return s.bank; }, "[rad], + left");
  addColumn<double>(
      log, "bank_command", [](S s) { return s.bankCommand; }, "[rad]");
  addColumn<bool>(
      log, "bank_saturated", [](S s) { return s.bankSaturated; }, "");
  addColumn<double>(
      log, "airspeed", [](S s) { return s.airspeed; }, "[m/s]");
  addColumn<double>(
      log, "climb_rate", [](S s) { return s.climbRate; }, "air-relative [m/s]");
  addColumn<double>(
      log, "climb_rate_command", [](S s) { return s.climbRateCommand; }, "[m/s]");
  addColumn<bool>(
      log, "climb_saturated", [](S s) { return s.climbSaturated; }, "");
  addColumn<double>(
      log, "wind_x", [](S s) { return s.wind.x(); }, "the air's velocity [m/s]");
  addColumn<double>(
      log, "wind_y", [](S s) { return s.wind.y(); }, "[m/s]");
  addColumn<double>(
      log, "wind_z", [](S s) { return s.wind.z(); }, "[m/s]");

  m.def(
      "simulate_flight",
      [](FlightPath path, Loiter goal, AircraftParameters a, WindParameters wind, FlightSimulationOptions o) {
        py::gil_scoped_release release;
        return simulateFlight(path, goal, a, wind, o);
      },
      py::arg("path"), py::arg("goal"), py::arg("aircraft") = AircraftParameters{},
      py::arg("wind") = WindParameters{}, py::arg("options") = FlightSimulationOptions{},
      "Flies `path` and then the goal loiter in closed loop (NPFG guidance, a point-mass fixed-wing model)\n"
      "in the wind; deterministic for the wind's seed. Releases the GIL.");
  m.def(
      "flight_csv", [](const FlightLog& l, const SafetyMap& band) { return flightCsv(l.samples, band); },
      py::arg("log"), py::arg("band"), py::call_guard<py::gil_scoped_release>(),
      "the flight as stp simulate's flight.csv, with the margins to `band`");

  py::class_<FlightBandReport>(m, "FlightBandReport", "whether and where the flown track left the band [m]")
      .def_readonly("samples", &FlightBandReport::samples)
      .def_readonly("samples_outside", &FlightBandReport::samplesOutside)
      .def_readonly("worst_excursion", &FlightBandReport::worstExcursion)
      .def_property_readonly("stayed_in_band", &FlightBandReport::stayedInBand)
      .def_property_readonly("min_lower_margin", &FlightBandReport::minLowerMargin)
      .def_property_readonly("min_upper_margin", &FlightBandReport::minUpperMargin);
  m.def(
      "audit_flight_in_band",
      [](const SafetyMap& band, const FlightLog& l) { return auditFlightInBand(band, l.samples); },
      py::arg("band"), py::arg("log"), py::call_guard<py::gil_scoped_release>(),
      "checks every logged position against the band (z strictly between D- and D+)");
}

}  // namespace stp::python
