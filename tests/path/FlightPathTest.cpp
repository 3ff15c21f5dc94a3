#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/path/FlightPath.hpp"
#include "support/ExactPaths.hpp"

namespace stp {
namespace {

DubinsAirplaneLimits limits() { return {66.67, 0.15, 0.15}; }

TEST(FlightPath, JoinedLegsKeepEveryStateAndTheSummedLength) {
  const DubinsAirplane airplane(limits());
  const DubinsState a{0.0, 0.0, 100.0, 0.0};
  const DubinsState b{400.0, 300.0, 130.0, 1.0};
  const DubinsState c{-200.0, 600.0, 90.0, -2.5};
  const DubinsPath ab = airplane.solve(a, b).path;
  const DubinsPath bc = airplane.solve(b, c).path;
  FlightPath path;
  path.append(ab);
  path.append(bc);
  EXPECT_NEAR(path.length(), ab.length() + bc.length(), 1e-9);
  EXPECT_EQ(path.segmentCount(), ab.segmentCount() + bc.segmentCount());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double s = unit(rng) * path.length();
    const DubinsState expected =
        s < ab.length() ? ab.stateAt(s) : bc.stateAt(std::min(s - ab.length(), bc.length()));
    const DubinsState got = path.stateAt(s);
    ASSERT_NEAR(got.x, expected.x, 1e-6);
    ASSERT_NEAR(got.y, expected.y, 1e-6);
    ASSERT_NEAR(got.z, expected.z, 1e-6);
  }
  EXPECT_NEAR(path.endState().x, c.x, 1e-9);
  EXPECT_NEAR(path.stateAt(path.length()).y, c.y, 1e-9);
  EXPECT_LE(path.maxVerticalSlope(), std::sin(0.15) + 1e-15);
}

TEST(FlightPath, RoundingRemnantSegmentsAreLeftOutAndThePathStaysContinuous) {
  const DubinsPath::SegmentSpec specs[3] = {{DubinsSegmentKind::kStraight, 100.0, 0.0, 0.0},
                                            {DubinsSegmentKind::kLeftArc, 4e-11, 1.0 / 66.67, 0.0},
                                            {DubinsSegmentKind::kRightArc, 50.0, -1.0 / 66.67, 0.0}};
  const DubinsPath leg(DubinsState{0.0, 0.0, 100.0, 0.5}, specs, 3);
  FlightPath path;
  path.append(leg);
  ASSERT_EQ(path.segmentCount(), 2u);
  EXPECT_EQ(path.segments()[1].kind, DubinsSegmentKind::kRightArc);
  EXPECT_NEAR(path.length(), leg.length(), 1e-9);
  for (double s = 0.0; s <= path.length(); s += 0.25) {
    const DubinsState got = path.stateAt(s);
    const DubinsState expected = leg.stateAt(std::min(s, leg.length()));
    ASSERT_NEAR(got.x, expected.x, 1e-8);
    ASSERT_NEAR(got.y, expected.y, 1e-8);
    ASSERT_NEAR(got.heading, expected.heading, 1e-9);
  }
}

TEST(FlightPath, SegmentIndexAtABoundaryIsTheSegmentThatStartsThere) {
  const DubinsAirplane airplane(limits());
  FlightPath path;
  path.append(airplane.solve({0.0, 0.0, 0.0, 0.0}, {500.0, 200.0, 0.0, 2.0}).path);
  ASSERT_GE(path.segmentCount(), 2u);
  EXPECT_EQ(path.segmentIndexAt(0.0), 0u);
  EXPECT_EQ(path.segmentIndexAt(path.segmentStart(1)), 1u);
  EXPECT_EQ(path.segmentIndexAt(path.length()), path.segmentCount() - 1);
  EXPECT_THROW((void)path.stateAt(path.length() + 1e-3), InvalidArgumentError);
  EXPECT_THROW((void)path.stateAt(-1e-3), InvalidArgumentError);
}

TEST(FlightPath, RefusesALegThatDoesNotStartAtTheEnd) {
  const DubinsAirplane airplane(limits());
  FlightPath path;
  path.append(airplane.solve({0.0, 0.0, 0.0, 0.0}, {300.0, 0.0, 0.0, 0.0}).path);
  EXPECT_THROW(path.append(airplane.solve({300.0, 0.5, 0.0, 0.0}, {600.0, 0.0, 0.0, 0.0}).path),
               InvalidArgumentError);
  EXPECT_THROW(path.append(airplane.solve({300.0, 0.0, 0.0, 0.1}, {600.0, 0.0, 0.0, 0.0}).path),
               InvalidArgumentError);
  EXPECT_THROW((void)FlightPath().startState(), InvalidArgumentError);
}

FlightPath rebuilt(const FlightPath& path) {
  return FlightPath::fromSegments(path.startState(), path.segments(), path.endState());
}

TEST(FlightPath, FromSegmentsRebuildsAppendedPathsBitForBit) {
  const DubinsAirplane airplane(limits());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> xy(-800.0, 800.0);
  std::uniform_real_distribution<double> dz(-600.0, 600.0);  // low, medium and high (helices) legs
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  int helices = 0;
  for (int trial = 0; trial < 40; ++trial) {
    FlightPath path;
    DubinsState from{xy(rng), xy(rng), 1000.0, heading(rng)};
    for (int leg = 0; leg < 5; ++leg) {
      const DubinsState to{xy(rng), xy(rng), from.z + dz(rng), heading(rng)};
      path.append(airplane.solve(from, to).path);
      // The next leg starts as far from this one's end as append() admits.
      from = {to.x + 0.9e-6, to.y, to.z, normalizeHeading(to.heading + 0.9e-9)};
    }
    for (const DubinsSegment& segment : path.segments()) helices += segment.kind == DubinsSegmentKind::kHelix;
    test::expectSamePath(rebuilt(path), path);
  }
  EXPECT_GT(helices, 0);

  // A zero-length path, and one whose Dubins word had a rounding remnant left out.
  test::expectSamePath(rebuilt(FlightPath(DubinsState{5.0, 6.0, 7.0, -3.0})),
                       FlightPath({5.0, 6.0, 7.0, -3.0}));
  const DubinsPath::SegmentSpec specs[4] = {{DubinsSegmentKind::kStraight, 100.0, 0.0, 0.0},
                                            {DubinsSegmentKind::kLeftArc, 4e-11, 1.0 / 66.67, 0.0},
                                            {DubinsSegmentKind::kRightArc, 2e-9, -1.0 / 66.67, 0.1},
                                            {DubinsSegmentKind::kRightArc, 50.0, -1.0 / 66.67, 0.0}};
  FlightPath slivers;
  slivers.append(DubinsPath(DubinsState{0.0, 0.0, 100.0, 0.5}, specs, 4));
  ASSERT_EQ(slivers.segmentCount(), 3u);
  test::expectSamePath(rebuilt(slivers), slivers);
}

TEST(FlightPath, FromSegmentsRefusesWhatNoFlightPathHolds) {
  const DubinsAirplane airplane(limits());
  FlightPath path;
  path.append(airplane.solve({0.0, 0.0, 100.0, 0.0}, {500.0, 300.0, 140.0, 2.0}).path);
  ASSERT_GE(path.segmentCount(), 3u);
  const DubinsState start = path.startState();
  const DubinsState end = path.endState();
  const std::vector<DubinsSegment> good = path.segments();
  auto refused = [&](std::vector<DubinsSegment> segments, DubinsState from, DubinsState to) {
    try {
      (void)FlightPath::fromSegments(from, std::move(segments), to);
    } catch (const InvalidArgumentError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(refused(good, start, end), "");
  auto changed = [&](std::size_t i, auto change) {
    std::vector<DubinsSegment> segments = good;
    change(segments[i]);
    return refused(segments, start, end);
  };
  EXPECT_NE(changed(1, [](DubinsSegment& s) { s.start.x += 1e-3; }).find("segment 1 starts 0.001"),
            std::string::npos);
  EXPECT_NE(changed(1, [](DubinsSegment& s) { s.start.heading += 1e-6; }).find("segment 1 starts"),
            std::string::npos);
  EXPECT_NE(changed(0, [](DubinsSegment& s) { s.start.z -= 1e-3; }).find("where the path starts"),
            std::string::npos);
  EXPECT_NE(changed(1, [](DubinsSegment& s) { s.length = 5e-10; }).find("at least 1e-9 m"),
            std::string::npos);
  EXPECT_NE(changed(1, [](DubinsSegment& s) { s.length = -1.0; }).find("at least 1e-9 m"), std::string::npos);
  EXPECT_NE(changed(2, [](DubinsSegment& s) { s.curvature = std::nan(""); }).find("curvature"),
            std::string::npos);
  EXPECT_NE(changed(0, [](DubinsSegment& s) { s.flightPathAngle = kPi / 2.0; }).find("flight-path angle"),
            std::string::npos);
  EXPECT_NE(changed(0,
                    [](DubinsSegment& s) {
                      s.kind = s.curvature > 0.0 ? DubinsSegmentKind::kRightArc : DubinsSegmentKind::kLeftArc;
                    })
                .find("kind does not match"),
            std::string::npos);
  EXPECT_NE(changed(0, [](DubinsSegment& s) { s.kind = DubinsSegmentKind::kStraight; }).find("kind"),
            std::string::npos);
  // +pi is -pi's other spelling: a FlightPath only holds the normalised one.
  EXPECT_NE(refused(good, {start.x, start.y, start.z, kPi}, end).find("normalised heading"),
            std::string::npos);
  EXPECT_NE(refused(good, start, {end.x + 1e-3, end.y, end.z, end.heading}).find("the end state lies"),
            std::string::npos);
  EXPECT_NE(refused({}, start, end).find("away from where the path starts"), std::string::npos);
  // Within the tolerance the path is rebuilt as given.
  std::vector<DubinsSegment> nudged = good;
  nudged[1].start.y += 5e-6;
  EXPECT_EQ(FlightPath::fromSegments(start, nudged, end).segments()[1].start.y, nudged[1].start.y);
}

}  // namespace
}  // namespace stp
