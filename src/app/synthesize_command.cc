// `sixbar synthesize TASKS.json [--generic FILE] [--out DIR]`: every Stephenson II linkage through 11
// task positions, by the parameter homotopy from the generic set (paper §8, issue 5).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/command.h"
#include "app/flag_checks.h"
#include "app/mpi_context.h"
#include "app/synthesis_set.h"
#include "io/input_error.h"
#include "io/linkages_csv.h"
#include "io/output_folder.h"
#include "io/synthesis_summary_file.h"
#include "mechanism/task_positions.h"
#include "synthesis/generic_set.h"
#include "synthesis/synthesize.h"

namespace sixbar::app {
namespace {

namespace fs = std::filesystem;

struct SynthesizeFlags {
  std::string tasks, generic, out = "out/synthesis";
  int threads = 0;
  std::uint64_t seed = 1;
  int route_candidates = synthesis::SynthesisOptions().route_candidates;
  bool progress = true;
};

void run_synthesize(const SynthesizeFlags& flags) {
  io::TaskList list = io::load_tasks_file(flags.tasks);
  mechanism::TaskPositions tasks;
  for (int j = 0; j < mechanism::kTaskPositions; ++j) {
    tasks.phi[static_cast<std::size_t>(j)] = list.phi[static_cast<std::size_t>(j)];
    tasks.psi[static_cast<std::size_t>(j)] = list.psi[static_cast<std::size_t>(j)];
  }
  // Without --generic: the task-space set where it is cached (one path per finite solution a real task
  // can have), else the complete generic set.
  fs::path generic_path = flags.generic;
  if (generic_path.empty())
    generic_path = fs::exists(synthesis::default_task_space_set_path()) ? synthesis::default_task_space_set_path()
                                                                       : synthesis::default_generic_set_path();
  if (!fs::exists(generic_path))
    throw io::InputError("no generic solution set at " + generic_path.string() +
                         ": compute it once with `sixbar generic`, then `sixbar generic --task-space` (see "
                         "docs/generic-set.md), or pass --generic FILE");
  synthesis::GenericSet generic = synthesis::load_generic_set(generic_path);
  io::OutputFolder out(flags.out);  // checked before minutes of tracking; published when all files are written
  if (generic.status != synthesis::GenericSetStatus::kSaturated)
    std::fprintf(stderr, "sixbar synthesize: warning: the generic set is %s (%zu orbits, estimated %.0f): "
                 "solutions outside it will be missed\n", to_string(generic.status), generic.orbits(), generic.estimated_orbits);
  note_former_base_point(generic, "sixbar synthesize");
  if (!generic.task_space && flags.generic.empty())
    std::fprintf(stderr, "sixbar synthesize: tracking the complete generic set; `sixbar generic --task-space` "
                 "derives the task-space set once, which makes synthesis about twice as fast\n");

  synthesis::SynthesisOptions options;
  options.threads = local_threads(flags.threads);
  options.seed = flags.seed;
  options.route_candidates = flags.route_candidates;
  options.progress = flags.progress;
  // under mpirun: the other ranks' workers
  const auto remote = stephenson_remote_tracking(flags.threads, generic.task_space);
  options.remote = remote.get();
  synthesis::SynthesisResult result = synthesis::synthesize(mechanism::task_parameters(tasks), generic, options);

  std::vector<io::LinkageJoints> linkages;
  for (const auto& l : result.linkages) linkages.push_back({l.linkage.C, l.linkage.D, l.linkage.F, l.linkage.G, l.linkage.H});
  io::write_linkages_csv(out.file("linkages.csv"), linkages);
  const auto& s = result.summary;
  io::write_synthesis_summary(out.file("summary.json"),
                              {s, mpi_session().size(), remote ? remote->paths_tracked() : 0, generic_path,
                               generic.orbits(), generic.status, generic.task_space});
  out.publish();
  std::printf("paths %zu (one per orbit): %zu finite nonsingular solutions, %zu physical, %zu at infinity, "
              "%zu singular, %zu failed, %.1f s\n",
              s.paths, s.finite_nonsingular, s.physical, s.at_infinity, s.singular, s.failed, s.seconds);
  const auto seed = static_cast<unsigned long long>(s.route_seed);
  if (s.pilot_paths > 0)
    std::printf("route: seed %llu (candidate %d of %d, each tried on %zu paths; `--seed %llu --route-candidates 1` "
                "repeats it)\n", seed, s.route_candidate, flags.route_candidates, s.pilot_paths, seed);
  else if (flags.route_candidates > 1)
    std::printf("route: seed %llu (no route pilot: %zu paths are too few for a sample)\n", seed, s.paths);
  else
    std::printf("route: seed %llu (no route pilot asked for)\n", seed);
  std::printf("written: %s, %s\n", out.path("linkages.csv").c_str(), out.path("summary.json").c_str());
}

const CommandRegistration registration({"synthesize", 50, [](CLI::App& app) {
  auto flags = std::make_shared<SynthesizeFlags>();
  auto* command = app.add_subcommand("synthesize", "Every Stephenson II linkage through 11 task positions (parameter homotopy)");
  command->add_option("TASKS", flags->tasks, "TASKS.json: {\"phi\": [...], \"psi\": [...]}, 11 entries from (0, 0)")
      ->required()
      ->check(non_empty());
  command->add_option("--generic", flags->generic, "Generic solution set, complete or task-space (default: the cached task-space set, else the cached complete set; docs/generic-set.md)")
      ->check(non_empty());
  command->add_option("--out", flags->out, "Output folder")->capture_default_str()->check(non_empty());
  command->add_option("--threads", flags->threads, "Worker threads per rank (0: all cores, under mpirun the rank's share)")
      ->check(thread_count());
  command->add_option("--seed", flags->seed, "Seed of the homotopy's gamma (the route pilot's first candidate)")
      ->check(unsigned_integer());
  command->add_option("--route-candidates", flags->route_candidates,
                      "Gammas the route pilot tries on a sample of the paths, keeping the one of fewest steps (1: the seed's)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  command->add_flag("!--no-progress", flags->progress, "No progress line on stderr");
  command->callback([flags] { run_synthesize(*flags); });
}});

}  // namespace
}  // namespace sixbar::app
