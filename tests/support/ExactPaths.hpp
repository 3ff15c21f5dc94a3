#pragma once

// Bit-for-bit comparisons of paths and states, for the tests of what must be kept exactly.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "stp/path/FlightPath.hpp"

namespace stp::test {

/// The bits of a double, so that -0.0 and 0.0 differ and a NaN equals itself.
inline std::uint64_t bitsOf(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

/// Expects `a` and `b` to be the same doubles, bit for bit; `what` names the value.
inline void expectSameBits(double a, double b, const std::string& what) {
  EXPECT_EQ(bitsOf(a), bitsOf(b)) << what << ": " << a << " vs " << b;
}

inline void expectSameState(const DubinsState& a, const DubinsState& b, const std::string& what) {
  expectSameBits(a.x, b.x, what + ".x");
  expectSameBits(a.y, b.y, what + ".y");
  expectSameBits(a.z, b.z, what + ".z");
  expectSameBits(a.heading, b.heading, what + ".heading");
}

/// Every field of both paths: start and end states, every segment, segment starts and length.
inline void expectSamePath(const FlightPath& a, const FlightPath& b) {
  ASSERT_EQ(a.empty(), b.empty());
  if (a.empty()) return;
  expectSameState(a.startState(), b.startState(), "start");
  expectSameState(a.endState(), b.endState(), "end");
  ASSERT_EQ(a.segmentCount(), b.segmentCount());
  for (std::size_t i = 0; i < a.segmentCount(); ++i) {
    const DubinsSegment& s = a.segments()[i];
    const DubinsSegment& t = b.segments()[i];
    const std::string what = "segment " + std::to_string(i);
    EXPECT_EQ(s.kind, t.kind) << what;
    expectSameState(s.start, t.start, what + " start");
    expectSameBits(s.length, t.length, what + " length");
    expectSameBits(s.curvature, t.curvature, what + " curvature");
    expectSameBits(s.flightPathAngle, t.flightPathAngle, what + " flight-path angle");
    expectSameBits(a.segmentStart(i), b.segmentStart(i), what + " arc-length start");
  }
  expectSameBits(a.length(), b.length(), "length");
}

}  // namespace stp::test
