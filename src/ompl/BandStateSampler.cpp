#include "stp/ompl/BandStateSampler.hpp"

#include <algorithm>
#include <cmath>

#include "stp/Heading.hpp"

namespace stp {

BandCells::BandCells(std::shared_ptr<const TerrainBand> band) : band_(std::move(band)) {
  const FloatGrid& lower = band_->map().minSurfaceLayer();
  const FloatGrid& upper = band_->map().maxSurfaceLayer();
  for (std::size_t i = 0; i < lower.size(); ++i) {
    const float lo = lower.data()[i];
    const float hi = upper.data()[i];
    if (!std::isnan(lo) && !std::isnan(hi) && hi > lo) cells_.push_back(static_cast<std::uint32_t>(i));
  }
}

BandStateSampler::BandStateSampler(const ompl::base::StateSpace* space,
                                   std::shared_ptr<const BandCells> cells, std::uint64_t seed,
                                   std::shared_ptr<const SamplerGuide> guide)
    : ompl::base::StateSampler(space), cells_(std::move(cells)), guide_(std::move(guide)), engine_(seed) {
  if (cells_->empty())
    throw InvalidArgumentError("BandStateSampler: the map has no cell where the band exists");
  if (guide_ && guide_->states.empty()) guide_.reset();
  if (guide_ && (!(guide_->share >= 0.0 && guide_->share <= 1.0) || !(guide_->spread > 0.0) ||
                 !(guide_->headingSpread >= 0.0))) {
    throw InvalidArgumentError(
        "BandStateSampler: the guide share must be in [0, 1], its spread > 0 m and its heading spread >= 0");
  }
}

bool BandStateSampler::fillNearGuide(ompl::base::State* state) {
  const std::vector<DubinsState>& states = guide_->states;
  const auto pick = static_cast<std::size_t>(unit_(engine_) * static_cast<double>(states.size()));
  const DubinsState& g = states[std::min(pick, states.size() - 1)];
  std::normal_distribution<double> normal(0.0, 1.0);
  const double x = g.x + guide_->spread * normal(engine_);
  const double y = g.y + guide_->spread * normal(engine_);
  const SafetyMap& map = cells_->band().map();
  const auto lo = map.tryMinSurface(x, y);
  const auto hi = map.tryMaxSurface(x, y);
  if (!lo || !hi || !(*hi > *lo)) return false;
  // About the guide's altitude, a quarter of the band's depth either way, strictly inside.
  const double depth = *hi - *lo;
  const double t = std::clamp((g.z + 0.25 * depth * normal(engine_) - *lo) / depth, 0.01, 0.99);
  auto* s = state->as<DubinsAirplaneStateSpace::StateType>();
  s->setX(x);
  s->setY(y);
  s->setZ(*lo + t * depth);
  s->setHeading(g.heading + guide_->headingSpread * normal(engine_));
  return true;
}

bool BandStateSampler::fillAt(ompl::base::State* state, double x, double y) {
  const SafetyMap& map = cells_->band().map();
  const auto lo = map.tryMinSurface(x, y);
  const auto hi = map.tryMaxSurface(x, y);
  if (!lo || !hi || !(*hi > *lo)) return false;
  auto* s = state->as<DubinsAirplaneStateSpace::StateType>();
  s->setX(x);
  s->setY(y);
  // Strictly inside: unit_ may return exactly 0.
  double z = *lo + unit_(engine_) * (*hi - *lo);
  if (!(z > *lo && z < *hi)) z = 0.5 * (*lo + *hi);
  s->setZ(z);
  s->setHeading(kTwoPi * unit_(engine_) - kPi);
  return true;
}

void BandStateSampler::sampleUniform(ompl::base::State* state) {
  if (guide_ && unit_(engine_) < guide_->share && fillNearGuide(state)) return;
  const GridGeometry& g = cells_->band().map().geometry();
  const auto& cells = cells_->cells();
  for (int attempt = 0; attempt < 64; ++attempt) {
    const auto pick = static_cast<std::size_t>(unit_(engine_) * static_cast<double>(cells.size()));
    const std::uint32_t index = cells[std::min(pick, cells.size() - 1)];
    const auto col = static_cast<std::ptrdiff_t>(index % static_cast<std::uint32_t>(g.cols()));
    const auto row = static_cast<std::ptrdiff_t>(index / static_cast<std::uint32_t>(g.cols()));
    const double x = g.cellCentreX(col) + (unit_(engine_) - 0.5) * g.cellSize();
    const double y = g.cellCentreY(row) + (unit_(engine_) - 0.5) * g.cellSize();
    if (fillAt(state, x, y)) return;
  }
  // The band exists at every listed cell centre, so this always succeeds.
  const std::uint32_t index = cells.front();
  const auto col = static_cast<std::ptrdiff_t>(index % static_cast<std::uint32_t>(g.cols()));
  const auto row = static_cast<std::ptrdiff_t>(index / static_cast<std::uint32_t>(g.cols()));
  if (!fillAt(state, g.cellCentreX(col), g.cellCentreY(row))) {
    throw InvalidArgumentError("BandStateSampler: no sample found inside the band");
  }
}

void BandStateSampler::sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                                         double distance) {
  const auto* c = near->as<DubinsAirplaneStateSpace::StateType>();
  for (int attempt = 0; attempt < 32; ++attempt) {
    const double r = distance * std::sqrt(unit_(engine_));
    const double a = kTwoPi * unit_(engine_);
    if (fillAt(state, c->getX() + r * std::cos(a), c->getY() + r * std::sin(a))) return;
  }
  sampleUniform(state);
}

void BandStateSampler::sampleGaussian(ompl::base::State* state, const ompl::base::State* mean,
                                      double stdDev) {
  const auto* c = mean->as<DubinsAirplaneStateSpace::StateType>();
  std::normal_distribution<double> normal(0.0, stdDev);
  for (int attempt = 0; attempt < 32; ++attempt) {
    if (fillAt(state, c->getX() + normal(engine_), c->getY() + normal(engine_))) return;
  }
  sampleUniform(state);
}

}  // namespace stp
