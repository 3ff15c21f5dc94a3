#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "stp/grid/ElevationGrid.hpp"
#include "stp/grid/Grid.hpp"
#include "stp/grid/TerrainEnvelope.hpp"
#include "stp/surfaces/SurfaceParameters.hpp"

namespace stp {

/// The halo [cells] that makes the safety layers of a rectangle exact: every layer value at a
/// cell depends only on the heights within this Chebyshev distance of it (and on which of those
/// cells are off the map). Derived in SafetyTiling.cpp from the stencils the layers are built
/// with; for the defaults at 10 m cells it is 19 (max clearance + loiter radius + about a cell).
/// Throws like SafetyMap's constructor for parameters out of their domain or a stencil over budget.
std::ptrdiff_t safetyLayerHalo(const SurfaceParameters& parameters, double cellSize);

/// All the layers of SafetyMap over one rectangle of the map, each with that rectangle's
/// georeference.
struct SafetyLayers {
  FloatGrid minSurface;      ///< D- [m]
  FloatGrid maxSurface;      ///< D+ [m]
  FloatGrid loiterFloor;     ///< H- [m]
  FloatGrid loiterCeiling;   ///< H+ [m]
  FloatGrid loiterAltitude;  ///< (H+ + H-) / 2 at valid loiter centres, NaN elsewhere [m]
  MaskGrid validLoiter;      ///< 1 at valid loiter centres, else 0
  std::size_t validLoiterCount = 0;
};

/// Index of a tile: column i (towards east) and row j (towards south) of the tile grid.
struct TileIndex {
  std::ptrdiff_t i = 0;
  std::ptrdiff_t j = 0;
};

/// Cuts a map into square tiles of `tileSize` cells (the last column and row of tiles may be
/// narrower) and computes the safety layers of any one tile from the heights of that tile plus
/// its halo (safetyLayerHalo), clipped to the map. The layers of a tile equal the same rectangle
/// of the whole-map layers (SafetyMap) bit for bit, whatever the tile size (smaller than the halo
/// or not dividing the map included) and the thread count: SafetyMap is itself this computation
/// with one tile covering the map. Memory: a few layers of the tile's window, nothing of the map.
class SafetyTiling {
 public:
  /// Throws InvalidArgumentError for parameters out of their domain or tileSize < 1, and
  /// ResourceLimitError when a clearance or the loiter radius spans more than 1024 cells.
  SafetyTiling(GridGeometry map, const SurfaceParameters& parameters, std::ptrdiff_t tileSize);

  const GridGeometry& map() const { return map_; }
  const SurfaceParameters& parameters() const { return parameters_; }
  std::ptrdiff_t tileSize() const { return tileSize_; }
  /// safetyLayerHalo(parameters, cell size) [cells].
  std::ptrdiff_t halo() const { return halo_; }

  /// Number of tile columns (i) and rows (j): ceil(map size / tile size).
  std::ptrdiff_t tileColumns() const { return tileColumns_; }
  std::ptrdiff_t tileRows() const { return tileRows_; }
  std::size_t tileCount() const {
    return static_cast<std::size_t>(tileColumns_) * static_cast<std::size_t>(tileRows_);
  }

  /// The cells of tile (i, j) in map cells. Throws OffMapError for an index off the tile grid.
  CellRect tile(TileIndex index) const;
  /// The tile grown by the halo on every side and clipped to the map: the heights that
  /// computeTile needs. Throws OffMapError for an index off the tile grid.
  CellRect window(TileIndex index) const;

  /// Working memory of computeTile kept from one tile to the next: the window layers and copies
  /// of one worker (one Scratch per thread; not shared). Reusing it spares a fresh allocation per
  /// tile, whose first touch can cost more than the arithmetic. It changes no result.
  class Scratch {
   public:
    Scratch();
    ~Scratch();
    Scratch(Scratch&&) noexcept;
    Scratch& operator=(Scratch&&) noexcept;

   private:
    friend class SafetyTiling;
    struct Buffers;
    std::unique_ptr<Buffers> buffers_;
  };

  /// The layers of tile `index` from `windowHeights`, the heights over window(index) (the
  /// georeference of subGeometry(map(), window(index)), as a windowed read returns it). Throws
  /// OffMapError for an index off the tile grid and InvalidArgumentError when the heights do
  /// not cover exactly that window (size, cell size, or origin off by more than 1e-6 cell).
  /// The same as computeTile(index, windowHeights, windowHeights).
  SafetyLayers computeTile(TileIndex index, const ElevationGrid& windowHeights) const;
  /// The same, working in `scratch`.
  SafetyLayers computeTile(TileIndex index, const ElevationGrid& windowHeights, Scratch& scratch) const;
  /// The layers of tile `index` from two terrains over window(index) that enclose the ground
  /// (TerrainEnvelope): the floor layers D- and H- from `upperHeights`, the ceiling layers D+ and
  /// H+ from `lowerHeights`, the valid loiters and their altitudes from those. Higher ground can only
  /// raise D- (and H-, a maximum of D-), lower ground can only lower D+ (and H+), so the band
  /// lies within the band of any ground between the two. Given the same grid twice, the layers of
  /// that one DEM. Throws as computeTile(index, windowHeights), for either terrain.
  SafetyLayers computeTile(TileIndex index, const ElevationGrid& upperHeights,
                           const ElevationGrid& lowerHeights, Scratch& scratch) const;

 private:
  void requireTile(TileIndex index) const;

  GridGeometry map_;
  SurfaceParameters parameters_;
  std::ptrdiff_t tileSize_ = 1;
  std::ptrdiff_t halo_ = 0;
  std::ptrdiff_t tileColumns_ = 1;
  std::ptrdiff_t tileRows_ = 1;
};

}  // namespace stp
