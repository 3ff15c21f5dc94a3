#pragma once

#include <cstddef>
#include <optional>

#include "stp/grid/ElevationGrid.hpp"
#include "stp/grid/Grid.hpp"
#include "stp/grid/TerrainEnvelope.hpp"
#include "stp/surfaces/SafetyTiling.hpp"
#include "stp/surfaces/SurfaceParameters.hpp"

namespace stp {

/// The terrain safety layers of one DEM (paper Sec. III-B and IV): the offset collision
/// surfaces D- (min clearance) and D+ (max clearance), the horizontal offset surfaces H- (loiter
/// floor) and H+ (loiter ceiling), the valid loiter mask (Eq. valid_position, H+ > H-) and the
/// loiter altitude (H+ + H-) / 2 (Eq. safe_goal_position_surface).
///
/// Built once, immutable afterwards, and safe to share between threads (read-only after
/// construction: any number of threads and SafePlanner instances may query one map at once through
/// a shared_ptr<const SafetyMap>; tests/concurrency checks it under ThreadSanitizer, .ci/tsan).
/// Every query is allocation-free. All layers share the DEM's georeference; NaN marks an unknown value (never
/// returned by a query: queries answer with an optional or throw).
///
/// A state (x, y, z) is inside the altitude band when minSurface(x, y) < z < maxSurface(x, y)
/// (bilinear interpolation of D- / D+). Loiter circles are centred on cell centres; the loiter
/// itself (stp::Loiter, with its direction) is built by stp::placeLoiter (stp/safety/).
class SafetyMap {
 public:
  /// Throws InvalidArgumentError when `parameters` are out of their domain (see
  /// SurfaceParameters::validate) and ResourceLimitError when a clearance or the loiter radius
  /// spans more than 1024 cells.
  SafetyMap(const ElevationGrid& dem, const SurfaceParameters& parameters);

  /// The layers of a terrain known only between two bounds (a conservative reprojection,
  /// readReprojectedElevation): D- and H- from `upper`, D+ and H+ from `lower` (see
  /// SafetyTiling::computeTile), so that the band never reaches below the floor or above the
  /// ceiling of any ground between them. SafetyMap(dem, p) is SafetyMap(dem, dem, p). Throws
  /// InvalidArgumentError when the two grids differ in georeference, and as the constructor above.
  SafetyMap(const ElevationGrid& upper, const ElevationGrid& lower, const SurfaceParameters& parameters);
  SafetyMap(const TerrainEnvelope& terrain, const SurfaceParameters& parameters)
      : SafetyMap(terrain.upper, terrain.lower, parameters) {}

  const SurfaceParameters& parameters() const { return parameters_; }
  const GridGeometry& geometry() const { return minSurface_.geometry(); }

  /// D- [m]: NaN where unknown.
  const FloatGrid& minSurfaceLayer() const { return minSurface_; }
  /// D+ [m].
  const FloatGrid& maxSurfaceLayer() const { return maxSurface_; }
  /// H- [m]: the lowest altitude of a safe loiter circle about each cell centre.
  const FloatGrid& loiterFloorLayer() const { return loiterFloor_; }
  /// H+ [m]: the highest altitude of a safe loiter circle about each cell centre.
  const FloatGrid& loiterCeilingLayer() const { return loiterCeiling_; }
  /// (H+ + H-) / 2 [m] at valid loiter centres, NaN elsewhere.
  const FloatGrid& loiterAltitudeLayer() const { return loiterAltitude_; }
  /// 1 at valid loiter centres, else 0.
  const MaskGrid& validLoiterMask() const { return valid_; }

  std::size_t validLoiterCount() const { return validCount_; }
  /// Valid loiter centres over all cells of the grid, in [0, 1].
  double validLoiterShare() const {
    return static_cast<double>(validCount_) / static_cast<double>(valid_.size());
  }

  /// Whether a loiter circle of radius R about the centre of the cell containing (x, y) [m] is
  /// safe. False off the map and for non-finite input.
  bool isValidLoiterCentre(double x, double y) const;

  /// The cell containing (x, y) [m] when it is a valid loiter centre, else nullopt (also off the
  /// map and for non-finite input).
  std::optional<CellIndex> validLoiterCellAt(double x, double y) const;

  /// Altitude [m] of the loiter circle about the cell containing (x, y). Throws OffMapError off
  /// the map (or for non-finite input) and InvalidArgumentError when that cell is not a valid
  /// loiter centre.
  double loiterAltitude(double x, double y) const;

  /// The valid loiter cell whose centre is nearest to (x, y) [m] (Euclidean distance between cell
  /// centres and the point; any finite point, on or off the map), or nullopt when the map has none.
  /// Throws InvalidArgumentError for non-finite input.
  std::optional<CellIndex> nearestValidLoiterCell(double x, double y) const;

  /// Bilinear D- / D+ at (x, y) [m] (sampleBilinear's convention); nullopt off the map or next to
  /// an unknown value.
  std::optional<double> tryMinSurface(double x, double y) const { return sampleBilinear(minSurface_, x, y); }
  std::optional<double> tryMaxSurface(double x, double y) const { return sampleBilinear(maxSurface_, x, y); }

  /// Bilinear D- / D+ at (x, y) [m]. Throws OffMapError off the map (or for non-finite input) and
  /// NodataError when the value depends on an unknown cell.
  double minSurface(double x, double y) const;
  double maxSurface(double x, double y) const;

  /// The same map with its band shrunk vertically by `margin` [m] (a tracking margin): D- + M,
  /// D+ - M, H- + M and H+ - M, each stored value rounded towards the inside of the band so that
  /// it is never less conservative than the exact shift; the valid loiter mask (H+ - M > H- + M)
  /// and the loiter altitudes (their midpoint, as in the constructor) follow from the shifted
  /// layers. The parameters are this map's. NaN stays NaN. Costs a copy of the layers.
  /// Throws InvalidArgumentError for a negative or non-finite margin.
  SafetyMap shrunkBy(double margin) const;

 private:
  SafetyMap(const SurfaceParameters& parameters, SafetyLayers layers);
  double surfaceOrThrow(const FloatGrid& layer, double x, double y, const char* what) const;
  void updateLoiterCentres();

  SurfaceParameters parameters_;
  FloatGrid minSurface_;
  FloatGrid maxSurface_;
  FloatGrid loiterFloor_;
  FloatGrid loiterCeiling_;
  FloatGrid loiterAltitude_;
  MaskGrid valid_;
  std::size_t validCount_ = 0;
};

}  // namespace stp
