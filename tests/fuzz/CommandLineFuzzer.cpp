// libFuzzer target: the stp tool's command-line parsing (CLI11 and the option kinds every
// subcommand declares with, src/cli/CommandLine.hpp). Input bytes are split at NUL into
// arguments; only UsageError may come out, and the help must always be printable.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "cli/CommandLine.hpp"

namespace {

enum class Datum { kDem, kEgm96, kEllipsoid };

struct Options {
  std::string dem;
  std::optional<std::string> out;
  bool json = false;
  double budget = 5.0;
  std::optional<double> turnRadius;
  double climb = 0.15;
  std::uint64_t seed = 1;
  int threads = 1;
  Datum datum = Datum::kDem;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stp::cli;
  std::vector<std::string> args(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.emplace_back();
    } else {
      args.back().push_back(static_cast<char>(data[i]));
    }
  }
  Options o;
  CLI::App app("fuzzed command", "stp fuzz");
  addPositional(app, "DEM", o.dem, "elevation raster");
  addText(app, "out", o.out, "FILE", "output");
  addFlag(app, "json", o.json, "JSON");
  addNumber(app, "budget", o.budget, "SECONDS", "planning time");
  addNumber(app, "turn-radius", o.turnRadius, "M", "turn radius (default: the loiter radius)");
  addDegrees(app, "climb-deg", o.climb, "steepest climb");
  addInteger(app, "seed", o.seed, 0, 1LL << 62, "random seed");
  addInteger(app, "threads", o.threads, 1, 256, "threads");
  addChoice(app, "vertical-datum", o.datum, "REF", "heights",
            {{"dem", Datum::kDem}, {"egm96", Datum::kEgm96}, {"ellipsoid", Datum::kEllipsoid}});
  try {
    (void)parseCommandLine(app, args);
    if (!std::isfinite(o.budget) || !std::isfinite(o.climb)) std::abort();  // numbers are finite
    if (o.turnRadius && !std::isfinite(*o.turnRadius)) std::abort();
    if (o.threads < 1 || o.threads > 256) std::abort();
  } catch (const UsageError&) {
  }
  (void)commandHelp(app, "stp fuzz DEM [options]");
  return 0;
}
