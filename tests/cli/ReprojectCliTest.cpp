// A geographic DEM (EPSG:4326) through the CLI with --reproject: stp info says what it was
// reprojected to, stp surfaces computes the layers whole and tiled (the same bits), stp plan plans
// on it and records the reprojection in path.json, and stp simulate rebuilds the same grid from it.
// Without the option the DEM is refused as before; half of the option is a usage error.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "RunStp.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/PathFile.hpp"
#include "stp/io/SafetyLayerFiles.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Runs `stp ARGUMENTS` (test::runStp) and returns its exit status, its output in `output`.
int runStp(const std::string& arguments, const fs::path& log, std::string& output) {
  const int status = test::runStp(arguments, log);
  output = readText(log);
  return status;
}

/// Rolling hills in EPSG:4326, 1" cells over about 4 x 4 km near (7.6 E, 46.0 N).
fs::path writeGeographicDem(const fs::path& dir) {
  const double cell = 1.0 / 3600.0;
  const GridGeometry g(7.575, 46.02, cell, 180, 130, crsWktFromDefinition("EPSG:4326"));
  FloatGrid heights(g);
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      const double x = static_cast<double>(c) * cell * 77000.0;
      const double y = static_cast<double>(r) * cell * 111000.0;
      heights(c, r) =
          static_cast<float>(1200.0 + 60.0 * std::sin(x / 900.0) * std::cos(y / 700.0) + 0.05 * x);
    }
  }
  const fs::path file = dir / "geo.tif";
  writeGeoTiff(heights, file.string());
  return file;
}

TEST(ReprojectCli, InfoSaysWhatItReprojectedToAndHalfTheOptionIsAUsageError) {
  const fs::path dir = test::scratchDir("reproject_cli_info");
  const std::string dem = "'" + writeGeographicDem(dir).string() + "'";
  std::string out;
  ASSERT_EQ(runStp("info " + dem + " --reproject auto --resolution 30", dir / "info.log", out), 0) << out;
  EXPECT_NE(out.find("reprojected: to WGS 84 / UTM zone 32N (EPSG:32632) at 30 m cells"), std::string::npos)
      << out;
  EXPECT_NE(out.find("cell size:   30.000 m"), std::string::npos) << out;
  ASSERT_EQ(runStp("info " + dem + " --reproject EPSG:32631 --resolution 25 --json", dir / "json.log", out),
            0)
      << out;
  EXPECT_NE(out.find("\"target_crs\": \"EPSG:32631\""), std::string::npos) << out;
  EXPECT_EQ(runStp("info " + dem, dir / "refused.log", out), 3) << out;
  EXPECT_NE(out.find("--reproject"), std::string::npos) << out;
  EXPECT_EQ(runStp("info " + dem + " --reproject auto", dir / "half.log", out), 2) << out;
  EXPECT_NE(out.find("needs --resolution"), std::string::npos) << out;
  EXPECT_EQ(runStp("info " + dem + " --resolution 30", dir / "half2.log", out), 2) << out;
  EXPECT_EQ(
      runStp("plan " + dem + " --reproject auto --start 0,0 --goal 1,1 --relative", dir / "half3.log", out),
      2)
      << out;
  EXPECT_EQ(runStp("info " + dem + " --reproject EPSG:4326 --resolution 30", dir / "notmetric.log", out), 3)
      << out;
}

TEST(ReprojectCli, SurfacesTiledEqualWholeOnTheReprojectedGrid) {
  const fs::path dir = test::scratchDir("reproject_cli_surfaces");
  const std::string in = "'" + writeGeographicDem(dir).string() + "' --reproject auto --resolution 30";
  std::string out;
  ASSERT_EQ(runStp("surfaces " + in + " --out '" + (dir / "whole").string() + "'", dir / "whole.log", out), 0)
      << out;
  EXPECT_NE(out.find("reprojected to WGS 84 / UTM zone 32N"), std::string::npos) << out;
  ASSERT_EQ(runStp("surfaces " + in + " --out '" + (dir / "tiled").string() + "' --tile-size 40 --threads 2",
                   dir / "tiled.log", out),
            0)
      << out;
  RasterReadOptions options;
  options.allowVrt = true;
  options.acceptAllUnknown = true;
  for (const char* file : kSafetyLayerFiles) {
    const std::string layer = fs::path(file).stem().string();
    const FloatGrid whole = readElevationGrid((dir / "whole" / file).string(), options).heights();
    const FloatGrid tiled = readElevationGrid((dir / "tiled" / (layer + ".vrt")).string(), options).heights();
    // The same grid; the CRS is compared by its code, as GDAL may spell the WKT of WGS 84 (a datum
    // ensemble) read from a VRT differently from the one it reads from a GeoTIFF.
    const GridGeometry& a = whole.geometry();
    const GridGeometry& b = tiled.geometry();
    ASSERT_TRUE(a.originX() == b.originX() && a.originY() == b.originY() && a.cellSize() == b.cellSize() &&
                a.cols() == b.cols() && a.rows() == b.rows())
        << layer;
    ASSERT_EQ(describeCrs(a.crsWkt()).authority, "EPSG:32632") << layer;
    ASSERT_EQ(describeCrs(b.crsWkt()).authority, "EPSG:32632") << layer;
    EXPECT_EQ(std::memcmp(whole.data(), tiled.data(), whole.size() * sizeof(float)), 0) << layer;
  }
}

TEST(ReprojectCli, PlanRecordsTheReprojectionAndSimulateRebuildsTheGrid) {
  const fs::path dir = test::scratchDir("reproject_cli_plan");
  const fs::path dem = writeGeographicDem(dir);
  std::string out;
  const std::string plan = "plan '" + dem.string() +
                           "' --reproject auto --resolution 30 --relative --start -1200,-1000,ccw --goal "
                           "1100,900 --snap --seed 3 --iterations 300 --budget 20 --out '" +
                           (dir / "out").string() + "'";
  ASSERT_EQ(runStp(plan, dir / "plan.log", out), 0) << out;
  EXPECT_NE(out.find("reprojected to WGS 84 / UTM zone 32N (EPSG:32632)"), std::string::npos) << out;
  const PlannedPathRecord record = readPathFile((dir / "out" / "path.json").string());
  ASSERT_TRUE(record.dem.reprojection);
  EXPECT_EQ(record.dem.reprojection->targetCrs, "EPSG:32632");
  EXPECT_EQ(record.dem.reprojection->resolution, 30.0);
  EXPECT_EQ(record.dem.cellSize, 30.0);
  EXPECT_NE(readText(dir / "out" / "path.json").find("\"version\": 2"), std::string::npos);
  // The planned grid is the reprojection of the DEM.
  const RasterDescription grid = describeReprojectedElevation(dem.string(), *record.dem.reprojection);
  EXPECT_TRUE(record.dem.sameGrid(grid.geometry));

  ASSERT_EQ(runStp("simulate '" + (dir / "out").string() + "' --out '" + (dir / "sim").string() + "'",
                   dir / "simulate.log", out),
            0)
      << out;
  // The window stp plan chooses is in the target CRS, and stp simulate reads the same window of the
  // reprojection.
  const std::string windowed =
      "plan '" + dem.string() +
      "' --reproject auto --resolution 30 --relative --start -600,-500,ccw --goal "
      "500,400 --snap --seed 3 --iterations 300 --budget 20 --window-margin 100 --out '" +
      (dir / "windowed").string() + "'";
  ASSERT_EQ(runStp(windowed, dir / "windowed.log", out), 0) << out;
  EXPECT_NE(out.find("window:       39"), std::string::npos) << out;  // UTM eastings, about 391 000 m
  const PlannedPathRecord part = readPathFile((dir / "windowed" / "path.json").string());
  EXPECT_LT(part.dem.cols, record.dem.cols);
  EXPECT_FALSE(part.dem.sameGrid(grid.geometry));
  ASSERT_EQ(
      runStp("simulate '" + (dir / "windowed").string() + "' --out '" + (dir / "sim_windowed").string() + "'",
             dir / "simulate_windowed.log", out),
      0)
      << out;
  // A plain DEM given in its place is not the grid the path was planned on.
  const fs::path other = dir / "other.tif";
  writeGeoTiff(
      FloatGrid(GridGeometry(2600000.0, 1200000.0, 30.0, 50, 50, crsWktFromDefinition("EPSG:2056")), 1000.0f),
      other.string());
  EXPECT_EQ(runStp("simulate '" + (dir / "out").string() + "' --dem '" + other.string() + "' --out '" +
                       (dir / "sim2").string() + "'",
                   dir / "simulate_other.log", out),
            3)
      << out;
}

}  // namespace
}  // namespace stp
