// The header-only part of the core component, used with no compiled library at all: only the
// include directory is on the compiler's path (README, "Which component"). The band check of a
// climbing arc against layers a ground station computed and uplinked, the bilinear query and the
// heading conventions.
//   c++ -std=c++17 -I<prefix>/include main.cpp -o header_only && ./header_only
#include <cstdio>

#include <stp/Heading.hpp>
#include <stp/dubins/DubinsSegment.hpp>
#include <stp/grid/Grid.hpp>
#include <stp/safety/BandCertifier.hpp>

namespace {

// BandCertifier::certify takes any path with length() and stateAt(s).
struct OneSegment {
  stp::DubinsSegment segment;
  double length() const { return segment.length; }
  stp::DubinsState stateAt(double s) const { return segment.stateAt(s); }
};

}  // namespace

int main() {
  // D- and D+ over a 2 x 2 km square at 20 m cells: ground rising 5 m per cell eastwards, with the
  // 50 m / 120 m clearances (a real D- / D+ comes from stp::SafetyMap on the ground station).
  const stp::GridGeometry geometry(0.0, 2000.0, 20.0, 100, 100);
  stp::FloatGrid lower(geometry);
  stp::FloatGrid upper(geometry);
  for (std::ptrdiff_t r = 0; r < geometry.rows(); ++r) {
    for (std::ptrdiff_t c = 0; c < geometry.cols(); ++c) {
      const double ground = 1000.0 + 5.0 * static_cast<double>(c);
      lower(c, r) = static_cast<float>(ground + 50.0);
      upper(c, r) = static_cast<float>(ground + 120.0);
    }
  }

  // A left arc of radius 100 m flown eastwards, climbing at 0.12 rad, starting 85 m above ground.
  OneSegment arc;
  arc.segment.kind = stp::DubinsSegmentKind::kLeftArc;
  arc.segment.start = {500.0, 1000.0, 1000.0 + 5.0 * 24.5 + 85.0, 0.0};
  arc.segment.length = 150.0;
  arc.segment.curvature = 1.0 / 100.0;
  arc.segment.flightPathAngle = 0.12;

  const stp::BandCertifier band(lower, upper);
  const stp::BandCertifier::Result result = band.certify(arc, 0.12);
  const stp::DubinsState end = arc.stateAt(arc.length());
  const auto floor = stp::sampleBilinear(lower, end.x, end.y);
  std::printf("arc %s the band; at its end D- is %.1f m, the aircraft %.1f m, yaw %.1f deg from north\n",
              result.safe ? "inside" : "NOT inside", floor ? *floor : -1.0, end.z,
              stp::yawFromHeading(end.heading) * 180.0 / stp::kPi);
  return result.safe ? 0 : 1;
}
