#pragma once

#include <stdexcept>
#include <string>

namespace stp {

/// What went wrong at the API edge. Every code is raised by at least one test.
enum class ErrorCode {
  kIo,                 ///< a file could not be opened, read or written
  kUnsupportedFormat,  ///< the file opened but is not one we accept: a raster's driver, bands or type;
                       ///< a path file's format, version or fields
  kGeoreference,       ///< missing, rotated, sheared, non-square or non-metric georeference
  kInvalidArgument,    ///< a parameter is out of its documented domain (NaN, negative radius, ...)
  kOffMap,             ///< a coordinate lies outside the grid
  kNodata,             ///< a query touches a cell without data
  kResourceLimit,      ///< the input would exceed a configured budget (cells, memory)
  kUnsafeLoiter,       ///< a requested loiter centre has no safe circle (LoiterPlacementError)
};

/// Human-readable name of an error code, stable for logs and tests.
inline const char* toString(ErrorCode code) {
  switch (code) {
    case ErrorCode::kIo:
      return "io";
    case ErrorCode::kUnsupportedFormat:
      return "unsupported-format";
    case ErrorCode::kGeoreference:
      return "georeference";
    case ErrorCode::kInvalidArgument:
      return "invalid-argument";
    case ErrorCode::kOffMap:
      return "off-map";
    case ErrorCode::kNodata:
      return "nodata";
    case ErrorCode::kResourceLimit:
      return "resource-limit";
    case ErrorCode::kUnsafeLoiter:
      return "unsafe-loiter";
  }
  return "unknown";
}

/// Base of every exception the library throws on misuse or bad input. Planning outcomes
/// ("no safe path") are statuses, never exceptions. The message names the input (file,
/// cell, coordinate) and the problem; the library never prints.
class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message)
      : std::runtime_error(std::string(toString(code)) + ": " + message), code_(code) {}

  ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

/// File-system and GDAL read/write failures; the message carries GDAL's own text.
class IoError : public Error {
 public:
  explicit IoError(const std::string& message) : Error(ErrorCode::kIo, message) {}
};

/// A readable file that is not an elevation raster (or a path file) we accept.
class UnsupportedFormatError : public Error {
 public:
  explicit UnsupportedFormatError(const std::string& message)
      : Error(ErrorCode::kUnsupportedFormat, message) {}
};

/// A georeference the planner cannot use safely (rotation, shear, degrees, missing CRS).
class GeoreferenceError : public Error {
 public:
  explicit GeoreferenceError(const std::string& message) : Error(ErrorCode::kGeoreference, message) {}
};

/// A parameter outside its documented domain.
class InvalidArgumentError : public Error {
 public:
  explicit InvalidArgumentError(const std::string& message) : Error(ErrorCode::kInvalidArgument, message) {}
};

/// A coordinate or cell outside the grid.
class OffMapError : public Error {
 public:
  explicit OffMapError(const std::string& message) : Error(ErrorCode::kOffMap, message) {}
};

/// A query that needs a cell without data (nodata value or NaN in the source).
class NodataError : public Error {
 public:
  explicit NodataError(const std::string& message) : Error(ErrorCode::kNodata, message) {}
};

/// An input that would exceed a configured budget before anything is allocated.
class ResourceLimitError : public Error {
 public:
  explicit ResourceLimitError(const std::string& message) : Error(ErrorCode::kResourceLimit, message) {}
};

}  // namespace stp
