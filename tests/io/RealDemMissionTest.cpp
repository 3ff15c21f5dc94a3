// A mission planned on a real swissALTI3D excerpt, exported, and read back the way QGIS, Google
// Earth and QGroundControl read it. Skips without the shared DEMs.

#include <cpl_json.h>
#include <gdal.h>
#include <gtest/gtest.h>
#include <ogr_api.h>
#include <ogr_spatialref.h>

#include <memory>

#include "stp/io/GeoTiff.hpp"
#include "stp/io/MissionExport.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "stp/safety/MissionWaypoints.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

TEST(RealDemMission, ExportsReadBackAndReturnToTheDemsCoordinates) {
  STP_REQUIRE_SHARED_DEMS();
  const auto file = test::sharedDemDir() / "fluela.tif";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is missing";
  const ElevationGrid dem = readElevationGrid(file.string());
  auto map = std::make_shared<const SafetyMap>(dem, SurfaceParameters{});
  const double deg = kPi / 180.0;
  const DubinsAirplaneLimits limits{66.67, 8.6 * deg, 8.6 * deg};
  const SafePlanner planner(map, limits);
  const Loiter start = planner.makeLoiter(787561.0, 180313.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(786591.0, 181443.0, LoiterDirection::kClockwise);
  PlanBudget budget;
  budget.seconds = 20.0;
  budget.stopAtFirstSolution = true;
  const PlanResult result = planner.plan(start, goal, budget);
  ASSERT_TRUE(result.solved()) << result.diagnostics.message;

  MissionDescription mission;
  mission.path = result.path;
  mission.start = start;
  mission.goal = result.goal;
  mission.limits = limits;
  mission.homeHeight = dem.height(start.centreX, start.centreY);
  mission.source = "fluela.tif";
  const MissionWaypoints waypoints = bandSafeWaypoints(mission.path, *map, 2.0);
  EXPECT_GT(waypoints.minLowerMargin, 0.0);
  EXPECT_GT(waypoints.minUpperMargin, 0.0);
  EXPECT_LE(waypoints.maxDeviation, 2.0);
  mission.waypoints = waypoints.waypoints;
  mission.waypointTolerance = 2.0;

  const GeodeticTransform transform(dem.geometry(), HeightReference::kDem, "EPSG:5728");
  const auto dir = test::scratchDir("real_mission");
  const std::string geojson = (dir / "path.geojson").string();
  const std::string kml = (dir / "path.kml").string();
  writeTextFile(geojson, pathGeoJson(mission, transform, 10.0));
  writeTextFile(kml, pathKml(mission, transform, 10.0));
  const std::vector<PathSample> samples = samplePath(mission.path, 10.0);

  // Back from WGS 84 to LV03 with PROJ's inverse, independently of the writer.
  OGRSpatialReference wgs84;
  wgs84.importFromEPSG(4326);
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  OGRSpatialReference lv03;
  lv03.importFromEPSG(21781);
  lv03.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> back(OGRCreateCoordinateTransformation(&wgs84, &lv03));
  ASSERT_TRUE(back);

  GDALAllRegister();
  for (const std::string& path : {geojson, kml}) {
    GDALDatasetH ds = GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
    ASSERT_NE(ds, nullptr) << path;
    OGRLayerH layer = GDALDatasetGetLayer(ds, 0);
    OGR_L_ResetReading(layer);
    OGRFeatureH feature = OGR_L_GetNextFeature(layer);
    ASSERT_NE(feature, nullptr);
    OGRGeometryH line = OGR_F_GetGeometryRef(feature);
    ASSERT_EQ(OGR_G_GetPointCount(line), static_cast<int>(samples.size())) << path;
    for (int i = 0; i < OGR_G_GetPointCount(line); ++i) {
      double x = OGR_G_GetX(line, i);
      double y = OGR_G_GetY(line, i);
      ASSERT_TRUE(back->Transform(1, &x, &y));
      const PathSample& s = samples[static_cast<std::size_t>(i)];
      EXPECT_NEAR(x, s.x, 2e-3) << path << " point " << i;  // KML keeps 1e-10 deg, GeoJSON more
      EXPECT_NEAR(y, s.y, 2e-3) << path << " point " << i;
      EXPECT_NEAR(OGR_G_GetZ(line, i), s.z, 1e-3);
    }
    OGR_F_Destroy(feature);
    GDALClose(ds);
  }

  CPLJSONDocument plan;
  ASSERT_TRUE(plan.LoadMemory(qgcPlan(mission, transform)));
  const CPLJSONArray items = plan.GetRoot().GetObj("mission").GetArray("items");
  ASSERT_EQ(items.Size(), static_cast<int>(mission.waypoints.size()) + 1);
  EXPECT_EQ(items[items.Size() - 1].GetInteger("command"), 17);
  EXPECT_DOUBLE_EQ(items[items.Size() - 1].GetArray("params")[2].ToDouble(),
                   mavlinkLoiterRadius(mission.goal));
}

}  // namespace
}  // namespace stp
