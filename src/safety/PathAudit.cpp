#include "stp/safety/PathAudit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace stp {
namespace {

constexpr std::size_t kMaxReportedViolations = 10;
constexpr double kJoinTolerance = 1e-6;     // [m]
constexpr double kHeadingTolerance = 1e-9;  // [rad]
constexpr double kLimitSlack = 1e-12;       // relative rounding on curvature and angles

class Auditor {
 public:
  Auditor(const SafetyMap& map, AuditReport& report) : map_(map), report_(report) {}

  void violation(const std::string& what) {
    report_.passed = false;
    if (report_.violations.size() < kMaxReportedViolations) report_.violations.push_back(what);
  }

  /// One band check at (x, y, z); `where()` names the place for the report (called only for a
  /// violation: formatting a label per sample cost more than the check itself).
  template <typename Where>
  void checkBand(const DubinsState& s, const Where& where) {
    ++report_.samples;
    const auto lower = map_.tryMinSurface(s.x, s.y);
    const auto upper = map_.tryMaxSurface(s.x, s.y);
    if (!lower || !upper) {
      violation(where() + ": off the map or over unknown terrain at " + point(s));
      return;
    }
    report_.minLowerMargin = std::min(report_.minLowerMargin, s.z - *lower);
    report_.minUpperMargin = std::min(report_.minUpperMargin, *upper - s.z);
    if (!(s.z > *lower)) violation(where() + ": below D- (" + number(*lower) + " m) at " + point(s));
    if (!(s.z < *upper)) violation(where() + ": above D+ (" + number(*upper) + " m) at " + point(s));
  }

  void checkOnLoiter(const DubinsState& s, const Loiter& loiter, const std::string& which) {
    const double radial = std::hypot(s.x - loiter.centreX, s.y - loiter.centreY);
    if (!(std::abs(radial - loiter.radius) <= kJoinTolerance)) {
      violation(which + " state is " + number(radial) + " m from the circle centre, not " +
                number(loiter.radius));
      return;
    }
    if (!(std::abs(s.z - loiter.altitude) <= kJoinTolerance)) {
      violation(which + " state altitude " + number(s.z) + " m is not the loiter altitude " +
                number(loiter.altitude) + " m");
    }
    const DubinsState expected = loiter.stateAt(loiter.angleOf(s.x, s.y));
    if (!(std::abs(normalizeHeading(s.heading - expected.heading)) <= 1e3 * kHeadingTolerance)) {
      violation(which + " state heading is not tangent to the circle in its direction");
    }
  }

  void checkCircle(const Loiter& loiter, double spacing, const std::string& which) {
    const auto n = static_cast<std::size_t>(std::ceil(kTwoPi * loiter.radius / spacing));
    for (std::size_t i = 0; i < std::max<std::size_t>(n, 8); ++i) {
      checkBand(
          loiter.stateAt(kTwoPi * static_cast<double>(i) / static_cast<double>(std::max<std::size_t>(n, 8))),
          [&] { return which + " loiter"; });
    }
  }

  static std::string number(double v) {
    std::ostringstream out;
    out.precision(10);
    out << v;
    return out.str();
  }
  static std::string point(const DubinsState& s) {
    return "(" + number(s.x) + ", " + number(s.y) + ", " + number(s.z) + ")";
  }

 private:
  const SafetyMap& map_;
  AuditReport& report_;
};

/// The audit; exactly one of startLoiter and startState is given.
AuditReport auditPath(const FlightPath& path, const Loiter* startLoiter, const DubinsState* startState,
                      const Loiter& goal, const SafetyMap& map, const DubinsAirplaneLimits& limits,
                      double spacing) {
  if (!std::isfinite(spacing) || spacing <= 0.0) {
    throw InvalidArgumentError("auditFlightPath: spacing must be finite and positive [m]");
  }
  AuditReport report;
  report.passed = true;
  report.minLowerMargin = std::numeric_limits<double>::infinity();
  report.minUpperMargin = std::numeric_limits<double>::infinity();
  Auditor audit(map, report);
  if (path.empty()) {
    audit.violation("the path is empty");
    report.minLowerMargin = 0.0;
    report.minUpperMargin = 0.0;
    return report;
  }

  const double maxCurvature = (1.0 + kLimitSlack) / limits.turnRadius;
  const std::vector<DubinsSegment>& segments = path.segments();
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const DubinsSegment& seg = segments[i];
    const std::string where = "segment " + std::to_string(i);
    if (!std::isfinite(seg.length) || seg.length < 0.0) audit.violation(where + ": bad length");
    if (!(std::abs(seg.curvature) <= maxCurvature)) {
      audit.violation(where + ": curvature " + Auditor::number(seg.curvature) + " 1/m exceeds 1/R");
    }
    if (!(seg.flightPathAngle <= limits.maxClimbAngle * (1.0 + kLimitSlack) &&
          seg.flightPathAngle >= -limits.maxDescentAngle * (1.0 + kLimitSlack))) {
      audit.violation(where + ": flight-path angle " + Auditor::number(seg.flightPathAngle) +
                      " rad outside the climb/descent limits");
    }
    if (i + 1 < segments.size()) {
      const DubinsState end = seg.stateAt(seg.length);
      const DubinsState& next = segments[i + 1].start;
      const double gap = std::sqrt((end.x - next.x) * (end.x - next.x) + (end.y - next.y) * (end.y - next.y) +
                                   (end.z - next.z) * (end.z - next.z));
      if (!(gap <= kJoinTolerance) ||
          !(std::abs(normalizeHeading(end.heading - next.heading)) <= 1e3 * kHeadingTolerance)) {
        audit.violation(where + ": does not join the next segment (gap " + Auditor::number(gap) + " m)");
      }
    }
    // Dense band samples, including both ends of every segment.
    const auto n = static_cast<std::size_t>(std::ceil(seg.length / spacing));
    for (std::size_t k = 0; k <= n; ++k) {
      const double s = n == 0 ? 0.0 : seg.length * static_cast<double>(k) / static_cast<double>(n);
      audit.checkBand(seg.stateAt(s),
                      [&] { return where + " at " + Auditor::number(path.segmentStart(i) + s) + " m"; });
    }
  }
  if (segments.empty()) audit.checkBand(path.startState(), [] { return std::string("the start state"); });

  if (startLoiter != nullptr) {
    audit.checkOnLoiter(path.startState(), *startLoiter, "start");
    audit.checkCircle(*startLoiter, spacing, "start");
  }
  if (startState != nullptr) {
    const DubinsState& a = path.startState();
    const double gap = std::sqrt((a.x - startState->x) * (a.x - startState->x) +
                                 (a.y - startState->y) * (a.y - startState->y) +
                                 (a.z - startState->z) * (a.z - startState->z));
    if (!(gap <= kJoinTolerance) ||
        !(std::abs(normalizeHeading(a.heading - startState->heading)) <= kHeadingTolerance)) {
      audit.violation("the path does not start at the given start state (" + Auditor::number(gap) +
                      " m away)");
    }
  }
  audit.checkOnLoiter(path.endState(), goal, "end");
  audit.checkCircle(goal, spacing, "goal");
  return report;
}

}  // namespace

AuditReport auditFlightPath(const FlightPath& path, const Loiter& start, const Loiter& goal,
                            const SafetyMap& map, const DubinsAirplaneLimits& limits, double spacing) {
  return auditPath(path, &start, nullptr, goal, map, limits, spacing);
}

AuditReport auditFlightPath(const FlightPath& path, const DubinsState& start, const Loiter& goal,
                            const SafetyMap& map, const DubinsAirplaneLimits& limits, double spacing) {
  return auditPath(path, nullptr, &start, goal, map, limits, spacing);
}

}  // namespace stp
