#include "stp/surfaces/OffsetSurface.hpp"

#include <limits>
#include <string>

#include "SurfaceKernels.hpp"

namespace stp {

namespace detail {

void offsetSurface(const ElevationGrid& dem, double clearance, bool ceiling, MapEdge mapEdge,
                   TerrainModel terrain, int threads, FloatGrid& out, Workspace& workspace) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const double g = dem.geometry().cellSize();
  requireStencilBudget(clearance, g, "clearance");
  const FloatGrid& heights = dem.heights();
  out.reshape(dem.geometry());
  if (ceiling) {
    // Unknown samples only ever raise a ceiling: the known ones give a safe lower bound.
    const auto arcs = clearanceArcs(clearance, g, true, terrain);
    maxPlus(heights, -kInf, arcs, out, threads, workspace);
  } else {
    // Forbid: +inf absorbs the max, so every floor that reaches unknown ground becomes unknown.
    const float fill = mapEdge == MapEdge::kForbid ? kInf : -kInf;
    const auto arcs = clearanceArcs(clearance, g, false, terrain);
    if (terrain == TerrainModel::kSamples) {
      maxPlus(heights, fill, arcs, out, threads, workspace);
    } else {
      // patch tops (3 x 3 maximum) -> offset of the boxes under the patches -> 3 x 3 maximum
      const Stencil square = squareStencil(1);
      workspace.layer.reshape(dem.geometry());
      stencilReduce(heights, fill, square, Reduction::kMax, out, threads, workspace);
      maxPlus(out, fill, arcs, workspace.layer, threads, workspace);
      stencilReduce(workspace.layer, fill, square, Reduction::kMax, out, threads, workspace);
    }
  }
  infinitiesToNan(out);
}

}  // namespace detail

FloatGrid computeOffsetSurface(const ElevationGrid& dem, double clearance, ClearanceBound bound,
                               MapEdge mapEdge, TerrainModel terrain, int threads) {
  if (!std::isfinite(clearance) || clearance <= 0.0) {
    throw InvalidArgumentError("clearance must be finite and positive, got " + std::to_string(clearance) +
                               " m");
  }
  if (threads < 1)
    throw InvalidArgumentError("thread count must be at least 1, got " + std::to_string(threads));
  detail::Workspace workspace;
  FloatGrid out;
  detail::offsetSurface(dem, clearance, bound == ClearanceBound::kCeiling, mapEdge, terrain, threads, out,
                        workspace);
  return out;
}

}  // namespace stp
