#include "stp/path/FlightPath.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"

namespace stp {
namespace {

constexpr double kJoinPositionTolerance = 1e-6;  // [m]
constexpr double kJoinHeadingTolerance = 1e-9;   // [rad]
constexpr double kArcLengthSlack = 1e-9;         // [m]
// Dubins words can carry arcs of 1e-11 m where a turn angle rounds to almost nothing; they are
// not flyable segments and would only confuse whatever works segment by segment (exports,
// curvature blending). Dropping one moves the joins by less than this.
constexpr double kNegligibleSegment = 1e-9;  // [m]

// A path rebuilt from its segments (fromSegments) joins within ten times append()'s tolerance.
constexpr double kRebuildPositionTolerance = 1e-5;  // [m]
constexpr double kRebuildHeadingTolerance = 1e-8;   // [rad]

bool finiteState(const DubinsState& s) {
  return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) && std::isfinite(s.heading);
}

bool normalizedHeading(double heading) { return normalizeHeading(heading) == heading; }

/// Empty when `b` lies within the rebuild tolerance of `a`, else how far it is.
std::string gapBetween(const DubinsState& a, const DubinsState& b) {
  const double gap =
      std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
  const double turn = std::abs(normalizeHeading(a.heading - b.heading));
  if (gap <= kRebuildPositionTolerance && turn <= kRebuildHeadingTolerance) return {};
  std::ostringstream message;
  message.precision(12);
  message << gap << " m and " << turn << " rad";
  return message.str();
}

[[noreturn]] void throwRebuild(const std::string& problem) {
  throw InvalidArgumentError("FlightPath::fromSegments: " + problem);
}

}  // namespace

FlightPath::FlightPath(const DubinsState& state) { append(DubinsPath(state)); }

FlightPath FlightPath::fromSegments(const DubinsState& start, std::vector<DubinsSegment> segments,
                                    const DubinsState& end) {
  if (!finiteState(start) || !normalizedHeading(start.heading))
    throwRebuild("the start state is not finite with a normalised heading");
  if (!finiteState(end) || !normalizedHeading(end.heading))
    throwRebuild("the end state is not finite with a normalised heading");
  DubinsState cursor = start;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const DubinsSegment& segment = segments[i];
    const std::string which = "segment " + std::to_string(i);
    if (!finiteState(segment.start) || !normalizedHeading(segment.start.heading))
      throwRebuild(which + ": the start state is not finite with a normalised heading");
    if (!std::isfinite(segment.length) || segment.length < kNegligibleSegment)
      throwRebuild(which + ": the length must be finite and at least 1e-9 m");
    if (!std::isfinite(segment.curvature)) throwRebuild(which + ": the curvature is not finite");
    if (!std::isfinite(segment.flightPathAngle) || !(std::abs(segment.flightPathAngle) < kPi / 2.0))
      throwRebuild(which + ": the flight-path angle must be finite and below pi/2 in magnitude");
    const bool kindMatches = segment.kind == DubinsSegmentKind::kStraight   ? segment.curvature == 0.0
                             : segment.kind == DubinsSegmentKind::kLeftArc  ? segment.curvature > 0.0
                             : segment.kind == DubinsSegmentKind::kRightArc ? segment.curvature < 0.0
                                                                            : segment.curvature != 0.0;
    if (!kindMatches) throwRebuild(which + ": the kind does not match the curvature");
    const std::string gap = gapBetween(cursor, segment.start);
    if (!gap.empty())
      throwRebuild(which + " starts " + gap + " away from where " +
                   (i == 0 ? std::string("the path starts") : "segment " + std::to_string(i - 1) + " ends"));
    cursor = segment.stateAt(segment.length);
  }
  const std::string gap = gapBetween(cursor, end);
  if (!gap.empty())
    throwRebuild("the end state lies " + gap + " away from where " +
                 (segments.empty() ? std::string("the path starts")
                                   : "segment " + std::to_string(segments.size() - 1) + " ends"));

  FlightPath path;
  path.hasStart_ = true;
  path.start_ = start;
  path.end_ = end;
  // The same sums, in the same order, as append() makes them.
  path.starts_.reserve(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i)
    path.starts_.push_back(i == 0 ? 0.0 : path.starts_.back() + segments[i - 1].length);
  path.segments_ = std::move(segments);
  return path;
}

void FlightPath::append(const DubinsPath& leg) {
  if (!hasStart_) {
    hasStart_ = true;
    start_ = leg.startState();
  } else {
    const DubinsState& a = end_;
    const DubinsState& b = leg.startState();
    const double gap =
        std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
    const double turn = std::abs(normalizeHeading(a.heading - b.heading));
    if (!(gap <= kJoinPositionTolerance) || !(turn <= kJoinHeadingTolerance)) {
      std::ostringstream message;
      message.precision(12);
      message << "FlightPath::append: the leg starts " << gap << " m and " << turn
              << " rad away from the path's end";
      throw InvalidArgumentError(message.str());
    }
  }
  for (const DubinsSegment& segment : leg) {
    if (segment.length < kNegligibleSegment) continue;
    starts_.push_back(length());
    segments_.push_back(segment);
  }
  end_ = leg.endState();
}

const DubinsState& FlightPath::startState() const {
  if (!hasStart_) throw InvalidArgumentError("FlightPath: the path is empty");
  return start_;
}

const DubinsState& FlightPath::endState() const {
  if (!hasStart_) throw InvalidArgumentError("FlightPath: the path is empty");
  return end_;
}

double FlightPath::checked(double s) const {
  if (!hasStart_) throw InvalidArgumentError("FlightPath: the path is empty");
  const double total = length();
  if (!(s >= -kArcLengthSlack && s <= total + kArcLengthSlack)) {
    std::ostringstream message;
    message.precision(17);
    message << "FlightPath: arc length " << s << " m outside [0, " << total << "] m";
    throw InvalidArgumentError(message.str());
  }
  return std::clamp(s, 0.0, total);
}

std::size_t FlightPath::segmentIndexAt(double s) const {
  s = checked(s);
  if (segments_.empty()) throw InvalidArgumentError("FlightPath: the path has no segments");
  // The last segment start <= s.
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), s);
  return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - starts_.begin()) - 1));
}

DubinsState FlightPath::stateAt(double s) const {
  s = checked(s);
  if (segments_.empty() || s >= length()) return end_;
  if (s <= 0.0) return start_;
  const std::size_t i = segmentIndexAt(s);
  return segments_[i].stateAt(std::min(s - starts_[i], segments_[i].length));
}

double FlightPath::curvatureAt(double s) const { return segments_[segmentIndexAt(s)].curvature; }

double FlightPath::flightPathAngleAt(double s) const { return segments_[segmentIndexAt(s)].flightPathAngle; }

double FlightPath::maxVerticalSlope() const {
  double worst = 0.0;
  for (const DubinsSegment& segment : segments_)
    worst = std::max(worst, std::abs(std::sin(segment.flightPathAngle)));
  return worst;
}

}  // namespace stp
