#include <gtest/gtest.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include "stp/Heading.hpp"
#include "stp/ompl/DubinsAirplaneLengthObjective.hpp"
#include "stp/ompl/DubinsAirplaneStateSpace.hpp"
#include "support/DubinsChecks.hpp"
#include "support/Figures.hpp"

namespace stp {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kDeg = kPi / 180.0;
const DubinsAirplaneLimits kLimits{66.67, 15.0 * kDeg, 20.0 * kDeg};

struct Problem {
  std::shared_ptr<DubinsAirplaneStateSpace> space;
  std::unique_ptr<og::SimpleSetup> setup;
  DubinsState start, goal;
};

// An empty box: every state inside it is valid.
Problem makeProblem(const DubinsState& start, const DubinsState& goal, bool informedObjective = false) {
  Problem p;
  p.space =
      std::make_shared<DubinsAirplaneStateSpace>(kLimits, PositionBox{0.0, 2000.0, 0.0, 2000.0, 0.0, 600.0});
  p.space->setLongestValidSegmentLength(5.0);
  p.setup = std::make_unique<og::SimpleSetup>(p.space);
  auto* space = p.space.get();
  p.setup->setStateValidityChecker([space](const ob::State* s) { return space->satisfiesBounds(s); });
  ob::ScopedState<DubinsAirplaneStateSpace> a(p.space), b(p.space);
  a->set(start);
  b->set(goal);
  p.setup->setStartAndGoalStates(a, b, 1e-6);
  if (informedObjective) {
    p.setup->getProblemDefinition()->setOptimizationObjective(
        std::make_shared<DubinsAirplaneLengthObjective>(p.setup->getSpaceInformation()));
  } else {
    p.setup->getProblemDefinition()->setOptimizationObjective(
        std::make_shared<ob::PathLengthOptimizationObjective>(p.setup->getSpaceInformation()));
  }
  p.start = start;
  p.goal = goal;
  return p;
}

// Plans until the first solution, for at most 20 s: with a short wall-clock budget alone the outcome
// would depend on the machine's speed (the sanitizer builds run several times slower). Any cost
// satisfies the objective, which is what ends these planners' loops at their first solution.
ob::PlannerStatus solveToTheFirstSolution(const Problem& p) {
  p.setup->getProblemDefinition()->getOptimizationObjective()->setCostThreshold(
      ob::Cost(std::numeric_limits<double>::infinity()));
  return p.setup->solve(20.0);
}

// Every edge of the solution, flown as the space's Dubins airplane path, keeps the limits on
// samples every 0.5 m and ends at the next waypoint; the waypoints start and end at the query.
void expectFlyable(const Problem& p) {
  ASSERT_TRUE(p.setup->haveExactSolutionPath());
  const og::PathGeometric& path = p.setup->getSolutionPath();
  ASSERT_GE(path.getStateCount(), 2u);
  EXPECT_LT(test::positionError(DubinsAirplaneStateSpace::toDubinsState(path.getState(0)), p.start), 1e-9);
  EXPECT_LT(test::positionError(DubinsAirplaneStateSpace::toDubinsState(
                                    path.getState(static_cast<unsigned>(path.getStateCount() - 1))),
                                p.goal),
            1e-3);
  double total = 0.0;
  for (unsigned i = 0; i + 1 < path.getStateCount(); ++i) {
    const DubinsState a = DubinsAirplaneStateSpace::toDubinsState(path.getState(i));
    const DubinsState b = DubinsAirplaneStateSpace::toDubinsState(path.getState(i + 1));
    const DubinsPath edge = p.space->path(path.getState(i), path.getState(i + 1));
    const std::string problem = test::checkPathContract(edge, a, b, kLimits);
    EXPECT_TRUE(problem.empty()) << "edge " << i << ": " << problem;
    total += edge.length();
  }
  EXPECT_NEAR(path.length(), total, 1e-6 * total);
}

class QuietOmpl : public ::testing::Test {
 protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

using DubinsAirplanePlanners = QuietOmpl;

TEST_F(DubinsAirplanePlanners, RrtStarPathsOverAnEmptyBoxKeepTheLimits) {
  // A climb of 300 m and a descent of 400 m, both more than the direct path allows.
  for (const auto& [start, goal] :
       {std::pair<DubinsState, DubinsState>{{200.0, 200.0, 100.0, 0.0}, {1800.0, 1700.0, 400.0, kPi}},
        {{1500.0, 300.0, 550.0, 2.0}, {600.0, 900.0, 150.0, -1.0}}}) {
    Problem p = makeProblem(start, goal);
    auto planner = std::make_shared<og::RRTstar>(p.setup->getSpaceInformation());
    // Exact neighbours without any metric assumption (GNAT needs the triangle inequality).
    planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    p.setup->setPlanner(planner);
    const ob::PlannerStatus status = solveToTheFirstSolution(p);
    EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    expectFlyable(p);
    test::recordFigure("rrtstar_length_m", p.setup->getSolutionPath().length());
    // Never shorter than the direct Dubins airplane path.
    EXPECT_GE(p.setup->getSolutionPath().length(), p.space->airplane().distance(start, goal) * (1.0 - 1e-9));
  }
}

TEST_F(DubinsAirplanePlanners, PrmStarRunsButTreatsTheRoadmapAsUndirected) {
  // PRM* connects states with undirected edges, checked and costed in the direction they were
  // added; a solution may fly an edge the other way, which was never checked. It runs here
  // (every state of the empty box is valid) but is unsound for a quasi-metric in general.
  Problem p = makeProblem({200.0, 200.0, 100.0, 0.0}, {1800.0, 1700.0, 400.0, kPi});
  p.setup->setPlanner(std::make_shared<og::PRMstar>(p.setup->getSpaceInformation()));
  EXPECT_EQ(solveToTheFirstSolution(p), ob::PlannerStatus::EXACT_SOLUTION);
  expectFlyable(p);
}

TEST_F(DubinsAirplanePlanners, InformedRrtStarAndBitStarNeedAnInformedSamplerOmplLacksForThisSpace) {
  // Both draw from the path-length objective's direct informed sampler, which OMPL 1.5 only
  // provides for RealVector, SE2 and SE3 spaces (prolate hyperspheroids of a Euclidean metric).
  {
    Problem p = makeProblem({200.0, 200.0, 100.0, 0.0}, {1800.0, 1700.0, 400.0, kPi});
    auto planner = std::make_shared<og::InformedRRTstar>(p.setup->getSpaceInformation());
    planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    p.setup->setPlanner(planner);
    EXPECT_THROW(p.setup->solve(0.2), ompl::Exception);
  }
  {
    Problem p = makeProblem({200.0, 200.0, 100.0, 0.0}, {1800.0, 1700.0, 400.0, kPi});
    p.setup->setPlanner(std::make_shared<og::BITstar>(p.setup->getSpaceInformation()));
    EXPECT_THROW(p.setup->solve(0.2), ompl::Exception);
  }
}

TEST_F(DubinsAirplanePlanners, InformedRrtStarAndBitStarRunWithTheRejectionInformedObjective) {
  {
    Problem p = makeProblem({200.0, 200.0, 100.0, 0.0}, {1800.0, 1700.0, 400.0, kPi}, true);
    auto planner = std::make_shared<og::InformedRRTstar>(p.setup->getSpaceInformation());
    planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    p.setup->setPlanner(planner);
    EXPECT_EQ(solveToTheFirstSolution(p), ob::PlannerStatus::EXACT_SOLUTION);
    expectFlyable(p);
    test::recordFigure("informed_rrtstar_length_m", p.setup->getSolutionPath().length());
  }
  {
    Problem p = makeProblem({200.0, 200.0, 100.0, 0.0}, {1800.0, 1700.0, 400.0, kPi}, true);
    // libompl 1.5.2 does not instantiate BITstar::setNearestNeighbors<NearestNeighborsLinear>;
    // its default for a non-metric space is NearestNeighborsSqrtApprox.
    p.setup->setPlanner(std::make_shared<og::BITstar>(p.setup->getSpaceInformation()));
    EXPECT_EQ(solveToTheFirstSolution(p), ob::PlannerStatus::EXACT_SOLUTION);
    expectFlyable(p);
    test::recordFigure("bitstar_length_m", p.setup->getSolutionPath().length());
  }
}

}  // namespace
}  // namespace stp
