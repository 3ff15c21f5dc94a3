#pragma once

// Private to src/: the stp pictures of a planned mission (paper Fig. 7 and Fig. 10b styles).

#include <optional>

#include "Image.hpp"
#include "stp/grid/ElevationGrid.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/safety/Loiter.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp::render {

/// What a map shows; every part but the DEM is optional.
struct MapContent {
  const ElevationGrid* dem = nullptr;  ///< required: the hillshade
  const SafetyMap* map = nullptr;      ///< valid loiter centres tinted green (paper Fig. 7)
  const FlightPath* path = nullptr;    ///< coloured by height above terrain over the band
  std::optional<Loiter> start;
  std::optional<Loiter> goal;
};

/// Hillshade, valid-loiter overlay, start and goal circles, the path coloured by its height above
/// the terrain (colour bar from d_min to d_max), a scale bar and a legend. The longer side has
/// about `maxPixels` pixels (never more than one pixel per cell).
Image renderMissionMap(const MapContent& content, int maxPixels = 1400);

/// The altitude profile along the path (paper Fig. 10b): the path's height against D- and D+
/// and the terrain below it, over the arc length, with axis ticks and a legend.
Image renderAltitudeProfile(const ElevationGrid& dem, const SafetyMap& map, const FlightPath& path,
                            int width = 1000, int height = 440);

/// "Nice" tick spacing (1, 2 or 5 times a power of ten) for about `count` ticks over `span`.
double niceTickStep(double span, int count);

}  // namespace stp::render
