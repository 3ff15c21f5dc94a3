#pragma once

// Private to src/io: an elevation raster opened under the rules of RasterReadOptions and read cell
// by cell, what readElevationGrid and the reprojection (Reprojection.cpp) share.

#include <cpl_string.h>
#include <gdal.h>

#include <cstddef>
#include <string>
#include <vector>

#include "GdalSession.hpp"
#include "VrtSources.hpp"
#include "stp/io/GeoTiff.hpp"

namespace stp::io {

inline std::string quoted(const std::string& path) { return "'" + path + "'"; }

/// Refuses paths GDAL would resolve to something the user did not name as a file: network and
/// archive prefixes, directories, FIFOs (opening one blocks) and devices.
void requireRegularFile(const std::string& path);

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

/// The georeference of an opened dataset under `options` and `mode`; `southUp` tells whether its
/// rows run from the south. Throws GeoreferenceError, UnsupportedFormatError or ResourceLimitError.
Georeference readGeoreference(GDALDatasetH dataset, const std::string& path, const RasterReadOptions& options,
                              ReadMode mode, bool& southUp);

/// The cell range of a window in a raster, north-up rows.
struct CellRange {
  std::ptrdiff_t col0 = 0;
  std::ptrdiff_t row0 = 0;
  std::ptrdiff_t cols = 0;
  std::ptrdiff_t rows = 0;
};

/// The cells of `raster` that `box` [m] touches (see rasterWindow). Throws InvalidArgumentError for a
/// degenerate box and OffMapError when it shares no cell with the raster.
CellRange windowCells(const GridGeometry& raster, const Bounds& box);

/// The georeference of a window of `raster`.
GridGeometry windowGeometry(const GridGeometry& raster, const CellRange& cells);

/// The drivers `options` allow, for messages.
std::string allowedDriverList(const RasterReadOptions& options);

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

/// Reads cells `cells` (north-up rows) of `raster` as heights [m] into `out` (row-major, north-up,
/// cells.cols per row): nodata, NaN and masked cells become NaN, scale and offset are applied, and
/// a height outside the plausible range is refused. Returns a description of what reads as
/// unknown, for messages.
std::string readCells(const OpenRaster& raster, const CellRange& cells, const std::string& path,
                      const RasterReadOptions& options, float* out);

/// Throws ResourceLimitError naming `what` when cols x rows exceeds `cap` (RasterReadOptions::maxCells).
void requireCellBudget(const std::string& path, const char* what, std::ptrdiff_t cols, std::ptrdiff_t rows,
                       std::size_t cap);

}  // namespace stp::io
