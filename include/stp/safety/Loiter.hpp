#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "stp/dubins/DubinsPath.hpp"
#include "stp/dubins/DubinsState.hpp"

namespace stp {

/// Which way an aircraft circles, seen from above.
enum class LoiterDirection {
  kCounterClockwise,  ///< left turn (positive curvature)
  kClockwise,         ///< right turn
};

inline const char* toString(LoiterDirection direction) {
  return direction == LoiterDirection::kCounterClockwise ? "ccw" : "cw";
}

/// A level loiter circle: the periodic path that makes a start or goal safe (paper Sec. IV-B).
/// Centre [m] in the DEM's CRS, altitude [m] in its vertical datum, radius [m].
struct Loiter {
  double centreX = 0.0;
  double centreY = 0.0;
  double altitude = 0.0;
  double radius = 0.0;
  LoiterDirection direction = LoiterDirection::kCounterClockwise;

  /// Signed curvature of the orbit [1/m]: + counter-clockwise.
  double curvature() const { return (direction == LoiterDirection::kCounterClockwise ? 1.0 : -1.0) / radius; }

  /// The state on the circle at position angle phi [rad, from +x counter-clockwise about the
  /// centre], heading along the circle in the loiter direction.
  DubinsState stateAt(double phi) const {
    const double tangent =
        direction == LoiterDirection::kCounterClockwise ? phi + kPi / 2.0 : phi - kPi / 2.0;
    return {centreX + radius * std::cos(phi), centreY + radius * std::sin(phi), altitude,
            normalizeHeading(tangent)};
  }

  /// N states evenly spaced on the circle, phi_i = 2 pi i / N (paper Eq. circular_goals; the
  /// paper's printed formula gives the position angle as the heading, which is not tangent to
  /// the circle: here the heading is the tangent). Throws InvalidArgumentError for N = 0.
  std::vector<DubinsState> discretize(std::size_t n) const {
    if (n == 0) throw InvalidArgumentError("Loiter::discretize: needs at least one state");
    std::vector<DubinsState> states;
    states.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      states.push_back(stateAt(kTwoPi * static_cast<double>(i) / static_cast<double>(n)));
    }
    return states;
  }

  /// Position angle [rad] of a point about the centre.
  double angleOf(double x, double y) const { return std::atan2(y - centreY, x - centreX); }

  /// One full level orbit starting at position angle phi, as a path (a level helix segment).
  DubinsPath orbitFrom(double phi) const {
    const DubinsPath::SegmentSpec spec{DubinsSegmentKind::kHelix, kTwoPi * radius, curvature(), 0.0};
    return DubinsPath(stateAt(phi), &spec, 1);
  }
};

}  // namespace stp
