#pragma once

#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "stp/ompl/DubinsAirplaneStateSpace.hpp"

namespace stp {

/// Exact nearest neighbours for the Dubins airplane quasi-metric, fast where OMPL's generic
/// structures are slow or wrong: GNAT assumes the triangle inequality; NearestNeighborsLinear is
/// exact but evaluates the distance O(n log k) times per k-nearest query.
///
/// The facts it uses: a Dubins airplane path is never shorter than the horizontal distance
/// between its end points, nor than |dz| / sin(gamma) for the steepest flight-path angle gamma
/// (set with setMaxVerticalSlope), in either direction. Elements are kept in square buckets of
/// the horizontal plane; a query visits rings of buckets outwards and stops once the nearest
/// ring is farther (horizontally) than the k-th best Dubins distance found, and skips the exact
/// distance for every element whose lower bound is already too far. Results are exact and sorted.
///
/// `T` is a planner's motion pointer with a public `state` member holding a
/// DubinsAirplaneStateSpace state (OMPL's RRT, RRT* and their relatives), as in
/// `planner->setNearestNeighbors<stp::NearestNeighborsDubins>()`. Like OMPL's structures it is
/// not thread-safe for concurrent modification.
template <typename T>
class NearestNeighborsDubins : public ompl::NearestNeighbors<T> {
 public:
  /// Bucket edge [m]; about the turn-radius scale of typical neighbour distances.
  explicit NearestNeighborsDubins(double bucketSize = 100.0) : bucketSize_(bucketSize) {}

  /// sin of the steepest climb or descent angle, in (0, 1]; 1 (the default) disables the
  /// vertical bound. Throws ompl::Exception outside (0, 1].
  void setMaxVerticalSlope(double sinGamma) {
    if (!(sinGamma > 0.0 && sinGamma <= 1.0))
      throw ompl::Exception("NearestNeighborsDubins: slope outside (0, 1]");
    inverseSlope_ = 1.0 / sinGamma;
  }

  void clear() override {
    buckets_.clear();
    size_ = 0;
  }
  bool reportsSortedResults() const override { return true; }

  void add(const T& data) override {
    buckets_[keyOf(data)].push_back(data);
    ++size_;
  }

  bool remove(const T& data) override {
    const auto it = buckets_.find(keyOf(data));
    if (it == buckets_.end()) return false;
    auto& bucket = it->second;
    const auto found = std::find(bucket.begin(), bucket.end(), data);
    if (found == bucket.end()) return false;
    bucket.erase(found);
    --size_;
    return true;
  }

  T nearest(const T& data) const override {
    std::vector<T> nbh;
    nearestK(data, 1, nbh);
    if (nbh.empty()) throw ompl::Exception("NearestNeighborsDubins: no elements");
    return nbh.front();
  }

  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
    nbh.clear();
    if (k == 0 || size_ == 0) return;
    std::vector<std::pair<double, T>>& best = scratch_;  // kept sorted, at most k; no allocation per query
    best.clear();
    best.reserve(k + 1);
    search(
        data, [&](double horizontal) { return best.size() == k && horizontal > best.back().first; },
        [&](const T& element, double horizontal) {
          if (best.size() == k && horizontal > best.back().first) return;
          const double d = this->distFun_(element, data);
          if (best.size() == k && !(d < best.back().first)) return;
          const auto at =
              std::upper_bound(best.begin(), best.end(), d,
                               [](double v, const std::pair<double, T>& e) { return v < e.first; });
          best.insert(at, {d, element});
          if (best.size() > k) best.pop_back();
        });
    for (const auto& entry : best) nbh.push_back(entry.second);
  }

  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
    nbh.clear();
    std::vector<std::pair<double, T>>& found = scratch_;
    found.clear();
    search(
        data, [&](double horizontal) { return horizontal > radius; },
        [&](const T& element, double horizontal) {
          if (horizontal > radius) return;
          const double d = this->distFun_(element, data);
          if (d <= radius) found.emplace_back(d, element);
        });
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : found) nbh.push_back(entry.second);
  }

  std::size_t size() const override { return size_; }

  void list(std::vector<T>& data) const override {
    data.clear();
    data.reserve(size_);
    for (const auto& bucket : buckets_) data.insert(data.end(), bucket.second.begin(), bucket.second.end());
  }

 private:
  using Key = std::int64_t;

  static const DubinsAirplaneStateSpace::StateType* stateOf(const T& element) {
    return element->state->template as<DubinsAirplaneStateSpace::StateType>();
  }
  std::int64_t cellOf(double v) const { return static_cast<std::int64_t>(std::floor(v / bucketSize_)); }
  static Key pack(std::int64_t ix, std::int64_t iy) {
    return static_cast<Key>((static_cast<std::uint64_t>(ix) << 32) ^
                            (static_cast<std::uint64_t>(iy) & 0xffffffffULL));
  }
  Key keyOf(const T& element) const {
    const auto* s = stateOf(element);
    return pack(cellOf(s->getX()), cellOf(s->getY()));
  }

  /// Visits buckets in square rings about the query's bucket. `done(h)` says whether every
  /// element at horizontal distance >= h can be skipped; `visit(element, bound)` sees each
  /// element of a visited bucket with a lower bound of its distance to the query.
  template <typename Done, typename Visit>
  void search(const T& data, Done done, Visit visit) const {
    const auto* q = stateOf(data);
    const double qx = q->getX();
    const double qy = q->getY();
    const double qz = q->getZ();
    const std::int64_t cx = cellOf(qx);
    const std::int64_t cy = cellOf(qy);
    std::size_t seen = 0;
    for (std::int64_t ring = 0;; ++ring) {
      // Every point of ring `ring` lies at least (ring - 1) buckets away horizontally.
      if (ring > 0 && done(static_cast<double>(ring - 1) * bucketSize_)) return;
      if (seen == size_) return;
      for (std::int64_t iy = cy - ring; iy <= cy + ring; ++iy) {
        const bool edgeRow = iy == cy - ring || iy == cy + ring;
        for (std::int64_t ix = cx - ring; ix <= cx + ring; ix += (edgeRow || ring == 0) ? 1 : 2 * ring) {
          const auto it = buckets_.find(pack(ix, iy));
          if (it == buckets_.end()) continue;
          for (const T& element : it->second) {
            ++seen;
            const auto* s = stateOf(element);
            const double horizontal = std::hypot(s->getX() - qx, s->getY() - qy);
            visit(element, std::max(horizontal, std::abs(s->getZ() - qz) * inverseSlope_));
          }
        }
      }
    }
  }

  double bucketSize_;
  double inverseSlope_ = 1.0;
  std::unordered_map<Key, std::vector<T>> buckets_;
  std::size_t size_ = 0;
  mutable std::vector<std::pair<double, T>> scratch_;  // query workspace (like OMPL's, not thread-safe)
};

}  // namespace stp
