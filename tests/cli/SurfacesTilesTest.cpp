// `stp surfaces --tile-size N` run as a user runs it: each tile reads only its own window of the
// DEM file, and the mosaics it writes are the whole-map layers bit for bit, also where a whole
// tile lies over a gap in the data.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "RunStp.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/SafetyLayerFiles.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

namespace fs = std::filesystem;

int runSurfaces(const std::string& arguments, const fs::path& log) {
  return test::runStp("surfaces " + arguments, log);
}

/// A layer file read back as GDAL gives it (a mosaic through the VRT driver), unknown cells kept.
FloatGrid readLayer(const fs::path& file) {
  RasterReadOptions options;
  options.allowVrt = true;
  options.acceptAllUnknown = true;
  return readElevationGrid(file.string(), options).heights();
}

/// Runs `stp surfaces` on `dem` whole and tiled (the same `extra` options) and expects the tiled
/// mosaics to be the whole-map layers bit for bit.
void expectTiledEqualsWhole(const fs::path& dir, const fs::path& dem, const std::string& extra,
                            int tileSize) {
  const std::string in = "'" + dem.string() + "' " + extra;
  ASSERT_EQ(runSurfaces(in + " --out '" + (dir / "whole").string() + "'", dir / "whole.log"), 0);
  ASSERT_EQ(runSurfaces(in + " --out '" + (dir / "tiled").string() + "' --tile-size " +
                            std::to_string(tileSize) + " --threads 2",
                        dir / "tiled.log"),
            0);
  for (const char* file : kSafetyLayerFiles) {
    const std::string layer = fs::path(file).stem().string();
    const FloatGrid whole = readLayer(dir / "whole" / file);
    const FloatGrid tiled = readLayer(dir / "tiled" / (layer + ".vrt"));
    ASSERT_EQ(whole.geometry(), tiled.geometry()) << layer;
    EXPECT_EQ(std::memcmp(whole.data(), tiled.data(), whole.size() * sizeof(float)), 0) << layer;
  }
}

TEST(SurfacesTiles, TilesReadTheirOwnWindowsAndTheMosaicsAreTheWholeMapLayersBitForBit) {
  // 150 x 120 cells in tiles of 50: tile (0, 0) has no known height at all, so its window read
  // alone is all unknown, while the file as a whole is a valid DEM.
  const GridGeometry g(2600000.0, 1200000.0, 10.0, 150, 120, crsWktFromDefinition("EPSG:2056"));
  FloatGrid heights = makeTerrain(g, AlpineTerrain{3, 1500.0, 500.0}).heights();
  for (long r = 0; r < 50; ++r)
    for (long c = 0; c < 50; ++c) heights(c, r) = std::numeric_limits<float>::quiet_NaN();
  heights(120, 90) = std::numeric_limits<float>::quiet_NaN();
  const fs::path dir = test::scratchDir("surfaces_tiles");
  const fs::path dem = dir / "gap.tif";
  writeGeoTiff(heights, dem.string());

  expectTiledEqualsWhole(dir, dem, "", 50);
}

TEST(SurfacesTiles, AWindowOfAGridWithoutRoundCoordinatesIsTiledExactly) {
  // 0.3 m cells from an origin with a fraction: origin + column * cell size rounds differently
  // for the raster and for a window of it, and each tile must still read exactly its cells.
  const GridGeometry g(2600000.7, 1200000.1, 0.3, 400, 300, crsWktFromDefinition("EPSG:2056"));
  FloatGrid heights = makeTerrain(g, AlpineTerrain{5, 1500.0, 40.0}).heights();
  const fs::path dir = test::scratchDir("surfaces_tiles_window");
  const fs::path dem = dir / "fine.tif";
  writeGeoTiff(heights, dem.string());
  expectTiledEqualsWhole(
      dir, dem,
      "--window 2600010.1,1199925.2,2600100.3,1199990.2 --min-clearance 5 --max-clearance 12 "
      "--loiter-radius 6.67",
      37);
}

}  // namespace
}  // namespace stp
