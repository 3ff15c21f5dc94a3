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
  if (cells > static_cast<double>(options.maxCells)) {
    std::ostringstream message;
    message << quoted(path) << ": " << cols << " x " << rows << " cells exceed the budget of "
            << options.maxCells << " cells (RasterReadOptions::maxCells)";
    throw ResourceLimitError(message.str());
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

ElevationGrid readElevationGrid(const std::string& path, const RasterReadOptions& options) {
  if (!(options.minPlausibleHeight < options.maxPlausibleHeight)) {
    throw InvalidArgumentError("RasterReadOptions: minPlausibleHeight must be below maxPlausibleHeight");
  }
  requireRegularFile(path);
  io::GdalErrorCapture gdalErrors;

  std::vector<const char*> drivers;
  for (const auto& name : options.allowedDrivers) drivers.push_back(name.c_str());
  drivers.push_back(nullptr);
  io::DatasetHandle dataset(GDALOpenEx(path.c_str(),
                                       GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR,
                                       drivers.data(), nullptr, nullptr));
  if (!dataset) {
    // GDAL's "not recognized as a supported file format" means a driver outside the allow-list
    // (or no raster at all); anything else is an I/O failure.
    const GDALDriverH anyDriver = GDALIdentifyDriverEx(path.c_str(), GDAL_OF_RASTER, nullptr, nullptr);
    if (anyDriver != nullptr) {
      throw UnsupportedFormatError(quoted(path) + ": a " + GDALGetDriverShortName(anyDriver) +
                                   " raster; only these drivers are allowed: GTiff (RasterReadOptions)");
    }
    throw IoError(quoted(path) + ": cannot be opened as a raster: " + gdalErrors.lastMessage());
  }
  if (GDALGetRasterCount(dataset.get()) != 1) {
    throw UnsupportedFormatError(quoted(path) + ": has " + std::to_string(GDALGetRasterCount(dataset.get())) +
                                 " bands; an elevation raster has exactly one");
  }
  const GDALRasterBandH band = GDALGetRasterBand(dataset.get(), 1);
  if (GDALDataTypeIsComplex(GDALGetRasterDataType(band)) != 0) {
    throw UnsupportedFormatError(quoted(path) + ": complex-valued band");
  }
  bool southUp = false;
  GridGeometry geometry = readGeometry(dataset.get(), path, options, southUp);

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
  FloatGrid heights(geometry, 0.0f);
  std::vector<double> rowValues(static_cast<std::size_t>(cols));
  std::vector<std::uint8_t> rowMask(static_cast<std::size_t>(cols), 1);
  for (std::ptrdiff_t fileRow = 0; fileRow < rows; ++fileRow) {
    if (GDALRasterIO(band, GF_Read, 0, static_cast<int>(fileRow), static_cast<int>(cols), 1, rowValues.data(),
                     static_cast<int>(cols), 1, GDT_Float64, 0, 0) != CE_None) {
      throw IoError(quoted(path) + ": reading row " + std::to_string(fileRow) +
                    " failed (truncated or corrupt file?): " + gdalErrors.lastMessage());
    }
    if (maskBand != nullptr &&
        GDALRasterIO(maskBand, GF_Read, 0, static_cast<int>(fileRow), static_cast<int>(cols), 1,
                     rowMask.data(), static_cast<int>(cols), 1, GDT_Byte, 0, 0) != CE_None) {
      throw IoError(quoted(path) + ": reading the mask of row " + std::to_string(fileRow) +
                    " failed: " + gdalErrors.lastMessage());
    }
    const std::ptrdiff_t row = southUp ? rows - 1 - fileRow : fileRow;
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
        message << quoted(path) << ": height " << h << " m at cell (" << col << ", " << row
                << ") is outside the plausible range [" << options.minPlausibleHeight << ", "
                << options.maxPlausibleHeight << "] m; if it marks missing data, declare it with "
                << "gdal_edit.py -a_nodata " << raw;
        throw NodataError(message.str());
      }
      out[col] = static_cast<float>(h);
    }
  }
  ElevationGrid dem(std::move(heights));
  if (dem.stats().validCells == 0) {
    // Such a grid would load as a map on which every place is unsafe: each later step would
    // answer "nothing valid", which looks like a planning outcome when it is a wrong file.
    std::ostringstream unknown;
    unknown.precision(10);
    unknown << "NaN";
    if (hasNodata) unknown << (maskBand != nullptr ? ", " : " or ") << "the nodata value " << nodata;
    if (maskBand != nullptr) unknown << " or masked";
    throw NodataError(quoted(path) + ": none of its " + std::to_string(dem.stats().nodataCells) +
                      " cells has a known height (every cell is " + unknown.str() +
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
