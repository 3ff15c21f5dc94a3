#pragma once

#include <string>
#include <vector>

#include "stp/sim/FlightSimulation.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp {

/// A simulated flight as CSV, one row per sample (FlightLog::samples), with the header row
/// `time,x,y,z,ref_x,ref_y,ref_z,arc_length,on_goal_loiter,cross_track,vertical_error,bank,
/// bank_command,airspeed,climb_rate,wind_x,wind_y,wind_z,margin_to_min_surface,margin_to_max_surface`.
/// Units: s, m (positions in the DEM's CRS and heights in its vertical datum), rad, m/s; the
/// errors are signed as in FlightSample (cross-track + left, vertical + above the path), the wind
/// is the air's velocity (where it blows towards). The margins are z - D- and D+ - z of `band`,
/// the unshrunk band (negative: outside), empty where the terrain under the aircraft is unknown.
/// Positions to 0.1 mm, angles to 1e-7 rad.
std::string flightCsv(const std::vector<FlightSample>& samples, const SafetyMap& band);

}  // namespace stp
