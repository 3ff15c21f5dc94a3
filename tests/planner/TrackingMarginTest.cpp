#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/planner/SafePlanner.hpp"

namespace stp {
namespace {

constexpr double kDeg = kPi / 180.0;
const DubinsAirplaneLimits kLimits{66.67, 8.6 * kDeg, 8.6 * kDeg};

std::shared_ptr<const SafetyMap> alpineMap() {
  static const auto map = std::make_shared<const SafetyMap>(
      makeTerrain(GridGeometry(2600000.0, 1200000.0, 10.0, 250, 250), AlpineTerrain{2}), SurfaceParameters{});
  return map;
}

std::shared_ptr<const SafetyMap> flatMap() {
  static const auto map = std::make_shared<const SafetyMap>(
      makeTerrain(GridGeometry(0.0, 3000.0, 10.0, 300, 300), FlatTerrain{1000.0}), SurfaceParameters{});
  return map;
}

PlannerOptions withMargin(double margin, std::uint64_t seed = 1) {
  PlannerOptions options;
  options.seed = seed;
  options.trackingMargin = margin;
  return options;
}

PlanBudget iterationBudget(std::size_t iterations) {
  PlanBudget budget;
  budget.seconds = 20.0;
  budget.maxIterations = iterations;
  return budget;
}

/// Smallest z - D- and D+ - z of the unshrunk band over samples every `step` metres of `path`.
struct DenseMargins {
  double lower = std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

template <typename Path>
void sampleMargins(const Path& path, const SafetyMap& map, double step, DenseMargins& m) {
  const auto n = static_cast<std::size_t>(std::ceil(path.length() / step));
  for (std::size_t i = 0; i <= n; ++i) {
    const DubinsState p = path.stateAt(std::min(path.length(), static_cast<double>(i) * step));
    m.lower = std::min(m.lower, p.z - map.minSurface(p.x, p.y));
    m.upper = std::min(m.upper, map.maxSurface(p.x, p.y) - p.z);
  }
}

TEST(TrackingMargin, EveryPathAndLoiterKeepsTheMarginFromBothSurfacesOnDenseSamples) {
  const auto map = alpineMap();
  const double margin = 15.0;
  const SafePlanner planner(map, kLimits, withMargin(margin, 5));
  EXPECT_NE(&planner.planningMap(), &planner.map());
  const MaskGrid& valid = planner.planningMap().validLoiterMask();
  const GridGeometry& g = map->geometry();
  std::vector<CellIndex> centres;
  for (std::ptrdiff_t r = 0; r < g.rows(); r += 7) {
    for (std::ptrdiff_t c = 0; c < g.cols(); c += 7) {
      if (valid(c, r) != 0) centres.push_back({c, r});
    }
  }
  ASSERT_GT(centres.size(), 20u);
  int solved = 0;
  double tightest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 8; ++k) {
    const CellIndex a = centres[(k * 37) % centres.size()];
    const CellIndex b = centres[(k * 101 + centres.size() / 2) % centres.size()];
    const Loiter start =
        planner.makeLoiter(g.cellCentreX(a.col), g.cellCentreY(a.row), LoiterDirection::kCounterClockwise);
    const Loiter goal =
        planner.makeLoiter(g.cellCentreX(b.col), g.cellCentreY(b.row), LoiterDirection::kClockwise);
    // The loiters fly in the shrunk loiter band H- + M .. H+ - M of the unshrunk map.
    for (const Loiter& l : {start, goal}) {
      const auto cell = g.cellAt(l.centreX, l.centreY);
      ASSERT_TRUE(cell);
      EXPECT_GT(l.altitude, map->loiterFloorLayer()(cell->col, cell->row) + margin);
      EXPECT_LT(l.altitude, map->loiterCeilingLayer()(cell->col, cell->row) - margin);
    }
    const PlanResult result = planner.plan(start, goal, iterationBudget(800));
    if (!result.solved()) {
      EXPECT_EQ(result.status, PlanStatus::kNoSolutionWithinBudget) << result.diagnostics.message;
      continue;
    }
    ++solved;
    // The audit measures against the unshrunk band: it passes with at least the margin.
    EXPECT_TRUE(result.audit.passed);
    EXPECT_GE(result.audit.minLowerMargin, margin - 1e-9);
    EXPECT_GE(result.audit.minUpperMargin, margin - 1e-9);
    DenseMargins m;
    sampleMargins(result.path, *map, 0.25, m);
    sampleMargins(start.orbitFrom(0.0), *map, 0.25, m);
    sampleMargins(result.goal.orbitFrom(0.0), *map, 0.25, m);
    EXPECT_GE(m.lower, margin - 1e-9) << "pair " << k;
    EXPECT_GE(m.upper, margin - 1e-9) << "pair " << k;
    tightest = std::min({tightest, m.lower, m.upper});
  }
  EXPECT_GE(solved, 4);
  // The planner uses the room it has: some path comes within a few metres of the shrunk band.
  EXPECT_LT(tightest, margin + 5.0);
}

TEST(TrackingMargin, ZeroMarginPlansInTheMapItselfAndGivesTheSamePath) {
  const auto map = alpineMap();
  const SafePlanner plain(map, kLimits, PlannerOptions{PlannerKind::kRrtStar, 3});
  const SafePlanner zero(map, kLimits, withMargin(0.0, 3));
  EXPECT_EQ(&zero.planningMap(), map.get());
  const GridGeometry& g = map->geometry();
  const auto ca = map->nearestValidLoiterCell(g.cellCentreX(40), g.cellCentreY(40));
  const auto cb = map->nearestValidLoiterCell(g.cellCentreX(200), g.cellCentreY(190));
  ASSERT_TRUE(ca && cb);
  const Loiter start =
      plain.makeLoiter(g.cellCentreX(ca->col), g.cellCentreY(ca->row), LoiterDirection::kClockwise);
  const Loiter goal =
      plain.makeLoiter(g.cellCentreX(cb->col), g.cellCentreY(cb->row), LoiterDirection::kClockwise);
  const Loiter zeroStart = zero.makeLoiter(start.centreX, start.centreY, LoiterDirection::kClockwise);
  EXPECT_EQ(zeroStart.altitude, start.altitude);
  const PlanResult a = plain.plan(start, goal, iterationBudget(300));
  const PlanResult b = zero.plan(start, goal, iterationBudget(300));
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.path.segmentCount(), b.path.segmentCount());
  for (std::size_t i = 0; i < a.path.segmentCount(); ++i) {
    EXPECT_EQ(a.path.segments()[i].start.x, b.path.segments()[i].start.x);
    EXPECT_EQ(a.path.segments()[i].start.z, b.path.segments()[i].start.z);
    EXPECT_EQ(a.path.segments()[i].length, b.path.segments()[i].length);
  }
}

TEST(TrackingMargin, AMarginTooLargeForTheLoiterIsAClearRefusal) {
  // The flat band is 70 m thick: a 40 m margin leaves no loiter band anywhere.
  const SafePlanner plain(flatMap(), kLimits);
  const SafePlanner tight(flatMap(), kLimits, withMargin(40.0));
  try {
    (void)tight.makeLoiter(1500.0, 1500.0, LoiterDirection::kCounterClockwise);
    ADD_FAILURE() << "a loiter in a band thinner than twice the margin";
  } catch (const LoiterPlacementError& e) {
    EXPECT_EQ(e.reason(), LoiterRefusal::kBandTooNarrow);
    EXPECT_FALSE(e.nearestValid().has_value());
    EXPECT_NE(std::string(e.what()).find("tracking margin of 40.00 m"), std::string::npos) << e.what();
  }
  // Loiters valid in the unshrunk band are statuses, not exceptions, with the reason.
  const Loiter start = plain.makeLoiter(600.0, 600.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = plain.makeLoiter(2300.0, 2200.0, LoiterDirection::kClockwise);
  const PlanResult result = tight.plan(start, goal, iterationBudget(100));
  EXPECT_EQ(result.status, PlanStatus::kInvalidStart);
  EXPECT_NE(result.diagnostics.message.find("tracking margin"), std::string::npos)
      << result.diagnostics.message;
  EXPECT_FALSE(result.iterations.has_value());
  // A margin that fits the loiter but not its altitude: the start loiter of the unshrunk map flies
  // at the middle of the band, a goal placed 30 m lower does not fit a 20 m margin.
  const SafePlanner twenty(flatMap(), kLimits, withMargin(20.0));
  Loiter low = twenty.makeLoiter(2300.0, 2200.0, LoiterDirection::kClockwise);
  low.altitude -= 30.0;
  const PlanResult lowGoal =
      twenty.plan(twenty.makeLoiter(600.0, 600.0, LoiterDirection::kClockwise), low, iterationBudget(100));
  EXPECT_EQ(lowGoal.status, PlanStatus::kInvalidGoal);
  // Replanning from a state inside the band but within the margin of D-.
  const DubinsState nearFloor{1500.0, 1500.0, flatMap()->minSurface(1500.0, 1500.0) + 10.0, 0.0};
  const PlanResult fromState = twenty.plan(nearFloor, goal, iterationBudget(100));
  EXPECT_EQ(fromState.status, PlanStatus::kInvalidStart);
  EXPECT_NE(fromState.diagnostics.message.find("tracking margin"), std::string::npos);
}

TEST(TrackingMargin, RefusesANegativeOrNonFiniteMargin) {
  for (const double bad : {-0.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(SafePlanner(flatMap(), kLimits, withMargin(bad)), InvalidArgumentError) << bad;
  }
}

std::shared_ptr<const SafetyMap> mapWithLoiterRadius(double radius) {
  SurfaceParameters p;
  p.loiterRadius = radius;
  return std::make_shared<const SafetyMap>(
      makeTerrain(GridGeometry(0.0, 3000.0, 10.0, 300, 300), FlatTerrain{1000.0}), p);
}

TEST(WindAwarePlanner, AcceptsTheDerivedLimitsAndReportsThem) {
  PlannerOptions options;
  options.windEnvelope = WindEnvelope{AircraftParameters{}, 8.0};
  const WindAwareLimits derived = deriveWindAwareLimits(*options.windEnvelope);
  const SafePlanner planner(mapWithLoiterRadius(derived.loiterRadius), derived.limits, options);
  ASSERT_TRUE(planner.windAwareLimits().has_value());
  EXPECT_EQ(planner.windAwareLimits()->limits.turnRadius, derived.limits.turnRadius);
  EXPECT_EQ(planner.windAwareLimits()->limits.maxClimbAngle, derived.limits.maxClimbAngle);
  EXPECT_EQ(planner.windAwareLimits()->envelope.maxWindSpeed, 8.0);
  const Loiter start = planner.makeLoiter(600.0, 600.0, LoiterDirection::kCounterClockwise);
  const Loiter goal = planner.makeLoiter(2300.0, 2200.0, LoiterDirection::kClockwise);
  const PlanResult result = planner.plan(start, goal, iterationBudget(500));
  ASSERT_TRUE(result.solved()) << result.diagnostics.message;
  for (const DubinsSegment& s : result.path.segments()) {
    EXPECT_LE(std::abs(s.curvature), 1.0 / derived.limits.turnRadius * (1.0 + 1e-12));
    EXPECT_LE(s.flightPathAngle, derived.limits.maxClimbAngle + 1e-12);
    EXPECT_GE(s.flightPathAngle, -derived.limits.maxDescentAngle - 1e-12);
  }
  EXPECT_FALSE(SafePlanner(flatMap(), kLimits).windAwareLimits().has_value());
}

TEST(WindAwarePlanner, RefusesLimitsOrALoiterRadiusLessConservativeThanTheDerivedOnes) {
  PlannerOptions options;
  options.windEnvelope = WindEnvelope{AircraftParameters{}, 8.0};
  const WindAwareLimits derived = deriveWindAwareLimits(*options.windEnvelope);
  const auto map = mapWithLoiterRadius(derived.loiterRadius);
  DubinsAirplaneLimits tighterTurn = derived.limits;
  tighterTurn.turnRadius *= 0.99;
  DubinsAirplaneLimits steeperClimb = derived.limits;
  steeperClimb.maxClimbAngle *= 1.01;
  DubinsAirplaneLimits steeperDescent = derived.limits;
  steeperDescent.maxDescentAngle *= 1.01;
  for (const auto& limits : {tighterTurn, steeperClimb, steeperDescent}) {
    EXPECT_THROW(SafePlanner(map, limits, options), InvalidArgumentError);
  }
  // More conservative limits and a larger loiter radius are accepted.
  DubinsAirplaneLimits conservative = derived.limits;
  conservative.turnRadius *= 1.2;
  conservative.maxClimbAngle *= 0.8;
  EXPECT_NO_THROW(SafePlanner(mapWithLoiterRadius(1.2 * derived.loiterRadius), conservative, options));
  try {
    SafePlanner(mapWithLoiterRadius(0.95 * derived.loiterRadius), derived.limits, options);
    ADD_FAILURE() << "a map loiter radius below the derived one";
  } catch (const InvalidArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("wind-aware"), std::string::npos) << e.what();
  }
  options.windEnvelope->maxWindSpeed = 15.0;
  EXPECT_THROW(SafePlanner(map, derived.limits, options), InvalidArgumentError);
}

}  // namespace
}  // namespace stp
