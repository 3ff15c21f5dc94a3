#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <utility>

#include "stp/Error.hpp"
#include "stp/grid/Grid.hpp"

namespace stp {

/// Height range and data coverage of an elevation layer.
struct ElevationStats {
  double minHeight = 0.0;       ///< lowest known height [m]; only meaningful when validCells > 0
  double maxHeight = 0.0;       ///< highest known height [m]
  std::size_t validCells = 0;   ///< cells with data
  std::size_t nodataCells = 0;  ///< cells without data (NaN)
  double nodataShare() const {
    const std::size_t total = validCells + nodataCells;
    return total == 0 ? 0.0 : static_cast<double>(nodataCells) / static_cast<double>(total);
  }
};

/// Terrain heights [m, in the DEM's vertical datum] on a north-up grid of square cells.
/// Unknown cells (nodata or NaN in the source) hold NaN. Immutable once built, so one grid
/// can be shared by any number of threads.
class ElevationGrid {
 public:
  /// Takes ownership of a height layer. Throws InvalidArgumentError on an infinite height
  /// (a float overflow or a nodata value that was not declared is never terrain).
  explicit ElevationGrid(FloatGrid heights) : heights_(std::move(heights)) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < heights_.size(); ++i) {
      const double h = heights_.data()[i];
      if (std::isnan(h)) {
        ++stats_.nodataCells;
        continue;
      }
      if (!std::isfinite(h)) {
        const GridGeometry& g = heights_.geometry();
        std::ostringstream message;
        message << "infinite height at cell (" << static_cast<std::ptrdiff_t>(i) % g.cols() << ", "
                << static_cast<std::ptrdiff_t>(i) / g.cols() << ")";
        throw InvalidArgumentError(message.str());
      }
      ++stats_.validCells;
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
    if (stats_.validCells > 0) {
      stats_.minHeight = lo;
      stats_.maxHeight = hi;
    }
  }

  const FloatGrid& heights() const { return heights_; }
  const GridGeometry& geometry() const { return heights_.geometry(); }
  const ElevationStats& stats() const { return stats_; }

  bool hasData(CellIndex cell) const { return !std::isnan(heights_.at(cell)); }

  /// Height of a cell [m]; throws OffMapError off the grid and NodataError on an unknown cell.
  double heightAt(CellIndex cell) const {
    const double h = heights_.at(cell);
    if (std::isnan(h)) {
      throw NodataError("cell (" + std::to_string(cell.col) + ", " + std::to_string(cell.row) +
                        ") has no data");
    }
    return h;
  }

  /// Bilinear height at world point (x, y) [m]; nullopt off the grid or next to unknown cells
  /// (see sampleBilinear for the edge convention).
  std::optional<double> tryHeight(double x, double y) const { return sampleBilinear(heights_, x, y); }

  /// Bilinear height at (x, y) [m]; throws OffMapError off the grid (or for non-finite input)
  /// and NodataError when a sample it needs has no data.
  double height(double x, double y) const {
    if (auto h = tryHeight(x, y)) return *h;
    std::ostringstream where;
    where.precision(12);
    where << "(" << x << ", " << y << ")";
    if (!std::isfinite(x) || !std::isfinite(y) || !geometry().contains(x, y)) {
      throw OffMapError("point " + where.str() + " is outside the elevation grid");
    }
    throw NodataError("height at " + where.str() + " depends on a cell without data");
  }

 private:
  FloatGrid heights_;
  ElevationStats stats_;
};

}  // namespace stp
