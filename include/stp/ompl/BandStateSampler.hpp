#pragma once

#include <ompl/base/StateSampler.h>

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "stp/ompl/DubinsAirplaneStateSpace.hpp"
#include "stp/safety/TerrainBand.hpp"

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

/// States near which a share of the samples is drawn: a corridor that a coarse search found, so
/// that a tree grows along it instead of filling the whole map first. Map frame, metres.
struct SamplerGuide {
  std::vector<DubinsState> states;  ///< guide states (position, altitude, heading of travel)
  double share = 0.5;               ///< fraction of sampleUniform() calls drawn near the guide, [0, 1]
  double spread = 30.0;             ///< standard deviation of x and y about a guide state [m], > 0
  double headingSpread = 0.35;      ///< standard deviation of the heading about the guide's [rad]
};

/// Draws states inside the altitude band: (x, y) uniformly over the cells where the band exists,
/// z uniformly between D- and D+ there, heading uniformly. Every sample is a valid state (unlike
/// uniform z over the map's height range, where only a few percent are). Deterministic for a
/// given seed; one sampler per thread (OMPL's contract for samplers). With a guide, a share of
/// sampleUniform()'s states is drawn about the guide's states instead (still inside the band): a
/// biased sampler for a first path, not for asymptotically optimal planners.
class BandStateSampler : public ompl::base::StateSampler {
 public:
  BandStateSampler(const ompl::base::StateSpace* space, std::shared_ptr<const BandCells> cells,
                   std::uint64_t seed, std::shared_ptr<const SamplerGuide> guide = nullptr);

  void sampleUniform(ompl::base::State* state) override;
  /// Within `distance` [m] horizontally of `near`, inside the band; falls back to uniform.
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override;
  /// Gaussian in x, y (standard deviation `stdDev` [m]) about `mean`, inside the band.
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stdDev) override;

 private:
  /// z inside the band at (x, y) and a random heading; false when the band is absent there.
  bool fillAt(ompl::base::State* state, double x, double y);
  /// A state about a random guide state; false when the band is absent where it landed.
  bool fillNearGuide(ompl::base::State* state);

  std::shared_ptr<const BandCells> cells_;
  std::shared_ptr<const SamplerGuide> guide_;
  std::mt19937_64 engine_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
};

}  // namespace stp
