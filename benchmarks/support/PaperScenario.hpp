#pragma once

// The paper's planning experiment (Sec. VI-C) on one DEM, shared by the benchmark binaries:
// start centre = map centre + (0.4 W, -0.35 H), goal centre = map centre + (-0.4 W, 0.4 H), each
// snapped to the nearest valid loiter centre (counter-clockwise; the goal may be joined either
// way), over the library's default safety layers.

#include <memory>
#include <string>

#include "BenchmarkDems.hpp"
#include "stp/Error.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/safety/LoiterPlacement.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp::bench {

struct PaperScenario {
  std::string name;  ///< the DEM's file stem
  std::shared_ptr<const SafetyMap> map;
  Loiter start;
  Loiter goal;
};

/// Throws stp::Error subclasses for an unreadable DEM and InvalidArgumentError when the map has
/// no valid loiter centre.
inline PaperScenario makePaperScenario(const std::string& path) {
  auto map = std::make_shared<const SafetyMap>(readElevationGrid(path), SurfaceParameters{});
  const GridGeometry& g = map->geometry();
  const Bounds b = g.bounds();
  const auto snap = [&](double x, double y) {
    const auto loiter = nearestValidLoiter(*map, x, y, LoiterDirection::kCounterClockwise);
    if (!loiter) throw InvalidArgumentError(path + ": no valid loiter centre");
    return *loiter;
  };
  const Loiter start = snap(g.centreX() + 0.4 * b.width(), g.centreY() - 0.35 * b.height());
  const Loiter goal = snap(g.centreX() - 0.4 * b.width(), g.centreY() + 0.4 * b.height());
  return {demName(path), std::move(map), start, goal};
}

}  // namespace stp::bench
