#include "stp/ompl/TerrainValidity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stp {
bool TerrainValidityChecker::isValid(const ompl::base::State* state) const {
  const auto* s = state->as<DubinsAirplaneStateSpace::StateType>();
  const double x = s->getX();
  const double y = s->getY();
  const double z = s->getZ();
  // Non-finite values fail the band test (sampleBilinear refuses them; NaN comparisons are false).
  return std::isfinite(s->getHeading()) && band_->contains(x, y, z);
}

double TerrainValidityChecker::clearance(const ompl::base::State* state) const {
  const auto* s = state->as<DubinsAirplaneStateSpace::StateType>();
  const auto lower = band_->map().tryMinSurface(s->getX(), s->getY());
  const auto upper = band_->map().tryMaxSurface(s->getX(), s->getY());
  if (!lower || !upper || !std::isfinite(s->getZ())) return -std::numeric_limits<double>::infinity();
  return std::min(s->getZ() - *lower, *upper - s->getZ());
}

TerrainMotionValidator::TerrainMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                               std::shared_ptr<const TerrainBand> band)
    : ompl::base::MotionValidator(si),
      space_(dynamic_cast<const DubinsAirplaneStateSpace*>(si->getStateSpace().get())),
      band_(std::move(band)) {
  if (space_ == nullptr) {
    throw InvalidArgumentError("TerrainMotionValidator needs a DubinsAirplaneStateSpace");
  }
}

bool TerrainMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  const DubinsPath path = space_->path(s1, s2);
  const bool safe = band_->certifier().certify(path, path.maxVerticalSlope()).safe;
  if (safe) {
    ++valid_;
  } else {
    ++invalid_;
  }
  return safe;
}

bool TerrainMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                         std::pair<ompl::base::State*, double>& lastValid) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  const DubinsPath path = space_->path(s1, s2);
  const BandCertifier::Result result = band_->certifier().certify(path, path.maxVerticalSlope());
  if (result.safe) {
    ++valid_;
    return true;
  }
  ++invalid_;
  // Back off from the failure until a state inside the band is found (the start is valid).
  const double length = path.length();
  double s = std::max(0.0, result.failureArcLength - band_->map().geometry().cellSize());
  while (s > 0.0) {
    const DubinsState state = path.stateAt(s);
    if (band_->contains(state.x, state.y, state.z)) break;
    s = std::max(0.0, s - band_->map().geometry().cellSize());
  }
  lastValid.second = length > 0.0 ? s / length : 0.0;
  if (lastValid.first != nullptr) {
    lastValid.first->as<DubinsAirplaneStateSpace::StateType>()->set(path.stateAt(s));
  }
  return false;
}

}  // namespace stp
