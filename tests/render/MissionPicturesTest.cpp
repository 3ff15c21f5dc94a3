#include "render/MissionPictures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "render/BitmapFont.hpp"
#include "render/MapView.hpp"
#include "stp/dubins/DubinsPath.hpp"
#include "stp/grid/SyntheticTerrain.hpp"

namespace stp::render {
namespace {

bool isColour(Rgb p, Rgb c) { return p.r == c.r && p.g == c.g && p.b == c.b; }

constexpr Rgb kValidGreenForTest{40, 170, 60};  // the legend's swatch of the valid-loiter tint

// 4 x 4 km of flat ground at 500 m: every loiter is valid, the band is 550-620 m.
struct FlatWorld {
  GridGeometry geometry{0.0, 4000.0, 10.0, 400, 400};
  ElevationGrid dem = makeTerrain(geometry, FlatTerrain{500.0});
  SafetyMap map{dem, SurfaceParameters{}};  // 50-120 m, R 66.67 m
  FlightPath path;
  FlatWorld() {
    // West to east along y = 2000 at 85 m above the ground: the middle of the band.
    const DubinsPath::SegmentSpec straight{DubinsSegmentKind::kStraight, 3000.0, 0.0, 0.0};
    path.append(DubinsPath({500.0, 2000.0, 585.0, 0.0}, &straight, 1));
  }
};

TEST(NiceTickStep, IsOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(niceTickStep(5000.0, 4), 2000.0);
  EXPECT_DOUBLE_EQ(niceTickStep(1.0, 5), 0.2);
  EXPECT_DOUBLE_EQ(niceTickStep(7.3, 8), 1.0);
  EXPECT_DOUBLE_EQ(niceTickStep(460.0, 6), 100.0);
  EXPECT_DOUBLE_EQ(niceTickStep(0.0, 6), 1.0);
}

TEST(MissionMap, ColoursThePathByItsHeightAboveTerrainAndTintsValidLoiters) {
  const FlatWorld world;
  MapContent content;
  content.dem = &world.dem;
  content.map = &world.map;
  content.path = &world.path;
  const Image image = renderMissionMap(content, 400);
  ASSERT_EQ(image.width(), 400);
  // On the path (x = 2000 m -> px 200, y = 2000 m -> py 200): 85 m is half-way through the band.
  EXPECT_TRUE(isColour(image.at(200, 199), rampColour(0.5))) << int(image.at(200, 199).r);
  // Away from the path and legends: flat hillshade tinted green.
  const Rgb ground = image.at(300, 300);
  EXPECT_GT(ground.g, ground.r);
  EXPECT_GT(ground.g, ground.b);
  // Without the map, no tint: grey.
  MapContent bare;
  bare.dem = &world.dem;
  const Rgb grey = renderMissionMap(bare, 400).at(300, 300);
  EXPECT_EQ(grey.r, grey.g);
  EXPECT_EQ(grey.g, grey.b);
}

TEST(MissionMap, DrawsTheLoiterCirclesOnTheirRadius) {
  const FlatWorld world;
  MapContent content;
  content.dem = &world.dem;
  Loiter goal;
  goal.centreX = 3000.0;
  goal.centreY = 1000.0;
  goal.radius = 100.0;
  content.goal = goal;
  const Image image = renderMissionMap(content, 400);
  // 100 m = 10 px east of the centre (px 300, py 300): the goal's red outline.
  const Rgb onCircle = image.at(309, 299);
  EXPECT_GT(onCircle.r, 150);
  EXPECT_LT(onCircle.g, 100);
  const Rgb inside = image.at(300, 299);
  EXPECT_EQ(inside.r, inside.g);  // untouched hillshade
}

TEST(MapScale, SmallGridsAreEnlargedByWholePixelsPerCellWithinTheCap) {
  // fluela's size: 4 px per cell makes the shorter side 676 px (3 would give 507 < 600).
  EXPECT_DOUBLE_EQ(metresPerPixelFor(GridGeometry(0.0, 0.0, 10.0, 222, 169), 1400, 600), 2.5);
  // Already 600 on the shorter side: one pixel per cell.
  EXPECT_DOUBLE_EQ(metresPerPixelFor(GridGeometry(0.0, 0.0, 10.0, 641, 917), 1400, 600), 10.0);
  // The longer side caps the factor: 559 x 495 wants 2 and may have 2; 1000 x 100 may have none.
  EXPECT_DOUBLE_EQ(metresPerPixelFor(GridGeometry(0.0, 0.0, 10.0, 559, 495), 1400, 600), 5.0);
  EXPECT_DOUBLE_EQ(metresPerPixelFor(GridGeometry(0.0, 0.0, 10.0, 1000, 100), 1400, 600), 10.0);
  EXPECT_DOUBLE_EQ(metresPerPixelFor(GridGeometry(0.0, 0.0, 2.0, 100, 100), 1400, 600), 2.0 / 6.0);
  // Larger than the cap: shrunk to the cap on the longer side, as before.
  EXPECT_DOUBLE_EQ(metresPerPixelFor(GridGeometry(0.0, 0.0, 10.0, 2800, 2000), 1400, 600), 20.0);
  const MapView view(GridGeometry(0.0, 1690.0, 10.0, 222, 169));
  EXPECT_EQ(view.image().width(), 888);
  EXPECT_EQ(view.image().height(), 676);
}

TEST(PlaceLegend, TakesTheCornerThatHidesTheLeast) {
  const int w = 100;
  const int h = 80;
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(w * h), 0);
  const auto mark = [&](int x, int y) { keep[static_cast<std::size_t>(y * w + x)] = 1; };
  const auto corner = [&] {
    const PixelBox b = placeLegend(w, h, 30, 20, keep);
    EXPECT_EQ(b.x1 - b.x0, 30);
    EXPECT_EQ(b.y1 - b.y0, 20);
    return std::string(b.y0 < h / 2 ? "top" : "bottom") + (b.x0 < w / 2 ? "-left" : "-right");
  };
  EXPECT_EQ(corner(), "top-left");  // nothing to hide: the first corner
  EXPECT_EQ(placeLegend(w, h, 30, 20, keep).x0, 4);
  mark(10, 10);
  EXPECT_EQ(corner(), "top-right");
  mark(80, 10);
  mark(81, 10);
  EXPECT_EQ(corner(), "bottom-right");
  mark(80, 70);
  EXPECT_EQ(corner(), "bottom-left");
  mark(10, 70);
  mark(11, 70);
  mark(12, 70);
  EXPECT_EQ(corner(), "top-left");  // the fewest marks (1), not the first free corner
  const PixelBox bottomRight = [&] {
    std::vector<std::uint8_t> none(keep.size(), 0);
    for (int x = 0; x < 70; ++x) none[static_cast<std::size_t>(10 * w + x)] = 1;  // across both left boxes
    for (int x = 0; x < w; ++x) none[static_cast<std::size_t>(12 * w + x)] = 1;   // and the right top one
    return placeLegend(w, h, 30, 20, none);
  }();
  EXPECT_EQ(bottomRight.x1, w - 4);
  EXPECT_EQ(bottomRight.y1, h - 4);
}

/// Whether any pixel of `box` is exactly `colour`.
bool boxHasColour(const Image& image, const PixelBox& box, Rgb colour) {
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x)
      if (isColour(image.at(x, y), colour)) return true;
  return false;
}

bool overlaps(const PixelBox& a, const PixelBox& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

TEST(MissionMap, LegendLeavesAPathAndAGoalInTheTopLeftCornerVisible) {
  FlatWorld world;
  // At 2 px per cell (800 x 800 px): the path runs along y = 3800 m (py 40) from x = 200 m to
  // 1800 m (px 40 to 360), where the top-left legend would be; the goal circles in the same corner.
  world.path = FlightPath();
  const DubinsPath::SegmentSpec straight{DubinsSegmentKind::kStraight, 1600.0, 0.0, 0.0};
  world.path.append(DubinsPath({200.0, 3800.0, 585.0, 0.0}, &straight, 1));
  MapContent content;
  content.dem = &world.dem;
  content.map = &world.map;
  content.path = &world.path;
  Loiter goal;
  goal.centreX = 400.0;
  goal.centreY = 3500.0;
  goal.radius = 100.0;
  content.goal = goal;
  MapLayout layout;
  const Image image = renderMissionMap(content, 1400, 600, &layout);
  ASSERT_EQ(image.width(), 800);
  EXPECT_EQ(layout.pixelsPerCell, 2);
  ASSERT_GT(layout.legend.area(), 0);
  EXPECT_GT(layout.legend.x0, 400);  // the top-right corner: the path ends at px 360
  EXPECT_LT(layout.legend.y0, 100);
  EXPECT_TRUE(boxHasColour(image, layout.legend, kValidGreenForTest));  // the legend's swatch is there
  EXPECT_FALSE(overlaps(layout.legend, layout.scaleBar));
  // The path (85 m above the ground: the middle of the band) and the goal circle (100 m = 20 px
  // east of its centre at px 80, py 100) are drawn where the old legend sat.
  EXPECT_TRUE(isColour(image.at(200, 39), rampColour(0.5)));
  EXPECT_GT(image.at(119, 99).r, 150);
  EXPECT_LT(image.at(119, 99).g, 100);
}

TEST(MissionMap, SmallMapIsEnlargedAndItsLegendCoversLittleOfIt) {
  // fluela's size, 222 x 169 cells of 10 m, with a path corner to corner and both circles.
  const GridGeometry g(0.0, 1690.0, 10.0, 222, 169);
  const ElevationGrid dem = makeTerrain(g, FlatTerrain{500.0});
  const SafetyMap map(dem, SurfaceParameters{});
  FlightPath path;
  const DubinsPath::SegmentSpec straight{DubinsSegmentKind::kStraight, 1600.0, 0.0, 0.0};
  path.append(DubinsPath({300.0, 300.0, 585.0, 0.6}, &straight, 1));
  MapContent content;
  content.dem = &dem;
  content.map = &map;
  content.path = &path;
  Loiter start;
  start.centreX = 300.0;
  start.centreY = 300.0;
  start.radius = 66.67;
  content.start = start;
  Loiter goal = start;
  goal.centreX = 300.0 + 1600.0 * std::cos(0.6);
  goal.centreY = 300.0 + 1600.0 * std::sin(0.6);
  content.goal = goal;
  MapLayout layout;
  const Image image = renderMissionMap(content, 1400, 600, &layout);
  EXPECT_EQ(image.width(), 888);
  EXPECT_EQ(image.height(), 676);
  EXPECT_EQ(layout.pixelsPerCell, 4);
  const double share = static_cast<double>(layout.legend.area()) / (image.width() * image.height());
  EXPECT_GT(share, 0.0);
  EXPECT_LT(share, 0.10) << "the legend covers " << 100.0 * share << " % of the map";
  EXPECT_FALSE(overlaps(layout.legend, layout.scaleBar));
  // The path runs from the bottom-left to the top-right: the legend takes the top-left corner.
  EXPECT_LT(layout.legend.x0, image.width() / 2);
  EXPECT_LT(layout.legend.y0, image.height() / 2);
}

TEST(AltitudeProfile, DrawsThePathBetweenTheSurfaces) {
  const FlatWorld world;
  const Image image = renderAltitudeProfile(world.dem, world.map, world.path, 600, 300);
  ASSERT_EQ(image.width(), 600);
  // The middle columns, top to bottom: D+ (620 m, crimson), the path (585 m, blue), D- (550 m,
  // orange, dashed: look at several columns), then the terrain fill (500 m, brown).
  int upperRow = -1, pathRow = -1, lowerRow = -1, terrainRow = -1;
  for (int column = 290; column < 310; ++column) {
    for (int y = 0; y < image.height(); ++y) {
      const Rgb p = image.at(column, y);
      if (p.b > 200 && p.r < 60 && p.g < 100) pathRow = y;
      if (p.r > 180 && p.g < 40 && p.b > 30 && p.b < 100) upperRow = y;
      if (p.r > 220 && p.g > 120 && p.g < 160 && p.b < 40) lowerRow = y;
      if (terrainRow < 0 && p.r > p.b + 40 && p.g > p.b + 15 && p.r < 220) terrainRow = y;
    }
  }
  ASSERT_GE(upperRow, 0);
  ASSERT_GE(pathRow, 0);
  ASSERT_GE(lowerRow, 0);
  ASSERT_GE(terrainRow, 0);
  EXPECT_LT(upperRow, pathRow);
  EXPECT_LT(pathRow, lowerRow);
  EXPECT_LT(lowerRow, terrainRow);
  // Equal gaps of 35 m above and below the path.
  EXPECT_NEAR(pathRow - upperRow, lowerRow - pathRow, 3);
}

/// A flown track along the FlatWorld path: 60 s at 50 m/s, `offset` metres north of it and
/// `above` metres above it.
std::vector<FlownSample> flownAlongFlatPath(double offset, double above) {
  std::vector<FlownSample> flight;
  for (int i = 0; i <= 600; ++i) {
    const double t = 0.1 * i;
    flight.push_back({t, 500.0 + 50.0 * t, 2000.0 + offset, 585.0 + above, 585.0});
  }
  return flight;
}

TEST(MissionMap, DrawsTheFlownTrackWhereItWasFlownAndNamesItInTheLegend) {
  const FlatWorld world;
  const std::vector<FlownSample> flight = flownAlongFlatPath(300.0, 0.0);
  MapContent content{&world.dem, &world.map, &world.path, std::nullopt, std::nullopt, &flight};
  MapLayout layout;
  const Image image = renderMissionMap(content, 400, 400, &layout);
  const MapView view(world.dem.geometry(), 400, 400);
  // Lines are antialiased: a pixel of the track is mostly its magenta.
  const auto flown = [](Rgb p) { return p.r > 150 && p.g < 90 && p.b > 130; };
  // Along the track (300 m north of the path) the flown colour is there; 150 m north it is not.
  int onTrack = 0;
  int between = 0;
  for (double x = 1000.0; x <= 3000.0; x += 100.0) {
    const int px = static_cast<int>(view.pixelX(x));
    for (int dy = -1; dy <= 1; ++dy) {
      onTrack += flown(image.at(px, static_cast<int>(view.pixelY(2300.0)) + dy));
      between += flown(image.at(px, static_cast<int>(view.pixelY(2150.0)) + dy));
    }
  }
  EXPECT_GE(onTrack, 21);
  EXPECT_EQ(between, 0);
  // The legend has a swatch of the track's colour.
  int swatch = 0;
  for (int y = layout.legend.y0; y < layout.legend.y1; ++y)
    for (int x = layout.legend.x0; x < layout.legend.x1; ++x)
      swatch += isColour(image.at(x, y), {230, 0, 200});
  EXPECT_GT(swatch, 100);
  // Without the track there is no flown colour at all.
  content.flown = nullptr;
  const Image plain = renderMissionMap(content, 400, 400);
  int anywhere = 0;
  for (int y = 0; y < plain.height(); ++y)
    for (int x = 0; x < plain.width(); ++x) anywhere += flown(plain.at(x, y));
  EXPECT_EQ(anywhere, 0);
}

TEST(FlightProfile, DrawsTheFlownAltitudeAboveThePlannedOneInsideTheBand) {
  const FlatWorld world;
  // Flown 20 m above the plan: D+ (620 m), flown (605 m), planned (585 m), D- (550 m), terrain.
  const Image image = renderFlightProfile(world.dem, world.map, flownAlongFlatPath(0.0, 20.0), 600, 300);
  ASSERT_EQ(image.width(), 600);
  int upperRow = -1, flownRow = -1, plannedRow = -1, lowerRow = -1;
  for (int column = 290; column < 310; ++column) {
    for (int y = 0; y < image.height(); ++y) {
      const Rgb p = image.at(column, y);
      if (p.r > 200 && p.g < 40 && p.b > 170) flownRow = y;
      if (p.b > 200 && p.r < 60 && p.g < 100) plannedRow = y;
      if (p.r > 180 && p.g < 40 && p.b > 30 && p.b < 100) upperRow = y;
      if (p.r > 220 && p.g > 120 && p.g < 160 && p.b < 40) lowerRow = y;
    }
  }
  ASSERT_GE(upperRow, 0);
  ASSERT_GE(flownRow, 0);
  ASSERT_GE(plannedRow, 0);
  ASSERT_GE(lowerRow, 0);
  EXPECT_LT(upperRow, flownRow);
  EXPECT_LT(flownRow, plannedRow);
  EXPECT_LT(plannedRow, lowerRow);
  // 15 m from D+ down to the flown track, 35 m from the plan down to D-.
  EXPECT_NEAR(static_cast<double>(plannedRow - lowerRow) / (upperRow - flownRow), -35.0 / -15.0, 0.35);
}

TEST(BitmapFont, DrawsKnownGlyphsAndSkipsUnknownOnes) {
  Image image(40, 10);
  BitmapFont::draw(image, 0, 0, "1", {0, 0, 0});
  EXPECT_TRUE(isColour(image.at(2, 0), {0, 0, 0}));  // the top of the "1"
  EXPECT_TRUE(isColour(image.at(0, 0), {255, 255, 255}));
  Image blank(40, 10);
  BitmapFont::draw(blank, 0, 0, "~~", {0, 0, 0});
  for (int x = 0; x < 40; ++x)
    for (int y = 0; y < 10; ++y) EXPECT_TRUE(isColour(blank.at(x, y), {255, 255, 255}));
  EXPECT_EQ(BitmapFont::textWidth("ab", 2), 22);
}

}  // namespace
}  // namespace stp::render
