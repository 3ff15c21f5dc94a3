// CSV, GeoJSON and KML writers (MissionExport.hpp).

#include <cerrno>
#include <cstring>
#include <fstream>

#include "ExportDetail.hpp"
#include "Json.hpp"
#include "XmlText.hpp"
#include "stp/Error.hpp"
#include "stp/io/MissionExport.hpp"

namespace stp {
namespace {

using detail::degrees;
using detail::format;

using util::Json;
using util::significantDigits;

/// [longitude, latitude, height] (RFC 7946's order): 1e-9 deg is 0.1 mm; heights to 0.1 mm.
Json lonLatHeight(const GeodeticPoint& p) {
  return Json::array({significantDigits(p.longitude, 13), significantDigits(p.latitude, 12),
                      significantDigits(std::round(p.height * 1e4) / 1e4, 10)});
}

/// The labels every feature carries, added to `properties`.
void addCommonProperties(Json& properties, const MissionDescription& mission,
                         const GeodeticTransform& transform) {
  properties["horizontal_source_crs"] = transform.demCrsName();
  properties["height_reference"] = toString(transform.target());
  properties["height_datum"] = transform.heightLabel();
  properties["dem_vertical_datum"] =
      transform.demVerticalDatum().empty() ? "not declared" : transform.demVerticalDatum();
  properties["min_clearance_m"] = significantDigits(mission.minClearance, 12);
  properties["max_clearance_m"] = significantDigits(mission.maxClearance, 12);
  properties["source"] = mission.source;
}

Json lineString(const std::vector<DubinsState>& states, const GeodeticTransform& transform) {
  Json coordinates = Json::array();
  for (const DubinsState& s : states) coordinates.push_back(lonLatHeight(transform.toWgs84(s.x, s.y, s.z)));
  return Json{{"type", "LineString"}, {"coordinates", std::move(coordinates)}};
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
  Json features = Json::array();

  Json path{{"name", "path"},
            {"length_m", significantDigits(mission.path.length(), 12)},
            {"sample_step_m", significantDigits(step, 12)},
            {"turn_radius_m", significantDigits(mission.limits.turnRadius, 12)},
            {"max_climb_deg", significantDigits(degrees(mission.limits.maxClimbAngle), 12)},
            {"max_descent_deg", significantDigits(degrees(mission.limits.maxDescentAngle), 12)}};
  addCommonProperties(path, mission, transform);
  features.push_back(Json{{"type", "Feature"},
                          {"properties", std::move(path)},
                          {"geometry", lineString(statesOf(samples), transform)}});

  for (int which = 0; which < 2; ++which) {
    const Loiter& loiter = which == 0 ? mission.start : mission.goal;
    Json circle{
        {"name", which == 0 ? "start loiter" : "goal loiter"},
        {"radius_m", significantDigits(loiter.radius, 12)},
        {"altitude_m",
         significantDigits(transform.toWgs84(loiter.centreX, loiter.centreY, loiter.altitude).height, 10)},
        {"direction", toString(loiter.direction)},
        {"centre_x", significantDigits(loiter.centreX, 12)},
        {"centre_y", significantDigits(loiter.centreY, 12)}};
    addCommonProperties(circle, mission, transform);
    features.push_back(Json{{"type", "Feature"},
                            {"properties", std::move(circle)},
                            {"geometry", lineString(detail::circlePoints(loiter), transform)}});
  }
  return util::jsonText({{"type", "FeatureCollection"}, {"features", std::move(features)}});
}

std::string pathKml(const MissionDescription& mission, const GeodeticTransform& transform, double step) {
  const std::vector<PathSample> samples = samplePath(mission.path, step);
  const std::string description = detail::xmlEscaped(format(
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
    kml += "  <Placemark>\n    <name>" + detail::xmlEscaped(name) + "</name>\n    <description>" +
           detail::xmlEscaped(text) + "</description>\n    <styleUrl>#" + style +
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
