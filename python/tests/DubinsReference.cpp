// The C++ side of the Dubins airplane tests of the Python bindings (test_dubins.py): reads the
// limits "R climb descent" and then one pair of states "x y z heading x y z heading" per line from
// standard input, and writes for each pair the distance, the solved path's length, altitude case,
// helix turns and segment count, and its exact state, curvature and flight-path angle at 11 evenly
// spaced arc lengths, then its compact plan (DubinsAirplane::plan) on one line: piece count, horizontal
// length, dz, length, distance, altitude case, medium fallback, helix turns and per piece turn, helix,
// length, radius; every number with the 17 digits that read back as the same double.
#include <cstdio>
#include <iostream>

#include "stp/dubins/DubinsAirplane.hpp"

int main() {
  stp::DubinsAirplaneLimits limits;
  if (!(std::cin >> limits.turnRadius >> limits.maxClimbAngle >> limits.maxDescentAngle)) return 2;
  const stp::DubinsAirplane airplane(limits);
  stp::DubinsState a;
  stp::DubinsState b;
  while (std::cin >> a.x >> a.y >> a.z >> a.heading >> b.x >> b.y >> b.z >> b.heading) {
    const stp::DubinsAirplaneSolution solution = airplane.solve(a, b);
    const stp::DubinsPath& path = solution.path;
    std::printf("%.17g %.17g %d %d %zu\n", airplane.distance(a, b), path.length(),
                static_cast<int>(solution.altitudeCase), solution.helixTurns, path.segmentCount());
    for (int i = 0; i <= 10; ++i) {
      const double s = path.length() * i / 10.0;
      const stp::DubinsState p = path.stateAt(s);
      std::printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", s, p.x, p.y, p.z, p.heading,
                  path.curvatureAt(s), path.flightPathAngleAt(s));
    }
    const stp::DubinsAirplanePlan plan = airplane.plan(a, b);
    std::printf("%d %.17g %.17g %.17g %.17g %d %d %d", plan.pieceCount, plan.horizontalLength, plan.dz,
                plan.length, plan.distance, static_cast<int>(plan.altitudeCase), plan.mediumFallback ? 1 : 0,
                plan.helixTurns);
    for (int i = 0; i < plan.pieceCount; ++i) {
      const stp::DubinsAirplanePlan::Piece& piece = plan.pieces[i];
      std::printf(" %d %d %.17g %.17g", static_cast<int>(piece.turn), piece.helix ? 1 : 0, piece.length,
                  piece.radius);
    }
    std::printf("\n");
  }
  return 0;
}
