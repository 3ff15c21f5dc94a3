#include "BandCorridor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace stp::detail {

CoarseBand::CoarseBand(const SafetyMap& map, double blockSize) {
  const GridGeometry& g = map.geometry();
  cellsPerBlock_ =
      std::max<std::ptrdiff_t>(1, static_cast<std::ptrdiff_t>(std::lround(blockSize / g.cellSize())));
  cols_ = (g.cols() + cellsPerBlock_ - 1) / cellsPerBlock_;
  rows_ = (g.rows() + cellsPerBlock_ - 1) / cellsPerBlock_;
  blockSize_ = static_cast<double>(cellsPerBlock_) * g.cellSize();
  originX_ = g.cellCentreX(0) + 0.5 * (blockSize_ - g.cellSize());
  originY_ = g.cellCentreY(0) - 0.5 * (blockSize_ - g.cellSize());
  floor_.assign(static_cast<std::size_t>(cols_ * rows_), -std::numeric_limits<float>::infinity());
  ceiling_.assign(floor_.size(), std::numeric_limits<float>::infinity());
  const FloatGrid& lower = map.minSurfaceLayer();
  const FloatGrid& upper = map.maxSurfaceLayer();
  for (std::ptrdiff_t row = 0; row < g.rows(); ++row) {
    for (std::ptrdiff_t col = 0; col < g.cols(); ++col) {
      const std::size_t b = index(col / cellsPerBlock_, row / cellsPerBlock_);
      const float lo = lower(col, row), hi = upper(col, row);
      if (std::isnan(lo) || std::isnan(hi)) {
        floor_[b] = std::numeric_limits<float>::infinity();  // unknown terrain closes the block
        continue;
      }
      floor_[b] = std::max(floor_[b], lo);
      ceiling_[b] = std::min(ceiling_[b], hi);
    }
  }
}

double CoarseBand::centreX(std::ptrdiff_t col) const {
  return originX_ + static_cast<double>(col) * blockSize_;
}
double CoarseBand::centreY(std::ptrdiff_t row) const {
  return originY_ - static_cast<double>(row) * blockSize_;
}

std::size_t CoarseBand::blockAt(double x, double y) const {
  auto clampTo = [](double v, std::ptrdiff_t n) {
    return std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(std::lround(v)), 0, n - 1);
  };
  return index(clampTo((x - originX_) / blockSize_, cols_), clampTo((originY_ - y) / blockSize_, rows_));
}

std::optional<std::vector<DubinsState>> findCorridor(const CoarseBand& band, const DubinsState& from,
                                                     const DubinsState& to, double climbGradient,
                                                     double descentGradient) {
  const std::size_t n = static_cast<std::size_t>(band.cols() * band.rows());
  const std::size_t start = band.blockAt(from.x, from.y);
  const std::size_t goal = band.blockAt(to.x, to.y);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(n, kInf);
  std::vector<double> lo(n), hi(n);
  std::vector<std::uint32_t> parent(n, std::numeric_limits<std::uint32_t>::max());
  std::vector<std::uint8_t> closed(n, 0);
  const auto cols = band.cols();
  auto colOf = [&](std::size_t b) { return static_cast<std::ptrdiff_t>(b % static_cast<std::size_t>(cols)); };
  auto rowOf = [&](std::size_t b) { return static_cast<std::ptrdiff_t>(b / static_cast<std::size_t>(cols)); };
  // The octile distance: the exact length of the shortest 8-connected path on open ground, so the
  // tightest heuristic that stays consistent (a Euclidean one expands several times more blocks).
  const std::ptrdiff_t goalCol = colOf(goal), goalRow = rowOf(goal);
  auto heuristic = [&](std::size_t b) {
    const auto dc = static_cast<double>(std::abs(colOf(b) - goalCol));
    const auto dr = static_cast<double>(std::abs(rowOf(b) - goalRow));
    return band.blockSize() * (std::max(dc, dr) + (std::sqrt(2.0) - 1.0) * std::min(dc, dr));
  };

  using Entry = std::pair<double, std::uint32_t>;  // (cost + heuristic, block)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  cost[start] = 0.0;
  lo[start] = hi[start] = from.z;
  open.push({heuristic(start), static_cast<std::uint32_t>(start)});
  const double step = band.blockSize();
  while (!open.empty()) {
    const std::size_t b = open.top().second;
    open.pop();
    if (closed[b]) continue;
    closed[b] = 1;
    if (b == goal) break;
    const std::ptrdiff_t c = colOf(b), r = rowOf(b);
    for (std::ptrdiff_t dr = -1; dr <= 1; ++dr) {
      for (std::ptrdiff_t dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || c + dc < 0 || r + dr < 0 || c + dc >= cols || r + dr >= band.rows())
          continue;
        const std::size_t nb = band.index(c + dc, r + dr);
        if (closed[nb]) continue;
        const double d = (dr != 0 && dc != 0) ? step * std::sqrt(2.0) : step;
        const double g = cost[b] + d;
        if (!(g < cost[nb])) continue;
        double nlo = lo[b] - descentGradient * d, nhi = hi[b] + climbGradient * d;
        if (nb != goal) {
          nlo = std::max(nlo, static_cast<double>(band.floor(nb)));
          nhi = std::min(nhi, static_cast<double>(band.ceiling(nb)));
          if (!(nlo < nhi)) continue;
        }
        cost[nb] = g;
        lo[nb] = nlo;
        hi[nb] = nhi;
        parent[nb] = static_cast<std::uint32_t>(b);
        open.push({g + heuristic(nb), static_cast<std::uint32_t>(nb)});
      }
    }
  }
  if (!closed[goal]) return std::nullopt;

  std::vector<std::size_t> blocks;
  for (std::size_t b = goal; b != start; b = parent[b]) blocks.push_back(b);
  blocks.push_back(start);
  std::reverse(blocks.begin(), blocks.end());
  // Altitudes backwards from the goal: each block takes the middle of its reachable interval,
  // or the altitude nearest to it that the gradient to its successor allows (the forward
  // intervals guarantee one exists). The middle keeps the corridor away from D- and D+, where a
  // flown path between block centres would leave the band.
  std::vector<DubinsState> corridor(blocks.size());
  double z = std::clamp(to.z, lo[goal], hi[goal]);
  for (std::size_t i = blocks.size(); i-- > 0;) {
    const std::size_t b = blocks[i];
    if (i + 1 < blocks.size()) {
      const double d =
          std::hypot(corridor[i + 1].x - band.centreX(colOf(b)), corridor[i + 1].y - band.centreY(rowOf(b)));
      const double zLo = std::max(lo[b], z - climbGradient * d);
      const double zHi = std::min(hi[b], z + descentGradient * d);
      const double middle = 0.5 * (lo[b] + hi[b]);
      z = zLo <= zHi ? std::clamp(middle, zLo, zHi) : std::clamp(z, lo[b], hi[b]);
    }
    corridor[i] = {band.centreX(colOf(b)), band.centreY(rowOf(b)), z, 0.0};
  }
  corridor.front().x = from.x;
  corridor.front().y = from.y;
  corridor.front().z = from.z;
  corridor.back().x = to.x;
  corridor.back().y = to.y;
  // Headings along the corridor, smoothed over a few blocks: an 8-connected path zigzags.
  constexpr std::ptrdiff_t kSmoothing = 2;
  const auto count = static_cast<std::ptrdiff_t>(corridor.size());
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const auto& a = corridor[static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, i - kSmoothing))];
    const auto& b = corridor[static_cast<std::size_t>(std::min(count - 1, i + kSmoothing))];
    corridor[static_cast<std::size_t>(i)].heading =
        (a.x == b.x && a.y == b.y) ? to.heading : std::atan2(b.y - a.y, b.x - a.x);
  }
  return corridor;
}

}  // namespace stp::detail
