#pragma once

// Private to src/planner: when one planning query must stop.

#include <chrono>
#include <cstddef>
#include <optional>
#include <utility>

#include "stp/planner/SafePlanner.hpp"

namespace stp::detail {

/// The deadline, cancellation token and iteration budget of one query, with its clock started at
/// construction. Every phase stops on these, so that an iteration budget ends a query at the same
/// point on any machine.
class QueryLimits {
 public:
  using Clock = std::chrono::steady_clock;

  QueryLimits(const PlanBudget& budget, std::optional<CancellationToken> cancellation)
      : began_(Clock::now()),
        deadline_(began_ +
                  std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget.seconds))),
        maxIterations_(budget.maxIterations),
        stopAtFirstSolution_(budget.stopAtFirstSolution),
        cancellation_(std::move(cancellation)) {}

  /// [s] since the query began.
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - began_).count(); }
  bool cancelled() const { return cancellation_ && cancellation_->cancelled(); }
  /// The deadline has passed or the query was cancelled.
  bool outOfTime() const { return cancelled() || Clock::now() >= deadline_; }
  /// `done` iterations use up the iteration budget (never, without one).
  bool iterationLimit(std::size_t done) const { return maxIterations_ > 0 && done >= maxIterations_; }
  /// PlanBudget::stopAtFirstSolution.
  bool stopAtFirstSolution() const { return stopAtFirstSolution_; }

 private:
  Clock::time_point began_;
  Clock::time_point deadline_;
  std::size_t maxIterations_;
  bool stopAtFirstSolution_;
  std::optional<CancellationToken> cancellation_;
};

}  // namespace stp::detail
