#pragma once

// The stp tool run from a test as a user runs it, through the shell.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace stp::test {

/// Runs `stp <arguments>` (shell-quoted by the caller) and returns its exit status, -1 when it did
/// not exit normally; its output and errors go to `log`.
inline int runStp(const std::string& arguments, const std::filesystem::path& log) {
  const std::string command =
      "'" + std::string(STP_EXE) + "' " + arguments + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace stp::test
