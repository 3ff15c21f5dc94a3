#include "stp/sim/FlightBandAudit.hpp"

#include <algorithm>
#include <limits>

#include "stp/Error.hpp"

namespace stp {

double FlightBandReport::minLowerMargin() const {
  return std::min(minLowerMarginOnPath, minLowerMarginOnLoiter);
}

double FlightBandReport::minUpperMargin() const {
  return std::min(minUpperMarginOnPath, minUpperMarginOnLoiter);
}

FlightBandReport auditFlightInBand(const SafetyMap& map, const std::vector<FlightSample>& samples) {
  if (samples.empty()) throw InvalidArgumentError("auditFlightInBand: the flight has no samples");
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  FlightBandReport report;
  report.samples = samples.size();
  report.minLowerMarginOnPath = report.minUpperMarginOnPath = kInfinity;
  report.minLowerMarginOnLoiter = report.minUpperMarginOnLoiter = kInfinity;
  for (const FlightSample& sample : samples) {
    const Eigen::Vector3d& p = sample.position;
    const std::optional<double> lower = map.tryMinSurface(p.x(), p.y());
    const std::optional<double> upper = map.tryMaxSurface(p.x(), p.y());
    std::optional<BandExit::Side> outside;
    if (!lower || !upper) {
      outside = BandExit::Side::kUnknownTerrain;
    } else {
      const double below = p.z() - *lower;
      const double above = *upper - p.z();
      double& lowerMargin = sample.onGoalLoiter ? report.minLowerMarginOnLoiter : report.minLowerMarginOnPath;
      double& upperMargin = sample.onGoalLoiter ? report.minUpperMarginOnLoiter : report.minUpperMarginOnPath;
      lowerMargin = std::min(lowerMargin, below);
      upperMargin = std::min(upperMargin, above);
      report.worstExcursion = std::max({report.worstExcursion, -below, -above});
      if (below <= 0.0) outside = BandExit::Side::kBelow;
      if (above <= 0.0) outside = BandExit::Side::kAbove;
    }
    if (!outside) continue;
    ++report.samplesOutside;
    if (sample.onGoalLoiter) ++report.samplesOutsideOnLoiter;
    if (!report.firstExit) report.firstExit = BandExit{sample.time, p, sample.onGoalLoiter, *outside};
  }
  return report;
}

}  // namespace stp
