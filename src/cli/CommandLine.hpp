#pragma once

// Private to the stp CLI: option parsing shared by every subcommand.

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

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

/// One option a subcommand accepts.
struct OptionSpec {
  std::string name;         ///< without the leading "--"
  std::string valueName;    ///< empty for a flag
  std::string description;  ///< includes unit and default
};

/// Parses `positional... --name value --flag` against a fixed list of options. Unknown
/// options, missing values and repeated options are usage errors.
class ParsedArgs {
 public:
  ParsedArgs(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs) {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& arg = args[i];
      if (arg == "--help" || arg == "-h") {
        help_ = true;
        continue;
      }
      if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
        std::string name = arg.substr(2);
        std::optional<std::string> inlineValue;
        if (const auto eq = name.find('='); eq != std::string::npos) {
          inlineValue = name.substr(eq + 1);
          name = name.substr(0, eq);
        }
        const OptionSpec* spec = find(specs, name);
        if (spec == nullptr) throw UsageError("unknown option --" + name);
        if (values_.count(name) != 0) throw UsageError("option --" + name + " given twice");
        if (spec->valueName.empty()) {
          if (inlineValue) throw UsageError("option --" + name + " takes no value");
          values_[name] = "";
        } else if (inlineValue) {
          values_[name] = *inlineValue;
        } else {
          if (i + 1 >= args.size())
            throw UsageError("option --" + name + " needs a value <" + spec->valueName + ">");
          values_[name] = args[++i];
        }
        continue;
      }
      positional_.push_back(arg);
    }
  }

  bool help() const { return help_; }
  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) != 0; }

  std::string text(const std::string& name, const std::string& fallback) const {
    const auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }
  std::optional<std::string> text(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
  }

  /// A finite number; "12abc", "nan" and "inf" are usage errors.
  double number(const std::string& name, double fallback) const {
    const auto it = values_.find(name);
    return it == values_.end() ? fallback : parseNumber(it->second, "--" + name);
  }

  /// A whole number in [minimum, maximum].
  long long integer(const std::string& name, long long fallback, long long minimum, long long maximum) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return fallback;
    return parseInteger(it->second, "--" + name, minimum, maximum);
  }

  static double parseNumber(const std::string& text, const std::string& what) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
      throw UsageError(what + " expects a finite number, got '" + text + "'");
    }
    return v;
  }

  static long long parseInteger(const std::string& text, const std::string& what, long long minimum,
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

 private:
  static const OptionSpec* find(const std::vector<OptionSpec>& specs, const std::string& name) {
    for (const auto& spec : specs) {
      if (spec.name == name) return &spec;
    }
    return nullptr;
  }

  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  bool help_ = false;
};

/// A subcommand: its name, one-line summary, usage text, options and entry point.
struct Command {
  std::string name;
  std::string summary;
  std::string usage;  ///< e.g. "stp info DEM [--json]"
  std::vector<OptionSpec> options;
  int (*run)(const ParsedArgs& args);
};

/// Formatted help for one command.
std::string commandHelp(const Command& command);

}  // namespace stp::cli
