#pragma once

// Private to the stp CLI: how a subcommand declares its options (on CLI11) and how a command line
// is parsed against them. Every option writes into a field its command owns; the field's value
// before parsing is the default, and the help shows it.

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "stp/Heading.hpp"

namespace stp::cli {

/// Exit codes of the stp tool (documented in README and `stp --help`).
enum ExitCode : int {
  kExitOk = 0,
  kExitNoSolution = 1,  ///< the command ran but found no safe result (e.g. no safe path)
  kExitUsage = 2,       ///< bad command line
  kExitInputError = 3,  ///< bad input data or parameters (an stp::Error)
  kExitInternal = 4,    ///< a bug: an unexpected exception
};

/// A command-line mistake; printed with the command's usage and exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A finite number; "12abc", "nan" and "inf" are usage errors naming `what`.
inline double parseNumber(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw UsageError(what + " expects a finite number, got '" + text + "'");
  }
  return v;
}

/// A whole number in [minimum, maximum].
inline long long parseInteger(const std::string& text, const std::string& what, long long minimum,
                              long long maximum) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || v < minimum || v > maximum) {
    throw UsageError(what + " expects a whole number in [" + std::to_string(minimum) + ", " +
                     std::to_string(maximum) + "], got '" + text + "'");
  }
  return v;
}

/// A number as the help shows it: 66.67, 8.6, 2600000.
inline std::string formatNumber(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

inline std::string withDefault(const std::string& description, const std::string& value) {
  return description + " (default " + value + ")";
}

/// `--name VALUE`: an option that takes one value, given at most once, handed to `store` as
/// text; `store` parses it and throws UsageError when it does not parse.
template <typename Store>
CLI::Option* addValue(CLI::App& app, const std::string& name, const std::string& valueName,
                      const std::string& description, Store store) {
  return app
      .add_option_function<std::string>("--" + name, std::move(store), description)
      // CLI11 would otherwise take the last of repeated values silently.
      ->multi_option_policy(CLI::MultiOptionPolicy::Throw)
      ->type_name(valueName);
}

/// `--name VALUE`: a finite number into `target`; the help shows `target`'s value as the default.
inline CLI::Option* addNumber(CLI::App& app, const std::string& name, double& target,
                              const std::string& valueName, const std::string& description) {
  return addValue(app, name, valueName, withDefault(description, formatNumber(target)),
                  [&target, name](const std::string& text) { target = parseNumber(text, "--" + name); });
}

/// `--name VALUE`: a finite number, left empty when not given; `description` says what then.
inline CLI::Option* addNumber(CLI::App& app, const std::string& name, std::optional<double>& target,
                              const std::string& valueName, const std::string& description) {
  return addValue(app, name, valueName, description,
                  [&target, name](const std::string& text) { target = parseNumber(text, "--" + name); });
}

/// `--name DEG`: an angle given in degrees into `radians` [rad]; the help shows the default in degrees.
inline CLI::Option* addDegrees(CLI::App& app, const std::string& name, double& radians,
                               const std::string& description) {
  return addValue(
      app, name, "DEG", withDefault(description, formatNumber(radians * 180.0 / kPi)),
      [&radians, name](const std::string& text) { radians = parseNumber(text, "--" + name) * kPi / 180.0; });
}

/// `--name DEG` in degrees, left empty when not given [rad].
inline CLI::Option* addDegrees(CLI::App& app, const std::string& name, std::optional<double>& radians,
                               const std::string& description) {
  return addValue(app, name, "DEG", description, [&radians, name](const std::string& text) {
    radians = parseNumber(text, "--" + name) * kPi / 180.0;
  });
}

/// `--name N`: a whole number in [minimum, maximum] into `target`, default shown.
template <typename Integer>
CLI::Option* addInteger(CLI::App& app, const std::string& name, Integer& target, long long minimum,
                        long long maximum, const std::string& description) {
  return addValue(app, name, "N", withDefault(description, std::to_string(target)),
                  [&target, name, minimum, maximum](const std::string& text) {
                    target = static_cast<Integer>(parseInteger(text, "--" + name, minimum, maximum));
                  });
}

/// `--name N`: a whole number in [minimum, maximum], left empty when not given; `description`
/// says what then.
template <typename Integer>
CLI::Option* addInteger(CLI::App& app, const std::string& name, std::optional<Integer>& target,
                        long long minimum, long long maximum, const std::string& description) {
  return addValue(app, name, "N", description, [&target, name, minimum, maximum](const std::string& text) {
    target = static_cast<Integer>(parseInteger(text, "--" + name, minimum, maximum));
  });
}

/// `--name VALUE`: any text; `description` says what the default is.
inline CLI::Option* addText(CLI::App& app, const std::string& name, std::string& target,
                            const std::string& valueName, const std::string& description) {
  return addValue(app, name, valueName, description, [&target](const std::string& text) { target = text; });
}

/// `--name VALUE`: text, left empty when not given.
inline CLI::Option* addText(CLI::App& app, const std::string& name, std::optional<std::string>& target,
                            const std::string& valueName, const std::string& description) {
  return addValue(app, name, valueName, description, [&target](const std::string& text) { target = text; });
}

/// `--name VALUE`: one of `choices` (its name and value) into `target`; the help shows the name of
/// `target`'s value as the default, and any other text is a usage error listing the names.
template <typename Value>
CLI::Option* addChoice(CLI::App& app, const std::string& name, Value& target, const std::string& valueName,
                       const std::string& description, std::vector<std::pair<std::string, Value>> choices) {
  std::string names;
  std::string current;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    names += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
    if (choices[i].second == target) current = choices[i].first;
  }
  return addValue(app, name, valueName, withDefault(description, current),
                  [&target, name, names, choices](const std::string& text) {
                    for (const auto& [choiceName, value] : choices) {
                      if (choiceName == text) {
                        target = value;
                        return;
                      }
                    }
                    throw UsageError("--" + name + " expects " + names + ", got '" + text + "'");
                  });
}

/// `--name`: a flag without a value, given at most once.
inline CLI::Option* addFlag(CLI::App& app, const std::string& name, bool& target,
                            const std::string& description) {
  return app.add_flag("--" + name, target, description)
      ->disable_flag_override()
      ->multi_option_policy(CLI::MultiOptionPolicy::Throw);
}

/// The one positional argument of a command (e.g. the DEM); see requirePositional.
inline CLI::Option* addPositional(CLI::App& app, const std::string& name, std::string& target,
                                  const std::string& description) {
  return app.add_option(name, target, description);
}

/// Throws a usage error with `message` when the positional `name` was not given.
inline void requirePositional(const CLI::App& app, const std::string& name, const std::string& message) {
  if (app.count(name) == 0) throw UsageError(message);
}

enum class Parsed {
  kRun,   ///< the options are filled in: run the command
  kHelp,  ///< --help or -h was given
};

/// Parses `args` (without the program and command names) into the options declared on `app`.
/// Every mistake is a UsageError: an unknown option ("unknown option --bogus"), a stray
/// argument, a missing or repeated value, a value that does not parse.
inline Parsed parseCommandLine(CLI::App& app, std::vector<std::string> args) {
  // Collected instead of failing, to name the first one in our words.
  app.allow_extras();
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments from the back
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    return Parsed::kHelp;
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  for (const std::string& arg : app.remaining()) {
    if (arg == "--") continue;
    const bool looksLikeOption =
        arg.size() > 1 && arg[0] == '-' && !std::isdigit(static_cast<unsigned char>(arg[1])) && arg[1] != '.';
    if (looksLikeOption) throw UsageError("unknown option " + arg.substr(0, arg.find('=')));
    throw UsageError("unexpected argument '" + arg + "'");
  }
  return Parsed::kRun;
}

/// The help of one command: its usage line, summary and options with their value names.
inline std::string commandHelp(const CLI::App& app, const std::string& usage) {
  std::ostringstream out;
  out << "usage: " << usage << "\n\n" << app.get_description() << "\n";
  const std::vector<const CLI::Option*> options = app.get_options([&app](const CLI::Option* option) {
    return !option->get_positional() && option != app.get_help_ptr();
  });
  if (!options.empty()) out << "\noptions:\n";
  for (const CLI::Option* option : options) {
    const std::string valueName = option->get_type_name();
    std::string left = "  " + option->get_name() + (valueName.empty() ? "" : " " + valueName);
    if (left.size() < 26) left.resize(26, ' ');
    out << left << " " << option->get_description() << "\n";
  }
  out << "  --help                   this text\n";
  return out.str();
}

}  // namespace stp::cli
