#pragma once

#include <cstdint>
#include <string>
#include <variant>

#include "stp/Heading.hpp"
#include "stp/grid/ElevationGrid.hpp"

/// Analytic and procedural terrains for tests, benchmarks and the demo. Each shape is a height
/// function h(dx, dy) [m] of the offset (dx east, dy north) [m] from the grid centre, so its
/// offset surfaces are known in closed form wherever the shape allows.
namespace stp {

/// h = height.
struct FlatTerrain {
  double height = 1000.0;
};

/// A plane of constant slope: h = heightAtCentre + tan(slope) * (offset along uphillHeading).
struct InclinedPlane {
  double heightAtCentre = 1000.0;
  double slope = 20.0 * kPi / 180.0;  ///< inclination [rad] (default 20 deg), in [0, pi/2)
  double uphillHeading = 0.0;         ///< direction of steepest ascent [rad, from east, counter-clockwise]
};

/// A circular cone peak at the centre on a flat plain: h = max(baseHeight, peakHeight - tan(slope) r).
struct Cone {
  double baseHeight = 1000.0;
  double peakHeight = 1400.0;
  double slope = 30.0 * kPi / 180.0;  ///< flank inclination [rad] (default 30 deg), in (0, pi/2)
};

/// A straight V-shaped valley through the centre: h = floorHeight + tan(sideSlope) * (distance to axis).
struct VValley {
  double floorHeight = 1000.0;
  double sideSlope = 30.0 * kPi / 180.0;  ///< flank inclination [rad] (default 30 deg), in [0, pi/2)
  double axisHeading = kPi / 2.0;         ///< direction of the valley axis [rad]; default runs north-south
};

/// A vertical cliff along the north-south line dx = stepOffset: lowHeight west of it,
/// highHeight from it eastwards.
struct VerticalStep {
  double lowHeight = 1000.0;
  double highHeight = 1200.0;
  double stepOffset = 0.0;  ///< easting of the cliff relative to the centre [m]
};

/// A seeded procedural alpine landscape: meandering flat-floored valleys between ridged
/// mountains, with flanks well beyond a fixed-wing climb angle. The same seed gives the same
/// heights, bit for bit, on the same platform.
struct AlpineTerrain {
  std::uint64_t seed = 1;
  double valleyFloorHeight = 1500.0;  ///< [m]
  double relief = 1100.0;             ///< typical ridge height above the valley floors [m]
};

using TerrainShape = std::variant<FlatTerrain, InclinedPlane, Cone, VValley, VerticalStep, AlpineTerrain>;

/// Height [m] of a shape at offset (dx, dy) [m] from the grid centre. Throws
/// InvalidArgumentError on parameters outside their documented range.
double terrainHeight(const TerrainShape& shape, double dx, double dy);

/// Samples a shape at every cell centre of `geometry` (values rounded to float32), placed about
/// the grid's centre.
ElevationGrid makeTerrain(const GridGeometry& geometry, const TerrainShape& shape);

/// The cells `cells` of makeTerrain(map, shape), bit for bit, on subGeometry(map, cells): a tile
/// of a terrain too large to hold whole. Throws InvalidArgumentError when `cells` is empty or not
/// inside the map.
ElevationGrid makeTerrain(const GridGeometry& map, const TerrainShape& shape, const CellRect& cells);

}  // namespace stp
