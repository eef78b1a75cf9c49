// `sixbar design [--motion M] [--out DIR]`: the whole pipeline, from a motion to a simulated machine and a
// report: fit -> task positions and a generator per joint (over the generic set) -> device -> simulation
// -> report.html. Every stage keeps its result in DIR and is reused by a later run with the same inputs
// (app/stage_ledger.h), so a killed run goes on where it stopped.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "app/command.h"
#include "app/flag_checks.h"
#include "app/design_pipeline.h"
#include "app/duration.h"
#include "app/mpi_context.h"
#include "io/input_error.h"

namespace sixbar::app {
namespace {

const CommandRegistration registration({"design", 5, [](CLI::App& app) {
  auto flags = std::make_shared<DesignFlags>();
  auto* command = app.add_subcommand("design", "The whole pipeline: motion -> joint functions -> generators -> device "
                                               "-> simulation -> report.html (resumable)");
  command->add_option("--motion", flags->motion, "motion file (docs/motion-file.md); default: the built-in magpie")->check(non_empty());
  command->add_option("--out", flags->out, "output folder")->capture_default_str()->check(non_empty());
  command->add_option("--sets", flags->sets, "task-position sets a joint at most")->capture_default_str();
  command->add_option("--budget", flags->budget, "per joint: no new set is started after this")->capture_default_str();
  command->add_option("--seed", flags->seed, "seed of the sets' phases")->capture_default_str()->check(unsigned_integer());
  command->add_option("--tolerance", flags->tolerance, "structural error over the turn that meets the target (rad)")
      ->capture_default_str();
  command->add_option("--refine", flags->refine, "best candidates of each joint refined over the turn (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  command->add_option("--threads", flags->threads, "worker threads (0: all cores)")->check(thread_count());
  command->add_option("--steps", flags->steps, "simulation steps a crank turn")->capture_default_str();
  command->add_flag("!--no-progress", flags->progress, "no progress lines on stderr");
  command->callback([flags] { run_design(*flags); });
}});

}  // namespace
}  // namespace sixbar::app
