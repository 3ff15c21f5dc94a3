#pragma once

#include <ompl/base/StateSampler.h>

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "stp/ompl/DubinsAirplaneStateSpace.hpp"
#include "stp/planner/TerrainBand.hpp"

namespace stp {

/// The cells where the altitude band exists (D+ > D- at the centre, both known), shared by the
/// samplers of one planner. Built once per map.
class BandCells {
 public:
  explicit BandCells(std::shared_ptr<const TerrainBand> band);
  const TerrainBand& band() const { return *band_; }
  const std::vector<std::uint32_t>& cells() const { return cells_; }
  bool empty() const { return cells_.empty(); }

 private:
  std::shared_ptr<const TerrainBand> band_;
  std::vector<std::uint32_t> cells_;  // linear indices
};

/// Draws states inside the altitude band: (x, y) uniformly over the cells where the band exists,
/// z uniformly between D- and D+ there, heading uniformly. Every sample is a valid state (unlike
/// uniform z over the map's height range, where only a few percent are). Deterministic for a
/// given seed; one sampler per thread (OMPL's contract for samplers).
class BandStateSampler : public ompl::base::StateSampler {
 public:
  BandStateSampler(const ompl::base::StateSpace* space, std::shared_ptr<const BandCells> cells,
                   std::uint64_t seed);

  void sampleUniform(ompl::base::State* state) override;
  /// Within `distance` [m] horizontally of `near`, inside the band; falls back to uniform.
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
  /// Gaussian in x, y (standard deviation `stdDev` [m]) about `mean`, inside the band.
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

 private:
  /// z inside the band at (x, y) and a random heading; false when the band is absent there.
  bool fillAt(ompl::base::State* state, double x, double y);

  std::shared_ptr<const BandCells> cells_;
  std::mt19937_64 engine_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
};

}  // namespace stp
