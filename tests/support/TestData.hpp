#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace stp::test {

/// Folder with the shared real DEMs: $STP_DEM_DIR, else the one configured at build time.
inline std::filesystem::path sharedDemDir() {
  if (const char* fromEnv = std::getenv("STP_DEM_DIR"); fromEnv != nullptr && *fromEnv != '\0')
    return fromEnv;
  return STP_TEST_DEM_DIR;
}

/// The .tif files of the shared DEM folder, sorted; empty when the folder is absent.
inline std::vector<std::filesystem::path> sharedDems() {
  std::vector<std::filesystem::path> files;
  std::error_code error;
  if (!std::filesystem::is_directory(sharedDemDir(), error)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(sharedDemDir())) {
    if (entry.path().extension() == ".tif") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// A scratch folder for one test, emptied first.
inline std::filesystem::path scratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(STP_TEST_BINARY_DIR) / "scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace stp::test

/// Skips the current test with a clear message when the shared DEMs are not there.
#define STP_REQUIRE_SHARED_DEMS()                                                                   \
  do {                                                                                              \
    if (::stp::test::sharedDems().empty()) {                                                        \
      GTEST_SKIP() << "no real DEMs in " << ::stp::test::sharedDemDir()                             \
                   << " (set STP_DEM_DIR to the folder with the swissALTI3D excerpts to run this)"; \
    }                                                                                               \
  } while (false)
