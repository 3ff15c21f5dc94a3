#include "stp/io/GeoTiff.hpp"

#include <cpl_conv.h>
#include <cpl_string.h>
#include <gdal.h>
#include <ogr_spatialref.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "CrsTransforms.hpp"
#include "GdalSession.hpp"
#include "RasterSource.hpp"

namespace stp {

using io::CellRange;
using io::Georeference;
using io::OpenRaster;
using io::quoted;
using io::readCells;
using io::ReadMode;
using io::requireCellBudget;

namespace {

// Conservative reprojection.
//
// The source terrain is the bilinear interpolation of its samples in the source's own coordinates
// (for a geographic DEM: bilinear in longitude and latitude, the usual reading of SRTM and GLO-30).
// Target cell c (centre p_c) gets upper(c) = max and lower(c) = min of every sample of every
// source patch (the cell between four neighbouring sample centres) that meets S_c, the square of
// half-width g about p_c in the target CRS. A target patch (between four neighbouring target
// centres) lies inside the S_c of each of its four corners, so every corner's upper value bounds
// the source terrain over the whole target patch, and the target's bilinear value, at least its
// lowest corner, lies at or above the source terrain there; the same holds below for `lower`.
//
// The region of S_c in source pixel coordinates is found from 9 lattice points: the corners and
// edge midpoints of S_c are the centres of c's 8 neighbours. Their bounding box bounds the image
// of S_c up to the bending of each half edge (length g) away from its chord: about f'' g^2 / 8 for
// the second derivative f'' of the map target -> source pixels. The second difference of three
// lattice points one cell apart is f'' g^2 itself, so the box is widened by the largest second
// difference among the 9 points (8 times the bend) plus kRoundingPixels for the rounding of the
// transformation. For UTM from 1" cells (31 m) at g = 30 m and 46 deg latitude the bend is about
// 1e-6 source pixel (f'' is of the order of tan(lat) / (Earth radius x cos(lat) x pixel size),
// 7e-9 pixel / m^2), three orders below the margin; near the poles it grows as 1 / cos^2(lat), and
// the margin with it, as it is measured.
constexpr double kRoundingPixels = 1e-3;

/// Transforms the points in place; a point PROJ cannot transform becomes NaN.
void transformPoints(OGRCoordinateTransformation& transform, std::vector<double>& x, std::vector<double>& y) {
  std::vector<int> success(x.size(), 0);
  transform.Transform(static_cast<int>(x.size()), x.data(), y.data(), nullptr, success.data());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (success[i] == 0 || !std::isfinite(x[i]) || !std::isfinite(y[i])) {
      x[i] = std::numeric_limits<double>::quiet_NaN();
      y[i] = std::numeric_limits<double>::quiet_NaN();
    }
  }
}

std::string wktOf(const OGRSpatialReference& srs, const std::string& what) {
  char* text = nullptr;
  const char* wktOptions[] = {"FORMAT=WKT2_2019", nullptr};
  if (srs.exportToWkt(&text, wktOptions) != OGRERR_NONE || text == nullptr) {
    CPLFree(text);
    throw GeoreferenceError(what + ": the target CRS cannot be exported as WKT");
  }
  std::string wkt(text);
  CPLFree(text);
  return wkt;
}

/// Points spaced at most a source cell (and at most 1024 per edge) along the outer edges of the
/// raster, in its CRS.
void rasterOutline(const Georeference& r, std::vector<double>& x, std::vector<double>& y) {
  const double west = r.originX;
  const double east = r.originX + static_cast<double>(r.cols) * r.dx;
  const double north = r.originY;
  const double south = r.originY - static_cast<double>(r.rows) * r.dy;
  const auto edge = [&](double x0, double y0, double x1, double y1, std::ptrdiff_t cells) {
    const std::ptrdiff_t n = std::min<std::ptrdiff_t>(cells, 1024);
    for (std::ptrdiff_t k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      x.push_back(x0 + t * (x1 - x0));
      y.push_back(y0 + t * (y1 - y0));
    }
  };
  edge(west, north, east, north, r.cols);
  edge(east, north, east, south, r.rows);
  edge(east, south, west, south, r.cols);
  edge(west, south, west, north, r.rows);
}

/// The source's samples read over a rectangle of its cells (north-up rows).
struct SourceBlock {
  CellRange cells;
  std::vector<float> heights;
  float at(std::ptrdiff_t col, std::ptrdiff_t row) const {
    return heights[static_cast<std::size_t>((row - cells.row0) * cells.cols + (col - cells.col0))];
  }
};

}  // namespace

std::string utmZoneCrs(double longitude, double latitude) {
  if (!std::isfinite(longitude) || !std::isfinite(latitude) || latitude < -90.0 || latitude > 90.0) {
    std::ostringstream message;
    message.precision(12);
    message << "no UTM zone for longitude " << longitude << ", latitude " << latitude << " [deg]";
    throw InvalidArgumentError(message.str());
  }
  const double wrapped = longitude - 360.0 * std::floor((longitude + 180.0) / 360.0);  // [-180, 180)
  const int zone = std::min(60, static_cast<int>(std::floor((wrapped + 180.0) / 6.0)) + 1);
  return "EPSG:" + std::to_string((latitude >= 0.0 ? 32600 : 32700) + zone);
}

namespace {

/// The target of a reprojection of an opened raster: its CRS, the transformations both ways and
/// the target grid over the raster's whole footprint.
struct Reprojection {
  OGRSpatialReference sourceSrs;
  OGRSpatialReference targetSrs;
  std::string targetDefinition;  ///< as given, or the UTM zone chosen for auto
  io::TransformPtr toTarget{nullptr, &io::destroyTransform};
  io::TransformPtr toSource{nullptr, &io::destroyTransform};
  GridGeometry whole;

  Reprojection(const OpenRaster& raster, const std::string& path, const ReprojectOptions& reproject,
               const RasterReadOptions& options) {
    io::GdalErrorCapture gdalErrors;
    const double g = reproject.resolution;
    if (!std::isfinite(g) || g <= 0.0) {
      throw InvalidArgumentError("the reprojection's resolution must be a finite cell size > 0 [m], got " +
                                 std::to_string(g));
    }
    if (reproject.targetCrs.empty()) {
      throw InvalidArgumentError(
          "the reprojection's target CRS is empty (give auto or a CRS such as EPSG:32632)");
    }
    const Georeference& src = raster.georeference();
    const std::string what = quoted(path);
    sourceSrs = io::spatialReference(src.crsWkt, what);

    // The target CRS: for auto, the UTM zone of the raster's centre (standard 6-degree zones; the
    // Norway and Svalbard exceptions are not applied).
    targetDefinition = reproject.targetCrs;
    if (targetDefinition == "auto") {
      OGRSpatialReference geographic;
      if (geographic.CopyGeogCSFrom(&sourceSrs) != OGRERR_NONE)
        throw GeoreferenceError(what +
                                ": the raster's CRS has no geographic base CRS for choosing a UTM zone");
      geographic.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
      std::vector<double> cx{src.originX + 0.5 * static_cast<double>(src.cols) * src.dx};
      std::vector<double> cy{src.originY - 0.5 * static_cast<double>(src.rows) * src.dy};
      if (!sourceSrs.IsGeographic())
        transformPoints(*io::strictTransform(sourceSrs, geographic, what), cx, cy);
      if (!std::isfinite(cx[0]))
        throw GeoreferenceError(what + ": the raster's centre has no longitude and latitude");
      targetDefinition = utmZoneCrs(cx[0], cy[0]);
    }
    targetSrs = io::spatialReference(targetDefinition, "the reprojection");
    {
      const bool planar = targetSrs.IsProjected() || targetSrs.IsLocal();
      if (!planar || std::abs(targetSrs.GetLinearUnits(nullptr) - 1.0) > 1e-12) {
        throw GeoreferenceError("the reprojection's target CRS '" + targetDefinition +
                                "' is not a projected CRS in metres");
      }
    }
    const std::string targetWkt = wktOf(targetSrs, what);
    toTarget = io::strictTransform(sourceSrs, targetSrs, what);
    toSource = io::strictTransform(targetSrs, sourceSrs, what);

    // The target grid covering the raster's footprint, its edges on multiples of the resolution.
    std::vector<double> ox;
    std::vector<double> oy;
    rasterOutline(src, ox, oy);
    transformPoints(*toTarget, ox, oy);
    Bounds footprint{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < ox.size(); ++i) {
      if (std::isnan(ox[i])) {
        throw GeoreferenceError(what + ": PROJ cannot transform the raster's outline to " + targetDefinition);
      }
      footprint = {std::min(footprint.minX, ox[i]), std::min(footprint.minY, oy[i]),
                   std::max(footprint.maxX, ox[i]), std::max(footprint.maxY, oy[i])};
    }
    const double west = std::floor(footprint.minX / g) * g;
    const double north = std::ceil(footprint.maxY / g) * g;
    const double colsExact = std::ceil((footprint.maxX - west) / g);
    const double rowsExact = std::ceil((north - footprint.minY) / g);
    if (!(colsExact * rowsExact <= static_cast<double>(options.maxRasterCells))) {
      std::ostringstream message;
      message << what << ": reprojected at " << g << " m it would have " << colsExact << " x " << rowsExact
              << " cells, over the budget of " << options.maxRasterCells
              << " (RasterReadOptions::maxRasterCells)";
      throw ResourceLimitError(message.str());
    }
    whole = GridGeometry(west, north, g, std::max<std::ptrdiff_t>(1, static_cast<std::ptrdiff_t>(colsExact)),
                         std::max<std::ptrdiff_t>(1, static_cast<std::ptrdiff_t>(rowsExact)), targetWkt);
  }
};

}  // namespace

RasterDescription describeReprojectedElevation(const std::string& path, const ReprojectOptions& reproject,
                                               const RasterReadOptions& options) {
  RasterReadOptions whole = options;
  whole.window.reset();
  const OpenRaster raster(path, whole, ReadMode::kReprojectionSource);
  const Reprojection target(raster, path, reproject, whole);
  const Georeference& source = raster.georeference();
  return {target.whole, raster.driver(), raster.files(),
          static_cast<std::size_t>(source.cols) * static_cast<std::size_t>(source.rows)};
}

TerrainEnvelope readReprojectedElevation(const std::string& path, const ReprojectOptions& reproject,
                                         const RasterReadOptions& options) {
  const OpenRaster raster(path, options, ReadMode::kReprojectionSource);
  const Reprojection reprojection(raster, path, reproject, options);
  const Georeference& src = raster.georeference();
  const std::string what = quoted(path);
  io::GdalErrorCapture gdalErrors;
  const GridGeometry& whole = reprojection.whole;
  OGRCoordinateTransformation& toSource = *reprojection.toSource;
  const GridGeometry target = options.window ? rasterWindow(whole, *options.window) : whole;
  requireCellBudget(path, options.window ? "reprojected window" : "reprojected grid", target.cols(),
                    target.rows(), options.maxCells);

  // The lattice: target cell centres with one ring beyond the grid, in source centre coordinates
  // (u, v) = (column, north-up row) of the source samples, integer at sample centres.
  const std::ptrdiff_t latticeCols = target.cols() + 2;
  const auto latticeRow = [&](std::ptrdiff_t row, std::vector<double>& u, std::vector<double>& v) {
    u.resize(static_cast<std::size_t>(latticeCols));
    v.assign(static_cast<std::size_t>(latticeCols), target.cellCentreY(row));
    for (std::ptrdiff_t k = 0; k < latticeCols; ++k)
      u[static_cast<std::size_t>(k)] = target.cellCentreX(k - 1);
    transformPoints(toSource, u, v);
    for (std::size_t k = 0; k < u.size(); ++k) {
      u[k] = (u[k] - src.originX) / src.dx - 0.5;
      v[k] = (src.originY - v[k]) / src.dy - 0.5;
    }
  };

  // The source window: the bounding box of the lattice's outer ring (the image of the lattice's
  // rectangle is bounded by the image of its edges), two samples wider, clipped to the raster.
  std::vector<double> u;
  std::vector<double> v;
  std::vector<double> ringU;
  std::vector<double> ringV;
  latticeRow(-1, u, v);
  ringU = u;
  ringV = v;
  latticeRow(target.rows(), u, v);
  ringU.insert(ringU.end(), u.begin(), u.end());
  ringV.insert(ringV.end(), v.begin(), v.end());
  std::vector<double> sideX;
  std::vector<double> sideY;
  for (std::ptrdiff_t row = 0; row < target.rows(); ++row) {
    for (const std::ptrdiff_t col : {std::ptrdiff_t{-1}, target.cols()}) {
      sideX.push_back(target.cellCentreX(col));
      sideY.push_back(target.cellCentreY(row));
    }
  }
  transformPoints(toSource, sideX, sideY);
  for (std::size_t k = 0; k < sideX.size(); ++k) {
    ringU.push_back((sideX[k] - src.originX) / src.dx - 0.5);
    ringV.push_back((src.originY - sideY[k]) / src.dy - 0.5);
  }
  double u0 = std::numeric_limits<double>::infinity();
  double v0 = u0;
  double u1 = -u0;
  double v1 = -u0;
  for (std::size_t k = 0; k < ringU.size(); ++k) {
    if (std::isnan(ringU[k])) continue;
    u0 = std::min(u0, ringU[k]);
    u1 = std::max(u1, ringU[k]);
    v0 = std::min(v0, ringV[k]);
    v1 = std::max(v1, ringV[k]);
  }
  const auto clampTo = [](double value, std::ptrdiff_t limit) {
    return static_cast<std::ptrdiff_t>(std::min(std::max(value, 0.0), static_cast<double>(limit)));
  };
  const std::ptrdiff_t col0 = clampTo(std::floor(u0) - 2.0, src.cols);
  const std::ptrdiff_t col1 = clampTo(std::ceil(u1) + 3.0, src.cols);
  const std::ptrdiff_t row0 = clampTo(std::floor(v0) - 2.0, src.rows);
  const std::ptrdiff_t row1 = clampTo(std::ceil(v1) + 3.0, src.rows);
  if (!(u0 <= u1) || col1 <= col0 || row1 <= row0) {
    throw OffMapError(what + ": the reprojected " + (options.window ? "window" : "grid") +
                      " covers no cell of the raster");
  }
  SourceBlock block{CellRange{col0, row0, col1 - col0, row1 - row0}, {}};
  requireCellBudget(path, "source window of the reprojection", block.cells.cols, block.cells.rows,
                    options.maxCells);
  block.heights.resize(static_cast<std::size_t>(block.cells.cols * block.cells.rows));
  const std::string unknown = readCells(raster, block.cells, path, options, block.heights.data());

  // Rolling lattice rows r - 1, r, r + 1 for target row r.
  FloatGrid upper(target, std::numeric_limits<float>::quiet_NaN());
  FloatGrid lower(target, std::numeric_limits<float>::quiet_NaN());
  std::vector<double> ru[3];
  std::vector<double> rv[3];
  latticeRow(-1, ru[0], rv[0]);
  latticeRow(0, ru[1], rv[1]);
  const std::ptrdiff_t blockCol1 = block.cells.col0 + block.cells.cols;
  const std::ptrdiff_t blockRow1 = block.cells.row0 + block.cells.rows;
  for (std::ptrdiff_t row = 0; row < target.rows(); ++row) {
    latticeRow(row + 1, ru[2], rv[2]);
    float* upperRow = upper.row(row);
    float* lowerRow = lower.row(row);
    for (std::ptrdiff_t col = 0; col < target.cols(); ++col) {
      double pu[3][3];
      double pv[3][3];
      bool finite = true;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          pu[a][b] = ru[a][static_cast<std::size_t>(col + b)];
          pv[a][b] = rv[a][static_cast<std::size_t>(col + b)];
          finite = finite && std::isfinite(pu[a][b]) && std::isfinite(pv[a][b]);
        }
      }
      if (!finite) continue;
      double u0c = pu[0][0], u1c = pu[0][0], v0c = pv[0][0], v1c = pv[0][0];
      double bend = 0.0;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          u0c = std::min(u0c, pu[a][b]);
          u1c = std::max(u1c, pu[a][b]);
          v0c = std::min(v0c, pv[a][b]);
          v1c = std::max(v1c, pv[a][b]);
        }
        bend = std::max({bend, std::abs(pu[a][0] - 2.0 * pu[a][1] + pu[a][2]),
                         std::abs(pv[a][0] - 2.0 * pv[a][1] + pv[a][2]),
                         std::abs(pu[0][a] - 2.0 * pu[1][a] + pu[2][a]),
                         std::abs(pv[0][a] - 2.0 * pv[1][a] + pv[2][a])});
      }
      const double margin = kRoundingPixels + bend;
      // The patches meeting [u0c, u1c] span the samples floor(u0c) .. ceil(u1c).
      const auto k0 = static_cast<std::ptrdiff_t>(std::floor(u0c - margin));
      const auto k1 = static_cast<std::ptrdiff_t>(std::ceil(u1c + margin));
      const auto l0 = static_cast<std::ptrdiff_t>(std::floor(v0c - margin));
      const auto l1 = static_cast<std::ptrdiff_t>(std::ceil(v1c + margin));
      // Off the raster (or, never at these margins, off the block read) the ground is unknown.
      if (k0 < block.cells.col0 || l0 < block.cells.row0 || k1 >= blockCol1 || l1 >= blockRow1) continue;
      float hi = -std::numeric_limits<float>::infinity();
      float lo = std::numeric_limits<float>::infinity();
      bool known = true;
      for (std::ptrdiff_t l = l0; l <= l1 && known; ++l) {
        for (std::ptrdiff_t k = k0; k <= k1; ++k) {
          const float h = block.at(k, l);
          if (std::isnan(h)) {
            known = false;
            break;
          }
          hi = std::max(hi, h);
          lo = std::min(lo, h);
        }
      }
      if (!known) continue;
      upperRow[col] = hi;
      lowerRow[col] = lo;
    }
    std::swap(ru[0], ru[1]);
    std::swap(rv[0], rv[1]);
    std::swap(ru[1], ru[2]);
    std::swap(rv[1], rv[2]);
  }
  TerrainEnvelope envelope(ElevationGrid(std::move(upper)), ElevationGrid(std::move(lower)));
  if (envelope.upper.stats().validCells == 0 && !options.acceptAllUnknown) {
    throw NodataError(what + ": none of the " + std::to_string(target.cellCount()) + " cells reprojected" +
                      (options.window ? " in the window" : "") +
                      " has a known height (each needs known source samples all about it; unknown are " +
                      unknown + " and cells off the raster)");
  }
  return envelope;
}

}  // namespace stp
