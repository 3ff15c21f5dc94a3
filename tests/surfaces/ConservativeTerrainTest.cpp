// The conservative terrain mode against exact point-to-surface distances on small grids: the
// bilinear surface through the samples (Newton on every patch plus its straight edges) and both
// triangulations (closed form).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "SurfaceTestSupport.hpp"
#include "stp/surfaces/OffsetSurface.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp {
namespace {

struct Vec3 {
  double x, y, z;
};
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

double segmentDistance(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return norm(p - (a + t * ab));
}

/// Exact distance from p to triangle abc (closest point by Voronoi regions).
double triangleDistance(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = dot(ab, ap);
  const double d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return norm(ap);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp);
  const double d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return norm(bp);
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp);
  const double d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return norm(cp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return segmentDistance(p, a, b);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return segmentDistance(p, a, c);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return segmentDistance(p, b, c);
  const double denom = 1.0 / (va + vb + vc);
  const Vec3 closest = a + (vb * denom) * ab + (vc * denom) * ac;
  return norm(p - closest);
}

/// Distance from p to the bilinear patch over [x0, x0 + g] x [y0 - g, y0] (north-up: v grows south)
/// with corner heights z00 (north-west), z10 (north-east), z01 (south-west), z11 (south-east).
double bilinearPatchDistance(Vec3 p, double x0, double y0, double g, double z00, double z10, double z01,
                             double z11) {
  const double a = z00;
  const double b = z10 - z00;
  const double c = z01 - z00;
  const double e = z11 - z10 - z01 + z00;
  const double qu = (p.x - x0) / g;
  const double qv = (y0 - p.y) / g;
  auto point = [&](double u, double v) {
    return Vec3{x0 + u * g, y0 - v * g, a + b * u + c * v + e * u * v};
  };
  // the edges of a bilinear patch are straight segments
  double best =
      std::min({segmentDistance(p, point(0, 0), point(1, 0)), segmentDistance(p, point(0, 1), point(1, 1)),
                segmentDistance(p, point(0, 0), point(0, 1)), segmentDistance(p, point(1, 0), point(1, 1))});
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 20; ++j) best = std::min(best, norm(p - point(i / 20.0, j / 20.0)));
  }
  // interior critical points of the squared distance, by Newton from a grid of starts
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      double u = (i + 0.5) / 5.0;
      double v = (j + 0.5) / 5.0;
      for (int it = 0; it < 40; ++it) {
        const double z = a + b * u + c * v + e * u * v - p.z;
        const double zu = b + e * v;
        const double zv = c + e * u;
        const double fu = 2 * g * g * (u - qu) + 2 * z * zu;
        const double fv = 2 * g * g * (v - qv) + 2 * z * zv;
        const double fuu = 2 * g * g + 2 * zu * zu;
        const double fvv = 2 * g * g + 2 * zv * zv;
        const double fuv = 2 * zu * zv + 2 * z * e;
        const double det = fuu * fvv - fuv * fuv;
        if (std::abs(det) < 1e-12) break;
        u -= (fvv * fu - fuv * fv) / det;
        v -= (fuu * fv - fuv * fu) / det;
        if (!(u > -0.5 && u < 1.5 && v > -0.5 && v < 1.5)) break;
      }
      if (u >= 0 && u <= 1 && v >= 0 && v <= 1) best = std::min(best, norm(p - point(u, v)));
    }
  }
  return best;
}

enum class Surface { kBilinear, kTrianglesNwSe, kTrianglesNeSw };

/// Distance from p to the terrain surface through all cell centres of the grid; exact whenever it
/// is at most `reach` [m] (patches horizontally farther than that are skipped).
double terrainDistance(const ElevationGrid& dem, Vec3 p, Surface surface,
                       double reach = std::numeric_limits<double>::infinity()) {
  const GridGeometry& geo = dem.geometry();
  const double g = geo.cellSize();
  double best = std::numeric_limits<double>::infinity();
  for (long r = 0; r + 1 < geo.rows(); ++r) {
    for (long c = 0; c + 1 < geo.cols(); ++c) {
      const double x0 = geo.cellCentreX(c);
      const double y0 = geo.cellCentreY(r);
      const double hx = std::max({0.0, x0 - p.x, p.x - (x0 + g)});
      const double hy = std::max({0.0, (y0 - g) - p.y, p.y - y0});
      if (hx * hx + hy * hy > reach * reach) continue;
      const double z00 = dem.heights()(c, r);
      const double z10 = dem.heights()(c + 1, r);
      const double z01 = dem.heights()(c, r + 1);
      const double z11 = dem.heights()(c + 1, r + 1);
      const Vec3 nw{x0, y0, z00};
      const Vec3 ne{x0 + g, y0, z10};
      const Vec3 sw{x0, y0 - g, z01};
      const Vec3 se{x0 + g, y0 - g, z11};
      switch (surface) {
        case Surface::kBilinear:
          best = std::min(best, bilinearPatchDistance(p, x0, y0, g, z00, z10, z01, z11));
          break;
        case Surface::kTrianglesNwSe:
          best = std::min({best, triangleDistance(p, nw, ne, se), triangleDistance(p, nw, se, sw)});
          break;
        case Surface::kTrianglesNeSw:
          best = std::min({best, triangleDistance(p, nw, ne, sw), triangleDistance(p, ne, se, sw)});
          break;
      }
    }
  }
  return best;
}

struct Extremes {
  double minFloorDistance = std::numeric_limits<double>::infinity();
  double maxCeilingDistance = 0.0;
  int samples = 0;
};

Extremes probe(const ElevationGrid& dem, TerrainModel terrain, Surface surface, double dMin, double dMax,
               std::uint32_t seed) {
  const FloatGrid floor = computeOffsetSurface(dem, dMin, ClearanceBound::kFloor, MapEdge::kForbid, terrain);
  const FloatGrid ceiling =
      computeOffsetSurface(dem, dMax, ClearanceBound::kCeiling, MapEdge::kForbid, terrain);
  const GridGeometry& geo = dem.geometry();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(geo.cellCentreX(0), geo.cellCentreX(geo.cols() - 1));
  std::uniform_real_distribution<double> uy(geo.cellCentreY(geo.rows() - 1), geo.cellCentreY(0));
  Extremes out;
  for (int i = 0; i < 400; ++i) {
    const double x = ux(rng);
    const double y = uy(rng);
    if (const auto z = sampleBilinear(floor, x, y)) {
      out.minFloorDistance = std::min(out.minFloorDistance, terrainDistance(dem, {x, y, *z}, surface));
      ++out.samples;
    }
    // the ceiling only has to hold where the point is also inside the map's known ground
    if (const auto z = sampleBilinear(ceiling, x, y); z && sampleBilinear(floor, x, y)) {
      out.maxCeilingDistance = std::max(out.maxCeilingDistance, terrainDistance(dem, {x, y, *z}, surface));
    }
  }
  return out;
}

TEST(ConservativeTerrain, BilinearModeKeepsTheClearanceFromTheInterpolatedGroundEverywhere) {
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const ElevationGrid dem = test::randomTerrain(16, 16, 10.0, seed, 25.0, 0.0);
    for (const auto surface : {Surface::kBilinear, Surface::kTrianglesNwSe, Surface::kTrianglesNeSw}) {
      const Extremes e = probe(dem, TerrainModel::kBilinear, surface, 25.0, 45.0, seed);
      ASSERT_GT(e.samples, 50);
      EXPECT_GE(e.minFloorDistance, 25.0 - 1e-3) << "seed " << seed;
      EXPECT_LE(e.maxCeilingDistance, 45.0 + 1e-3) << "seed " << seed;
    }
  }
}

TEST(ConservativeTerrain, SampledModeComesCloserThanTheClearanceOnSteepGround) {
  // The reason for the bilinear mode: on rough ground the sampled floor, interpolated, is closer
  // to the real surface than d_min.
  double worst = std::numeric_limits<double>::infinity();
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const ElevationGrid dem = test::randomTerrain(16, 16, 10.0, seed, 25.0, 0.0);
    worst = std::min(
        worst, probe(dem, TerrainModel::kSamples, Surface::kBilinear, 25.0, 45.0, seed).minFloorDistance);
  }
  EXPECT_LT(worst, 25.0 - 1.0);
}

TEST(ConservativeTerrain, ValidLoiterCirclesKeepTheBandFromTheInterpolatedGroundAllRound) {
  // Bilinear mode, both loiter tests: every point of a valid circle, flown at any altitude inside
  // its band, is between d_min and d_max from the bilinear ground (and from a triangulation).
  const double dMin = 20.0;
  const double dMax = 45.0;
  const double radius = 22.0;
  for (std::uint32_t seed = 4; seed <= 5; ++seed) {
    const ElevationGrid dem = test::randomTerrain(26, 26, 10.0, seed, 6.0, 0.0);
    for (const auto loiter : {LoiterTest::kDisk, LoiterTest::kRing}) {
      SurfaceParameters p;
      p.minClearance = dMin;
      p.maxClearance = dMax;
      p.loiterRadius = radius;
      p.loiterTest = loiter;
      const SafetyMap map(dem, p);
      const GridGeometry& geo = map.geometry();
      int checked = 0;
      for (long r = 0; r < geo.rows() && checked < 12; r += 2) {
        for (long c = 0; c < geo.cols() && checked < 12; c += 3) {
          if (map.validLoiterMask()(c, r) == 0) continue;
          ++checked;
          // the claim holds for every altitude strictly inside (H-, H+): test both ends
          const double low = map.loiterFloorLayer()(c, r) + 1e-3;
          const double high = map.loiterCeilingLayer()(c, r) - 1e-3;
          for (int i = 0; i < 48; ++i) {
            const double t = 2.0 * 3.14159265358979323846 * i / 48.0;
            const double x = geo.cellCentreX(c) + radius * std::cos(t);
            const double y = geo.cellCentreY(r) + radius * std::sin(t);
            for (const auto surface : {Surface::kBilinear, Surface::kTrianglesNwSe}) {
              EXPECT_GE(terrainDistance(dem, {x, y, low}, surface, dMax + 10.0), dMin - 1e-3)
                  << c << "," << r << " " << toString(loiter);
              EXPECT_LE(terrainDistance(dem, {x, y, high}, surface, dMax + 10.0), dMax + 1e-3)
                  << c << "," << r << " " << toString(loiter);
            }
          }
        }
      }
      EXPECT_GT(checked, 3) << toString(loiter);
    }
  }
}

}  // namespace
}  // namespace stp
