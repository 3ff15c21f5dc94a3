#pragma once

// Private to src/surfaces: the numeric kernels behind the offset and horizontal surfaces.
//
// Every layer of the safety map is a reduction of one input layer over a fixed stencil of cell
// offsets, decomposed into row spans (chords) so that the inner loops run over contiguous
// columns. Unknown input (NaN) and off-map cells are replaced by one fill value before the
// reduction, which selects the edge policy without a branch: the identity of the reduction
// (-inf for a max) ignores them, the absorbing element (+inf for a max) makes every output
// that reaches them infinite, and infinities become NaN ("unknown") at the end.

#include <cstddef>
#include <vector>

#include "stp/grid/ElevationGrid.hpp"
#include "stp/grid/Grid.hpp"
#include "stp/surfaces/SurfaceParameters.hpp"

namespace stp::detail {

/// Cell offsets dx in [dxLo, dxHi] of stencil row dy (row offset, towards south).
struct Span {
  int dy = 0;
  int dxLo = 0;
  int dxHi = 0;
};

/// A span with one additive weight per offset: weights[dx - dxLo].
struct WeightedSpan {
  int dy = 0;
  int dxLo = 0;
  int dxHi = 0;
  std::vector<float> weights;
};

/// Spans sorted by dy, then dxLo; several spans per row allowed, none overlapping.
using Stencil = std::vector<Span>;

/// Whether a cell offset (dx, dy) [cells] lies within `radius` [m] at cell size `cellSize` [m].
/// The one predicate every disk of the module uses, so that boundary samples (at exactly d) are
/// taken consistently.
inline bool withinRadius(long dx, long dy, double cellSize, double radius) {
  const double x = static_cast<double>(dx) * cellSize;
  const double y = static_cast<double>(dy) * cellSize;
  return x * x + y * y <= radius * radius;
}

/// Largest stencil radius in cells: beyond it a layer would cost hours and its stencil gigabytes.
constexpr double kMaxRadiusCells = 1024.0;

/// Throws ResourceLimitError when `radius` [m] spans more than kMaxRadiusCells cells of `cellSize`.
void requireStencilBudget(double radius, double cellSize, const char* what);

/// Offsets within `radius` [m] (the paper's disk of cell centres).
Stencil diskStencil(double radius, double cellSize);

/// Offsets that are a corner of a cell-centre square (bilinear patch) which the circle of
/// `radius` [m] about the origin meets: the samples a bilinear interpolation along the circle
/// depends on.
Stencil ringStencil(double radius, double cellSize);

/// The (2 halfWidth + 1)^2 square of offsets.
Stencil squareStencil(int halfWidth);

/// Weights of the offset collision surface (Def. distance_surface) for clearance d [m]:
/// sqrt(d^2 - |v|^2) over the offsets v within d. With `shrunk`, |v| is replaced by the distance
/// to the far corner of the square of half-width one cell about v, sqrt((|dx|+1)^2 + (|dy|+1)^2) g,
/// the kernel of the conservative ceiling. Weights are rounded to float towards +inf when
/// `roundUp`, else towards -inf, so that rounding never moves a floor down or a ceiling up.
std::vector<WeightedSpan> offsetArcs(double clearance, double cellSize, bool shrunk, bool roundUp);

/// Scratch memory reused across kernel calls, so that building a whole safety map touches fresh
/// pages only for the layers it keeps (page faults cost as much as the arithmetic here).
struct Workspace {
  std::vector<float> padded;  ///< the input layer in its frame of fill values
  FloatGrid layer;            ///< an intermediate layer (the conservative floor's box offset)
};

/// out(c, r) = max over the spans and their offsets of src(c + dx, r + dy) + weight, with NaN and
/// off-map samples replaced by `fill`. An output that no sample reaches is -inf.
void maxPlus(const FloatGrid& src, float fill, const std::vector<WeightedSpan>& spans, FloatGrid& out,
             int threads, Workspace& workspace);

enum class Reduction { kMax, kMin };

/// out(c, r) = max (or min) of src over the stencil about (c, r), with NaN and off-map samples
/// replaced by `fill`; van Herk / Gil-Werman running extrema per chord.
void stencilReduce(const FloatGrid& src, float fill, const Stencil& stencil, Reduction reduction,
                   FloatGrid& out, int threads, Workspace& workspace);

/// Replaces +-inf by NaN (the module's "unknown").
void infinitiesToNan(FloatGrid& layer);

/// The largest |dx| or |dy| of a stencil's offsets [cells]: how far from a cell its output reads.
std::ptrdiff_t reach(const Stencil& stencil);
std::ptrdiff_t reach(const std::vector<WeightedSpan>& spans);

/// The stencils the layers are built with, one definition for the kernels (offsetSurface,
/// loiterSurface) and for the halo that SafetyTiling derives from their reaches: the weighted
/// disk of an offset surface (before the 3 x 3 maxima of the conservative floor) and the loiter
/// test set.
std::vector<WeightedSpan> clearanceArcs(double clearance, double cellSize, bool ceiling,
                                        TerrainModel terrain);
Stencil loiterStencil(double radius, double cellSize, LoiterTest test);

/// Valid loiter centres (Eq. valid_position, H+ > H-) and their loiter altitudes (Eq.
/// safe_goal_position_surface, NaN elsewhere) from the loiter floor and ceiling, cell by cell;
/// returns the number of valid centres. All four layers share one geometry.
std::size_t markLoiterCentres(const FloatGrid& floor, const FloatGrid& ceiling, FloatGrid& altitude,
                              MaskGrid& valid);

/// computeOffsetSurface / computeLoiterFloor / computeLoiterCeiling into `out` (reshaped to the
/// input's geometry, its storage reused) on a caller's workspace (parameters already validated).
void offsetSurface(const ElevationGrid& dem, double clearance, bool ceiling, MapEdge mapEdge,
                   TerrainModel terrain, int threads, FloatGrid& out, Workspace& workspace);
void loiterSurface(const FloatGrid& layer, double radius, MapEdge mapEdge, LoiterTest test, int threads,
                   Reduction reduction, FloatGrid& out, Workspace& workspace);

}  // namespace stp::detail
