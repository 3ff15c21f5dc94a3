#include "stp/io/SafetyTileFiles.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "XmlText.hpp"

namespace stp {
namespace {

namespace fs = std::filesystem;

std::string tileName(TileIndex index) { return std::to_string(index.i) + "_" + std::to_string(index.j); }

/// A name no other writer uses at the same time: this process and a counter.
std::string uniqueSuffix() {
  static std::atomic<unsigned long> counter{0};
  return std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

/// Writes `text` to `path` through a temporary file and a rename, so that a reader sees the old
/// file or the whole new one.
void writeFileAtomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".partial-" + uniqueSuffix();
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw IoError("cannot write '" + temporary.string() + "'");
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove(temporary, error);
    throw IoError("cannot rename a temporary file to '" + path.string() + "'");
  }
}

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

std::string mosaic(const SafetyTiling& tiling, const std::string& file, bool mask) {
  const GridGeometry& g = tiling.map();
  std::ostringstream out;
  out.precision(17);
  out << "<VRTDataset rasterXSize=\"" << g.cols() << "\" rasterYSize=\"" << g.rows() << "\">\n";
  if (!g.crsWkt().empty()) out << "  <SRS>" << detail::xmlEscaped(g.crsWkt()) << "</SRS>\n";
  out << "  <GeoTransform>" << g.originX() << ", " << g.cellSize() << ", 0, " << g.originY() << ", 0, "
      << -g.cellSize() << "</GeoTransform>\n";
  out << "  <VRTRasterBand dataType=\"" << (mask ? "Byte" : "Float32") << "\" band=\"1\">\n";
  if (!mask) out << "    <NoDataValue>nan</NoDataValue>\n";
  for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
    for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) {
      const CellRect t = tiling.tile({i, j});
      out << "    <SimpleSource>\n"
          << "      <SourceFilename relativeToVRT=\"1\">tiles/" << tileName({i, j}) << "/" << file
          << "</SourceFilename>\n"
          << "      <SourceBand>1</SourceBand>\n"
          << "      <SrcRect xOff=\"0\" yOff=\"0\" xSize=\"" << t.cols << "\" ySize=\"" << t.rows << "\"/>\n"
          << "      <DstRect xOff=\"" << t.col << "\" yOff=\"" << t.row << "\" xSize=\"" << t.cols
          << "\" ySize=\"" << t.rows << "\"/>\n"
          << "    </SimpleSource>\n";
    }
  }
  out << "  </VRTRasterBand>\n</VRTDataset>\n";
  return out.str();
}

}  // namespace

void prepareSafetyTileFolder(const std::string& folder, const SafetyTiling& tiling) {
  std::error_code error;
  fs::create_directories(fs::path(folder) / "tiles", error);
  if (error) throw IoError("cannot create output folder '" + folder + "': " + error.message());
  const fs::path path = fs::path(folder) / "tiling.txt";
  const std::string expected = manifest(tiling);
  if (!fs::exists(path, error)) {
    writeFileAtomically(path, expected);
    return;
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
  const fs::path temporary = final.string() + ".partial-" + uniqueSuffix();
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
    writeFileAtomically(path, mosaic(tiling, file, k + 1 == kSafetyLayerFiles.size()));
    paths.push_back(path.string());
  }
  return paths;
}

}  // namespace stp
