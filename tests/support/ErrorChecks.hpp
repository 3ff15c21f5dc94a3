#pragma once

// Checks of the library's errors: the right stp::Error subclass, and a message that names what
// was wrong (the message is the user's only clue, so the tests hold it to that).

#include <gtest/gtest.h>

#include <exception>
#include <string>

#include "stp/Error.hpp"

namespace stp::test {

/// Runs `f`, which must throw an E whose message contains `needle`; `what` names the case in the
/// failure message.
template <typename E, typename F>
void expectErrorNaming(F&& f, const std::string& needle, const std::string& what = "") {
  try {
    f();
    ADD_FAILURE() << what << ": no exception, expected one naming '" << needle << "'";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << what << ": the message '" << e.what() << "' does not name '" << needle << "'";
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": wrong exception type: " << e.what();
  }
}

/// Runs `f` and returns the code of the stp::Error it throws (its message into `message` when
/// given); fails the test when it throws none.
template <typename F>
ErrorCode errorCodeOf(F&& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (message != nullptr) *message = e.what();
    return e.code();
  }
  ADD_FAILURE() << "expected an stp::Error";
  return ErrorCode::kIo;
}

}  // namespace stp::test
