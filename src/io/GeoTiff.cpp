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
#include "VrtSources.hpp"

namespace stp {
namespace {

std::string quoted(const std::string& path) { return "'" + path + "'"; }

/// Owns an OGRSpatialReferenceH.
struct SpatialReferenceDeleter {
  void operator()(void* srs) const { OSRDestroySpatialReference(static_cast<OGRSpatialReferenceH>(srs)); }
};
using SpatialReference = std::unique_ptr<void, SpatialReferenceDeleter>;

SpatialReference spatialReferenceFromWkt(const std::string& wkt, const std::string& context) {
  SpatialReference srs(OSRNewSpatialReference(nullptr));
  if (!srs) throw GeoreferenceError(context + ": GDAL could not create a spatial reference");
  const char* text = wkt.c_str();
  if (OSRImportFromWkt(static_cast<OGRSpatialReferenceH>(srs.get()), const_cast<char**>(&text)) !=
      OGRERR_NONE) {
    throw GeoreferenceError(context + ": the CRS WKT cannot be parsed");
  }
  return srs;
}

/// Refuses paths GDAL would resolve to something the user did not name as a file: network and
/// archive prefixes, directories, FIFOs (opening one blocks) and devices.
void requireRegularFile(const std::string& path) {
  if (path.empty()) throw IoError("empty path given for an elevation raster");
  if (path.rfind("/vsimem/", 0) == 0) return;
  if (path.rfind("/vsi", 0) == 0) {
    throw IoError(quoted(path) + ": GDAL virtual file systems other than /vsimem/ are not opened");
  }
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || status.type() == std::filesystem::file_type::not_found) {
    throw IoError(quoted(path) + ": no such file");
  }
  if (status.type() == std::filesystem::file_type::directory) {
    throw IoError(quoted(path) + ": is a directory, not an elevation raster");
  }
  if (status.type() != std::filesystem::file_type::regular) {
    throw IoError(quoted(path) + ": is not a regular file (FIFO, socket or device)");
  }
}

/// What readElevationGrid reads a raster for: a metric grid as it is, or the source of a
/// reprojection, whose CRS may be geographic and whose cells may be rectangular (in degrees).
enum class ReadMode { kMetric, kReprojectionSource };

/// A north-up raster's georeference: cell (c, r) (r from the north) covers
/// [originX + c dx, originX + (c + 1) dx] x [originY - (r + 1) dy, originY - r dy] in its CRS's units.
struct Georeference {
  double originX = 0.0;
  double originY = 0.0;
  double dx = 1.0;
  double dy = 1.0;
  std::ptrdiff_t cols = 0;
  std::ptrdiff_t rows = 0;
  std::string crsWkt;
};

Georeference readGeoreference(GDALDatasetH dataset, const std::string& path, const RasterReadOptions& options,
                              ReadMode mode, bool& southUp) {
  const auto cols = static_cast<std::ptrdiff_t>(GDALGetRasterXSize(dataset));
  const auto rows = static_cast<std::ptrdiff_t>(GDALGetRasterYSize(dataset));
  if (cols < 1 || rows < 1) throw UnsupportedFormatError(quoted(path) + ": raster has no cells");
  const double cells = static_cast<double>(cols) * static_cast<double>(rows);
  // A reprojection reads a window of its source, which has its own cap (readReprojectedElevation).
  const bool whole = !options.window.has_value() && mode == ReadMode::kMetric;
  for (const auto& [cap, name] : {std::pair{options.maxRasterCells, "maxRasterCells"},
                                  std::pair{whole ? options.maxCells : options.maxRasterCells, "maxCells"}}) {
    if (cells > static_cast<double>(cap)) {
      std::ostringstream message;
      message << quoted(path) << ": " << cols << " x " << rows << " cells exceed the budget of " << cap
              << " cells (RasterReadOptions::" << name << ")";
      if (whole && cap == options.maxCells) message << "; read a window of it (RasterReadOptions::window)";
      throw ResourceLimitError(message.str());
    }
  }

  double gt[6] = {0, 1, 0, 0, 0, 1};
  if (GDALGetGeoTransform(dataset, gt) != CE_None) {
    throw GeoreferenceError(quoted(path) + ": the raster has no geotransform");
  }
  for (double v : gt) {
    if (!std::isfinite(v)) throw GeoreferenceError(quoted(path) + ": the geotransform is not finite");
  }
  if (gt[2] != 0.0 || gt[4] != 0.0) {
    throw GeoreferenceError(quoted(path) +
                            ": the geotransform is rotated or sheared; warp it north-up first "
                            "(gdalwarp -t_srs <crs> in.tif out.tif)");
  }
  if (gt[1] <= 0.0) {
    throw GeoreferenceError(quoted(path) + ": columns must run towards east (positive pixel width)");
  }
  if (gt[5] == 0.0) throw GeoreferenceError(quoted(path) + ": the pixel height is zero");
  const double cellSize = gt[1];
  if (mode == ReadMode::kMetric && std::abs(std::abs(gt[5]) - cellSize) > 1e-9 * cellSize) {
    std::ostringstream message;
    message.precision(12);
    message << quoted(path) << ": cells are not square (" << gt[1] << " x " << std::abs(gt[5])
            << "); resample with gdalwarp -tr <g> <g>";
    throw GeoreferenceError(message.str());
  }
  southUp = gt[5] > 0.0;
  const double originY = southUp ? gt[3] + static_cast<double>(rows) * gt[5] : gt[3];

  std::string wkt;
  const OGRSpatialReferenceH srs = GDALGetSpatialRef(dataset);
  if (srs == nullptr) {
    if (mode == ReadMode::kReprojectionSource) {
      throw GeoreferenceError(quoted(path) + ": the raster has no CRS, so it cannot be reprojected");
    }
    if (!options.allowMissingCrs) {
      throw GeoreferenceError(quoted(path) +
                              ": the raster has no CRS; assign its metric CRS with gdal_edit.py -a_srs "
                              "EPSG:<code>");
    }
  } else {
    if (mode == ReadMode::kMetric && OSRIsGeographic(srs) != 0) {
      throw GeoreferenceError(
          quoted(path) +
          ": the CRS is geographic (degrees); read it reprojected to a metric CRS "
          "(--reproject auto|EPSG:<code> --resolution <m> of stp, "
          "readReprojectedElevation), or warp it with gdalwarp -t_srs EPSG:<code> -tr <g> <g>");
    }
    char* unitName = nullptr;
    const double metresPerUnit = OSRGetLinearUnits(srs, &unitName);
    if (mode == ReadMode::kMetric && std::abs(metresPerUnit - 1.0) > 1e-12) {
      throw GeoreferenceError(quoted(path) + ": the CRS unit is '" + (unitName ? unitName : "?") +
                              "', not metres; reproject to a metric CRS");
    }
    char* text = nullptr;
    const char* wktOptions[] = {"FORMAT=WKT2_2019", nullptr};
    if (OSRExportToWktEx(srs, &text, wktOptions) != OGRERR_NONE || text == nullptr) {
      CPLFree(text);
      throw GeoreferenceError(quoted(path) + ": the CRS cannot be exported as WKT");
    }
    wkt = text;
    CPLFree(text);
  }
  return Georeference{gt[0], originY, cellSize, std::abs(gt[5]), cols, rows, wkt};
}

}  // namespace

namespace {

/// The cell range of a window in a raster, north-up rows.
struct CellRange {
  std::ptrdiff_t col0 = 0;
  std::ptrdiff_t row0 = 0;
  std::ptrdiff_t cols = 0;
  std::ptrdiff_t rows = 0;
};

CellRange windowCells(const GridGeometry& raster, const Bounds& box) {
  const bool finite = std::isfinite(box.minX) && std::isfinite(box.minY) && std::isfinite(box.maxX) &&
                      std::isfinite(box.maxY);
  if (!finite || !(box.minX < box.maxX) || !(box.minY < box.maxY)) {
    std::ostringstream message;
    message.precision(12);
    message << "the window " << box.minX << "," << box.minY << "," << box.maxX << "," << box.maxY
            << " is not a box: it needs finite xmin < xmax and ymin < ymax [m]";
    throw InvalidArgumentError(message.str());
  }
  const double g = raster.cellSize();
  const auto clamp = [](double value, std::ptrdiff_t limit) {
    return static_cast<std::ptrdiff_t>(std::min(std::max(value, 0.0), static_cast<double>(limit)));
  };
  // Outward: the first cell any part of the box lies in, one past the last.
  const std::ptrdiff_t col0 = clamp(std::floor((box.minX - raster.originX()) / g), raster.cols());
  const std::ptrdiff_t col1 = clamp(std::ceil((box.maxX - raster.originX()) / g), raster.cols());
  const std::ptrdiff_t row0 = clamp(std::floor((raster.originY() - box.maxY) / g), raster.rows());
  const std::ptrdiff_t row1 = clamp(std::ceil((raster.originY() - box.minY) / g), raster.rows());
  if (col1 <= col0 || row1 <= row0) {
    const Bounds b = raster.bounds();
    std::ostringstream message;
    message.precision(12);
    message << "the window " << box.minX << "," << box.minY << "," << box.maxX << "," << box.maxY
            << " shares no cell with the raster, which covers " << b.minX << "," << b.minY << "," << b.maxX
            << "," << b.maxY << " [m]";
    throw OffMapError(message.str());
  }
  return {col0, row0, col1 - col0, row1 - row0};
}

GridGeometry windowGeometry(const GridGeometry& raster, const CellRange& cells) {
  const double g = raster.cellSize();
  return GridGeometry(raster.originX() + static_cast<double>(cells.col0) * g,
                      raster.originY() - static_cast<double>(cells.row0) * g, g, cells.cols, cells.rows,
                      raster.crsWkt());
}

std::string allowedDriverList(const RasterReadOptions& options) {
  std::string list;
  for (const auto& name : options.allowedDrivers) list += (list.empty() ? "" : ", ") + name;
  if (options.allowVrt) list += (list.empty() ? "" : ", ") + std::string("VRT");
  return list.empty() ? "none" : list;
}

/// An elevation raster opened under the rules of RasterReadOptions, its pixels not yet read.
class OpenRaster {
 public:
  OpenRaster(const std::string& path, const RasterReadOptions& options, ReadMode mode = ReadMode::kMetric)
      : dataset_(open(path, options, files_)) {
    if (GDALGetRasterCount(dataset_.get()) != 1) {
      throw UnsupportedFormatError(quoted(path) + ": has " +
                                   std::to_string(GDALGetRasterCount(dataset_.get())) +
                                   " bands; an elevation raster has exactly one");
    }
    band_ = GDALGetRasterBand(dataset_.get(), 1);
    if (GDALDataTypeIsComplex(GDALGetRasterDataType(band_)) != 0) {
      throw UnsupportedFormatError(quoted(path) + ": complex-valued band");
    }
    georeference_ = readGeoreference(dataset_.get(), path, options, mode, southUp_);
    if (mode == ReadMode::kMetric) {
      const Georeference& r = georeference_;
      geometry_ = GridGeometry(r.originX, r.originY, r.dx, r.cols, r.rows, r.crsWkt);
    }
    driver_ = GDALGetDriverShortName(GDALGetDatasetDriver(dataset_.get()));
  }

  GDALDatasetH dataset() const { return dataset_.get(); }
  GDALRasterBandH band() const { return band_; }
  /// The raster's grid (ReadMode::kMetric only).
  const GridGeometry& geometry() const { return geometry_; }
  const Georeference& georeference() const { return georeference_; }
  bool southUp() const { return southUp_; }
  const std::string& driver() const { return driver_; }
  const std::vector<std::string>& files() const { return files_; }

 private:
  static GDALDatasetH open(const std::string& path, const RasterReadOptions& options,
                           std::vector<std::string>& files) {
    if (!(options.minPlausibleHeight < options.maxPlausibleHeight)) {
      throw InvalidArgumentError("RasterReadOptions: minPlausibleHeight must be below maxPlausibleHeight");
    }
    for (const auto& name : options.allowedDrivers) {
      if (name == "VRT") {
        throw InvalidArgumentError(
            "RasterReadOptions: VRT is opened with allowVrt (which inspects its sources), not through "
            "allowedDrivers");
      }
    }
    requireRegularFile(path);
    io::GdalErrorCapture gdalErrors;
    const GDALDriverH identified = GDALIdentifyDriverEx(path.c_str(), GDAL_OF_RASTER, nullptr, nullptr);
    const bool isVrt = identified != nullptr && std::string(GDALGetDriverShortName(identified)) == "VRT";
    if (isVrt && !options.allowVrt) {
      throw UnsupportedFormatError(
          quoted(path) +
          ": a VRT raster, which may point at any file or URL; only these drivers "
          "are allowed: " +
          allowedDriverList(options) +
          " (a VRT mosaic is opened with RasterReadOptions::allowVrt: --allow-vrt of stp plan, surfaces, "
          "serve and simulate)");
    }
    // Every source of a VRT is checked before GDAL opens it (GDAL may open sources at once).
    files = isVrt ? io::inspectVrt(path, options).files : std::vector<std::string>{path};

    std::vector<const char*> drivers;
    if (isVrt) {
      drivers.push_back("VRT");
    } else {
      for (const auto& name : options.allowedDrivers) drivers.push_back(name.c_str());
    }
    drivers.push_back(nullptr);
    GDALDatasetH dataset = GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR,
                                      drivers.data(), nullptr, nullptr);
    if (dataset == nullptr) {
      // GDAL's "not recognized as a supported file format" means a driver outside the allow-list
      // (or no raster at all); anything else is an I/O failure.
      if (identified != nullptr && !isVrt) {
        throw UnsupportedFormatError(quoted(path) + ": a " + GDALGetDriverShortName(identified) +
                                     " raster; only these drivers are allowed: " +
                                     allowedDriverList(options) + " (RasterReadOptions)");
      }
      throw IoError(quoted(path) + ": cannot be opened as a raster: " + gdalErrors.lastMessage());
    }
    if (isVrt) {
      // What GDAL itself resolved must be local files too (the inspection already required it).
      io::DatasetHandle guard(dataset);
      char** list = GDALGetFileList(dataset);
      std::string offending;
      for (char** entry = list; entry != nullptr && *entry != nullptr; ++entry) {
        const std::string file = *entry;
        if (file.rfind("/vsi", 0) == 0 && file.rfind("/vsimem/", 0) != 0 && offending.empty())
          offending = file;
      }
      CSLDestroy(list);
      if (!offending.empty()) {
        const std::string& file = offending;
        throw IoError(quoted(path) + ": GDAL resolves a source to " + quoted(file) +
                      ", which is not a local file");
      }
      guard.release();
    }
    return dataset;
  }

  std::vector<std::string> files_;
  io::DatasetHandle dataset_;
  GDALRasterBandH band_ = nullptr;
  Georeference georeference_;
  GridGeometry geometry_;
  bool southUp_ = false;
  std::string driver_;
};

}  // namespace

RasterDescription describeElevationRaster(const std::string& path, const RasterReadOptions& options) {
  RasterReadOptions whole = options;
  // The raster is described, not read: only the cap on its declared size applies.
  whole.window = Bounds{};
  const OpenRaster raster(path, whole);
  return {raster.geometry(), raster.driver(), raster.files(), raster.geometry().cellCount()};
}

GridGeometry rasterWindow(const GridGeometry& raster, const Bounds& box) {
  return windowGeometry(raster, windowCells(raster, box));
}

namespace {

/// Reads cells `cells` (north-up rows) of `raster` as heights [m] into `out` (row-major, north-up,
/// cells.cols per row): nodata, NaN and masked cells become NaN, scale and offset are applied, and
/// a height outside the plausible range is refused. Returns a description of what reads as
/// unknown, for messages.
std::string readCells(const OpenRaster& raster, const CellRange& cells, const std::string& path,
                      const RasterReadOptions& options, float* out) {
  io::GdalErrorCapture gdalErrors;
  const GDALRasterBandH band = raster.band();
  const bool southUp = raster.southUp();
  int hasNodata = 0;
  const double nodata = GDALGetRasterNoDataValue(band, &hasNodata);
  int hasScale = 0;
  int hasOffset = 0;
  double scale = GDALGetRasterScale(band, &hasScale);
  double offset = GDALGetRasterOffset(band, &hasOffset);
  if (!hasScale) scale = 1.0;
  if (!hasOffset) offset = 0.0;
  if (!std::isfinite(scale) || !std::isfinite(offset) || scale == 0.0) {
    throw UnsupportedFormatError(quoted(path) + ": unusable scale/offset metadata");
  }
  // A mask band other than "all valid" or "from nodata" (an alpha band, a .msk file) is honoured.
  const int maskFlags = GDALGetMaskFlags(band);
  const bool useMaskBand = (maskFlags & (GMF_ALL_VALID | GMF_NODATA)) == 0;
  const GDALRasterBandH maskBand = useMaskBand ? GDALGetMaskBand(band) : nullptr;

  const std::ptrdiff_t cols = cells.cols;
  const std::ptrdiff_t rows = cells.rows;
  // File rows of the window: north-up rows row0 .. row0 + rows - 1, counted from the south when the
  // file runs south-up.
  const std::ptrdiff_t firstFileRow = southUp ? raster.georeference().rows - cells.row0 - rows : cells.row0;
  const int fileCol = static_cast<int>(cells.col0);
  std::vector<double> rowValues(static_cast<std::size_t>(cols));
  std::vector<std::uint8_t> rowMask(static_cast<std::size_t>(cols), 1);
  for (std::ptrdiff_t windowRow = 0; windowRow < rows; ++windowRow) {
    const std::ptrdiff_t fileRow = firstFileRow + windowRow;
    if (GDALRasterIO(band, GF_Read, fileCol, static_cast<int>(fileRow), static_cast<int>(cols), 1,
                     rowValues.data(), static_cast<int>(cols), 1, GDT_Float64, 0, 0) != CE_None) {
      throw IoError(quoted(path) + ": reading row " + std::to_string(fileRow) +
                    " failed (truncated or corrupt file?): " + gdalErrors.lastMessage());
    }
    if (maskBand != nullptr &&
        GDALRasterIO(maskBand, GF_Read, fileCol, static_cast<int>(fileRow), static_cast<int>(cols), 1,
                     rowMask.data(), static_cast<int>(cols), 1, GDT_Byte, 0, 0) != CE_None) {
      throw IoError(quoted(path) + ": reading the mask of row " + std::to_string(fileRow) +
                    " failed: " + gdalErrors.lastMessage());
    }
    const std::ptrdiff_t row = southUp ? rows - 1 - windowRow : windowRow;
    float* outRow = out + row * cols;
    for (std::ptrdiff_t col = 0; col < cols; ++col) {
      const double raw = rowValues[static_cast<std::size_t>(col)];
      const bool masked = rowMask[static_cast<std::size_t>(col)] == 0;
      const bool isNodata = std::isnan(raw) || masked || (hasNodata && raw == nodata);
      if (isNodata) {
        outRow[col] = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      const double h = raw * scale + offset;
      if (!(h >= options.minPlausibleHeight && h <= options.maxPlausibleHeight)) {
        std::ostringstream message;
        message.precision(10);
        message << quoted(path) << ": height " << h << " m at cell (" << col + cells.col0 << ", "
                << row + cells.row0 << ") is outside the plausible range [" << options.minPlausibleHeight
                << ", " << options.maxPlausibleHeight << "] m; if it marks missing data, declare it with "
                << "gdal_edit.py -a_nodata " << raw;
        throw NodataError(message.str());
      }
      outRow[col] = static_cast<float>(h);
    }
  }
  std::ostringstream unknown;
  unknown.precision(10);
  unknown << "NaN";
  if (hasNodata) unknown << (maskBand != nullptr ? ", " : " or ") << "the nodata value " << nodata;
  if (maskBand != nullptr) unknown << " or masked";
  return unknown.str();
}

void requireCellBudget(const std::string& path, const char* what, std::ptrdiff_t cols, std::ptrdiff_t rows,
                       std::size_t cap) {
  if (static_cast<double>(cols) * static_cast<double>(rows) > static_cast<double>(cap)) {
    std::ostringstream message;
    message << quoted(path) << ": the " << what << " of " << cols << " x " << rows
            << " cells exceeds the budget of " << cap << " cells (RasterReadOptions::maxCells)";
    throw ResourceLimitError(message.str());
  }
}

}  // namespace

ElevationGrid readElevationGrid(const std::string& path, const RasterReadOptions& options) {
  const OpenRaster raster(path, options);
  const CellRange cells = options.window
                              ? windowCells(raster.geometry(), *options.window)
                              : CellRange{0, 0, raster.geometry().cols(), raster.geometry().rows()};
  requireCellBudget(path, "window", cells.cols, cells.rows, options.maxCells);
  const GridGeometry geometry = windowGeometry(raster.geometry(), cells);
  const std::string where = options.window ? " in the window read" : "";
  FloatGrid heights(geometry, 0.0f);
  const std::string unknown = readCells(raster, cells, path, options, heights.data());
  ElevationGrid dem(std::move(heights));
  if (dem.stats().validCells == 0 && !options.acceptAllUnknown) {
    // Such a grid would load as a map on which every place is unsafe: each later step would
    // answer "nothing valid", which looks like a planning outcome when it is a wrong file.
    throw NodataError(quoted(path) + ": none of its " + std::to_string(dem.stats().nodataCells) + " cells" +
                      where + " has a known height (every cell is " + unknown +
                      "); there is no terrain to plan over");
  }
  return dem;
}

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

namespace {

/// The CRS to tag a written file with. A WKT2 CRS names its datum and ellipsoid without their
/// authority codes, and GDAL's GeoTIFF writer then looks each up in PROJ's database by name, a
/// search that costs more than compressing a small layer, for every file. When the CRS is exactly
/// its authority's definition (the usual case: one read from a file with an EPSG code), that
/// definition, which carries every code, is written instead: the same CRS, found by code.
SpatialReference crsForWriting(const std::string& wkt, const std::string& context) {
  SpatialReference parsed = spatialReferenceFromWkt(wkt, context);
  auto* handle = static_cast<OGRSpatialReferenceH>(parsed.get());
  const char* authority = OSRGetAuthorityName(handle, nullptr);
  const char* code = OSRGetAuthorityCode(handle, nullptr);
  if (authority == nullptr || code == nullptr) return parsed;
  SpatialReference byCode(OSRNewSpatialReference(nullptr));
  auto* byCodeHandle = static_cast<OGRSpatialReferenceH>(byCode.get());
  if (!byCode ||
      OSRSetFromUserInput(byCodeHandle, (std::string(authority) + ":" + code).c_str()) != OGRERR_NONE ||
      OSRIsSame(handle, byCodeHandle) == 0) {
    return parsed;
  }
  return byCode;
}

/// GDAL creation options for `options`; the strings live as long as the returned vector.
std::vector<std::string> creationOptions(const GeoTiffWriteOptions& options, bool floats) {
  const bool zstd = options.compression == GeoTiffCompression::kZstd;
  const int maxLevel = zstd ? 22 : 12;
  if (options.level < 1 || options.level > maxLevel) {
    throw InvalidArgumentError(std::string(zstd ? "ZSTD" : "DEFLATE") + " level must be in [1, " +
                               std::to_string(maxLevel) + "], got " + std::to_string(options.level));
  }
  return {zstd ? "COMPRESS=ZSTD" : "COMPRESS=DEFLATE",
          (zstd ? "ZSTD_LEVEL=" : "ZLEVEL=") + std::to_string(options.level),
          floats && options.predictor == FloatPredictor::kFloatingPoint ? "PREDICTOR=3" : "PREDICTOR=2",
          "TILED=YES"};
}

template <typename T>
void writeLayer(const Grid<T>& layer, const std::string& path, const GeoTiffWriteOptions& options,
                GDALDataType type, bool floats) {
  const std::vector<std::string> optionText = creationOptions(options, floats);
  std::vector<const char*> createOptions;
  for (const std::string& option : optionText) createOptions.push_back(option.c_str());
  createOptions.push_back(nullptr);
  io::GdalErrorCapture gdalErrors;
  const GDALDriverH driver = GDALGetDriverByName("GTiff");
  if (driver == nullptr) throw IoError("GDAL has no GTiff driver");
  const GridGeometry& g = layer.geometry();
  io::DatasetHandle dataset(GDALCreate(driver, path.c_str(), static_cast<int>(g.cols()),
                                       static_cast<int>(g.rows()), 1, type,
                                       const_cast<char**>(createOptions.data())));
  if (!dataset) throw IoError(quoted(path) + ": cannot be created: " + gdalErrors.lastMessage());
  double gt[6] = {g.originX(), g.cellSize(), 0.0, g.originY(), 0.0, -g.cellSize()};
  if (GDALSetGeoTransform(dataset.get(), gt) != CE_None) {
    throw IoError(quoted(path) + ": setting the geotransform failed: " + gdalErrors.lastMessage());
  }
  if (!g.crsWkt().empty()) {
    const SpatialReference srs = crsForWriting(g.crsWkt(), quoted(path));
    if (GDALSetSpatialRef(dataset.get(), static_cast<OGRSpatialReferenceH>(srs.get())) != CE_None) {
      throw IoError(quoted(path) + ": setting the CRS failed: " + gdalErrors.lastMessage());
    }
  }
  const GDALRasterBandH band = GDALGetRasterBand(dataset.get(), 1);
  if (floats && GDALSetRasterNoDataValue(band, std::numeric_limits<double>::quiet_NaN()) != CE_None) {
    throw IoError(quoted(path) + ": setting nodata failed: " + gdalErrors.lastMessage());
  }
  if (GDALRasterIO(band, GF_Write, 0, 0, static_cast<int>(g.cols()), static_cast<int>(g.rows()),
                   const_cast<T*>(layer.data()), static_cast<int>(g.cols()), static_cast<int>(g.rows()), type,
                   0, 0) != CE_None) {
    throw IoError(quoted(path) + ": writing the pixels failed: " + gdalErrors.lastMessage());
  }
  dataset.close();
  if (gdalErrors.failed())
    throw IoError(quoted(path) + ": closing the file failed: " + gdalErrors.lastMessage());
}

}  // namespace

void writeGeoTiff(const FloatGrid& layer, const std::string& path, const GeoTiffWriteOptions& options) {
  writeLayer(layer, path, options, GDT_Float32, true);
}

void writeGeoTiff(const MaskGrid& mask, const std::string& path, const GeoTiffWriteOptions& options) {
  writeLayer(mask, path, options, GDT_Byte, false);
}

std::string crsWktFromDefinition(const std::string& definition) {
  io::GdalErrorCapture gdalErrors;
  SpatialReference srs(OSRNewSpatialReference(nullptr));
  if (!srs ||
      OSRSetFromUserInput(static_cast<OGRSpatialReferenceH>(srs.get()), definition.c_str()) != OGRERR_NONE) {
    throw GeoreferenceError("cannot resolve the CRS '" + definition + "': " + gdalErrors.lastMessage());
  }
  char* text = nullptr;
  const char* wktOptions[] = {"FORMAT=WKT2_2019", nullptr};
  if (OSRExportToWktEx(static_cast<OGRSpatialReferenceH>(srs.get()), &text, wktOptions) != OGRERR_NONE ||
      text == nullptr) {
    CPLFree(text);
    throw GeoreferenceError("cannot export the CRS '" + definition + "' as WKT");
  }
  std::string wkt(text);
  CPLFree(text);
  return wkt;
}

CrsDescription describeCrs(const std::string& crsWkt) {
  CrsDescription description;
  if (crsWkt.empty()) {
    description.name = "none";
    return description;
  }
  io::GdalErrorCapture gdalErrors;
  SpatialReference srs = spatialReferenceFromWkt(crsWkt, "describeCrs");
  auto* handle = static_cast<OGRSpatialReferenceH>(srs.get());
  const char* name = OSRGetName(handle);
  description.name = name != nullptr ? name : "unnamed";
  const char* authorityName = OSRGetAuthorityName(handle, nullptr);
  const char* authorityCode = OSRGetAuthorityCode(handle, nullptr);
  if (authorityName != nullptr && authorityCode != nullptr) {
    description.authority = std::string(authorityName) + ":" + authorityCode;
  }
  description.projected = OSRIsProjected(handle) != 0;
  const bool planar = description.projected || OSRIsLocal(handle) != 0;
  description.metric = planar && std::abs(OSRGetLinearUnits(handle, nullptr) - 1.0) <= 1e-12;
  return description;
}

}  // namespace stp
