#include "stp/io/SafetyTileFiles.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "AtomicFile.hpp"
#include "stp/io/GeoTiff.hpp"

namespace stp {
namespace {

namespace fs = std::filesystem;

std::string tileName(TileIndex index) { return std::to_string(index.i) + "_" + std::to_string(index.j); }

std::string manifest(const SafetyTiling& tiling) {
  const GridGeometry& g = tiling.map();
  const SurfaceParameters& p = tiling.parameters();
  std::ostringstream out;
  out.precision(17);
  out << "stp safety tiles 1\n"
      << "map " << g.cols() << " x " << g.rows() << " cells of " << g.cellSize() << " m, origin "
      << g.originX() << " " << g.originY() << "\n"
      << "tile size " << tiling.tileSize() << ", halo " << tiling.halo() << "\n"
      << "clearance " << p.minClearance << " " << p.maxClearance << ", loiter radius " << p.loiterRadius
      << ", map edge " << toString(p.mapEdge) << ", terrain " << toString(p.terrain) << ", loiter test "
      << toString(p.loiterTest) << "\n";
  return out.str();
}

/// The tiles of one layer file, as the mosaic over them places them.
std::vector<MosaicTile> layerTiles(const SafetyTiling& tiling, const std::string& file) {
  std::vector<MosaicTile> tiles;
  for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
    for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) {
      tiles.push_back({"tiles/" + tileName({i, j}) + "/" + file, tiling.tile({i, j})});
    }
  }
  return tiles;
}

}  // namespace

std::size_t prepareSafetyTileFolder(const std::string& folder, const SafetyTiling& tiling) {
  std::error_code error;
  fs::create_directories(fs::path(folder) / "tiles", error);
  if (error) throw IoError("cannot create output folder '" + folder + "': " + error.message());
  const fs::path path = fs::path(folder) / "tiling.txt";
  const std::string expected = manifest(tiling);
  if (!fs::exists(path, error)) {
    detail::writeFileAtomically(path, expected);
    return 0;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream found;
  found << in.rdbuf();
  if (!in) throw IoError("cannot read '" + path.string() + "'");
  if (found.str() != expected) {
    throw InvalidArgumentError("'" + folder + "' holds tiles of another computation (" + path.string() +
                               "):\n" + found.str() + "not of this one:\n" + expected +
                               "use another --out folder or remove it");
  }
  return detail::removeStalePartials(fs::path(folder) / "tiles") + detail::removeStalePartials(folder);
}

std::string safetyTileFolder(const std::string& folder, TileIndex index) {
  return (fs::path(folder) / "tiles" / tileName(index)).string();
}

bool safetyTileDone(const std::string& folder, TileIndex index) {
  std::error_code error;
  return fs::is_directory(safetyTileFolder(folder, index), error);
}

void writeSafetyTile(const SafetyLayers& layers, const std::string& folder, TileIndex index,
                     const SafetyLayerWriteOptions& options) {
  const fs::path final = safetyTileFolder(folder, index);
  const fs::path temporary = final.string() + detail::kPartialSuffix + detail::uniqueSuffix();
  std::error_code error;
  fs::remove_all(temporary, error);
  try {
    (void)writeSafetyLayers(layers, temporary.string(), options);
  } catch (...) {
    fs::remove_all(temporary, error);
    throw;
  }
  // rename(2) of a folder onto a missing name is atomic; onto an existing one it fails, and the
  // tile that is there is complete already.
  fs::rename(temporary, final, error);
  if (error) {
    fs::remove_all(temporary, error);
    if (!safetyTileDone(folder, index))
      throw IoError("cannot rename the finished tile to '" + final.string() + "'");
  }
}

std::vector<std::string> writeSafetyTileMosaics(const std::string& folder, const SafetyTiling& tiling) {
  std::vector<std::string> paths;
  for (std::size_t k = 0; k < kSafetyLayerFiles.size(); ++k) {
    const std::string file = kSafetyLayerFiles[k];
    const fs::path path = fs::path(folder) / (file.substr(0, file.size() - 4) + ".vrt");
    const bool mask = k + 1 == kSafetyLayerFiles.size();
    writeMosaicVrt(path.string(), tiling.map(), layerTiles(tiling, file),
                   mask ? MosaicBand::kMask : MosaicBand::kFloat32);
    paths.push_back(path.string());
  }
  return paths;
}

}  // namespace stp
