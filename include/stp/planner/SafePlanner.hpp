#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stp/Error.hpp"
#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/planner/PlanResult.hpp"
#include "stp/planner/PlannerKind.hpp"
#include "stp/safety/Loiter.hpp"
#include "stp/safety/LoiterPlacement.hpp"
#include "stp/sim/WindAwareLimits.hpp"
#include "stp/surfaces/SafetyMap.hpp"

/// The one header autopilot and ground-station code includes to plan: no OMPL, no GDAL.
namespace stp {

/// Tuning of the sampling-based planner. Lengths in metres.
struct PlannerOptions {
  PlannerKind planner = PlannerKind::kRrtStar;  ///< which planner (see PlannerKind)
  std::uint64_t seed = 1;  ///< same seed, same map, same query and an iteration budget: same path
  double goalBias = 0.05;  ///< probability of steering to a goal-circle state, in [0, 1]
  double range = 600.0;    ///< longest tree edge [m] (RRT's maximum distance), > 0
  /// N: discrete states per loiter circle and direction (start: N in the vehicle's direction;
  /// goal: N in each direction), >= 1.
  std::size_t circleStates = 16;
  /// The Dubins airplane construction for medium altitude changes that RRT* measures edges with
  /// (stp/dubins/README.md): the optimal one (default) or the paper's sub-optimal one.
  MediumAltitudeMode mediumAltitude = MediumAltitudeMode::kOptimal;
  /// M [m], >= 0: the vertical tracking margin. Paths are planned and certified in the band shrunk
  /// by M, D- + M < z < D+ - M (SafetyMap::shrunkBy), and start and goal loiters must be valid in
  /// it (their loiter altitude range H- + M .. H+ - M non-empty), so an aircraft that strays up to
  /// M above or below the path stays in the band. PlanResult's audit still measures against the
  /// unshrunk band: its margins are then at least M, and what exceeds M is to spare. 0: none.
  /// What M a flight needs is measured, not derived: for the default aircraft (AircraftParameters)
  /// with a wind envelope of 8 m/s, a control reserve of 0.2 and 1 m/s gusts, flight_benchmark
  /// --calibrate found the deepest excursion of M = 0 plans to be 7.3 m, so 8 m is recommended
  /// there (README, "Flown in closed loop"); another aircraft, wind or gust level needs its own run.
  double trackingMargin = 0.0;
  /// When set, the aircraft and the steady wind bound every path must be flyable in: the planner
  /// derives the wind-aware limits (deriveWindAwareLimits) and refuses Dubins limits or a map
  /// loiter radius less conservative than them (take both from the derived limits).
  std::optional<WindEnvelope> windEnvelope = std::nullopt;
};

/// What a planning query may spend.
struct PlanBudget {
  double seconds = 5.0;           ///< wall-clock limit [s], > 0
  std::size_t maxIterations = 0;  ///< 0 = no iteration limit (RRT*-family planners only)
  /// Return as soon as one safe path exists (as found: before the default planners cut its
  /// detours and shorten it locally).
  bool stopAtFirstSolution = false;
};

/// Lets another thread stop a running plan(); plan() then returns promptly with kCancelled, or
/// kSolved when a safe path already exists.
class CancellationToken {
 public:
  CancellationToken() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  void cancel() const { flag_->store(true); }
  bool cancelled() const { return flag_->load(); }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

/// Optional observers of a query.
struct PlanCallbacks {
  /// Called on the planning thread each time a shorter safe path is found (any-time refinement);
  /// the path has passed the audit.
  std::function<void(const FlightPath& path, double lengthMetres)> onImprovedSolution;
  std::optional<CancellationToken> cancellation;
};

/// Plans safe paths over one SafetyMap (paper Sec. V): from a start loiter circle (or a state on
/// a previously planned path) to a goal loiter circle, through the band between D- and D+, with
/// the Dubins airplane limits. Every returned path begins on the start circle, ends on the goal
/// circle, stays strictly inside the band along its whole length (certified, see BandCertifier)
/// and has passed an independent audit; the goal circle itself is safe, so the aircraft can
/// circle there indefinitely (and replan meanwhile). With a tracking margin M the band planned in
/// is the one shrunk by M (PlannerOptions::trackingMargin); the audit measures against map()'s.
///
/// plan() is const and may run concurrently on several threads over one planner or over several
/// planners that share one map: the map is read-only after construction and every query builds its
/// own OMPL objects, so concurrent queries neither race (ThreadSanitizer, .ci/tsan) nor change each
/// other's answers (tests/concurrency). The library never prints: constructing the first SafePlanner sets
/// OMPL's console log level to LOG_NONE (call ompl::msg::setLogLevel afterwards to change it).
class SafePlanner {
 public:
  /// Throws InvalidArgumentError for a null map, bad limits (see DubinsAirplane), bad options
  /// (a negative or non-finite tracking margin, a wind envelope deriveWindAwareLimits refuses),
  /// a turn radius larger than the map's loiter radius (the loiter could not be flown), or, with
  /// a wind envelope, limits or a map loiter radius less conservative than the derived ones.
  SafePlanner(std::shared_ptr<const SafetyMap> map, const DubinsAirplaneLimits& limits,
              PlannerOptions options = {});
  ~SafePlanner();
  SafePlanner(SafePlanner&&) noexcept;
  SafePlanner& operator=(SafePlanner&&) noexcept;

  /// The map as given: its band is the one the audit measures against.
  const SafetyMap& map() const;
  /// The band paths are planned and certified in: map() shrunk by the tracking margin (map() itself
  /// when the margin is 0).
  const SafetyMap& planningMap() const;
  const DubinsAirplaneLimits& limits() const;
  const PlannerOptions& options() const;
  /// The limits derived from options().windEnvelope (nullopt without one).
  const std::optional<WindAwareLimits>& windAwareLimits() const;

  /// stp::placeLoiter on planningMap(): the safe loiter about the cell centre containing (x, y)
  /// [m], at the automatic loiter altitude (H+ + H-) / 2 of the shrunk band. Throws
  /// LoiterPlacementError (off the map, unknown terrain nearby, band too narrow, with the tracking
  /// margin when there is one; with the nearest valid centre) and InvalidArgumentError for
  /// non-finite input.
  Loiter makeLoiter(double x, double y, LoiterDirection direction) const;

  /// Plans from a start loiter (built by makeLoiter) to a goal loiter (either direction may be
  /// joined). Never throws for planning outcomes; throws InvalidArgumentError for a bad budget.
  [[nodiscard]] PlanResult plan(const Loiter& start, const Loiter& goal, const PlanBudget& budget = {},
                                const PlanCallbacks& callbacks = {}) const;

  /// Replanning from a state part-way along a flown path (it must be inside the planning band).
  [[nodiscard]] PlanResult plan(const DubinsState& start, const Loiter& goal, const PlanBudget& budget = {},
                                const PlanCallbacks& callbacks = {}) const;

  /// The planners' names (toString of each of kPlannerKinds), as `stp plan --planner` takes them.
  static std::vector<std::string> availablePlanners();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stp
