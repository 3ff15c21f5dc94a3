#include <sstream>

#include "AtomicFile.hpp"
#include "XmlText.hpp"
#include "stp/io/GeoTiff.hpp"

namespace stp {
namespace {

std::string mosaicVrt(const GridGeometry& map, const std::vector<MosaicTile>& tiles, MosaicBand band) {
  std::ostringstream out;
  out.precision(17);
  out << "<VRTDataset rasterXSize=\"" << map.cols() << "\" rasterYSize=\"" << map.rows() << "\">\n";
  if (!map.crsWkt().empty()) out << "  <SRS>" << detail::xmlEscaped(map.crsWkt()) << "</SRS>\n";
  out << "  <GeoTransform>" << map.originX() << ", " << map.cellSize() << ", 0, " << map.originY() << ", 0, "
      << -map.cellSize() << "</GeoTransform>\n";
  const bool mask = band == MosaicBand::kMask;
  out << "  <VRTRasterBand dataType=\"" << (mask ? "Byte" : "Float32") << "\" band=\"1\">\n";
  if (!mask) out << "    <NoDataValue>nan</NoDataValue>\n";
  for (const MosaicTile& tile : tiles) {
    (void)subGeometry(map, tile.cells);  // throws for a tile outside the map
    if (tile.file.empty() || tile.file.front() == '/') {
      throw InvalidArgumentError("a mosaic tile's file must be a relative path, got '" + tile.file + "'");
    }
    const CellRect& t = tile.cells;
    out << "    <SimpleSource>\n"
        << "      <SourceFilename relativeToVRT=\"1\">" << detail::xmlEscaped(tile.file)
        << "</SourceFilename>\n"
        << "      <SourceBand>1</SourceBand>\n"
        << "      <SrcRect xOff=\"0\" yOff=\"0\" xSize=\"" << t.cols << "\" ySize=\"" << t.rows << "\"/>\n"
        << "      <DstRect xOff=\"" << t.col << "\" yOff=\"" << t.row << "\" xSize=\"" << t.cols
        << "\" ySize=\"" << t.rows << "\"/>\n"
        << "    </SimpleSource>\n";
  }
  out << "  </VRTRasterBand>\n</VRTDataset>\n";
  return out.str();
}

}  // namespace

void writeMosaicVrt(const std::string& path, const GridGeometry& map, const std::vector<MosaicTile>& tiles,
                    MosaicBand band) {
  detail::writeFileAtomically(path, mosaicVrt(map, tiles, band));
}

}  // namespace stp
