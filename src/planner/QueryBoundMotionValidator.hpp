#pragma once

// Private to src/planner: a motion validator that stops validating once the query is over.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <memory>
#include <utility>

#include "QueryLimits.hpp"

namespace stp::detail {

/// The query's motion validator, bounded by the query's deadline and cancellation: once they have
/// passed, every motion is refused. Why: OMPL 1.5.2's RRT-Connect grows a tree towards the other
/// in a loop that ends only when a motion is refused or the other tree is reached, without
/// looking at the termination condition; it assumes each step closes the gap, which the Dubins
/// airplane's distance does not promise (the rest of a path from an interpolated state can be
/// longer than the rest of the path), so that loop could outlive the budget without bound.
/// Refusing a motion is always safe: no motion is accepted that the band's validator refused.
class QueryBoundMotionValidator : public ompl::base::MotionValidator {
 public:
  QueryBoundMotionValidator(const ompl::base::SpaceInformationPtr& si,
                            std::shared_ptr<const ompl::base::MotionValidator> inner,
                            const QueryLimits& limits)
      : MotionValidator(si), inner_(std::move(inner)), limits_(limits) {}

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override {
    return !limits_.outOfTime() && inner_->checkMotion(s1, s2);
  }

  /// When the query is over, the motion is refused at its start (`lastValid` is s1, at 0).
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override {
    if (limits_.outOfTime()) {
      if (lastValid.first != nullptr) si_->copyState(lastValid.first, s1);
      lastValid.second = 0.0;
      return false;
    }
    return inner_->checkMotion(s1, s2, lastValid);
  }

 private:
  std::shared_ptr<const ompl::base::MotionValidator> inner_;
  const QueryLimits& limits_;  ///< outlives the query's OMPL objects (SafePlanner::Impl::solve)
};

}  // namespace stp::detail
