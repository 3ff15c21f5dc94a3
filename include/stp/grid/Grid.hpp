#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stp/Error.hpp"
#include "stp/grid/GridGeometry.hpp"

namespace stp {

/// A georeferenced layer: one value per cell of a GridGeometry, row-major and contiguous so that
/// kernels can stream rows (`row(r)` points at `cols()` consecutive values).
///
/// Float layers (heights, offset surfaces) mark "unknown" with NaN and nothing else: a source
/// nodata value is turned into NaN when it is read, so every consumer tests one thing.
template <typename T>
class Grid {
 public:
  Grid() = default;

  /// A layer filled with `fill`.
  explicit Grid(GridGeometry geometry, T fill = T{})
      : geometry_(std::move(geometry)), values_(geometry_.cellCount(), fill) {}

  /// A layer over existing values; throws InvalidArgumentError when the count does not match.
  Grid(GridGeometry geometry, std::vector<T> values)
      : geometry_(std::move(geometry)), values_(std::move(values)) {
    if (values_.size() != geometry_.cellCount()) {
      throw InvalidArgumentError("grid of " + std::to_string(geometry_.cols()) + " x " +
                                 std::to_string(geometry_.rows()) + " cells given " +
                                 std::to_string(values_.size()) + " values");
    }
  }

  const GridGeometry& geometry() const { return geometry_; }

  /// Gives the layer another geometry (place and size) and keeps its storage: scratch memory for
  /// a sequence of windows, which then costs no fresh allocation. Values of the cells that remain
  /// are left as they were (in row-major order, so meaningless when the width changes), new cells
  /// hold T{}.
  void reshape(GridGeometry geometry) {
    geometry_ = std::move(geometry);
    values_.resize(geometry_.cellCount());
  }

  std::ptrdiff_t cols() const { return geometry_.cols(); }
  std::ptrdiff_t rows() const { return geometry_.rows(); }
  std::size_t size() const { return values_.size(); }

  /// Unchecked access for hot loops; (col, row) must be on the grid.
  T operator()(std::ptrdiff_t col, std::ptrdiff_t row) const { return values_[index(col, row)]; }
  T& operator()(std::ptrdiff_t col, std::ptrdiff_t row) { return values_[index(col, row)]; }

  /// Checked access; throws OffMapError naming the cell.
  T at(CellIndex cell) const {
    requireOnGrid(cell);
    return values_[geometry_.linearIndex(cell)];
  }

  const T* row(std::ptrdiff_t r) const { return values_.data() + index(0, r); }
  T* row(std::ptrdiff_t r) { return values_.data() + index(0, r); }
  const T* data() const { return values_.data(); }
  T* data() { return values_.data(); }
  const std::vector<T>& values() const { return values_; }

  void requireOnGrid(CellIndex cell) const {
    if (!geometry_.contains(cell)) {
      throw OffMapError("cell (" + std::to_string(cell.col) + ", " + std::to_string(cell.row) +
                        ") is outside the " + std::to_string(cols()) + " x " + std::to_string(rows()) +
                        " grid");
    }
  }

 private:
  std::size_t index(std::ptrdiff_t col, std::ptrdiff_t row) const {
    return geometry_.linearIndex(CellIndex{col, row});
  }

  GridGeometry geometry_;
  std::vector<T> values_;
};

using FloatGrid = Grid<float>;
/// 0/1 masks (valid loiter centres, nodata), written to GeoTIFF as uint8.
using MaskGrid = Grid<std::uint8_t>;

/// Bilinear interpolation of a float layer at world point (x, y) [m] between cell centres.
///
/// Inside the outer half cell along the grid edges the interpolation is clamped to the edge
/// samples (constant across the edge, as GDAL's bilinear resampling does). Returns nullopt when
/// (x, y) is off the grid or not finite, or when any of the (up to) four samples it weighs is
/// NaN: a value next to unknown ground is unknown, even at zero weight.
inline std::optional<double> sampleBilinear(const FloatGrid& grid, double x, double y) {
  const GridGeometry& g = grid.geometry();
  if (!std::isfinite(x) || !std::isfinite(y) || !g.contains(x, y)) return std::nullopt;
  auto clampedCell = [](double fractional, std::ptrdiff_t count, std::ptrdiff_t& lower, double& weight) {
    const double maxStart = static_cast<double>(count > 1 ? count - 2 : 0);
    double start = std::floor(fractional);
    if (start < 0.0) start = 0.0;
    if (start > maxStart) start = maxStart;
    lower = static_cast<std::ptrdiff_t>(start);
    weight = count > 1 ? std::clamp(fractional - start, 0.0, 1.0) : 0.0;
  };
  std::ptrdiff_t c0 = 0;
  std::ptrdiff_t r0 = 0;
  double wx = 0.0;
  double wy = 0.0;
  clampedCell(g.fractionalCol(x), g.cols(), c0, wx);
  clampedCell(g.fractionalRow(y), g.rows(), r0, wy);
  const std::ptrdiff_t c1 = g.cols() > 1 ? c0 + 1 : c0;
  const std::ptrdiff_t r1 = g.rows() > 1 ? r0 + 1 : r0;
  const double v00 = grid(c0, r0);
  const double v10 = grid(c1, r0);
  const double v01 = grid(c0, r1);
  const double v11 = grid(c1, r1);
  if (std::isnan(v00) || std::isnan(v10) || std::isnan(v01) || std::isnan(v11)) return std::nullopt;
  const double north = v00 + wx * (v10 - v00);
  const double south = v01 + wx * (v11 - v01);
  return north + wy * (south - north);
}

/// The values of a rectangle of a layer on the georeference `geometry` (rect's size: the place of
/// the rectangle in a larger map, which a window's own origin may carry only up to rounding).
/// Throws InvalidArgumentError when the rectangle is empty, not inside the layer, or not of
/// geometry's size.
template <typename T>
Grid<T> cropGrid(const Grid<T>& layer, const CellRect& rect, const GridGeometry& geometry) {
  subGeometry(layer.geometry(), rect);  // checks the rectangle
  if (geometry.cols() != rect.cols || geometry.rows() != rect.rows) {
    throw InvalidArgumentError("a " + std::to_string(rect.cols) + " x " + std::to_string(rect.rows) +
                               " crop cannot take a " + std::to_string(geometry.cols()) + " x " +
                               std::to_string(geometry.rows()) + " georeference");
  }
  Grid<T> out(geometry);
  for (std::ptrdiff_t r = 0; r < rect.rows; ++r) {
    const T* in = layer.row(rect.row + r) + rect.col;
    std::copy(in, in + rect.cols, out.row(r));
  }
  return out;
}

/// The same rectangle of a layer, with subGeometry's georeference.
template <typename T>
Grid<T> cropGrid(const Grid<T>& layer, const CellRect& rect) {
  return cropGrid(layer, rect, subGeometry(layer.geometry(), rect));
}

}  // namespace stp
