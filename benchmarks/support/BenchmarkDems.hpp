#pragma once

// DEM selection for benchmark binaries: `--dem=PATH` (repeatable) or, by default, every .tif in
// the shared DEM folder (STP_DEM_DIR in the environment, else the one configured at build time).

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace stp::bench {

/// Removes the --dem=PATH arguments from argv (before benchmark::Initialize sees them) and
/// returns the DEMs to run on.
inline std::vector<std::string> takeDemArguments(int& argc, char** argv) {
  std::vector<std::string> dems;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--dem=", 6) == 0) {
      dems.emplace_back(argv[i] + 6);
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  if (!dems.empty()) return dems;
  const char* fromEnv = std::getenv("STP_DEM_DIR");
  const std::filesystem::path dir = fromEnv != nullptr && *fromEnv != '\0' ? fromEnv : STP_BENCH_DEM_DIR;
  std::error_code error;
  if (std::filesystem::is_directory(dir, error)) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() == ".tif") dems.push_back(entry.path().string());
    }
  }
  std::sort(dems.begin(), dems.end());
  return dems;
}

inline std::string demName(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace stp::bench
