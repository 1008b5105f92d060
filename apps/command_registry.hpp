#pragma once
// Each sphlab subcommand lives in its own file (apps/<name>_command.cpp) and registers itself
// here with a static CommandRegistration, so adding a command touches no other file.
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace sphlab_cli {

/// Adds a subcommand with its options to the app and returns the action to run when the
/// subcommand was chosen (its return value is the exit status).
using CommandSetup = std::function<std::function<int()>(CLI::App& app)>;

struct CommandRegistration {
  explicit CommandRegistration(int order, CommandSetup setup);
};

struct RegisteredCommand {
  int order;  ///< position in --help
  CommandSetup setup;
};

std::vector<RegisteredCommand>& registered_commands();

}  // namespace sphlab_cli
