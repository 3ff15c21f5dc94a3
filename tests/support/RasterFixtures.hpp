#pragma once

// Test-only: writes rasters with GDAL directly, so the loader is tested against files it did not
// write itself (rotated, sheared, multi-band, int16, south-up, ...).

#include <cpl_error.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace stp::test {

struct RasterSpec {
  int cols = 8;
  int rows = 6;
  int bands = 1;
  GDALDataType type = GDT_Float32;
  std::array<double, 6> geoTransform{600000.0, 10.0, 0.0, 200000.0, 0.0, -10.0};
  std::string crs = "EPSG:21781";  ///< empty: no CRS
  std::optional<double> nodata;
  std::optional<double> scale;
  std::optional<double> offset;
  std::string driver = "GTiff";
};

/// Writes `values` (row-major, file row order, one band's worth repeated for every band).
inline void writeRaster(const std::string& path, const RasterSpec& spec, const std::vector<double>& values) {
  GDALAllRegister();
  GDALDriverH driver = GDALGetDriverByName(spec.driver.c_str());
  if (driver == nullptr) throw std::runtime_error("no GDAL driver " + spec.driver);
  GDALDatasetH ds = GDALCreate(driver, path.c_str(), spec.cols, spec.rows, spec.bands, spec.type, nullptr);
  if (ds == nullptr) throw std::runtime_error("cannot create " + path + ": " + CPLGetLastErrorMsg());
  std::array<double, 6> gt = spec.geoTransform;
  GDALSetGeoTransform(ds, gt.data());
  if (!spec.crs.empty()) {
    OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
    OSRSetFromUserInput(srs, spec.crs.c_str());
    GDALSetSpatialRef(ds, srs);
    OSRDestroySpatialReference(srs);
  }
  for (int b = 1; b <= spec.bands; ++b) {
    GDALRasterBandH band = GDALGetRasterBand(ds, b);
    if (spec.nodata) GDALSetRasterNoDataValue(band, *spec.nodata);
    if (spec.scale) GDALSetRasterScale(band, *spec.scale);
    if (spec.offset) GDALSetRasterOffset(band, *spec.offset);
    std::vector<double> copy = values;
    if (GDALRasterIO(band, GF_Write, 0, 0, spec.cols, spec.rows, copy.data(), spec.cols, spec.rows,
                     GDT_Float64, 0, 0) != CE_None) {
      GDALClose(ds);
      throw std::runtime_error("cannot write " + path);
    }
  }
  GDALClose(ds);
}

/// Values 1000 + 10 * col + row (file order), so any flip or shift shows.
inline std::vector<double> rampValues(int cols, int rows) {
  std::vector<double> values(static_cast<std::size_t>(cols * rows));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) values[static_cast<std::size_t>(r * cols + c)] = 1000.0 + 10.0 * c + r;
  }
  return values;
}

}  // namespace stp::test
