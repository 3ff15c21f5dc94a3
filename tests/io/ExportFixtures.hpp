#pragma once

// The fixed mission of the export tests: tests/support/MixedPath.hpp placed near the LV03 origin.

#include "stp/io/GeoTiff.hpp"
#include "stp/io/MissionExport.hpp"
#include "support/MixedPath.hpp"

namespace stp::test {

inline MissionDescription lv03Mission() {
  MissionDescription mission;
  mission.path = mixedPath();
  mission.start = loiterThrough(mission.path.startState(), LoiterDirection::kCounterClockwise);
  mission.goal = loiterThrough(mission.path.endState(), LoiterDirection::kClockwise);
  mission.limits = {kRadius, 0.15, 0.15};
  mission.homeHeight = 820.0;
  mission.source = "test.tif";
  mission.waypoints = chordWaypoints(mission.path, 2.0);
  mission.waypointTolerance = 2.0;
  return mission;
}

/// A 20 x 20 km LV03 grid around the origin (only its CRS and centre matter to the exports).
inline GridGeometry lv03Geometry() {
  return GridGeometry(590000.0, 210000.0, 10.0, 2000, 2000, crsWktFromDefinition("EPSG:21781"));
}

}  // namespace stp::test
