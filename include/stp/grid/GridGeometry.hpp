#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

#include "stp/Error.hpp"

namespace stp {

/// Integer cell address: column (towards east) and row (towards south), both from 0.
struct CellIndex {
  std::ptrdiff_t col = 0;
  std::ptrdiff_t row = 0;
  friend bool operator==(CellIndex a, CellIndex b) { return a.col == b.col && a.row == b.row; }
};

/// Axis-aligned rectangle in world coordinates [m].
struct Bounds {
  double minX = 0.0;
  double minY = 0.0;
  double maxX = 0.0;
  double maxY = 0.0;
  double width() const { return maxX - minX; }
  double height() const { return maxY - minY; }
  bool contains(double x, double y) const { return x >= minX && x <= maxX && y >= minY && y <= maxY; }
};

/// Georeference of a north-up grid with square cells, the layout GDAL reads.
///
/// Conventions (one set for every layer of the project):
/// - (originX, originY) is the *corner*: the west edge of column 0 and the north edge of row 0.
/// - Column c grows towards east, row r towards south; cells are cellSize x cellSize metres.
/// - The value of cell (c, r) is a sample at its *centre*
///   x = originX + (c + 0.5) cellSize, y = originY - (r + 0.5) cellSize.
/// - Storage is row-major: index = r * cols + c (row 0 is the northern row).
/// - The CRS is kept as WKT (empty only for grids built in memory without one).
class GridGeometry {
 public:
  GridGeometry() = default;

  /// Throws InvalidArgumentError on a non-positive or non-finite cell size, a non-finite
  /// origin, or a size below 1 x 1.
  GridGeometry(double originX, double originY, double cellSize, std::ptrdiff_t cols, std::ptrdiff_t rows,
               std::string crsWkt = {})
      : originX_(originX),
        originY_(originY),
        cellSize_(cellSize),
        cols_(cols),
        rows_(rows),
        crsWkt_(std::move(crsWkt)) {
    if (!std::isfinite(originX) || !std::isfinite(originY)) {
      throw InvalidArgumentError("grid origin must be finite");
    }
    if (!std::isfinite(cellSize) || cellSize <= 0.0) {
      throw InvalidArgumentError("grid cell size must be finite and positive, got " +
                                 std::to_string(cellSize));
    }
    if (cols < 1 || rows < 1) {
      throw InvalidArgumentError("grid needs at least 1 x 1 cells, got " + std::to_string(cols) + " x " +
                                 std::to_string(rows));
    }
  }

  double originX() const { return originX_; }
  double originY() const { return originY_; }
  /// Edge length of a cell [m].
  double cellSize() const { return cellSize_; }
  std::ptrdiff_t cols() const { return cols_; }
  std::ptrdiff_t rows() const { return rows_; }
  std::size_t cellCount() const { return static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_); }
  const std::string& crsWkt() const { return crsWkt_; }

  /// Outer edges of the grid [m] (corners, not centres).
  Bounds bounds() const {
    return {originX_, originY_ - static_cast<double>(rows_) * cellSize_,
            originX_ + static_cast<double>(cols_) * cellSize_, originY_};
  }
  /// Centre of the grid [m].
  double centreX() const { return originX_ + 0.5 * static_cast<double>(cols_) * cellSize_; }
  double centreY() const { return originY_ - 0.5 * static_cast<double>(rows_) * cellSize_; }

  bool contains(CellIndex cell) const {
    return cell.col >= 0 && cell.row >= 0 && cell.col < cols_ && cell.row < rows_;
  }
  /// Whether (x, y) [m] lies within the outer edges (edges included).
  bool contains(double x, double y) const { return bounds().contains(x, y); }

  std::size_t linearIndex(CellIndex cell) const {
    return static_cast<std::size_t>(cell.row) * static_cast<std::size_t>(cols_) +
           static_cast<std::size_t>(cell.col);
  }

  /// Centre of a cell in world coordinates [m]. The cell need not be on the grid.
  double cellCentreX(std::ptrdiff_t col) const {
    return originX_ + (static_cast<double>(col) + 0.5) * cellSize_;
  }
  double cellCentreY(std::ptrdiff_t row) const {
    return originY_ - (static_cast<double>(row) + 0.5) * cellSize_;
  }

  /// Continuous cell coordinates of a world point: integer values are cell centres.
  double fractionalCol(double x) const { return (x - originX_) / cellSize_ - 0.5; }
  double fractionalRow(double y) const { return (originY_ - y) / cellSize_ - 0.5; }

  /// The cell whose square contains (x, y) [m]; nullopt off the grid or for non-finite input.
  /// A point on the boundary between two cells belongs to the east / south one, except on the
  /// grid's outer east and south edges, which belong to the last column / row.
  std::optional<CellIndex> cellAt(double x, double y) const {
    if (!std::isfinite(x) || !std::isfinite(y) || !contains(x, y)) return std::nullopt;
    auto col = static_cast<std::ptrdiff_t>(std::floor((x - originX_) / cellSize_));
    auto row = static_cast<std::ptrdiff_t>(std::floor((originY_ - y) / cellSize_));
    if (col >= cols_) col = cols_ - 1;
    if (row >= rows_) row = rows_ - 1;
    return CellIndex{col, row};
  }

  /// Same grid (origin, cell size, size; the CRS text is compared too).
  friend bool operator==(const GridGeometry& a, const GridGeometry& b) {
    return a.originX_ == b.originX_ && a.originY_ == b.originY_ && a.cellSize_ == b.cellSize_ &&
           a.cols_ == b.cols_ && a.rows_ == b.rows_ && a.crsWkt_ == b.crsWkt_;
  }
  friend bool operator!=(const GridGeometry& a, const GridGeometry& b) { return !(a == b); }

 private:
  double originX_ = 0.0;
  double originY_ = 0.0;
  double cellSize_ = 1.0;
  std::ptrdiff_t cols_ = 1;
  std::ptrdiff_t rows_ = 1;
  std::string crsWkt_;
};

/// A rectangle of cells of a grid: columns [col, col + cols) and rows [row, row + rows).
struct CellRect {
  std::ptrdiff_t col = 0;
  std::ptrdiff_t row = 0;
  std::ptrdiff_t cols = 0;
  std::ptrdiff_t rows = 0;
  std::size_t cellCount() const { return static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows); }
  friend bool operator==(const CellRect& a, const CellRect& b) {
    return a.col == b.col && a.row == b.row && a.cols == b.cols && a.rows == b.rows;
  }
  friend bool operator!=(const CellRect& a, const CellRect& b) { return !(a == b); }
};

/// The georeference of a rectangle of `map`'s cells (same cell size and CRS). Throws
/// InvalidArgumentError when the rectangle is empty or not inside the map.
inline GridGeometry subGeometry(const GridGeometry& map, const CellRect& rect) {
  if (rect.cols < 1 || rect.rows < 1 || rect.col < 0 || rect.row < 0 || rect.col + rect.cols > map.cols() ||
      rect.row + rect.rows > map.rows()) {
    throw InvalidArgumentError("cell rectangle (" + std::to_string(rect.col) + ", " +
                               std::to_string(rect.row) + ") + " + std::to_string(rect.cols) + " x " +
                               std::to_string(rect.rows) + " is not inside the " +
                               std::to_string(map.cols()) + " x " + std::to_string(map.rows()) + " grid");
  }
  if (rect.cols == map.cols() && rect.rows == map.rows()) return map;
  const double g = map.cellSize();
  return GridGeometry(map.originX() + static_cast<double>(rect.col) * g,
                      map.originY() - static_cast<double>(rect.row) * g, g, rect.cols, rect.rows,
                      map.crsWkt());
}

}  // namespace stp
