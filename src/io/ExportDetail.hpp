#pragma once

// Private to src/io: pieces shared by the mission and path writers.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "stp/io/GeodeticTransform.hpp"
#include "stp/io/MissionExport.hpp"

namespace stp::detail {

/// Points of a loiter circle every 5 degrees, closed (first == last), at the loiter altitude.
inline std::vector<DubinsState> circlePoints(const Loiter& loiter) {
  std::vector<DubinsState> points;
  constexpr int kPoints = 72;
  for (int i = 0; i <= kPoints; ++i) points.push_back(loiter.stateAt(kTwoPi * (i % kPoints) / kPoints));
  return points;
}

/// printf into a std::string.
template <typename... Args>
std::string format(const char* pattern, Args... args) {
  const int size = std::snprintf(nullptr, 0, pattern, args...);
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  std::snprintf(text.data(), text.size(), pattern, args...);
  text.resize(static_cast<std::size_t>(size));
  return text;
}

inline double degrees(double radians) { return radians * 180.0 / kPi; }

}  // namespace stp::detail
