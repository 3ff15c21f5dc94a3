#pragma once

#include <functional>
#include <string>

#include "CommandLine.hpp"

namespace stp::cli {

/// A subcommand: its name, one-line summary, usage line, and how it declares its options.
struct Command {
  std::string name;
  std::string summary;
  std::string usage;  ///< e.g. "stp info DEM [--json]"
  /// Declares the command's options on `app`, bound to state the returned function owns; that
  /// function runs the command once `app` has parsed a command line.
  std::function<int()> (*declare)(CLI::App& app);
};

// One function per subcommand, each in its own file.
Command infoCommand();
Command synthCommand();
Command renderCommand();
Command planCommand();
Command surfacesCommand();
Command simulateCommand();
Command serveCommand();

}  // namespace stp::cli
