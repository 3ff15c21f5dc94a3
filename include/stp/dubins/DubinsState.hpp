#pragma once

namespace stp {

/// A Dubins airplane state (paper Sec. III-A): position in the map frame of Heading.hpp
/// (x east, y north, z up) [m] and heading [rad] from +x counter-clockwise. Paths and solvers
/// return headings normalised to [-pi, pi); they accept any finite heading.
struct DubinsState {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double heading = 0.0;
};

}  // namespace stp
