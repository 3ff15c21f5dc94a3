#include "stp/grid/SyntheticTerrain.hpp"
#include "detail/SplitMix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stp {
namespace {

void requireFinite(double value, const char* what) {
  if (!std::isfinite(value)) throw InvalidArgumentError(std::string(what) + " must be finite");
}

void requireSlope(double slope, const char* what, bool allowZero) {
  requireFinite(slope, what);
  if (slope < 0.0 || (!allowZero && slope == 0.0) || slope >= kPi / 2.0) {
    throw InvalidArgumentError(std::string(what) + " must be in " + (allowZero ? "[0" : "(0") +
                               ", pi/2) rad, got " + std::to_string(slope));
  }
}

// --- Procedural noise: integer hashing and polynomial interpolation only, so that the demo
// terrain is reproducible without depending on a standard library's random distributions.

/// Uniform in [-1, 1) from the lattice point and the seed.
double latticeValue(std::int64_t ix, std::int64_t iy, std::uint64_t seed) {
  const std::uint64_t h =
      detail::splitMix64(seed ^ detail::splitMix64(static_cast<std::uint64_t>(ix) * 0x632be59bd9b4e019ULL ^
                                                   detail::splitMix64(static_cast<std::uint64_t>(iy))));
  return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

double quintic(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

/// Gradient of a lattice point: one of 16 unit directions, chosen by hash (a table, not trig).
void latticeGradient(std::int64_t ix, std::int64_t iy, std::uint64_t seed, double& gx, double& gy) {
  static constexpr double kDirections[16][2] = {
      {1.0, 0.0},  {0.92388, 0.38268},   {0.70711, 0.70711},   {0.38268, 0.92388},
      {0.0, 1.0},  {-0.38268, 0.92388},  {-0.70711, 0.70711},  {-0.92388, 0.38268},
      {-1.0, 0.0}, {-0.92388, -0.38268}, {-0.70711, -0.70711}, {-0.38268, -0.92388},
      {0.0, -1.0}, {0.38268, -0.92388},  {0.70711, -0.70711},  {0.92388, -0.38268}};
  const double u = latticeValue(ix, iy, seed);
  const auto index = static_cast<std::size_t>((u + 1.0) * 8.0) & 15u;
  gx = kDirections[index][0];
  gy = kDirections[index][1];
}

/// Smooth gradient noise, roughly in [-1, 1], with unit lattice spacing. Unlike value noise it
/// has no grid-aligned plateaus.
double gradientNoise(double x, double y, std::uint64_t seed) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iy = static_cast<std::int64_t>(fy);
  const double rx = x - fx;
  const double ry = y - fy;
  double corner[4];
  for (int k = 0; k < 4; ++k) {
    const int ox = k & 1;
    const int oy = k >> 1;
    double gx = 0.0;
    double gy = 0.0;
    latticeGradient(ix + ox, iy + oy, seed, gx, gy);
    corner[k] = gx * (rx - ox) + gy * (ry - oy);
  }
  const double tx = quintic(rx);
  const double ty = quintic(ry);
  const double top = corner[0] + tx * (corner[1] - corner[0]);
  const double bottom = corner[2] + tx * (corner[3] - corner[2]);
  return 1.41 * (top + ty * (bottom - top));
}

/// Ridged multi-octave noise in [0, 1]: sharp crests where the base noise crosses zero. Each
/// octave is rotated by atan(3/4) so that lattice directions never line up.
double ridgedNoise(double x, double y, std::uint64_t seed) {
  double sum = 0.0;
  double norm = 0.0;
  double amplitude = 1.0;
  for (unsigned octave = 0; octave < 5; ++octave) {
    const double n = 1.0 - std::min(1.0, std::abs(gradientNoise(x, y, seed + 977u * octave)));
    sum += amplitude * n * n;
    norm += amplitude;
    amplitude *= 0.45;
    const double nx = 2.1 * (0.8 * x - 0.6 * y) + 17.3;
    const double ny = 2.1 * (0.6 * x + 0.8 * y) - 9.1;
    x = nx;
    y = ny;
  }
  return sum / norm;
}

double smoothstep(double edge0, double edge1, double v) {
  const double t = std::clamp((v - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double alpineHeight(const AlpineTerrain& shape, double dx, double dy) {
  requireFinite(shape.valleyFloorHeight, "AlpineTerrain::valleyFloorHeight");
  requireFinite(shape.relief, "AlpineTerrain::relief");
  if (shape.relief <= 0.0) throw InvalidArgumentError("AlpineTerrain::relief must be positive");
  const std::uint64_t seed = detail::splitMix64(shape.seed);
  // Two meandering valleys, one roughly west-east and one roughly south-north, whose phases come
  // from the seed. Each valley has a flat floor about 500 m wide, then flanks that steepen.
  const double phaseA = latticeValue(1, 2, seed) * kPi;
  const double phaseB = latticeValue(3, 4, seed) * kPi;
  const double offsetA = latticeValue(5, 6, seed) * 600.0;
  const double offsetB = latticeValue(7, 8, seed) * 600.0;
  const double curveA =
      offsetA + 450.0 * std::sin(dx / 900.0 + phaseA) + 200.0 * std::sin(dx / 370.0 + 2 * phaseA);
  const double curveB =
      offsetB + 380.0 * std::sin(dy / 800.0 + phaseB) + 150.0 * std::sin(dy / 310.0 + phaseB);
  const double distA = std::abs(dy - curveA);
  const double distB = std::abs(dx - curveB);
  // Smooth minimum, so that the two valleys join without a crease.
  const double blend = 300.0;
  const double mixAB = std::clamp(0.5 + 0.5 * (distB - distA) / blend, 0.0, 1.0);
  const double valleyDistance = distB + mixAB * (distA - distB) - blend * mixAB * (1.0 - mixAB);
  const double floorHalfWidth = 260.0;
  const double flank = smoothstep(floorHalfWidth, floorHalfWidth + 1400.0, valleyDistance);

  // Mountains: ridged noise at a 2.5 km scale, shaped by the distance from the valleys.
  const double ridges = ridgedNoise(dx / 2500.0, dy / 2500.0, seed);
  const double mountains = shape.relief * flank * (0.35 + 0.65 * ridges);
  // Gentle down-valley gradient and a little roughness everywhere (forest, moraines).
  const double tilt = 0.02 * (dx + 0.5 * dy);
  const double roughness = 3.0 * gradientNoise(dx / 180.0, dy / 180.0, seed + 17u);
  return shape.valleyFloorHeight + tilt + mountains + roughness;
}

struct HeightVisitor {
  double dx;
  double dy;

  double operator()(const FlatTerrain& s) const {
    requireFinite(s.height, "FlatTerrain::height");
    return s.height;
  }
  double operator()(const InclinedPlane& s) const {
    requireFinite(s.heightAtCentre, "InclinedPlane::heightAtCentre");
    requireSlope(s.slope, "InclinedPlane::slope", true);
    requireFinite(s.uphillHeading, "InclinedPlane::uphillHeading");
    const double along = dx * std::cos(s.uphillHeading) + dy * std::sin(s.uphillHeading);
    return s.heightAtCentre + std::tan(s.slope) * along;
  }
  double operator()(const Cone& s) const {
    requireFinite(s.baseHeight, "Cone::baseHeight");
    requireFinite(s.peakHeight, "Cone::peakHeight");
    requireSlope(s.slope, "Cone::slope", false);
    return std::max(s.baseHeight, s.peakHeight - std::tan(s.slope) * std::hypot(dx, dy));
  }
  double operator()(const VValley& s) const {
    requireFinite(s.floorHeight, "VValley::floorHeight");
    requireSlope(s.sideSlope, "VValley::sideSlope", true);
    requireFinite(s.axisHeading, "VValley::axisHeading");
    const double across = -dx * std::sin(s.axisHeading) + dy * std::cos(s.axisHeading);
    return s.floorHeight + std::tan(s.sideSlope) * std::abs(across);
  }
  double operator()(const VerticalStep& s) const {
    requireFinite(s.lowHeight, "VerticalStep::lowHeight");
    requireFinite(s.highHeight, "VerticalStep::highHeight");
    requireFinite(s.stepOffset, "VerticalStep::stepOffset");
    return dx >= s.stepOffset ? s.highHeight : s.lowHeight;
  }
  double operator()(const AlpineTerrain& s) const { return alpineHeight(s, dx, dy); }
};

}  // namespace

double terrainHeight(const TerrainShape& shape, double dx, double dy) {
  return std::visit(HeightVisitor{dx, dy}, shape);
}

ElevationGrid makeTerrain(const GridGeometry& geometry, const TerrainShape& shape) {
  return makeTerrain(geometry, shape, CellRect{0, 0, geometry.cols(), geometry.rows()});
}

ElevationGrid makeTerrain(const GridGeometry& map, const TerrainShape& shape, const CellRect& cells) {
  FloatGrid heights(subGeometry(map, cells));
  // Positions come from the map's own cell centres, so that a tile's values are the map's.
  const double cx = map.centreX();
  const double cy = map.centreY();
  for (std::ptrdiff_t r = 0; r < cells.rows; ++r) {
    float* out = heights.row(r);
    const double dy = map.cellCentreY(cells.row + r) - cy;
    for (std::ptrdiff_t c = 0; c < cells.cols; ++c) {
      out[c] = static_cast<float>(terrainHeight(shape, map.cellCentreX(cells.col + c) - cx, dy));
    }
  }
  return ElevationGrid(std::move(heights));
}

}  // namespace stp
