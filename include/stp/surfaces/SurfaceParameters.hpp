#pragma once

#include <cmath>
#include <string>

#include "stp/Error.hpp"

namespace stp {

/// What a sample that is off the map or without data (NaN) means for the safety layers.
enum class MapEdge {
  /// Unknown terrain is unsafe (the default). A minimum-clearance value D-(m) whose disk of
  /// radius d_min reaches an unknown or off-map sample is unknown (NaN), because an unknown
  /// cliff can only raise it; a maximum-clearance value D+(m) is taken over the known samples
  /// only, which makes it a lower bound of the true D+ (safe for a ceiling). A loiter floor
  /// H-(m) or ceiling H+(m) whose loiter test set reaches an unknown value or leaves the map is
  /// unknown, so a valid loiter circle lies wholly over known, safe ground.
  kForbid,
  /// The paper's semantics (and its reference code): only in-map samples with data count, the
  /// rest is ignored. Optimistic next to the map edge and nodata holes; for comparison with
  /// published numbers.
  kIgnore,
};

/// Which terrain the clearances are measured against.
enum class TerrainModel {
  /// The cell-centre samples only (the paper's definition). The ground between samples can be
  /// closer than d_min: by up to about g sqrt(1 + s^2) / sqrt(2) on a slope s at cell size g.
  kSamples,
  /// Conservative: the clearance holds against the bilinear (and either triangulated) surface
  /// through the samples, for every point between cell centres at which the layers are
  /// interpolated bilinearly. See OffsetSurface.hpp for the construction and its margin.
  kBilinear,
};

/// Which cells a loiter circle of radius R is checked against (Eq. loiter_position_surface).
enum class LoiterTest {
  /// Every cell centre within R of the loiter centre (the paper's disk). With kBilinear terrain
  /// the continuous circle keeps the clearance from the interpolated ground (every circle point
  /// lies in the square of half-width g about some disk cell, which that cell's layer value
  /// bounds), but a circle point's bilinearly interpolated D-/D+ also weighs cells up to g / sqrt(2)
  /// outside R, so the circle can leave the band that minSurface/maxSurface report there.
  kDisk,
  /// Only the cells the circle itself passes over, with their bilinear neighbours: the corners of
  /// every cell-centre square the circle meets, exactly the samples the interpolated D-/D+ depend
  /// on along the circle. A valid centre then guarantees minSurface(p) <= H- and
  /// maxSurface(p) >= H+ at every point p of the circle, so every altitude strictly between H- and
  /// H+ is inside the band that the planner checks, all the way round. The ring reaches up to
  /// R + sqrt(2) g from the centre, so at R of a few cells it admits fewer centres than the disk.
  kRing,
};

/// Parameters of the terrain safety layers. Lengths in metres.
struct SurfaceParameters {
  double minClearance = 50.0;   ///< d_min [m]: the lowest distance to terrain allowed, > 0
  double maxClearance = 120.0;  ///< d_max [m]: the largest distance to terrain allowed, > d_min
  double loiterRadius = 66.67;  ///< R [m]: radius of the loiter circle, > 0
  MapEdge mapEdge = MapEdge::kForbid;
  /// Default kBilinear: it is the only mode whose clearance holds for the ground the aircraft
  /// actually flies over (between samples) and for the interpolated layers the planner queries.
  TerrainModel terrain = TerrainModel::kBilinear;
  /// Default kRing: the only test under which a valid loiter circle stays inside the band that
  /// SafetyMap::minSurface / maxSurface report, at every point of the circle.
  LoiterTest loiterTest = LoiterTest::kRing;
  /// Worker threads used while building the layers (1 = single-threaded; results are identical
  /// for every count).
  int threads = 1;

  /// Throws InvalidArgumentError when a parameter is out of its domain: a non-finite or
  /// non-positive clearance or radius, d_min >= d_max, or threads < 1 or > 256.
  void validate() const {
    auto positive = [](double value, const char* what) {
      if (!std::isfinite(value) || value <= 0.0) {
        throw InvalidArgumentError(std::string(what) + " must be finite and positive, got " +
                                   std::to_string(value));
      }
    };
    positive(minClearance, "minimum clearance [m]");
    positive(maxClearance, "maximum clearance [m]");
    positive(loiterRadius, "loiter radius [m]");
    if (minClearance >= maxClearance) {
      throw InvalidArgumentError("minimum clearance " + std::to_string(minClearance) +
                                 " m must be below the maximum clearance " + std::to_string(maxClearance) +
                                 " m");
    }
    if (threads < 1 || threads > 256) {
      throw InvalidArgumentError("thread count must be in [1, 256], got " + std::to_string(threads));
    }
  }
};

inline const char* toString(MapEdge edge) { return edge == MapEdge::kForbid ? "forbid" : "ignore"; }
inline const char* toString(TerrainModel model) {
  return model == TerrainModel::kSamples ? "samples" : "bilinear";
}
inline const char* toString(LoiterTest test) { return test == LoiterTest::kDisk ? "disk" : "ring"; }

}  // namespace stp
