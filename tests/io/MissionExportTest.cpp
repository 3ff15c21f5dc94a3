#include "stp/io/MissionExport.hpp"

#include <cpl_json.h>
#include <gdal.h>
#include <gtest/gtest.h>
#include <ogr_api.h>

#include <fstream>
#include <sstream>

#include "ExportFixtures.hpp"
#include "support/TestData.hpp"

namespace stp {
namespace {

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, separator);) fields.push_back(field);
  return fields;
}

/// Opens a vector file with OGR (as QGIS does) and returns its one layer's features' 3D points.
struct VectorFeature {
  std::string name;
  std::vector<GeodeticPoint> points;
  bool is3d = false;
  OGRwkbGeometryType type = wkbUnknown;
};

std::vector<VectorFeature> readVector(const std::string& path, const char* driver, const char* nameField) {
  GDALAllRegister();
  const char* drivers[] = {driver, nullptr};
  GDALDatasetH dataset = GDALOpenEx(path.c_str(), GDAL_OF_VECTOR, drivers, nullptr, nullptr);
  EXPECT_NE(dataset, nullptr) << path;
  std::vector<VectorFeature> features;
  if (dataset == nullptr) return features;
  EXPECT_EQ(GDALDatasetGetLayerCount(dataset), 1);
  OGRLayerH layer = GDALDatasetGetLayer(dataset, 0);
  OGR_L_ResetReading(layer);
  for (OGRFeatureH f; (f = OGR_L_GetNextFeature(layer)) != nullptr; OGR_F_Destroy(f)) {
    VectorFeature feature;
    const int field = OGR_F_GetFieldIndex(f, nameField);
    if (field >= 0) feature.name = OGR_F_GetFieldAsString(f, field);
    OGRGeometryH g = OGR_F_GetGeometryRef(f);
    feature.type = wkbFlatten(OGR_G_GetGeometryType(g));
    feature.is3d = OGR_G_Is3D(g) != 0;
    for (int i = 0; i < OGR_G_GetPointCount(g); ++i)
      feature.points.push_back({OGR_G_GetX(g, i), OGR_G_GetY(g, i), OGR_G_GetZ(g, i)});
    features.push_back(feature);
  }
  GDALClose(dataset);
  return features;
}

void expectSamePoints(const std::vector<GeodeticPoint>& read, const std::vector<PathSample>& samples,
                      const GeodeticTransform& transform, double degreeTolerance, double heightTolerance) {
  ASSERT_EQ(read.size(), samples.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    const GeodeticPoint expected = transform.toWgs84(samples[i].x, samples[i].y, samples[i].z);
    EXPECT_NEAR(read[i].longitude, expected.longitude, degreeTolerance);
    EXPECT_NEAR(read[i].latitude, expected.latitude, degreeTolerance);
    EXPECT_NEAR(read[i].height, expected.height, heightTolerance);
  }
}

TEST(PathCsv, HasTheHeaderAndOneExactRowPerSample) {
  const FlightPath path = test::mixedPath();
  const std::vector<std::string> lines = splitLines(pathCsv(path, 10.0));
  const std::vector<PathSample> samples = samplePath(path, 10.0);
  ASSERT_EQ(lines.size(), samples.size() + 1);
  EXPECT_EQ(lines[0], "s,x,y,z,heading,curvature,flight_path_angle,segment");
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::vector<std::string> f = split(lines[i + 1], ',');
    ASSERT_EQ(f.size(), 8u);
    EXPECT_NEAR(std::stod(f[0]), samples[i].s, 1e-4);
    EXPECT_NEAR(std::stod(f[1]), samples[i].x, 1e-4);
    EXPECT_NEAR(std::stod(f[2]), samples[i].y, 1e-4);
    EXPECT_NEAR(std::stod(f[3]), samples[i].z, 1e-4);
    EXPECT_NEAR(std::stod(f[4]), samples[i].heading, 1e-9);
    EXPECT_NEAR(std::stod(f[5]), samples[i].curvature, 1e-12);
    EXPECT_NEAR(std::stod(f[6]), samples[i].flightPathAngle, 1e-9);
    EXPECT_EQ(std::stoul(f[7]), samples[i].segment);
  }
}

TEST(PathGeoJson, ReadsBackWithOgrAsLonLatPathAndCircles) {
  const MissionDescription mission = test::lv03Mission();
  const GeodeticTransform transform(test::lv03Geometry(), HeightReference::kDem, "EPSG:5728");
  const std::string file = (test::scratchDir("geojson") / "path.geojson").string();
  writeTextFile(file, pathGeoJson(mission, transform, 10.0));
  const std::vector<VectorFeature> features = readVector(file, "GeoJSON", "name");
  ASSERT_EQ(features.size(), 3u);
  EXPECT_EQ(features[0].name, "path");
  EXPECT_EQ(features[0].type, wkbLineString);
  EXPECT_TRUE(features[0].is3d);
  expectSamePoints(features[0].points, samplePath(mission.path, 10.0), transform, 1e-9, 1e-4);
  // Longitude first (RFC 7946): Bern is at 7.4 E, 46.95 N.
  EXPECT_NEAR(features[0].points.front().longitude, 7.44, 0.01);
  EXPECT_NEAR(features[0].points.front().latitude, 46.95, 0.01);
  EXPECT_EQ(features[1].name, "start loiter");
  EXPECT_EQ(features[2].name, "goal loiter");
  for (int k = 1; k <= 2; ++k) {
    const auto& ring = features[static_cast<std::size_t>(k)].points;
    ASSERT_GT(ring.size(), 10u);
    EXPECT_EQ(ring.front().longitude, ring.back().longitude);  // closed
    EXPECT_EQ(ring.front().latitude, ring.back().latitude);
  }
  // The labels are properties of every feature.
  CPLJSONDocument document;
  ASSERT_TRUE(document.Load(file));
  const CPLJSONArray all = document.GetRoot().GetArray("features");
  for (int k = 0; k < all.Size(); ++k) {
    const CPLJSONObject properties = all[k].GetObj("properties");
    EXPECT_EQ(properties.GetString("height_reference"), "dem");
    EXPECT_EQ(properties.GetString("height_datum"), "DEM heights, LN02 height (EPSG:5728)");
    EXPECT_EQ(properties.GetString("horizontal_source_crs"), "CH1903 / LV03");
    EXPECT_EQ(properties.GetDouble("min_clearance_m"), 50.0);
  }
  EXPECT_NEAR(all[0].GetObj("properties").GetDouble("length_m"), mission.path.length(), 1e-6);
}

TEST(PathKml, ReadsBackWithOgrAsAbsolute3dLines) {
  const MissionDescription mission = test::lv03Mission();
  const GeodeticTransform transform(test::lv03Geometry(), HeightReference::kDem);
  const std::string text = pathKml(mission, transform, 25.0);
  std::size_t absolute = 0;
  for (std::size_t at = text.find("<altitudeMode>absolute</altitudeMode>"); at != std::string::npos;
       at = text.find("<altitudeMode>absolute</altitudeMode>", at + 1))
    ++absolute;
  EXPECT_EQ(absolute, 3u);
  EXPECT_NE(text.find("not declared"), std::string::npos);  // the height label is in the description
  const std::string file = (test::scratchDir("kml") / "path.kml").string();
  writeTextFile(file, text);
  const std::vector<VectorFeature> features = readVector(file, "KML", "Name");
  ASSERT_EQ(features.size(), 3u);
  EXPECT_EQ(features[0].name, "path");
  EXPECT_TRUE(features[0].is3d);
  expectSamePoints(features[0].points, samplePath(mission.path, 25.0), transform, 1e-9, 1e-3);
  EXPECT_EQ(features[2].name, "goal loiter");
  for (const GeodeticPoint& p : features[2].points) EXPECT_NEAR(p.height, mission.goal.altitude, 1e-3);
}

TEST(QgcPlan, FollowsTheSchemaQGroundControlDocuments) {
  const MissionDescription mission = test::lv03Mission();
  const GeodeticTransform transform(test::lv03Geometry(), HeightReference::kDem);
  CPLJSONDocument document;
  ASSERT_TRUE(document.LoadMemory(qgcPlan(mission, transform)));
  const CPLJSONObject root = document.GetRoot();
  EXPECT_EQ(root.GetString("fileType"), "Plan");
  EXPECT_EQ(root.GetInteger("version"), 1);
  EXPECT_EQ(root.GetString("groundStation"), "QGroundControl");
  EXPECT_EQ(root.GetObj("geoFence").GetInteger("version"), 2);
  EXPECT_EQ(root.GetObj("geoFence").GetArray("polygons").Size(), 0);
  EXPECT_EQ(root.GetObj("geoFence").GetArray("circles").Size(), 0);
  EXPECT_EQ(root.GetObj("rallyPoints").GetInteger("version"), 2);
  EXPECT_EQ(root.GetObj("rallyPoints").GetArray("points").Size(), 0);
  const CPLJSONObject m = root.GetObj("mission");
  EXPECT_EQ(m.GetInteger("version"), 2);
  EXPECT_EQ(m.GetInteger("vehicleType"), 1);  // MAV_TYPE_FIXED_WING
  EXPECT_EQ(m.GetInteger("firmwareType"), 12);
  EXPECT_EQ(m.GetDouble("cruiseSpeed"), 15.0);
  EXPECT_GT(m.GetDouble("hoverSpeed"), 0.0);
  const CPLJSONArray home = m.GetArray("plannedHomePosition");
  ASSERT_EQ(home.Size(), 3);
  const GeodeticPoint expectedHome = transform.toWgs84(mission.start.centreX, mission.start.centreY, 820.0);
  EXPECT_NEAR(home[0].ToDouble(), expectedHome.latitude, 1e-9);  // QGC: [lat, lon, alt]
  EXPECT_NEAR(home[1].ToDouble(), expectedHome.longitude, 1e-9);
  EXPECT_NEAR(home[2].ToDouble(), 820.0, 1e-3);

  const std::vector<PathSample>& waypoints = mission.waypoints;
  const CPLJSONArray items = m.GetArray("items");
  ASSERT_EQ(items.Size(), static_cast<int>(waypoints.size()) + 1);
  for (int i = 0; i < items.Size(); ++i) {
    const CPLJSONObject item = items[i];
    EXPECT_EQ(item.GetString("type"), "SimpleItem");
    EXPECT_EQ(item.GetInteger("frame"), 0);  // MAV_FRAME_GLOBAL: AMSL
    EXPECT_EQ(item.GetInteger("AltitudeMode"), 2);
    EXPECT_EQ(item.GetObj("AMSLAltAboveTerrain").GetType(), CPLJSONObject::Type::Null);
    EXPECT_TRUE(item.GetBool("autoContinue"));
    EXPECT_EQ(item.GetInteger("doJumpId"), i + 1);
    const CPLJSONArray params = item.GetArray("params");
    ASSERT_EQ(params.Size(), 7);
    EXPECT_EQ(params[3].GetType(), CPLJSONObject::Type::Null);  // yaw unchanged
    EXPECT_EQ(params[6].ToDouble(), item.GetDouble("Altitude"));
    const bool last = i + 1 == items.Size();
    EXPECT_EQ(item.GetInteger("command"), last ? 17 : 16);
    const GeodeticPoint expected =
        last ? transform.toWgs84(mission.goal.centreX, mission.goal.centreY, mission.goal.altitude)
             : transform.toWgs84(waypoints[static_cast<std::size_t>(i)].x,
                                 waypoints[static_cast<std::size_t>(i)].y,
                                 waypoints[static_cast<std::size_t>(i)].z);
    EXPECT_NEAR(params[4].ToDouble(), expected.latitude, 1e-9);
    EXPECT_NEAR(params[5].ToDouble(), expected.longitude, 1e-9);
    EXPECT_NEAR(params[6].ToDouble(), expected.height, 1e-3);
    if (last) {
      EXPECT_DOUBLE_EQ(params[2].ToDouble(), test::kRadius);  // clockwise goal: + radius
    }
  }
  EXPECT_EQ(root.GetObj("stp").GetString("height_reference"), "dem");
}

TEST(MavlinkWaypointList, ParsesAsQgcWpl110) {
  MissionDescription mission = test::lv03Mission();
  const GeodeticTransform transform(test::lv03Geometry(), HeightReference::kDem);
  for (const LoiterDirection direction : {LoiterDirection::kClockwise, LoiterDirection::kCounterClockwise}) {
    mission.goal.direction = direction;
    mission.waypoints = chordWaypoints(mission.path, 1.0);
    const std::vector<std::string> lines = splitLines(mavlinkWaypointList(mission, transform));
    const std::vector<PathSample>& waypoints = mission.waypoints;
    ASSERT_EQ(lines.size(), waypoints.size() + 3);  // header, home, waypoints, loiter
    EXPECT_EQ(lines[0], "QGC WPL 110");
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const std::vector<std::string> f = split(lines[i], '\t');
      ASSERT_EQ(f.size(), 12u) << lines[i];
      EXPECT_EQ(std::stoul(f[0]), i - 1);
      EXPECT_EQ(f[1], i == 1 ? "1" : "0");
      EXPECT_EQ(f[2], "0");  // MAV_FRAME_GLOBAL
      EXPECT_EQ(f[11], "1");
      const bool last = i + 1 == lines.size();
      EXPECT_EQ(f[3], last ? "17" : "16");
      if (last) {
        EXPECT_DOUBLE_EQ(std::stod(f[6]), mavlinkLoiterRadius(mission.goal));
        EXPECT_EQ(std::stod(f[6]) > 0.0, direction == LoiterDirection::kClockwise);
      }
      if (i >= 2 && !last) {
        const PathSample& w = waypoints[i - 2];
        const GeodeticPoint p = transform.toWgs84(w.x, w.y, w.z);
        EXPECT_NEAR(std::stod(f[8]), p.latitude, 1e-9);
        EXPECT_NEAR(std::stod(f[9]), p.longitude, 1e-9);
        EXPECT_NEAR(std::stod(f[10]), p.height, 1e-3);
      }
    }
  }
}

TEST(MissionFiles, NeedWaypoints) {
  MissionDescription mission = test::lv03Mission();
  mission.waypoints.clear();
  const GeodeticTransform transform(test::lv03Geometry(), HeightReference::kDem);
  EXPECT_THROW(qgcPlan(mission, transform), InvalidArgumentError);
  EXPECT_THROW(mavlinkWaypointList(mission, transform), InvalidArgumentError);
}

TEST(MissionLegs, AreEachLegsItemsInOrderAndMustJoin) {
  const GeodeticTransform transform(test::lv03Geometry(), HeightReference::kDem);
  const MissionDescription out = test::lv03Mission();
  MissionDescription back = out;  // from the first leg's goal loiter to its start
  back.start = out.goal;
  back.goal = out.start;
  back.waypoints = chordWaypoints(out.path, 1.0);
  const auto items = [](const std::string& list) {  // the lines after the home, without their index
    std::vector<std::string> lines = splitLines(list);
    lines.erase(lines.begin(), lines.begin() + 2);
    for (std::string& line : lines) line = line.substr(line.find('\t'));
    return lines;
  };
  std::vector<std::string> expected = items(mavlinkWaypointList(out, transform));
  const std::vector<std::string> second = items(mavlinkWaypointList(back, transform));
  expected.insert(expected.end(), second.begin(), second.end());
  const std::string both = mavlinkWaypointListOfLegs({out, back}, transform);
  EXPECT_EQ(items(both), expected);
  const std::vector<std::string> lines = splitLines(both);
  EXPECT_EQ(lines[1], splitLines(mavlinkWaypointList(out, transform))[1]);  // the first leg's home
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_EQ(std::stoul(split(lines[i], '\t')[0]), i - 1);
  // One leg is that leg's own file.
  EXPECT_EQ(qgcPlanOfLegs({out}, transform), qgcPlan(out, transform));
  EXPECT_EQ(mavlinkWaypointListOfLegs({back}, transform), mavlinkWaypointList(back, transform));

  EXPECT_THROW(qgcPlanOfLegs({}, transform), InvalidArgumentError);
  EXPECT_THROW(mavlinkWaypointListOfLegs({out, out}, transform), InvalidArgumentError);  // not joined
  for (int change = 0; change < 4; ++change) {
    MissionDescription off = back;
    if (change == 0) off.start.centreX += 1.0;
    if (change == 1) off.start.altitude += 0.5;
    if (change == 2) off.start.radius += 1.0;
    if (change == 3)
      off.start.direction = off.start.direction == LoiterDirection::kClockwise
                                ? LoiterDirection::kCounterClockwise
                                : LoiterDirection::kClockwise;
    EXPECT_THROW(qgcPlanOfLegs({out, off}, transform), InvalidArgumentError) << change;
  }
}

TEST(WriteTextFile, RefusesAFolderThatDoesNotExist) {
  EXPECT_THROW(writeTextFile("/nonexistent-folder/x.csv", "x"), IoError);
}

}  // namespace
}  // namespace stp
