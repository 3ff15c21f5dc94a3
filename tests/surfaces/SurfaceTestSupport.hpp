#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "stp/grid/ElevationGrid.hpp"
#include "stp/grid/SyntheticTerrain.hpp"

namespace stp::test {

/// A grid in a local metric frame with `cols` x `rows` cells of `cellSize` metres, centred far
/// from the origin like a real projected CRS.
inline GridGeometry localGeometry(long cols, long rows, double cellSize) {
  return GridGeometry(600000.0, 200000.0, cellSize, cols, rows);
}

/// Rough random terrain: a random walk of heights with slopes up to `maxStep` metres per cell
/// plus a few nodata holes (`holeShare` of the cells), fixed seed.
inline ElevationGrid randomTerrain(long cols, long rows, double cellSize, std::uint32_t seed, double maxStep,
                                   double holeShare) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(-maxStep, maxStep);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  FloatGrid heights(localGeometry(cols, rows, cellSize));
  for (long r = 0; r < rows; ++r) {
    for (long c = 0; c < cols; ++c) {
      double base = 1500.0;
      if (c > 0 && r > 0) {
        base = 0.5 * (heights(c - 1, r) + heights(c, r - 1));
      } else if (c > 0) {
        base = heights(c - 1, r);
      } else if (r > 0) {
        base = heights(c, r - 1);
      }
      if (std::isnan(base)) base = 1500.0;
      heights(c, r) = static_cast<float>(base + step(rng));
    }
  }
  for (long r = 0; r < rows; ++r) {
    for (long c = 0; c < cols; ++c) {
      if (unit(rng) < holeShare) heights(c, r) = std::numeric_limits<float>::quiet_NaN();
    }
  }
  return ElevationGrid(std::move(heights));
}

/// Largest |a - b| over cells where both are known; counts cells where exactly one is NaN.
struct LayerDifference {
  double maxAbs = 0.0;
  std::size_t nanMismatches = 0;
  std::size_t compared = 0;
};

inline LayerDifference compareLayers(const FloatGrid& a, const FloatGrid& b) {
  LayerDifference out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const float x = a.data()[i];
    const float y = b.data()[i];
    if (std::isnan(x) != std::isnan(y)) {
      ++out.nanMismatches;
      continue;
    }
    if (std::isnan(x)) continue;
    ++out.compared;
    out.maxAbs = std::max(out.maxAbs, std::abs(static_cast<double>(x) - static_cast<double>(y)));
  }
  return out;
}

/// A sub-grid (window) of a DEM, keeping the georeference of the window.
inline ElevationGrid window(const ElevationGrid& dem, long c0, long r0, long cols, long rows) {
  const GridGeometry& g = dem.geometry();
  GridGeometry sub(g.originX() + static_cast<double>(c0) * g.cellSize(),
                   g.originY() - static_cast<double>(r0) * g.cellSize(), g.cellSize(), cols, rows,
                   g.crsWkt());
  FloatGrid heights(sub);
  for (long r = 0; r < rows; ++r) {
    for (long c = 0; c < cols; ++c) heights(c, r) = dem.heights()(c0 + c, r0 + r);
  }
  return ElevationGrid(std::move(heights));
}

/// The same heights on a grid with another cell size (for the parameter sweep).
inline ElevationGrid withCellSize(const ElevationGrid& dem, double cellSize) {
  const GridGeometry& g = dem.geometry();
  return ElevationGrid(
      FloatGrid(GridGeometry(g.originX(), g.originY(), cellSize, g.cols(), g.rows(), g.crsWkt()),
                dem.heights().values()));
}

}  // namespace stp::test
