#pragma once

// Private to src/: PNG output through GDAL's PNG driver (no plotting dependency).

#include <string>

#include "Image.hpp"

namespace stp::io {

/// Writes an RGB image as PNG. Throws IoError on any GDAL failure.
void writePng(const render::Image& image, const std::string& path);

/// The PNG file of an RGB image, in memory. Throws IoError on any GDAL failure.
std::string encodePng(const render::Image& image);

}  // namespace stp::io
