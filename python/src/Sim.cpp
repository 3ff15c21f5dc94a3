#include <pybind11/eigen.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "Bindings.hpp"
#include "stp/io/FlightExport.hpp"
#include "stp/sim/Aircraft.hpp"
#include "stp/sim/FixedWingModel.hpp"
#include "stp/sim/FlightBandAudit.hpp"
#include "stp/sim/FlightSimulation.hpp"
#include "stp/sim/PathGuidance.hpp"
#include "stp/sim/WindAwareLimits.hpp"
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
      .def("max_climb_rate", &AircraftParameters::maxClimbRate, py::arg("airspeed"),
           "largest climb rate [m/s] at `airspeed` [m/s]: airspeed sin(max_climb_angle)")
      .def("max_sink_rate", &AircraftParameters::maxSinkRate, py::arg("airspeed"),
           "largest sink rate [m/s, a magnitude] at `airspeed` [m/s]: airspeed sin(max_descent_angle)")
      .def("validate", &AircraftParameters::validate, "raises InvalidArgumentError out of the domain");

  py::class_<AircraftState>(m, "AircraftState",
                            "the simulated aircraft's state, map frame (x east, y north, z up; m, s, rad)")
      .def(py::init([](const Eigen::Vector3d& position, double heading, double airspeed, double bank,
                       double climbRate) {
             return AircraftState{position, heading, airspeed, bank, climbRate};
           }),
           py::kw_only(), py::arg("position") = Eigen::Vector3d(Eigen::Vector3d::Zero()),
           py::arg("heading") = 0.0, py::arg("airspeed") = AircraftState{}.airspeed, py::arg("bank") = 0.0,
           py::arg("climb_rate") = 0.0)
      .def_readwrite("position", &AircraftState::position, "(x, y, z) [m], map frame")
      .def_readwrite("heading", &AircraftState::heading,
                     "air-relative heading [rad from east, ccw] in [-pi, pi): where it flies through the air")
      .def_readwrite("airspeed", &AircraftState::airspeed, "true airspeed [m/s] > 0")
      .def_readwrite("bank", &AircraftState::bank, "[rad], + left (a counter-clockwise turn)")
      .def_readwrite("climb_rate", &AircraftState::climbRate, "air-relative [m/s], + up")
      .def("flight_path_angle", &AircraftState::flightPathAngle, "air-relative [rad], + climbing")
      .def("air_velocity", &AircraftState::airVelocity, "velocity relative to the air mass [m/s], map frame");

  py::class_<AircraftCommand>(m, "AircraftCommand",
                              "what guidance asks of the inner loops: bank [rad, + left], airspeed [m/s],\n"
                              "climb rate [m/s, + up]; saturated at the aircraft's limits before they act")
      .def(py::init([](double bank, double airspeed, double climbRate) {
             return AircraftCommand{bank, airspeed, climbRate};
           }),
           py::kw_only(), py::arg("bank") = 0.0, py::arg("airspeed") = AircraftCommand{}.airspeed,
           py::arg("climb_rate") = 0.0)
      .def_readwrite("bank", &AircraftCommand::bank, "[rad], + left")
      .def_readwrite("airspeed", &AircraftCommand::airspeed, "[m/s]")
      .def_readwrite("climb_rate", &AircraftCommand::climbRate, "[m/s], + up");

  py::class_<FixedWingModel>(
      m, "FixedWingModel",
      "The simulator's aircraft: a point mass in coordinated flight through the moving air mass, its\n"
      "roll, airspeed and climb-rate loops first-order responses to saturated commands; step() is one\n"
      "RK4 step (stp::FixedWingModel). Default airspeed band: 0.8 to 1.3 times the cruise airspeed.")
      .def(py::init<const AircraftParameters&>(), py::arg("parameters"))
      .def(py::init<const AircraftParameters&, double, double>(), py::arg("parameters"),
           py::arg("min_airspeed"), py::arg("max_airspeed"),
           "an explicit airspeed band [m/s], min_airspeed <= parameters.airspeed <= max_airspeed")
      .def_property_readonly("parameters", &FixedWingModel::parameters)
      .def_property_readonly("min_airspeed", &FixedWingModel::minAirspeed, "[m/s]")
      .def_property_readonly("max_airspeed", &FixedWingModel::maxAirspeed, "[m/s]")
      .def("saturated", &FixedWingModel::saturated, py::arg("command"), py::arg("airspeed"),
           "the command clamped to the limits at `airspeed` [m/s]")
      .def("validate_state", &FixedWingModel::validateState, py::arg("state"),
           "raises InvalidArgumentError unless this model can fly `state`")
      .def("step", &FixedWingModel::step, py::arg("state"), py::arg("command"), py::arg("wind"),
           py::arg("dt"),
           "the state after dt [s] (0 < dt <= the smallest time constant) under `command`, in the wind\n"
           "(east, north, up) [m/s] held over the step")
      .def_static("ground_velocity", &FixedWingModel::groundVelocity, py::arg("state"), py::arg("wind"),
                  "air velocity + wind [m/s], map frame");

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
  py::class_<WindModel>(
      m, "WindModel",
      "the wind over time, deterministic for its seed: velocity() now, advance(dt) to move on")
      .def(py::init<const WindParameters&>(), py::arg("parameters"))
      .def_property_readonly("parameters", &WindModel::parameters)
      .def_property_readonly("time", &WindModel::time, "[s] advanced so far")
      .def("steady", &WindModel::steady, "the steady part (east, north, up) [m/s]")
      .def("gust", &WindModel::gust, "the gusts now [m/s], per axis")
      .def("velocity", &WindModel::velocity,
           "the air's velocity over the ground now [m/s]: steady() + gust()")
      .def("advance", &WindModel::advance, py::arg("dt"), "moves the wind on by dt [s] > 0");

  const WindEnvelope envelope;
  py::class_<WindEnvelope>(
      m, "WindEnvelope",
      "What wind-aware limits are derived from: the aircraft (its airspeed, bank limit and air-relative\n"
      "climb and descent angles; not its time constants), the strongest steady horizontal wind\n"
      "max_wind_speed W [m/s] from any direction every path must be flyable in, and control_reserve r in\n"
      "[0, 1), the share of tan(bank limit) and of the climb and sink rates left to guidance.")
      .def(py::init([](const AircraftParameters& a, double maxWindSpeed, double controlReserve) {
             return WindEnvelope{a, maxWindSpeed, controlReserve};
           }),
           py::kw_only(), py::arg("aircraft") = envelope.aircraft,
           py::arg("max_wind_speed") = envelope.maxWindSpeed,
           py::arg("control_reserve") = envelope.controlReserve)
      .def_readwrite("aircraft", &WindEnvelope::aircraft)
      .def_readwrite("max_wind_speed", &WindEnvelope::maxWindSpeed,
                     "W [m/s], 0 <= W < V cos(steeper air-relative angle)")
      .def_readwrite("control_reserve", &WindEnvelope::controlReserve, "r in [0, 1)")
      .def("planned_aircraft", &WindEnvelope::plannedAircraft,
           "the aircraft the limits are derived for: (1 - r) of the tan(bank limit) and of the climb and\n"
           "sink rates (sin of the angles); this one at r = 0");
  py::class_<WindAwareLimits>(
      m, "WindAwareLimits",
      "Ground-frame limits an aircraft at airspeed V holds in every steady wind up to W from any direction\n"
      "(stp::deriveWindAwareLimits): turn radius (V + W)^2 / (g tan(bank)), ground climb / descent angles\n"
      "atan(V sin(gamma_a) / (V cos(gamma_a) + W)), for the aircraft less its control reserve.")
      .def_readonly("envelope", &WindAwareLimits::envelope, "the inputs")
      .def_readonly(
          "limits", &WindAwareLimits::limits,
          "Dubins limits: turn_radius [m], max_climb_angle and max_descent_angle [rad], ground frame")
      .def_readonly("loiter_radius", &WindAwareLimits::loiterRadius,
                    "[m] the safety layers' loiter radius (SurfaceParameters.loiter_radius)")
      .def_property_readonly("max_ground_speed", &WindAwareLimits::maxGroundSpeed, "V + W [m/s]");
  m.def(
      "derive_wind_aware_limits", &deriveWindAwareLimits, py::arg("envelope"),
      "The wind-aware limits of an envelope; raises InvalidArgumentError for an invalid aircraft, a\n"
      "negative or non-finite wind bound, a wind bound at or above the airspeed (or above V cos(gamma_a)),\n"
      "or a control reserve outside [0, 1).");
  m.def("steady_wind_with_gusts", &steadyWindWithGusts, py::arg("steady"), py::arg("gust_sigma"),
        py::arg("seed"),
        "a steady wind (east, north) [m/s] with Dryden-like gusts of horizontal sigma [m/s] (what stp "
        "simulate flies)");
  m.def("wind_blowing_towards", &windBlowingTowards, py::arg("speed"), py::arg("heading"),
        "(east, north) [m/s] of a wind blowing towards `heading` [rad from east, ccw]");
  m.def("wind_coming_from", &windComingFrom, py::arg("speed"), py::arg("heading"),
        "(east, north) [m/s] of a wind coming from `heading` [rad from east, ccw]; for a compass bearing\n"
        "use heading_from_yaw(bearing)");

  const PathGuidanceOptions guidanceDefaults;
  py::class_<PathGuidanceOptions>(m, "PathGuidanceOptions",
                                  "tuning of PathGuidance (NPFG lateral law, proportional altitude loop)")
      .def(py::init([](double period, double damping, double altitudeGain) {
             return PathGuidanceOptions{period, damping, altitudeGain};
           }),
           py::kw_only(), py::arg("period") = guidanceDefaults.period,
           py::arg("damping") = guidanceDefaults.damping,
           py::arg("altitude_gain") = guidanceDefaults.altitudeGain)
      .def_readwrite("period", &PathGuidanceOptions::period,
                     "P [s] > 0 of the linearised cross-track response")
      .def_readwrite("damping", &PathGuidanceOptions::damping, "zeta > 0 of the cross-track response")
      .def_readwrite("altitude_gain", &PathGuidanceOptions::altitudeGain,
                     "k_h [1/s] > 0: climb-rate command per metre of altitude error");
  py::class_<GuidanceOutput>(m, "GuidanceOutput",
                             "PathGuidance's command and the figures behind it (m, s, rad)")
      .def_readonly("command", &GuidanceOutput::command, "saturated at the aircraft's limits")
      .def_readonly("unsaturated_bank", &GuidanceOutput::unsaturatedBank, "[rad] before the bank limit")
      .def_readonly("unsaturated_climb", &GuidanceOutput::unsaturatedClimb, "[m/s] before the climb limits")
      .def_readonly("track_error_bound", &GuidanceOutput::trackErrorBound, "e_b [m]")
      .def_readonly("bearing", &GuidanceOutput::bearing, "desired ground course [rad]")
      .def_readonly("course", &GuidanceOutput::course, "ground course assumed [rad]")
      .def_readonly("ground_speed", &GuidanceOutput::groundSpeed, "horizontal [m/s]")
      .def_readonly("bank_saturated", &GuidanceOutput::bankSaturated)
      .def_readonly("climb_saturated", &GuidanceOutput::climbSaturated);
  py::class_<PathGuidance>(
      m, "PathGuidance",
      "Guidance that flies PathTracker's reference: NPFG's lateral law (Stastny & Siegwart 2019) and a\n"
      "vertical loop (stp::PathGuidance). Stateless.")
      .def(py::init<const AircraftParameters&, const PathGuidanceOptions&>(), py::arg("aircraft"),
           py::arg("options") = PathGuidanceOptions{})
      .def_property_readonly("aircraft", &PathGuidance::aircraft)
      .def_property_readonly("options", &PathGuidance::options)
      .def("compute", &PathGuidance::compute, py::arg("state"), py::arg("update"), py::arg("wind"),
           py::arg("ground_velocity") = py::none(),
           "the command for `state` given the tracker's `update`, the steady wind (east, north, up)\n"
           "[m/s] and, when given, the measured ground velocity [m/s] (GNSS), map frame");

  const FlightSimulationOptions options;
  py::class_<FlightSimulationOptions>(m, "FlightSimulationOptions", "how simulate_flight flies (s)")
      .def(py::init([](double step, std::size_t stepsPerGuidance, double turns, double maxDuration,
                       double curvaturePreview, double slopePreview, bool measuredGroundVelocity,
                       const PathTrackerOptions& tracker, const PathGuidanceOptions& guidance,
                       const std::optional<AircraftState>& initialState) {
             FlightSimulationOptions o;
             o.step = step;
             o.stepsPerGuidanceUpdate = stepsPerGuidance;
             o.goalLoiterTurns = turns;
             o.maxDuration = maxDuration;
             o.curvaturePreview = curvaturePreview;
             o.slopePreview = slopePreview;
             o.measuredGroundVelocity = measuredGroundVelocity;
             o.tracker = tracker;
             o.guidance = guidance;
             o.initialState = initialState;
             return o;
           }),
           py::kw_only(), py::arg("step") = options.step,
           py::arg("steps_per_guidance_update") = options.stepsPerGuidanceUpdate,
           py::arg("goal_loiter_turns") = options.goalLoiterTurns,
           py::arg("max_duration") = options.maxDuration,
           py::arg("curvature_preview") = options.curvaturePreview,
           py::arg("slope_preview") = options.slopePreview,
           py::arg("measured_ground_velocity") = options.measuredGroundVelocity,
           py::arg("tracker") = options.tracker, py::arg("guidance") = options.guidance,
           py::arg("initial_state") = options.initialState)
      .def_readwrite("step", &FlightSimulationOptions::step, "integration step [s] in (0, 0.1]")
      .def_readwrite("steps_per_guidance_update", &FlightSimulationOptions::stepsPerGuidanceUpdate,
                     ">= 1: guidance runs every this many steps, its command held in between")
      .def_readwrite("goal_loiter_turns", &FlightSimulationOptions::goalLoiterTurns,
                     "turns [>= 0] flown on the goal loiter after the path")
      .def_readwrite("max_duration", &FlightSimulationOptions::maxDuration, "[s], 0 = automatic")
      .def_readwrite("curvature_preview", &FlightSimulationOptions::curvaturePreview,
                     "feed-forward lead of the curvature, in roll time constants (>= 0)")
      .def_readwrite("slope_preview", &FlightSimulationOptions::slopePreview,
                     "feed-forward lead of the flight-path angle, in climb-rate time constants (>= 0)")
      .def_readwrite("measured_ground_velocity", &FlightSimulationOptions::measuredGroundVelocity,
                     "guidance uses the measured ground velocity (gusts included); else air + steady wind")
      .def_readwrite("tracker", &FlightSimulationOptions::tracker,
                     "the reference's options; its airspeed is replaced by the aircraft's")
      .def_readwrite("guidance", &FlightSimulationOptions::guidance)
      .def_readwrite("initial_state", &FlightSimulationOptions::initialState,
                     "the state at time 0, or None: at the path's start, in trim for it (crabbed into the\n"
                     "steady wind, bank and climb rate at guidance's command)");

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
