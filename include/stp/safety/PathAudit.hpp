#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/safety/Loiter.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp {

/// What the audit found.
struct AuditReport {
  bool passed = false;
  std::size_t samples = 0;              ///< band checks made (path and both loiter circles)
  double minLowerMargin = 0.0;          ///< smallest z - D-(x, y) seen [m]
  double minUpperMargin = 0.0;          ///< smallest D+(x, y) - z seen [m]
  std::vector<std::string> violations;  ///< the first few problems, each naming where
};

/// An independent check of a planned path, written apart from the planner's own validity and
/// motion checks so that one's bug is not hidden by the other's: every `spacing` metres (and at
/// every segment boundary) the state must be strictly between D- and D+ of the map, each
/// segment's curvature within 1/R and flight-path angle within the climb and descent limits,
/// consecutive segments must join, the path must start on `start` and end on `goal` (position,
/// altitude and tangent heading in the loiter direction), and both loiter circles must lie inside
/// the band all the way round. Throws InvalidArgumentError for a non-positive spacing.
AuditReport auditFlightPath(const FlightPath& path, const Loiter& start, const Loiter& goal,
                            const SafetyMap& map, const DubinsAirplaneLimits& limits, double spacing = 1.0);

/// The same audit for a path replanned from a state part-way along an earlier path: it must start
/// exactly at `start` (1e-6 m, 1e-9 rad) instead of on a start circle.
AuditReport auditFlightPath(const FlightPath& path, const DubinsState& start, const Loiter& goal,
                            const SafetyMap& map, const DubinsAirplaneLimits& limits, double spacing = 1.0);

}  // namespace stp
