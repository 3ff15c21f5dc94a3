#include "stp/surfaces/SafetyMap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "SurfaceKernels.hpp"
#include "stp/surfaces/SafetyTiling.hpp"

namespace stp {
namespace {

std::string point(double x, double y) {
  std::ostringstream out;
  out.precision(12);
  out << "(" << x << ", " << y << ")";
  return out.str();
}

}  // namespace

namespace {

SafetyLayers wholeMapLayers(const ElevationGrid& upper, const ElevationGrid& lower,
                            const SurfaceParameters& parameters) {
  TerrainEnvelope::requireSameGrid(upper, lower);
  const GridGeometry& g = upper.geometry();
  SafetyTiling::Scratch scratch;
  return SafetyTiling(g, parameters, std::max(g.cols(), g.rows()))
      .computeTile(TileIndex{0, 0}, upper, lower, scratch);
}

}  // namespace

SafetyMap::SafetyMap(const ElevationGrid& dem, const SurfaceParameters& parameters)
    : SafetyMap(dem, dem, parameters) {}

SafetyMap::SafetyMap(const ElevationGrid& upper, const ElevationGrid& lower,
                     const SurfaceParameters& parameters)
    : SafetyMap(parameters, wholeMapLayers(upper, lower, parameters)) {}

// The whole map is the one-tile case of the tiling: one computation of the layers, so that a
// tiled run equals it by construction of the same kernels on the same inputs.
SafetyMap::SafetyMap(const SurfaceParameters& parameters, SafetyLayers layers)
    : parameters_(parameters),
      minSurface_(std::move(layers.minSurface)),
      maxSurface_(std::move(layers.maxSurface)),
      loiterFloor_(std::move(layers.loiterFloor)),
      loiterCeiling_(std::move(layers.loiterCeiling)),
      loiterAltitude_(std::move(layers.loiterAltitude)),
      valid_(std::move(layers.validLoiter)),
      validCount_(layers.validLoiterCount) {}

void SafetyMap::updateLoiterCentres() {
  validCount_ = detail::markLoiterCentres(loiterFloor_, loiterCeiling_, loiterAltitude_, valid_);
}

namespace {

/// Adds `offset` [m] to every known value, rounding each result towards `towards` (+-infinity) so
/// that the stored float is never on the wrong side of the exact sum.
void shift(FloatGrid& layer, double offset, float towards) {
  float* v = layer.data();
  for (std::size_t i = 0; i < layer.size(); ++i) {
    if (std::isnan(v[i])) continue;
    const double exact = static_cast<double>(v[i]) + offset;
    float stored = static_cast<float>(exact);
    if (towards > 0.0f ? static_cast<double>(stored) < exact : static_cast<double>(stored) > exact)
      stored = std::nextafter(stored, towards);
    v[i] = stored;
  }
}

}  // namespace

SafetyMap SafetyMap::shrunkBy(double margin) const {
  if (!std::isfinite(margin) || margin < 0.0) {
    throw InvalidArgumentError("vertical margin [m] must be finite and >= 0, got " + std::to_string(margin));
  }
  SafetyMap shrunk(*this);
  if (margin == 0.0) return shrunk;
  constexpr float kUp = std::numeric_limits<float>::infinity();
  shift(shrunk.minSurface_, margin, kUp);
  shift(shrunk.maxSurface_, -margin, -kUp);
  shift(shrunk.loiterFloor_, margin, kUp);
  shift(shrunk.loiterCeiling_, -margin, -kUp);
  shrunk.updateLoiterCentres();
  return shrunk;
}

bool SafetyMap::isValidLoiterCentre(double x, double y) const {
  const auto cell = geometry().cellAt(x, y);
  return cell && valid_(cell->col, cell->row) != 0;
}

std::optional<CellIndex> SafetyMap::validLoiterCellAt(double x, double y) const {
  const auto cell = geometry().cellAt(x, y);
  if (!cell || valid_(cell->col, cell->row) == 0) return std::nullopt;
  return cell;
}

double SafetyMap::loiterAltitude(double x, double y) const {
  const auto cell = geometry().cellAt(x, y);
  if (!cell) throw OffMapError("loiter centre " + point(x, y) + " is outside the safety map");
  if (valid_(cell->col, cell->row) == 0) {
    throw InvalidArgumentError("no safe loiter circle about the cell (" + std::to_string(cell->col) + ", " +
                               std::to_string(cell->row) + ") containing " + point(x, y));
  }
  return loiterAltitude_(cell->col, cell->row);
}

std::optional<CellIndex> SafetyMap::nearestValidLoiterCell(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y)) {
    throw InvalidArgumentError("nearest loiter centre query at a non-finite point " + point(x, y));
  }
  if (validCount_ == 0) return std::nullopt;
  const GridGeometry& g = geometry();
  const double fc = std::clamp(g.fractionalCol(x), 0.0, static_cast<double>(g.cols() - 1));
  const double fr = std::clamp(g.fractionalRow(y), 0.0, static_cast<double>(g.rows() - 1));
  const auto c0 = static_cast<std::ptrdiff_t>(std::lround(fc));
  const auto r0 = static_cast<std::ptrdiff_t>(std::lround(fr));
  // Square rings of growing Chebyshev radius k about the cell nearest to (x, y) clamped into the
  // hull of the cell centres; stop when no closer cell can remain.
  double best = std::numeric_limits<double>::infinity();
  std::optional<CellIndex> bestCell;
  const std::ptrdiff_t maxK = std::max(g.cols(), g.rows());
  auto consider = [&](std::ptrdiff_t c, std::ptrdiff_t r) {
    if (c < 0 || r < 0 || c >= g.cols() || r >= g.rows() || valid_(c, r) == 0) return;
    const double dx = g.cellCentreX(c) - x;
    const double dy = g.cellCentreY(r) - y;
    // hypot, not dx^2 + dy^2: the squares overflow to infinity for far-off (but finite) points.
    const double d = std::hypot(dx, dy);
    if (d < best) {
      best = d;
      bestCell = CellIndex{c, r};
    }
  };
  for (std::ptrdiff_t k = 0; k <= maxK; ++k) {
    if (bestCell) {
      // Cells of ring k are at least (k - 0.5) cells from the clamped point, and the clamp only
      // moves the point towards the grid, so the same lower bound holds for (x, y).
      const double bound = (static_cast<double>(k) - 0.5) * g.cellSize();
      if (bound > 0.0 && bound > best) break;
    }
    for (std::ptrdiff_t c = c0 - k; c <= c0 + k; ++c) {
      consider(c, r0 - k);
      if (k > 0) consider(c, r0 + k);
    }
    for (std::ptrdiff_t r = r0 - k + 1; r <= r0 + k - 1; ++r) {
      consider(c0 - k, r);
      if (k > 0) consider(c0 + k, r);
    }
  }
  return bestCell;
}

double SafetyMap::surfaceOrThrow(const FloatGrid& layer, double x, double y, const char* what) const {
  if (auto v = sampleBilinear(layer, x, y)) return *v;
  if (!std::isfinite(x) || !std::isfinite(y) || !geometry().contains(x, y)) {
    throw OffMapError(std::string(what) + " query " + point(x, y) + " is outside the safety map");
  }
  throw NodataError(std::string(what) + " at " + point(x, y) + " depends on an unknown cell");
}

double SafetyMap::minSurface(double x, double y) const {
  return surfaceOrThrow(minSurface_, x, y, "min surface");
}
double SafetyMap::maxSurface(double x, double y) const {
  return surfaceOrThrow(maxSurface_, x, y, "max surface");
}

}  // namespace stp
