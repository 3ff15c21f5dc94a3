#pragma once

#include <array>
#include <string>
#include <vector>

#include "stp/io/GeoTiff.hpp"
#include "stp/surfaces/SafetyMap.hpp"
#include "stp/surfaces/SafetyTiling.hpp"

namespace stp {

/// The GeoTIFFs writeSafetyLayers writes, in this order: D-, D+, H-, H+, the loiter altitude
/// (float32, NaN where unknown) and the valid loiter mask (uint8 0/1).
inline constexpr std::array<const char*, 6> kSafetyLayerFiles = {"min_surface.tif",     "max_surface.tif",
                                                                 "loiter_floor.tif",    "loiter_ceiling.tif",
                                                                 "loiter_altitude.tif", "valid_loiter.tif"};

/// How writeSafetyLayers writes its files.
struct SafetyLayerWriteOptions {
  /// ZSTD level 1 with horizontal differencing: writing is most of the time `stp surfaces`
  /// spends, and these files are only a few per cent larger than those of writeGeoTiff's
  /// defaults for a fraction of the CPU time. Use GeoTiffWriteOptions{} (DEFLATE) for readers
  /// whose libtiff lacks ZSTD.
  GeoTiffWriteOptions file{GeoTiffCompression::kZstd, 1, FloatPredictor::kHorizontal};
  /// Files written at once, each by its own thread, in [1, 256] (more than six gain nothing). The
  /// files do not depend on it. Each thread allocates and first touches its own memory, so extra
  /// threads pay off only on idle cores.
  int threads = 1;
};

/// Writes every layer of `map` into `folder` (created when missing) as the files of
/// kSafetyLayerFiles, with the map's georeference and CRS, and returns their paths in that order.
/// The pixels read back bit for bit. Throws InvalidArgumentError on bad options and IoError when
/// the folder cannot be created or a file cannot be written (the first failing file in the order
/// above; files already written are left in place).
std::vector<std::string> writeSafetyLayers(const SafetyMap& map, const std::string& folder,
                                           const SafetyLayerWriteOptions& options = {});

/// The same for the layers of one rectangle of a map (a tile of SafetyTiling).
std::vector<std::string> writeSafetyLayers(const SafetyLayers& layers, const std::string& folder,
                                           const SafetyLayerWriteOptions& options = {});

}  // namespace stp
