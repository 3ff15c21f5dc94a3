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

#include "GdalSession.hpp"
#include "RasterSource.hpp"

namespace stp {

using io::CellRange;
using io::OpenRaster;
using io::quoted;
using io::readCells;
using io::requireCellBudget;
using io::windowCells;
using io::windowGeometry;

namespace {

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
