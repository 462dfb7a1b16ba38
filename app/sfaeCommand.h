// The command line is a thin shell: each subcommand lives in its own file and registers itself
// here, so adding one touches no other file.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace sfae::app
{

/// Adds one subcommand (with its options and callback) to the top-level app.
using CommandSetup = std::function<void(CLI::App& app)>;

/// Commands in registration order.
std::vector<CommandSetup>& commandRegistry();

/// Registers a subcommand at static-initialisation time:
///   static sfae::app::CommandRegistrar reg([](CLI::App& app) { ... });
struct CommandRegistrar
{
  explicit CommandRegistrar(CommandSetup setup) { commandRegistry().push_back(std::move(setup)); }
};

/// Exit status a callback reports; main() returns it.
int& exitStatus();

} // namespace sfae::app
