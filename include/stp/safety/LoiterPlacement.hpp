#pragma once

#include <optional>
#include <string>

#include "stp/Error.hpp"
#include "stp/grid/GridGeometry.hpp"
#include "stp/safety/Loiter.hpp"
#include "stp/safety/TerrainBand.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp {

/// Why placeLoiter refused a centre.
enum class LoiterRefusal {
  kOffMap,          ///< the centre is outside the map
  kUnknownTerrain,  ///< the circle reaches the map edge or a nodata hole (MapEdge::kForbid)
  kBandTooNarrow,   ///< the circle does not fit between the loiter floor H- and ceiling H+
};

/// The refusal's name: "off-map", "unknown-terrain" or "band-too-narrow".
inline const char* toString(LoiterRefusal reason) {
  switch (reason) {
    case LoiterRefusal::kOffMap:
      return "off-map";
    case LoiterRefusal::kUnknownTerrain:
      return "unknown-terrain";
    case LoiterRefusal::kBandTooNarrow:
      return "band-too-narrow";
  }
  return "unknown";
}

/// A loiter centre without a safe circle: says why and where the nearest valid centre is.
class LoiterPlacementError : public Error {
 public:
  LoiterPlacementError(const std::string& message, LoiterRefusal reason, std::optional<Loiter> nearest)
      : Error(ErrorCode::kUnsafeLoiter, message), reason_(reason), nearest_(nearest) {}
  LoiterRefusal reason() const { return reason_; }
  /// The nearest valid loiter (same direction), if the map has any.
  const std::optional<Loiter>& nearestValid() const { return nearest_; }

 private:
  LoiterRefusal reason_;
  std::optional<Loiter> nearest_;
};

/// The loiter about the centre of `cell`, at the map's loiter radius and the cell's loiter
/// altitude (H+ + H-) / 2 (paper Eq. safe_goal_position_surface). Throws InvalidArgumentError
/// when the cell is off the grid or not a valid loiter centre.
Loiter loiterAboutCell(const SafetyMap& map, CellIndex cell, LoiterDirection direction);

/// The safe loiter about the cell centre containing (x, y) [m, the map's CRS], at the automatic
/// loiter altitude. Throws LoiterPlacementError (off the map, unknown terrain nearby, band too
/// narrow; with the nearest valid loiter) and InvalidArgumentError for non-finite input.
Loiter placeLoiter(const SafetyMap& map, double x, double y, LoiterDirection direction);

/// The valid loiter whose centre is nearest to (x, y) [m] (any finite point, on or off the map),
/// or nullopt when the map has none. Throws InvalidArgumentError for non-finite input.
std::optional<Loiter> nearestValidLoiter(const SafetyMap& map, double x, double y, LoiterDirection direction);

/// Why `loiter` cannot be a start or goal over `band`, or nullopt when it can: its centre must be
/// a valid loiter centre of the band's map, its radius the map's loiter radius, its altitude
/// strictly between H- and H+, and its whole circle certified inside the band (with the weaker
/// loiter tests, LoiterTest::kDisk or TerrainModel::kSamples, a valid centre's circle can still
/// leave the band of the interpolated layers, and the aircraft would circle there indefinitely).
std::optional<std::string> loiterProblem(const TerrainBand& band, const Loiter& loiter);

}  // namespace stp
