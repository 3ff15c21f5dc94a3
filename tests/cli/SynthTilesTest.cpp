// `stp synth --tile-size N` run as a user runs it: the VRT mosaic of tiles it writes is, read as
// one raster, the terrain `stp synth` writes as one file, bit for bit.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "RunStp.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

namespace fs = std::filesystem;

int runSynth(const std::string& arguments, const fs::path& log) {
  return test::runStp("synth " + arguments, log);
}

bool sameBits(const FloatGrid& a, const FloatGrid& b) {
  return a.geometry() == b.geometry() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(SynthTiles, TheMosaicOfTilesIsTheWholeTerrainBitForBit) {
  // 150 x 130 cells in tiles of 64: the last column and row of tiles are 22 and 2 cells wide.
  const fs::path dir = test::scratchDir("synth_tiles");
  const std::string terrain =
      "alpine --cols 150 --rows 130 --cell-size 7.5 --origin-x 2600000.25 --origin-y 1200000.5 --seed 3 ";
  ASSERT_EQ(runSynth(terrain + "--out '" + (dir / "whole.tif").string() + "'", dir / "whole.log"), 0);
  ASSERT_EQ(
      runSynth(terrain + "--tile-size 64 --out '" + (dir / "alps.vrt").string() + "'", dir / "tiled.log"), 0);

  const ElevationGrid whole = readElevationGrid((dir / "whole.tif").string());
  RasterReadOptions vrt;
  vrt.allowVrt = true;
  const ElevationGrid mosaic = readElevationGrid((dir / "alps.vrt").string(), vrt);
  EXPECT_TRUE(sameBits(mosaic.heights(), whole.heights()));
  // The same terrain as the library makes it, and each tile its own rectangle of it.
  const GridGeometry map(2600000.25, 1200000.5, 7.5, 150, 130, whole.geometry().crsWkt());
  EXPECT_TRUE(sameBits(whole.heights(), makeTerrain(map, AlpineTerrain{3, 1500.0, 1100.0}).heights()));
  std::size_t tiles = 0;
  for (const auto& entry : fs::directory_iterator(dir / "alps_tiles")) {
    ++tiles;
    const ElevationGrid tile = readElevationGrid(entry.path().string());
    EXPECT_LE(tile.geometry().cols(), 64) << entry.path();
    EXPECT_LE(tile.geometry().rows(), 64) << entry.path();
  }
  EXPECT_EQ(tiles, 9u);
  const ElevationGrid corner = readElevationGrid((dir / "alps_tiles" / "2_2.tif").string());
  EXPECT_TRUE(sameBits(corner.heights(), cropGrid(whole.heights(), CellRect{128, 128, 22, 2})));
}

}  // namespace
}  // namespace stp
