#include "stp/sim/FlightBandAudit.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "stp/Error.hpp"
#include "stp/grid/SyntheticTerrain.hpp"

namespace stp {
namespace {

// 4 x 4 km of flat ground at 500 m with the default clearances against the samples: D- = 550 m,
// D+ = 620 m exactly, away from the map edge.
SurfaceParameters sampledTerrain() {
  SurfaceParameters p;
  p.terrain = TerrainModel::kSamples;
  return p;
}

struct FlatBand {
  GridGeometry geometry{0.0, 4000.0, 10.0, 400, 400};
  ElevationGrid dem = makeTerrain(geometry, FlatTerrain{500.0});
  SafetyMap map{dem, sampledTerrain()};
};

FlightSample sampleAt(double time, double x, double y, double z, bool onGoalLoiter = false) {
  FlightSample s;
  s.time = time;
  s.position = {x, y, z};
  s.onGoalLoiter = onGoalLoiter;
  return s;
}

TEST(FlightBandAudit, MarginsAreTheHeightsAboveDMinusAndBelowDPlus) {
  const FlatBand world;
  const std::vector<FlightSample> flight = {sampleAt(0.0, 2000.0, 2000.0, 570.0),
                                            sampleAt(1.0, 2010.0, 2000.0, 600.0),
                                            sampleAt(2.0, 2020.0, 2000.0, 590.0, true)};
  const FlightBandReport report = auditFlightInBand(world.map, flight);
  EXPECT_TRUE(report.stayedInBand());
  EXPECT_EQ(report.samples, 3u);
  EXPECT_NEAR(report.minLowerMarginOnPath, 20.0, 1e-9);
  EXPECT_NEAR(report.minUpperMarginOnPath, 20.0, 1e-9);
  EXPECT_NEAR(report.minLowerMarginOnLoiter, 40.0, 1e-9);
  EXPECT_NEAR(report.minUpperMarginOnLoiter, 30.0, 1e-9);
  EXPECT_NEAR(report.minLowerMargin(), 20.0, 1e-9);
  EXPECT_DOUBLE_EQ(report.worstExcursion, 0.0);
  EXPECT_FALSE(report.firstExit.has_value());
}

TEST(FlightBandAudit, FindsTheFirstExitAndTheDeepestExcursion) {
  const FlatBand world;
  const std::vector<FlightSample> flight = {sampleAt(0.0, 2000.0, 2000.0, 570.0),
                                            sampleAt(1.0, 2010.0, 2000.0, 545.0),         // 5 m below D-
                                            sampleAt(2.0, 2020.0, 2000.0, 632.0, true),   // 12 m above D+
                                            sampleAt(3.0, 2030.0, 2000.0, 550.0, true)};  // on D-: outside
  const FlightBandReport report = auditFlightInBand(world.map, flight);
  EXPECT_FALSE(report.stayedInBand());
  EXPECT_EQ(report.samplesOutside, 3u);
  EXPECT_EQ(report.samplesOutsideOnLoiter, 2u);
  EXPECT_FALSE(report.stayedInBandOnPath());
  EXPECT_FALSE(report.stayedInBandOnLoiter());
  ASSERT_TRUE(report.firstExit.has_value());
  EXPECT_EQ(report.firstExit->time, 1.0);
  EXPECT_EQ(report.firstExit->side, BandExit::Side::kBelow);
  EXPECT_FALSE(report.firstExit->onGoalLoiter);
  EXPECT_EQ(report.firstExit->position.x(), 2010.0);
  EXPECT_NEAR(report.worstExcursion, 12.0, 1e-9);
  EXPECT_NEAR(report.minLowerMarginOnPath, -5.0, 1e-9);
  EXPECT_NEAR(report.minUpperMarginOnLoiter, -12.0, 1e-9);
}

TEST(FlightBandAudit, TerrainTheMapDoesNotKnowIsOutside) {
  const FlatBand world;
  const std::vector<FlightSample> flight = {sampleAt(0.0, 2000.0, 2000.0, 585.0),
                                            sampleAt(1.0, -500.0, 2000.0, 585.0)};  // off the map
  const FlightBandReport report = auditFlightInBand(world.map, flight);
  EXPECT_EQ(report.samplesOutside, 1u);
  EXPECT_FALSE(report.stayedInBandOnPath());
  EXPECT_TRUE(report.stayedInBandOnLoiter());
  ASSERT_TRUE(report.firstExit.has_value());
  EXPECT_EQ(report.firstExit->side, BandExit::Side::kUnknownTerrain);
  // The margins cover the samples over known terrain; none was flown on the goal loiter.
  EXPECT_NEAR(report.minLowerMarginOnPath, 35.0, 1e-9);
  EXPECT_EQ(report.minLowerMarginOnLoiter, std::numeric_limits<double>::infinity());
}

TEST(FlightBandAudit, RefusesAnEmptyFlight) {
  const FlatBand world;
  EXPECT_THROW((void)auditFlightInBand(world.map, {}), InvalidArgumentError);
}

}  // namespace
}  // namespace stp
