#pragma once

#include "stp/grid/ElevationGrid.hpp"
#include "stp/grid/Grid.hpp"
#include "stp/surfaces/SurfaceParameters.hpp"

namespace stp {

/// Which side of the altitude band an offset surface bounds.
enum class ClearanceBound {
  kFloor,    ///< D- : the aircraft must stay at or above it (distance to terrain >= d)
  kCeiling,  ///< D+ : the aircraft must stay at or below it (distance to terrain <= d)
};

/// Offset collision surface D_d (paper Def. "Offset Collision Surface", Eq. distance_surface):
/// for every cell centre m, the lowest height [m, the DEM's vertical datum] at which the
/// Euclidean distance to every terrain sample is at least `clearance` d [m]:
///   D_d(m) = max over samples m_j with |m - m_j| <= d of H(m_j) + sqrt(d^2 - |m - m_j|^2).
/// The result has the DEM's georeference; NaN marks unknown cells (see MapEdge):
/// - kFloor + kForbid: NaN where the disk of radius d reaches an off-map or nodata sample.
/// - kCeiling (either edge policy) and kFloor + kIgnore: the max over the known in-map samples;
///   NaN only where no known sample is within reach. For a ceiling this is a lower bound of the
///   true D+ whatever the unknown ground holds, hence safe.
/// With TerrainModel::kBilinear the surfaces are conservative for the bilinear terrain T through
/// the samples and for their own bilinear interpolation (what sampleBilinear returns):
/// - floor: L = M3(D_d(M3 H)), M3 the 3 x 3 maximum. Every bilinear patch lies in the box of its
///   square under its highest corner; the exact offset of those boxes at a cell centre is
///   D_d(M3 H) (the nearest point of a patch square to a lattice point is a lattice point), and the
///   outer M3 makes each layer value an upper bound of that offset over the four patches around
///   the cell, so that the bilinear interpolation of L, which is at least its lowest corner, is
///   an upper bound everywhere. Any (x, y, z) with z >= L(x, y) interpolated is at least d from T.
///   Margin on a plane of slope a with uphill direction phi: 2 g tan(a) (|cos phi| + |sin phi|)
///   in height, i.e. at most 2 sqrt(2) g sin(a) in clearance (about 20 m at g = 10 m, 45 deg).
/// - ceiling: the weights use the distance to the far corner of the square of half-width g about
///   each offset, so that every layer value is a lower bound of the sampled D+ over the four
///   patches around the cell and the interpolated ceiling never exceeds it; samples lie on T.
/// Throws InvalidArgumentError for a non-finite or non-positive clearance or threads < 1, and
/// ResourceLimitError when the clearance spans more than 1024 cells.
FloatGrid computeOffsetSurface(const ElevationGrid& dem, double clearance, ClearanceBound bound,
                               MapEdge mapEdge = MapEdge::kForbid,
                               TerrainModel terrain = TerrainModel::kBilinear, int threads = 1);

}  // namespace stp
