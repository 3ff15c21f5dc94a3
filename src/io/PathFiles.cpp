// CSV, GeoJSON and KML writers (MissionExport.hpp).

#include <cerrno>
#include <cstring>
#include <fstream>

#include "../util/JsonWriter.hpp"
#include "ExportDetail.hpp"
#include "stp/Error.hpp"
#include "stp/io/MissionExport.hpp"

namespace stp {
namespace {

using detail::degrees;
using detail::format;

void writeLonLatHeight(util::JsonWriter& json, const GeodeticPoint& p) {
  // 1e-9 deg is 0.1 mm; heights to 0.1 mm.
  json.beginArray().value(p.longitude, 13).value(p.latitude, 12).value(std::round(p.height * 1e4) / 1e4, 10);
  json.endArray();
}

void writeCommonProperties(util::JsonWriter& json, const MissionDescription& mission,
                           const GeodeticTransform& transform) {
  json.key("horizontal_source_crs").value(transform.demCrsName());
  json.key("height_reference").value(toString(transform.target()));
  json.key("height_datum").value(transform.heightLabel());
  json.key("dem_vertical_datum")
      .value(transform.demVerticalDatum().empty() ? "not declared" : transform.demVerticalDatum());
  json.key("min_clearance_m").value(mission.minClearance, 12);
  json.key("max_clearance_m").value(mission.maxClearance, 12);
  json.key("source").value(mission.source);
}

std::string kmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string kmlCoordinates(const std::vector<DubinsState>& states, const GeodeticTransform& transform) {
  std::string text;
  for (const DubinsState& s : states) {
    const GeodeticPoint p = transform.toWgs84(s.x, s.y, s.z);
    text += format("%.10f,%.10f,%.3f ", p.longitude, p.latitude, p.height);
  }
  return text;
}

std::vector<DubinsState> statesOf(const std::vector<PathSample>& samples) {
  std::vector<DubinsState> states;
  states.reserve(samples.size());
  for (const PathSample& s : samples) states.push_back({s.x, s.y, s.z, s.heading});
  return states;
}

}  // namespace

std::string pathCsv(const FlightPath& path, double step) {
  std::string text = "s,x,y,z,heading,curvature,flight_path_angle,segment\n";
  for (const PathSample& s : samplePath(path, step)) {
    text += format("%.4f,%.4f,%.4f,%.4f,%.10f,%.15g,%.10f,%zu\n", s.s, s.x, s.y, s.z, s.heading, s.curvature,
                   s.flightPathAngle, s.segment);
  }
  return text;
}

std::string pathGeoJson(const MissionDescription& mission, const GeodeticTransform& transform, double step) {
  const std::vector<PathSample> samples = samplePath(mission.path, step);
  util::JsonWriter json;
  json.beginObject();
  json.key("type").value("FeatureCollection");
  json.key("features").beginArray();

  json.beginObject().key("type").value("Feature");
  json.key("properties").beginObject();
  json.key("name").value("path");
  json.key("length_m").value(mission.path.length(), 12);
  json.key("sample_step_m").value(step, 12);
  json.key("turn_radius_m").value(mission.limits.turnRadius, 12);
  json.key("max_climb_deg").value(degrees(mission.limits.maxClimbAngle), 12);
  json.key("max_descent_deg").value(degrees(mission.limits.maxDescentAngle), 12);
  writeCommonProperties(json, mission, transform);
  json.endObject();
  json.key("geometry").beginObject().key("type").value("LineString").key("coordinates").beginArray();
  for (const PathSample& s : samples) writeLonLatHeight(json, transform.toWgs84(s.x, s.y, s.z));
  json.endArray().endObject().endObject();

  for (int which = 0; which < 2; ++which) {
    const Loiter& loiter = which == 0 ? mission.start : mission.goal;
    json.beginObject().key("type").value("Feature");
    json.key("properties").beginObject();
    json.key("name").value(which == 0 ? "start loiter" : "goal loiter");
    json.key("radius_m").value(loiter.radius, 12);
    json.key("altitude_m")
        .value(transform.toWgs84(loiter.centreX, loiter.centreY, loiter.altitude).height, 10);
    json.key("direction").value(toString(loiter.direction));
    json.key("centre_x").value(loiter.centreX, 12);
    json.key("centre_y").value(loiter.centreY, 12);
    writeCommonProperties(json, mission, transform);
    json.endObject();
    json.key("geometry").beginObject().key("type").value("LineString").key("coordinates").beginArray();
    for (const DubinsState& s : detail::circlePoints(loiter))
      writeLonLatHeight(json, transform.toWgs84(s.x, s.y, s.z));
    json.endArray().endObject().endObject();
  }
  json.endArray().endObject();
  return json.str() + "\n";
}

std::string pathKml(const MissionDescription& mission, const GeodeticTransform& transform, double step) {
  const std::vector<PathSample> samples = samplePath(mission.path, step);
  const std::string description = kmlEscape(format(
      "Safe path planned by stp over %s. Length %.1f m; band %.0f-%.0f m above terrain; turn radius %.2f m; "
      "climb/descent %.2f/%.2f deg. Horizontal: %s, transformed to WGS 84. Altitudes (absolute): %s.",
      mission.source.c_str(), mission.path.length(), mission.minClearance, mission.maxClearance,
      mission.limits.turnRadius, degrees(mission.limits.maxClimbAngle),
      degrees(mission.limits.maxDescentAngle), transform.demCrsName().c_str(),
      transform.heightLabel().c_str()));
  std::string kml =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n  <name>stp mission</name>\n"
      "  <description>" +
      description +
      "</description>\n"
      "  <Style id=\"path\"><LineStyle><color>ff0000ff</color><width>3</width></LineStyle></Style>\n"
      "  <Style id=\"loiter\"><LineStyle><color>ffff7f00</color><width>2</width></LineStyle></Style>\n";
  auto placemark = [&](const std::string& name, const std::string& style, const std::string& text,
                       const std::vector<DubinsState>& states) {
    kml += "  <Placemark>\n    <name>" + kmlEscape(name) + "</name>\n    <description>" + kmlEscape(text) +
           "</description>\n    <styleUrl>#" + style +
           "</styleUrl>\n    <LineString>\n      <altitudeMode>absolute</altitudeMode>\n      <coordinates>" +
           kmlCoordinates(states, transform) + "</coordinates>\n    </LineString>\n  </Placemark>\n";
  };
  placemark("path", "path",
            format("length %.1f m; altitudes: %s", mission.path.length(), transform.heightLabel().c_str()),
            statesOf(samples));
  placemark("start loiter", "loiter",
            format("radius %.2f m, %s; altitudes: %s", mission.start.radius,
                   toString(mission.start.direction), transform.heightLabel().c_str()),
            detail::circlePoints(mission.start));
  placemark("goal loiter", "loiter",
            format("radius %.2f m, %s; altitudes: %s", mission.goal.radius, toString(mission.goal.direction),
                   transform.heightLabel().c_str()),
            detail::circlePoints(mission.goal));
  kml += "</Document>\n</kml>\n";
  return kml;
}

void writeTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError("'" + path + "': cannot open for writing: " + std::strerror(errno));
  out << text;
  out.close();
  if (!out) throw IoError("'" + path + "': writing failed");
}

}  // namespace stp
