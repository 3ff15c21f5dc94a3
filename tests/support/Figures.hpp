#pragma once

// Figures a test measured on its way (worst errors, counts), recorded as the running test's
// properties: they appear in the XML report (--gtest_output=xml) and nowhere on stdout, which is
// for pass and fail. Speed figures belong in the benchmarks.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace stp::test {

/// Records `value` under `key`, printed with %.6g.
inline void recordFigure(const std::string& key, double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  ::testing::Test::RecordProperty(key, text);
}

}  // namespace stp::test
