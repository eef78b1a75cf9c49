// The `sixbar` command line: a thin shell over the libraries (docs/equations.md §8).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <functional>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/command.h"
#include "app/mpi_context.h"
#include "io/input_error.h"

namespace {

// The subcommands in the order of `sixbar --help` (the const overload of get_subcommands lists them all).
std::vector<const CLI::App*> subcommands(const CLI::App& app) {
  return app.get_subcommands(std::function<bool(const CLI::App*)>());
}

int bad_input(const std::string& message) {
  std::fprintf(stderr, "sixbar: error: %s\n", message.c_str());
  return 2;
}

// The one error convention (docs/robustness.md): 0 success; 2 bad input or flags, "sixbar: error: FILE:
// item: what"; 1 an internal fault (a bug, or the machine refused memory or threads); 3 a failed `verify`.
int run_command_line(CLI::App& app, int argc, char** argv) {
  // CLI11 calls an unknown first word "A subcommand is required"; name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : subcommands(app)) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      known = known || sub->check_name(argv[1]);
    }
    if (!known) return bad_input(std::string(argv[1]) + ": unknown command (the commands: " + names + ")");
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that reported its own outcome (verify's failed checks)
  } catch (const CLI::ParseError& e) {
    return bad_input(e.what());
  } catch (const sixbar::io::InputError& e) {
    return bad_input(e.what());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "sixbar: internal error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sixbar: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun, ranks > 0 serve rank 0 (app/mpi_context.h) and never parse the command line.
  std::unique_ptr<sixbar::parallel::MpiSession> session;
  try {
    session = std::make_unique<sixbar::parallel::MpiSession>(&argc, &argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sixbar: error: %s\n", e.what());
    return 1;
  }
  sixbar::app::set_mpi_session(session.get());
  if (session->rank() > 0) {
    try {
      return sixbar::app::serve_stephenson_ranks();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sixbar: MPI rank %d: internal error: %s\n", session->rank(), e.what());
      return 1;
    }
  }

  CLI::App app{"sixbar: a recorded motion of a spatial serial chain, driven by Stephenson II six-bars on one crank"};
  app.set_version_flag("--version", std::string("sixbar ") + SIXBAR_VERSION);
  app.require_subcommand(1);

  auto& commands = sixbar::app::registered_commands();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& command : commands) command.setup(app);
  return run_command_line(app, argc, argv);
}
