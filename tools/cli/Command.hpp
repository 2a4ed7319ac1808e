// Subcommands of the `mrcr` tool register themselves here, one file per subcommand, so adding a
// subcommand never touches main.cpp. (Static registration is safe: these files are compiled
// straight into the executable, not into a library the linker could drop them from.)
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace mrcr::cli {

// setup() declares the subcommand's options on `app` and returns the action to run when the
// subcommand is chosen. The action returns the process exit code.
using CommandSetup = std::function<std::function<int()>(CLI::App& sub)>;

struct CommandInfo {
  std::string name, description;
  CommandSetup setup;
};

std::vector<CommandInfo>& commands();

struct RegisterCommand {
  RegisterCommand(std::string name, std::string description, CommandSetup setup) {
    commands().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

}  // namespace mrcr::cli
