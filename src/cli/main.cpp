// The stp command-line tool: one binary, one subcommand per capability.

#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "Commands.hpp"
#include "stp/Error.hpp"
#include "stp/version.hpp"

namespace stp::cli {

std::string commandHelp(const Command& command) {
  std::ostringstream out;
  out << "usage: " << command.usage << "\n\n" << command.summary << "\n";
  if (!command.options.empty()) out << "\noptions:\n";
  for (const auto& option : command.options) {
    std::string left = "  --" + option.name + (option.valueName.empty() ? "" : " " + option.valueName);
    if (left.size() < 26) left.resize(26, ' ');
    out << left << " " << option.description << "\n";
  }
  out << "  --help                   this text\n";
  return out.str();
}

namespace {

std::vector<Command> allCommands() {
  return {infoCommand(), synthCommand(), surfacesCommand(), planCommand(), renderCommand()};
}

std::string toolHelp(const std::vector<Command>& commands) {
  std::ostringstream out;
  out << "stp " << kVersion << " - safe low-altitude planning for fixed-wing aircraft over terrain\n\n"
      << "usage: stp COMMAND [ARGS] [--help]\n\ncommands:\n";
  for (const auto& command : commands) {
    std::string name = "  " + command.name;
    name.resize(12, ' ');
    out << name << command.summary << "\n";
  }
  out << "\nCoordinates are in the DEM's CRS (x east, y north, metres); headings in degrees from east,\n"
      << "counter-clockwise. Exit codes: 0 ok, 1 no safe result, 2 usage error, 3 bad input, 4 internal "
         "error.\n";
  return out.str();
}

}  // namespace
}  // namespace stp::cli

int main(int argc, char** argv) {
  using namespace stp::cli;
  const std::vector<Command> commands = allCommands();
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << toolHelp(commands);
    return argc < 2 ? kExitUsage : kExitOk;
  }
  if (std::string(argv[1]) == "--version") {
    std::cout << "stp " << stp::kVersion << "\n";
    return kExitOk;
  }
  const std::string name = argv[1];
  const Command* command = nullptr;
  for (const auto& candidate : commands) {
    if (candidate.name == name) command = &candidate;
  }
  if (command == nullptr) {
    std::cerr << "stp: unknown command '" << name << "'\n\n" << toolHelp(commands);
    return kExitUsage;
  }
  try {
    const ParsedArgs args(std::vector<std::string>(argv + 2, argv + argc), command->options);
    if (args.help()) {
      std::cout << commandHelp(*command);
      return kExitOk;
    }
    return command->run(args);
  } catch (const UsageError& e) {
    std::cerr << "stp " << name << ": " << e.what() << "\n\n" << commandHelp(*command);
    return kExitUsage;
  } catch (const stp::Error& e) {
    std::cerr << "stp " << name << ": " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "stp " << name << ": internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
