#include "stp/dubins/DubinsPath.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"

namespace stp {
namespace {

// Arc lengths this far beyond the end are rounding (e.g. t * length() with t = 1).
constexpr double kArcLengthSlack = 1e-9;
// The chained segments must reach the declared end state this closely.
constexpr double kEndPositionTolerance = 1e-6;
constexpr double kEndHeadingTolerance = 1e-9;

bool finiteState(const DubinsState& s) {
  return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) && std::isfinite(s.heading);
}

DubinsState normalized(DubinsState s) {
  s.heading = normalizeHeading(s.heading);
  return s;
}

}  // namespace

DubinsPath::DubinsPath(const DubinsState& state) {
  if (!finiteState(state)) throw InvalidArgumentError("DubinsPath: non-finite state");
  start_ = normalized(state);
  end_ = start_;
}

DubinsPath::DubinsPath(const DubinsState& start, const SegmentSpec* specs, std::size_t count,
                       const DubinsState* end) {
  if (!finiteState(start)) throw InvalidArgumentError("DubinsPath: non-finite start state");
  start_ = normalized(start);
  DubinsState cursor = start_;
  for (std::size_t i = 0; i < count; ++i) {
    const SegmentSpec& spec = specs[i];
    if (!std::isfinite(spec.length) || spec.length < 0.0 || !std::isfinite(spec.curvature) ||
        !std::isfinite(spec.flightPathAngle) || std::fabs(spec.flightPathAngle) >= kPi / 2.0) {
      throw InvalidArgumentError("DubinsPath: segment " + std::to_string(i) +
                                 " has a non-finite or negative length, curvature or angle");
    }
    if ((spec.kind == DubinsSegmentKind::kStraight) != (spec.curvature == 0.0)) {
      throw InvalidArgumentError("DubinsPath: segment " + std::to_string(i) +
                                 " kind does not match its curvature");
    }
    if (spec.length == 0.0) continue;
    if (count_ == kMaxSegments) throw InvalidArgumentError("DubinsPath: more than kMaxSegments segments");
    DubinsSegment& seg = segments_[count_++];
    seg.kind = spec.kind;
    seg.start = cursor;
    seg.length = spec.length;
    seg.curvature = spec.curvature;
    seg.flightPathAngle = spec.flightPathAngle;
    length_ += spec.length;
    cursor = seg.stateAt(seg.length);
  }
  if (end != nullptr) {
    if (!finiteState(*end)) throw InvalidArgumentError("DubinsPath: non-finite end state");
    const DubinsState goal = normalized(*end);
    const double dp =
        std::sqrt((cursor.x - goal.x) * (cursor.x - goal.x) + (cursor.y - goal.y) * (cursor.y - goal.y) +
                  (cursor.z - goal.z) * (cursor.z - goal.z));
    const double dh = std::fabs(normalizeHeading(cursor.heading - goal.heading));
    if (!(dp <= kEndPositionTolerance) || !(dh <= kEndHeadingTolerance)) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "DubinsPath: segments end " << dp << " m and " << dh << " rad from the declared end state";
      throw InvalidArgumentError(msg.str());
    }
    end_ = goal;
  } else {
    end_ = cursor;
  }
}

const DubinsSegment& DubinsPath::segment(std::size_t i) const {
  if (i >= count_) throw InvalidArgumentError("DubinsPath::segment: index out of range");
  return segments_[i];
}

double DubinsPath::checkedArcLength(double s, const char* what) const {
  if (!(s >= -kArcLengthSlack && s <= length_ + kArcLengthSlack)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "DubinsPath::" << what << ": arc length " << s << " m outside [0, " << length_ << "] m";
    throw InvalidArgumentError(msg.str());
  }
  return std::clamp(s, 0.0, length_);
}

std::size_t DubinsPath::locate(double s, double& local) const {
  double begin = 0.0;
  for (std::size_t i = 0; i + 1 < count_; ++i) {
    if (s < begin + segments_[i].length) {
      local = s - begin;
      return i;
    }
    begin += segments_[i].length;
  }
  local = std::min(s - begin, count_ == 0 ? 0.0 : segments_[count_ - 1].length);
  return count_ == 0 ? 0 : count_ - 1;
}

DubinsState DubinsPath::stateAt(double s) const {
  s = checkedArcLength(s, "stateAt");
  if (count_ == 0 || s >= length_) return end_;
  if (s <= 0.0) return start_;
  double local = 0.0;
  const std::size_t i = locate(s, local);
  return segments_[i].stateAt(local);
}

double DubinsPath::curvatureAt(double s) const {
  s = checkedArcLength(s, "curvatureAt");
  if (count_ == 0) return 0.0;
  double local = 0.0;
  return segments_[locate(s, local)].curvature;
}

double DubinsPath::flightPathAngleAt(double s) const {
  s = checkedArcLength(s, "flightPathAngleAt");
  if (count_ == 0) return 0.0;
  double local = 0.0;
  return segments_[locate(s, local)].flightPathAngle;
}

std::array<double, 3> DubinsPath::tangentAt(double s) const {
  s = checkedArcLength(s, "tangentAt");
  const DubinsState state = stateAt(s);
  const double gamma = flightPathAngleAt(s);
  return {std::cos(gamma) * std::cos(state.heading), std::cos(gamma) * std::sin(state.heading),
          std::sin(gamma)};
}

DubinsPath DubinsPath::subPath(double s0, double s1) const {
  if (!(s0 <= s1)) throw InvalidArgumentError("DubinsPath::subPath: needs s0 <= s1");
  s0 = checkedArcLength(s0, "subPath");
  s1 = checkedArcLength(s1, "subPath");
  const DubinsState from = stateAt(s0);
  std::array<SegmentSpec, kMaxSegments> specs{};
  std::size_t n = 0;
  double begin = 0.0;
  for (std::size_t i = 0; i < count_; ++i) {
    const DubinsSegment& seg = segments_[i];
    const double lo = std::max(s0, begin);
    const double hi = std::min(s1, begin + seg.length);
    if (hi > lo) specs[n++] = {seg.kind, hi - lo, seg.curvature, seg.flightPathAngle};
    begin += seg.length;
  }
  // A cut helix may no longer be whole turns; it stays a helix (same curvature, same role).
  const DubinsState to = stateAt(s1);
  return DubinsPath(from, specs.data(), n, &to);
}

}  // namespace stp
