// `stp info` on a mosaic larger than a read may take: it describes the grid without reading
// the heights, and reads them within a window.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "RunStp.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Info, AMosaicTooLargeToReadIsDescribedAndAWindowOfItIsRead) {
  // A 30 000 x 10 000 cell mosaic (3 x 10^8 cells, above the read cap of 2^28) with one tile of
  // data in its north-west corner; the rest reads as nodata.
  const fs::path dir = test::scratchDir("info_large_mosaic");
  const GridGeometry map(2600000.0, 1200000.0, 10.0, 30000, 10000, crsWktFromDefinition("EPSG:2056"));
  const CellRect corner{0, 0, 80, 60};
  writeGeoTiff(makeTerrain(map, FlatTerrain{1234.0}, corner).heights(), (dir / "corner.tif").string());
  writeMosaicVrt((dir / "large.vrt").string(), map, {{"corner.tif", corner}}, MosaicBand::kFloat32);
  const std::string vrt = "'" + (dir / "large.vrt").string() + "' --allow-vrt";

  ASSERT_EQ(test::runStp("info " + vrt, dir / "whole.log"), 0) << readText(dir / "whole.log");
  const std::string whole = readText(dir / "whole.log");
  EXPECT_NE(whole.find("30000 x 10000 cells (300000000)"), std::string::npos) << whole;
  EXPECT_NE(whole.find("mosaic:      a VRT reading 1 more file(s)"), std::string::npos) << whole;
  EXPECT_NE(whole.find("not read: the raster's 300000000 cells exceed the read cap of 268435456 cells"),
            std::string::npos)
      << whole;
  ASSERT_EQ(test::runStp("info " + vrt + " --json", dir / "whole.json"), 0);
  EXPECT_NE(readText(dir / "whole.json").find("\"heights_not_read\""), std::string::npos);

  ASSERT_EQ(test::runStp("info " + vrt + " --window 2600000,1199500,2600500,1200000", dir / "window.log"), 0)
      << readText(dir / "window.log");
  const std::string window = readText(dir / "window.log");
  EXPECT_NE(window.find("50 x 50 cells (2500)"), std::string::npos) << window;
  EXPECT_NE(window.find("height:      1234.00 .. 1234.00 m"), std::string::npos) << window;
}

}  // namespace
}  // namespace stp
