// libFuzzer target: arbitrary bytes as a GeoTIFF through the loader, via GDAL's in-memory files.
// Any outcome but a typed stp::Error or a valid grid (a crash, a sanitizer report, another
// exception type) is a finding.

#include <cpl_vsi.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "stp/io/GeoTiff.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/vsimem/stp_fuzz_input.tif";
  VSILFILE* file = VSIFileFromMemBuffer(path.c_str(), const_cast<GByte*>(data),
                                        static_cast<vsi_l_offset>(size), FALSE /* we keep ownership */);
  if (file == nullptr) return 0;
  VSIFCloseL(file);
  stp::RasterReadOptions options;
  options.maxCells = std::size_t{1} << 22;  // keep each input's allocation bounded
  try {
    const stp::ElevationGrid dem = stp::readElevationGrid(path, options);
    // A grid that loads must honour its invariants: finite or NaN heights inside the range, and
    // at least one known height.
    const auto& s = dem.stats();
    if (s.validCells + s.nodataCells != dem.geometry().cellCount()) std::abort();
    if (s.validCells == 0) std::abort();
    if (!(s.minHeight >= options.minPlausibleHeight && s.maxHeight <= options.maxPlausibleHeight)) {
      std::abort();
    }
  } catch (const stp::Error&) {
    // The expected refusal.
  }
  VSIUnlink(path.c_str());
  return 0;
}
