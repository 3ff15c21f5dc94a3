#pragma once

// Private to src/sim: how the closed-loop runners (simulateFlight, simulateMission) log a step.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "stp/sim/Aircraft.hpp"
#include "stp/sim/FlightSimulation.hpp"
#include "stp/sim/PathGuidance.hpp"
#include "stp/tracking/PathTracker.hpp"

namespace stp::detail {

/// The log sample of one step at `time` [s]: the aircraft's state, what the tracker reported for
/// it, the command guidance holds and the wind acting on it.
inline FlightSample flightSample(double time, const AircraftState& state, const TrackingUpdate& update,
                                 const GuidanceOutput& held, const Eigen::Vector3d& wind) {
  FlightSample sample;
  sample.time = time;
  sample.position = state.position;
  const TrackingReference& ref = update.reference;
  sample.reference = Eigen::Vector3d(ref.position[0], ref.position[1], ref.position[2]);
  sample.arcLength = ref.arcLength;
  sample.onGoalLoiter = ref.onGoalLoiter;
  sample.crossTrackError = update.crossTrackError;
  sample.alongTrackError = update.alongTrackError;
  sample.verticalError = update.altitudeError;
  sample.heading = state.heading;
  sample.bank = state.bank;
  sample.bankCommand = held.command.bank;
  sample.bankSaturated = held.bankSaturated;
  sample.airspeed = state.airspeed;
  sample.climbRate = state.climbRate;
  sample.climbRateCommand = held.command.climbRate;
  sample.climbSaturated = held.climbSaturated;
  sample.wind = wind;
  return sample;
}

/// Adds `sample` to the summary's worst figures (on the path or on the goal loiter, by where the
/// reference is) and makes its time the flight's duration so far.
inline void addToSummary(FlightSummary& summary, const FlightSample& sample) {
  const double crossTrack = std::fabs(sample.crossTrackError);
  const double vertical = std::fabs(sample.verticalError);
  if (sample.onGoalLoiter) {
    summary.maxCrossTrackOnLoiter = std::max(summary.maxCrossTrackOnLoiter, crossTrack);
    summary.maxVerticalOnLoiter = std::max(summary.maxVerticalOnLoiter, vertical);
  } else {
    summary.maxCrossTrackOnPath = std::max(summary.maxCrossTrackOnPath, crossTrack);
    summary.maxVerticalOnPath = std::max(summary.maxVerticalOnPath, vertical);
  }
  summary.maxAbsBank = std::max(summary.maxAbsBank, std::fabs(sample.bank));
  if (sample.bankSaturated) ++summary.bankSaturatedSamples;
  if (sample.climbSaturated) ++summary.climbSaturatedSamples;
  summary.duration = sample.time;
}

}  // namespace stp::detail
