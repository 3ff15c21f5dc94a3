#include "RasterSource.hpp"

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

namespace stp::io {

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

}  // namespace stp::io
