#include "stp/surfaces/HorizontalOffset.hpp"

#include <limits>
#include <string>

#include "SurfaceKernels.hpp"

namespace stp {
namespace {

FloatGrid loiterSurface(const FloatGrid& layer, double radius, MapEdge mapEdge, LoiterTest test, int threads,
                        detail::Reduction reduction) {
  if (!std::isfinite(radius) || radius <= 0.0) {
    throw InvalidArgumentError("loiter radius must be finite and positive, got " + std::to_string(radius) +
                               " m");
  }
  if (threads < 1)
    throw InvalidArgumentError("thread count must be at least 1, got " + std::to_string(threads));
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const double g = layer.geometry().cellSize();
  const detail::Stencil stencil =
      test == LoiterTest::kDisk ? detail::diskStencil(radius, g) : detail::ringStencil(radius, g);
  // The absorbing element of the reduction (Forbid) or its identity (Ignore).
  const bool isMax = reduction == detail::Reduction::kMax;
  const float fill = (mapEdge == MapEdge::kForbid) == isMax ? kInf : -kInf;
  FloatGrid out(layer.geometry());
  detail::stencilReduce(layer, fill, stencil, reduction, out, threads);
  detail::infinitiesToNan(out);
  return out;
}

}  // namespace

FloatGrid computeLoiterFloor(const FloatGrid& minSurface, double loiterRadius, MapEdge mapEdge,
                             LoiterTest test, int threads) {
  return loiterSurface(minSurface, loiterRadius, mapEdge, test, threads, detail::Reduction::kMax);
}

FloatGrid computeLoiterCeiling(const FloatGrid& maxSurface, double loiterRadius, MapEdge mapEdge,
                               LoiterTest test, int threads) {
  return loiterSurface(maxSurface, loiterRadius, mapEdge, test, threads, detail::Reduction::kMin);
}

}  // namespace stp
