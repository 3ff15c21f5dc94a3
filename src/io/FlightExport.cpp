#include "stp/io/FlightExport.hpp"

#include <optional>

#include "ExportDetail.hpp"

namespace stp {

namespace {

std::string optionalMetres(const std::optional<double>& value) {
  return value ? detail::format("%.4f", *value) : std::string();
}

}  // namespace

std::string flightCsv(const std::vector<FlightSample>& samples, const SafetyMap& band) {
  std::string text =
      "time,x,y,z,ref_x,ref_y,ref_z,arc_length,on_goal_loiter,cross_track,vertical_error,bank,bank_command,"
      "airspeed,climb_rate,wind_x,wind_y,wind_z,margin_to_min_surface,margin_to_max_surface\n";
  for (const FlightSample& s : samples) {
    const Eigen::Vector3d& p = s.position;
    const std::optional<double> lower = band.tryMinSurface(p.x(), p.y());
    const std::optional<double> upper = band.tryMaxSurface(p.x(), p.y());
    text += detail::format(
        "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%.4f,%.4f,%.7f,%.7f,%.4f,%.4f,%.4f,%.4f,%.4f,", s.time,
        p.x(), p.y(), p.z(), s.reference.x(), s.reference.y(), s.reference.z(), s.arcLength,
        s.onGoalLoiter ? 1 : 0, s.crossTrackError, s.verticalError, s.bank, s.bankCommand, s.airspeed,
        s.climbRate, s.wind.x(), s.wind.y(), s.wind.z());
    text += optionalMetres(lower ? std::optional<double>(p.z() - *lower) : std::nullopt) + "," +
            optionalMetres(upper ? std::optional<double>(*upper - p.z()) : std::nullopt) + "\n";
  }
  return text;
}

}  // namespace stp
