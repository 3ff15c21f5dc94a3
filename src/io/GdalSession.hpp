#pragma once

// Private to src/: the only place GDAL headers are included is src/io.

#include <cpl_error.h>
#include <gdal.h>

#include <mutex>
#include <string>

namespace stp::io {

/// Registers GDAL's drivers once per process.
inline void ensureGdalRegistered() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

/// While alive, GDAL errors on this thread are recorded instead of printed (the library never
/// prints); lastMessage() gives GDAL's own text for our exceptions. GDAL's handler stack and
/// last-error state are per thread, so concurrent loads do not mix their messages.
class GdalErrorCapture {
 public:
  GdalErrorCapture() {
    ensureGdalRegistered();
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~GdalErrorCapture() { CPLPopErrorHandler(); }
  GdalErrorCapture(const GdalErrorCapture&) = delete;
  GdalErrorCapture& operator=(const GdalErrorCapture&) = delete;

  bool failed() const { return CPLGetLastErrorType() >= CE_Failure; }
  /// GDAL's last message, or `fallback` when GDAL said nothing.
  std::string lastMessage(const std::string& fallback = "no message from GDAL") const {
    const char* message = CPLGetLastErrorMsg();
    return message != nullptr && *message != '\0' ? std::string(message) : fallback;
  }
};

/// Closes a GDAL dataset at scope exit.
class DatasetHandle {
 public:
  explicit DatasetHandle(GDALDatasetH handle) : handle_(handle) {}
  ~DatasetHandle() { close(); }
  DatasetHandle(const DatasetHandle&) = delete;
  DatasetHandle& operator=(const DatasetHandle&) = delete;
  GDALDatasetH get() const { return handle_; }
  explicit operator bool() const { return handle_ != nullptr; }
  /// Gives the dataset up without closing it.
  GDALDatasetH release() {
    GDALDatasetH handle = handle_;
    handle_ = nullptr;
    return handle;
  }
  /// Closes now (flushing writes); a no-op when already closed.
  void close() {
    if (handle_ != nullptr) GDALClose(handle_);
    handle_ = nullptr;
  }

 private:
  GDALDatasetH handle_;
};

}  // namespace stp::io
