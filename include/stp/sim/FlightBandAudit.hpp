#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "stp/sim/FlightSimulation.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp {

/// Where a flown track first left the altitude band.
struct BandExit {
  double time = 0.0;                                   ///< [s] of the first sample outside
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m], map frame
  bool onGoalLoiter = false;                           ///< the reference was on the goal loiter
  /// Which way it left: below D- (too close to the terrain), above D+, or over terrain the map
  /// does not know (off the map or nodata), which counts as outside.
  enum class Side { kBelow, kAbove, kUnknownTerrain } side = Side::kBelow;
};

/// How a flown track sat in the altitude band D- < z < D+ of a SafetyMap (the unshrunk band: the
/// one the safety layers define, whatever tracking margin the path was planned with).
struct FlightBandReport {
  std::size_t samples = 0;                 ///< samples audited
  std::size_t samplesOutside = 0;          ///< samples with z <= D-, z >= D+ or unknown terrain below
  std::size_t samplesOutsideOnLoiter = 0;  ///< those of them while the reference was on the goal loiter
  /// min over the samples of z - D- and of D+ - z [m] (over the samples with known terrain;
  /// negative: outside). Path and goal loiter apart, by where the reference was.
  double minLowerMarginOnPath = 0.0;
  double minUpperMarginOnPath = 0.0;
  double minLowerMarginOnLoiter = 0.0;
  double minUpperMarginOnLoiter = 0.0;
  /// Largest depth outside the band [m]: max over the samples of D- - z and z - D+ (0 when the
  /// track never left it; unknown-terrain samples count in samplesOutside only).
  double worstExcursion = 0.0;
  std::optional<BandExit> firstExit;  ///< none: every sample strictly inside

  bool stayedInBand() const { return samplesOutside == 0; }
  bool stayedInBandOnPath() const { return samplesOutside == samplesOutsideOnLoiter; }
  bool stayedInBandOnLoiter() const { return samplesOutsideOnLoiter == 0; }
  double minLowerMargin() const;
  double minUpperMargin() const;
};

/// Audits every sample of a flight (FlightLog::samples, one per simulation step) against the band
/// of `map`, interpolated bilinearly as the planner's certifier does (SafetyMap::tryMinSurface,
/// tryMaxSurface). The check is at the samples: at 50 Hz and 15 m/s they are 0.3 m apart, where
/// the band changes by at most its slope times 0.3 m. Throws InvalidArgumentError for an empty
/// flight. Margins over a part the flight did not fly (e.g. no goal loiter samples) are +inf.
FlightBandReport auditFlightInBand(const SafetyMap& map, const std::vector<FlightSample>& samples);

}  // namespace stp
