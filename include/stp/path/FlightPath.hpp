#pragma once

#include <cstddef>
#include <vector>

#include "stp/Error.hpp"
#include "stp/dubins/DubinsPath.hpp"
#include "stp/dubins/DubinsSegment.hpp"
#include "stp/dubins/DubinsState.hpp"

namespace stp {

/// A whole flyable path: the Dubins airplane legs of a plan joined end to end, as one exact
/// sequence of constant-curvature, constant-angle segments (no polyline). Arc length s [m] is
/// the 3D length from the start state. This is what the planner hands out and what tracking,
/// exports and audits read.
class FlightPath {
 public:
  /// An empty path (no start state yet).
  FlightPath() = default;

  /// A zero-length path at `state`.
  explicit FlightPath(const DubinsState& state);

  /// The path made of exactly `segments` (kept bit for bit, in order) from `start` to `end`: what
  /// startState(), segments() and endState() of a FlightPath give, so a path written to a file is
  /// rebuilt identically (append() would re-chain the states and leave out short segments). The
  /// arc-length table is summed as append() sums it, so length() and segmentStart() are identical
  /// too. Throws InvalidArgumentError naming the segment unless: every value is finite; headings
  /// are normalised (normalizeHeading leaves them unchanged); every length is at least 1e-9 m (a
  /// FlightPath holds no shorter one); every |flight-path angle| is below pi/2; the kind matches
  /// the curvature (zero for a straight only, > 0 for a left arc, < 0 for a right arc); and each
  /// segment starts within 1e-5 m and 1e-8 rad of where the previous one ends (the first at
  /// `start`) and `end` is that close to where the last ends (or to `start` without segments).
  /// The join tolerance is ten times what append() admits across one join of two legs (1e-6 m and
  /// 1e-9 rad between a leg's declared end and its last segment, as much again between the path's
  /// end and the next leg's start).
  static FlightPath fromSegments(const DubinsState& start, std::vector<DubinsSegment> segments,
                                 const DubinsState& end);

  /// Appends a leg. The first leg sets the start state; every later leg must start where the path
  /// ends (within 1e-6 m and 1e-9 rad). Throws InvalidArgumentError otherwise. Segments shorter
  /// than 1e-9 m (rounding remnants of Dubins words) are left out.
  void append(const DubinsPath& leg);

  bool empty() const { return !hasStart_; }
  /// Total 3D length [m]: the sum of the segment lengths.
  double length() const { return starts_.empty() ? 0.0 : starts_.back() + segments_.back().length; }
  std::size_t segmentCount() const { return segments_.size(); }
  const std::vector<DubinsSegment>& segments() const { return segments_; }
  /// Arc length [m] at which segment i begins.
  double segmentStart(std::size_t i) const { return starts_.at(i); }

  /// Throws InvalidArgumentError on an empty path.
  const DubinsState& startState() const;
  const DubinsState& endState() const;

  /// The segment that contains arc length s: the one that starts at s at a junction; the last
  /// one at s = length(). Throws InvalidArgumentError for s outside [0, length()] (beyond 1e-9 m).
  std::size_t segmentIndexAt(double s) const;

  /// Exact state at arc length s [m] (same preconditions as segmentIndexAt).
  DubinsState stateAt(double s) const;
  /// Signed horizontal curvature [1/m] (+ left) and flight-path angle [rad] at s.
  double curvatureAt(double s) const;
  double flightPathAngleAt(double s) const;

  /// max |sin(flight-path angle)| over the segments: a bound of |dz/ds|.
  double maxVerticalSlope() const;

 private:
  double checked(double s) const;

  bool hasStart_ = false;
  DubinsState start_;
  DubinsState end_;
  std::vector<DubinsSegment> segments_;
  std::vector<double> starts_;
};

}  // namespace stp
