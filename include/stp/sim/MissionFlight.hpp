#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "stp/path/FlightPath.hpp"
#include "stp/path/PathSamples.hpp"
#include "stp/safety/Loiter.hpp"
#include "stp/sim/Aircraft.hpp"
#include "stp/sim/FlightSimulation.hpp"
#include "stp/sim/PathGuidance.hpp"
#include "stp/sim/WindModel.hpp"
#include "stp/tracking/PathTracker.hpp"

namespace stp {

/// A waypoint mission as an autopilot holds it after `mission.plan` is uploaded: NAV_WAYPOINT
/// items at `waypoints`, then NAV_LOITER_UNLIM on `goal` (its centre, radius and direction).
/// Positions [m] in the map frame of stp/Heading.hpp (x east, y north, z up).
struct WaypointMission {
  std::vector<Eigen::Vector3d> waypoints;  ///< >= 2, each at least 1 um (horizontally) from the last
  Loiter goal;                             ///< flown after the last waypoint

  /// The mission of bandSafeWaypoints / chordWaypoints' waypoints (x, y, z of each), which is
  /// what the exported mission files hold (MissionExport.hpp), and the path's goal loiter.
  static WaypointMission fromSamples(const std::vector<PathSample>& waypoints, const Loiter& goal);

  /// Throws InvalidArgumentError, naming the item, for fewer than two waypoints, a non-finite
  /// coordinate, a waypoint within 1 um horizontally of the one before it (a repeated item: no
  /// course to fly between them), or a goal loiter whose radius is not finite and positive or
  /// whose centre or altitude is not finite.
  void validate() const;
};

/// How a waypoint follower switches from the leg it flies (the chord from waypoint i to i + 1)
/// to the next one, or from the last leg to the goal loiter.
struct LegSwitchOptions {
  /// Turn anticipation, as L1- and NPFG-based fixed-wing autopilots do it (PX4's fixed-wing
  /// position controller, ArduPlane's L1 controller): switch when the along-track distance to
  /// the waypoint falls below d = R_turn tan(dchi / 2), with dchi the course change at the waypoint
  /// (to the next chord, or to the goal circle's tangent there) and R_turn = v_g^2 / (g tan(maxBank))
  /// the turn radius at the bank limit and the current horizontal ground speed v_g. d is where a
  /// turn of radius R_turn that joins both legs begins (its tangent point on the incoming leg).
  /// This models the geometry those autopilots aim at; their own switch distances are heuristics
  /// of that (bounded by their L1 distance or NPFG's track-error boundary). false: no anticipation.
  bool turnAnticipation = true;
  /// Acceptance radius [m] >= 0 (NAV_WAYPOINT param 2): switch when the horizontal distance to the
  /// waypoint falls below it. 0 (what the exported mission writes): only the anticipation and
  /// the passing rule below. Whatever the options, a follower that passes a waypoint (its
  /// along-track position beyond the waypoint, the line through it perpendicular to the leg:
  /// ArduPlane's "past the finish line") switches, so a leg is never flown beyond its end.
  double acceptanceRadius = 0.0;
  /// The anticipation distance is capped at this share of the shorter of the two legs [0, 1], so
  /// a short leg is still flown: where the cap binds the turn starts later and cuts less. The
  /// chords of a planned path turn by less than their own length needs (bandSafeWaypoints: a few
  /// tens of degrees per chord), so the cap does not bind on them.
  double maxAnticipationShare = 0.5;
};

/// How simulateMission flies. Units: s, m.
struct MissionFlightOptions {
  double step = 0.02;                      ///< integration step dt [s], in (0, 0.1]
  std::size_t stepsPerGuidanceUpdate = 1;  ///< as FlightSimulationOptions (>= 1)
  /// Turns [>= 0] flown on the goal loiter after the last waypoint: the flight ends when the
  /// loiter's reference has gone turns * 2 pi R round it.
  double goalLoiterTurns = 3.0;
  /// The longest flight [s]; 0: 2 * (chords' length + the loiter turns) / (V - |steady wind|) + 60 s.
  double maxDuration = 0.0;
  bool measuredGroundVelocity = true;  ///< as FlightSimulationOptions
  PathGuidanceOptions guidance;
  /// The goal loiter's reference (PathTracker); its airspeed is replaced by the aircraft's.
  PathTrackerOptions loiterTracker;
  LegSwitchOptions switching;
  /// The state at time 0; none: at the first waypoint, crabbed into the steady wind so that the
  /// ground track runs along the first chord, bank and climb rate at guidance's command there.
  std::optional<AircraftState> initialState;
};

/// One leg switch of a mission flight.
struct LegSwitch {
  double time = 0.0;                                   ///< [s]
  std::size_t fromLeg = 0;                             ///< the leg left (see MissionFlightLog::legs)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< the aircraft's [m]
  double distanceToGo = 0.0;  ///< along-track distance to the waypoint left [m] (< 0: passed)
  double anticipation = 0.0;  ///< the turn-anticipation distance d at the switch [m] (0 without)
  double courseChange = 0.0;  ///< |dchi| at the waypoint [rad]
};

/// What simulateMission flew: the FlightLog of simulateFlight (so FlightBandAudit, flight.csv and
/// the pictures take it unchanged) and the legs.
///
/// The samples' errors are measured against what the follower flies at that instant, not against
/// the planned path: on leg i the chord from waypoint i to i + 1 (crossTrackError: the signed
/// horizontal offset from the chord's line, + left; reference: the point of the chord at the
/// along-track position, clamped to the chord, with alongTrackError the rest; verticalError:
/// altitude minus the chord's altitude profile there), on the goal loiter the loiter's reference
/// (PathTracker). arcLength: the chords' horizontal-and-vertical length flown up to the reference
/// point, then on round the loiter. onGoalLoiter: the follower flies the goal loiter.
/// horizontalDistanceToPath measures the same flight against the planned path.
struct MissionFlightLog {
  FlightLog flight;
  /// Per sample: the leg flown, i for the chord from waypoint i to i + 1, waypoints.size() - 1 for
  /// the goal loiter.
  std::vector<std::size_t> legs;
  std::vector<LegSwitch> switches;  ///< in order; the last one onto the goal loiter
};

/// The turn-anticipation distance R tan(dchi / 2) [m] for a course change `courseChange` [rad]
/// (its magnitude, in [0, pi)) and a turn radius `turnRadius` [m] >= 0. Throws InvalidArgumentError.
double turnAnticipationDistance(double courseChange, double turnRadius);

/// How far inside the corner [m] a turn of radius `turnRadius` tangent to both legs passes the
/// waypoint: R (1 / cos(dchi / 2) - 1), the distance from the waypoint to the arc's midpoint: the
/// follower's corner cut if it turned at R_turn from the switch point. Its roll response (the
/// bank lags its command by about tau_phi) starts the turn about v_g tau_phi later, which moves
/// the arc that far along the incoming leg: the cut is smaller, by at most v_g tau_phi sin(dchi / 2)
/// (MissionFlightTest: within it for course changes of 10 to 120 deg at the defaults; beyond,
/// the roll-out at the end of the turn adds to the shortfall).
/// Same arguments and errors as turnAnticipationDistance.
double turnCornerCut(double courseChange, double turnRadius);

/// The follower's documented error bound [m] about a waypoint where the course changes by
/// `courseChange` [rad, in [0, pi)], at horizontal ground speed `groundSpeed` [m/s] > 0:
///     E = R_turn (1 / cos(dchi / 2) - 1) + v_g sin(dchi) (tau_phi + c(zeta) P / (2 pi)),
/// R_turn = v_g^2 / (g tan(maxBank)). The first term is the corner cut inside (turnCornerCut); the
/// second bounds how far the track crosses the outgoing leg to the outside: after the switch the
/// aircraft heads off the new leg at v_g sin(dchi), which NPFG's linearised response (period P,
/// damping zeta: PathGuidanceOptions) turns into an overshoot of at most that rate / (2 pi / P)
/// times c(zeta) = exp(-zeta atan(sqrt(1 - zeta^2) / zeta) / sqrt(1 - zeta^2)) (0.42 at 0.8),
/// and the roll lag adds the rate times tau_phi: an estimate by superposing the two linear
/// effects, not a proof. In still air a flown mission stays within its waypoint tolerance plus
/// the largest E of its waypoints of the path the waypoints were taken from (inside: the chord's
/// distance to the path plus the cut; outside: the crossing), as MissionFlightTest measures on
/// Dubins airplane paths at tolerances of 0.5 to 5 m; gusts and wind errors come on top. Throws
/// InvalidArgumentError for invalid parameters or a course change or ground speed outside its domain.
double waypointFollowerErrorBound(double courseChange, double groundSpeed, const AircraftParameters& aircraft,
                                  const PathGuidanceOptions& guidance = {});

/// Flies `mission` as an autopilot's waypoint follower does: the chord from waypoint i to i + 1 by
/// PathGuidance's NPFG law on the chord's line (curvature 0, no feed-forward: the turns at the
/// waypoints come from the leg switch and the feedback), its altitude linear along the chord
/// between the two waypoints' altitudes (as PX4 and ArduPlane interpolate along a leg), its line
/// continued before the chord's start, where an anticipated switch puts the aircraft (so chords
/// of one slope, a helix's, give one continuous altitude profile), held at its end, through
/// PathGuidance's vertical loop (the chord's slope as its feed-forward, no preview); legs switched by
/// `options.switching`; after the last waypoint the goal loiter (its PathTracker reference from the point of
/// the circle nearest the aircraft at the switch, as simulateFlight flies it) for options.goalLoiterTurns.
/// Same aircraft, wind and integration as simulateFlight (FixedWingModel, RK4, the wind held over each step,
/// guidance knowing only the steady wind); deterministic.
///
/// Throws InvalidArgumentError for an invalid mission (WaypointMission::validate), invalid
/// aircraft or wind parameters, options outside their domains (as simulateFlight's; acceptance
/// radius negative or not finite, maxAnticipationShare outside [0, 1]), a steady wind at or above
/// the airspeed, a goal loiter PathTracker refuses with options.loiterTracker (its windows must be
/// shorter than pi times the radius), or an initial state FixedWingModel refuses.
MissionFlightLog simulateMission(const WaypointMission& mission, const AircraftParameters& aircraft,
                                 const WindParameters& wind, const MissionFlightOptions& options = {});

/// Per sample of `samples` (in time order), the horizontal distance [m] of the flown position to
/// the planned `path` and then its `goal` loiter: the horizontal distance to the reference point
/// of a PathTracker that follows the samples (the closest point within its progress window,
/// PathTrackerOptions `tracker`). Throws what PathTracker throws.
std::vector<double> horizontalDistanceToPath(const FlightPath& path, const Loiter& goal,
                                             const std::vector<FlightSample>& samples,
                                             const PathTrackerOptions& tracker = {});

}  // namespace stp
