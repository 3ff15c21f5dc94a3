#pragma once

#include <utility>

#include "stp/Error.hpp"
#include "stp/grid/ElevationGrid.hpp"

namespace stp {

/// Two terrains on one grid that enclose the true ground: the bilinear terrain through `upper`
/// lies at or above it everywhere, the one through `lower` at or below it. What a conservative
/// resampling gives (readReprojectedElevation): the floor layers (D-, H-) are computed from
/// `upper`, which can only raise them, and the ceiling layers (D+, H+) from `lower`, which can only
/// lower them (SafetyMap). An exact DEM is the envelope whose two terrains are the same grid.
struct TerrainEnvelope {
  ElevationGrid upper;  ///< heights [m] at or above the ground about each cell centre
  ElevationGrid lower;  ///< heights [m] at or below it, on the same grid

  /// Throws InvalidArgumentError when the two grids differ in origin, cell size, size or CRS.
  TerrainEnvelope(ElevationGrid upperTerrain, ElevationGrid lowerTerrain)
      : upper(std::move(upperTerrain)), lower(std::move(lowerTerrain)) {
    requireSameGrid(upper, lower);
  }

  const GridGeometry& geometry() const { return upper.geometry(); }

  /// Throws InvalidArgumentError unless `a` and `b` share one georeference (origin, cell size,
  /// size and CRS text).
  static void requireSameGrid(const ElevationGrid& a, const ElevationGrid& b) {
    if (a.geometry() != b.geometry()) {
      throw InvalidArgumentError(
          "the upper and lower terrains of an envelope must lie on the same grid (origin, cell size, size "
          "and CRS)");
    }
  }
};

}  // namespace stp
