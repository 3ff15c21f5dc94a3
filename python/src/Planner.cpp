#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "Bindings.hpp"
#include "stp/planner/PlanResult.hpp"
#include "stp/planner/PlannerKind.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "stp/safety/LoiterPlacement.hpp"
#include "stp/safety/PathAudit.hpp"
#include "stp/sim/WindAwareLimits.hpp"

namespace stp::python {
namespace {

PlannerKind plannerNamed(const std::string& name) {
  if (auto kind = plannerKindFromName(name)) return *kind;
  std::string names;
  for (const PlannerKind kind : kPlannerKinds)
    names += std::string(names.empty() ? "" : ", ") + toString(kind);
  throw InvalidArgumentError("unknown planner '" + name + "'; expected one of " + names);
}

// plan() with the GIL released, on a worker thread, while the calling thread waits and checks for
// signals every 50 ms: Ctrl-C (KeyboardInterrupt) cancels the query and is raised once it has stopped.
// The any-time callback takes the GIL for each call; an exception it raises cancels the query too
// (through the caller's token, or one of our own) and is raised again once plan() has returned.
template <typename Start>
PlanResult planReleased(const SafePlanner& planner, const Start& start, const Loiter& goal,
                        const PlanBudget& budget, const py::object& onImproved,
                        const std::optional<CancellationToken>& cancellation) {
  PlanCallbacks callbacks;
  callbacks.cancellation = cancellation ? *cancellation : CancellationToken();
  const CancellationToken token = *callbacks.cancellation;
  std::exception_ptr callbackFailure;
  if (!onImproved.is_none()) {
    callbacks.onImprovedSolution = [&onImproved, &callbackFailure, token](const FlightPath& path,
                                                                          double length) {
      py::gil_scoped_acquire acquire;
      if (callbackFailure) return;
      try {
        onImproved(path, length);
      } catch (...) {
        callbackFailure = std::current_exception();
        token.cancel();
      }
    };
  }
  PlanResult result;
  std::exception_ptr planFailure;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::mutex lock;
    std::condition_variable finished;
    bool done = false;
    std::thread worker([&] {
      try {
        result = planner.plan(start, goal, budget, callbacks);
      } catch (...) {
        planFailure = std::current_exception();
      }
      const std::lock_guard<std::mutex> hold(lock);
      done = true;
      finished.notify_one();
    });
    std::unique_lock<std::mutex> wait(lock);
    while (!finished.wait_for(wait, std::chrono::milliseconds(50), [&] { return done; })) {
      if (interrupted) continue;
      wait.unlock();
      {
        py::gil_scoped_acquire acquire;
        // A pending signal's handler runs here; KeyboardInterrupt stays set until raised below.
        if (PyErr_CheckSignals() != 0) interrupted = true;
      }
      if (interrupted) token.cancel();
      wait.lock();
    }
    wait.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (planFailure) std::rethrow_exception(planFailure);
  if (callbackFailure) std::rethrow_exception(callbackFailure);
  return result;
}

}  // namespace

void bindPlanner(py::module_& m) {
  py::enum_<PlanStatus>(m, "PlanStatus", "how a planning query ended (never an exception)")
      .value("SOLVED", PlanStatus::kSolved)
      .value("NO_SOLUTION_WITHIN_BUDGET", PlanStatus::kNoSolutionWithinBudget)
      .value("INVALID_START", PlanStatus::kInvalidStart)
      .value("INVALID_GOAL", PlanStatus::kInvalidGoal)
      .value("CANCELLED", PlanStatus::kCancelled)
      .value("REJECTED_BY_AUDIT", PlanStatus::kRejectedByAudit);

  const PlannerOptions options;
  py::class_<PlannerOptions>(m, "PlannerOptions", "tuning of the sampling-based planner (lengths in m)")
      .def(py::init([](const std::string& planner, std::uint64_t seed, double goalBias, double range,
                       std::size_t circleStates, MediumAltitudeMode mediumAltitude, double trackingMargin,
                       const std::optional<WindEnvelope>& windEnvelope) {
             PlannerOptions o;
             o.planner = plannerNamed(planner);
             o.seed = seed;
             o.goalBias = goalBias;
             o.range = range;
             o.circleStates = circleStates;
             o.mediumAltitude = mediumAltitude;
             o.trackingMargin = trackingMargin;
             o.windEnvelope = windEnvelope;
             return o;
           }),
           py::kw_only(), py::arg("planner") = std::string(toString(options.planner)),
           py::arg("seed") = options.seed, py::arg("goal_bias") = options.goalBias,
           py::arg("range") = options.range, py::arg("circle_states") = options.circleStates,
           py::arg("medium_altitude") = options.mediumAltitude,
           py::arg("tracking_margin") = options.trackingMargin,
           py::arg("wind_envelope") = options.windEnvelope)
      .def_property(
          "planner", [](const PlannerOptions& o) { return std::string(toString(o.planner)); },
          [](PlannerOptions& o, const std::string& name) { o.planner = plannerNamed(name); },
          "\"rrtstar\" (default), \"rrtstar-unseeded\", \"rrtconnect\" or \"rrt\"")
      .def_readwrite("seed", &PlannerOptions::seed, "same seed, map, query and iteration budget: same path")
      .def_readwrite("goal_bias", &PlannerOptions::goalBias, "in [0, 1]")
      .def_readwrite("range", &PlannerOptions::range, "longest tree edge [m]")
      .def_readwrite("circle_states", &PlannerOptions::circleStates, "states per loiter circle, >= 1")
      .def_readwrite("medium_altitude", &PlannerOptions::mediumAltitude,
                     "the Dubins construction for medium altitude changes that RRT* measures edges with")
      .def_readwrite(
          "tracking_margin", &PlannerOptions::trackingMargin,
          "M [m] >= 0: paths are planned and certified in the band shrunk by M (D- + M < z < D+ - M)\n"
          "and the loiters must be valid in it; the audit still measures the unshrunk band")
      .def_readwrite(
          "wind_envelope", &PlannerOptions::windEnvelope,
          "a WindEnvelope, or None: with one, SafePlanner refuses Dubins limits or a map loiter radius\n"
          "less conservative than derive_wind_aware_limits(wind_envelope) (take both from it)");

  const PlanBudget budget;
  py::class_<PlanBudget>(m, "PlanBudget", "what a query may spend")
      .def(py::init([](double seconds, std::size_t maxIterations, bool stopAtFirst) {
             return PlanBudget{seconds, maxIterations, stopAtFirst};
           }),
           py::arg("seconds") = budget.seconds, py::arg("max_iterations") = budget.maxIterations,
           py::arg("stop_at_first_solution") = budget.stopAtFirstSolution)
      .def_readwrite("seconds", &PlanBudget::seconds, "wall-clock limit [s] > 0")
      .def_readwrite("max_iterations", &PlanBudget::maxIterations, "0 = no iteration limit")
      .def_readwrite("stop_at_first_solution", &PlanBudget::stopAtFirstSolution);

  py::class_<CancellationToken>(m, "CancellationToken",
                                "stops a running plan() from another thread: plan() then returns promptly\n"
                                "with CANCELLED, or SOLVED when a safe path already exists")
      .def(py::init<>())
      .def("cancel", &CancellationToken::cancel)
      .def_property_readonly("cancelled", &CancellationToken::cancelled);

  py::class_<PlanDiagnostics>(m, "PlanDiagnostics", "why a query went the way it did")
      .def_readonly("message", &PlanDiagnostics::message)
      .def_readonly("tree_states", &PlanDiagnostics::treeStates)
      .def_readonly("closest_approach", &PlanDiagnostics::closestApproach, "[m] or None")
      .def_readonly("horizontal_distance", &PlanDiagnostics::horizontalDistance, "between the centres [m]")
      .def_readonly("altitude_change", &PlanDiagnostics::altitudeChange, "goal - start altitude [m]")
      .def_readonly("direct_climb_within_limit", &PlanDiagnostics::directClimbWithinLimit);

  py::class_<AuditReport>(m, "AuditReport", "the independent audit of a path")
      .def_readonly("passed", &AuditReport::passed)
      .def_readonly("samples", &AuditReport::samples)
      .def_readonly("min_lower_margin", &AuditReport::minLowerMargin, "smallest z - D- [m]")
      .def_readonly("min_upper_margin", &AuditReport::minUpperMargin, "smallest D+ - z [m]")
      .def_readonly("violations", &AuditReport::violations);

  py::class_<PlanResult>(m, "PlanResult", "the outcome of SafePlanner.plan")
      .def_readonly("status", &PlanResult::status)
      .def_property_readonly("solved", &PlanResult::solved)
      .def_readonly("path", &PlanResult::path, "from leaving the start circle to joining the goal circle")
      .def_readonly("start", &PlanResult::start, "the query's start Loiter or DubinsState")
      .def_readonly("goal", &PlanResult::goal, "the goal loiter, in the direction the path joins it")
      .def_readonly("length", &PlanResult::length, "[m]")
      .def_readonly("time_to_first_solution", &PlanResult::timeToFirstSolution, "[s] or None")
      .def_readonly("planning_time", &PlanResult::planningTime, "[s]")
      .def_readonly("iterations", &PlanResult::iterations, "planner iterations, None when refused")
      .def_readonly("improvements", &PlanResult::improvements)
      .def_property_readonly("planner", [](const PlanResult& r) { return std::string(toString(r.planner)); })
      .def_readonly("audit", &PlanResult::audit)
      .def_readonly("diagnostics", &PlanResult::diagnostics);

  py::class_<SafePlanner, std::shared_ptr<SafePlanner>>(
      m, "SafePlanner",
      "Plans safe paths over one SafetyMap from a start loiter (or a state on an earlier path) to a goal\n"
      "loiter. plan() releases the GIL, so other Python threads run meanwhile.")
      .def(py::init([](std::shared_ptr<SafetyMap> map, const DubinsAirplaneLimits& limits,
                       const PlannerOptions& plannerOptions) {
             return std::make_shared<SafePlanner>(std::move(map), limits, plannerOptions);
           }),
           py::arg("map"), py::arg("limits") = DubinsAirplaneLimits{}, py::arg("options") = PlannerOptions{},
           "Raises InvalidArgumentError for bad limits or options (a negative tracking margin, a wind "
           "envelope\n"
           "derive_wind_aware_limits refuses), a turn radius above the map's loiter radius, or, with a wind\n"
           "envelope, limits or a loiter radius less conservative than the derived ones.")
      .def_property_readonly("limits", &SafePlanner::limits)
      .def_property_readonly("options", &SafePlanner::options)
      .def_property_readonly("map", &SafePlanner::map, py::return_value_policy::reference_internal,
                             "the map as given: the band the audit measures against")
      .def_property_readonly(
          "planning_map", &SafePlanner::planningMap, py::return_value_policy::reference_internal,
          "the band paths are planned in: map shrunk by the tracking margin (map itself at 0)")
      .def_property_readonly("wind_aware_limits", &SafePlanner::windAwareLimits,
                             "the WindAwareLimits derived from options.wind_envelope, or None without one")
      .def("make_loiter", &SafePlanner::makeLoiter, py::arg("x"), py::arg("y"),
           py::arg("direction") = LoiterDirection::kCounterClockwise,
           "the safe loiter about the cell centre containing (x, y) [m] at the loiter altitude;\n"
           "raises LoiterPlacementError (with reason and nearest_valid)")
      .def(
          "plan",
          [](const SafePlanner& planner, const Loiter& start, const Loiter& goal, const PlanBudget& b,
             const py::object& onImproved, std::optional<CancellationToken> cancellation) {
            return planReleased(planner, start, goal, b, onImproved, cancellation);
          },
          py::arg("start"), py::arg("goal"), py::arg("budget") = PlanBudget{}, py::kw_only(),
          py::arg("on_improved_solution") = py::none(), py::arg("cancellation") = py::none(),
          "Plans from a start loiter to a goal loiter (either direction may be joined).\n"
          "on_improved_solution(path: FlightPath, length: float) is called (on the planning thread, with "
          "the\n"
          "GIL) for every shorter audited path; an exception it raises cancels the query and is raised from\n"
          "plan(). Ctrl-C (KeyboardInterrupt) cancels the query too. The GIL is released while planning.")
      .def(
          "plan",
          [](const SafePlanner& planner, const DubinsState& start, const Loiter& goal, const PlanBudget& b,
             const py::object& onImproved, std::optional<CancellationToken> cancellation) {
            return planReleased(planner, start, goal, b, onImproved, cancellation);
          },
          py::arg("start"), py::arg("goal"), py::arg("budget") = PlanBudget{}, py::kw_only(),
          py::arg("on_improved_solution") = py::none(), py::arg("cancellation") = py::none(),
          "Replans from a state part-way along a flown path (inside the band) to a goal loiter.")
      .def_static("available_planners", &SafePlanner::availablePlanners);

  m.def("place_loiter", &placeLoiter, py::arg("map"), py::arg("x"), py::arg("y"),
        py::arg("direction") = LoiterDirection::kCounterClockwise,
        "the safe loiter about the cell centre containing (x, y) [m]; raises LoiterPlacementError");
  m.def("nearest_valid_loiter", &nearestValidLoiter, py::arg("map"), py::arg("x"), py::arg("y"),
        py::arg("direction") = LoiterDirection::kCounterClockwise,
        "the valid loiter whose centre is nearest to (x, y) [m], or None when the map has none");
}

}  // namespace stp::python
