#pragma once

// Private to src/: PNG output through GDAL's PNG driver (no plotting dependency).

#include <string>

#include "Image.hpp"

namespace stp::io {

/// Writes an RGB image as PNG. Throws IoError on any GDAL failure.
void writePng(const render::Image& image, const std::string& path);

}  // namespace stp::io
