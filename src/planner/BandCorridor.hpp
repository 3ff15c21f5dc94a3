#pragma once

// Private to src/planner: a coarse corridor through the altitude band that guides the search for
// a first path. It is a hint, never a safety argument: every path the planner hands out is made
// of certified motions whether or not it follows the corridor.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "stp/dubins/DubinsState.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp::detail {

/// The band D- < z < D+ on blocks of k x k map cells: per block the altitudes that are inside
/// the band at every cell centre of the block (max D-, min D+), or none. Built once per map.
class CoarseBand {
 public:
  /// Blocks of about `blockSize` [m] (a whole number of cells, at least one).
  CoarseBand(const SafetyMap& map, double blockSize);

  std::ptrdiff_t cols() const { return cols_; }
  std::ptrdiff_t rows() const { return rows_; }
  double blockSize() const { return blockSize_; }
  std::size_t index(std::ptrdiff_t col, std::ptrdiff_t row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(col);
  }
  /// Centre of a block in map coordinates [m] (the centroid of its cell centres).
  double centreX(std::ptrdiff_t col) const;
  double centreY(std::ptrdiff_t row) const;
  /// The block holding (x, y), clamped onto the grid.
  std::size_t blockAt(double x, double y) const;
  /// Band altitudes of a block [m]; floor >= ceiling where the band is absent or unknown.
  float floor(std::size_t block) const { return floor_[block]; }
  float ceiling(std::size_t block) const { return ceiling_[block]; }

 private:
  std::ptrdiff_t cellsPerBlock_;
  std::ptrdiff_t cols_;
  std::ptrdiff_t rows_;
  double blockSize_;
  double originX_;  // centre of block (0, 0)
  double originY_;
  std::vector<float> floor_;
  std::vector<float> ceiling_;
};

/// A* over the blocks (8-neighbourhood, horizontal length as cost) from the block of `from` to
/// the block of `to`, carrying the interval of altitudes reachable within the climb and descent
/// gradients (tan of the angle limits) and inside each block's band; a block is entered only
/// while that interval is not empty. The start and goal blocks themselves are not required to
/// hold the band (the loiter circles are checked elsewhere). Returns the block centres from start
/// to goal with an altitude profile that keeps the gradients and the blocks' bands, and headings
/// along the corridor; nullopt when no corridor exists at this resolution. The search keeps the
/// first interval that reaches a block, so it can miss corridors that only a different
/// altitude opens: that costs guidance, never safety.
std::optional<std::vector<DubinsState>> findCorridor(const CoarseBand& band, const DubinsState& from,
                                                     const DubinsState& to, double climbGradient,
                                                     double descentGradient);

}  // namespace stp::detail
