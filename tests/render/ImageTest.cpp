#include <gdal.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "render/MapView.hpp"
#include "render/PngWriter.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "support/TestData.hpp"

namespace stp::render {
namespace {

bool isColour(Rgb p, Rgb c) { return p.r == c.r && p.g == c.g && p.b == c.b; }

TEST(Image, LineCoversItsPixelsAndNothingFarFromIt) {
  Image image(50, 50);
  image.line(5.0, 25.5, 45.0, 25.5, {255, 0, 0}, 3.0);
  EXPECT_TRUE(isColour(image.at(25, 25), {255, 0, 0}));
  EXPECT_TRUE(isColour(image.at(25, 10), {255, 255, 255}));
  EXPECT_TRUE(isColour(image.at(1, 25), {255, 255, 255}));
}

TEST(Image, CirclePassesThroughItsRadiusOnly) {
  Image image(100, 100);
  image.circle(50.0, 50.0, 30.0, {0, 0, 255}, 2.0);
  EXPECT_EQ(image.at(80, 50).b, 255);
  EXPECT_LT(image.at(80, 50).r, 40);                         // anti-aliased: nearly fully covered
  EXPECT_TRUE(isColour(image.at(50, 50), {255, 255, 255}));  // the inside stays untouched
}

TEST(Image, RampRunsFromDarkToBright) {
  const Rgb low = rampColour(0.0);
  const Rgb high = rampColour(1.0);
  EXPECT_LT(low.r + low.g + low.b, high.r + high.g + high.b);
  EXPECT_TRUE(isColour(rampColour(std::nan("")), low));
  EXPECT_TRUE(isColour(rampColour(7.0), high));
}

TEST(MapView, PixelAndWorldCoordinatesRoundTrip) {
  const GridGeometry g(2600000.0, 1200000.0, 10.0, 300, 200);
  const MapView view(g, 150);
  EXPECT_EQ(view.image().width(), 150);
  EXPECT_EQ(view.image().height(), 100);
  EXPECT_DOUBLE_EQ(view.metresPerPixel(), 20.0);
  EXPECT_NEAR(view.pixelX(view.worldX(17)), 17.5, 1e-9);
  EXPECT_NEAR(view.pixelY(view.worldY(42)), 42.5, 1e-9);
}

TEST(MapView, FlatTerrainShadesUniformlyAndNodataStandsOut) {
  const GridGeometry g(0.0, 1000.0, 10.0, 40, 40);
  FloatGrid heights = makeTerrain(g, FlatTerrain{500.0}).heights();
  heights(20, 20) = std::numeric_limits<float>::quiet_NaN();
  MapView view(g, 40);
  view.drawHillshade(heights);
  EXPECT_TRUE(isColour(view.image().at(20, 20), {200, 0, 200}));
  const Rgb flat = view.image().at(5, 5);
  EXPECT_TRUE(isColour(view.image().at(35, 30), flat));
  EXPECT_EQ(flat.r, flat.g);
}

TEST(MapView, SlopeFacingTheLightIsBrighterThanOneFacingAway) {
  const GridGeometry g(0.0, 1000.0, 10.0, 40, 40);
  MapView towards(g, 40);
  towards.drawHillshade(makeTerrain(g, InclinedPlane{500.0, 0.5, -kPi / 4.0}).heights());  // rises to SE
  MapView away(g, 40);
  away.drawHillshade(makeTerrain(g, InclinedPlane{500.0, 0.5, 3.0 * kPi / 4.0}).heights());  // rises to NW
  EXPECT_GT(towards.image().at(20, 20).r, away.image().at(20, 20).r);
}

TEST(PngWriter, WritesAPngThatGdalReadsBack) {
  Image image(31, 17, {10, 20, 30});
  image.set(3, 4, {250, 128, 1});
  const std::string path = (test::scratchDir("png") / "picture.png").string();
  io::writePng(image, path);
  GDALAllRegister();
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  ASSERT_NE(ds, nullptr);
  EXPECT_STREQ(GDALGetDriverShortName(GDALGetDatasetDriver(ds)), "PNG");
  EXPECT_EQ(GDALGetRasterXSize(ds), 31);
  EXPECT_EQ(GDALGetRasterYSize(ds), 17);
  EXPECT_EQ(GDALGetRasterCount(ds), 3);
  std::uint8_t rgb[3];
  for (int band = 1; band <= 3; ++band) {
    ASSERT_EQ(
        GDALRasterIO(GDALGetRasterBand(ds, band), GF_Read, 3, 4, 1, 1, &rgb[band - 1], 1, 1, GDT_Byte, 0, 0),
        CE_None);
  }
  GDALClose(ds);
  EXPECT_EQ(rgb[0], 250);
  EXPECT_EQ(rgb[1], 128);
  EXPECT_EQ(rgb[2], 1);
}

TEST(PngWriter, UnwritablePathIsAnIoError) {
  EXPECT_THROW(io::writePng(Image(4, 4), "/nonexistent-folder/x.png"), IoError);
}

}  // namespace
}  // namespace stp::render
