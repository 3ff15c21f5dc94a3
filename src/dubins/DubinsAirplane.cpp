#include "stp/dubins/DubinsAirplane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include "MediumAltitude.hpp"
#include "detail/DubinsWords.hpp"
#include "stp/Error.hpp"
#include "stp/Heading.hpp"

namespace stp {
namespace {

using PlanPiece = DubinsAirplanePlan::Piece;
using detail::UnitPose;
using detail::WordSolution;

// Above this many helix turns the altitude difference is not a flight, it is a typo.
constexpr double kMaxHelixTurns = 1e9;
// Coordinates beyond this [m] are not on Earth (its circumference is 4e7 m); rejecting them
// keeps every squared distance finite.
constexpr double kMaxCoordinate = 1e9;

[[noreturn]] __attribute__((noinline, cold)) void throwNotFinite(const DubinsState& s, const char* which) {
  std::ostringstream msg;
  msg.precision(17);
  msg << "DubinsAirplane: " << which << " state (" << s.x << ", " << s.y << ", " << s.z << ", " << s.heading
      << ") is not finite or beyond 1e9 m";
  throw InvalidArgumentError(msg.str());
}

[[noreturn]] __attribute__((noinline, cold)) void throwPieceCount(int count) {
  throw InvalidArgumentError("DubinsAirplane::pathOf: a plan has 0 to " +
                             std::to_string(DubinsAirplanePlan::kMaxPieces) + " pieces, this one " +
                             std::to_string(count));
}

// Inline: it runs twice per distance() call; the message is built out of line.
inline void requireFinite(const DubinsState& s, const char* which) {
  if (!(std::fabs(s.x) <= kMaxCoordinate) || !(std::fabs(s.y) <= kMaxCoordinate) ||
      !(std::fabs(s.z) <= kMaxCoordinate) || !std::isfinite(s.heading)) {
    throwNotFinite(s, which);
  }
}

// The planar problem of a pair of states in units of R, relative to the start so that large
// map coordinates keep their precision, with its shortest word (solved or not).
struct PlanarProblem {
  UnitPose a;
  UnitPose b;
  detail::ShortestLength shortest;
};

// `invRadius` (1 / R) by reference: read from the airplane where it is used, not kept live
// across the calls inside, which costs spills on this hot path.
PlanarProblem planarProblem(const DubinsState& from, const DubinsState& to, const double& invRadius,
                            PlanarWordSearch wordSearch) {
  requireFinite(from, "start");
  requireFinite(to, "goal");
  const UnitPose a = detail::makeUnitPose(0.0, 0.0, from.heading);
  const UnitPose b =
      detail::makeUnitPose((to.x - from.x) * invRadius, (to.y - from.y) * invRadius, to.heading);
  // Built in place (no zeroing, no copy): this runs once per distance() call.
  if (wordSearch == PlanarWordSearch::kClassified) return {a, b, detail::shortestLengthClassified(a, b)};
  const WordSolution w = detail::shortestWordExhaustive(a, b);
  return {a, b, {w.length(), w.word, true, w.p, w}};
}

// L* = |dz| / tan(limit) [R], the horizontal length a climb or descent of dz [m] needs.
double horizontalNeeded(double dz, double radius, double tanClimb, double tanDescent) {
  return std::fabs(dz) / (radius * (dz >= 0.0 ? tanClimb : tanDescent));
}

// 3D length [m] of a constant flight-path angle over `horizontal` [R] climbing dz [m].
double lengthOver(double horizontal, double dz, double radius) {
  const double h = horizontal * radius;
  return std::sqrt(h * h + dz * dz);
}

// Whole helix turns for `extra` [R] beyond the planar length; throws above 1e9 turns.
int helixTurnsFor(double extra, double dz) {
  const double turns = std::floor(extra / kTwoPi);
  if (turns > kMaxHelixTurns) {
    throw InvalidArgumentError("DubinsAirplane: altitude difference " + std::to_string(dz) +
                               " m needs more than 1e9 helix turns");
  }
  return static_cast<int>(turns);
}

// The horizontal length [R] distance() flies in closed form, NaN where it needs the plan
// (`needed`: L* of dz). The low and high cases, the sub-optimal medium case and the medium pairs
// whose S-detour certainly fits have their length in closed form: it needs only the planar
// length, which comes without the word's arcs for most pairs. For the detour the plan reaches L*
// to the search tolerance (1e-10); elsewhere the closed form is the plan's length to rounding.
double closedFormHorizontal(const PlanarProblem& problem, double dz, double needed, MediumAltitudeMode mode) {
  const double planar = problem.shortest.length;
  const double extra = needed - planar;
  if (extra <= 0.0) return planar;
  if (extra >= kTwoPi) {
    helixTurnsFor(extra, dz);  // throws where the plan would
    return needed;
  }
  if (mode == MediumAltitudeMode::kSubOptimal) return planar + kTwoPi;
  if (static_cast<int>(problem.shortest.word) < 4 &&
      detail::detourCertainlyFits(problem.shortest.middle, extra)) {
    return needed;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The plan of a pair (`needed`: L* of dz; `closedForm`: closedFormHorizontal's answer).
DubinsAirplanePlan planFrom(const PlanarProblem& problem, double dz, double needed, double closedForm,
                            double radius, MediumAltitudeMode mode) {
  const UnitPose& a = problem.a;
  const UnitPose& b = problem.b;
  const WordSolution shortest = detail::solveShortest(problem.shortest, a, b);
  // The case is decided on the length distance() sees, so both always agree on it.
  const double planar = problem.shortest.length;  // [R]
  const bool climb = dz >= 0.0;
  const double extra = needed - planar;

  DubinsAirplanePlan plan;
  if (extra <= 0.0) {
    plan.altitudeCase = AltitudeCase::kLow;
    detail::appendWord(plan, shortest);
  } else if (extra >= kTwoPi) {
    plan.altitudeCase = AltitudeCase::kHigh;
    const int turns = helixTurnsFor(extra, dz);
    // k whole turns of radius rho >= R make the horizontal length exactly L*: the angle limit
    // holds with equality, the optimum |dz| / sin(gamma) (Owen et al. enlarge the radius of the
    // whole path instead; this keeps the planar word and needs no root finding).
    const double rho = std::max(1.0, extra / (kTwoPi * turns));
    const PlanPiece helix{static_cast<std::int8_t>(detail::dubinsLetter(shortest.word, climb ? 0 : 2)), true,
                          kTwoPi * turns * rho, rho};
    if (climb) plan.pieces[plan.pieceCount++] = helix;
    detail::appendWord(plan, shortest);
    if (!climb) plan.pieces[plan.pieceCount++] = helix;
    plan.helixTurns = turns;
  } else {
    plan.altitudeCase = AltitudeCase::kMedium;
    bool found = false;
    if (mode == MediumAltitudeMode::kOptimal) {
      found = detail::planOptimalMedium(a, b, shortest, needed, extra, climb, plan);
      plan.mediumFallback = !found;
    }
    if (!found) {
      // Schneider (2016): one whole turn of radius R, flown at a shallower angle.
      plan.pieceCount = 0;
      const PlanPiece loop{static_cast<std::int8_t>(detail::dubinsLetter(shortest.word, climb ? 0 : 2)), true,
                           kTwoPi, 1.0};
      if (climb) plan.pieces[plan.pieceCount++] = loop;
      detail::appendWord(plan, shortest);
      if (!climb) plan.pieces[plan.pieceCount++] = loop;
      plan.helixTurns = 1;
    }
  }

  double horizontal = 0.0;  // [R]
  for (int i = 0; i < plan.pieceCount; ++i) horizontal += plan.pieces[i].length;
  plan.horizontalLength = horizontal * radius;
  plan.dz = dz;
  if (plan.horizontalLength > 0.0) {
    // Each segment's 3D length is its horizontal length / cos(gamma); summed in pathOf's order.
    const double secant =
        std::sqrt(plan.horizontalLength * plan.horizontalLength + dz * dz) / plan.horizontalLength;
    double length = 0.0;
    for (int i = 0; i < plan.pieceCount; ++i) length += plan.pieces[i].length * radius * secant;
    plan.length = length;
  }
  plan.distance = std::isnan(closedForm) ? plan.length : lengthOver(closedForm, dz, radius);
  return plan;
}

}  // namespace

DubinsAirplane::DubinsAirplane(const DubinsAirplaneLimits& limits, MediumAltitudeMode mediumMode,
                               PlanarWordSearch wordSearch)
    : limits_(limits), mediumMode_(mediumMode), wordSearch_(wordSearch) {
  if (!std::isfinite(limits.turnRadius) || !(limits.turnRadius > 0.0)) {
    throw InvalidArgumentError("DubinsAirplane: turn radius must be finite and > 0 m, got " +
                               std::to_string(limits.turnRadius));
  }
  auto checkAngle = [](double angle, const char* name) {
    if (!std::isfinite(angle) || !(angle > 0.0) || !(angle < kPi / 2.0)) {
      throw InvalidArgumentError(std::string("DubinsAirplane: ") + name +
                                 " must be in (0, pi/2) rad (a positive magnitude), got " +
                                 std::to_string(angle));
    }
  };
  checkAngle(limits.maxClimbAngle, "maxClimbAngle");
  checkAngle(limits.maxDescentAngle, "maxDescentAngle");
  tanClimb_ = std::tan(limits.maxClimbAngle);
  tanDescent_ = std::tan(limits.maxDescentAngle);
  invRadius_ = 1.0 / limits.turnRadius;
}

DubinsAirplanePlan DubinsAirplane::plan(const DubinsState& from, const DubinsState& to) const {
  const PlanarProblem problem = planarProblem(from, to, invRadius_, wordSearch_);
  const double dz = to.z - from.z;
  const double radius = limits_.turnRadius;
  const double needed = horizontalNeeded(dz, radius, tanClimb_, tanDescent_);
  return planFrom(problem, dz, needed, closedFormHorizontal(problem, dz, needed, mediumMode_), radius,
                  mediumMode_);
}

DubinsAirplaneSolution DubinsAirplane::pathOf(const DubinsAirplanePlan& plan, const DubinsState& from,
                                              const DubinsState& to) const {
  if (plan.pieceCount < 0 || plan.pieceCount > DubinsAirplanePlan::kMaxPieces)
    throwPieceCount(plan.pieceCount);
  DubinsPath::SegmentSpec specs[DubinsAirplanePlan::kMaxPieces];
  const double radius = limits_.turnRadius;
  const double h = plan.horizontalLength;
  const double secant = h > 0.0 ? std::sqrt(h * h + plan.dz * plan.dz) / h : 1.0;
  // The constant flight-path angle that spreads dz over the horizontal length; never steeper
  // than the limit because h >= L* = |dz| / tan(limit).
  const double gamma = h > 0.0 ? std::atan2(plan.dz, h) : 0.0;
  for (int i = 0; i < plan.pieceCount; ++i) {
    const PlanPiece& p = plan.pieces[i];
    DubinsSegmentKind kind = DubinsSegmentKind::kStraight;
    double curvature = 0.0;
    if (p.turn != 0) {
      kind = p.helix ? DubinsSegmentKind::kHelix
                     : (p.turn > 0 ? DubinsSegmentKind::kLeftArc : DubinsSegmentKind::kRightArc);
      curvature = p.turn / (p.radius * radius);
    }
    specs[i] = {kind, p.length * radius * secant, curvature, gamma};
  }
  DubinsAirplaneSolution solution;
  solution.path = DubinsPath(from, specs, static_cast<std::size_t>(plan.pieceCount), &to);
  solution.altitudeCase = plan.altitudeCase;
  solution.mediumFallback = plan.mediumFallback;
  solution.helixTurns = plan.helixTurns;
  return solution;
}

DubinsAirplaneSolution DubinsAirplane::solve(const DubinsState& from, const DubinsState& to) const {
  return pathOf(plan(from, to), from, to);
}

double DubinsAirplane::distance(const DubinsState& from, const DubinsState& to) const {
  return distance(from, to, nullptr);
}

double DubinsAirplane::distance(const DubinsState& from, const DubinsState& to,
                                DubinsAirplanePlan* built) const {
  if (built != nullptr) built->pieceCount = 0;
  const PlanarProblem problem = planarProblem(from, to, invRadius_, wordSearch_);
  const double dz = to.z - from.z;
  const double radius = limits_.turnRadius;
  const double needed = horizontalNeeded(dz, radius, tanClimb_, tanDescent_);
  const double closedForm = closedFormHorizontal(problem, dz, needed, mediumMode_);
  if (!std::isnan(closedForm)) return lengthOver(closedForm, dz, radius);
  const DubinsAirplanePlan plan = planFrom(problem, dz, needed, closedForm, radius, mediumMode_);
  if (built != nullptr) *built = plan;
  return plan.distance;
}

double DubinsAirplane::planarDistance(const DubinsState& from, const DubinsState& to) const {
  return planarProblem(from, to, invRadius_, wordSearch_).shortest.length * limits_.turnRadius;
}

}  // namespace stp
