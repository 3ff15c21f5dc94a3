// libFuzzer target: the stp tool's option parser and number parsing. Input bytes are split at
// NUL into arguments; only UsageError may come out.

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/CommandLine.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.emplace_back();
    } else {
      args.back().push_back(static_cast<char>(data[i]));
    }
  }
  const std::vector<stp::cli::OptionSpec> specs = {
      {"out", "FILE", ""}, {"json", "", ""}, {"budget", "S", ""}, {"seed", "N", ""}, {"start", "X,Y", ""}};
  try {
    const stp::cli::ParsedArgs parsed(args, specs);
    (void)parsed.number("budget", 1.0);
    (void)parsed.integer("seed", 1, 0, 1000000);
    (void)parsed.text("out", "");
    for (const auto& p : parsed.positional()) (void)stp::cli::ParsedArgs::parseNumber(p, "positional");
  } catch (const stp::cli::UsageError&) {
  }
  return 0;
}
