#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/SafetyLayerFiles.hpp"
#include "support/ErrorChecks.hpp"
#include "support/RasterFixtures.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

using test::rampValues;
using test::RasterSpec;
using test::scratchDir;
using test::writeRaster;

using test::errorCodeOf;

std::string pathIn(const std::string& test, const std::string& file) {
  return (scratchDir(test) / file).string();
}

TEST(GeoTiff, FloatLayerRoundTripsValuesGeoreferenceAndCrs) {
  const std::string path = pathIn("roundtrip", "layer.tif");
  const GridGeometry g(2600000.0, 1200000.0, 2.0, 37, 23, crsWktFromDefinition("EPSG:2056"));
  FloatGrid layer(g);
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) layer(c, r) = 1500.25f + 0.5f * static_cast<float>(c * r);
  }
  layer(3, 4) = std::numeric_limits<float>::quiet_NaN();
  writeGeoTiff(layer, path);
  const ElevationGrid back = readElevationGrid(path);
  EXPECT_EQ(back.geometry().cols(), g.cols());
  EXPECT_EQ(back.geometry().rows(), g.rows());
  EXPECT_DOUBLE_EQ(back.geometry().originX(), g.originX());
  EXPECT_DOUBLE_EQ(back.geometry().originY(), g.originY());
  EXPECT_DOUBLE_EQ(back.geometry().cellSize(), g.cellSize());
  EXPECT_EQ(describeCrs(back.geometry().crsWkt()).authority, "EPSG:2056");
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      if (c == 3 && r == 4) {
        EXPECT_TRUE(std::isnan(back.heights()(c, r)));
      } else {
        EXPECT_EQ(back.heights()(c, r), layer(c, r));
      }
    }
  }
  EXPECT_EQ(back.stats().nodataCells, 1u);
}

TEST(GeoTiff, MaskRoundTripsAsUint8) {
  const std::string path = pathIn("mask", "mask.tif");
  const GridGeometry g(600000.0, 200000.0, 10.0, 9, 7, crsWktFromDefinition("EPSG:21781"));
  MaskGrid mask(g, 0);
  mask(1, 1) = 1;
  mask(8, 6) = 1;
  writeGeoTiff(mask, path);
  GDALAllRegister();
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  ASSERT_NE(ds, nullptr);
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  EXPECT_EQ(GDALGetRasterDataType(band), GDT_Byte);
  std::vector<std::uint8_t> values(63);
  ASSERT_EQ(GDALRasterIO(band, GF_Read, 0, 0, 9, 7, values.data(), 9, 7, GDT_Byte, 0, 0), CE_None);
  GDALClose(ds);
  EXPECT_EQ(std::vector<std::uint8_t>(values.begin(), values.end()), mask.values());
}

TEST(GeoTiff, RealDemsMatchGdalStatistics) {
  STP_REQUIRE_SHARED_DEMS();
  GDALAllRegister();
  for (const auto& file : test::sharedDems()) {
    SCOPED_TRACE(file.string());
    const ElevationGrid dem = readElevationGrid(file.string());
    GDALDatasetH ds = GDALOpen(file.string().c_str(), GA_ReadOnly);
    ASSERT_NE(ds, nullptr);
    double gt[6];
    ASSERT_EQ(GDALGetGeoTransform(ds, gt), CE_None);
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    double minimum = 0, maximum = 0, mean = 0, stddev = 0;
    ASSERT_EQ(GDALComputeRasterStatistics(band, FALSE, &minimum, &maximum, &mean, &stddev, nullptr, nullptr),
              CE_None);
    EXPECT_EQ(dem.geometry().cols(), GDALGetRasterXSize(ds));
    EXPECT_EQ(dem.geometry().rows(), GDALGetRasterYSize(ds));
    EXPECT_DOUBLE_EQ(dem.geometry().cellSize(), gt[1]);
    EXPECT_DOUBLE_EQ(dem.geometry().originX(), gt[0]);
    EXPECT_DOUBLE_EQ(dem.geometry().originY(), gt[3]);
    EXPECT_DOUBLE_EQ(dem.stats().minHeight, minimum);
    EXPECT_DOUBLE_EQ(dem.stats().maxHeight, maximum);
    EXPECT_EQ(describeCrs(dem.geometry().crsWkt()).authority, "EPSG:21781");
    GDALClose(ds);
  }
}

TEST(GeoTiff, SouthUpRasterIsFlippedNorthUp) {
  const std::string path = pathIn("southup", "southup.tif");
  RasterSpec spec;
  spec.geoTransform = {600000.0, 10.0, 0.0, 199940.0, 0.0, 10.0};  // row 0 is the southern row
  writeRaster(path, spec, rampValues(spec.cols, spec.rows));
  const ElevationGrid dem = readElevationGrid(path);
  EXPECT_DOUBLE_EQ(dem.geometry().originY(), 200000.0);
  // File row 0 (south) must now be the last row.
  EXPECT_FLOAT_EQ(dem.heights()(2, spec.rows - 1), 1020.0f);
  EXPECT_FLOAT_EQ(dem.heights()(2, 0), 1020.0f + static_cast<float>(spec.rows - 1));
}

TEST(GeoTiff, Int16WithNodataAndScaleOffsetIsConverted) {
  const std::string path = pathIn("int16", "int16.tif");
  RasterSpec spec;
  spec.type = GDT_Int16;
  spec.nodata = -32768.0;
  spec.scale = 0.5;
  spec.offset = 100.0;
  std::vector<double> raw(static_cast<std::size_t>(spec.cols * spec.rows), 2000.0);
  raw[5] = -32768.0;
  writeRaster(path, spec, raw);
  const ElevationGrid dem = readElevationGrid(path);
  EXPECT_EQ(dem.stats().nodataCells, 1u);
  EXPECT_TRUE(std::isnan(dem.heights()(5, 0)));
  EXPECT_DOUBLE_EQ(dem.stats().minHeight, 1100.0);
  EXPECT_DOUBLE_EQ(dem.stats().maxHeight, 1100.0);
}

TEST(GeoTiff, TaggedNodataValuesBecomeNan) {
  for (const double nodata : {-32768.0, -9999.0, static_cast<double>(FLT_MAX)}) {
    SCOPED_TRACE(nodata);
    const std::string path = pathIn("nodata", "nodata.tif");
    RasterSpec spec;
    spec.nodata = nodata;
    std::vector<double> values = rampValues(spec.cols, spec.rows);
    values[7] = nodata;
    writeRaster(path, spec, values);
    const ElevationGrid dem = readElevationGrid(path);
    EXPECT_EQ(dem.stats().nodataCells, 1u);
  }
}

TEST(GeoTiff, UntaggedNodataValuesAreRefusedAsImplausible) {
  for (const double nodata : {-32768.0, -9999.0, static_cast<double>(FLT_MAX)}) {
    SCOPED_TRACE(nodata);
    const std::string path = pathIn("untagged", "untagged.tif");
    RasterSpec spec;
    std::vector<double> values = rampValues(spec.cols, spec.rows);
    values[7] = nodata;
    writeRaster(path, spec, values);
    std::string message;
    EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path); }, &message), ErrorCode::kNodata);
    EXPECT_NE(message.find("gdal_edit.py -a_nodata"), std::string::npos) << message;
  }
}

TEST(GeoTiff, BandWithoutAnyKnownHeightIsRefusedNamingTheFile) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  RasterSpec nanBand;
  RasterSpec taggedInt16;
  taggedInt16.type = GDT_Int16;
  taggedInt16.nodata = -9999.0;
  const std::vector<std::pair<RasterSpec, double>> cases = {{nanBand, nan}, {taggedInt16, -9999.0}};
  for (const auto& [spec, fill] : cases) {
    SCOPED_TRACE(fill);
    const std::string path = pathIn("unknownband", "unknown.tif");
    std::vector<double> values(48, fill);
    writeRaster(path, spec, values);
    std::string message;
    EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path); }, &message), ErrorCode::kNodata);
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("none of its 48 cells has a known height"), std::string::npos) << message;
    if (spec.nodata) {
      EXPECT_NE(message.find("nodata value -9999"), std::string::npos) << message;
    }
    // One known cell is terrain: it loads, with every other cell unknown.
    values[13] = 1234.0;
    writeRaster(path, spec, values);
    const ElevationGrid dem = readElevationGrid(path);
    EXPECT_EQ(dem.stats().validCells, 1u);
    EXPECT_EQ(dem.stats().nodataCells, 47u);
    EXPECT_DOUBLE_EQ(dem.stats().minHeight, 1234.0);
  }
}

TEST(GeoTiff, FullyMaskedBandIsRefusedAndAMaskedCellIsUnknown) {
  const std::string path = pathIn("maskedband", "masked.tif");
  RasterSpec spec;
  const auto setMask = [&](std::uint8_t fill, int validCell) {
    writeRaster(path, spec, rampValues(spec.cols, spec.rows));
    GDALDatasetH ds = GDALOpen(path.c_str(), GA_Update);
    ASSERT_NE(ds, nullptr);
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    ASSERT_EQ(GDALCreateMaskBand(band, GMF_PER_DATASET), CE_None);
    std::vector<std::uint8_t> mask(48, fill);
    if (validCell >= 0) mask[static_cast<std::size_t>(validCell)] = 255;
    ASSERT_EQ(GDALRasterIO(GDALGetMaskBand(band), GF_Write, 0, 0, spec.cols, spec.rows, mask.data(),
                           spec.cols, spec.rows, GDT_Byte, 0, 0),
              CE_None);
    GDALClose(ds);
  };
  setMask(0, -1);
  std::string message;
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path); }, &message), ErrorCode::kNodata);
  EXPECT_NE(message.find("or masked"), std::string::npos) << message;
  setMask(0, 9);  // file row 1, column 1
  const ElevationGrid dem = readElevationGrid(path);
  EXPECT_EQ(dem.stats().validCells, 1u);
  EXPECT_FLOAT_EQ(dem.heights()(1, 1), 1011.0f);
}

TEST(GeoTiff, RotatedOrShearedGeotransformIsRefused) {
  for (const auto& gt : {std::array<double, 6>{600000.0, 10.0, 0.5, 200000.0, 0.0, -10.0},
                         std::array<double, 6>{600000.0, 10.0, 0.0, 200000.0, 0.5, -10.0}}) {
    const std::string path = pathIn("rotated", "rotated.tif");
    RasterSpec spec;
    spec.geoTransform = gt;
    writeRaster(path, spec, rampValues(spec.cols, spec.rows));
    std::string message;
    EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path); }, &message), ErrorCode::kGeoreference);
    EXPECT_NE(message.find("rotated"), std::string::npos) << message;
    EXPECT_NE(message.find(path), std::string::npos) << message;
  }
}

TEST(GeoTiff, NonSquarePixelsAreRefused) {
  const std::string path = pathIn("nonsquare", "nonsquare.tif");
  RasterSpec spec;
  spec.geoTransform = {600000.0, 10.0, 0.0, 200000.0, 0.0, -12.0};
  writeRaster(path, spec, rampValues(spec.cols, spec.rows));
  std::string message;
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path); }, &message), ErrorCode::kGeoreference);
  EXPECT_NE(message.find("not square"), std::string::npos) << message;
}

TEST(GeoTiff, GeographicCrsIsRefused) {
  const std::string path = pathIn("geographic", "wgs84.tif");
  RasterSpec spec;
  spec.crs = "EPSG:4326";
  spec.geoTransform = {9.8, 0.0001, 0.0, 46.8, 0.0, -0.0001};
  writeRaster(path, spec, rampValues(spec.cols, spec.rows));
  std::string message;
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path); }, &message), ErrorCode::kGeoreference);
  EXPECT_NE(message.find("geographic"), std::string::npos) << message;
}

TEST(GeoTiff, FootUnitsAreRefused) {
  const std::string path = pathIn("feet", "feet.tif");
  RasterSpec spec;
  spec.crs = "EPSG:2227";  // NAD83 / California zone 3 (ftUS)
  writeRaster(path, spec, rampValues(spec.cols, spec.rows));
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path); }), ErrorCode::kGeoreference);
}

TEST(GeoTiff, MissingCrsIsRefusedUnlessAllowed) {
  const std::string path = pathIn("nocrs", "nocrs.tif");
  RasterSpec spec;
  spec.crs = "";
  writeRaster(path, spec, rampValues(spec.cols, spec.rows));
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path); }), ErrorCode::kGeoreference);
  RasterReadOptions options;
  options.allowMissingCrs = true;
  EXPECT_EQ(readElevationGrid(path, options).geometry().cols(), spec.cols);
}

TEST(GeoTiff, MultiBandRasterIsRefused) {
  const std::string path = pathIn("multiband", "rgb.tif");
  RasterSpec spec;
  spec.bands = 3;
  spec.type = GDT_Byte;
  writeRaster(path, spec, std::vector<double>(48, 100.0));
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path); }), ErrorCode::kUnsupportedFormat);
}

TEST(GeoTiff, CellBudgetIsEnforcedBeforeReading) {
  const std::string path = pathIn("budget", "big.tif");
  RasterSpec spec;
  writeRaster(path, spec, rampValues(spec.cols, spec.rows));
  RasterReadOptions options;
  options.maxCells = 47;
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path, options); }), ErrorCode::kResourceLimit);
  options.maxCells = 48;
  EXPECT_NO_THROW((void)readElevationGrid(path, options));
}

TEST(GeoTiff, OtherDriversAreRefusedByTheAllowList) {
  const std::string path = pathIn("otherdriver", "actually_an_img.tif");
  RasterSpec spec;
  spec.driver = "HFA";  // Erdas Imagine, renamed to .tif
  writeRaster(path, spec, rampValues(spec.cols, spec.rows));
  std::string message;
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path); }, &message), ErrorCode::kUnsupportedFormat);
  EXPECT_NE(message.find("HFA"), std::string::npos) << message;
}

TEST(GeoTiff, VrtRenamedToTifIsNotFollowed) {
  const auto dir = scratchDir("vrt");
  const std::string target = (dir / "target.tif").string();
  RasterSpec spec;
  writeRaster(target, spec, rampValues(spec.cols, spec.rows));
  const std::string path = (dir / "pointer.tif").string();
  std::ofstream(path)
      << "<VRTDataset rasterXSize=\"8\" rasterYSize=\"6\"><VRTRasterBand dataType=\"Float32\" "
         "band=\"1\"><SimpleSource><SourceFilename relativeToVRT=\"1\">target.tif</SourceFilename>"
         "<SourceBand>1</SourceBand></SimpleSource></VRTRasterBand></VRTDataset>\n";
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(path); }), ErrorCode::kUnsupportedFormat);
}

TEST(GeoTiff, NetworkAndArchivePathsAreNotOpened) {
  EXPECT_EQ(errorCodeOf([] { (void)readElevationGrid("/vsicurl/http://127.0.0.1:9/dem.tif"); }),
            ErrorCode::kIo);
  EXPECT_EQ(errorCodeOf([] { (void)readElevationGrid("/vsizip//tmp/x.zip/dem.tif"); }), ErrorCode::kIo);
}

TEST(GeoTiff, MissingFileDirectoryAndFifoGiveIoErrors) {
  const auto dir = scratchDir("badpaths");
  std::string message;
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid((dir / "missing.tif").string()); }, &message),
            ErrorCode::kIo);
  EXPECT_NE(message.find("no such file"), std::string::npos) << message;
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(dir.string()); }, &message), ErrorCode::kIo);
  EXPECT_NE(message.find("directory"), std::string::npos) << message;
  const std::string fifo = (dir / "fifo.tif").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(fifo); }), ErrorCode::kIo);
  EXPECT_EQ(errorCodeOf([] { (void)readElevationGrid(""); }), ErrorCode::kIo);
}

TEST(GeoTiff, EmptyAndGarbageFilesGiveIoErrors) {
  const auto dir = scratchDir("garbage");
  const std::string empty = (dir / "empty.tif").string();
  std::ofstream(empty).close();
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(empty); }), ErrorCode::kIo);
  const std::string garbage = (dir / "garbage.tif").string();
  std::ofstream(garbage) << "this is not a tiff at all, just text";
  EXPECT_EQ(errorCodeOf([&] { (void)readElevationGrid(garbage); }), ErrorCode::kIo);
}

TEST(GeoTiff, TruncatedFilesGiveErrorsNotGarbage) {
  const auto dir = scratchDir("truncated");
  const std::string whole = (dir / "whole.tif").string();
  // Big enough, and uncompressed, that a cut lands inside the pixel data.
  RasterSpec spec;
  spec.cols = 256;
  spec.rows = 256;
  writeRaster(whole, spec, rampValues(spec.cols, spec.rows));
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const double fraction : {0.1, 0.5, 0.99}) {
    SCOPED_TRACE(fraction);
    const std::string cut = (dir / "cut.tif").string();
    std::ofstream(cut, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(static_cast<double>(bytes.size()) * fraction));
    const ErrorCode code = errorCodeOf([&] { (void)readElevationGrid(cut); });
    EXPECT_TRUE(code == ErrorCode::kIo || code == ErrorCode::kUnsupportedFormat) << toString(code);
  }
}

TEST(GeoTiff, InMemoryFilesCanBeRead) {
  const std::string path = "/vsimem/stp_test_inmemory.tif";
  RasterSpec spec;
  writeRaster(path, spec, rampValues(spec.cols, spec.rows));
  EXPECT_EQ(readElevationGrid(path).stats().validCells, 48u);
  VSIUnlink(path.c_str());
}

TEST(GeoTiff, UnknownCrsDefinitionIsAGeoreferenceError) {
  EXPECT_EQ(errorCodeOf([] { (void)crsWktFromDefinition("EPSG:999999"); }), ErrorCode::kGeoreference);
  EXPECT_EQ(describeCrs("").name, "none");
}

TEST(GeoTiff, DescribeCrsTellsMetricFromGeographic) {
  const CrsDescription lv95 = describeCrs(crsWktFromDefinition("EPSG:2056"));
  EXPECT_TRUE(lv95.projected);
  EXPECT_TRUE(lv95.metric);
  EXPECT_EQ(lv95.authority, "EPSG:2056");
  const CrsDescription wgs84 = describeCrs(crsWktFromDefinition("EPSG:4326"));
  EXPECT_FALSE(wgs84.projected);
  EXPECT_FALSE(wgs84.metric);
  EXPECT_FALSE(describeCrs(crsWktFromDefinition("EPSG:2227")).metric);  // US survey feet
}

/// Band 1 of `path` as raw bytes of `type`, with the file's compression and predictor.
struct RasterBytes {
  std::vector<unsigned char> bytes;
  std::string compression;
  std::string predictor;
  bool nanNodata = false;
  std::string authority;
};

RasterBytes readBytes(const std::string& path, GDALDataType type) {
  RasterBytes out;
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  if (ds == nullptr) {
    ADD_FAILURE() << "cannot open " << path;
    return out;
  }
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  EXPECT_EQ(GDALGetRasterDataType(band), type) << path;
  const int cols = GDALGetRasterXSize(ds);
  const int rows = GDALGetRasterYSize(ds);
  out.bytes.resize(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows) *
                   static_cast<std::size_t>(GDALGetDataTypeSizeBytes(type)));
  EXPECT_EQ(GDALRasterIO(band, GF_Read, 0, 0, cols, rows, out.bytes.data(), cols, rows, type, 0, 0), CE_None);
  const char* compression = GDALGetMetadataItem(ds, "COMPRESSION", "IMAGE_STRUCTURE");
  const char* predictor = GDALGetMetadataItem(ds, "PREDICTOR", "IMAGE_STRUCTURE");
  out.compression = compression != nullptr ? compression : "none";
  out.predictor = predictor != nullptr ? predictor : "none";
  int hasNodata = 0;
  out.nanNodata = std::isnan(GDALGetRasterNoDataValue(band, &hasNodata)) && hasNodata != 0;
  const OGRSpatialReferenceH srs = GDALGetSpatialRef(ds);
  if (srs != nullptr && OSRGetAuthorityCode(srs, nullptr) != nullptr) {
    out.authority = std::string(OSRGetAuthorityName(srs, nullptr)) + ":" + OSRGetAuthorityCode(srs, nullptr);
  }
  GDALClose(ds);
  return out;
}

TEST(GeoTiff, SafetyLayersReadBackBitForBitWithEveryCodecAndThreadCount) {
  // Not a multiple of the 256-cell tile in either direction, with unknown cells (NaN layers).
  const GridGeometry g(2600000.0, 1200000.0, 10.0, 301, 263, crsWktFromDefinition("EPSG:2056"));
  FloatGrid heights = makeTerrain(g, AlpineTerrain{11, 1500.0, 600.0}).heights();
  for (std::ptrdiff_t r = 120; r < 140; ++r) {
    for (std::ptrdiff_t c = 40; c < 75; ++c) heights(c, r) = std::numeric_limits<float>::quiet_NaN();
  }
  const SafetyMap map(ElevationGrid(std::move(heights)), SurfaceParameters{});
  ASSERT_GT(map.validLoiterCount(), 0u);
  const FloatGrid* floats[] = {&map.minSurfaceLayer(), &map.maxSurfaceLayer(), &map.loiterFloorLayer(),
                               &map.loiterCeilingLayer(), &map.loiterAltitudeLayer()};

  struct Case {
    SafetyLayerWriteOptions options;
    const char* compression;
    const char* floatPredictor;
  };
  std::vector<Case> cases;
  cases.push_back({SafetyLayerWriteOptions{}, "ZSTD", "2"});
  SafetyLayerWriteOptions threaded;
  threaded.threads = 4;
  cases.push_back({threaded, "ZSTD", "2"});
  SafetyLayerWriteOptions portable;
  portable.file = GeoTiffWriteOptions{};
  cases.push_back({portable, "DEFLATE", "3"});
  SafetyLayerWriteOptions zstdFloat;
  zstdFloat.file = {GeoTiffCompression::kZstd, 9, FloatPredictor::kFloatingPoint};
  zstdFloat.threads = 2;
  cases.push_back({zstdFloat, "ZSTD", "3"});
  SafetyLayerWriteOptions deflateFast;
  deflateFast.file = {GeoTiffCompression::kDeflate, 1, FloatPredictor::kHorizontal};
  cases.push_back({deflateFast, "DEFLATE", "2"});

  const auto dir = scratchDir("safety_layers");
  for (std::size_t k = 0; k < cases.size(); ++k) {
    SCOPED_TRACE(k);
    const std::string folder = (dir / ("case" + std::to_string(k)) / "layers").string();
    const std::vector<std::string> paths = writeSafetyLayers(map, folder, cases[k].options);
    ASSERT_EQ(paths.size(), kSafetyLayerFiles.size());
    for (std::size_t i = 0; i < paths.size(); ++i) {
      EXPECT_EQ(paths[i], (std::filesystem::path(folder) / kSafetyLayerFiles[i]).string());
      const bool isMask = i == std::size(floats);
      const RasterBytes back = readBytes(paths[i], isMask ? GDT_Byte : GDT_Float32);
      EXPECT_EQ(back.compression, cases[k].compression) << paths[i];
      EXPECT_EQ(back.predictor, isMask ? "2" : cases[k].floatPredictor) << paths[i];
      EXPECT_EQ(back.authority, "EPSG:2056") << paths[i];
      EXPECT_EQ(back.nanNodata, !isMask) << paths[i];
      const void* expected = isMask ? static_cast<const void*>(map.validLoiterMask().data())
                                    : static_cast<const void*>(floats[i]->data());
      ASSERT_EQ(back.bytes.size(), isMask ? map.validLoiterMask().size() : floats[i]->size() * sizeof(float));
      EXPECT_EQ(std::memcmp(back.bytes.data(), expected, back.bytes.size()), 0) << paths[i] << " differs";
    }
  }
  // The loaded geometry is the map's.
  const ElevationGrid floor = readElevationGrid((dir / "case0" / "layers" / "loiter_floor.tif").string());
  EXPECT_EQ(floor.geometry(), map.geometry());
}

TEST(GeoTiff, BadWriteOptionsAndUnwritableFoldersAreRefused) {
  const FloatGrid layer(GridGeometry(0.0, 10.0, 1.0, 2, 2), 1.0f);
  const auto dir = scratchDir("badwrite");
  const std::string path = (dir / "x.tif").string();
  EXPECT_EQ(errorCodeOf([&] {
              writeGeoTiff(layer, path, {GeoTiffCompression::kDeflate, 0});
            }),
            ErrorCode::kInvalidArgument);
  EXPECT_EQ(errorCodeOf([&] {
              writeGeoTiff(layer, path, {GeoTiffCompression::kDeflate, 13});
            }),
            ErrorCode::kInvalidArgument);
  EXPECT_EQ(errorCodeOf([&] {
              writeGeoTiff(layer, path, {GeoTiffCompression::kZstd, 23});
            }),
            ErrorCode::kInvalidArgument);
  EXPECT_NO_THROW(writeGeoTiff(layer, path, {GeoTiffCompression::kDeflate, 12}));

  const SafetyMap map(makeTerrain(GridGeometry(0.0, 400.0, 10.0, 40, 40), FlatTerrain{1000.0}),
                      SurfaceParameters{});
  SafetyLayerWriteOptions options;
  options.threads = 0;
  EXPECT_EQ(errorCodeOf([&] { (void)writeSafetyLayers(map, (dir / "layers").string(), options); }),
            ErrorCode::kInvalidArgument);
  // A folder below a regular file cannot be created.
  std::string message;
  EXPECT_EQ(errorCodeOf([&] { (void)writeSafetyLayers(map, (dir / "x.tif" / "layers").string()); }, &message),
            ErrorCode::kIo);
  EXPECT_NE(message.find("x.tif"), std::string::npos) << message;
}

TEST(GeoTiff, WritingIntoAMissingFolderIsAnIoError) {
  const FloatGrid layer(GridGeometry(0.0, 10.0, 1.0, 2, 2), 1.0f);
  EXPECT_EQ(errorCodeOf([&] { writeGeoTiff(layer, "/nonexistent-folder/x.tif"); }), ErrorCode::kIo);
}

}  // namespace
}  // namespace stp
