#include "stp/io/GeoTiff.hpp"

#include <cpl_conv.h>
#include <cpl_string.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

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

GridGeometry readGeometry(GDALDatasetH dataset, const std::string& path, const RasterReadOptions& options,
                          bool& southUp) {
  const auto cols = static_cast<std::ptrdiff_t>(GDALGetRasterXSize(dataset));
  const auto rows = static_cast<std::ptrdiff_t>(GDALGetRasterYSize(dataset));
  if (cols < 1 || rows < 1) throw UnsupportedFormatError(quoted(path) + ": raster has no cells");
  const double cells = static_cast<double>(cols) * static_cast<double>(rows);
  const bool whole = !options.window.has_value();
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
  if (std::abs(std::abs(gt[5]) - cellSize) > 1e-9 * cellSize) {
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
    if (!options.allowMissingCrs) {
      throw GeoreferenceError(quoted(path) +
                              ": the raster has no CRS; assign its metric CRS with gdal_edit.py -a_srs "
                              "EPSG:<code>");
    }
  } else {
    if (OSRIsGeographic(srs) != 0) {
      throw GeoreferenceError(quoted(path) +
                              ": the CRS is geographic (degrees); reproject to a metric CRS with "
                              "gdalwarp -t_srs EPSG:<code> -tr <g> <g>");
    }
    char* unitName = nullptr;
    const double metresPerUnit = OSRGetLinearUnits(srs, &unitName);
    if (std::abs(metresPerUnit - 1.0) > 1e-12) {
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
  return GridGeometry(gt[0], originY, cellSize, cols, rows, wkt);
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
  OpenRaster(const std::string& path, const RasterReadOptions& options)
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
    geometry_ = readGeometry(dataset_.get(), path, options, southUp_);
    driver_ = GDALGetDriverShortName(GDALGetDatasetDriver(dataset_.get()));
  }

  GDALDatasetH dataset() const { return dataset_.get(); }
  GDALRasterBandH band() const { return band_; }
  const GridGeometry& geometry() const { return geometry_; }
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
  return {raster.geometry(), raster.driver(), raster.files()};
}

GridGeometry rasterWindow(const GridGeometry& raster, const Bounds& box) {
  return windowGeometry(raster, windowCells(raster, box));
}

ElevationGrid readElevationGrid(const std::string& path, const RasterReadOptions& options) {
  const OpenRaster raster(path, options);
  io::GdalErrorCapture gdalErrors;
  const GDALRasterBandH band = raster.band();
  const bool southUp = raster.southUp();
  const CellRange cells = options.window
                              ? windowCells(raster.geometry(), *options.window)
                              : CellRange{0, 0, raster.geometry().cols(), raster.geometry().rows()};
  if (static_cast<double>(cells.cols) * static_cast<double>(cells.rows) >
      static_cast<double>(options.maxCells)) {
    std::ostringstream message;
    message << quoted(path) << ": the window of " << cells.cols << " x " << cells.rows
            << " cells exceeds the budget of " << options.maxCells << " cells (RasterReadOptions::maxCells)";
    throw ResourceLimitError(message.str());
  }
  const GridGeometry geometry = windowGeometry(raster.geometry(), cells);
  const std::string where = options.window ? " in the window read" : "";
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

  const std::ptrdiff_t cols = geometry.cols();
  const std::ptrdiff_t rows = geometry.rows();
  // File rows of the window: north-up rows row0 .. row0 + rows - 1, counted from the south when the
  // file runs south-up.
  const std::ptrdiff_t firstFileRow = southUp ? raster.geometry().rows() - cells.row0 - rows : cells.row0;
  const int fileCol = static_cast<int>(cells.col0);
  FloatGrid heights(geometry, 0.0f);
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
    float* out = heights.row(row);
    for (std::ptrdiff_t col = 0; col < cols; ++col) {
      const double raw = rowValues[static_cast<std::size_t>(col)];
      const bool masked = rowMask[static_cast<std::size_t>(col)] == 0;
      const bool isNodata = std::isnan(raw) || masked || (hasNodata && raw == nodata);
      if (isNodata) {
        out[col] = std::numeric_limits<float>::quiet_NaN();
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
      out[col] = static_cast<float>(h);
    }
  }
  ElevationGrid dem(std::move(heights));
  if (dem.stats().validCells == 0 && !options.acceptAllUnknown) {
    // Such a grid would load as a map on which every place is unsafe: each later step would
    // answer "nothing valid", which looks like a planning outcome when it is a wrong file.
    std::ostringstream unknown;
    unknown.precision(10);
    unknown << "NaN";
    if (hasNodata) unknown << (maskBand != nullptr ? ", " : " or ") << "the nodata value " << nodata;
    if (maskBand != nullptr) unknown << " or masked";
    throw NodataError(quoted(path) + ": none of its " + std::to_string(dem.stats().nodataCells) + " cells" +
                      where + " has a known height (every cell is " + unknown.str() +
                      "); there is no terrain to plan over");
  }
  return dem;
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
