#include "stp/io/SafetyLayerFiles.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <exception>
#include <filesystem>
#include <iterator>
#include <system_error>
#include <thread>

namespace stp {
namespace {

std::vector<std::string> writeLayers(const std::array<const FloatGrid*, 5>& floats, const MaskGrid& mask,
                                     const std::string& folder, const SafetyLayerWriteOptions& options) {
  if (options.threads < 1 || options.threads > 256) {
    throw InvalidArgumentError("thread count must be in [1, 256], got " + std::to_string(options.threads));
  }
  const std::filesystem::path dir(folder);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw IoError("cannot create output folder '" + folder + "': " + error.message());

  std::vector<std::string> paths;
  for (const char* file : kSafetyLayerFiles) paths.push_back((dir / file).string());
  const auto writeOne = [&](std::size_t i) {
    if (i < std::size(floats)) {
      writeGeoTiff(*floats[i], paths[i], options.file);
    } else {
      writeGeoTiff(mask, paths[i], options.file);
    }
  };

  // Each file is independent, so whole files go to the threads (GDAL is safe on distinct
  // datasets, and every GDAL message stays on the thread that reports it).
  std::vector<std::exception_ptr> failures(paths.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < paths.size(); i = next++) {
      try {
        writeOne(i);
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  };
  const std::size_t helpers =
      std::min<std::size_t>(static_cast<std::size_t>(options.threads), paths.size()) - 1;
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < helpers; ++t) {
    try {
      threads.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the ones running (and this one) write the rest
    }
  }
  work();
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
  return paths;
}

}  // namespace

std::vector<std::string> writeSafetyLayers(const SafetyMap& map, const std::string& folder,
                                           const SafetyLayerWriteOptions& options) {
  return writeLayers({&map.minSurfaceLayer(), &map.maxSurfaceLayer(), &map.loiterFloorLayer(),
                      &map.loiterCeilingLayer(), &map.loiterAltitudeLayer()},
                     map.validLoiterMask(), folder, options);
}

std::vector<std::string> writeSafetyLayers(const SafetyLayers& layers, const std::string& folder,
                                           const SafetyLayerWriteOptions& options) {
  return writeLayers({&layers.minSurface, &layers.maxSurface, &layers.loiterFloor, &layers.loiterCeiling,
                      &layers.loiterAltitude},
                     layers.validLoiter, folder, options);
}

}  // namespace stp
