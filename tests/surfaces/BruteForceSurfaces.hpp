#pragma once

// Reference implementations of the safety layers, written straight from the definitions (one
// cell at a time, in double precision, no stencils or padding), for equality tests.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "stp/grid/ElevationGrid.hpp"
#include "stp/surfaces/OffsetSurface.hpp"
#include "stp/surfaces/SurfaceParameters.hpp"

namespace stp::test {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// |v| <= radius for a lattice offset v = (dx, dy) cells at cell size g.
inline bool inReach(long dx, long dy, double g, double radius) {
  const double x = static_cast<double>(dx) * g;
  const double y = static_cast<double>(dy) * g;
  return x * x + y * y <= radius * radius;
}

/// A height, or nullopt for an off-map or nodata sample.
inline std::optional<double> sample(const ElevationGrid& dem, long c, long r) {
  const GridGeometry& g = dem.geometry();
  if (c < 0 || r < 0 || c >= g.cols() || r >= g.rows()) return std::nullopt;
  const double h = dem.heights()(c, r);
  if (std::isnan(h)) return std::nullopt;
  return h;
}

/// Def. distance_surface at cell (c, r), sampled terrain. Floor + Forbid: unknown when any sample
/// within d is unknown; otherwise the max over known samples.
inline double bruteSampledOffset(const ElevationGrid& dem, long c, long r, double d, bool forbidUnknown) {
  const double g = dem.geometry().cellSize();
  const long n = static_cast<long>(d / g) + 1;
  double best = -std::numeric_limits<double>::infinity();
  for (long dy = -n; dy <= n; ++dy) {
    for (long dx = -n; dx <= n; ++dx) {
      if (!inReach(dx, dy, g, d)) continue;
      const auto h = sample(dem, c + dx, r + dy);
      if (!h) {
        if (forbidUnknown) return kNan;
        continue;
      }
      const double horizontal2 = static_cast<double>(dx * dx + dy * dy) * g * g;
      best = std::max(best, *h + std::sqrt(std::max(0.0, d * d - horizontal2)));
    }
  }
  return std::isinf(best) ? kNan : best;
}

/// The offset of the boxes under the bilinear patches at lattice point (c, r): max over the
/// patches (squares between four cell centres) within d of (highest corner + sqrt(d^2 - dist^2)),
/// dist the horizontal distance from the point to the patch square.
inline double bruteBoxOffset(const ElevationGrid& dem, long c, long r, double d, bool forbidUnknown) {
  const double g = dem.geometry().cellSize();
  const long n = static_cast<long>(d / g) + 2;
  double best = -std::numeric_limits<double>::infinity();
  for (long b = r - n; b <= r + n; ++b) {
    for (long a = c - n; a <= c + n; ++a) {
      // patch with corners (a, b), (a + 1, b), (a, b + 1), (a + 1, b + 1)
      const long nearX = std::clamp(c, a, a + 1) - c;
      const long nearY = std::clamp(r, b, b + 1) - r;
      if (!inReach(nearX, nearY, g, d)) continue;
      double top = -std::numeric_limits<double>::infinity();
      bool unknown = false;
      for (long cy = b; cy <= b + 1; ++cy) {
        for (long cx = a; cx <= a + 1; ++cx) {
          const auto h = sample(dem, cx, cy);
          if (h) {
            top = std::max(top, *h);
          } else {
            unknown = true;
          }
        }
      }
      if (unknown && forbidUnknown) return kNan;
      if (std::isinf(top)) continue;
      const double dist2 = static_cast<double>(nearX * nearX + nearY * nearY) * g * g;
      best = std::max(best, top + std::sqrt(std::max(0.0, d * d - dist2)));
    }
  }
  return std::isinf(best) ? kNan : best;
}

/// Conservative floor at (c, r): the sup of the box offset over the square of half-width one cell
/// about the cell centre (it is attained at the lattice points of that square).
inline double bruteBilinearFloor(const ElevationGrid& dem, long c, long r, double d, bool forbidUnknown) {
  const GridGeometry& geo = dem.geometry();
  double best = -std::numeric_limits<double>::infinity();
  for (long y = r - 1; y <= r + 1; ++y) {
    for (long x = c - 1; x <= c + 1; ++x) {
      if (x < 0 || y < 0 || x >= geo.cols() || y >= geo.rows()) {
        if (forbidUnknown) return kNan;
        continue;
      }
      const double v = bruteBoxOffset(dem, x, y, d, forbidUnknown);
      if (std::isnan(v)) {
        if (forbidUnknown) return kNan;
        continue;
      }
      best = std::max(best, v);
    }
  }
  return std::isinf(best) ? kNan : best;
}

/// Conservative ceiling at (c, r): max over known samples j of H_j + sqrt(d^2 - rho^2), rho the
/// distance from the sample to the farthest point of the square of half-width one cell about the
/// cell centre, for the samples with rho <= d.
inline double bruteBilinearCeiling(const ElevationGrid& dem, long c, long r, double d) {
  const double g = dem.geometry().cellSize();
  const long n = static_cast<long>(d / g) + 1;
  double best = -std::numeric_limits<double>::infinity();
  for (long dy = -n; dy <= n; ++dy) {
    for (long dx = -n; dx <= n; ++dx) {
      double far2 = 0.0;
      for (long sy = -1; sy <= 1; sy += 2) {
        for (long sx = -1; sx <= 1; sx += 2) {
          const double x = static_cast<double>(dx + sx) * g;
          const double y = static_cast<double>(dy + sy) * g;
          far2 = std::max(far2, x * x + y * y);
        }
      }
      if (far2 > d * d) continue;
      const auto h = sample(dem, c + dx, r + dy);
      if (!h) continue;
      best = std::max(best, *h + std::sqrt(d * d - far2));
    }
  }
  return std::isinf(best) ? kNan : best;
}

inline FloatGrid bruteOffsetSurface(const ElevationGrid& dem, double d, ClearanceBound bound, MapEdge edge,
                                    TerrainModel terrain) {
  FloatGrid out(dem.geometry());
  const bool forbid = edge == MapEdge::kForbid && bound == ClearanceBound::kFloor;
  for (long r = 0; r < dem.geometry().rows(); ++r) {
    for (long c = 0; c < dem.geometry().cols(); ++c) {
      double v = 0.0;
      if (terrain == TerrainModel::kSamples) {
        v = bruteSampledOffset(dem, c, r, d, forbid);
      } else if (bound == ClearanceBound::kFloor) {
        v = bruteBilinearFloor(dem, c, r, d, forbid);
      } else {
        v = bruteBilinearCeiling(dem, c, r, d);
      }
      out(c, r) = static_cast<float>(v);
    }
  }
  return out;
}

/// The cells a loiter test about the origin checks: the disk of centres within R, or the corners
/// of every cell-centre square that the circle of radius R meets.
inline std::vector<std::pair<long, long>> bruteLoiterCells(double radius, double g, LoiterTest test) {
  std::vector<std::pair<long, long>> cells;
  const long n = static_cast<long>(radius / g) + 2;
  if (test == LoiterTest::kDisk) {
    for (long dy = -n; dy <= n; ++dy) {
      for (long dx = -n; dx <= n; ++dx) {
        if (inReach(dx, dy, g, radius)) cells.emplace_back(dx, dy);
      }
    }
    return cells;
  }
  std::vector<char> mark(static_cast<std::size_t>((2 * n + 1) * (2 * n + 1)), 0);
  for (long b = -n; b < n; ++b) {
    for (long a = -n; a < n; ++a) {
      const long nearX = std::clamp(0L, a, a + 1);
      const long nearY = std::clamp(0L, b, b + 1);
      double far2 = 0.0;
      for (long y = b; y <= b + 1; ++y) {
        for (long x = a; x <= a + 1; ++x) {
          far2 = std::max(far2, static_cast<double>(x * x + y * y) * g * g);
        }
      }
      if (!inReach(nearX, nearY, g, radius) || far2 < radius * radius) continue;
      for (long y = b; y <= b + 1; ++y) {
        for (long x = a; x <= a + 1; ++x) mark[static_cast<std::size_t>((y + n) * (2 * n + 1) + (x + n))] = 1;
      }
    }
  }
  for (long dy = -n; dy <= n; ++dy) {
    for (long dx = -n; dx <= n; ++dx) {
      if (mark[static_cast<std::size_t>((dy + n) * (2 * n + 1) + (dx + n))] != 0) cells.emplace_back(dx, dy);
    }
  }
  return cells;
}

/// Eq. loiter_position_surface: max (floor) or min (ceiling) of `layer` over the loiter cells.
inline FloatGrid bruteLoiterSurface(const FloatGrid& layer, double radius, bool takeMax, MapEdge edge,
                                    LoiterTest test) {
  const GridGeometry& geo = layer.geometry();
  const auto cells = bruteLoiterCells(radius, geo.cellSize(), test);
  FloatGrid out(geo);
  for (long r = 0; r < geo.rows(); ++r) {
    for (long c = 0; c < geo.cols(); ++c) {
      double best =
          takeMax ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
      bool unknown = false;
      for (const auto& [dx, dy] : cells) {
        const long x = c + dx;
        const long y = r + dy;
        const bool onMap = x >= 0 && y >= 0 && x < geo.cols() && y < geo.rows();
        const double v = onMap ? static_cast<double>(layer(x, y)) : kNan;
        if (std::isnan(v)) {
          unknown = true;
          continue;
        }
        best = takeMax ? std::max(best, v) : std::min(best, v);
      }
      if ((unknown && edge == MapEdge::kForbid) || std::isinf(best)) best = kNan;
      out(c, r) = static_cast<float>(best);
    }
  }
  return out;
}

}  // namespace stp::test
