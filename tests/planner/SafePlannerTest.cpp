#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/planner/SafePlanner.hpp"

namespace stp {
namespace {

constexpr double kDeg = kPi / 180.0;
const DubinsAirplaneLimits kLimits{66.67, 8.6 * kDeg, 8.6 * kDeg};

std::shared_ptr<const SafetyMap> mapOf(const GridGeometry& g, const TerrainShape& shape) {
  return std::make_shared<const SafetyMap>(makeTerrain(g, shape), SurfaceParameters{});
}

std::shared_ptr<const SafetyMap> flatMap() {
  static const auto map = mapOf(GridGeometry(0.0, 3000.0, 10.0, 300, 300), FlatTerrain{1000.0});
  return map;
}

/// Ground of an L-shaped valley 400 m wide whose 45 deg walls rise 600 m to a plateau: the channel
/// is x in [300, 700] (south-north leg) for y in [300, 3700], and y in [300, 700] (west-east leg)
/// for x in [300, 3700].
double lValleyGround(double x, double y) {
  const double dVertical = std::max({300.0 - x, x - 700.0, 300.0 - y, y - 3700.0, 0.0});
  const double dHorizontal = std::max({300.0 - y, y - 700.0, 300.0 - x, x - 3700.0, 0.0});
  return 1000.0 + std::min(600.0, std::min(dVertical, dHorizontal));
}

std::shared_ptr<const SafetyMap> lValleyMap() {
  const GridGeometry g(0.0, 4000.0, 10.0, 400, 400);
  FloatGrid heights(g);
  for (std::ptrdiff_t r = 0; r < g.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < g.cols(); ++c) {
      heights(c, r) = static_cast<float>(lValleyGround(g.cellCentreX(c), g.cellCentreY(r)));
    }
  }
  return std::make_shared<const SafetyMap>(ElevationGrid(std::move(heights)), SurfaceParameters{});
}

/// The path follows the valley round its corner: it never flies over the plateau (the straight
/// line to the goal crosses 2.5 km of it), though it may ride up the walls where the band allows.
void expectInTheLValley(const PlanResult& result) {
  for (double s = 0.0; s <= result.length; s += 5.0) {
    const DubinsState p = result.path.stateAt(s);
    ASSERT_LT(lValleyGround(p.x, p.y), 1600.0)
        << "at s = " << s << " the path is over the plateau at (" << p.x << ", " << p.y << ")";
  }
}

PlanBudget iterationBudget(std::size_t iterations, double seconds = 20.0) {
  PlanBudget budget;
  budget.seconds = seconds;
  budget.maxIterations = iterations;
  return budget;
}

TEST(SafePlanner, FlatGroundPathIsCloseToTheDirectDubinsBound) {
  const SafePlanner planner(flatMap(), kLimits);
  const Loiter start = planner.makeLoiter(600.0, 600.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(2300.0, 2200.0, LoiterDirection::kClockwise);
  const PlanResult result = planner.plan(start, goal, iterationBudget(3000));
  ASSERT_EQ(result.status, PlanStatus::kSolved) << result.diagnostics.message;
  EXPECT_TRUE(result.audit.passed);
  // The bound: the shortest Dubins airplane path from any start-circle state to any goal state.
  const DubinsAirplane airplane(kLimits);
  double bound = std::numeric_limits<double>::infinity();
  Loiter other = goal;
  for (const auto direction : {LoiterDirection::kCounterClockwise, LoiterDirection::kClockwise}) {
    other.direction = direction;
    for (const DubinsState& a : start.discretize(64)) {
      for (const DubinsState& b : other.discretize(64)) bound = std::min(bound, airplane.distance(a, b));
    }
  }
  EXPECT_GE(result.length, bound * (1.0 - 1e-9) - 2.0 * kTwoPi * 66.67 / 16.0);
  EXPECT_LE(result.length, 1.1 * bound);
  EXPECT_TRUE(result.timeToFirstSolution.has_value());
  ASSERT_TRUE(result.iterations.has_value());
  EXPECT_GT(*result.iterations, 0u);
  EXPECT_EQ(result.planner, PlannerKind::kRrtStar);
}

TEST(SafePlanner, SameSeedAndIterationBudgetGiveTheIdenticalPath) {
  // No direct path through the valley: the trees, and so the seed, decide the path (RRT* from
  // scratch: the default's first path follows the valley's corridor without random numbers).
  const auto map = lValleyMap();
  const SafePlanner planner(map, kLimits, PlannerOptions{PlannerKind::kRrtStarUnseeded, 42});
  const Loiter start = planner.makeLoiter(500.0, 3400.0, LoiterDirection::kClockwise);
  const Loiter goal = planner.makeLoiter(3400.0, 500.0, LoiterDirection::kClockwise);
  const PlanResult a = planner.plan(start, goal, iterationBudget(2500));
  const PlanResult b = planner.plan(start, goal, iterationBudget(2500));
  ASSERT_EQ(a.status, PlanStatus::kSolved);
  ASSERT_EQ(b.status, PlanStatus::kSolved);
  ASSERT_EQ(a.path.segmentCount(), b.path.segmentCount());
  for (std::size_t i = 0; i < a.path.segmentCount(); ++i) {
    const DubinsSegment& x = a.path.segments()[i];
    const DubinsSegment& y = b.path.segments()[i];
    EXPECT_EQ(x.start.x, y.start.x);
    EXPECT_EQ(x.start.y, y.start.y);
    EXPECT_EQ(x.start.z, y.start.z);
    EXPECT_EQ(x.start.heading, y.start.heading);
    EXPECT_EQ(x.length, y.length);
    EXPECT_EQ(x.curvature, y.curvature);
    EXPECT_EQ(x.flightPathAngle, y.flightPathAngle);
  }
  const PlanResult c = SafePlanner(map, kLimits, PlannerOptions{PlannerKind::kRrtStarUnseeded, 43})
                           .plan(start, goal, iterationBudget(2500));
  ASSERT_EQ(c.status, PlanStatus::kSolved);
  EXPECT_NE(a.length, c.length);
}

TEST(SafePlanner, WallHigherThanTheBandHasNoSolution) {
  // A 1000 m cliff across the whole map: nothing flies up a vertical wall within 120 m of it.
  const auto map = mapOf(GridGeometry(0.0, 2000.0, 10.0, 300, 200), VerticalStep{1000.0, 2000.0, 0.0});
  const SafePlanner planner(map, kLimits);
  const Loiter start = planner.makeLoiter(500.0, 1000.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(2500.0, 1000.0, LoiterDirection::kCounterClockwise);
  PlanBudget budget;
  budget.seconds = 1.0;
  const PlanResult result = planner.plan(start, goal, budget);
  EXPECT_EQ(result.status, PlanStatus::kNoSolutionWithinBudget);
  EXPECT_TRUE(result.path.empty());
  EXPECT_GT(result.diagnostics.treeStates, 10u);
  ASSERT_TRUE(result.diagnostics.closestApproach.has_value());
  EXPECT_GT(*result.diagnostics.closestApproach, 100.0);
  EXPECT_FALSE(result.diagnostics.directClimbWithinLimit);
  EXPECT_NE(result.diagnostics.message.find("higher"), std::string::npos) << result.diagnostics.message;
}

TEST(SafePlanner, ValleyForcesTheDetourAndThePathStaysInIt) {
  const auto map = lValleyMap();
  const SafePlanner planner(map, kLimits);
  const Loiter start = planner.makeLoiter(500.0, 3400.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(3400.0, 500.0, LoiterDirection::kCounterClockwise);
  const PlanResult result = planner.plan(start, goal, iterationBudget(4000, 30.0));
  ASSERT_EQ(result.status, PlanStatus::kSolved) << result.diagnostics.message;
  // The straight line is 4.1 km; the valley route via the corner is about 5.8 km.
  EXPECT_GT(result.length, 5000.0);
  expectInTheLValley(result);
}

TEST(SafePlanner, UnsafeStartAndGoalAreStatusesNotExceptions) {
  const SafePlanner planner(flatMap(), kLimits);
  const Loiter start = planner.makeLoiter(600.0, 600.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(2300.0, 2200.0, LoiterDirection::kClockwise);
  Loiter tooHigh = start;
  tooHigh.altitude += 100.0;
  EXPECT_EQ(planner.plan(tooHigh, goal).status, PlanStatus::kInvalidStart);
  Loiter offCentre = goal;
  offCentre.centreX += 3.0;
  EXPECT_EQ(planner.plan(start, offCentre).status, PlanStatus::kInvalidGoal);
  Loiter wrongRadius = goal;
  wrongRadius.radius = 80.0;
  const PlanResult r = planner.plan(start, wrongRadius);
  EXPECT_EQ(r.status, PlanStatus::kInvalidGoal);
  EXPECT_NE(r.diagnostics.message.find("radius"), std::string::npos);
  EXPECT_FALSE(r.iterations.has_value());  // refused before planning
  const PlanResult below = planner.plan(DubinsState{600.0, 600.0, 900.0, 0.0}, goal);
  EXPECT_EQ(below.status, PlanStatus::kInvalidStart);
  EXPECT_FALSE(below.iterations.has_value());
  ASSERT_TRUE(std::holds_alternative<DubinsState>(below.start));
  EXPECT_EQ(std::get<DubinsState>(below.start).z, 900.0);
}

TEST(SafePlanner, MakeLoiterSaysWhyAndWhereTheNearestValidCentreIs) {
  const SafePlanner planner(flatMap(), kLimits);
  try {
    (void)planner.makeLoiter(20.0, 1500.0, LoiterDirection::kClockwise);  // the circle leaves the map
    FAIL();
  } catch (const LoiterPlacementError& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUnsafeLoiter);
    EXPECT_EQ(e.reason(), LoiterRefusal::kUnknownTerrain);
    ASSERT_TRUE(e.nearestValid().has_value());
    EXPECT_TRUE(planner.map().isValidLoiterCentre(e.nearestValid()->centreX, e.nearestValid()->centreY));
    EXPECT_EQ(e.nearestValid()->direction, LoiterDirection::kClockwise);
  }
  try {
    (void)planner.makeLoiter(-500.0, 1500.0, LoiterDirection::kClockwise);
    FAIL();
  } catch (const LoiterPlacementError& e) {
    EXPECT_EQ(e.reason(), LoiterRefusal::kOffMap);
  }
  const auto steep = mapOf(GridGeometry(0.0, 2000.0, 10.0, 200, 200), InclinedPlane{1000.0, 0.6, 0.0});
  try {
    (void)SafePlanner(steep, kLimits).makeLoiter(1000.0, 1000.0, LoiterDirection::kClockwise);
    FAIL();
  } catch (const LoiterPlacementError& e) {
    EXPECT_EQ(e.reason(), LoiterRefusal::kBandTooNarrow);
    EXPECT_FALSE(e.nearestValid().has_value());
  }
  EXPECT_THROW((void)planner.makeLoiter(std::nan(""), 0.0, LoiterDirection::kClockwise),
               InvalidArgumentError);
}

TEST(SafePlanner, EveryImprovementIsReportedShorterThanTheLast) {
  const SafePlanner planner(flatMap(), kLimits);
  const Loiter start = planner.makeLoiter(600.0, 600.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(2300.0, 2200.0, LoiterDirection::kClockwise);
  std::vector<double> lengths;
  PlanCallbacks callbacks;
  callbacks.onImprovedSolution = [&](const FlightPath& path, double length) {
    EXPECT_DOUBLE_EQ(path.length(), length);
    lengths.push_back(length);
  };
  const PlanResult result = planner.plan(start, goal, iterationBudget(2000), callbacks);
  ASSERT_EQ(result.status, PlanStatus::kSolved);
  ASSERT_EQ(lengths.size(), result.improvements);
  for (std::size_t i = 1; i < lengths.size(); ++i) EXPECT_LT(lengths[i], lengths[i - 1]);
  EXPECT_DOUBLE_EQ(lengths.back(), result.length);
}

TEST(SafePlanner, CancellationStopsALongQuery) {
  const auto map = mapOf(GridGeometry(0.0, 2000.0, 10.0, 300, 200), VerticalStep{1000.0, 2000.0, 0.0});
  const SafePlanner planner(map, kLimits);
  const Loiter start = planner.makeLoiter(500.0, 1000.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(2500.0, 1000.0, LoiterDirection::kCounterClockwise);
  PlanCallbacks callbacks;
  callbacks.cancellation = CancellationToken();
  std::thread canceller([token = *callbacks.cancellation] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    token.cancel();
  });
  PlanBudget budget;
  budget.seconds = 60.0;
  const PlanResult result = planner.plan(start, goal, budget, callbacks);
  canceller.join();
  EXPECT_EQ(result.status, PlanStatus::kCancelled);
  EXPECT_LT(result.planningTime, 30.0);  // functional: it stopped long before the budget
}

TEST(SafePlanner, ReplansFromAStatePartWayAlongAPath) {
  const SafePlanner planner(flatMap(), kLimits);
  const Loiter start = planner.makeLoiter(600.0, 600.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(2300.0, 2200.0, LoiterDirection::kClockwise);
  const PlanResult first = planner.plan(start, goal, iterationBudget(600));
  ASSERT_EQ(first.status, PlanStatus::kSolved);
  ASSERT_TRUE(std::holds_alternative<Loiter>(first.start));
  EXPECT_EQ(std::get<Loiter>(first.start).centreX, start.centreX);
  EXPECT_EQ(std::get<Loiter>(first.start).direction, start.direction);
  const DubinsState midway = first.path.stateAt(first.length / 3.0);
  const Loiter newGoal = planner.makeLoiter(600.0, 2400.0, LoiterDirection::kCounterClockwise);
  const PlanResult second = planner.plan(midway, newGoal, iterationBudget(600));
  ASSERT_EQ(second.status, PlanStatus::kSolved) << second.diagnostics.message;
  EXPECT_NEAR(second.path.startState().x, midway.x, 1e-9);
  EXPECT_NEAR(second.path.startState().y, midway.y, 1e-9);
  ASSERT_TRUE(std::holds_alternative<DubinsState>(second.start));
  const DubinsState& from = std::get<DubinsState>(second.start);
  EXPECT_EQ(from.x, midway.x);
  EXPECT_EQ(from.y, midway.y);
  EXPECT_EQ(from.z, midway.z);
  EXPECT_EQ(from.heading, midway.heading);
  EXPECT_TRUE(auditFlightPath(second.path, midway, second.goal, planner.map(), kLimits, 0.5).passed);
}

TEST(SafePlanner, ReplansFromTheCurrentLoiterWhileCircling) {
  // The vehicle circles the goal of its last plan and asks for a new goal: the new path leaves
  // that circle in the direction it is flying.
  const SafePlanner planner(flatMap(), kLimits);
  const Loiter start = planner.makeLoiter(600.0, 600.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(2300.0, 2200.0, LoiterDirection::kClockwise);
  const PlanResult first = planner.plan(start, goal, iterationBudget(400));
  ASSERT_EQ(first.status, PlanStatus::kSolved);
  const Loiter circling = first.goal;
  const PlanResult second = planner.plan(
      circling, planner.makeLoiter(800.0, 2300.0, LoiterDirection::kClockwise), iterationBudget(400));
  ASSERT_EQ(second.status, PlanStatus::kSolved);
  EXPECT_TRUE(auditFlightPath(second.path, circling, second.goal, planner.map(), kLimits, 0.5).passed);
}

/// Every planner the facade offers: solves the L-valley through the valley, passes the audit, and
/// repeats itself bit for bit for the same seed and iteration budget.
TEST(SafePlanner, EveryPlannerSolvesTheValleyAndRepeatsItself) {
  const auto map = lValleyMap();
  for (const PlannerKind kind : kPlannerKinds) {
    const char* name = toString(kind);
    const SafePlanner planner(map, kLimits, PlannerOptions{kind, 5});
    const Loiter start = planner.makeLoiter(500.0, 3400.0, LoiterDirection::kCounterClockwise);
    const Loiter goal = planner.makeLoiter(3400.0, 500.0, LoiterDirection::kCounterClockwise);
    const PlanResult a = planner.plan(start, goal, iterationBudget(6000, 60.0));
    ASSERT_EQ(a.status, PlanStatus::kSolved) << name << ": " << a.diagnostics.message;
    EXPECT_EQ(a.planner, kind);
    EXPECT_TRUE(auditFlightPath(a.path, start, a.goal, *map, kLimits, 0.5).passed) << name;
    EXPECT_GT(a.length, 5000.0) << name;
    const PlanResult b = planner.plan(start, goal, iterationBudget(6000, 60.0));
    ASSERT_EQ(b.status, PlanStatus::kSolved) << name;
    EXPECT_EQ(a.iterations, b.iterations) << name;
    ASSERT_EQ(a.path.segmentCount(), b.path.segmentCount()) << name;
    for (std::size_t i = 0; i < a.path.segmentCount(); ++i) {
      EXPECT_EQ(a.path.segments()[i].start.x, b.path.segments()[i].start.x) << name;
      EXPECT_EQ(a.path.segments()[i].start.heading, b.path.segments()[i].start.heading) << name;
      EXPECT_EQ(a.path.segments()[i].length, b.path.segments()[i].length) << name;
    }
  }
}

/// Where the coarse corridor through the band is flyable, the first path is a few certified hops
/// along it: no tree is grown, no random number is drawn, and the path stays in the valley.
TEST(SafePlanner, FirstPathFollowsTheValleyCorridorWithoutATree) {
  const auto map = lValleyMap();
  const SafePlanner planner(map, kLimits, PlannerOptions{PlannerKind::kRrtConnect, 3});
  const Loiter start = planner.makeLoiter(500.0, 3400.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(3400.0, 500.0, LoiterDirection::kCounterClockwise);
  const PlanResult result = planner.plan(start, goal, iterationBudget(6000, 60.0));
  ASSERT_EQ(result.status, PlanStatus::kSolved) << result.diagnostics.message;
  EXPECT_EQ(result.iterations, std::optional<std::size_t>(0));  // counted: no tree was needed
  EXPECT_EQ(result.diagnostics.treeStates, 0u);
  EXPECT_TRUE(auditFlightPath(result.path, start, result.goal, *map, kLimits, 0.5).passed);
  expectInTheLValley(result);
  // Another seed, the same corridor walk: the same path.
  const SafePlanner other(map, kLimits, PlannerOptions{PlannerKind::kRrtConnect, 4});
  EXPECT_EQ(other.plan(start, goal, iterationBudget(6000, 60.0)).length, result.length);
}

/// The default planner's first paths are those of kRrtConnect (same seed), and RRT* only shortens them.
TEST(SafePlanner, DefaultPlannerRefinesTheRrtConnectPath) {
  const auto map = lValleyMap();
  const SafePlanner connect(map, kLimits, PlannerOptions{PlannerKind::kRrtConnect, 9});
  const SafePlanner star(map, kLimits, PlannerOptions{PlannerKind::kRrtStar, 9});
  const Loiter start = connect.makeLoiter(500.0, 3400.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = connect.makeLoiter(3400.0, 500.0, LoiterDirection::kCounterClockwise);
  // RRT-Connect's path and its locally shortened copy (smoothStates) are the first two handed out.
  std::vector<double> firstLengths;
  PlanCallbacks firstCallbacks;
  firstCallbacks.onImprovedSolution = [&](const FlightPath&, double length) {
    firstLengths.push_back(length);
  };
  const PlanResult first = connect.plan(start, goal, iterationBudget(100000, 60.0), firstCallbacks);
  ASSERT_EQ(first.status, PlanStatus::kSolved) << first.diagnostics.message;
  ASSERT_FALSE(firstLengths.empty());
  EXPECT_EQ(firstLengths.back(), first.length);
  std::vector<double> lengths;
  PlanCallbacks callbacks;
  callbacks.onImprovedSolution = [&](const FlightPath&, double length) { lengths.push_back(length); };
  const PlanResult refined =
      star.plan(start, goal, iterationBudget(first.iterations.value() + 3000, 60.0), callbacks);
  ASSERT_EQ(refined.status, PlanStatus::kSolved) << refined.diagnostics.message;
  ASSERT_GE(lengths.size(), firstLengths.size());
  for (std::size_t i = 0; i < firstLengths.size(); ++i) EXPECT_EQ(lengths[i], firstLengths[i]) << i;
  EXPECT_LE(refined.length, first.length);
  EXPECT_EQ(refined.iterations, *first.iterations + 3000);
  EXPECT_TRUE(auditFlightPath(refined.path, start, refined.goal, *map, kLimits, 0.5).passed);
}

/// With the paper's layer modes (cell samples, disk loiter test) a valid centre's circle can leave
/// the band of the interpolated layers. plan() refuses such a circle as a start or goal, with the
/// reason, instead of planning to it (the audit would refuse the path: kRejectedByAudit).
TEST(SafePlanner, LoiterCircleOutsideTheInterpolatedBandIsAnInvalidGoal) {
  SurfaceParameters paper;
  paper.mapEdge = MapEdge::kIgnore;
  paper.terrain = TerrainModel::kSamples;
  paper.loiterTest = LoiterTest::kDisk;
  const auto map = std::make_shared<const SafetyMap>(
      makeTerrain(GridGeometry(2600000.0, 1200000.0, 10.0, 250, 250), AlpineTerrain{3}), paper);
  const SafePlanner planner(map, kLimits);
  const GridGeometry& g = map->geometry();
  std::optional<Loiter> leaving;
  std::optional<Loiter> inside;
  for (std::ptrdiff_t r = 0; r < g.rows() && !(leaving && inside); r += 3) {
    for (std::ptrdiff_t c = 0; c < g.cols() && !(leaving && inside); c += 3) {
      if (map->validLoiterMask()(c, r) == 0) continue;
      const Loiter l = planner.makeLoiter(g.cellCentreX(c), g.cellCentreY(r), LoiterDirection::kClockwise);
      const DubinsPath orbit = l.orbitFrom(0.0);
      bool outside = false;
      for (double s = 0.0; s < orbit.length(); s += 0.5) {
        const DubinsState p = orbit.stateAt(s);
        const auto lower = map->tryMinSurface(p.x, p.y);
        const auto upper = map->tryMaxSurface(p.x, p.y);
        outside = outside || !lower || !upper || !(p.z > *lower && p.z < *upper);
      }
      (outside ? leaving : inside) = l;
    }
  }
  ASSERT_TRUE(leaving.has_value()) << "no disk-valid centre whose circle leaves the band on this terrain";
  ASSERT_TRUE(inside.has_value());
  const PlanResult toLeaving = planner.plan(*inside, *leaving, iterationBudget(500));
  EXPECT_EQ(toLeaving.status, PlanStatus::kInvalidGoal) << toLeaving.diagnostics.message;
  EXPECT_NE(toLeaving.diagnostics.message.find("leaves the band"), std::string::npos);
  const PlanResult fromLeaving = planner.plan(*leaving, *inside, iterationBudget(500));
  EXPECT_EQ(fromLeaving.status, PlanStatus::kInvalidStart) << fromLeaving.diagnostics.message;
}

TEST(SafePlanner, RejectsBadConfiguration) {
  EXPECT_THROW(SafePlanner(nullptr, kLimits), InvalidArgumentError);
  EXPECT_THROW(SafePlanner(flatMap(), kLimits, PlannerOptions{static_cast<PlannerKind>(4)}),
               InvalidArgumentError);
  DubinsAirplaneLimits wide = kLimits;
  wide.turnRadius = 100.0;  // larger than the 66.67 m loiter circles
  EXPECT_THROW(SafePlanner(flatMap(), wide), InvalidArgumentError);
  const SafePlanner planner(flatMap(), kLimits);
  const Loiter start = planner.makeLoiter(600.0, 600.0, LoiterDirection::kCounterClockwise);
  PlanBudget none;
  none.seconds = 0.0;
  EXPECT_THROW((void)planner.plan(start, start, none), InvalidArgumentError);
}

/// The names are what `stp plan --planner` and scripts pass: each kind has exactly one, and
/// nothing near a name (case, spaces, a prefix) is taken for it.
TEST(PlannerKind, EveryKindIsFoundByItsNameAndNoOtherTextIsAName) {
  const std::vector<std::string> names = SafePlanner::availablePlanners();
  EXPECT_EQ(names, (std::vector<std::string>{"rrtstar", "rrtstar-unseeded", "rrtconnect", "rrt"}));
  ASSERT_EQ(names.size(), kPlannerKinds.size());
  for (std::size_t i = 0; i < kPlannerKinds.size(); ++i) {
    EXPECT_EQ(names[i], toString(kPlannerKinds[i]));
    EXPECT_EQ(plannerKindFromName(names[i]), kPlannerKinds[i]) << names[i];
  }
  for (const char* text : {"", "prmstar", "RRTSTAR", "rrtstar ", " rrt", "rrt*", "rrtstar-", "rrtconnect2"})
    EXPECT_FALSE(plannerKindFromName(text).has_value()) << "'" << text << "'";
  EXPECT_EQ(PlannerOptions{}.planner, PlannerKind::kRrtStar);
}

}  // namespace
}  // namespace stp
