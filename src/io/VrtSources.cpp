#include "VrtSources.hpp"

#include <cpl_conv.h>
#include <cpl_minixml.h>
#include <cpl_vsi.h>
#include <gdal.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "GdalSession.hpp"

namespace stp::io {
namespace {

constexpr int kMaxNesting = 8;
constexpr long long kMaxXmlBytes = 64LL << 20;

std::string quoted(const std::string& path) { return "'" + path + "'"; }

struct XmlDeleter {
  void operator()(CPLXMLNode* node) const { CPLDestroyXMLNode(node); }
};

/// The identity of a file for the self-reference test: the canonical path of a local file, the
/// path itself for a GDAL in-memory file.
std::string identity(const std::string& path) {
  if (path.rfind("/vsimem/", 0) == 0) return path;
  std::error_code error;
  const std::filesystem::path canonical = std::filesystem::canonical(path, error);
  return error ? path : canonical.string();
}

/// A declared size attribute of a VRTDataset: a whole number >= 1.
long long declaredSize(const CPLXMLNode* dataset, const char* attribute, const std::string& path) {
  const char* text = CPLGetXMLValue(dataset, attribute, nullptr);
  if (text == nullptr) throw UnsupportedFormatError(quoted(path) + ": the VRT declares no " + attribute);
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || value < 1) {
    throw UnsupportedFormatError(quoted(path) + ": the VRT's " + attribute + " '" + text +
                                 "' is not a positive whole number");
  }
  return value;
}

class Inspector {
 public:
  explicit Inspector(const RasterReadOptions& options) : options_(options) {}

  void inspect(const std::string& path, int depth) {
    if (depth > kMaxNesting) {
      throw IoError(quoted(path) + ": VRTs nest deeper than " + std::to_string(kMaxNesting) + " levels");
    }
    VSIStatBufL stat;
    if (VSIStatL(path.c_str(), &stat) != 0) throw IoError(quoted(path) + ": no such file");
    if (static_cast<long long>(stat.st_size) > kMaxXmlBytes) {
      throw ResourceLimitError(quoted(path) + ": a VRT of " + std::to_string(stat.st_size) +
                               " bytes is larger than the 64 MiB accepted");
    }
    GdalErrorCapture gdalErrors;
    const std::unique_ptr<CPLXMLNode, XmlDeleter> tree(CPLParseXMLFile(path.c_str()));
    if (!tree) throw IoError(quoted(path) + ": the VRT is not well-formed XML: " + gdalErrors.lastMessage());
    const CPLXMLNode* dataset = CPLGetXMLNode(tree.get(), "=VRTDataset");
    if (dataset == nullptr) throw UnsupportedFormatError(quoted(path) + ": not a raster VRT (no VRTDataset)");
    const long long cols = declaredSize(dataset, "rasterXSize", path);
    const long long rows = declaredSize(dataset, "rasterYSize", path);
    const double cells = static_cast<double>(cols) * static_cast<double>(rows);
    // The whole raster is read when the top VRT is read without a window.
    const bool whole = depth == 0 && !options_.window.has_value();
    for (const auto& [cap, name] :
         {std::pair{options_.maxRasterCells, "maxRasterCells"},
          std::pair{whole ? options_.maxCells : options_.maxRasterCells, "maxCells"}}) {
      if (cells > static_cast<double>(cap)) {
        throw ResourceLimitError(quoted(path) + ": the VRT declares " + std::to_string(cols) + " x " +
                                 std::to_string(rows) + " cells, more than the budget of " +
                                 std::to_string(cap) + " cells (RasterReadOptions::" + name + ")" +
                                 (whole && cap == options_.maxCells ? "; read a window of it" : ""));
      }
    }
    chain_.push_back(identity(path));
    files_.push_back(path);
    walk(dataset, path, depth);
    chain_.pop_back();
  }

  std::vector<std::string> files() const { return files_; }

 private:
  void walk(const CPLXMLNode* node, const std::string& vrt, int depth) {
    for (const CPLXMLNode* child = node; child != nullptr; child = child->psNext) {
      if (child->eType != CXT_Element) continue;
      const std::string name = child->pszValue;
      if (CPLGetXMLValue(child, "subClass", nullptr) != nullptr) {
        throw UnsupportedFormatError(quoted(vrt) + ": a " + CPLGetXMLValue(child, "subClass", "") +
                                     " is not a plain mosaic; only VRTs that place source rasters are read");
      }
      if (name == "SourceDataset" || name == "PixelFunctionType" || name == "PixelFunctionCode") {
        throw UnsupportedFormatError(quoted(vrt) + ": <" + name +
                                     "> is not part of a plain mosaic; only VRTs that place source rasters "
                                     "are read");
      }
      if (name == "KernelFilteredSource" || name == "AveragedSource") {
        throw UnsupportedFormatError(quoted(vrt) + ": a <" + name +
                                     "> smooths or averages the terrain, which can lower its peaks; only "
                                     "sources placed cell for cell are read");
      }
      resampling(child, vrt);
      if (name == "SourceFilename") {
        source(child, vrt, depth);
        continue;
      }
      walk(child->psChild, vrt, depth);
    }
  }

  /// Refuses a source whose source and destination rectangles differ in size: GDAL would resample
  /// it, and a resampled terrain (averaged or interpolated) can lose its peaks.
  static void resampling(const CPLXMLNode* source, const std::string& vrt) {
    const CPLXMLNode* from = CPLGetXMLNode(source, "SrcRect");
    const CPLXMLNode* to = CPLGetXMLNode(source, "DstRect");
    if (from == nullptr || to == nullptr) return;
    for (const char* size : {"xSize", "ySize"}) {
      const double a = CPLAtof(CPLGetXMLValue(from, size, "0"));
      const double b = CPLAtof(CPLGetXMLValue(to, size, "0"));
      if (a != b) {
        throw UnsupportedFormatError(
            quoted(vrt) + ": a source is resampled (SrcRect " + size + " " + CPLGetXMLValue(from, size, "?") +
            ", DstRect " + size + " " + CPLGetXMLValue(to, size, "?") +
            "), which can lower the terrain's peaks; only sources placed cell for cell "
            "are read (build the mosaic from tiles of one cell size)");
      }
    }
  }

  void source(const CPLXMLNode* node, const std::string& vrt, int depth) {
    const std::string text = CPLGetXMLValue(node, nullptr, "");
    const std::string what = quoted(vrt) + ": source " + quoted(text);
    if (text.empty()) throw IoError(quoted(vrt) + ": a source has an empty file name");
    if (text.front() == '<') throw IoError(what + " is inline XML; every source must be a local file");
    if (text.rfind("/vsi", 0) == 0) {
      throw IoError(what +
                    " is a GDAL virtual file system (network, archive or memory); every source must "
                    "be a local file");
    }
    if (text.find(':') != std::string::npos) {
      throw IoError(what + " is a URL or a driver connection string; every source must be a local file");
    }
    const bool relative = std::string(CPLGetXMLValue(node, "relativeToVRT", "0")) != "0";
    std::filesystem::path file(text);
    if (relative && file.is_relative()) file = std::filesystem::path(vrt).parent_path() / file;
    const std::string path = file.string();
    if (path.rfind("/vsi", 0) == 0) {
      throw IoError(what + " resolves to a GDAL virtual file system; every source must be a local file");
    }
    std::error_code error;
    const auto status = std::filesystem::status(file, error);
    if (error || status.type() == std::filesystem::file_type::not_found) {
      throw IoError(what + ": no such file " + quoted(path));
    }
    if (status.type() != std::filesystem::file_type::regular) {
      throw IoError(what + " is not a regular file (directory, FIFO, socket or device)");
    }
    const std::string id = identity(path);
    if (std::find(chain_.begin(), chain_.end(), id) != chain_.end()) {
      throw IoError(what + " references the VRT " + quoted(id) +
                    " it is part of (directly or through a chain of VRTs)");
    }
    const GDALDriverH driver = GDALIdentifyDriverEx(path.c_str(), GDAL_OF_RASTER, nullptr, nullptr);
    const std::string driverName = driver != nullptr ? GDALGetDriverShortName(driver) : "";
    if (driverName == "VRT") {
      inspect(path, depth + 1);
      return;
    }
    const auto& allowed = options_.allowedDrivers;
    if (std::find(allowed.begin(), allowed.end(), driverName) == allowed.end()) {
      throw UnsupportedFormatError(
          what +
          (driverName.empty() ? " is not a raster GDAL recognises" : " is a " + driverName + " raster") +
          "; sources may only be VRTs or rasters of the allowed drivers "
          "(RasterReadOptions::allowedDrivers)");
    }
    files_.push_back(path);
  }

  const RasterReadOptions& options_;
  std::vector<std::string> chain_;
  std::vector<std::string> files_;
};

}  // namespace

VrtInspection inspectVrt(const std::string& path, const RasterReadOptions& options) {
  ensureGdalRegistered();
  Inspector inspector(options);
  inspector.inspect(path, 0);
  return {inspector.files()};
}

}  // namespace stp::io
