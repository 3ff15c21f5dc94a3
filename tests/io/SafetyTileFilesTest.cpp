#include "stp/io/SafetyTileFiles.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/surfaces/SafetyMap.hpp"
#include "support/Figures.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

namespace fs = std::filesystem;

/// Alpine ground in the Swiss CRS (its WKT has quotes the VRT must escape) with nodata holes.
ElevationGrid alpineWithHoles() {
  const GridGeometry g(2600000.0, 1200000.0, 10.0, 130, 95, crsWktFromDefinition("EPSG:2056"));
  FloatGrid heights = makeTerrain(g, AlpineTerrain{4, 1500.0, 600.0}).heights();
  for (long r = 40; r < 44; ++r) {
    for (long c = 0; c < 5; ++c) heights(c, r) = std::numeric_limits<float>::quiet_NaN();
  }
  heights(70, 20) = std::numeric_limits<float>::quiet_NaN();
  return ElevationGrid(std::move(heights));
}

std::string thisHost() {
  char name[HOST_NAME_MAX + 1] = {};
  EXPECT_EQ(::gethostname(name, sizeof name - 1), 0);
  return name;
}

/// The id of a process that has exited and been reaped.
pid_t goneProcess() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

/// The files and folders directly in `folder` whose name holds ".partial-".
std::size_t partialsIn(const fs::path& folder) {
  std::size_t n = 0;
  for (const auto& entry : fs::directory_iterator(folder))
    n += entry.path().filename().string().find(".partial-") != std::string::npos ? 1 : 0;
  return n;
}

/// A mosaic read back through GDAL's VRT driver, as QGIS and `stp plan` would open it.
FloatGrid readMosaic(const std::string& path) {
  RasterReadOptions options;
  options.allowVrt = true;
  return readElevationGrid(path, options).heights();
}

::testing::AssertionResult sameBits(const FloatGrid& a, const FloatGrid& b) {
  if (a.geometry() != b.geometry()) return ::testing::AssertionFailure() << "georeferences differ";
  if (std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) != 0) return ::testing::AssertionFailure();
  return ::testing::AssertionSuccess();
}

/// The five float mosaics of writeSafetyTileMosaics, read back, are `whole`'s layers bit for bit.
void expectFloatMosaicsAreTheLayersOf(const std::vector<std::string>& mosaics, const SafetyMap& whole) {
  ASSERT_EQ(mosaics.size(), kSafetyLayerFiles.size());
  EXPECT_TRUE(sameBits(readMosaic(mosaics[0]), whole.minSurfaceLayer()));
  EXPECT_TRUE(sameBits(readMosaic(mosaics[1]), whole.maxSurfaceLayer()));
  EXPECT_TRUE(sameBits(readMosaic(mosaics[2]), whole.loiterFloorLayer()));
  EXPECT_TRUE(sameBits(readMosaic(mosaics[3]), whole.loiterCeilingLayer()));
  EXPECT_TRUE(sameBits(readMosaic(mosaics[4]), whole.loiterAltitudeLayer()));
}

TEST(SafetyTileFiles, MosaicsOfTheWrittenTilesReadBackAsTheWholeMapLayersBitForBit) {
  const ElevationGrid dem = alpineWithHoles();
  const SurfaceParameters p;
  const SafetyTiling tiling(dem.geometry(), p, 48);  // 3 x 2 tiles, the last ones narrower
  const std::string dir = test::scratchDir("safety_tiles").string();
  prepareSafetyTileFolder(dir, tiling);
  for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
    for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) {
      EXPECT_FALSE(safetyTileDone(dir, {i, j}));
      const SafetyLayers layers =
          tiling.computeTile({i, j}, ElevationGrid(cropGrid(dem.heights(), tiling.window({i, j}))));
      writeSafetyTile(layers, dir, {i, j});
      EXPECT_TRUE(safetyTileDone(dir, {i, j}));
    }
  }
  const auto mosaics = writeSafetyTileMosaics(dir, tiling);
  ASSERT_EQ(mosaics.size(), kSafetyLayerFiles.size());
  const SafetyMap whole(dem, p);
  expectFloatMosaicsAreTheLayersOf(mosaics, whole);
  const FloatGrid valid = readMosaic(mosaics[5]);
  std::size_t count = 0;
  for (std::size_t k = 0; k < valid.size(); ++k) {
    ASSERT_EQ(valid.data()[k], static_cast<float>(whole.validLoiterMask().data()[k])) << k;
    count += valid.data()[k] == 1.0f ? 1 : 0;
  }
  EXPECT_EQ(count, whole.validLoiterCount());
  EXPECT_GT(count, 0u);
  // Nothing but the finished tiles in tiles/: no temporary folder is left behind.
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(dir) / "tiles")) {
    EXPECT_EQ(entry.path().filename().string().find("partial"), std::string::npos) << entry.path();
    ++entries;
  }
  EXPECT_EQ(entries, tiling.tileCount());
}

TEST(SafetyTileFiles, AFinishedTileIsKeptAndAFolderOfAnotherComputationIsRefused) {
  const ElevationGrid dem = alpineWithHoles();
  const SafetyTiling tiling(dem.geometry(), SurfaceParameters{}, 64);
  const std::string dir = test::scratchDir("safety_tiles_resume").string();
  prepareSafetyTileFolder(dir, tiling);
  prepareSafetyTileFolder(dir, tiling);  // the same computation resumes
  const SafetyLayers layers =
      tiling.computeTile({1, 0}, ElevationGrid(cropGrid(dem.heights(), tiling.window({1, 0}))));
  writeSafetyTile(layers, dir, {1, 0});
  const auto written = fs::last_write_time(fs::path(safetyTileFolder(dir, {1, 0})) / kSafetyLayerFiles[0]);
  writeSafetyTile(layers, dir, {1, 0});  // a second worker on the same tile changes nothing
  EXPECT_EQ(fs::last_write_time(fs::path(safetyTileFolder(dir, {1, 0})) / kSafetyLayerFiles[0]), written);
  // What a writer killed mid-tile leaves: a partial folder, which is no finished tile; the next
  // writer of that tile finishes it.
  const fs::path partial =
      safetyTileFolder(dir, {0, 1}) + ".partial-" + thisHost() + "-" + std::to_string(goneProcess()) + "-0";
  fs::create_directories(partial);
  std::ofstream(partial / kSafetyLayerFiles[0]) << "half a GeoTIFF";
  EXPECT_FALSE(safetyTileDone(dir, {0, 1}));
  writeSafetyTile(tiling.computeTile({0, 1}, ElevationGrid(cropGrid(dem.heights(), tiling.window({0, 1})))),
                  dir, {0, 1});
  ASSERT_TRUE(safetyTileDone(dir, {0, 1}));
  EXPECT_EQ(readElevationGrid((fs::path(safetyTileFolder(dir, {0, 1})) / kSafetyLayerFiles[0]).string())
                .geometry()
                .cellCount(),
            tiling.tile({0, 1}).cellCount());
  // Resuming removes the dead writer's temporaries, in the tiles and beside the manifest, and
  // keeps those of a live writer here (this process) and of writers on other machines.
  const std::string live = ".partial-" + thisHost() + "-" + std::to_string(::getpid()) + "-7";
  const std::string elsewhere = ".partial-" + thisHost() + "x-" + std::to_string(goneProcess()) + "-0";
  fs::create_directories(safetyTileFolder(dir, {1, 1}) + live);
  fs::create_directories(safetyTileFolder(dir, {1, 1}) + elsewhere);
  std::ofstream(fs::path(dir) /
                ("min_surface.vrt.partial-" + thisHost() + "-" + std::to_string(goneProcess()) + "-3"))
      << "<VRTDataset";
  EXPECT_EQ(prepareSafetyTileFolder(dir, tiling), 2u);
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_TRUE(fs::exists(safetyTileFolder(dir, {1, 1}) + live));
  EXPECT_TRUE(fs::exists(safetyTileFolder(dir, {1, 1}) + elsewhere));
  EXPECT_EQ(partialsIn(dir), 0u);
  EXPECT_EQ(partialsIn(fs::path(dir) / "tiles"), 2u);
  EXPECT_TRUE(safetyTileDone(dir, {0, 1}));
  SurfaceParameters other;
  other.loiterRadius = 80.0;
  EXPECT_THROW(prepareSafetyTileFolder(dir, SafetyTiling(dem.geometry(), other, 64)), InvalidArgumentError);
  EXPECT_THROW(prepareSafetyTileFolder(dir, SafetyTiling(dem.geometry(), SurfaceParameters{}, 32)),
               InvalidArgumentError);
}

TEST(SafetyTileFiles, ResumingAfterAKilledWriterGivesTheSameMosaicsAsOneRun) {
  const ElevationGrid dem = alpineWithHoles();
  const SurfaceParameters p;
  const SafetyTiling tiling(dem.geometry(), p, 24);  // 6 x 4 tiles
  const std::string dir = test::scratchDir("safety_tiles_killed").string();
  prepareSafetyTileFolder(dir, tiling);
  const auto writeMissingTiles = [&] {
    for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
      for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) {
        if (safetyTileDone(dir, {i, j})) continue;
        writeSafetyTile(
            tiling.computeTile({i, j}, ElevationGrid(cropGrid(dem.heights(), tiling.window({i, j})))), dir,
            {i, j});
      }
    }
  };
  // A child process writes the tiles and is killed (SIGKILL: no clean-up of any kind) once a few
  // are done, most likely in the middle of writing a file.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      writeMissingTiles();
    } catch (...) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  const auto doneCount = [&] {
    std::size_t done = 0;
    for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
      for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) done += safetyTileDone(dir, {i, j}) ? 1 : 0;
    }
    return done;
  };
  const auto partials = [&] { return partialsIn(fs::path(dir) / "tiles"); };
  // After five tiles, strike while the next one is being written (its partial folder is there).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while ((doneCount() < 5 || partials() == 0) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  const std::size_t before = doneCount();
  const std::size_t partialsLeft = partials();
  EXPECT_GE(before, 5u);
  // Every tile folder there is complete: its six files read back whole at the tile's size (a
  // layer without any known value, as at the map corners, is read whole before it is refused as
  // such; a truncated file would be an IoError).
  for (std::ptrdiff_t j = 0; j < tiling.tileRows(); ++j) {
    for (std::ptrdiff_t i = 0; i < tiling.tileColumns(); ++i) {
      if (!safetyTileDone(dir, {i, j})) continue;
      for (const char* file : kSafetyLayerFiles) {
        const std::string path = (fs::path(safetyTileFolder(dir, {i, j})) / file).string();
        try {
          EXPECT_EQ(readElevationGrid(path).geometry(), subGeometry(dem.geometry(), tiling.tile({i, j})))
              << path;
        } catch (const NodataError&) {
        }
      }
    }
  }
  // The resumed run first clears what the killed writer left half done.
  EXPECT_EQ(prepareSafetyTileFolder(dir, tiling), partialsLeft);
  EXPECT_EQ(partials(), 0u);
  writeMissingTiles();
  ASSERT_EQ(doneCount(), tiling.tileCount());
  const auto mosaics = writeSafetyTileMosaics(dir, tiling);
  const SafetyMap whole(dem, p);
  expectFloatMosaicsAreTheLayersOf(mosaics, whole);
  test::recordFigure("tiles_done_when_killed", static_cast<double>(before));
  test::recordFigure("partial_tile_folders_left_by_the_kill", static_cast<double>(partialsLeft));
}

}  // namespace
}  // namespace stp
