// Windowed reads and VRT mosaics: a window is the same cells as a crop of the whole read (values,
// nodata and geometry, bit for bit), a mosaic of tiles is the raster it was cut from, and hostile
// VRTs are refused before GDAL opens their sources.

#include <cpl_conv.h>
#include <cpl_string.h>
#include <gdal.h>
#include <gdal_utils.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "stp/io/GeoTiff.hpp"
#include "support/ErrorChecks.hpp"
#include "support/RasterFixtures.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

using test::RasterSpec;
using test::scratchDir;
using test::writeRaster;

using test::errorCodeOf;

std::uint32_t bitsOf(float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

/// The cells of `whole` whose squares overlap the box by a positive area, by brute force over
/// every column and row; empty when none does.
struct ExpectedCells {
  std::ptrdiff_t col0 = -1, col1 = -1, row0 = -1, row1 = -1;
  bool empty() const { return col0 < 0 || row0 < 0; }
};

ExpectedCells bruteForceCells(const GridGeometry& whole, const Bounds& box) {
  ExpectedCells e;
  const double g = whole.cellSize();
  for (std::ptrdiff_t c = 0; c < whole.cols(); ++c) {
    const double west = whole.originX() + static_cast<double>(c) * g;
    if (west < box.maxX && west + g > box.minX) {
      if (e.col0 < 0) e.col0 = c;
      e.col1 = c + 1;
    }
  }
  for (std::ptrdiff_t r = 0; r < whole.rows(); ++r) {
    const double north = whole.originY() - static_cast<double>(r) * g;
    if (north > box.minY && north - g < box.maxY) {
      if (e.row0 < 0) e.row0 = r;
      e.row1 = r + 1;
    }
  }
  return e;
}

/// The window read of `path` for `box` is the crop of `whole` the brute force names: same
/// origin (the corner of its first cell), size, cell size, CRS and cell centres, and the same
/// float bits in every cell (NaN for unknown).
void expectWindowIsCrop(const std::string& path, const ElevationGrid& whole, const Bounds& box,
                        RasterReadOptions options = {}) {
  SCOPED_TRACE(::testing::Message() << "window " << box.minX << "," << box.minY << "," << box.maxX << ","
                                    << box.maxY);
  const ExpectedCells e = bruteForceCells(whole.geometry(), box);
  ASSERT_FALSE(e.empty());
  options.window = box;
  const ElevationGrid window = readElevationGrid(path, options);
  const GridGeometry& w = window.geometry();
  const GridGeometry& g = whole.geometry();
  ASSERT_EQ(w.cols(), e.col1 - e.col0);
  ASSERT_EQ(w.rows(), e.row1 - e.row0);
  EXPECT_EQ(w.cellSize(), g.cellSize());
  EXPECT_EQ(w.originX(), g.originX() + static_cast<double>(e.col0) * g.cellSize());
  EXPECT_EQ(w.originY(), g.originY() - static_cast<double>(e.row0) * g.cellSize());
  // The CRS of the file read (a VRT writes its own WKT of the same CRS).
  EXPECT_EQ(describeCrs(w.crsWkt()).authority, describeCrs(g.crsWkt()).authority);
  EXPECT_EQ(w, rasterWindow(describeElevationRaster(path, options).geometry, box));
  for (std::ptrdiff_t r = 0; r < w.rows(); ++r) {
    EXPECT_NEAR(w.cellCentreY(r), g.cellCentreY(r + e.row0), 1e-9 * std::abs(g.originY()) + 1e-12);
    for (std::ptrdiff_t c = 0; c < w.cols(); ++c) {
      if (r == 0) {
        EXPECT_NEAR(w.cellCentreX(c), g.cellCentreX(c + e.col0), 1e-9 * std::abs(g.originX()) + 1e-12);
      }
      ASSERT_EQ(bitsOf(window.heights()(c, r)), bitsOf(whole.heights()(c + e.col0, r + e.row0)))
          << "cell (" << c << ", " << r << ") of the window";
    }
  }
}

/// Boxes over a grid: inside, on each edge, partly outside on each side and corner, one cell,
/// edges exactly on cell edges and not, and one larger than the whole raster.
std::vector<Bounds> windowsOver(const GridGeometry& g) {
  const Bounds b = g.bounds();
  const double s = g.cellSize();
  const double w = b.width();
  const double h = b.height();
  return {
      {b.minX + 0.3 * w, b.minY + 0.25 * h, b.minX + 0.6 * w, b.minY + 0.7 * h},     // inside
      {b.minX + 3 * s, b.minY + 2 * s, b.minX + 9 * s, b.minY + 7 * s},              // on cell edges
      {b.minX - 5 * s, b.minY + 0.2 * h, b.minX + 0.3 * w, b.minY + 0.5 * h},        // past the west edge
      {b.maxX - 0.3 * w, b.minY + 0.4 * h, b.maxX + 100 * s, b.maxY - 0.1 * h},      // past the east edge
      {b.minX + 0.1 * w, b.maxY - 0.2 * h, b.minX + 0.5 * w, b.maxY + 0.5 * s},      // past the north edge
      {b.minX + 0.5 * w, b.minY - 2.5 * s, b.maxX - 0.1 * w, b.minY + 0.3 * h},      // past the south edge
      {b.maxX - 0.25 * s, b.minY - 7 * s, b.maxX + 7 * s, b.minY + 0.25 * s},        // one corner cell
      {b.minX + 4.5 * s, b.minY + 3.5 * s, b.minX + 4.6 * s, b.minY + 3.6 * s},      // within one cell
      {b.minX, b.minY, b.maxX, b.maxY},                                              // exactly the raster
      {b.minX - 1000 * s, b.minY - 1000 * s, b.maxX + 1000 * s, b.maxY + 1000 * s},  // around it
  };
}

/// A raster with structure in every cell (1000 + 10 col + row / 8), nodata cells and a NaN.
std::vector<double> terrainValues(int cols, int rows, double nodata) {
  std::vector<double> values(static_cast<std::size_t>(cols * rows));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      double v = 1000.0 + 10.0 * c + 0.125 * r;
      if ((c * 7 + r * 3) % 23 == 0) v = nodata;
      values[static_cast<std::size_t>(r * cols + c)] = v;
    }
  }
  values[5] = std::numeric_limits<double>::quiet_NaN();
  return values;
}

TEST(RasterWindow, WindowedReadsEqualCropsOfTheWholeRead) {
  const auto dir = scratchDir("window_crops");
  for (const bool southUp : {false, true}) {
    SCOPED_TRACE(southUp ? "south-up" : "north-up");
    RasterSpec spec;
    spec.cols = 37;
    spec.rows = 23;
    spec.nodata = -9999.0;
    spec.geoTransform = southUp ? std::array<double, 6>{600000.0, 2.0, 0.0, 199954.0, 0.0, 2.0}
                                : std::array<double, 6>{600000.0, 2.0, 0.0, 200000.0, 0.0, -2.0};
    const std::string path = (dir / (southUp ? "south.tif" : "north.tif")).string();
    writeRaster(path, spec, terrainValues(spec.cols, spec.rows, -9999.0));
    const ElevationGrid whole = readElevationGrid(path);
    ASSERT_GT(whole.stats().nodataCells, 10u);
    for (const Bounds& box : windowsOver(whole.geometry())) expectWindowIsCrop(path, whole, box);
  }
}

TEST(RasterWindow, SharedDemWindowsEqualCropsOfTheWholeRead) {
  STP_REQUIRE_SHARED_DEMS();
  for (const auto& file : test::sharedDems()) {
    SCOPED_TRACE(file.string());
    const ElevationGrid whole = readElevationGrid(file.string());
    const std::vector<Bounds> boxes = windowsOver(whole.geometry());
    for (const std::size_t i : {0u, 2u, 3u, 6u}) expectWindowIsCrop(file.string(), whole, boxes[i]);
  }
}

TEST(RasterWindow, BadAndOffMapWindowsAreRefused) {
  const auto dir = scratchDir("window_bad");
  const std::string path = (dir / "dem.tif").string();
  RasterSpec spec;
  writeRaster(path, spec, test::rampValues(spec.cols, spec.rows));
  const Bounds b = readElevationGrid(path).geometry().bounds();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto read = [&](Bounds box) {
    RasterReadOptions options;
    options.window = box;
    return readElevationGrid(path, options);
  };
  std::string message;
  EXPECT_EQ(errorCodeOf(
                [&] {
                  (void)read({nan, b.minY, b.maxX, b.maxY});
                },
                &message),
            ErrorCode::kInvalidArgument);
  EXPECT_NE(message.find("not a box"), std::string::npos) << message;
  EXPECT_EQ(errorCodeOf([&] { (void)read({b.minX, b.minY, inf, b.maxY}); }), ErrorCode::kInvalidArgument);
  EXPECT_EQ(errorCodeOf([&] { (void)read({b.maxX, b.minY, b.minX, b.maxY}); }), ErrorCode::kInvalidArgument);
  EXPECT_EQ(errorCodeOf([&] { (void)read({b.minX, b.maxY, b.maxX, b.minY}); }), ErrorCode::kInvalidArgument);
  EXPECT_EQ(errorCodeOf([&] { (void)read({b.minX, b.minY, b.minX, b.maxY}); }), ErrorCode::kInvalidArgument);
  EXPECT_EQ(errorCodeOf(
                [&] {
                  (void)read({b.maxX + 1.0, b.minY, b.maxX + 50.0, b.maxY});
                },
                &message),
            ErrorCode::kOffMap);
  EXPECT_NE(message.find("shares no cell"), std::string::npos) << message;
  // Touching the raster along its edge only: no cell in common.
  EXPECT_EQ(errorCodeOf([&] { (void)read({b.minX - 30.0, b.minY, b.minX, b.maxY}); }), ErrorCode::kOffMap);
  EXPECT_EQ(errorCodeOf([&] { (void)read({b.minX, b.maxY, b.maxX, b.maxY + 30.0}); }), ErrorCode::kOffMap);
  EXPECT_EQ(errorCodeOf([&] {
              (void)rasterWindow(GridGeometry(0.0, 0.0, 1.0, 4, 4), {1e300, 0, 2e300, 1});
            }),
            ErrorCode::kOffMap);
}

TEST(RasterWindow, CellCapsApplyToTheWindowAndTheDeclaredSizeToTheRaster) {
  const auto dir = scratchDir("window_caps");
  const std::string path = (dir / "dem.tif").string();
  RasterSpec spec;
  spec.cols = 40;
  spec.rows = 30;
  writeRaster(path, spec, test::rampValues(spec.cols, spec.rows));
  RasterReadOptions options;
  options.maxCells = 100;
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path, options); }), ErrorCode::kResourceLimit);
  const double x0 = spec.geoTransform[0];
  const double y0 = spec.geoTransform[3];
  options.window = Bounds{x0 + 50.0, y0 - 150.0, x0 + 150.0, y0 - 50.0};  // 10 x 10 cells
  EXPECT_EQ(readElevationGrid(path, options).geometry().cellCount(), 100u);
  options.window = Bounds{x0 + 50.0, y0 - 150.0, x0 + 151.0, y0 - 50.0};  // 11 x 10 cells
  std::string message;
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path, options); }, &message),
            ErrorCode::kResourceLimit);
  EXPECT_NE(message.find("11 x 10"), std::string::npos) << message;
  options.maxCells = std::size_t{1} << 28;
  options.maxRasterCells = 1199;
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path, options); }, &message),
            ErrorCode::kResourceLimit);
  EXPECT_NE(message.find("maxRasterCells"), std::string::npos) << message;
  // Described without reading: the declared cap applies, the read cap does not.
  options.maxRasterCells = 1200;
  options.maxCells = 1;
  const RasterDescription description = describeElevationRaster(path, options);
  EXPECT_EQ(description.geometry.cols(), 40);
  EXPECT_EQ(description.geometry.rows(), 30);
  EXPECT_EQ(description.driver, "GTiff");
  EXPECT_EQ(description.files, std::vector<std::string>{path});
}

// --- VRT mosaics ------------------------------------------------------------------------------

/// Cuts `whole` (a GeoTIFF) into tiles at the given column and row boundaries with
/// gdal_translate -srcwin, and mosaics them with gdalbuildvrt; returns the VRT's path.
std::string mosaicOf(const std::string& whole, const std::filesystem::path& dir,
                     const std::vector<int>& colCuts, const std::vector<int>& rowCuts) {
  GDALAllRegister();
  GDALDatasetH source = GDALOpen(whole.c_str(), GA_ReadOnly);
  if (source == nullptr) throw std::runtime_error("cannot open " + whole);
  std::vector<std::string> tiles;
  for (std::size_t j = 0; j + 1 < rowCuts.size(); ++j) {
    for (std::size_t i = 0; i + 1 < colCuts.size(); ++i) {
      const std::string tile =
          (dir / ("tile_" + std::to_string(i) + "_" + std::to_string(j) + ".tif")).string();
      const std::vector<std::string> args{"-q",
                                          "-srcwin",
                                          std::to_string(colCuts[i]),
                                          std::to_string(rowCuts[j]),
                                          std::to_string(colCuts[i + 1] - colCuts[i]),
                                          std::to_string(rowCuts[j + 1] - rowCuts[j])};
      std::vector<char*> argv;
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      GDALTranslateOptions* options = GDALTranslateOptionsNew(argv.data(), nullptr);
      GDALDatasetH out = GDALTranslate(tile.c_str(), source, options, nullptr);
      GDALTranslateOptionsFree(options);
      if (out == nullptr) throw std::runtime_error("cannot write " + tile);
      GDALClose(out);
      tiles.push_back(tile);
    }
  }
  GDALClose(source);
  std::vector<const char*> names;
  for (const auto& t : tiles) names.push_back(t.c_str());
  const std::string vrt = (dir / "mosaic.vrt").string();
  GDALDatasetH mosaic =
      GDALBuildVRT(vrt.c_str(), static_cast<int>(names.size()), nullptr, names.data(), nullptr, nullptr);
  if (mosaic == nullptr) throw std::runtime_error("cannot build " + vrt);
  GDALClose(mosaic);
  return vrt;
}

void expectSameGrid(const ElevationGrid& a, const ElevationGrid& b) {
  const GridGeometry& ga = a.geometry();
  const GridGeometry& gb = b.geometry();
  ASSERT_EQ(ga.cols(), gb.cols());
  ASSERT_EQ(ga.rows(), gb.rows());
  EXPECT_EQ(ga.originX(), gb.originX());
  EXPECT_EQ(ga.originY(), gb.originY());
  EXPECT_EQ(ga.cellSize(), gb.cellSize());
  EXPECT_EQ(describeCrs(ga.crsWkt()).authority, describeCrs(gb.crsWkt()).authority);
  for (std::ptrdiff_t r = 0; r < ga.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < ga.cols(); ++c) {
      ASSERT_EQ(bitsOf(a.heights()(c, r)), bitsOf(b.heights()(c, r))) << "cell (" << c << ", " << r << ")";
    }
  }
}

TEST(RasterWindow, VrtMosaicOfTilesEqualsTheWholeRasterAndItsWindowsItsCrops) {
  const auto dir = scratchDir("vrt_mosaic");
  RasterSpec spec;
  spec.cols = 37;
  spec.rows = 23;
  spec.nodata = -9999.0;
  spec.geoTransform = {2600000.0, 2.0, 0.0, 1200000.0, 0.0, -2.0};
  spec.crs = "EPSG:2056";
  const std::string whole = (dir / "whole.tif").string();
  writeRaster(whole, spec, terrainValues(spec.cols, spec.rows, -9999.0));
  const std::string vrt = mosaicOf(whole, dir, {0, 10, 11, 37}, {0, 8, 23});
  std::string message;
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(vrt); }, &message), ErrorCode::kUnsupportedFormat);
  EXPECT_NE(message.find("VRT"), std::string::npos) << message;
  EXPECT_NE(message.find("allow-vrt"), std::string::npos) << message;
  RasterReadOptions allow;
  allow.allowVrt = true;
  const ElevationGrid reference = readElevationGrid(whole);
  const ElevationGrid mosaic = readElevationGrid(vrt, allow);
  expectSameGrid(mosaic, reference);
  for (const Bounds& box : windowsOver(reference.geometry())) expectWindowIsCrop(vrt, reference, box, allow);
  const RasterDescription description = describeElevationRaster(vrt, allow);
  EXPECT_EQ(description.driver, "VRT");
  EXPECT_EQ(description.files.size(), 7u);  // the VRT and its six tiles
}

TEST(RasterWindow, SharedDemMosaicsEqualTheWholeDem) {
  STP_REQUIRE_SHARED_DEMS();
  RasterReadOptions allow;
  allow.allowVrt = true;
  for (const auto& file : test::sharedDems()) {
    SCOPED_TRACE(file.string());
    const ElevationGrid whole = readElevationGrid(file.string());
    const auto cols = static_cast<int>(whole.geometry().cols());
    const auto rows = static_cast<int>(whole.geometry().rows());
    const auto dir = scratchDir("vrt_shared_" + file.stem().string());
    const std::string vrt = mosaicOf(file.string(), dir, {0, cols / 3, cols}, {0, rows / 2 + 1, rows});
    expectSameGrid(readElevationGrid(vrt, allow), whole);
    expectWindowIsCrop(vrt, whole, windowsOver(whole.geometry())[3], allow);
  }
}

// --- Hostile VRTs -------------------------------------------------------------------------------

/// A one-band Float32 VRT of `cols` x `rows` 10 m cells placing each source (8 x 6 cells) at (0, 0).
std::string vrtText(long long cols, long long rows, const std::vector<std::string>& sources,
                    const std::string& bandAttributes = "", bool relative = true) {
  std::ostringstream xml;
  xml << "<VRTDataset rasterXSize=\"" << cols << "\" rasterYSize=\"" << rows << "\">\n"
      << "  <SRS>EPSG:21781</SRS>\n  <GeoTransform>600000, 10, 0, 200000, 0, -10</GeoTransform>\n"
      << "  <VRTRasterBand dataType=\"Float32\" band=\"1\"" << bandAttributes << ">\n";
  for (const auto& source : sources) {
    xml << "    <SimpleSource><SourceFilename relativeToVRT=\"" << (relative ? 1 : 0) << "\">" << source
        << "</SourceFilename><SourceBand>1</SourceBand><SrcRect xOff=\"0\" yOff=\"0\" xSize=\"8\" "
           "ySize=\"6\"/><DstRect xOff=\"0\" yOff=\"0\" xSize=\"8\" ySize=\"6\"/></SimpleSource>\n";
  }
  xml << "  </VRTRasterBand>\n</VRTDataset>\n";
  return xml.str();
}

class HostileVrt : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest runs the tests of this fixture in parallel processes.
    dir_ = scratchDir(std::string("vrt_hostile_") +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
    RasterSpec spec;
    writeRaster((dir_ / "tile.tif").string(), spec, test::rampValues(spec.cols, spec.rows));
    allow_.allowVrt = true;
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  /// The code of the error reading `path` with VRTs allowed, and its message in `message_`.
  ErrorCode refusal(const std::string& path, RasterReadOptions options) {
    options.allowVrt = true;
    return errorCodeOf([&] { (void)readElevationGrid(path, options); }, &message_);
  }
  ErrorCode refusal(const std::string& path) { return refusal(path, allow_); }
  bool said(const std::string& text) const { return message_.find(text) != std::string::npos; }

  std::filesystem::path dir_;
  RasterReadOptions allow_;
  std::string message_;
};

TEST_F(HostileVrt, APlainMosaicOfTheTileIsRead) {
  const std::string vrt = write("plain.vrt", vrtText(8, 6, {"tile.tif"}));
  const ElevationGrid dem = readElevationGrid(vrt, allow_);
  EXPECT_EQ(dem.heights()(3, 2), 1032.0f);
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(vrt); }), ErrorCode::kUnsupportedFormat);
}

TEST_F(HostileVrt, NetworkAndVirtualFileSystemSourcesAreRefused) {
  for (const std::string source :
       {"/vsicurl/http://127.0.0.1:9/dem.tif", "/vsis3/bucket/dem.tif", "/vsizip//tmp/x.zip/dem.tif",
        "/vsimem/dem.tif", "/vsicurl_streaming/https://example.invalid/dem.tif"}) {
    SCOPED_TRACE(source);
    for (const bool relative : {false, true}) {
      EXPECT_EQ(refusal(write("net.vrt", vrtText(8, 6, {source}, "", relative))), ErrorCode::kIo);
      EXPECT_TRUE(said(source) && said("virtual file system")) << message_;
    }
  }
  for (const std::string source : {"http://127.0.0.1:9/dem.tif", "https://example.invalid/dem.tif",
                                   "PG:dbname=terrain", "NETCDF:tile.tif:z", "vrt://tile.tif"}) {
    SCOPED_TRACE(source);
    EXPECT_EQ(refusal(write("url.vrt", vrtText(8, 6, {source}))), ErrorCode::kIo);
    EXPECT_TRUE(said("URL or a driver connection string")) << message_;
  }
  EXPECT_EQ(refusal(write("inline.vrt", vrtText(8, 6, {"&lt;VRTDataset rasterXSize=\"8\"/&gt;"}))),
            ErrorCode::kIo);
  EXPECT_TRUE(said("inline XML")) << message_;
}

/// A loopback TCP port that listens and counts nothing but whether anyone connected.
class LoopbackListener {
 public:
  LoopbackListener() : fd_(socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    if (fd_ < 0 || bind(fd_, reinterpret_cast<sockaddr*>(&address), length) != 0 || listen(fd_, 4) != 0 ||
        getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
      throw std::runtime_error("cannot listen on the loopback interface");
    }
    port_ = ntohs(address.sin_port);
  }
  ~LoopbackListener() { close(fd_); }
  LoopbackListener(const LoopbackListener&) = delete;
  LoopbackListener& operator=(const LoopbackListener&) = delete;
  int port() const { return port_; }
  /// Whether a connection is waiting (accepted and closed at once).
  bool contacted() const {
    const int client = accept(fd_, nullptr, nullptr);
    if (client < 0) return !(errno == EAGAIN || errno == EWOULDBLOCK);
    close(client);
    return true;
  }

 private:
  int fd_;
  int port_ = 0;
};

TEST_F(HostileVrt, NoRefusedSourceIsEverFetched) {
  const LoopbackListener server;
  const std::string url = "http://127.0.0.1:" + std::to_string(server.port()) + "/dem.tif";
  write("remote_inner.vrt", vrtText(8, 6, {"/vsicurl/" + url}));
  for (const std::string& source : {"/vsicurl/" + url, url, std::string("remote_inner.vrt")}) {
    SCOPED_TRACE(source);
    EXPECT_EQ(refusal(write("remote.vrt", vrtText(8, 6, {"tile.tif", source}))), ErrorCode::kIo);
    EXPECT_FALSE(server.contacted());
  }
  // The same URL handed to GDAL does reach the listener: the check above can fail.
  GDALAllRegister();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  // The listener never answers: give up after a second instead of GDAL's default wait.
  CPLSetThreadLocalConfigOption("GDAL_HTTP_TIMEOUT", "1");
  CPLSetThreadLocalConfigOption("GDAL_HTTP_MAX_RETRY", "0");
  GDALDatasetH opened = GDALOpen(("/vsicurl/" + url).c_str(), GA_ReadOnly);
  CPLSetThreadLocalConfigOption("GDAL_HTTP_TIMEOUT", nullptr);
  CPLSetThreadLocalConfigOption("GDAL_HTTP_MAX_RETRY", nullptr);
  CPLPopErrorHandler();
  if (opened != nullptr) GDALClose(opened);
  EXPECT_TRUE(server.contacted());
}

TEST_F(HostileVrt, ASelfReferenceDirectOrThroughAChainIsRefused) {
  EXPECT_EQ(refusal(write("self.vrt", vrtText(8, 6, {"self.vrt"}))), ErrorCode::kIo);
  EXPECT_TRUE(said("references the VRT")) << message_;
  write("b.vrt", vrtText(8, 6, {"c.vrt"}));
  write("c.vrt", vrtText(8, 6, {"tile.tif", "a.vrt"}));
  const std::string a = write("a.vrt", vrtText(8, 6, {"b.vrt"}));
  EXPECT_EQ(refusal(a), ErrorCode::kIo);
  EXPECT_TRUE(said("c.vrt") && said("references the VRT") && said("a.vrt")) << message_;
  // Through another spelling of the same file.
  std::filesystem::create_directories(dir_ / "sub");
  EXPECT_EQ(refusal(write("dots.vrt", vrtText(8, 6, {"./sub/../dots.vrt"}))), ErrorCode::kIo);
  EXPECT_TRUE(said("references the VRT")) << message_;
  // A chain without a cycle is a mosaic like any other.
  write("inner.vrt", vrtText(8, 6, {"tile.tif"}));
  EXPECT_EQ(readElevationGrid(write("outer.vrt", vrtText(8, 6, {"inner.vrt"})), allow_).heights()(3, 2),
            1032.0f);
}

TEST_F(HostileVrt, MissingOrNonRegularSourcesAreRefused) {
  EXPECT_EQ(refusal(write("missing.vrt", vrtText(8, 6, {"tile.tif", "no_such_tile.tif"}))), ErrorCode::kIo);
  EXPECT_TRUE(said("no such file") && said("no_such_tile.tif")) << message_;
  std::filesystem::create_directories(dir_ / "folder.tif");
  EXPECT_EQ(refusal(write("folder.vrt", vrtText(8, 6, {"folder.tif"}))), ErrorCode::kIo);
  EXPECT_TRUE(said("not a regular file")) << message_;
  EXPECT_EQ(refusal(write("device.vrt", vrtText(8, 6, {"/dev/zero"}, "", false))), ErrorCode::kIo);
  EXPECT_EQ(refusal(write("empty.vrt", vrtText(8, 6, {""}))), ErrorCode::kIo);
}

TEST_F(HostileVrt, AHugeDeclaredSizeIsRefusedBeforeOpening) {
  const std::string huge = write("huge.vrt", vrtText(2000000000LL, 2000000000LL, {"tile.tif"}));
  EXPECT_EQ(refusal(huge), ErrorCode::kResourceLimit);
  EXPECT_TRUE(said("maxRasterCells")) << message_;
  RasterReadOptions windowed;
  windowed.window = Bounds{600000.0, 199940.0, 600080.0, 200000.0};
  EXPECT_EQ(refusal(huge, windowed), ErrorCode::kResourceLimit);
  // Larger than the read cap: refused whole, read through a window.
  const std::string large = write("large.vrt", vrtText(100000, 100000, {"tile.tif"}));
  EXPECT_EQ(refusal(large), ErrorCode::kResourceLimit);
  EXPECT_TRUE(said("maxCells")) << message_;
  const ElevationGrid corner = readElevationGrid(large, [&] {
    RasterReadOptions o = windowed;
    o.allowVrt = true;
    return o;
  }());
  EXPECT_EQ(corner.geometry().cols(), 8);
  EXPECT_EQ(corner.geometry().rows(), 6);
  EXPECT_EQ(corner.heights()(3, 2), 1032.0f);
  // A nested VRT's declared size is capped as well.
  write("nested_huge.vrt", vrtText(2000000000LL, 2000000000LL, {"tile.tif"}));
  EXPECT_EQ(refusal(write("holder.vrt", vrtText(8, 6, {"nested_huge.vrt"}))), ErrorCode::kResourceLimit);
  EXPECT_EQ(refusal(write("negative.vrt", vrtText(-8, 6, {"tile.tif"}))), ErrorCode::kUnsupportedFormat);
}

TEST_F(HostileVrt, VrtsThatAreNotPlainMosaicsAreRefused) {
  EXPECT_EQ(refusal(write("derived.vrt", vrtText(8, 6, {"tile.tif"}, " subClass=\"VRTDerivedRasterBand\""))),
            ErrorCode::kUnsupportedFormat);
  EXPECT_TRUE(said("VRTDerivedRasterBand")) << message_;
  EXPECT_EQ(refusal(write("raw.vrt", vrtText(8, 6, {}, " subClass=\"VRTRawRasterBand\""))),
            ErrorCode::kUnsupportedFormat);
  EXPECT_EQ(refusal(write("warped.vrt",
                          "<VRTDataset rasterXSize=\"8\" rasterYSize=\"6\" subClass=\"VRTWarpedDataset\">"
                          "<GDALWarpOptions><SourceDataset>tile.tif</SourceDataset></GDALWarpOptions>"
                          "</VRTDataset>\n")),
            ErrorCode::kUnsupportedFormat);
  // Sources that would change the terrain: smoothed, averaged or resampled.
  const std::string plain = vrtText(16, 12, {"tile.tif"});
  const auto replaced = [&plain](const std::string& from, const std::string& to) {
    std::string text = plain;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
    return text;
  };
  for (const std::string kind : {"KernelFilteredSource", "AveragedSource"}) {
    EXPECT_EQ(refusal(write("filtered.vrt", replaced("SimpleSource", kind))), ErrorCode::kUnsupportedFormat);
    EXPECT_TRUE(said(kind) && said("lower its peaks")) << message_;
  }
  EXPECT_EQ(
      refusal(write("resampled.vrt", replaced("<DstRect xOff=\"0\" yOff=\"0\" xSize=\"8\" ySize=\"6\"/>",
                                              "<DstRect xOff=\"0\" yOff=\"0\" xSize=\"16\" ySize=\"12\"/>"))),
      ErrorCode::kUnsupportedFormat);
  EXPECT_TRUE(said("resampled (SrcRect xSize 8, DstRect xSize 16)")) << message_;
  EXPECT_EQ(refusal(write("sizeless.vrt", "<VRTDataset></VRTDataset>\n")), ErrorCode::kUnsupportedFormat);
  EXPECT_TRUE(said("declares no rasterXSize")) << message_;
  EXPECT_EQ(refusal(write("broken.vrt", "<VRTDataset rasterXSize=\"8\" rasterYSize=\"6\"><VRTRasterBand>\n")),
            ErrorCode::kIo);
  // A source raster of a driver outside the allow-list.
  RasterSpec spec;
  spec.driver = "HFA";
  writeRaster((dir_ / "erdas.img").string(), spec, test::rampValues(spec.cols, spec.rows));
  EXPECT_EQ(refusal(write("erdas.vrt", vrtText(8, 6, {"erdas.img"}))), ErrorCode::kUnsupportedFormat);
  EXPECT_TRUE(said("HFA")) << message_;
  // VRT is switched on by allowVrt only, never by the driver list.
  RasterReadOptions listed;
  listed.allowedDrivers = {"GTiff", "VRT"};
  EXPECT_EQ(
      errorCodeOf([&] { (void)readElevationGrid(write("plain.vrt", vrtText(8, 6, {"tile.tif"})), listed); }),
      ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace stp
