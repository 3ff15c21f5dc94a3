#include "stp/surfaces/HorizontalOffset.hpp"

#include <limits>
#include <string>

#include "SurfaceKernels.hpp"

namespace stp {

namespace detail {

void loiterSurface(const FloatGrid& layer, double radius, MapEdge mapEdge, LoiterTest test, int threads,
                   Reduction reduction, FloatGrid& out, Workspace& workspace) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const double g = layer.geometry().cellSize();
  requireStencilBudget(radius, g, "loiter radius");
  const Stencil stencil = loiterStencil(radius, g, test);
  // The absorbing element of the reduction (Forbid) or its identity (Ignore).
  const bool isMax = reduction == Reduction::kMax;
  const float fill = (mapEdge == MapEdge::kForbid) == isMax ? kInf : -kInf;
  out.reshape(layer.geometry());
  stencilReduce(layer, fill, stencil, reduction, out, threads, workspace);
  infinitiesToNan(out);
}

}  // namespace detail

namespace {

void requireLoiterArguments(double radius, int threads) {
  if (!std::isfinite(radius) || radius <= 0.0) {
    throw InvalidArgumentError("loiter radius must be finite and positive, got " + std::to_string(radius) +
                               " m");
  }
  if (threads < 1)
    throw InvalidArgumentError("thread count must be at least 1, got " + std::to_string(threads));
}

}  // namespace

FloatGrid computeLoiterFloor(const FloatGrid& minSurface, double loiterRadius, MapEdge mapEdge,
                             LoiterTest test, int threads) {
  requireLoiterArguments(loiterRadius, threads);
  detail::Workspace workspace;
  FloatGrid out;
  detail::loiterSurface(minSurface, loiterRadius, mapEdge, test, threads, detail::Reduction::kMax, out,
                        workspace);
  return out;
}

FloatGrid computeLoiterCeiling(const FloatGrid& maxSurface, double loiterRadius, MapEdge mapEdge,
                               LoiterTest test, int threads) {
  requireLoiterArguments(loiterRadius, threads);
  detail::Workspace workspace;
  FloatGrid out;
  detail::loiterSurface(maxSurface, loiterRadius, mapEdge, test, threads, detail::Reduction::kMin, out,
                        workspace);
  return out;
}

}  // namespace stp
