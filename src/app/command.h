#pragma once
// Each subcommand of `sixbar` lives in its own file and registers itself here, so adding a command
// touches only that file and the SOURCES list. Commands parse flags, read and write files, and call the
// libraries; they hold no numerics (docs/equations.md §8).
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace sixbar::app {

struct Command {
  std::string name;
  int order;  // position in `sixbar --help`
  // Adds the subcommand to `app`; its callback runs the command and throws io::InputError on bad input.
  std::function<void(CLI::App& app)> setup;
};

std::vector<Command>& registered_commands();

struct CommandRegistration {
  explicit CommandRegistration(Command command);
};

// Default locations of the files sixbar ships, resolved relative to the executable or the source tree.
std::string data_path(const std::string& relative);

}  // namespace sixbar::app
