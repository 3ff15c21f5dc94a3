// Loads a DEM through the installed package and prints its summary.
#include <cstdio>
#include <exception>

#include <stp/io/GeoTiff.hpp>
#include <stp/version.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer DEM.tif\n");
    return 2;
  }
  try {
    const stp::ElevationGrid dem = stp::readElevationGrid(argv[1]);
    const stp::GridGeometry& g = dem.geometry();
    std::printf("safe_terrain_planner %s: %s is %td x %td cells of %.2f m, heights %.1f .. %.1f m, CRS %s\n",
                stp::kVersion, argv[1], g.cols(), g.rows(), g.cellSize(), dem.stats().minHeight,
                dem.stats().maxHeight, stp::describeCrs(g.crsWkt()).name.c_str());
  } catch (const stp::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: unexpected: %s\n", e.what());
    return 4;
  }
  return 0;
}
