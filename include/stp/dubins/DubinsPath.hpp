#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "stp/dubins/DubinsSegment.hpp"
#include "stp/dubins/DubinsState.hpp"

namespace stp {

/// A 3D Dubins airplane path: an ordered list of segments with constant curvature and
/// flight-path angle (DubinsSegment), each starting where the previous one ends.
/// It is an exact value type (no polyline inside), small enough to copy (no heap).
/// Arc length s [m] runs from 0 at the start state to length() at the end state.
class DubinsPath {
 public:
  /// At most this many segments: a Dubins word (3) with a helix or an intermediate turn before
  /// or after it, or with a three-arc detour inside its straight (6).
  static constexpr std::size_t kMaxSegments = 6;

  /// An empty path at the origin (length 0).
  DubinsPath() = default;

  /// A zero-length path that stays at `state`.
  explicit DubinsPath(const DubinsState& state);

  /// Builds a path from `start` by chaining segments given by kind, 3D length [m], signed
  /// curvature [1/m] and flight-path angle [rad]; each segment's start state is the previous
  /// end state. Zero-length segments are dropped. The end state is `end` when given (its
  /// exact value, after checking that the chain reaches it within 1e-6 m and 1e-9 rad),
  /// otherwise the chained end. Throws InvalidArgumentError on non-finite or negative input,
  /// more than kMaxSegments segments, or a chain that misses `end`.
  struct SegmentSpec {
    DubinsSegmentKind kind;
    double length;
    double curvature;
    double flightPathAngle;
  };
  DubinsPath(const DubinsState& start, const SegmentSpec* specs, std::size_t count,
             const DubinsState* end = nullptr);

  /// 3D length [m]: the sum of the segment lengths.
  double length() const { return length_; }

  /// max |sin(flight-path angle)| over the segments: a bound of |dz/ds| along the path.
  double maxVerticalSlope() const {
    double worst = 0.0;
    for (const DubinsSegment& segment : *this)
      worst = std::max(worst, std::fabs(std::sin(segment.flightPathAngle)));
    return worst;
  }

  std::size_t segmentCount() const { return count_; }
  const DubinsSegment& segment(std::size_t i) const;
  const DubinsSegment* begin() const { return segments_.data(); }
  const DubinsSegment* end() const { return segments_.data() + count_; }

  const DubinsState& startState() const { return start_; }
  const DubinsState& endState() const { return end_; }

  /// Exact state at arc length s [m], 0 <= s <= length(); s = length() gives endState().
  /// Throws InvalidArgumentError for NaN or s outside [0, length()] (beyond 1e-9 m rounding).
  DubinsState stateAt(double s) const;

  /// Signed horizontal curvature [1/m] at s (paper Eq. 2; + = left). At a junction the
  /// segment that starts there is used. Same preconditions as stateAt.
  double curvatureAt(double s) const;

  /// Flight-path angle [rad] at s. Same preconditions as stateAt.
  double flightPathAngleAt(double s) const;

  /// Unit 3D tangent (dx/ds, dy/ds, dz/ds) at s. Same preconditions as stateAt.
  std::array<double, 3> tangentAt(double s) const;

  /// The part of this path between arc lengths s0 <= s1 [m], as a path of length s1 - s0.
  /// Throws InvalidArgumentError unless 0 <= s0 <= s1 <= length().
  DubinsPath subPath(double s0, double s1) const;

 private:
  // Index of the segment that contains s and the arc length within it.
  std::size_t locate(double s, double& local) const;
  double checkedArcLength(double s, const char* what) const;

  DubinsState start_;
  DubinsState end_;
  std::array<DubinsSegment, kMaxSegments> segments_{};
  std::size_t count_ = 0;
  double length_ = 0.0;
};

}  // namespace stp
