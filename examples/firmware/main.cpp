// What firmware-side code (an autopilot companion or the flight controller itself) does with the
// core component alone, with no GDAL and no OMPL: the Dubins airplane path between two states, the
// tracking reference that flies it, and the band check of that path over a terrain model held in
// memory (here a synthetic valley; on a vehicle, the layers computed on the ground).
//   firmware          prints the reference every 100 s and whether the path is in the band
#include <cstdio>
#include <exception>

#include <stp/dubins/DubinsAirplane.hpp>
#include <stp/grid/SyntheticTerrain.hpp>
#include <stp/safety/BandCertifier.hpp>
#include <stp/safety/LoiterPlacement.hpp>
#include <stp/surfaces/SafetyMap.hpp>
#include <stp/tracking/PathTracker.hpp>

int main() {
  try {
    // A 6 x 6 km north-south valley at 10 m cells, in a local metric frame.
    const stp::GridGeometry geometry(0.0, 6000.0, 10.0, 600, 600);
    const stp::ElevationGrid dem = stp::makeTerrain(geometry, stp::VValley{1000.0, 0.3});
    const stp::SafetyMap map(dem, stp::SurfaceParameters{});

    // Loiters about two valley-floor centres, joined by the shortest Dubins airplane path.
    const stp::Loiter start = stp::placeLoiter(map, 3000.0, 1000.0, stp::LoiterDirection::kCounterClockwise);
    const stp::Loiter goal = stp::placeLoiter(map, 3000.0, 5000.0, stp::LoiterDirection::kCounterClockwise);
    const stp::DubinsAirplane airplane(stp::DubinsAirplaneLimits{});
    stp::FlightPath path;
    path.append(airplane.solve(start.stateAt(0.0), goal.stateAt(stp::kPi)).path);

    const stp::BandCertifier band(map.minSurfaceLayer(), map.maxSurfaceLayer());
    const stp::BandCertifier::Result check = band.certify(path, path.maxVerticalSlope());
    std::printf("path %.1f m, %s the band (lowest margin %.2f m above D-, %.2f m below D+)\n", path.length(),
                check.safe ? "inside" : "NOT inside", check.minLowerMargin, check.minUpperMargin);

    // The reference at 10 Hz for a vehicle exactly on the path at 15 m/s, as the guidance loop
    // asks for it; printed every 100 s.
    stp::PathTracker tracker(path, goal);
    for (int tick = 0; 1.5 * tick <= path.length(); ++tick) {
      const stp::DubinsState p = path.stateAt(1.5 * tick);
      const stp::TrackingUpdate u = tracker.update(p.x, p.y, p.z);
      if (tick % 1000 != 0) continue;
      std::printf("t %4d s: reference (%.1f, %.1f, %.1f) m, curvature %+.5f 1/m\n", tick / 10,
                  u.reference.position[0], u.reference.position[1], u.reference.position[2],
                  u.reference.curvature);
    }
    return check.safe ? 0 : 1;
  } catch (const stp::Error& e) {
    std::fprintf(stderr, "firmware: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "firmware: unexpected: %s\n", e.what());
    return 4;
  }
}
