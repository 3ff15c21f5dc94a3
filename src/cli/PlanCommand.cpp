#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "../util/JsonWriter.hpp"
#include "Commands.hpp"
#include "stp/Heading.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/planner/SafePlanner.hpp"

namespace stp::cli {
namespace {

struct CentreArg {
  double x = 0.0;
  double y = 0.0;
  LoiterDirection direction = LoiterDirection::kCounterClockwise;
};

/// "X,Y" or "X,Y,cw|ccw" [m].
CentreArg parseCentre(const std::string& text, const std::string& what) {
  CentreArg centre;
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, ',')) parts.push_back(part);
  if (parts.size() < 2 || parts.size() > 3)
    throw UsageError(what + " expects X,Y or X,Y,cw|ccw, got '" + text + "'");
  centre.x = ParsedArgs::parseNumber(parts[0], what + " X");
  centre.y = ParsedArgs::parseNumber(parts[1], what + " Y");
  if (parts.size() == 3) {
    if (parts[2] == "cw") {
      centre.direction = LoiterDirection::kClockwise;
    } else if (parts[2] != "ccw") {
      throw UsageError(what + ": the direction must be cw or ccw, got '" + parts[2] + "'");
    }
  }
  return centre;
}

Loiter loiterFor(const SafePlanner& planner, CentreArg c, bool relative, bool snap) {
  if (relative) {
    c.x += planner.map().geometry().centreX();
    c.y += planner.map().geometry().centreY();
  }
  try {
    return planner.makeLoiter(c.x, c.y, c.direction);
  } catch (const LoiterPlacementError& e) {
    if (snap && e.nearestValid()) return *e.nearestValid();
    throw;
  }
}

int runPlan(const ParsedArgs& args) {
  if (args.positional().size() != 1) throw UsageError("expected exactly one DEM file");
  const auto startText = args.text("start");
  const auto goalText = args.text("goal");
  if (!startText || !goalText) throw UsageError("--start X,Y[,cw|ccw] and --goal X,Y are required");
  const CentreArg startArg = parseCentre(*startText, "--start");
  const CentreArg goalArg = parseCentre(*goalText, "--goal");

  SurfaceParameters surfaces;
  surfaces.minClearance = args.number("min-clearance", surfaces.minClearance);
  surfaces.maxClearance = args.number("max-clearance", surfaces.maxClearance);
  surfaces.loiterRadius = args.number("loiter-radius", surfaces.loiterRadius);
  DubinsAirplaneLimits limits;
  limits.turnRadius = args.number("turn-radius", surfaces.loiterRadius);
  limits.maxClimbAngle = args.number("climb-deg", 8.6) * kPi / 180.0;
  limits.maxDescentAngle = args.number("descent-deg", 8.6) * kPi / 180.0;
  PlannerOptions options;
  options.planner = args.text("planner", options.planner);
  options.seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0, 1LL << 62));
  PlanBudget budget;
  budget.seconds = args.number("budget", 5.0);

  const ElevationGrid dem = readElevationGrid(args.positional().front());
  auto map = std::make_shared<const SafetyMap>(dem, surfaces);
  const SafePlanner planner(map, limits, options);
  const bool relative = args.has("relative");
  const bool snap = args.has("snap");
  const Loiter start = loiterFor(planner, startArg, relative, snap);
  const Loiter goal = loiterFor(planner, goalArg, relative, snap);
  const PlanResult result = planner.plan(start, goal, budget);

  if (args.has("json")) {
    util::JsonWriter json;
    json.beginObject();
    json.key("status").value(toString(result.status));
    json.key("message").value(result.diagnostics.message);
    json.key("planner").value(result.planner);
    json.key("start").beginObject().key("x").value(start.centreX).key("y").value(start.centreY);
    json.key("altitude").value(start.altitude).key("direction").value(toString(start.direction)).endObject();
    json.key("goal").beginObject().key("x").value(result.goal.centreX).key("y").value(result.goal.centreY);
    json.key("altitude").value(result.goal.altitude).key("direction").value(toString(result.goal.direction));
    json.endObject();
    json.key("length_m").value(result.length);
    json.key("time_to_first_solution_s").value(result.timeToFirstSolution.value_or(std::nan("")));
    json.key("planning_time_s").value(result.planningTime);
    json.key("iterations").value(result.iterations);
    if (result.solved()) {
      json.key("min_margin_to_min_surface_m").value(result.audit.minLowerMargin);
      json.key("min_margin_to_max_surface_m").value(result.audit.minUpperMargin);
    }
    json.endObject();
    std::cout << json.str() << "\n";
  } else {
    std::ostringstream out;
    out << std::fixed << std::setprecision(1);
    out << "start loiter: (" << start.centreX << ", " << start.centreY << ") at " << start.altitude << " m, "
        << toString(start.direction) << "\n";
    out << "goal loiter:  (" << result.goal.centreX << ", " << result.goal.centreY << ") at "
        << result.goal.altitude << " m, " << toString(result.goal.direction) << "\n";
    out << "status:       " << toString(result.status) << " (" << result.diagnostics.message << ")\n";
    if (result.solved()) {
      out << "length:       " << result.length << " m\n";
      out << std::setprecision(3) << "first path:   " << result.timeToFirstSolution.value_or(0.0)
          << " s; planned " << result.planningTime << " s, " << result.iterations << " iterations ("
          << result.planner << ")\n";
      out << std::setprecision(1) << "margin:       >= " << result.audit.minLowerMargin
          << " m above D-, >= " << result.audit.minUpperMargin << " m below D+ (audited every 1 m)\n";
    }
    std::cout << out.str();
  }
  return result.solved() ? kExitOk : kExitNoSolution;
}

}  // namespace

Command planCommand() {
  return {"plan",
          "plan a safe path between two loiter circles",
          "stp plan DEM --start X,Y[,cw|ccw] --goal X,Y [options]",
          {{"start", "X,Y[,DIR]", "start loiter centre [m, DEM CRS] and direction (ccw default)"},
           {"goal", "X,Y", "goal loiter centre [m, DEM CRS]; either direction may be joined"},
           {"relative", "", "--start/--goal are offsets from the map centre [m]"},
           {"snap", "", "use the nearest valid loiter centre when a centre is not valid"},
           {"budget", "SECONDS", "planning time (default 5)"},
           {"seed", "N", "random seed (default 1)"},
           {"planner", "NAME", "rrtstar (default) or rrt"},
           {"min-clearance", "M", "minimum distance to terrain (default 50)"},
           {"max-clearance", "M", "maximum distance to terrain (default 120)"},
           {"loiter-radius", "M", "loiter circle radius (default 66.67)"},
           {"turn-radius", "M", "minimum turn radius (default: the loiter radius)"},
           {"climb-deg", "DEG", "steepest climb (default 8.6)"},
           {"descent-deg", "DEG", "steepest descent (default 8.6)"},
           {"json", "", "print a machine-readable JSON summary"}},
          &runPlan};
}

}  // namespace stp::cli
