#include "planner/QueryBoundMotionValidator.hpp"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <chrono>
#include <memory>
#include <thread>

#include "stp/Heading.hpp"
#include "stp/ompl/DubinsAirplaneStateSpace.hpp"

namespace stp {
namespace {

namespace ob = ompl::base;

/// Accepts every motion, and counts them.
class AcceptingValidator : public ob::MotionValidator {
 public:
  using MotionValidator::MotionValidator;
  bool checkMotion(const ob::State*, const ob::State*) const override {
    ++calls;
    return true;
  }
  bool checkMotion(const ob::State*, const ob::State*, std::pair<ob::State*, double>&) const override {
    ++calls;
    return true;
  }
  mutable int calls = 0;
};

struct Fixture {
  std::shared_ptr<DubinsAirplaneStateSpace> space = std::make_shared<DubinsAirplaneStateSpace>(
      DubinsAirplaneLimits{}, PositionBox{0.0, 1000.0, 0.0, 1000.0, 0.0, 1000.0});
  ob::SpaceInformationPtr si = std::make_shared<ob::SpaceInformation>(space);
  std::shared_ptr<AcceptingValidator> inner = std::make_shared<AcceptingValidator>(si);
  ob::ScopedState<DubinsAirplaneStateSpace> a{space};
  ob::ScopedState<DubinsAirplaneStateSpace> b{space};
  Fixture() {
    a->set({100.0, 100.0, 500.0, 0.0});
    b->set({400.0, 100.0, 500.0, 0.0});
  }
};

TEST(QueryBoundMotionValidator, ValidatesThroughTheBandsValidatorUntilTheDeadline) {
  Fixture f;
  PlanBudget budget;
  budget.seconds = 0.05;
  const detail::QueryLimits limits(budget, std::nullopt);
  const detail::QueryBoundMotionValidator bounded(f.si, f.inner, limits);
  EXPECT_TRUE(bounded.checkMotion(f.a.get(), f.b.get()));
  EXPECT_EQ(f.inner->calls, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  // Past the deadline every motion is refused, without asking the band's validator.
  EXPECT_FALSE(bounded.checkMotion(f.a.get(), f.b.get()));
  ob::ScopedState<DubinsAirplaneStateSpace> last(f.space);
  std::pair<ob::State*, double> lastValid{last.get(), 1.0};
  EXPECT_FALSE(bounded.checkMotion(f.a.get(), f.b.get(), lastValid));
  EXPECT_EQ(lastValid.second, 0.0);
  EXPECT_EQ(last->getX(), 100.0);
  EXPECT_EQ(f.inner->calls, 1);
}

TEST(QueryBoundMotionValidator, RefusesEveryMotionOnceTheQueryIsCancelled) {
  Fixture f;
  const CancellationToken token;
  const detail::QueryLimits limits(PlanBudget{}, token);
  const detail::QueryBoundMotionValidator bounded(f.si, f.inner, limits);
  std::pair<ob::State*, double> lastValid{nullptr, 1.0};
  EXPECT_TRUE(bounded.checkMotion(f.a.get(), f.b.get(), lastValid));
  token.cancel();
  EXPECT_FALSE(bounded.checkMotion(f.a.get(), f.b.get()));
  EXPECT_FALSE(bounded.checkMotion(f.a.get(), f.b.get(), lastValid));
  EXPECT_EQ(f.inner->calls, 1);
}

}  // namespace
}  // namespace stp
