#pragma once

#include <cassert>
#include <stdexcept>
#include <string>

namespace stp::detail {

/// Thrown by STP_CHECK: a broken internal invariant, i.e. a bug in this library, not bad input.
class InvariantViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] inline void failCheck(const char* condition, const char* file, int line) {
  throw InvariantViolation(std::string("internal invariant violated: ") + condition + " at " + file + ":" +
                           std::to_string(line));
}

}  // namespace stp::detail

/// Always-on invariant check for cold paths: a failure is a library bug and throws.
#define STP_CHECK(condition) \
  ((condition) ? static_cast<void>(0) : ::stp::detail::failCheck(#condition, __FILE__, __LINE__))

/// Debug-only check for hot loops (compiled out with NDEBUG).
#define STP_ASSERT(condition) assert(condition)
