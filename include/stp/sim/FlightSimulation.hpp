#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "stp/path/FlightPath.hpp"
#include "stp/safety/Loiter.hpp"
#include "stp/sim/Aircraft.hpp"
#include "stp/sim/PathGuidance.hpp"
#include "stp/sim/WindModel.hpp"
#include "stp/tracking/PathTracker.hpp"

namespace stp {

/// How simulateFlight flies. Units: s.
struct FlightSimulationOptions {
  double step = 0.02;  ///< integration step dt [s], in (0, 0.1]: 50 Hz by default
  /// Guidance runs every this many steps (>= 1), on that step's reference, and its command is
  /// held in between (the tracker measures every step, for the log). 1 (the default): at the
  /// integration rate, as a flight controller's guidance runs on the latest reference; 5 at
  /// 50 Hz: the paper's 10 Hz reference with the command held.
  std::size_t stepsPerGuidanceUpdate = 1;
  /// Turns [>= 0] flown on the goal loiter after the path: the flight ends when the reference's
  /// arc length reaches path length + turns * 2 pi R.
  double goalLoiterTurns = 3.0;
  /// The longest flight [s]: a flight that has not ended by then stops with completed = false.
  /// 0 (the default): 2 * (that arc length) / (V - |steady wind|) + 60 s, twice the time the
  /// reference needs at the slowest ground speed.
  double maxDuration = 0.0;
  /// Feed-forward preview, in units of the inner loop's time constant (>= 0; 0: the values at
  /// the reference point p, as the paper's reference sends them). Guidance gets the reference at p
  /// but with the blended curvature taken curvaturePreview * tau_phi * |v_g| further along the path
  /// and the flight-path angle slopePreview * tau_h * |v_g| further, so the bank and the climb
  /// rate, which lag their commands by about tau, arrive when the path needs them. The climb rate
  /// follows a step of the path's slope (between legs) with a first-order lag: without preview
  /// the altitude falls behind by tau_h times the step (4.5 m from -8.6 to +8.6 deg at 15 m/s),
  /// which a climb at the aircraft's limit cannot win back; with a preview of one tau_h the climb
  /// starts early and the error is about e^-1 of that, split before and after the step. The
  /// curvature blend (PathTrackerOptions::blendLength) already leads by half its length, so half a
  /// roll time constant more is enough; a whole one turns in too early at the turns' entries.
  /// FlightSimulationTest compares the errors with and without preview.
  double curvaturePreview = 0.5;
  /// Guidance measures the ground velocity (as an autopilot's GNSS does, gusts included) and uses
  /// it for the course and ground speed; false: it uses the air velocity plus the steady wind.
  bool measuredGroundVelocity = true;
  double slopePreview = 1.0;
  PathGuidanceOptions guidance;
  /// The reference's options; its airspeed is replaced by the aircraft's cruise airspeed.
  PathTrackerOptions tracker;
  /// The state at time 0; none (the default): at the path's start, in trim for it (see
  /// simulateFlight).
  std::optional<AircraftState> initialState;
};

/// One logged instant: the state and what guidance saw and commanded at time `time`.
struct FlightSample {
  double time = 0.0;                                    ///< [s] since the start
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   ///< the aircraft's true position [m], map frame
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();  ///< the reference point p [m]
  double arcLength = 0.0;                               ///< the reference's arc length [m]
  bool onGoalLoiter = false;                            ///< the reference is past the path's end
  double crossTrackError = 0.0;   ///< signed horizontal offset across the path [m], + left (TrackingUpdate)
  double alongTrackError = 0.0;   ///< [m], TrackingUpdate
  double verticalError = 0.0;     ///< aircraft altitude minus the path's [m], + above
  double heading = 0.0;           ///< air-relative heading [rad]
  double bank = 0.0;              ///< [rad], + left
  double bankCommand = 0.0;       ///< the saturated command held at this instant [rad]
  bool bankSaturated = false;     ///< guidance asked for more than maxBank (PathGuidance)
  double airspeed = 0.0;          ///< [m/s]
  double climbRate = 0.0;         ///< air-relative [m/s]
  double climbRateCommand = 0.0;  ///< the saturated command held at this instant [m/s]
  bool climbSaturated = false;    ///< guidance asked for more than the climb or sink rate
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();  ///< the air's velocity here and now [m/s] (steady + gusts)
};

/// Worst figures of a flight, on the path and on the goal loiter separately (by the reference).
struct FlightSummary {
  bool completed = false;              ///< the flight reached its end before maxDuration
  double duration = 0.0;               ///< [s]
  double pathEndTime = 0.0;            ///< [s] when the reference passed the path's end (duration if never)
  double maxCrossTrackOnPath = 0.0;    ///< max |cross-track error| [m] while the reference is on the path
  double maxVerticalOnPath = 0.0;      ///< max |vertical error| [m]
  double maxCrossTrackOnLoiter = 0.0;  ///< the same on the goal loiter
  double maxVerticalOnLoiter = 0.0;
  double maxAbsBank = 0.0;               ///< [rad]
  std::size_t bankSaturatedSamples = 0;  ///< samples where guidance asked for more than maxBank
  std::size_t climbSaturatedSamples = 0;
};

struct FlightLog {
  std::vector<FlightSample> samples;  ///< one per step, from time 0 to the end
  FlightSummary summary;
};

/// Flies `path` and then `goal` (a PathTracker with the goal loiter; the path must end on it) with
/// PathGuidance on a FixedWingModel of `aircraft` in the wind `wind` (WindModel: steady + seeded
/// gusts; guidance knows the steady part only), integrating with a fixed step. Each step: the
/// tracker's update at the true position (no sensor error), guidance's command (every
/// stepsPerGuidanceUpdate steps, held in between; with the feed-forward preview of the options),
/// a log sample, one RK4 step of the aircraft in
/// the wind sampled at the step's start, the wind advanced. Deterministic: the same inputs (and
/// wind seed) give bit-identical logs.
///
/// Default initial state: at the path's start position, cruise airspeed, in trim for the path
/// there: the air-relative heading crabbed into the steady wind so that the ground track runs
/// along the path's tangent (heading = chi_p - asin(w_perp / V_h)), and the bank and climb rate at
/// guidance's (saturated) command for that state, so a flight that starts on the path has no
/// start-up transient.
///
/// Throws InvalidArgumentError for invalid aircraft parameters, wind parameters or options (step
/// outside (0, 0.1] or above the aircraft's smallest time constant, stepsPerGuidanceUpdate 0,
/// negative or non-finite goalLoiterTurns, maxDuration or preview), a path, loiter or tracker
/// options PathTracker refuses (its windows must be shorter than pi times the smallest turn
/// radius: shorten forwardWindow for radii below 35 m), a steady horizontal wind at or above the
/// airspeed, or an initial state FixedWingModel refuses.
FlightLog simulateFlight(const FlightPath& path, const Loiter& goal, const AircraftParameters& aircraft,
                         const WindParameters& wind, const FlightSimulationOptions& options = {});

}  // namespace stp
