// The stp command-line tool: one binary, one subcommand per capability.

#include <exception>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "Commands.hpp"
#include "stp/Error.hpp"
#include "stp/version.hpp"

namespace stp::cli {

namespace {

std::vector<Command> allCommands() {
  return {infoCommand(),     synthCommand(),  surfacesCommand(), planCommand(),
          simulateCommand(), renderCommand(), serveCommand()};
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
  CLI::App app(command->summary, "stp " + name);
  try {
    const std::function<int()> run = command->declare(app);
    if (parseCommandLine(app, std::vector<std::string>(argv + 2, argv + argc)) == Parsed::kHelp) {
      std::cout << commandHelp(app, command->usage);
      return kExitOk;
    }
    return run();
  } catch (const UsageError& e) {
    std::cerr << "stp " << name << ": " << e.what() << "\n\n" << commandHelp(app, command->usage);
    return kExitUsage;
  } catch (const stp::Error& e) {
    std::cerr << "stp " << name << ": " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "stp " << name << ": internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
