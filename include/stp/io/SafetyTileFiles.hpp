#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "stp/io/SafetyLayerFiles.hpp"
#include "stp/surfaces/SafetyTiling.hpp"

namespace stp {

/// A folder of tiled safety layers, as `stp surfaces --tile-size N` writes it:
///   DIR/tiling.txt                 the map, tile size and layer parameters the tiles belong to
///   DIR/tiles/<i>_<j>/<layer>.tif  the files of kSafetyLayerFiles for tile (i, j)
///   DIR/<layer>.vrt                one GDAL VRT mosaic per layer over every tile (min_surface.vrt, ...)
/// A tile's folder appears only by renaming a complete temporary folder, so a tile folder that
/// exists is complete; a killed writer leaves only a "<i>_<j>.partial-<host>-<pid>-<n>" folder,
/// never read, and removed by the next prepareSafetyTileFolder on that host once process <pid> is
/// gone.

/// Creates `folder` and its manifest tiling.txt for `tiling`, or checks that an existing one was
/// made for the same map, tile size and layer parameters (the thread count aside), so that a
/// resumed run never mixes tiles of two computations. In a folder that is resumed, it removes the
/// temporaries of writers on this machine whose process is gone (killed or crashed) and returns
/// how many; those of live writers, and of writers on other machines sharing the folder, stay.
/// Throws InvalidArgumentError when the folder holds another computation and IoError when the
/// folder or the manifest cannot be written or read.
std::size_t prepareSafetyTileFolder(const std::string& folder, const SafetyTiling& tiling);

/// The folder of tile `index` under `folder`: folder/tiles/<i>_<j>.
std::string safetyTileFolder(const std::string& folder, TileIndex index);

/// Whether tile `index` was written completely (its folder exists).
bool safetyTileDone(const std::string& folder, TileIndex index);

/// Writes the layers of one tile (georeferenced in the map's CRS) into its folder, atomically: all
/// files go to a temporary folder beside it, which is then renamed. A tile folder already there
/// is left as it is (another worker finished the same tile first). Throws IoError on failure,
/// leaving no tile folder.
void writeSafetyTile(const SafetyLayers& layers, const std::string& folder, TileIndex index,
                     const SafetyLayerWriteOptions& options = {});

/// Writes folder/<layer>.vrt for every layer of kSafetyLayerFiles: a mosaic of the map's size and
/// georeference whose sources are the tile files (paths relative to the VRT), each written to a
/// temporary name and renamed. Its content depends on the tiling alone, so concurrent writers
/// agree. Returns the paths. Throws IoError when a file cannot be written.
std::vector<std::string> writeSafetyTileMosaics(const std::string& folder, const SafetyTiling& tiling);

}  // namespace stp
