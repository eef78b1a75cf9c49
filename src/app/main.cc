// The `sixbar` command line: a thin shell over the libraries (DESIGN.md §4).
#include <algorithm>
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/command.h"
#include "io/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"sixbar: a recorded motion of a spatial serial chain, driven by Stephenson II six-bars on one crank"};
  app.set_version_flag("--version", std::string("sixbar ") + SIXBAR_VERSION);
  app.require_subcommand(1);

  auto& commands = sixbar::app::registered_commands();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& command : commands) command.setup(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const sixbar::io::InputError& e) {
    std::fprintf(stderr, "sixbar: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sixbar: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
