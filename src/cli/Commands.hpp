#pragma once

#include "CommandLine.hpp"

namespace stp::cli {

// One function per subcommand, each in its own file.
Command infoCommand();
Command synthCommand();
Command renderCommand();
Command planCommand();
Command surfacesCommand();

}  // namespace stp::cli
