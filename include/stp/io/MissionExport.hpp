#pragma once

#include <string>
#include <vector>

#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/io/GeodeticTransform.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/path/PathSamples.hpp"
#include "stp/safety/Loiter.hpp"

/// Files that real tools read, from one planned mission (GDAL-free header; the writers use PROJ
/// through GeodeticTransform). Every file states its horizontal CRS and its height reference.
namespace stp {

/// A planned mission as the exports describe it. Lengths [m], angles [rad]; positions in the DEM's
/// CRS and heights in its vertical datum (GeodeticTransform converts them for the WGS 84 files).
struct MissionDescription {
  FlightPath path;  ///< from where it leaves the start circle to where it joins the goal circle
  Loiter start;
  Loiter goal;  ///< in the direction the path joins it
  DubinsAirplaneLimits limits;
  double minClearance = 50.0;   ///< d_min [m] of the band the path was planned in
  double maxClearance = 120.0;  ///< d_max [m]
  double homeHeight = 0.0;      ///< terrain height below the start centre [m, DEM datum]: QGC's home
  double cruiseSpeed = 15.0;    ///< [m/s], written into the QGroundControl plan
  std::string source;           ///< the DEM's file name, for labels
  /// The mission's waypoints along `path` (bandSafeWaypoints or chordWaypoints), and the
  /// tolerance they were made with [m] (a label).
  std::vector<PathSample> waypoints;
  double waypointTolerance = 0.0;
};

/// CSV with the header row `s,x,y,z,heading,curvature,flight_path_angle,segment` and one row per
/// samplePath(path, step) sample: s, x, y, z [m] in the DEM's CRS and vertical datum, heading
/// [rad] from east counter-clockwise in [-pi, pi), curvature [1/m] (+ left), flight-path angle
/// [rad] (+ climbing), segment index. Same errors as samplePath.
std::string pathCsv(const FlightPath& path, double step);

/// GeoJSON (RFC 7946: WGS 84, [longitude, latitude, height]) FeatureCollection: the path as a 3D
/// LineString sampled every `step` metres, and the start and goal circles as closed 3D
/// LineStrings, each with properties (length, limits, band, CRS and height reference labels).
/// RFC 7946 heights are ellipsoidal: only a kEllipsoid transform writes strictly conforming
/// heights; the others are labelled in every feature's `height_reference` and `height_datum`.
std::string pathGeoJson(const MissionDescription& mission, const GeodeticTransform& transform, double step);

/// KML 2.2 document with the path and both circles as LineStrings in altitudeMode absolute (a 3D
/// track in Google Earth, which reads absolute altitudes as above mean sea level, EGM96); the
/// height reference is written into the document description.
std::string pathKml(const MissionDescription& mission, const GeodeticTransform& transform, double step);

/// QGroundControl plan (JSON, fileType "Plan", mission version 2, fixed wing): the mission's
/// waypoints as MAV_CMD_NAV_WAYPOINT items, then MAV_CMD_NAV_LOITER_UNLIM at the goal centre with
/// radius + for clockwise (MAVLink's sign); all in MAV_FRAME_GLOBAL (AMSL) with QGC altitude mode
/// "absolute", heights from `transform`. Throws InvalidArgumentError with fewer than 2 waypoints.
std::string qgcPlan(const MissionDescription& mission, const GeodeticTransform& transform);

/// The same mission as a plain MAVLink waypoint list ("QGC WPL 110", tab separated, item 0 is the
/// home position), as read by QGroundControl, Mission Planner and MAVProxy.
std::string mavlinkWaypointList(const MissionDescription& mission, const GeodeticTransform& transform);

/// One QGroundControl plan for legs flown one after the other (as `stp serve`'s "Continue from the
/// goal" makes them): each leg's items as qgcPlan writes them, in order, so every intermediate goal
/// is a MAV_CMD_NAV_LOITER_UNLIM on which the aircraft circles safely until the operator advances
/// the mission to the next leg's first waypoint. Home, cruise speed and labels are the first leg's;
/// one leg gives qgcPlan's file. Throws InvalidArgumentError for no legs, a leg with fewer than 2
/// waypoints, or a leg whose start is not the previous leg's goal loiter (same centre, altitude,
/// radius and direction).
std::string qgcPlanOfLegs(const std::vector<MissionDescription>& legs, const GeodeticTransform& transform);

/// The same legs as one MAVLink waypoint list (mavlinkWaypointList's format; one leg gives its file).
std::string mavlinkWaypointListOfLegs(const std::vector<MissionDescription>& legs,
                                      const GeodeticTransform& transform);

/// The MAVLink loiter radius [m] of a loiter: + clockwise, - counter-clockwise.
inline double mavlinkLoiterRadius(const Loiter& loiter) {
  return loiter.direction == LoiterDirection::kClockwise ? loiter.radius : -loiter.radius;
}

/// Writes `text` to `path` (replacing it). Throws IoError when the file cannot be written.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace stp
