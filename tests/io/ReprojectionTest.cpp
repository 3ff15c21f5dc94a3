// Conservative reprojection of geographic DEMs: the UTM zone chosen, the two terrains bracketing the
// source's bilinear terrain at dense points (transformed by PROJ point by point), a naive warp that
// does not, nodata, caps, windows equal to crops, and the refusal without the option.

#include <gdal.h>
#include <gdal_utils.h>
#include <gtest/gtest.h>
#include <ogr_srs_api.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "stp/io/GeoTiff.hpp"
#include "stp/surfaces/SafetyMap.hpp"
#include "stp/surfaces/SafetyTiling.hpp"
#include "support/ErrorChecks.hpp"
#include "support/Figures.hpp"
#include "support/RasterFixtures.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

using test::errorCodeOf;
using test::RasterSpec;
using test::scratchDir;
using test::writeRaster;

constexpr double kArcSecond = 1.0 / 3600.0;

/// A steep synthetic DEM in EPSG:4326 about (lonC, latC), 1" cells in latitude and `lonCell`
/// arc-seconds in longitude (GLO-30 widens them towards the poles), about 3 x 3 km.
struct GeoRaster {
  std::string path;
  double lon0 = 0.0;       ///< west edge [deg]
  double lat0 = 0.0;       ///< north edge [deg]
  double dx = kArcSecond;  ///< cell width [deg]
  int cols = 0;
  int rows = 0;
  std::vector<double> values;  ///< file rows, north first (as float32 in the file)

  double sample(int c, int r) const {
    return static_cast<double>(static_cast<float>(values[static_cast<std::size_t>(r * cols + c)]));
  }
  /// The source's bilinear terrain at (lon, lat) [deg]; nullopt outside the hull of the sample
  /// centres or next to an unknown sample.
  std::optional<double> terrain(double lon, double lat) const {
    const double u = (lon - lon0) / dx - 0.5;
    const double v = (lat0 - lat) / kArcSecond - 0.5;
    if (!(u >= 0.0 && v >= 0.0 && u <= cols - 1 && v <= rows - 1)) return std::nullopt;
    const int c = std::min(static_cast<int>(u), cols - 2);
    const int r = std::min(static_cast<int>(v), rows - 2);
    const double a = u - c;
    const double b = v - r;
    const double north = sample(c, r) + a * (sample(c + 1, r) - sample(c, r));
    const double south = sample(c, r + 1) + a * (sample(c + 1, r + 1) - sample(c, r + 1));
    const double h = north + b * (south - north);
    if (std::isnan(h) || sample(c, r) < -1000.0 || sample(c + 1, r) < -1000.0 || sample(c, r + 1) < -1000.0 ||
        sample(c + 1, r + 1) < -1000.0)
      return std::nullopt;
    return h;
  }
};

GeoRaster writeGeoRaster(const std::string& path, double lonC, double latC, std::optional<double> nodata = {},
                         int holeCol = -1, int holeRow = -1, double lonCell = 1.0) {
  GeoRaster raster;
  raster.path = path;
  raster.dx = lonCell * kArcSecond;
  raster.rows = 100;
  raster.cols = static_cast<int>(std::ceil(100.0 / std::cos(latC * M_PI / 180.0) / lonCell));
  raster.lon0 = lonC - 0.5 * raster.cols * raster.dx;
  raster.lat0 = latC + 0.5 * raster.rows * kArcSecond;
  raster.values.resize(static_cast<std::size_t>(raster.cols * raster.rows));
  const double mx = 111320.0 * std::cos(latC * M_PI / 180.0);
  for (int r = 0; r < raster.rows; ++r) {
    for (int c = 0; c < raster.cols; ++c) {
      const double x = ((c + 0.5) * raster.dx + raster.lon0 - lonC) * mx;
      const double y = (raster.lat0 - (r + 0.5) * kArcSecond - latC) * 110574.0;
      raster.values[static_cast<std::size_t>(r * raster.cols + c)] =
          1500.0 + 400.0 * std::sin(x / 170.0) * std::cos(y / 230.0) + 0.3 * x;
    }
  }
  if (nodata) raster.values[static_cast<std::size_t>(holeRow * raster.cols + holeCol)] = *nodata;
  RasterSpec spec;
  spec.cols = raster.cols;
  spec.rows = raster.rows;
  spec.crs = "EPSG:4326";
  spec.geoTransform = {raster.lon0, raster.dx, 0.0, raster.lat0, 0.0, -kArcSecond};
  spec.nodata = nodata;
  writeRaster(path, spec, raster.values);
  return raster;
}

/// PROJ, one point at a time, between a CRS and WGS 84 longitude / latitude.
class PointTransform {
 public:
  PointTransform(const std::string& from, const std::string& to)
      : from_(OSRNewSpatialReference(nullptr)), to_(OSRNewSpatialReference(nullptr)) {
    OSRSetFromUserInput(from_, from.c_str());
    OSRSetFromUserInput(to_, to.c_str());
    OSRSetAxisMappingStrategy(from_, OAMS_TRADITIONAL_GIS_ORDER);
    OSRSetAxisMappingStrategy(to_, OAMS_TRADITIONAL_GIS_ORDER);
    transform_ = OCTNewCoordinateTransformation(from_, to_);
  }
  ~PointTransform() {
    OCTDestroyCoordinateTransformation(transform_);
    OSRDestroySpatialReference(from_);
    OSRDestroySpatialReference(to_);
  }
  PointTransform(const PointTransform&) = delete;
  PointTransform& operator=(const PointTransform&) = delete;
  std::pair<double, double> operator()(double x, double y) const {
    OCTTransform(transform_, 1, &x, &y, nullptr);
    return {x, y};
  }

 private:
  OGRSpatialReferenceH from_;
  OGRSpatialReferenceH to_;
  OGRCoordinateTransformationH transform_ = nullptr;
};

std::string authorityOf(const GridGeometry& geometry) { return describeCrs(geometry.crsWkt()).authority; }

struct Site {
  const char* name;
  double lon;
  double lat;
  const char* zone;
  double lonCell = 1.0;  ///< cell width [arc-seconds]
  friend void PrintTo(const Site& site, std::ostream* out) { *out << site.name; }
};

class ReprojectionSiteTest : public ::testing::TestWithParam<Site> {};

// The bilinear terrain through `upper` lies at or above the source's bilinear terrain at every point
// where both are known, the one through `lower` at or below it; a naive bilinear warp of the source
// onto the same cell centres does not (so the check can fail).
TEST_P(ReprojectionSiteTest, AutoPicksTheZoneAndBracketsTheSourceTerrain) {
  const Site site = GetParam();
  const auto dir = scratchDir(std::string("reprojection_") + site.name);
  const GeoRaster raster =
      writeGeoRaster((dir / "dem.tif").string(), site.lon, site.lat, std::nullopt, -1, -1, site.lonCell);
  const TerrainEnvelope envelope = readReprojectedElevation(raster.path, ReprojectOptions{"auto", 30.0});
  ASSERT_EQ(authorityOf(envelope.geometry()), site.zone);
  const GridGeometry& g = envelope.geometry();
  EXPECT_EQ(g.cellSize(), 30.0);
  EXPECT_EQ(std::fmod(g.originX(), 30.0), 0.0);
  EXPECT_EQ(std::fmod(g.originY(), 30.0), 0.0);
  // The grid covers the footprint (about 3.1 x 3.1 km).
  EXPECT_GT(g.bounds().width(), 3000.0);
  EXPECT_GT(g.bounds().height(), 3000.0);

  const PointTransform toLonLat(site.zone, "EPSG:4326");
  // The naive warp: the source's bilinear value at each target cell centre.
  FloatGrid naive(g, std::numeric_limits<float>::quiet_NaN());
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      const auto [lon, lat] = toLonLat(g.cellCentreX(c), g.cellCentreY(r));
      if (auto h = raster.terrain(lon, lat)) naive(c, r) = static_cast<float>(*h);
    }
  }
  // Each cell's own bound: upper at or above, lower at or below the source terrain at every point
  // of the square of half-width one cell about its centre.
  std::size_t squares = 0;
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      if (!envelope.upper.hasData({c, r})) continue;
      ++squares;
      for (int a = -2; a <= 2; ++a) {
        for (int b = -2; b <= 2; ++b) {
          const auto [lon, lat] =
              toLonLat(g.cellCentreX(c) + 0.5 * a * g.cellSize(), g.cellCentreY(r) + 0.5 * b * g.cellSize());
          const auto truth = raster.terrain(lon, lat);
          ASSERT_TRUE(truth) << "a known cell over unknown ground: " << c << ", " << r;
          ASSERT_GE(envelope.upper.heights()(c, r), *truth - 1e-6) << c << ", " << r;
          ASSERT_LE(envelope.lower.heights()(c, r), *truth + 1e-6) << c << ", " << r;
        }
      }
    }
  }
  EXPECT_GT(squares, g.cellCount() / 2);
  std::size_t checked = 0;
  double naiveWorst = 0.0;
  double widest = 0.0;
  const int steps = 3;
  for (std::ptrdiff_t r = 0; r < g.rows() * steps; ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols() * steps; ++c) {
      const double x = g.originX() + (static_cast<double>(c) + 0.5) * g.cellSize() / steps;
      const double y = g.originY() - (static_cast<double>(r) + 0.5) * g.cellSize() / steps;
      const auto up = envelope.upper.tryHeight(x, y);
      const auto low = envelope.lower.tryHeight(x, y);
      ASSERT_EQ(up.has_value(), low.has_value());
      if (!up) continue;
      const auto [lon, lat] = toLonLat(x, y);
      const auto truth = raster.terrain(lon, lat);
      ASSERT_TRUE(truth) << "a known target value over unknown ground at " << x << ", " << y;
      ASSERT_GE(*up, *truth - 1e-6) << "upper below the source terrain at " << x << ", " << y;
      ASSERT_LE(*low, *truth + 1e-6) << "lower above the source terrain at " << x << ", " << y;
      widest = std::max(widest, *up - *low);
      ++checked;
      if (auto n = sampleBilinear(naive, x, y)) naiveWorst = std::max(naiveWorst, *truth - *n);
    }
  }
  // Cells within two target cells of the footprint's edge may be unknown, the rest must be known.
  EXPECT_GT(checked, static_cast<std::size_t>(0.8 * static_cast<double>(g.cellCount() * steps * steps)));
  EXPECT_GT(naiveWorst, 1.0) << "a naive bilinear warp should cut below some ridge";
  // Not absurdly wide: the slope (at most about 2.5) times a few cells.
  EXPECT_LT(widest, 2.5 * (2 * 30.0 + 31.0) * 2.0);
}

INSTANTIATE_TEST_SUITE_P(Sites, ReprojectionSiteTest,
                         ::testing::Values(Site{"alps", 7.6, 46.0, "EPSG:32632"},
                                           Site{"andes", -70.1, -33.4, "EPSG:32719"},
                                           // centre 12.02 E: east of the 12 E border of zones 32/33
                                           Site{"zone_border", 12.02, 47.3, "EPSG:32633"},
                                           // GLO-30 north of 60 degrees: 2" x 1" cells
                                           Site{"north", 10.5, 61.0, "EPSG:32632", 2.0}),
                         [](const ::testing::TestParamInfo<Site>& site) {
                           return std::string(site.param.name);
                         });

/// The source samples as 3D points in the target CRS [m], bucketed by target cell.
struct SamplePoints {
  GridGeometry grid;
  std::vector<std::vector<std::array<double, 3>>> buckets;
  SamplePoints(const GeoRaster& raster, const GridGeometry& target, const std::string& crs)
      : grid(target), buckets(target.cellCount()) {
    const PointTransform toTarget("EPSG:4326", crs);
    for (int r = 0; r < raster.rows; ++r) {
      for (int c = 0; c < raster.cols; ++c) {
        const double z = raster.values[static_cast<std::size_t>(r * raster.cols + c)];
        const auto [x, y] =
            toTarget(raster.lon0 + (c + 0.5) * kArcSecond, raster.lat0 - (r + 0.5) * kArcSecond);
        if (const auto cell = target.cellAt(x, y)) buckets[target.linearIndex(*cell)].push_back({x, y, z});
      }
    }
  }
  /// max over samples s within d of (x, y) of z_s + sqrt(d^2 - |(x, y) - s|^2): the lowest height
  /// at least d from every sample (a floor, D-), or the highest within d of one (a ceiling, D+).
  std::optional<double> offset(double x, double y, double d) const {
    const auto reach = static_cast<std::ptrdiff_t>(std::ceil(d / grid.cellSize())) + 1;
    const auto centre = grid.cellAt(x, y);
    std::optional<double> best;
    for (std::ptrdiff_t r = centre->row - reach; r <= centre->row + reach; ++r) {
      for (std::ptrdiff_t c = centre->col - reach; c <= centre->col + reach; ++c) {
        if (!grid.contains(CellIndex{c, r})) continue;
        for (const auto& s : buckets[grid.linearIndex({c, r})]) {
          const double squared = (s[0] - x) * (s[0] - x) + (s[1] - y) * (s[1] - y);
          if (squared > d * d) continue;
          const double h = s[2] + std::sqrt(d * d - squared);
          if (!best || h > *best) best = h;
        }
      }
    }
    return best;
  }
};

// The layers of the envelope against brute force on the source samples transformed into the
// target CRS as 3D points: D- (from `upper`) at every target cell centre at or above the sampled
// D-, D+ (from `lower`) at or below the sampled D+ (the ceiling's far-corner weights, g sqrt 2
// farther, cover a source sample's distance from a target centre, at most half a source cell
// diagonal, here 19 m < 42 m). A naive bilinear warp of the same samples onto the same grid puts
// D- below the sampled one somewhere: the check can fail.
TEST(ReprojectionTest, LayersOfTheEnvelopeAreConservativeAgainstTheSourceSamples) {
  const auto dir = scratchDir("reprojection_layers");
  const GeoRaster raster = writeGeoRaster((dir / "dem.tif").string(), 7.6, 46.0);
  const TerrainEnvelope envelope = readReprojectedElevation(raster.path, ReprojectOptions{"auto", 30.0});
  const GridGeometry& g = envelope.geometry();
  const SurfaceParameters p;
  const SafetyMap map(envelope, p);
  const SamplePoints samples(raster, g, "EPSG:32632");

  const PointTransform toLonLat("EPSG:32632", "EPSG:4326");
  FloatGrid naiveHeights(g, std::numeric_limits<float>::quiet_NaN());
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      const auto [lon, lat] = toLonLat(g.cellCentreX(c), g.cellCentreY(r));
      if (auto h = raster.terrain(lon, lat)) naiveHeights(c, r) = static_cast<float>(*h);
    }
  }
  const SafetyMap naive(ElevationGrid(std::move(naiveHeights)), p);

  std::size_t floors = 0;
  std::size_t ceilings = 0;
  double naiveWorst = 0.0;
  // The layers are stored as float32: about 1e-4 m of rounding at these heights.
  const double rounding = 1e-3;
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      const double x = g.cellCentreX(c);
      const double y = g.cellCentreY(r);
      const float floor = map.minSurfaceLayer()(c, r);
      const float ceiling = map.maxSurfaceLayer()(c, r);
      if (!std::isnan(floor)) {
        const auto reference = samples.offset(x, y, p.minClearance);
        ASSERT_TRUE(reference);
        ASSERT_GE(floor, *reference - rounding) << "D- below the sampled D- at cell " << c << ", " << r;
        ++floors;
        const float naiveFloor = naive.minSurfaceLayer()(c, r);
        if (!std::isnan(naiveFloor)) naiveWorst = std::max(naiveWorst, *reference - naiveFloor);
      }
      if (!std::isnan(ceiling)) {
        const auto reference = samples.offset(x, y, p.maxClearance);
        ASSERT_TRUE(reference);
        ASSERT_LE(ceiling, *reference + rounding) << "D+ above the sampled D+ at cell " << c << ", " << r;
        ++ceilings;
      }
    }
  }
  EXPECT_GT(floors, g.cellCount() / 2);
  EXPECT_GT(ceilings, g.cellCount() / 2);
  EXPECT_GT(naiveWorst, 0.1) << "a naive bilinear warp should put D- below the sampled D- somewhere";
  test::recordFigure("reprojection_naive_floor_deficit_m", naiveWorst);
}

TEST(UtmZoneTest, StandardFormula) {
  EXPECT_EQ(utmZoneCrs(7.6, 46.0), "EPSG:32632");
  EXPECT_EQ(utmZoneCrs(6.0, 0.0), "EPSG:32632");
  EXPECT_EQ(utmZoneCrs(5.999, 0.0), "EPSG:32631");
  EXPECT_EQ(utmZoneCrs(-70.1, -33.4), "EPSG:32719");
  EXPECT_EQ(utmZoneCrs(-180.0, 10.0), "EPSG:32601");
  EXPECT_EQ(utmZoneCrs(180.0, 10.0), "EPSG:32601");
  EXPECT_EQ(utmZoneCrs(179.9, -10.0), "EPSG:32760");
  EXPECT_EQ(utmZoneCrs(190.0, 10.0), "EPSG:32602");
  // Bergen lies in 32V by the Norway exception; the standard formula gives 31.
  EXPECT_EQ(utmZoneCrs(5.3, 60.4), "EPSG:32631");
  EXPECT_EQ(errorCodeOf([] { utmZoneCrs(0.0, 91.0); }), ErrorCode::kInvalidArgument);
  EXPECT_EQ(errorCodeOf([] { utmZoneCrs(std::nan(""), 0.0); }), ErrorCode::kInvalidArgument);
}

TEST(ReprojectionTest, ExplicitTargetCrs) {
  const auto dir = scratchDir("reprojection_explicit");
  const GeoRaster raster = writeGeoRaster((dir / "dem.tif").string(), 7.6, 46.0);
  // The neighbouring zone: further from its central meridian, still conservative by construction.
  const TerrainEnvelope envelope =
      readReprojectedElevation(raster.path, ReprojectOptions{"EPSG:32631", 25.0});
  EXPECT_EQ(authorityOf(envelope.geometry()), "EPSG:32631");
  EXPECT_EQ(envelope.geometry().cellSize(), 25.0);
  EXPECT_GT(envelope.upper.stats().validCells, 10000u);
  test::expectErrorNaming<GeoreferenceError>(
      [&] {
        readReprojectedElevation(raster.path, ReprojectOptions{"EPSG:4326", 25.0});
      },
      "not a projected CRS");
  EXPECT_EQ(errorCodeOf([&] {
              readReprojectedElevation(raster.path, ReprojectOptions{"EPSG:999999", 25.0});
            }),
            ErrorCode::kGeoreference);
  EXPECT_EQ(errorCodeOf([&] {
              readReprojectedElevation(raster.path, ReprojectOptions{"auto", 0.0});
            }),
            ErrorCode::kInvalidArgument);
  EXPECT_EQ(errorCodeOf([&] {
              readReprojectedElevation(raster.path, ReprojectOptions{"auto", -5.0});
            }),
            ErrorCode::kInvalidArgument);
}

TEST(ReprojectionTest, WithoutTheOptionAGeographicDemIsRefused) {
  const auto dir = scratchDir("reprojection_refused");
  const GeoRaster raster = writeGeoRaster((dir / "dem.tif").string(), 7.6, 46.0);
  test::expectErrorNaming<GeoreferenceError>([&] { readElevationGrid(raster.path); }, "--reproject");
}

// A nodata sample makes every target cell whose square holds it unknown in both terrains; cells
// far enough from it stay known.
TEST(ReprojectionTest, NodataMakesTheCoveringCellsUnknown) {
  const auto dir = scratchDir("reprojection_nodata");
  const int holeCol = 70;
  const int holeRow = 50;
  const GeoRaster raster = writeGeoRaster((dir / "dem.tif").string(), 7.6, 46.0, -9999.0, holeCol, holeRow);
  const double g = 30.0;
  const TerrainEnvelope envelope = readReprojectedElevation(raster.path, ReprojectOptions{"auto", g});
  const GridGeometry& geometry = envelope.geometry();
  const PointTransform toUtm("EPSG:4326", "EPSG:32632");
  const auto [hx, hy] =
      toUtm(raster.lon0 + (holeCol + 0.5) * kArcSecond, raster.lat0 - (holeRow + 0.5) * kArcSecond);
  std::size_t covering = 0;
  std::size_t farKnown = 0;
  for (std::ptrdiff_t r = 0; r < geometry.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < geometry.cols(); ++c) {
      const double d =
          std::max(std::abs(geometry.cellCentreX(c) - hx), std::abs(geometry.cellCentreY(r) - hy));
      if (d <= g) {
        ++covering;
        EXPECT_FALSE(envelope.upper.hasData({c, r})) << c << ", " << r;
        EXPECT_FALSE(envelope.lower.hasData({c, r})) << c << ", " << r;
      } else if (d > 2 * g + 2 * 31.0 && d < 500.0) {
        EXPECT_TRUE(envelope.upper.hasData({c, r})) << c << ", " << r;
        ++farKnown;
      }
    }
  }
  EXPECT_GE(covering, 4u);
  EXPECT_GT(farKnown, 100u);
  EXPECT_EQ(envelope.upper.stats().nodataCells, envelope.lower.stats().nodataCells);
}

std::uint32_t bitsOf(float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

// A window (in the target CRS) is the same cells, bit for bit, as a crop of the whole read, and
// reads only a window of the source: it succeeds under a cap the whole source would exceed.
TEST(ReprojectionTest, WindowEqualsTheCropOfTheWholeRead) {
  const auto dir = scratchDir("reprojection_window");
  const GeoRaster raster = writeGeoRaster((dir / "dem.tif").string(), 7.6, 46.0);
  const ReprojectOptions reproject{"auto", 30.0};
  const TerrainEnvelope whole = readReprojectedElevation(raster.path, reproject);
  // Described without reading a pixel: the same grid.
  EXPECT_EQ(describeReprojectedElevation(raster.path, reproject).geometry, whole.geometry());
  const Bounds b = whole.geometry().bounds();
  RasterReadOptions windowed;
  windowed.window = Bounds{b.minX + 0.3 * b.width() + 7.0, b.minY + 0.4 * b.height() - 3.0,
                           b.minX + 0.6 * b.width(), b.minY + 0.7 * b.height() + 11.0};
  windowed.maxCells = 4000;  // the whole source is 14 000 samples
  const TerrainEnvelope part = readReprojectedElevation(raster.path, reproject, windowed);
  const GridGeometry expected = rasterWindow(whole.geometry(), *windowed.window);
  ASSERT_EQ(part.geometry(), expected);
  const CellRect rect{static_cast<std::ptrdiff_t>(std::lround((expected.originX() - b.minX) / 30.0)),
                      static_cast<std::ptrdiff_t>(std::lround((b.maxY - expected.originY()) / 30.0)),
                      expected.cols(), expected.rows()};
  for (const auto& [wholeTerrain, partTerrain] :
       {std::pair{&whole.upper, &part.upper}, std::pair{&whole.lower, &part.lower}}) {
    const FloatGrid crop = cropGrid(wholeTerrain->heights(), rect);
    for (std::size_t i = 0; i < crop.size(); ++i) {
      ASSERT_EQ(bitsOf(crop.data()[i]), bitsOf(partTerrain->heights().data()[i])) << i;
    }
  }
  EXPECT_EQ(part.upper.stats().nodataCells, 0u);
  // The same cap refuses the whole read, naming the source window (at 100 m cells the target
  // grid alone, about 1000 cells, is within it).
  RasterReadOptions capped;
  capped.maxCells = 4000;
  test::expectErrorNaming<ResourceLimitError>(
      [&] {
        readReprojectedElevation(raster.path, ReprojectOptions{"auto", 100.0}, capped);
      },
      "source window");
  RasterReadOptions off;
  off.window = Bounds{b.maxX + 1000.0, b.minY, b.maxX + 2000.0, b.maxY};
  EXPECT_EQ(errorCodeOf([&] { readReprojectedElevation(raster.path, reproject, off); }), ErrorCode::kOffMap);
}

// A VRT mosaic is opened only with allowVrt, as for readElevationGrid, and reads as its source.
TEST(ReprojectionTest, AVrtIsReadOnlyWhenAllowed) {
  const auto dir = scratchDir("reprojection_vrt");
  const GeoRaster raster = writeGeoRaster((dir / "dem.tif").string(), 7.6, 46.0);
  const std::string vrt = (dir / "mosaic.vrt").string();
  const char* names[] = {raster.path.c_str()};
  GDALDatasetH mosaic = GDALBuildVRT(vrt.c_str(), 1, nullptr, names, nullptr, nullptr);
  ASSERT_NE(mosaic, nullptr);
  GDALClose(mosaic);
  const ReprojectOptions reproject{"auto", 30.0};
  EXPECT_EQ(errorCodeOf([&] { readReprojectedElevation(vrt, reproject); }), ErrorCode::kUnsupportedFormat);
  RasterReadOptions allowed;
  allowed.allowVrt = true;
  const TerrainEnvelope fromVrt = readReprojectedElevation(vrt, reproject, allowed);
  const TerrainEnvelope direct = readReprojectedElevation(raster.path, reproject);
  ASSERT_EQ(fromVrt.geometry(), direct.geometry());
  EXPECT_EQ(std::memcmp(fromVrt.upper.heights().data(), direct.upper.heights().data(),
                        direct.upper.heights().size() * sizeof(float)),
            0);
  EXPECT_EQ(describeReprojectedElevation(vrt, reproject, allowed).files.size(), 2u);
}

TEST(ReprojectionTest, CapsRefuseOversizeGrids) {
  const auto dir = scratchDir("reprojection_caps");
  const GeoRaster raster = writeGeoRaster((dir / "dem.tif").string(), 7.6, 46.0);
  RasterReadOptions small;
  small.maxCells = 5000;  // about 10 600 target cells at 30 m
  test::expectErrorNaming<ResourceLimitError>(
      [&] {
        readReprojectedElevation(raster.path, ReprojectOptions{"auto", 30.0}, small);
      },
      "reprojected grid");
  RasterReadOptions tiny;
  tiny.maxRasterCells = 1000;  // the raster itself declares 14 000
  EXPECT_EQ(errorCodeOf([&] {
              readReprojectedElevation(raster.path, ReprojectOptions{"auto", 30.0}, tiny);
            }),
            ErrorCode::kResourceLimit);
  RasterReadOptions target;
  target.maxRasterCells = 20000;  // 1 cm cells would make 10^11
  test::expectErrorNaming<ResourceLimitError>(
      [&] {
        readReprojectedElevation(raster.path, ReprojectOptions{"auto", 0.01}, target);
      },
      "maxRasterCells");
}

}  // namespace
}  // namespace stp
