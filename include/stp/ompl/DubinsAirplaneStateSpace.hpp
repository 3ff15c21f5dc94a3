#pragma once

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <cstdint>

#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/dubins/DubinsPath.hpp"
#include "stp/dubins/DubinsState.hpp"

namespace stp {

/// Axis-aligned box of the map frame (Heading.hpp) that bounds the sampled positions [m].
struct PositionBox {
  double minX = 0.0;
  double maxX = 0.0;
  double minY = 0.0;
  double maxY = 0.0;
  double minZ = 0.0;
  double maxZ = 0.0;
};

/// The Dubins airplane state space of the paper (Sec. V-B) for OMPL 1.5: states (x, y, z,
/// heading) in the map frame [m, rad]; distance() is the length [m] of the shortest Dubins
/// airplane path (DubinsAirplane, a quasi-metric: not symmetric, no triangle inequality used)
/// and interpolate() flies that same path.
///
/// Domain edges: headings are normalised to [-pi, pi) wherever they are read or written
/// (+pi, -pi and values outside are accepted). A NaN or infinite coordinate or heading makes
/// distance(), interpolate() and validSegmentCount() throw stp::InvalidArgumentError: the
/// exception leaves the planner's solve() call, so a corrupted state fails the query instead of
/// becoming an infinite distance that silently skips collision checking.
///
/// validSegmentCount() follows the Dubins airplane length, not the straight-line distance, so
/// motion validators check a loop as densely as a straight.
///
/// Nearest neighbours: use stp::NearestNeighborsDubins (exact and fast, needs no metric) or
/// ompl::NearestNeighborsLinear (exact, slow), e.g.
/// planner->setNearestNeighbors<stp::NearestNeighborsDubins>(); OMPL's default for a
/// non-metric space is NearestNeighborsSqrtApprox (approximate); GNAT assumes the triangle
/// inequality and must not be used.
///
/// The last ordered pair's length and path are cached per thread, each computed when first
/// asked for: repeated distance() calls and all interpolate() calls on one pair share one
/// solve (measured in benchmarks/dubins_benchmark; a 64-entry cache was tried and gave RRT* no
/// measurable gain in iterations per second).
class DubinsAirplaneStateSpace : public ompl::base::CompoundStateSpace {
 public:
  /// A state: RealVector(3) position + SO2 heading.
  class StateType : public ompl::base::CompoundStateSpace::StateType {
   public:
    double getX() const { return as<ompl::base::RealVectorStateSpace::StateType>(0)->values[0]; }
    double getY() const { return as<ompl::base::RealVectorStateSpace::StateType>(0)->values[1]; }
    double getZ() const { return as<ompl::base::RealVectorStateSpace::StateType>(0)->values[2]; }
    /// Heading [rad] as stored (normalised by the space whenever it writes it).
    double getHeading() const { return as<ompl::base::SO2StateSpace::StateType>(1)->value; }
    void setX(double x) { as<ompl::base::RealVectorStateSpace::StateType>(0)->values[0] = x; }
    void setY(double y) { as<ompl::base::RealVectorStateSpace::StateType>(0)->values[1] = y; }
    void setZ(double z) { as<ompl::base::RealVectorStateSpace::StateType>(0)->values[2] = z; }
    /// Stores the heading normalised to [-pi, pi).
    void setHeading(double heading);
    void set(const DubinsState& s);
  };

  /// Throws InvalidArgumentError for invalid limits (see DubinsAirplane) or a box that is not
  /// finite with min < max on every axis.
  DubinsAirplaneStateSpace(const DubinsAirplaneLimits& limits, const PositionBox& box,
                           MediumAltitudeMode mediumMode = MediumAltitudeMode::kOptimal);

  const DubinsAirplane& airplane() const { return airplane_; }
  const PositionBox& box() const { return box_; }

  /// The state as a DubinsState (heading normalised). Throws InvalidArgumentError when a value
  /// is not finite.
  static DubinsState toDubinsState(const ompl::base::State* state);

  /// The Dubins airplane path from `from` to `to` (what interpolate() flies).
  DubinsPath path(const ompl::base::State* from, const ompl::base::State* to) const;

  /// Sets the collision-check spacing [m] of path length: validSegmentCount() =
  /// ceil(length / spacing). Before or after setup(); throws InvalidArgumentError unless
  /// finite and > 0. Without it OMPL's fraction of getMaximumExtent() applies.
  void setLongestValidSegmentLength(double metres);
  double getLongestValidSegmentLength() const override { return longestValidSegment_; }

  /// Turns the per-thread pair cache on or off (on by default; off only for measurements).
  void setPathCaching(bool enabled) { caching_ = enabled; }

  double distance(const ompl::base::State* state1, const ompl::base::State* state2) const override;
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                   ompl::base::State* state) const override;
  unsigned int validSegmentCount(const ompl::base::State* state1,
                                 const ompl::base::State* state2) const override;
  bool isMetricSpace() const override { return false; }
  bool hasSymmetricDistance() const override { return false; }
  bool hasSymmetricInterpolate() const override { return false; }
  /// An upper bound of distance() between two states in the box [m].
  double getMaximumExtent() const override;
  /// Clamps the position into the box and normalises the heading.
  void enforceBounds(ompl::base::State* state) const override;
  /// Position inside the box, heading finite in [-pi, pi].
  bool satisfiesBounds(const ompl::base::State* state) const override;
  /// OMPL's checks except those a quasi-metric cannot pass (symmetry, triangle inequality,
  /// interpolation proportional to distance, distance bounded by the extent of the components).
  void sanityChecks() const override;
  void setup() override;
  ompl::base::State* allocState() const override;
  void freeState(ompl::base::State* state) const override;

 private:
  // The path between two states, from the per-thread cache when it holds this ordered pair.
  const DubinsPath& pathBetween(const ompl::base::State* from, const ompl::base::State* to) const;

  DubinsAirplane airplane_;
  PositionBox box_;
  std::uint64_t id_;
  bool caching_ = true;
  double requestedSegmentLength_ = 0.0;  // [m]; 0 = use OMPL's fraction of the extent
};

}  // namespace stp
