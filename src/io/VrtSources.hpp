#pragma once

// Private to src/io: the checks a VRT mosaic passes before GDAL opens it (and so before GDAL
// opens any of its sources or reads a pixel).

#include <string>
#include <vector>

#include "stp/io/GeoTiff.hpp"

namespace stp::io {

/// What the inspection of a VRT found: every file it reaches (itself, nested VRTs and the
/// rasters they read), as local paths.
struct VrtInspection {
  std::vector<std::string> files;
};

/// Walks the VRT XML at `path` (and every VRT it references) and refuses, with the file and the
/// source named in the message:
/// - a source that is not a plain local file: a /vsi path (/vsicurl/ and every other network or
///   archive file system), a URL or any other "prefix:" connection string, inline XML (IoError);
/// - a missing source, or one that is a directory, FIFO or device (IoError);
/// - a VRT that references itself, directly or through a chain of VRTs, or nests deeper than 8
///   (IoError);
/// - a VRT that is not a plain mosaic: a warped, pansharpened or processed dataset, a derived
///   (pixel function) or raw band, a kernel-filtered or averaged source, or a source resampled
///   (source and destination rectangles of different sizes), all of which can change the terrain
///   (UnsupportedFormatError);
/// - a source raster whose driver is not in options.allowedDrivers (UnsupportedFormatError);
/// - a declared size above options.maxRasterCells, or above options.maxCells when no window is
///   read (ResourceLimitError); an XML file larger than 64 MiB (ResourceLimitError).
VrtInspection inspectVrt(const std::string& path, const RasterReadOptions& options);

}  // namespace stp::io
