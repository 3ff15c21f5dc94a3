#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/PlanOutcome.hpp"
#include "planner/PlanningProblem.hpp"
#include "planner/QueryLimits.hpp"
#include "planner/SolutionKeeper.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "stp/safety/TerrainBand.hpp"

namespace stp {
namespace {

namespace og = ompl::geometric;

constexpr double kDeg = kPi / 180.0;
const DubinsAirplaneLimits kLimits{66.67, 8.6 * kDeg, 8.6 * kDeg};

/// A query over flat ground at 1000 m (band 1050-1120 m) between two loiters at the same
/// altitude, with the OMPL objects the planner builds for it.
struct FlatQuery {
  std::shared_ptr<const SafetyMap> map = std::make_shared<const SafetyMap>(
      makeTerrain(GridGeometry(0.0, 3000.0, 10.0, 300, 300), FlatTerrain{1000.0}), SurfaceParameters{});
  SafePlanner planner{map, kLimits};
  Loiter start = planner.makeLoiter(600.0, 600.0, LoiterDirection::kCounterClockwise);
  Loiter goal = planner.makeLoiter(2300.0, 2200.0, LoiterDirection::kClockwise);
  detail::QueryLimits limits{PlanBudget{60.0, 0, false}, std::nullopt};
  detail::PlanningProblem problem = detail::setUpProblem(setup(), start.discretize(16), goal, limits);

  detail::ProblemSetup setup() const {
    detail::ProblemSetup s;
    s.band = std::make_shared<const TerrainBand>(map);
    s.cells = std::make_shared<const BandCells>(s.band);
    s.limits = kLimits;
    const Bounds b = map->geometry().bounds();
    s.box = {b.minX, b.maxX, b.minY, b.maxY, 0.0, 3000.0};
    return s;
  }

  og::PathGeometric through(const std::vector<DubinsState>& waypoints) const {
    og::PathGeometric path(problem.si);
    for (const DubinsState& w : waypoints) {
      ompl::base::ScopedState<DubinsAirplaneStateSpace> s(problem.space);
      s->set(w);
      path.append(s.get());
    }
    return path;
  }

  /// The direct path from the first start state to the first goal state: level, inside the band.
  og::PathGeometric direct() const { return through({startState(), goalState()}); }
  DubinsState startState() const { return problem.startStates.front(); }
  DubinsState goalState() const { return problem.goal->discreteStates().front(); }
  double directLength() const {
    ompl::base::ScopedState<DubinsAirplaneStateSpace> a(problem.space), z(problem.space);
    a->set(startState());
    z->set(goalState());
    return problem.space->path(a.get(), z.get()).length();
  }
};

/// Records what the keeper hands out.
struct HandedOut {
  std::vector<double> lengths;
  std::function<void(const FlightPath&, double)> callback() {
    return [this](const FlightPath& path, double length) {
      EXPECT_EQ(path.length(), length);
      lengths.push_back(length);
    };
  }
};

TEST(SolutionKeeper, HandsOutEachShorterAuditedPathOnce) {
  const FlatQuery q;
  HandedOut out;
  detail::SolutionKeeper keeper(q.problem, q.start, *q.map, kLimits, out.callback(), q.limits);
  ASSERT_TRUE(keeper.offer(q.direct()));
  ASSERT_EQ(out.lengths.size(), 1u);
  EXPECT_NEAR(out.lengths[0], q.directLength(), 1e-9);
  // The same path again, and a detour far to the east: not shorter, so not handed out.
  EXPECT_TRUE(keeper.offer(q.direct()));
  EXPECT_TRUE(
      keeper.offer(q.through({q.startState(), {2800.0, 400.0, q.start.altitude, 0.0}, q.goalState()})));
  EXPECT_EQ(out.lengths.size(), 1u);
  EXPECT_TRUE(keeper.healthy());

  PlanResult result;
  keeper.moveInto(result);
  EXPECT_EQ(result.path.length(), out.lengths[0]);
  EXPECT_EQ(result.improvements, 1u);
  EXPECT_TRUE(result.audit.passed);
  EXPECT_TRUE(result.timeToFirstSolution.has_value());
  const Loiter joined = q.problem.goal->loiterFor(q.goalState());
  EXPECT_EQ(result.goal.centreX, joined.centreX);
  EXPECT_EQ(result.goal.direction, joined.direction);
  detail::settleOutcome(result, !keeper.healthy(), false, std::nullopt);
  EXPECT_EQ(result.status, PlanStatus::kSolved);
  EXPECT_EQ(result.length, out.lengths[0]);
}

TEST(SolutionKeeper, ShortenedHandOutCutsADetourWhereTheDirectMotionIsCertified) {
  const FlatQuery q;
  HandedOut out;
  detail::SolutionKeeper keeper(q.problem, q.start, *q.map, kLimits, out.callback(), q.limits);
  og::PathGeometric detour =
      q.through({q.startState(), {2800.0, 400.0, q.start.altitude, 0.0}, q.goalState()});
  ASSERT_TRUE(keeper.offerShortened(detour));
  EXPECT_EQ(detour.getStateCount(), 2u);  // shortened in place
  ASSERT_EQ(out.lengths.size(), 1u);
  EXPECT_NEAR(out.lengths[0], q.directLength(), 1e-9);
}

/// A refused path is a planner bug: the keeper hands out nothing more, the result carries no path
/// (not even the earlier audited one) and says rejected-by-audit with the audit's first finding.
TEST(SolutionKeeper, APathTheAuditRefusesEndsTheQueryWithNoPath) {
  const FlatQuery q;
  HandedOut out;
  detail::SolutionKeeper keeper(q.problem, q.start, *q.map, kLimits, out.callback(), q.limits);
  ASSERT_TRUE(keeper.offer(q.direct()));
  // Half way to the goal circle: shorter, so audited, and it does not end on the circle.
  ompl::base::ScopedState<DubinsAirplaneStateSpace> a(q.problem.space), z(q.problem.space);
  a->set(q.startState());
  z->set(q.goalState());
  const DubinsPath full = q.problem.space->path(a.get(), z.get());
  EXPECT_FALSE(keeper.offer(q.through({q.startState(), full.stateAt(0.5 * full.length())})));
  EXPECT_FALSE(keeper.healthy());
  EXPECT_FALSE(keeper.hasPath());
  EXPECT_FALSE(keeper.offer(q.direct()));
  EXPECT_EQ(out.lengths.size(), 1u);

  PlanResult result;
  keeper.moveInto(result);
  EXPECT_TRUE(result.path.empty());
  EXPECT_FALSE(result.audit.passed);
  ASSERT_FALSE(result.audit.violations.empty());
  detail::settleOutcome(result, !keeper.healthy(), false, std::nullopt);
  EXPECT_EQ(result.status, PlanStatus::kRejectedByAudit);
  EXPECT_EQ(result.length, 0.0);
  EXPECT_NE(result.diagnostics.message.find("audit refused (" + result.audit.violations.front() + ")"),
            std::string::npos)
      << result.diagnostics.message;
}

}  // namespace
}  // namespace stp
