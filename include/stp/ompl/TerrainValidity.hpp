#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <atomic>
#include <memory>
#include <utility>

#include "stp/ompl/DubinsAirplaneStateSpace.hpp"
#include "stp/safety/TerrainBand.hpp"

namespace stp {

/// A state is valid when it is strictly inside the altitude band, D-(x, y) < z < D+(x, y), of
/// the bilinear layers (paper Sec. III-B: the complement of X-); off the map or over unknown
/// terrain it is invalid. clearance() is the smaller margin to the band [m], negative outside.
class TerrainValidityChecker : public ompl::base::StateValidityChecker {
 public:
  TerrainValidityChecker(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const TerrainBand> band)
      : ompl::base::StateValidityChecker(si), band_(std::move(band)) {
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
  }

  bool isValid(const ompl::base::State* state) const override;
  double clearance(const ompl::base::State* state) const override;

 private:
  std::shared_ptr<const TerrainBand> band_;
};

/// Checks the continuous Dubins airplane path between two states against the band with
/// BandCertifier: not isolated points, so a one-cell spike between samples cannot be missed.
/// Guarantee (see BandCertifier): a motion reported valid lies strictly inside the band of the
/// bilinear layers along its whole length. checkMotion with `lastValid` reports a state at or
/// before the first place the path could not be certified, itself inside the band.
class TerrainMotionValidator : public ompl::base::MotionValidator {
 public:
  /// The space of `si` must be a DubinsAirplaneStateSpace (throws InvalidArgumentError otherwise).
  TerrainMotionValidator(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const TerrainBand> band);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  /// Motions certified so far (all threads), for throughput measurements.
  std::size_t certifiedMotions() const { return checks_.load(std::memory_order_relaxed); }

 private:
  const DubinsAirplaneStateSpace* space_;
  std::shared_ptr<const TerrainBand> band_;
  mutable std::atomic<std::size_t> checks_{0};
};

}  // namespace stp
