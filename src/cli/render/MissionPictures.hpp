#pragma once

// Private to src/: the stp pictures of a planned mission (paper Fig. 7 and Fig. 10b styles).

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "Image.hpp"
#include "stp/grid/ElevationGrid.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/safety/Loiter.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp::render {

/// One state of a flown (simulated) track, for the flight pictures. Map frame [m], time [s].
struct FlownSample {
  double time = 0.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double referenceZ = 0.0;  ///< the planned altitude the aircraft was tracking at that time
};

/// What a map shows; every part but the DEM is optional.
struct MapContent {
  const ElevationGrid* dem = nullptr;  ///< required: the hillshade
  const SafetyMap* map = nullptr;      ///< valid loiter centres tinted green (paper Fig. 7)
  const FlightPath* path = nullptr;    ///< coloured by height above terrain over the band
  std::optional<Loiter> start;
  std::optional<Loiter> goal;
  const std::vector<FlownSample>* flown = nullptr;  ///< a flown track, drawn thin over the path
};

/// A box of pixels [x0, x1) x [y0, y1).
struct PixelBox {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  int area() const { return std::max(0, x1 - x0) * std::max(0, y1 - y0); }
};

/// Where renderMissionMap put its parts.
struct MapLayout {
  PixelBox legend;  ///< empty when there is nothing to explain
  PixelBox scaleBar;
  int pixelsPerCell = 1;  ///< 0 when the grid was shrunk (several cells per pixel)
};

/// Hillshade, valid-loiter overlay, start and goal circles, the path coloured by its height above
/// the terrain (colour bar from d_min to d_max), a scale bar and a legend. Scaled as
/// metresPerPixelFor says (MapView.hpp): the longer side has at most `maxPixels` pixels, and a
/// small grid is enlarged, whole pixels per cell, towards a shorter side of `minPixels` pixels.
/// The legend takes the corner where it hides the least of the path, the circles and their
/// labels (placeLegend). `layout`, when given, receives where the parts went.
Image renderMissionMap(const MapContent& content, int maxPixels = 1400, int minPixels = 600,
                       MapLayout* layout = nullptr);

/// The corner for a legend of `width` x `height` pixels in a picture of `imageWidth` x
/// `imageHeight` pixels: of the four boxes 10 px in from two edges, the one covering the fewest
/// pixels that `keep` (row-major, one byte per pixel) marks non-zero, ties going to the first of
/// top-left, top-right, bottom-right, bottom-left.
PixelBox placeLegend(int imageWidth, int imageHeight, int width, int height,
                     const std::vector<std::uint8_t>& keep);

/// The altitude profile along the path (paper Fig. 10b): the path's height against D- and D+
/// and the terrain below it, over the arc length, with axis ticks and a legend.
Image renderAltitudeProfile(const ElevationGrid& dem, const SafetyMap& map, const FlightPath& path,
                            int width = 1000, int height = 440);

/// The altitude of a flown track over time against D- and D+ under the aircraft (the unshrunk
/// band) and the terrain, with the planned altitude it tracked.
Image renderFlightProfile(const ElevationGrid& dem, const SafetyMap& map,
                          const std::vector<FlownSample>& flight, int width = 1000, int height = 440);

/// "Nice" tick spacing (1, 2 or 5 times a power of ten) for about `count` ticks over `span`.
double niceTickStep(double span, int count);

}  // namespace stp::render
