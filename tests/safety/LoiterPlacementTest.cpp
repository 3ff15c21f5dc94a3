#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/safety/LoiterPlacement.hpp"

namespace stp {
namespace {

// 3 x 3 km at 10 m cells. Flat ground at 1000 m west of a 300 m cliff at x = 2000 m, with a
// nodata hole at (1000, 1000). The cliff is higher than the band is wide (70 m): at its foot the
// loiter floor H- is set by the top and the ceiling H+ by the foot, so no circle fits there.
std::shared_ptr<const SafetyMap> cliffMap() {
  static const auto map = [] {
    const GridGeometry g(0.0, 3000.0, 10.0, 300, 300);
    FloatGrid heights = makeTerrain(g, VerticalStep{1000.0, 1300.0, 500.0}).heights();
    const auto hole = g.cellAt(1000.0, 1000.0);
    heights(hole->col, hole->row) = std::numeric_limits<float>::quiet_NaN();
    return std::make_shared<const SafetyMap>(ElevationGrid(std::move(heights)), SurfaceParameters{});
  }();
  return map;
}

LoiterRefusal refusalAt(const SafetyMap& map, double x, double y) {
  try {
    (void)placeLoiter(map, x, y, LoiterDirection::kClockwise);
  } catch (const LoiterPlacementError& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUnsafeLoiter);
    const auto nearest = nearestValidLoiter(map, x, y, LoiterDirection::kClockwise);
    EXPECT_EQ(e.nearestValid().has_value(), nearest.has_value());
    if (nearest) {
      EXPECT_EQ(e.nearestValid()->centreX, nearest->centreX);
      EXPECT_EQ(e.nearestValid()->centreY, nearest->centreY);
      EXPECT_EQ(e.nearestValid()->direction, LoiterDirection::kClockwise);
    }
    return e.reason();
  }
  ADD_FAILURE() << "(" << x << ", " << y << ") was accepted";
  return LoiterRefusal::kOffMap;
}

TEST(LoiterPlacement, PlacesTheLoiterOnTheCellCentreAtTheMidpointOfTheBand) {
  const SafetyMap& map = *cliffMap();
  const Loiter l = placeLoiter(map, 603.0, 2396.0, LoiterDirection::kCounterClockwise);
  const auto cell = map.geometry().cellAt(603.0, 2396.0);
  EXPECT_EQ(l.centreX, map.geometry().cellCentreX(cell->col));
  EXPECT_EQ(l.centreY, map.geometry().cellCentreY(cell->row));
  EXPECT_EQ(l.radius, map.parameters().loiterRadius);
  EXPECT_EQ(l.direction, LoiterDirection::kCounterClockwise);
  const double floor = map.loiterFloorLayer()(cell->col, cell->row);
  const double ceiling = map.loiterCeilingLayer()(cell->col, cell->row);
  EXPECT_EQ(l.altitude, static_cast<float>(0.5 * (floor + ceiling)));
  EXPECT_GT(l.altitude, floor);
  EXPECT_LT(l.altitude, ceiling);
  EXPECT_NEAR(floor, 1050.0, 1e-3);  // flat ground 1000 m + the 50 m minimum clearance
}

TEST(LoiterPlacement, RefusesEachUnsafeCentreWithItsReasonAndTheNearestValidLoiter) {
  const SafetyMap& map = *cliffMap();
  EXPECT_EQ(refusalAt(map, -50.0, 1500.0), LoiterRefusal::kOffMap);
  EXPECT_EQ(refusalAt(map, 1000.0, 1000.0), LoiterRefusal::kUnknownTerrain);  // the hole
  EXPECT_EQ(refusalAt(map, 15.0, 1500.0), LoiterRefusal::kUnknownTerrain);    // the map edge
  EXPECT_EQ(refusalAt(map, 1900.0, 1500.0), LoiterRefusal::kBandTooNarrow);   // the cliff's foot
  EXPECT_THROW((void)placeLoiter(map, std::nan(""), 0.0, LoiterDirection::kClockwise), InvalidArgumentError);
}

TEST(LoiterPlacement, NearestValidLoiterIsTheNearestValidCell) {
  const SafetyMap& map = *cliffMap();
  const auto l = nearestValidLoiter(map, 1900.0, 1500.0, LoiterDirection::kClockwise);
  ASSERT_TRUE(l);
  const auto cell = map.nearestValidLoiterCell(1900.0, 1500.0);
  ASSERT_TRUE(cell);
  EXPECT_EQ(l->centreX, map.geometry().cellCentreX(cell->col));
  EXPECT_EQ(l->centreY, map.geometry().cellCentreY(cell->row));
  EXPECT_TRUE(map.isValidLoiterCentre(l->centreX, l->centreY));
  EXPECT_THROW((void)loiterAboutCell(map, CellIndex{-1, 0}, LoiterDirection::kClockwise),
               InvalidArgumentError);
  const auto cliff = map.geometry().cellAt(1900.0, 1500.0);
  EXPECT_THROW((void)loiterAboutCell(map, *cliff, LoiterDirection::kClockwise), InvalidArgumentError);
}

TEST(LoiterPlacement, LoiterProblemAcceptsAPlacedLoiterAndNamesWhatIsWrongWithAnyOther) {
  const TerrainBand band(cliffMap());
  const Loiter good = placeLoiter(band.map(), 600.0, 2400.0, LoiterDirection::kClockwise);
  EXPECT_FALSE(loiterProblem(band, good));

  auto problemWith = [&](auto change) {
    Loiter l = good;
    change(l);
    const auto problem = loiterProblem(band, l);
    return problem ? *problem : std::string("accepted");
  };
  EXPECT_NE(problemWith([](Loiter& l) { l.altitude = std::nan(""); }).find("not finite"), std::string::npos);
  EXPECT_NE(problemWith([](Loiter& l) { l.radius *= 1.01; }).find("radius"), std::string::npos);
  EXPECT_NE(problemWith([](Loiter& l) { l.centreX = -100.0; }).find("off the map"), std::string::npos);
  EXPECT_NE(problemWith([](Loiter& l) { l.centreX += 1.0; }).find("not a cell centre"), std::string::npos);
  EXPECT_NE(problemWith([](Loiter& l) { l.centreX = 1905.0; }).find("not a valid loiter centre"),
            std::string::npos);
  EXPECT_NE(problemWith([](Loiter& l) { l.altitude = 1121.0; }).find("outside the safe range"),
            std::string::npos);
}

}  // namespace
}  // namespace stp
