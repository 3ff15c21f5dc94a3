#include "stp/surfaces/OffsetSurface.hpp"

#include <limits>
#include <string>

#include "SurfaceKernels.hpp"

namespace stp {

FloatGrid computeOffsetSurface(const ElevationGrid& dem, double clearance, ClearanceBound bound,
                               MapEdge mapEdge, TerrainModel terrain, int threads) {
  if (!std::isfinite(clearance) || clearance <= 0.0) {
    throw InvalidArgumentError("clearance must be finite and positive, got " + std::to_string(clearance) +
                               " m");
  }
  if (threads < 1)
    throw InvalidArgumentError("thread count must be at least 1, got " + std::to_string(threads));
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const double g = dem.geometry().cellSize();
  const FloatGrid& heights = dem.heights();
  FloatGrid out(dem.geometry());
  if (bound == ClearanceBound::kCeiling) {
    // Unknown samples only ever raise a ceiling: the known ones give a safe lower bound.
    const auto arcs = detail::offsetArcs(clearance, g, terrain == TerrainModel::kBilinear, false);
    detail::maxPlus(heights, -kInf, arcs, out, threads);
  } else {
    // Forbid: +inf absorbs the max, so every floor that reaches unknown ground becomes unknown.
    const float fill = mapEdge == MapEdge::kForbid ? kInf : -kInf;
    const auto arcs = detail::offsetArcs(clearance, g, false, true);
    if (terrain == TerrainModel::kSamples) {
      detail::maxPlus(heights, fill, arcs, out, threads);
    } else {
      const detail::Stencil square = detail::squareStencil(1);
      FloatGrid patchTops(dem.geometry());
      detail::stencilReduce(heights, fill, square, detail::Reduction::kMax, patchTops, threads);
      FloatGrid boxes(dem.geometry());
      detail::maxPlus(patchTops, fill, arcs, boxes, threads);
      detail::stencilReduce(boxes, fill, square, detail::Reduction::kMax, out, threads);
    }
  }
  detail::infinitiesToNan(out);
  return out;
}

}  // namespace stp
