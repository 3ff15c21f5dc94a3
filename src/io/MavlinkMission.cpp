// QGroundControl plan and MAVLink waypoint list writers (MissionExport.hpp).

#include "../util/JsonWriter.hpp"
#include "ExportDetail.hpp"
#include "stp/Error.hpp"
#include "stp/io/MissionExport.hpp"

namespace stp {
namespace {

// MAVLink and QGroundControl constants (mavlink common.xml; QGC's plan file format).
constexpr int kMavCmdNavWaypoint = 16;
constexpr int kMavCmdNavLoiterUnlim = 17;
constexpr int kMavFrameGlobal = 0;  // altitude above mean sea level
constexpr int kMavTypeFixedWing = 1;
constexpr int kMavAutopilotPx4 = 12;
constexpr int kQgcAltitudeModeAbsolute = 2;  // QGroundControlQmlGlobal::AltitudeModeAbsolute

struct MissionItem {
  int command = kMavCmdNavWaypoint;
  double param1 = 0.0;
  double param2 = 0.0;
  double param3 = 0.0;
  GeodeticPoint position;
};

std::vector<MissionItem> missionItems(const MissionDescription& mission, const GeodeticTransform& transform) {
  if (mission.waypoints.size() < 2)
    throw InvalidArgumentError("mission export: the mission needs at least two waypoints along the path");
  std::vector<MissionItem> items;
  for (const PathSample& w : mission.waypoints) {
    items.push_back({kMavCmdNavWaypoint, 0.0, 0.0, 0.0, transform.toWgs84(w.x, w.y, w.z)});
  }
  const Loiter& goal = mission.goal;
  items.push_back({kMavCmdNavLoiterUnlim, 0.0, 0.0, mavlinkLoiterRadius(goal),
                   transform.toWgs84(goal.centreX, goal.centreY, goal.altitude)});
  return items;
}

}  // namespace

std::string qgcPlan(const MissionDescription& mission, const GeodeticTransform& transform) {
  const std::vector<MissionItem> items = missionItems(mission, transform);
  const GeodeticPoint home =
      transform.toWgs84(mission.start.centreX, mission.start.centreY, mission.homeHeight);
  util::JsonWriter json;
  json.beginObject();
  json.key("fileType").value("Plan");
  json.key("version").value(1);
  json.key("groundStation").value("QGroundControl");
  json.key("geoFence").beginObject();
  json.key("circles").beginArray().endArray();
  json.key("polygons").beginArray().endArray();
  json.key("version").value(2);
  json.endObject();
  json.key("rallyPoints")
      .beginObject()
      .key("points")
      .beginArray()
      .endArray()
      .key("version")
      .value(2)
      .endObject();
  json.key("mission").beginObject();
  json.key("version").value(2);
  json.key("firmwareType").value(kMavAutopilotPx4);
  json.key("vehicleType").value(kMavTypeFixedWing);
  json.key("cruiseSpeed").value(mission.cruiseSpeed);
  json.key("hoverSpeed").value(5.0);
  json.key("globalPlanAltitudeMode").value(kQgcAltitudeModeAbsolute);
  json.key("plannedHomePosition").beginArray().value(home.latitude, 12).value(home.longitude, 13);
  json.value(std::round(home.height * 1e3) / 1e3, 10).endArray();
  json.key("items").beginArray();
  int jumpId = 1;
  for (const MissionItem& item : items) {
    const double altitude = std::round(item.position.height * 1e3) / 1e3;
    json.beginObject();
    json.key("type").value("SimpleItem");
    json.key("command").value(item.command);
    json.key("frame").value(kMavFrameGlobal);
    json.key("params").beginArray().value(item.param1).value(item.param2).value(item.param3);
    json.value(std::nan(""));  // yaw: unchanged (null)
    json.value(item.position.latitude, 12).value(item.position.longitude, 13).value(altitude, 10).endArray();
    json.key("Altitude").value(altitude, 10);
    json.key("AltitudeMode").value(kQgcAltitudeModeAbsolute);
    json.key("AMSLAltAboveTerrain").value(std::nan(""));
    json.key("autoContinue").value(true);
    json.key("doJumpId").value(jumpId++);
    json.endObject();
  }
  json.endArray();
  json.endObject();
  // Not part of QGC's schema (QGC ignores unknown keys): what the altitudes are.
  json.key("stp").beginObject();
  json.key("height_reference").value(toString(transform.target()));
  json.key("height_datum").value(transform.heightLabel());
  json.key("horizontal_source_crs").value(transform.demCrsName());
  json.key("waypoint_tolerance_m").value(mission.waypointTolerance);
  json.key("source").value(mission.source);
  json.endObject();
  json.endObject();
  return json.str() + "\n";
}

std::string mavlinkWaypointList(const MissionDescription& mission, const GeodeticTransform& transform) {
  const std::vector<MissionItem> items = missionItems(mission, transform);
  const GeodeticPoint home =
      transform.toWgs84(mission.start.centreX, mission.start.centreY, mission.homeHeight);
  std::string text = "QGC WPL 110\n";
  auto line = [&text](std::size_t index, int current, int command, double p1, double p2, double p3,
                      const GeodeticPoint& p) {
    text += detail::format("%zu\t%d\t%d\t%d\t%.8g\t%.8g\t%.8g\t%.8g\t%.10f\t%.10f\t%.3f\t1\n", index, current,
                           kMavFrameGlobal, command, p1, p2, p3, 0.0, p.latitude, p.longitude, p.height);
  };
  line(0, 1, kMavCmdNavWaypoint, 0.0, 0.0, 0.0, home);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const MissionItem& item = items[i];
    line(i + 1, 0, item.command, item.param1, item.param2, item.param3, item.position);
  }
  return text;
}

}  // namespace stp
