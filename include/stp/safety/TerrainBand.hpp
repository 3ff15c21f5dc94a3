#pragma once

#include <memory>

#include "stp/Error.hpp"
#include "stp/safety/BandCertifier.hpp"
#include "stp/surfaces/SafetyMap.hpp"

namespace stp {

/// The altitude band D- < z < D+ of one SafetyMap, with its path certifier, shared by the
/// planner's state and motion checks. Keeps the map alive as long as it is used; immutable and
/// safe to share between threads.
class TerrainBand {
 public:
  /// Throws InvalidArgumentError for a null map.
  explicit TerrainBand(std::shared_ptr<const SafetyMap> map)
      : map_(requireMap(std::move(map))), certifier_(map_->minSurfaceLayer(), map_->maxSurfaceLayer()) {}

  TerrainBand(const TerrainBand&) = delete;
  TerrainBand& operator=(const TerrainBand&) = delete;

  const SafetyMap& map() const { return *map_; }
  const std::shared_ptr<const SafetyMap>& sharedMap() const { return map_; }
  const BandCertifier& certifier() const { return certifier_; }

  /// Strictly inside the band at (x, y, z) [m]; false off the map or over unknown terrain.
  bool contains(double x, double y, double z) const { return certifier_.isInside(x, y, z); }

 private:
  static std::shared_ptr<const SafetyMap> requireMap(std::shared_ptr<const SafetyMap> map) {
    if (!map) throw InvalidArgumentError("TerrainBand: no safety map given");
    return map;
  }

  std::shared_ptr<const SafetyMap> map_;
  BandCertifier certifier_;
};

}  // namespace stp
