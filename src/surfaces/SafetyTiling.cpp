#include "stp/surfaces/SafetyTiling.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "SurfaceKernels.hpp"

namespace stp {

// Why the halo makes a tile exact.
//
// Every layer is a chain of stages of one form: out(c) = reduce over the offsets v of a fixed
// stencil S of in(c + v) (+ a weight w(v)), where in(c + v) is replaced by one fill value when
// c + v is off the map or NaN, and the reduction is a max or a min (SurfaceKernels.hpp). So out(c)
// reads `in` only within the stencil's reach e = max |dx|, |dy| over S (Chebyshev distance), and
// the stages are:
//   D-  samples: arcs(d_min)                        e- = reach(arcs(d_min))
//       bilinear: 3x3 max, arcs(d_min), 3x3 max     e- = 1 + reach(arcs(d_min)) + 1
//   D+  arcs(d_max) (far-corner kernel if bilinear) e+ = reach(arcs+(d_max))
//   H-  the loiter test set (disk or ring) on D-    eL = reach(disk or ring of R)
//   H+  the same set on D+                          eL
//   valid loiter, loiter altitude: cell by cell from H- and H+ (reach 0).
// Reaches of chained stages add (the Minkowski sum of the stencils reaches exactly the sum along
// an axis), so H- at c depends on the heights within eL + e-, H+ within eL + e+, and every layer
// within  halo = eL + max(e-, e+)  (about (d_max + R) / g + 1 with the far-corner ceiling; the
// bilinear floor's two 3x3 maxima are the "+2" that can make e- the larger one when d_min is
// close to d_max).
//
// Run the same chain on a window W of the map (the tile grown by the halo, clipped to the map).
// A side of W that lies on the map edge is padded with the fill exactly as the whole map is
// there; an inner side is padded with the fill too, which is wrong, but a stage's output is then
// wrong only within its reach of that side. After stages of reaches e1 ... ek the values are
// exact at every cell at least e1 + ... + ek from each inner side; the tile is `halo` from them,
// so all its layers read exactly the values the whole map reads, nodata holes and map edges
// included (a hole inside the window is the same fill as on the whole map; one outside the window
// is farther than the halo and cannot matter).
//
// Equal inputs give equal bits: the max-plus kernel applies the same offsets in the same order to
// every output cell whatever its column in the grid; the running extrema (large loiter stencils)
// split rows into blocks aligned to the grid's column 0, so their order of comparison depends on
// the window, but a max or min of a set of floats is order-free unless the set holds a NaN (none:
// replaced by the fill) or both +0 and -0 (none: their inputs D-/D+ are sums h + w with w >= +0,
// which are never -0). Rows go to threads whole, so the thread count changes nothing either.

namespace {

std::string rectText(const CellRect& rect) {
  return "(" + std::to_string(rect.col) + ", " + std::to_string(rect.row) + ") + " +
         std::to_string(rect.cols) + " x " + std::to_string(rect.rows);
}

/// The heights over the window, with the tiling's georeference for it (a copy only when the
/// caller's grid differs from it in the last bits of the origin or in the CRS text).
ElevationGrid onGeometry(const ElevationGrid& heights, const GridGeometry& expected) {
  return ElevationGrid(FloatGrid(expected, heights.heights().values()));
}

}  // namespace

std::ptrdiff_t safetyLayerHalo(const SurfaceParameters& parameters, double cellSize) {
  const SurfaceParameters& p = parameters;
  p.validate();
  if (!std::isfinite(cellSize) || cellSize <= 0.0) {
    throw InvalidArgumentError("cell size must be finite and positive, got " + std::to_string(cellSize));
  }
  // The same checks, in the same order, as before any work on a whole map.
  detail::requireStencilBudget(p.maxClearance, cellSize, "maximum clearance");
  detail::requireStencilBudget(p.loiterRadius, cellSize, "loiter radius");
  const bool bilinear = p.terrain == TerrainModel::kBilinear;
  const std::ptrdiff_t floorReach =
      detail::reach(detail::clearanceArcs(p.minClearance, cellSize, false, p.terrain)) + (bilinear ? 2 : 0);
  const std::ptrdiff_t ceilingReach =
      detail::reach(detail::clearanceArcs(p.maxClearance, cellSize, true, p.terrain));
  const std::ptrdiff_t loiterReach =
      detail::reach(detail::loiterStencil(p.loiterRadius, cellSize, p.loiterTest));
  return loiterReach + std::max(floorReach, ceilingReach);
}

SafetyTiling::SafetyTiling(GridGeometry map, const SurfaceParameters& parameters, std::ptrdiff_t tileSize)
    : map_(std::move(map)), parameters_(parameters), tileSize_(tileSize) {
  halo_ = safetyLayerHalo(parameters_, map_.cellSize());
  if (tileSize < 1)
    throw InvalidArgumentError("tile size must be at least 1 cell, got " + std::to_string(tileSize));
  tileColumns_ = (map_.cols() + tileSize - 1) / tileSize;
  tileRows_ = (map_.rows() + tileSize - 1) / tileSize;
}

void SafetyTiling::requireTile(TileIndex index) const {
  if (index.i < 0 || index.j < 0 || index.i >= tileColumns_ || index.j >= tileRows_) {
    throw OffMapError("tile (" + std::to_string(index.i) + ", " + std::to_string(index.j) +
                      ") is outside the " + std::to_string(tileColumns_) + " x " + std::to_string(tileRows_) +
                      " tile grid");
  }
}

CellRect SafetyTiling::tile(TileIndex index) const {
  requireTile(index);
  CellRect rect;
  rect.col = index.i * tileSize_;
  rect.row = index.j * tileSize_;
  rect.cols = std::min(tileSize_, map_.cols() - rect.col);
  rect.rows = std::min(tileSize_, map_.rows() - rect.row);
  return rect;
}

CellRect SafetyTiling::window(TileIndex index) const {
  const CellRect t = tile(index);
  const std::ptrdiff_t c0 = std::max<std::ptrdiff_t>(0, t.col - halo_);
  const std::ptrdiff_t r0 = std::max<std::ptrdiff_t>(0, t.row - halo_);
  const std::ptrdiff_t c1 = std::min(map_.cols(), t.col + t.cols + halo_);
  const std::ptrdiff_t r1 = std::min(map_.rows(), t.row + t.rows + halo_);
  return CellRect{c0, r0, c1 - c0, r1 - r0};
}

struct SafetyTiling::Scratch::Buffers {
  detail::Workspace workspace;
  FloatGrid minSurface;
  FloatGrid maxSurface;
  FloatGrid loiterFloor;
  FloatGrid loiterCeiling;
};

SafetyTiling::Scratch::Scratch() : buffers_(std::make_unique<Buffers>()) {}
SafetyTiling::Scratch::~Scratch() = default;
SafetyTiling::Scratch::Scratch(Scratch&&) noexcept = default;
SafetyTiling::Scratch& SafetyTiling::Scratch::operator=(Scratch&&) noexcept = default;

SafetyLayers SafetyTiling::computeTile(TileIndex index, const ElevationGrid& windowHeights) const {
  Scratch scratch;
  return computeTile(index, windowHeights, scratch);
}

SafetyLayers SafetyTiling::computeTile(TileIndex index, const ElevationGrid& windowHeights,
                                       Scratch& scratch) const {
  return computeTile(index, windowHeights, windowHeights, scratch);
}

namespace {

/// `heights` on `expected`'s georeference: itself, or a copy (`copied`) when it differs in the last
/// bits of the origin or in the CRS text. Throws when it does not cover the window.
const ElevationGrid& onWindow(const ElevationGrid& heights, const GridGeometry& expected, TileIndex index,
                              const CellRect& windowRect, std::optional<ElevationGrid>& copied) {
  const GridGeometry& given = heights.geometry();
  const double g = expected.cellSize();
  if (given.cols() != expected.cols() || given.rows() != expected.rows() ||
      std::abs(given.cellSize() - g) > 1e-9 * g ||
      std::abs(given.originX() - expected.originX()) > 1e-6 * g ||
      std::abs(given.originY() - expected.originY()) > 1e-6 * g) {
    throw InvalidArgumentError("heights for tile (" + std::to_string(index.i) + ", " +
                               std::to_string(index.j) + ") must cover its window " + rectText(windowRect) +
                               " of the map, got " + std::to_string(given.cols()) + " x " +
                               std::to_string(given.rows()) + " cells at another place or cell size");
  }
  if (given == expected) return heights;
  copied = onGeometry(heights, expected);
  return *copied;
}

}  // namespace

SafetyLayers SafetyTiling::computeTile(TileIndex index, const ElevationGrid& upperHeights,
                                       const ElevationGrid& lowerHeights, Scratch& scratch) const {
  const CellRect tileRect = tile(index);
  const CellRect windowRect = window(index);
  const GridGeometry expected = subGeometry(map_, windowRect);
  std::optional<ElevationGrid> upperCopy;
  std::optional<ElevationGrid> lowerCopy;
  const ElevationGrid& upper = onWindow(upperHeights, expected, index, windowRect, upperCopy);
  const ElevationGrid& lower =
      &lowerHeights == &upperHeights ? upper : onWindow(lowerHeights, expected, index, windowRect, lowerCopy);

  // One workspace for every kernel, and its intermediate layer becomes the loiter altitude of a
  // whole map: only the kept layers touch fresh memory (a first touch costs more than the
  // arithmetic here).
  const SurfaceParameters& p = parameters_;
  Scratch::Buffers& b = *scratch.buffers_;
  detail::Workspace& workspace = b.workspace;
  workspace.layer.reshape(expected);
  detail::offsetSurface(upper, p.minClearance, false, p.mapEdge, p.terrain, p.threads, b.minSurface,
                        workspace);
  detail::offsetSurface(lower, p.maxClearance, true, p.mapEdge, p.terrain, p.threads, b.maxSurface,
                        workspace);
  detail::loiterSurface(b.minSurface, p.loiterRadius, p.mapEdge, p.loiterTest, p.threads,
                        detail::Reduction::kMax, b.loiterFloor, workspace);
  detail::loiterSurface(b.maxSurface, p.loiterRadius, p.mapEdge, p.loiterTest, p.threads,
                        detail::Reduction::kMin, b.loiterCeiling, workspace);
  SafetyLayers out;
  if (windowRect == tileRect) {
    // The window is the tile (a whole map): its layers are the result.
    out.minSurface = std::move(b.minSurface);
    out.maxSurface = std::move(b.maxSurface);
    out.loiterFloor = std::move(b.loiterFloor);
    out.loiterCeiling = std::move(b.loiterCeiling);
    out.loiterAltitude = std::move(workspace.layer);
    out.validLoiter = MaskGrid(expected, 0);
  } else {
    // Only the tile is exact: cut it out before the cell-by-cell layers, which then cost the tile.
    const CellRect inner{tileRect.col - windowRect.col, tileRect.row - windowRect.row, tileRect.cols,
                         tileRect.rows};
    const GridGeometry tileGeometry = subGeometry(map_, tileRect);
    out.minSurface = cropGrid(b.minSurface, inner, tileGeometry);
    out.maxSurface = cropGrid(b.maxSurface, inner, tileGeometry);
    out.loiterFloor = cropGrid(b.loiterFloor, inner, tileGeometry);
    out.loiterCeiling = cropGrid(b.loiterCeiling, inner, tileGeometry);
    out.loiterAltitude = FloatGrid(tileGeometry);
    out.validLoiter = MaskGrid(tileGeometry, 0);
  }
  out.validLoiterCount =
      detail::markLoiterCentres(out.loiterFloor, out.loiterCeiling, out.loiterAltitude, out.validLoiter);
  return out;
}

}  // namespace stp
