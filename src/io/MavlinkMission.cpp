// QGroundControl plan and MAVLink waypoint list writers (MissionExport.hpp).

#include <array>
#include <cmath>

#include "ExportDetail.hpp"
#include "Json.hpp"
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

/// The items of legs flown in order, after checking that each starts on the previous one's goal.
std::vector<MissionItem> legItems(const std::vector<MissionDescription>& legs,
                                  const GeodeticTransform& transform) {
  if (legs.empty()) throw InvalidArgumentError("mission export: no legs");
  std::vector<MissionItem> items;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    if (i > 0) {
      const Loiter& goal = legs[i - 1].goal;
      const Loiter& start = legs[i].start;
      if (start.centreX != goal.centreX || start.centreY != goal.centreY || start.altitude != goal.altitude ||
          start.radius != goal.radius || start.direction != goal.direction) {
        throw InvalidArgumentError(detail::format(
            "mission export: leg %zu starts on the loiter about (%.1f, %.1f) at %.1f m, not on leg %zu's "
            "goal loiter about (%.1f, %.1f) at %.1f m (same centre, altitude, radius and direction)",
            i + 1, start.centreX, start.centreY, start.altitude, i, goal.centreX, goal.centreY,
            goal.altitude));
      }
    }
    const std::vector<MissionItem> leg = missionItems(legs[i], transform);
    items.insert(items.end(), leg.begin(), leg.end());
  }
  return items;
}

}  // namespace

std::string qgcPlan(const MissionDescription& mission, const GeodeticTransform& transform) {
  return qgcPlanOfLegs({mission}, transform);
}

std::string mavlinkWaypointList(const MissionDescription& mission, const GeodeticTransform& transform) {
  return mavlinkWaypointListOfLegs({mission}, transform);
}

std::string qgcPlanOfLegs(const std::vector<MissionDescription>& legs, const GeodeticTransform& transform) {
  using util::Json;
  using util::significantDigits;
  const std::vector<MissionItem> items = legItems(legs, transform);
  const MissionDescription& mission = legs.front();
  const GeodeticPoint home =
      transform.toWgs84(mission.start.centreX, mission.start.centreY, mission.homeHeight);
  // QGC's order: [latitude, longitude, altitude]; 1e-9 deg is 0.1 mm, altitudes to the millimetre.
  const auto position = [](const GeodeticPoint& p, double altitude) {
    return std::array<double, 3>{significantDigits(p.latitude, 12), significantDigits(p.longitude, 13),
                                 significantDigits(altitude, 10)};
  };
  Json missionItems = Json::array();
  int jumpId = 1;
  for (const MissionItem& item : items) {
    const double altitude = std::round(item.position.height * 1e3) / 1e3;
    const auto [latitude, longitude, height] = position(item.position, altitude);
    missionItems.push_back(
        Json{{"type", "SimpleItem"},
             {"command", item.command},
             {"frame", kMavFrameGlobal},
             // yaw (the fourth) null: unchanged
             {"params", {item.param1, item.param2, item.param3, nullptr, latitude, longitude, height}},
             {"Altitude", height},
             {"AltitudeMode", kQgcAltitudeModeAbsolute},
             {"AMSLAltAboveTerrain", nullptr},
             {"autoContinue", true},
             {"doJumpId", jumpId++}});
  }
  const Json plan{{"fileType", "Plan"},
                  {"version", 1},
                  {"groundStation", "QGroundControl"},
                  {"geoFence", {{"circles", Json::array()}, {"polygons", Json::array()}, {"version", 2}}},
                  {"rallyPoints", {{"points", Json::array()}, {"version", 2}}},
                  {"mission",
                   {{"version", 2},
                    {"firmwareType", kMavAutopilotPx4},
                    {"vehicleType", kMavTypeFixedWing},
                    {"cruiseSpeed", mission.cruiseSpeed},
                    {"hoverSpeed", 5.0},
                    {"globalPlanAltitudeMode", kQgcAltitudeModeAbsolute},
                    {"plannedHomePosition", position(home, std::round(home.height * 1e3) / 1e3)},
                    {"items", std::move(missionItems)}}},
                  // Not part of QGC's schema (QGC ignores unknown keys): what the altitudes are.
                  {"stp",
                   {{"height_reference", toString(transform.target())},
                    {"height_datum", transform.heightLabel()},
                    {"horizontal_source_crs", transform.demCrsName()},
                    {"waypoint_tolerance_m", mission.waypointTolerance},
                    {"source", mission.source}}}};
  return util::jsonText(plan);
}

std::string mavlinkWaypointListOfLegs(const std::vector<MissionDescription>& legs,
                                      const GeodeticTransform& transform) {
  const std::vector<MissionItem> items = legItems(legs, transform);
  const MissionDescription& mission = legs.front();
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
