#include "stp/ompl/DubinsAirplaneStateSpace.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplanePlan.hpp"

namespace stp {
namespace {

namespace ob = ompl::base;

std::atomic<std::uint64_t> nextSpaceId{1};

// The last ordered pair this thread asked any space about. Keyed by the space's id (never
// reused) and the exact normalised values, so a stale entry can never answer another query.
// distance() mostly needs no path (its length has a closed form), so the length and the path
// are filled on demand; where distance() had to build the plan (the expensive medium searches)
// the path reuses it, and a path's plan carries the length (DubinsAirplanePlan::distance).
struct PairCache {
  std::uint64_t owner = 0;
  double key[8] = {};
  double length = 0.0;      // distance(), always known for the pair
  DubinsAirplanePlan plan;  // where built (pieceCount > 0): by distance() for a 1D search, or for the path
  bool hasPath = false;
  DubinsAirplaneSolution solution;
};
thread_local PairCache tPairCache;

void fillKey(double* key, const DubinsState& a, const DubinsState& b) {
  key[0] = a.x;
  key[1] = a.y;
  key[2] = a.z;
  key[3] = a.heading;
  key[4] = b.x;
  key[5] = b.y;
  key[6] = b.z;
  key[7] = b.heading;
}

bool sameKey(const double* key, const DubinsState& a, const DubinsState& b) {
  return key[0] == a.x && key[1] == a.y && key[2] == a.z && key[3] == a.heading && key[4] == b.x &&
         key[5] == b.y && key[6] == b.z && key[7] == b.heading;
}

PositionBox checkedBox(const PositionBox& box) {
  const double v[6] = {box.minX, box.maxX, box.minY, box.maxY, box.minZ, box.maxZ};
  for (double x : v) {
    if (!std::isfinite(x)) throw InvalidArgumentError("DubinsAirplaneStateSpace: box bound is not finite");
  }
  if (!(box.minX < box.maxX) || !(box.minY < box.maxY) || !(box.minZ < box.maxZ)) {
    throw InvalidArgumentError("DubinsAirplaneStateSpace: box needs min < max on x, y and z");
  }
  return box;
}

}  // namespace

void DubinsAirplaneStateSpace::StateType::setHeading(double heading) {
  as<ob::SO2StateSpace::StateType>(1)->value = std::isfinite(heading) ? normalizeHeading(heading) : heading;
}

void DubinsAirplaneStateSpace::StateType::set(const DubinsState& s) {
  setX(s.x);
  setY(s.y);
  setZ(s.z);
  setHeading(s.heading);
}

DubinsAirplaneStateSpace::DubinsAirplaneStateSpace(const DubinsAirplaneLimits& limits, const PositionBox& box,
                                                   MediumAltitudeMode mediumMode)
    : airplane_(limits, mediumMode), box_(checkedBox(box)), id_(nextSpaceId.fetch_add(1)) {
  setName("DubinsAirplane" + getName());
  auto position = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  bounds.setLow(0, box_.minX);
  bounds.setHigh(0, box_.maxX);
  bounds.setLow(1, box_.minY);
  bounds.setHigh(1, box_.maxY);
  bounds.setLow(2, box_.minZ);
  bounds.setHigh(2, box_.maxZ);
  position->setBounds(bounds);
  addSubspace(position, 1.0);
  addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  lock();
}

ob::State* DubinsAirplaneStateSpace::allocState() const {
  auto* state = new StateType();
  allocStateComponents(state);
  return state;
}

void DubinsAirplaneStateSpace::freeState(ob::State* state) const { CompoundStateSpace::freeState(state); }

DubinsState DubinsAirplaneStateSpace::toDubinsState(const ob::State* state) {
  const auto* s = state->as<StateType>();
  const DubinsState d{s->getX(), s->getY(), s->getZ(), s->getHeading()};
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || !std::isfinite(d.heading)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "DubinsAirplaneStateSpace: state (" << d.x << ", " << d.y << ", " << d.z << ", " << d.heading
        << ") is not finite";
    throw InvalidArgumentError(msg.str());
  }
  return {d.x, d.y, d.z, normalizeHeading(d.heading)};
}

double DubinsAirplaneStateSpace::distance(const ob::State* state1, const ob::State* state2) const {
  const DubinsState a = toDubinsState(state1), b = toDubinsState(state2);
  if (!caching_) return airplane_.distance(a, b);
  PairCache& cache = tPairCache;
  const bool hit = cache.owner == id_ && sameKey(cache.key, a, b);
  if (hit) return cache.length;
  cache.owner = 0;  // stays invalid if distance() throws
  cache.length = airplane_.distance(a, b, &cache.plan);
  cache.hasPath = false;
  fillKey(cache.key, a, b);
  cache.owner = id_;
  return cache.length;
}

const DubinsPath& DubinsAirplaneStateSpace::pathBetween(const ob::State* from, const ob::State* to) const {
  const DubinsState a = toDubinsState(from), b = toDubinsState(to);
  PairCache& cache = tPairCache;
  const bool hit = caching_ && cache.owner == id_ && sameKey(cache.key, a, b);
  if (hit && cache.hasPath) return cache.solution.path;
  cache.owner = 0;
  if (!hit || cache.plan.pieceCount == 0) cache.plan = airplane_.plan(a, b);
  cache.solution = airplane_.pathOf(cache.plan, a, b);
  cache.hasPath = true;
  cache.length = cache.plan.distance;
  fillKey(cache.key, a, b);
  cache.owner = id_;
  return cache.solution.path;
}

DubinsPath DubinsAirplaneStateSpace::path(const ob::State* from, const ob::State* to) const {
  return pathBetween(from, to);
}

void DubinsAirplaneStateSpace::interpolate(const ob::State* from, const ob::State* to, double t,
                                           ob::State* state) const {
  if (!std::isfinite(t)) throw InvalidArgumentError("DubinsAirplaneStateSpace::interpolate: t is not finite");
  const DubinsPath& p = pathBetween(from, to);
  const double s = std::clamp(t, 0.0, 1.0) * p.length();
  state->as<StateType>()->set(t >= 1.0 ? p.endState() : p.stateAt(s));
}

unsigned int DubinsAirplaneStateSpace::validSegmentCount(const ob::State* state1,
                                                         const ob::State* state2) const {
  const double segments = std::ceil(distance(state1, state2) / longestValidSegment_);
  const double cap =
      static_cast<double>(std::numeric_limits<unsigned int>::max() / longestValidSegmentCountFactor_);
  return longestValidSegmentCountFactor_ * static_cast<unsigned int>(std::min(segments, cap));
}

double DubinsAirplaneStateSpace::getMaximumExtent() const {
  // Planar: an LSL word always exists and is at most the centre distance plus two turns;
  // horizontal length at most that plus a loop, or L* for a steep climb; 3D <= horizontal + |dz|.
  const DubinsAirplaneLimits& l = airplane_.limits();
  const double r = l.turnRadius;
  const double diag = std::hypot(box_.maxX - box_.minX, box_.maxY - box_.minY);
  const double dz = box_.maxZ - box_.minZ;
  const double planar = diag + 2.0 * r + 2.0 * kTwoPi * r;
  const double steepest = std::min(std::tan(l.maxClimbAngle), std::tan(l.maxDescentAngle));
  return std::max(planar + kTwoPi * r, dz / steepest) + dz;
}

void DubinsAirplaneStateSpace::enforceBounds(ob::State* state) const {
  CompoundStateSpace::enforceBounds(state);
  auto* s = state->as<StateType>();
  s->setHeading(s->getHeading());
}

bool DubinsAirplaneStateSpace::satisfiesBounds(const ob::State* state) const {
  const auto* s = state->as<StateType>();
  const double h = s->getHeading();
  return s->getX() >= box_.minX && s->getX() <= box_.maxX && s->getY() >= box_.minY &&
         s->getY() <= box_.maxY && s->getZ() >= box_.minZ && s->getZ() <= box_.maxZ && h >= -kPi && h <= kPi;
}

void DubinsAirplaneStateSpace::setLongestValidSegmentLength(double metres) {
  if (!std::isfinite(metres) || !(metres > 0.0)) {
    throw InvalidArgumentError("DubinsAirplaneStateSpace: segment length must be finite and > 0 m");
  }
  requestedSegmentLength_ = metres;
  longestValidSegment_ = metres;
  longestValidSegmentFraction_ = metres / getMaximumExtent();
}

void DubinsAirplaneStateSpace::setup() {
  CompoundStateSpace::setup();
  if (requestedSegmentLength_ > 0.0) setLongestValidSegmentLength(requestedSegmentLength_);
}

void DubinsAirplaneStateSpace::sanityChecks() const {
  const double zero = std::numeric_limits<double>::epsilon();
  const double eps = 1e-9;
  const auto flags = ~static_cast<unsigned int>(STATESPACE_INTERPOLATION | STATESPACE_TRIANGLE_INEQUALITY |
                                                STATESPACE_DISTANCE_BOUND | STATESPACE_DISTANCE_SYMMETRIC);
  StateSpace::sanityChecks(zero, eps, flags);
}

}  // namespace stp
